/* SPDX-License-Identifier: GPL-3.0-or-later */
/* MMG standard method (Yasukawa & Yoshimura 2015): force kernel, equations of motion in a current, RK4 and Dormand-Prince integration. */
#include "vessel_impl.h"

#include <math.h>

PetscReal ShipWakeFactor_Kernel(const ShipCoefficients *c, PetscReal betaP)
{
  /* Y&Y 2015 eq. (16): (1 - w_P)/(1 - w_P0) = 1 + (1 - exp(-C1 |beta_P|)) (C2 - 1); the factor
     (1 - w_P0) multiplies the whole bracket (a known precedence slip in public code). */
  PetscReal C2 = betaP > 0 ? c->C2_plus : c->C2_minus;
  return (1 - c->wP0) * (1 + (1 - PetscExpReal(-c->C1 * PetscAbsReal(betaP))) * (C2 - 1));
}

PetscReal ShipGammaR_Kernel(const ShipCoefficients *c, PetscReal betaR)
{
  /* Y&Y 2015 table 4: gamma_R = 0.395 for beta_R < 0 and 0.640 for beta_R > 0 (KVLCC2). */
  return betaR < 0 ? c->gammaR_minus : c->gammaR_plus;
}

/* Normal-force coefficient of the rudder at the effective angle alpha, given by its sine and
   cosine (|alpha| < pi): f_alpha sin(alpha) up to the stall angle; beyond it the lift breaks
   down, modelled as a linear fall to half the stall value at 90 deg. The angle itself (an atan2)
   is only needed beyond the stall. */
static inline PetscReal RudderLift(PetscReal sa, PetscReal ca, const ShipModel *M)
{
  PetscReal a, s;
  if (ca >= M->cos_stall) return sa;
  a = PetscAbsReal(PetscAtan2Real(sa, ca));
  s = M->sin_stall * (1 - 0.5 * PetscMin(1.0, (a - M->p.rudder_stall) / (0.5 * PETSC_PI - M->p.rudder_stall)));
  return sa > 0 ? s : -s;
}

void ShipModelSetUpConstants_Private(ShipModel *M)
{
  const PetscReal DP = M->p.DP;
  M->kH              = 0.5 * M->rho * M->p.L * M->p.d;
  M->kP              = (1 - M->c.tP) * M->rho * DP * DP * DP * DP;
  M->kS              = 8 * DP * DP / PETSC_PI;
  M->kR              = 0.5 * M->rho * M->p.AR * M->c.falpha;
  M->kN              = (M->c.xR + M->c.aH * M->c.xH) * M->p.L;
  M->sin_stall       = PetscSinReal(M->p.rudder_stall);
  M->cos_stall       = PetscCosReal(M->p.rudder_stall);
}

/* The forces with the rudder angle's sine and cosine given (the RK4 stages share them). */
static inline void Forces(const ShipModel *M, PetscReal ur, PetscReal vr, PetscReal rr, PetscReal sd, PetscReal cd, PetscReal n, PetscReal F[3],
                          ShipForceDetail *det)
{
  const ShipCoefficients *c = &M->c;
  const PetscReal         L = M->p.L, DP = M->p.DP;
  PetscReal               U2 = ur * ur + vr * vr, U = PetscSqrtReal(U2), Un, vp, rp, q, XH, YH, NH, R0 = c->R0;
  PetscReal               beta, betaP, wf, uP, JP, KT, XP, betaR, gR, vR, s, uR, VR, ca, sa, FN, XR, YR, NR;

  /* non-dimensionalisation speed, floored so that a ship at rest stays regular */
  Un = PetscMax(U, SHIP_UN_FLOOR);
  vp = vr / Un;
  rp = rr * L / Un;
  q  = M->kH * Un * Un;
  /* the resistance R'_0 of the standard method acts astern, for headway. Without headway through
     the water (a dead ship drifting, surge below the speed floor) it falls linearly to zero and
     turns to oppose sternway: as R'_0 q alone it pushed a ship drifting beam-on astern through
     the water, and then ever faster astern. Ships under way (surge above the floor) are as before */
  if (ur < SHIP_UN_FLOOR) R0 *= PetscMax(-1.0, ur / SHIP_UN_FLOOR);
  XH = q * (-R0 + c->Xvv * vp * vp + c->Xvr * vp * rp + c->Xrr * rp * rp + c->Xvvvv * vp * vp * vp * vp);
  /* nor does the hull's surge force drive her along her surge through the water: the polynomial,
     fitted at small drift angles, turns to thrust beyond them (KVLCC2's X'_vvvv gives +0.71 with
     the flow abeam), which gave a dead ship drifting beam-on headway through the water */
  if (ur >= 0 ? XH > 0 : XH < 0) XH = 0;
  YH   = q * (c->Yv * vp + c->Yr * rp + c->Yvvv * vp * vp * vp + c->Yvvr * vp * vp * rp + c->Yvrr * vp * rp * rp + c->Yrrr * rp * rp * rp);
  NH   = q * L * (c->Nv * vp + c->Nr * rp + c->Nvvv * vp * vp * vp + c->Nvvr * vp * vp * rp + c->Nvrr * vp * rp * rp + c->Nrrr * rp * rp * rp);
  beta = PetscAtan2Real(-vr, PetscMax(ur, 1e-3)); /* drift angle at midship */

  /* propeller (Y&Y 2015 eqs. 12-17) */
  betaP = beta - c->xP * rp;
  wf    = ShipWakeFactor_Kernel(c, betaP);
  uP    = ur * wf;
  if (n > 0) {
    JP = uP / (n * DP);
    KT = c->k0 + c->k1 * JP + c->k2 * JP * JP;
    XP = M->kP * n * n * KT;
  } else JP = KT = XP = 0;

  /* rudder (eqs. 18-27). u_P sqrt(1 + 8 K_T/(pi J^2)) is written sqrt(u_P^2 + 8 K_T n^2 D^2/pi)
     so that J -> 0 stays regular. */
  betaR = beta - c->lR * rp;
  gR    = ShipGammaR_Kernel(c, betaR);
  vR    = Un * gR * betaR;
  s     = PetscSqrtReal(PetscMax(uP * uP + M->kS * KT * n * n, 0.0));
  uR    = c->eps * PetscSqrtReal(M->eta * PetscSqr(uP + c->kappa * (s - uP)) + (1 - M->eta) * uP * uP);
  /* alpha_R = delta - atan2(v_R, u_R), through its sine and cosine (u_R >= 0) */
  VR = PetscSqrtReal(uR * uR + vR * vR);
  if (VR > 0) {
    sa = sd * (uR / VR) - cd * (vR / VR);
    ca = cd * (uR / VR) + sd * (vR / VR);
  } else sa = sd, ca = cd;
  FN = M->kR * VR * VR * RudderLift(sa, ca, M);
  XR = -(1 - c->tR) * FN * sd;
  YR = -(1 + c->aH) * FN * cd;
  NR = -M->kN * FN * cd;

  F[0] = XH + XR + XP;
  F[1] = YH + YR;
  F[2] = NH + NR;
  if (det) {
    det->XH     = XH;
    det->YH     = YH;
    det->NH     = NH;
    det->XP     = XP;
    det->XR     = XR;
    det->YR     = YR;
    det->NR     = NR;
    det->wP     = 1 - wf;
    det->KT     = KT;
    det->JP     = JP;
    det->betaP  = betaP;
    det->betaR  = betaR;
    det->gammaR = gR;
    det->uR     = uR;
    det->vR     = vR;
    det->alphaR = PetscAtan2Real(sa, ca);
    det->FN     = FN;
  }
}

void ShipForces_Kernel(const ShipModel *M, PetscReal ur, PetscReal vr, PetscReal rr, PetscReal delta, PetscReal n, PetscReal F[3],
                       ShipForceDetail *det)
{
  Forces(M, ur, vr, rr, PetscSinReal(delta), PetscCosReal(delta), n, F, det);
}

static inline void RHS(const ShipModel *M, const PetscReal y[6], PetscReal sd, PetscReal cd, PetscReal n, const ShipCurrentSample *cs,
                       PetscReal ydot[6])
{
  /* Y&Y 2015 eq. (4) with the sway velocity at midship and the centre of gravity at x_G. Rigid-
     body terms over ground; hydrodynamic, propeller, rudder and added-mass terms with the
     velocities relative to the water (u_r = u - u_c, ...), the added-mass accelerations
     u_r_dot = u_dot - u_c_dot with u_c_dot the body-frame rate of the current seen by the hull.
     For a uniform current this reduces exactly to the calm-water equations for (u_r, v_r, r). */
  const PetscReal m = M->m, mx = M->mx, my = M->my, xG = M->p.xG;
  PetscReal       u = y[3], v = y[4], r = y[5], ur = u - cs->uc, vr = v - cs->vc, rr = r - cs->rc;
  PetscReal       F[3], b1, b2, b3, sp = cs->sp, cp = cs->cp;

  Forces(M, ur, vr, rr, sd, cd, n, F, NULL);
  b1      = F[0] + m * (v * r + xG * r * r) + my * vr * r + mx * cs->ucd;
  b2      = F[1] - m * u * r - mx * ur * r + my * cs->vcd;
  b3      = F[2] - m * xG * u * r;
  ydot[0] = u * sp + v * cp;
  ydot[1] = u * cp - v * sp;
  ydot[2] = r;
  ydot[3] = b1 / M->a11;
  ydot[4] = (M->a33 * b2 - M->a23 * b3) / M->det;
  ydot[5] = (M->a22 * b3 - M->a32 * b2) / M->det;
}

void ShipRHS_Kernel(const ShipModel *M, const PetscReal y[6], PetscReal delta, PetscReal n, const ShipCurrentSample *cs, PetscReal ydot[6])
{
  RHS(M, y, PetscSinReal(delta), PetscCosReal(delta), n, cs, ydot);
}

/* body-frame components of an earth-frame vector, heading given by its sine and cosine */
static inline void ToBody(PetscReal sp, PetscReal cp, PetscReal e, PetscReal nn, PetscReal *bx, PetscReal *by)
{
  *bx = e * sp + nn * cp;
  *by = e * cp - nn * sp;
}

void ShipSampleCurrent_Private(const ShipModel *M, BogazCurrent cur, PetscReal t, const PetscReal y[6], PetscInt hint[3], ShipCurrentSample *cs)
{
  PetscReal uv[2], duv[6], psi = y[2], sp = PetscSinReal(psi), cp = PetscCosReal(psi), xd, yd, aE, aN, ax, ay;

  cs->rc = 0;
  cs->sp = sp;
  cs->cp = cp;
  if (cur->kind == 0) {
    if (M->windage) ToBody(sp, cp, cur->uniform[0] + M->drift[0], cur->uniform[1] + M->drift[1], &cs->uc, &cs->vc);
    else ToBody(sp, cp, cur->uniform[0], cur->uniform[1], &cs->uc, &cs->vc);
    cs->ucd     = y[5] * cs->vc;
    cs->vcd     = -y[5] * cs->uc;
    cs->outside = 0;
    return;
  }
  /* the current over the hull's draught (by layer in a two-layer scenario) */
  cs->outside = BogazCurrentSampleDraught(cur, t, y[0], y[1], M->p.d, &hint[1], uv, duv) ? 1 : 0;
  if (M->windage) uv[0] += M->drift[0], uv[1] += M->drift[1];
  ToBody(sp, cp, uv[0], uv[1], &cs->uc, &cs->vc);
  /* rate of the current along the path, then its body-frame rate */
  xd = y[3] * sp + y[4] * cp;
  yd = y[3] * cp - y[4] * sp;
  aE = duv[0] + duv[2] * xd + duv[3] * yd;
  aN = duv[1] + duv[4] * xd + duv[5] * yd;
  ToBody(sp, cp, aE, aN, &ax, &ay);
  cs->ucd = ax + y[5] * cs->vc;
  cs->vcd = ay - y[5] * cs->uc;
  if (M->npoints == 3 && !cs->outside) {
    /* bow and stern samples: Simpson mean of the current along the hull, and the relative yaw
       rate r_c = d v_c / d x_body of a sheared current */
    PetscReal h = 0.5 * M->p.L, ub[2], us[2], bx, by, sx, sy;
    if (BogazCurrentSampleDraught(cur, t, y[0] + h * sp, y[1] + h * cp, M->p.d, &hint[0], ub, NULL)) ub[0] = uv[0], ub[1] = uv[1];
    else if (M->windage) ub[0] += M->drift[0], ub[1] += M->drift[1];
    if (BogazCurrentSampleDraught(cur, t, y[0] - h * sp, y[1] - h * cp, M->p.d, &hint[2], us, NULL)) us[0] = uv[0], us[1] = uv[1];
    else if (M->windage) us[0] += M->drift[0], us[1] += M->drift[1];
    ToBody(sp, cp, ub[0], ub[1], &bx, &by);
    ToBody(sp, cp, us[0], us[1], &sx, &sy);
    cs->uc = (bx + 4 * cs->uc + sx) / 6;
    cs->vc = (by + 4 * cs->vc + sy) / 6;
    cs->rc = (by - sy) / M->p.L;
  }
}

/* One RK4 step of length h with the rudder moving linearly from d0 to d1. Returns 1 if a stage
   left the water. */
static int StepRK4(const ShipModel *M, BogazCurrent cur, PetscReal t, PetscReal h, PetscReal y[6], PetscReal d0, PetscReal d1, PetscReal n,
                   PetscInt hint[3], PetscInt64 *nrhs)
{
  PetscReal              k[4][6], yt[6];
  static const PetscReal c[4] = {0, 0.5, 0.5, 1};
  ShipCurrentSample      cs;
  int                    out = 0;
  PetscReal              sd[3], cd[3]; /* the rudder at the start, middle and end of the step */

  sd[0] = PetscSinReal(d0), cd[0] = PetscCosReal(d0);
  if (d1 == d0) sd[1] = sd[2] = sd[0], cd[1] = cd[2] = cd[0];
  else {
    sd[1] = PetscSinReal(d0 + 0.5 * (d1 - d0)), cd[1] = PetscCosReal(d0 + 0.5 * (d1 - d0));
    sd[2] = PetscSinReal(d0 + (d1 - d0)), cd[2] = PetscCosReal(d0 + (d1 - d0));
  }
  for (int s = 0; s < 4; s++) {
    const int j = s == 0 ? 0 : (s == 3 ? 2 : 1);
    for (int i = 0; i < 6; i++) yt[i] = s ? y[i] + c[s] * h * k[s - 1][i] : y[i];
    ShipSampleCurrent_Private(M, cur, t + c[s] * h, yt, hint, &cs);
    out |= cs.outside;
    RHS(M, yt, sd[j], cd[j], n, &cs, k[s]);
  }
  *nrhs += 4;
  for (int i = 0; i < 6; i++) y[i] += h / 6 * (k[0][i] + 2 * k[1][i] + 2 * k[2][i] + k[3][i]);
  return out;
}

/* Dormand-Prince 5(4) step (FSAL not exploited, to keep the rudder ramp per step simple). */
static int StepDOPRI5(const ShipModel *M, BogazCurrent cur, PetscReal t, PetscReal h, const PetscReal y[6], PetscReal d0, PetscReal d1, PetscReal n,
                      PetscInt hint[3], PetscReal y5[6], PetscReal err[6], PetscInt64 *nrhs)
{
  static const PetscReal c[7]    = {0, 1. / 5, 3. / 10, 4. / 5, 8. / 9, 1, 1};
  static const PetscReal a[7][6] = {
    {0},
    {1. / 5},
    {3. / 40, 9. / 40},
    {44. / 45, -56. / 15, 32. / 9},
    {19372. / 6561, -25360. / 2187, 64448. / 6561, -212. / 729},
    {9017. / 3168, -355. / 33, 46732. / 5247, 49. / 176, -5103. / 18656},
    {35. / 384, 0, 500. / 1113, 125. / 192, -2187. / 6784, 11. / 84},
  };
  static const PetscReal b5[7] = {35. / 384, 0, 500. / 1113, 125. / 192, -2187. / 6784, 11. / 84, 0};
  static const PetscReal b4[7] = {5179. / 57600, 0, 7571. / 16695, 393. / 640, -92097. / 339200, 187. / 2100, 1. / 40};
  PetscReal              k[7][6], yt[6];
  ShipCurrentSample      cs;
  int                    out = 0;

  for (int s = 0; s < 7; s++) {
    for (int i = 0; i < 6; i++) {
      yt[i] = y[i];
      for (int j = 0; j < s; j++) yt[i] += h * a[s][j] * k[j][i];
    }
    ShipSampleCurrent_Private(M, cur, t + c[s] * h, yt, hint, &cs);
    out |= cs.outside;
    ShipRHS_Kernel(M, yt, d0 + c[s] * (d1 - d0), n, &cs, k[s]);
  }
  *nrhs += 7;
  for (int i = 0; i < 6; i++) {
    PetscReal s5 = 0, s4 = 0;
    for (int s = 0; s < 7; s++) {
      s5 += b5[s] * k[s][i];
      s4 += b4[s] * k[s][i];
    }
    y5[i]  = y[i] + h * s5;
    err[i] = h * (s5 - s4);
  }
  return out;
}

static inline PetscReal RudderAfter(const ShipParticulars *p, PetscReal d0, PetscReal cmd, PetscReal h)
{
  PetscReal target = PetscMax(-p->rudder_max, PetscMin(p->rudder_max, cmd)), step = p->rudder_rate * h;
  return d0 + PetscMax(-step, PetscMin(step, target - d0));
}

/* RK4 at the fixed step dt (the last step shortened to land on tend). */
static void AdvanceRK4(Ship ship, BogazCurrent cur, PetscReal n, PetscReal delta_cmd, PetscReal tend, PetscReal dt, PetscReal y[6], PetscReal *tp,
                       PetscReal *dp, PetscInt hint[3], PetscBool *outside)
{
  const ShipModel *M = &ship->model;
  PetscReal        t = *tp, d = *dp;

  while (t < tend) {
    PetscReal h = tend - t, yn[6], d1;
    int       out;
    if (h > dt * (1 + 1e-9)) h = dt;
    d1 = RudderAfter(&M->p, d, delta_cmd, h);
    for (int i = 0; i < 6; i++) yn[i] = y[i];
    out = StepRK4(M, cur, t, h, yn, d, d1, n, hint, &ship->nrhs);
    if (out) {
      if (outside) *outside = PETSC_TRUE;
      break;
    }
    for (int i = 0; i < 6; i++) y[i] = yn[i];
    d = d1;
    t = (h == tend - t) ? tend : t + h;
  }
  *tp = t;
  *dp = d;
}

PetscErrorCode ShipAdvanceFixed_Private(Ship ship, BogazCurrent cur, PetscReal n, PetscReal delta_cmd, PetscReal tend, PetscReal dt, ShipState *st,
                                        PetscBool *outside)
{
  PetscReal y[6] = {st->x, st->y, st->psi, st->u, st->v, st->r}, t = st->t, d = st->delta;

  PetscFunctionBegin;
  if (outside) *outside = PETSC_FALSE;
  AdvanceRK4(ship, cur, n, delta_cmd, tend, dt, y, &t, &d, st->hint, outside);
  st->x = y[0], st->y = y[1], st->psi = y[2], st->u = y[3], st->v = y[4], st->r = y[5], st->delta = d, st->t = t;
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAdvance(Ship ship, BogazCurrent cur, PetscReal n, PetscReal delta_cmd, PetscReal tend, ShipState *st, PetscBool *outside)
{
  const ShipModel *M    = &ship->model;
  PetscReal        y[6] = {st->x, st->y, st->psi, st->u, st->v, st->r}, t = st->t, d = st->delta;

  PetscFunctionBegin;
  PetscCheck(ship->setup, ship->comm, PETSC_ERR_ORDER, "call ShipSetUp() before ShipAdvance()");
  PetscCheck(!PetscIsInfOrNanReal(delta_cmd), ship->comm, PETSC_ERR_FP, "rudder order is not a finite number");
  if (outside) *outside = PETSC_FALSE;
  if (ship->integrator == SHIP_INTEGRATOR_RK4) {
    AdvanceRK4(ship, cur, n, delta_cmd, tend, ship->dt_used, y, &t, &d, st->hint, outside);
  } else {
    PetscReal h = ship->dt_used, hmax = 10 * ship->dt_used;
    while (t < tend) {
      PetscReal y5[6], err[6], d1, e = 0, hh = PetscMin(h, tend - t);
      PetscReal ref[6] = {
        M->p.L, M->p.L, 1.0, PetscMax(1.0, PetscAbsReal(y[3])), PetscMax(1.0, PetscAbsReal(y[3])), PetscMax(1.0, PetscAbsReal(y[3])) / M->p.L};
      int out;
      d1  = RudderAfter(&M->p, d, delta_cmd, hh);
      out = StepDOPRI5(M, cur, t, hh, y, d, d1, n, st->hint, y5, err, &ship->nrhs);
      for (int i = 0; i < 6; i++) e = PetscMax(e, PetscAbsReal(err[i]) / (ship->rtol * ref[i]));
      if (out) {
        if (hh > 1e-3) {
          h = 0.5 * hh; /* approach the boundary with shorter steps */
          continue;
        }
        if (outside) *outside = PETSC_TRUE;
        break;
      }
      if (e <= 1 || hh < 1e-6) {
        PetscCall(PetscArraycpy(y, y5, 6));
        d = d1;
        t = (hh == tend - t) ? tend : t + hh;
      }
      h = hh * PetscMin(5.0, PetscMax(0.2, 0.9 * PetscPowReal(PetscMax(e, 1e-10), -0.2)));
      h = PetscMin(h, hmax);
    }
  }
  st->x     = y[0];
  st->y     = y[1];
  st->psi   = y[2];
  st->u     = y[3];
  st->v     = y[4];
  st->r     = y[5];
  st->delta = d;
  st->t     = t;
  PetscFunctionReturn(0);
}

PetscErrorCode ShipStateSpeeds(Ship ship, BogazCurrent cur, const ShipState *st, PetscReal *stw, PetscReal *sog)
{
  ShipCurrentSample cs;
  PetscReal         y[6] = {st->x, st->y, st->psi, st->u, st->v, st->r};
  PetscInt          hint[3];

  PetscFunctionBegin;
  PetscCall(PetscArraycpy(hint, st->hint, 3));
  ShipSampleCurrent_Private(&ship->model, cur, st->t, y, hint, &cs);
  if (stw) *stw = PetscSqrtReal(PetscSqr(st->u - cs.uc) + PetscSqr(st->v - cs.vc));
  if (sog) *sog = PetscSqrtReal(st->u * st->u + st->v * st->v);
  PetscFunctionReturn(0);
}

PetscErrorCode ShipStateInit(Ship ship, BogazCurrent cur, PetscReal t, PetscReal x, PetscReal y, PetscReal psi, PetscReal U, ShipState *st)
{
  ShipCurrentSample cs;
  PetscReal         yy[6] = {x, y, psi, 0, 0, 0};

  PetscFunctionBegin;
  PetscCheck(ship->setup, ship->comm, PETSC_ERR_ORDER, "call ShipSetUp() first");
  PetscCall(PetscMemzero(st, sizeof(*st)));
  st->hint[0] = st->hint[1] = st->hint[2] = -1;
  ShipSampleCurrent_Private(&ship->model, cur, t, yy, st->hint, &cs);
  PetscCheck(!cs.outside, ship->comm, PETSC_ERR_ARG_OUTOFRANGE, "start position (%.1f, %.1f) m is outside the water", (double)x, (double)y);
  st->t   = t;
  st->x   = x;
  st->y   = y;
  st->psi = psi;
  st->u   = U + cs.uc;
  st->v   = cs.vc;
  PetscFunctionReturn(0);
}

PetscErrorCode ShipCheckContactBounded(Ship ship, BogazCurrent cur, ShipState *st, PetscReal floor, ShipContactMemory *mem, ShipEvent *ev,
                                       PetscReal *clearance)
{
  const ShipParticulars *p  = &ship->model.p;
  PetscReal              sp = PetscSinReal(st->psi), cp = PetscCosReal(st->psi), cmin = PETSC_MAX_REAL;

  PetscFunctionBegin;
  ev->type = SHIP_EVENT_NONE;
  for (PetscInt k = 0; k < 3; k++) {
    PetscReal off = (1 - k) * 0.5 * p->L, x = st->x + off * sp, y = st->y + off * cp, wall = -1, depth;
    depth = BogazCurrentDepth(cur, x, y, &st->hint[k]);
    if (mem && mem->valid[k] && depth >= 0) {
      /* the distance to the wall changes by at most the distance moved */
      PetscReal lb = mem->wall[k] - PetscSqrtReal(PetscSqr(x - mem->xy[2 * k]) + PetscSqr(y - mem->xy[2 * k + 1]));
      if (lb - 0.5 * p->B > PetscMax(floor, 0.0)) wall = lb;
    }
    if (wall < 0) {
      wall = BogazCurrentWallDistance(cur, x, y);
      if (mem) {
        mem->valid[k]      = PETSC_TRUE;
        mem->wall[k]       = wall;
        mem->xy[2 * k]     = x;
        mem->xy[2 * k + 1] = y;
      }
      if (depth < 0) wall = -wall;
    }
    cmin = PetscMin(cmin, wall - 0.5 * p->B);
    if (ev->type == SHIP_EVENT_NONE) {
      ShipEventType type = SHIP_EVENT_NONE;
      if (depth < 0 || wall < 0.5 * p->B) type = SHIP_EVENT_RAMMING;
      else if (depth < p->d) type = SHIP_EVENT_GROUNDING;
      if (type != SHIP_EVENT_NONE) {
        ev->type    = type;
        ev->t       = st->t;
        ev->x       = x;
        ev->y       = y;
        ev->point   = k;
        ev->wall_m  = wall;
        ev->depth_m = depth;
      }
    }
  }
  if (clearance) *clearance = cmin;
  PetscFunctionReturn(0);
}

PetscErrorCode ShipCheckContact(Ship ship, BogazCurrent cur, ShipState *st, ShipEvent *ev, PetscReal *clearance)
{
  PetscFunctionBegin;
  PetscCall(ShipCheckContactBounded(ship, cur, st, PETSC_MAX_REAL, NULL, ev, clearance));
  PetscFunctionReturn(0);
}

/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Route-following autopilots registered by name: the reference study's manoeuvre decider with a Newton-solved rudder program, and LOS guidance with
   PID. */
#include "vessel_impl.h"
#include "bogaz_support.h"

#include <math.h>

static PetscFunctionList ShipAutopilotList       = NULL;
static PetscBool         ShipAutopilotRegistered = PETSC_FALSE;

static PetscErrorCode ShipAutopilotFinalizePackage(void)
{
  PetscFunctionBegin;
  PetscCall(PetscFunctionListDestroy(&ShipAutopilotList));
  ShipAutopilotRegistered = PETSC_FALSE;
  PetscFunctionReturn(0);
}

static PetscErrorCode ShipAutopilotRegisterAll(void)
{
  PetscFunctionBegin;
  if (ShipAutopilotRegistered) PetscFunctionReturn(0);
  ShipAutopilotRegistered = PETSC_TRUE;
  PetscCall(PetscFunctionListAdd(&ShipAutopilotList, "study", ShipAutopilotCreate_Study));
  PetscCall(PetscFunctionListAdd(&ShipAutopilotList, "los-pid", ShipAutopilotCreate_LOSPID));
  PetscCall(PetscRegisterFinalize(ShipAutopilotFinalizePackage));
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotRegister(const char name[], ShipAutopilotCreateFn fn)
{
  PetscFunctionBegin;
  PetscCall(ShipAutopilotRegisterAll());
  PetscCall(PetscFunctionListAdd(&ShipAutopilotList, name, fn));
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotCreate(Ship ship, ShipAutopilot *ap)
{
  ShipAutopilot a;

  PetscFunctionBegin;
  PetscCall(ShipAutopilotRegisterAll());
  PetscCall(PetscNew(&a));
  a->ship          = ship;
  a->epsilon       = 1.0;
  a->tau           = 0.0;
  a->lookahead     = 0;
  a->newton_max_it = 20;
  a->seg           = -1;
  /* LOS-PID by default: the autopilot of the risk figures, ten times faster than the study's
     decider, which stays selectable ("study") */
  PetscCall(PetscStrncpy(a->type, "los-pid", sizeof(a->type)));
  *ap = a;
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotSetType(ShipAutopilot ap, const char name[])
{
  ShipAutopilotCreateFn fn;

  PetscFunctionBegin;
  PetscCall(ShipAutopilotRegisterAll());
  PetscCall(PetscFunctionListFind(ShipAutopilotList, name, &fn));
  PetscCheck(fn, PETSC_COMM_SELF, PETSC_ERR_ARG_UNKNOWN_TYPE, "unknown autopilot '%s' (known: study, los-pid)", name);
  PetscCall(PetscStrncpy(ap->type, name, sizeof(ap->type)));
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotGetType(ShipAutopilot ap, const char **name)
{
  PetscFunctionBegin;
  *name = ap->type;
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotSetPilotErrors(ShipAutopilot ap, PetscReal epsilon, PetscReal tau)
{
  PetscFunctionBegin;
  PetscCheck(!PetscIsInfOrNanReal(epsilon) && epsilon > 0 && epsilon <= 2, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "handling error epsilon %g outside (0, 2]", (double)epsilon);
  PetscCheck(!PetscIsInfOrNanReal(tau) && tau >= 0 && tau <= 3600, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "delay tau %g s outside [0, 3600]",
             (double)tau);
  ap->epsilon = epsilon;
  ap->tau     = tau;
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotGetPilotErrors(ShipAutopilot ap, PetscReal *epsilon, PetscReal *tau)
{
  PetscFunctionBegin;
  if (epsilon) *epsilon = ap->epsilon;
  if (tau) *tau = ap->tau;
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotSetRoute(ShipAutopilot ap, ShipRoute route)
{
  PetscFunctionBegin;
  ap->route = route;
  ap->seg   = -1;
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotGetLookAhead(ShipAutopilot ap, PetscReal *dist)
{
  PetscFunctionBegin;
  PetscCheck(ap->lookahead > 0, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONGSTATE, "the automatic look-ahead is known after ShipAutopilotSetUp");
  *dist = ap->lookahead;
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotSetLookAhead(ShipAutopilot ap, PetscReal dist)
{
  PetscFunctionBegin;
  PetscCheck(!PetscIsInfOrNanReal(dist) && dist >= 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "look-ahead %g m must be >= 0 (0: automatic)",
             (double)dist);
  ap->lookahead = dist;
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotSetFromOptions(ShipAutopilot ap)
{
  char      name[64];
  PetscBool flg;
  PetscReal eps = ap->epsilon, tau = ap->tau;

  PetscFunctionBegin;
  PetscCall(ShipAutopilotRegisterAll());
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "Autopilot options", "ShipAutopilot");
  PetscCall(PetscOptionsFList("-ap_type", "Autopilot", "ShipAutopilotSetType", ShipAutopilotList, ap->type, name, sizeof(name), &flg));
  if (flg) PetscCall(ShipAutopilotSetType(ap, name));
  PetscCall(PetscOptionsReal("-ap_epsilon", "Pilot error: perceived current = epsilon x the current, applied rudder = epsilon x planned",
                             "ShipAutopilotSetPilotErrors", eps, &eps, NULL));
  PetscCall(
    PetscOptionsReal("-ap_tau", "Pilot error: delay (s) with which the current is perceived", "ShipAutopilotSetPilotErrors", tau, &tau, NULL));
  PetscCall(PetscOptionsReal("-ap_lookahead", "Look-ahead distance of the destination point (m; 0 automatic)", "ShipAutopilotSetLookAhead",
                             ap->lookahead, &ap->lookahead, NULL));
  PetscCall(
    PetscOptionsInt("-ap_newton_max_it", "Newton iterations of the rudder program", "ShipAutopilot", ap->newton_max_it, &ap->newton_max_it, NULL));
  PetscOptionsEnd();
  PetscCall(ShipAutopilotSetPilotErrors(ap, eps, tau));
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotSetUp(ShipAutopilot ap)
{
  ShipAutopilotCreateFn fn;

  PetscFunctionBegin;
  PetscCheck(ap->ship->setup, PETSC_COMM_SELF, PETSC_ERR_ORDER, "set the ship up before its autopilot");
  PetscCheck(ap->route, PETSC_COMM_SELF, PETSC_ERR_ORDER, "the autopilot needs a route (ShipAutopilotSetRoute)");
  if (ap->ops.destroy) PetscCall((*ap->ops.destroy)(ap));
  PetscCall(PetscMemzero(&ap->ops, sizeof(ap->ops)));
  PetscCall(PetscFunctionListFind(ShipAutopilotList, ap->type, &fn));
  PetscCheck(fn, PETSC_COMM_SELF, PETSC_ERR_ARG_UNKNOWN_TYPE, "unknown autopilot '%s'", ap->type);
  /* six ship lengths, but at least 300 m and at most 800 m: a destination much further than
     that lets a course-unstable hull wander off the route between ship and destination (the
     program is then ill-conditioned), and aims the manoeuvre across whole bends */
  if (ap->lookahead <= 0) ap->lookahead = PetscMin(800.0, PetscMax(6 * ap->ship->model.p.L, 300.0));
  PetscCall(PetscMemzero(&ap->stats, sizeof(ap->stats)));
  ap->nhist = ap->hstart = 0;
  ap->seg                = -1;
  PetscCall((*fn)(ap));
  if (ap->ops.setup) PetscCall((*ap->ops.setup)(ap));
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotDestroy(ShipAutopilot *ap)
{
  PetscFunctionBegin;
  if (!ap || !*ap) PetscFunctionReturn(0);
  if ((*ap)->ops.destroy) PetscCall((*(*ap)->ops.destroy)(*ap));
  PetscCall(PetscFree((*ap)->hist));
  PetscCall(PetscFree(*ap));
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotGetStats(ShipAutopilot ap, ShipAutopilotStats *stats)
{
  PetscFunctionBegin;
  *stats = ap->stats;
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotCommand(ShipAutopilot ap, BogazCurrent cur, PetscReal n, const ShipState *st, PetscReal *cmd)
{
  PetscFunctionBegin;
  PetscCheck(ap->ops.command, PETSC_COMM_SELF, PETSC_ERR_ORDER, "call ShipAutopilotSetUp() first");
  PetscCall((*ap->ops.command)(ap, cur, n, st, cmd));
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------------ perception of the current */
/* The midship current over the ship's draught as it was tau seconds ago (from the history of the samples). */
static PetscErrorCode DelayedCurrent(ShipAutopilot ap, BogazCurrent cur, const ShipState *st, PetscReal uv[2])
{
  PetscReal now[2], tq;
  PetscInt  hint = st->hint[1];

  PetscFunctionBegin;
  (void)BogazCurrentSampleDraught(cur, st->t, st->x, st->y, ap->ship->model.p.d, &hint, now, NULL); /* what the hull feels */
  if (ap->tau <= 0) {
    uv[0] = now[0];
    uv[1] = now[1];
    PetscFunctionReturn(0);
  }
  /* append to the history (entries older than tau plus a margin are dropped) */
  if (!ap->nhist || st->t > ap->hist[3 * (ap->hstart + ap->nhist - 1)]) {
    if (ap->hstart + ap->nhist == ap->hcap) {
      /* compact, then grow if still full */
      PetscInt keep = ap->nhist;
      for (PetscInt i = 0; i < 3 * keep; i++) ap->hist[i] = ap->hist[3 * ap->hstart + i];
      ap->hstart = 0;
      if (keep == ap->hcap) {
        PetscReal *h;
        PetscInt   cap = PetscMax(64, 2 * ap->hcap);
        PetscCall(PetscMalloc1(3 * cap, &h));
        if (keep) PetscCall(PetscArraycpy(h, ap->hist, 3 * keep));
        PetscCall(PetscFree(ap->hist));
        ap->hist = h;
        ap->hcap = cap;
      }
    }
    {
      PetscReal *e = &ap->hist[3 * (ap->hstart + ap->nhist)];
      e[0] = st->t, e[1] = now[0], e[2] = now[1];
      ap->nhist++;
    }
  }
  tq = st->t - ap->tau;
  while (ap->nhist > 2 && ap->hist[3 * (ap->hstart + 1)] <= tq - 1) ap->hstart++, ap->nhist--;
  {
    const PetscReal *h = &ap->hist[3 * ap->hstart];
    PetscInt         k = 0;
    if (tq <= h[0]) {
      uv[0] = h[1];
      uv[1] = h[2];
      PetscFunctionReturn(0);
    }
    while (k + 1 < ap->nhist && h[3 * (k + 1)] <= tq) k++;
    if (k + 1 >= ap->nhist) {
      uv[0] = h[3 * k + 1];
      uv[1] = h[3 * k + 2];
    } else {
      PetscReal w = (tq - h[3 * k]) / (h[3 * k + 3] - h[3 * k]);
      uv[0]       = (1 - w) * h[3 * k + 1] + w * h[3 * k + 4];
      uv[1]       = (1 - w) * h[3 * k + 2] + w * h[3 * k + 5];
    }
  }
  PetscFunctionReturn(0);
}

/* The pilot errors of the reference study (DESIGN 1, "Pilot errors"): with zero pilot error the
   perception of the current and the handling are perfect, otherwise both are wrong. The pilot
   perceives epsilon times the current as it was tau seconds ago, both autopilots plan with that,
   and the helmsman applies epsilon times the rudder order (epsilon 1, tau 0: perfect). */
PetscErrorCode ShipAutopilotPerceivedCurrent_Private(ShipAutopilot ap, BogazCurrent cur, const ShipState *st, PetscReal uv[2])
{
  PetscFunctionBegin;
  PetscCall(DelayedCurrent(ap, cur, st, uv));
  uv[0] *= ap->epsilon;
  uv[1] *= ap->epsilon;
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------------ rudder program (study) */
PetscReal ShipRudderProgram(const PetscReal g[3], PetscReal rate, PetscReal t)
{
  /* the order is gamma1 on [0, T/3), gamma2 on [T/3, T), midships after T; the rudder follows
     at the rate limit starting from midships. Returned: the rudder angle at t. */
  PetscReal T = g[2], d = 0, tt = 0;
  PetscReal order[3] = {g[0], g[1], 0}, tend[3] = {SHIP_PROGRAM_SWITCH * T, T, PETSC_MAX_REAL};
  if (rate <= 0) return t < SHIP_PROGRAM_SWITCH * T ? g[0] : (t < T ? g[1] : 0);
  for (int k = 0; k < 3 && tt < t; k++) {
    PetscReal t1 = PetscMin(t, tend[k]), dt = t1 - tt, need = order[k] - d;
    if (PetscAbsReal(need) <= rate * dt) d = order[k];
    else d += (need > 0 ? 1 : -1) * rate * dt;
    tt = t1;
  }
  return d;
}

/* Simulate the program g from st in a uniform current with RK4 at the step dt; final position
   in the initial-heading frame and heading change. */
static PetscErrorCode ProgramEndpoint(Ship ship, BogazCurrent cur, PetscReal n, const ShipState *st0, const PetscReal g[3], PetscReal dt,
                                      PetscReal out[3])
{
  ShipState st = *st0;
  PetscReal dx, dy, sp = PetscSinReal(st0->psi), cp = PetscCosReal(st0->psi);
  PetscBool outside;

  PetscFunctionBegin;
  PetscCall(ShipAdvanceFixed_Private(ship, cur, n, g[0], st0->t + SHIP_PROGRAM_SWITCH * g[2], dt, &st, &outside));
  PetscCall(ShipAdvanceFixed_Private(ship, cur, n, g[1], st0->t + g[2], dt, &st, &outside));
  dx     = st.x - st0->x;
  dy     = st.y - st0->y;
  out[0] = dx * sp + dy * cp;
  out[1] = dx * cp - dy * sp;
  out[2] = st.psi - st0->psi;
  PetscFunctionReturn(0);
}

/* Steady non-dimensional turning gain K' = r' / delta at 10 deg rudder, from a simulation. */
static PetscErrorCode TurningGain(Ship ship, PetscReal *Kp)
{
  BogazCurrent cur;
  ShipState    st;
  PetscReal    U = PetscMax(ship->model.p.service_speed, 2.0), n;
  PetscBool    out;

  PetscFunctionBegin;
  PetscCall(ShipPropellerForSpeed(ship, U, &n));
  PetscCall(BogazCurrentCreateUniform(PETSC_COMM_SELF, 0, 0, &cur));
  PetscCall(ShipStateInit(ship, cur, 0, 0, 0, 0, U, &st));
  PetscCall(ShipAdvance(ship, cur, n, 10 * BOGAZ_DEG, 20 * ship->model.p.L / U, &st, &out));
  *Kp = st.r * ship->model.p.L / (PetscSqrtReal(st.u * st.u + st.v * st.v) * 10 * BOGAZ_DEG);
  PetscCall(BogazCurrentDestroy(&cur));
  PetscFunctionReturn(0);
}

/* Newton-Raphson on the three constraints. J (row-major 3x3, may be NULL) carries the
   Jacobian between solves: when *jvalid it is used first and updated by Broyden's rule after
   each step, and replaced by finite differences (3 simulations) as soon as a step does not
   reduce the residual by half; a re-plan from a warm start then costs 2 simulations instead
   of 5 or more. */
static PetscErrorCode ProgramSolve(Ship ship, PetscReal n, const ShipState *st, const PetscReal current[2], PetscReal dRx, PetscReal dRy,
                                   PetscReal dphi, PetscReal dt, PetscReal accept, PetscReal g[3], PetscReal Jio[9], PetscBool *jvalid,
                                   PetscBool *converged, PetscInt *its, PetscReal *residual)
{
  BogazCurrent    cur;
  const PetscReal L = ship->model.p.L, gmax = ship->model.p.rudder_max, tol = 1e-2;
  PetscReal       F[3], Fn, U, Tmin, Tmax, Kp, J[3][3];
  PetscInt        it = 0, maxit = 20;
  PetscBool       damped = PETSC_FALSE, have = (Jio && jvalid && *jvalid) ? PETSC_TRUE : PETSC_FALSE, fresh = PETSC_FALSE;

  PetscFunctionBegin;
  PetscCheck(ship->setup, ship->comm, PETSC_ERR_ORDER, "call ShipSetUp() first");
  PetscCall(BogazCurrentCreateUniform(PETSC_COMM_SELF, current[0], current[1], &cur));
  U = PetscMax(PetscSqrtReal(st->u * st->u + st->v * st->v), 0.5); /* speed over ground */
  if (have)
    for (int i = 0; i < 9; i++) J[i / 3][i % 3] = Jio[i];
  /* the program must reach the destination about as fast as the ship sails: no loops */
  Tmin = PetscMax(10.0, 0.6 * PetscSqrtReal(dRx * dRx + dRy * dRy) / U);
  Tmax = 2.0 * PetscMax(PetscSqrtReal(dRx * dRx + dRy * dRy), L) / U;
  if (g[2] <= 0) {
    /* initial guess from a first-order (Nomoto K) model, heading rate k delta with k = K' U / L,
       and small heading changes: with the switch at s T,
         s g1 + (1 - s) g2                 = dphi / (k T)
         (s^2/2 + s (1 - s)) g1 + (1 - s)^2/2 g2 = dRy / (U k T^2) */
    const PetscReal sw = SHIP_PROGRAM_SWITCH, a11 = sw, a12 = 1 - sw, a21 = 0.5 * sw * sw + sw * (1 - sw), a22 = 0.5 * (1 - sw) * (1 - sw);
    PetscReal       k, a, b, T, det;
    if (ship->kturn <= 0) PetscCall(TurningGain(ship, &ship->kturn));
    Kp   = ship->kturn;
    k    = PetscMax(Kp, 0.05) * U / L;
    T    = PetscMin(Tmax, PetscMax(Tmin, PetscSqrtReal(dRx * dRx + dRy * dRy) / U * (1 + 0.1 * PetscAbsReal(dphi))));
    a    = dphi / (k * T);
    b    = dRy / (U * k * T * T);
    det  = a11 * a22 - a12 * a21;
    g[0] = PetscMax(-0.9 * gmax, PetscMin(0.9 * gmax, (a * a22 - a12 * b) / det));
    g[1] = PetscMax(-0.9 * gmax, PetscMin(0.9 * gmax, (a11 * b - a21 * a) / det));
    g[2] = T;
  }
  g[2] = PetscMax(Tmin, PetscMin(Tmax, g[2]));
  {
    PetscReal e[3];
    PetscCall(ProgramEndpoint(ship, cur, n, st, g, dt, e));
    F[0] = (e[0] - dRx) / L, F[1] = (e[1] - dRy) / L, F[2] = e[2] - dphi;
    Fn = PetscSqrtReal(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]);
  }
  while (Fn > tol && it < maxit && !(it == 0 && Fn <= accept)) {
    PetscReal h[3] = {0.5 * BOGAZ_DEG, 0.5 * BOGAZ_DEG, 1.0}, dg[3], det, lam = 1, Fold = Fn, Fprev[3] = {F[0], F[1], F[2]},
              gprev[3] = {g[0], g[1], g[2]};
    PetscBool ok       = PETSC_FALSE;
    it++;
    if (!have) {
      for (int j = 0; j < 3; j++) {
        PetscReal gp[3] = {g[0], g[1], g[2]}, e[3];
        gp[j] += (j < 2 && gp[j] + h[j] > gmax) ? -h[j] : h[j];
        PetscCall(ProgramEndpoint(ship, cur, n, st, gp, dt, e));
        {
          PetscReal Fp[3] = {(e[0] - dRx) / L, (e[1] - dRy) / L, e[2] - dphi}, hh = gp[j] - g[j];
          for (int i = 0; i < 3; i++) J[i][j] = (Fp[i] - F[i]) / hh;
        }
      }
      have  = PETSC_TRUE;
      fresh = PETSC_TRUE;
    }
    /* Cramer's rule for the 3x3 Newton step */
    det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) - J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
          J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
    if (!(PetscAbsReal(det) > 1e-14)) {
      if (fresh) break;
      have = PETSC_FALSE;
      continue;
    }
    for (int j = 0; j < 3; j++) {
      PetscReal M[3][3];
      for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) M[r][c] = c == j ? -F[r] : J[r][c];
      dg[j] = (M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
               M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0])) /
              det;
    }
    /* damped step: halve until the residual norm decreases (at most 9 times; twice with a
       Jacobian carried over, which is refreshed instead), within the bounds */
    for (int k = 0; k < (fresh ? 10 : 2); k++, lam *= 0.5) {
      PetscReal gt[3], e[3], Ft[3], Ftn;
      gt[0] = PetscMax(-gmax, PetscMin(gmax, g[0] + lam * dg[0]));
      gt[1] = PetscMax(-gmax, PetscMin(gmax, g[1] + lam * dg[1]));
      gt[2] = PetscMax(Tmin, PetscMin(Tmax, g[2] + lam * dg[2]));
      PetscCall(ProgramEndpoint(ship, cur, n, st, gt, dt, e));
      Ft[0] = (e[0] - dRx) / L, Ft[1] = (e[1] - dRy) / L, Ft[2] = e[2] - dphi;
      Ftn = PetscSqrtReal(Ft[0] * Ft[0] + Ft[1] * Ft[1] + Ft[2] * Ft[2]);
      if (Ftn < Fn) {
        if (k > 0) damped = PETSC_TRUE;
        PetscCall(PetscArraycpy(g, gt, 3));
        PetscCall(PetscArraycpy(F, Ft, 3));
        Fn = Ftn;
        ok = PETSC_TRUE;
        break;
      }
    }
    if (!ok) {
      if (fresh) break;
      have = PETSC_FALSE; /* a stale Jacobian: refresh it and try again */
      continue;
    }
    {
      /* Broyden's update J += (dF - J s) s^T / (s^T s) with the step s actually taken */
      PetscReal sv[3] = {g[0] - gprev[0], g[1] - gprev[1], g[2] - gprev[2]}, w[3] = {1 / BOGAZ_DEG, 1 / BOGAZ_DEG, 1 / L}, ss = 0;
      for (int j = 0; j < 3; j++) ss += PetscSqr(sv[j] * w[j]);
      if (ss > 0)
        for (int i = 0; i < 3; i++) {
          PetscReal r = F[i] - Fprev[i];
          for (int j = 0; j < 3; j++) r -= J[i][j] * sv[j];
          for (int j = 0; j < 3; j++) J[i][j] += r * sv[j] * w[j] * w[j] / ss;
        }
    }
    /* a step on a fresh Jacobian that gains less than a fifth while the program presses against
       the rudder limit or the bounds of T will not converge: stop now (a failed solve otherwise
       runs to maxit, 4-5 simulations per iteration, and was most of the decider's cost) */
    if (fresh && it >= 3 && Fn > 0.8 * Fold && (PetscAbsReal(g[0]) >= gmax || PetscAbsReal(g[1]) >= gmax || g[2] <= Tmin || g[2] >= Tmax)) break;
    if (Fn > 0.5 * Fold) have = PETSC_FALSE; /* slow progress: fresh differences next time */
    fresh = PETSC_FALSE;
  }
  PetscCall(BogazCurrentDestroy(&cur));
  if (Jio && jvalid) {
    *jvalid = have;
    if (have)
      for (int i = 0; i < 9; i++) Jio[i] = J[i / 3][i % 3];
  }
  *converged = (Fn <= tol || (it == 0 && Fn <= accept)) ? PETSC_TRUE : PETSC_FALSE;
  if (its) *its = it;
  if (residual) *residual = Fn;
  if (damped && its) *its = -it; /* a negative count tells the caller that steps were damped */
  PetscFunctionReturn(0);
}

PetscErrorCode ShipRudderProgramSolve(Ship ship, PetscReal n, const ShipState *st, const PetscReal current[2], PetscReal dRx, PetscReal dRy,
                                      PetscReal dphi, PetscReal g[3], PetscBool *converged, PetscInt *its, PetscReal *residual)
{
  PetscFunctionBegin;
  /* the look-ahead simulations run RK4 at the ship's own step, also with the adaptive
     integrator, so that sailing the program reproduces what Newton solved for */
  PetscCall(ProgramSolve(ship, n, st, current, dRx, dRy, dphi, ship->dt_used, 0, g, NULL, NULL, converged, its, residual));
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------------ LOS guidance + PID heading control */
typedef struct {
  PetscReal integral, t_last, delta_los, lead;
  PetscReal kp, td, ti; /* gain (rad/rad), derivative time (in L/U), integral time (s; 0: no integral) */
  PetscBool started;
} LOSData;

static PetscErrorCode LOSDataInit(ShipAutopilot ap, LOSData *d)
{
  PetscReal delta = 3, lead = 1;

  PetscFunctionBegin;
  d->kp = 2.0, d->td = 1.0, d->ti = 0;
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "Line-of-sight PID heading control", "ShipAutopilot");
  PetscCall(PetscOptionsReal("-ap_los_delta", "LOS look-ahead distance (in ship lengths)", "ShipAutopilot", delta, &delta, NULL));
  PetscCall(PetscOptionsReal("-ap_los_lead", "Lead of the route direction and turn rate ahead of the ship (in ship lengths)", "ShipAutopilot", lead,
                             &lead, NULL));
  PetscCall(PetscOptionsReal("-ap_los_kp", "Proportional gain (rad rudder per rad course error)", "ShipAutopilot", d->kp, &d->kp, NULL));
  PetscCall(PetscOptionsReal("-ap_los_td", "Derivative time (in L/U)", "ShipAutopilot", d->td, &d->td, NULL));
  PetscCall(PetscOptionsReal("-ap_los_ti", "Integral time of the cross-track error (s; 0: none, the pilot keeps his misjudged current)",
                             "ShipAutopilot", d->ti, &d->ti, NULL));
  PetscOptionsEnd();
  PetscCheck(!PetscIsInfOrNanReal(d->ti) && d->ti >= 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "-ap_los_ti %g s must be >= 0 (0: no integral)",
             (double)d->ti);
  d->delta_los = PetscMax(delta * ap->ship->model.p.L, 300.0);
  d->lead      = lead * ap->ship->model.p.L;
  PetscFunctionReturn(0);
}

/* Heading the pilot wants on the route at heading hd: the route direction plus the crab angle
   that holds the course over ground along it in the perceived current cp, for the speed
   through the water Uw. */
static inline PetscReal CrabbedHeading(PetscReal hd, const PetscReal cp[2], PetscReal Uw)
{
  PetscReal cperp = cp[0] * PetscCosReal(hd) - cp[1] * PetscSinReal(hd); /* starboard component of the current */
  return hd - PetscAsinReal(PetscMax(-0.5, PetscMin(0.5, cperp / Uw)));
}

/* Speed through the water (m/s, at least 0.5) in the perceived current cp. */
static inline PetscReal PerceivedSpeedThroughWater(const ShipState *st, const PetscReal cp[2])
{
  PetscReal sp = PetscSinReal(st->psi), cq = PetscCosReal(st->psi);
  return PetscMax(PetscSqrtReal(PetscSqr(st->u - cp[0] * sp - cp[1] * cq) + PetscSqr(st->v - cp[0] * cq + cp[1] * sp)), 0.5);
}

/* Line-of-sight guidance with the current as the pilot perceives it (cp: epsilon times the
   current of tau seconds ago): heading order = the route direction a lead ahead, plus the crab
   angle that holds the course over ground along it in the perceived current, minus atan of the
   cross-track error over the look-ahead. PD on the heading error against the turn rate the
   route asks for, so that the derivative does not resist a bend. The helmsman applies epsilon
   times the order.
   No integral of the cross-track error by default (-ap_los_ti 0): a pilot working from visual
   fixes corrects the cross-track error he sees, in proportion, but keeps his misjudgement of
   the current, so a pilot who perceives epsilon c in a cross current c settles where
   atan(e / Delta) balances the heading error asin(c / U) - asin(epsilon c / U). An integral
   would learn the true current from the track (with 300 s it removed that offset within a few
   integral times, and no misjudged current left a lasting offset). Nothing else is left for it:
   the hull is port-starboard symmetric (no neutral rudder: midships holds a straight course in
   calm water, test_perception), and the perfect pilot perceives the current exactly; without
   it the perfect pilot's lane margins in test_transit grew (200 m southbound, analytic field
   2 -> 26 m, swe-solve field 18 -> 36 m), the integral having wound up in the bends. */
/* The heading the LOS guidance orders, for the route direction chi_p a lead ahead, the perceived
   current cp, the speed through the water Uw and the cross-track error e. */
static inline PetscReal LOSHeading(const LOSData *d, PetscReal chi_p, const PetscReal cp[2], PetscReal Uw, PetscReal e)
{
  return CrabbedHeading(chi_p, cp, Uw) - PetscAtanReal(e / d->delta_los + d->integral);
}

static PetscErrorCode LOSRudder(ShipAutopilot ap, LOSData *d, const ShipState *st, const PetscReal cp[2], PetscReal *cmd)
{
  Ship      ship = ap->ship;
  PetscReal s, e, chi_p, chi_a, chi_b, psi_d, err, L = ship->model.p.L, U, Uw, dt, r_d, len, ds = PetscMax(0.5 * L, 25.0);

  PetscFunctionBegin;
  PetscCall(ShipRouteGetLength(ap->route, &len));
  ShipRouteProject(ap->route, st->x, st->y, &ap->seg, &s, &e);
  ShipRoutePoint(ap->route, s + d->lead, NULL, &chi_p);
  ShipRoutePoint(ap->route, PetscMin(s + d->lead, len - ds) - ds, NULL, &chi_a);
  ShipRoutePoint(ap->route, PetscMin(s + d->lead, len - ds) + ds, NULL, &chi_b);
  dt         = d->started ? st->t - d->t_last : 0;
  d->started = PETSC_TRUE;
  d->t_last  = st->t;
  if (d->ti > 0) d->integral = PetscMax(-0.3, PetscMin(0.3, d->integral + dt * e / (d->delta_los * d->ti)));
  U     = PetscMax(PetscSqrtReal(st->u * st->u + st->v * st->v), 0.5);
  Uw    = PerceivedSpeedThroughWater(st, cp);
  psi_d = LOSHeading(d, chi_p, cp, Uw, e);
  r_d   = ShipWrapAngle(chi_b - chi_a) / (2 * ds) * U; /* route curvature times the speed over ground */
  err   = ShipWrapAngle(psi_d - st->psi);
  *cmd  = ap->epsilon * d->kp * (err - d->td * L / U * (st->r - r_d));
  *cmd  = PetscMax(-ship->model.p.rudder_max, PetscMin(ship->model.p.rudder_max, *cmd));
  PetscFunctionReturn(0);
}

static PetscErrorCode LOSCommand(ShipAutopilot ap, BogazCurrent cur, PetscReal n, const ShipState *st, PetscReal *cmd)
{
  PetscReal cp[2];

  PetscFunctionBegin;
  (void)n;
  PetscCall(ShipAutopilotPerceivedCurrent_Private(ap, cur, st, cp));
  PetscCall(LOSRudder(ap, (LOSData *)ap->data, st, cp, cmd));
  PetscFunctionReturn(0);
}

static PetscErrorCode LOSDestroy(ShipAutopilot ap)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(ap->data));
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotCreate_LOSPID(ShipAutopilot ap)
{
  LOSData *d;

  PetscFunctionBegin;
  PetscCall(PetscNew(&d));
  PetscCall(LOSDataInit(ap, d));
  ap->data        = d;
  ap->ops.command = LOSCommand;
  ap->ops.destroy = LOSDestroy;
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------------ the study's manoeuvre decider */
typedef struct {
  PetscInt  mode; /* 0 cruise, 1 manoeuvre, 2 fallback */
  PetscReal t0, g[3], t_next, t_fallback_end, t_replan;
  PetscReal psi_hold; /* heading steadied between manoeuvres, rad */
  PetscBool have_hold;
  PetscReal pdest[2], hdest;      /* destination point of the manoeuvre under way and the route heading there */
  PetscReal replan;               /* re-planning interval during a manoeuvre, s (0: never) */
  PetscReal replan_max, interval; /* longest re-planning interval, and the one in use, s */
  PetscReal accept;               /* a re-plan keeps the program under way while it misses by at most this (residual norm) */
  PetscReal J[9];                 /* Jacobian of the last solve, carried to the next (Broyden) */
  PetscBool jvalid;
  PetscReal turn_max;         /* largest route heading change between the ship and its destination, rad */
  PetscInt  ncand;            /* further candidate destinations tried when a program fails */
  PetscReal dcand;            /* their spacing along the route, m */
  PetscReal sdest, keep_dest; /* route arc length of the destination; re-plans keep it while this many L ahead (0: never) */
  LOSData   los;
} StudyData;

/* First crossing of the heading line from (x, y) along psi with the route between arc lengths
   s0 and s1; returns the distance along the heading line (or -1) and the arc length there. */
static PetscReal HeadingLineHit(ShipRoute R, PetscReal x, PetscReal y, PetscReal psi, PetscReal s0, PetscReal s1, PetscReal *shit)
{
  PetscReal dx = PetscSinReal(psi), dy = PetscCosReal(psi);
  for (PetscInt i = 0; i + 1 < R->n; i++) {
    const PetscReal *a = &R->xy[2 * i], *b = &R->xy[2 * i + 2];
    PetscReal        ex, ey, den, t, w;
    if (R->cum[i + 1] < s0 || R->cum[i] > s1) continue;
    ex  = b[0] - a[0];
    ey  = b[1] - a[1];
    den = dx * ey - dy * ex;
    if (PetscAbsReal(den) < 1e-12) continue;
    t = ((a[0] - x) * ey - (a[1] - y) * ex) / den;
    w = ((a[0] - x) * dy - (a[1] - y) * dx) / den;
    if (t > 0 && w >= 0 && w <= 1) {
      PetscReal s = R->cum[i] + w * (R->cum[i + 1] - R->cum[i]);
      if (s < s0) continue;
      *shit = s;
      return t;
    }
  }
  return -1;
}

/* Destination distance along the route from arc length s: the set look-ahead, shortened while
   the route turns by more than turn_max between s and the destination (a manoeuvre aimed
   across a whole bend cuts its corner by about (D/2) tan(theta/4)), never below Dmin. */
static PetscReal DestinationDistance(ShipAutopilot ap, StudyData *D, PetscReal s, PetscReal len)
{
  const PetscReal L = ap->ship->model.p.L, Dmin = PetscMin(ap->lookahead, PetscMax(2 * L, 200.0));
  PetscReal       h0, dist                      = ap->lookahead;

  ShipRoutePoint(ap->route, s, NULL, &h0);
  for (PetscReal d = 25; d <= ap->lookahead; d += 25) {
    PetscReal h;
    if (s + d >= len) break;
    ShipRoutePoint(ap->route, s + d, NULL, &h);
    if (PetscAbsReal(ShipWrapAngle(h - h0)) > D->turn_max) {
      dist = PetscMax(Dmin, d - 25);
      break;
    }
  }
  return PetscMin(dist, len - s);
}

/* Solve the program from st towards the stored destination; warm start in g. keep: g is the
   program under way, which is kept as it is while it misses the destination by at most
   D->accept (a pilot does not correct a plan that still serves). */
static PetscErrorCode StudySolve(ShipAutopilot ap, StudyData *D, PetscReal n, const ShipState *st, const PetscReal cp[2], PetscBool keep,
                                 PetscReal g[3], PetscReal *dphi, PetscBool *conv, PetscReal *res, PetscBool *held)
{
  Ship      ship = ap->ship;
  PetscReal dx = D->pdest[0] - st->x, dy = D->pdest[1] - st->y, sp = PetscSinReal(st->psi), cq = PetscCosReal(st->psi);
  PetscReal dRx = dx * sp + dy * cq, dRy = dx * cq - dy * sp, Uw;
  PetscInt  its;

  PetscFunctionBegin;
  Uw    = PetscMax(PetscSqrtReal(PetscSqr(st->u - cp[0] * sp - cp[1] * cq) + PetscSqr(st->v - cp[0] * cq + cp[1] * sp)), 0.5);
  *dphi = ShipWrapAngle(CrabbedHeading(D->hdest, cp, Uw) - st->psi);
  /* a program that is re-planned within seconds is simulated at 0.2 L/U, at most 4 s: RK4 there
     moves a 35 deg turn's indices by 0.1 %, 1 m in 800 m, well inside the 1 % of L to which
     Newton meets the constraints */
  PetscCall(ProgramSolve(ship, n, st, cp, dRx, dRy, *dphi, D->replan > 0 ? PetscMax(ship->dt_used, PetscMin(4.0, 0.2 * ship->t_LU)) : ship->dt_used,
                         keep ? D->accept : 0, g, D->J, &D->jvalid, conv, &its, res));
  if (its < 0) {
    ap->stats.newton_damped++;
    its = -its;
  }
  ap->stats.newton_iterations += its;
  *held = (keep && *conv && its == 0) ? PETSC_TRUE : PETSC_FALSE;
  if (*held) ap->stats.kept++;
  PetscCall(PetscInfo(NULL, "t = %.1f s: program to (%.0f, %.0f) m, %.1f deg: gamma %.1f, %.1f deg, T %.1f s, %s in %d its, residual %.3g\n",
                      (double)st->t, (double)dRx, (double)dRy, (double)(*dphi / BOGAZ_DEG), (double)(g[0] / BOGAZ_DEG), (double)(g[1] / BOGAZ_DEG),
                      (double)g[2], *conv ? "converged" : "FAILED", (int)its, (double)*res));
  PetscFunctionReturn(0);
}

static PetscErrorCode StudyCommand(ShipAutopilot ap, BogazCurrent cur, PetscReal n, const ShipState *st, PetscReal *cmd)
{
  StudyData      *D    = (StudyData *)ap->data;
  Ship            ship = ap->ship;
  const PetscReal L = ship->model.p.L, B = ship->model.p.B, ebig = PetscMax(0.5 * B, 10.0);
  PetscReal       cp[2], s, e, len, dist, sd, pd[2], hd, shit, dSI, dIP = 0, pi[2], Uw, herr, sp = PetscSinReal(st->psi), cq = PetscCosReal(st->psi);
  PetscBool       trigger = PETSC_FALSE, replan = PETSC_FALSE;

  PetscFunctionBegin;
  PetscCall(ShipAutopilotPerceivedCurrent_Private(ap, cur, st, cp));
  Uw = PetscMax(PetscSqrtReal(PetscSqr(st->u - cp[0] * sp - cp[1] * cq) + PetscSqr(st->v - cp[0] * cq + cp[1] * sp)), 0.5);
  if (D->mode == 1) {
    PetscReal tt = st->t - D->t0;
    /* re-planning (receding horizon): every replan seconds the pilot runs the decider again from
       where the ship really is, with the current as perceived now, and solves the program for the
       destination the look-ahead gives now; the first part of each program is sailed */
    if (D->replan > 0 && tt < D->g[2] && st->t >= D->t_replan) replan = PETSC_TRUE;
    if (!replan) {
      if (tt < D->g[2]) {
        *cmd = ap->epsilon * (tt < SHIP_PROGRAM_SWITCH * D->g[2] ? D->g[0] : D->g[1]);
        PetscFunctionReturn(0);
      }
      D->mode = 0;
    }
  }
  if (!D->have_hold) {
    D->psi_hold  = st->psi;
    D->have_hold = PETSC_TRUE;
  }
  if (D->mode == 2) {
    if (st->t < D->t_fallback_end) {
      PetscCall(LOSRudder(ap, &D->los, st, cp, cmd));
      PetscFunctionReturn(0);
    }
    D->mode     = 0;
    D->psi_hold = st->psi;
  }
  if (!replan) {
    /* between manoeuvres the helmsman steadies the ship on the heading the last manoeuvre
       reached (a course-unstable hull would otherwise wander with the rudder amidships) */
    PetscReal U = PetscMax(PetscSqrtReal(st->u * st->u + st->v * st->v), 0.5);
    *cmd        = ap->epsilon * D->los.kp * (ShipWrapAngle(D->psi_hold - st->psi) - D->los.td * L / U * st->r);
    *cmd        = PetscMax(-ship->model.p.rudder_max, PetscMin(ship->model.p.rudder_max, *cmd));
    if (st->t < D->t_next) PetscFunctionReturn(0);
  }
  D->t_next = st->t + 2.0; /* decision interval, s */

  PetscCall(ShipRouteGetLength(ap->route, &len));
  ShipRouteProject(ap->route, st->x, st->y, &ap->seg, &s, &e);
  dist = DestinationDistance(ap, D, s, len);
  sd   = s + dist;
  ShipRoutePoint(ap->route, sd, pd, &hd);
  herr = ShipWrapAngle(CrabbedHeading(hd, cp, Uw) - st->psi);
  if (replan) {
    /* the manoeuvre is over once the ship is on the mid-line and on the wanted heading */
    if (PetscAbsReal(e) <= 0.5 * ebig && PetscAbsReal(herr) <= 2 * BOGAZ_DEG) {
      D->mode     = 0;
      D->psi_hold = st->psi + herr;
      *cmd        = 0;
      PetscFunctionReturn(0);
    }
    trigger = PETSC_TRUE;
  } else {
    /* isosceles-triangle test: a circular arc tangent to the heading line at the ship and to the
       route at the destination exists when |SI| = |IP|; the manoeuvre starts once |SI| <= |IP| */
    dSI = HeadingLineHit(ap->route, st->x, st->y, st->psi, s, sd, &shit);
    if (dSI > 0) {
      ShipRoutePoint(ap->route, shit, pi, NULL);
      dIP = PetscSqrtReal(PetscSqr(pd[0] - pi[0]) + PetscSqr(pd[1] - pi[1]));
      if (dSI <= dIP && PetscAbsReal(herr) > 2 * BOGAZ_DEG) trigger = PETSC_TRUE;
    }
    /* corrections on straight legs: off the mid-line or off the wanted heading */
    if (PetscAbsReal(e) > ebig || PetscAbsReal(herr) > 4 * BOGAZ_DEG) trigger = PETSC_TRUE;
  }
  if (len - s < 0.5 * PetscMin(ap->lookahead, PetscMax(2 * L, 200.0))) {
    /* end of the route: finish the program under way, then hold course */
    D->t_replan = PETSC_MAX_REAL;
    trigger     = PETSC_FALSE;
  }
  if (!trigger) {
    if (replan) *cmd = ap->epsilon * (st->t - D->t0 < SHIP_PROGRAM_SWITCH * D->g[2] ? D->g[0] : D->g[1]);
    PetscFunctionReturn(0);
  }
  {
    PetscReal g[3] = {0, 0, 0}, res, dphi;
    PetscBool conv, held = PETSC_FALSE;
    /* a re-plan keeps the destination of the manoeuvre under way while it is still at least
       keep_dest ahead (a destination that recedes with the ship lets every re-plan put the
       effort into the part of the program that is never sailed) */
    const PetscBool kept = (replan && D->keep_dest > 0 && D->sdest - s >= D->keep_dest * L) ? PETSC_TRUE : PETSC_FALSE;
    if (!kept) {
      D->pdest[0] = pd[0];
      D->pdest[1] = pd[1];
      D->hdest    = hd;
      D->sdest    = sd;
    } else sd = D->sdest;
    if (kept) {
      /* warm start: the program under way with its remaining duration. A re-plan towards a new
         destination starts from the built-in guess instead: the program under way, sailed again
         from here, turns the ship a second time: its residual was 1.9 against the guess's 0.25
         (medians over the Bosphorus transits of bench_vessel) */
      PetscCall(PetscArraycpy(g, D->g, 3));
      if (D->g[2] - (st->t - D->t0) > 10.0) g[2] = D->g[2] - (st->t - D->t0);
    }
    PetscCall(StudySolve(ap, D, n, st, cp, kept, g, &dphi, &conv, &res, &held));
    /* no program reaches this destination (in a bend, a large heading change over a short
       distance asks for more than the rudder gives): the pilot picks the next candidate
       destination points further along the route before giving up */
    for (PetscInt k = 1; !conv && k <= D->ncand && sd + k * D->dcand < len; k++) {
      ShipRoutePoint(ap->route, sd + k * D->dcand, D->pdest, &D->hdest);
      D->sdest = sd + k * D->dcand;
      g[0] = g[1] = g[2] = 0;
      D->jvalid          = PETSC_FALSE;
      PetscCall(StudySolve(ap, D, n, st, cp, PETSC_FALSE, g, &dphi, &conv, &res, &held));
      ap->stats.retargets++;
    }
    if (replan) ap->stats.replans++;
    else ap->stats.manoeuvres++;
    if (conv) {
      D->mode = 1;
      D->t0   = st->t;
      /* a program that still serves is checked again after twice the interval, up to
         replan_max; any correction brings the interval back to replan */
      D->interval = held ? PetscMin(2 * D->interval, D->replan_max) : D->replan;
      D->t_replan = st->t + D->interval;
      D->psi_hold = st->psi + dphi;
      PetscCall(PetscArraycpy(D->g, g, 3));
      ap->stats.max_residual = PetscMax(ap->stats.max_residual, res);
      *cmd                   = ap->epsilon * g[0];
    } else {
      /* fallback: the conventional controller for half a look-ahead (a program that no longer
         reaches its destination is not sailed on) */
      ap->stats.fallbacks++;
      D->mode           = 2;
      D->t_fallback_end = st->t + PetscMax(30.0, 0.5 * dist / Uw);
      PetscCall(PetscInfo(NULL, "t = %g s: rudder program did not converge (residual %g), conventional controller\n", (double)st->t, (double)res));
      PetscCall(LOSRudder(ap, &D->los, st, cp, cmd));
    }
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode StudyDestroy(ShipAutopilot ap)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(ap->data));
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotCreate_Study(ShipAutopilot ap)
{
  StudyData *D;

  PetscFunctionBegin;
  PetscCall(PetscNew(&D));
  PetscCall(LOSDataInit(ap, &D->los));
  D->replan     = 10;
  D->turn_max   = 20;
  D->ncand      = 6;
  D->keep_dest  = 2;
  D->dcand      = 0.5;
  D->accept     = 0.03;
  D->replan_max = 20;
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "The study's manoeuvre decider", "ShipAutopilot");
  PetscCall(
    PetscOptionsReal("-ap_replan", "Re-planning interval of a manoeuvre under way (s; 0: never)", "ShipAutopilot", D->replan, &D->replan, NULL));
  PetscCall(PetscOptionsReal("-ap_replan_max", "Longest re-planning interval, reached by doubling while the program under way still serves (s)",
                             "ShipAutopilot", D->replan_max, &D->replan_max, NULL));
  PetscCall(PetscOptionsReal("-ap_replan_accept",
                             "A re-plan keeps the program under way while its predicted miss is at most this (fraction of L, rad)", "ShipAutopilot",
                             D->accept, &D->accept, NULL));
  PetscCall(PetscOptionsInt("-ap_candidates", "Further destination candidates tried when no program reaches the first", "ShipAutopilot", D->ncand,
                            &D->ncand, NULL));
  PetscCall(PetscOptionsReal("-ap_candidate_step", "Spacing of the candidates along the route (in ship lengths)", "ShipAutopilot", D->dcand,
                             &D->dcand, NULL));
  PetscCall(PetscOptionsReal("-ap_keep_dest", "Re-plans keep the destination while it is this many ship lengths ahead (0: recede)", "ShipAutopilot",
                             D->keep_dest, &D->keep_dest, NULL));
  PetscCall(PetscOptionsReal("-ap_turn_max", "Largest route heading change between ship and destination (deg)", "ShipAutopilot", D->turn_max,
                             &D->turn_max, NULL));
  PetscOptionsEnd();
  PetscCheck(!PetscIsInfOrNanReal(D->accept) && D->accept >= 0 && D->accept < 1, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "-ap_replan_accept %g must lie in [0, 1)", (double)D->accept);
  PetscCheck(!PetscIsInfOrNanReal(D->replan_max) && !PetscIsInfOrNanReal(D->replan) && D->replan >= 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "-ap_replan %g and -ap_replan_max %g must be finite and >= 0", (double)D->replan, (double)D->replan_max);
  D->replan_max = PetscMax(D->replan_max, D->replan);
  D->interval   = D->replan;
  D->turn_max *= BOGAZ_DEG;
  D->dcand *= ap->ship->model.p.L;
  ap->data        = D;
  ap->ops.command = StudyCommand;
  ap->ops.destroy = StudyDestroy;
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------------ for failure runs */
/* The LOS data of an autopilot of either built-in type (the study's decider keeps one for its
   fallback and heading hold). */
static PetscErrorCode GetLOSData(ShipAutopilot ap, LOSData **d)
{
  PetscFunctionBegin;
  PetscCheck(ap->ops.command, PETSC_COMM_SELF, PETSC_ERR_ORDER, "call ShipAutopilotSetUp() first");
  if (ap->ops.command == LOSCommand) *d = (LOSData *)ap->data;
  else if (ap->ops.command == StudyCommand) *d = &((StudyData *)ap->data)->los;
  else SETERRQ(PETSC_COMM_SELF, PETSC_ERR_SUP, "autopilot '%s' has no line-of-sight heading loop (los-pid and study have)", ap->type);
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotDesiredHeading_Private(ShipAutopilot ap, BogazCurrent cur, const ShipState *st, PetscReal *psi_d)
{
  LOSData  *d;
  PetscReal cp[2], s, e, chi_p;

  PetscFunctionBegin;
  PetscCall(GetLOSData(ap, &d));
  PetscCall(ShipAutopilotPerceivedCurrent_Private(ap, cur, st, cp));
  ShipRouteProject(ap->route, st->x, st->y, &ap->seg, &s, &e);
  ShipRoutePoint(ap->route, s + d->lead, NULL, &chi_p);
  *psi_d = LOSHeading(d, chi_p, cp, PerceivedSpeedThroughWater(st, cp), e);
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotHoldHeading_Private(ShipAutopilot ap, const ShipState *st, PetscReal psi_hold, PetscReal *cmd)
{
  LOSData        *d;
  const PetscReal L = ap->ship->model.p.L, dmax = ap->ship->model.p.rudder_max, U = PetscMax(PetscSqrtReal(st->u * st->u + st->v * st->v), 0.5);

  PetscFunctionBegin;
  PetscCall(GetLOSData(ap, &d));
  /* the heading loop of LOS-PID, and of the decider between manoeuvres, on a fixed heading */
  *cmd = ap->epsilon * d->kp * (ShipWrapAngle(psi_hold - st->psi) - d->td * L / U * st->r);
  *cmd = PetscMax(-dmax, PetscMin(dmax, *cmd));
  PetscFunctionReturn(0);
}

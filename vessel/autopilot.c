/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Route-following autopilots registered by name: the reference study's manoeuvre decider with a Newton-solved rudder program, and LOS guidance with PID. */
#include "vessel_impl.h"

#include <math.h>

#define DEG (PETSC_PI / 180)

/* The rudder program switches from gamma1 to the counter-rudder gamma2 at this fraction of T. */
#ifndef SHIP_PROGRAM_SWITCH
#define SHIP_PROGRAM_SWITCH 0.5
#endif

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
  PetscCall(PetscStrncpy(a->type, "study", sizeof(a->type)));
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
  PetscCheck(!PetscIsInfOrNanReal(epsilon) && epsilon > 0 && epsilon <= 2, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "handling error epsilon %g outside (0, 2]", (double)epsilon);
  PetscCheck(!PetscIsInfOrNanReal(tau) && tau >= 0 && tau <= 3600, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "delay tau %g s outside [0, 3600]", (double)tau);
  ap->epsilon = epsilon;
  ap->tau     = tau;
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotSetRoute(ShipAutopilot ap, ShipRoute route)
{
  PetscFunctionBegin;
  ap->route = route;
  ap->seg   = -1;
  PetscFunctionReturn(0);
}

PetscErrorCode ShipAutopilotSetLookAhead(ShipAutopilot ap, PetscReal dist)
{
  PetscFunctionBegin;
  PetscCheck(!PetscIsInfOrNanReal(dist) && dist >= 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "look-ahead %g m must be >= 0 (0: automatic)", (double)dist);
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
  PetscCall(PetscOptionsReal("-ap_epsilon", "Handling error: applied rudder = epsilon x planned", "ShipAutopilotSetPilotErrors", eps, &eps, NULL));
  PetscCall(PetscOptionsReal("-ap_tau", "Delay (s) with which the current is perceived", "ShipAutopilotSetPilotErrors", tau, &tau, NULL));
  PetscCall(PetscOptionsReal("-ap_lookahead", "Look-ahead distance of the destination point (m; 0 automatic)", "ShipAutopilotSetLookAhead", ap->lookahead, &ap->lookahead, NULL));
  PetscCall(PetscOptionsInt("-ap_newton_max_it", "Newton iterations of the rudder program", "ShipAutopilot", ap->newton_max_it, &ap->newton_max_it, NULL));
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
  if (ap->lookahead <= 0) ap->lookahead = PetscMax(6 * ap->ship->model.p.L, 800.0);
  PetscCall(PetscMemzero(&ap->stats, sizeof(ap->stats)));
  ap->nhist = ap->hstart = 0;
  ap->seg   = -1;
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

/* ------------------------------------------------------------------ perception delay */
PetscErrorCode ShipAutopilotPerceivedCurrent_Private(ShipAutopilot ap, BogazCurrent cur, const ShipState *st, PetscReal uv[2])
{
  PetscReal now[2], tq;
  PetscInt  hint = st->hint[1];

  PetscFunctionBegin;
  (void)BogazCurrentSample(cur, st->t, st->x, st->y, &hint, now, NULL);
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

/* ------------------------------------------------------------------ rudder program (study) */
PetscReal ShipRudderProgram(const PetscReal g[3], PetscReal rate, PetscReal t)
{
  /* the order is gamma1 on [0, T/2), gamma2 on [T/2, T), midships after T; the rudder follows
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

/* Simulate the program g from st in a uniform current; final position in the initial-heading
   frame and heading change. */
static PetscErrorCode ProgramEndpoint(Ship ship, BogazCurrent cur, PetscReal n, const ShipState *st0, const PetscReal g[3], PetscReal out[3])
{
  ShipState st = *st0;
  PetscReal dx, dy, sp = PetscSinReal(st0->psi), cp = PetscCosReal(st0->psi);
  PetscBool outside;

  PetscFunctionBegin;
  PetscCall(ShipAdvance(ship, cur, n, g[0], st0->t + SHIP_PROGRAM_SWITCH * g[2], &st, &outside));
  PetscCall(ShipAdvance(ship, cur, n, g[1], st0->t + g[2], &st, &outside));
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
  PetscCall(ShipAdvance(ship, cur, n, 10 * DEG, 20 * ship->model.p.L / U, &st, &out));
  *Kp = st.r * ship->model.p.L / (PetscSqrtReal(st.u * st.u + st.v * st.v) * 10 * DEG);
  PetscCall(BogazCurrentDestroy(&cur));
  PetscFunctionReturn(0);
}

PetscErrorCode ShipRudderProgramSolve(Ship ship, PetscReal n, const ShipState *st, const PetscReal current[2], PetscReal dRx, PetscReal dRy,
                                      PetscReal dphi, PetscReal g[3], PetscBool *converged, PetscInt *its, PetscReal *residual)
{
  BogazCurrent    cur;
  const PetscReal L = ship->model.p.L, gmax = ship->model.p.rudder_max, tol = 1e-2;
  PetscReal       F[3], Fn, U, Tmin, Tmax, Kp;
  PetscInt        it = 0, maxit = 20;
  PetscBool       damped = PETSC_FALSE;

  PetscFunctionBegin;
  PetscCheck(ship->setup, ship->comm, PETSC_ERR_ORDER, "call ShipSetUp() first");
  PetscCall(BogazCurrentCreateUniform(PETSC_COMM_SELF, current[0], current[1], &cur));
  U    = PetscMax(PetscSqrtReal(st->u * st->u + st->v * st->v), 0.5); /* speed over ground */
  /* the program must reach the destination about as fast as the ship sails: no loops */
  Tmin = PetscMax(10.0, 0.6 * PetscSqrtReal(dRx * dRx + dRy * dRy) / U);
  Tmax = 2.0 * PetscMax(PetscSqrtReal(dRx * dRx + dRy * dRy), L) / U;
  if (g[2] <= 0) {
    /* initial guess from a first-order (Nomoto K) model: heading rate k delta, k = K' U / L */
    PetscReal k, a, b, T;
    if (ship->kturn <= 0) PetscCall(TurningGain(ship, &ship->kturn));
    Kp   = ship->kturn;
    k    = PetscMax(Kp, 0.05) * U / L;
    T    = PetscMin(Tmax, PetscMax(Tmin, PetscSqrtReal(dRx * dRx + dRy * dRy) / U * (1 + 0.1 * PetscAbsReal(dphi))));
    a    = 2 * dphi / (k * T);
    b    = 4 * dRy / (U * k * T * T);
    g[0] = PetscMax(-0.9 * gmax, PetscMin(0.9 * gmax, b - 0.5 * a));
    g[1] = PetscMax(-0.9 * gmax, PetscMin(0.9 * gmax, 1.5 * a - b));
    g[2] = T;
  }
  {
    PetscReal e[3];
    PetscCall(ProgramEndpoint(ship, cur, n, st, g, e));
    F[0] = (e[0] - dRx) / L, F[1] = (e[1] - dRy) / L, F[2] = e[2] - dphi;
    Fn   = PetscSqrtReal(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]);
  }
  while (Fn > tol && it < maxit) {
    PetscReal J[3][3], h[3] = {0.5 * DEG, 0.5 * DEG, 1.0}, dg[3], det, lam = 1;
    PetscBool ok = PETSC_FALSE;
    it++;
    for (int j = 0; j < 3; j++) {
      PetscReal gp[3] = {g[0], g[1], g[2]}, e[3];
      gp[j] += (j < 2 && gp[j] + h[j] > gmax) ? -h[j] : h[j];
      PetscCall(ProgramEndpoint(ship, cur, n, st, gp, e));
      {
        PetscReal Fp[3] = {(e[0] - dRx) / L, (e[1] - dRy) / L, e[2] - dphi}, hh = gp[j] - g[j];
        for (int i = 0; i < 3; i++) J[i][j] = (Fp[i] - F[i]) / hh;
      }
    }
    /* Cramer's rule for the 3x3 Newton step */
    det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) - J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) + J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
    if (!(PetscAbsReal(det) > 1e-14)) break;
    for (int j = 0; j < 3; j++) {
      PetscReal M[3][3];
      for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) M[r][c] = c == j ? -F[r] : J[r][c];
      dg[j] = (M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) + M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0])) / det;
    }
    /* damped step: halve until the residual norm decreases (at most 9 times), within the bounds */
    for (int k = 0; k < 10; k++, lam *= 0.5) {
      PetscReal gt[3], e[3], Ft[3], Ftn;
      gt[0] = PetscMax(-gmax, PetscMin(gmax, g[0] + lam * dg[0]));
      gt[1] = PetscMax(-gmax, PetscMin(gmax, g[1] + lam * dg[1]));
      gt[2] = PetscMax(Tmin, PetscMin(Tmax, g[2] + lam * dg[2]));
      PetscCall(ProgramEndpoint(ship, cur, n, st, gt, e));
      Ft[0] = (e[0] - dRx) / L, Ft[1] = (e[1] - dRy) / L, Ft[2] = e[2] - dphi;
      Ftn   = PetscSqrtReal(Ft[0] * Ft[0] + Ft[1] * Ft[1] + Ft[2] * Ft[2]);
      if (Ftn < Fn) {
        if (k > 0) damped = PETSC_TRUE;
        PetscCall(PetscArraycpy(g, gt, 3));
        PetscCall(PetscArraycpy(F, Ft, 3));
        Fn = Ftn;
        ok = PETSC_TRUE;
        break;
      }
    }
    if (!ok) break;
  }
  PetscCall(BogazCurrentDestroy(&cur));
  *converged = Fn <= tol ? PETSC_TRUE : PETSC_FALSE;
  if (its) *its = it;
  if (residual) *residual = Fn;
  if (damped && its) *its = -it; /* a negative count tells the caller that steps were damped */
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------------ LOS guidance + PID heading control */
typedef struct {
  PetscReal integral, t_last, delta_los;
  PetscReal kp, td, ti; /* gain (rad/rad), derivative time (in L/U), integral time (s) */
  PetscBool started;
} LOSData;

static PetscErrorCode LOSDataInit(ShipAutopilot ap, LOSData *d)
{
  PetscReal delta = 4;

  PetscFunctionBegin;
  d->kp = 2.0, d->td = 1.0, d->ti = 300;
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "Line-of-sight PID heading control", "ShipAutopilot");
  PetscCall(PetscOptionsReal("-ap_los_delta", "LOS look-ahead distance (in ship lengths)", "ShipAutopilot", delta, &delta, NULL));
  PetscCall(PetscOptionsReal("-ap_los_kp", "Proportional gain (rad rudder per rad course error)", "ShipAutopilot", d->kp, &d->kp, NULL));
  PetscCall(PetscOptionsReal("-ap_los_td", "Derivative time (in L/U)", "ShipAutopilot", d->td, &d->td, NULL));
  PetscCall(PetscOptionsReal("-ap_los_ti", "Integral time of the cross-track error (s)", "ShipAutopilot", d->ti, &d->ti, NULL));
  PetscOptionsEnd();
  d->delta_los = PetscMax(delta * ap->ship->model.p.L, 400.0);
  PetscFunctionReturn(0);
}

/* Heading order of line-of-sight guidance towards the route, with the course over ground
   corrected for the current through an integral of the cross-track error (integral LOS). */
static PetscErrorCode LOSRudder(ShipAutopilot ap, LOSData *d, const ShipState *st, PetscReal *cmd)
{
  /* line of sight: heading order = route direction half a look-ahead ahead, minus atan of the
     cross-track error over the look-ahead; an integral of the cross-track error supplies the
     crab angle of a steady cross current (integral LOS); PD on the heading error */
  Ship      ship = ap->ship;
  PetscReal s, e, chi_p, psi_d, err, L = ship->model.p.L, U, dt;

  PetscFunctionBegin;
  ShipRouteProject(ap->route, st->x, st->y, &ap->seg, &s, &e);
  ShipRoutePoint(ap->route, s + 0.5 * d->delta_los, NULL, &chi_p);
  dt          = d->started ? st->t - d->t_last : 0;
  d->started  = PETSC_TRUE;
  d->t_last   = st->t;
  d->integral = PetscMax(-0.3, PetscMin(0.3, d->integral + dt * e / (d->delta_los * d->ti)));
  psi_d       = chi_p - PetscAtanReal(e / d->delta_los + d->integral);
  U           = PetscMax(PetscSqrtReal(st->u * st->u + st->v * st->v), 0.5);
  err         = ShipWrapAngle(psi_d - st->psi);
  *cmd        = ap->epsilon * d->kp * (err - d->td * L / U * st->r);
  *cmd        = PetscMax(-ship->model.p.rudder_max, PetscMin(ship->model.p.rudder_max, *cmd));
  PetscFunctionReturn(0);
}

static PetscErrorCode LOSCommand(ShipAutopilot ap, BogazCurrent cur, PetscReal n, const ShipState *st, PetscReal *cmd)
{
  PetscFunctionBegin;
  (void)cur;
  (void)n;
  PetscCall(LOSRudder(ap, (LOSData *)ap->data, st, cmd));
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
  PetscReal t0, g[3], t_next, t_fallback_end;
  PetscReal psi_hold; /* heading steadied between manoeuvres, rad */
  PetscBool have_hold;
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

static PetscErrorCode StudyCommand(ShipAutopilot ap, BogazCurrent cur, PetscReal n, const ShipState *st, PetscReal *cmd)
{
  StudyData      *D    = (StudyData *)ap->data;
  Ship            ship = ap->ship;
  const PetscReal L = ship->model.p.L, B = ship->model.p.B, rate = ship->model.p.rudder_rate;
  PetscReal       cp[2], s, e, len, sd, pd[2], hd, shit, dSI, dIP, pi[2], crab, Uw, cperp, herr;
  PetscBool       trigger = PETSC_FALSE;

  PetscFunctionBegin;
  PetscCall(ShipAutopilotPerceivedCurrent_Private(ap, cur, st, cp));
  if (D->mode == 1) {
    if (st->t - D->t0 < D->g[2]) {
      PetscReal tt = st->t - D->t0;
      *cmd         = ap->epsilon * (tt < SHIP_PROGRAM_SWITCH * D->g[2] ? D->g[0] : D->g[1]);
      PetscFunctionReturn(0);
    }
    D->mode = 0;
  }
  if (!D->have_hold) {
    D->psi_hold  = st->psi;
    D->have_hold = PETSC_TRUE;
  }
  if (D->mode == 2) {
    if (st->t < D->t_fallback_end) {
      PetscCall(LOSRudder(ap, &D->los, st, cmd));
      PetscFunctionReturn(0);
    }
    D->mode     = 0;
    D->psi_hold = st->psi;
  }
  /* between manoeuvres the helmsman steadies the ship on the heading the last manoeuvre
     reached (a course-unstable hull would otherwise wander with the rudder amidships) */
  {
    PetscReal U = PetscMax(PetscSqrtReal(st->u * st->u + st->v * st->v), 0.5);
    *cmd        = ap->epsilon * D->los.kp * (ShipWrapAngle(D->psi_hold - st->psi) - D->los.td * L / U * st->r);
    *cmd        = PetscMax(-ship->model.p.rudder_max, PetscMin(ship->model.p.rudder_max, *cmd));
  }
  if (st->t < D->t_next) PetscFunctionReturn(0);
  D->t_next = st->t + 2.0; /* decision interval, s */

  PetscCall(ShipRouteGetLength(ap->route, &len));
  ShipRouteProject(ap->route, st->x, st->y, &ap->seg, &s, &e);
  sd = PetscMin(len, s + ap->lookahead);
  ShipRoutePoint(ap->route, sd, pd, &hd);
  /* heading the pilot wants at the destination: the route direction plus the crab angle that
     holds the course over ground along it in the perceived current */
  Uw    = PetscMax(PetscSqrtReal(PetscSqr(st->u) + PetscSqr(st->v)), 0.5);
  cperp = cp[0] * PetscCosReal(hd) - cp[1] * PetscSinReal(hd); /* starboard component of the current */
  crab  = -PetscAsinReal(PetscMax(-0.5, PetscMin(0.5, cperp / Uw)));
  herr  = ShipWrapAngle(hd + crab - st->psi);
  /* isosceles-triangle test: a circular arc tangent to the heading line at the ship and to the
     route at the destination exists when |SI| = |IP|; the manoeuvre starts once |SI| <= |IP| */
  dSI = HeadingLineHit(ap->route, st->x, st->y, st->psi, s, sd, &shit);
  if (dSI > 0) {
    ShipRoutePoint(ap->route, shit, pi, NULL);
    dIP = PetscSqrtReal(PetscSqr(pd[0] - pi[0]) + PetscSqr(pd[1] - pi[1]));
    if (dSI <= dIP && PetscAbsReal(herr) > 2 * DEG) trigger = PETSC_TRUE;
  }
  /* corrections on straight legs: off the mid-line or off the wanted heading */
  if (PetscAbsReal(e) > PetscMax(0.5 * B, 10.0) || PetscAbsReal(herr) > 4 * DEG) trigger = PETSC_TRUE;
  if (sd - s < 0.5 * ap->lookahead) trigger = PETSC_FALSE; /* end of the route: hold course */
  if (!trigger) PetscFunctionReturn(0);
  {
    PetscReal dx = pd[0] - st->x, dy = pd[1] - st->y, sp = PetscSinReal(st->psi), cq = PetscCosReal(st->psi);
    PetscReal dRx = dx * sp + dy * cq, dRy = dx * cq - dy * sp, g[3] = {0, 0, 0}, res;
    PetscBool conv;
    PetscInt  its;
    PetscCall(ShipRudderProgramSolve(ship, n, st, cp, dRx, dRy, herr, g, &conv, &its, &res));
    ap->stats.manoeuvres++;
    if (its < 0) {
      ap->stats.newton_damped++;
      its = -its;
    }
    ap->stats.newton_iterations += its;
    if (conv) {
      D->mode     = 1;
      D->t0       = st->t;
      D->psi_hold = st->psi + herr;
      PetscCall(PetscArraycpy(D->g, g, 3));
      ap->stats.max_residual = PetscMax(ap->stats.max_residual, res);
      *cmd                   = ap->epsilon * g[0];
    } else {
      /* fallback: the conventional controller for one look-ahead interval */
      ap->stats.fallbacks++;
      D->mode           = 2;
      D->t_fallback_end = st->t + PetscMax(30.0, 0.5 * ap->lookahead / Uw);
      PetscCall(PetscInfo(NULL, "t = %g s: rudder program did not converge (residual %g), conventional controller\n", (double)st->t, (double)res));
      PetscCall(LOSRudder(ap, &D->los, st, cmd));
    }
  }
  (void)rate;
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
  ap->data         = D;
  ap->ops.command  = StudyCommand;
  ap->ops.destroy  = StudyDestroy;
  PetscFunctionReturn(0);
}

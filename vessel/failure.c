/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Failure runs: blackout, stuck or hard-over rudder and failure to turn, sailed from a transit's state, with the dead-ship windage of Sorgard & Vada.
 */
#include "vessel_impl.h"
#include "bogaz_support.h"

#include <math.h>

const char *const ShipFailureTypes[] = {"blackout", "rudder_stuck", "rudder_hard_over", "no_turn", "ShipFailureType", "SHIP_FAILURE_", NULL};

#define NCOL SHIP_FAILURE_TRACK_COLS
/* the transits' control interval (ShipTransitSpecDefault), s */
#define DT_CONTROL 2.0
/* longest approach of a no-turn run to hold_from_s, s (the transits' default tmax) */
#define APPROACH_MAX (3 * 3600.0)
/* a no-turn pilot hands back to the autopilot within this of its desired heading, rad */
#define REJOIN_HEADING (5 * BOGAZ_DEG)

/* ------------------------------------------------------------------ windage */
/* Sorgard, E. and Vada, T. (1998), "Observations and modelling of drifting ships", as implemented
   in OpenDrift's ShipDrift (opendrift/models/shipdrift.py); the coefficients as recorded with their
   source in data/bosphorus/failures.json, member "windage" (read there, not from the file at run
   time): air density, the wind drag coefficient C_f against the exposed height H - T (m) and the
   water drag coefficient C_d against beta = 2 T / L, piecewise linear between the points. The water
   density is the ship model's SHIP_RHO, the 1025 kg/m^3 of the same member. */
#define WINDAGE_RHO_AIR 1.25
static const PetscReal WindageCf[3][2] = {{0.0, 0.7}, {15.0, 1.045}, {37.2, 1.3002}};
#define WINDAGE_CF_ABOVE 1.4 /* above the last exposed height of the table */
static const PetscReal WindageCd[5][2] = {{0.05, 1.5}, {0.06, 1.44}, {0.08, 1.38}, {0.10, 1.32}, {0.12, 1.27}};
/* C_d beyond the table: its last value above (failures.json's above_last), its first below */

/* Piecewise linear in a table of n points; first value below, `above` above the last point. */
static PetscReal Table(const PetscReal (*tab)[2], PetscInt n, PetscReal above, PetscReal x)
{
  if (x <= tab[0][0]) return tab[0][1];
  for (PetscInt i = 0; i + 1 < n; i++)
    if (x <= tab[i + 1][0]) return tab[i][1] + (x - tab[i][0]) / (tab[i + 1][0] - tab[i][0]) * (tab[i + 1][1] - tab[i][1]);
  return above;
}

PetscErrorCode ShipWindageLeeway(PetscReal L, PetscReal T, PetscReal exposed, PetscReal *ratio)
{
  PetscReal Cf, Cd;

  PetscFunctionBegin;
  PetscCheck(!PetscIsInfOrNanReal(L) && L > 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "windage: length %g m must be positive", (double)L);
  PetscCheck(!PetscIsInfOrNanReal(T) && T > 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "windage: draught %g m must be positive", (double)T);
  PetscCheck(!PetscIsInfOrNanReal(exposed) && exposed >= 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "windage: exposed height %g m must be a finite number >= 0", (double)exposed);
  Cf = Table(WindageCf, 3, WINDAGE_CF_ABOVE, exposed);
  Cd = Table(WindageCd, 5, WindageCd[4][1], 2 * T / L);
  /* 1/2 rho_air C_f L (H - T) U10^2 = 1/2 rho_w C_d L T u^2 */
  *ratio = PetscSqrtReal(WINDAGE_RHO_AIR * Cf * exposed / (SHIP_RHO * Cd * T));
  PetscFunctionReturn(0);
}

PetscErrorCode ShipGetWindage(Ship ship, PetscReal *exposed, PetscReal *ratio)
{
  const ShipParticulars *p = &ship->model.p;

  PetscFunctionBegin;
  PetscCheck(ship->setup, ship->comm, PETSC_ERR_ORDER, "call ShipSetUp() first");
  if (exposed) *exposed = SHIP_WINDAGE_EXPOSED * p->L;
  if (ratio) PetscCall(ShipWindageLeeway(p->L, p->d, SHIP_WINDAGE_EXPOSED * p->L, ratio));
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------------ spec and result */
PetscErrorCode ShipFailureSpecDefault(ShipFailureSpec *s)
{
  PetscFunctionBegin;
  PetscCall(PetscMemzero(s, sizeof(*s)));
  s->type        = SHIP_FAILURE_BLACKOUT;
  s->n           = NAN;
  s->side        = 1;
  s->engine_stop = 75;
  s->hold_from_s = 0;
  s->hold        = 0;
  s->horizon     = 900;
  s->s_end       = -1;
  s->dt_out      = 5;
  s->windage     = PETSC_TRUE;
  PetscFunctionReturn(0);
}

PetscErrorCode ShipFailureResultReset(ShipFailureResult *r)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(r->track));
  PetscCall(PetscMemzero(r, sizeof(*r)));
  PetscFunctionReturn(0);
}

static PetscErrorCode CheckSpec(const ShipFailureSpec *s, PetscBool have_ap)
{
  const PetscBool rudder = (s->type == SHIP_FAILURE_RUDDER_STUCK || s->type == SHIP_FAILURE_RUDDER_HARD_OVER) ? PETSC_TRUE : PETSC_FALSE;

  PetscFunctionBegin;
  PetscCheck((int)s->type >= 0 && (int)s->type <= SHIP_FAILURE_NO_TURN, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "failure spec: type %d is not a ShipFailureType (blackout, rudder_stuck, rudder_hard_over, no_turn)", (int)s->type);
  PetscCheck(!PetscIsInfOrNanReal(s->horizon) && s->horizon > 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "failure spec: horizon %g s must be a finite number > 0", (double)s->horizon);
  PetscCheck(!PetscIsInfOrNanReal(s->dt_out) && s->dt_out > 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "failure spec: dt_out %g s must be a finite number > 0", (double)s->dt_out);
  PetscCheck(!PetscIsInfOrNanReal(s->s_end), PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "failure spec: s_end %g m is not a finite number (< 0: not used)", (double)s->s_end);
  if (s->type != SHIP_FAILURE_BLACKOUT)
    PetscCheck(!PetscIsInfOrNanReal(s->n) && s->n >= 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
               "failure spec: n %g rps must be a finite number >= 0 for a %s run (the run's propeller revolutions)", (double)s->n,
               ShipFailureTypes[s->type]);
  if (s->type == SHIP_FAILURE_RUDDER_HARD_OVER || s->type == SHIP_FAILURE_NO_TURN)
    PetscCheck(s->side == 1 || s->side == -1, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
               "failure spec: side %g must be +1 (starboard) or -1 (port) for a %s run", (double)s->side, ShipFailureTypes[s->type]);
  if (rudder)
    PetscCheck(s->engine_stop == s->engine_stop && s->engine_stop >= 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
               "failure spec: engine_stop %g s must be >= 0 (+inf: never)", (double)s->engine_stop);
  if (s->type == SHIP_FAILURE_NO_TURN) {
    PetscCheck(!PetscIsInfOrNanReal(s->hold_from_s) && s->hold_from_s >= 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
               "failure spec: hold_from_s %g m must be a finite route arc length >= 0", (double)s->hold_from_s);
    PetscCheck(!PetscIsInfOrNanReal(s->hold) && s->hold >= 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
               "failure spec: hold %g s must be a finite number >= 0", (double)s->hold);
  }
  PetscCheck(have_ap || rudder, PETSC_COMM_SELF, PETSC_ERR_ARG_NULL, "a %s run needs an autopilot (ap is NULL)", ShipFailureTypes[s->type]);
  PetscFunctionReturn(0);
}

/* Append the sample of state st to the track. */
static PetscErrorCode Sample(Ship ship, BogazCurrent cur, ShipRoute route, const ShipState *st, PetscReal tf, PetscInt *cap, PetscInt *seg,
                             ShipFailureResult *res)
{
  PetscReal *q, stw, sog, s, e;
  PetscInt   hint = st->hint[1];

  PetscFunctionBegin;
  if (res->ntrack == *cap) {
    PetscReal *t;
    PetscCall(PetscMalloc1(2 * NCOL * *cap, &t));
    PetscCall(PetscArraycpy(t, res->track, NCOL * res->ntrack));
    PetscCall(PetscFree(res->track));
    res->track = t;
    *cap *= 2;
  }
  PetscCall(ShipStateSpeeds(ship, cur, st, &stw, &sog)); /* through the water itself: windage is off here */
  ShipRouteProject(route, st->x, st->y, seg, &s, &e);
  q    = &res->track[NCOL * res->ntrack++];
  q[0] = st->t - tf, q[1] = st->x, q[2] = st->y, q[3] = st->psi, q[4] = stw, q[5] = sog;
  q[6] = BogazCurrentDepth(cur, st->x, st->y, &hint);
  q[7] = e;
  PetscFunctionReturn(0);
}

/* Whether a hull point of st lies outside the water at least SHIP_FAILURE_OPEN_EXIT from every wall:
   the ship has left the field through an open boundary, not met the shore. */
static PetscBool LeftThroughOpenBoundary(Ship ship, BogazCurrent cur, const ShipState *st)
{
  const PetscReal sp = PetscSinReal(st->psi), cp = PetscCosReal(st->psi), L = ship->model.p.L;

  if (cur->kind == 0) return PETSC_FALSE;
  for (PetscInt k = 0; k < 3; k++) {
    PetscReal off = (1 - k) * 0.5 * L, x = st->x + off * sp, y = st->y + off * cp;
    PetscInt  hint = st->hint[k];
    if (BogazCurrentDepth(cur, x, y, &hint) < 0 && BogazCurrentWallDistance(cur, x, y) > SHIP_FAILURE_OPEN_EXIT) return PETSC_TRUE;
  }
  return PETSC_FALSE;
}

/* One control step to tend with propeller n and rudder order cmd; the leeway drift of the wind at
   the step's start when windage is on (ratio: leeway over wind). Sets *outside as ShipAdvance. */
static PetscErrorCode Step(Ship ship, BogazCurrent cur, PetscReal n, PetscReal cmd, PetscReal tend, PetscBool windage, PetscReal ratio, ShipState *st,
                           PetscBool *outside)
{
  PetscErrorCode ierr;
  PetscReal      U10 = 0, from = 0;

  PetscFunctionBegin;
  if (windage) PetscCall(BogazCurrentGetWind(cur, st->t + cur->tshift, &U10, &from));
  if (U10 > 0) {
    /* downwind: towards from + pi */
    ship->model.windage  = PETSC_TRUE;
    ship->model.drift[0] = -ratio * U10 * PetscSinReal(from);
    ship->model.drift[1] = -ratio * U10 * PetscCosReal(from);
  }
  ierr                = ShipAdvance(ship, cur, n, cmd, tend, st, outside);
  ship->model.windage = PETSC_FALSE;
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

/* The event of midship leaving the water within the step that ended at st (as ShipTransitRun). */
static void MidshipRamming(const ShipState *st, ShipEvent *ev)
{
  ev->type    = SHIP_EVENT_RAMMING;
  ev->t       = st->t;
  ev->x       = st->x;
  ev->y       = st->y;
  ev->point   = 1;
  ev->wall_m  = 0;
  ev->depth_m = 0;
}

PetscErrorCode ShipFailureRun(Ship ship, ShipAutopilot ap, BogazCurrent cur, ShipRoute route, const ShipState *st0, const ShipFailureSpec *spec,
                              ShipFailureResult *res)
{
  const ShipFailureType type = spec->type;
  ShipState             st;
  ShipContactMemory     mem;
  ShipEvent             ev;
  PetscReal             len, s, e, ratio = 0, tf, t_end, t_stop = PETSC_MAX_REAL, t_hold = PETSC_MAX_REAL, fixed = 0, psi_hold = 0, cmd = 0;
  PetscInt              cap = 256, seg = -1, sseg = -1, kout = 0, mode = 0; /* no turn: 0 holding, 1 hard over, 2 the autopilot again */
  PetscBool             outside = PETSC_FALSE;

  PetscFunctionBegin;
  PetscCall(PetscMemzero(res, sizeof(*res)));
  res->t_fail = NAN;
  PetscCheck(ship->setup, ship->comm, PETSC_ERR_ORDER, "call ShipSetUp() before ShipFailureRun()");
  PetscCall(CheckSpec(spec, ap ? PETSC_TRUE : PETSC_FALSE));
  PetscCheck(!PetscIsInfOrNanReal(st0->t) && !PetscIsInfOrNanReal(st0->x) && !PetscIsInfOrNanReal(st0->y) && !PetscIsInfOrNanReal(st0->psi) &&
               !PetscIsInfOrNanReal(st0->u) && !PetscIsInfOrNanReal(st0->v) && !PetscIsInfOrNanReal(st0->r) && !PetscIsInfOrNanReal(st0->delta),
             PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "failure run: the initial state st0 is not finite");
  PetscCall(ShipRouteGetLength(route, &len));
  if (spec->windage) PetscCall(ShipGetWindage(ship, NULL, &ratio));
  PetscCall(PetscMemzero(&mem, sizeof(mem)));
  st = *st0;

  if (type == SHIP_FAILURE_NO_TURN) {
    /* sail on normally until the route arc length reaches hold_from_s */
    for (;;) {
      ShipRouteProject(route, st.x, st.y, &seg, &s, &e);
      if (s >= spec->hold_from_s) break;
      if (s >= len - 1 || (spec->s_end >= 0 && s >= spec->s_end) || st.t - st0->t >= APPROACH_MAX) PetscFunctionReturn(0);
      PetscCall(ShipAutopilotCommand(ap, cur, spec->n, &st, &cmd));
      PetscCall(Step(ship, cur, spec->n, cmd, st.t + DT_CONTROL, PETSC_FALSE, 0, &st, &outside));
      if (outside) {
        if (BogazCurrentWallDistance(cur, st.x, st.y) <= SHIP_FAILURE_OPEN_EXIT) MidshipRamming(&st, &res->event);
        PetscFunctionReturn(0);
      }
      if (LeftThroughOpenBoundary(ship, cur, &st)) PetscFunctionReturn(0);
      PetscCall(ShipCheckContactBounded(ship, cur, &st, 0, &mem, &ev, NULL));
      if (ev.type != SHIP_EVENT_NONE) {
        res->event = ev;
        PetscFunctionReturn(0);
      }
    }
    psi_hold = st.psi;
    t_hold   = st.t + spec->hold;
  }
  tf          = st.t;
  res->t_fail = tf;
  t_end       = tf + spec->horizon;
  if (type == SHIP_FAILURE_RUDDER_STUCK || type == SHIP_FAILURE_RUDDER_HARD_OVER) {
    t_stop = tf + spec->engine_stop;
    fixed  = type == SHIP_FAILURE_RUDDER_STUCK ? st0->delta : spec->side * ship->model.p.rudder_max;
  }
  PetscCall(PetscMalloc1(NCOL * cap, &res->track));
  for (;;) {
    PetscReal n, tn;
    PetscBool done = PETSC_FALSE;
    /* the state reached: contact, the open boundary, the end */
    if (outside) {
      if (BogazCurrentWallDistance(cur, st.x, st.y) <= SHIP_FAILURE_OPEN_EXIT) MidshipRamming(&st, &res->event);
      done = PETSC_TRUE;
    } else if (LeftThroughOpenBoundary(ship, cur, &st)) done = PETSC_TRUE;
    else {
      PetscCall(ShipCheckContactBounded(ship, cur, &st, 0, &mem, &ev, NULL));
      if (ev.type != SHIP_EVENT_NONE) {
        res->event = ev;
        done       = PETSC_TRUE;
      }
    }
    ShipRouteProject(route, st.x, st.y, &seg, &s, &e);
    if (st.t >= t_end || (spec->s_end >= 0 && s >= spec->s_end)) done = PETSC_TRUE;
    if (st.t >= tf + kout * spec->dt_out || done) {
      PetscCall(Sample(ship, cur, route, &st, tf, &cap, &sseg, res));
      while (st.t >= tf + kout * spec->dt_out) kout++;
    }
    if (done) break;

    /* the orders for the next step */
    n = spec->n;
    switch (type) {
    case SHIP_FAILURE_BLACKOUT:
      n = 0;
      PetscCall(ShipAutopilotCommand(ap, cur, 0, &st, &cmd));
      break;
    case SHIP_FAILURE_RUDDER_STUCK:
    case SHIP_FAILURE_RUDDER_HARD_OVER:
      if (st.t >= t_stop) n = 0;
      cmd = fixed;
      break;
    case SHIP_FAILURE_NO_TURN:
      if (mode == 0 && st.t >= t_hold) mode = 1;
      if (mode == 1) {
        PetscReal psi_d;
        PetscCall(ShipAutopilotDesiredHeading_Private(ap, cur, &st, &psi_d));
        if (PetscAbsReal(ShipWrapAngle(psi_d - st.psi)) <= REJOIN_HEADING) mode = 2;
      }
      if (mode == 0) PetscCall(ShipAutopilotHoldHeading_Private(ap, &st, psi_hold, &cmd));
      else if (mode == 1) cmd = spec->side * ship->model.p.rudder_max;
      else PetscCall(ShipAutopilotCommand(ap, cur, n, &st, &cmd));
      break;
    }
    /* the step ends on the next sample time, engine stop, end of the hold or end of the run */
    tn = PetscMin(st.t + DT_CONTROL, PetscMin(t_end, tf + kout * spec->dt_out));
    if (t_stop > st.t) tn = PetscMin(tn, t_stop);
    if (t_hold > st.t) tn = PetscMin(tn, t_hold);
    PetscCall(Step(ship, cur, n, cmd, tn, spec->windage, ratio, &st, &outside));
  }
  PetscFunctionReturn(0);
}

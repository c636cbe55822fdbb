/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Failure runs' probabilities: whether a disabled ship is stopped before she reaches the shore, drift collisions, the sailed failure to turn. */
#include "risk_impl.h"

#include <math.h>

PetscReal RiskFailureSurvival(const RiskFailures *F, const RiskFailureTrack *tr, PetscReal T, PetscReal t)
{
  PetscReal th = t / 3600.0, fr = 0, fu = 0, fa = 0, tlast = NAN;
  if (!(t > 0)) return 1;
  /* repair: lognormal in hours, shifted by loc (scipy's lognorm(s, loc, scale)) */
  if (th > F->repair_loc_h) fr = RiskNormalCDF(log((th - F->repair_loc_h) / F->repair_scale_h) / F->repair_s);
  if (F->tug) fu = RiskDistCDF(&F->tug_response_s, t);
  /* the anchor is let go once it is ready (delay D) and as soon as it can hold (depth and speed):
     it has held by t if it was ready by the last sample before t at which it could hold */
  for (PetscInt i = 0; i < tr->n && tr->t[i] < t; i++)
    if (tr->depth[i] < F->anchor_depth_per_draught * T && tr->sog[i] < F->anchor_max_sog) tlast = tr->t[i];
  if (tlast == tlast) fa = F->anchor_probability * RiskDistCDF(&F->anchor_delay_s, tlast);
  return (1 - fr) * (1 - fu) * (1 - fa);
}

/* P(contact before she is stopped) and the drift-collision candidates of one failure track. */
static void TrackFigures(const RiskFailureSite *site, const RiskFailureTrack *tr, PetscReal T, PetscReal *p, PetscReal *cand)
{
  const RiskFailures *F = &site->traffic->failures;
  PetscReal           c = 0;
  *p                    = tr->n > 0 && tr->t_contact < PETSC_INFINITY ? RiskFailureSurvival(F, tr, T, tr->t_contact) : 0;
  /* the other lane's ships reach her at their flux, less her own speed along their course, while
     she is in their lane and not yet stopped; a share (her width plus theirs) / the lane's width
     of them is on a collision course */
  for (PetscInt i = 0; i + 1 < tr->n && tr->t[i] < tr->t_contact; i++) {
    PetscReal dt = PetscMin(tr->t[i + 1], tr->t_contact) - tr->t[i], frac, rel;
    if (!(tr->in_lane[i] > 0) || !(dt > 0)) continue;
    frac = tr->lane_width[i] > 0 ? PetscMin(1.0, (tr->width[i] + site->other_beam) / tr->lane_width[i]) : 1.0;
    rel  = site->other_sog > 0 ? PetscMax(0.0, 1 - tr->v_along[i] / site->other_sog) : 1.0;
    c += site->other_rate * rel * frac * RiskFailureSurvival(F, tr, T, tr->t[i]) * dt;
  }
  *cand = c;
}

static PetscErrorCode Sail(const RiskFailureSite *site, PetscReal loa, PetscReal eps, PetscReal tau, const RiskRun *run, const RiskFailure *f,
                           RiskFailureTrack *tr, PetscInt64 *nfail)
{
  PetscFunctionBegin;
  tr->n         = 0;
  tr->t_contact = PETSC_INFINITY;
  PetscCall(site->fail(site->ctx, site->dir, site->region, loa, eps, tau, run, f, tr));
  (*nfail)++;
  PetscFunctionReturn(0);
}

/* The rudder failures of one failure time, weighted w: each mode, each engine-stop delay node (or
   the mode and delay drawn from u2). */
static PetscErrorCode Steering(const RiskFailureSite *site, PetscReal loa, PetscReal eps, PetscReal tau, PetscReal T, const RiskRun *run, PetscInt k,
                               PetscReal w, const PetscReal *u2, PetscReal out[RISK_NFIG], PetscInt64 *nfail)
{
  const RiskFailures   *F        = &site->traffic->failures;
  const RiskFailureType modes[3] = {RISK_FAILURE_RUDDER_STUCK, RISK_FAILURE_HARD_PORT, RISK_FAILURE_HARD_STARBOARD};
  RiskFailureTrack     *tr;

  PetscFunctionBegin;
  PetscCall(PetscNew(&tr));
  for (int m = 0; m < 3; m++) {
    PetscInt nd = u2 ? 1 : site->ndelay;
    if (u2) { /* the drawn mode only */
      PetscReal c  = 0;
      int       mm = 2;
      for (int q = 0; q < 3; q++) {
        c += F->steering_share[q];
        if (u2[0] < c) {
          mm = q;
          break;
        }
      }
      if (m != mm) continue;
    } else if (!(F->steering_share[m] > 0)) continue;
    for (PetscInt d = 0; d < nd; d++) {
      RiskFailure f  = {modes[m], k, -1, u2 ? RiskDistQuantile(&F->engine_stop_s, u2[1]) : site->delay_node[d], 0, site->horizon, F->windage};
      PetscReal   wd = u2 ? w : w * F->steering_share[m] * site->delay_mass[d], p, c;
      PetscCall(Sail(site, loa, eps, tau, run, &f, tr, nfail));
      TrackFigures(site, tr, T, &p, &c);
      out[RISK_FIG_STEERING] += wd * p;
      out[RISK_FIG_DRIFT_COLLISION] += wd * c;
    }
  }
  PetscCall(PetscFree(tr));
  PetscFunctionReturn(0);
}

/* Whether the failure to turn at bend b with hold h ends on the shore (-1: the run never reaches
   the turn). */
static PetscErrorCode Grounds(const RiskFailureSite *site, PetscReal loa, PetscReal eps, PetscReal tau, const RiskRun *run, PetscInt b, PetscReal h,
                              RiskFailureTrack *tr, PetscInt *g, PetscInt64 *nfail)
{
  RiskFailure f = {RISK_FAILURE_NO_TURN, -1, b, 0, h, h + site->horizon, PETSC_FALSE};

  PetscFunctionBegin;
  PetscCall(Sail(site, loa, eps, tau, run, &f, tr, nfail));
  *g = tr->n == 0 ? -1 : (tr->t_contact < PETSC_INFINITY ? 1 : 0);
  PetscFunctionReturn(0);
}

/* P(the failure to turn at bend b ends on the shore): the hold h* from which she grounds, found by
   bracketing from the straight-line estimate and bisection to 1 % of the check interval;
   P = P(no position check within h*) = exp(-h* / check interval). */
static PetscErrorCode NoTurn(const RiskFailureSite *site, PetscReal loa, PetscReal eps, PetscReal tau, const RiskRun *run, PetscInt ib, PetscReal *P,
                             PetscInt64 *nfail)
{
  const PetscReal   Tc = site->traffic->check_interval_s, hmax = 8 * Tc;
  PetscReal         lo = 0, hi, h;
  PetscInt          g;
  RiskFailureTrack *tr;

  PetscFunctionBegin;
  *P = 0;
  PetscCall(PetscNew(&tr));
  h = run->mean_sog > 0 ? site->bend_dist[ib] / run->mean_sog : Tc;
  h = PetscMin(PetscMax(h, 0.05 * Tc), hmax);
  PetscCall(Grounds(site, loa, eps, tau, run, site->bend[ib], h, tr, &g, nfail));
  if (g < 0) goto done;
  if (g) hi = h;
  else {
    for (lo = h, hi = NAN; lo < hmax;) {
      h = PetscMin(2 * lo, hmax);
      PetscCall(Grounds(site, loa, eps, tau, run, site->bend[ib], h, tr, &g, nfail));
      if (g) {
        hi = h;
        break;
      }
      lo = h;
    }
    if (!(hi == hi)) goto done; /* no grounding within 8 check intervals: P < exp(-8) */
  }
  while (hi - lo > 0.01 * Tc) {
    h = 0.5 * (lo + hi);
    PetscCall(Grounds(site, loa, eps, tau, run, site->bend[ib], h, tr, &g, nfail));
    if (g > 0) hi = h;
    else lo = h;
  }
  *P = exp(-0.5 * (lo + hi) / Tc);
done:
  PetscCall(PetscFree(tr));
  PetscFunctionReturn(0);
}

PetscErrorCode RiskFailureRunFigures(const RiskFailureSite *site, PetscReal loa, PetscReal eps, PetscReal tau, PetscReal T, const RiskRun *run,
                                     const PetscReal *u, PetscReal out[RISK_NFIG], PetscInt64 *nfail)
{
  const RiskTraffic  *Tr     = site->traffic;
  const RiskFailures *F      = &Tr->failures;
  PetscInt            nreach = 0;
  RiskFailureTrack   *tr;

  PetscFunctionBegin;
  for (int q = 0; q < RISK_NFIG; q++) out[q] = 0;
  while (nreach < run->nline && run->x[nreach] == run->x[nreach]) nreach++; /* lines reached */
  PetscCall(PetscNew(&tr));
  if (F->have && nreach > 0) {
    if (!u) {
      PetscReal last = site->chainage0, tprev = 0;
      for (PetscInt k = 0; k < nreach; k++) {
        PetscReal dt, wb, ws, p, c;
        if (!(PetscAbsReal(site->chainage[k] - last) >= site->spacing || k == run->nline - 1 || k == nreach - 1)) continue;
        dt    = run->state[k][0] - tprev;
        tprev = run->state[k][0];
        last  = site->chainage[k];
        wb    = F->blackout_per_hour * dt / 3600;
        ws    = F->steering_per_hour * dt / 3600;
        if (wb > 0) {
          RiskFailure f = {RISK_FAILURE_BLACKOUT, k, -1, 0, 0, site->horizon, F->windage};
          PetscCall(Sail(site, loa, eps, tau, run, &f, tr, nfail));
          TrackFigures(site, tr, T, &p, &c);
          out[RISK_FIG_BLACKOUT] += wb * p;
          out[RISK_FIG_DRIFT_COLLISION] += wb * c;
        }
        if (ws > 0) PetscCall(Steering(site, loa, eps, tau, T, run, k, ws, NULL, out, nfail));
      }
    } else {
      /* one failure time drawn uniformly over the run: the state of the first line reached at or
         after it */
      PetscReal tend = run->state[nreach - 1][0], tf = u[0] * tend, p, c;
      PetscInt  k = 0;
      while (k < nreach - 1 && run->state[k][0] < tf) k++;
      if (F->blackout_per_hour > 0) {
        RiskFailure f = {RISK_FAILURE_BLACKOUT, k, -1, 0, 0, site->horizon, F->windage};
        PetscReal   w = F->blackout_per_hour * tend / 3600;
        PetscCall(Sail(site, loa, eps, tau, run, &f, tr, nfail));
        TrackFigures(site, tr, T, &p, &c);
        out[RISK_FIG_BLACKOUT] += w * p;
        out[RISK_FIG_DRIFT_COLLISION] += w * c;
      }
      if (F->steering_per_hour > 0) PetscCall(Steering(site, loa, eps, tau, T, run, k, F->steering_per_hour * tend / 3600, &u[1], out, nfail));
    }
  }
  for (PetscInt ib = 0; ib < site->nbend; ib++) {
    PetscReal P = 0;
    if (!(site->bend_dist[ib] < PETSC_INFINITY)) continue; /* the course never meets the shore */
    if (!u) PetscCall(NoTurn(site, loa, eps, tau, run, ib, &P, nfail));
    else {
      PetscInt g;
      PetscCall(Grounds(site, loa, eps, tau, run, site->bend[ib], -Tr->check_interval_s * log(u[3 + ib]), tr, &g, nfail));
      P = g > 0 ? 1 : 0;
    }
    out[RISK_FIG_NO_TURN] += P;
  }
  PetscCall(PetscFree(tr));
  PetscFunctionReturn(0);
}

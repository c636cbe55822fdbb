/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The synthetic strait of the risk tests: analytic navigation runs, hulls and lines across a channel. */
#ifndef BOGAZ_RISK_TEST_H
#define BOGAZ_RISK_TEST_H

#include "bogaz_risk.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

/* A run that crosses its nline lines (the region's checklines, then its exit station) at
   x_in + (k + 1) drift / nline, k = 0 .. nline - 1, without contact, leaving straight on the
   direction's heading through the water at 5 + loa/200 m/s, over the ground at the same speed; the
   lines lie RISK_TEST_LINE_SPACING apart along her way (the state's time at each). */
#define RISK_TEST_LINE_SPACING 400.0
static inline void RiskTestRun(PetscInt dir, PetscInt nline, PetscReal loa, PetscReal x_in, PetscReal drift, RiskRun *run)
{
  run->nline = nline;
  for (PetscInt k = 0; k < nline; k++) {
    run->x[k]        = x_in + (k + 1) * drift / nline;
    run->state[k][0] = (k + 1) * RISK_TEST_LINE_SPACING / (5 + loa / 200);
  }
  run->contact      = PETSC_FALSE;
  run->exit_heading = dir == RISK_NORTH ? 0 : PETSC_PI;
  run->exit_stw     = 5 + loa / 200;
  run->mean_sog     = 5 + loa / 200;
}

/* A RiskRunFn whose ships drift across the channel with the handling error and the delay, mirrored
   southbound: x_k = x_in + s (k + 1)/nline (120 (eps - 1) + 0.6 tau (1 + loa/400)), s = +1 north,
   -1 south; ctx points to the PetscInt nline (the region's checklines and its exit station). */
static inline PetscErrorCode RiskTestDriftRunner(void *ctx, PetscInt dir, PetscInt region, PetscReal loa, PetscReal x_in, PetscReal heading,
                                                 PetscReal sog, PetscReal eps, PetscReal tau, RiskRun *run)
{
  PetscReal s = dir == RISK_NORTH ? 1 : -1, drift = 120 * (eps - 1) + 0.6 * tau * (1 + loa / 400);
  (void)heading;
  (void)sog;
  (void)region;
  RiskTestRun(dir, *(const PetscInt *)ctx, loa, x_in, s * drift, run);
  return 0;
}

/* The synthetic strait of a failure runner (RiskTestFail): its first member is the nline of
   RiskTestDriftRunner, so one ctx serves both. A disabled ship drifts straight across the channel
   at `drift` m/s (a uniform cross-current, no wind, the ship dead in the water) and reaches the
   shore `shore` m away; between `lane[0]` and `lane[1]` m of drift she is in the other lane, whose
   width is lane[1] - lane[0]; the depth everywhere is `depth` m. A ship that fails to turn at bend
   b holds her course at her mean speed over ground and reaches the shore bend_dist[dir][b] m
   ahead (no advance in the turn). */
typedef struct {
  PetscInt         nline;
  PetscReal        drift, shore, lane[2], depth;
  const PetscReal *bend_dist[2];
} RiskTestStrait;

/* The failure runs of the synthetic strait, sampled every 5 s: a RiskFailFn. */
static inline PetscErrorCode RiskTestFail(void *ctx, PetscInt dir, PetscInt region, PetscReal loa, PetscReal eps, PetscReal tau, const RiskRun *run,
                                          const RiskFailure *f, RiskFailureTrack *tr)
{
  const RiskTestStrait *C = (const RiskTestStrait *)ctx;
  PetscReal             tc, v;
  (void)region, (void)eps, (void)tau;
  if (f->type == RISK_FAILURE_NO_TURN) {
    v             = run->mean_sog;
    tc            = C->bend_dist[dir][f->bend] / v;
    tr->t_contact = f->hold >= tc ? tc : PETSC_INFINITY;
  } else {
    v             = C->drift;
    tc            = C->shore / C->drift;
    tr->t_contact = tc <= f->horizon ? tc : PETSC_INFINITY;
  }
  tr->n = 0;
  for (PetscReal t = 0; t <= f->horizon + 1e-9 && tr->n < RISK_FAILURE_SAMPLES; t += 5) {
    PetscInt  i       = tr->n++;
    PetscReal d       = v * t;
    tr->t[i]          = t;
    tr->depth[i]      = C->depth;
    tr->sog[i]        = v;
    tr->in_lane[i]    = f->type != RISK_FAILURE_NO_TURN && d >= C->lane[0] && d < C->lane[1] ? 1 : 0;
    tr->width[i]      = loa;
    tr->lane_width[i] = C->lane[1] - C->lane[0];
    tr->v_along[i]    = 0;
  }
  return 0;
}

/* Beam L/6.5 and draught L/20 (m) of a ship of length loa: a RiskHullFn. */
static inline PetscErrorCode RiskTestHull(void *ctx, PetscReal loa, PetscReal *B, PetscReal *T)
{
  (void)ctx;
  *B = loa / 6.5;
  *T = loa / 20;
  return 0;
}

/* A line across the channel at chainage s (m): its length, wet part and the two lanes' positions (m along it); no depth limit. */
static inline RiskLine RiskTestLine(PetscReal s, PetscReal length, PetscReal wet_lo, PetscReal wet_hi, PetscReal lane_north, PetscReal lane_south)
{
  RiskLine L;
  memset(&L, 0, sizeof(L));
  L.length           = length;
  L.wet_lo           = wet_lo;
  L.wet_hi           = wet_hi;
  L.chainage         = s;
  L.lane[RISK_NORTH] = lane_north;
  L.lane[RISK_SOUTH] = lane_south;
  return L;
}

/* The Bosphorus traffic file with textual substitutions (pairs from, to; NULL-terminated), written
   to path, to make a variant or a bad file. */
static inline PetscErrorCode RiskTestTrafficVariant(const char *const subs[], char path[], size_t len)
{
  FILE  *in = fopen(BOGAZ_DATADIR "/bosphorus/traffic.json", "rb"), *out;
  char   buf[1 << 16], tmp[1 << 16];
  size_t n;

  PetscFunctionBegin;
  PetscCheck(in, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "no Bosphorus traffic file");
  n      = fread(buf, 1, sizeof(buf) - 1, in);
  buf[n] = 0;
  fclose(in);
  for (PetscInt k = 0; subs[k]; k += 2) {
    char *hit = strstr(buf, subs[k]);
    PetscCheck(hit, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "'%s' not in the traffic file", subs[k]);
    snprintf(tmp, sizeof(tmp), "%.*s%s%s", (int)(hit - buf), buf, subs[k + 1], hit + strlen(subs[k]));
    strcpy(buf, tmp);
  }
  snprintf(path, len, "traffic_variant_%d.json", (int)getpid());
  out = fopen(path, "wb");
  fputs(buf, out);
  fclose(out);
  PetscFunctionReturn(0);
}

#endif

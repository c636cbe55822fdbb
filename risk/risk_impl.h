/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private helpers of the risk module shared with its tests: bends, and the failure runs' probabilities. */
#ifndef BOGAZ_RISK_IMPL_H
#define BOGAZ_RISK_IMPL_H

#include "bogaz_risk.h"
#include "bogaz_vessel.h"

/* A manoeuvre point whose |turn_deg| is below this (deg) has no turn and is no bend. */
#define RISK_BEND_MIN_TURN_DEG 1e-6
/* The course's exit from the water is located to this (m) to tell a wall from an open boundary. */
#define RISK_RAY_EXIT_TOL 1e-3

/* Whether a manoeuvre point of course alteration turn_deg (deg; NAN where the file gives none,
   counted as a bend) is a bend for failure-to-turn grounding. Pure. */
PetscBool RiskBendTurns(PetscReal turn_deg);
/* Distance (m) along a course (heading, rad from north) from p to the shore, by 10 m steps through
   the current's mesh: the first step out of the water when the course leaves it through a wall,
   PETSC_INFINITY when it leaves through an open boundary (it never meets the shore), 20 km when
   still afloat there. Pure. */
PetscReal RiskRayToShore(BogazCurrent cur, const PetscReal p[2], PetscReal heading);

/* The standard normal distribution function (traffic.c). Pure. */
PetscReal RiskNormalCDF(PetscReal z);

/* ------------------------------------------------------------ failure runs (failure.c) */

/* Per-transit figures of one run's failures (RiskFailureRunFigures): probability that a blackout,
   and that a steering failure, ends on the shore; expected drift-collision candidates; probability
   that a failure to turn ends on the shore (before the causation factor). */
enum { RISK_FIG_BLACKOUT = 0, RISK_FIG_STEERING = 1, RISK_FIG_DRIFT_COLLISION = 2, RISK_FIG_NO_TURN = 3, RISK_NFIG = 4 };

/* What the failure runs of one region and direction need from the study. */
typedef struct {
  const RiskTraffic *traffic;
  RiskFailFn         fail;
  void              *ctx;
  PetscInt           dir, region;
  PetscReal          spacing; /* m: blackout and steering failures are branched off at lines this far apart (and at the exit) */
  PetscReal          horizon; /* s */
  PetscInt           ndelay;  /* quadrature nodes and masses of the engine-stop delay */
  const PetscReal   *delay_node, *delay_mass;
  const PetscReal   *chainage;  /* of the run's lines, in travel order (nline) */
  PetscReal          chainage0; /* of the entrance station */
  PetscInt           nbend;     /* the region's bends that this direction's course can fail at */
  const PetscInt    *bend;
  const PetscReal   *bend_dist;             /* distance straight ahead to the shore of each, m */
  PetscReal          other_beam, other_sog; /* mean beam (m) and speed over ground (m/s) of the other direction's ships */
  PetscReal          other_rate;            /* the other direction's transits per second */
} RiskFailureSite;

/* P(a disabled ship is not yet stopped t s after the failure): not repaired, no tug yet, not
   anchored, for the track tr of a ship of draught T. Pure. */
PetscReal RiskFailureSurvival(const RiskFailures *F, const RiskFailureTrack *tr, PetscReal T, PetscReal t);
/* The figures of one run (out[RISK_NFIG], per transit) by quadrature: failures at the branch lines
   (right-end rule in time over the region), each rudder failure mode with ndelay engine-stop
   delays, and the failure to turn at each bend through the hold time from which she grounds
   (bisection; P = exp(-hold/check interval)). With u != NULL (sampled methods; u[0..3] uniform in
   (0,1), one per bend after them): one failure time, mode, delay and hold drawn instead. *nfail:
   failure runs made. Not collective. */
PetscErrorCode RiskFailureRunFigures(const RiskFailureSite *site, PetscReal loa, PetscReal eps, PetscReal tau, PetscReal draught, const RiskRun *run,
                                     const PetscReal *u, PetscReal out[RISK_NFIG], PetscInt64 *nfail);

#endif

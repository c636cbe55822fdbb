/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Failure runs in the study: the drift of a disabled ship against the closed form, bookkeeping, stopping by repair, tug and anchor, drift collisions,
 * the sailed failure to turn. */
#include "risk_impl.h"
#include "bogaz_test.h"
#include "risk_test.h"
#include "bogaz_support.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#define NREG   2
#define NCHECK 4

/* A study of the synthetic strait (NREG regions of NCHECK checklines and their exit station,
   RISK_TEST_LINE_SPACING apart) with failure runs; the totals and the study's one LOA node. */
typedef struct {
  RiskRegionResult tot;
  PetscReal        loa;
  PetscInt64       fail_runs;
} Outcome;

static PetscReal fraction = 1; /* of the sampled runs that branch failure runs */

static PetscErrorCode Study(const RiskTraffic *T, RiskTestStrait *C, RiskMethod method, PetscReal spacing, PetscInt nbend, const PetscInt bregion[],
                            Outcome *out)
{
  RiskStudy               S;
  RiskRegion              reg[NREG];
  RiskLine                st[NREG + 1], chk[NREG][NCHECK];
  const RiskRegionResult *tot;
  const PetscReal        *edges;
  PetscReal              *e, *m, *x;
  PetscInt                n;
  char                    opt[64];

  PetscFunctionBegin;
  for (PetscInt r = 0; r <= NREG; r++) st[r] = RiskTestLine(2000.0 * r, 1000, 0, 1000, 750, 250);
  for (PetscInt r = 0; r < NREG; r++) {
    for (PetscInt k = 0; k < NCHECK; k++) chk[r][k] = RiskTestLine(2000.0 * r + 400.0 * (k + 1), 1000, 0, 1000, 750, 250);
    memset(&reg[r], 0, sizeof(reg[r]));
    reg[r].ncheck = NCHECK;
    reg[r].check  = chk[r];
    reg[r].length = 2000;
  }
  C->nline = NCHECK + 1;
  PetscCall(RiskStudyCreate(PETSC_COMM_WORLD, &S));
  PetscCall(RiskStudySetTraffic(S, T));
  PetscCall(RiskStudySetRegions(S, NREG, reg, st));
  PetscCall(RiskStudySetRunner(S, RiskTestDriftRunner, RiskTestHull, C));
  PetscCall(RiskStudySetFailureRunner(S, RiskTestFail));
  if (nbend) PetscCall(RiskStudySetBends(S, nbend, bregion, C->bend_dist[0], C->bend_dist[1]));
  PetscCall(RiskStudySetBins(S, 1, 1, 1, 1));
  PetscCall(RiskStudySetMethod(S, method));
  PetscCall(RiskStudySetSamples(S, 4000, 11));
  PetscCall(PetscSNPrintf(opt, sizeof(opt), "%.17g", (double)spacing));
  PetscCall(PetscOptionsSetValue(NULL, "-risk_failure_spacing", opt));
  PetscCall(PetscSNPrintf(opt, sizeof(opt), "%.17g", (double)fraction));
  PetscCall(PetscOptionsSetValue(NULL, "-risk_failure_fraction", opt));
  PetscCall(RiskStudySetFromOptions(S));
  PetscCall(PetscOptionsClearValue(NULL, "-risk_failure_spacing"));
  PetscCall(PetscOptionsClearValue(NULL, "-risk_failure_fraction"));
  PetscCall(RiskStudyRun(S));
  PetscCall(RiskStudyGetTotals(S, &tot));
  out->tot = *tot;
  PetscCall(RiskStudyGetClassResults(S, NULL, &edges, NULL, NULL));
  PetscCall(RiskDistBins(&T->loa, 1, &n, &e, &m, &x));
  out->loa = x[0];
  PetscCall(PetscFree3(e, m, x));
  PetscCall(RiskStudyGetFailureRunCount(S, &out->fail_runs));
  PetscCall(RiskStudyDestroy(&S));
  PetscFunctionReturn(0);
}

static PetscReal Phi(PetscReal z) { return 0.5 * erfc(-z / PetscSqrtReal(2.0)); }

/* P(not repaired by t s): the traffic file's lognormal (s 0.95, loc 0.2 h, scale 0.85 h). */
static PetscReal NotRepaired(PetscReal t)
{
  PetscReal h = t / 3600;
  return h <= 0.2 ? 1 : 1 - Phi(log((h - 0.2) / 0.85) / 0.95);
}

static PetscBool Near(PetscReal a, PetscReal b, PetscReal rtol)
{
  return (PetscBool)(PetscAbsReal(a - b) <= rtol * PetscMax(PetscAbsReal(b), 1e-300));
}

static PetscErrorCode Run(void)
{
  RiskTraffic    T, Tn;
  RiskTestStrait C = {0};
  Outcome        o, o1;
  char           path[256];
  const char    *no_tug[] = {"\"tug_response_s\": {\"type\": \"uniform\", \"min\": 300, \"max\": 600,", "\"tug_response_s\": \"none\", \"unused\": {",
                             NULL};
  PetscReal      Q, t_exit, lam, V, tc, expect;

  PetscFunctionBegin;
  PetscCall(RiskTrafficLoad(BOGAZ_DATADIR "/bosphorus/traffic.json", &T));
  PetscCall(RiskTestTrafficVariant(no_tug, path, sizeof(path)));
  PetscCall(RiskTrafficLoad(path, &Tn));
  unlink(path);
  EXPECT(T.failures.have && T.failures.tug && !Tn.failures.tug, "traffic failures read: have %d tug %d, variant tug %d", (int)T.failures.have,
         (int)T.failures.tug, (int)Tn.failures.tug);
  /* the repair-time law: P(not repaired after 1 h) = 0.525 (failures.json) */
  {
    RiskFailureTrack tr  = {0};
    RiskFailures     F   = Tn.failures;
    F.anchor_probability = 0;
    EXPECT(PetscAbsReal(RiskFailureSurvival(&F, &tr, 5, 3600) - 0.525) < 5e-4, "P(not repaired after 1 h) = %.4f, expected 0.525",
           (double)RiskFailureSurvival(&F, &tr, 5, 3600));
    EXPECT(RiskFailureSurvival(&F, &tr, 5, 0.19 * 3600) == 1, "a repair before 0.2 h");
  }
  Q   = T.transits_per_year * T.share[RISK_NORTH];
  lam = T.failures.blackout_per_hour + T.failures.steering_per_hour;

  /* 1. the closed form: a uniform cross-current, no wind, dead in the water, no tug, no anchoring
     (1000 m of water): rate x time on the leg x P(not repaired before the drift reaches the shore) */
  C.drift = 0.5, C.shore = 1000, C.depth = 1000, C.lane[0] = C.lane[1] = -1;
  PetscCall(Study(&Tn, &C, RISK_METHOD_DISCRETE, 500, 0, NULL, &o));
  V      = 5 + o.loa / 200;
  t_exit = (NCHECK + 1) * RISK_TEST_LINE_SPACING / V;
  tc     = C.shore / C.drift;
  expect = 2 * NREG * Q * lam * t_exit / 3600 * NotRepaired(tc);
  EXPECT(Near(o.tot.accidents[RISK_ACCIDENT_DRIFT_GROUNDING], expect, 1e-12), "drift grounding %.15g a year, closed form %.15g",
         (double)o.tot.accidents[RISK_ACCIDENT_DRIFT_GROUNDING], (double)expect);
  EXPECT(Near(o.tot.accidents_dir[RISK_NORTH][RISK_ACCIDENT_DRIFT_GROUNDING], 0.5 * expect, 1e-12),
         "northbound drift grounding %.15g, expected %.15g", (double)o.tot.accidents_dir[RISK_NORTH][RISK_ACCIDENT_DRIFT_GROUNDING],
         0.5 * (double)expect);
  EXPECT(o.tot.accidents[RISK_ACCIDENT_DRIFT_COLLISION] == 0, "drift collision without entering the other lane: %g",
         (double)o.tot.accidents[RISK_ACCIDENT_DRIFT_COLLISION]);
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "closed form: %.6g drift groundings a year (P not repaired in %.0f s = %.4f), %lld failure runs\n",
                        (double)expect, (double)tc, (double)NotRepaired(tc), (long long)o.fail_runs));
  /* 2. a failure counted once: one branch per region (at its exit) or one at every line give the
     same total; the sampled methods too (every failure time gives the same probability here) */
  PetscCall(Study(&Tn, &C, RISK_METHOD_DISCRETE, 1, 0, NULL, &o1));
  EXPECT(Near(o1.tot.accidents[RISK_ACCIDENT_DRIFT_GROUNDING], o.tot.accidents[RISK_ACCIDENT_DRIFT_GROUNDING], 1e-12) && o1.fail_runs > o.fail_runs,
         "branching at every line: %.15g (%lld runs) against %.15g (%lld runs)", (double)o1.tot.accidents[RISK_ACCIDENT_DRIFT_GROUNDING],
         (long long)o1.fail_runs, (double)o.tot.accidents[RISK_ACCIDENT_DRIFT_GROUNDING], (long long)o.fail_runs);
  PetscCall(Study(&Tn, &C, RISK_METHOD_DISCRETE, 1e9, 0, NULL, &o1));
  EXPECT(Near(o1.tot.accidents[RISK_ACCIDENT_DRIFT_GROUNDING], expect, 1e-12), "one branch per region: %.15g, expected %.15g",
         (double)o1.tot.accidents[RISK_ACCIDENT_DRIFT_GROUNDING], (double)expect);
  {
    /* Monte Carlo draws each ship's length, and her time in a region goes as 1/(5 + loa/200): the
       expectation over the LOA distribution (fine quadrature), which the interval must hold */
    PetscInt   nb;
    PetscReal *e, *m, *x, mean = 0;
    PetscCall(RiskDistBins(&Tn.loa, 3000, &nb, &e, &m, &x));
    for (PetscInt k = 0; k < nb; k++) mean += m[k] * (NCHECK + 1) * RISK_TEST_LINE_SPACING / (5 + x[k] / 200);
    PetscCall(PetscFree3(e, m, x));
    mean *= 2 * NREG * Q * lam / 3600 * NotRepaired(tc);
    PetscCall(Study(&Tn, &C, RISK_METHOD_MONTECARLO, 500, 0, NULL, &o1));
    EXPECT(o1.tot.accidents_ci[RISK_ACCIDENT_DRIFT_GROUNDING][0] <= mean && mean <= o1.tot.accidents_ci[RISK_ACCIDENT_DRIFT_GROUNDING][1] &&
             Near(o1.tot.accidents[RISK_ACCIDENT_DRIFT_GROUNDING], mean, 0.01),
           "Monte Carlo: %.6g [%.6g, %.6g], expected %.6g", (double)o1.tot.accidents[RISK_ACCIDENT_DRIFT_GROUNDING],
           (double)o1.tot.accidents_ci[RISK_ACCIDENT_DRIFT_GROUNDING][0], (double)o1.tot.accidents_ci[RISK_ACCIDENT_DRIFT_GROUNDING][1],
           (double)mean);
    /* a quarter of the runs branching, weighted by 4: the same expectation, a wider interval */
    fraction = 0.25;
    PetscCall(Study(&Tn, &C, RISK_METHOD_MONTECARLO, 500, 0, NULL, &o));
    fraction = 1;
    EXPECT(o.tot.accidents_ci[RISK_ACCIDENT_DRIFT_GROUNDING][0] <= mean && mean <= o.tot.accidents_ci[RISK_ACCIDENT_DRIFT_GROUNDING][1] &&
             o.fail_runs < 0.4 * o1.fail_runs,
           "Monte Carlo, a quarter of the runs failing: %.6g [%.6g, %.6g], expected %.6g; %lld failure runs against %lld",
           (double)o.tot.accidents[RISK_ACCIDENT_DRIFT_GROUNDING], (double)o.tot.accidents_ci[RISK_ACCIDENT_DRIFT_GROUNDING][0],
           (double)o.tot.accidents_ci[RISK_ACCIDENT_DRIFT_GROUNDING][1], (double)mean, (long long)o.fail_runs, (long long)o1.fail_runs);
  }

  /* 3. tugs (300-600 s, uniform) stop her: contact after 400 s, P = 2/3 */
  C.shore = 200;
  PetscCall(Study(&T, &C, RISK_METHOD_DISCRETE, 500, 0, NULL, &o));
  expect = 2 * NREG * Q * lam * t_exit / 3600 * (2.0 / 3.0);
  EXPECT(Near(o.tot.accidents[RISK_ACCIDENT_DRIFT_GROUNDING], expect, 1e-12), "with tugs: %.15g, expected %.15g",
         (double)o.tot.accidents[RISK_ACCIDENT_DRIFT_GROUNDING], (double)expect);
  /* 4. and the anchor (20 m < 7 x draught, 0.5 m/s < 2 kn; ready after 60-180 s, so by 395 s):
     P = (1 - 0.7) x 2/3 */
  C.depth = 20;
  PetscCall(Study(&T, &C, RISK_METHOD_DISCRETE, 500, 0, NULL, &o));
  EXPECT(Near(o.tot.accidents[RISK_ACCIDENT_DRIFT_GROUNDING], 0.3 * expect, 1e-12), "with tugs and anchors: %.15g, expected %.15g",
         (double)o.tot.accidents[RISK_ACCIDENT_DRIFT_GROUNDING], 0.3 * (double)expect);
  /* ... but not where she moves too fast for the anchor to hold */
  C.drift = 1.2, C.shore = 480;
  PetscCall(Study(&T, &C, RISK_METHOD_DISCRETE, 500, 0, NULL, &o));
  EXPECT(Near(o.tot.accidents[RISK_ACCIDENT_DRIFT_GROUNDING], expect, 1e-12), "drifting at 1.2 m/s the anchor does not hold: %.15g, expected %.15g",
         (double)o.tot.accidents[RISK_ACCIDENT_DRIFT_GROUNDING], (double)expect);

  /* 5. drift collisions: in the other lane (200 m wide) from 200 s to 600 s after the failure,
     never stopped before 0.2 h without tugs: candidates = rate of the other lane's ships x share
     on a collision course x 400 s */
  C.drift = 0.5, C.shore = 1000, C.depth = 1000, C.lane[0] = 100, C.lane[1] = 300;
  PetscCall(Study(&Tn, &C, RISK_METHOD_DISCRETE, 500, 0, NULL, &o));
  {
    PetscReal frac = PetscMin(1.0, (o.loa + o.loa / 6.5) / 200), rate = T.transits_per_year * T.share[RISK_SOUTH] / BOGAZ_SECONDS_PER_YEAR;
    PetscReal cand = rate * frac * 400;
    expect         = 2 * NREG * T.causation[RISK_CAUSE_DRIFT_COLLISION] * Q * lam * t_exit / 3600 * cand;
    EXPECT(Near(o.tot.accidents[RISK_ACCIDENT_DRIFT_COLLISION], expect, 1e-12), "drift collisions %.15g a year, expected %.15g",
           (double)o.tot.accidents[RISK_ACCIDENT_DRIFT_COLLISION], (double)expect);
  }

  /* 6. the failure to turn: holding her course at V, she reaches the shore d ahead after d / V;
     P = exp(-d / (V x check interval)) (the straight-line term), to the bisection's 1 % of the
     check interval in the hold */
  {
    const PetscReal dn[2] = {600, PETSC_INFINITY}, ds[2] = {1500, 900};
    const PetscInt  br[2] = {0, 1};
    PetscReal       want = 0, Tc = T.check_interval_s;
    C.bend_dist[0] = dn, C.bend_dist[1] = ds;
    PetscCall(Study(&Tn, &C, RISK_METHOD_DISCRETE, 500, 2, br, &o));
    for (int b = 0; b < 2; b++) {
      if (dn[b] < PETSC_INFINITY) want += exp(-dn[b] / (V * Tc));
      want += exp(-ds[b] / (V * Tc));
    }
    want *= T.causation[RISK_CAUSE_POWERED_GROUNDING] * Q;
    EXPECT(Near(o.tot.accidents[RISK_ACCIDENT_FAILURE_TO_TURN], want, 0.006), "failure to turn %.6g a year, straight-line term %.6g",
           (double)o.tot.accidents[RISK_ACCIDENT_FAILURE_TO_TURN], (double)want);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "failure to turn: sailed %.6g, straight-line term %.6g a year\n",
                          (double)o.tot.accidents[RISK_ACCIDENT_FAILURE_TO_TURN], (double)want));
    /* sampled: a hold drawn per ship and bend; the interval holds the term */
    PetscCall(Study(&Tn, &C, RISK_METHOD_MONTECARLO, 500, 2, br, &o1));
    EXPECT(o1.tot.accidents_ci[RISK_ACCIDENT_FAILURE_TO_TURN][0] <= want && want <= o1.tot.accidents_ci[RISK_ACCIDENT_FAILURE_TO_TURN][1],
           "Monte Carlo failure to turn %.6g [%.6g, %.6g], straight-line term %.6g", (double)o1.tot.accidents[RISK_ACCIDENT_FAILURE_TO_TURN],
           (double)o1.tot.accidents_ci[RISK_ACCIDENT_FAILURE_TO_TURN][0], (double)o1.tot.accidents_ci[RISK_ACCIDENT_FAILURE_TO_TURN][1],
           (double)want);
  }
  /* 7. without failure runs the sailed categories are not computed */
  {
    RiskStudy               S;
    RiskRegion              reg;
    RiskLine                st[2], chk = RiskTestLine(1000, 1000, 0, 1000, 750, 250);
    const RiskRegionResult *tot;
    st[0] = RiskTestLine(0, 1000, 0, 1000, 750, 250), st[1] = RiskTestLine(2000, 1000, 0, 1000, 750, 250);
    memset(&reg, 0, sizeof(reg));
    reg.ncheck = 1, reg.check = &chk, reg.length = 2000;
    C.nline = 2;
    PetscCall(RiskStudyCreate(PETSC_COMM_WORLD, &S));
    PetscCall(RiskStudySetTraffic(S, &T));
    PetscCall(RiskStudySetRegions(S, 1, &reg, st));
    PetscCall(RiskStudySetRunner(S, RiskTestDriftRunner, RiskTestHull, &C));
    PetscCall(RiskStudySetBins(S, 1, 1, 1, 1));
    PetscCall(RiskStudyRun(S));
    PetscCall(RiskStudyGetTotals(S, &tot));
    EXPECT(!(tot->accidents[RISK_ACCIDENT_DRIFT_GROUNDING] == tot->accidents[RISK_ACCIDENT_DRIFT_GROUNDING]) &&
             !(tot->accidents[RISK_ACCIDENT_FAILURE_TO_TURN] == tot->accidents[RISK_ACCIDENT_FAILURE_TO_TURN]) &&
             tot->accidents_sum == tot->accidents_sum,
           "without failure runs: drift grounding %g, failure to turn %g (NaN expected), total %g",
           (double)tot->accidents[RISK_ACCIDENT_DRIFT_GROUNDING], (double)tot->accidents[RISK_ACCIDENT_FAILURE_TO_TURN], (double)tot->accidents_sum);
    PetscCall(RiskStudyDestroy(&S));
  }
  PetscCall(RiskTrafficDestroy(&T));
  PetscCall(RiskTrafficDestroy(&Tn));
  PetscFunctionReturn(0);
}

BOGAZ_TEST_MAIN(Run)

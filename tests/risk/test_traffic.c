/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Traffic description: the Bosphorus file, distribution bins and quantiles, bad files refused. */
#include "bogaz_risk.h"
#include "bogaz_test.h"
#include "risk_test.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

/* The Bosphorus traffic file with one textual substitution. */
static PetscErrorCode Variant(const char *from, const char *to, char path[], size_t len)
{
  const char *subs[] = {from, to, NULL};
  PetscFunctionBegin;
  PetscCall(RiskTestTrafficVariant(subs, path, len));
  PetscFunctionReturn(0);
}

static PetscErrorCode Run(void)
{
  RiskTraffic T;
  char        path[256];

  PetscFunctionBegin;
  PetscCall(RiskTrafficLoad(BOGAZ_DATADIR "/bosphorus/traffic.json", &T));
  EXPECT(T.transits_per_year == 50000, "Q = %g", (double)T.transits_per_year);
  EXPECT(T.share[RISK_NORTH] == 0.5 && T.share[RISK_SOUTH] == 0.5, "direction shares");
  EXPECT(T.speed_kn[RISK_NORTH] == 12 && T.speed_kn[RISK_SOUTH] == 8, "calm-water speeds 12/8 kn");
  EXPECT(T.loa.lo == 50 && T.loa.hi == 200, "LOA support [%g, %g]", (double)T.loa.lo, (double)T.loa.hi);
  EXPECT(T.ntype == 2 && !strcmp(T.type_name[0], "tanker") && T.type_share[0] == 0.10, "ship types");
  EXPECT(T.causation[RISK_CAUSE_HEAD_ON] == 4.9e-5 && T.causation[RISK_CAUSE_POWERED_GROUNDING] == 1.6e-4, "IALA causation factors");
  EXPECT(T.have_sog && T.sog_kn[RISK_NORTH].mean == 9.0 && T.sog_kn[RISK_SOUTH].sd == 1.0, "transit speeds over ground");
  EXPECT(T.failures.have && T.failures.blackout_per_hour == 1.1416e-4 && T.failures.repair_loc_h == 0.2 && T.failures.anchor_probability == 0.7 &&
           T.failures.tug && T.failures.tug_response_s.hi == 600 && T.failures.windage,
         "failures: blackout %g /h, repair loc %g h, anchor %g, tug %d", (double)T.failures.blackout_per_hour, (double)T.failures.repair_loc_h,
         (double)T.failures.anchor_probability, (int)T.failures.tug);
  /* bins: masses sum to 1, nodes inside their bins, quantile inverts the CDF */
  {
    const RiskDist *d[5] = {&T.loa, &T.entrance[0], &T.epsilon, &T.tau, &T.entrance[1]};
    for (int k = 0; k < 5; k++) {
      PetscInt   n;
      PetscReal *e, *m, *x, sum = 0;
      PetscCall(RiskDistBins(d[k], 7, &n, &e, &m, &x));
      for (PetscInt i = 0; i < n; i++) {
        sum += m[i];
        EXPECT(x[i] >= e[i] && x[i] <= e[i + 1], "distribution %d bin %" PetscInt_FMT ": node %g outside [%g, %g]", k, i, (double)x[i], (double)e[i],
               (double)e[i + 1]);
      }
      EXPECT(PetscAbsReal(sum - 1) < 1e-12, "distribution %d: bin masses sum to %.15g", k, (double)sum);
      for (PetscReal u = 0.05; u < 1; u += 0.1) {
        PetscReal q = RiskDistQuantile(d[k], u);
        EXPECT(PetscAbsReal(RiskDistCDF(d[k], q) - u) < 1e-9, "distribution %d: CDF(quantile(%g)) = %g", k, (double)u, (double)RiskDistCDF(d[k], q));
      }
      PetscCall(PetscFree3(e, m, x));
    }
  }
  /* a truncated normal's CDF: symmetric truncation keeps the median at the mean */
  EXPECT(PetscAbsReal(RiskDistCDF(&T.epsilon, 1.0) - 0.5) < 1e-12, "median of epsilon %g", (double)RiskDistCDF(&T.epsilon, 1.0));
  PetscCall(RiskTrafficSetTransits(&T, 1000));
  EXPECT(T.transits_per_year == 1000, "SetTransits");
  EXPECT_ERROR(PETSC_ERR_ARG_OUTOFRANGE, RiskTrafficSetTransits(&T, -5));
  PetscCall(RiskTrafficDestroy(&T));

  /* bad files: each refused with a message */
  {
    /* from, to, what the message must name */
    const char *cases[][3] = {
      {"\"transits_per_year\": 50000", "\"transits_per_year\": -50000", "transits_per_year"},
      {"\"transits_per_year\": 50000", "\"transits_per_year\": \"many\"", "transits_per_year"},
      {"[0.22, 0.26, 0.20, 0.14, 0.10, 0.08]", "[0.22, 0.26, 0.20, 0.14, 0.10, 0.18]", "loa_m.probabilities"},
      {"[0.22, 0.26, 0.20, 0.14, 0.10, 0.08]", "[0.22, 0.26, 0.20, 0.14, 0.18]", "loa_m"},
      {"[50, 75, 100", "[30, 75, 100", "loa_m"},
      {"\"north\": 0.5, \"south\": 0.5", "\"north\": 0.7, \"south\": 0.5", "direction_share"},
      {"\"type\": \"normal\", \"mean\": 1.0, \"sd\": 0.1", "\"type\": \"normal\", \"mean\": 1.0, \"sd\": -0.1", "epsilon.sd"},
      {"\"type\": \"normal\", \"mean\": 1.0", "\"type\": \"lognormal\", \"mean\": 1.0", "epsilon.type"},
      {"\"format\": \"bogaz-traffic\"", "\"format\": \"other\"", "format"},
      {"\"format_version\": 2", "\"format_version\": 7", "version 7"},
      {"\"epsilon\":", "\"epsilonx\":", "epsilon"},
      {"\"head_on\": 4.9e-5", "\"head_on\": 4.9", "causation.head_on"},
      {"\"drift_collision\": 1.3e-4", "\"drift_collision\": 1.3", "causation.drift_collision"},
      {"\"position_check_interval_s\": 180,", "\"position_check_interval_s\": 180,,", "not valid JSON"},
      /* the transit speeds and the failures (format version 2): each bad member named */
      {"\"mean\": 9.0, \"sd\": 0.8", "\"mean\": 9.0, \"sd\": 0", "speed_over_ground_kn.north.sd"},
      {"\"speed_over_ground_kn\": {", "\"speed_over_ground_knx\": {", "speed_over_ground_kn"},
      {"\"failures\": {", "\"failuresx\": {", "failures"},
      {"\"blackout_per_hour\": {\"value\": 1.1416e-4", "\"blackout_per_hour\": {\"value\": -1", "failures.blackout_per_hour.value"},
      {"\"steering_per_hour\": {\"value\": 5.0e-5, \"source\"", "\"steering_per_hour\": {\"value\": 5.0e-5, \"sourcex\"",
       "failures.steering_per_hour.source"},
      {"\"stuck\": 0.75", "\"stuck\": 0.95", "failures.steering_modes"},
      {"\"engine_stop_s\": {\"type\": \"uniform\", \"min\": 30", "\"engine_stop_s\": {\"type\": \"uniform\", \"min\": -30", "failures.engine_stop_s"},
      {"\"type\": \"lognormal\"", "\"type\": \"normal\"", "failures.repair_time_h.type"},
      {"\"s\": 0.95", "\"s\": -0.95", "failures.repair_time_h.s"},
      {"\"scale\": 0.85", "\"scale\": 0", "failures.repair_time_h.scale"},
      {"\"probability\": {\"value\": 0.7", "\"probability\": {\"value\": 1.7", "failures.anchoring.probability"},
      {"\"max_depth_per_draught\": {\"value\": 7", "\"max_depth_per_draught\": {\"value\": \"seven\"", "failures.anchoring.max_depth_per_draught"},
      {"\"delay_s\": {\"type\": \"uniform\", \"min\": 60", "\"delay_s\": {\"type\": \"uniform\", \"min\": 260", "failures.anchoring.delay_s"},
      {"\"min\": 300, \"max\": 600", "\"min\": 300, \"max\": 9000", "failures.tug_response_s"},
      {"\"windage\": true", "\"windage\": 1", "failures.windage"},
    };
    for (size_t c = 0; c < sizeof(cases) / sizeof(cases[0]); c++) {
      PetscErrorCode ierr;
      char          *msg = NULL;
      PetscCall(Variant(cases[c][0], cases[c][1], path, sizeof(path)));
      PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
      ierr = RiskTrafficLoad(path, &T);
      PetscCall(PetscPopErrorHandler());
      if (ierr) PetscErrorMessage(ierr, NULL, &msg);
      EXPECT(ierr == PETSC_ERR_FILE_UNEXPECTED, "bad traffic file %zu (%s -> %s) gave error %d", c, cases[c][0], cases[c][1], (int)ierr);
      EXPECT(msg && strstr(msg, cases[c][2]), "bad traffic file %zu (%s -> %s): the message '%s' does not name %s", c, cases[c][0], cases[c][1],
             msg ? msg : "", cases[c][2]);
      RiskTrafficDestroy(&T);
      unlink(path);
    }
  }
  /* a version 1 file (no speeds, no failures) is still read */
  PetscCall(Variant("\"format_version\": 2", "\"format_version\": 1", path, sizeof(path)));
  PetscCall(RiskTrafficLoad(path, &T));
  EXPECT(!T.have_sog && !T.failures.have, "a version 1 file read with speeds %d, failures %d", (int)T.have_sog, (int)T.failures.have);
  PetscCall(RiskTrafficDestroy(&T));
  unlink(path);
  EXPECT_ERROR(PETSC_ERR_FILE_OPEN, RiskTrafficLoad("no-such-traffic.json", &T));
  PetscFunctionReturn(0);
}

BOGAZ_TEST_MAIN(Run)

/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A study of a strait with more regions than any fixed table would hold: the three methods, the report's writers, and the accident types against the
   causation factors. */
#include "bogaz_risk.h"
#include "bogaz_test.h"
#include "risk_test.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define NREG   70
#define NCHECK 2

/* The ships drift across the strait with the handling and delay errors (no drift on average),
   more in the later regions, so that the regions differ and the spread grows until some ground. */
static PetscErrorCode Runner(void *ctx, PetscInt dir, PetscInt region, PetscReal loa, PetscReal x_in, PetscReal heading, PetscReal sog, PetscReal eps,
                             PetscReal tau, RiskRun *run)
{
  PetscReal drift = (60 + region) * (eps - 1) + 0.5 * (tau - 19.5);
  (void)ctx, (void)heading, (void)sog;
  RiskTestRun(dir, NCHECK + 1, loa, x_in, -drift, run);
  return 0;
}

static RiskRegion reg[NREG];
static RiskLine   st[NREG + 1], chk[NREG][NCHECK];
/* failures: a disabled ship drifts 0.4 m/s onto the shore 600 m away; the bend of region 5 is 300 m
   (north) and 450 m (south) ahead */
static const PetscReal bend_n[1] = {300}, bend_s[1] = {450};
static RiskTestStrait  strait = {NCHECK + 1, 0.4, 600, {-1, -1}, 1000, {bend_n, bend_s}};

static PetscErrorCode Study(const RiskTraffic *T, RiskMethod m, RiskStudy *study)
{
  RiskStudy S;

  PetscFunctionBegin;
  for (PetscInt r = 0; r <= NREG; r++) st[r] = RiskTestLine(1000.0 * r, 1000, 250, 750, 580, 420);
  for (PetscInt r = 0; r < NREG; r++) {
    for (PetscInt k = 0; k < NCHECK; k++) chk[r][k] = RiskTestLine(1000.0 * r + 333.0 * (k + 1), 1000, 250, 750, 580, 420);
    memset(&reg[r], 0, sizeof(reg[r]));
    PetscCall(PetscSNPrintf(reg[r].name, sizeof(reg[r].name), "region %02d", (int)r));
    reg[r].ncheck = NCHECK;
    reg[r].check  = chk[r];
    reg[r].length = 1000;
  }
  PetscCall(RiskStudyCreate(PETSC_COMM_WORLD, &S));
  PetscCall(RiskStudySetTraffic(S, T));
  PetscCall(RiskStudySetRegions(S, NREG, reg, st));
  PetscCall(RiskStudySetRunner(S, Runner, RiskTestHull, &strait));
  PetscCall(RiskStudySetFailureRunner(S, RiskTestFail));
  {
    /* a bend in region 5: failure-to-turn groundings there */
    const PetscInt br[1] = {5};
    PetscCall(RiskStudySetBends(S, 1, br, bend_n, bend_s));
  }
  PetscCall(RiskStudySetMethod(S, m));
  PetscCall(RiskStudySetBins(S, 2, 3, 5, 2));
  PetscCall(RiskStudySetSamples(S, 400, 9));
  PetscCall(RiskStudyRun(S));
  *study = S;
  PetscFunctionReturn(0);
}

/* x and y agree to the precision cJSON prints (it accepts 15 digits when they read back within an
   ulp or so). */
static PetscBool Same(double x, double y)
{
  return (PetscBool)(x == y || PetscAbsReal(x - y) <= 4 * PETSC_MACHINE_EPSILON * PetscMax(PetscAbsReal(x), PetscAbsReal(y)));
}

/* The report of a study of NREG regions: the table has a row per region and ranks them, the JSON
   summary gives back every figure (NaN as null), the CSV has a row per region. */
static PetscErrorCode CheckReport(RiskStudy S)
{
  RiskReport              rep;
  const RiskRegionResult *res, *tot;
  PetscInt                n;
  FILE                   *fp;
  char                    line[4096];

  PetscFunctionBegin;
  PetscCall(RiskStudyGetRegionResults(S, &n, &res));
  PetscCall(RiskStudyGetTotals(S, &tot));
  PetscCall(RiskReportCreate(S, NULL, &rep));
  PetscCall(RiskReportSetElapsed(rep, 1.5));
  /* the table */
  fp = tmpfile();
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "no temporary file");
  PetscCall(RiskReportWriteTable(rep, fp));
  rewind(fp);
  {
    PetscInt rows = 0, ranked = 0;
    char     want[32];
    while (fgets(line, sizeof(line), fp)) {
      PetscInt r;
      char     name[64];
      if (sscanf(line, "%" PetscInt_FMT " region %63s", &r, name) == 2) {
        PetscCall(PetscSNPrintf(want, sizeof(want), "%02d", (int)rows));
        EXPECT(r == rows && !strcmp(name, want), "table row %" PetscInt_FMT ": region %" PetscInt_FMT " %s", rows, r, name);
        rows++;
      }
      if (!strncmp(line, "ranked by ", 10)) ranked++;
    }
    EXPECT(rows == NREG && ranked == 2, "the table has %" PetscInt_FMT " region rows (want %d) and %" PetscInt_FMT " rankings (want 2)", rows, NREG,
           ranked);
  }
  fclose(fp);
  /* the JSON summary */
  fp = tmpfile();
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "no temporary file");
  PetscCall(RiskReportWriteJSON(rep, fp));
  {
    long   len = ftell(fp);
    char  *text;
    cJSON *root, *regions;
    PetscCall(PetscMalloc1(len + 1, &text));
    rewind(fp);
    EXPECT(fread(text, 1, (size_t)len, fp) == (size_t)len, "cannot read the JSON summary back");
    text[len] = 0;
    root      = cJSON_Parse(text);
    EXPECT(root != NULL, "the JSON summary does not parse");
    regions = cJSON_GetObjectItemCaseSensitive(root, "regions");
    EXPECT(cJSON_GetArraySize(regions) == NREG, "the JSON summary has %d regions (want %d)", cJSON_GetArraySize(regions), NREG);
    for (PetscInt r = 0; r < n && r < cJSON_GetArraySize(regions); r++) {
      cJSON *o = cJSON_GetArrayItem(regions, (int)r), *acc = cJSON_GetObjectItemCaseSensitive(o, "accidents_per_year"),
            *ci  = cJSON_GetObjectItemCaseSensitive(o, "grounding_interval");
      double xi  = cJSON_GetNumberValue(cJSON_GetObjectItemCaseSensitive(o, "collision")),
             ftt = cJSON_GetNumberValue(cJSON_GetObjectItemCaseSensitive(acc, "failure_to_turn"));
      double pgn = cJSON_GetNumberValue(cJSON_GetObjectItemCaseSensitive(o, "p_ground_north"));
      cJSON *lo  = cJSON_GetArrayItem(ci, 0);
      EXPECT(Same(xi, res[r].xi) && Same(ftt, res[r].accidents[RISK_ACCIDENT_FAILURE_TO_TURN]) && Same(pgn, res[r].p_ground[0]),
             "region %" PetscInt_FMT ": the JSON gives collision %.17g, failure to turn %.17g, P(ground) north %.17g for %.17g, %.17g, %.17g", r, xi,
             ftt, pgn, (double)res[r].xi, (double)res[r].accidents[RISK_ACCIDENT_FAILURE_TO_TURN], (double)res[r].p_ground[0]);
      EXPECT(res[r].lambda_sum_ci[0] == res[r].lambda_sum_ci[0] ? (int)Same(cJSON_GetNumberValue(lo), res[r].lambda_sum_ci[0]) : cJSON_IsNull(lo),
             "region %" PetscInt_FMT ": grounding interval %.17g in the JSON for %.17g", r, cJSON_GetNumberValue(lo),
             (double)res[r].lambda_sum_ci[0]);
    }
    {
      cJSON *t = cJSON_GetObjectItemCaseSensitive(root, "totals");
      EXPECT(Same(cJSON_GetNumberValue(cJSON_GetObjectItemCaseSensitive(t, "accidents_total")), tot->accidents_sum),
             "the JSON's total accidents %.17g for %.17g", cJSON_GetNumberValue(cJSON_GetObjectItemCaseSensitive(t, "accidents_total")),
             (double)tot->accidents_sum);
      EXPECT(cJSON_IsNull(cJSON_GetObjectItemCaseSensitive(root, "scenario")) && cJSON_IsNull(cJSON_GetObjectItemCaseSensitive(root, "autopilot")),
             "a study without a strait has no scenario and no autopilot (null)");
    }
    cJSON_Delete(root);
    PetscCall(PetscFree(text));
  }
  fclose(fp);
  /* the CSV */
  fp = tmpfile();
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "no temporary file");
  PetscCall(RiskReportWriteCSV(rep, fp));
  rewind(fp);
  {
    PetscInt rows = -1;
    while (fgets(line, sizeof(line), fp)) rows++;
    EXPECT(rows == NREG, "the CSV has %" PetscInt_FMT " rows (want %d)", rows, NREG);
  }
  fclose(fp);
  /* the GeoJSON needs the strait's polygons */
  fp = tmpfile();
  EXPECT_ERROR(PETSC_ERR_ARG_WRONGSTATE, RiskReportWriteGeoJSON(rep, fp));
  fclose(fp);
  PetscCall(RiskReportDestroy(&rep));
  PetscFunctionReturn(0);
}

static PetscErrorCode Run(void)
{
  RiskTraffic T;

  PetscFunctionBegin;
  PetscCall(RiskTrafficLoad(BOGAZ_DATADIR "/bosphorus/traffic.json", &T));
  for (int m = RISK_METHOD_DISCRETE; m <= RISK_METHOD_LHS; m++) {
    RiskStudy               S;
    const RiskRegionResult *res;
    PetscInt                n, nground = 0;
    PetscReal               bal[2][3];

    PetscCall(Study(&T, (RiskMethod)m, &S));
    PetscCall(RiskStudyGetRegionResults(S, &n, &res));
    PetscCall(RiskStudyGetBalance(S, bal));
    EXPECT(n == NREG, "%s: %" PetscInt_FMT " regions, not %d", RiskMethodName((RiskMethod)m), n, NREG);
    for (int dir = 0; dir < 2; dir++)
      EXPECT(PetscAbsReal(bal[dir][0] - bal[dir][1] - bal[dir][2]) < 1e-10 && PetscAbsReal(bal[dir][0] - 1) < 1e-10,
             "%s dir %d: entered %.15g, grounded %.15g, exited %.15g", RiskMethodName((RiskMethod)m), dir, (double)bal[dir][0], (double)bal[dir][1],
             (double)bal[dir][2]);
    for (PetscInt r = 0; r < n; r++) nground += res[r].p_ground[0] > 0 || res[r].p_ground[1] > 0;
    EXPECT(nground > 10, "%s: ships ground in only %" PetscInt_FMT " of %d regions: the test would not test grounding", RiskMethodName((RiskMethod)m),
           nground, NREG);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s: %d regions, ships ground in %" PetscInt_FMT "; P(ground) north %.4f, south %.4f\n",
                          RiskMethodName((RiskMethod)m), NREG, nground, (double)bal[0][1], (double)bal[1][1]));
    PetscCall(CheckReport(S));
    PetscCall(RiskStudyDestroy(&S));
  }
  /* the accident types and the causation factors are two lists: failure to turn at a bend is an
     accident type whose causation factor is the powered-grounding one, not the crossing/bend
     collisions' */
  EXPECT(!strcmp(RiskAccidentName(RISK_ACCIDENT_FAILURE_TO_TURN), "failure_to_turn") &&
           !strcmp(RiskAccidentName(RISK_ACCIDENT_POWERED_GROUNDING), "powered_grounding"),
         "accident names %s, %s", RiskAccidentName(RISK_ACCIDENT_FAILURE_TO_TURN), RiskAccidentName(RISK_ACCIDENT_POWERED_GROUNDING));
  EXPECT(!strcmp(RiskCauseName(RISK_CAUSE_CROSSING_BEND), "crossing_bend") &&
           !strcmp(RiskCauseName(RISK_CAUSE_POWERED_GROUNDING), "powered_grounding"),
         "causation keys %s, %s", RiskCauseName(RISK_CAUSE_CROSSING_BEND), RiskCauseName(RISK_CAUSE_POWERED_GROUNDING));
  {
    RiskStudy               S;
    const RiskRegionResult *res;
    PetscInt                n;
    PetscReal               ftt[3], pg[3];
    const PetscReal         cross = T.causation[RISK_CAUSE_CROSSING_BEND], ground = T.causation[RISK_CAUSE_POWERED_GROUNDING];
    for (int k = 0; k < 3; k++) {
      T.causation[RISK_CAUSE_CROSSING_BEND]     = k == 1 ? 0.5 : cross;
      T.causation[RISK_CAUSE_POWERED_GROUNDING] = k == 2 ? 2 * ground : ground;
      PetscCall(Study(&T, RISK_METHOD_DISCRETE, &S));
      PetscCall(RiskStudyGetRegionResults(S, &n, &res));
      ftt[k] = res[5].accidents[RISK_ACCIDENT_FAILURE_TO_TURN];
      pg[k]  = res[5].accidents[RISK_ACCIDENT_POWERED_GROUNDING];
      for (PetscInt r = 0; r < n; r++)
        EXPECT(r == 5 || res[r].accidents[RISK_ACCIDENT_FAILURE_TO_TURN] == 0, "failure to turn in region %" PetscInt_FMT " without a bend: %g", r,
               (double)res[r].accidents[RISK_ACCIDENT_FAILURE_TO_TURN]);
      PetscCall(RiskStudyDestroy(&S));
    }
    T.causation[RISK_CAUSE_CROSSING_BEND]     = cross;
    T.causation[RISK_CAUSE_POWERED_GROUNDING] = ground;
    EXPECT(ftt[0] > 0 && ftt[1] == ftt[0] && ftt[2] == 2 * ftt[0] && pg[2] == 2 * pg[0],
           "failure to turn at the bend %g per year: %g with the crossing/bend factor changed (want the same), %g with the powered-grounding factor "
           "doubled (want %g)",
           (double)ftt[0], (double)ftt[1], (double)ftt[2], (double)(2 * ftt[0]));
  }
  PetscCall(RiskTrafficDestroy(&T));
  PetscFunctionReturn(0);
}

BOGAZ_TEST_MAIN(Run)

/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The reports of a risk study: HDF5 ("bogaz-risk"), JSON summary, CSV, GeoJSON and the table, all made from the study's and the strait's getters. */
#include "bogaz_risk.h"
#include "bogaz_support.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <string.h>

struct _p_RiskReport {
  RiskStudy  study;
  RiskStrait strait; /* NULL: regions set by hand, no scenario and no polygons */
  PetscReal  seconds;
  /* what the objects hold, read at RiskReportCreate */
  PetscInt                nreg;
  const RiskRegion       *region;
  const RiskRegionResult *res, *tot;
  const RiskTraffic      *traffic;
  RiskMethod              method;
  RiskShape               shape;
  PetscInt                bins[4], nsamples;
  PetscInt64              seed, runs, fail_runs;
  const char             *scenario, *name, *kind, *autopilot; /* NULL without a strait */
  PetscReal               entry_time, deta;                   /* NAN for a steady scenario / without a strait */
};

PetscErrorCode RiskReportCreate(RiskStudy study, RiskStrait strait, RiskReport *report)
{
  RiskReport R;
  PetscInt   n;

  PetscFunctionBegin;
  PetscCall(PetscNew(&R));
  R->study      = study;
  R->strait     = strait;
  R->entry_time = NAN;
  R->deta       = NAN;
  PetscCall(RiskStudyGetRegions(study, &R->nreg, &R->region));
  PetscCall(RiskStudyGetRegionResults(study, &n, &R->res));
  PetscCheck(R->res && n == R->nreg, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONGSTATE, "the study has no results to report: run it first (RiskStudyRun)");
  PetscCall(RiskStudyGetTotals(study, &R->tot));
  PetscCall(RiskStudyGetTraffic(study, &R->traffic));
  PetscCall(RiskStudyGetMethod(study, &R->method));
  PetscCall(RiskStudyGetShape(study, &R->shape));
  PetscCall(RiskStudyGetBins(study, &R->bins[0], &R->bins[1], &R->bins[2], &R->bins[3]));
  PetscCall(RiskStudyGetSamples(study, &R->nsamples, &R->seed));
  PetscCall(RiskStudyGetRunCount(study, &R->runs));
  PetscCall(RiskStudyGetFailureRunCount(study, &R->fail_runs));
  if (strait) {
    PetscCall(RiskStraitGetScenario(strait, &R->scenario, &R->name, &R->kind, &R->entry_time, &R->deta));
    PetscCall(RiskStraitGetAutopilot(strait, &R->autopilot));
  }
  *report = R;
  PetscFunctionReturn(0);
}

PetscErrorCode RiskReportSetElapsed(RiskReport R, PetscReal seconds)
{
  PetscFunctionBegin;
  R->seconds = seconds;
  PetscFunctionReturn(0);
}

PetscErrorCode RiskReportDestroy(RiskReport *report)
{
  PetscFunctionBegin;
  if (!report || !*report) PetscFunctionReturn(0);
  PetscCall(PetscFree(*report));
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------ figures */

/* A ship type's part of a region's figures. The types of the traffic file sail alike (the same
   LOA mix, speeds, pilots and causation factors), so a type of share s takes s of the one-ship
   figures (ramming/grounding, failure to turn, powered grounding, drift grounding) and is involved
   in 1 - (1 - s)^2 of the two-ship ones (collision, head-on, overtaking, drift collision).
   out: xi involving, Lambda north, Lambda south, accidents by RiskAccident, accidents in all (the
   types computed). */
#define NTYPEFIG (4 + RISK_NACCIDENT)
static void TypeFigures(const RiskRegionResult *x, PetscReal s, PetscReal out[NTYPEFIG])
{
  const PetscReal two     = 1 - (1 - s) * (1 - s);
  out[0]                  = two * x->xi;
  out[1]                  = s * x->lambda[0];
  out[2]                  = s * x->lambda[1];
  out[3 + RISK_NACCIDENT] = 0;
  for (int c = 0; c < RISK_NACCIDENT; c++) {
    PetscBool pair = (PetscBool)(c == RISK_ACCIDENT_HEAD_ON || c == RISK_ACCIDENT_OVERTAKING || c == RISK_ACCIDENT_DRIFT_COLLISION);
    out[3 + c]     = (pair ? two : s) * x->accidents[c];
    if (out[3 + c] == out[3 + c]) out[3 + RISK_NACCIDENT] += out[3 + c];
  }
}

/* The method and its settings, in words: "linear shape, bins 6,5,5,3" or "2000 samples, seed 7". */
static PetscErrorCode MethodDetail(RiskReport R, char buf[], size_t len)
{
  PetscFunctionBegin;
  if (R->method == RISK_METHOD_DISCRETE)
    PetscCall(PetscSNPrintf(buf, len, "%s shape, bins %" PetscInt_FMT ",%" PetscInt_FMT ",%" PetscInt_FMT ",%" PetscInt_FMT, RiskShapeName(R->shape),
                            R->bins[0], R->bins[1], R->bins[2], R->bins[3]));
  else PetscCall(PetscSNPrintf(buf, len, "%" PetscInt_FMT " samples per direction, seed %lld", R->nsamples, (long long)R->seed));
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------ JSON */

/* Print a JSON document (to be replaced by the support library's writer). */
static void AddString(cJSON *o, const char *key, const char *s)
{
  if (s) cJSON_AddStringToObject(o, key, s);
  else cJSON_AddNullToObject(o, key);
}

/* [lo, hi] (null where NaN) */
static void AddInterval(cJSON *o, const char *key, const PetscReal ci[2])
{
  const double v[2] = {(double)ci[0], (double)ci[1]};
  cJSON_AddItemToObject(o, key, cJSON_CreateDoubleArray(v, 2));
}

/* The figures of a region or of the whole strait, as members of o. */
static void JsonFigures(cJSON *o, RiskReport R, const RiskRegionResult *x)
{
  const RiskTraffic *T = R->traffic;
  cJSON             *a, *t;

  cJSON_AddNumberToObject(o, "collision", x->xi);
  AddInterval(o, "collision_interval", x->xi_ci);
  cJSON_AddNumberToObject(o, "grounding", x->lambda_sum);
  cJSON_AddNumberToObject(o, "grounding_north", x->lambda[0]);
  cJSON_AddNumberToObject(o, "grounding_south", x->lambda[1]);
  AddInterval(o, "grounding_interval", x->lambda_sum_ci);
  cJSON_AddNumberToObject(o, "xi_over_lambda", x->lambda_sum > 0 ? x->xi / x->lambda_sum : NAN);
  cJSON_AddNumberToObject(o, "accidents_total", x->accidents_sum);
  AddInterval(o, "accidents_total_interval", x->accidents_sum_ci);
  a = cJSON_AddObjectToObject(o, "accidents_per_year");
  for (int c = 0; c < RISK_NACCIDENT; c++) cJSON_AddNumberToObject(a, RiskAccidentName((RiskAccident)c), x->accidents[c]);
  a = cJSON_AddObjectToObject(o, "accidents_interval");
  for (int c = 0; c < RISK_NACCIDENT; c++) AddInterval(a, RiskAccidentName((RiskAccident)c), x->accidents_ci[c]);
  a = cJSON_AddObjectToObject(o, "accidents_by_direction");
  for (int dir = 0; dir < 2; dir++) {
    cJSON *d = cJSON_AddObjectToObject(a, dir ? "south" : "north");
    for (int c = 0; c < RISK_NACCIDENT; c++) cJSON_AddNumberToObject(d, RiskAccidentName((RiskAccident)c), x->accidents_dir[dir][c]);
  }
  a = cJSON_AddArrayToObject(o, "by_ship_type");
  for (PetscInt k = 0; k < T->ntype; k++) {
    PetscReal f[NTYPEFIG];
    cJSON    *acc;
    TypeFigures(x, T->type_share[k], f);
    t = cJSON_CreateObject();
    cJSON_AddItemToArray(a, t);
    cJSON_AddStringToObject(t, "name", T->type_name[k]);
    cJSON_AddNumberToObject(t, "share", T->type_share[k]);
    cJSON_AddNumberToObject(t, "collision_involving", f[0]);
    cJSON_AddNumberToObject(t, "grounding", f[1] + f[2]);
    cJSON_AddNumberToObject(t, "accidents_involving", f[3 + RISK_NACCIDENT]);
    acc = cJSON_AddObjectToObject(t, "accidents_per_year");
    for (int c = 0; c < RISK_NACCIDENT; c++) cJSON_AddNumberToObject(acc, RiskAccidentName((RiskAccident)c), f[3 + c]);
  }
}

PetscErrorCode RiskReportWriteJSON(RiskReport R, FILE *fp)
{
  cJSON *root = cJSON_CreateObject(), *regions, *tot;

  PetscFunctionBegin;
  cJSON_AddStringToObject(root, "format", "bogaz-risk-summary");
  cJSON_AddNumberToObject(root, "format_version", RISK_SUMMARY_FORMAT_VERSION);
  AddString(root, "scenario", R->scenario);
  AddString(root, "scenario_name", R->name);
  AddString(root, "scenario_kind", R->kind);
  cJSON_AddNumberToObject(root, "entry_time_s", R->entry_time);
  cJSON_AddNumberToObject(root, "delta_eta_m", R->deta);
  cJSON_AddStringToObject(root, "method", RiskMethodName(R->method));
  cJSON_AddStringToObject(root, "shape", RiskShapeName(R->shape));
  {
    const int b[4] = {(int)R->bins[0], (int)R->bins[1], (int)R->bins[2], (int)R->bins[3]};
    cJSON_AddItemToObject(root, "bins", cJSON_CreateIntArray(b, 4));
  }
  cJSON_AddNumberToObject(root, "samples", (double)R->nsamples);
  cJSON_AddNumberToObject(root, "seed", (double)R->seed);
  AddString(root, "autopilot", R->autopilot);
  cJSON_AddStringToObject(root, "traffic", R->traffic->name);
  cJSON_AddNumberToObject(root, "transits_per_year", R->traffic->transits_per_year);
  cJSON_AddNumberToObject(root, "runs", (double)R->runs);
  cJSON_AddNumberToObject(root, "failure_runs", (double)R->fail_runs);
  {
    /* the failure model the figures rest on */
    const RiskFailures *F = &R->traffic->failures;
    cJSON              *fo;
    if (F->have) {
      fo = cJSON_AddObjectToObject(root, "failures");
      cJSON_AddNumberToObject(fo, "blackout_per_hour", F->blackout_per_hour);
      cJSON_AddNumberToObject(fo, "steering_per_hour", F->steering_per_hour);
      cJSON_AddNumberToObject(fo, "anchor_probability", F->anchor_probability);
      cJSON_AddBoolToObject(fo, "tug", F->tug);
      cJSON_AddBoolToObject(fo, "windage", F->windage);
    } else cJSON_AddNullToObject(root, "failures");
  }
  cJSON_AddNumberToObject(root, "seconds", round(1000 * R->seconds) / 1000);
  regions = cJSON_AddArrayToObject(root, "regions");
  for (PetscInt r = 0; r < R->nreg; r++) {
    const RiskRegionResult *x = &R->res[r];
    cJSON                  *o = cJSON_CreateObject();
    cJSON_AddItemToArray(regions, o);
    cJSON_AddNumberToObject(o, "index", (double)r);
    cJSON_AddStringToObject(o, "name", R->region[r].name);
    cJSON_AddNumberToObject(o, "p_ground_north", x->p_ground[0]);
    cJSON_AddNumberToObject(o, "p_ground_south", x->p_ground[1]);
    cJSON_AddNumberToObject(o, "p_overlap", x->p_overlap);
    JsonFigures(o, R, x);
  }
  tot = cJSON_AddObjectToObject(root, "totals");
  JsonFigures(tot, R, R->tot);
  {
    /* the one-ship accidents of each LOA class and direction, over the whole strait */
    PetscInt         nloa;
    const PetscReal *acc, *edges;
    cJSON           *cl = cJSON_AddArrayToObject(tot, "by_loa_class");
    PetscCall(RiskStudyGetClassAccidents(R->study, &nloa, &acc));
    PetscCall(RiskStudyGetClassResults(R->study, NULL, &edges, NULL, NULL));
    for (PetscInt l = 0; l < nloa; l++) {
      cJSON *c = cJSON_CreateObject();
      cJSON_AddItemToArray(cl, c);
      cJSON_AddNumberToObject(c, "loa_min_m", edges[l]);
      cJSON_AddNumberToObject(c, "loa_max_m", edges[l + 1]);
      for (int dir = 0; dir < 2; dir++) {
        cJSON *d = cJSON_AddObjectToObject(c, dir ? "south" : "north");
        for (int a = 0; a < RISK_NACCIDENT; a++) {
          PetscReal sum = 0;
          for (PetscInt r = 0; r < R->nreg; r++) sum += acc[((dir * nloa + l) * R->nreg + r) * RISK_NACCIDENT + a];
          cJSON_AddNumberToObject(d, RiskAccidentName((RiskAccident)a), sum);
        }
      }
    }
  }
  PetscCall(BogazJsonWrite(fp, root));
  cJSON_Delete(root);
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------ CSV and GeoJSON */

PetscErrorCode RiskReportWriteCSV(RiskReport R, FILE *fp)
{
  PetscFunctionBegin;
  fprintf(fp, "index,name,collision_xi,collision_lo,collision_hi,grounding_lambda_north,grounding_lambda_south,p_ground_north,p_ground_south,p_"
              "overlap");
  for (int c = 0; c < RISK_NACCIDENT; c++) fprintf(fp, ",%s_per_year", RiskAccidentName((RiskAccident)c));
  fprintf(fp, ",accidents_total_per_year\n");
  for (PetscInt r = 0; r < R->nreg; r++) {
    const RiskRegionResult *x = &R->res[r];
    fprintf(fp, "%" PetscInt_FMT ",\"", r);
    for (const char *c = R->region[r].name; *c; c++) { /* RFC 4180 quoting */
      if (*c == '"') fputc('"', fp);
      fputc(*c, fp);
    }
    fprintf(fp, "\",%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g", (double)x->xi, (double)x->xi_ci[0], (double)x->xi_ci[1], (double)x->lambda[0],
            (double)x->lambda[1], (double)x->p_ground[0], (double)x->p_ground[1], (double)x->p_overlap);
    for (int c = 0; c < RISK_NACCIDENT; c++) fprintf(fp, ",%.6g", (double)x->accidents[c]);
    fprintf(fp, ",%.6g\n", (double)x->accidents_sum);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode RiskReportWriteGeoJSON(RiskReport R, FILE *fp)
{
  BogazGeometry              geom;
  PetscInt                   npoly;
  const BogazPolygon *const *poly;
  cJSON                     *root, *features;

  PetscFunctionBegin;
  PetscCheck(R->strait, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONGSTATE,
             "a GeoJSON report needs the strait's region polygons: create the report with its strait");
  PetscCall(RiskStraitGetGeometry(R->strait, &geom));
  PetscCall(BogazGeometryGetRegions(geom, &npoly, &poly, NULL));
  root = cJSON_CreateObject();
  cJSON_AddStringToObject(root, "type", "FeatureCollection");
  features = cJSON_AddArrayToObject(root, "features");
  for (PetscInt r = 0; r < npoly && r < R->nreg; r++) {
    const BogazPolygon *p = poly[r];
    cJSON              *f = cJSON_CreateObject(), *prop, *g, *rings;
    cJSON_AddItemToArray(features, f);
    cJSON_AddStringToObject(f, "type", "Feature");
    prop = cJSON_AddObjectToObject(f, "properties");
    cJSON_AddNumberToObject(prop, "index", (double)r);
    cJSON_AddStringToObject(prop, "name", R->region[r].name);
    cJSON_AddNumberToObject(prop, "delta_eta_m", R->deta);
    cJSON_AddNumberToObject(prop, "collision", R->res[r].xi);
    cJSON_AddNumberToObject(prop, "grounding", R->res[r].lambda[0] + R->res[r].lambda[1]);
    for (int c = 0; c < RISK_NACCIDENT; c++) {
      char key[64];
      PetscCall(PetscSNPrintf(key, sizeof(key), "%s_per_year", RiskAccidentName((RiskAccident)c)));
      cJSON_AddNumberToObject(prop, key, R->res[r].accidents[c]);
    }
    g = cJSON_AddObjectToObject(f, "geometry");
    cJSON_AddStringToObject(g, "type", "Polygon");
    rings = cJSON_AddArrayToObject(g, "coordinates");
    for (PetscInt k = 0; k < p->nring; k++) {
      PetscInt   s = p->ring_start[k], e = p->ring_start[k + 1];
      PetscReal *ll;
      cJSON     *ring = cJSON_CreateArray();
      cJSON_AddItemToArray(rings, ring);
      PetscCall(PetscMalloc1(2 * (e - s), &ll));
      PetscCall(BogazGeometryToLonLat(geom, e - s, &p->xy[2 * s], ll));
      /* closed ring, lon/lat to 1e-7 degrees (1 cm) */
      for (PetscInt i = 0; i <= e - s; i++) {
        const double v[2] = {round(1e7 * ll[2 * (i % (e - s))]) / 1e7, round(1e7 * ll[2 * (i % (e - s)) + 1]) / 1e7};
        cJSON_AddItemToArray(ring, cJSON_CreateDoubleArray(v, 2));
      }
      PetscCall(PetscFree(ll));
    }
  }
  PetscCall(BogazJsonWrite(fp, root));
  cJSON_Delete(root);
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------ HDF5 */

/* A float64 dataset of rank 1..3 with its units. */
static PetscErrorCode WriteDataset(hid_t g, const char *name, int rank, const hsize_t dims[], const PetscReal *v, const char *units)
{
  hid_t sp, ds;

  PetscFunctionBegin;
  sp = H5Screate_simple(rank, dims, NULL);
  BogazH5Check(sp >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot create the dataspace of dataset %s", name);
  ds = H5Dcreate2(g, name, H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Sclose(sp);
  BogazH5Check(ds >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot create dataset %s", name);
  if (H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) < 0) {
    char msg[PETSC_MAX_PATH_LEN + 256];
    BogazH5Message(msg, sizeof(msg), "cannot write dataset %s", name); /* the reason, before H5Dclose clears it */
    H5Dclose(ds);
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "%s", msg);
  }
  PetscCall(BogazH5WriteAttrString(ds, "units", units));
  BogazH5Check(H5Dclose(ds) >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot close dataset %s", name);
  PetscFunctionReturn(0);
}

static PetscErrorCode WriteDouble(hid_t g, const char *name, PetscInt n, PetscInt m, const PetscReal *v, const char *units)
{
  const hsize_t dims[2] = {(hsize_t)n, (hsize_t)m};

  PetscFunctionBegin;
  PetscCall(WriteDataset(g, name, m > 0 ? 2 : 1, dims, v, units));
  PetscFunctionReturn(0);
}

/* An int64 array attribute. */
static PetscErrorCode WriteAttrInts(hid_t obj, const char *name, PetscInt n, const long long v[])
{
  hsize_t dims[1] = {(hsize_t)n};
  hid_t   sp, a;
  herr_t  e;

  PetscFunctionBegin;
  sp = H5Screate_simple(1, dims, NULL);
  BogazH5Check(sp >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot create the dataspace of attribute %s", name);
  a = H5Acreate2(obj, name, H5T_STD_I64LE, sp, H5P_DEFAULT, H5P_DEFAULT);
  H5Sclose(sp);
  BogazH5Check(a >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot create attribute %s", name);
  e = H5Awrite(a, H5T_NATIVE_LLONG, v);
  H5Aclose(a);
  BogazH5Check(e >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot write attribute %s", name);
  PetscFunctionReturn(0);
}

/* Names joined by newlines, as one attribute. */
static PetscErrorCode WriteAttrLines(hid_t obj, const char *name, PetscInt n, const char *(*get)(const void *, PetscInt), const void *ctx)
{
  size_t len = 1;
  char  *all;

  PetscFunctionBegin;
  for (PetscInt k = 0; k < n; k++) len += strlen(get(ctx, k)) + 1;
  PetscCall(PetscCalloc1(len, &all));
  for (PetscInt k = 0; k < n; k++) {
    PetscCall(PetscStrlcat(all, get(ctx, k), len));
    if (k + 1 < n) PetscCall(PetscStrlcat(all, "\n", len));
  }
  PetscCall(BogazH5WriteAttrString(obj, name, all));
  PetscCall(PetscFree(all));
  PetscFunctionReturn(0);
}

static const char *RegionName(const void *ctx, PetscInt r) { return ((const RiskRegion *)ctx)[r].name; }
static const char *TypeName(const void *ctx, PetscInt k) { return ((const RiskTraffic *)ctx)->type_name[k]; }
static const char *AccidentName(const void *ctx, PetscInt c)
{
  (void)ctx;
  return RiskAccidentName((RiskAccident)c);
}

/* The contents of /risk (format "bogaz-risk", README). */
static PetscErrorCode WriteRiskGroup(RiskReport R, hid_t f)
{
  const RiskTraffic *T = R->traffic;
  hid_t              g;
  PetscInt           n = R->nreg, nloa;
  PetscReal         *t, bal[2][3];
  const PetscReal   *edges, *pg, *po;

  PetscFunctionBegin;
  PetscCall(BogazH5WriteAttrString(f, "bogaz_format", "bogaz-risk"));
  PetscCall(BogazH5WriteAttrInt(f, "bogaz_format_version", RISK_FILE_FORMAT_VERSION));
  g = H5Gcreate2(f, "risk", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  BogazH5Check(g >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot create group /risk");
  if (R->strait) {
    PetscCall(BogazH5WriteAttrString(g, "scenario", R->scenario));
    PetscCall(BogazH5WriteAttrString(g, "scenario_name", R->name));
    PetscCall(BogazH5WriteAttrString(g, "scenario_kind", R->kind));
    PetscCall(BogazH5WriteAttrReal(g, "delta_eta_m", R->deta));
    if (R->entry_time == R->entry_time) PetscCall(BogazH5WriteAttrReal(g, "entry_time_s", R->entry_time));
  }
  PetscCall(BogazH5WriteAttrString(g, "method", RiskMethodName(R->method)));
  PetscCall(BogazH5WriteAttrString(g, "shape", RiskShapeName(R->shape)));
  {
    const long long b[4] = {R->bins[0], R->bins[1], R->bins[2], R->bins[3]};
    PetscCall(WriteAttrInts(g, "bins", 4, b));
  }
  PetscCall(BogazH5WriteAttrInt(g, "samples", R->nsamples));
  PetscCall(BogazH5WriteAttrInt(g, "seed", (long long)R->seed));
  PetscCall(BogazH5WriteAttrString(g, "traffic", T->name));
  if (R->strait) PetscCall(BogazH5WriteAttrString(g, "autopilot", R->autopilot));
  PetscCall(BogazH5WriteAttrReal(g, "transits_per_year", T->transits_per_year));
  PetscCall(BogazH5WriteAttrInt(g, "runs", (long long)R->runs));
  PetscCall(BogazH5WriteAttrInt(g, "failure_runs", (long long)R->fail_runs));
  PetscCall(WriteAttrLines(g, "accident_names", RISK_NACCIDENT, AccidentName, NULL));
  PetscCall(WriteAttrLines(g, "region_names", n, RegionName, R->region));
  PetscCall(PetscMalloc1(RISK_NACCIDENT * 2 * n + 1, &t));
#define COLUMN(name, expr, units)                    \
  do {                                               \
    for (PetscInt r = 0; r < n; r++) t[r] = (expr);  \
    PetscCall(WriteDouble(g, name, n, 0, t, units)); \
  } while (0)
  COLUMN("collision_xi", R->res[r].xi, "1/year^2 (Q_N Q_S P)");
  COLUMN("collision_xi_lo", R->res[r].xi_ci[0], "1/year^2");
  COLUMN("collision_xi_hi", R->res[r].xi_ci[1], "1/year^2");
  COLUMN("grounding_lambda_north", R->res[r].lambda[0], "1/year");
  COLUMN("grounding_lambda_south", R->res[r].lambda[1], "1/year");
  COLUMN("grounding_lambda_lo", R->res[r].lambda_sum_ci[0], "1/year (both directions)");
  COLUMN("grounding_lambda_hi", R->res[r].lambda_sum_ci[1], "1/year (both directions)");
  COLUMN("accidents_total_per_year", R->res[r].accidents_sum, "1/year (all types)");
  COLUMN("accidents_total_lo", R->res[r].accidents_sum_ci[0], "1/year");
  COLUMN("accidents_total_hi", R->res[r].accidents_sum_ci[1], "1/year");
  COLUMN("p_ground_north", R->res[r].p_ground[0], "1");
  COLUMN("p_ground_south", R->res[r].p_ground[1], "1");
  COLUMN("p_overlap", R->res[r].p_overlap, "1");
  COLUMN("head_on_candidates", R->res[r].head_on_candidates, "1/year");
#undef COLUMN
  for (int c = 0; c < RISK_NACCIDENT; c++)
    for (PetscInt r = 0; r < n; r++) t[r * RISK_NACCIDENT + c] = R->res[r].accidents[c];
  PetscCall(WriteDouble(g, "accidents_per_year", n, RISK_NACCIDENT, t, "1/year; columns as the attribute accident_names"));
  for (int dir = 0; dir < 2; dir++)
    for (int c = 0; c < RISK_NACCIDENT; c++)
      for (PetscInt r = 0; r < n; r++) t[(dir * n + r) * RISK_NACCIDENT + c] = R->res[r].accidents_dir[dir][c];
  {
    const hsize_t dims[3] = {2, (hsize_t)n, RISK_NACCIDENT};
    PetscCall(WriteDataset(g, "accidents_by_direction", 3, dims, t,
                           "1/year; (ships sailing north, south) x regions x accident_names (head-on: NaN, it takes both directions)"));
  }
  for (int c = 0; c < RISK_NACCIDENT; c++)
    for (PetscInt r = 0; r < n; r++) {
      t[(r * RISK_NACCIDENT + c) * 2]     = R->res[r].accidents_ci[c][0];
      t[(r * RISK_NACCIDENT + c) * 2 + 1] = R->res[r].accidents_ci[c][1];
    }
  {
    const hsize_t dims[3] = {(hsize_t)n, RISK_NACCIDENT, 2};
    PetscCall(WriteDataset(g, "accidents_interval", 3, dims, t,
                           "1/year; regions x accident_names x (lower, upper) bound of the 95 % interval (NaN for the discretised method)"));
  }
  PetscCall(RiskStudyGetClassResults(R->study, &nloa, &edges, &pg, &po));
  PetscCall(WriteDouble(g, "loa_edges", nloa + 1, 0, edges, "m"));
  PetscCall(WriteDouble(g, "p_ground_by_class", 2 * nloa, n, pg, "1; rows (direction north, south) x LOA class, columns regions"));
  PetscCall(WriteDouble(g, "p_overlap_by_class", nloa * nloa, n, po, "1; rows northbound class x southbound class, columns regions"));
  {
    const PetscReal *acc;
    const hsize_t    dims[4] = {2, (hsize_t)nloa, (hsize_t)n, RISK_NACCIDENT};
    PetscCall(RiskStudyGetClassAccidents(R->study, NULL, &acc));
    PetscCall(WriteDataset(g, "accidents_by_class", 4, dims, acc,
                           "1/year; (north, south) x LOA class x regions x accident_names, the one-ship types (head-on and overtaking: NaN)"));
  }
  if (T->ntype) {
    /* ship types: names (newline-separated), shares, and the expected accidents a year involving
       a ship of each type, by region */
    PetscReal *a;
    PetscCall(WriteAttrLines(g, "ship_type_names", T->ntype, TypeName, T));
    PetscCall(WriteDouble(g, "ship_type_share", T->ntype, 0, T->type_share, "1"));
    PetscCall(PetscMalloc1(T->ntype * n + 1, &a));
    for (PetscInt k = 0; k < T->ntype; k++)
      for (PetscInt r = 0; r < n; r++) {
        PetscReal f[NTYPEFIG];
        TypeFigures(&R->res[r], T->type_share[k], f);
        a[k * n + r] = f[3 + RISK_NACCIDENT];
      }
    PetscCall(
      WriteDouble(g, "accidents_involving_ship_type", T->ntype, n, a,
                  "1/year; rows ship types, columns regions (types sail alike: one-ship accidents by share, two-ship ones involving the type)"));
    PetscCall(PetscFree(a));
  }
  PetscCall(RiskStudyGetBalance(R->study, bal));
  PetscCall(WriteDouble(g, "mass_balance", 2, 3, &bal[0][0], "1; rows north, south; columns entered, grounded, exited"));
  PetscCall(PetscFree(t));
  BogazH5Check(H5Gclose(g) >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot close group /risk");
  PetscFunctionReturn(0);
}

PetscErrorCode RiskReportWriteHDF5(RiskReport R, const char path[])
{
  char           tmp[PETSC_MAX_PATH_LEN];
  hid_t          f;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(BogazH5CreateTemp(path, tmp, sizeof(tmp), &f));
  ierr = WriteRiskGroup(R, f);
  if (ierr) {
    PetscCall(BogazH5Discard(&f, tmp));
    PetscCall(ierr);
  }
  PetscCall(BogazH5Commit(&f, tmp, path));
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------ the table */

/* The regions by decreasing value (collision xi, or Lambda of both directions), in order[]. */
static void Rank(RiskReport R, PetscBool grounding, PetscInt order[])
{
  for (PetscInt r = 0; r < R->nreg; r++) order[r] = r;
  for (PetscInt a = 0; a < R->nreg; a++)
    for (PetscInt b = a + 1; b < R->nreg; b++) {
      PetscReal va = grounding ? R->res[order[a]].lambda[0] + R->res[order[a]].lambda[1] : R->res[order[a]].xi;
      PetscReal vb = grounding ? R->res[order[b]].lambda[0] + R->res[order[b]].lambda[1] : R->res[order[b]].xi;
      if (vb > va) {
        PetscInt tmp = order[a];
        order[a]     = order[b];
        order[b]     = tmp;
      }
    }
}

PetscErrorCode RiskReportWriteTable(RiskReport R, FILE *fp)
{
  const RiskRegionResult *t = R->tot;
  const RiskTraffic      *T = R->traffic;
  PetscInt               *order;
  char                    detail[128];

  PetscFunctionBegin;
  PetscCall(MethodDetail(R, detail, sizeof(detail)));
  fprintf(fp, "%s", R->scenario ? R->scenario : "regions set by hand");
  if (R->entry_time == R->entry_time) fprintf(fp, " (%s, traffic entering at %.0f s)", R->name, (double)R->entry_time);
  if (R->deta == R->deta) fprintf(fp, ", delta eta %+.3f m", (double)R->deta);
  fprintf(fp, ", %s method (%s)", RiskMethodName(R->method), detail);
  if (R->autopilot) fprintf(fp, ", %s autopilot", R->autopilot);
  fprintf(fp, ", Q = %.0f transits/year, %lld runs and %lld failure runs, %.1f s\n\n", (double)T->transits_per_year, (long long)R->runs,
          (long long)R->fail_runs, (double)R->seconds);
  fprintf(fp, "%-2s %-40s %11s %9s %9s %9s %9s %9s %9s %9s %9s\n", "", "region", "xi", "Lambda N", "Lambda S", "head-on", "overtake", "no-turn",
          "ground", "drift-gr", "drift-co");
  fprintf(fp, "%-2s %-40s %11s %9s %9s %9s %9s %9s %9s %9s %9s\n", "", "", "(1/yr^2)", "(1/yr)", "(1/yr)", "(acc/yr)", "(acc/yr)", "(acc/yr)",
          "(acc/yr)", "(acc/yr)", "(acc/yr)");
  for (PetscInt r = 0; r < R->nreg; r++) {
    const RiskRegionResult *x = &R->res[r];
    fprintf(fp, "%-2" PetscInt_FMT " %-40.40s %11.4g %9.4g %9.4g", r, R->region[r].name, (double)x->xi, (double)x->lambda[0], (double)x->lambda[1]);
    for (int c = 0; c < RISK_NACCIDENT; c++) fprintf(fp, " %9.3g", (double)x->accidents[c]);
    fprintf(fp, "\n");
  }
  fprintf(fp, "%-2s %-40s %11.4g %19.4g", "", "total", (double)t->xi, (double)t->lambda_sum);
  for (int c = 0; c < RISK_NACCIDENT; c++) fprintf(fp, " %9.3g", (double)t->accidents[c]);
  fprintf(fp, "\n");
  fprintf(fp, "\nxi/Lambda (whole strait): %.4g; expected accidents per year, all types: %.3g",
          t->lambda_sum > 0 ? (double)(t->xi / t->lambda_sum) : NAN, (double)t->accidents_sum);
  if (t->accidents_sum_ci[0] == t->accidents_sum_ci[0])
    fprintf(fp, " (95 %% interval %.3g to %.3g)", (double)t->accidents_sum_ci[0], (double)t->accidents_sum_ci[1]);
  fprintf(fp, "\n");
  for (PetscInt k = 0; k < T->ntype; k++) {
    PetscReal f[NTYPEFIG];
    TypeFigures(t, T->type_share[k], f);
    fprintf(fp, "%s %s (%.0f %% of the ships): involved in %.3g accidents a year, xi %.3g, Lambda %.3g\n",
            k ? "              " : "by ship type:", T->type_name[k], 100 * (double)T->type_share[k], (double)f[3 + RISK_NACCIDENT], (double)f[0],
            (double)(f[1] + f[2]));
  }
  /* rankings */
  PetscCall(PetscMalloc1(R->nreg, &order));
  for (int pass = 0; pass < 2; pass++) {
    Rank(R, (PetscBool)pass, order);
    fprintf(fp, "%s:", pass ? "ranked by ramming/grounding" : "ranked by collision");
    for (PetscInt r = 0; r < PetscMin(R->nreg, 5); r++) fprintf(fp, " %" PetscInt_FMT, order[r]);
    fprintf(fp, " ...\n");
  }
  PetscCall(PetscFree(order));
  PetscFunctionReturn(0);
}

/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Traffic description: JSON reader with validation, and the 1-D distributions it is made of. */
#include "risk_impl.h"
#include "bogaz_support.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* ------------------------------------------------------------ distributions */

PetscReal RiskNormalCDF(PetscReal z) { return 0.5 * erfc(-z * 0.70710678118654752) /* 1/sqrt(2) */; }

PetscReal RiskDistCDF(const RiskDist *d, PetscReal x)
{
  if (x <= d->lo) return 0;
  if (x >= d->hi) return 1;
  switch (d->type) {
  case RISK_DIST_NORMAL: {
    PetscReal a = RiskNormalCDF((d->lo - d->mean) / d->sd), b = RiskNormalCDF((d->hi - d->mean) / d->sd);
    return (RiskNormalCDF((x - d->mean) / d->sd) - a) / (b - a);
  }
  case RISK_DIST_UNIFORM: return (x - d->lo) / (d->hi - d->lo);
  case RISK_DIST_HISTOGRAM: {
    PetscReal c = 0;
    for (PetscInt k = 0; k < d->nbin; k++) {
      if (x >= d->edges[k + 1]) c += d->prob[k];
      else {
        c += d->prob[k] * (x - d->edges[k]) / (d->edges[k + 1] - d->edges[k]);
        break;
      }
    }
    return PetscMin(1.0, c);
  }
  case RISK_DIST_FIXED: return x >= d->mean ? 1 : 0;
  }
  return NAN;
}

PetscReal RiskDistQuantile(const RiskDist *d, PetscReal u)
{
  PetscReal lo = d->lo, hi = d->hi;
  if (d->type == RISK_DIST_FIXED) return d->mean;
  if (d->type == RISK_DIST_UNIFORM) return d->lo + u * (d->hi - d->lo);
  /* bisection on the monotone CDF: 60 halvings reach round-off on any support */
  for (int it = 0; it < 60; it++) {
    PetscReal mid = 0.5 * (lo + hi);
    if (RiskDistCDF(d, mid) < u) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

PetscErrorCode RiskDistBins(const RiskDist *d, PetscInt n, PetscInt *nout, PetscReal **edges, PetscReal **mass, PetscReal **node)
{
  PetscFunctionBegin;
  if (d->type == RISK_DIST_FIXED) n = 1;
  else if (n <= 0 && d->type == RISK_DIST_HISTOGRAM) n = d->nbin;
  PetscCheck(n >= 1, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "need at least one bin");
  PetscCall(PetscMalloc3(n + 1, edges, n, mass, n, node));
  if (d->type == RISK_DIST_FIXED) {
    (*edges)[0] = (*edges)[1] = d->mean;
    (*mass)[0]                = 1;
    (*node)[0]                = d->mean;
  } else {
    for (PetscInt k = 0; k <= n; k++) (*edges)[k] = (d->type == RISK_DIST_HISTOGRAM && n == d->nbin) ? d->edges[k] : d->lo + (d->hi - d->lo) * k / n;
    for (PetscInt k = 0; k < n; k++) {
      PetscReal a = (*edges)[k], b = (*edges)[k + 1], m = RiskDistCDF(d, b) - RiskDistCDF(d, a), mu = 0;
      /* node: the conditional mean inside the bin (16-point midpoint rule on the CDF) */
      if (m > 0) {
        for (int q = 0; q < 16; q++) {
          PetscReal y0 = a + (b - a) * q / 16.0, y1 = a + (b - a) * (q + 1) / 16.0;
          mu += 0.5 * (y0 + y1) * (RiskDistCDF(d, y1) - RiskDistCDF(d, y0));
        }
        mu /= m;
      } else mu = 0.5 * (a + b);
      (*mass)[k] = m;
      (*node)[k] = mu;
    }
  }
  *nout = n;
  PetscFunctionReturn(0);
}

PetscErrorCode RiskDistDestroy(RiskDist *d)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(d->edges));
  PetscCall(PetscFree(d->prob));
  d->nbin = 0;
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------ JSON */

static PetscErrorCode Number(cJSON *obj, const char file[], const char where[], const char key[], PetscBool required, PetscReal def, PetscReal *x)
{
  cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);

  PetscFunctionBegin;
  if (!v) {
    PetscCheck(!required, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: %s.%s is missing", file, where, key);
    *x = def;
    PetscFunctionReturn(0);
  }
  PetscCheck(cJSON_IsNumber(v) && isfinite(v->valuedouble), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: %s.%s must be a finite number", file,
             where, key);
  *x = v->valuedouble;
  PetscFunctionReturn(0);
}

static PetscErrorCode Array(cJSON *obj, const char file[], const char where[], const char key[], PetscInt *n, PetscReal **v)
{
  cJSON   *a = cJSON_GetObjectItemCaseSensitive(obj, key), *e;
  PetscInt k = 0;

  PetscFunctionBegin;
  PetscCheck(cJSON_IsArray(a) && cJSON_GetArraySize(a) >= 1, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: %s.%s must be a non-empty list of numbers", file, where, key);
  *n = cJSON_GetArraySize(a);
  PetscCall(PetscMalloc1(*n, v));
  cJSON_ArrayForEach(e, a)
  {
    PetscCheck(cJSON_IsNumber(e) && isfinite(e->valuedouble), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s: %s.%s[%" PetscInt_FMT "] is not a finite number", file, where, key, k);
    (*v)[k++] = e->valuedouble;
  }
  PetscFunctionReturn(0);
}

/* {"type": "normal", "mean", "sd", "min", "max"} | {"type": "uniform", "min", "max"} |
   {"type": "histogram", "edges": [...], "probabilities": [...]} | {"type": "fixed", "value"} */
static PetscErrorCode ReadDist(cJSON *obj, const char file[], const char where[], PetscReal lo_allowed, PetscReal hi_allowed, RiskDist *d)
{
  cJSON *t;

  PetscFunctionBegin;
  PetscCall(PetscMemzero(d, sizeof(*d)));
  PetscCheck(cJSON_IsObject(obj), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: %s must be an object with a \"type\"", file, where);
  t = cJSON_GetObjectItemCaseSensitive(obj, "type");
  PetscCheck(cJSON_IsString(t), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: %s.type is missing", file, where);
  if (!strcmp(t->valuestring, "normal")) {
    d->type = RISK_DIST_NORMAL;
    PetscCall(Number(obj, file, where, "mean", PETSC_TRUE, 0, &d->mean));
    PetscCall(Number(obj, file, where, "sd", PETSC_TRUE, 0, &d->sd));
    PetscCheck(d->sd > 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: %s.sd must be positive, got %g", file, where, (double)d->sd);
    PetscCall(Number(obj, file, where, "min", PETSC_FALSE, d->mean - 3 * d->sd, &d->lo));
    PetscCall(Number(obj, file, where, "max", PETSC_FALSE, d->mean + 3 * d->sd, &d->hi));
  } else if (!strcmp(t->valuestring, "uniform")) {
    d->type = RISK_DIST_UNIFORM;
    PetscCall(Number(obj, file, where, "min", PETSC_TRUE, 0, &d->lo));
    PetscCall(Number(obj, file, where, "max", PETSC_TRUE, 0, &d->hi));
  } else if (!strcmp(t->valuestring, "histogram")) {
    PetscInt  ne, np;
    PetscReal sum = 0;
    d->type       = RISK_DIST_HISTOGRAM;
    PetscCall(Array(obj, file, where, "edges", &ne, &d->edges));
    PetscCall(Array(obj, file, where, "probabilities", &np, &d->prob));
    PetscCheck(ne == np + 1, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s: %s has %" PetscInt_FMT " edges for %" PetscInt_FMT " probabilities (need one more edge than bins)", file, where, ne, np);
    for (PetscInt k = 0; k < np; k++) {
      PetscCheck(d->edges[k + 1] > d->edges[k], PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: %s.edges must increase (at %" PetscInt_FMT ")", file,
                 where, k);
      PetscCheck(d->prob[k] >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: %s.probabilities[%" PetscInt_FMT "] is negative", file, where, k);
      sum += d->prob[k];
    }
    PetscCheck(PetscAbsReal(sum - 1) <= 1e-6, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: %s.probabilities sum to %.9g, not 1", file, where,
               (double)sum);
    for (PetscInt k = 0; k < np; k++) d->prob[k] /= sum;
    d->nbin = np;
    d->lo   = d->edges[0];
    d->hi   = d->edges[np];
  } else if (!strcmp(t->valuestring, "fixed")) {
    d->type = RISK_DIST_FIXED;
    PetscCall(Number(obj, file, where, "value", PETSC_TRUE, 0, &d->mean));
    d->lo = d->hi = d->mean;
  } else
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: %s.type '%s' is unknown (normal, uniform, histogram or fixed)", file, where,
            t->valuestring);
  PetscCheck(d->type == RISK_DIST_FIXED ? 1 : d->hi > d->lo, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: %s has an empty range [%g, %g]", file,
             where, (double)d->lo, (double)d->hi);
  PetscCheck(d->lo >= lo_allowed && d->hi <= hi_allowed, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: %s spans [%g, %g], outside the allowed [%g, %g]", file, where, (double)d->lo, (double)d->hi, (double)lo_allowed,
             (double)hi_allowed);
  PetscFunctionReturn(0);
}

static const char *const cause_names[RISK_NCAUSE]       = {"head_on", "overtaking", "crossing_bend", "powered_grounding", "drift_collision"};
static const char *const accident_names[RISK_NACCIDENT] = {"head_on",           "overtaking",      "failure_to_turn",
                                                           "powered_grounding", "drift_grounding", "drift_collision"};

const char *RiskCauseName(RiskCause c) { return c >= 0 && c < RISK_NCAUSE ? cause_names[c] : "unknown"; }
const char *RiskAccidentName(RiskAccident a) { return a >= 0 && a < RISK_NACCIDENT ? accident_names[a] : "unknown"; }

static cJSON *Member(cJSON *o, const char key[]) { return cJSON_GetObjectItemCaseSensitive(o, key); }

/* Every figure of the failures and speeds says where it comes from: a non-empty "source". */
static PetscErrorCode Source(cJSON *obj, const char file[], const char where[])
{
  cJSON *s = Member(obj, "source");

  PetscFunctionBegin;
  PetscCheck(cJSON_IsString(s) && s->valuestring[0], PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: %s.source (where the figures come from) is missing", file, where);
  PetscFunctionReturn(0);
}

/* An object member {"value": x, "source": "..."} with x in [lo, hi]. */
static PetscErrorCode Sourced(cJSON *obj, const char file[], const char where[], const char key[], PetscReal lo, PetscReal hi, PetscReal *x)
{
  cJSON *v = Member(obj, key);
  char   w[256];

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(w, sizeof(w), "%s.%s", where, key));
  PetscCheck(cJSON_IsObject(v), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: %s must be an object {\"value\", \"source\"}", file, w);
  PetscCall(Number(v, file, w, "value", PETSC_TRUE, 0, x));
  PetscCheck(*x >= lo && *x <= hi, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: %s.value = %g is outside [%g, %g]", file, w, (double)*x,
             (double)lo, (double)hi);
  PetscCall(Source(v, file, w));
  PetscFunctionReturn(0);
}

/* A distribution member with its source. */
static PetscErrorCode SourcedDist(cJSON *obj, const char file[], const char where[], const char key[], PetscReal lo, PetscReal hi, RiskDist *d)
{
  char w[256];

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(w, sizeof(w), "%s.%s", where, key));
  PetscCall(ReadDist(Member(obj, key), file, w, lo, hi, d));
  PetscCall(Source(Member(obj, key), file, w));
  PetscFunctionReturn(0);
}

/* "failures" (format version 2): rates, the rudder failure modes, the delays and how a disabled ship
   is stopped (see RiskFailures and the README). */
static PetscErrorCode ReadFailures(cJSON *o, const char file[], RiskFailures *F)
{
  cJSON *m;

  PetscFunctionBegin;
  PetscCheck(cJSON_IsObject(o), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: failures (rates and stopping of disabled ships) is missing", file);
  F->have = PETSC_TRUE;
  PetscCall(Sourced(o, file, "failures", "blackout_per_hour", 0, 1, &F->blackout_per_hour));
  PetscCall(Sourced(o, file, "failures", "steering_per_hour", 0, 1, &F->steering_per_hour));
  m = Member(o, "steering_modes");
  PetscCheck(cJSON_IsObject(m), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: failures.steering_modes {\"stuck\", \"hard_over_port\", \"hard_over_starboard\", \"source\"} is missing", file);
  {
    const char *key[3] = {"stuck", "hard_over_port", "hard_over_starboard"};
    PetscReal   sum    = 0;
    for (int k = 0; k < 3; k++) {
      PetscCall(Number(m, file, "failures.steering_modes", key[k], PETSC_TRUE, 0, &F->steering_share[k]));
      PetscCheck(F->steering_share[k] >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: failures.steering_modes.%s is negative", file, key[k]);
      sum += F->steering_share[k];
    }
    PetscCheck(PetscAbsReal(sum - 1) <= 1e-6, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: failures.steering_modes sum to %.9g, not 1", file,
               (double)sum);
    PetscCall(Source(m, file, "failures.steering_modes"));
  }
  PetscCall(SourcedDist(o, file, "failures", "engine_stop_s", 0, 3600, &F->engine_stop_s));
  m = Member(o, "repair_time_h");
  PetscCheck(cJSON_IsObject(m), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: failures.repair_time_h {\"type\": \"lognormal\", \"s\", \"loc\", \"scale\", \"source\"} is missing", file);
  {
    cJSON *t = Member(m, "type");
    PetscCheck(cJSON_IsString(t) && !strcmp(t->valuestring, "lognormal"), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s: failures.repair_time_h.type must be \"lognormal\"", file);
  }
  PetscCall(Number(m, file, "failures.repair_time_h", "s", PETSC_TRUE, 0, &F->repair_s));
  PetscCall(Number(m, file, "failures.repair_time_h", "loc", PETSC_TRUE, 0, &F->repair_loc_h));
  PetscCall(Number(m, file, "failures.repair_time_h", "scale", PETSC_TRUE, 0, &F->repair_scale_h));
  PetscCheck(F->repair_s > 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: failures.repair_time_h.s must be positive, got %g", file,
             (double)F->repair_s);
  PetscCheck(F->repair_loc_h >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: failures.repair_time_h.loc must not be negative, got %g", file,
             (double)F->repair_loc_h);
  PetscCheck(F->repair_scale_h > 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: failures.repair_time_h.scale must be positive, got %g", file,
             (double)F->repair_scale_h);
  PetscCall(Source(m, file, "failures.repair_time_h"));
  m = Member(o, "anchoring");
  PetscCheck(cJSON_IsObject(m), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: failures.anchoring is missing", file);
  PetscCall(Sourced(m, file, "failures.anchoring", "probability", 0, 1, &F->anchor_probability));
  PetscCall(Sourced(m, file, "failures.anchoring", "max_depth_per_draught", 0, 100, &F->anchor_depth_per_draught));
  PetscCall(Sourced(m, file, "failures.anchoring", "max_speed_over_ground_kn", 0, 30, &F->anchor_max_sog));
  F->anchor_max_sog *= BOGAZ_KNOT;
  PetscCall(SourcedDist(m, file, "failures.anchoring", "delay_s", 0, 3600, &F->anchor_delay_s));
  m = Member(o, "tug_response_s");
  if (cJSON_IsString(m) && !strcmp(m->valuestring, "none")) F->tug = PETSC_FALSE;
  else {
    F->tug = PETSC_TRUE;
    PetscCall(SourcedDist(o, file, "failures", "tug_response_s", 0, 7200, &F->tug_response_s));
  }
  m = Member(o, "windage");
  PetscCheck(cJSON_IsBool(m), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: failures.windage must be true or false", file);
  F->windage = cJSON_IsTrue(m) ? PETSC_TRUE : PETSC_FALSE;
  PetscFunctionReturn(0);
}

PetscErrorCode RiskTrafficLoad(const char path[], RiskTraffic *T)
{
  FILE     *fp;
  long      n;
  char     *buf;
  cJSON    *root, *o, *t;
  PetscReal ver;

  PetscFunctionBegin;
  PetscCall(PetscMemzero(T, sizeof(*T)));
  fp = fopen(path, "rb");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot open traffic file %s", path);
  fseek(fp, 0, SEEK_END);
  n = ftell(fp);
  fseek(fp, 0, SEEK_SET);
  if (n <= 0 || n > (1L << 26)) {
    fclose(fp);
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "traffic file %s is empty or too large", path);
  }
  PetscCall(PetscMalloc1(n + 1, &buf));
  if (fread(buf, 1, (size_t)n, fp) != (size_t)n) {
    fclose(fp);
    PetscCall(PetscFree(buf));
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_READ, "cannot read traffic file %s", path);
  }
  fclose(fp);
  buf[n] = 0;
  root   = cJSON_ParseWithLength(buf, (size_t)n);
  PetscCall(PetscFree(buf));
  PetscCheck(root, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "traffic file %s is not valid JSON", path);
  t = Member(root, "format");
  PetscCheck(cJSON_IsString(t) && !strcmp(t->valuestring, "bogaz-traffic"), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: \"format\" must be \"bogaz-traffic\"", path);
  PetscCall(Number(root, path, "(top)", "format_version", PETSC_TRUE, 0, &ver));
  PetscCheck(ver == 1 || ver == RISK_TRAFFIC_FORMAT_VERSION, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: traffic format version %g, this build reads versions 1 to %d", path, (double)ver, RISK_TRAFFIC_FORMAT_VERSION);
  t = Member(root, "name");
  PetscCall(PetscStrncpy(T->name, cJSON_IsString(t) ? t->valuestring : "", sizeof(T->name)));
  PetscCall(Number(root, path, "(top)", "transits_per_year", PETSC_TRUE, 0, &T->transits_per_year));
  PetscCheck(T->transits_per_year > 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: transits_per_year must be positive, got %g", path,
             (double)T->transits_per_year);
  o = Member(root, "direction_share");
  PetscCheck(cJSON_IsObject(o), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: direction_share {\"north\", \"south\"} is missing", path);
  PetscCall(Number(o, path, "direction_share", "north", PETSC_TRUE, 0, &T->share[RISK_NORTH]));
  PetscCall(Number(o, path, "direction_share", "south", PETSC_TRUE, 0, &T->share[RISK_SOUTH]));
  PetscCheck(T->share[0] >= 0 && T->share[1] >= 0 && PetscAbsReal(T->share[0] + T->share[1] - 1) <= 1e-6, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: direction_share must be non-negative and sum to 1 (got %g + %g)", path, (double)T->share[0], (double)T->share[1]);
  PetscCall(ReadDist(Member(root, "loa_m"), path, "loa_m", 50, 200, &T->loa));
  o = Member(root, "entrance_offset_m");
  PetscCheck(cJSON_IsObject(o), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: entrance_offset_m {\"north\", \"south\"} is missing", path);
  PetscCall(ReadDist(Member(o, "north"), path, "entrance_offset_m.north", -2000, 2000, &T->entrance[RISK_NORTH]));
  PetscCall(ReadDist(Member(o, "south"), path, "entrance_offset_m.south", -2000, 2000, &T->entrance[RISK_SOUTH]));
  PetscCall(ReadDist(Member(root, "epsilon"), path, "epsilon", 0.1, 3, &T->epsilon));
  PetscCall(ReadDist(Member(root, "tau_s"), path, "tau_s", 0, 600, &T->tau));
  o = Member(root, "calm_water_speed_kn");
  PetscCheck(cJSON_IsObject(o), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: calm_water_speed_kn {\"north\", \"south\"} is missing", path);
  PetscCall(Number(o, path, "calm_water_speed_kn", "north", PETSC_FALSE, 12, &T->speed_kn[RISK_NORTH]));
  PetscCall(Number(o, path, "calm_water_speed_kn", "south", PETSC_FALSE, 8, &T->speed_kn[RISK_SOUTH]));
  for (int k = 0; k < 2; k++)
    PetscCheck(T->speed_kn[k] > 0 && T->speed_kn[k] < 30, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s: calm_water_speed_kn.%s = %g kn is outside (0, 30)", path, k ? "south" : "north", (double)T->speed_kn[k]);
  if (ver >= 2) {
    /* the transit speeds over ground, from which overtaking comes, and the failures */
    o = Member(root, "speed_over_ground_kn");
    PetscCheck(cJSON_IsObject(o), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s: speed_over_ground_kn {\"north\", \"south\", \"source\"} is missing", path);
    PetscCall(ReadDist(Member(o, "north"), path, "speed_over_ground_kn.north", 0.5, 30, &T->sog_kn[RISK_NORTH]));
    PetscCall(ReadDist(Member(o, "south"), path, "speed_over_ground_kn.south", 0.5, 30, &T->sog_kn[RISK_SOUTH]));
    PetscCall(Source(o, path, "speed_over_ground_kn"));
    T->have_sog = PETSC_TRUE;
    PetscCall(ReadFailures(Member(root, "failures"), path, &T->failures));
  }
  o = Member(root, "ship_types");
  if (o) {
    cJSON    *e;
    PetscReal sum = 0;
    PetscCheck(cJSON_IsArray(o) && cJSON_GetArraySize(o) >= 1 && cJSON_GetArraySize(o) <= 8, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s: ship_types must be a list of 1 to 8 {\"name\", \"share\"}", path);
    cJSON_ArrayForEach(e, o)
    {
      cJSON *nm = Member(e, "name");
      PetscCheck(cJSON_IsString(nm), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: ship_types[%" PetscInt_FMT "].name is missing", path, T->ntype);
      PetscCall(PetscStrncpy(T->type_name[T->ntype], nm->valuestring, sizeof(T->type_name[0])));
      PetscCall(Number(e, path, "ship_types[]", "share", PETSC_TRUE, 0, &T->type_share[T->ntype]));
      PetscCheck(T->type_share[T->ntype] >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: ship_types[%" PetscInt_FMT "].share is negative",
                 path, T->ntype);
      sum += T->type_share[T->ntype++];
    }
    PetscCheck(PetscAbsReal(sum - 1) <= 1e-6, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: ship_types shares sum to %.9g, not 1", path,
               (double)sum);
  }
  o = Member(root, "causation");
  {
    /* IALA IWRAP defaults (DESIGN §2.3); a disabled ship in a lane is met as a crossing ship is */
    const PetscReal def[RISK_NCAUSE] = {4.9e-5, 1.1e-4, 1.3e-4, 1.6e-4, 1.3e-4};
    for (int k = 0; k < RISK_NCAUSE; k++) {
      const char *key = RiskCauseName((RiskCause)k);
      if (o) PetscCall(Number(o, path, "causation", key, PETSC_FALSE, def[k], &T->causation[k]));
      else T->causation[k] = def[k];
      PetscCheck(T->causation[k] >= 0 && T->causation[k] <= 1, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
                 "%s: causation.%s = %g is not a probability", path, key, (double)T->causation[k]);
    }
  }
  PetscCall(Number(root, path, "(top)", "position_check_interval_s", PETSC_FALSE, 180, &T->check_interval_s));
  PetscCheck(T->check_interval_s > 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: position_check_interval_s must be positive", path);
  cJSON_Delete(root);
  PetscFunctionReturn(0);
}

PetscErrorCode RiskTrafficSetTransits(RiskTraffic *T, PetscReal q)
{
  PetscFunctionBegin;
  PetscCheck(q > 0 && isfinite(q), PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "transits per year must be positive and finite, got %g", (double)q);
  T->transits_per_year = q;
  PetscFunctionReturn(0);
}

PetscErrorCode RiskTrafficDestroy(RiskTraffic *T)
{
  PetscFunctionBegin;
  PetscCall(RiskDistDestroy(&T->loa));
  PetscCall(RiskDistDestroy(&T->entrance[0]));
  PetscCall(RiskDistDestroy(&T->entrance[1]));
  PetscCall(RiskDistDestroy(&T->epsilon));
  PetscCall(RiskDistDestroy(&T->tau));
  for (int k = 0; k < 2; k++) PetscCall(RiskDistDestroy(&T->sog_kn[k]));
  PetscCall(RiskDistDestroy(&T->failures.engine_stop_s));
  PetscCall(RiskDistDestroy(&T->failures.anchor_delay_s));
  PetscCall(RiskDistDestroy(&T->failures.tug_response_s));
  PetscFunctionReturn(0);
}

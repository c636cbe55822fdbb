/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A strait's mesh-convergence study (mesh-convergence.json of examples/mesh_convergence.py), read strictly: its error models C h^p give
   the discretisation error of a scenario at its mesh's resolution. */
#include "bogaz_solver.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* one quantity's error model f(h) = limit + C h^p at one delta eta; have = 0 when the study found none;
   have_lb: a not-asymptotic quantity's lower bounds of its error, lb[i] at the study's level i */
typedef struct {
  PetscBool have, have_lb;
  PetscReal limit, C, p;
  PetscReal lb[SWE_CONVERGENCE_MAX_LEVELS];
} Model;

struct _p_SweConvergence {
  MPI_Comm  comm;
  char      path[PETSC_MAX_PATH_LEN];
  PetscReal hmin, hmax; /* the studied resolutions, m */
  int       version;    /* the file's format_version */
  PetscInt  nlevel;     /* the levels, their resolutions in the study's order */
  PetscReal hlevel[SWE_CONVERGENCE_MAX_LEVELS];
  PetscInt  ndeta;
  PetscReal deta[SWE_CONVERGENCE_MAX_DELTA_ETA];
  Model     model[SWE_CONVERGENCE_MAX_DELTA_ETA][SWE_CONVERGENCE_NQUANTITY];
  /* the regional quantities: nregion regions (0: none), their names (the quantities' "where" in
     delta_eta[0]) and models rmodel[(k nregion + i) SWE_CONVERGENCE_NREGION_QUANTITY + q] */
  PetscInt nregion;
  char   **rname;
  int     *rwhere; /* per region: its peak quantity's index in delta_eta[0].quantities, for messages */
  Model   *rmodel;
};

/* the quantities' names in the study file, in SweConvergenceQuantity order */
static const char *const QuantityNames[SWE_CONVERGENCE_NQUANTITY] = {"flux", "peak_speed"};
/* the regional quantities' names before "[i]", in SweConvergenceRegionQuantity order */
static const char *const RegionQuantityNames[SWE_CONVERGENCE_NREGION_QUANTITY] = {"region_peak_speed", "region_mean_speed"};

static PetscErrorCode ReadText(const char path[], char **text)
{
  FILE  *fp = fopen(path, "rb");
  long   n;
  size_t got;

  PetscFunctionBegin;
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot open %s", path);
  if (fseek(fp, 0, SEEK_END) || (n = ftell(fp)) < 0 || fseek(fp, 0, SEEK_SET)) {
    fclose(fp);
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_READ, "cannot read %s", path);
  }
  if (n <= 0 || n >= (1L << 28)) {
    fclose(fp);
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s is empty or too large (%ld bytes)", path, n);
  }
  PetscCall(PetscMalloc1(n + 1, text));
  got = fread(*text, 1, (size_t)n, fp);
  fclose(fp);
  if (got != (size_t)n) {
    PetscCall(PetscFree(*text));
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_READ, "cannot read %s", path);
  }
  (*text)[n] = 0;
  PetscFunctionReturn(0);
}

/* member key of object obj, which must be a finite number; where names obj in the message */
static PetscErrorCode GetNumber(const char path[], const char where[], const cJSON *obj, const char key[], PetscReal *v)
{
  const cJSON *m = cJSON_GetObjectItemCaseSensitive(obj, key);

  PetscFunctionBegin;
  PetscCheck(m, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: member %s%s is missing", path, where, key);
  PetscCheck(cJSON_IsNumber(m) && isfinite(m->valuedouble), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: member %s%s is not a finite number",
             path, where, key);
  *v = m->valuedouble;
  PetscFunctionReturn(0);
}

static PetscErrorCode GetMember(const char path[], const char where[], const cJSON *obj, const char key[], PetscBool array, const cJSON **m)
{
  PetscFunctionBegin;
  *m = cJSON_GetObjectItemCaseSensitive(obj, key);
  PetscCheck(*m, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: member %s%s is missing", path, where, key);
  PetscCheck(array ? cJSON_IsArray(*m) : cJSON_IsString(*m), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: member %s%s is not %s", path, where,
             key, array ? "an array" : "a string");
  PetscFunctionReturn(0);
}

/* One quantity of delta_eta[k]: its status and, for a "monotone" one, limit, C and p. */
static PetscErrorCode ReadModel(const char path[], const char where[], const cJSON *q, SweConvergence c, Model *m)
{
  const PetscReal hmin = c->hmin, hmax = c->hmax;
  const PetscInt  nlevel = c->nlevel;
  const cJSON    *status;

  PetscFunctionBegin;
  PetscCall(GetMember(path, where, q, "status", PETSC_FALSE, &status));
  m->have    = PETSC_FALSE;
  m->have_lb = PETSC_FALSE;
  if (!strcmp(status->valuestring, "monotone")) {
    PetscCall(GetNumber(path, where, q, "limit", &m->limit));
    PetscCall(GetNumber(path, where, q, "C", &m->C));
    PetscCall(GetNumber(path, where, q, "p", &m->p));
    PetscCheck(m->limit != 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: member %slimit is 0: no relative error can be given", path, where);
    PetscCheck(m->p > 0 && m->p <= 20, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: member %sp = %g is not an order in (0, 20]", path, where,
               (double)m->p);
    /* the model must be a number at every studied resolution */
    PetscCheck(isfinite(m->C * PetscPowReal(hmax, m->p)) && isfinite(m->C * PetscPowReal(hmin, m->p)), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s: member %sC = %g overflows at the studied resolutions", path, where, (double)m->C);
    m->have = PETSC_TRUE;
  } else {
    PetscCheck(!strcmp(status->valuestring, "oscillatory") || !strcmp(status->valuestring, "order-not-credible") ||
                 !strcmp(status->valuestring, "not-converging") || !strcmp(status->valuestring, "not-asymptotic") ||
                 !strcmp(status->valuestring, "converged"),
               PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s: member %sstatus '%s' is none of monotone, oscillatory, order-not-credible, not-converging, not-asymptotic, converged", path,
               where, status->valuestring);
    /* a not-asymptotic quantity: its change to the finest level, per level, bounds its error below */
    if (!strcmp(status->valuestring, "not-asymptotic")) {
      const cJSON *lb;
      PetscCheck(c->version >= 2, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: member %sstatus 'not-asymptotic' is of format_version 2, not %d",
                 path, where, c->version);
      PetscCall(GetMember(path, where, q, "rel_error_lower_bound", PETSC_TRUE, &lb));
      PetscCheck(cJSON_GetArraySize(lb) == nlevel, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
                 "%s: member %srel_error_lower_bound has %d entries, not one per level (%" PetscInt_FMT ")", path, where, cJSON_GetArraySize(lb),
                 nlevel);
      for (PetscInt i = 0; i < nlevel; i++) {
        const cJSON *v = cJSON_GetArrayItem(lb, (int)i);
        PetscCheck(cJSON_IsNumber(v) && isfinite(v->valuedouble) && v->valuedouble >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
                   "%s: member %srel_error_lower_bound[%" PetscInt_FMT "] is not a finite number >= 0", path, where, i);
        m->lb[i] = v->valuedouble;
      }
      m->have_lb = PETSC_TRUE;
    }
    /* a converged quantity has no model but no error either: zero at every studied resolution */
    if (!strcmp(status->valuestring, "converged")) {
      m->have  = PETSC_TRUE;
      m->limit = 1, m->C = 0, m->p = 1;
    }
  }
  PetscFunctionReturn(0);
}

/* Entry i of quantities (where names it): *q the regional quantity and *r the region it is of, or
 *q = -1 when it is not a regional one. A name that starts as one must be NAME[INDEX] exactly. */
static PetscErrorCode RegionQuantity(const char path[], const char where[], const cJSON *qs, int i, PetscInt *q, PetscInt *r)
{
  const cJSON *name = cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(qs, i), "name");

  PetscFunctionBegin;
  *q = -1;
  *r = -1;
  if (!cJSON_IsString(name)) PetscFunctionReturn(0);
  for (PetscInt j = 0; j < SWE_CONVERGENCE_NREGION_QUANTITY; j++) {
    size_t      len = strlen(RegionQuantityNames[j]);
    const char *s   = name->valuestring + len;
    long        idx = 0;
    int         digits;
    if (strncmp(name->valuestring, RegionQuantityNames[j], len) || *s != '[') continue;
    for (digits = 0, s++; *s >= '0' && *s <= '9' && digits < 8; s++, digits++) idx = 10 * idx + (*s - '0');
    PetscCheck(digits > 0 && s[0] == ']' && s[1] == 0 && idx < SWE_CONVERGENCE_MAX_REGIONS, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s: member %squantities[%d].name '%s' is not %s[INDEX] with INDEX a region index (0 to %d)", path, where, i, name->valuestring,
               RegionQuantityNames[j], SWE_CONVERGENCE_MAX_REGIONS - 1);
    *q = j;
    *r = (PetscInt)idx;
  }
  PetscFunctionReturn(0);
}

/* The regional quantities of delta_eta[k] (where names it): delta_eta[0] sets the region count (the
   largest index + 1) and names; every delta eta must then have both quantities of every region,
   once, with those names. */
static PetscErrorCode ParseRegions(const char path[], const char where[], const cJSON *qs, PetscInt k, SweConvergence c)
{
  const PetscInt nq    = SWE_CONVERGENCE_NREGION_QUANTITY;
  int            nitem = cJSON_GetArraySize(qs), *at;
  PetscInt       q, r;

  PetscFunctionBegin;
  if (k == 0) {
    PetscInt n = 0;
    for (int i = 0; i < nitem; i++) {
      PetscCall(RegionQuantity(path, where, qs, i, &q, &r));
      if (q >= 0) n = PetscMax(n, r + 1);
    }
    c->nregion = n;
    PetscCall(PetscCalloc1(n + 1, &c->rname));
    PetscCall(PetscCalloc1(n + 1, &c->rwhere));
    PetscCall(PetscCalloc1(c->ndeta * n * nq + 1, &c->rmodel));
  }
  if (!c->nregion) {
    /* a study without regional quantities has them at no delta eta */
    for (int i = 0; i < nitem; i++) {
      PetscCall(RegionQuantity(path, where, qs, i, &q, &r));
      PetscCheck(q < 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
                 "%s: member %squantities[%d] is '%s[%" PetscInt_FMT "]' but delta_eta[0] has no regional quantities", path, where, i,
                 RegionQuantityNames[q], r);
    }
    PetscFunctionReturn(0);
  }
  PetscCall(PetscMalloc1(c->nregion * nq, &at));
  for (PetscInt i = 0; i < c->nregion * nq; i++) at[i] = -1;
  for (int i = 0; i < nitem; i++) {
    PetscCall(RegionQuantity(path, where, qs, i, &q, &r));
    if (q < 0) continue;
    if (r >= c->nregion || at[r * nq + q] >= 0) {
      PetscInt prev = r < c->nregion ? at[r * nq + q] : -1;
      PetscCall(PetscFree(at));
      PetscCheck(prev < 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
                 "%s: member %squantities[%d] repeats '%s[%" PetscInt_FMT "]' of quantities[%" PetscInt_FMT "]", path, where, i,
                 RegionQuantityNames[q], r, prev);
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
              "%s: member %squantities[%d] is '%s[%" PetscInt_FMT "]' but delta_eta[0] has %" PetscInt_FMT " regions", path, where, i,
              RegionQuantityNames[q], r, c->nregion);
    }
    at[r * nq + q] = i;
  }
  for (r = 0; r < c->nregion; r++)
    for (q = 0; q < nq; q++) {
      const cJSON   *e = cJSON_GetArrayItem(qs, at[r * nq + q]), *name;
      char           wq[192];
      PetscErrorCode ierr;
      if (at[r * nq + q] < 0) {
        PetscCall(PetscFree(at));
        SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: member %squantities has no quantity named '%s[%" PetscInt_FMT "]'", path, where,
                RegionQuantityNames[q], r);
      }
      PetscCall(PetscSNPrintf(wq, sizeof(wq), "%squantities[%d].", where, at[r * nq + q]));
      ierr = ReadModel(path, wq, e, c, &c->rmodel[(k * c->nregion + r) * nq + q]);
      if (!ierr) ierr = GetMember(path, wq, e, "where", PETSC_FALSE, &name);
      if (ierr) PetscCall(PetscFree(at));
      PetscCall(ierr);
      if (!c->rname[r]) {
        PetscCall(PetscStrallocpy(name->valuestring, &c->rname[r]));
        c->rwhere[r] = at[r * nq + q];
      } else if (strcmp(c->rname[r], name->valuestring)) {
        PetscInt first = c->rwhere[r];
        PetscCall(PetscFree(at));
        SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
                "%s: member %swhere '%s' is not region %" PetscInt_FMT "'s name '%s' (delta_eta[0].quantities[%" PetscInt_FMT "].where)", path, wq,
                name->valuestring, r, c->rname[r], first);
      }
    }
  PetscCall(PetscFree(at));
  PetscFunctionReturn(0);
}

/* The members the solver uses, checked as they are read; errors name the member. */
static PetscErrorCode Parse(const char path[], const cJSON *root, SweConvergence c)
{
  const cJSON *m, *levels, *deta;
  PetscReal    version;

  PetscFunctionBegin;
  PetscCheck(cJSON_IsObject(root), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: not a JSON object", path);
  PetscCall(GetMember(path, "", root, "format", PETSC_FALSE, &m));
  PetscCheck(!strcmp(m->valuestring, SWE_CONVERGENCE_FORMAT), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: member format is '%s', not '%s'", path,
             m->valuestring, SWE_CONVERGENCE_FORMAT);
  PetscCall(GetNumber(path, "", root, "format_version", &version));
  /* version 2 added the status not-asymptotic; a version 1 file is read as it is */
  PetscCheck(version == 1 || version == SWE_CONVERGENCE_FORMAT_VERSION, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: member format_version is %g; this build reads versions 1 to %d", path, (double)version, SWE_CONVERGENCE_FORMAT_VERSION);
  c->version = (int)version;
  PetscCall(GetMember(path, "", root, "levels", PETSC_TRUE, &levels));
  PetscCheck(cJSON_GetArraySize(levels) >= 3 && cJSON_GetArraySize(levels) <= SWE_CONVERGENCE_MAX_LEVELS, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: member levels has %d entries; a study has 3 to %d", path, cJSON_GetArraySize(levels), SWE_CONVERGENCE_MAX_LEVELS);
  c->nlevel = cJSON_GetArraySize(levels);
  c->hmin   = PETSC_MAX_REAL;
  c->hmax   = 0;
  for (int k = 0; k < cJSON_GetArraySize(levels); k++) {
    const cJSON *l = cJSON_GetArrayItem(levels, k);
    char         where[64];
    PetscReal    h;
    PetscCall(PetscSNPrintf(where, sizeof(where), "levels[%d].", k));
    PetscCheck(cJSON_IsObject(l), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: member levels[%d] is not an object", path, k);
    PetscCall(GetNumber(path, where, l, "resolution_m", &h));
    PetscCheck(h > 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: member %sresolution_m = %g is not positive", path, where, (double)h);
    c->hmin      = PetscMin(c->hmin, h);
    c->hmax      = PetscMax(c->hmax, h);
    c->hlevel[k] = h;
  }
  PetscCall(GetMember(path, "", root, "delta_eta", PETSC_TRUE, &deta));
  c->ndeta = cJSON_GetArraySize(deta);
  PetscCheck(c->ndeta >= 1 && c->ndeta <= SWE_CONVERGENCE_MAX_DELTA_ETA, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: member delta_eta has %" PetscInt_FMT " entries (1 to %d)", path, c->ndeta, SWE_CONVERGENCE_MAX_DELTA_ETA);
  for (PetscInt k = 0; k < c->ndeta; k++) {
    const cJSON *e = cJSON_GetArrayItem(deta, (int)k), *qs;
    char         where[96];
    PetscCall(PetscSNPrintf(where, sizeof(where), "delta_eta[%" PetscInt_FMT "].", k));
    PetscCheck(cJSON_IsObject(e), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: member delta_eta[%" PetscInt_FMT "] is not an object", path, k);
    PetscCall(GetNumber(path, where, e, "delta_eta_m", &c->deta[k]));
    for (PetscInt i = 0; i < k; i++)
      PetscCheck(PetscAbsReal(c->deta[i] - c->deta[k]) >= 1e-6, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
                 "%s: member %sdelta_eta_m = %g repeats delta_eta[%" PetscInt_FMT "]", path, where, (double)c->deta[k], i);
    PetscCall(GetMember(path, where, e, "quantities", PETSC_TRUE, &qs));
    for (PetscInt j = 0; j < SWE_CONVERGENCE_NQUANTITY; j++) {
      const cJSON *q     = NULL;
      int          found = -1;
      char         wq[160];
      for (int i = 0; i < cJSON_GetArraySize(qs); i++) {
        const cJSON *name = cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(qs, i), "name");
        if (cJSON_IsString(name) && !strcmp(name->valuestring, QuantityNames[j])) q = cJSON_GetArrayItem(qs, i), found = i;
      }
      PetscCheck(q, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: member %squantities has no quantity named '%s'", path, where, QuantityNames[j]);
      PetscCall(PetscSNPrintf(wq, sizeof(wq), "%squantities[%d].", where, found));
      PetscCall(ReadModel(path, wq, q, c, &c->model[k][j]));
    }
    PetscCall(ParseRegions(path, where, qs, k, c));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode SweConvergenceLoad(MPI_Comm comm, const char path[], SweConvergence *conv)
{
  SweConvergence c;
  char          *text;
  cJSON         *root;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  *conv = NULL;
  PetscCall(ReadText(path, &text));
  root = cJSON_Parse(text);
  PetscCall(PetscFree(text));
  PetscCheck(root, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s is not valid JSON", path);
  PetscCall(PetscNew(&c));
  c->comm = comm;
  PetscCall(PetscStrncpy(c->path, path, sizeof(c->path)));
  ierr = Parse(path, root, c);
  cJSON_Delete(root);
  if (ierr) PetscCall(SweConvergenceDestroy(&c));
  PetscCall(ierr);
  *conv = c;
  PetscFunctionReturn(0);
}

PetscErrorCode SweConvergenceDestroy(SweConvergence *c)
{
  PetscFunctionBegin;
  if (!c || !*c) PetscFunctionReturn(0);
  for (PetscInt r = 0; (*c)->rname && r < (*c)->nregion; r++) PetscCall(PetscFree((*c)->rname[r]));
  PetscCall(PetscFree((*c)->rname));
  PetscCall(PetscFree((*c)->rwhere));
  PetscCall(PetscFree((*c)->rmodel));
  PetscCall(PetscFree(*c));
  PetscFunctionReturn(0);
}

PetscErrorCode SweConvergenceGetRange(SweConvergence c, PetscReal *hmin, PetscReal *hmax)
{
  PetscFunctionBegin;
  if (hmin) *hmin = c->hmin;
  if (hmax) *hmax = c->hmax;
  PetscFunctionReturn(0);
}

PetscErrorCode SweConvergenceGetPath(SweConvergence c, const char **path)
{
  PetscFunctionBegin;
  *path = c->path;
  PetscFunctionReturn(0);
}

/* The index of delta_eta among the study's delta eta, -1 if the study did not solve it. */
static PetscInt StudiedIndex(SweConvergence c, PetscReal delta_eta)
{
  PetscInt k = -1;
  for (PetscInt i = 0; i < c->ndeta; i++)
    if (PetscAbsReal(c->deta[i] - delta_eta) < 1e-6) k = i;
  return k;
}

/* The strait's models of quantity q at every studied delta eta. */
static void QuantityModels(SweConvergence c, SweConvergenceQuantity q, const Model *m[])
{
  for (PetscInt k = 0; k < c->ndeta; k++) m[k] = &c->model[k][q];
}

/* Region r's models of quantity q at every studied delta eta. */
static void RegionModels(SweConvergence c, SweConvergenceRegionQuantity q, PetscInt r, const Model *m[])
{
  for (PetscInt k = 0; k < c->ndeta; k++) m[k] = &c->rmodel[(k * c->nregion + r) * SWE_CONVERGENCE_NREGION_QUANTITY + q];
}

/* The relative error at h for delta_eta from the models m[k] of one quantity at the study's delta eta k. */
static void EstimateModels(SweConvergence c, const Model *const m[], PetscReal delta_eta, PetscReal h, PetscReal *rel_error, PetscBool *studied)
{
  PetscInt k = StudiedIndex(c, delta_eta);

  *rel_error = NAN;
  if (studied) *studied = PETSC_FALSE;
  if (!(h >= c->hmin * (1 - SWE_CONVERGENCE_RANGE_TOLERANCE) && h <= c->hmax * (1 + SWE_CONVERGENCE_RANGE_TOLERANCE))) return;
  h = PetscMin(PetscMax(h, c->hmin), c->hmax);
  if (k >= 0) {
    if (m[k]->have) *rel_error = PetscAbsReal(m[k]->C) * PetscPowReal(h, m[k]->p) / PetscAbsReal(m[k]->limit);
    if (studied) *studied = PETSC_TRUE;
  } else {
    /* a delta eta the study did not solve: the largest of the studied ones, unknown if one has no model */
    PetscReal e = 0;
    for (PetscInt i = 0; i < c->ndeta; i++) {
      if (!m[i]->have) return;
      e = PetscMax(e, PetscAbsReal(m[i]->C) * PetscPowReal(h, m[i]->p) / PetscAbsReal(m[i]->limit));
    }
    *rel_error = e;
  }
}

PetscErrorCode SweConvergenceEstimate(SweConvergence c, SweConvergenceQuantity q, PetscReal delta_eta, PetscReal h, PetscReal *rel_error,
                                      PetscBool *studied)
{
  const Model *m[SWE_CONVERGENCE_MAX_DELTA_ETA];

  PetscFunctionBegin;
  PetscCheck(q >= 0 && q < SWE_CONVERGENCE_NQUANTITY, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "quantity %d is not a SweConvergenceQuantity",
             (int)q);
  QuantityModels(c, q, m);
  EstimateModels(c, m, delta_eta, h, rel_error, studied);
  PetscFunctionReturn(0);
}

PetscErrorCode SweConvergenceEstimateRegions(SweConvergence c, SweConvergenceRegionQuantity q, PetscReal delta_eta, PetscReal h,
                                             PetscReal rel_error[], PetscBool *studied)
{
  const Model *m[SWE_CONVERGENCE_MAX_DELTA_ETA];

  PetscFunctionBegin;
  PetscCheck(q >= 0 && q < SWE_CONVERGENCE_NREGION_QUANTITY, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "quantity %d is not a SweConvergenceRegionQuantity", (int)q);
  if (studied) *studied = PETSC_FALSE;
  for (PetscInt r = 0; r < c->nregion; r++) {
    RegionModels(c, q, r, m);
    EstimateModels(c, m, delta_eta, h, &rel_error[r], studied);
  }
  PetscFunctionReturn(0);
}

/* The lower bound at h for delta_eta from the quantities m[k]: at a studied level only (within
   SWE_CONVERGENCE_RANGE_TOLERANCE); for a delta eta not studied the smallest of the studied ones. */
static void LowerBoundModels(SweConvergence c, const Model *const m[], PetscReal delta_eta, PetscReal h, PetscReal *lb)
{
  PetscInt L = -1, k = StudiedIndex(c, delta_eta);

  *lb = NAN;
  for (PetscInt i = 0; i < c->nlevel; i++)
    if (PetscAbsReal(h - c->hlevel[i]) <= SWE_CONVERGENCE_RANGE_TOLERANCE * c->hlevel[i]) L = i;
  if (L < 0) return;
  if (k >= 0) {
    if (m[k]->have_lb) *lb = m[k]->lb[L];
  } else {
    PetscReal b = PETSC_MAX_REAL;
    for (PetscInt i = 0; i < c->ndeta; i++) {
      if (!m[i]->have_lb) return;
      b = PetscMin(b, m[i]->lb[L]);
    }
    *lb = b;
  }
}

PetscErrorCode SweConvergenceLowerBound(SweConvergence c, SweConvergenceQuantity q, PetscReal delta_eta, PetscReal h, PetscReal *lb)
{
  const Model *m[SWE_CONVERGENCE_MAX_DELTA_ETA];

  PetscFunctionBegin;
  PetscCheck(q >= 0 && q < SWE_CONVERGENCE_NQUANTITY, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "quantity %d is not a SweConvergenceQuantity",
             (int)q);
  QuantityModels(c, q, m);
  LowerBoundModels(c, m, delta_eta, h, lb);
  PetscFunctionReturn(0);
}

PetscErrorCode SweConvergenceLowerBoundRegions(SweConvergence c, SweConvergenceRegionQuantity q, PetscReal delta_eta, PetscReal h, PetscReal lb[])
{
  const Model *m[SWE_CONVERGENCE_MAX_DELTA_ETA];

  PetscFunctionBegin;
  PetscCheck(q >= 0 && q < SWE_CONVERGENCE_NREGION_QUANTITY, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "quantity %d is not a SweConvergenceRegionQuantity", (int)q);
  for (PetscInt r = 0; r < c->nregion; r++) {
    RegionModels(c, q, r, m);
    LowerBoundModels(c, m, delta_eta, h, &lb[r]);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode SweConvergenceGetRegions(SweConvergence c, PetscInt *n, const char *const **names)
{
  PetscFunctionBegin;
  if (n) *n = c->nregion;
  if (names) *names = (const char *const *)c->rname;
  PetscFunctionReturn(0);
}

PetscErrorCode SweConvergenceCheckRegions(SweConvergence c, PetscInt n, const char *const names[], const char what[])
{
  PetscFunctionBegin;
  if (!c->nregion) PetscFunctionReturn(0);
  PetscCheck(n == c->nregion, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: the study has %" PetscInt_FMT " regions (region_peak_speed[0] to [%" PetscInt_FMT "]) but %s has %" PetscInt_FMT
             ": a study of other regions (move it aside and rerun examples/mesh_convergence.py)",
             c->path, c->nregion, c->nregion - 1, what, n);
  for (PetscInt r = 0; r < n; r++)
    PetscCheck(names && names[r] && !strcmp(names[r], c->rname[r]), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s: region %" PetscInt_FMT " of the study is '%s' (member delta_eta[0].quantities[%d].where) but region %" PetscInt_FMT
               " of %s is '%s': a study of other regions (move it aside and rerun examples/mesh_convergence.py)",
               c->path, r, c->rname[r], c->rwhere[r], r, what, names && names[r] ? names[r] : "(unnamed)");
  PetscFunctionReturn(0);
}

/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Current fields for ships: uniform currents and scenario files of the solver (P2 in space, linear in time). */
#include "vessel_impl.h"
#include "bogaz_support.h"

#include <math.h>
#include <string.h>

/* ------------------------------------------------------------------ object */
static PetscInt64 CurrentSerial = 0;

PetscErrorCode BogazCurrentCreateUniform(MPI_Comm comm, PetscReal ue, PetscReal vn, BogazCurrent *cur)
{
  BogazCurrent c;

  PetscFunctionBegin;
  PetscCheck(!PetscIsInfOrNanReal(ue) && !PetscIsInfOrNanReal(vn), comm, PETSC_ERR_ARG_OUTOFRANGE, "uniform current (%g, %g) m/s is not finite",
             (double)ue, (double)vn);
  PetscCall(PetscNew(&c));
  c->comm       = comm;
  c->serial     = ++CurrentSerial;
  c->kind       = 0;
  c->uniform[0] = ue;
  c->uniform[1] = vn;
  PetscCall(PetscStrncpy(c->name, "uniform", sizeof(c->name)));
  *cur = c;
  PetscFunctionReturn(0);
}

PetscErrorCode BogazCurrentSetUniform(BogazCurrent c, PetscReal ue, PetscReal vn)
{
  PetscFunctionBegin;
  PetscCheck(c->kind == 0, c->comm, PETSC_ERR_ARG_WRONGSTATE, "BogazCurrentSetUniform() on a scenario current");
  c->uniform[0] = ue;
  c->uniform[1] = vn;
  PetscFunctionReturn(0);
}

PetscErrorCode BogazCurrentDestroy(BogazCurrent *cur)
{
  BogazCurrent c;

  PetscFunctionBegin;
  if (!cur || !*cur) PetscFunctionReturn(0);
  c = *cur;
  for (PetscInt k = 0; k < c->nlev; k++) {
    PetscCall(PetscFree(c->u[k]));
    PetscCall(PetscFree(c->v[k]));
    PetscCall(PetscFree(c->ue[k]));
    PetscCall(PetscFree(c->ve[k]));
  }
  PetscCall(PetscFree4(c->u, c->v, c->ue, c->ve));
  PetscCall(PetscFree2(c->time, c->deta));
  PetscCall(PetscFree2(c->wind, c->wind_from));
  PetscCall(BogazLocatorDestroy(&c->loc));
  PetscCall(BogazMeshDestroy(&c->mesh));
  PetscCall(PetscFree(c));
  *cur = NULL;
  PetscFunctionReturn(0);
}

PetscErrorCode BogazCurrentGetInfo(BogazCurrent c, const char **name, const char **kind, PetscReal *t0, PetscReal *t1)
{
  static const char *kinds[] = {"uniform", "steady", "transient"};

  PetscFunctionBegin;
  if (name) *name = c->name;
  if (kind) *kind = kinds[c->kind];
  if (t0) *t0 = c->kind == 2 ? c->time[0] : 0;
  if (t1) *t1 = c->kind == 2 ? c->time[c->nlev - 1] : 0;
  PetscFunctionReturn(0);
}

PetscErrorCode BogazCurrentGetDeltaEta(BogazCurrent c, PetscReal t, PetscReal *deta)
{
  PetscInt k = 0;

  PetscFunctionBegin;
  PetscCheck(c->kind != 0, c->comm, PETSC_ERR_ARG_WRONGSTATE, "a uniform current has no delta eta");
  while (k + 1 < c->nlev && c->time[k + 1] <= t) k++;
  if (k + 1 < c->nlev && t > c->time[k]) *deta = c->deta[k] + (t - c->time[k]) / (c->time[k + 1] - c->time[k]) * (c->deta[k + 1] - c->deta[k]);
  else *deta = c->deta[k];
  PetscFunctionReturn(0);
}

/* Open the scenario of path chosen by group name (name != NULL) or by delta_eta. */
static PetscErrorCode CreateFromScenario(MPI_Comm comm, const char path[], const char want[], PetscReal delta_eta, BogazCurrent *cur)
{
  BogazCurrent        c;
  BogazScenarioReader r;
  BogazScenarioKind   kind;
  const char         *name;
  const PetscReal    *time;
  const PetscInt     *edge;

  PetscFunctionBegin;
  PetscCall(BogazScenarioReaderOpen(comm, path, want, delta_eta, &r));
  PetscCall(BogazScenarioReaderGetName(r, &name));
  PetscCall(PetscNew(&c));
  c->comm   = comm;
  c->serial = ++CurrentSerial;
  PetscCall(PetscStrncpy(c->name, name, sizeof(c->name)));
  PetscCall(BogazScenarioReaderReadMesh(r, &c->mesh));
  PetscCall(BogazMeshGetSizes(c->mesh, &c->nv, &c->nt, NULL));
  PetscCall(BogazMeshGetEdges(c->mesh, &c->ne, &edge, &c->tedge));
  PetscCall(BogazMeshGetNodes(c->mesh, &c->xy));
  PetscCall(BogazMeshGetTriangles(c->mesh, &c->tri));
  PetscCall(BogazMeshGetDepth(c->mesh, &c->depth));
  PetscCall(BogazLocatorCreate(c->mesh, &c->loc));
  PetscCall(BogazScenarioReaderGetLevels(r, &kind, &c->nlev, &time));
  c->kind = kind; /* 1 steady, 2 transient */
  PetscCall(PetscMalloc2(c->nlev, &c->time, c->nlev, &c->deta));
  PetscCall(PetscArraycpy(c->time, time, c->nlev));
  PetscCall(PetscCalloc4(c->nlev, &c->u, c->nlev, &c->v, c->nlev, &c->ue, c->nlev, &c->ve));
  PetscCall(PetscMalloc2(c->nlev, &c->wind, c->nlev, &c->wind_from));
  for (PetscInt k = 0; k < c->nlev; k++) {
    PetscReal w, f;
    PetscCall(BogazScenarioReaderGetDeltaEta(r, k, &c->deta[k]));
    /* a scenario or level that records no wind had none */
    PetscCall(BogazScenarioReaderGetWind(r, k, &w, &f));
    c->wind[k]      = w == w ? w : 0;
    c->wind_from[k] = w == w ? f * BOGAZ_DEG : 0;
    PetscCall(PetscMalloc1(c->nv, &c->u[k]));
    PetscCall(BogazScenarioReaderReadField(r, c->mesh, k, BOGAZ_SCENARIO_U, c->u[k]));
    PetscCall(PetscMalloc1(c->nv, &c->v[k]));
    PetscCall(BogazScenarioReaderReadField(r, c->mesh, k, BOGAZ_SCENARIO_V, c->v[k]));
    PetscCall(PetscMalloc1(c->ne, &c->ue[k]));
    PetscCall(BogazScenarioReaderReadField(r, c->mesh, k, BOGAZ_SCENARIO_U_EDGE, c->ue[k]));
    PetscCall(PetscMalloc1(c->ne, &c->ve[k]));
    PetscCall(BogazScenarioReaderReadField(r, c->mesh, k, BOGAZ_SCENARIO_V_EDGE, c->ve[k]));
  }
  PetscCall(BogazScenarioReaderDestroy(&r));
  PetscCall(PetscInfo(NULL, "scenario %s (%s, %" PetscInt_FMT " levels) from %s\n", c->name, c->kind == 1 ? "steady" : "transient", c->nlev, path));
  *cur = c;
  PetscFunctionReturn(0);
}

PetscErrorCode BogazCurrentCreateFromScenario(MPI_Comm comm, const char path[], PetscReal delta_eta, BogazCurrent *cur)
{
  PetscFunctionBegin;
  PetscCall(CreateFromScenario(comm, path, NULL, delta_eta, cur));
  PetscFunctionReturn(0);
}

PetscErrorCode BogazCurrentCreateFromScenarioName(MPI_Comm comm, const char path[], const char name[], BogazCurrent *cur)
{
  PetscFunctionBegin;
  PetscCheck(name && name[0], comm, PETSC_ERR_ARG_NULL, "empty scenario name");
  PetscCall(CreateFromScenario(comm, path, name, NAN, cur));
  PetscFunctionReturn(0);
}

PetscErrorCode BogazCurrentSetUniformWind(BogazCurrent c, PetscReal speed, PetscReal from)
{
  PetscFunctionBegin;
  PetscCheck(c->kind == 0, c->comm, PETSC_ERR_ARG_WRONGSTATE, "BogazCurrentSetUniformWind() on a scenario current (its wind is the scenario's)");
  PetscCheck(!PetscIsInfOrNanReal(speed) && speed >= 0, c->comm, PETSC_ERR_ARG_OUTOFRANGE, "wind speed %g m/s must be a finite number >= 0",
             (double)speed);
  PetscCheck(!PetscIsInfOrNanReal(from), c->comm, PETSC_ERR_ARG_OUTOFRANGE, "wind direction %g rad is not a finite angle", (double)from);
  c->uniform_wind[0] = speed;
  c->uniform_wind[1] = from;
  PetscFunctionReturn(0);
}

/* Wind from a direction, as the angle [0, 2 pi) clockwise from grid north. */
static PetscReal WrapFrom(PetscReal a)
{
  a = PetscFmodReal(a, 2 * PETSC_PI);
  return a < 0 ? a + 2 * PETSC_PI : a;
}

PetscErrorCode BogazCurrentGetWind(BogazCurrent c, PetscReal t, PetscReal *speed, PetscReal *from)
{
  PetscInt k = 0;

  PetscFunctionBegin;
  PetscCheck(!PetscIsInfOrNanReal(t), c->comm, PETSC_ERR_ARG_OUTOFRANGE, "time %g s is not a finite number", (double)t);
  if (c->kind == 0) {
    *speed = c->uniform_wind[0];
    *from  = WrapFrom(c->uniform_wind[1]);
    PetscFunctionReturn(0);
  }
  while (k + 1 < c->nlev && c->time[k + 1] <= t) k++;
  if (k + 1 < c->nlev && t > c->time[k]) {
    /* speed linear in time; the direction through its unit vector (the short way round) */
    PetscReal w = (t - c->time[k]) / (c->time[k + 1] - c->time[k]), f0 = c->wind_from[k], f1 = c->wind_from[k + 1];
    PetscReal ex = (1 - w) * PetscSinReal(f0) + w * PetscSinReal(f1), ny = (1 - w) * PetscCosReal(f0) + w * PetscCosReal(f1);
    *speed = (1 - w) * c->wind[k] + w * c->wind[k + 1];
    *from  = WrapFrom(ex == 0 && ny == 0 ? f0 : PetscAtan2Real(ex, ny));
  } else {
    *speed = c->wind[k];
    *from  = WrapFrom(c->wind_from[k]);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode BogazCurrentSetTimeShift(BogazCurrent c, PetscReal shift)
{
  PetscFunctionBegin;
  PetscCheck(!PetscIsInfOrNanReal(shift), c->comm, PETSC_ERR_ARG_OUTOFRANGE, "time shift is not a finite number");
  c->tshift = shift;
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------------ sampling (pure) */
/* P2 value and gradient of one field in triangle t at barycentric b, with the gradients of the
   barycentric coordinates gb (2 per vertex): BogazP2Evaluate, the basis of BogazMeshInterpolate. */
static inline void P2(const PetscInt *v, const PetscInt *e, const PetscReal b[3], const PetscReal gb[6], const PetscReal *fn, const PetscReal *fe,
                      PetscReal *val, PetscReal grad[2])
{
  const PetscReal f[3] = {fn[v[0]], fn[v[1]], fn[v[2]]}, fm[3] = {fe[e[0]], fe[e[1]], fe[e[2]]};

  *val = BogazP2Evaluate(b, (const PetscReal(*)[2])gb, f, fm, grad);
}

int BogazCurrentSample(BogazCurrent c, PetscReal t, PetscReal x, PetscReal y, PetscInt *hint, PetscReal uv[2], PetscReal duv[6])
{
  PetscReal       b[3], gb[6] = {0, 0, 0, 0, 0, 0}, w = 0, rate = 0, ua, va, ub, vb, gua[2], gva[2], gub[2], gvb[2];
  PetscInt        tri, k = 0;
  const PetscInt *v, *e;

  if (c->kind == 0) {
    uv[0] = c->uniform[0];
    uv[1] = c->uniform[1];
    if (duv)
      for (int i = 0; i < 6; i++) duv[i] = 0;
    return 0;
  }
  tri = BogazLocatorFind(c->loc, x, y, hint ? *hint : -1, b);
  if (tri < 0) {
    uv[0] = uv[1] = 0;
    if (duv)
      for (int i = 0; i < 6; i++) duv[i] = 0;
    return -1;
  }
  if (hint) *hint = tri;
  v = &c->tri[3 * tri];
  e = &c->tedge[3 * tri];
  if (duv) {
    const PetscReal *p0 = &c->xy[2 * v[0]], *p1 = &c->xy[2 * v[1]], *p2 = &c->xy[2 * v[2]];
    PetscReal        a2 = (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p1[1] - p0[1]) * (p2[0] - p0[0]);
    gb[0] = (p1[1] - p2[1]) / a2, gb[1] = (p2[0] - p1[0]) / a2;
    gb[2] = (p2[1] - p0[1]) / a2, gb[3] = (p0[0] - p2[0]) / a2;
    gb[4] = (p0[1] - p1[1]) / a2, gb[5] = (p1[0] - p0[0]) / a2;
  }
  if (c->kind == 2 && c->nlev > 1) {
    t += c->tshift;
    if (t <= c->time[0]) k = 0, w = 0;
    else if (t >= c->time[c->nlev - 1]) k = c->nlev - 2, w = 1;
    else {
      PetscInt lo = 0, hi = c->nlev - 1;
      while (hi - lo > 1) {
        PetscInt mid = (lo + hi) / 2;
        if (c->time[mid] <= t) lo = mid;
        else hi = mid;
      }
      k    = lo;
      w    = (t - c->time[k]) / (c->time[k + 1] - c->time[k]);
      rate = 1 / (c->time[k + 1] - c->time[k]);
    }
  }
  P2(v, e, b, gb, c->u[k], c->ue[k], &ua, duv ? gua : NULL);
  P2(v, e, b, gb, c->v[k], c->ve[k], &va, duv ? gva : NULL);
  if (c->kind == 2 && c->nlev > 1) {
    P2(v, e, b, gb, c->u[k + 1], c->ue[k + 1], &ub, duv ? gub : NULL);
    P2(v, e, b, gb, c->v[k + 1], c->ve[k + 1], &vb, duv ? gvb : NULL);
    uv[0] = (1 - w) * ua + w * ub;
    uv[1] = (1 - w) * va + w * vb;
    if (duv) {
      duv[0] = rate * (ub - ua);
      duv[1] = rate * (vb - va);
      duv[2] = (1 - w) * gua[0] + w * gub[0];
      duv[3] = (1 - w) * gua[1] + w * gub[1];
      duv[4] = (1 - w) * gva[0] + w * gvb[0];
      duv[5] = (1 - w) * gva[1] + w * gvb[1];
    }
  } else {
    uv[0] = ua;
    uv[1] = va;
    if (duv) {
      duv[0] = duv[1] = 0;
      duv[2] = gua[0], duv[3] = gua[1], duv[4] = gva[0], duv[5] = gva[1];
    }
  }
  return 0;
}

PetscReal BogazCurrentDepth(BogazCurrent c, PetscReal x, PetscReal y, PetscInt *hint)
{
  PetscReal b[3];
  PetscInt  tri;

  if (c->kind == 0) return PETSC_INFINITY;
  tri = BogazLocatorFind(c->loc, x, y, hint ? *hint : -1, b);
  if (tri < 0) return -1;
  if (hint) *hint = tri;
  if (!c->depth) return PETSC_INFINITY;
  return BogazMeshInterpolate(c->mesh, tri, b, c->depth, NULL);
}

PetscReal BogazCurrentWallDistance(BogazCurrent c, PetscReal x, PetscReal y)
{
  if (c->kind == 0) return PETSC_INFINITY;
  return BogazLocatorWallDistance(c->loc, x, y, NULL);
}

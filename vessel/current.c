/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Current fields for ships: uniform currents and scenario files of the solver (P2 in space, linear in time; two-layer ones averaged over a draught).
 */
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
  for (PetscInt k = 0; k < c->nlev && c->nlayer == 2; k++) {
    PetscCall(PetscFree4(c->u2[k], c->v2[k], c->ue2[k], c->ve2[k]));
    PetscCall(PetscFree2(c->eta[k], c->zeta[k]));
  }
  PetscCall(PetscFree4(c->u2, c->v2, c->ue2, c->ve2));
  PetscCall(PetscFree2(c->eta, c->zeta));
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
  PetscCall(BogazScenarioReaderGetLayerCount(r, &c->nlayer));
  if (c->nlayer == 2) {
    /* the lower layer, its interface and the surface: the layers' spans over the draught */
    PetscCheck(c->depth, comm, PETSC_ERR_FILE_UNEXPECTED,
               "%s: two-layer scenario %s on a mesh without depth (the lower layer spans bed to interface)", path, name);
    PetscCall(PetscCalloc4(c->nlev, &c->u2, c->nlev, &c->v2, c->nlev, &c->ue2, c->nlev, &c->ve2));
    PetscCall(PetscCalloc2(c->nlev, &c->eta, c->nlev, &c->zeta));
    for (PetscInt k = 0; k < c->nlev; k++) {
      PetscCall(PetscMalloc4(c->nv, &c->u2[k], c->nv, &c->v2[k], c->ne, &c->ue2[k], c->ne, &c->ve2[k]));
      PetscCall(PetscMalloc2(c->nv, &c->eta[k], c->nv, &c->zeta[k]));
      PetscCall(BogazScenarioReaderReadField(r, c->mesh, k, BOGAZ_SCENARIO_U_LOWER, c->u2[k]));
      PetscCall(BogazScenarioReaderReadField(r, c->mesh, k, BOGAZ_SCENARIO_V_LOWER, c->v2[k]));
      PetscCall(BogazScenarioReaderReadField(r, c->mesh, k, BOGAZ_SCENARIO_U_LOWER_EDGE, c->ue2[k]));
      PetscCall(BogazScenarioReaderReadField(r, c->mesh, k, BOGAZ_SCENARIO_V_LOWER_EDGE, c->ve2[k]));
      PetscCall(BogazScenarioReaderReadField(r, c->mesh, k, BOGAZ_SCENARIO_ETA, c->eta[k]));
      PetscCall(BogazScenarioReaderReadField(r, c->mesh, k, BOGAZ_SCENARIO_INTERFACE, c->zeta[k]));
    }
  }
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
  PetscCall(PetscInfo(NULL, "scenario %s (%s, %" PetscInt_FMT " levels, %" PetscInt_FMT " layers) from %s\n", c->name,
                      c->kind == 1 ? "steady" : "transient", c->nlev, c->nlayer, path));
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

PetscErrorCode BogazCurrentGetLayerCount(BogazCurrent c, PetscInt *nlayer)
{
  PetscFunctionBegin;
  *nlayer = c->kind == 0 ? 1 : c->nlayer;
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

/* The triangle holding (x, y) with its barycentric coordinates b (hint updated), or -1 with the current
   and its rates zeroed (outside the mesh). */
static PetscInt LocateOrZero(BogazCurrent c, PetscReal x, PetscReal y, PetscInt *hint, PetscReal b[3], PetscReal uv[2], PetscReal duv[6])
{
  PetscInt tri = BogazLocatorFind(c->loc, x, y, hint ? *hint : -1, b);
  if (tri < 0) {
    uv[0] = uv[1] = 0;
    if (duv)
      for (int i = 0; i < 6; i++) duv[i] = 0;
    return -1;
  }
  if (hint) *hint = tri;
  return tri;
}

/* Gradients of the barycentric coordinates of triangle v: gb[2 j + d] = d lambda_j / d x_d. */
static void BarycentricGradients(BogazCurrent c, const PetscInt *v, PetscReal gb[6])
{
  const PetscReal *p0 = &c->xy[2 * v[0]], *p1 = &c->xy[2 * v[1]], *p2 = &c->xy[2 * v[2]];
  PetscReal        a2 = (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p1[1] - p0[1]) * (p2[0] - p0[0]);
  gb[0] = (p1[1] - p2[1]) / a2, gb[1] = (p2[0] - p1[0]) / a2;
  gb[2] = (p2[1] - p0[1]) / a2, gb[3] = (p0[0] - p2[0]) / a2;
  gb[4] = (p0[1] - p1[1]) / a2, gb[5] = (p1[0] - p0[0]) / a2;
}

/* The time levels [k, k + 1] of a transient scenario around t (plus the time shift, clamped to its
   span), the weight w of level k + 1 and the rate 1/(t_{k+1} - t_k) (0 when clamped). */
static void TimeBracket(BogazCurrent c, PetscReal t, PetscInt *k, PetscReal *w, PetscReal *rate)
{
  t += c->tshift;
  if (t <= c->time[0]) *k = 0, *w = 0;
  else if (t >= c->time[c->nlev - 1]) *k = c->nlev - 2, *w = 1;
  else {
    PetscInt lo = 0, hi = c->nlev - 1;
    while (hi - lo > 1) {
      PetscInt mid = (lo + hi) / 2;
      if (c->time[mid] <= t) lo = mid;
      else hi = mid;
    }
    *k    = lo;
    *w    = (t - c->time[*k]) / (c->time[*k + 1] - c->time[*k]);
    *rate = 1 / (c->time[*k + 1] - c->time[*k]);
  }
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
  tri = LocateOrZero(c, x, y, hint, b, uv, duv);
  if (tri < 0) return -1;
  v = &c->tri[3 * tri];
  e = &c->tedge[3 * tri];
  if (duv) BarycentricGradients(c, v, gb);
  if (c->kind == 2 && c->nlev > 1) TimeBracket(c, t, &k, &w, &rate);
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

/* A value with its rates (d/dt, d/dx, d/dy). */
typedef struct {
  PetscReal f, d[3];
} Jet;

/* One field at the sample's triangle (vertices v, edges e, barycentric b, their gradients gb) and
   time (level k, weight w to level k + 1 at rate 1/dt; two: whether there is a level k + 1): P2
   from node values fn and edge values fe, P1 from fn alone (fe NULL). */
static Jet FieldJet(const PetscInt *v, const PetscInt *e, const PetscReal b[3], const PetscReal gb[6], PetscInt k, PetscReal w, PetscReal rate,
                    int two, PetscReal *const *fn, PetscReal *const *fe)
{
  Jet       j;
  PetscReal val[2], grad[2][2];

  for (int l = 0; l < 1 + two; l++) {
    const PetscReal *n = fn[k + l];
    if (fe) P2(v, e, b, gb, n, fe[k + l], &val[l], grad[l]);
    else {
      val[l]     = b[0] * n[v[0]] + b[1] * n[v[1]] + b[2] * n[v[2]];
      grad[l][0] = n[v[0]] * gb[0] + n[v[1]] * gb[2] + n[v[2]] * gb[4];
      grad[l][1] = n[v[0]] * gb[1] + n[v[1]] * gb[3] + n[v[2]] * gb[5];
    }
  }
  if (two) {
    j.f    = (1 - w) * val[0] + w * val[1];
    j.d[0] = rate * (val[1] - val[0]);
    j.d[1] = (1 - w) * grad[0][0] + w * grad[1][0];
    j.d[2] = (1 - w) * grad[0][1] + w * grad[1][1];
  } else {
    j.f    = val[0];
    j.d[0] = 0;
    j.d[1] = grad[0][0];
    j.d[2] = grad[0][1];
  }
  return j;
}

int BogazCurrentSampleDraught(BogazCurrent c, PetscReal t, PetscReal x, PetscReal y, PetscReal draught, PetscInt *hint, PetscReal uv[2],
                              PetscReal duv[6])
{
  PetscReal       b[3], gb[6], w = 0, rate = 0, H1, H2, T = draught;
  PetscInt        tri, k = 0;
  int             two = 0;
  const PetscInt *v, *e;
  Jet             u1[2], u2[2], eta, zeta, dep, h1, h2, m[2];

  /* a single-layer or uniform current, or no hull below the surface: the surface current */
  if (c->kind == 0 || c->nlayer != 2 || !(draught > 0)) return BogazCurrentSample(c, t, x, y, hint, uv, duv);
  tri = LocateOrZero(c, x, y, hint, b, uv, duv);
  if (tri < 0) return -1;
  v = &c->tri[3 * tri];
  e = &c->tedge[3 * tri];
  BarycentricGradients(c, v, gb);
  if (c->kind == 2 && c->nlev > 1) {
    two = 1;
    TimeBracket(c, t, &k, &w, &rate);
  }
  u1[0] = FieldJet(v, e, b, gb, k, w, rate, two, c->u, c->ue);
  u1[1] = FieldJet(v, e, b, gb, k, w, rate, two, c->v, c->ve);
  u2[0] = FieldJet(v, e, b, gb, k, w, rate, two, c->u2, c->ue2);
  u2[1] = FieldJet(v, e, b, gb, k, w, rate, two, c->v2, c->ve2);
  eta   = FieldJet(v, e, b, gb, k, w, rate, two, c->eta, NULL);
  zeta  = FieldJet(v, e, b, gb, k, w, rate, two, c->zeta, NULL);
  {
    PetscReal *const dd[1] = {(PetscReal *)c->depth};
    dep                    = FieldJet(v, e, b, gb, 0, 0, 0, 0, dd, NULL);
  }
  /* the layers' spans: upper [zeta, eta], lower [-h, zeta], each at least 0 */
  H1 = PetscMax(eta.f - zeta.f, 0);
  H2 = PetscMax(zeta.f + dep.f, 0);
  for (int i = 0; i < 3; i++) {
    h1.d[i] = eta.f - zeta.f > 0 ? eta.d[i] - zeta.d[i] : 0;
    h2.d[i] = zeta.f + dep.f > 0 ? zeta.d[i] + dep.d[i] : 0;
  }
  if (T <= H1 || H1 + H2 <= 0) m[0] = u1[0], m[1] = u1[1]; /* the hull within the upper layer */
  else if (T <= H1 + H2) {
    /* mean over [eta - T, eta]: (H1 u1 + (T - H1) u2) / T; its rate u2' + (H1 (u1' - u2') + H1' (u1 - u2)) / T */
    for (int q = 0; q < 2; q++) {
      m[q].f = (H1 * u1[q].f + (T - H1) * u2[q].f) / T;
      for (int i = 0; i < 3; i++) m[q].d[i] = u2[q].d[i] + (H1 * (u1[q].d[i] - u2[q].d[i]) + h1.d[i] * (u1[q].f - u2[q].f)) / T;
    }
  } else {
    /* the hull reaches the bed: the mean over the whole column, (H1 u1 + H2 u2) / (H1 + H2) */
    PetscReal Hs = H1 + H2;
    for (int q = 0; q < 2; q++) {
      m[q].f = (H1 * u1[q].f + H2 * u2[q].f) / Hs;
      for (int i = 0; i < 3; i++) m[q].d[i] = (H1 * u1[q].d[i] + H2 * u2[q].d[i] + (u1[q].f - m[q].f) * h1.d[i] + (u2[q].f - m[q].f) * h2.d[i]) / Hs;
    }
  }
  uv[0] = m[0].f;
  uv[1] = m[1].f;
  if (duv) {
    duv[0] = m[0].d[0], duv[1] = m[1].d[0];
    duv[2] = m[0].d[1], duv[3] = m[0].d[2];
    duv[4] = m[1].d[1], duv[5] = m[1].d[2];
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

/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Derived quantities of a current field: residual-consistent line fluxes, north-going marker, region figures. */
#include "solver_impl.h"

static PetscErrorCode Refresh(SweSolver s, const PetscScalar **x)
{
  PetscFunctionBegin;
  PetscCall(VecScatterBegin(s->toall, s->U, s->Uall, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(VecScatterEnd(s->toall, s->U, s->Uall, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(VecGetArrayRead(s->Uall, x));
  PetscFunctionReturn(0);
}

/* Velocity and water column of layer L at barycentric l in triangle t (two layers: the layer's
   thickness as the kernels have it, assemble_two.c). */
static void PointState(SweSolver s, const PetscScalar *x, PetscInt t, const PetscReal l[3], PetscInt L, PetscReal u[2], PetscReal *H)
{
  const PetscInt *v = &s->tri[3 * t];
  PetscReal       phi[6], eta = 0, zeta = 0, h = 0, dHe, dHh;

  BogazP2Basis(l, NULL, phi, NULL);
  for (PetscInt k = 0; k < 3; k++) {
    eta += l[k] * x[SweDofEta(s, v[k])];
    if (s->nl == 2) zeta += l[k] * x[SweDofEtaLayer(s, v[k], 1)];
    h += l[k] * s->depth[v[k]];
  }
  u[0] = u[1] = 0;
  for (PetscInt a = 0; a < 6; a++) {
    PetscInt pn = a < 3 ? v[a] : s->nv + s->tedge[3 * t + a - 3];
    u[0] += phi[a] * x[SweDofVelLayer(s, pn, L, 0)];
    u[1] += phi[a] * x[SweDofVelLayer(s, pn, L, 1)];
  }
  if (!H) return;
  if (s->nl == 1) s->column(&s->par, h, eta, H, &dHe, &dHh);
  else {
    PetscReal HL[2];
    SweLayerThicknesses(s->par.h_min, eta, zeta, h, HL);
    *H = HL[L];
  }
}

static PetscBool SegmentsCross(const PetscReal *a, const PetscReal *b, const PetscReal *c, const PetscReal *d)
{
  PetscReal d1 = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  PetscReal d2 = (b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]);
  PetscReal d3 = (d[0] - c[0]) * (a[1] - c[1]) - (d[1] - c[1]) * (a[0] - c[0]);
  PetscReal d4 = (d[0] - c[0]) * (b[1] - c[1]) - (d[1] - c[1]) * (b[0] - c[0]);
  /* touching counts as crossing: a vertex on the line is then cut off from both sides */
  return (PetscBool)(d1 * d2 <= 0 && d3 * d4 <= 0);
}

/* Flood fill from the open-south vertices over mesh edges that do not cross the polyline. */
static PetscErrorCode FloodSouth(SweSolver s, PetscInt n, const PetscReal *xy, PetscReal chi[], PetscBool *separates)
{
  PetscInt  *adj, *adjs, *fill, *queue, head = 0, tail = 0;
  PetscBool *cut;

  PetscFunctionBegin;
  PetscCall(PetscCalloc4(s->nv + 1, &adjs, 2 * s->ne, &adj, s->nv, &fill, s->nv, &queue));
  PetscCall(PetscCalloc1(s->ne, &cut));
  for (PetscInt e = 0; e < s->ne; e++) {
    const PetscReal *a = &s->xy[2 * s->edge[2 * e]], *b = &s->xy[2 * s->edge[2 * e + 1]];
    adjs[s->edge[2 * e] + 1]++;
    adjs[s->edge[2 * e + 1] + 1]++;
    for (PetscInt k = 0; k + 1 < n && !cut[e]; k++) cut[e] = SegmentsCross(a, b, &xy[2 * k], &xy[2 * k + 2]);
  }
  for (PetscInt i = 0; i < s->nv; i++) adjs[i + 1] += adjs[i];
  for (PetscInt e = 0; e < s->ne; e++) {
    PetscInt a = s->edge[2 * e], b = s->edge[2 * e + 1];
    adj[adjs[a] + fill[a]++] = e;
    adj[adjs[b] + fill[b]++] = e;
  }
  for (PetscInt i = 0; i < s->nv; i++) chi[i] = 0;
  for (PetscInt b = 0; b < s->nb; b++)
    if (s->btag[b] == BOGAZ_BC_OPEN_SOUTH)
      for (PetscInt k = 0; k < 2; k++) {
        PetscInt i = s->bedge[2 * b + k];
        if (chi[i] == 0) {
          chi[i]        = 1;
          queue[tail++] = i;
        }
      }
  while (head < tail) {
    PetscInt i = queue[head++];
    for (PetscInt j = adjs[i]; j < adjs[i + 1]; j++) {
      PetscInt e = adj[j], o = s->edge[2 * e] == i ? s->edge[2 * e + 1] : s->edge[2 * e];
      if (cut[e] || chi[o] != 0) continue;
      chi[o]        = 1;
      queue[tail++] = o;
    }
  }
  *separates = PETSC_TRUE;
  for (PetscInt b = 0; b < s->nb; b++)
    if (s->btag[b] == BOGAZ_BC_OPEN_NORTH && (chi[s->bedge[2 * b]] != 0 || chi[s->bedge[2 * b + 1]] != 0)) *separates = PETSC_FALSE;
  PetscCall(PetscFree4(adjs, adj, fill, queue));
  PetscCall(PetscFree(cut));
  PetscFunctionReturn(0);
}

PetscErrorCode SweLineIndicator_Private(SweSolver s, PetscInt n, const PetscReal xy[], PetscReal chi[])
{
  PetscReal *ext;
  PetscBool  sep;

  PetscFunctionBegin;
  PetscCheck(n >= 2, s->comm, PETSC_ERR_ARG_SIZ, "a flux line needs at least 2 points, got %" PetscInt_FMT, n);
  PetscCall(FloodSouth(s, n, xy, chi, &sep));
  if (sep) PetscFunctionReturn(0);
  /* a line that stops short of a shore: extend both ends along their end segments and try again */
  PetscCall(PetscMalloc1(2 * n, &ext));
  PetscCall(PetscArraycpy(ext, xy, 2 * n));
  for (PetscInt attempt = 1; attempt <= 3 && !sep; attempt++) {
    for (PetscInt end = 0; end < 2; end++) {
      PetscInt  i = end ? n - 1 : 0, j = end ? n - 2 : 1;
      PetscReal dx = xy[2 * i] - xy[2 * j], dy = xy[2 * i + 1] - xy[2 * j + 1], l = PetscSqrtReal(dx * dx + dy * dy), add = 100.0 * attempt;
      ext[2 * i]     = xy[2 * i] + dx / l * add;
      ext[2 * i + 1] = xy[2 * i + 1] + dy / l * add;
    }
    PetscCall(FloodSouth(s, n, ext, chi, &sep));
  }
  PetscCall(PetscFree(ext));
  PetscCheck(sep, s->comm, PETSC_ERR_ARG_WRONG, "the flux line from (%.0f, %.0f) to (%.0f, %.0f) does not separate the open ends", (double)xy[0],
             (double)xy[1], (double)xy[2 * n - 2], (double)xy[2 * n - 1]);
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverComputeLineFlux(SweSolver s, PetscInt n, const PetscReal xy[], PetscReal *flux)
{
  PetscFunctionBegin;
  PetscCall(SweSolverComputeLineFluxLayer(s, 0, n, xy, flux));
  PetscFunctionReturn(0);
}

static PetscErrorCode CheckLayer(SweSolver s, PetscInt layer)
{
  PetscFunctionBegin;
  PetscCheck(layer >= 0 && layer < s->nl, s->comm, PETSC_ERR_ARG_OUTOFRANGE,
             "layer %" PetscInt_FMT " does not exist (the column '%s' has %" PetscInt_FMT ")", layer, s->par.column, s->nl);
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverComputeLineFluxes(SweSolver s, PetscInt n, const PetscReal xy[], PetscReal flux[])
{
  PetscReal         *chi, Q[2] = {0, 0};
  const PetscScalar *x;

  PetscFunctionBegin;
  PetscCall(PetscMalloc1(s->nv, &chi));
  PetscCall(SweLineIndicator_Private(s, n, xy, chi));
  PetscCall(Refresh(s, &x));
  for (PetscInt t = 0; t < s->nt; t++) {
    const PetscInt *v  = &s->tri[3 * t];
    PetscReal       x0 = s->xy[2 * v[0]], y0 = s->xy[2 * v[0] + 1], x1 = s->xy[2 * v[1]], y1 = s->xy[2 * v[1] + 1], x2 = s->xy[2 * v[2]],
              y2 = s->xy[2 * v[2] + 1];
    PetscReal A  = 0.5 * ((x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)), gc[2];
    if (chi[v[0]] == chi[v[1]] && chi[v[1]] == chi[v[2]]) continue;
    /* grad chi = sum chi_k grad lambda_k */
    gc[0] = (chi[v[0]] * (y1 - y2) + chi[v[1]] * (y2 - y0) + chi[v[2]] * (y0 - y1)) / (2 * A);
    gc[1] = (chi[v[0]] * (x2 - x1) + chi[v[1]] * (x0 - x2) + chi[v[2]] * (x1 - x0)) / (2 * A);
    for (PetscInt q = 0; q < BOGAZ_TRI_QUAD_NPOINTS; q++)
      for (PetscInt L = 0; L < s->nl; L++) {
        PetscReal u[2], H;
        PointState(s, x, t, BogazTriQuadPoints[q], L, u, &H);
        Q[L] += BogazTriQuadWeights[q] * A * H * (gc[0] * u[0] + gc[1] * u[1]);
      }
  }
  PetscCall(VecRestoreArrayRead(s->Uall, &x));
  PetscCall(PetscFree(chi));
  for (PetscInt L = 0; L < s->nl; L++) flux[L] = Q[L];
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverComputeLineFluxLayer(SweSolver s, PetscInt layer, PetscInt n, const PetscReal xy[], PetscReal *flux)
{
  PetscReal q[2];

  PetscFunctionBegin;
  PetscCall(CheckLayer(s, layer));
  PetscCall(SweSolverComputeLineFluxes(s, n, xy, q));
  *flux = q[layer];
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverComputeBoundaryFlux(SweSolver s, PetscInt tag, PetscReal *flux)
{
  PetscFunctionBegin;
  PetscCall(SweSolverComputeBoundaryFluxLayer(s, 0, tag, flux));
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverComputeBoundaryFluxLayer(SweSolver s, PetscInt layer, PetscInt tag, PetscReal *flux)
{
  const PetscScalar *x;
  PetscReal          Q = 0;

  PetscFunctionBegin;
  PetscCall(CheckLayer(s, layer));
  PetscCall(Refresh(s, &x));
  for (PetscInt t = 0; t < s->nt; t++)
    for (PetscInt k = 0; k < 3; k++) {
      if (s->ttag[3 * t + k] != tag) continue;
      if (s->nl == 2 && tag != BOGAZ_BC_WALL) { /* the residual's own flux: upwind thickness and exit control */
        PetscReal q2[2];
        SweEdgeFluxTwoLayer_Private(s, t, k, x, q2);
        Q += q2[layer];
        continue;
      }
      {
        PetscInt         k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        const PetscReal *a = &s->xy[2 * s->tri[3 * t + k1]], *b = &s->xy[2 * s->tri[3 * t + k2]];
        PetscReal        n[2] = {b[1] - a[1], -(b[0] - a[0])}; /* outward, times the length */
        for (PetscInt q = 0; q < BOGAZ_EDGE_QUAD_NPOINTS; q++) {
          PetscReal l[3], u[2], H;
          l[k]  = 0;
          l[k1] = 1 - BogazEdgeQuadPoints[q];
          l[k2] = BogazEdgeQuadPoints[q];
          PointState(s, x, t, l, layer, u, &H);
          Q += BogazEdgeQuadWeights[q] * H * (u[0] * n[0] + u[1] * n[1]);
        }
      }
    }
  PetscCall(VecRestoreArrayRead(s->Uall, &x));
  *flux = Q;
  PetscFunctionReturn(0);
}

/* Unit direction of the nearest centreline segment to (x, y), oriented south to north. */
static void CentrelineDirection(PetscInt n, const PetscReal *cl, PetscReal x, PetscReal y, PetscReal d[2])
{
  PetscReal best = PETSC_MAX_REAL;
  d[0]           = 0;
  d[1]           = 1;
  for (PetscInt k = 0; k + 1 < n; k++) {
    PetscReal ax = cl[2 * k], ay = cl[2 * k + 1], bx = cl[2 * k + 2] - ax, by = cl[2 * k + 3] - ay, L2 = bx * bx + by * by, tt, px, py, dist;
    if (L2 <= 0) continue;
    tt   = PetscClipInterval(((x - ax) * bx + (y - ay) * by) / L2, 0, 1);
    px   = ax + tt * bx - x;
    py   = ay + tt * by - y;
    dist = px * px + py * py;
    if (dist < best) {
      best = dist;
      d[0] = bx / PetscSqrtReal(L2);
      d[1] = by / PetscSqrtReal(L2);
    }
  }
}

PetscErrorCode SweSolverComputeDiagnostics(SweSolver s, PetscInt ncl, const PetscReal cl[], PetscReal eps, PetscReal north[], PetscReal peak[],
                                           PetscReal mean[], PetscReal share[])
{
  const PetscScalar *x;
  PetscInt           nreg;
  const PetscInt    *treg;
  const char *const *names;
  PetscReal         *area;

  PetscFunctionBegin;
  PetscCheck(ncl >= 2, s->comm, PETSC_ERR_ARG_SIZ, "the centreline needs at least 2 points");
  PetscCall(BogazMeshGetRegions(s->mesh, &nreg, &treg, &names));
  PetscCall(Refresh(s, &x));
  if (north)
    for (PetscInt i = 0; i < s->nv; i++) {
      PetscReal d[2];
      CentrelineDirection(ncl, cl, s->xy[2 * i], s->xy[2 * i + 1], d);
      north[i] = (x[SweDofVel(s, i, 0)] * d[0] + x[SweDofVel(s, i, 1)] * d[1] > eps) ? 1.0 : 0.0;
    }
  if (treg && nreg > 0) {
    PetscCall(PetscCalloc1(nreg, &area));
    for (PetscInt r = 0; r < nreg; r++) peak[r] = mean[r] = share[r] = 0;
    for (PetscInt t = 0; t < s->nt; t++) {
      const PetscInt *v  = &s->tri[3 * t];
      PetscInt        r  = treg[t];
      PetscReal       x0 = s->xy[2 * v[0]], y0 = s->xy[2 * v[0] + 1], x1 = s->xy[2 * v[1]], y1 = s->xy[2 * v[1] + 1], x2 = s->xy[2 * v[2]],
                y2 = s->xy[2 * v[2] + 1];
      PetscReal A  = 0.5 * ((x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)), d[2];
      if (r < 0 || r >= nreg) continue;
      CentrelineDirection(ncl, cl, (x0 + x1 + x2) / 3, (y0 + y1 + y2) / 3, d);
      area[r] += A;
      for (PetscInt a = 0; a < 6; a++) {
        PetscInt  pn = a < 3 ? v[a] : s->nv + s->tedge[3 * t + a - 3];
        PetscReal uu = x[SweDofVel(s, pn, 0)], vv = x[SweDofVel(s, pn, 1)];
        peak[r] = PetscMax(peak[r], PetscSqrtReal(uu * uu + vv * vv));
      }
      for (PetscInt q = 0; q < BOGAZ_TRI_QUAD_NPOINTS; q++) {
        PetscReal u[2], w = BogazTriQuadWeights[q];
        PointState(s, x, t, BogazTriQuadPoints[q], 0, u, NULL);
        mean[r] += w * A * PetscSqrtReal(u[0] * u[0] + u[1] * u[1]);
        if (u[0] * d[0] + u[1] * d[1] > eps) share[r] += w * A;
      }
    }
    for (PetscInt r = 0; r < nreg; r++)
      if (area[r] > 0) {
        mean[r] /= area[r];
        share[r] /= area[r];
      }
    PetscCall(PetscFree(area));
  }
  PetscCall(VecRestoreArrayRead(s->Uall, &x));
  PetscFunctionReturn(0);
}

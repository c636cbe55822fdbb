/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Polygons with holes: creation, validation for meshing, area, containment and segment tests. */
#include "mesh_impl.h"

const char *BogazBoundaryTagName(PetscInt tag)
{
  switch (tag) {
  case BOGAZ_BC_WALL: return "wall";
  case BOGAZ_BC_OPEN_NORTH: return "open-north";
  case BOGAZ_BC_OPEN_SOUTH: return "open-south";
  default: return NULL;
  }
}

/* ---------------------------------------------------------------- polygons */

PetscErrorCode BogazPolygonCreate(PetscInt nring, const PetscInt ring_size[], BogazPolygon **poly)
{
  BogazPolygon *p;
  PetscInt      n = 0;

  PetscFunctionBegin;
  PetscCheck(nring >= 1, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "a polygon needs at least one ring, got %" PetscInt_FMT, nring);
  PetscCall(PetscNew(&p));
  p->nring = nring;
  PetscCall(PetscMalloc1(nring + 1, &p->ring_start));
  p->ring_start[0] = 0;
  for (PetscInt r = 0; r < nring; r++) {
    PetscCheck(ring_size[r] >= 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "ring %" PetscInt_FMT " has negative size", r);
    n += ring_size[r];
    p->ring_start[r + 1] = n;
  }
  PetscCall(PetscCalloc1(2 * n + 1, &p->xy));
  PetscCall(PetscMalloc1(n + 1, &p->tag));
  for (PetscInt i = 0; i < n; i++) p->tag[i] = BOGAZ_BC_WALL;
  *poly = p;
  PetscFunctionReturn(0);
}

PetscErrorCode BogazPolygonDestroy(BogazPolygon **poly)
{
  PetscFunctionBegin;
  if (!poly || !*poly) PetscFunctionReturn(0);
  PetscCall(PetscFree((*poly)->ring_start));
  PetscCall(PetscFree((*poly)->xy));
  PetscCall(PetscFree((*poly)->tag));
  PetscCall(PetscFree(*poly));
  PetscFunctionReturn(0);
}

static PetscReal RingSignedArea(const BogazPolygon *p, PetscInt r)
{
  PetscInt  s = p->ring_start[r], e = p->ring_start[r + 1];
  PetscReal a = 0, x0 = p->xy[2 * s], y0 = p->xy[2 * s + 1];

  /* shoelace relative to the first vertex, to keep UTM-sized coordinates from cancelling */
  for (PetscInt i = s; i < e; i++) {
    PetscInt j = (i + 1 < e) ? i + 1 : s;
    a += (p->xy[2 * i] - x0) * (p->xy[2 * j + 1] - y0) - (p->xy[2 * j] - x0) * (p->xy[2 * i + 1] - y0);
  }
  return 0.5 * a;
}

PetscReal BogazPolygonArea(const BogazPolygon *p)
{
  PetscReal a = 0;
  for (PetscInt r = 0; r < p->nring; r++) a += (r == 0 ? 1 : -1) * PetscAbsReal(RingSignedArea(p, r));
  return a;
}

static PetscBool OnSegment(const PetscReal a[2], const PetscReal b[2], const PetscReal p[2])
{
  return (PetscBool)(PetscMin(a[0], b[0]) <= p[0] && p[0] <= PetscMax(a[0], b[0]) && PetscMin(a[1], b[1]) <= p[1] && p[1] <= PetscMax(a[1], b[1]));
}

PetscBool BogazSegmentsIntersect_Private(const PetscReal a[2], const PetscReal b[2], const PetscReal c[2], const PetscReal d[2])
{
  PetscReal d1 = BogazOrient_Private(c, d, a), d2 = BogazOrient_Private(c, d, b), d3 = BogazOrient_Private(a, b, c),
            d4 = BogazOrient_Private(a, b, d);

  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return PETSC_TRUE;
  if (d1 == 0 && OnSegment(c, d, a)) return PETSC_TRUE;
  if (d2 == 0 && OnSegment(c, d, b)) return PETSC_TRUE;
  if (d3 == 0 && OnSegment(a, b, c)) return PETSC_TRUE;
  if (d4 == 0 && OnSegment(a, b, d)) return PETSC_TRUE;
  return PETSC_FALSE;
}

PetscBool BogazPolygonContains_Private(const BogazPolygon *p, PetscReal x, PetscReal y)
{
  PetscBool in = PETSC_FALSE;
  for (PetscInt r = 0; r < p->nring; r++) {
    PetscInt s = p->ring_start[r], e = p->ring_start[r + 1];
    for (PetscInt i = s, j = e - 1; i < e; j = i++) {
      PetscReal xi = p->xy[2 * i], yi = p->xy[2 * i + 1], xj = p->xy[2 * j], yj = p->xy[2 * j + 1];
      if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = (PetscBool)!in;
    }
  }
  return in;
}

static void ReverseRing(BogazPolygon *p, PetscInt r)
{
  PetscInt   s = p->ring_start[r], n = p->ring_start[r + 1] - s;
  PetscInt  *t = p->tag + s, tmpt[1];
  PetscReal *v = p->xy + 2 * s;

  for (PetscInt k = 0; k < n / 2; k++) {
    PetscInt  j = n - 1 - k;
    PetscReal x = v[2 * k], y = v[2 * k + 1];
    v[2 * k]     = v[2 * j];
    v[2 * k + 1] = v[2 * j + 1];
    v[2 * j]     = x;
    v[2 * j + 1] = y;
  }
  /* The edge q_k -> q_{k+1} of the reversed ring is the old edge p_{n-2-k} -> p_{n-1-k}:
     new tag k = old tag (n-2-k) mod n, i.e. reverse the first n-1 tags and keep the last. */
  for (PetscInt k = 0; k < (n - 1) / 2; k++) {
    PetscInt j = n - 2 - k;
    tmpt[0]    = t[k];
    t[k]       = t[j];
    t[j]       = tmpt[0];
  }
}

/* Bucket the polygon's edges on a uniform grid and test pairs sharing a cell: O(n) expected
   instead of O(n^2), so a polygon of 10^5 vertices is checked in well under a second. */
static PetscErrorCode CheckIntersections(const BogazPolygon *p)
{
  PetscInt  n    = p->ring_start[p->nring], nc, gx, gy, *cnt, *start, *items;
  PetscReal xmin = PETSC_MAX_REAL, xmax = -PETSC_MAX_REAL, ymin = PETSC_MAX_REAL, ymax = -PETSC_MAX_REAL, h;
  PetscInt *ring_of;

  PetscFunctionBegin;
  PetscCall(PetscMalloc1(n, &ring_of));
  for (PetscInt r = 0; r < p->nring; r++)
    for (PetscInt i = p->ring_start[r]; i < p->ring_start[r + 1]; i++) ring_of[i] = r;
  for (PetscInt i = 0; i < n; i++) {
    xmin = PetscMin(xmin, p->xy[2 * i]);
    xmax = PetscMax(xmax, p->xy[2 * i]);
    ymin = PetscMin(ymin, p->xy[2 * i + 1]);
    ymax = PetscMax(ymax, p->xy[2 * i + 1]);
  }
  h  = PetscMax(PetscSqrtReal((xmax - xmin) * (ymax - ymin) / PetscMax(n, 1)), 1e-9 * PetscMax(xmax - xmin, ymax - ymin));
  h  = PetscMax(h, PETSC_SMALL);
  gx = PetscMin((PetscInt)((xmax - xmin) / h) + 1, 4096);
  gy = PetscMin((PetscInt)((ymax - ymin) / h) + 1, 4096);
  nc = gx * gy;
  PetscCall(PetscCalloc1(nc + 1, &cnt));
  PetscCall(PetscMalloc1(nc + 1, &start));
  for (int pass = 0; pass < 2; pass++) {
    if (pass == 1) {
      start[0] = 0;
      for (PetscInt c = 0; c < nc; c++) start[c + 1] = start[c] + cnt[c];
      PetscCall(PetscMalloc1(start[nc] + 1, &items));
      PetscCall(PetscArrayzero(cnt, nc));
    }
    for (PetscInt r = 0; r < p->nring; r++) {
      PetscInt s = p->ring_start[r], e = p->ring_start[r + 1];
      for (PetscInt i = s; i < e; i++) {
        PetscInt j  = (i + 1 < e) ? i + 1 : s;
        PetscInt i0 = (PetscInt)((PetscMin(p->xy[2 * i], p->xy[2 * j]) - xmin) / h),
                 i1 = (PetscInt)((PetscMax(p->xy[2 * i], p->xy[2 * j]) - xmin) / h);
        PetscInt j0 = (PetscInt)((PetscMin(p->xy[2 * i + 1], p->xy[2 * j + 1]) - ymin) / h),
                 j1 = (PetscInt)((PetscMax(p->xy[2 * i + 1], p->xy[2 * j + 1]) - ymin) / h);
        i1          = PetscMin(i1, gx - 1);
        j1          = PetscMin(j1, gy - 1);
        for (PetscInt cj = j0; cj <= j1; cj++)
          for (PetscInt ci = i0; ci <= i1; ci++) {
            PetscInt c = cj * gx + ci;
            if (pass == 1) items[start[c] + cnt[c]] = i;
            cnt[c]++;
          }
      }
    }
  }
  for (PetscInt c = 0; c < nc; c++) {
    for (PetscInt a = start[c]; a < start[c + 1]; a++)
      for (PetscInt b = a + 1; b < start[c + 1]; b++) {
        PetscInt i = PetscMin(items[a], items[b]), k = PetscMax(items[a], items[b]);
        PetscInt ri = ring_of[i], rk = ring_of[k];
        PetscInt si = p->ring_start[ri], ei = p->ring_start[ri + 1], sk = p->ring_start[rk], ek = p->ring_start[rk + 1];
        PetscInt i2 = (i + 1 < ei) ? i + 1 : si, k2 = (k + 1 < ek) ? k + 1 : sk;
        if (ri == rk && (i2 == k || k2 == i)) {
          /* adjacent edges share a vertex: they may only overlap if they fold back */
          const PetscReal *sh = (i2 == k) ? &p->xy[2 * k] : &p->xy[2 * i];
          const PetscReal *o1 = (i2 == k) ? &p->xy[2 * i] : &p->xy[2 * k];
          const PetscReal *o2 = (i2 == k) ? &p->xy[2 * k2] : &p->xy[2 * i2];
          PetscReal        u0 = o1[0] - sh[0], u1 = o1[1] - sh[1], w0 = o2[0] - sh[0], w1 = o2[1] - sh[1];
          PetscCheck(!(u0 * w1 - u1 * w0 == 0 && u0 * w0 + u1 * w1 > 0), PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG,
                     "polygon ring %" PetscInt_FMT " folds back on itself at vertex %" PetscInt_FMT " (%.3f, %.3f)", ri, (i2 == k ? k : i) - si,
                     (double)sh[0], (double)sh[1]);
          continue;
        }
        PetscCheck(!BogazSegmentsIntersect_Private(&p->xy[2 * i], &p->xy[2 * i2], &p->xy[2 * k], &p->xy[2 * k2]), PETSC_COMM_SELF,
                   PETSC_ERR_ARG_WRONG,
                   "polygon is self-intersecting: edge %" PetscInt_FMT " of ring %" PetscInt_FMT " crosses edge %" PetscInt_FMT
                   " of ring %" PetscInt_FMT " near (%.3f, %.3f)",
                   i - si, ri, k - sk, rk, (double)p->xy[2 * i], (double)p->xy[2 * i + 1]);
      }
  }
  PetscCall(PetscFree(items));
  PetscCall(PetscFree(start));
  PetscCall(PetscFree(cnt));
  PetscCall(PetscFree(ring_of));
  PetscFunctionReturn(0);
}

PetscErrorCode BogazPolygonValidate(BogazPolygon *p)
{
  PetscFunctionBegin;
  PetscCheck(p && p->nring >= 1, PETSC_COMM_SELF, PETSC_ERR_ARG_NULL, "no polygon");
  for (PetscInt r = 0; r < p->nring; r++) {
    PetscInt s = p->ring_start[r], e = p->ring_start[r + 1];
    PetscCheck(e - s >= 3, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG,
               "polygon ring %" PetscInt_FMT " has %" PetscInt_FMT " vertices; at least 3 are needed", r, e - s);
    for (PetscInt i = s; i < e; i++) {
      PetscInt j = (i + 1 < e) ? i + 1 : s;
      PetscCheck(!PetscIsInfOrNanReal(p->xy[2 * i]), PETSC_COMM_SELF, PETSC_ERR_FP,
                 "polygon ring %" PetscInt_FMT " vertex %" PetscInt_FMT " has a non-finite x coordinate", r, i - s);
      PetscCheck(!PetscIsInfOrNanReal(p->xy[2 * i + 1]), PETSC_COMM_SELF, PETSC_ERR_FP,
                 "polygon ring %" PetscInt_FMT " vertex %" PetscInt_FMT " has a non-finite y coordinate", r, i - s);
      PetscCheck(BogazBoundaryTagName(p->tag[i]), PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
                 "polygon ring %" PetscInt_FMT " edge %" PetscInt_FMT " has invalid boundary tag %" PetscInt_FMT, r, i - s, p->tag[i]);
      PetscCheck(p->xy[2 * i] != p->xy[2 * j] || p->xy[2 * i + 1] != p->xy[2 * j + 1], PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG,
                 "polygon ring %" PetscInt_FMT " repeats vertex %" PetscInt_FMT " (%.3f, %.3f); a ring is given without repeating its first vertex",
                 r, i - s, (double)p->xy[2 * i], (double)p->xy[2 * i + 1]);
    }
    {
      PetscReal a = RingSignedArea(p, r), L = 0;
      for (PetscInt i = s; i < e; i++) {
        PetscInt j = (i + 1 < e) ? i + 1 : s;
        L += PetscSqrtReal(PetscSqr(p->xy[2 * j] - p->xy[2 * i]) + PetscSqr(p->xy[2 * j + 1] - p->xy[2 * i + 1]));
      }
      PetscCheck(PetscAbsReal(a) > 1e-12 * L * L, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "polygon ring %" PetscInt_FMT " has zero area", r);
      if ((r == 0 && a < 0) || (r > 0 && a > 0)) ReverseRing(p, r);
    }
  }
  PetscCall(CheckIntersections(p));
  for (PetscInt r = 1; r < p->nring; r++) {
    PetscInt     s     = p->ring_start[r];
    BogazPolygon outer = {1, p->ring_start, p->xy, p->tag};
    PetscCheck(BogazPolygonContains_Private(&outer, p->xy[2 * s], p->xy[2 * s + 1]), PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG,
               "polygon hole %" PetscInt_FMT " lies outside the outer ring", r);
    for (PetscInt q = 1; q < p->nring; q++) {
      /* a one-ring view of hole q: its offsets index the shared vertex array */
      PetscInt     start[2] = {p->ring_start[q], p->ring_start[q + 1]};
      BogazPolygon other    = {1, start, p->xy, p->tag};
      if (q == r) continue;
      PetscCheck(!BogazPolygonContains_Private(&other, p->xy[2 * s], p->xy[2 * s + 1]), PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG,
                 "polygon hole %" PetscInt_FMT " lies inside hole %" PetscInt_FMT, r, q);
    }
  }
  PetscFunctionReturn(0);
}

/* ---------------------------------------------------------------- curved walls */

/* Unit tangent of ring vertex i (neighbours a before, b after): the sum of its two edges, or, at a
   corner, the direction of the edge on side (0: the edge a -> i, 1: i -> b). */
static void VertexTangent(const PetscReal *xy, PetscInt a, PetscInt i, PetscInt b, PetscBool corner, int side, PetscReal t[2])
{
  PetscReal d0[2] = {xy[2 * i] - xy[2 * a], xy[2 * i + 1] - xy[2 * a + 1]}, d1[2] = {xy[2 * b] - xy[2 * i], xy[2 * b + 1] - xy[2 * i + 1]};
  PetscReal l0 = PetscSqrtReal(d0[0] * d0[0] + d0[1] * d0[1]), l1 = PetscSqrtReal(d1[0] * d1[0] + d1[1] * d1[1]), l;

  if (corner) {
    t[0] = side ? d1[0] / l1 : d0[0] / l0;
    t[1] = side ? d1[1] / l1 : d0[1] / l0;
    return;
  }
  /* the edges' directions weighted by their lengths (on a uniformly sampled curve the bisector): where
     a long, nearly straight edge of a thinned coast meets short ones that turn, the tangent follows the
     long edge, and the curve turns along the short ones, not by bulging off the long one */
  t[0] = d0[0] + d1[0];
  t[1] = d0[1] + d1[1];
  l    = PetscSqrtReal(t[0] * t[0] + t[1] * t[1]);
  t[0] /= l;
  t[1] /= l;
}

PetscErrorCode BogazPolygonCurveWalls(const BogazPolygon *in, BogazSizeFn size, void *ctx, PetscReal corner_deg, BogazPolygon **out)
{
  PetscInt  *nsub, *rsize, n = in->ring_start[in->nring], k = 0;
  PetscBool *corner;
  PetscReal  cmin = PetscCosReal(corner_deg * PETSC_PI / 180);

  PetscFunctionBegin;
  *out = NULL;
  PetscCheck(size, PETSC_COMM_SELF, PETSC_ERR_ARG_NULL, "curved walls need a size function");
  PetscCheck(corner_deg > 0 && corner_deg < 180, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "corner angle %g deg is outside (0, 180)",
             (double)corner_deg);
  PetscCall(PetscMalloc3(n, &nsub, n, &corner, in->nring, &rsize));
  /* a vertex is a corner (the curve keeps its kink there) where a wall meets another tag or the
     boundary turns by more than corner_deg */
  for (PetscInt r = 0; r < in->nring; r++) {
    PetscInt s = in->ring_start[r], e = in->ring_start[r + 1], m = e - s;
    for (PetscInt i = s; i < e; i++) {
      PetscInt  a = s + (i - s + m - 1) % m, b = s + (i - s + 1) % m;
      PetscReal d0[2] = {in->xy[2 * i] - in->xy[2 * a], in->xy[2 * i + 1] - in->xy[2 * a + 1]},
                d1[2] = {in->xy[2 * b] - in->xy[2 * i], in->xy[2 * b + 1] - in->xy[2 * i + 1]};
      PetscReal c     = (d0[0] * d1[0] + d0[1] * d1[1]) / PetscSqrtReal((d0[0] * d0[0] + d0[1] * d0[1]) * (d1[0] * d1[0] + d1[1] * d1[1]));
      corner[i]       = (PetscBool)(in->tag[a] != BOGAZ_BC_WALL || in->tag[i] != BOGAZ_BC_WALL || c < cmin);
    }
    rsize[r] = 0;
    for (PetscInt i = s; i < e; i++) {
      PetscInt  b      = s + (i - s + 1) % m;
      PetscReal mid[2] = {0.5 * (in->xy[2 * i] + in->xy[2 * b]), 0.5 * (in->xy[2 * i + 1] + in->xy[2 * b + 1])};
      PetscReal L      = PetscSqrtReal(PetscSqr(in->xy[2 * b] - in->xy[2 * i]) + PetscSqr(in->xy[2 * b + 1] - in->xy[2 * i + 1])),
                h      = size(mid[0], mid[1], ctx);
      if (!(h > 0 && PetscIsNormalReal(h))) {
        PetscCall(PetscFree3(nsub, corner, rsize));
        SETERRQ(PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "the size function gives %g m at (%.1f, %.1f)", (double)h, (double)mid[0], (double)mid[1]);
      }
      nsub[i] = in->tag[i] == BOGAZ_BC_WALL ? (PetscInt)PetscCeilReal(L / h - 1e-9) : 1;
      if (nsub[i] < 1) nsub[i] = 1;
      rsize[r] += nsub[i];
    }
  }
  PetscCall(BogazPolygonCreate(in->nring, rsize, out));
  /* each wall edge i -> b: the cubic Hermite arc with the vertices' unit tangents scaled by its
     length, sampled at nsub equal parameter steps; the arc passes through the ring's vertices */
  for (PetscInt r = 0; r < in->nring; r++) {
    PetscInt s = in->ring_start[r], e = in->ring_start[r + 1], m = e - s;
    for (PetscInt i = s; i < e; i++) {
      PetscInt  a = s + (i - s + m - 1) % m, b = s + (i - s + 1) % m, c = s + (i - s + 2) % m;
      PetscReal L = PetscSqrtReal(PetscSqr(in->xy[2 * b] - in->xy[2 * i]) + PetscSqr(in->xy[2 * b + 1] - in->xy[2 * i + 1])), t0[2], t1[2];
      VertexTangent(in->xy, a, i, b, corner[i], 1, t0);
      VertexTangent(in->xy, i, b, c, corner[b], 0, t1);
      for (PetscInt j = 0; j < nsub[i]; j++, k++) {
        PetscReal u = (PetscReal)j / nsub[i], h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u), h01 = u * u * (3 - 2 * u),
                  h11 = u * u * (u - 1);
        for (int d = 0; d < 2; d++) (*out)->xy[2 * k + d] = h00 * in->xy[2 * i + d] + h10 * L * t0[d] + h01 * in->xy[2 * b + d] + h11 * L * t1[d];
        (*out)->tag[k] = in->tag[i];
      }
    }
  }
  PetscCall(PetscFree3(nsub, corner, rsize));
  PetscFunctionReturn(0);
}

/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The Bosphorus mesh at the default resolution: area, angles, containment, tags, stations shore to shore. */
#include "bogaz_mesh.h"
#include "bogaz_test.h"

/* Independent even-odd point-in-polygon over all rings (not the module's own). */
static PetscBool Inside(const BogazPolygon *p, PetscReal x, PetscReal y)
{
  PetscBool in = PETSC_FALSE;
  for (PetscInt r = 0; r < p->nring; r++)
    for (PetscInt i = p->ring_start[r], j = p->ring_start[r + 1] - 1; i < p->ring_start[r + 1]; j = i++) {
      PetscReal xi = p->xy[2 * i], yi = p->xy[2 * i + 1], xj = p->xy[2 * j], yj = p->xy[2 * j + 1];
      if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = (PetscBool)!in;
    }
  return in;
}

/* Distance from p to the nearest edge of polygon q. */
static PetscReal PolygonDistance(const BogazPolygon *q, const PetscReal p[2])
{
  PetscReal d = PETSC_MAX_REAL;
  for (PetscInt r = 0; r < q->nring; r++)
    for (PetscInt i = q->ring_start[r]; i < q->ring_start[r + 1]; i++) {
      PetscInt  j  = (i + 1 < q->ring_start[r + 1]) ? i + 1 : q->ring_start[r];
      PetscReal ex = q->xy[2 * j] - q->xy[2 * i], ey = q->xy[2 * j + 1] - q->xy[2 * i + 1];
      PetscReal t = ((p[0] - q->xy[2 * i]) * ex + (p[1] - q->xy[2 * i + 1]) * ey) / (ex * ex + ey * ey);
      t           = PetscMin(1, PetscMax(0, t));
      d           = PetscMin(d, PetscSqrtReal(PetscSqr(p[0] - q->xy[2 * i] - t * ex) + PetscSqr(p[1] - q->xy[2 * i + 1] - t * ey)));
    }
  return d;
}

/* Parameters t in (0,1) along a-b where the segment crosses the polygon's edges; tags of those edges. */
static PetscInt Crossings(const BogazPolygon *p, const PetscReal a[2], const PetscReal b[2], PetscReal t[], PetscInt tag[], PetscInt cap)
{
  PetscInt n = 0;
  for (PetscInt r = 0; r < p->nring; r++)
    for (PetscInt i = p->ring_start[r]; i < p->ring_start[r + 1]; i++) {
      PetscInt  j  = (i + 1 < p->ring_start[r + 1]) ? i + 1 : p->ring_start[r];
      PetscReal ex = p->xy[2 * j] - p->xy[2 * i], ey = p->xy[2 * j + 1] - p->xy[2 * i + 1];
      PetscReal dx = b[0] - a[0], dy = b[1] - a[1], den = dx * ey - dy * ex;
      PetscReal qx = p->xy[2 * i] - a[0], qy = p->xy[2 * i + 1] - a[1], s, u;
      if (den == 0) continue;
      s = (qx * ey - qy * ex) / den;
      u = (qx * dy - qy * dx) / den;
      if (s >= 0 && s <= 1 && u >= 0 && u < 1) {
        if (n < cap) {
          t[n]   = s;
          tag[n] = p->tag[i];
        }
        n++;
      }
    }
  return n;
}

static PetscErrorCode Run(void)
{
  BogazGeometry       geom;
  const BogazPolygon *water;
  BogazPolygon       *curved;
  BogazMesh           mesh;
  BogazStraitSize     ss;
  BogazMeshQuality    q;
  BogazLocator        loc;
  PetscInt            nv, nt, nb, nst, nck, nreg, outside = 0;
  const PetscInt     *tri, *be, *bt, *treg;
  const PetscReal    *xy, *depth;
  const BogazLine    *st, *ck;
  PetscReal           len_tag[4] = {0, 0, 0, 0}, poly_tag[4] = {0, 0, 0, 0}, area;

  PetscFunctionBegin;
  PetscCall(BogazGeometryLoad(PETSC_COMM_WORLD, BOGAZ_DATADIR "/bosphorus", &geom));
  PetscCall(BogazGeometryGetWater(geom, &water));
  PetscCall(BogazMeshCreateFromGeometry(PETSC_COMM_WORLD, geom, 40, 160, PETSC_DEFAULT, 0, PETSC_DEFAULT, "test_bosphorus", &mesh));
  PetscCall(BogazStraitSizeSetUp(geom, 40, 160, &ss)); /* its narrowest width */
  /* the mesh's walls: the water polygon's as a curve sampled at the element size */
  PetscCall(BogazPolygonCurveWalls(water, BogazStraitSizeFn, &ss, BOGAZ_MESH_CORNER_DEG, &curved));
  {
    PetscReal dev = 0;
    for (PetscInt i = 0; i < curved->ring_start[curved->nring]; i++) dev = PetscMax(dev, PolygonDistance(water, &curved->xy[2 * i]));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                          "curved walls: %" PetscInt_FMT " vertices (the polygon's %" PetscInt_FMT "), at most %.2f m from the polygon\n",
                          curved->ring_start[curved->nring], water->ring_start[water->nring], (double)dev));
    /* how far that is from GSHHG, the source: tests/mesh/test_curved_coast.py */
    EXPECT(dev > 0 && curved->ring_start[curved->nring] > water->ring_start[water->nring], "the walls are curved (%.2f m from the polygon)",
           (double)dev);
  }
  PetscCall(BogazMeshGetQuality(mesh, &q));
  PetscCall(BogazMeshGetSizes(mesh, &nv, &nt, &nb));
  PetscCall(BogazMeshGetTriangles(mesh, &tri));
  PetscCall(BogazMeshGetNodes(mesh, &xy));
  PetscCall(BogazMeshGetBoundary(mesh, &be, &bt));
  PetscCall(BogazMeshGetDepth(mesh, &depth));
  area = BogazPolygonArea(water);
  PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                        "Bosphorus: %" PetscInt_FMT " nodes, %" PetscInt_FMT
                        " triangles, min angle %.2f deg, area %.4f km^2 (polygon %.4f), narrowest %.0f m\n",
                        nv, nt, (double)q.min_angle_deg, (double)q.area / 1e6, (double)area / 1e6, (double)ss.min_width));

  EXPECT(PetscAbsReal(q.area - area) <= 0.01 * area, "mesh water area %.6g m^2 differs from the polygon's %.6g m^2 by more than 1 %%", (double)q.area,
         (double)area);
  EXPECT(q.min_angle_deg >= 20.0, "minimum angle %.3f deg < 20", (double)q.min_angle_deg);
  /* published figures: 31 km long strait, ~700 m narrowest, area of the order of 40-60 km^2 */
  EXPECT(area > 35e6 && area < 70e6, "water area %.1f km^2 is implausible for the Bosphorus", (double)area / 1e6);
  EXPECT(ss.min_width > 450 && ss.min_width < 800, "narrowest cross-section %.0f m, published 660-750 m", (double)ss.min_width);

  for (PetscInt t = 0; t < nt; t++) {
    PetscReal cx = 0, cy = 0;
    for (int k = 0; k < 3; k++) {
      cx += xy[2 * tri[3 * t + k]] / 3;
      cy += xy[2 * tri[3 * t + k] + 1] / 3;
    }
    if (!Inside(curved, cx, cy)) outside++;
  }
  EXPECT(outside == 0, "%" PetscInt_FMT " triangles have their centroid outside the curved walls' polygon", outside);

  /* every boundary edge tagged; tagged lengths equal the curved walls' polygon's */
  for (PetscInt e = 0; e < nb; e++) {
    PetscReal l = PetscSqrtReal(PetscSqr(xy[2 * be[2 * e]] - xy[2 * be[2 * e + 1]]) + PetscSqr(xy[2 * be[2 * e] + 1] - xy[2 * be[2 * e + 1] + 1]));
    EXPECT(bt[e] >= 1 && bt[e] <= 3, "boundary edge %" PetscInt_FMT " untagged", e);
    if (bt[e] >= 1 && bt[e] <= 3) len_tag[bt[e]] += l;
  }
  for (PetscInt r = 0; r < curved->nring; r++)
    for (PetscInt i = curved->ring_start[r]; i < curved->ring_start[r + 1]; i++) {
      PetscInt j = (i + 1 < curved->ring_start[r + 1]) ? i + 1 : curved->ring_start[r];
      poly_tag[curved->tag[i]] +=
        PetscSqrtReal(PetscSqr(curved->xy[2 * i] - curved->xy[2 * j]) + PetscSqr(curved->xy[2 * i + 1] - curved->xy[2 * j + 1]));
    }
  for (int k = 1; k <= 3; k++)
    EXPECT(PetscAbsReal(len_tag[k] - poly_tag[k]) < 1e-6 * poly_tag[k] && poly_tag[k] > 0, "%s boundary: mesh %.3f m, polygon %.3f m",
           BogazBoundaryTagName(k), (double)len_tag[k], (double)poly_tag[k]);

  /* stations and checklines: endpoints on land, two wall crossings, water in between (located in the mesh) */
  PetscCall(BogazLocatorCreate(mesh, &loc));
  PetscCall(BogazGeometryGetStations(geom, &nst, &st));
  PetscCall(BogazGeometryGetCheckLines(geom, &nck, &ck));
  EXPECT(nst == 11, "%" PetscInt_FMT " stations, expected 11", nst);
  for (PetscInt pass = 0; pass < 2; pass++) {
    const BogazLine *L = pass ? ck : st;
    PetscInt         n = pass ? nck : nst;
    for (PetscInt s = 0; s < n; s++) {
      const PetscReal *a = &L[s].xy[0], *b = &L[s].xy[2 * (L[s].n - 1)];
      PetscReal        tc[8];
      PetscInt         tg[8], nc = Crossings(water, a, b, tc, tg, 8), hint = -1, miss = 0;
      EXPECT(!Inside(water, a[0], a[1]) && !Inside(water, b[0], b[1]), "%s %" PetscInt_FMT " (%s): an end lies in the water",
             pass ? "checkline" : "station", s, L[s].name);
      EXPECT(nc == 2, "%s %" PetscInt_FMT " (%s) crosses the coast %" PetscInt_FMT " times, expected twice (shore to shore)",
             pass ? "checkline" : "station", s, L[s].name, nc);
      if (nc == 2) {
        PetscReal t0 = PetscMin(tc[0], tc[1]), t1 = PetscMax(tc[0], tc[1]),
                  width = (t1 - t0) * PetscSqrtReal(PetscSqr(b[0] - a[0]) + PetscSqr(b[1] - a[1]));
        EXPECT(tg[0] == BOGAZ_BC_WALL && tg[1] == BOGAZ_BC_WALL, "%s %" PetscInt_FMT " crosses an open boundary", pass ? "checkline" : "station", s);
        for (PetscInt k = 1; k < 200; k++) {
          PetscReal f = t0 + (t1 - t0) * k / 200.0, bary[3];
          PetscInt  t = BogazLocatorFind(loc, a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), hint, bary);
          if (t < 0) miss++;
          else hint = t;
        }
        EXPECT(miss == 0, "%s %" PetscInt_FMT ": %" PetscInt_FMT " points between the shores are outside the mesh", pass ? "checkline" : "station", s,
               miss);
        if (!pass) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "  station %2" PetscInt_FMT " %-16s width %6.0f m\n", s, L[s].name, (double)width));
      }
    }
  }
  /* regions: each has water; depth within the published range (5 m shore model, deepest ~110 m) */
  PetscCall(BogazMeshGetRegions(mesh, &nreg, &treg, NULL));
  EXPECT(nreg == 10, "%" PetscInt_FMT " regions, expected 10", nreg);
  for (PetscInt r = 0; r < nreg; r++) {
    PetscInt cnt = 0;
    for (PetscInt t = 0; t < nt; t++) cnt += treg[t] == r;
    EXPECT(cnt > 50, "region %" PetscInt_FMT " has only %" PetscInt_FMT " triangles", r, cnt);
  }
  {
    PetscReal dmax = 0, dmin = PETSC_MAX_REAL;
    for (PetscInt i = 0; i < nv; i++) {
      dmax = PetscMax(dmax, depth[i]);
      dmin = PetscMin(dmin, depth[i]);
    }
    EXPECT(dmax > 90 && dmax <= 124, "deepest point %.1f m; published deepest ~110 m, midstream 36-124 m", (double)dmax);
    EXPECT(dmin > 0, "non-positive depth %.2f m", (double)dmin);
  }
  PetscCall(BogazLocatorDestroy(&loc));
  PetscCall(BogazPolygonDestroy(&curved));
  PetscCall(BogazMeshDestroy(&mesh));
  PetscCall(BogazGeometryDestroy(&geom));
  PetscFunctionReturn(0);
}

BOGAZ_TEST_MAIN(Run)

/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Curved walls (BogazPolygonCurveWalls): a 16-gon's walls become a curve close to its circle through
   its vertices, with small turns at every new vertex; a square's corners stay corners and its edges
   straight; an open edge is kept as it is; a bad size function is refused. */
#include "bogaz_mesh.h"
#include "bogaz_test.h"

static PetscReal SizeConst(PetscReal x, PetscReal y, void *ctx)
{
  (void)x;
  (void)y;
  return *(PetscReal *)ctx;
}

/* the largest turn (deg) between consecutive edges of ring 0 */
static PetscReal MaxTurn(const BogazPolygon *p)
{
  PetscInt  n = p->ring_start[1];
  PetscReal m = 0;
  for (PetscInt i = 0; i < n; i++) {
    PetscInt  a = (i + n - 1) % n, b = (i + 1) % n;
    PetscReal d0[2] = {p->xy[2 * i] - p->xy[2 * a], p->xy[2 * i + 1] - p->xy[2 * a + 1]},
              d1[2] = {p->xy[2 * b] - p->xy[2 * i], p->xy[2 * b + 1] - p->xy[2 * i + 1]};
    PetscReal c     = (d0[0] * d1[0] + d0[1] * d1[1]) / PetscSqrtReal((d0[0] * d0[0] + d0[1] * d0[1]) * (d1[0] * d1[0] + d1[1] * d1[1]));
    m               = PetscMax(m, PetscAcosReal(PetscMin(1, PetscMax(-1, c))) * 180 / PETSC_PI);
  }
  return m;
}

static PetscErrorCode Run(void)
{
  const PetscInt  N = 16, four = 4;
  const PetscReal R = 1000;
  BogazPolygon   *gon, *sq, *cw;
  PetscReal       h = 20, zero = 0, dev = 0, sagitta = R * (1 - PetscCosReal(PETSC_PI / N));
  PetscInt        n, found = 0;

  PetscFunctionBegin;
  PetscCall(BogazPolygonCreate(1, &N, &gon));
  for (PetscInt i = 0; i < N; i++) {
    gon->xy[2 * i]     = R * PetscCosReal(2 * PETSC_PI * i / N);
    gon->xy[2 * i + 1] = R * PetscSinReal(2 * PETSC_PI * i / N);
  }
  PetscCall(BogazPolygonCurveWalls(gon, SizeConst, &h, BOGAZ_MESH_CORNER_DEG, &cw));
  n = cw->ring_start[1];
  for (PetscInt i = 0; i < n; i++) {
    PetscReal r = PetscSqrtReal(PetscSqr(cw->xy[2 * i]) + PetscSqr(cw->xy[2 * i + 1]));
    dev         = PetscMax(dev, PetscAbsReal(r - R));
    for (PetscInt j = 0; j < N; j++) found += cw->xy[2 * i] == gon->xy[2 * j] && cw->xy[2 * i + 1] == gon->xy[2 * j + 1];
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                        "16-gon of radius %g m at %g m: %" PetscInt_FMT
                        " vertices, largest distance from the circle %.3f m (the chords' %.3f m), largest turn %.3f deg (the polygon's %.1f)\n",
                        (double)R, (double)h, n, (double)dev, (double)sagitta, (double)MaxTurn(cw), (double)MaxTurn(gon)));
  EXPECT(n == N * (PetscInt)PetscCeilReal(2 * R * PetscSinReal(PETSC_PI / N) / h),
         "%" PetscInt_FMT " vertices: each edge in ceil(length / size) pieces", n);
  EXPECT(found == N, "the 16-gon's vertices are kept (%" PetscInt_FMT " of %" PetscInt_FMT ")", found, N);
  EXPECT(dev < 0.1 * sagitta, "the curve lies within %.3f m of the circle, a tenth of the chords' %.3f m", (double)dev, (double)sagitta);
  EXPECT(MaxTurn(cw) < 2.5 * 360.0 / n, "largest turn %.3f deg, about the circle's %.3f deg per vertex", (double)MaxTurn(cw), 360.0 / n);
  PetscCall(BogazPolygonValidate(cw));
  PetscCall(BogazPolygonDestroy(&cw));

  /* a square: every vertex a corner (90 deg > 60 deg), every edge straight; edge 0 open */
  PetscCall(BogazPolygonCreate(1, &four, &sq));
  {
    const PetscReal c[8] = {0, 0, 1000, 0, 1000, 1000, 0, 1000};
    for (int i = 0; i < 8; i++) sq->xy[i] = c[i];
  }
  sq->tag[0] = BOGAZ_BC_OPEN_SOUTH;
  PetscCall(BogazPolygonCurveWalls(sq, SizeConst, &h, BOGAZ_MESH_CORNER_DEG, &cw));
  n = cw->ring_start[1];
  EXPECT(n == 1 + 3 * 50, "square: %" PetscInt_FMT " vertices, the open edge kept whole and each wall in 50 pieces", n);
  EXPECT(cw->tag[0] == BOGAZ_BC_OPEN_SOUTH && cw->xy[0] == 0 && cw->xy[1] == 0 && cw->xy[2] == 1000 && cw->xy[3] == 0,
         "square: the open edge runs from (0, 0) to (1000, 0) with its tag");
  {
    PetscReal off   = 0;
    PetscInt  walls = 0;
    for (PetscInt i = 1; i < n; i++) {
      PetscReal x = cw->xy[2 * i], y = cw->xy[2 * i + 1];
      off = PetscMax(off, PetscMin(PetscMin(PetscAbsReal(x), PetscAbsReal(x - 1000)), PetscMin(PetscAbsReal(y), PetscAbsReal(y - 1000))));
      walls += cw->tag[i] == BOGAZ_BC_WALL;
    }
    EXPECT(off < 1e-9, "square: every vertex on its edges (largest distance %.3g m): the corners kept", (double)off);
    EXPECT(walls == n - 1, "square: the wall pieces keep the wall tag (%" PetscInt_FMT " of %" PetscInt_FMT ")", walls, n - 1);
  }
  PetscCall(BogazPolygonDestroy(&cw));
  EXPECT_ERROR(PETSC_ERR_ARG_OUTOFRANGE, BogazPolygonCurveWalls(sq, SizeConst, &zero, BOGAZ_MESH_CORNER_DEG, &cw));
  EXPECT(!cw, "a refused size function leaves no polygon");
  PetscCall(BogazPolygonDestroy(&sq));
  PetscCall(BogazPolygonDestroy(&gon));
  PetscFunctionReturn(0);
}

BOGAZ_TEST_MAIN(Run)

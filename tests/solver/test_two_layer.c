/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Two-layer column: the Jacobian against central differences (and, assembled in place, against MatSetValues's, one layer too), a manufactured
   solution's orders (P2 velocity 3, P1 eta and zeta 2), and its scenario file (the lower layer captured and read back exactly). */
#include "bogaz_test.h"
#include "swe_test.h"
#include "solver_impl.h"

#include "bogaz_support.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static PetscReal SlopedDepth(PetscReal x, PetscReal y, void *ctx)
{
  (void)ctx;
  return 20 + 0.002 * x + 2 * PetscSinReal(y / 150);
}

/* On one rank the Jacobian's element blocks are added in place (SweJacobianPositions_Private): the matrix
   assembled so at X equals the one MatSetValues assembles (into another matrix of the same pattern),
   entry for entry, since both add the same blocks in the same order. */
static PetscErrorCode CheckInPlace(SweSolver s, Vec X, const char *what)
{
  Mat       J2;
  PetscReal d, ref;

  PetscFunctionBegin;
  EXPECT(s->size > 1 || s->jpos, "%s: the one-rank Jacobian has no element positions", what);
  PetscCall(MatDuplicate(s->J, MAT_DO_NOT_COPY_VALUES, &J2));
  PetscCall(SweAssemble_Private(s, X, NULL, NULL, s->J));
  PetscCall(SweAssemble_Private(s, X, NULL, NULL, J2));
  PetscCall(MatNorm(s->J, NORM_FROBENIUS, &ref));
  PetscCall(MatAXPY(J2, -1, s->J, SAME_NONZERO_PATTERN));
  PetscCall(MatNorm(J2, NORM_FROBENIUS, &d));
  PetscCall(
    PetscPrintf(PETSC_COMM_WORLD, "%s Jacobian added in place against MatSetValues's: |difference| %g of %.3e\n", what, (double)d, (double)ref));
  EXPECT(d == 0 && ref > 0, "%s: the Jacobian added in place differs from MatSetValues's by %g (of %g)", what, (double)d, (double)ref);
  PetscCall(MatDestroy(&J2));
  PetscFunctionReturn(0);
}

/* CheckInPlace for the single layer, at a state moved from rest at random. */
static PetscErrorCode CheckInPlaceSingle(void)
{
  BogazMesh   mesh;
  SweSolver   s;
  Vec         X, dX;
  PetscRandom rnd;

  PetscFunctionBegin;
  PetscCall(ChannelMeshJitter(2000, 600, 8, 3, NULL, SlopedDepth, NULL, 0.2, &mesh));
  PetscCall(SweSolverCreate(PETSC_COMM_WORLD, mesh, &s));
  PetscCall(SweSolverSetDeltaEta(s, 0.2, 0));
  PetscCall(SweSolverSetUp(s));
  PetscCall(VecDuplicate(s->U, &X));
  PetscCall(VecDuplicate(s->U, &dX));
  PetscCall(SweRestState_Private(s, X));
  PetscCall(PetscRandomCreate(PETSC_COMM_WORLD, &rnd));
  PetscCall(PetscRandomSetInterval(rnd, -0.5, 0.5));
  PetscCall(VecSetRandom(dX, rnd));
  PetscCall(VecAXPY(X, 1, dX));
  PetscCall(CheckInPlace(s, X, "single-layer"));
  PetscCall(PetscRandomDestroy(&rnd));
  PetscCall(VecDestroy(&X));
  PetscCall(VecDestroy(&dX));
  PetscCall(SweSolverDestroy(&s));
  PetscCall(BogazMeshDestroy(&mesh));
  PetscFunctionReturn(0);
}

/* Each layer's continuity rows at the state X sum to the row scale times its outflow through the open ends, as
   SweSolverComputeBoundaryFluxLayer has it: the discrete continuity adds no water to a layer and takes none
   (the interface diffusion of a vanished lower layer is a flux). The state becomes the solver's. */
static PetscErrorCode CheckBudget(SweSolver s, Vec X, Vec F, const char *what)
{
  const PetscScalar *f;
  PetscReal          sum[2] = {0, 0}, out[2], scale[2] = {0, 0};
  Vec                U;

  PetscFunctionBegin;
  PetscCall(SweSolverGetState(s, &U));
  PetscCall(VecCopy(X, U));
  PetscCall(SweAssemble_Private(s, X, NULL, F, NULL));
  PetscCall(VecGetArrayRead(F, &f));
  for (PetscInt i = 0; i < s->nv; i++)
    for (PetscInt L = 0; L < 2; L++) {
      PetscInt r = SweDofEtaLayer(s, i, L);
      sum[L] += f[r];
      scale[L] += PetscAbsReal(f[r]);
    }
  PetscCall(VecRestoreArrayRead(F, &f));
  for (PetscInt L = 0; L < 2; L++) {
    PetscReal qn, qs;
    PetscCall(SweSolverComputeBoundaryFluxLayer(s, L, BOGAZ_BC_OPEN_NORTH, &qn));
    PetscCall(SweSolverComputeBoundaryFluxLayer(s, L, BOGAZ_BC_OPEN_SOUTH, &qs));
    out[L] = s->sc * (qn + qs);
    PetscCall(PetscPrintf(
      PETSC_COMM_WORLD, "two-layer budget%s: layer %" PetscInt_FMT " continuity rows sum %.6e, row scale x outflow %.6e (rows' absolute sum %.3e)\n",
      what, L, (double)sum[L], (double)out[L], (double)scale[L]));
    EXPECT(PetscAbsReal(sum[L] - out[L]) <= 1e-10 * scale[L], "two-layer budget: layer %" PetscInt_FMT " rows sum to %g, the outflow to %g", L,
           (double)sum[L], (double)out[L]);
  }
  PetscFunctionReturn(0);
}

/* The assembled Jacobian against central differences of the residual at a state with shear, interface
   slope, inflow and outflow on both ends; with extra, also with the shear drag beyond the hyperbolicity
   limit and the vanished lower layer's velocity coupling, at a state with four times the perturbation
   (velocities up to 2 m/s both ways, beyond the limit) where both change the residual, as does the vanished
   layer's interface diffusion, and with basins whose upper water is denser than the upper layer (1014 and
   1016 kg/m^3 against 1012: the open ends' three-density pressure and exit control). At the same state,
   each layer's budget (CheckBudget). */
static PetscErrorCode CheckJacobian(PetscBool extra)
{
  const char *what = extra ? " with the shear drag and the vanished layer's coupling" : "";
  BogazMesh   mesh;
  SweSolver   s;
  Vec         X, dX, Fp, Fm, Jd;
  PetscReal   err = 0, ref = 0, eps = 1e-6;
  PetscInt    n;
  PetscRandom rnd;

  PetscFunctionBegin;
  PetscCall(ChannelMeshJitter(2000, 600, 8, 3, NULL, SlopedDepth, NULL, 0.2, &mesh));
  PetscCall(SweSolverCreate(PETSC_COMM_WORLD, mesh, &s));
  PetscCall(SweSolverSetColumn(s, "two-layer", 10));
  PetscCall(SweSolverSetWind(s, 8, 40));
  PetscCall(SweSolverSetDeltaEta(s, 0.2, 0));
  SweTestPlainTwoLayer(s);
  if (extra) {
    s->par.shear_cf        = 5e-3;
    s->par.vanished_rate   = 1;
    s->par.rho_basin_north = 1014;
    s->par.rho_basin_south = 1016;
  }
  PetscCall(SweSolverSetUp(s));
  PetscCall(VecDuplicate(s->U, &X));
  PetscCall(VecDuplicate(s->U, &dX));
  PetscCall(VecDuplicate(s->U, &Fp));
  PetscCall(VecDuplicate(s->U, &Fm));
  PetscCall(VecDuplicate(s->U, &Jd));
  PetscCall(SweRestState_Private(s, X));
  PetscCall(PetscRandomCreate(PETSC_COMM_WORLD, &rnd));
  PetscCall(PetscRandomSetInterval(rnd, -0.5, 0.5));
  PetscCall(VecSetRandom(dX, rnd));
  PetscCall(VecAXPY(X, extra ? 4.0 : 1.0, dX)); /* velocities up to 0.5 m/s both ways, elevations moved by up to 0.5 m (4x with extra) */
  if (extra) { /* the terms act at this state: F(both) - F(shear drag only) and F(shear drag only) - F(neither); the interface diffusion
                 in the lower layer's continuity rows (norm fz), F(kappa) - F(kappa/1000) */
    PetscReal f, fs, fv, fk, fb, fz = 0, kappa = s->par.vanished_diffusivity;
    PetscCall(SweAssemble_Private(s, X, NULL, Fp, NULL));
    PetscCall(VecNorm(Fp, NORM_2, &f));
    s->par.vanished_rate = 0;
    PetscCall(SweAssemble_Private(s, X, NULL, Jd, NULL));
    s->par.shear_cf = 0;
    PetscCall(SweAssemble_Private(s, X, NULL, Fm, NULL));
    s->par.shear_cf      = 5e-3;
    s->par.vanished_rate = 1;
    PetscCall(VecAXPY(Fp, -1, Jd));
    PetscCall(VecNorm(Fp, NORM_2, &fv));
    PetscCall(VecAXPY(Jd, -1, Fm));
    PetscCall(VecNorm(Jd, NORM_2, &fs));
    s->par.vanished_diffusivity = 1e-3 * kappa;
    PetscCall(SweAssemble_Private(s, X, NULL, Jd, NULL));
    s->par.vanished_diffusivity = kappa;
    PetscCall(SweAssemble_Private(s, X, NULL, Fp, NULL));
    PetscCall(VecAXPY(Jd, -1, Fp));
    PetscCall(VecNorm(Jd, NORM_2, &fk));
    fk /= 1 - 1e-3;
    s->par.rho_basin_north = s->par.rho_basin_south = 0;
    PetscCall(SweAssemble_Private(s, X, NULL, Jd, NULL));
    s->par.rho_basin_north = 1014;
    s->par.rho_basin_south = 1016;
    PetscCall(VecAXPY(Jd, -1, Fp));
    PetscCall(VecNorm(Jd, NORM_2, &fb));
    {
      const PetscScalar *a;
      PetscCall(VecGetArrayRead(Fp, &a));
      for (PetscInt i = 0; i < s->nv; i++) fz += PetscSqr(a[SweDofEtaLayer(s, i, 1)]);
      PetscCall(VecRestoreArrayRead(Fp, &a));
      fz = PetscSqrtReal(fz);
    }
    PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                          "two-layer Jacobian state: of the residual %.3e, the shear drag's part %.3e, the vanished layer's rate %.3e; of the lower "
                          "layer's continuity rows %.3e, the interface diffusion's part %.3e; the basins' denser upper water's %.3e\n",
                          (double)f, (double)fs, (double)fv, (double)fz, (double)fk, (double)fb));
    EXPECT(fb > 1e-3 * f, "the basins' denser upper water (%g) does not act at the Jacobian's state (residual %g)", (double)fb, (double)f);
    EXPECT(fs > 1e-3 * f && fv > 1e-3 * f && fk > 1e-3 * fz,
           "the shear drag (%g), the vanished layer's rate (%g) or its interface diffusion (%g of the lower continuity's %g) does not act at the "
           "Jacobian's state (residual %g)",
           (double)fs, (double)fv, (double)fk, (double)fz, (double)f);
  }
  PetscCall(CheckBudget(s, X, Fp, what));
  PetscCall(CheckInPlace(s, X, "two-layer"));
  PetscCall(VecSetRandom(dX, rnd));
  PetscCall(SweAssemble_Private(s, X, NULL, NULL, s->J));
  PetscCall(MatMult(s->J, dX, Jd));
  PetscCall(VecAXPY(X, eps, dX));
  PetscCall(SweAssemble_Private(s, X, NULL, Fp, NULL));
  PetscCall(VecAXPY(X, -2 * eps, dX));
  PetscCall(SweAssemble_Private(s, X, NULL, Fm, NULL));
  PetscCall(VecAXPY(Fp, -1, Fm));
  PetscCall(VecScale(Fp, 1 / (2 * eps)));
  PetscCall(VecNorm(Jd, NORM_2, &ref));
  PetscCall(VecAXPY(Fp, -1, Jd));
  PetscCall(VecNorm(Fp, NORM_2, &err));
  PetscCall(VecGetSize(X, &n));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "two-layer Jacobian%s: |J dx - central difference| / |J dx| = %.2e (%" PetscInt_FMT " unknowns)\n", what,
                        (double)(err / ref), n));
  EXPECT(err <= 1e-6 * ref, "two-layer Jacobian differs from the central difference by %g relative", (double)(err / ref));
  {
    /* the transient Jacobian dF/dU + shift dF/dUdot (pseudo-time steps, events): F(X, shift (X - X0))
       differentiated in X; X0 the state above */
    Vec       X0, Xd;
    PetscReal shift = 1.0 / 30;
    PetscCall(VecDuplicate(X, &X0));
    PetscCall(VecDuplicate(X, &Xd));
    PetscCall(VecAXPY(X, eps, dX)); /* back to the state of the steady check */
    PetscCall(VecCopy(X, X0));
    s->transient = PETSC_TRUE;
    s->shift     = shift;
    PetscCall(VecZeroEntries(Xd));
    PetscCall(SweAssemble_Private(s, X, Xd, NULL, s->J));
    PetscCall(MatMult(s->J, dX, Jd));
    PetscCall(VecWAXPY(X, eps, dX, X0));
    PetscCall(VecWAXPY(Xd, -1, X0, X));
    PetscCall(VecScale(Xd, shift));
    PetscCall(SweAssemble_Private(s, X, Xd, Fp, NULL));
    PetscCall(VecWAXPY(X, -eps, dX, X0));
    PetscCall(VecWAXPY(Xd, -1, X0, X));
    PetscCall(VecScale(Xd, shift));
    PetscCall(SweAssemble_Private(s, X, Xd, Fm, NULL));
    s->transient = PETSC_FALSE;
    PetscCall(VecAXPY(Fp, -1, Fm));
    PetscCall(VecScale(Fp, 1 / (2 * eps)));
    PetscCall(VecNorm(Jd, NORM_2, &ref));
    PetscCall(VecAXPY(Fp, -1, Jd));
    PetscCall(VecNorm(Fp, NORM_2, &err));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "two-layer transient Jacobian%s (shift 1/30 s): |J dx - central difference| / |J dx| = %.2e\n", what,
                          (double)(err / ref)));
    EXPECT(err <= 1e-6 * ref, "two-layer transient Jacobian differs from the central difference by %g relative", (double)(err / ref));
    PetscCall(VecDestroy(&X0));
    PetscCall(VecDestroy(&Xd));
  }
  PetscCall(PetscRandomDestroy(&rnd));
  PetscCall(VecDestroy(&X));
  PetscCall(VecDestroy(&dX));
  PetscCall(VecDestroy(&Fp));
  PetscCall(VecDestroy(&Fm));
  PetscCall(VecDestroy(&Jd));
  PetscCall(SweSolverDestroy(&s));
  PetscCall(BogazMeshDestroy(&mesh));
  PetscFunctionReturn(0);
}

/* ---------------------------------------------------------------- manufactured solution */

#define ML 2000.0
#define MW 1000.0
#define U0 0.5
#define E0 0.05

static PetscReal LinearDepth(PetscReal x, PetscReal y, void *ctx)
{
  (void)y;
  (void)ctx;
  return 20 + 0.002 * x;
}

/* slip-compatible on the walls y = +-W/2 (v = 0, du/dy = 0) for both layers; an upper layer ~8 m and a
   lower ~12-16 m thick, flowing opposite ways */
static void Exact2(PetscReal x, PetscReal y, void *ctx, PetscReal u[4], PetscReal gu[8], PetscReal lap[4], PetscReal e[2], PetscReal ge[4])
{
  PetscReal a = PETSC_PI / ML, b = PETSC_PI / MW, Y = y + MW / 2, sa = PetscSinReal(a * x), ca = PetscCosReal(a * x), sb = PetscSinReal(b * Y),
            cb = PetscCosReal(b * Y);
  (void)ctx;
  u[0]   = U0 * (1 + 0.3 * sa * cb);
  u[1]   = 0.2 * U0 * PetscSinReal(2 * a * x) * sb;
  gu[0]  = 0.3 * U0 * a * ca * cb;
  gu[1]  = -0.3 * U0 * b * sa * sb;
  gu[2]  = 0.4 * U0 * a * PetscCosReal(2 * a * x) * sb;
  gu[3]  = 0.2 * U0 * b * PetscSinReal(2 * a * x) * cb;
  lap[0] = -0.3 * U0 * (a * a + b * b) * sa * cb;
  lap[1] = -0.2 * U0 * (4 * a * a + b * b) * PetscSinReal(2 * a * x) * sb;
  u[2]   = -0.6 * U0 * (1 + 0.2 * ca * cb);
  u[3]   = 0.1 * U0 * sa * sb;
  gu[4]  = 0.12 * U0 * a * sa * cb;
  gu[5]  = 0.12 * U0 * b * ca * sb;
  gu[6]  = 0.1 * U0 * a * ca * sb;
  gu[7]  = 0.1 * U0 * b * sa * cb;
  lap[2] = 0.12 * U0 * (a * a + b * b) * ca * cb;
  lap[3] = -0.1 * U0 * (a * a + b * b) * sa * sb;
  e[0]   = E0 * (ca + 0.3 * PetscSinReal(b * y));
  ge[0]  = -E0 * a * sa;
  ge[1]  = 0.3 * E0 * b * PetscCosReal(b * y);
  e[1]   = -8 + 0.5 * sa + 0.3 * PetscCosReal(b * y);
  ge[2]  = 0.5 * a * ca;
  ge[3]  = -0.3 * b * PetscSinReal(b * y);
}

/* The march of a manufactured solution starts with the basins' interface at the exact one's mean depth, 8 m: the
   default basins (25 and 100 m, below this channel's bed) would start it with no lower layer, which the
   manufactured sources then have to fill to 12-16 m: a test of the march through a vanishing layer (the lock
   exchange's and the strait's), not of the discretisation's orders. */
static PetscErrorCode MMSStart(SweSolver s)
{
  PetscFunctionBegin;
  s->par.interface_depth_north = 8;
  s->par.interface_depth_south = 8;
  PetscFunctionReturn(0);
}

static PetscErrorCode MMSLevel(PetscInt lev, PetscReal *eu, PetscReal *ee, PetscReal *ez, PetscInt *its)
{
  BogazMesh        mesh;
  SweSolver        s;
  PetscBool        conv;
  PetscInt         nv, nt, nb, ne;
  const PetscInt  *tri, *edge, *tedge;
  const PetscReal *xy;
  PetscReal       *f[10], su = 0, se = 0, sz = 0;

  PetscFunctionBegin;
  PetscCall(ChannelMeshJitter(ML, MW, 6 << lev, 3 << lev, NULL, LinearDepth, NULL, 0.3, &mesh));
  PetscCall(BogazMeshGetSizes(mesh, &nv, &nt, &nb));
  PetscCall(BogazMeshGetEdges(mesh, &ne, &edge, &tedge));
  PetscCall(BogazMeshGetNodes(mesh, &xy));
  PetscCall(BogazMeshGetTriangles(mesh, &tri));
  PetscCall(SweSolverCreate(PETSC_COMM_WORLD, mesh, &s));
  PetscCall(SweSolverSetColumn(s, "two-layer", 8));
  SweTestPlainTwoLayer(s);
  PetscCall(MMSStart(s));
  PetscCall(SweSolverSetFromOptions(s));
  PetscCall(SweSolverSetWind(s, 10, 30));
  PetscCall(SweSolverSetExactTwoLayer(s, Exact2, NULL));
  PetscCall(SweSolverSolveSteady(s, SWE_GUESS_LINEAR, &conv));
  EXPECT(conv, "two-layer MMS level %" PetscInt_FMT ": the pseudo-time solve did not converge", lev);
  PetscCall(SweSolverGetSolveInfo(s, its, NULL, NULL, NULL));
  for (PetscInt k = 0; k < 10; k++) PetscCall(PetscMalloc1(k % 5 < 3 ? nv : ne, &f[k]));
  PetscCall(SweSolverGetFields(s, f[0], f[1], f[2], f[3], f[4]));
  PetscCall(SweSolverGetLowerFields(s, f[5], f[6], f[7], f[8], f[9]));
  for (PetscInt t = 0; t < nt; t++) {
    const PetscInt *c = &tri[3 * t];
    PetscReal       A = 0.5 * ((xy[2 * c[1]] - xy[2 * c[0]]) * (xy[2 * c[2] + 1] - xy[2 * c[0] + 1]) -
                         (xy[2 * c[2]] - xy[2 * c[0]]) * (xy[2 * c[1] + 1] - xy[2 * c[0] + 1]));
    for (PetscInt sub = 0; sub < 16; sub++) {
      PetscReal corner[3][3];
      SweTestSubTriangle(sub, corner);
      for (PetscInt q = 0; q < BOGAZ_TRI_QUAD_NPOINTS; q++) {
        const PetscReal *ql = BogazTriQuadPoints[q], qw = BogazTriQuadWeights[q] * A / 16;
        PetscReal        l[3], x = 0, y = 0, ux[4], gu[8], lap[4], ex[2], ge[4];
        for (PetscInt k = 0; k < 3; k++) l[k] = ql[0] * corner[0][k] + ql[1] * corner[1][k] + ql[2] * corner[2][k];
        for (PetscInt k = 0; k < 3; k++) {
          x += l[k] * xy[2 * c[k]];
          y += l[k] * xy[2 * c[k] + 1];
        }
        Exact2(x, y, NULL, ux, gu, lap, ex, ge);
        for (PetscInt L = 0; L < 2; L++)
          for (PetscInt d = 0; d < 2; d++) su += qw * PetscSqr(BogazMeshInterpolate(mesh, t, l, f[5 * L + d], f[5 * L + 3 + d]) - ux[2 * L + d]);
        se += qw * PetscSqr(BogazMeshInterpolate(mesh, t, l, f[2], NULL) - ex[0]);
        sz += qw * PetscSqr(BogazMeshInterpolate(mesh, t, l, f[7], NULL) - ex[1]);
      }
    }
  }
  *eu = PetscSqrtReal(su / (ML * MW)) / U0;
  *ee = PetscSqrtReal(se / (ML * MW)) / E0;
  *ez = PetscSqrtReal(sz / (ML * MW)) / 0.5;
  for (PetscInt k = 0; k < 10; k++) PetscCall(PetscFree(f[k]));
  PetscCall(SweSolverDestroy(&s));
  PetscCall(BogazMeshDestroy(&mesh));
  PetscFunctionReturn(0);
}

static PetscErrorCode MMS(void)
{
  PetscInt  nlev = 4, its;
  PetscReal h[4], eu[4], ee[4], ez[4], ou, oe, oz;

  PetscFunctionBegin;
  for (PetscInt l = 0; l < nlev; l++) {
    h[l] = 1.0 / (2 << l);
    PetscCall(MMSLevel(l, &eu[l], &ee[l], &ez[l], &its));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                          "two-layer MMS h = H/%d: relative L2 errors: u %.3e, eta %.3e, zeta %.3e (%" PetscInt_FMT " pseudo-time steps)\n", 2 << l,
                          (double)eu[l], (double)ee[l], (double)ez[l], its));
  }
  ou = SweTestOrder(3, h + 1, eu + 1);
  oe = SweTestOrder(3, h + 1, ee + 1);
  oz = SweTestOrder(3, h + 1, ez + 1);
  PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                        "two-layer MMS fitted orders (finest three levels): u %.3f (design 3), eta %.3f (design 2), zeta %.3f (design 2)\n",
                        (double)ou, (double)oe, (double)oz));
  EXPECT(PetscAbsReal(ou - 3) <= 0.2, "two-layer velocity L2 order %g not within 0.2 of 3", (double)ou);
  EXPECT(PetscAbsReal(oe - 2) <= 0.2, "two-layer eta L2 order %g not within 0.2 of 2", (double)oe);
  /* measured 2.98, 2.00, 2.33: the interface converges faster than its design order at these levels
     (last pair 2.47), so it is held to at least its design order less 0.2 and to no more than 2.6 */
  EXPECT(oz >= 1.8 && oz <= 2.6, "two-layer zeta L2 order %g not in [1.8, 2.6]", (double)oz);
  PetscFunctionReturn(0);
}

/* The solver's scenario writer captures the lower layer of a two-layer solve (steady and transient
   levels) with the two-layer parameters: read back through the format's reader, equal to the state. */
static PetscErrorCode ScenarioFile(void)
{
  const char       *path  = "two-layer-scenario.h5";
  const PetscReal   cl[4] = {ML, 0, 0, 0};
  BogazMesh         mesh, m;
  SweSolver         s;
  SweScenarioWriter w;
  const SweParams  *par;
  PetscBool         conv;
  PetscInt          nv, ne, nl, nlev;
  PetscReal        *f[5], *g;

  PetscFunctionBegin;
  PetscCall(ChannelMeshJitter(ML, MW, 6, 3, NULL, LinearDepth, NULL, 0.3, &mesh));
  PetscCall(BogazMeshGetSizes(mesh, &nv, NULL, NULL));
  PetscCall(BogazMeshGetEdges(mesh, &ne, NULL, NULL));
  PetscCall(SweSolverCreate(PETSC_COMM_WORLD, mesh, &s));
  PetscCall(SweSolverSetColumn(s, "two-layer", 8));
  SweTestPlainTwoLayer(s);
  PetscCall(MMSStart(s));
  PetscCall(SweSolverSetFromOptions(s));
  PetscCall(SweSolverSetExactTwoLayer(s, Exact2, NULL));
  PetscCall(SweSolverSolveSteady(s, SWE_GUESS_LINEAR, &conv));
  EXPECT(conv, "two-layer solve for the scenario file did not converge");
  PetscCall(SweSolverGetParams(s, &par));
  for (PetscInt k = 0; k < 5; k++) PetscCall(PetscMalloc1(k < 3 ? nv : ne, &f[k]));
  PetscCall(PetscMalloc1(ne, &g));
  PetscCall(SweSolverGetLowerFields(s, f[0], f[1], f[2], f[3], f[4]));
  remove(path);
  PetscCall(SweScenarioWriterCreate(PETSC_COMM_WORLD, path, mesh, 0, NULL, 2, cl, &w));
  PetscCall(SweScenarioWriterAddSteady(w, s, "deta_+0.000", NULL, 0, 1));
  PetscCall(SweScenarioWriterBeginTransient(w, s, "event_two", NULL));
  PetscCall(SweScenarioWriterAddTimeLevel(w, s, 0));
  PetscCall(SweScenarioWriterAddTimeLevel(w, s, 60));
  PetscCall(SweScenarioWriterEndTransient(w, 1));
  PetscCall(SweScenarioWriterDestroy(&w));
  for (PetscInt sc = 0; sc < 2; sc++) {
    const BogazScenarioField fld[5] = {BOGAZ_SCENARIO_U_LOWER, BOGAZ_SCENARIO_V_LOWER, BOGAZ_SCENARIO_INTERFACE, BOGAZ_SCENARIO_U_LOWER_EDGE,
                                       BOGAZ_SCENARIO_V_LOWER_EDGE};
    BogazScenarioReader      r;
    PetscCall(BogazScenarioReaderOpen(PETSC_COMM_WORLD, path, sc ? "event_two" : "deta_+0.000", NAN, &r));
    PetscCall(BogazScenarioReaderReadMesh(r, &m));
    PetscCall(BogazScenarioReaderGetLayerCount(r, &nl));
    PetscCall(BogazScenarioReaderGetLevels(r, NULL, &nlev, NULL));
    EXPECT(nl == 2 && nlev == (sc ? 2 : 1), "scenario %" PetscInt_FMT ": %" PetscInt_FMT " layers, %" PetscInt_FMT " levels", sc, nl, nlev);
    for (PetscInt k = 0; k < nlev; k++)
      for (PetscInt q = 0; q < 5; q++) {
        PetscBool same = PETSC_TRUE;
        PetscCall(BogazScenarioReaderReadField(r, m, k, fld[q], g));
        for (PetscInt i = 0; i < (q < 3 ? nv : ne); i++) same = (PetscBool)(same && g[i] == f[q][i]);
        EXPECT(same, "scenario %" PetscInt_FMT " level %" PetscInt_FMT ": lower-layer field %" PetscInt_FMT " is not the solver's", sc, k, q);
      }
    PetscCall(BogazScenarioReaderDestroy(&r));
    PetscCall(BogazMeshDestroy(&m));
  }
  {
    hid_t     file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT), grp = H5Gopen2(file, "scenarios/deta_+0.000", H5P_DEFAULT);
    PetscReal rho2, di;
    PetscCall(BogazH5ReadAttrReal(grp, path, "rho_lower_kg_m3", &rho2));
    PetscCall(BogazH5ReadAttrReal(grp, path, "interface_depth_south_m", &di));
    EXPECT(rho2 == par->rho_lower && di == par->interface_depth_south, "two-layer parameters written as %g kg/m^3, %g m, the solver's %g, %g",
           (double)rho2, (double)di, (double)par->rho_lower, (double)par->interface_depth_south);
    H5Gclose(grp);
    H5Fclose(file);
  }
  PetscCall(PetscPrintf(
    PETSC_COMM_WORLD,
    "two-layer scenario file: the lower layer of a steady scenario and two time levels read back equal to the state (%" PetscInt_FMT " nodes)\n",
    nv));
  for (PetscInt k = 0; k < 5; k++) PetscCall(PetscFree(f[k]));
  PetscCall(PetscFree(g));
  PetscCall(SweSolverDestroy(&s));
  PetscCall(BogazMeshDestroy(&mesh));
  PetscFunctionReturn(0);
}

static PetscErrorCode Run(void)
{
  PetscFunctionBegin;
  PetscCall(CheckJacobian(PETSC_FALSE));
  PetscCall(CheckJacobian(PETSC_TRUE));
  PetscCall(CheckInPlaceSingle());
  PetscCall(ScenarioFile());
  PetscCall(MMS());
  PetscFunctionReturn(0);
}

BOGAZ_TEST_MAIN(Run)

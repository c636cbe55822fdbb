/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Structured channel meshes for the solver tests (open-north at x = 0, open-south at x = L, slip walls at y = +-w(x)/2), and the
 * manufactured-solution tests' sub-triangles and observed orders. */
#ifndef SWE_TEST_H
#define SWE_TEST_H

#include "bogaz_solver.h"
#include "solver_impl.h"

#include <string.h>

typedef PetscReal (*ChannelFn)(PetscReal x, PetscReal y, void *ctx);

/* nx x ny cells, each cut by its lower-left to upper-right diagonal, so that the mesh is symmetric
   under the half turn about the channel centre. width(x) (NULL: W) and depth(x, y). jitter > 0 moves
   the interior nodes pseudo-randomly by up to that fraction of a cell. */
static inline PetscErrorCode ChannelMeshJitter(PetscReal L, PetscReal W, PetscInt nx, PetscInt ny, ChannelFn width, ChannelFn depth, void *ctx,
                                               PetscReal jitter, BogazMesh *mesh)
{
  PetscInt   nv = (nx + 1) * (ny + 1), nt = 2 * nx * ny, nb = 2 * nx + 2 * ny, *tri, *be, *bt, k;
  PetscReal *xy, *h;

  PetscFunctionBegin;
  PetscCall(PetscMalloc5(2 * nv, &xy, 3 * nt, &tri, 2 * nb, &be, nb, &bt, nv, &h));
  for (PetscInt i = 0; i <= nx; i++)
    for (PetscInt j = 0; j <= ny; j++) {
      PetscReal x = L * i / nx, w = width ? width(x, 0, ctx) : W;
      PetscInt  n   = i * (ny + 1) + j;
      xy[2 * n]     = x;
      xy[2 * n + 1] = (-0.5 + (PetscReal)j / ny) * w;
      if (jitter > 0 && i > 0 && i < nx && j > 0 && j < ny) {
        /* deterministic pseudo-random displacement of interior nodes (breaks mesh superconvergence) */
        unsigned long long hsh = (unsigned long long)(n + 1) * 6364136223846793005ULL + 1442695040888963407ULL;
        PetscReal          r1 = (PetscReal)((hsh >> 11) & 0xFFFF) / 65535.0 - 0.5, r2 = (PetscReal)((hsh >> 33) & 0xFFFF) / 65535.0 - 0.5;
        xy[2 * n] += 2 * jitter * r1 * L / nx;
        xy[2 * n + 1] += 2 * jitter * r2 * w / ny;
      }
      h[n] = depth(xy[2 * n], xy[2 * n + 1], ctx);
    }
  k = 0;
  for (PetscInt i = 0; i < nx; i++)
    for (PetscInt j = 0; j < ny; j++) {
      PetscInt a = i * (ny + 1) + j, b = (i + 1) * (ny + 1) + j, c = b + 1, d = a + 1;
      tri[k++] = a;
      tri[k++] = b;
      tri[k++] = c;
      tri[k++] = a;
      tri[k++] = c;
      tri[k++] = d;
    }
  k = 0;
  for (PetscInt i = 0; i < nx; i++) { /* bottom wall, eastward */
    be[2 * k]     = i * (ny + 1);
    be[2 * k + 1] = (i + 1) * (ny + 1);
    bt[k++]       = BOGAZ_BC_WALL;
  }
  for (PetscInt j = 0; j < ny; j++) { /* x = L, northward in y: open-south */
    be[2 * k]     = nx * (ny + 1) + j;
    be[2 * k + 1] = nx * (ny + 1) + j + 1;
    bt[k++]       = BOGAZ_BC_OPEN_SOUTH;
  }
  for (PetscInt i = nx; i > 0; i--) { /* top wall, westward */
    be[2 * k]     = i * (ny + 1) + ny;
    be[2 * k + 1] = (i - 1) * (ny + 1) + ny;
    bt[k++]       = BOGAZ_BC_WALL;
  }
  for (PetscInt j = ny; j > 0; j--) { /* x = 0: open-north */
    be[2 * k]     = j;
    be[2 * k + 1] = j - 1;
    bt[k++]       = BOGAZ_BC_OPEN_NORTH;
  }
  PetscCall(BogazMeshCreateFromArrays(PETSC_COMM_WORLD, nv, xy, nt, tri, nb, be, bt, mesh));
  PetscCall(BogazMeshSetDepth(*mesh, h));
  PetscCall(PetscFree5(xy, tri, be, bt, h));
  PetscFunctionReturn(0);
}

static inline PetscErrorCode ChannelMesh(PetscReal L, PetscReal W, PetscInt nx, PetscInt ny, ChannelFn width, ChannelFn depth, void *ctx,
                                         BogazMesh *mesh)
{
  return ChannelMeshJitter(L, W, nx, ny, width, depth, ctx, 0, mesh);
}

static inline PetscReal MaxAbs(PetscInt n, const PetscReal *a)
{
  PetscReal m = 0;
  for (PetscInt i = 0; i < n; i++) m = PetscMax(m, PetscAbsReal(a[i]));
  return m;
}

/* Barycentric corners of sub-triangle k (0..15) of the two-level midpoint subdivision of a triangle. */
static inline void SweTestSubTriangle(PetscInt k, PetscReal corner[3][3])
{
  PetscReal c[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (PetscInt level = 0; level < 2; level++) {
    PetscInt  child = level == 0 ? k / 4 : k % 4;
    PetscReal m[3][3], n[3][3];
    for (PetscInt j = 0; j < 3; j++) /* m[i] = midpoint opposite corner i */
      for (PetscInt d = 0; d < 3; d++) m[j][d] = 0.5 * (c[(j + 1) % 3][d] + c[(j + 2) % 3][d]);
    for (PetscInt d = 0; d < 3; d++) {
      if (child == 3) {
        n[0][d] = m[0][d];
        n[1][d] = m[1][d];
        n[2][d] = m[2][d];
      } else {
        PetscInt i        = child;
        n[i][d]           = c[i][d];
        n[(i + 1) % 3][d] = m[(i + 2) % 3][d];
        n[(i + 2) % 3][d] = m[(i + 1) % 3][d];
      }
    }
    memcpy(&c[0][0], &n[0][0], 9 * sizeof(PetscReal));
  }
  memcpy(&corner[0][0], &c[0][0], 9 * sizeof(PetscReal));
}

/* Least-squares slope of log2 e against log2 h over m levels: the observed order. */
static inline PetscReal SweTestOrder(PetscInt m, const PetscReal h[], const PetscReal e[])
{
  PetscReal sx = 0, sxx = 0, sy = 0, sxy = 0;
  for (PetscInt l = 0; l < m; l++) {
    PetscReal x = PetscLog2Real(h[l]), y = PetscLog2Real(e[l]);
    sx += x;
    sxx += x * x;
    sy += y;
    sxy += x * y;
  }
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

/* The two-layer channel tests verify the discretisation against theories that have neither of the strait's
   regularisations (the shear drag beyond the hyperbolicity limit, a vanished lower layer's velocity drawn to
   rest) and basins of two densities only (whatever a strait's basins' upper water is, `-swe_rho_basin_south`),
   with the pseudo-time step set by switched evolution relaxation and the march from rest in one stage that
   their figures were measured with (the frictionless lock exchange's steady state is not unique, so its
   march's path matters): the solver's defaults for the strait are set off here, before its options (which
   can set them again). */
static inline void SweTestPlainTwoLayer(SweSolver s)
{
  s->par.shear_cf        = 0;
  s->par.vanished_rate   = 0;
  s->par.rho_basin_north = 0; /* two-density basins (the upper layer's own water above the interface), as the theories have */
  s->par.rho_basin_south = 0;
  s->ptc_du              = 0;
  s->ptc_h_start         = 0;
  s->ptc_max_steps       = 400;
}

#endif

/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Route polylines for the autopilots: arc length, projection with a segment hint, point and direction at an arc length. */
#include "vessel_impl.h"

#include <math.h>

PetscErrorCode ShipRouteCreate(PetscInt n, const PetscReal xy[], ShipRoute *route)
{
  ShipRoute R;

  PetscFunctionBegin;
  PetscCheck(n >= 2, PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ, "a route needs at least 2 vertices, not %" PetscInt_FMT, n);
  PetscCall(PetscNew(&R));
  R->n = n;
  PetscCall(PetscMalloc2(2 * n, &R->xy, n, &R->cum));
  PetscCall(PetscArraycpy(R->xy, xy, 2 * n));
  R->cum[0] = 0;
  for (PetscInt i = 1; i < n; i++) {
    PetscReal l = PetscSqrtReal(PetscSqr(xy[2 * i] - xy[2 * i - 2]) + PetscSqr(xy[2 * i + 1] - xy[2 * i - 1]));
    PetscCheck(l > 0 && !PetscIsInfOrNanReal(l), PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "route vertices %" PetscInt_FMT " and %" PetscInt_FMT " coincide or are not finite", i - 1, i);
    R->cum[i] = R->cum[i - 1] + l;
  }
  *route = R;
  PetscFunctionReturn(0);
}

PetscErrorCode ShipRouteDestroy(ShipRoute *route)
{
  PetscFunctionBegin;
  if (!route || !*route) PetscFunctionReturn(0);
  PetscCall(PetscFree2((*route)->xy, (*route)->cum));
  PetscCall(PetscFree(*route));
  PetscFunctionReturn(0);
}

PetscErrorCode ShipRouteGetLength(ShipRoute route, PetscReal *length)
{
  PetscFunctionBegin;
  *length = route->cum[route->n - 1];
  PetscFunctionReturn(0);
}

void ShipRouteProject(ShipRoute R, PetscReal x, PetscReal y, PetscInt *seg, PetscReal *s, PetscReal *offset)
{
  PetscInt  lo = 0, hi = R->n - 2, best = 0;
  PetscReal bd = PETSC_MAX_REAL, bs = 0, bo = 0;

  /* near a known segment only look a little back and ahead, so that a route which comes back
     near itself is not confused */
  if (seg && *seg >= 0) {
    lo = PetscMax(0, *seg - 10);
    hi = PetscMin(R->n - 2, *seg + 40);
  }
  for (PetscInt i = lo; i <= hi; i++) {
    const PetscReal *a = &R->xy[2 * i], *b = &R->xy[2 * i + 2];
    PetscReal        dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy, w = ((x - a[0]) * dx + (y - a[1]) * dy) / l2, px, py, d2;
    if (i > 0 && w < 0) w = 0;
    if (i < R->n - 2 && w > 1) w = 1;
    px = a[0] + w * dx;
    py = a[1] + w * dy;
    d2 = PetscSqr(x - px) + PetscSqr(y - py);
    if (d2 < bd) {
      PetscReal l = PetscSqrtReal(l2);
      bd   = d2;
      best = i;
      bs   = R->cum[i] + w * l;
      /* starboard normal of the direction (dx, dy) is (dy, -dx) */
      bo = ((x - px) * dy - (y - py) * dx) / l;
    }
  }
  if (seg) *seg = best;
  if (s) *s = bs;
  if (offset) *offset = bo;
}

void ShipRoutePoint(ShipRoute R, PetscReal s, PetscReal p[2], PetscReal *heading)
{
  PetscInt lo = 0, hi = R->n - 1;
  PetscReal w, dx, dy;

  if (s <= 0) hi = 1;
  else if (s >= R->cum[R->n - 1]) lo = R->n - 2;
  else
    while (hi - lo > 1) {
      PetscInt mid = (lo + hi) / 2;
      if (R->cum[mid] <= s) lo = mid;
      else hi = mid;
    }
  if (hi != lo + 1) hi = lo + 1;
  dx = R->xy[2 * hi] - R->xy[2 * lo];
  dy = R->xy[2 * hi + 1] - R->xy[2 * lo + 1];
  w  = (s - R->cum[lo]) / (R->cum[hi] - R->cum[lo]);
  if (p) {
    p[0] = R->xy[2 * lo] + w * dx;
    p[1] = R->xy[2 * lo + 1] + w * dy;
  }
  if (heading) *heading = PetscAtan2Real(dx, dy);
}

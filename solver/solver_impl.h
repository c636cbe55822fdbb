/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private declarations shared by the files of the solver module. */
#ifndef BOGAZ_SOLVER_IMPL_H
#define BOGAZ_SOLVER_IMPL_H

#include "bogaz_solver.h"

/* Friction: bottom (or interfacial) stress / (rho H) = k(s, H) u with s = |u|; also dk/ds and dk/dH. */
typedef void (*SweFrictionFn)(const SweParams *p, PetscReal s, PetscReal H, PetscReal *k, PetscReal *dk_ds, PetscReal *dk_dH);
/* Water column H(h, eta) and its derivatives. */
typedef void (*SweColumnFn)(const SweParams *p, PetscReal h, PetscReal eta, PetscReal *H, PetscReal *dH_deta, PetscReal *dH_dh);
/* Regularisation of |u| so that the friction Jacobian is defined at rest, m/s (both column models). */
#define SWE_SPEED_EPS 1e-8
/* Width of the smoothed inflow indicator on open boundaries, m/s (both column models). */
#define SWE_INFLOW_EPS 1e-2
/* The discretisation, P2-P1 Taylor-Hood, as scenario files name it. */
#define SWE_DISCRETISATION "p2p1"

/* wall constraint of a P2 node */
enum { SWE_FREE = 0, SWE_SLIP = 1, SWE_FIXED = 2 };

struct _p_SweSolver {
  MPI_Comm         comm;
  PetscMPIInt      rank, size;
  BogazMesh        mesh;
  PetscInt         nv, nt, nb, ne, np; /* np = nv + ne P2 nodes */
  PetscInt         nl;                 /* moving layers: 1, or 2 (column "two-layer") */
  const PetscReal *xy, *depth;
  const PetscInt  *tri, *tedge, *edge, *bedge, *btag, *nbr;
  PetscInt        *ttag;    /* boundary tag of the edge opposite each local vertex (3 per triangle, 0 inside) */
  PetscReal       *endfrac; /* two layers: per vertex, its distance to the open-south end over the sum of its distances to the two ends */

  SweParams          par;
  SweFrictionFn      friction;
  SweColumnFn        column;
  PetscReal          eta_north, eta_south, wind_speed, wind_from, tau[2];
  SweExactFn         exact;
  void              *exact_ctx;
  SweExactTwoLayerFn exact2;
  void              *exact2_ctx;

  PetscInt   ndof, nnz;
  PetscInt  *ctype;    /* per P2 node */
  PetscReal *nrm;      /* 2 per P2 node */
  PetscReal  sc, scon; /* continuity and constraint row scales */
  PetscInt   tstart, tend;
  PetscInt   rstart, rend;

  Vec        U, F, Uall, Udotall;
  VecScatter toall;
  Mat        J;
  PetscInt  *jpos; /* one rank: where each entry of every element's matrix sits in J's values (SweJacobianPositions_Private), or NULL */
  SNES       snes;
  PetscBool  setup, linearised;
  PetscReal  shift;          /* TS shift (0 for steady) */
  PetscBool  transient;      /* time terms present */
  PetscReal  ptc_dt0;        /* two layers: first pseudo-time step of a steady solve from rest, s */
  PetscReal  ptc_dt0_warm;   /* two layers: first pseudo-time step of a steady solve from the current state, s */
  PetscInt   ptc_max_steps;  /* two layers: most pseudo-time steps */
  PetscReal  ptc_du;         /* two layers: velocity change per pseudo-time step that sets the next step, m/s (0: SER) */
  PetscReal  ptc_h_start;    /* two layers: h_min of the first stage of a march from rest, m (<= h_min: one stage) */
  PetscReal  ptc_stage_rtol; /* two layers: residual, relative to the residual at rest, that ends a stage before the last */

  PetscInt      its, nlu, maxit;
  PetscReal     rtol_ref, atol_user, rtol_user;
  PetscReal     atol_steady; /* Newton's absolute tolerance in the last steady solve (rtol_ref x residual at rest) */
  PetscReal     fnorm, fnorm0;
  PetscReal     hist[128];
  PetscInt      nhist;
  PetscLogEvent ev_res, ev_jac;
};

/* dof index of component c (0 u, 1 v) of layer L (0 upper, 1 lower) at P2 node p, and of the elevation
   of layer L's top (L = 0: the surface eta, L = 1: the interface zeta) at vertex i. A vertex holds
   (u, v, eta) per layer, an edge midpoint (u, v) per layer: with one layer the single-layer layout. */
static inline PetscInt SweDofVelLayer(const struct _p_SweSolver *s, PetscInt p, PetscInt L, PetscInt c)
{
  return p < s->nv ? 3 * s->nl * p + 3 * L + c : 3 * s->nl * s->nv + 2 * s->nl * (p - s->nv) + 2 * L + c;
}
static inline PetscInt SweDofVel(const struct _p_SweSolver *s, PetscInt p, PetscInt c) { return SweDofVelLayer(s, p, 0, c); }
static inline PetscInt SweDofEtaLayer(const struct _p_SweSolver *s, PetscInt i, PetscInt L) { return 3 * s->nl * i + 3 * L + 2; }
static inline PetscInt SweDofEta(const struct _p_SweSolver *s, PetscInt i) { return SweDofEtaLayer(s, i, 0); }

/* Layer thickness of the two-layer column from the elevation difference d (m): d where d >> h_min, never
   below h_min, smooth (so that Newton's Jacobian is continuous):
   H = h_min + ((d - h_min) + sqrt((d - h_min)^2 + h_min^2)) / 2 (error h_min^2 / (4 (d - h_min)) for d >> h_min). */
static inline PetscReal SweLayerThickness(PetscReal hmin, PetscReal d)
{
  return hmin + 0.5 * ((d - hmin) + PetscSqrtReal((d - hmin) * (d - hmin) + hmin * hmin));
}

PetscErrorCode SweAssemble_Private(SweSolver s, Vec X, Vec Xdot, Vec F, Mat J);
PetscErrorCode SweJacobianPositions_Private(SweSolver s);
/* Entries of an element's matrix with nl layers. */
PetscInt SweElementEntries_Private(PetscInt nl);
/* Two-layer element (assemble_two.c): residual Re[30] and Jacobian Je[30 x 30] of triangle t, unknowns
   ordered (u1, v1, u2, v2) per P2 node, then eta, then zeta per vertex; global indices in idx. */
void SweElementTwoLayer_Private(SweSolver s, PetscInt t, const PetscScalar *X, const PetscScalar *Xd, PetscInt idx[], PetscReal Re[], PetscReal *Je);
/* The two layers' outward fluxes (m^3/s) through the open-end edge opposite local vertex kk of triangle t, as
   the residual's continuity takes them (the inflow's upwind thickness, the exit control). */
void SweEdgeFluxTwoLayer_Private(SweSolver s, PetscInt t, PetscInt kk, const PetscScalar *X, PetscReal q[2]);
/* SweSolverSolveSteady with the two layers' pseudo-time steps held to at most max_steps (and -swe_ptc_max_steps):
   a sweep's march from a neighbour's state (sweep.c). */
PetscErrorCode SweSolveSteadyWithin_Private(SweSolver s, SweGuess guess, PetscInt max_steps, PetscBool *converged);
/* The state at rest: zero velocity and surface, the interface (two layers) at its start-up depth. */
PetscErrorCode SweRestState_Private(SweSolver s, Vec U);
/* The linear solve of every Newton step, steady and transient: a direct LU (KSPPREONLY, PCLU, MUMPS). */
PetscErrorCode SweSetUpDirectSolve_Private(KSP ksp);
/* The lower layer's thickness as its continuity carries it, from d = zeta + h (m): M = (d + sqrt(d^2 + h_min^2))/2,
   d where the layer is thick (error h_min^2/(4 d)), falling to 0 (as h_min^2/(4 |d|)) where it vanishes, so that
   a vanished lower layer holds and carries no water; its momentum divides by S(d) >= h_min instead. */
static inline PetscReal SweLowerMass(PetscReal hmin, PetscReal d) { return 0.5 * (d + PetscSqrtReal(d * d + hmin * hmin)); }
static inline PetscReal SweLowerMassDeriv(PetscReal hmin, PetscReal d) { return 0.5 * (1 + d / PetscSqrtReal(d * d + hmin * hmin)); }

/* The thicknesses (m) that the two layers' continuity carries at surface eta, interface unknown zeta and depth
   h: H1 = S(eta - zeta') with zeta' = S(zeta + h) - h the interface the layers see (zeta where the lower layer
   is thick, at the bed plus h_min where it vanishes), so that H1 never exceeds the water column; H2 = M(zeta + h)
   (SweLowerMass). The kernels' complex form is assemble_two.c's. */
static inline void SweLayerThicknesses(PetscReal hmin, PetscReal eta, PetscReal zeta, PetscReal h, PetscReal H[2])
{
  H[0] = SweLayerThickness(hmin, eta - (SweLayerThickness(hmin, zeta + h) - h));
  H[1] = SweLowerMass(hmin, zeta + h);
}

/* Interface elevation (m) at the start from rest of a two-layer solve, at depth h and a fraction f of the way
   from the open-south end to the open-north one (endfrac): the two basins' interface depths interpolated,
   within the water column. */
static inline PetscReal SweInterfaceAtRest(const SweParams *p, PetscReal h, PetscReal f)
{
  return -PetscMin((1 - f) * p->interface_depth_south + f * p->interface_depth_north, h);
}
PetscErrorCode SweRegisterAll_Private(void);
PetscErrorCode SweGetFriction_Private(const char name[], SweFrictionFn *fn);
PetscErrorCode SweGetColumn_Private(const char name[], SweColumnFn *fn);
/* Separating P1 function of a line: chi[i] = 1 on the vertices reachable from the open-south boundary
   without crossing the line. */
PetscErrorCode SweLineIndicator_Private(SweSolver s, PetscInt n, const PetscReal xy[], PetscReal chi[]);

/* The edge of a triangle (vertices xv) opposite its local vertex kk: its outward unit normal and length. */
static inline void SweEdgeNormal(const PetscReal xv[3][2], PetscInt kk, PetscReal n[2], PetscReal *len)
{
  PetscInt  k1 = (kk + 1) % 3, k2 = (kk + 2) % 3;
  PetscReal dx = xv[k2][0] - xv[k1][0], dy = xv[k2][1] - xv[k1][1];
  *len = PetscSqrtReal(dx * dx + dy * dy);
  n[0] = dy / *len;
  n[1] = -dx / *len;
}
/* The barycentric coordinates l and the position (x, y) of that edge's quadrature point q. */
static inline void SweEdgeQuadPoint(const PetscReal xv[3][2], PetscInt kk, PetscInt q, PetscReal l[3], PetscReal *x, PetscReal *y)
{
  l[kk]           = 0;
  l[(kk + 1) % 3] = 1 - BogazEdgeQuadPoints[q];
  l[(kk + 2) % 3] = BogazEdgeQuadPoints[q];
  *x              = l[0] * xv[0][0] + l[1] * xv[1][0] + l[2] * xv[2][0];
  *y              = l[0] * xv[0][1] + l[1] * xv[1][1] + l[2] * xv[2][1];
}

/* Triangle t's P2 nodes (vertices, then nv + the edge opposite each), vertex coordinates, gradients of the
   barycentric coordinates, area, vertex depths and the depth's P1 gradient (assemble.c). */
void SweTriangleGeometry(SweSolver s, PetscInt t, PetscInt node[6], PetscReal xv[3][2], PetscReal gl[3][2], PetscReal *A, PetscReal hv[3],
                         PetscReal gh[2]);

#endif

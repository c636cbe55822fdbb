/* SPDX-License-Identifier: GPL-3.0-or-later */
/* P2-P1 Taylor-Hood residual and analytic Jacobian of the shallow-water equations (DESIGN 2.1), slip walls by rotation. */
#include "solver_impl.h"

#define NE 15 /* element unknowns: 6 P2 nodes x (u, v), 3 P1 eta */

/* Exact-solution forcing at a point: momentum body force Fm (m/s^2) and continuity source S (m/s). */
static void ExactForcing(SweSolver s, PetscReal x, PetscReal y, PetscReal h, const PetscReal gh[2], PetscReal Fm[2], PetscReal *S)
{
  const SweParams *p = &s->par;
  PetscReal        u[2], gu[4], lap[2], eta, ge[2], H, dHe, dHh, sp, k, dks, dkH, w[2];

  s->exact(x, y, s->exact_ctx, u, gu, lap, &eta, ge);
  s->column(p, h, eta, &H, &dHe, &dHh);
  sp = PetscSqrtReal(u[0] * u[0] + u[1] * u[1] + SWE_SPEED_EPS * SWE_SPEED_EPS);
  s->friction(p, sp, H, &k, &dks, &dkH);
  w[0] = s->tau[0] / (p->rho * H);
  w[1] = s->tau[1] / (p->rho * H);
  for (PetscInt c = 0; c < 2; c++) {
    PetscReal adv = p->advection ? u[0] * gu[2 * c] + u[1] * gu[2 * c + 1] : 0;
    PetscReal cor = p->coriolis ? (c == 0 ? -p->f * u[1] : p->f * u[0]) : 0;
    Fm[c]         = adv + p->g * ge[c] + cor - p->nu * lap[c] + k * u[c] - w[c];
  }
  *S = H * (gu[0] + gu[3]) + u[0] * (dHh * gh[0] + dHe * ge[0]) + u[1] * (dHh * gh[1] + dHe * ge[1]);
}

/* What the kernels of one triangle share: its geometry and depth, and its unknowns. */
typedef struct {
  PetscInt  t;
  PetscInt  node[6];        /* P2 nodes: the vertices, then nv + the edge opposite each */
  PetscReal xv[3][2];       /* vertex coordinates, m */
  PetscReal gl[3][2];       /* gradients of the barycentric coordinates, 1/m */
  PetscReal A;              /* area, m^2 */
  PetscReal hv[3], gh[2];   /* depth at the vertices and its (P1) gradient */
  PetscReal Ue[NE], Ud[NE]; /* unknowns and their time derivatives: (u, v) per P2 node, then eta per vertex */
} Elem;

/* The state at a point of the element, the physics there and the basis. */
typedef struct {
  PetscReal phi[6], dphi[6][2];
  PetscReal u[2], du[2][2], ud[2]; /* velocity, its gradient du[c][d] = d u_c / d x_d, its time derivative */
  PetscReal eta, ge[2], etad, h;   /* elevation, its gradient and time derivative, depth */
  PetscReal H, dHe, dHh;           /* water column and its derivatives */
  PetscReal sp, k, dks, dkH;       /* speed, friction k(s, H) u and the derivatives of k */
  PetscReal w[2];                  /* wind stress / (rho H) */
} Point;

void SweTriangleGeometry(SweSolver s, PetscInt t, PetscInt node[6], PetscReal xv[3][2], PetscReal gl[3][2], PetscReal *A, PetscReal hv[3],
                         PetscReal gh[2])
{
  const PetscInt *v = &s->tri[3 * t];

  gh[0] = gh[1] = 0;
  for (PetscInt k = 0; k < 3; k++) {
    xv[k][0]    = s->xy[2 * v[k]];
    xv[k][1]    = s->xy[2 * v[k] + 1];
    node[k]     = v[k];
    node[3 + k] = s->nv + s->tedge[3 * t + k];
    hv[k]       = s->depth[v[k]];
  }
  *A       = 0.5 * ((xv[1][0] - xv[0][0]) * (xv[2][1] - xv[0][1]) - (xv[2][0] - xv[0][0]) * (xv[1][1] - xv[0][1]));
  gl[0][0] = (xv[1][1] - xv[2][1]) / (2 * *A);
  gl[0][1] = (xv[2][0] - xv[1][0]) / (2 * *A);
  gl[1][0] = (xv[2][1] - xv[0][1]) / (2 * *A);
  gl[1][1] = (xv[0][0] - xv[2][0]) / (2 * *A);
  gl[2][0] = (xv[0][1] - xv[1][1]) / (2 * *A);
  gl[2][1] = (xv[1][0] - xv[0][0]) / (2 * *A);
  for (PetscInt k = 0; k < 3; k++) {
    gh[0] += hv[k] * gl[k][0];
    gh[1] += hv[k] * gl[k][1];
  }
}

static void ElementSetUp(SweSolver s, PetscInt t, const PetscScalar *X, const PetscScalar *Xd, Elem *E, PetscInt idx[NE], PetscReal Re[NE],
                         PetscReal *Je)
{
  const PetscInt *v = &s->tri[3 * t];

  E->t = t;
  SweTriangleGeometry(s, t, E->node, E->xv, E->gl, &E->A, E->hv, E->gh);
  for (PetscInt a = 0; a < 6; a++)
    for (PetscInt c = 0; c < 2; c++) idx[2 * a + c] = SweDofVel(s, E->node[a], c);
  for (PetscInt k = 0; k < 3; k++) idx[12 + k] = SweDofEta(s, v[k]);
  for (PetscInt i = 0; i < NE; i++) {
    E->Ue[i] = X[idx[i]];
    E->Ud[i] = Xd ? Xd[idx[i]] : 0;
    Re[i]    = 0;
  }
  if (Je) PetscArrayzero(Je, NE * NE);
}

/* State and physics at barycentric l. */
static void InteriorPoint(SweSolver s, const Elem *E, const PetscReal l[3], Point *P)
{
  const SweParams *p = &s->par;

  P->u[0] = P->u[1] = P->ud[0] = P->ud[1] = 0;
  P->du[0][0] = P->du[0][1] = P->du[1][0] = P->du[1][1] = 0;
  P->eta = P->ge[0] = P->ge[1] = P->etad = P->h = 0;
  BogazP2Basis(l, E->gl, P->phi, P->dphi);
  for (PetscInt a = 0; a < 6; a++)
    for (PetscInt c = 0; c < 2; c++) {
      P->u[c] += E->Ue[2 * a + c] * P->phi[a];
      P->ud[c] += E->Ud[2 * a + c] * P->phi[a];
      P->du[c][0] += E->Ue[2 * a + c] * P->dphi[a][0];
      P->du[c][1] += E->Ue[2 * a + c] * P->dphi[a][1];
    }
  for (PetscInt j = 0; j < 3; j++) {
    P->eta += E->Ue[12 + j] * l[j];
    P->etad += E->Ud[12 + j] * l[j];
    P->ge[0] += E->Ue[12 + j] * E->gl[j][0];
    P->ge[1] += E->Ue[12 + j] * E->gl[j][1];
    P->h += E->hv[j] * l[j];
  }
  s->column(p, P->h, P->eta, &P->H, &P->dHe, &P->dHh);
  if (s->linearised) {
    s->friction(p, p->u_ref, P->H, &P->k, &P->dks, &P->dkH);
    P->dks = 0;
    P->sp  = p->u_ref;
  } else {
    P->sp = PetscSqrtReal(P->u[0] * P->u[0] + P->u[1] * P->u[1] + SWE_SPEED_EPS * SWE_SPEED_EPS);
    s->friction(p, P->sp, P->H, &P->k, &P->dks, &P->dkH);
  }
  P->w[0] = s->tau[0] / (p->rho * P->H);
  P->w[1] = s->tau[1] / (p->rho * P->H);
}

/* Jacobian of one quadrature point's contribution, weight W. */
static void InteriorJacobian(SweSolver s, const Elem *E, const PetscReal l[3], const Point *P, PetscReal W, PetscBool adv_on, PetscReal *Je)
{
  const SweParams *p = &s->par;
  const PetscReal  g = p->g, nu = p->nu, sc = s->sc, shift = s->transient ? s->shift : 0;

  for (PetscInt b = 0; b < 6; b++) {
    PetscReal ugb = adv_on ? P->u[0] * P->dphi[b][0] + P->u[1] * P->dphi[b][1] : 0;
    for (PetscInt c = 0; c < 2; c++)
      for (PetscInt d = 0; d < 2; d++) {
        PetscReal dm = (c == d ? (shift + P->k) * P->phi[b] + ugb : 0) + P->u[c] * P->dks * (P->u[d] / P->sp) * P->phi[b];
        if (adv_on) dm += P->phi[b] * P->du[c][d];
        if (p->coriolis) {
          if (c == 0 && d == 1) dm -= p->f * P->phi[b];
          if (c == 1 && d == 0) dm += p->f * P->phi[b];
        }
        for (PetscInt a = 0; a < 6; a++)
          Je[(2 * a + c) * NE + 2 * b + d] +=
            W * (P->phi[a] * dm + (c == d ? nu * (P->dphi[a][0] * P->dphi[b][0] + P->dphi[a][1] * P->dphi[b][1]) : 0));
      }
    for (PetscInt d = 0; d < 2; d++)
      for (PetscInt j = 0; j < 3; j++) Je[(12 + j) * NE + 2 * b + d] += -W * sc * E->gl[j][d] * P->H * P->phi[b];
  }
  for (PetscInt j = 0; j < 3; j++) {
    for (PetscInt c = 0; c < 2; c++) {
      PetscReal dmH = (P->u[c] * P->dkH + P->w[c] / P->H) * P->dHe * l[j];
      for (PetscInt a = 0; a < 6; a++) Je[(2 * a + c) * NE + 12 + j] += W * P->phi[a] * (g * E->gl[j][c] + dmH);
    }
    for (PetscInt i = 0; i < 3; i++)
      Je[(12 + i) * NE + 12 + j] += W * sc * (shift * l[i] * l[j] - (E->gl[i][0] * P->u[0] + E->gl[i][1] * P->u[1]) * P->dHe * l[j]);
  }
}

/* The area integrals: momentum (time, advection, gravity, Coriolis, friction, wind, viscosity,
   manufactured forcing) and continuity tested with P1. */
static void ElementInterior(SweSolver s, const Elem *E, PetscReal Re[NE], PetscReal *Je)
{
  const SweParams *p = &s->par;
  const PetscReal  g = p->g, nu = p->nu, sc = s->sc;
  const PetscBool  adv_on = (PetscBool)(p->advection && !s->linearised);

  for (PetscInt q = 0; q < BOGAZ_TRI_QUAD_NPOINTS; q++) {
    const PetscReal *l = BogazTriQuadPoints[q];
    const PetscReal  W = BogazTriQuadWeights[q] * E->A;
    PetscReal        m[2], Fm[2] = {0, 0}, S = 0;
    Point            P;

    InteriorPoint(s, E, l, &P);
    if (s->exact) {
      PetscReal x = l[0] * E->xv[0][0] + l[1] * E->xv[1][0] + l[2] * E->xv[2][0], y = l[0] * E->xv[0][1] + l[1] * E->xv[1][1] + l[2] * E->xv[2][1];
      ExactForcing(s, x, y, P.h, E->gh, Fm, &S);
    }
    for (PetscInt c = 0; c < 2; c++) {
      PetscReal adv = adv_on ? P.u[0] * P.du[c][0] + P.u[1] * P.du[c][1] : 0;
      PetscReal cor = p->coriolis ? (c == 0 ? -p->f * P.u[1] : p->f * P.u[0]) : 0;
      m[c]          = (s->transient ? P.ud[c] : 0) + adv + g * P.ge[c] + cor + P.k * P.u[c] - P.w[c] - Fm[c];
    }
    for (PetscInt a = 0; a < 6; a++)
      for (PetscInt c = 0; c < 2; c++) Re[2 * a + c] += W * (P.phi[a] * m[c] + nu * (P.dphi[a][0] * P.du[c][0] + P.dphi[a][1] * P.du[c][1]));
    for (PetscInt j = 0; j < 3; j++)
      Re[12 + j] += W * sc * ((s->transient ? l[j] * P.etad : 0) - P.H * (E->gl[j][0] * P.u[0] + E->gl[j][1] * P.u[1]) - l[j] * S);
    if (Je) InteriorJacobian(s, E, l, &P, W, adv_on, Je);
  }
}

/* Inflow from a sea at rest: the prescribed level is the total head, eta + |u|^2/(2g) = eta_bc
   (Bernoulli up to the entrance); static level on outflow (exit loss). It also removes the kinetic
   energy the advection term would inject through an inflow boundary. The inflow indicator is
   smoothed over SWE_INFLOW_EPS so that the Jacobian is continuous. At a point (x, y) of weight W of an
   open edge with outward normal n. */
static void InflowHead(SweSolver s, const PetscReal phi[6], const PetscReal u[2], const PetscReal n[2], PetscReal un, PetscReal x, PetscReal y,
                       PetscReal W, PetscReal Re[NE], PetscReal *Je)
{
  PetscReal th = PetscTanhReal(un / SWE_INFLOW_EPS), sin_ = 0.5 * (1 - th), dsin = -0.5 * (1 - th * th) / SWE_INFLOW_EPS,
            q2   = 0.5 * (u[0] * u[0] + u[1] * u[1]);
  PetscReal head = sin_ * q2;

  if (s->exact) {
    /* manufactured solution: subtract the exact solution's own head term, keeping consistency */
    PetscReal ue[2], gu[4], lap[2], ee, ge[2], the;
    s->exact(x, y, s->exact_ctx, ue, gu, lap, &ee, ge);
    the = PetscTanhReal((ue[0] * n[0] + ue[1] * n[1]) / SWE_INFLOW_EPS);
    head -= 0.5 * (1 - the) * 0.5 * (ue[0] * ue[0] + ue[1] * ue[1]);
  }
  for (PetscInt a = 0; a < 6; a++)
    for (PetscInt c = 0; c < 2; c++) Re[2 * a + c] += -W * head * phi[a] * n[c];
  if (Je)
    for (PetscInt b = 0; b < 6; b++)
      for (PetscInt d = 0; d < 2; d++) {
        PetscReal dq = (dsin * n[d] * q2 + sin_ * u[d]) * phi[b];
        for (PetscInt a = 0; a < 6; a++)
          for (PetscInt c = 0; c < 2; c++) Je[(2 * a + c) * NE + 2 * b + d] += -W * dq * phi[a] * n[c];
      }
}

/* The boundary edge of the triangle opposite its local vertex kk, tagged tag: prescribed elevation on
   the open ends (natural term of g grad eta), outflow in the continuity equation; walls carry no flux
   (u.n = 0 is imposed on the momentum rows). */
static void BoundaryEdge(SweSolver s, const Elem *E, PetscInt kk, PetscInt tag, PetscReal Re[NE], PetscReal *Je)
{
  const SweParams *p = &s->par;
  const PetscReal  g = p->g, nu = p->nu, sc = s->sc;
  const PetscBool  adv_on = (PetscBool)(p->advection && !s->linearised);
  PetscReal        len, n[2];

  SweEdgeNormal(E->xv, kk, n, &len);
  for (PetscInt q = 0; q < BOGAZ_EDGE_QUAD_NPOINTS; q++) {
    PetscReal l[3], phi[6], u[2] = {0, 0}, eta = 0, h = 0, H, dHe, dHh, W = BogazEdgeQuadWeights[q] * len, un, x, y;
    SweEdgeQuadPoint(E->xv, kk, q, l, &x, &y);
    BogazP2Basis(l, NULL, phi, NULL);
    for (PetscInt a = 0; a < 6; a++)
      for (PetscInt c = 0; c < 2; c++) u[c] += E->Ue[2 * a + c] * phi[a];
    for (PetscInt j = 0; j < 3; j++) {
      eta += E->Ue[12 + j] * l[j];
      h += E->hv[j] * l[j];
    }
    if (s->exact) {
      /* boundary stress of the exact solution (the weak viscous term's natural condition is zero stress) */
      PetscReal ue[2], gu[4], lap[2], ee, ge[2];
      s->exact(x, y, s->exact_ctx, ue, gu, lap, &ee, ge);
      for (PetscInt a = 0; a < 6; a++)
        for (PetscInt c = 0; c < 2; c++) Re[2 * a + c] -= W * nu * (gu[2 * c] * n[0] + gu[2 * c + 1] * n[1]) * phi[a];
      if (tag != BOGAZ_BC_WALL) {
        for (PetscInt a = 0; a < 6; a++)
          for (PetscInt c = 0; c < 2; c++) Re[2 * a + c] += W * g * ee * phi[a] * n[c];
      }
    }
    if (tag == BOGAZ_BC_WALL) continue;
    s->column(p, h, eta, &H, &dHe, &dHh);
    un = u[0] * n[0] + u[1] * n[1];
    {
      PetscReal ebc = s->exact ? 0 : (tag == BOGAZ_BC_OPEN_NORTH ? s->eta_north : s->eta_south);
      for (PetscInt a = 0; a < 6; a++)
        for (PetscInt c = 0; c < 2; c++) Re[2 * a + c] += -W * g * (eta - ebc) * phi[a] * n[c];
    }
    if (adv_on) InflowHead(s, phi, u, n, un, x, y, W, Re, Je);
    for (PetscInt j = 0; j < 3; j++) Re[12 + j] += W * sc * l[j] * H * un;
    if (Je) {
      for (PetscInt j = 0; j < 3; j++) {
        for (PetscInt a = 0; a < 6; a++)
          for (PetscInt c = 0; c < 2; c++) Je[(2 * a + c) * NE + 12 + j] += -W * g * l[j] * phi[a] * n[c];
        for (PetscInt b = 0; b < 6; b++)
          for (PetscInt d = 0; d < 2; d++) Je[(12 + j) * NE + 2 * b + d] += W * sc * l[j] * H * phi[b] * n[d];
        for (PetscInt i = 0; i < 3; i++) Je[(12 + j) * NE + 12 + i] += W * sc * l[j] * un * dHe * l[i];
      }
    }
  }
}

/* Wall nodes: the u-row holds the tangential momentum equation, the v-row the constraint (added globally). */
static void WallRows(SweSolver s, const Elem *E, PetscReal Re[NE], PetscReal *Je)
{
  for (PetscInt a = 0; a < 6; a++) {
    PetscInt ct = s->ctype[E->node[a]];
    if (ct == SWE_FREE) continue;
    if (ct == SWE_SLIP) {
      PetscReal tx = -s->nrm[2 * E->node[a] + 1], ty = s->nrm[2 * E->node[a]];
      Re[2 * a] = tx * Re[2 * a] + ty * Re[2 * a + 1];
      if (Je)
        for (PetscInt j = 0; j < NE; j++) Je[(2 * a) * NE + j] = tx * Je[(2 * a) * NE + j] + ty * Je[(2 * a + 1) * NE + j];
    } else {
      Re[2 * a] = 0;
      if (Je) PetscArrayzero(&Je[(2 * a) * NE], NE);
    }
    Re[2 * a + 1] = 0;
    if (Je) PetscArrayzero(&Je[(2 * a + 1) * NE], NE);
  }
}

/* Element residual Re and (if Je) Jacobian dRe/dU + shift dRe/dUdot of triangle t, wall rotation applied. */
static void Element(SweSolver s, PetscInt t, const PetscScalar *X, const PetscScalar *Xd, PetscInt idx[NE], PetscReal Re[NE], PetscReal *Je)
{
  Elem E;

  ElementSetUp(s, t, X, Xd, &E, idx, Re, Je);
  ElementInterior(s, &E, Re, Je);
  for (PetscInt kk = 0; kk < 3; kk++)
    if (s->nbr[3 * t + kk] < 0) BoundaryEdge(s, &E, kk, s->ttag[3 * t + kk], Re, Je);
  WallRows(s, &E, Re, Je);
}

/* The element unknowns' dofs of triangle t (ne of them: one layer's or two layers'), in the element routines'
   order. */
static void ElementDofs(SweSolver s, PetscInt t, const PetscScalar *x, PetscInt idx[2 * NE])
{
  PetscReal Re[2 * NE];

  if (s->nl == 1) Element(s, t, x, NULL, idx, Re, NULL);
  else SweElementTwoLayer_Private(s, t, x, NULL, idx, Re, NULL);
}

PetscInt SweElementEntries_Private(PetscInt nl) { return nl * NE * nl * NE; }

/* One rank: the position in J's value array of every entry of every element's matrix (row-major, as the
   element routines fill it), found once the pattern is fixed (SetUpJacobian), so that an assembly adds each
   element's block in place instead of searching each entry's row for its column (MatSetValues). Measured on
   the Bosphorus at 80 m: a Jacobian took 0.38-0.46 s with two layers and 0.092 s with one, and 0.24-0.28 s
   and 0.047 s with its blocks added in place. On many ranks (a row may be another rank's) J is assembled by
   MatSetValues. */
PetscErrorCode SweJacobianPositions_Private(SweSolver s)
{
  const PetscInt    *ia, *ja, ne = s->nl * NE, nee = SweElementEntries_Private(s->nl);
  const PetscScalar *x;
  PetscInt           n, idx[2 * NE];
  PetscBool          seq, done;

  PetscFunctionBegin;
  PetscCall(PetscFree(s->jpos));
  PetscCall(PetscObjectTypeCompare((PetscObject)s->J, MATSEQAIJ, &seq));
  if (!seq) PetscFunctionReturn(0);
  PetscCall(MatGetRowIJ(s->J, 0, PETSC_FALSE, PETSC_FALSE, &n, &ia, &ja, &done));
  PetscCheck(done, PETSC_COMM_SELF, PETSC_ERR_PLIB, "the Jacobian's rows could not be read");
  PetscCall(PetscMalloc1((size_t)(s->tend - s->tstart) * nee, &s->jpos));
  PetscCall(VecGetArrayRead(s->Uall, &x));
  for (PetscInt t = s->tstart; t < s->tend; t++) {
    PetscInt *pos = &s->jpos[(size_t)(t - s->tstart) * nee];
    ElementDofs(s, t, x, idx);
    for (PetscInt i = 0; i < ne; i++)
      for (PetscInt j = 0; j < ne; j++) {
        PetscInt r = idx[i], lo = ia[r], hi = ia[r + 1] - 1;
        while (lo < hi) { /* the row's columns are in ascending order */
          PetscInt mid = (lo + hi) / 2;
          if (ja[mid] < idx[j]) lo = mid + 1;
          else hi = mid;
        }
        PetscCheck(ja[lo] == idx[j], PETSC_COMM_SELF, PETSC_ERR_PLIB, "entry (%" PetscInt_FMT ", %" PetscInt_FMT ") is not in the Jacobian's pattern",
                   r, idx[j]);
        pos[i * ne + j] = lo;
      }
  }
  PetscCall(VecRestoreArrayRead(s->Uall, &x));
  PetscCall(MatRestoreRowIJ(s->J, 0, PETSC_FALSE, PETSC_FALSE, &n, &ia, &ja, &done));
  PetscFunctionReturn(0);
}

PetscErrorCode SweAssemble_Private(SweSolver s, Vec X, Vec Xdot, Vec F, Mat J)
{
  const PetscScalar *x, *xd = NULL;
  PetscInt           idx[2 * NE], sidx[2 * NE], perm[2 * NE];
  PetscReal          Re[2 * NE], *Je = NULL, *Js = NULL;
  PetscScalar       *jv    = NULL; /* J's values, where each element's block is added in place (s->jpos) */
  const PetscBool    place = (PetscBool)(J && J == s->J && s->jpos);

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(J ? s->ev_jac : s->ev_res, 0, 0, 0, 0));
  PetscCall(VecScatterBegin(s->toall, X, s->Uall, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(VecScatterEnd(s->toall, X, s->Uall, INSERT_VALUES, SCATTER_FORWARD));
  if (Xdot) {
    PetscCall(VecScatterBegin(s->toall, Xdot, s->Udotall, INSERT_VALUES, SCATTER_FORWARD));
    PetscCall(VecScatterEnd(s->toall, Xdot, s->Udotall, INSERT_VALUES, SCATTER_FORWARD));
    PetscCall(VecGetArrayRead(s->Udotall, &xd));
  }
  PetscCall(VecGetArrayRead(s->Uall, &x));
  if (F) PetscCall(VecZeroEntries(F));
  if (J) PetscCall(MatZeroEntries(J));
  if (place) PetscCall(MatSeqAIJGetArray(J, &jv));
  if (J) PetscCall(PetscMalloc2(4 * NE * NE, &Je, 4 * NE * NE, &Js));
  for (PetscInt t = s->tstart; t < s->tend; t++) {
    PetscInt ne = s->nl * NE;
    if (s->nl == 1) Element(s, t, x, xd, idx, Re, Je);
    else SweElementTwoLayer_Private(s, t, x, xd, idx, Re, Je);
    if (F) PetscCall(VecSetValues(F, ne, idx, Re, ADD_VALUES));
    if (place) {
      const PetscInt *pos = &s->jpos[(size_t)(t - s->tstart) * ne * ne];
      for (PetscInt k = 0; k < ne * ne; k++) jv[pos[k]] += Je[k];
    } else if (J) { /* in ascending column order, where the matrix's row search is fastest */
      for (PetscInt i = 0; i < ne; i++) perm[i] = i;
      PetscCall(PetscSortIntWithPermutation(ne, idx, perm));
      for (PetscInt i = 0; i < ne; i++) {
        sidx[i] = idx[perm[i]];
        for (PetscInt j = 0; j < ne; j++) Js[i * ne + j] = Je[perm[i] * ne + perm[j]];
      }
      PetscCall(MatSetValues(J, ne, sidx, ne, sidx, Js, ADD_VALUES));
    }
  }
  if (place) PetscCall(MatSeqAIJRestoreArray(J, &jv));
  if (J) PetscCall(PetscFree2(Je, Js));
  /* wall constraints u.n = 0 (slip) or u = 0 (sharp corners) of every layer, on the rank owning the row */
  for (PetscInt pl = 0; pl < s->nl * s->np; pl++) {
    PetscInt pn = pl % s->np, L = pl / s->np, ct = s->ctype[pn], r0 = SweDofVelLayer(s, pn, L, 0), r1 = SweDofVelLayer(s, pn, L, 1);
    if (ct == SWE_FREE) continue;
    if (ct == SWE_SLIP) {
      if (r1 < s->rstart || r1 >= s->rend) continue;
      {
        PetscReal nx = s->nrm[2 * pn], ny = s->nrm[2 * pn + 1], val = s->scon * (nx * x[r0] + ny * x[r1]), jv[2] = {s->scon * nx, s->scon * ny};
        PetscInt  cols[2] = {r0, r1};
        if (F) PetscCall(VecSetValue(F, r1, val, ADD_VALUES));
        if (J) PetscCall(MatSetValues(J, 1, &r1, 2, cols, jv, ADD_VALUES));
      }
    } else {
      PetscInt rr[2] = {r0, r1};
      for (PetscInt c = 0; c < 2; c++) {
        if (rr[c] < s->rstart || rr[c] >= s->rend) continue;
        if (F) PetscCall(VecSetValue(F, rr[c], s->scon * x[rr[c]], ADD_VALUES));
        if (J) PetscCall(MatSetValue(J, rr[c], rr[c], s->scon, ADD_VALUES));
      }
    }
  }
  PetscCall(VecRestoreArrayRead(s->Uall, &x));
  if (xd) PetscCall(VecRestoreArrayRead(s->Udotall, &xd));
  if (F) {
    PetscCall(VecAssemblyBegin(F));
    PetscCall(VecAssemblyEnd(F));
  }
  if (J) {
    PetscCall(MatAssemblyBegin(J, MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(J, MAT_FINAL_ASSEMBLY));
  }
  PetscCall(PetscLogEventEnd(J ? s->ev_jac : s->ev_res, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Two-layer column: P2-P1 residual and Jacobian of two moving layers coupled through the interface pressure (FORMAT.md "Two-layer column"). */
#include "solver_impl.h"

#include <complex.h>

#define N2 30 /* element unknowns: 6 P2 nodes x (u1, v1, u2, v2), then 3 eta, then 3 zeta */
/* Complex-step size: the derivative of an analytic point function f is Im f(x + i h) / h, exact to
   rounding for any h this small (no subtraction; Squire & Trapp 1998, SIAM Review 40). */
#define CSTEP 1e-30
/* The shear drag (shear_cf) sets in where theta = |u1 - u2|^2 / (g' (H1 + H2)) nears SHEAR_LIMIT, over
   SHEAR_WIDTH: the two layers' equations lose their hyperbolicity at theta ~ 1 (Castro-Diaz et al. 2011,
   J. Sci. Comput. 48), where real flows mix. */
#define SHEAR_LIMIT 0.9
#define SHEAR_WIDTH 0.05

typedef double complex Cx;

/* rho1 / rho2. */
static PetscReal DensityRatio(SweSolver s) { return s->par.rho / s->par.rho_lower; }

/* SweLayerThickness in complex arithmetic, and its derivative (real). */
static Cx        ThicknessC(PetscReal hmin, Cx d) { return hmin + 0.5 * ((d - hmin) + csqrt((d - hmin) * (d - hmin) + hmin * hmin)); }
static PetscReal ThicknessDeriv(PetscReal hmin, PetscReal d) { return 0.5 * (1 + (d - hmin) / PetscSqrtReal((d - hmin) * (d - hmin) + hmin * hmin)); }
static Cx        ThicknessDerivC(PetscReal hmin, Cx d) { return 0.5 * (1 + (d - hmin) / csqrt((d - hmin) * (d - hmin) + hmin * hmin)); }
/* The interface the layers see, zeta' = S(zeta + h) - h: zeta where the lower layer is thick, never
   below the bed by more than the lower layer's regularised minimum: the unknown zeta of a vanished lower
   layer (the shallows, where the interface at rest is the bed) may sink below the bed without giving
   the upper layer a thickness beyond the water column, H1 = S(eta - zeta') <= S(eta + h). */
static Cx InterfaceC(PetscReal hmin, Cx zeta, PetscReal h) { return ThicknessC(hmin, zeta + h) - h; }
/* SweLowerMass in complex arithmetic: the lower layer's thickness in its continuity. */
static Cx LowerMassC(PetscReal hmin, Cx d) { return 0.5 * (d + csqrt(d * d + hmin * hmin)); }
/* Where the lower layer has vanished: sigma = (1 - tanh((zeta + h)/h_min))/2 (1/2 at the bed, e^-40 where the layer is 10 m
   thick). It weighs the vanished layer's velocity rate and its interface diffusivity. */
static Cx VanishedC(PetscReal hmin, Cx d) { return 0.5 * (1 - ctanh(d / hmin)); }

/* The registered friction law k(s, H) extended to s + i ds, H + i dH to first order: all the complex
   step needs, since the law gives dk/ds and dk/dH. */
static Cx FrictionC(SweSolver s, Cx sp, Cx H)
{
  PetscReal k, dks, dkH;
  s->friction(&s->par, creal(sp), creal(H), &k, &dks, &dkH);
  return k + I * (dks * cimag(sp) + dkH * cimag(H));
}

/* What the point functions take besides the point unknowns (u1, v1, u2, v2, eta, zeta). */
typedef struct {
  PetscReal h, gh[2];     /* depth and its gradient */
  PetscReal du[2][2][2];  /* velocity gradient per layer: du[L][c][d] = d u_Lc / d x_d */
  PetscReal ge[2], gz[2]; /* gradients of eta and zeta */
  PetscReal Fm[4], S[2];  /* manufactured forcing: momentum per layer (m/s^2), continuity source per layer (m/s) */
} Fixed;

/* Momentum terms tested with phi (all but viscosity) f0[2L + c], and the continuity fluxes tested with
   grad psi, g1[2L + c] = -H_L u_Lc. Upper layer: g grad eta + interfacial stress / (rho1 H1) - wind;
   lower layer: (rho1/rho2) g grad eta + (1 - rho1/rho2) g grad zeta - the interfacial stress /(rho2 H2);
   bottom friction on the lower layer with weight theta = 1 - (h_min/H2)^2 and on the upper layer with
   1 - theta (where the lower layer vanishes the bottom is the upper layer's), the interfacial stress with
   theta (where it vanishes there is no interface). The lower layer's flux carries its mass thickness
   M(zeta + h) (SweLowerMass), the momentum's divisions H2 = S(zeta + h). */
static void InteriorPhysics(SweSolver s, const Fixed *P, const Cx w[6], PetscBool adv_on, PetscBool lin, Cx f0[4], Cx g1[4])
{
  const SweParams *p = &s->par;
  const PetscReal  r = DensityRatio(s), g = p->g, hmin = p->h_min;
  Cx               h2 = ThicknessC(hmin, w[5] + P->h), h1 = ThicknessC(hmin, w[4] - (h2 - P->h)), th = 1 - (hmin / h2) * (hmin / h2);
  Cx               m2   = LowerMassC(hmin, w[5] + P->h);
  Cx               dz   = ThicknessDerivC(hmin, w[5] + P->h); /* grad zeta' = dz (grad zeta + grad h) - grad h */
  Cx               d[2] = {w[0] - w[2], w[1] - w[3]}, sp1, sp2, spi, k1, k2, ki, vn;

  if (lin) sp1 = sp2 = spi = p->u_ref;
  else {
    sp1 = csqrt(w[0] * w[0] + w[1] * w[1] + SWE_SPEED_EPS * SWE_SPEED_EPS);
    sp2 = csqrt(w[2] * w[2] + w[3] * w[3] + SWE_SPEED_EPS * SWE_SPEED_EPS);
    spi = csqrt(d[0] * d[0] + d[1] * d[1] + SWE_SPEED_EPS * SWE_SPEED_EPS);
  }
  k1 = FrictionC(s, sp1, h1);
  k2 = FrictionC(s, sp2, h2);
  ki = p->interface_cf * spi + p->interface_drag;
  if (p->shear_cf > 0) {
    /* beyond the hyperbolicity limit: a drag c_h |u1 - u2| softplus((theta - limit)/width), standing for the
       mixing that the layered model does not resolve (e^-12 of c_h at theta = 0.3, ln 2 at the limit, then
       growing linearly with theta) */
    Cx x = ((d[0] * d[0] + d[1] * d[1]) / ((1 - r) * g * (h1 + h2)) - SHEAR_LIMIT) / SHEAR_WIDTH;
    ki += p->shear_cf * spi * (creal(x) > 30 ? x : clog(1 + cexp(x)));
  }
  ki *= th;
  /* a vanished lower layer has no momentum of its own: its velocity is drawn to rest at vanished_rate (weight
     VanishedC), so that it carries nothing and drags nothing */
  vn = p->vanished_rate * VanishedC(hmin, w[5] + P->h);
  for (PetscInt c = 0; c < 2; c++) {
    Cx adv1 = adv_on ? w[0] * P->du[0][c][0] + w[1] * P->du[0][c][1] : 0, adv2 = adv_on ? w[2] * P->du[1][c][0] + w[3] * P->du[1][c][1] : 0;
    Cx cor1 = p->coriolis ? (c == 0 ? -p->f * w[1] : p->f * w[0]) : 0, cor2 = p->coriolis ? (c == 0 ? -p->f * w[3] : p->f * w[2]) : 0;
    f0[c]     = adv1 + g * P->ge[c] + cor1 + (1 - th) * k1 * w[c] + ki * d[c] / h1 - s->tau[c] / (p->rho * h1) - P->Fm[c];
    f0[2 + c] = adv2 + r * g * P->ge[c] + (1 - r) * g * (dz * (P->gz[c] + P->gh[c]) - P->gh[c]) + cor2 + th * k2 * w[2 + c] - r * ki * d[c] / h2 +
                vn * w[2 + c] - P->Fm[2 + c];
    g1[c]     = -h1 * w[c];
    g1[2 + c] = -m2 * w[2 + c];
  }
}

/* The manufactured solution's forcing at (x, y): the strong form of the same equations at the exact
   fields (viscosity nu lap u), and the continuity sources div(H_L u_L). The interface diffusion of a vanished
   lower layer is left out: it acts where the lower layer vanishes, and a manufactured lower layer many h_min
   thick gives it a weight below e^-40. */
static void ExactForcing(SweSolver s, PetscReal x, PetscReal y, Fixed *P)
{
  const SweParams *p = &s->par;
  PetscReal        u[4], gu[8], lap[4], e[2], ge[4], H[2], gH[2][2], dd[2];
  Cx               w[6], f0[4], g1[4];

  s->exact2(x, y, s->exact2_ctx, u, gu, lap, e, ge);
  for (PetscInt L = 0; L < 2; L++)
    for (PetscInt c = 0; c < 2; c++)
      for (PetscInt d = 0; d < 2; d++) P->du[L][c][d] = gu[4 * L + 2 * c + d];
  P->ge[0] = ge[0];
  P->ge[1] = ge[1];
  P->gz[0] = ge[2];
  P->gz[1] = ge[3];
  for (PetscInt k = 0; k < 4; k++) P->Fm[k] = 0;
  for (PetscInt k = 0; k < 4; k++) w[k] = u[k];
  w[4] = e[0];
  w[5] = e[1];
  InteriorPhysics(s, P, w, p->advection, PETSC_FALSE, f0, g1);
  for (PetscInt k = 0; k < 4; k++) P->Fm[k] = creal(f0[k]) - p->nu * lap[k];
  {
    PetscReal zh = SweLayerThickness(p->h_min, e[1] + P->h) - P->h, dz = ThicknessDeriv(p->h_min, e[1] + P->h);
    dd[0] = e[0] - zh;
    dd[1] = e[1] + P->h;
    H[0]  = SweLayerThickness(p->h_min, dd[0]);
    H[1]  = SweLowerMass(p->h_min, dd[1]);
    for (PetscInt d = 0; d < 2; d++) {
      gH[0][d] = ThicknessDeriv(p->h_min, dd[0]) * (ge[d] - (dz * (ge[2 + d] + P->gh[d]) - P->gh[d]));
      gH[1][d] = SweLowerMassDeriv(p->h_min, dd[1]) * (ge[2 + d] + P->gh[d]);
    }
  }
  for (PetscInt L = 0; L < 2; L++) P->S[L] = H[L] * (gu[4 * L] + gu[4 * L + 3]) + u[2 * L] * gH[L][0] + u[2 * L + 1] * gH[L][1];
}

/* Smooth max and min of two thicknesses (width d): Newton needs the switch between the basin's
   thickness and the critical one, and between the basin's and the interior's, to be differentiable.
   SMax exceeds the larger by d/2 where the two are equal (and tends to it apart): at the switch of exit
   control only. SMin is the inflow's thickness, where basin and interior are usually equal: shifted by
   a width w so that it is exact there (the plain form carried h_min/2 less into every inflowing layer),
   w = d 4ab/(a + b)^2 falling to 0 as either thickness does, so that a layer the basin holds none of
   brings none (with w = d it brought d/2: on a straight test strait 263 m^3/s of a lower layer its
   basin lacked, 0.9 % of the upper layer's flux, which also fed the collapse of two-layer events). */
static Cx SMax(Cx a, Cx b, PetscReal d) { return 0.5 * (a + b + csqrt((a - b) * (a - b) + d * d)); }
static Cx SMin(Cx a, Cx b, PetscReal d)
{
  Cx w = d * 4 * a * b / ((a + b) * (a + b) + 1e-300); /* d where a = b, falling to 0 as either thickness does */
  return 0.5 * (a + b + w - csqrt((a - b) * (a - b) + w * w));
}

/* Composite Froude number G^2 = qx^2/(g' hx^3) + qo^2/(g' (D - hx)^3) of two layers with normal fluxes
   qx (thickness hx) and qo (D - hx), and its derivative in hx. */
static PetscReal Froude2(PetscReal gp, PetscReal qx2, PetscReal qo2, PetscReal D, PetscReal hx, PetscReal *dG)
{
  PetscReal ho = D - hx;
  if (dG) *dG = (-3 * qx2 / (hx * hx * hx * hx) + 3 * qo2 / (ho * ho * ho * ho)) / gp;
  return (qx2 / (hx * hx * hx) + qo2 / (ho * ho * ho)) / gp;
}

/* Critical thickness of an exiting layer (Armi & Farmer 1986, J. Fluid Mech. 164): the thickness hx
   of the layer with flux qx at which the composite Froude number of the two layers (the other with
   flux qo, total thickness D) is 1, on the branch that is the single-layer critical depth
   (qx^2/g')^(1/3) when qo = 0 (the exiting layer thin). G^2 falls from infinity at hx = 0 to its
   least value Gm at hx* = D s/(1 + s), s = (qx^2/qo^2)^(1/4); where Gm exceeds 1 the two layers are
   supercritical at every interface height and hx* (the least supercritical) is the thickness. The
   root is bracketed and bisected in real arithmetic; one Newton step in complex arithmetic then
   carries the derivatives (the implicit function's, exact at the real root).
   Where Gm nears 1 (both layers near critical: a maximal exchange at the exit) the root's distance
   d = hx* - hx grows as sqrt(1 - Gm), whose slope is unbounded, and is 0 beyond: Newton then stalls
   there (an event on the straight test strait, README "Two-layer events"). So d^2, continued past
   Gm = 1 by its quadratic estimate 2 (1 - Gm) / G''(hx*) (which it meets with a continuous slope), is
   taken through a smooth maximum with 0 of width (c hx*)^2, c = CRITICAL_SMOOTHING: the thickness is
   hx* - sqrt(that), the exact root where d >> c hx* and hx* (1 - c/sqrt(2)) at Gm = 1 (a width of hmin
   instead made a thin exit's thickness negative where hx* < hmin, and the lock exchange's march stalled). */
#define CRITICAL_SMOOTHING 0.05
static Cx CriticalThickness(PetscReal gp, PetscReal hmin, Cx qx, Cx qo, Cx D)
{
  PetscReal qx2 = creal(qx * qx), qo2 = creal(qo * qo), Dr = creal(D), lo, hi, dG;
  Cx        s, hstar, ho, Gm, d2;

  if (qx2 <= 0) return 0;
  if (qo2 > 0) {
    s     = cpow(qx * qx / (qo * qo), 0.25);
    hstar = D * s / (1 + s);
  } else hstar = D;
  hi = PetscMin(creal(hstar), Dr - 1e-6 * hmin);
  ho = D - hstar;
  Gm = qo2 > 0 ? (qx * qx / (hstar * hstar * hstar) + qo * qo / (ho * ho * ho)) / gp : 0;
  if (qo2 > 0 && !PetscIsNormalReal(creal(Gm))) return hstar; /* g' = 0: no critical state, the layers' minimum */
  if (qo2 > 0 && creal(Gm) >= 1) {
    Cx G2 = 12 * (qx * qx / cpow(hstar, 5) + qo * qo / cpow(ho, 5)) / gp; /* G''(hx*) */
    d2    = 2 * (1 - Gm) / G2;
  } else {
    lo = 0;
    for (PetscInt k = 0; k < 100 && hi - lo > 1e-13 * Dr; k++) { /* G^2 - 1 > 0 at lo, <= 0 at hi */
      PetscReal mid = 0.5 * (lo + hi);
      if (Froude2(gp, qx2, qo2, Dr, mid, NULL) > 1) lo = mid;
      else hi = mid;
    }
    {
      PetscReal hr  = 0.5 * (lo + hi);
      Cx        hor = D - hr, Gc = (qx * qx / (hr * hr * hr) + qo * qo / (hor * hor * hor)) / gp, root;
      (void)Froude2(gp, qx2, qo2, Dr, hr, &dG); /* its derivative at the root */
      root = hr - (Gc - 1) / dG;
      if (qo2 <= 0) return root; /* one layer moving: no minimum to approach */
      d2 = (hstar - root) * (hstar - root);
    }
  }
  {
    Cx e2 = CRITICAL_SMOOTHING * CRITICAL_SMOOTHING * hstar * hstar; /* the width, relative to hx*: a thin exit's root stays near its own */
    return hstar - csqrt(0.5 * (d2 + csqrt(d2 * d2 + e2 * e2)));
  }
}

/* Open-end terms at a boundary point with outward normal n: fb[2L + c] = -(the layer's pressure excess
   over the basin's, averaged over the layer's depth, + the inflow head) n_c, tested with phi;
   gb[L] = H_L u_L.n, tested with psi. The basin is at rest with level ebc and interface zbc; an
   inflowing layer has the total head of the basin (as assemble.c's InflowHead), an outflowing one the
   static pressure; the flux of an inflowing layer carries the basin's thickness of it (at most its own
   with control). hx: the exact solution's own head terms (manufactured solutions), else 0.
   control (the basins' conditions, not a manufactured solution's): exit control (Armi & Farmer 1986).
   An outflowing layer leaves with at least its critical thickness: where the basin holds less of it
   than that (a dense layer spilling into a basin without dense water at that depth, a light one into
   one without light water), the face's interface is held at the critical one instead of the basin's
   (through the lower layer's pressure, the only one the interface enters); otherwise the basin's
   interface holds. Where an upper layer leaves so over a lower one coming in, the lower layer's
   Bernoulli from the basin is held through the level the face is held at (the upper layer's pressure)
   instead of through its own head term.
   A basin whose water above its interface is denser than the upper layer (denser_top: rho_b > rho1, the
   Sea of Marmara's upper water, of Black Sea origin mixed with the lower) holds none of the upper layer's own
   water: an upper layer leaving into it leaves under exit control; zbc is then the basin's pressure-equivalent
   interface (EdgePoint2). */
static void BoundaryPhysics(SweSolver s, PetscReal h, const PetscReal n[2], PetscReal ebc, PetscReal zbc, PetscReal dlb, PetscBool denser_top,
                            const PetscReal hx[2], PetscBool adv_on, PetscBool control, const Cx w[6], Cx fb[4], Cx gb[2])
{
  const SweParams *p = &s->par;
  const PetscReal  r = DensityRatio(s), g = p->g, gp = (1 - r) * g;
  Cx zh = InterfaceC(p->h_min, w[5], h), H[2] = {ThicknessC(p->h_min, w[4] - zh), ThicknessC(p->h_min, w[5] + h)}, pr[2], un[2], sin_[2], zb = zbc,
     head[2];
  PetscReal Hbc[2] = {SweLayerThickness(p->h_min, ebc - zbc), SweLayerThickness(p->h_min, zbc + h)};
  Cx        Hq[2]  = {H[0], LowerMassC(p->h_min, w[5] + h)}; /* the thicknesses the layers' fluxes carry, the basin's below */
  PetscReal Hqb[2] = {Hbc[0], SweLowerMass(p->h_min, dlb)};  /* the basin's lower layer from its own depth (dlb), not clamped at the bed */

  for (PetscInt L = 0; L < 2; L++) {
    un[L]   = w[2 * L] * n[0] + w[2 * L + 1] * n[1];
    sin_[L] = 0.5 * (1 - ctanh(un[L] / SWE_INFLOW_EPS));
    head[L] = sin_[L];
  }
  Cx eb = ebc, on = 0;
  if (control) {
    for (PetscInt L = 0; L < 2; L++) {
      /* layer L outflowing (weight 1 - sin_[L]) leaves with he >= its critical thickness hc */
      PetscReal hb = L == 0 && denser_top ? 0 : Hbc[L]; /* the basin's water of the leaving layer's density */
      Cx        hc = CriticalThickness(gp, p->h_min, H[L] * un[L], H[1 - L] * un[1 - L], H[0] + H[1]), he = SMax(hb, hc, p->h_min);
      if (L == 0) on = (1 - sin_[0]) * sin_[1] * 0.5 * (1 + ctanh((hc - hb) / p->h_min)); /* a controlled upper exit over a lower inflow */
      zb += (1 - sin_[L]) * ((L == 0 ? ebc - he : he - h) - zbc);
    }
    /* an upper layer leaving under control over a lower one coming in: the lower layer's Bernoulli from the
       basin, r g eta + g' zeta + |u2|^2/2 = r g ebc + g' zbc, held at the critical interface zb through the
       level the face is held at (the upper layer's pressure), the interface through the lower layer's */
    eb += on * (gp * (zbc - zb) - (adv_on ? 0.5 * (w[2] * w[2] + w[3] * w[3]) : 0)) / (r * g);
    head[1] *= 1 - on;
  }
  /* the upper layer [zeta, eta] against the basin, whose water below zb is the lower layer's: mean over
     the layer of max(zb - z, 0), times g (rho2 - rho1)/rho1 */
  {
    Cx b = zb - zh, m;
    if (creal(b) <= 0) m = 0;
    else if (creal(b) < creal(H[0])) m = b * b / (2 * H[0]);
    else m = b - H[0] / 2;
    pr[0] = g * (w[4] - eb) - g * (1 / r - 1) * m;
  }
  /* the lower layer [-h, zeta]: mean over the layer of zeta - max(z, zb) (r g eta + (1 - r) g zeta against
     the basin's r g ebc + (1 - r) g zb where the basin's interface lies above the layer's; half the layer's
     thickness where it lies below the floor: the exit of a dense layer into light water) */
  {
    Cx a = zh - zb, m;
    if (creal(a) <= 0) m = a;
    else if (creal(a) < creal(H[1])) m = a - a * a / (2 * H[1]);
    else m = H[1] / 2;
    pr[1] = r * g * (w[4] - eb) + (1 - r) * g * m;
  }
  for (PetscInt L = 0; L < 2; L++) {
    if (adv_on) pr[L] += head[L] * 0.5 * (w[2 * L] * w[2 * L] + w[2 * L + 1] * w[2 * L + 1]) - hx[L];
    fb[2 * L]     = -pr[L] * n[0];
    fb[2 * L + 1] = -pr[L] * n[1];
    /* upwind thickness: an inflowing layer brings the basin's thickness of it (none of a layer the basin
       does not hold at this depth), an outflowing one its own */
    gb[L] = (sin_[L] * (control ? SMin(Hqb[L], Hq[L], p->h_min) : Hqb[L]) + (1 - sin_[L]) * Hq[L]) * un[L];
  }
}

/* Element geometry (SweTriangleGeometry) and unknowns. */
typedef struct {
  PetscInt  node[6];
  PetscReal xv[3][2], gl[3][2], A, hv[3], gh[2], Ue[N2], Ud[N2]; /* unknowns and their time derivatives (0 when steady) */
} Elem2;

static void SetUp2(SweSolver s, PetscInt t, const PetscScalar *X, const PetscScalar *Xd, Elem2 *E, PetscInt idx[N2])
{
  const PetscInt *v = &s->tri[3 * t];

  SweTriangleGeometry(s, t, E->node, E->xv, E->gl, &E->A, E->hv, E->gh);
  for (PetscInt a = 0; a < 6; a++)
    for (PetscInt L = 0; L < 2; L++)
      for (PetscInt c = 0; c < 2; c++) idx[4 * a + 2 * L + c] = SweDofVelLayer(s, E->node[a], L, c);
  for (PetscInt L = 0; L < 2; L++)
    for (PetscInt k = 0; k < 3; k++) idx[24 + 3 * L + k] = SweDofEtaLayer(s, v[k], L);
  for (PetscInt i = 0; i < N2; i++) {
    E->Ue[i] = X[idx[i]];
    E->Ud[i] = Xd ? Xd[idx[i]] : 0;
  }
}

/* Derivatives of a point function's no outputs with respect to the six point unknowns by complex steps. */
typedef void (*PointFn)(SweSolver, const void *, const Cx[6], Cx[]);
static void ComplexStep(SweSolver s, PointFn fn, const void *ctx, const Cx w[6], PetscInt no, PetscReal D[][6])
{
  Cx out[8], wp[6];

  for (PetscInt m = 0; m < 6; m++) {
    for (PetscInt k = 0; k < 6; k++) wp[k] = w[k];
    wp[m] += I * CSTEP;
    fn(s, ctx, wp, out);
    for (PetscInt k = 0; k < no; k++) D[k][m] = cimag(out[k]) / CSTEP;
  }
}

typedef struct {
  const Fixed *P;
  PetscBool    adv_on, lin;
} InteriorCtx;
static void InteriorFn(SweSolver s, const void *ctx, const Cx w[6], Cx out[])
{
  const InteriorCtx *c = (const InteriorCtx *)ctx;
  InteriorPhysics(s, c->P, w, c->adv_on, c->lin, out, out + 4);
}

typedef struct {
  PetscReal h, n[2], ebc, zbc, dlb, hx[2];
  PetscBool denser_top, adv_on, control;
} BoundaryCtx;
static void BoundaryFn(SweSolver s, const void *ctx, const Cx w[6], Cx out[])
{
  const BoundaryCtx *c = (const BoundaryCtx *)ctx;
  BoundaryPhysics(s, c->h, c->n, c->ebc, c->zbc, c->dlb, c->denser_top, c->hx, c->adv_on, c->control, w, out, out + 4);
}

static void Interior2(SweSolver s, const Elem2 *E, PetscReal Re[N2], PetscReal *Je)
{
  const SweParams *p  = &s->par;
  const PetscReal  nu = p->nu, sc = s->sc, r = DensityRatio(s), ce[2] = {p->g, r * p->g}, cz[2] = {0, (1 - r) * p->g};
  const PetscBool  adv_on = (PetscBool)(p->advection && !s->linearised);
  const PetscReal  shift  = s->transient ? s->shift : 0;

  for (PetscInt q = 0; q < BOGAZ_TRI_QUAD_NPOINTS; q++) {
    const PetscReal *l = BogazTriQuadPoints[q];
    const PetscReal  W = BogazTriQuadWeights[q] * E->A;
    PetscReal   phi[6], dphi[6][2], u[4] = {0, 0, 0, 0}, ud[4] = {0, 0, 0, 0}, eta = 0, zeta = 0, etad = 0, zetad = 0, D[8][6], dH[2][2], dM, kv, dkv;
    Fixed       P;
    Cx          w[6], f0[4], g1[4];
    InteriorCtx ctx;

    PetscMemzero(&P, sizeof(P));
    BogazP2Basis(l, E->gl, phi, dphi);
    for (PetscInt a = 0; a < 6; a++)
      for (PetscInt L = 0; L < 2; L++)
        for (PetscInt c = 0; c < 2; c++) {
          PetscReal U = E->Ue[4 * a + 2 * L + c];
          u[2 * L + c] += U * phi[a];
          ud[2 * L + c] += E->Ud[4 * a + 2 * L + c] * phi[a];
          P.du[L][c][0] += U * dphi[a][0];
          P.du[L][c][1] += U * dphi[a][1];
        }
    for (PetscInt j = 0; j < 3; j++) {
      eta += E->Ue[24 + j] * l[j];
      zeta += E->Ue[27 + j] * l[j];
      etad += E->Ud[24 + j] * l[j];
      zetad += E->Ud[27 + j] * l[j];
      P.h += E->hv[j] * l[j];
      for (PetscInt d = 0; d < 2; d++) {
        P.ge[d] += E->Ue[24 + j] * E->gl[j][d];
        P.gz[d] += E->Ue[27 + j] * E->gl[j][d];
      }
    }
    P.gh[0] = E->gh[0];
    P.gh[1] = E->gh[1];
    if (s->exact2) {
      Fixed     X = P;
      PetscReal x = l[0] * E->xv[0][0] + l[1] * E->xv[1][0] + l[2] * E->xv[2][0], y = l[0] * E->xv[0][1] + l[1] * E->xv[1][1] + l[2] * E->xv[2][1];
      ExactForcing(s, x, y, &X);
      for (PetscInt k = 0; k < 4; k++) P.Fm[k] = X.Fm[k];
      P.S[0] = X.S[0];
      P.S[1] = X.S[1];
    }
    for (PetscInt k = 0; k < 4; k++) w[k] = u[k];
    w[4] = eta;
    w[5] = zeta;
    InteriorPhysics(s, &P, w, adv_on, s->linearised, f0, g1);
    /* the layers' thicknesses in eta and zeta: H1 = S(eta - zeta'), H2 = S(zeta + h); the lower layer's mass M(zeta + h) */
    dH[1][0] = 0;
    dH[1][1] = ThicknessDeriv(p->h_min, zeta + P.h); /* d zeta' / d zeta */
    dH[0][0] = ThicknessDeriv(p->h_min, eta - (SweLayerThickness(p->h_min, zeta + P.h) - P.h));
    dH[0][1] = -dH[0][0] * dH[1][1];
    dM       = SweLowerMassDeriv(p->h_min, zeta + P.h);
    {
      /* the unknown zeta of a vanished lower layer, which its continuity no longer determines (dM/dzeta -> 0
         below the bed), set by a diffusion of the interface there: the flux -kappa sigma grad zeta in the lower
         layer's continuity (sigma: VanishedC). A flux, so the lower layer keeps its mass: zeta is carried on
         level from where the layer is thick, and nothing is added to the layer or taken from it. */
      Cx v = VanishedC(p->h_min, zeta + P.h + I * CSTEP); /* sigma and its derivative in zeta, by a complex step */
      kv   = p->vanished_diffusivity * creal(v);
      dkv  = p->vanished_diffusivity * cimag(v) / CSTEP;
    }
    for (PetscInt a = 0; a < 6; a++)
      for (PetscInt L = 0; L < 2; L++)
        for (PetscInt c = 0; c < 2; c++)
          Re[4 * a + 2 * L + c] +=
            W * (phi[a] * (ud[2 * L + c] + creal(f0[2 * L + c])) + nu * (dphi[a][0] * P.du[L][c][0] + dphi[a][1] * P.du[L][c][1]));
    for (PetscInt i = 0; i < 3; i++) {
      Re[24 + i] += W * sc * (E->gl[i][0] * creal(g1[0]) + E->gl[i][1] * creal(g1[1]) + l[i] * (dH[0][0] * etad + dH[0][1] * zetad - P.S[0]));
      Re[27 + i] +=
        W * sc * (E->gl[i][0] * (creal(g1[2]) + kv * P.gz[0]) + E->gl[i][1] * (creal(g1[3]) + kv * P.gz[1]) + l[i] * (dM * zetad - P.S[1]));
    }
    if (!Je) continue;
    ctx.P      = &P;
    ctx.adv_on = adv_on;
    ctx.lin    = s->linearised;
    ComplexStep(s, InteriorFn, &ctx, w, 8, D); /* D[k][m]: k < 4 momentum f0, k >= 4 fluxes g1 */
    for (PetscInt b = 0; b < 6; b++) {
      PetscReal ugb[2] = {adv_on ? u[0] * dphi[b][0] + u[1] * dphi[b][1] : 0, adv_on ? u[2] * dphi[b][0] + u[3] * dphi[b][1] : 0};
      for (PetscInt m = 0; m < 4; m++) { /* column: velocity component m of node b */
        PetscInt col = 4 * b + m;
        for (PetscInt a = 0; a < 6; a++) {
          PetscReal visc = nu * (dphi[a][0] * dphi[b][0] + dphi[a][1] * dphi[b][1]) + shift * phi[a] * phi[b];
          for (PetscInt k = 0; k < 4; k++)
            Je[(4 * a + k) * N2 + col] += W * (phi[a] * (D[k][m] * phi[b] + (k == m ? ugb[k / 2] : 0)) + (k == m ? visc : 0));
        }
        for (PetscInt L = 0; L < 2; L++)
          for (PetscInt i = 0; i < 3; i++)
            Je[(24 + 3 * L + i) * N2 + col] += W * sc * (E->gl[i][0] * D[4 + 2 * L][m] + E->gl[i][1] * D[4 + 2 * L + 1][m]) * phi[b];
      }
    }
    for (PetscInt j = 0; j < 3; j++) {
      for (PetscInt a = 0; a < 6; a++)
        for (PetscInt k = 0; k < 4; k++) {
          PetscInt L = k / 2, c = k % 2;
          Je[(4 * a + k) * N2 + 24 + j] += W * phi[a] * (D[k][4] * l[j] + ce[L] * E->gl[j][c]);
          Je[(4 * a + k) * N2 + 27 + j] += W * phi[a] * (D[k][5] * l[j] + cz[L] * dH[1][1] * E->gl[j][c]);
        }
      for (PetscInt L = 0; L < 2; L++)
        for (PetscInt i = 0; i < 3; i++) {
          Je[(24 + 3 * L + i) * N2 + 24 + j] +=
            W * sc * (E->gl[i][0] * D[4 + 2 * L][4] + E->gl[i][1] * D[4 + 2 * L + 1][4] + shift * l[i] * dH[L][0]) * l[j];
          Je[(24 + 3 * L + i) * N2 + 27 + j] +=
            W * sc * (E->gl[i][0] * D[4 + 2 * L][5] + E->gl[i][1] * D[4 + 2 * L + 1][5] + shift * l[i] * (L ? dM : dH[0][1])) * l[j];
        }
      for (PetscInt i = 0; i < 3; i++) /* the interface diffusion: kappa sigma grad zeta, sigma's change with zeta */
        Je[(27 + i) * N2 + 27 + j] +=
          W * sc * (kv * (E->gl[i][0] * E->gl[j][0] + E->gl[i][1] * E->gl[j][1]) + dkv * l[j] * (E->gl[i][0] * P.gz[0] + E->gl[i][1] * P.gz[1]));
    }
  }
}

/* Quadrature point q of the boundary edge opposite local vertex kk (tag): its weight W, barycentric
   coordinates l, P2 basis phi, point unknowns w and the open end's basin (ctx; a manufactured solution's
   exact fields and head terms where one is set, and its velocity gradients in gu unless NULL). */
static void EdgePoint2(SweSolver s, const Elem2 *E, PetscInt kk, PetscInt tag, PetscInt q, PetscReal len, BoundaryCtx *ctx, PetscReal *W,
                       PetscReal l[3], PetscReal phi[6], Cx w[6], PetscReal gu_exact[8])
{
  const SweParams *p    = &s->par;
  PetscReal        u[4] = {0, 0, 0, 0}, eta = 0, zeta = 0, h = 0, x, y;

  *W = BogazEdgeQuadWeights[q] * len;
  SweEdgeQuadPoint(E->xv, kk, q, l, &x, &y);
  BogazP2Basis(l, NULL, phi, NULL);
  for (PetscInt a = 0; a < 6; a++)
    for (PetscInt k = 0; k < 4; k++) u[k] += E->Ue[4 * a + k] * phi[a];
  for (PetscInt j = 0; j < 3; j++) {
    eta += E->Ue[24 + j] * l[j];
    zeta += E->Ue[27 + j] * l[j];
    h += E->hv[j] * l[j];
  }
  ctx->h     = h;
  ctx->hx[0] = ctx->hx[1] = 0;
  if (s->exact2) {
    PetscReal ue[4], gu[8], lap[4], e[2], ge[4];
    s->exact2(x, y, s->exact2_ctx, ue, gu, lap, e, ge);
    if (gu_exact)
      for (PetscInt k = 0; k < 8; k++) gu_exact[k] = gu[k];
    ctx->ebc        = e[0];
    ctx->zbc        = SweLayerThickness(p->h_min, e[1] + h) - h; /* the exact interface as the layers see it */
    ctx->dlb        = e[1] + h;
    ctx->denser_top = PETSC_FALSE;
    for (PetscInt L = 0; L < 2; L++) {
      PetscReal un = ue[2 * L] * ctx->n[0] + ue[2 * L + 1] * ctx->n[1];
      ctx->hx[L]   = ctx->adv_on ? 0.5 * (1 - PetscTanhReal(un / SWE_INFLOW_EPS)) * 0.5 * (ue[2 * L] * ue[2 * L] + ue[2 * L + 1] * ue[2 * L + 1]) : 0;
    }
  } else {
    /* the basin's interface, within its water column at this point: at the bottom where the basin's
       interface lies deeper (the basin holds upper water only down there), at the level where higher */
    PetscReal depth = tag == BOGAZ_BC_OPEN_NORTH ? p->interface_depth_north : p->interface_depth_south;
    ctx->ebc        = tag == BOGAZ_BC_OPEN_NORTH ? s->eta_north : s->eta_south;
    PetscReal rb    = SweParamsBasinUpperDensity(p, (PetscBool)(tag == BOGAZ_BC_OPEN_NORTH));
    ctx->zbc        = PetscMin(PetscMax(-depth, -h), ctx->ebc);
    ctx->dlb        = PetscMin(h - depth, ctx->ebc + h); /* the basin's lower layer, negative below the bed: its mass is then ~0 */
    ctx->denser_top = (PetscBool)(rb > p->rho);
    /* upper water of density rho_b over the interface: below it the basin's pressure is a two-density basin's
       whose interface lies higher, by (rho_b - rho1)/(rho2 - rho1) of the upper water's depth. So is the
       lower layer's head an inflow carries, and so are the conditions of a controlled exit (that head and
       the critical thickness); an uncontrolled face's upper layer sees rho1 above that level instead of
       rho_b (the orkoz's inflow from the Marmara, which enters as upper-layer water in any case) */
    if (p->rho_lower > p->rho) ctx->zbc += (rb - p->rho) / (p->rho_lower - p->rho) * (ctx->ebc - ctx->zbc);
  }
  for (PetscInt k = 0; k < 4; k++) w[k] = u[k];
  w[4] = eta;
  w[5] = zeta;
}

static void EdgeSetUp2(SweSolver s, const Elem2 *E, PetscInt kk, BoundaryCtx *ctx, PetscReal *len)
{
  SweEdgeNormal(E->xv, kk, ctx->n, len);
  ctx->adv_on  = (PetscBool)(s->par.advection && !s->linearised);
  ctx->control = (PetscBool)!s->exact2;
}

/* The boundary edge opposite local vertex kk with tag: on open ends the basins' pressure, head and the
   layers' outflow; on every edge the exact solution's viscous stress (manufactured solutions). */
static void Boundary2(SweSolver s, const Elem2 *E, PetscInt kk, PetscInt tag, PetscReal Re[N2], PetscReal *Je)
{
  const PetscReal nu = s->par.nu, sc = s->sc;
  PetscReal       len;
  BoundaryCtx     ctx;

  EdgeSetUp2(s, E, kk, &ctx, &len);
  for (PetscInt q = 0; q < BOGAZ_EDGE_QUAD_NPOINTS; q++) {
    PetscReal l[3], phi[6], W, D[6][6], gu[8];
    Cx        w[6], fb[4], gb[2];
    EdgePoint2(s, E, kk, tag, q, len, &ctx, &W, l, phi, w, gu);
    if (s->exact2) {
      for (PetscInt a = 0; a < 6; a++)
        for (PetscInt k = 0; k < 4; k++) {
          PetscInt L = k / 2, c = k % 2;
          Re[4 * a + k] -= W * nu * (gu[4 * L + 2 * c] * ctx.n[0] + gu[4 * L + 2 * c + 1] * ctx.n[1]) * phi[a];
        }
    }
    if (tag == BOGAZ_BC_WALL) continue;
    BoundaryPhysics(s, ctx.h, ctx.n, ctx.ebc, ctx.zbc, ctx.dlb, ctx.denser_top, ctx.hx, ctx.adv_on, ctx.control, w, fb, gb);
    for (PetscInt a = 0; a < 6; a++)
      for (PetscInt k = 0; k < 4; k++) Re[4 * a + k] += W * creal(fb[k]) * phi[a];
    for (PetscInt L = 0; L < 2; L++)
      for (PetscInt j = 0; j < 3; j++) Re[24 + 3 * L + j] += W * sc * l[j] * creal(gb[L]);
    if (!Je) continue;
    ComplexStep(s, BoundaryFn, &ctx, w, 6, D);
    for (PetscInt b = 0; b < 6; b++)
      for (PetscInt m = 0; m < 4; m++) {
        PetscInt col = 4 * b + m;
        for (PetscInt a = 0; a < 6; a++)
          for (PetscInt k = 0; k < 4; k++) Je[(4 * a + k) * N2 + col] += W * phi[a] * D[k][m] * phi[b];
        for (PetscInt L = 0; L < 2; L++)
          for (PetscInt i = 0; i < 3; i++) Je[(24 + 3 * L + i) * N2 + col] += W * sc * l[i] * D[4 + L][m] * phi[b];
      }
    for (PetscInt j = 0; j < 3; j++)
      for (PetscInt m = 4; m < 6; m++) {
        PetscInt col = 24 + 3 * (m - 4) + j;
        for (PetscInt a = 0; a < 6; a++)
          for (PetscInt k = 0; k < 4; k++) Je[(4 * a + k) * N2 + col] += W * phi[a] * D[k][m] * l[j];
        for (PetscInt L = 0; L < 2; L++)
          for (PetscInt i = 0; i < 3; i++) Je[(24 + 3 * L + i) * N2 + col] += W * sc * l[i] * D[4 + L][m] * l[j];
      }
  }
}

void SweEdgeFluxTwoLayer_Private(SweSolver s, PetscInt t, PetscInt kk, const PetscScalar *X, PetscReal q[2])
{
  Elem2       E;
  PetscInt    idx[N2];
  PetscReal   len;
  BoundaryCtx ctx;

  SetUp2(s, t, X, NULL, &E, idx);
  EdgeSetUp2(s, &E, kk, &ctx, &len);
  q[0] = q[1] = 0;
  for (PetscInt qp = 0; qp < BOGAZ_EDGE_QUAD_NPOINTS; qp++) {
    PetscReal l[3], phi[6], W;
    Cx        w[6], fb[4], gb[2];
    EdgePoint2(s, &E, kk, s->ttag[3 * t + kk], qp, len, &ctx, &W, l, phi, w, NULL);
    BoundaryPhysics(s, ctx.h, ctx.n, ctx.ebc, ctx.zbc, ctx.dlb, ctx.denser_top, ctx.hx, ctx.adv_on, ctx.control, w, fb, gb);
    for (PetscInt L = 0; L < 2; L++) q[L] += W * creal(gb[L]);
  }
}

/* Wall nodes of both layers: the u-row holds the tangential momentum equation, the v-row the
   constraint (added globally, SweAssemble_Private). */
static void WallRows2(SweSolver s, const Elem2 *E, PetscReal Re[N2], PetscReal *Je)
{
  for (PetscInt a = 0; a < 6; a++) {
    PetscInt ct = s->ctype[E->node[a]];
    if (ct == SWE_FREE) continue;
    for (PetscInt L = 0; L < 2; L++) {
      PetscInt ru = 4 * a + 2 * L, rv = ru + 1;
      if (ct == SWE_SLIP) {
        PetscReal tx = -s->nrm[2 * E->node[a] + 1], ty = s->nrm[2 * E->node[a]];
        Re[ru] = tx * Re[ru] + ty * Re[rv];
        if (Je)
          for (PetscInt j = 0; j < N2; j++) Je[ru * N2 + j] = tx * Je[ru * N2 + j] + ty * Je[rv * N2 + j];
      } else {
        Re[ru] = 0;
        if (Je) PetscArrayzero(&Je[ru * N2], N2);
      }
      Re[rv] = 0;
      if (Je) PetscArrayzero(&Je[rv * N2], N2);
    }
  }
}

void SweElementTwoLayer_Private(SweSolver s, PetscInt t, const PetscScalar *X, const PetscScalar *Xd, PetscInt idx[], PetscReal Re[], PetscReal *Je)
{
  Elem2 E;

  SetUp2(s, t, X, Xd, &E, idx);
  for (PetscInt i = 0; i < N2; i++) Re[i] = 0;
  if (Je) PetscArrayzero(Je, N2 * N2);
  Interior2(s, &E, Re, Je);
  for (PetscInt kk = 0; kk < 3; kk++)
    if (s->nbr[3 * t + kk] < 0) Boundary2(s, &E, kk, s->ttag[3 * t + kk], Re, Je);
  WallRows2(s, &E, Re, Je);
}

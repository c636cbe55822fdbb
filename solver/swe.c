/* SPDX-License-Identifier: GPL-3.0-or-later */
/* SweSolver: parameters, registries (friction laws, water columns), P2-P1 set-up and steady Newton solves. */
#include "solver_impl.h"
#include "bogaz_support.h"

#include <string.h>

/* Two layers from rest, the continuation in h_min (SolveTwoLayerFromRest): each stage divides h_min by the ratio
   (on the straight test strait, 200 m, delta eta 0.1 m: 41 steps with sqrt 2, 45 with 2); a stage whose h_min is
   within the slack of the model's is left to the last stage; a first stage that takes more steps than the limit
   has failed, and so has a later one, the last included, that takes more than the first did (on the Bosphorus at
   80 m the first takes 21-44 steps, the others 3-9; at delta eta 0.77 m the last stalled at 3e-4 of its residual
   at rest for 100 steps; at 0.3 m the first, held to 1e-4 instead of -swe_ptc_stage_rtol's 1e-3, stalled at
   3e-4 and had taken 825 steps when stopped) */
#define PTC_STAGE_RATIO     PETSC_SQRT2
#define PTC_STAGE_SLACK     1.05
#define PTC_STAGE_MAX_STEPS 100

static PetscFunctionList SweFrictionList = NULL, SweColumnList = NULL;

/* The layers that move in a column: two in the two-layer column (named as the scenario files name it), one
   in every other. */
static PetscInt  ColumnLayers(const char *column) { return strcmp(column, BOGAZ_SCENARIO_TWO_LAYER) ? 1 : 2; }
static PetscBool SweRegistered = PETSC_FALSE;

static PetscErrorCode SetUpP2P1(SweSolver s);

/* ------------------------------------------------------------ friction laws: stress/(rho H) = k u */

static void FrictionQuadratic(const SweParams *p, PetscReal s, PetscReal H, PetscReal *k, PetscReal *dks, PetscReal *dkH)
{
  *k   = p->cf * s / H;
  *dks = p->cf / H;
  *dkH = -*k / H;
}
/* Manning: c_f = g n^2 / H^(1/3) */
static void FrictionManning(const SweParams *p, PetscReal s, PetscReal H, PetscReal *k, PetscReal *dks, PetscReal *dkH)
{
  PetscReal c = p->g * p->manning_n * p->manning_n / PetscPowReal(H, 4.0 / 3.0);
  *k          = c * s;
  *dks        = c;
  *dkH        = -4.0 / 3.0 * *k / H;
}
static void FrictionLinear(const SweParams *p, PetscReal s, PetscReal H, PetscReal *k, PetscReal *dks, PetscReal *dkH)
{
  (void)s;
  *k   = p->linear_drag / H;
  *dks = 0;
  *dkH = -*k / H;
}
static void FrictionNone(const SweParams *p, PetscReal s, PetscReal H, PetscReal *k, PetscReal *dks, PetscReal *dkH)
{
  (void)p;
  (void)s;
  (void)H;
  *k = *dks = *dkH = 0;
}

/* ------------------------------------------------------------ water columns */

static void Clip(const SweParams *p, PetscReal *H, PetscReal *dHe, PetscReal *dHh)
{
  if (*H < p->h_min) {
    *H   = p->h_min;
    *dHe = *dHh = 0;
  }
}
static void ColumnFull(const SweParams *p, PetscReal h, PetscReal eta, PetscReal *H, PetscReal *dHe, PetscReal *dHh)
{
  *H   = h + eta;
  *dHe = 1;
  *dHh = 1;
  Clip(p, H, dHe, dHh);
}
static void ColumnStill(const SweParams *p, PetscReal h, PetscReal eta, PetscReal *H, PetscReal *dHe, PetscReal *dHh)
{
  (void)eta;
  *H   = h;
  *dHe = 0;
  *dHh = 1;
  Clip(p, H, dHe, dHh);
}
/* 1.5-layer reduction: only the upper layer (thickness h1, or the whole column where shallower) moves;
   the friction is then the stress at the base of that layer. */
static void ColumnUpper(const SweParams *p, PetscReal h, PetscReal eta, PetscReal *H, PetscReal *dHe, PetscReal *dHh)
{
  *H   = PetscMin(h, p->upper_thickness) + eta;
  *dHe = 1;
  *dHh = h < p->upper_thickness ? 1 : 0;
  Clip(p, H, dHe, dHh);
}

/* Two-layer column: the registry's H is the whole column h + eta (row scales); the layers' thicknesses
   are the kernels' (assemble_two.c, SweLayerThickness). */
static void ColumnTwoLayer(const SweParams *p, PetscReal h, PetscReal eta, PetscReal *H, PetscReal *dHe, PetscReal *dHh)
{
  ColumnFull(p, h, eta, H, dHe, dHh);
}

PetscErrorCode SweRegisterAll_Private(void)
{
  PetscFunctionBegin;
  if (SweRegistered) PetscFunctionReturn(0);
  SweRegistered = PETSC_TRUE;
  PetscCall(PetscFunctionListAdd(&SweFrictionList, "quadratic", FrictionQuadratic));
  PetscCall(PetscFunctionListAdd(&SweFrictionList, "manning", FrictionManning));
  PetscCall(PetscFunctionListAdd(&SweFrictionList, "linear", FrictionLinear));
  PetscCall(PetscFunctionListAdd(&SweFrictionList, "none", FrictionNone));
  PetscCall(PetscFunctionListAdd(&SweColumnList, "full", ColumnFull));
  PetscCall(PetscFunctionListAdd(&SweColumnList, "still", ColumnStill));
  PetscCall(PetscFunctionListAdd(&SweColumnList, "upper-layer", ColumnUpper));
  PetscCall(PetscFunctionListAdd(&SweColumnList, BOGAZ_SCENARIO_TWO_LAYER, ColumnTwoLayer));
  PetscFunctionReturn(0);
}

PetscErrorCode SweGetFriction_Private(const char name[], SweFrictionFn *fn)
{
  PetscFunctionBegin;
  PetscCall(PetscFunctionListFind(SweFrictionList, name, fn));
  PetscCheck(*fn, PETSC_COMM_SELF, PETSC_ERR_ARG_UNKNOWN_TYPE, "unknown friction law '%s' (quadratic, manning, linear, none)", name);
  PetscFunctionReturn(0);
}
PetscErrorCode SweGetColumn_Private(const char name[], SweColumnFn *fn)
{
  PetscFunctionBegin;
  PetscCall(PetscFunctionListFind(SweColumnList, name, fn));
  PetscCheck(*fn, PETSC_COMM_SELF, PETSC_ERR_ARG_UNKNOWN_TYPE, "unknown water column '%s' (full, still, upper-layer, two-layer)", name);
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------ parameters */

PetscErrorCode SweParamsDefault(SweParams *p)
{
  PetscFunctionBegin;
  PetscCall(PetscMemzero(p, sizeof(*p)));
  p->g               = BOGAZ_STANDARD_GRAVITY;
  p->rho             = 1012; /* Black Sea surface water, S ~ 18 */
  p->nu              = 10;   /* eddy viscosity keeping the 40 m mesh Peclet number U h/(2 nu) ~ 2 */
  p->cf              = 2.5e-3;
  p->manning_n       = 0.025;
  p->linear_drag     = 1e-3;
  p->coriolis        = PETSC_TRUE;
  p->f               = 2 * BOGAZ_EARTH_ROTATION * PetscSinReal(41.1 * PETSC_PI / 180); /* 41.1 N, unless set from the strait */
  p->upper_thickness = 15;
  p->h_min           = 0.5;
  p->rho_air         = 1.225;
  p->wind_cd         = 1.3e-3;
  p->u_ref           = 1.0;
  p->advection       = PETSC_TRUE;
  /* two-layer column: see FORMAT.md "Two-layer column" for the grounds */
  p->rho_lower             = 1028; /* Marmara lower layer, of Mediterranean origin (sigma ~ 28) */
  p->interface_cf          = 5e-4;
  p->interface_drag        = 0;
  p->interface_depth_north = 100;  /* Black Sea: the halocline lies below the Bosphorus's northern exit */
  p->interface_depth_south = 25;   /* Sea of Marmara: the pycnocline at ~25 m (FORMAT.md: source) */
  p->rho_basin_north       = 0;    /* the upper layer's own water (the Black Sea's surface water) */
  p->rho_basin_south       = 0;    /* the upper layer's own: README "The exits are not controlled" for the Marmara's 1016 */
  p->shear_cf              = 5e-3; /* FORMAT.md: the strait's march from rest needs both (assumptions, not calibrated) */
  p->vanished_rate         = 1;
  p->vanished_diffusivity  = 1; /* FORMAT.md: small enough for the lock exchange's dense front; 10 m^2/s diverged there */
  PetscCall(PetscStrncpy(p->friction, "quadratic", sizeof(p->friction)));
  PetscCall(PetscStrncpy(p->column, "upper-layer", sizeof(p->column)));
  PetscCall(PetscStrncpy(p->level_datum, "south", sizeof(p->level_datum)));
  PetscFunctionReturn(0);
}

PetscReal SweParamsBasinUpperDensity(const SweParams *p, PetscBool north)
{
  PetscReal r = north ? p->rho_basin_north : p->rho_basin_south;
  return r > 0 ? r : p->rho;
}

/* ------------------------------------------------------------ lifecycle */

PetscErrorCode SweSolverCreate(MPI_Comm comm, BogazMesh mesh, SweSolver *s)
{
  SweSolver S;

  PetscFunctionBegin;
  PetscCall(SweRegisterAll_Private());
  PetscCall(PetscNew(&S));
  S->comm = comm;
  S->mesh = mesh;
  PetscCallMPI(MPI_Comm_rank(comm, &S->rank));
  PetscCallMPI(MPI_Comm_size(comm, &S->size));
  PetscCall(SweParamsDefault(&S->par));
  S->rtol_ref = 1e-10;
  S->nl       = 1;
  S->ptc_dt0  = 10;
  /* s: on the Bosphorus at 80 m the sweep 0.1, 0.2, 0.3, 0.35 m, each from its neighbour's state, took 10, 20, 47 and 15
     steps with 1e4 s, 13, 33, 45 and 24 with 1e3 s (16 to 0.1 m with 1e2 s), against 87-117 each from rest with
     -swe_ptc_dt0, to the same states (4e-8 of each field's largest value) */
  S->ptc_dt0_warm  = 1e4;
  S->ptc_max_steps = 2000; /* the Bosphorus at 80 m takes 67-277 from rest in one stage (delta eta -0.2 to 0.77 m) */
  /* m/s: SER held the strait's step at 2 s for hundreds of steps; on the Bosphorus at 80 m, delta eta 0.35 m,
     0.1 took 318 steps, 0.3 117, 0.5 90, 1 75, 2 99 (the same state): a thin lower layer's velocity in the
     deep pockets sets the largest change, and a smaller target follows its sloshing */
  S->ptc_du = 1;
  /* m and relative residual: on the Bosphorus at 80 m, delta eta 0.35 m, the march from rest took 87 steps in one stage;
     in stages from 2 m, 36 (from 3 m with 1e-4, 49; each stage to the solve's own tolerance, 61; 1e-4 took 39 and
     at 0.3 m stalled in the first stage at a residual of 3e-4), to the same state */
  S->ptc_h_start    = 2;
  S->ptc_stage_rtol = 1e-3;
  PetscCall(PetscLogEventRegister("SweResidual", PETSC_OBJECT_CLASSID, &S->ev_res));
  PetscCall(PetscLogEventRegister("SweJacobian", PETSC_OBJECT_CLASSID, &S->ev_jac));
  *s = S;
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverDestroy(SweSolver *s)
{
  PetscFunctionBegin;
  if (!s || !*s) PetscFunctionReturn(0);
  PetscCall(PetscFree((*s)->ttag));
  PetscCall(PetscFree((*s)->endfrac));
  PetscCall(PetscFree2((*s)->ctype, (*s)->nrm));
  PetscCall(VecDestroy(&(*s)->U));
  PetscCall(VecDestroy(&(*s)->F));
  PetscCall(VecDestroy(&(*s)->Uall));
  PetscCall(VecDestroy(&(*s)->Udotall));
  PetscCall(VecScatterDestroy(&(*s)->toall));
  PetscCall(MatDestroy(&(*s)->J));
  PetscCall(PetscFree((*s)->jpos));
  PetscCall(SNESDestroy(&(*s)->snes));
  PetscCall(PetscFree(*s));
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverSetParams(SweSolver s, const SweParams *p)
{
  PetscFunctionBegin;
  PetscCheck(!s->setup, s->comm, PETSC_ERR_ORDER, "set parameters before SweSolverSetUp");
  s->par = *p;
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverGetParams(SweSolver s, const SweParams **p)
{
  PetscFunctionBegin;
  *p = &s->par;
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverSetMesh(SweSolver s, BogazMesh mesh)
{
  PetscFunctionBegin;
  PetscCheck(!s->setup, s->comm, PETSC_ERR_ORDER, "set the mesh before SweSolverSetUp");
  s->mesh = mesh;
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverSetViscosity(SweSolver s, PetscReal nu)
{
  PetscFunctionBegin;
  PetscCheck(!s->setup, s->comm, PETSC_ERR_ORDER, "set parameters before SweSolverSetUp");
  s->par.nu = nu;
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverSetFriction(SweSolver s, const char law[], PetscReal coefficient)
{
  SweFrictionFn fn;

  PetscFunctionBegin;
  PetscCheck(!s->setup, s->comm, PETSC_ERR_ORDER, "set parameters before SweSolverSetUp");
  PetscCall(SweGetFriction_Private(law, &fn));
  PetscCall(PetscStrncpy(s->par.friction, law, sizeof(s->par.friction)));
  if (coefficient == (PetscReal)PETSC_DEFAULT) PetscFunctionReturn(0);
  if (!strcmp(law, "quadratic")) s->par.cf = coefficient;
  else if (!strcmp(law, "manning")) s->par.manning_n = coefficient;
  else if (!strcmp(law, "linear")) s->par.linear_drag = coefficient;
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverSetColumn(SweSolver s, const char column[], PetscReal upper_thickness)
{
  SweColumnFn fn;

  PetscFunctionBegin;
  PetscCheck(!s->setup, s->comm, PETSC_ERR_ORDER, "set parameters before SweSolverSetUp");
  PetscCall(SweGetColumn_Private(column, &fn));
  PetscCall(PetscStrncpy(s->par.column, column, sizeof(s->par.column)));
  if (upper_thickness != (PetscReal)PETSC_DEFAULT) s->par.upper_thickness = upper_thickness;
  PetscFunctionReturn(0);
}

/* Wind stress of the wind set, by the bulk formula tau = rho_air C_d W^2, towards from + 180 deg;
   again at set-up, so that the parameters set after the wind (options) apply. */
static void WindStress(SweSolver s)
{
  PetscReal th = s->wind_from * PETSC_PI / 180, tau = s->par.rho_air * s->par.wind_cd * s->wind_speed * s->wind_speed;

  s->tau[0] = -tau * PetscSinReal(th);
  s->tau[1] = -tau * PetscCosReal(th);
}

static PetscErrorCode CheckParams(SweSolver s, const SweParams *p)
{
  PetscFunctionBegin;
#define CHECKPOS(v, name) \
  PetscCheck(PetscIsNormalReal(v) && (v) > 0, s->comm, PETSC_ERR_ARG_OUTOFRANGE, "%s must be a positive number, got %g", name, (double)(v))
#define CHECKNONNEG(v, name) \
  PetscCheck(!PetscIsInfOrNanReal(v) && (v) >= 0, s->comm, PETSC_ERR_ARG_OUTOFRANGE, "%s must be a non-negative number, got %g", name, (double)(v))
  CHECKPOS(p->g, "gravity g");
  CHECKPOS(p->rho, "water density");
  CHECKNONNEG(p->nu, "viscosity");
  CHECKNONNEG(p->cf, "drag coefficient");
  CHECKNONNEG(p->manning_n, "Manning n");
  CHECKNONNEG(p->linear_drag, "linear drag");
  CHECKPOS(p->upper_thickness, "upper-layer thickness");
  CHECKPOS(p->h_min, "minimum water column");
  CHECKNONNEG(p->rho_air, "air density");
  CHECKNONNEG(p->wind_cd, "wind drag coefficient");
  CHECKPOS(p->u_ref, "linearisation speed");
  PetscCheck(!PetscIsInfOrNanReal(p->f), s->comm, PETSC_ERR_ARG_OUTOFRANGE, "Coriolis f must be finite");
  if (ColumnLayers(p->column) == 2) {
    CHECKNONNEG(p->interface_cf, "interfacial drag coefficient");
    CHECKNONNEG(p->interface_drag, "linear interfacial drag");
    CHECKNONNEG(p->interface_depth_north, "interface depth at the open-north end");
    CHECKNONNEG(p->interface_depth_south, "interface depth at the open-south end");
    CHECKNONNEG(p->shear_cf, "interfacial drag beyond the hyperbolicity limit");
    PetscCheck(PetscIsNormalReal(p->rho_lower) && p->rho_lower >= p->rho, s->comm, PETSC_ERR_ARG_OUTOFRANGE,
               "lower-layer density %g kg/m^3 must be finite and at least the upper layer's %g kg/m^3", (double)p->rho_lower, (double)p->rho);
#define CHECKBASIN(v, end, opt)                                                                                                                  \
  PetscCheck((v) == 0 || ((v) >= p->rho && (v) <= p->rho_lower), s->comm, PETSC_ERR_ARG_OUTOFRANGE,                                              \
             "the %s basin's upper water (%s), %g kg/m^3, must lie between the layers' densities %g and %g kg/m^3 (or be 0: the upper layer's)", \
             end, opt, (double)(v), (double)p->rho, (double)p->rho_lower)
    CHECKBASIN(p->rho_basin_north, "open-north", "-swe_rho_basin_north");
    CHECKBASIN(p->rho_basin_south, "open-south", "-swe_rho_basin_south");
#undef CHECKBASIN
    CHECKNONNEG(p->vanished_rate, "vanished lower layer's velocity rate");
    CHECKPOS(p->vanished_diffusivity, "vanished lower layer's interface diffusivity");
    PetscCheck(p->rho_lower > p->rho || p->interface_drag > 0 || p->interface_cf > 0, s->comm, PETSC_ERR_ARG_OUTOFRANGE,
               "two layers of equal density %g kg/m^3 without interfacial drag leave the interface undetermined", (double)p->rho);
  }
#undef CHECKPOS
#undef CHECKNONNEG
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverSetFromOptions(SweSolver s)
{
  SweParams *p = &s->par;

  PetscFunctionBegin;
  PetscOptionsBegin(s->comm, NULL, "Shallow-water solver options", "SweSolver");
  PetscCall(PetscOptionsReal("-swe_g", "gravity (m/s^2)", "SweParams", p->g, &p->g, NULL));
  PetscCall(PetscOptionsReal("-swe_rho", "water density (kg/m^3)", "SweParams", p->rho, &p->rho, NULL));
  PetscCall(PetscOptionsReal("-swe_viscosity", "eddy viscosity (m^2/s)", "SweParams", p->nu, &p->nu, NULL));
  PetscCall(PetscOptionsFList("-swe_friction", "friction law", "SweParams", SweFrictionList, p->friction, p->friction, sizeof(p->friction), NULL));
  PetscCall(PetscOptionsReal("-swe_cf", "quadratic drag coefficient", "SweParams", p->cf, &p->cf, NULL));
  PetscCall(PetscOptionsReal("-swe_manning_n", "Manning n (s/m^(1/3))", "SweParams", p->manning_n, &p->manning_n, NULL));
  PetscCall(PetscOptionsReal("-swe_linear_drag", "linear drag velocity (m/s)", "SweParams", p->linear_drag, &p->linear_drag, NULL));
  PetscCall(PetscOptionsBool("-swe_coriolis", "include the Coriolis force", "SweParams", p->coriolis, &p->coriolis, NULL));
  PetscCall(PetscOptionsReal("-swe_coriolis_f", "Coriolis parameter (1/s)", "SweParams", p->f, &p->f, NULL));
  {
    PetscReal lat = PetscAsinReal(PetscMax(-1.0, PetscMin(1.0, p->f / (2 * BOGAZ_EARTH_ROTATION)))) * 180 / PETSC_PI;
    PetscBool set;
    PetscCall(PetscOptionsReal("-swe_latitude", "latitude of the Coriolis parameter f = 2 Omega sin(latitude) (deg)", "SweSolverSetLatitude", lat,
                               &lat, &set));
    if (set) PetscCall(SweSolverSetLatitude(s, lat));
  }
  {
    const char *const datums[] = {"south", "mean"};
    PetscInt          k        = strcmp(p->level_datum, "mean") ? 0 : 1;
    PetscCall(PetscOptionsEList("-swe_level_datum", "level held by a delta eta: the open-south end (south) or the mean of the two ends (mean)",
                                "SweSolverSetDeltaEta", datums, 2, datums[k], &k, NULL));
    PetscCall(PetscStrncpy(p->level_datum, datums[k], sizeof(p->level_datum)));
  }
  PetscCall(PetscOptionsFList("-swe_column", "water column: full, still, upper-layer, two-layer", "SweParams", SweColumnList, p->column, p->column,
                              sizeof(p->column), NULL));
  PetscCall(PetscOptionsReal("-swe_upper_thickness", "moving upper-layer thickness (m)", "SweParams", p->upper_thickness, &p->upper_thickness, NULL));
  PetscCall(PetscOptionsReal("-swe_h_min", "smallest water column (m)", "SweParams", p->h_min, &p->h_min, NULL));
  PetscCall(PetscOptionsReal("-swe_rho_lower", "two-layer: lower-layer density, the open-south basin's deep water (kg/m^3)", "SweParams",
                             p->rho_lower, &p->rho_lower, NULL));
  PetscCall(
    PetscOptionsReal("-swe_interface_cf", "two-layer: quadratic interfacial drag coefficient", "SweParams", p->interface_cf, &p->interface_cf, NULL));
  PetscCall(PetscOptionsReal("-swe_interface_drag", "two-layer: linear interfacial drag velocity (m/s)", "SweParams", p->interface_drag,
                             &p->interface_drag, NULL));
  PetscCall(PetscOptionsReal("-swe_interface_depth_north", "two-layer: interface depth in the open-north basin (m)", "SweParams",
                             p->interface_depth_north, &p->interface_depth_north, NULL));
  PetscCall(PetscOptionsReal("-swe_interface_depth_south", "two-layer: interface depth in the open-south basin (m)", "SweParams",
                             p->interface_depth_south, &p->interface_depth_south, NULL));
  PetscCall(PetscOptionsReal("-swe_rho_basin_north",
                             "two-layer: density of the open-north basin's water above its interface (kg/m^3; 0: the upper layer's)", "SweParams",
                             p->rho_basin_north, &p->rho_basin_north, NULL));
  PetscCall(PetscOptionsReal("-swe_rho_basin_south",
                             "two-layer: density of the open-south basin's water above its interface (kg/m^3; 0: the upper layer's)", "SweParams",
                             p->rho_basin_south, &p->rho_basin_south, NULL));
  PetscCall(PetscOptionsReal("-swe_shear_cf",
                             "two-layer: interfacial drag coefficient added where the layers' shear nears their hyperbolicity limit (0: none)",
                             "SweParams", p->shear_cf, &p->shear_cf, NULL));
  PetscCall(PetscOptionsReal("-swe_vanished_rate", "two-layer: rate drawing a vanished lower layer's velocity to rest (1/s; 0: none)", "SweParams",
                             p->vanished_rate, &p->vanished_rate, NULL));
  PetscCall(PetscOptionsReal("-swe_vanished_diffusivity", "two-layer: diffusivity of the interface where the lower layer vanishes (m^2/s, > 0)",
                             "SweParams", p->vanished_diffusivity, &p->vanished_diffusivity, NULL));
  PetscCall(PetscOptionsReal("-swe_rho_air", "air density (kg/m^3)", "SweParams", p->rho_air, &p->rho_air, NULL));
  PetscCall(PetscOptionsReal("-swe_wind_cd", "wind drag coefficient", "SweParams", p->wind_cd, &p->wind_cd, NULL));
  PetscCall(PetscOptionsReal("-swe_u_ref", "speed of the linearised start-up friction (m/s)", "SweParams", p->u_ref, &p->u_ref, NULL));
  PetscCall(PetscOptionsBool("-swe_advection", "include advection", "SweParams", p->advection, &p->advection, NULL));
  PetscCall(PetscOptionsReal("-swe_rtol", "Newton tolerance relative to the residual at rest", "SweSolver", s->rtol_ref, &s->rtol_ref, NULL));
  PetscCall(PetscOptionsReal("-swe_ptc_dt0", "two-layer: first pseudo-time step of a steady solve from rest (s)", "SweSolver", s->ptc_dt0,
                             &s->ptc_dt0, NULL));
  PetscCall(PetscOptionsReal("-swe_ptc_dt0_warm",
                             "two-layer: first pseudo-time step of a steady solve from the current state, e.g. a neighbour's (s)", "SweSolver",
                             s->ptc_dt0_warm, &s->ptc_dt0_warm, NULL));
  PetscCall(PetscOptionsInt("-swe_ptc_max_steps", "two-layer: most pseudo-time steps of the steady solve", "SweSolver", s->ptc_max_steps,
                            &s->ptc_max_steps, NULL));
  PetscCall(PetscOptionsReal("-swe_ptc_du",
                             "two-layer: velocity change per pseudo-time step that sets the next step (m/s; 0: switched evolution relaxation)",
                             "SweSolver", s->ptc_du, &s->ptc_du, NULL));
  PetscCall(PetscOptionsReal(
    "-swe_ptc_h_start", "two-layer: regularised thickness h_min of the first stage of a steady solve from rest (m; at most -swe_h_min: one stage)",
    "SweSolver", s->ptc_h_start, &s->ptc_h_start, NULL));
  PetscCall(PetscOptionsReal("-swe_ptc_stage_rtol", "two-layer: residual relative to the residual at rest that ends each stage but the last",
                             "SweSolver", s->ptc_stage_rtol, &s->ptc_stage_rtol, NULL));
  PetscOptionsEnd();
  PetscCheck(s->ptc_du >= 0 && PetscIsNormalReal(s->ptc_du + 1), s->comm, PETSC_ERR_ARG_OUTOFRANGE, "-swe_ptc_du %g is not a non-negative speed",
             (double)s->ptc_du);
  PetscCheck(s->ptc_dt0 > 0 && PetscIsNormalReal(s->ptc_dt0), s->comm, PETSC_ERR_ARG_OUTOFRANGE, "-swe_ptc_dt0 %g is not a positive time step",
             (double)s->ptc_dt0);
  PetscCheck(s->ptc_dt0_warm > 0 && PetscIsNormalReal(s->ptc_dt0_warm), s->comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-swe_ptc_dt0_warm %g is not a positive time step", (double)s->ptc_dt0_warm);
  PetscCheck(s->ptc_max_steps > 0, s->comm, PETSC_ERR_ARG_OUTOFRANGE, "-swe_ptc_max_steps %" PetscInt_FMT " is not positive", s->ptc_max_steps);
  PetscCheck(s->ptc_h_start >= 0 && PetscIsNormalReal(s->ptc_h_start + 1), s->comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-swe_ptc_h_start %g is not a non-negative thickness", (double)s->ptc_h_start);
  PetscCheck(s->ptc_stage_rtol > 0 && s->ptc_stage_rtol < 1, s->comm, PETSC_ERR_ARG_OUTOFRANGE, "-swe_ptc_stage_rtol %g is not in (0, 1)",
             (double)s->ptc_stage_rtol);
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverSetUp(SweSolver s)
{
  PetscFunctionBegin;
  if (s->setup) PetscFunctionReturn(0);
  PetscCheck(s->mesh, s->comm, PETSC_ERR_ORDER, "the solver has no mesh: SweSolverSetMesh() before SweSolverSetUp()");
  PetscCall(CheckParams(s, &s->par));
  PetscCall(SweGetFriction_Private(s->par.friction, &s->friction));
  PetscCall(SweGetColumn_Private(s->par.column, &s->column));
  s->nl = ColumnLayers(s->par.column);
  PetscCheck(s->nl == 1 || !s->exact, s->comm, PETSC_ERR_ARG_INCOMP, "the two-layer column takes SweSolverSetExactTwoLayer, not SweSolverSetExact");
  PetscCheck(s->nl == 2 || !s->exact2, s->comm, PETSC_ERR_ARG_INCOMP, "SweSolverSetExactTwoLayer needs the column two-layer, not '%s'",
             s->par.column);
  WindStress(s); /* with the final air density and drag coefficient */
  PetscCall(SetUpP2P1(s));
  s->setup = PETSC_TRUE;
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------ forcing */

PetscErrorCode SweSolverSetOpenElevation(SweSolver s, PetscReal eta_north, PetscReal eta_south)
{
  PetscFunctionBegin;
  PetscCheck(!PetscIsInfOrNanReal(eta_north) && !PetscIsInfOrNanReal(eta_south), s->comm, PETSC_ERR_ARG_OUTOFRANGE,
             "open-end elevations must be finite");
  s->eta_north = eta_north;
  s->eta_south = eta_south;
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverSetDeltaEta(SweSolver s, PetscReal delta_eta, PetscReal level)
{
  PetscFunctionBegin;
  if (!strcmp(s->par.level_datum, "mean")) PetscCall(SweSolverSetOpenElevation(s, level + 0.5 * delta_eta, level - 0.5 * delta_eta));
  else PetscCall(SweSolverSetOpenElevation(s, level + delta_eta, level));
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverSetLatitude(SweSolver s, PetscReal latitude_deg)
{
  PetscFunctionBegin;
  PetscCheck(!PetscIsInfOrNanReal(latitude_deg) && PetscAbsReal(latitude_deg) <= 90, s->comm, PETSC_ERR_ARG_OUTOFRANGE,
             "latitude %g deg is outside [-90, 90]", (double)latitude_deg);
  s->par.f = 2 * BOGAZ_EARTH_ROTATION * PetscSinReal(latitude_deg * PETSC_PI / 180);
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverSetLevelDatum(SweSolver s, const char datum[])
{
  PetscFunctionBegin;
  PetscCheck(datum && (!strcmp(datum, "south") || !strcmp(datum, "mean")), s->comm, PETSC_ERR_ARG_UNKNOWN_TYPE,
             "unknown level datum '%s' (south, mean)", datum ? datum : "(null)");
  PetscCall(PetscStrncpy(s->par.level_datum, datum, sizeof(s->par.level_datum)));
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverSetLowerDensity(SweSolver s, PetscReal rho_lower)
{
  SweParams q = s->par;

  PetscFunctionBegin;
  PetscCheck(ColumnLayers(s->par.column) == 2, s->comm, PETSC_ERR_ARG_WRONG,
             "the lower-layer density is a parameter of the two-layer column, not of the %s column", s->par.column);
  q.rho_lower = rho_lower;
  PetscCall(CheckParams(s, &q));
  s->par.rho_lower = rho_lower;
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverSetWind(SweSolver s, PetscReal speed, PetscReal from_deg)
{
  PetscFunctionBegin;
  PetscCheck(PetscIsNormalReal(speed) || speed == 0, s->comm, PETSC_ERR_ARG_OUTOFRANGE, "wind speed must be finite, got %g", (double)speed);
  PetscCheck(speed >= 0, s->comm, PETSC_ERR_ARG_OUTOFRANGE, "wind speed must be >= 0, got %g m/s", (double)speed);
  PetscCheck(!PetscIsInfOrNanReal(from_deg), s->comm, PETSC_ERR_ARG_OUTOFRANGE, "wind direction must be finite");
  s->wind_speed = speed;
  s->wind_from  = from_deg;
  WindStress(s);
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverGetWind(SweSolver s, PetscReal *speed, PetscReal *from_deg)
{
  PetscFunctionBegin;
  if (speed) *speed = s->wind_speed;
  if (from_deg) *from_deg = s->wind_from;
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverSetExact(SweSolver s, SweExactFn fn, void *ctx)
{
  PetscFunctionBegin;
  s->exact     = fn;
  s->exact_ctx = ctx;
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverSetExactTwoLayer(SweSolver s, SweExactTwoLayerFn fn, void *ctx)
{
  PetscFunctionBegin;
  s->exact2     = fn;
  s->exact2_ctx = ctx;
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------ P2-P1 set-up */

static PetscInt FindEdge(PetscInt ne, const PetscInt edge[], PetscInt a, PetscInt b)
{
  PetscInt lo = 0, hi = ne - 1, u = PetscMin(a, b), w = PetscMax(a, b);
  while (lo <= hi) {
    PetscInt mid = (lo + hi) / 2;
    if (edge[2 * mid] == u && edge[2 * mid + 1] == w) return mid;
    if (edge[2 * mid] < u || (edge[2 * mid] == u && edge[2 * mid + 1] < w)) lo = mid + 1;
    else hi = mid - 1;
  }
  return -1;
}

static PetscErrorCode SNESFunction_Swe(SNES snes, Vec X, Vec F, void *ctx)
{
  PetscFunctionBegin;
  (void)snes;
  PetscCall(SweAssemble_Private((SweSolver)ctx, X, NULL, F, NULL));
  PetscFunctionReturn(0);
}

static PetscErrorCode SNESJacobian_Swe(SNES snes, Vec X, Mat J, Mat P, void *ctx)
{
  SweSolver s = (SweSolver)ctx;

  PetscFunctionBegin;
  (void)snes;
  (void)J;
  PetscCall(SweAssemble_Private(s, X, NULL, NULL, P));
  s->nlu++;
  PetscFunctionReturn(0);
}

/* The mesh arrays the kernels use; the depth must be positive everywhere. */
static PetscErrorCode GetMeshArrays(SweSolver s)
{
  PetscFunctionBegin;
  PetscCall(BogazMeshGetSizes(s->mesh, &s->nv, &s->nt, &s->nb));
  PetscCall(BogazMeshGetNodes(s->mesh, &s->xy));
  PetscCall(BogazMeshGetTriangles(s->mesh, &s->tri));
  PetscCall(BogazMeshGetNeighbours(s->mesh, &s->nbr));
  PetscCall(BogazMeshGetBoundary(s->mesh, &s->bedge, &s->btag));
  PetscCall(BogazMeshGetEdges(s->mesh, &s->ne, &s->edge, &s->tedge));
  PetscCall(BogazMeshGetDepth(s->mesh, &s->depth));
  PetscCheck(s->depth, s->comm, PETSC_ERR_ARG_WRONGSTATE, "the mesh has no depth: set one (BogazMeshSetDepth) before solving");
  for (PetscInt i = 0; i < s->nv; i++)
    PetscCheck(s->depth[i] > 0, s->comm, PETSC_ERR_ARG_OUTOFRANGE, "depth %g m at node %" PetscInt_FMT " is not positive", (double)s->depth[i], i);
  s->np   = s->nv + s->ne;
  s->ndof = s->nl * (3 * s->nv + 2 * s->ne);
  PetscFunctionReturn(0);
}

/* Boundary tag of each triangle edge (ttag); the mesh needs an open boundary. */
static PetscErrorCode SetUpBoundaryTags(SweSolver s)
{
  PetscInt *etag, open = 0;

  PetscFunctionBegin;
  PetscCall(PetscCalloc1(s->ne, &etag));
  for (PetscInt b = 0; b < s->nb; b++) {
    PetscInt e = FindEdge(s->ne, s->edge, s->bedge[2 * b], s->bedge[2 * b + 1]);
    PetscCheck(e >= 0, s->comm, PETSC_ERR_PLIB, "boundary edge %" PetscInt_FMT " is not an edge of the mesh", b);
    etag[e] = s->btag[b];
  }
  PetscCall(PetscCalloc1(3 * s->nt, &s->ttag));
  for (PetscInt t = 0; t < s->nt; t++)
    for (PetscInt k = 0; k < 3; k++)
      if (s->nbr[3 * t + k] < 0) {
        s->ttag[3 * t + k] = etag[s->tedge[3 * t + k]];
        PetscCheck(s->ttag[3 * t + k] > 0, s->comm, PETSC_ERR_PLIB, "triangle %" PetscInt_FMT " has an untagged boundary edge", t);
        if (s->ttag[3 * t + k] != BOGAZ_BC_WALL) open++;
      }
  PetscCheck(open > 0, s->comm, PETSC_ERR_ARG_WRONG, "the mesh has no open boundary: the elevation would be undetermined");
  PetscCall(PetscFree(etag));
  PetscFunctionReturn(0);
}

/* Two layers: each vertex's fraction of the way from the open-south end to the open-north one, by its
   straight-line distances to the nearest vertex of each (0 throughout where the mesh has no open-north end,
   1 where it has no open-south one): where the start from rest puts the interface between the basins'.
   The open ends' vertices are gathered first (once per edge end, as many as the open edges' ends), so
   that each vertex scans those only, not the whole boundary. */
static PetscErrorCode SetUpEndFractions(SweSolver s)
{
  PetscInt *ends, n[2] = {0, 0};

  PetscFunctionBegin;
  PetscCall(PetscFree(s->endfrac));
  PetscCall(PetscMalloc1(s->nv, &s->endfrac));
  PetscCall(PetscMalloc1(4 * s->nb, &ends)); /* the open-south ends' vertices from the front, the open-north ones' from 2 nb */
  for (PetscInt b = 0; b < s->nb; b++) {
    PetscInt e = s->btag[b] == BOGAZ_BC_OPEN_SOUTH ? 0 : (s->btag[b] == BOGAZ_BC_OPEN_NORTH ? 1 : -1);
    if (e < 0) continue;
    for (PetscInt k = 0; k < 2; k++) ends[2 * s->nb * e + n[e]++] = s->bedge[2 * b + k];
  }
  for (PetscInt i = 0; i < s->nv; i++) {
    PetscReal d[2] = {PETSC_MAX_REAL, PETSC_MAX_REAL}; /* squared, to the open-south and the open-north end */
    for (PetscInt e = 0; e < 2; e++)
      for (PetscInt j = 0; j < n[e]; j++) {
        PetscInt a = ends[2 * s->nb * e + j];
        d[e]       = PetscMin(d[e], PetscSqr(s->xy[2 * a] - s->xy[2 * i]) + PetscSqr(s->xy[2 * a + 1] - s->xy[2 * i + 1]));
      }
    if (d[1] == PETSC_MAX_REAL) s->endfrac[i] = 0;
    else if (d[0] == PETSC_MAX_REAL) s->endfrac[i] = 1;
    else {
      PetscReal ds = PetscSqrtReal(d[0]), dn = PetscSqrtReal(d[1]);
      s->endfrac[i] = ds + dn > 0 ? ds / (ds + dn) : 0.5;
    }
  }
  PetscCall(PetscFree(ends));
  PetscFunctionReturn(0);
}

/* Wall constraints: edge midpoints take the edge normal; vertices the mean of their wall-edge normals,
   or no flow at all where two wall edges turn by more than BOGAZ_MESH_CORNER_DEG (60 degrees; or more than two meet):
   the corners a strait mesh's curved walls keep. */
static PetscErrorCode SetUpWallConstraints(SweSolver s)
{
  PetscInt       *vcount;
  PetscReal      *vn;
  const PetscReal cmin = PetscCosReal(BOGAZ_MESH_CORNER_DEG * PETSC_PI / 180); /* normals closer than this: a slip vertex */

  PetscFunctionBegin;
  PetscCall(PetscMalloc2(s->np, &s->ctype, 2 * s->np, &s->nrm));
  PetscCall(PetscCalloc2(s->nv, &vcount, 4 * s->nv, &vn));
  for (PetscInt pn = 0; pn < s->np; pn++) {
    s->ctype[pn]       = SWE_FREE;
    s->nrm[2 * pn]     = 0;
    s->nrm[2 * pn + 1] = 0;
  }
  for (PetscInt b = 0; b < s->nb; b++) {
    PetscInt  a = s->bedge[2 * b], c = s->bedge[2 * b + 1], e;
    PetscReal dx = s->xy[2 * c] - s->xy[2 * a], dy = s->xy[2 * c + 1] - s->xy[2 * a + 1], len = PetscSqrtReal(dx * dx + dy * dy),
              n[2] = {dy / len, -dx / len};
    if (s->btag[b] != BOGAZ_BC_WALL) continue;
    e                           = FindEdge(s->ne, s->edge, a, c);
    s->ctype[s->nv + e]         = SWE_SLIP;
    s->nrm[2 * (s->nv + e)]     = n[0];
    s->nrm[2 * (s->nv + e) + 1] = n[1];
    for (PetscInt vv = 0; vv < 2; vv++) {
      PetscInt i = vv ? c : a;
      if (vcount[i] < 2) {
        vn[4 * i + 2 * vcount[i]]     = n[0];
        vn[4 * i + 2 * vcount[i] + 1] = n[1];
      }
      vcount[i]++;
    }
  }
  for (PetscInt i = 0; i < s->nv; i++) {
    if (!vcount[i]) continue;
    if (vcount[i] == 1) {
      s->ctype[i]       = SWE_SLIP;
      s->nrm[2 * i]     = vn[4 * i];
      s->nrm[2 * i + 1] = vn[4 * i + 1];
    } else if (vcount[i] == 2 && vn[4 * i] * vn[4 * i + 2] + vn[4 * i + 1] * vn[4 * i + 3] > cmin) {
      PetscReal nx = vn[4 * i] + vn[4 * i + 2], ny = vn[4 * i + 1] + vn[4 * i + 3], l = PetscSqrtReal(nx * nx + ny * ny);
      s->ctype[i]       = SWE_SLIP;
      s->nrm[2 * i]     = nx / l;
      s->nrm[2 * i + 1] = ny / l;
    } else s->ctype[i] = SWE_FIXED;
  }
  PetscCall(PetscFree2(vcount, vn));
  PetscFunctionReturn(0);
}

/* Row scales: continuity by sqrt(g/H) (units of the momentum rows, m^3/s^2), constraints by nu. */
static void SetUpRowScales(SweSolver s)
{
  PetscReal Hm = 0, H, d1, d2;

  for (PetscInt i = 0; i < s->nv; i++) {
    s->column(&s->par, s->depth[i], 0, &H, &d1, &d2);
    Hm += H / s->nv;
  }
  s->sc   = PetscSqrtReal(s->par.g / Hm);
  s->scon = PetscMax(s->par.nu, 1.0);
}

/* Parallel layout: the state vectors (rows in PETSc's default split), the copy of the state on every
   rank the kernels read, and each rank's share of the triangles. */
static PetscErrorCode SetUpLayout(SweSolver s)
{
  PetscFunctionBegin;
  PetscCall(VecCreateMPI(s->comm, PETSC_DECIDE, s->ndof, &s->U));
  PetscCall(VecDuplicate(s->U, &s->F));
  PetscCall(VecGetOwnershipRange(s->U, &s->rstart, &s->rend));
  PetscCall(VecScatterCreateToAll(s->U, &s->toall, &s->Uall));
  PetscCall(VecDuplicate(s->Uall, &s->Udotall));
  s->tstart = (PetscInt)((s->nt * (PetscInt64)s->rank) / s->size);
  s->tend   = (PetscInt)((s->nt * (PetscInt64)(s->rank + 1)) / s->size);
  PetscFunctionReturn(0);
}

/* The Jacobian preallocated from the triangle patches of every P2 node, its pattern fixed once. */
static PetscErrorCode SetUpJacobian(SweSolver s)
{
  PetscInt *dnnz, *onnz, *vts, *vt, *stamp, nloc = s->rend - s->rstart;

  PetscFunctionBegin;
  PetscCall(PetscCalloc2(nloc, &dnnz, nloc, &onnz));
  PetscCall(PetscCalloc3(s->nv + 1, &vts, 3 * s->nt, &vt, s->np, &stamp));
  for (PetscInt t = 0; t < s->nt; t++)
    for (PetscInt k = 0; k < 3; k++) vts[s->tri[3 * t + k] + 1]++;
  for (PetscInt i = 0; i < s->nv; i++) vts[i + 1] += vts[i];
  {
    PetscInt *fill;
    PetscCall(PetscCalloc1(s->nv, &fill));
    for (PetscInt t = 0; t < s->nt; t++)
      for (PetscInt k = 0; k < 3; k++) {
        PetscInt i             = s->tri[3 * t + k];
        vt[vts[i] + fill[i]++] = t;
      }
    PetscCall(PetscFree(fill));
  }
  for (PetscInt pn = 0; pn < s->np; pn++) stamp[pn] = -1;
  for (PetscInt pn = 0; pn < s->np; pn++) {
    /* the node's rows are contiguous: (u, v, eta) per layer at a vertex, (u, v) per layer at an edge */
    PetscInt nd = 0, no = 0, row0, nrow, a = pn < s->nv ? pn : s->edge[2 * (pn - s->nv)], b = pn < s->nv ? -1 : s->edge[2 * (pn - s->nv) + 1];
    nrow = s->nl * (pn < s->nv ? 3 : 2);
    row0 = SweDofVel(s, pn, 0);
    if (row0 + nrow - 1 < s->rstart || row0 >= s->rend) continue;
    for (PetscInt j = vts[a]; j < vts[a + 1]; j++) {
      PetscInt t = vt[j], *v = (PetscInt *)&s->tri[3 * t];
      if (b >= 0 && v[0] != b && v[1] != b && v[2] != b) continue;
      for (PetscInt q = 0; q < 6; q++) {
        PetscInt qn = q < 3 ? v[q] : s->nv + s->tedge[3 * t + q - 3], nc = s->nl * (qn < s->nv ? 3 : 2);
        if (stamp[qn] == pn) continue;
        stamp[qn] = pn;
        for (PetscInt c = 0; c < nc; c++) {
          PetscInt col = SweDofVel(s, qn, 0) + c;
          if (col >= s->rstart && col < s->rend) nd++;
          else no++;
        }
      }
    }
    for (PetscInt r = row0; r < row0 + nrow; r++)
      if (r >= s->rstart && r < s->rend) {
        dnnz[r - s->rstart] = nd;
        onnz[r - s->rstart] = no;
      }
  }
  PetscCall(PetscFree3(vts, vt, stamp));
  PetscCall(MatCreateAIJ(s->comm, nloc, nloc, s->ndof, s->ndof, 0, dnnz, 0, onnz, &s->J));
  PetscCall(MatSetOption(s->J, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));
  PetscCall(PetscFree2(dnnz, onnz));
  /* fix the pattern once, with explicit zeros where a row has no coupling, so every later factorisation
     reuses the symbolic analysis */
  PetscCall(SweAssemble_Private(s, s->U, NULL, NULL, s->J));
  PetscCall(SweJacobianPositions_Private(s));
  {
    MatInfo info;
    PetscCall(MatGetInfo(s->J, MAT_GLOBAL_SUM, &info));
    s->nnz = (PetscInt)info.nz_used;
  }
  PetscFunctionReturn(0);
}

/* The direct solver of every Newton step, on one rank and on many: MUMPS with its own choice of ordering
   (PORD here: this MUMPS has no METIS). On one rank it replaced UMFPACK: measured on the Bosphorus,
   Delta eta 0.35 m, one BLAS thread, its factorisations took half the time and its peak memory was
   0.41 of UMFPACK's (single layer at 20 m: 13.4 s against 27.7 s of factorisation, 1.52 GB against
   3.64 GB peak; README "Currents"). -pc_factor_mat_solver_type umfpack still selects UMFPACK. */
PetscErrorCode SweSetUpDirectSolve_Private(KSP ksp)
{
  PC pc;

  PetscFunctionBegin;
  PetscCall(KSPSetType(ksp, KSPPREONLY));
  PetscCall(KSPGetPC(ksp, &pc));
  PetscCall(PCSetType(pc, PCLU));
  PetscCall(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
  PetscFunctionReturn(0);
}

/* Newton with an analytic Jacobian and a direct solve (SweSetUpDirectSolve_Private). */
static PetscErrorCode SetUpSNES(SweSolver s)
{
  KSP ksp;

  PetscFunctionBegin;
  PetscCall(SNESCreate(s->comm, &s->snes));
  PetscCall(SNESSetType(s->snes, SNESNEWTONLS));
  PetscCall(SNESSetFunction(s->snes, s->F, SNESFunction_Swe, s));
  PetscCall(SNESSetJacobian(s->snes, s->J, s->J, SNESJacobian_Swe, s));
  PetscCall(SNESGetKSP(s->snes, &ksp));
  PetscCall(SweSetUpDirectSolve_Private(ksp));
  PetscCall(SNESSetTolerances(s->snes, 0, 1e-12, 0, 25, PETSC_DEFAULT));
  PetscCall(SNESSetConvergenceHistory(s->snes, s->hist, NULL, 128, PETSC_TRUE));
  PetscCall(SNESSetFromOptions(s->snes));
  {
    PetscReal stol;
    PetscInt  maxf;
    PetscCall(SNESGetTolerances(s->snes, &s->atol_user, &s->rtol_user, &stol, &s->maxit, &maxf));
  }
  PetscFunctionReturn(0);
}

/* Degrees of freedom, wall constraints, Jacobian pattern and Newton of the P2-P1 discretisation. */
static PetscErrorCode SetUpP2P1(SweSolver s)
{
  PetscFunctionBegin;
  PetscCall(GetMeshArrays(s));
  PetscCall(SetUpBoundaryTags(s));
  PetscCall(SetUpWallConstraints(s));
  if (s->nl == 2) PetscCall(SetUpEndFractions(s));
  SetUpRowScales(s);
  PetscCall(SetUpLayout(s));
  PetscCall(SetUpJacobian(s));
  PetscCall(SetUpSNES(s));
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------ steady solve */

/* The state at rest Z, its residual left in s->F, and Newton's absolute tolerance from it: the residual
   at rest measures the forcing, and a steady solve converges to rtol_ref of it (or the user's atol). */
static PetscErrorCode RestReference(SweSolver s, Vec Z, PetscReal *ref)
{
  PetscFunctionBegin;
  PetscCall(SweRestState_Private(s, Z));
  PetscCall(SweAssemble_Private(s, Z, NULL, s->F, NULL));
  PetscCall(VecNorm(s->F, NORM_2, ref));
  s->atol_steady = PetscMax(PetscMax(s->atol_user, s->rtol_ref * *ref), 1e-250);
  PetscFunctionReturn(0);
}

static PetscErrorCode SolveSteadyOnce(SweSolver s, SweGuess guess, PetscBool *converged)
{
  Vec                 U0, Z;
  PetscReal           ref;
  SNESConvergedReason reason;
  KSP                 ksp;

  PetscFunctionBegin;
  PetscCall(SweSolverSetUp(s));
  s->transient = PETSC_FALSE;
  s->nlu       = 0;
  PetscCall(VecDuplicate(s->U, &U0));
  PetscCall(VecDuplicate(s->U, &Z));
  PetscCall(VecCopy(s->U, U0));
  PetscCall(RestReference(s, Z, &ref));
  PetscCall(SNESGetKSP(s->snes, &ksp));
  if (guess == SWE_GUESS_ZERO) PetscCall(VecCopy(Z, s->U));
  else if (guess == SWE_GUESS_LINEAR) {
    /* one solve of the problem linearised about rest, with friction at the speed u_ref: a start of
       the right magnitude (at rest the quadratic law has no linear part and Newton's first step
       would be frictionless) */
    KSPConvergedReason kr;
    s->linearised = PETSC_TRUE;
    PetscCall(SweAssemble_Private(s, Z, NULL, NULL, s->J));
    s->linearised = PETSC_FALSE;
    PetscCall(KSPSetOperators(ksp, s->J, s->J));
    PetscCall(KSPSolve(ksp, s->F, s->U));
    PetscCall(KSPGetConvergedReason(ksp, &kr));
    PetscCheck(kr >= 0, s->comm, PETSC_ERR_NOT_CONVERGED, "the linearised start-up solve failed (%s)", KSPConvergedReasons[kr]);
    if (s->nl == 1) PetscCall(VecScale(s->U, -1));
    else PetscCall(VecAYPX(s->U, -1, Z)); /* U = Z - J^-1 F(Z) about the rest state with its interface */
    s->nlu++;
  }
  PetscCall(SNESSetTolerances(s->snes, s->atol_steady, s->rtol_user, 0, s->maxit, PETSC_DEFAULT));
  PetscCall(SNESSolve(s->snes, NULL, s->U));
  PetscCall(SNESGetConvergedReason(s->snes, &reason));
  PetscCall(SNESGetIterationNumber(s->snes, &s->its));
  PetscCall(SNESGetFunctionNorm(s->snes, &s->fnorm));
  {
    PetscReal *h;
    PetscCall(SNESGetConvergenceHistory(s->snes, &h, NULL, &s->nhist));
    s->fnorm0 = s->nhist > 0 ? h[0] : s->fnorm;
  }
  *converged = (PetscBool)(reason > 0);
  PetscCall(PetscInfo(s->snes, "steady solve: %s after %" PetscInt_FMT " Newton iterations, |F| %g (at rest %g)\n", SNESConvergedReasons[reason],
                      s->its, (double)s->fnorm, (double)ref));
  if (!*converged) PetscCall(VecCopy(U0, s->U));
  PetscCall(VecDestroy(&U0));
  PetscCall(VecDestroy(&Z));
  PetscFunctionReturn(0);
}

/* The largest change of a velocity component (either layer, any P2 node; m/s) in a pseudo-time step dU
   (over every rank). Collective. */
static PetscErrorCode MaxVelocityChange(SweSolver s, Vec dU, PetscReal *du)
{
  const PetscScalar *d;
  PetscReal          m = 0;

  PetscFunctionBegin;
  PetscCall(VecGetArrayRead(dU, &d));
  for (PetscInt p = 0; p < s->np; p++)
    for (PetscInt L = 0; L < s->nl; L++)
      for (PetscInt c = 0; c < 2; c++) {
        PetscInt r = SweDofVelLayer(s, p, L, c);
        if (r >= s->rstart && r < s->rend) m = PetscMax(m, PetscAbsReal(PetscRealPart(d[r - s->rstart])));
      }
  PetscCall(VecRestoreArrayRead(dU, &d));
  PetscCall(MPIU_Allreduce(&m, du, 1, MPIU_REAL, MPIU_MAX, s->comm));
  PetscFunctionReturn(0);
}

/* Two layers from rest: pseudo-transient continuation (Kelley & Keyes 1998, SIAM J. Numer. Anal. 35):
   backward-Euler steps (M/dt + J) dU = -F(U) of the layers' own transient, the step dt growing by
   switched evolution relaxation, dt_{k+1} = dt_k |F_k| / |F_{k+1}|, held between 1x and 2x a step (a
   residual that rises in the transient keeps dt; faster growth let a through-flow channel run away),
   until it is Newton's (dt -> infinity). From rest the two basins' waters have to exchange along the
   whole channel through hydraulic controls at its ends: plain Newton does not reach that state, while
   the pseudo-time steps follow the gravity currents the exchange starts as. A step that raises the
   residual more than tenfold or leaves a non-finite one is retried with dt / 4. The first dt is
   -swe_ptc_dt0 (10 s) from rest and -swe_ptc_dt0_warm (1e4 s) from the current state (a neighbour's, whose
   transient is shorter), and steps stop after max_steps (-swe_ptc_max_steps, or a sweep's fewer). Newton's tolerance as SolveSteadyOnce's
   (relative to the residual at rest). Manufactured solutions too: Newton from the linearised start
   stalled on one of their levels once the interface the layers see was clamped at the bed.
   With -swe_ptc_du > 0 the step follows the state instead: dt is scaled by target / (largest velocity
   change of the step), between 0.5x and 2x, and a step changing a velocity by more than thrice the target
   is retried with dt / 4. SER keeps dt while the residual rises: on the Bosphorus the exchange's slow
   adjustment (days) held it at 2 s for hundreds of steps. *dt is the first step on entry and the step the march
   would take next on return. A stage of SolveTwoLayerFromRest ends at rtol_stage of the residual at rest instead
   of the solve's tolerance (rtol_stage = 0). */
static PetscErrorCode SolveTwoLayerPseudo(SweSolver s, SweGuess guess, PetscReal *dt_io, PetscInt max_steps, PetscReal rtol_stage,
                                          PetscBool *converged)
{
  Vec                U0, Z, dU, Fn;
  KSP                ksp;
  KSPConvergedReason kr;
  const PetscReal    dt0 = *dt_io;
  PetscReal          ref, fn, fnew, atol, dt = dt0, du = 0;
  PetscInt           steps = 0, nlu = 0;
  PetscBool          reject;

  PetscFunctionBegin;
  *converged = PETSC_FALSE;
  PetscCall(VecDuplicate(s->U, &U0));
  PetscCall(VecDuplicate(s->U, &Z));
  PetscCall(VecDuplicate(s->U, &dU));
  PetscCall(VecDuplicate(s->U, &Fn));
  PetscCall(VecCopy(s->U, U0));
  s->transient = PETSC_FALSE;
  PetscCall(RestReference(s, Z, &ref)); /* s->F = F(rest) */
  atol = PetscMax(s->atol_steady, rtol_stage * ref);
  fn   = ref;
  if (guess != SWE_GUESS_CURRENT) PetscCall(VecCopy(Z, s->U));
  else {
    PetscCall(SweAssemble_Private(s, s->U, NULL, s->F, NULL));
    PetscCall(VecNorm(s->F, NORM_2, &fn));
  }
  PetscCall(SNESGetKSP(s->snes, &ksp));
  while (fn > atol && steps < max_steps && PetscIsNormalReal(dt)) {
    s->transient = PETSC_TRUE;
    s->shift     = 1 / dt;
    PetscCall(SweAssemble_Private(s, s->U, NULL, NULL, s->J));
    s->transient = PETSC_FALSE;
    PetscCall(KSPSetOperators(ksp, s->J, s->J));
    PetscCall(KSPSolve(ksp, s->F, dU));
    PetscCall(KSPGetConvergedReason(ksp, &kr));
    nlu++;
    steps++;
    /* rejected, for a shorter step from the last state (s->F is still its residual): a failed linear solve,
       a velocity changed by more than thrice the target (-swe_ptc_du), or a residual raised tenfold or
       not finite */
    reject = (PetscBool)(kr < 0);
    if (!reject && s->ptc_du > 0) {
      PetscCall(MaxVelocityChange(s, dU, &du));
      reject = (PetscBool)(du > 3 * s->ptc_du);
    }
    if (!reject) {
      PetscCall(VecAXPY(s->U, -1, dU));
      PetscCall(SweAssemble_Private(s, s->U, NULL, Fn, NULL));
      PetscCall(VecNorm(Fn, NORM_2, &fnew));
      reject = (PetscBool)(!PetscIsNormalReal(fnew) || fnew > 10 * fn);
      if (reject) PetscCall(VecAXPY(s->U, 1, dU));
    }
    if (reject) {
      dt /= 4;
      if (dt < 1e-6 * dt0) break;
      continue;
    }
    PetscCall(VecSwap(s->F, Fn));
    if (s->nhist < (PetscInt)(sizeof(s->hist) / sizeof(s->hist[0]))) s->hist[s->nhist++] = fnew;
    if (s->ptc_du > 0) dt *= PetscMin(2, PetscMax(0.5, s->ptc_du / PetscMax(du, 1e-300)));
    else dt *= PetscMin(2, PetscMax(1, fn / fnew));
    fn = fnew;
    PetscCall(PetscInfo(s->snes, "two-layer pseudo-time step %" PetscInt_FMT ": dt %g s, |F| %g\n", steps, (double)dt, (double)fn));
  }
  *dt_io     = dt;
  s->its     = steps;
  s->nlu     = nlu;
  s->fnorm   = fn;
  s->fnorm0  = ref;
  *converged = (PetscBool)(fn <= atol);
  PetscCall(PetscInfo(s->snes, "two-layer steady solve: %s after %" PetscInt_FMT " pseudo-time steps, |F| %g (at rest %g)\n",
                      *converged ? "converged" : "not converged", steps, (double)fn, (double)ref));
  if (!*converged) PetscCall(VecCopy(U0, s->U));
  PetscCall(VecDestroy(&U0));
  PetscCall(VecDestroy(&Z));
  PetscCall(VecDestroy(&dU));
  PetscCall(VecDestroy(&Fn));
  PetscFunctionReturn(0);
}

/* Two layers from rest, by continuation in the regularised thickness h_min of a vanishing layer: march to a
   steady state with h_min = -swe_ptc_h_start (2 m) first, then on from each stage's state with h_min divided by
   sqrt 2 (PTC_STAGE_RATIO) until the model's own h_min, whose stage alone ends at the solve's tolerance (the
   others at -swe_ptc_stage_rtol of their residual at rest). From rest, the march's steps go to the lower layer
   where it thins out: the edge of a layer only h_min thick over a deep bed, where the lower layer's momentum
   changes by metres a second in a step and the thickness's regularisation switches the layer's pressure
   gradient from the interface's slope to the bed's. A wider regularisation smooths that edge (on the
   Bosphorus at 80 m, delta eta 0.35 m: 87 steps with h_min 0.5 m, 50 with 1 m, 25 with 2 m), and each further
   stage starts near its steady state, with the step the stage before would have taken next (at least
   -swe_ptc_dt0_warm): in all 36 steps there. The last stage solves the model's own equations, so the state is
   the one a single march from rest reaches (where the steady state is unique). A stage that fails, the last
   one too, gives the march back to a single stage from rest (at 0.6 m the stage at 0.71 m fails, and so does
   the last stage from the state at 1 m). max_steps counts every stage's steps. */
static PetscErrorCode SolveTwoLayerFromRest(SweSolver s, SweGuess guess, PetscInt max_steps, PetscBool *converged)
{
  const PetscReal hmin  = s->par.h_min;
  PetscInt        steps = 0, nlu = 0, limit = PTC_STAGE_MAX_STEPS;
  PetscReal       dt     = s->ptc_dt0;
  PetscBool       staged = PETSC_FALSE, ok = PETSC_TRUE;

  PetscFunctionBegin;
  for (PetscReal h = s->ptc_h_start; ok && h > PTC_STAGE_SLACK * hmin; h /= PTC_STAGE_RATIO) {
    s->par.h_min = h;
    if (staged) dt = PetscMax(dt, s->ptc_dt0_warm);
    PetscCall(SolveTwoLayerPseudo(s, staged ? SWE_GUESS_CURRENT : guess, &dt, PetscMin(limit, max_steps - steps), s->ptc_stage_rtol, &ok));
    s->par.h_min = hmin;
    if (!staged) limit = s->its; /* every later stage, the last too, gets at most the first one's steps */
    steps += s->its;
    nlu += s->nlu;
    staged = PETSC_TRUE;
    if (!ok)
      PetscCall(PetscInfo(s->snes, "two-layer stage with h_min %g m failed after %" PetscInt_FMT " steps: one stage from rest\n", (double)h, s->its));
  }
  *converged = PETSC_FALSE;
  if (staged && ok) { /* the model's h_min from the stages' state */
    dt = PetscMax(dt, s->ptc_dt0_warm);
    PetscCall(SolveTwoLayerPseudo(s, SWE_GUESS_CURRENT, &dt, PetscMin(limit, max_steps - steps), 0, converged));
    steps += s->its;
    nlu += s->nlu;
    if (!*converged) PetscCall(PetscInfo(s->snes, "two-layer last stage failed after %" PetscInt_FMT " steps: one stage from rest\n", s->its));
  }
  if (!*converged) {
    dt = s->ptc_dt0;
    PetscCall(SolveTwoLayerPseudo(s, guess, &dt, max_steps - steps, 0, converged));
    steps += s->its;
    nlu += s->nlu;
  }
  s->its = steps;
  s->nlu = nlu;
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolveSteadyWithin_Private(SweSolver s, SweGuess guess, PetscInt max_steps, PetscBool *converged)
{
  PetscReal dt = s->ptc_dt0_warm;

  PetscFunctionBegin;
  PetscCall(SweSolverSetUp(s));
  s->nhist = 0;
  if (s->nl == 2 && guess != SWE_GUESS_CURRENT) PetscCall(SolveTwoLayerFromRest(s, guess, PetscMin(max_steps, s->ptc_max_steps), converged));
  else if (s->nl == 2) PetscCall(SolveTwoLayerPseudo(s, guess, &dt, PetscMin(max_steps, s->ptc_max_steps), 0, converged));
  else PetscCall(SolveSteadyOnce(s, guess, converged));
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverSolveSteady(SweSolver s, SweGuess guess, PetscBool *converged)
{
  PetscFunctionBegin;
  PetscCall(SweSolveSteadyWithin_Private(s, guess, PETSC_MAX_INT, converged));
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverGetSolveInfo(SweSolver s, PetscInt *its, PetscReal *fnorm, PetscReal *fnorm0, PetscInt *nlu)
{
  PetscFunctionBegin;
  if (its) *its = s->its;
  if (fnorm) *fnorm = s->fnorm;
  if (fnorm0) *fnorm0 = s->fnorm0;
  if (nlu) *nlu = s->nlu;
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverGetResidualHistory(SweSolver s, PetscInt *n, const PetscReal **hist)
{
  PetscFunctionBegin;
  *n    = s->nhist;
  *hist = s->hist;
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------ fields */

static PetscErrorCode GetLayerFields(SweSolver s, PetscInt L, PetscReal u[], PetscReal v[], PetscReal eta[], PetscReal ue[], PetscReal ve[])
{
  const PetscScalar *x;

  PetscFunctionBegin;
  PetscCall(VecScatterBegin(s->toall, s->U, s->Uall, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(VecScatterEnd(s->toall, s->U, s->Uall, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(VecGetArrayRead(s->Uall, &x));
  for (PetscInt i = 0; i < s->nv; i++) {
    if (u) u[i] = x[SweDofVelLayer(s, i, L, 0)];
    if (v) v[i] = x[SweDofVelLayer(s, i, L, 1)];
    if (eta) eta[i] = x[SweDofEtaLayer(s, i, L)];
  }
  for (PetscInt e = 0; e < s->ne; e++) {
    if (ue) ue[e] = x[SweDofVelLayer(s, s->nv + e, L, 0)];
    if (ve) ve[e] = x[SweDofVelLayer(s, s->nv + e, L, 1)];
  }
  PetscCall(VecRestoreArrayRead(s->Uall, &x));
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverGetFields(SweSolver s, PetscReal u[], PetscReal v[], PetscReal eta[], PetscReal ue[], PetscReal ve[])
{
  PetscFunctionBegin;
  PetscCall(GetLayerFields(s, 0, u, v, eta, ue, ve));
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverGetLowerFields(SweSolver s, PetscReal u[], PetscReal v[], PetscReal zeta[], PetscReal ue[], PetscReal ve[])
{
  PetscFunctionBegin;
  PetscCheck(s->setup && s->nl == 2, s->comm, PETSC_ERR_ARG_WRONGSTATE, "the solver has no lower layer (column '%s')", s->par.column);
  PetscCall(GetLayerFields(s, 1, u, v, zeta, ue, ve));
  if (zeta)
    for (PetscInt i = 0; i < s->nv; i++) zeta[i] = PetscMax(zeta[i], -s->depth[i]);
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverGetLayerCount(SweSolver s, PetscInt *nl)
{
  PetscFunctionBegin;
  PetscCall(SweSolverSetUp(s));
  *nl = s->nl;
  PetscFunctionReturn(0);
}

PetscErrorCode SweRestState_Private(SweSolver s, Vec U)
{
  PetscFunctionBegin;
  PetscCall(VecZeroEntries(U));
  if (s->nl == 2)
    for (PetscInt i = 0; i < s->nv; i++) {
      PetscInt r = SweDofEtaLayer(s, i, 1);
      if (r >= s->rstart && r < s->rend) PetscCall(VecSetValue(U, r, SweInterfaceAtRest(&s->par, s->depth[i], s->endfrac[i]), INSERT_VALUES));
    }
  PetscCall(VecAssemblyBegin(U));
  PetscCall(VecAssemblyEnd(U));
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverGetState(SweSolver s, Vec *U)
{
  PetscFunctionBegin;
  PetscCall(SweSolverSetUp(s));
  *U = s->U;
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverGetSizes(SweSolver s, PetscInt *ndof, PetscInt *nnz)
{
  PetscFunctionBegin;
  PetscCall(SweSolverSetUp(s));
  if (ndof) *ndof = s->ndof;
  if (nnz) *nnz = s->nnz;
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverGetPeakSpeed(SweSolver s, PetscReal *peak)
{
  const PetscScalar *x;
  PetscReal          m = 0;

  PetscFunctionBegin;
  PetscCall(VecScatterBegin(s->toall, s->U, s->Uall, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(VecScatterEnd(s->toall, s->U, s->Uall, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(VecGetArrayRead(s->Uall, &x));
  for (PetscInt pn = 0; pn < s->np; pn++) {
    PetscReal a = x[SweDofVel(s, pn, 0)], b = x[SweDofVel(s, pn, 1)];
    m = PetscMax(m, PetscSqrtReal(a * a + b * b));
  }
  PetscCall(VecRestoreArrayRead(s->Uall, &x));
  *peak = m;
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverEstimateMemory(SweSolver s, PetscReal nv, PetscReal ne, PetscReal nlevels, PetscReal *unknowns, PetscReal *bytes)
{
  /* P2 velocities on nodes and edges, P1 elevations, per layer. Fits to the measured peak resident memory
     of swe-solve (one rank, Bosphorus, Delta eta 0.35 m), plus 64 MB for PETSc and MPI: the Jacobian,
     MUMPS's LU with its fill, the Newton, continuation and pseudo-time vectors.
     - one layer, 250 ndof^1.2 bytes: 140 MB at 38,180 unknowns, 395 MB at 135,026, 1.56 GB at 545,926
       (80, 40 and 20 m; UMFPACK's LU took 3.73 GB at 20 m);
     - two layers, 420 ndof^1.2 bytes: 176 MB at 34,198 unknowns, 359 MB at 76,360, 1.32 GB at 270,052
       (150, 80 and 40 m, three pseudo-time steps; about UMFPACK's there).
     On one rank the Jacobian's element positions (SweJacobianPositions_Private) come on top: a PetscInt per
     entry of every triangle's element matrix (ne - nv triangles; measured at 80 m, +7 MB for one layer and
     +28 MB for two).
     A transient run keeps every output level (u, v, eta, north_going on the nodes, u, v on the edges;
     with two layers also the lower layer's u, v, zeta on the nodes and u, v on the edges) until the
     event is committed. */
  const PetscInt  nl   = ColumnLayers(s->par.column);
  const PetscReal ndof = nl * (2 * (nv + ne) + nv), level = 4 * nv + 2 * ne + (nl - 1) * (3 * nv + 2 * ne);

  PetscFunctionBegin;
  if (unknowns) *unknowns = ndof;
  *bytes = 64e6 + (nl == 1 ? 250 : 420) * PetscPowReal(ndof, 1.2) + nlevels * level * sizeof(PetscReal);
  if (s->size == 1) *bytes += PetscMax(ne - nv, 0) * SweElementEntries_Private(nl) * sizeof(PetscInt);
  PetscFunctionReturn(0);
}

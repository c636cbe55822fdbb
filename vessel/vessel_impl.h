/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private definitions shared by the files of the vessel module: the MMG kernel and object internals. */
#ifndef BOGAZ_VESSEL_IMPL_H
#define BOGAZ_VESSEL_IMPL_H

#include "bogaz_vessel.h"

/* The MMG reference density of sea water (kg/m^3). The ship's mass (rho x displacement) and every
   hydrodynamic, propeller and rudder force scale with it together, so her motion does not depend
   on it; the solver's 1012 kg/m^3 is the upper layer's water, used in the wind stress tau/(rho H). */
#define SHIP_RHO 1025.0

/* Dimensional constants of one ship, precomputed at ShipSetUp for the force kernel. */
typedef struct {
  ShipParticulars  p;
  ShipCoefficients c;
  PetscReal        rho;
  PetscReal        m, mx, my, Jz, IzG; /* kg, kg m^2 */
  PetscReal        eta;                /* D_P / H_R */
  /* mass matrix of (u_dot, v_dot, r_dot): a11 u_dot = ..., [a22 a23; a32 a33] [v_dot r_dot] = ... */
  PetscReal a11, a22, a23, a32, a33, det;
  PetscInt  npoints; /* current sampling points, 1 or 3 */
  /* constant factors of the force kernel, set up once (ShipModelSetUpConstants_Private) */
  PetscReal kH;        /* 1/2 rho L d */
  PetscReal kP;        /* (1 - t_P) rho D_P^4 */
  PetscReal kS;        /* 8 D_P^2 / pi */
  PetscReal kR;        /* 1/2 rho A_R f_alpha */
  PetscReal kN;        /* (x'_R + a_H x'_H) L */
  PetscReal sin_stall; /* sin of the stall angle */
  PetscReal cos_stall; /* and its cosine */
  /* windage of a failure run (failure.c): the leeway drift (east, north, m/s) added to the water
     velocity the hull sees while windage is set; off (and never read) otherwise */
  PetscBool windage;
  PetscReal drift[2];
} ShipModel;

/* Non-dimensionalisation speed floor of the hull forces, m/s: a ship at rest stays regular. */
#define SHIP_UN_FLOOR 0.1

/* Fill the constant factors of the force kernel from p, c and rho. */
void ShipModelSetUpConstants_Private(ShipModel *M);

/* Diagnostic detail of one force evaluation (tests of the documented pitfalls). */
typedef struct {
  PetscReal XH, YH, NH, XP, XR, YR, NR;
  PetscReal wP, KT, JP, betaP, betaR, gammaR, uR, vR, alphaR, FN;
} ShipForceDetail;

/* Hull, propeller and rudder forces (N, N, N m about midship) of the MMG standard method for
   velocities relative to the water ur, vr (midship), rr, rudder delta and propeller n (rps).
   Pure; detail may be NULL. */
void ShipForces_Kernel(const ShipModel *M, PetscReal ur, PetscReal vr, PetscReal rr, PetscReal delta, PetscReal n, PetscReal F[3],
                       ShipForceDetail *detail);
/* Wake fraction 1 - w_P for the inflow angle beta_P (Yasukawa & Yoshimura 2015, eq. 16). Pure. */
PetscReal ShipWakeFactor_Kernel(const ShipCoefficients *c, PetscReal betaP);
/* Flow-straightening coefficient gamma_R for beta_R. Pure. */
PetscReal ShipGammaR_Kernel(const ShipCoefficients *c, PetscReal betaR);

/* Current seen by the hull: body-frame (u_c, v_c, r_c) and its body-frame time derivative
   (u_c_dot, v_c_dot) along the path. */
typedef struct {
  PetscReal uc, vc, rc, ucd, vcd;
  PetscReal sp, cp; /* sin and cos of the heading the sample was taken at (reused by the RHS) */
  int       outside;
} ShipCurrentSample;

/* Time derivative of the state y = (x, y, psi, u, v, r) with rudder delta and propeller n in
   the current cs. Pure. */
void ShipRHS_Kernel(const ShipModel *M, const PetscReal y[6], PetscReal delta, PetscReal n, const ShipCurrentSample *cs, PetscReal ydot[6]);

/* ShipAdvance with RK4 at the step dt (s) whatever the ship's integrator (the rudder program's
   look-ahead simulations). */
PetscErrorCode ShipAdvanceFixed_Private(Ship ship, BogazCurrent cur, PetscReal n, PetscReal delta_cmd, PetscReal tend, PetscReal dt, ShipState *st,
                                        PetscBool *outside);

/* Sample the current for the hull at state y (bow/midship/stern as M->npoints says). Pure. */
void ShipSampleCurrent_Private(const ShipModel *M, BogazCurrent cur, PetscReal t, const PetscReal y[6], PetscInt hint[3], ShipCurrentSample *cs);

struct _p_Ship {
  MPI_Comm           comm;
  char               preset[64];
  char               hull[64];
  ShipParticulars    p;
  PetscBool          have_p;
  PetscReal          loa_request; /* > 0 when particulars come from ShipSetLOA */
  PetscBool          force;
  PetscReal          rudder_rate_override; /* rad/s, 0 = none */
  ShipIntegratorType integrator;
  PetscReal          dt, rtol; /* dt = 0: automatic */
  PetscInt           npoints;
  PetscBool          setup;
  ShipModel          model;
  PetscReal          dt_used;
  PetscReal          t_LU;  /* L / U at the service speed (at least 1 m/s), s */
  PetscReal          kturn; /* non-dimensional turning gain K' at 10 deg, 0 until computed */
  PetscInt64         nrhs;
};

/* Scenario or uniform current internals. */
struct _p_BogazCurrent {
  MPI_Comm         comm;
  PetscInt64       serial; /* unique within the process, for caches of derived data */
  PetscInt         kind;   /* 0 uniform, 1 steady, 2 transient */
  PetscReal        uniform[2];
  char             name[64];
  BogazMesh        mesh;
  BogazLocator     loc;
  PetscInt         nv, ne, nt, nlev;
  PetscReal       *time;                   /* nlev */
  PetscReal       *deta;                   /* nlev: delta eta of each level, m */
  PetscReal        tshift;                 /* added to every sampling time (BogazCurrentSetTimeShift) */
  PetscReal      **u, **v, **ue, **ve;     /* per level: node (nv) and edge (ne) values (the upper layer's in a two-layer scenario) */
  PetscInt         nlayer;                 /* 1, or 2: a two-layer scenario, with the fields below */
  PetscReal      **u2, **v2, **ue2, **ve2; /* per level: the lower layer's node (nv) and edge (ne) values */
  PetscReal      **eta, **zeta;            /* per level: surface and interface elevations, m (nv, P1) */
  PetscReal       *wind, *wind_from;       /* nlev: wind at 10 m (m/s) and the direction it blows from (rad); uniform: [0] */
  PetscReal        uniform_wind[2];        /* the wind of a uniform current (m/s, rad from) */
  const PetscReal *depth;
  const PetscReal *xy;
  const PetscInt  *tri, *tedge;
};

#define ROUTE_BIN 50.0
struct _p_ShipRoute {
  PetscInt   n;
  PetscReal *xy, *cum, *hdg;            /* vertices, arc length at them, heading of each segment (rad) */
  PetscInt  *bin, nbin;                 /* bin[k]: the last vertex at or before arc length k ROUTE_BIN m */
  PetscReal  last[2], last_s, last_off; /* the last projection: point, hint in and out, result */
  PetscInt   last_hint, last_seg;
  /* caches of the transits along the route (transit.c), recognised by the serial numbers of the
     current and the geometry they were computed for (0: none) */
  PetscInt64 wet_cur; /* the route's wet range [wet[0], wet[1]] (arc length, m) in that current */
  PetscReal  wet[2];
  PetscInt64 lane_geom; /* lane half-widths every LANE_DS m of arc length, NAN until computed, */
  PetscInt   nlane;     /* and the arc length where each station and checkline of the geometry */
  PetscReal *lane;      /* crosses the route (NAN where it does not) */
  PetscInt   nline;
  PetscReal *line_s;
};

typedef struct {
  PetscErrorCode (*setup)(ShipAutopilot);
  PetscErrorCode (*command)(ShipAutopilot, BogazCurrent, PetscReal, const ShipState *, PetscReal *);
  PetscErrorCode (*destroy)(ShipAutopilot);
} ShipAutopilotOps;

struct _p_ShipAutopilot {
  Ship               ship;
  char               type[64];
  ShipAutopilotOps   ops;
  void              *data;
  ShipRoute          route;
  PetscReal          epsilon, tau, lookahead;
  PetscInt           newton_max_it;
  ShipAutopilotStats stats;
  /* history of the current sampled at midship (over her draught), for the perception delay */
  PetscInt   nhist, hcap, hstart;
  PetscReal *hist; /* 3 per entry: t, ue, vn */
  PetscInt   seg;  /* route segment hint */
};

/* Perceived current at time t: epsilon times the midship current sampled at t - tau (from the
   history). */
PetscErrorCode ShipAutopilotPerceivedCurrent_Private(ShipAutopilot ap, BogazCurrent cur, const ShipState *st, PetscReal uv[2]);
PetscErrorCode ShipAutopilotCreate_Study(ShipAutopilot ap);
/* For the failure runs (either built-in type): the heading (rad) the autopilot's line-of-sight
   guidance wants at st (route direction a lead ahead, crab angle in the perceived current,
   cross-track correction), without advancing its state; and the rudder order (rad) of its heading
   loop holding psi_hold (gain and derivative time of that loop, the helmsman's epsilon). */
PetscErrorCode ShipAutopilotDesiredHeading_Private(ShipAutopilot ap, BogazCurrent cur, const ShipState *st, PetscReal *psi_d);
PetscErrorCode ShipAutopilotHoldHeading_Private(ShipAutopilot ap, const ShipState *st, PetscReal psi_hold, PetscReal *cmd);
PetscErrorCode ShipAutopilotCreate_LOSPID(ShipAutopilot ap);

/* Wrap an angle to [-pi, pi]. In constant time: a loop of 2 pi steps never ends for a huge
   angle (found when a risk study passed an unset heading of -1.8e308). */
static inline PetscReal ShipWrapAngle(PetscReal a) { return remainder(a, 2 * PETSC_PI); }

#endif

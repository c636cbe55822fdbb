/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bogaz vessel module: 3-DOF MMG ship model in a sampled current, manoeuvring tests, route-following autopilots. */
#ifndef BOGAZ_VESSEL_H
#define BOGAZ_VESSEL_H

#include "bogaz_mesh.h"

#if defined(__cplusplus)
extern "C" {
#endif

/* ------------------------------------------------------------------------------------- */
/* Conventions                                                                            */
/* ------------------------------------------------------------------------------------- */
/* Earth frame: the projected grid, x east, y north (m). Heading psi: clockwise from grid north
   (rad), so the bow points along (sin psi, cos psi). Body frame: x forward, y to starboard,
   origin at midship; u, v are velocities over ground of the midship point in the body frame
   (m/s), r the yaw rate (rad/s, positive turning to starboard), delta the rudder angle (rad,
   positive to starboard, i.e. an order that turns the ship to starboard). */

/* ------------------------------------------------------------------------------------- */
/* Currents: a uniform field or a scenario file written by the solver                    */
/* ------------------------------------------------------------------------------------- */
typedef struct _p_BogazCurrent *BogazCurrent;

/* A uniform, steady current (east, north components, m/s) over unbounded deep water. */
PetscErrorCode BogazCurrentCreateUniform(MPI_Comm comm, PetscReal ue, PetscReal vn, BogazCurrent *cur);
/* Change the value of a uniform current (error for a scenario current). */
PetscErrorCode BogazCurrentSetUniform(BogazCurrent cur, PetscReal ue, PetscReal vn);
/* Read the scenario of a scenario file (format "bogaz-scenario" v1 or v2, through the mesh module's
   BogazScenarioReader) whose delta_eta_m matches
   delta_eta (m) within 1e-6 m: its mesh, u, v (nodes) and u_edge, v_edge (edge midpoints),
   all time levels of a transient scenario; of a two-layer scenario also the lower layer's u, v,
   u_edge, v_edge, the surface eta and the interface (the mesh must have its depth). Fails naming the file and listing the available
   delta_eta when none matches. Collective (every rank reads). */
PetscErrorCode BogazCurrentCreateFromScenario(MPI_Comm comm, const char path[], PetscReal delta_eta, BogazCurrent *cur);
/* The same, choosing the scenario by its group name under /scenarios (e.g. "event_orkoz" for a
   transient event); fails listing the names in the file when none matches. */
PetscErrorCode BogazCurrentCreateFromScenarioName(MPI_Comm comm, const char path[], const char name[], BogazCurrent *cur);
/* Sample a transient current at t + shift (s) whenever asked for time t: a run that starts at
   t = 0 then sees the field from `shift` seconds into the event. 0 by default; no effect on a
   steady or uniform current. */
PetscErrorCode BogazCurrentSetTimeShift(BogazCurrent cur, PetscReal shift);
PetscErrorCode BogazCurrentDestroy(BogazCurrent *cur);
/* Scenario name, kind ("uniform", "steady", "transient") and time span (s; 0, 0 if steady). */
PetscErrorCode BogazCurrentGetInfo(BogazCurrent cur, const char **name, const char **kind, PetscReal *t0, PetscReal *t1);
/* Delta eta (m) of a scenario current at time t (s): the scenario's for a steady one, linear
   between levels (clamped to the span) for a transient one. */
PetscErrorCode BogazCurrentGetDeltaEta(BogazCurrent cur, PetscReal t, PetscReal *deta);

/* Wind of the scenario at time t (s, the scenario's clock: the time shift is not applied, as for
   BogazCurrentGetDeltaEta): *speed at 10 m (m/s) and *from, the direction it blows from (rad,
   clockwise from grid north, in [0, 2 pi)). A steady scenario's group attributes wind_speed_ms /
   wind_from_deg, a transient scenario's per-level ones (speed linear in time between levels and
   the direction interpolated as a unit vector, clamped to the span); 0 and 0 when the scenario
   records none. A uniform current: the wind set by BogazCurrentSetUniformWind (default none). */
PetscErrorCode BogazCurrentGetWind(BogazCurrent cur, PetscReal t, PetscReal *speed, PetscReal *from);
/* Set the wind of a uniform current (m/s at 10 m, direction it blows from in rad clockwise from
   grid north); error for a scenario current. */
PetscErrorCode BogazCurrentSetUniformWind(BogazCurrent cur, PetscReal speed, PetscReal from);

/* Sample the current at (x, y) and time t (s; clamped to the span of a transient scenario):
   velocity uv (east, north, m/s) by P2 interpolation from the nodal and edge-midpoint values
   as the solver discretises it, linear in time; optional duv = (du/dt, dv/dt, du/dx, du/dy,
   dv/dx, dv/dy) in s^-1 and (m/s)/s. *hint is a triangle index (-1 if unknown) updated to the
   triangle found. Returns 0 in the water, -1 outside it (uv, duv set to 0). Pure. Of a two-layer
   scenario: the upper layer's, the surface current (BogazCurrentSampleDraught for a hull). */
int BogazCurrentSample(BogazCurrent cur, PetscReal t, PetscReal x, PetscReal y, PetscInt *hint, PetscReal uv[2], PetscReal duv[6]);
/* Layers of the current: 2 for a two-layer scenario, else 1. Not collective. */
PetscErrorCode BogazCurrentGetLayerCount(BogazCurrent cur, PetscInt *nlayer);
/* The current a hull of draught T (m) feels: the mean of the velocity over the depth [eta - T, eta]
   by layer (vessel/README.md "The current a ship feels"). With eta, the interface zeta and the
   depth h at (x, y) (eta, zeta P1 from the scenario, h P1 from /mesh/depth), the upper layer spans
   [zeta, eta] (H1 = max(eta - zeta, 0)), the lower one [-h, zeta] (H2 = max(zeta + h, 0)):
   uv = u1 if T <= H1, else (H1 u1 + min(T - H1, H2) u2) / min(T, H1 + H2). duv as for
   BogazCurrentSample, of that mean: the layers' and the thicknesses' rates together. A
   single-layer or uniform current, or T <= 0, gives BogazCurrentSample's values exactly.
   Returns 0 in the water, -1 outside it. Pure. */
int BogazCurrentSampleDraught(BogazCurrent cur, PetscReal t, PetscReal x, PetscReal y, PetscReal draught, PetscInt *hint, PetscReal uv[2],
                              PetscReal duv[6]);
/* Still-water depth (m, P1 from /mesh/depth) at (x, y): +inf for a uniform current or a mesh
   without depth, -1 outside the water. Pure. */
PetscReal BogazCurrentDepth(BogazCurrent cur, PetscReal x, PetscReal y, PetscInt *hint);
/* Distance (m) to the nearest wall (+inf for a uniform current). Pure. */
PetscReal BogazCurrentWallDistance(BogazCurrent cur, PetscReal x, PetscReal y);

/* ------------------------------------------------------------------------------------- */
/* Ship particulars and hydrodynamic coefficients                                         */
/* ------------------------------------------------------------------------------------- */
typedef struct {
  PetscReal loa;           /* length over all, m */
  PetscReal L;             /* length between perpendiculars, m (the MMG reference length) */
  PetscReal B, d, Cb;      /* beam, draught (m), block coefficient */
  PetscReal xG;            /* centre of gravity forward of midship, m */
  PetscReal volume;        /* displacement volume, m^3 */
  PetscReal kzz;           /* yaw radius of gyration / L */
  PetscReal DP;            /* propeller diameter, m */
  PetscReal AR, HR;        /* movable rudder area (m^2) and span (m) */
  PetscReal rudder_max;    /* rad */
  PetscReal rudder_rate;   /* rad/s */
  PetscReal rudder_stall;  /* effective angle of attack beyond which the rudder stalls, rad */
  PetscReal service_speed; /* m/s, used by the regressions */
} ShipParticulars;

/* MMG coefficients in the non-dimensional form of Yasukawa & Yoshimura (2015). */
typedef struct {
  PetscReal mx, my, Jz; /* added masses (1/2 rho L^2 d) and added moment of inertia (1/2 rho L^4 d) */
  PetscReal R0, Xvv, Xvr, Xrr, Xvvvv;
  PetscReal Yv, Yr, Yvvv, Yvvr, Yvrr, Yrrr;
  PetscReal Nv, Nr, Nvvv, Nvvr, Nvrr, Nrrr;
  PetscReal tP, wP0, k0, k1, k2, xP, C1, C2_plus, C2_minus;                    /* propeller; C2 for beta_P > 0 / <= 0 */
  PetscReal tR, aH, xH, xR, gammaR_minus, gammaR_plus, lR, eps, kappa, falpha; /* rudder; gamma_R for beta_R < 0 / >= 0 */
} ShipCoefficients;

/* Particulars of the regression family for a length over all (m), documented in ship.c
   (Watson's L/B, Watson-Gilfillan C_b from the Froude number, D_P, A_R, H_R from L and d). */
PetscErrorCode ShipParticularsFromLOA(PetscReal loa, ShipParticulars *p);
/* Particulars from main dimensions L, B, d (m) and C_b; the rest from the same regressions. */
PetscErrorCode ShipParticularsFromMain(PetscReal L, PetscReal B, PetscReal d, PetscReal Cb, ShipParticulars *p);
/* Check that every particular is finite and positive where it must be (errors name the field). */
PetscErrorCode ShipParticularsValidate(const ShipParticulars *p);

/* A hull-derivative set: fills every coefficient for the given particulars. */
typedef PetscErrorCode (*ShipHullFn)(const ShipParticulars *p, ShipCoefficients *c);
/* Register a hull-derivative set by name ("kvlcc2" and "kijima" are built in). Not collective. */
PetscErrorCode ShipHullRegister(const char name[], ShipHullFn fn);

/* ------------------------------------------------------------------------------------- */
/* Ship                                                                                   */
/* ------------------------------------------------------------------------------------- */
typedef struct _p_Ship *Ship;

typedef enum { SHIP_INTEGRATOR_RK4 = 0, SHIP_INTEGRATOR_DOPRI5 = 1 } ShipIntegratorType;
PETSC_EXTERN const char *const ShipIntegratorTypes[];

typedef struct {
  PetscReal t;         /* s */
  PetscReal x, y, psi; /* midship position (m) and heading (rad) */
  PetscReal u, v, r;   /* over ground, body frame, midship (m/s, m/s, rad/s) */
  PetscReal delta;     /* actual rudder angle, rad */
  PetscInt  hint[3];   /* triangle hints for bow, midship, stern */
} ShipState;

/* Create a ship (defaults: the KVLCC2 preset with the "kvlcc2" hull set, current at midship,
   RK4). Collective. */
PetscErrorCode ShipCreate(MPI_Comm comm, Ship *ship);
PetscErrorCode ShipDestroy(Ship *ship);
/* Named presets: "kvlcc2" (full scale, Yasukawa & Yoshimura 2015), "kcs" (the container ship
   L 230 m, B 32.2 m, d 10.8 m, C_b 0.651 given by particulars only). Error lists the presets. */
PetscErrorCode ShipSetPreset(Ship ship, const char name[]);
PetscErrorCode ShipSetParticulars(Ship ship, const ShipParticulars *p);
/* Particulars from a length over all by the regressions; LOA outside 50-200 m is refused at
   ShipSetUp unless ShipSetForce(ship, PETSC_TRUE). */
PetscErrorCode ShipSetLOA(Ship ship, PetscReal loa);
PetscErrorCode ShipSetForce(Ship ship, PetscBool force);
PetscErrorCode ShipSetHullType(Ship ship, const char name[]);
/* Current sampled at midship (1) or at bow, midship and stern (3). */
PetscErrorCode ShipSetCurrentPoints(Ship ship, PetscInt npoints);
PetscErrorCode ShipSetIntegrator(Ship ship, ShipIntegratorType type, PetscReal dt, PetscReal rtol);
/* Rudder rate (rad/s) instead of the particulars' (0: the particulars'); applied at ShipSetUp. */
PetscErrorCode ShipSetRudderRate(Ship ship, PetscReal rate);
/* Options (prefix -ship_): -ship_preset, -ship_loa, -ship_force, -ship_hull, -ship_current_points,
   -ship_integrator, -ship_dt, -ship_rtol, -ship_rudder_rate (deg/s). */
PetscErrorCode ShipSetFromOptions(Ship ship);
/* Validate particulars, build the coefficient set and the mass matrix. */
PetscErrorCode ShipSetUp(Ship ship);
PetscErrorCode ShipGetParticulars(Ship ship, ShipParticulars *p);
PetscErrorCode ShipGetCoefficients(Ship ship, ShipCoefficients *c);
PetscErrorCode ShipGetName(Ship ship, const char **preset, const char **hull);
/* Number of right-hand-side evaluations so far (for benchmarks). */
PetscErrorCode ShipGetRHSCount(Ship ship, PetscInt64 *count);

/* Propeller revolutions (rps) for a steady straight run at speed U through the water (m/s). */
PetscErrorCode ShipPropellerForSpeed(Ship ship, PetscReal U, PetscReal *n);

/* Speeds (m/s): through the water (relative to the current at midship) and over ground. */
PetscErrorCode ShipStateSpeeds(Ship ship, BogazCurrent cur, const ShipState *st, PetscReal *stw, PetscReal *sog);
/* Initial state at (x, y), heading psi, moving straight at speed U through the water in the
   local current (u = U + u_c, v = v_c), rudder amidships. */
PetscErrorCode ShipStateInit(Ship ship, BogazCurrent cur, PetscReal t, PetscReal x, PetscReal y, PetscReal psi, PetscReal U, ShipState *st);

/* Integrate from st->t to tend (s) with propeller n (rps) and rudder order delta_cmd (rad),
   which the rudder follows at its rate limit (limited to +-rudder_max). Fixed-step RK4 (the last
   step shortened to land on tend) or Dormand-Prince 5(4) with error control. A position outside
   the water sets *outside and stops at the last state in the water. Not collective; the result
   is bit-identical on rerun. */
PetscErrorCode ShipAdvance(Ship ship, BogazCurrent cur, PetscReal n, PetscReal delta_cmd, PetscReal tend, ShipState *st, PetscBool *outside);

/* Hull contact with shore or bottom, checked at bow, midship and stern. */
typedef enum { SHIP_EVENT_NONE = 0, SHIP_EVENT_RAMMING = 1, SHIP_EVENT_GROUNDING = 2 } ShipEventType;
PETSC_EXTERN const char *const ShipEventTypes[];
typedef struct {
  ShipEventType type;
  PetscReal     t, x, y; /* time (s) and position of the hull point (m) */
  PetscInt      point;   /* 0 bow, 1 midship, 2 stern */
  PetscReal     wall_m;  /* distance to the wall at that point, m (negative: outside the water) */
  PetscReal     depth_m; /* depth there, m */
} ShipEvent;
/* Ramming: a hull point outside the water or within half a beam of the wall; grounding: depth
   below the draught. Also returns the smallest wall clearance of the three points (m). Pure. */
PetscErrorCode ShipCheckContact(Ship ship, BogazCurrent cur, ShipState *st, ShipEvent *ev, PetscReal *clearance);
/* The wall distances of the last exact checks (zero it before the first call of a run). */
typedef struct {
  PetscBool valid[3];
  PetscReal wall[3], xy[6];
} ShipContactMemory;
/* The same along a path: a hull point's wall distance is searched only where the bound from its
   last exact value (the wall distance changes by at most the distance moved) could put its
   clearance at or below max(floor, 0); elsewhere that bound stands in. Events are those of
   ShipCheckContact, and the clearance is exact whenever it is at most max(floor, 0): with floor
   the smallest clearance met so far, the closest approach of a path is found exactly. */
PetscErrorCode ShipCheckContactBounded(Ship ship, BogazCurrent cur, ShipState *st, PetscReal floor, ShipContactMemory *mem, ShipEvent *ev,
                                       PetscReal *clearance);

/* ------------------------------------------------------------------------------------- */
/* Standard manoeuvres (ITTC definitions, IMO MSC.137(76) criteria)                       */
/* ------------------------------------------------------------------------------------- */
typedef struct {
  PetscReal speed;         /* approach speed, m/s (through the water unless over_ground) */
  PetscBool over_ground;   /* speed is the approach speed over ground in the current */
  PetscReal rudder;        /* rad, positive to starboard */
  PetscReal current;       /* m/s along the initial heading (negative: ahead current) */
  PetscReal current_angle; /* rad, direction the current flows towards from the initial heading, starboard positive */
  PetscReal zigzag;        /* 0: turning test; else the zig-zag angle (rad) */
  PetscReal heading_total; /* turning: total heading change to run, rad (720 deg in a current) */
  PetscReal tmax;          /* s */
  PetscReal sample_dt;     /* track sampling interval, s */
} ShipManoeuvreSpec;

typedef struct {
  PetscReal n;                                                          /* propeller rps */
  PetscReal U0_water, U0_ground;                                        /* approach speeds, m/s */
  PetscReal advance, transfer, tactical_diameter, t90, t180;            /* m, s */
  PetscReal steady_diameter, steady_yaw_rate, steady_speed, speed_loss; /* m, rad/s, m/s, fraction */
  PetscReal advance_corr, transfer_corr, tactical_corr;                 /* after IMO's current correction */
  PetscReal current_est[2], current_imposed[2];                         /* (east, north) m/s */
  PetscBool have_estimate;
  /* zig-zag */
  PetscReal overshoot1, overshoot2, t_overshoot1, t_overshoot2, initial_turning_time, initial_turning_distance, period;
  PetscInt  nrev;
  /* IMO MSC.137(76) */
  PetscBool imo_applicable, imo_advance, imo_tactical, imo_initial, imo_overshoot1, imo_overshoot2;
  PetscReal imo_limit1, imo_limit2;
  /* track: t, x, y (relative to the start, earth frame rotated so the initial heading is +x and
     starboard is +y), heading change (rad), rudder (rad), speed through water, speed over ground */
  PetscInt   ntrack;
  PetscReal *track; /* 7 per sample; owned, free with ShipManoeuvreResultReset */
} ShipManoeuvreResult;

PetscErrorCode ShipManoeuvreSpecDefault(ShipManoeuvreSpec *spec);
/* Run a 35 deg turning test or a zig-zag in calm water or a uniform current. */
PetscErrorCode ShipManoeuvreRun(Ship ship, const ShipManoeuvreSpec *spec, ShipManoeuvreResult *res);
PetscErrorCode ShipManoeuvreResultReset(ShipManoeuvreResult *res);

/* ------------------------------------------------------------------------------------- */
/* Routes and autopilots                                                                  */
/* ------------------------------------------------------------------------------------- */
typedef struct _p_ShipRoute *ShipRoute;
/* A route polyline (m) with cumulative arc length; copied. */
PetscErrorCode ShipRouteCreate(PetscInt n, const PetscReal xy[], ShipRoute *route);
PetscErrorCode ShipRouteDestroy(ShipRoute *route);
PetscErrorCode ShipRouteGetLength(ShipRoute route, PetscReal *length);
/* Arc length s and signed cross-track offset (m, positive to starboard of the route's direction)
   of the nearest point; *seg is a segment hint (-1 unknown). Pure. */
void ShipRouteProject(ShipRoute route, PetscReal x, PetscReal y, PetscInt *seg, PetscReal *s, PetscReal *offset);
/* Point and direction (heading, rad) at arc length s. Pure. */
void ShipRoutePoint(ShipRoute route, PetscReal s, PetscReal p[2], PetscReal *heading);

typedef struct _p_ShipAutopilot *ShipAutopilot;
/* Autopilots are registered by name: "los-pid" (line of sight with a PID heading controller,
   the default) and "study" (the reference study's manoeuvre decider with a Newton-solved
   three-parameter rudder program). */
typedef PetscErrorCode (*ShipAutopilotCreateFn)(ShipAutopilot ap);
PetscErrorCode ShipAutopilotRegister(const char name[], ShipAutopilotCreateFn fn);
PetscErrorCode ShipAutopilotCreate(Ship ship, ShipAutopilot *ap);
PetscErrorCode ShipAutopilotSetType(ShipAutopilot ap, const char name[]);
/* Pilot errors (the reference study's: with none, the perception of the current and the
   handling are perfect, otherwise both are wrong): the pilot perceives epsilon times the current
   as it was tau (s) seconds ago and plans with it, the helmsman applies epsilon times the
   planned rudder. Perfect: epsilon 1, tau 0. */
PetscErrorCode ShipAutopilotSetPilotErrors(ShipAutopilot ap, PetscReal epsilon, PetscReal tau);
/* The pilot errors the autopilot holds (default: perfect, epsilon 1, tau 0 s); either may be NULL. */
PetscErrorCode ShipAutopilotGetPilotErrors(ShipAutopilot ap, PetscReal *epsilon, PetscReal *tau);
PetscErrorCode ShipAutopilotSetRoute(ShipAutopilot ap, ShipRoute route);
/* Look-ahead distance of the destination point, m (default 6 L within [300 m, 800 m]). */
PetscErrorCode ShipAutopilotSetLookAhead(ShipAutopilot ap, PetscReal dist);
/* The look-ahead the autopilot steers with (after ShipAutopilotSetUp: the automatic one resolved). */
PetscErrorCode ShipAutopilotGetLookAhead(ShipAutopilot ap, PetscReal *dist);
/* Options (prefix -ap_): -ap_type, -ap_epsilon, -ap_tau, -ap_lookahead, -ap_newton_max_it. */
PetscErrorCode ShipAutopilotSetFromOptions(ShipAutopilot ap);
PetscErrorCode ShipAutopilotSetUp(ShipAutopilot ap);
PetscErrorCode ShipAutopilotDestroy(ShipAutopilot *ap);
/* The type the autopilot holds (borrowed): "los-pid" unless set. */
PetscErrorCode ShipAutopilotGetType(ShipAutopilot ap, const char **name);
/* Rudder order (rad) at the state st, given the current the ship has sampled (for the delay). */
PetscErrorCode ShipAutopilotCommand(ShipAutopilot ap, BogazCurrent cur, PetscReal n, const ShipState *st, PetscReal *delta_cmd);

typedef struct {
  PetscInt  manoeuvres;        /* rudder programs solved */
  PetscInt  newton_iterations; /* total */
  PetscInt  newton_damped;     /* solves that needed step damping */
  PetscInt  fallbacks;         /* Newton failures handed to the conventional controller */
  PetscInt  replans;           /* programs solved again during a manoeuvre under way */
  PetscInt  kept;              /* of those, programs kept as they were (their predicted miss was small) */
  PetscInt  retargets;         /* solves towards a further candidate destination after a failure */
  PetscReal max_residual;      /* largest final residual of a converged solve (non-dimensional) */
} ShipAutopilotStats;
PetscErrorCode ShipAutopilotGetStats(ShipAutopilot ap, ShipAutopilotStats *stats);

/* The study's rudder program: from state st with a uniform perceived current (east, north, m/s),
   find gamma1, gamma2 (rad) and T (s) so that the ship arrives at time T at the point dR (m, in
   the frame of the initial heading: forward, starboard) with heading change dphi (rad).
   Returns *converged and the iterations used; gamma = [gamma1, gamma2, T] holds the initial
   guess on entry (or all zero for the built-in guess). Collective on nothing. */
PetscErrorCode ShipRudderProgramSolve(Ship ship, PetscReal n, const ShipState *st, const PetscReal current[2], PetscReal dRx, PetscReal dRy,
                                      PetscReal dphi, PetscReal gamma[3], PetscBool *converged, PetscInt *its, PetscReal *residual);
/* The program orders gamma1 for the first SHIP_PROGRAM_SWITCH of T, then the counter-rudder
   gamma2 until T, then midships. A third rather than a half: a re-planning pilot sails only the
   start of each program, and with the switch at T/2 the programs put their effort into a
   counter-rudder that was never reached (the 200 m ships oscillated out of their lanes). */
#define SHIP_PROGRAM_SWITCH (1.0 / 3.0)
/* Rudder order of the program at time t after its start (rad). Pure. */
PetscReal ShipRudderProgram(const PetscReal gamma[3], PetscReal rudder_rate, PetscReal t);

/* ------------------------------------------------------------------------------------- */
/* Transits                                                                               */
/* ------------------------------------------------------------------------------------- */
typedef struct {
  PetscInt  index; /* line index (station or checkline) */
  PetscBool crossed;
  PetscReal t, x, y; /* crossing time and point */
  PetscReal along;   /* position along the line from its first vertex, m */
  PetscReal offset;  /* cross-track offset from the route there, m */
  ShipState state;   /* the ship's full state at the end of the control step in which the line was
                        crossed (a few seconds past the line; zero where not crossed): a failure run
                        (ShipFailureRun) can branch off the transit there */
} ShipCrossing;

typedef struct {
  PetscReal dt_out; /* track sampling interval, s (default 5) */
  PetscReal tmax;   /* s (default 3 h) */
  PetscReal offset; /* initial lateral offset from the route, m (starboard positive) */
  PetscReal speed;  /* calm-water speed, m/s (0: 8 kn southbound, 12 kn northbound) */
  PetscBool northbound;
  PetscReal s_start, s_end;  /* arc length range along the route, m (s_end < 0: the end) */
  PetscReal heading0;        /* initial heading, rad (NAN, the default: the route's heading there) */
  PetscReal speed0;          /* initial speed through the water, m/s (NAN, the default: the calm-water speed) */
  PetscReal dt_control;      /* interval of the autopilot's orders, s (default 2: one RK4 step of the ship) */
  PetscInt  stop_station;    /* end the transit (completed) once it has crossed this station of the
                                geometry (position in its list; -1, the default: at s_end only) */
  PetscReal clearance_floor; /* the closest approach to the shore is exact where it is at most this, m
                                (default: everywhere); above it, it may be reported too large. A
                                contact is found whatever the floor. */
} ShipTransitSpec;

typedef struct {
  PetscInt           ntrack;
  PetscReal         *track; /* 9 per sample: t, x, y, psi, stw, sog, delta, route offset, rudder order */
  ShipEvent          event; /* first contact, if any */
  PetscReal          min_clearance, min_clearance_x, min_clearance_y, min_clearance_t; /* closest approach to the shore */
  PetscReal          max_offset;                                                       /* largest |cross-track offset| from the route, m */
  PetscReal          lane_excess; /* largest |offset| minus the lane half-width (<= 0: stayed in lane) */
  PetscReal          lane_excess_s;
  PetscBool          completed; /* reached s_end */
  PetscReal          duration, n;
  PetscInt           nstation, ncheck;
  ShipCrossing      *station, *check;
  ShipAutopilotStats stats;
} ShipTransitResult;

PetscErrorCode ShipTransitSpecDefault(ShipTransitSpec *spec);
/* Lane half-width (m) at a route point: a quarter of the local width of the strait divided by
   two, i.e. a lane of a quarter of the width centred on the lane mid-line. */
PetscErrorCode ShipTransitLaneHalfWidth(BogazGeometry geom, PetscReal x, PetscReal y, PetscReal *half);
/* Sail one transit along route with the autopilot through cur; stations and checklines of geom
   are recorded where crossed (geom may be NULL). */
PetscErrorCode ShipTransitRun(Ship ship, ShipAutopilot ap, BogazCurrent cur, ShipRoute route, BogazGeometry geom, const ShipTransitSpec *spec,
                              ShipTransitResult *res);
PetscErrorCode ShipTransitResultReset(ShipTransitResult *res);

/* ------------------------------------------------------------------------------------- */
/* Failure runs: a ship that loses propulsion or steering, or fails to turn               */
/* ------------------------------------------------------------------------------------- */
typedef enum {
  SHIP_FAILURE_BLACKOUT         = 0,
  SHIP_FAILURE_RUDDER_STUCK     = 1,
  SHIP_FAILURE_RUDDER_HARD_OVER = 2,
  SHIP_FAILURE_NO_TURN          = 3
} ShipFailureType;
PETSC_EXTERN const char *const ShipFailureTypes[]; /* "blackout", "rudder_stuck", "rudder_hard_over", "no_turn" */
typedef struct {
  ShipFailureType type;
  PetscReal       n;           /* propeller revolutions before the failure, rps (the run's; default NAN: required but for a blackout) */
  PetscReal       side;        /* hard over: +1 starboard, -1 port; no turn: the side the route turns to (+1 starboard, -1 port) */
  PetscReal       engine_stop; /* rudder failures: s after the failure when the engine is stopped (propeller 0 from then
                                  on; default 75, the middle of failures.json's engine_stop_reaction_s; +inf: never) */
  PetscReal hold_from_s;       /* no turn: route arc length (m) at which the failure begins (the pilot should begin the turn there) */
  PetscReal hold;              /* no turn: s for which the heading the ship had when she reached hold_from_s is held; then the pilot
                                  orders hard over to `side` until her heading is within 5 deg of the autopilot's desired heading,
                                  and then the autopilot steers again (default 0) */
  PetscReal horizon;           /* s after the failure begins at which the run ends (default 900) */
  PetscReal s_end;             /* the run also ends when the ship passes this route arc length (m; < 0: not used, the default) */
  PetscReal dt_out;            /* track sampling interval, s (default 5) */
  PetscBool windage;           /* from the failure on, the ship feels the scenario's wind (default true) */
} ShipFailureSpec;
typedef struct {
  ShipEvent  event;  /* first contact, SHIP_EVENT_NONE if none before the end */
  PetscReal  t_fail; /* time (the state's clock) at which the failure began; NAN for a no-turn run that never reached hold_from_s */
  PetscInt   ntrack;
  PetscReal *track; /* SHIP_FAILURE_TRACK_COLS per sample: t - t_fail, x, y, psi, stw, sog, depth under midship (m, +inf without
                       depth), cross-track offset from the route (m) */
} ShipFailureResult;
#define SHIP_FAILURE_TRACK_COLS 8
/* Defaults of every member (type blackout). */
PetscErrorCode ShipFailureSpecDefault(ShipFailureSpec *spec);
/* Sail a failure from st0 through cur, in control steps of 2 s (shortened to land on the sample
   times, the engine stop and the end of the hold) as ShipTransitRun does.
   ap is a set-up autopilot on route with the run's pilot errors (a fresh one per run: the run
   changes its state); it may be NULL only for the rudder failures. st0 is the state at which the
   failure begins; for no_turn, the state from which the ship sails on normally with ap (propeller
   n) until her route arc length reaches hold_from_s, where the failure begins and the sample clock
   starts. Failures:
   - blackout: propeller 0 from st0 on; the pilot keeps steering with the rudder through ap (the
     rudder's force with the propeller stopped comes from the hull's own speed through the water,
     so steerage fades as she slows);
   - rudder_stuck: the rudder order stays at st0's actual rudder angle; propeller n until
     engine_stop, then 0;
   - rudder_hard_over: rudder order side x rudder_max; propeller n until engine_stop, then 0;
   - no_turn: as spec->hold says; propeller n throughout.
   The run ends at the first contact (ShipCheckContactBounded at every step; midship leaving the
   water is a ramming), at horizon, once the ship passes s_end, or when a hull point leaves the
   field through an open boundary (outside the water and more than SHIP_FAILURE_OPEN_EXIT from
   every wall: event SHIP_EVENT_NONE, she has left the modelled water). A no-turn run that meets
   the shore, the end of the route, s_end or 3 h of sailing before hold_from_s ends there with
   t_fail NAN and no samples (a contact then is in event). Samples every dt_out s from the failure
   and at the end.
   Windage (spec->windage, from the failure on, when the scenario has wind): the dead-ship drift of
   Sorgard & Vada (1998) as in OpenDrift's ShipDrift, ShipWindageLeeway, added as a drift velocity
   downwind to the water velocity the hull sees, with the wind of the scenario at the start of each
   control step. A dead ship then settles to current + leeway: this reproduces the force balance's
   steady drift, not its transient (the hull's own inertia and damping set how fast she settles),
   nor the turning of a drifting hull by the wind. The pilot does not perceive the leeway.
   Deterministic, bit-identical on rerun; not collective. Bad spec members are refused, naming
   the member. */
PetscErrorCode ShipFailureRun(Ship ship, ShipAutopilot ap, BogazCurrent cur, ShipRoute route, const ShipState *st0, const ShipFailureSpec *spec,
                              ShipFailureResult *res);
PetscErrorCode ShipFailureResultReset(ShipFailureResult *res);
/* A hull point outside the water at least this far from every wall (m) has left through an open boundary. */
#define SHIP_FAILURE_OPEN_EXIT 100.0

/* Leeway of a dead ship relative to the water over the wind speed at 10 m (Sorgard & Vada 1998, as
   in OpenDrift's ShipDrift; data/bosphorus/failures.json, member "windage"): from the balance
   1/2 rho_air C_f L (H - T) U10^2 = 1/2 rho_w C_d L T u^2, u / U10 = sqrt(rho_air C_f (H - T) /
   (rho_w C_d T)), C_f piecewise linear in the exposed height H - T (m), C_d in 2 T / L. L and T in
   m, exposed = H - T in m (>= 0). Pure. */
PetscErrorCode ShipWindageLeeway(PetscReal L, PetscReal T, PetscReal exposed, PetscReal *ratio);
/* Exposed height H - T (m) the failure runs assume for a ship: SHIP_WINDAGE_EXPOSED x L (her
   particulars hold no depth or superstructure; vessel/README.md, "Failure runs"), and her leeway
   ratio from ShipWindageLeeway; either may be NULL. */
#define SHIP_WINDAGE_EXPOSED 0.08
PetscErrorCode ShipGetWindage(Ship ship, PetscReal *exposed, PetscReal *ratio);

#if defined(__cplusplus)
}
#endif
#endif

/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bogaz risk module: traffic description, position distributions on checklines, casualty model. */
#ifndef BOGAZ_RISK_H
#define BOGAZ_RISK_H

#include <petscsys.h>

#if defined(__cplusplus)
extern "C" {
#endif

/* ------------------------------------------------------------------------------------- */
/* One-dimensional distributions of the traffic description                              */
/* ------------------------------------------------------------------------------------- */
typedef enum { RISK_DIST_NORMAL = 0, RISK_DIST_UNIFORM = 1, RISK_DIST_HISTOGRAM = 2, RISK_DIST_FIXED = 3 } RiskDistType;

/* A distribution on [lo, hi]: a normal truncated to [lo, hi] (renormalised), a uniform, a
   histogram (piecewise-constant density on edges with bin probabilities), or one fixed value. */
typedef struct {
  RiskDistType type;
  PetscReal    mean, sd;   /* normal */
  PetscReal    lo, hi;     /* support */
  PetscInt     nbin;       /* histogram */
  PetscReal   *edges;      /* nbin+1 */
  PetscReal   *prob;       /* nbin, sum 1 */
} RiskDist;

/* Cumulative distribution F(x) on the support (0 below lo, 1 above hi). Pure. */
PetscReal RiskDistCDF(const RiskDist *d, PetscReal x);
/* Inverse cumulative distribution for u in [0, 1]. Pure. */
PetscReal RiskDistQuantile(const RiskDist *d, PetscReal u);
/* Cut the support into n bins (the histogram's own bins if n <= 0 and the distribution is a
   histogram; equal-width bins otherwise): edges[n+1], masses[n] (sum 1), nodes[n] (the mean of
   the distribution inside each bin). Arrays are allocated with PetscMalloc. */
PetscErrorCode RiskDistBins(const RiskDist *d, PetscInt n, PetscInt *nout, PetscReal **edges, PetscReal **mass,
                            PetscReal **node);
PetscErrorCode RiskDistDestroy(RiskDist *d);

/* ------------------------------------------------------------------------------------- */
/* Traffic description (JSON, format "bogaz-traffic" version 1; see README)               */
/* ------------------------------------------------------------------------------------- */
#define RISK_TRAFFIC_FORMAT_VERSION 1
enum { RISK_NORTH = 0, RISK_SOUTH = 1 };

typedef struct {
  char      name[128];
  PetscReal transits_per_year;   /* Q, all directions */
  PetscReal share[2];            /* share of Q northbound, southbound (sum 1) */
  RiskDist  loa;                 /* LOA, m (within 50-200 m) */
  RiskDist  entrance[2];         /* lateral offset from the lane mid-line at the entrance, m, starboard positive */
  RiskDist  epsilon;             /* handling error (1 = perfect) */
  RiskDist  tau;                 /* delay error, s (0 = perfect) */
  PetscReal speed_kn[2];         /* calm-water speeds, kn */
  PetscInt  ntype;
  char      type_name[8][32];
  PetscReal type_share[8];       /* sum 1 */
  PetscReal causation[4];        /* head-on, overtaking, crossing/bend, powered grounding */
  PetscReal check_interval_s;    /* mean time between position checks (IWRAP category II grounding) */
} RiskTraffic;

enum { RISK_CAUSE_HEAD_ON = 0, RISK_CAUSE_OVERTAKING = 1, RISK_CAUSE_BEND = 2, RISK_CAUSE_GROUNDING = 3 };

/* Read and validate a traffic file: every error names the file and the member. Not collective. */
PetscErrorCode RiskTrafficLoad(const char path[], RiskTraffic *traffic);
/* Set Q (scaling studies); must be positive and finite. */
PetscErrorCode RiskTrafficSetTransits(RiskTraffic *traffic, PetscReal q);
PetscErrorCode RiskTrafficDestroy(RiskTraffic *traffic);

/* ------------------------------------------------------------------------------------- */
/* Position distributions on a line (a checkline or a station)                           */
/* ------------------------------------------------------------------------------------- */
/* Probability mass on uniform cells of width h covering [x0, x0 + n h] along a line (m from its
   first end), plus the mass that fell below and above that range. Within a cell the density is
   uniform. The total mass is the probability that a ship of the population crosses the line. */
typedef struct _p_RiskDensity *RiskDensity;

typedef enum { RISK_SHAPE_CONSTANT = 0, RISK_SHAPE_LINEAR = 1, RISK_SHAPE_GAUSSIAN = 2 } RiskShape;
/* Shape function by name ("constant", "linear", "gaussian"); error for an unknown name. */
PetscErrorCode RiskShapeFromName(const char name[], RiskShape *shape);
const char    *RiskShapeName(RiskShape shape);

PetscErrorCode RiskDensityCreate(PetscReal x0, PetscReal length, PetscReal h, RiskDensity *dens);
PetscErrorCode RiskDensityDestroy(RiskDensity *dens);
PetscErrorCode RiskDensityZero(RiskDensity dens);
/* Add mass m spread by a shape function centred at x with half-width w (m), w being half the
   spacing of neighbouring nodes: constant = uniform on [x-w, x+w] (the study's choice);
   linear = the hat on [x-2w, x+2w] (a sum of such hats interpolates the nodal densities
   linearly); gaussian = normal with standard deviation w. w = 0 puts the mass in the cell of
   x. Cell masses are exact integrals of the shape, so mass is conserved to round-off. */
PetscErrorCode RiskDensityAddKernel(RiskDensity dens, RiskShape shape, PetscReal x, PetscReal w, PetscReal m);
/* Add mass with a uniform density on [a, b] (exact cell integrals). */
PetscErrorCode RiskDensityAddUniform(RiskDensity dens, PetscReal a, PetscReal b, PetscReal m);
/* dens += alpha * other (same grid). */
PetscErrorCode RiskDensityAXPY(RiskDensity dens, PetscReal alpha, RiskDensity other);
PetscErrorCode RiskDensityGetGrid(RiskDensity dens, PetscReal *x0, PetscReal *h, PetscInt *n);
/* Borrowed cell masses (n) and the masses below and above the grid. */
PetscErrorCode RiskDensityGetMasses(RiskDensity dens, const PetscReal **mass, PetscReal *below, PetscReal *above);
/* Total mass, mean and standard deviation of the part on the grid. */
PetscErrorCode RiskDensityMoments(RiskDensity dens, PetscReal *total, PetscReal *mean, PetscReal *sd);
/* Mass in [a, b] (exact for the cell-uniform density). */
PetscReal RiskDensityMassIn(RiskDensity dens, PetscReal a, PetscReal b);
/* Probability that a ship drawn from N and one drawn from S (independent) pass within d of
   each other on the line: sum over cells of the exact double integral of the cell-uniform
   densities over |x - X| < d. O(n). Both densities must share the grid. */
PetscReal RiskDensityOverlap(RiskDensity N, RiskDensity S, PetscReal d);

#if defined(__cplusplus)
}
#endif
#endif

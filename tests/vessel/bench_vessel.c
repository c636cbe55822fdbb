/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark: simulated ship-seconds per wall-second for the bare model in the sampled Bosphorus field and for a full transit with the autopilot. */
#include "scenario_analytic.h"

#include <time.h>

static double Now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static PetscErrorCode Run(void)
{
  BogazGeometry     geom;
  BogazMesh         mesh;
  BogazCurrent      cur;
  ScenarioSpec      s;
  PetscReal        *u, *v, *ue, *ve, n;
  Ship              ship;
  ShipState         st;
  PetscBool         out;
  const BogazLine  *line;
  double            t0, wall;
  const char       *file = "vessel-bench.h5";

  PetscFunctionBegin;
  PetscCall(BosphorusMesh(40, &geom, &mesh));
  PetscCall(AnalyticCurrent(mesh, geom, 0.35, &u, &v, &ue, &ve, NULL));
  PetscCall(PetscMemzero(&s, sizeof(s)));
  PetscCall(PetscStrncpy(s.name, "deta_+0.350", sizeof(s.name)));
  s.delta_eta = 0.35, s.u[0] = u, s.v[0] = v, s.ue[0] = ue, s.ve[0] = ve;
  PetscCall(ScenarioFileWrite(mesh, file, 1, &s));
  PetscCall(PetscFree4(u, v, ue, ve));
  PetscCall(BogazCurrentCreateFromScenario(PETSC_COMM_WORLD, file, 0.35, &cur));
  PetscCall(BogazGeometryGetRoute(geom, "southbound", &line));
  /* bare model: a 150 m ship drifting down the strait with a small rudder, RK4 at its automatic step */
  PetscCall(ShipCreate(PETSC_COMM_WORLD, &ship));
  PetscCall(ShipSetLOA(ship, 150));
  PetscCall(ShipSetUp(ship));
  PetscCall(ShipPropellerForSpeed(ship, 4.1, &n));
  {
    double sim = 0;
    t0 = Now();
    for (int rep = 0; rep < 20; rep++) {
      PetscReal psi = PetscAtan2Real(line->xy[2 * 40] - line->xy[2 * 30], line->xy[2 * 40 + 1] - line->xy[2 * 30 + 1]);
      PetscCall(ShipStateInit(ship, cur, 0, line->xy[2 * 30], line->xy[2 * 30 + 1], psi, 4.1, &st));
      PetscCall(ShipAdvance(ship, cur, n, 0.01 * (rep % 3 - 1), 200, &st, &out));
      sim += st.t;
    }
    wall = Now() - t0;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "bare model in the sampled Bosphorus field: %.3g ship-seconds per wall-second (%.0f s simulated in %.3f s)\n", sim / wall, sim, wall));
  }
  /* full southbound transit with the study autopilot and with LOS-PID */
  for (int k = 0; k < 2; k++) {
    ShipAutopilot     ap;
    ShipRoute         route;
    ShipTransitSpec   spec;
    ShipTransitResult r;
    PetscCall(ShipRouteCreate(line->n, line->xy, &route));
    PetscCall(ShipAutopilotCreate(ship, &ap));
    PetscCall(ShipAutopilotSetType(ap, k ? "los-pid" : "study"));
    PetscCall(ShipAutopilotSetRoute(ap, route));
    PetscCall(ShipAutopilotSetUp(ap));
    PetscCall(ShipTransitSpecDefault(&spec));
    spec.northbound = PETSC_FALSE;
    t0              = Now();
    PetscCall(ShipTransitRun(ship, ap, cur, route, geom, &spec, &r));
    wall = Now() - t0;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "transit with %-7s: %.3g ship-seconds per wall-second (%.0f s simulated in %.3f s, %s)\n", k ? "los-pid" : "study", r.duration / wall, (double)r.duration, wall, r.completed ? "completed" : "stopped"));
    PetscCall(ShipTransitResultReset(&r));
    PetscCall(ShipAutopilotDestroy(&ap));
    PetscCall(ShipRouteDestroy(&route));
  }
  PetscCall(ShipDestroy(&ship));
  PetscCall(BogazCurrentDestroy(&cur));
  PetscCall(BogazMeshDestroy(&mesh));
  PetscCall(BogazGeometryDestroy(&geom));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(Run());
  PetscCall(PetscFinalize());
  return 0;
}

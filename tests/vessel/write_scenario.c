/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Write the analytic Bosphorus scenario file used by the command-line tests: delta_eta +0.350 and
   +0.100 m; with --event also -0.200 m and a transient "event_test" that holds +0.35 m for 3 h,
   turns to -0.20 m by 4 h and holds it to 12 h (the analytic fields of those delta eta). */
#include "scenario_analytic.h"

#include <stdio.h>
#include <string.h>

int main(int argc, char **argv)
{
  BogazGeometry   geom;
  BogazMesh       mesh;
  ScenarioSpec    s[4];
  PetscReal      *f[3][4];
  const PetscReal de[3] = {0.35, 0.10, -0.20}, lev_t[4] = {0, 10800, 14400, 43200}, lev_de[4] = {0.35, 0.35, -0.20, -0.20};
  const PetscInt  lev_f[4] = {0, 0, 2, 2};
  PetscBool       event;
  PetscInt        nf, ns;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  if (argc < 2 || (argc > 2 && strcmp(argv[2], "--event"))) {
    fprintf(stderr, "usage: write_scenario OUT.h5 [--event]\n");
    return 2;
  }
  event = (PetscBool)(argc > 2);
  nf    = event ? 3 : 2;
  PetscCall(BosphorusMesh(40, &geom, &mesh));
  PetscCall(PetscMemzero(s, sizeof(s)));
  for (PetscInt k = 0; k < nf; k++) {
    PetscCall(AnalyticCurrent(mesh, geom, de[k], &f[k][0], &f[k][1], &f[k][2], &f[k][3], NULL));
    PetscCall(PetscSNPrintf(s[k].name, sizeof(s[k].name), "deta_%+.3f", (double)de[k]));
    s[k].delta_eta = de[k];
    s[k].u[0] = f[k][0], s[k].v[0] = f[k][1], s[k].ue[0] = f[k][2], s[k].ve[0] = f[k][3];
  }
  ns = nf;
  if (event) {
    ScenarioSpec *e = &s[ns++];
    PetscCall(PetscStrncpy(e->name, "event_test", sizeof(e->name)));
    e->delta_eta  = lev_de[0];
    e->nlev       = 4;
    e->level_deta = lev_de;
    for (PetscInt k = 0; k < 4; k++) {
      e->time[k] = lev_t[k];
      e->u[k] = f[lev_f[k]][0], e->v[k] = f[lev_f[k]][1], e->ue[k] = f[lev_f[k]][2], e->ve[k] = f[lev_f[k]][3];
    }
  }
  PetscCall(ScenarioFileWrite(mesh, argv[1], ns, s));
  for (PetscInt k = 0; k < nf; k++) PetscCall(PetscFree4(f[k][0], f[k][1], f[k][2], f[k][3]));
  PetscCall(BogazMeshDestroy(&mesh));
  PetscCall(BogazGeometryDestroy(&geom));
  PetscCall(PetscFinalize());
  return 0;
}

/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Write the analytic Bosphorus scenario file (delta_eta +0.350 and +0.100 m) used by the command-line tests. */
#include "scenario_analytic.h"

#include <stdio.h>

int main(int argc, char **argv)
{
  BogazGeometry geom;
  BogazMesh     mesh;
  ScenarioSpec  s[2];
  PetscReal    *f[2][4];
  const PetscReal de[2] = {0.35, 0.10};

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  if (argc < 2) {
    fprintf(stderr, "usage: write_scenario OUT.h5\n");
    return 2;
  }
  PetscCall(BosphorusMesh(40, &geom, &mesh));
  PetscCall(PetscMemzero(s, sizeof(s)));
  for (int k = 0; k < 2; k++) {
    PetscCall(AnalyticCurrent(mesh, geom, de[k], &f[k][0], &f[k][1], &f[k][2], &f[k][3], NULL));
    PetscCall(PetscSNPrintf(s[k].name, sizeof(s[k].name), "deta_%+.3f", (double)de[k]));
    s[k].delta_eta = de[k];
    s[k].u[0] = f[k][0], s[k].v[0] = f[k][1], s[k].ue[0] = f[k][2], s[k].ve[0] = f[k][3];
  }
  PetscCall(ScenarioFileWrite(mesh, argv[1], 2, s));
  for (int k = 0; k < 2; k++) PetscCall(PetscFree4(f[k][0], f[k][1], f[k][2], f[k][3]));
  PetscCall(BogazMeshDestroy(&mesh));
  PetscCall(BogazGeometryDestroy(&geom));
  PetscCall(PetscFinalize());
  return 0;
}

/* SPDX-License-Identifier: GPL-3.0-or-later */
/* swe-mesh: build the quality triangle mesh of a strait's water area and write it to HDF5 + XDMF. */
#include "bogaz_mesh.h"
#include "bogaz_support.h"

#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef BOGAZ_DATADIR
#define BOGAZ_DATADIR "data"
#endif

static const struct option longopts[] = {
  {"geometry", required_argument, NULL, 'g'}, {"resolution", required_argument, NULL, 'r'},
  {"max-size", required_argument, NULL, 'm'}, {"min-angle", required_argument, NULL, 'a'},
  {"lloyd", required_argument, NULL, 'l'},    {"max-nodes", required_argument, NULL, 'n'},
  {"out", required_argument, NULL, 'o'},      {"check", required_argument, NULL, 'c'},
  {"help", no_argument, NULL, 'h'},           {NULL, 0, NULL, 0},
};

static void Usage(FILE *fp)
{
  BogazMeshParams p;

  if (BogazMeshParamsDefault(&p)) return;
  fprintf(fp,
          "Usage: swe-mesh [OPTIONS] [PETSc options]\n"
          "Mesh a strait's water area (CGAL constrained Delaunay refinement) and write it to HDF5.\n\n"
          "  --geometry DIR     strait folder (default %s/bosphorus)\n"
          "  --resolution M     element size in the narrowest cross-section, m (default: strait.json's\n"
          "                     mesh_resolution_m, else %g)\n"
          "  --max-size M       largest element size, m (default 4 x resolution)\n"
          "  --min-angle DEG    minimum-angle bound of the refinement (default %g)\n"
          "  --lloyd N          Lloyd smoothing iterations (default %" PetscInt_FMT ")\n"
          "  --max-nodes N      refuse meshes above N nodes (default %d)\n"
          "  --out FILE         output mesh file (default NAME-mesh.h5, NAME the strait folder's name: bosphorus-mesh.h5;\n"
          "                     an .xdmf is written beside it)\n"
          "  --check FILE       read and validate a mesh (or scenario) file and print its summary\n"
          "  --help             this text\n"
          "PETSc options (single dash) pass through, e.g. -info, -log_view; -bogaz_mesh_curved_walls 0 meshes the water\n"
          "polygon's straight walls instead of the default curve through its vertices.\n",
          BOGAZ_DATADIR, BOGAZ_MESH_DEFAULT_RESOLUTION, (double)p.min_angle_deg, p.lloyd_iterations, BOGAZ_MESH_DEFAULT_MAX_NODES);
}

/* What a user checks of a mesh: sizes, tags, quality, area, depth, provenance. */
static PetscErrorCode Summary(BogazMesh mesh, const char *path)
{
  PetscInt         nv, nt, nb, nreg, count[4] = {0, 0, 0, 0};
  BogazMeshQuality q;
  const PetscInt  *btag;
  const PetscReal *depth;
  const char      *crs, *prov;

  PetscFunctionBegin;
  PetscCall(BogazMeshGetQuality(mesh, &q));
  PetscCall(BogazMeshGetSizes(mesh, &nv, &nt, &nb));
  PetscCall(BogazMeshGetBoundary(mesh, NULL, &btag));
  PetscCall(BogazMeshGetDepth(mesh, &depth));
  PetscCall(BogazMeshGetRegions(mesh, &nreg, NULL, NULL));
  PetscCall(BogazMeshGetInfo(mesh, &crs, &prov));
  for (PetscInt e = 0; e < nb; e++) count[btag[e]]++;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                        "  %s: nodes %" PetscInt_FMT ", triangles %" PetscInt_FMT ", boundary edges %" PetscInt_FMT " (wall %" PetscInt_FMT
                        ", open-north %" PetscInt_FMT ", open-south %" PetscInt_FMT "), regions %" PetscInt_FMT ", CRS %s\n",
                        path, nv, nt, nb, count[1], count[2], count[3], nreg, crs));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "  minimum angle %.2f deg, maximum angle %.2f deg, edges %.1f-%.1f m (mean %.1f m)\n",
                        (double)q.min_angle_deg, (double)q.max_angle_deg, (double)q.min_edge, (double)q.max_edge, (double)q.mean_edge));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "  water area %.4f km^2\n", (double)q.area / 1e6));
  if (depth) {
    PetscReal dmin = PETSC_MAX_REAL, dmax = 0;
    for (PetscInt i = 0; i < nv; i++) {
      dmin = PetscMin(dmin, depth[i]);
      dmax = PetscMax(dmax, depth[i]);
    }
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "  depth %.1f-%.1f m\n", (double)dmin, (double)dmax));
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "  provenance: %s\n", prov));
  PetscFunctionReturn(0);
}

static PetscErrorCode Run(int argc, char **argv)
{
  char            geometry[PETSC_MAX_PATH_LEN] = BOGAZ_DATADIR "/bosphorus", out[PETSC_MAX_PATH_LEN] = "", prov[1024], check[PETSC_MAX_PATH_LEN] = "";
  PetscReal       res = -1, maxsize = -1, area; /* -1: the strait's defaults */
  PetscInt        maxnodes = BOGAZ_MESH_DEFAULT_MAX_NODES;
  BogazMeshParams params;
  BogazGeometry   geom;
  BogazMesh       mesh;
  BogazStraitSize ss;
  const BogazPolygon *water;
  double              t0;
  int                 c;

  PetscFunctionBegin;
  PetscCall(BogazMeshParamsDefault(&params));
  optind = 1;
  opterr = 0; /* unknown options are reported below, in the tool's own words */
  while ((c = getopt_long(argc, argv, ":h", longopts, NULL)) != -1) {
    switch (c) {
    case 'g': PetscCall(PetscStrncpy(geometry, optarg, sizeof(geometry))); break;
    case 'r': PetscCall(BogazParseReal("--resolution", optarg, 1, 1e4, &res)); break;
    case 'm': PetscCall(BogazParseReal("--max-size", optarg, 1, 1e5, &maxsize)); break;
    case 'a': PetscCall(BogazParseReal("--min-angle", optarg, 1, 30, &params.min_angle_deg)); break;
    case 'l': PetscCall(BogazParseInt("--lloyd", optarg, 0, 1000, &params.lloyd_iterations)); break;
    case 'n': PetscCall(BogazParseInt("--max-nodes", optarg, 100, 100000000, &maxnodes)); break;
    case 'o': PetscCall(PetscStrncpy(out, optarg, sizeof(out))); break;
    case 'c': PetscCall(PetscStrncpy(check, optarg, sizeof(check))); break;
    case 'h': Usage(stdout); PetscFunctionReturn(0);
    case ':': SETERRQ(PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "option %s needs a value (see swe-mesh --help)", argv[optind - 1]);
    default: SETERRQ(PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "unknown option %s (see swe-mesh --help)", argv[optind - 1]);
    }
  }
  PetscCheck(optind == argc, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "unexpected argument '%s' (see swe-mesh --help)", argv[optind]);
  if (!out[0]) PetscCall(BogazStraitFileName(geometry, "-mesh.h5", out, sizeof(out)));
  if (check[0]) {
    PetscCall(BogazMeshLoad(PETSC_COMM_WORLD, check, &mesh));
    PetscCall(Summary(mesh, check));
    PetscCall(BogazMeshDestroy(&mesh));
    PetscFunctionReturn(0);
  }

  t0 = BogazToolWallTime();
  PetscCall(BogazGeometryLoad(PETSC_COMM_WORLD, geometry, &geom));
  if (res < 0) PetscCall(BogazGeometryGetDefaultResolution(geom, &res));
  if (maxsize < 0) maxsize = 4 * res;
  PetscCheck(maxsize >= res, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "--max-size %g m is below --resolution %g m", (double)maxsize, (double)res);
  PetscCall(BogazGeometryGetWater(geom, &water));
  area = BogazPolygonArea(water);
  PetscCall(PetscSNPrintf(prov, sizeof(prov), "swe-mesh: geometry %s, resolution %.1f m, max size %.1f m, min angle %.2f deg, Lloyd %" PetscInt_FMT,
                          geometry, (double)res, (double)maxsize, (double)params.min_angle_deg, params.lloyd_iterations));
  PetscCall(BogazMeshCreateFromGeometry(PETSC_COMM_WORLD, geom, res, maxsize, params.min_angle_deg, params.lloyd_iterations, maxnodes, prov, &mesh));
  PetscCall(BogazMeshSave(mesh, out));
  PetscCall(BogazStraitSizeSetUp(geom, res, maxsize, &ss)); /* the narrowest width, for the report */
  PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                        "swe-mesh: %s, resolution %.1f m in the narrowest section (%.0f m wide), max size %.1f m, polygon area %.4f km^2\n", geometry,
                        (double)res, (double)ss.min_width, (double)maxsize, (double)area / 1e6));
  PetscCall(Summary(mesh, out));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "  seconds %.2f\n", BogazToolWallTime() - t0));
  PetscCall(BogazMeshDestroy(&mesh));
  PetscCall(BogazGeometryDestroy(&geom));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv) { return BogazToolMain(argc, argv, longopts, "swe-mesh", "swe-mesh: mesh a strait (see swe-mesh --help)", Run); }

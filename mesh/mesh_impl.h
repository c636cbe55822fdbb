/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private definitions shared by the files of the mesh module. */
#ifndef BOGAZ_MESH_IMPL_H
#define BOGAZ_MESH_IMPL_H

#include "bogaz_mesh.h"

struct _p_BogazMesh {
  MPI_Comm   comm;
  PetscInt   nv, nt, nb, ne;
  PetscReal *xy;    /* 2*nv */
  PetscInt  *tri;   /* 3*nt, counter-clockwise */
  PetscInt  *nbr;   /* 3*nt, neighbour opposite local vertex, -1 on the boundary */
  PetscInt  *bedge; /* 2*nb, water on the left */
  PetscInt  *btag;  /* nb */
  PetscInt  *edge;  /* 2*ne, built with nbr */
  PetscInt  *tedge; /* 3*nt */
  PetscReal *depth; /* nv or NULL */
  PetscInt   nregion;
  PetscInt  *tregion; /* nt or NULL */
  char     **rname;   /* nregion names */
  char       crs[256];
  char      *provenance;
};

/* Derive neighbours and unique edges from the triangles; checks that the mesh is a manifold
   (no edge shared by more than two triangles) and that the boundary edges given are exactly
   the edges with one triangle. */
PetscErrorCode BogazMeshBuildTopology_Private(BogazMesh mesh);
/* Set the region count, region per triangle (nt values, -1: none) and names (all copied). */
PetscErrorCode BogazMeshSetRegions_Private(BogazMesh mesh, PetscInt nregion, const PetscInt tregion[], const char *const names[]);
/* The "location" attribute of a field dataset: "node", "edge" or "cell". */
const char *BogazFieldLocationName_Private(BogazFieldLocation loc);
/* XDMF of meshes and scenario files: the Topology and Geometry of the mesh stored in h5name, indented
   by indent spaces (0 if a write failed); closing the Domain and committing the file, or discarding
   it with an error when any write failed. */
int            BogazXDMFWriteMesh_Private(FILE *fp, BogazMesh mesh, const char h5name[], int indent);
PetscErrorCode BogazXDMFCommit_Private(FILE **fp, const char tmp[], const char xdmf_path[], int ok);

#include "cgal_bridge.h"

/* Twice the signed area of the triangle abc: positive when it is counter-clockwise. */
static inline PetscReal BogazOrient_Private(const PetscReal a[2], const PetscReal b[2], const PetscReal c[2])
{
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}
/* Segment-segment proper or touching intersection (used by polygon validation). */
PetscBool BogazSegmentsIntersect_Private(const PetscReal a[2], const PetscReal b[2], const PetscReal c[2], const PetscReal d[2]);
/* Point in polygon with holes (even-odd over all rings). */
PetscBool BogazPolygonContains_Private(const BogazPolygon *poly, PetscReal x, PetscReal y);

/* Geometry internals needed by the depth model. */
PetscErrorCode BogazGeometryDepthAt_Private(BogazGeometry geom, PetscReal x, PetscReal y, PetscReal d_wall, PetscReal *depth);

#endif

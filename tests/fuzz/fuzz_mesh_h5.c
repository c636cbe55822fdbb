/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Fuzz target: the mesh file validator on mutated copies of a valid mesh file. */
#include "bogaz_mesh.h"
#include "fuzz_common.h"

#include <string.h>

static char     path[256], good[256];
static uint8_t *blob;
static size_t   nblob;

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
  BogazPolygon   *poly;
  PetscInt        n = 4;
  BogazMeshParams p;
  BogazMesh       mesh;
  FILE           *fp;
  (void)argc;
  (void)argv;
  FuzzInit();
  snprintf(path, sizeof(path), "/tmp/bogaz-fuzz-mesh-%d.h5", (int)getpid());
  snprintf(good, sizeof(good), "/tmp/bogaz-fuzz-good-%d.h5", (int)getpid());
  if (BogazPolygonCreate(1, &n, &poly)) abort();
  {
    PetscReal v[8] = {0, 0, 300, 0, 300, 100, 0, 100};
    memcpy(poly->xy, v, sizeof(v));
  }
  poly->tag[1] = BOGAZ_BC_OPEN_NORTH;
  poly->tag[3] = BOGAZ_BC_OPEN_SOUTH;
  BogazPolygonValidate(poly);
  BogazMeshParamsDefault(&p);
  p.size = 40;
  if (BogazMeshCreateFromPolygon(PETSC_COMM_SELF, poly, &p, &mesh) || BogazMeshSave(mesh, good)) abort();
  BogazMeshDestroy(&mesh);
  BogazPolygonDestroy(&poly);
  fp = fopen(good, "rb");
  fseek(fp, 0, SEEK_END);
  nblob = (size_t)ftell(fp);
  fseek(fp, 0, SEEK_SET);
  blob = (uint8_t *)malloc(nblob);
  if (fread(blob, 1, nblob, fp) != nblob) abort();
  fclose(fp);
  return 0;
}

/* The input is a list of 4-byte patches (3-byte offset, 1-byte value) applied to the valid file,
   so that mutations reach the datasets' contents as well as HDF5's own structures. */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  uint8_t  *copy = (uint8_t *)malloc(nblob);
  BogazMesh mesh = NULL;
  memcpy(copy, blob, nblob);
  for (size_t k = 0; k + 4 <= size; k += 4) {
    size_t off = ((size_t)data[k] << 16 | (size_t)data[k + 1] << 8 | data[k + 2]) % nblob;
    copy[off]  = data[k + 3];
  }
  FuzzWrite(path, copy, size % 4 == 1 ? nblob / 2 : nblob); /* some inputs also truncate */
  free(copy);
  if (!BogazMeshLoad(PETSC_COMM_SELF, path, &mesh)) {
    BogazMeshQuality q;
    BogazMeshGetQuality(mesh, &q);
  }
  BogazMeshDestroy(&mesh);
  return 0;
}

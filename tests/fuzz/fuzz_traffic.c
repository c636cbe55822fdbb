/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Fuzz target: the traffic description reader. */
#include "bogaz_risk.h"
#include "fuzz_common.h"

static char path[256];

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
  (void)argc;
  (void)argv;
  FuzzInit();
  snprintf(path, sizeof(path), "/tmp/bogaz-fuzz-traffic-%d.json", (int)getpid());
  return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  RiskTraffic T;
  FuzzWrite(path, data, size);
  if (!RiskTrafficLoad(path, &T)) {
    /* a traffic that loads must give usable distributions */
    PetscInt   n;
    PetscReal *e, *m, *x;
    if (!RiskDistBins(&T.loa, 4, &n, &e, &m, &x)) PetscFree3(e, m, x);
    (void)RiskDistQuantile(&T.epsilon, 0.3);
  }
  RiskTrafficDestroy(&T);
  return 0;
}

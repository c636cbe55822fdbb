/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Fuzz target: the event file reader of swe-solve (solver/event.c). */
#include "bogaz_solver.h"
#include "fuzz_common.h"

#include <math.h>
#include <string.h>

static char path[256];

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
  (void)argc;
  (void)argv;
  FuzzInit();
  snprintf(path, sizeof(path), "/tmp/bogaz-fuzz-event-%d.txt", (int)getpid());
  return 0;
}

static const char name_chars[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-";

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  SweEvent *ev = NULL;

  FuzzWrite(path, data, size);
  if (!SweEventLoad(PETSC_COMM_SELF, path, &ev)) {
    /* an event that loads is what FORMAT.md promises: two or more rows, increasing finite times,
       forcing in range, a plain name, a step count TS can march */
    PetscReal lo = PETSC_MAX_REAL, hi = -PETSC_MAX_REAL, span;
    size_t    nl = strlen(ev->name);
    if (ev->n < 2 || !(ev->dt > 0) || !(ev->output_every > 0) || !isfinite(ev->eta_south)) abort();
    if (nl < 1 || nl > 48 || strspn(ev->name, name_chars) != nl) abort();
    for (PetscInt i = 0; i < ev->n; i++) {
      if (!isfinite(ev->t[i]) || !(fabs(ev->deta[i]) <= 2) || !(ev->wind[i] >= 0 && ev->wind[i] <= 60) || !(fabs(ev->wind_from[i]) <= 360)) abort();
      if (i && !(ev->t[i] > ev->t[i - 1])) abort();
      lo = PetscMin(lo, ev->deta[i]);
      hi = PetscMax(hi, ev->deta[i]);
    }
    span = ev->t[ev->n - 1] - ev->t[0];
    if (!(span / ev->dt <= 1e6) || SweEventOutputCount(ev) < 1) abort();
    /* the forcing between, before and after the rows stays within the rows' range */
    for (int k = -1; k <= 5; k++) {
      PetscReal t = ev->t[0] + span * k / 4.0, d, w, f;
      SweEventEvaluate(ev, t, &d, &w, &f);
      if (!(d >= lo - 1e-12 && d <= hi + 1e-12) || !(w >= 0 && w <= 60) || !isfinite(f)) abort();
    }
  }
  SweEventDestroy(&ev);
  return 0;
}

/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shared set-up of the libFuzzer targets: PETSc once, errors returned quietly, scratch files. */
#ifndef BOGAZ_FUZZ_COMMON_H
#define BOGAZ_FUZZ_COMMON_H

#include <petscsys.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

/* PETSc without its signal handler (the fuzzer owns the signals); every error is returned to
   the caller without printing: a bad input must come back as an error code, never a crash. */
static void FuzzInit(void)
{
  static int done = 0;
  if (done) return;
  done = 1;
  setenv("PETSC_OPTIONS", "-no_signal_handler", 1);
  if (PetscInitializeNoArguments()) abort();
  if (PetscPushErrorHandler(PetscReturnErrorHandler, NULL)) abort();
}

/* Write data to path; abort on I/O failure (a harness fault, not a finding). */
static void FuzzWrite(const char *path, const uint8_t *data, size_t size)
{
  FILE *fp = fopen(path, "wb");
  if (!fp) abort();
  if (size && fwrite(data, 1, size, fp) != size) abort();
  fclose(fp);
}

#endif

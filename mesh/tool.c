/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Command-line support shared by the bogaz tools: argument split, error reporting, strict number parsing. */
#include "bogaz_mesh.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char tool_name[64] = "bogaz";

static const struct option *FindLong(const struct option *opts, const char *arg)
{
  size_t n = strcspn(arg, "=");
  for (; opts && opts->name; opts++)
    if (strlen(opts->name) == n && !strncmp(opts->name, arg, n)) return opts;
  return NULL;
}

int BogazToolSplitArgs(int argc, char **argv, const struct option *longopts, int *targc, char ***targv, int *pargc, char ***pargv)
{
  char **t = (char **)calloc((size_t)argc + 1, sizeof(char *)), **p = (char **)calloc((size_t)argc + 1, sizeof(char *));
  int    nt = 0, np = 0;

  if (!t || !p) {
    free(t);
    free(p);
    return 1;
  }
  t[nt++] = argv[0];
  p[np++] = argv[0];
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (!strncmp(a, "--", 2) && a[2]) {
      const struct option *o = FindLong(longopts, a + 2);
      t[nt++]                = argv[i];
      /* "--name value": the value follows when the option takes one and no '=' was given */
      if (o && o->has_arg == required_argument && !strchr(a, '=') && i + 1 < argc) t[nt++] = argv[++i];
    } else if (!strcmp(a, "-h")) {
      t[nt++] = argv[i];
    } else if (a[0] == '-' && a[1] && !(a[1] >= '0' && a[1] <= '9') && a[1] != '.') {
      p[np++] = argv[i];
      /* a PETSc option's value is the next word unless that is another option */
      if (i + 1 < argc && (argv[i + 1][0] != '-' || (argv[i + 1][1] >= '0' && argv[i + 1][1] <= '9') || argv[i + 1][1] == '.')) p[np++] = argv[++i];
    } else t[nt++] = argv[i];
  }
  *targc = nt;
  *targv = t;
  *pargc = np;
  *pargv = p;
  return 0;
}

/* Print each error message once, prefixed by the tool's name, instead of a traceback. */
static PetscErrorCode ToolErrorHandler(MPI_Comm comm, int line, const char *fun, const char *file, PetscErrorCode n, PetscErrorType p, const char *mess, void *ctx)
{
  (void)comm;
  (void)line;
  (void)fun;
  (void)file;
  (void)ctx;
  if (p == PETSC_ERROR_INITIAL) {
    if (mess && mess[0] && strcmp(mess, " ")) fprintf(stderr, "%s: error: %s\n", tool_name, mess);
    else {
      const char *text = NULL;
      PetscErrorMessage(n, &text, NULL);
      fprintf(stderr, "%s: error: %s\n", tool_name, text ? text : "unknown error");
    }
  }
  return n;
}

PetscErrorCode BogazToolInitialize(const char tool[])
{
  PetscBool tb = PETSC_FALSE;

  PetscFunctionBegin;
  PetscCall(PetscStrncpy(tool_name, tool, sizeof(tool_name)));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-bogaz_traceback", &tb, NULL));
  if (!tb) PetscCall(PetscPushErrorHandler(ToolErrorHandler, NULL));
  PetscFunctionReturn(0);
}

int BogazToolFinalize(PetscErrorCode ierr)
{
  PetscErrorCode fin = PetscFinalize();
  if (ierr) return ierr > 0 && ierr < 126 ? (int)ierr : 1;
  return fin ? 1 : 0;
}

PetscErrorCode BogazParseReal(const char opt[], const char s[], PetscReal lo, PetscReal hi, PetscReal *v)
{
  char  *end;
  double x;

  PetscFunctionBegin;
  PetscCheck(s && s[0], PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "option %s needs a number", opt);
  errno = 0;
  x     = strtod(s, &end);
  while (*end == ' ') end++;
  PetscCheck(end != s && *end == 0, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "option %s: '%s' is not a number", opt, s);
  PetscCheck(isfinite(x) && errno != ERANGE, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "option %s: '%s' is not a finite number", opt, s);
  PetscCheck(x >= lo && x <= hi, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "option %s: %.10g is outside the allowed range [%.10g, %.10g]", opt, x, (double)lo, (double)hi);
  *v = x;
  PetscFunctionReturn(0);
}

PetscErrorCode BogazParseInt(const char opt[], const char s[], PetscInt lo, PetscInt hi, PetscInt *v)
{
  char     *end;
  long long x;

  PetscFunctionBegin;
  PetscCheck(s && s[0], PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "option %s needs an integer", opt);
  errno = 0;
  x     = strtoll(s, &end, 10);
  PetscCheck(end != s && *end == 0 && errno != ERANGE, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "option %s: '%s' is not an integer", opt, s);
  PetscCheck(x >= lo && x <= hi, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "option %s: %lld is outside the allowed range [%" PetscInt_FMT ", %" PetscInt_FMT "]", opt, x, lo, hi);
  *v = (PetscInt)x;
  PetscFunctionReturn(0);
}

PetscErrorCode BogazParseRealList(const char opt[], const char s[], PetscReal lo, PetscReal hi, PetscInt *n, PetscReal v[])
{
  char    *copy, *tok, *save = NULL;
  PetscInt cap = *n, k = 0;

  PetscFunctionBegin;
  PetscCheck(s && s[0], PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "option %s needs a comma-separated list of numbers", opt);
  PetscCall(PetscStrallocpy(s, &copy));
  PetscCheck(s[strlen(s) - 1] != ',' && s[0] != ',' && !strstr(s, ",,"), PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "option %s: '%s' has an empty list entry", opt, s);
  for (tok = strtok_r(copy, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
    PetscCheck(k < cap, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "option %s: more than %" PetscInt_FMT " values", opt, cap);
    PetscCall(BogazParseReal(opt, tok, lo, hi, &v[k]));
    k++;
  }
  PetscCall(PetscFree(copy));
  *n = k;
  PetscFunctionReturn(0);
}

int BogazToolMain(int argc, char **argv, const struct option *longopts, const char tool[], const char help[], PetscErrorCode (*run)(int, char **))
{
  int            targc, pargc;
  char         **targv, **pargv;
  PetscErrorCode ierr;

  if (BogazToolSplitArgs(argc, argv, longopts, &targc, &targv, &pargc, &pargv)) return 1;
  ierr = PetscInitialize(&pargc, &pargv, NULL, help);
  if (ierr) return 1;
  ierr = BogazToolInitialize(tool);
  if (!ierr) ierr = run(targc, targv);
  ierr = BogazToolFinalize(ierr);
  free(targv);
  free(pargv);
  return ierr;
}

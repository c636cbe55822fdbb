/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Command-line support shared by the bogaz tools: argument split, error reporting, strict number parsing,
   interrupt safety (temporary files removed on SIGINT/SIGTERM/SIGHUP), the memory check and the clock. */
#include "support_impl.h"

#include <dlfcn.h>
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static char tool_name[64] = "bogaz";

/* ------------------------------------------------------------ interrupt safety */

/* Temporary files being written (an output's "<path>.tmp-<pid>"). A slot is filled, then marked
   used; the signal handler reads only used slots, so it never sees a half-copied path. */
#define MAX_TEMP 32
static struct {
  volatile sig_atomic_t used;
  char                  path[PETSC_MAX_PATH_LEN];
} temp_files[MAX_TEMP];
static volatile sig_atomic_t hold_depth, pending_signal;
static PetscBool             h5_close_failed;

PetscErrorCode BogazTempRegister(const char path[])
{
  PetscFunctionBegin;
  PetscCheck(path && path[0] && strlen(path) < PETSC_MAX_PATH_LEN, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "temporary file name is empty or too long");
  for (int k = 0; k < MAX_TEMP; k++) {
    if (temp_files[k].used) continue;
    memcpy(temp_files[k].path, path, strlen(path) + 1);
    atomic_signal_fence(memory_order_seq_cst); /* the path is complete before the slot is used */
    temp_files[k].used = 1;
    PetscFunctionReturn(0);
  }
  SETERRQ(PETSC_COMM_SELF, PETSC_ERR_MEM, "more than %d temporary files open at once", MAX_TEMP);
}

void BogazTempUnregister(const char path[])
{
  for (int k = 0; k < MAX_TEMP; k++)
    if (temp_files[k].used && !strcmp(temp_files[k].path, path)) {
      temp_files[k].used = 0;
      atomic_signal_fence(memory_order_seq_cst);
      return;
    }
}

/* Unlink every registered temporary; returns how many existed. Async-signal-safe. */
static int RemoveTemps(void)
{
  int removed = 0;
  for (int k = 0; k < MAX_TEMP; k++)
    if (temp_files[k].used) {
      if (unlink(temp_files[k].path) == 0) removed++;
      temp_files[k].used = 0;
    }
  return removed;
}

/* Async-signal-safe: unlink, write and _exit only. */
static void Abandon(int sig)
{
  static const char *names[] = {[SIGINT] = "SIGINT", [SIGTERM] = "SIGTERM", [SIGHUP] = "SIGHUP"};
  char               msg[256];
  size_t             n       = 0;
  int                removed = 0;

  removed = RemoveTemps();
#define PUT(str) \
  for (const char *c_ = (str); *c_ && n < sizeof(msg) - 2; c_++) msg[n++] = *c_
  PUT(tool_name);
  PUT(": interrupted by ");
  PUT(sig > 0 && sig < (int)(sizeof(names) / sizeof(names[0])) && names[sig] ? names[sig] : "a signal");
  PUT(removed ? "; unfinished output removed, completed output kept\n" : "; completed output kept\n");
#undef PUT
  if (write(STDERR_FILENO, msg, n) < 0) n = 0;
  _exit(128 + sig);
}

static void OnSignal(int sig)
{
  /* inside a held section the first signal waits for its end; a second one acts at once */
  if (hold_depth > 0 && !pending_signal) {
    pending_signal = sig;
    return;
  }
  Abandon(sig);
}

void BogazToolHoldSignals(void) { hold_depth = hold_depth + 1; }

void BogazToolReleaseSignals(void)
{
  if (hold_depth > 0) hold_depth = hold_depth - 1;
  if (hold_depth == 0 && pending_signal) Abandon(pending_signal);
}

static PetscErrorCode InstallSignalHandlers(void)
{
  const int        sigs[3] = {SIGINT, SIGTERM, SIGHUP};
  struct sigaction sa;

  PetscFunctionBegin;
  memset(&sa, 0, sizeof(sa));
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  for (int k = 0; k < 3; k++) sigaddset(&sa.sa_mask, sigs[k]); /* one handler at a time */
  for (int k = 0; k < 3; k++)
    PetscCheck(sigaction(sigs[k], &sa, NULL) == 0, PETSC_COMM_SELF, PETSC_ERR_SYS, "cannot install the handler of signal %d: %s", sigs[k],
               strerror(errno));
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------ clock */

double BogazToolWallTime(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

PetscErrorCode BogazStraitFileName(const char geometry[], const char suffix[], char name[], size_t len)
{
  size_t n = strlen(geometry), b;

  PetscFunctionBegin;
  while (n > 1 && geometry[n - 1] == '/') n--;
  for (b = n; b > 0 && geometry[b - 1] != '/'; b--) {}
  PetscCheck(n > b && n - b + strlen(suffix) < len, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "no file name for the strait folder '%s'", geometry);
  PetscCall(PetscSNPrintf(name, len, "%.*s%s", (int)(n - b), geometry + b, suffix));
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------ memory */

PetscErrorCode BogazToolMemoryAvailable(double *bytes)
{
  FILE *fp = fopen("/proc/meminfo", "r");
  char  line[256];

  PetscFunctionBegin;
  *bytes = -1;
  if (fp) {
    while (fgets(line, sizeof(line), fp)) {
      double kb;
      if (sscanf(line, "MemAvailable: %lf kB", &kb) == 1) {
        *bytes = kb * 1024.0;
        break;
      }
    }
    fclose(fp);
  }
  if (*bytes < 0) {
    /* no /proc (or an old kernel without MemAvailable): free physical pages */
    long pages = sysconf(_SC_AVPHYS_PAGES), size = sysconf(_SC_PAGESIZE);
    if (pages > 0 && size > 0) *bytes = (double)pages * (double)size;
  }
  PetscFunctionReturn(0);
}

PetscErrorCode BogazToolCheckMemory(double bytes, const char what[])
{
  double avail;

  PetscFunctionBegin;
  PetscCall(BogazToolMemoryAvailable(&avail));
  PetscCall(PetscInfo(NULL, "%s: about %.3f GiB needed, %.3f GiB available\n", what, bytes / 1073741824.0, avail / 1073741824.0));
  PetscCheck(isfinite(bytes) && bytes >= 0, PETSC_COMM_SELF, PETSC_ERR_MEM, "%s: the memory it needs cannot be estimated (too large to count)", what);
  PetscCheck(avail < 0 || bytes <= avail, PETSC_COMM_SELF, PETSC_ERR_MEM,
             "%s would need about %.1f GiB of memory, but %.1f GiB are available (MemAvailable); refused before starting", what, bytes / 1073741824.0,
             avail / 1073741824.0);
  PetscFunctionReturn(0);
}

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
static PetscErrorCode ToolErrorHandler(MPI_Comm comm, int line, const char *fun, const char *file, PetscErrorCode n, PetscErrorType p,
                                       const char *mess, void *ctx)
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

/* One BLAS thread per process, unless the user sets OPENBLAS_NUM_THREADS (or OMP_NUM_THREADS). OpenBLAS
   otherwise starts a thread per core, and they wait for work by spinning (sched_yield): on these 2-core
   machines the two-layer strait at 80 m took 65.5 s with two threads (31 s of it in the kernel) and
   51.8 s with one, and two tools run side by side (or MPI ranks) fight over the cores. Looked up at run
   time, so that another BLAS (Debian's alternatives) needs nothing. */
static void OneBlasThread(void)
{
  void *self;
  void (*set_threads)(int);

  if (getenv("OPENBLAS_NUM_THREADS") || getenv("OMP_NUM_THREADS")) return;
  self = dlopen(NULL, RTLD_LAZY);
  if (!self) return;
  *(void **)&set_threads = dlsym(self, "openblas_set_num_threads");
  if (set_threads) set_threads(1);
  dlclose(self);
}

PetscErrorCode BogazToolInitialize(const char tool[])
{
  PetscBool tb = PETSC_FALSE;

  PetscFunctionBegin;
  PetscCall(PetscStrncpy(tool_name, tool, sizeof(tool_name)));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-bogaz_traceback", &tb, NULL));
  if (!tb) PetscCall(PetscPushErrorHandler(ToolErrorHandler, NULL));
  /* HDF5 would print its error stack (dozens of lines) before the one-line message, which
     carries the stack's reason (BogazH5Reason) instead */
  if (!tb) PetscCheck(H5Eset_auto2(H5E_DEFAULT, NULL, NULL) >= 0, PETSC_COMM_SELF, PETSC_ERR_LIB, "cannot silence HDF5's error printing");
  PetscCall(InstallSignalHandlers());
  OneBlasThread();
  PetscFunctionReturn(0);
}

void BogazToolNoteH5CloseFailure_Private(void) { h5_close_failed = PETSC_TRUE; }

int BogazToolFinalize(PetscErrorCode ierr)
{
  PetscErrorCode fin;

  if (h5_close_failed) {
    /* HDF5 1.10 frees a file whose close failed but keeps its identifier, and crashes on it when
       it shuts down inside MPI_Finalize (HDFFV-11052, fixed in HDF5 1.14): the process ends here,
       without PETSc's and MPI's finalisation, once its outputs are settled. */
    RemoveTemps();
    if (pending_signal) Abandon(pending_signal);
    fflush(NULL);
    _exit(ierr ? (ierr > 0 && ierr < 126 ? (int)ierr : 1) : 0);
  }
  fin = PetscFinalize();
  /* a temporary still registered belongs to an output that failed on the way: remove it */
  RemoveTemps();
  if (pending_signal) Abandon(pending_signal);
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
  PetscCheck(x >= lo && x <= hi, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "option %s: %.10g is outside the allowed range [%.10g, %.10g]", opt, x,
             (double)lo, (double)hi);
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
  PetscCheck(x >= lo && x <= hi, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "option %s: %lld is outside the allowed range [%" PetscInt_FMT ", %" PetscInt_FMT "]", opt, x, lo, hi);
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
  PetscCheck(s[strlen(s) - 1] != ',' && s[0] != ',' && !strstr(s, ",,"), PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG,
             "option %s: '%s' has an empty list entry", opt, s);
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

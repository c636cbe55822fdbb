/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Transient events: the event file reader and time marching with PETSc TS on the steady solver's spatial operator. */
#include "solver_impl.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static PetscErrorCode Number(const char *path, int line, const char *tok, PetscReal *v)
{
  char *end;

  PetscFunctionBegin;
  errno = 0;
  *v    = strtod(tok, &end);
  PetscCheck(end != tok && *end == 0 && errno == 0 && !PetscIsInfOrNanReal(*v), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s:%d: '%s' is not a finite number", path, line, tok);
  PetscFunctionReturn(0);
}

/* A number of a key line within [lo, hi]. */
static PetscErrorCode KeyNumber(const char *path, int line, const char *key, const char *tok, PetscReal lo, PetscReal hi, PetscReal *v)
{
  PetscFunctionBegin;
  PetscCall(Number(path, line, tok, v));
  PetscCheck(*v >= lo && *v <= hi, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s:%d: %s %.10g is outside [%.10g, %.10g]", path, line, key,
             (double)*v, (double)lo, (double)hi);
  PetscFunctionReturn(0);
}

#define EVENT_MAX_TIME  1e9 /* s, about 32 years either side of the clock's zero */
#define EVENT_MAX_STEPS 1000000
/* Two layers: most failed Newton solves of a transient run, each retried at a quarter of its step (a bound,
   so that a run whose steps keep failing stops with an error rather than crawling on). */
#define TWO_LAYER_MAX_SNES_FAILURES 100

/* Parse the open file into ev; errors name the file and line. */
static PetscErrorCode Parse(FILE *fp, const char path[], SweEvent *ev)
{
  char     buf[1024];
  int      line = 0;
  PetscInt cap  = 0;

  PetscFunctionBegin;
  while (fgets(buf, sizeof(buf), fp)) {
    char     *tok[4], *save = NULL, *c;
    int       nt = 0;
    PetscReal r[4];
    size_t    len = strlen(buf);
    line++;
    /* a line that did not fit would be read as two */
    PetscCheck(len + 1 < sizeof(buf) || buf[len - 1] == '\n' || feof(fp), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s:%d: line longer than %d characters", path, line, (int)sizeof(buf) - 2);
    if ((c = strchr(buf, '#'))) *c = 0;
    for (char *t = strtok_r(buf, " \t\r\n,", &save); t; t = strtok_r(NULL, " \t\r\n,", &save)) {
      if (nt < 4) tok[nt] = t;
      nt++;
    }
    if (!nt) continue;
    if (isalpha((unsigned char)tok[0][0])) {
      PetscCheck(nt == 2, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s:%d: a key line is 'key value'", path, line);
      if (!strcmp(tok[0], "name")) {
        /* the name becomes an HDF5 group name and an XDMF attribute: keep it plain */
        size_t n = strlen(tok[1]);
        PetscCheck(n <= 48 && strspn(tok[1], "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-") == n, PETSC_COMM_SELF,
                   PETSC_ERR_FILE_UNEXPECTED, "%s:%d: event name '%.60s' must be 1 to 48 letters, digits, '_', '.' or '-'", path, line, tok[1]);
        PetscCall(PetscStrncpy(ev->name, tok[1], sizeof(ev->name)));
      } else if (!strcmp(tok[0], "time_step_s")) PetscCall(KeyNumber(path, line, "time_step_s", tok[1], 1e-3, 1e6, &ev->dt));
      else if (!strcmp(tok[0], "output_every_s")) PetscCall(KeyNumber(path, line, "output_every_s", tok[1], 1e-3, 1e9, &ev->output_every));
      else if (!strcmp(tok[0], "eta_south_m")) PetscCall(KeyNumber(path, line, "eta_south_m", tok[1], -5, 5, &ev->eta_south));
      else
        SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s:%d: unknown key '%.60s' (name, time_step_s, output_every_s, eta_south_m)", path, line,
                tok[0]);
      continue;
    }
    PetscCheck(nt == 2 || nt == 4, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s:%d: a row is 'time_s delta_eta_m [wind_speed_ms wind_from_deg]', got %d values", path, line, nt);
    r[2] = r[3] = 0;
    for (int k = 0; k < nt; k++) PetscCall(Number(path, line, tok[k], &r[k]));
    PetscCheck(PetscAbsReal(r[0]) <= EVENT_MAX_TIME, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s:%d: time %.10g s is outside [-1e9, 1e9] s", path,
               line, (double)r[0]);
    PetscCheck(PetscAbsReal(r[1]) <= 2, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s:%d: delta eta %.10g m is outside [-2, 2] m", path, line,
               (double)r[1]);
    PetscCheck(r[2] >= 0 && r[2] <= 60, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s:%d: wind speed %.10g m/s is outside [0, 60] m/s", path, line,
               (double)r[2]);
    PetscCheck(PetscAbsReal(r[3]) <= 360, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s:%d: wind direction %.10g deg is outside [-360, 360] deg",
               path, line, (double)r[3]);
    PetscCheck(ev->n == 0 || r[0] > ev->t[ev->n - 1], PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s:%d: times must increase (%.10g s after %.10g s)", path, line, (double)r[0], ev->n ? (double)ev->t[ev->n - 1] : 0.0);
    if (ev->n == cap) {
      PetscReal *t, *d, *w, *f;
      cap = 2 * cap + 16;
      PetscCall(PetscMalloc4(cap, &t, cap, &d, cap, &w, cap, &f));
      if (ev->n) {
        PetscCall(PetscArraycpy(t, ev->t, ev->n));
        PetscCall(PetscArraycpy(d, ev->deta, ev->n));
        PetscCall(PetscArraycpy(w, ev->wind, ev->n));
        PetscCall(PetscArraycpy(f, ev->wind_from, ev->n));
      }
      PetscCall(PetscFree4(ev->t, ev->deta, ev->wind, ev->wind_from));
      ev->t         = t;
      ev->deta      = d;
      ev->wind      = w;
      ev->wind_from = f;
    }
    ev->t[ev->n]         = r[0];
    ev->deta[ev->n]      = r[1];
    ev->wind[ev->n]      = r[2];
    ev->wind_from[ev->n] = r[3];
    ev->n++;
  }
  PetscCheck(!ferror(fp), PETSC_COMM_SELF, PETSC_ERR_FILE_READ, "%s: read error after line %d", path, line);
  PetscCheck(ev->n >= 2, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: an event needs at least 2 rows (has %" PetscInt_FMT ")", path, ev->n);
  {
    /* TS stops after EVENT_MAX_STEPS steps: an event that needs more would end early */
    PetscReal steps = (ev->t[ev->n - 1] - ev->t[0]) / ev->dt;
    PetscCheck(steps <= EVENT_MAX_STEPS, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s: %.10g s to %.10g s in steps of %.10g s is %.0f steps, more than %d", path, (double)ev->t[0], (double)ev->t[ev->n - 1],
               (double)ev->dt, (double)steps, EVENT_MAX_STEPS);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode SweEventLoad(MPI_Comm comm, const char path[], SweEvent **event)
{
  FILE          *fp;
  SweEvent      *ev;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  (void)comm;
  *event = NULL;
  fp     = fopen(path, "r");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot open event file %s: %s", path, strerror(errno));
  ierr = PetscNew(&ev);
  if (ierr) {
    fclose(fp);
    PetscCall(ierr);
  }
  ierr             = PetscStrncpy(ev->name, "event", sizeof(ev->name));
  ev->dt           = 300;
  ev->output_every = 1800;
  if (!ierr) ierr = Parse(fp, path, ev);
  fclose(fp);
  if (ierr) {
    PetscCall(SweEventDestroy(&ev));
    PetscCall(ierr);
  }
  *event = ev;
  PetscFunctionReturn(0);
}

/* Number of output levels a transient run of the event writes (at the start, then every
   output_every seconds, at most once per time step). */
PetscInt SweEventOutputCount(const SweEvent *ev)
{
  PetscReal span = ev->t[ev->n - 1] - ev->t[0], every = PetscMax(ev->output_every, ev->dt);
  return (PetscInt)PetscMin(floor(span / every) + 2, (PetscReal)EVENT_MAX_STEPS + 1);
}

PetscErrorCode SweEventDestroy(SweEvent **ev)
{
  PetscFunctionBegin;
  if (!ev || !*ev) PetscFunctionReturn(0);
  PetscCall(PetscFree4((*ev)->t, (*ev)->deta, (*ev)->wind, (*ev)->wind_from));
  PetscCall(PetscFree(*ev));
  PetscFunctionReturn(0);
}

void SweEventEvaluate(const SweEvent *ev, PetscReal t, PetscReal *deta, PetscReal *wind, PetscReal *from)
{
  PetscInt k = 0;
  if (t <= ev->t[0]) k = 0;
  else if (t >= ev->t[ev->n - 1]) k = ev->n - 2;
  else
    while (k + 2 < ev->n && ev->t[k + 1] < t) k++;
  {
    PetscReal a = PetscClipInterval((t - ev->t[k]) / (ev->t[k + 1] - ev->t[k]), 0, 1), d = ev->wind_from[k + 1] - ev->wind_from[k];
    /* directions interpolate the short way round */
    if (d > 180) d -= 360;
    if (d < -180) d += 360;
    *deta = (1 - a) * ev->deta[k] + a * ev->deta[k + 1];
    *wind = (1 - a) * ev->wind[k] + a * ev->wind[k + 1];
    *from = ev->wind_from[k] + a * d;
  }
}

typedef struct {
  SweSolver       s;
  const SweEvent *ev;
  SweOutputFn     out;
  void           *ctx;
  PetscReal       next, tol, change;
  PetscInt        k;
  Vec             prev;
} TSCtx;

static PetscErrorCode Forcing(TSCtx *c, PetscReal t)
{
  PetscFunctionBegin;
  if (c->ev) {
    PetscReal d, w, f;
    SweEventEvaluate(c->ev, t, &d, &w, &f);
    PetscCall(SweSolverSetDeltaEta(c->s, d, c->ev->eta_south));
    PetscCall(SweSolverSetWind(c->s, w, f));
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode IFunction(TS ts, PetscReal t, Vec U, Vec Udot, Vec F, void *ctx)
{
  TSCtx *c = (TSCtx *)ctx;

  PetscFunctionBegin;
  (void)ts;
  PetscCall(Forcing(c, t));
  c->s->transient = PETSC_TRUE;
  PetscCall(SweAssemble_Private(c->s, U, Udot, F, NULL));
  PetscFunctionReturn(0);
}

static PetscErrorCode IJacobian(TS ts, PetscReal t, Vec U, Vec Udot, PetscReal shift, Mat J, Mat P, void *ctx)
{
  TSCtx *c = (TSCtx *)ctx;

  PetscFunctionBegin;
  (void)ts;
  (void)Udot;
  (void)J;
  PetscCall(Forcing(c, t));
  c->s->transient = PETSC_TRUE;
  c->s->shift     = shift;
  PetscCall(SweAssemble_Private(c->s, U, NULL, NULL, P));
  c->s->nlu++;
  PetscFunctionReturn(0);
}

/* Writes a level at every output time the step just taken reached. A step that lands on the output time
   (the single layer's fixed steps) gives its own state; one that passes it (the two layers' adaptive steps)
   the BDF interpolant's at that time, so that levels lie on the event's output times for either column. */
static PetscErrorCode OutputMonitor(TS ts, PetscInt step, PetscReal t, Vec U, void *ctx)
{
  TSCtx    *c   = (TSCtx *)ctx;
  PetscReal eps = c->ev ? 1e-6 * c->ev->dt : 0;

  PetscFunctionBegin;
  (void)step;
  while (c->out && c->ev && c->next <= t + eps) {
    PetscReal tk = c->next;
    if (PetscAbsReal(t - tk) <= eps) {
      tk = t;
      PetscCall(VecCopy(U, c->s->U));
    } else PetscCall(TSInterpolate(ts, tk, c->s->U));
    PetscCall(Forcing(c, tk));
    PetscCall(c->out(c->s, c->k++, tk, c->ctx));
    c->next += c->ev->output_every;
  }
  PetscFunctionReturn(0);
}

/* After each step: stop when the largest change of the state relative to its largest value falls
   below the tolerance. A post-step function, not a monitor: TSStep resets a reason set before
   it, so a monitor's request to stop was ignored and every march ran to its time limit. */
static PetscErrorCode StopWhenSteady(TS ts)
{
  TSCtx    *c;
  Vec       U;
  PetscReal d, n;

  PetscFunctionBegin;
  PetscCall(TSGetApplicationContext(ts, &c));
  PetscCall(TSGetSolution(ts, &U));
  PetscCall(VecAXPY(c->prev, -1, U));
  PetscCall(VecNorm(c->prev, NORM_INFINITY, &d));
  PetscCall(VecNorm(U, NORM_INFINITY, &n));
  c->change = d / PetscMax(n, PETSC_SMALL);
  if (c->change < c->tol) PetscCall(TSSetConvergedReason(ts, TS_CONVERGED_USER));
  PetscCall(VecCopy(U, c->prev));
  PetscFunctionReturn(0);
}

static PetscErrorCode CreateTS(SweSolver s, TSCtx *c, PetscReal dt, PetscReal t0, PetscReal t1, TS *ts)
{
  SNES snes;
  KSP  ksp;

  PetscFunctionBegin;
  PetscCall(TSCreate(s->comm, ts));
  PetscCall(TSSetType(*ts, TSBDF));
  PetscCall(TSSetIFunction(*ts, s->F, IFunction, c));
  PetscCall(TSSetIJacobian(*ts, s->J, s->J, IJacobian, c));
  PetscCall(TSSetTime(*ts, t0));
  PetscCall(TSSetMaxTime(*ts, t1));
  PetscCall(TSSetTimeStep(*ts, dt));
  PetscCall(TSSetMaxSteps(*ts, 1000000));
  PetscCall(TSSetExactFinalTime(*ts, TS_EXACTFINALTIME_MATCHSTEP));
  {
    TSAdapt adapt;
    PetscCall(TSGetAdapt(*ts, &adapt));
    if (s->nl == 1) PetscCall(TSAdaptSetType(adapt, TSADAPTNONE));
    else {
      /* two layers: the step is the event's at most, set by BDF's error estimate below it, and a step whose
         Newton solve fails is retried at a quarter (README, "Two-layer events"): with the event's fixed
         600 s step Newton fails within hours on the straight test strait */
      PetscCall(TSAdaptSetType(adapt, TSADAPTBASIC));
      PetscCall(TSAdaptSetStepLimits(adapt, PETSC_DEFAULT, dt));
      PetscCall(TSSetMaxSNESFailures(*ts, TWO_LAYER_MAX_SNES_FAILURES));
    }
  }
  PetscCall(TSGetSNES(*ts, &snes));
  /* a step from a state near equilibrium starts close to round-off: an absolute tolerance
     fixed at 1e-12 can lie below the round-off floor of the residual (seen on an 80 m Bosphorus
     mesh, floor 4e-12) and fail the line search. The steady solve's tolerance, relative to the
     forcing, sets the scale. */
  PetscCall(SNESSetTolerances(snes, PetscMax(1e-12, s->atol_steady), 1e-8, 0, 20, PETSC_DEFAULT));
  PetscCall(SNESGetKSP(snes, &ksp));
  PetscCall(SweSetUpDirectSolve_Private(ksp));
  PetscCall(TSSetFromOptions(*ts));
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverSolveTransient(SweSolver s, const SweEvent *ev, SweOutputFn out, void *ctx)
{
  TS    ts;
  TSCtx c = {s, ev, out, ctx, 0, 0, 0, 0, NULL};
  Vec   X;

  PetscFunctionBegin;
  PetscCall(SweSolverSetUp(s));
  c.next = ev->t[0];
  s->nlu = 0;
  PetscCall(CreateTS(s, &c, ev->dt, ev->t[0], ev->t[ev->n - 1], &ts));
  PetscCall(TSMonitorSet(ts, OutputMonitor, &c, NULL));
  PetscCall(VecDuplicate(s->U, &X));
  PetscCall(VecCopy(s->U, X));
  PetscCall(TSSolve(ts, X));
  {
    TSConvergedReason r;
    PetscReal         t;
    PetscCall(TSGetConvergedReason(ts, &r));
    PetscCall(TSGetTime(ts, &t));
    PetscCheck(r >= 0, s->comm, PETSC_ERR_NOT_CONVERGED, "time marching failed at t = %g s (%s)", (double)t, TSConvergedReasons[r]);
  }
  PetscCall(VecCopy(X, s->U));
  PetscCall(VecDestroy(&X));
  PetscCall(TSDestroy(&ts));
  s->transient = PETSC_FALSE;
  PetscFunctionReturn(0);
}

PetscErrorCode SweSolverMarchToSteady(SweSolver s, PetscReal dt, PetscReal tmax, PetscReal tol, PetscInt *steps, PetscReal *t, PetscInt *nlu)
{
  TS    ts;
  TSCtx c = {s, NULL, NULL, NULL, 0, tol, 1, 0, NULL};
  Vec   X;

  PetscFunctionBegin;
  PetscCall(SweSolverSetUp(s));
  s->nlu = 0;
  PetscCall(VecDuplicate(s->U, &c.prev));
  PetscCall(CreateTS(s, &c, dt, 0, tmax, &ts));
  PetscCall(TSSetApplicationContext(ts, &c));
  PetscCall(TSSetPostStep(ts, StopWhenSteady));
  PetscCall(VecDuplicate(s->U, &X));
  PetscCall(VecCopy(s->U, X));
  PetscCall(VecCopy(X, c.prev));
  PetscCall(TSSolve(ts, X));
  PetscCall(TSGetStepNumber(ts, steps));
  PetscCall(TSGetTime(ts, t));
  PetscCall(VecCopy(X, s->U));
  *nlu = s->nlu;
  PetscCall(VecDestroy(&X));
  PetscCall(VecDestroy(&c.prev));
  PetscCall(TSDestroy(&ts));
  s->transient = PETSC_FALSE;
  PetscFunctionReturn(0);
}

/* SPDX-License-Identifier: GPL-3.0-or-later */
/* swe-solve as a tool: bad input is named and exits non-zero; a Newton failure keeps the completed scenarios; scenario file contents, read through
   the format's reader; help shows the objects' defaults. */
#include "bogaz_test.h"
#include "bogaz_solver.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>

static const char *tool;

/* Run the tool with arguments, capture stdout+stderr; return the exit status. */
static int RunTool(const char *args, char *outbuf, size_t len)
{
  char   cmd[4096];
  FILE  *p;
  size_t n = 0;
  int    st;

  snprintf(cmd, sizeof(cmd), "%s %s 2>&1", tool, args);
  p = popen(cmd, "r");
  if (!p) return -1;
  while (n + 1 < len) {
    size_t k = fread(outbuf + n, 1, len - 1 - n, p);
    if (!k) break;
    n += k;
  }
  outbuf[n] = 0;
  st        = pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static PetscErrorCode Expect(const char *args, const char *needle)
{
  static char out[1 << 16];
  int         st = RunTool(args, out, sizeof(out));

  PetscFunctionBegin;
  EXPECT(st != 0 && strstr(out, needle), "swe-solve %s: exit %d, output does not name '%s':\n%s", args, st, needle, out);
  PetscFunctionReturn(0);
}

static PetscErrorCode ScenarioNames(const char *path, char names[][64], int *n)
{
  char(*all)[64];
  PetscInt m;

  PetscFunctionBegin;
  PetscCall(BogazScenarioFileGetNames(PETSC_COMM_SELF, path, &m, &all));
  *n = 0;
  for (PetscInt i = 0; i < m && i < 16; i++) PetscCall(PetscStrncpy(names[(*n)++], all[i], 64));
  PetscCall(PetscFree(all));
  PetscFunctionReturn(0);
}

/* The help text prints the defaults the objects hold, not the options given with it. */
static PetscErrorCode Help(void)
{
  static char      out[1 << 16];
  char             want[1024] = "delta_eta_sweep_m, else\n                     "; /* the help names the strait's own list first */
  SweParams        p;
  SweSweep         sw;
  PetscInt         n;
  const PetscReal *deta;
  int              st;

  PetscFunctionBegin;
  PetscCall(SweParamsDefault(&p));
  PetscCall(SweSweepCreate(PETSC_COMM_SELF, &sw));
  PetscCall(SweSweepGetDeltaEta(sw, &n, &deta));
  for (PetscInt i = 0; i < n; i++) {
    size_t l = strlen(want);
    snprintf(want + l, sizeof(want) - l, "%s%g", i ? "," : "", (double)deta[i]);
  }
  PetscCall(PetscStrlcat(want, ")", sizeof(want)));
  PetscCall(SweSweepDestroy(&sw));
  st = RunTool("--viscosity 3 --friction manning:0.04 --delta-eta 0.1 --help", out, sizeof(out));
  EXPECT(st == 0 && strstr(out, want), "swe-solve --help: exit %d, no '%s' in:\n%s", st, want, out);
  {
    char nu[160], fr[160], col[160];
    snprintf(nu, sizeof(nu), "m^2/s (default %g)", (double)p.nu);
    snprintf(fr, sizeof(fr), "(default %s:%g)", p.friction, (double)p.cf);
    snprintf(col, sizeof(col), "(default %s:%g)", p.column, (double)p.upper_thickness);
    EXPECT(strstr(out, nu) && strstr(out, fr) && strstr(out, col), "swe-solve --help does not show the defaults '%s', '%s', '%s':\n%s", nu, fr, col,
           out);
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode Run(void)
{
  static char out[1 << 16];
  char        names[16][64];
  int         n, st;
  const char *corrupt = "corrupt.h5", *badevent = "bad-event.txt";

  PetscFunctionBegin;
  PetscCall(Help());
  {
    FILE *fp = fopen(corrupt, "w");
    fputs("not an HDF5 file\n", fp);
    fclose(fp);
    fp = fopen(badevent, "w");
    fputs("name test\n0 0.3\n3600 abc\n", fp);
    fclose(fp);
  }
  /* bad input: each names the problem and exits non-zero */
  PetscCall(Expect("--delta-eta 2.5", "2.5"));
  PetscCall(Expect("--delta-eta nan", "nan"));
  PetscCall(Expect("--delta-eta 0,abc", "abc"));
  PetscCall(Expect("--delta-eta -3", "-3"));
  PetscCall(Expect("--viscosity nan", "viscosity"));
  PetscCall(Expect("--resolution 250 --column two-layer -swe_rho_lower 1000", "lower-layer density 1000"));
  PetscCall(Expect("--resolution 250 --column two-layer -swe_vanished_diffusivity 0", "interface diffusivity must be a positive number"));
  PetscCall(Expect("--wind 12", "SPEED@FROM_DEG"));
  PetscCall(Expect("--friction sand", "sand"));
  PetscCall(Expect("--mesh does-not-exist.h5", "does-not-exist.h5"));
  PetscCall(Expect("--mesh corrupt.h5", "corrupt.h5"));
  PetscCall(Expect("--resolution 150 --event does-not-exist.txt", "does-not-exist.txt"));
  PetscCall(Expect("--resolution 150 --event bad-event.txt", "bad-event.txt:3"));

  /* a Newton failure names delta eta and the residual, exits non-zero, keeps the completed scenario */
  remove("keep.h5");
  st = RunTool("--resolution 150 --delta-eta 0,0.3 --out keep.h5 -snes_max_it 1", out, sizeof(out));
  EXPECT(st != 0 && strstr(out, "delta eta = +0.") && strstr(out, "residual"), "Newton failure: exit %d, output:\n%s", st, out);
  PetscCall(ScenarioNames("keep.h5", names, &n));
  EXPECT(n == 1 && !strcmp(names[0], "deta_+0.000"), "after the failure keep.h5 holds %d scenarios (%s), expected deta_+0.000", n, n ? names[0] : "");
  /* a run that completes nothing leaves an existing file untouched */
  {
    struct stat a, b;
    stat("keep.h5", &a);
    st = RunTool("--resolution 150 --delta-eta 0.3 --out keep.h5 -snes_max_it 1", out, sizeof(out));
    stat("keep.h5", &b);
    EXPECT(st != 0 && a.st_size == b.st_size && a.st_mtime == b.st_mtime, "a failed run replaced keep.h5");
    PetscCall(ScenarioNames("keep.h5", names, &n));
    EXPECT(n == 1, "keep.h5 changed by a failed run");
  }

  /* a small sweep: names, attributes, station fluxes equal to 1e-8, P2 reconstruction fields present */
  remove("sweep.h5");
  st = RunTool("--resolution 150 --delta-eta 0.35,-0.1 --out sweep.h5", out, sizeof(out));
  EXPECT(st == 0, "sweep failed (%d):\n%s", st, out);
  if (st == 0) {
    BogazScenarioReader r;
    BogazMesh           mesh;
    PetscReal           flux[64], worst = 0, deta;
    PetscInt            nv, ne, dim = 64;
    PetscCall(ScenarioNames("sweep.h5", names, &n));
    EXPECT(n == 2 && !strcmp(names[0], "deta_+0.350") && !strcmp(names[1], "deta_-0.100"), "scenario names %s %s", n > 0 ? names[0] : "",
           n > 1 ? names[1] : "");
    PetscCall(BogazScenarioReaderOpen(PETSC_COMM_WORLD, "sweep.h5", "deta_+0.350", NAN, &r));
    PetscCall(BogazScenarioReaderReadMesh(r, &mesh));
    PetscCall(BogazMeshGetSizes(mesh, &nv, NULL, NULL));
    PetscCall(BogazMeshGetEdges(mesh, &ne, NULL, NULL));
    PetscCall(BogazScenarioReaderGetDeltaEta(r, 0, &deta));
    EXPECT(deta == 0.35, "delta_eta_m %g", (double)deta);
    PetscCall(BogazScenarioReaderReadTable(r, 0, BOGAZ_SCENARIO_STATION_FLUX, &dim, flux));
    for (PetscInt k = 1; k < dim; k++) worst = PetscMax(worst, PetscAbsReal(flux[k] - flux[0]) / PetscAbsReal(flux[0]));
    EXPECT(dim >= 2 && flux[0] > 0 && worst <= 1e-8, "Bosphorus station fluxes: %d stations, first %g m3/s, worst relative difference %g", (int)dim,
           dim ? (double)flux[0] : 0.0, (double)worst);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Bosphorus (150 m mesh) at +0.35 m: %d station fluxes %.3f m^3/s, equal to %.1e relative\n", (int)dim,
                          (double)flux[0], (double)worst));
    {
      PetscReal *u, *ue;
      PetscCall(PetscMalloc2(nv, &u, ne, &ue));
      PetscCall(BogazScenarioReaderReadField(r, mesh, 0, BOGAZ_SCENARIO_U, u));
      PetscCall(BogazScenarioReaderReadField(r, mesh, 0, BOGAZ_SCENARIO_U_EDGE, ue));
      PetscCall(BogazScenarioReaderReadField(r, mesh, 0, BOGAZ_SCENARIO_NORTH_GOING, u));
      PetscCall(PetscFree2(u, ue));
    }
    PetscCall(BogazScenarioReaderDestroy(&r));
    /* the reversed flow at -0.1 m runs north: share of north-going water near 1 in every region */
    PetscCall(BogazScenarioReaderOpen(PETSC_COMM_WORLD, "sweep.h5", NULL, -0.1, &r));
    {
      PetscReal share[32], fl[64];
      PetscInt  nreg = 32, nfl = 64;
      PetscCall(BogazScenarioReaderReadTable(r, 0, BOGAZ_SCENARIO_REGION_SHARE, &nreg, share));
      PetscCall(BogazScenarioReaderReadTable(r, 0, BOGAZ_SCENARIO_STATION_FLUX, &nfl, fl));
      EXPECT(nreg == 10, "%" PetscInt_FMT " regions, expected 10", nreg);
      EXPECT(fl[0] < 0, "flux at -0.1 m is %g, expected north-going (negative)", (double)fl[0]);
      for (PetscInt k = 0; k < nreg; k++)
        EXPECT(share[k] > 0.5, "region %" PetscInt_FMT " north-going share %g at delta eta -0.1 m", k, (double)share[k]);
    }
    PetscCall(BogazScenarioReaderDestroy(&r));
    PetscCall(BogazMeshDestroy(&mesh));
  }
  PetscFunctionReturn(0);
}

/* mpiexec -n 2 swe-solve gives the serial fields within the solver tolerance. */
static PetscErrorCode RunMPI(const char *mpiexec)
{
  static char out[1 << 16];
  char        cmd[4096];
  int         st;

  PetscFunctionBegin;
  remove("serial.h5");
  remove("mpi.h5");
  st = RunTool("--resolution 150 --delta-eta 0.35,-0.1 --out serial.h5", out, sizeof(out));
  EXPECT(st == 0, "serial run failed:\n%s", out);
  /* a clean environment: this process is an MPI singleton whose variables would confuse a nested mpiexec */
  /* the sanitizers' settings pass through (under ASan, leak checking of MPI's start-up is off) */
  snprintf(cmd, sizeof(cmd),
           "env -i PATH=\"%s\" HOME=\"%s\" ASAN_OPTIONS=\"%s\" UBSAN_OPTIONS=\"%s\" OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 %s "
           "--oversubscribe -n 2 %s --resolution 150 --delta-eta 0.35,-0.1 --out mpi.h5 > mpi.log 2>&1",
           getenv("PATH") ? getenv("PATH") : "/usr/bin:/bin", getenv("HOME") ? getenv("HOME") : "/tmp",
           getenv("ASAN_OPTIONS") ? getenv("ASAN_OPTIONS") : "", getenv("UBSAN_OPTIONS") ? getenv("UBSAN_OPTIONS") : "", mpiexec, tool);
  st = system(cmd);
  EXPECT(st == 0, "'%s' failed", cmd);
  if (!bogaz_test_failures) {
    const char        *scen[2]   = {"deta_+0.350", "deta_-0.100"};
    BogazScenarioField fields[5] = {BOGAZ_SCENARIO_U, BOGAZ_SCENARIO_V, BOGAZ_SCENARIO_ETA, BOGAZ_SCENARIO_U_EDGE, BOGAZ_SCENARIO_V_EDGE};
    const char        *fname[5]  = {"u", "v", "eta", "u_edge", "v_edge"};
    for (int k = 0; k < 2; k++) {
      BogazScenarioReader ra, rb;
      BogazMesh           mesh;
      PetscInt            nv, ne;
      PetscCall(BogazScenarioReaderOpen(PETSC_COMM_WORLD, "serial.h5", scen[k], NAN, &ra));
      PetscCall(BogazScenarioReaderOpen(PETSC_COMM_WORLD, "mpi.h5", scen[k], NAN, &rb));
      PetscCall(BogazScenarioReaderReadMesh(ra, &mesh));
      PetscCall(BogazMeshGetSizes(mesh, &nv, NULL, NULL));
      PetscCall(BogazMeshGetEdges(mesh, &ne, NULL, NULL));
      for (int q = 0; q < 5; q++) {
        PetscInt   n = q < 3 ? nv : ne;
        PetscReal *a, *b, d = 0, m = 0;
        PetscCall(PetscMalloc2(n, &a, n, &b));
        PetscCall(BogazScenarioReaderReadField(ra, mesh, 0, fields[q], a));
        PetscCall(BogazScenarioReaderReadField(rb, mesh, 0, fields[q], b));
        for (PetscInt i = 0; i < n; i++) {
          d = PetscMax(d, PetscAbsReal(a[i] - b[i]));
          m = PetscMax(m, PetscAbsReal(a[i]));
        }
        EXPECT(d <= 1e-7 * PetscMax(m, 1e-3), "%s/%s: serial and 2-rank fields differ by %g (max %g)", scen[k], fname[q], (double)d, (double)m);
        PetscCall(
          PetscPrintf(PETSC_COMM_WORLD, "%s/%s: max |serial - 2 ranks| = %.2e (max |field| %.3f)\n", scen[k], fname[q], (double)d, (double)m));
        PetscCall(PetscFree2(a, b));
      }
      PetscCall(BogazMeshDestroy(&mesh));
      PetscCall(BogazScenarioReaderDestroy(&ra));
      PetscCall(BogazScenarioReaderDestroy(&rb));
    }
  }
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  tool = argc > 1 ? argv[1] : "swe-solve";
  if (argc > 2) PetscCall(RunMPI(argv[2]));
  else PetscCall(Run());
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s: %d failure(s)\n", argv[0], bogaz_test_failures));
  PetscCall(PetscFinalize());
  return bogaz_test_failures ? 1 : 0;
}

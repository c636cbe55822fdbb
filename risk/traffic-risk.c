/* SPDX-License-Identifier: GPL-3.0-or-later */
/* traffic-risk: regional collision and ramming/grounding risk of the strait's traffic under one current scenario. */
#include "bogaz_mesh.h"
#include "bogaz_support.h"
#include "bogaz_risk.h"
#include "bogaz_vessel.h"

#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef BOGAZ_DATADIR
#define BOGAZ_DATADIR "data"
#endif

static const struct option longopts[] = {
  {"scenario", required_argument, NULL, 's'},
  {"delta-eta", required_argument, NULL, 'd'},
  {"scenario-name", required_argument, NULL, 'N'},
  {"time", required_argument, NULL, 'T'},
  {"traffic", required_argument, NULL, 't'},
  {"geometry", required_argument, NULL, 'g'},
  {"method", required_argument, NULL, 'm'},
  {"shape", required_argument, NULL, 'f'},
  {"bins", required_argument, NULL, 'b'},
  {"samples", required_argument, NULL, 'n'},
  {"seed", required_argument, NULL, 'r'},
  {"transits", required_argument, NULL, 'q'},
  {"autopilot", required_argument, NULL, 'a'},
  {"out", required_argument, NULL, 'o'},
  {"json", no_argument, NULL, 'j'},
  {"help", no_argument, NULL, 'h'},
  {NULL, 0, NULL, 0},
};

/* The tool's own defaults: the files it reads and writes, the scenario's delta eta. Those of the
   study and of the autopilot come from the objects. */
static const char      default_scenario[] = "NAME-scenarios.h5, NAME the strait folder's name", default_out[] = "risk.h5";
static const char      default_traffic[] = BOGAZ_DATADIR "/bosphorus/traffic.json", default_geometry[] = BOGAZ_DATADIR "/bosphorus";
static const PetscReal default_deta = 0.35;

static PetscErrorCode Usage(FILE *fp, RiskStudy study)
{
  RiskMethod    method;
  RiskShape     shape;
  PetscInt      b[4], nsamp;
  PetscInt64    seed;
  Ship          ship;
  ShipAutopilot ap;
  const char   *type;

  PetscFunctionBegin;
  PetscCall(RiskStudyGetMethod(study, &method));
  PetscCall(RiskStudyGetShape(study, &shape));
  PetscCall(RiskStudyGetBins(study, &b[0], &b[1], &b[2], &b[3]));
  PetscCall(RiskStudyGetSamples(study, &nsamp, &seed));
  PetscCall(ShipCreate(PETSC_COMM_SELF, &ship));
  PetscCall(ShipAutopilotCreate(ship, &ap));
  PetscCall(ShipAutopilotGetType(ap, &type));
  fprintf(fp,
          "Usage: traffic-risk [OPTIONS] [PETSc options]\n"
          "Regional collision and ramming/grounding risk of the strait's traffic under one current scenario.\n\n"
          "  --scenario FILE    scenario file of swe-solve (default %s)\n"
          "  --delta-eta M      the scenario's sea-level difference, m (default %g)\n"
          "  --scenario-name S  choose the scenario by its name instead, e.g. event_orkoz (a transient event)\n"
          "  --time S           transient scenarios: when the traffic enters the strait, s on the event's\n"
          "                     clock (default its start); ships sail on through the changing field\n"
          "  --traffic FILE     traffic description (default the strait folder's traffic.json, %s)\n"
          "  --geometry DIR     strait folder (default %s)\n"
          "  --method NAME      discrete (the reference study's propagation), montecarlo or lhs (default %s)\n"
          "  --shape NAME       shape function of the discrete method: constant, linear or gaussian (default %s)\n"
          "  --bins L,X,E,T     bins of LOA, entrance position, epsilon, tau (default %" PetscInt_FMT ",%" PetscInt_FMT ",%" PetscInt_FMT
          ",%" PetscInt_FMT ")\n"
          "  --samples N        transits per direction for montecarlo/lhs (default %" PetscInt_FMT ")\n"
          "  --seed N           seed of montecarlo/lhs (default %lld)\n"
          "  --transits Q       transits per year, overriding the traffic file\n"
          "  --autopilot NAME   %s (default) or %s\n"
          "  --out FILE.h5      results (default %s; .json, .csv and .geojson are written beside it)\n"
          "  --json             print the JSON summary on stdout instead of the table\n"
          "  --help             this text\n"
          "PETSc options (single dash) pass through and act after the options above, e.g. -risk_method lhs,\n"
          "-ship_hull kijima, -ap_lookahead 600, -log_view; the reports name what was run.\n",
          default_scenario, (double)default_deta, default_traffic, default_geometry, RiskMethodName(method), RiskShapeName(shape), b[0], b[1], b[2],
          b[3], nsamp, (long long)seed, type, strcmp(type, "study") ? "study (the reference study's manoeuvre decider)" : "los-pid", default_out);
  PetscCall(ShipAutopilotDestroy(&ap));
  PetscCall(ShipDestroy(&ship));
  PetscFunctionReturn(0);
}

typedef struct {
  PetscBool tty;
  double    t0;
} Progress;

static PetscErrorCode Monitor(void *ctx, PetscInt done, PetscInt total)
{
  Progress   *p = (Progress *)ctx;
  PetscMPIInt rank;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  if (p->tty && rank == 0) {
    int    w = 40, k = (int)(w * done / PetscMax(total, 1));
    double el = BogazToolWallTime() - p->t0;
    fprintf(stderr, "\r[%.*s%*s] %3d%% %6.1f s", k, "########################################", w - k, "", (int)(100 * done / PetscMax(total, 1)),
            el);
    /* time left, from the pace so far */
    if (done > 0 && done < total) fprintf(stderr, ", about %.0f s left ", el * (double)(total - done) / (double)done);
    else fprintf(stderr, "%20s", "");
    if (done >= total) fprintf(stderr, "\n");
    fflush(stderr);
  }
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------ outputs */

/* One text output through a registered temporary: renamed over path when complete, removed on
   failure or signal. */
static PetscErrorCode WriteText(const char path[], PetscErrorCode (*fn)(RiskReport, FILE *), RiskReport rep)
{
  char           tmp[PETSC_MAX_PATH_LEN];
  FILE          *fp;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(BogazFileCreateTemp(path, tmp, sizeof(tmp), &fp));
  ierr = fn(rep, fp);
  if (ierr) {
    PetscCall(BogazFileDiscard(&fp, tmp));
    PetscCall(ierr);
  }
  PetscCall(BogazFileCommit(&fp, tmp, path));
  PetscFunctionReturn(0);
}

static PetscErrorCode Run(int argc, char **argv)
{
  char      scenario[PETSC_MAX_PATH_LEN], traffic_path[PETSC_MAX_PATH_LEN], geometry[PETSC_MAX_PATH_LEN], out[PETSC_MAX_PATH_LEN], autopilot[64] = "";
  PetscReal deta = default_deta, q = -1, t_entry = NAN;
  char      sname[64] = "";
  PetscBool deta_set = PETSC_FALSE, json = PETSC_FALSE, traffic_set = PETSC_FALSE;
  RiskTraffic traffic;
  RiskStrait  strait;
  RiskStudy   study;
  RiskReport  rep;
  Progress    prog;
  PetscMPIInt rank;
  int         c;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  scenario[0] = 0; /* the strait folder's NAME-scenarios.h5 */
  PetscCall(PetscStrncpy(traffic_path, default_traffic, sizeof(traffic_path)));
  PetscCall(PetscStrncpy(geometry, default_geometry, sizeof(geometry)));
  PetscCall(PetscStrncpy(out, default_out, sizeof(out)));
  /* the study first: the long options go to its setters, its PETSc options act after them */
  PetscCall(RiskStudyCreate(PETSC_COMM_WORLD, &study));
  optind = 1;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":h", longopts, NULL)) != -1) {
    switch (c) {
    case 's': PetscCall(PetscStrncpy(scenario, optarg, sizeof(scenario))); break;
    case 'd':
      PetscCall(BogazParseReal("--delta-eta", optarg, -BOGAZ_DELTA_ETA_LIMIT, BOGAZ_DELTA_ETA_LIMIT, &deta));
      deta_set = PETSC_TRUE;
      break;
    case 'N':
      PetscCheck(optarg[0] && strlen(optarg) < sizeof(sname), PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "--scenario-name: '%s' is not a scenario name",
                 optarg);
      PetscCall(PetscStrncpy(sname, optarg, sizeof(sname)));
      break;
    case 'T': PetscCall(BogazParseReal("--time", optarg, -1e9, 1e9, &t_entry)); break;
    case 't':
      PetscCall(PetscStrncpy(traffic_path, optarg, sizeof(traffic_path)));
      traffic_set = PETSC_TRUE;
      break;
    case 'g': PetscCall(PetscStrncpy(geometry, optarg, sizeof(geometry))); break;
    case 'm': {
      RiskMethod m;
      PetscCall(RiskMethodFromName(optarg, &m));
      PetscCall(RiskStudySetMethod(study, m));
    } break;
    case 'f': {
      RiskShape sh;
      PetscCall(RiskShapeFromName(optarg, &sh));
      PetscCall(RiskStudySetShape(study, sh));
    } break;
    case 'b': {
      PetscReal v[4];
      PetscInt  n = 4, b[4];
      PetscCall(BogazParseRealList("--bins", optarg, 1, 200, &n, v));
      PetscCheck(n == 4, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "--bins needs four numbers L,X,E,T, got %" PetscInt_FMT, n);
      for (int k = 0; k < 4; k++) {
        PetscCheck(v[k] == (PetscInt)v[k], PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "--bins: %g is not a whole number", (double)v[k]);
        b[k] = (PetscInt)v[k];
      }
      PetscCall(RiskStudySetBins(study, b[0], b[1], b[2], b[3]));
    } break;
    case 'n': {
      PetscInt   n;
      PetscInt64 seed;
      PetscCall(BogazParseInt("--samples", optarg, 20, 10000000, &n));
      PetscCall(RiskStudyGetSamples(study, NULL, &seed));
      PetscCall(RiskStudySetSamples(study, n, seed));
    } break;
    case 'r': {
      PetscInt seed, n;
      PetscCall(BogazParseInt("--seed", optarg, 0, PETSC_MAX_INT, &seed));
      PetscCall(RiskStudyGetSamples(study, &n, NULL));
      PetscCall(RiskStudySetSamples(study, n, seed));
    } break;
    case 'q': PetscCall(BogazParseReal("--transits", optarg, 1e-6, 1e9, &q)); break;
    case 'a': PetscCall(PetscStrncpy(autopilot, optarg, sizeof(autopilot))); break;
    case 'o': PetscCall(PetscStrncpy(out, optarg, sizeof(out))); break;
    case 'j': json = PETSC_TRUE; break;
    case 'h':
      PetscCall(Usage(stdout, study));
      PetscCall(RiskStudyDestroy(&study));
      PetscFunctionReturn(0);
    case ':': SETERRQ(PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "option %s needs a value (see traffic-risk --help)", argv[optind - 1]);
    default: SETERRQ(PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "unknown option %s (see traffic-risk --help)", argv[optind - 1]);
    }
  }
  PetscCheck(optind == argc, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "unexpected argument '%s' (see traffic-risk --help)", argv[optind]);
  {
    size_t n = strlen(out);
    PetscCheck(n > 3 && !strcmp(out + n - 3, ".h5"), PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG,
               "--out %s must end in .h5 (the .json, .csv and .geojson files are named after it)", out);
  }
  /* the scenarios and the traffic of the strait studied, unless others are named */
  if (!scenario[0]) PetscCall(BogazStraitFileName(geometry, "-scenarios.h5", scenario, sizeof(scenario)));
  if (!traffic_set) PetscCall(PetscSNPrintf(traffic_path, sizeof(traffic_path), "%s/traffic.json", geometry));
  PetscCall(RiskTrafficLoad(traffic_path, &traffic));
  if (q > 0) PetscCall(RiskTrafficSetTransits(&traffic, q));
  PetscCheck(!(deta_set && sname[0]), PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "--delta-eta and --scenario-name both choose the scenario: give one");
  PetscCall(RiskStraitCreate(PETSC_COMM_WORLD, geometry, scenario, sname, deta, &traffic, &strait));
  if (autopilot[0]) PetscCall(RiskStraitSetAutopilot(strait, autopilot));
  if (t_entry == t_entry) PetscCall(RiskStraitSetEntryTime(strait, t_entry));
  PetscCall(RiskStraitSetFromOptions(strait));
  {
    /* a transient scenario: say when ships would outlast it */
    BogazCurrent cur;
    const char  *name, *kind;
    PetscReal    t0, t1, len, vmin = PetscMin(traffic.speed_kn[RISK_NORTH], traffic.speed_kn[RISK_SOUTH]) * BOGAZ_KNOT;
    PetscCall(RiskStraitGetCurrent(strait, &cur));
    PetscCall(BogazCurrentGetInfo(cur, &name, &kind, &t0, &t1));
    PetscCall(RiskStraitGetScenario(strait, NULL, NULL, NULL, &t_entry, NULL));
    PetscCall(RiskStraitGetLength(strait, &len));
    if (rank == 0 && !strcmp(kind, "transient") && t_entry + len / vmin > t1)
      fprintf(stderr,
              "traffic-risk: ships entering at %.0f s are still in the strait after the last level of %s (%.0f s); from then on they sail in that "
              "level's field\n",
              (double)t_entry, name, (double)t1);
  }
  PetscCall(RiskStudySetTraffic(study, &traffic));
  PetscCall(RiskStraitSetUpStudy(strait, study));
  PetscCall(RiskStudySetFromOptions(study));
  prog.tty = (PetscBool)isatty(STDERR_FILENO) && isatty(STDOUT_FILENO);
  prog.t0  = BogazToolWallTime();
  PetscCall(RiskStudySetMonitor(study, Monitor, &prog));
  PetscCall(RiskStudyRun(study));

  /* the reports, from what the study and the strait hold */
  PetscCall(RiskReportCreate(study, strait, &rep));
  PetscCall(RiskReportSetElapsed(rep, BogazToolWallTime() - prog.t0));
  if (rank == 0) {
    char base[PETSC_MAX_PATH_LEN], path[PETSC_MAX_PATH_LEN];
    BogazToolHoldSignals(); /* the four outputs change together: a signal waits until they are written */
    PetscCall(PetscStrncpy(base, out, sizeof(base)));
    base[strlen(base) - 3] = 0;
    PetscCall(RiskReportWriteHDF5(rep, out));
    PetscCall(PetscSNPrintf(path, sizeof(path), "%s.json", base));
    PetscCall(WriteText(path, RiskReportWriteJSON, rep));
    PetscCall(PetscSNPrintf(path, sizeof(path), "%s.csv", base));
    PetscCall(WriteText(path, RiskReportWriteCSV, rep));
    PetscCall(PetscSNPrintf(path, sizeof(path), "%s.geojson", base));
    PetscCall(WriteText(path, RiskReportWriteGeoJSON, rep));
    BogazToolReleaseSignals();
    if (json) PetscCall(RiskReportWriteJSON(rep, stdout));
    else {
      printf("traffic-risk: ");
      PetscCall(RiskReportWriteTable(rep, stdout));
      printf("wrote %s (+ %s.json, %s.csv, %s.geojson)\n", out, base, base, base);
    }
    fflush(stdout);
  }
  PetscCall(RiskReportDestroy(&rep));
  PetscCall(RiskStudyDestroy(&study));
  PetscCall(RiskStraitDestroy(&strait));
  PetscCall(RiskTrafficDestroy(&traffic));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  return BogazToolMain(argc, argv, longopts, "traffic-risk", "traffic-risk: regional casualty risk (see traffic-risk --help)", Run);
}

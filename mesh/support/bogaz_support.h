/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bogaz support library: what every tool shares (options, signals, atomic outputs, memory, HDF5 and JSON helpers, units). */
#ifndef BOGAZ_SUPPORT_H
#define BOGAZ_SUPPORT_H

#include <petscsys.h>
#include <hdf5.h>
#include <cjson/cJSON.h>
#include <stdio.h>

#if defined(__cplusplus)
extern "C" {
#endif

/* ------------------------------------------------------------------------------------- */
/* Units. SI inside; these convert at the edges (options, reports).                       */
/* ------------------------------------------------------------------------------------- */
#define BOGAZ_NAUTICAL_MILE    1852.0            /* m */
#define BOGAZ_KNOT             (1852.0 / 3600.0) /* m/s: one nautical mile an hour */
#define BOGAZ_DEG              (PETSC_PI / 180)  /* rad */
#define BOGAZ_SECONDS_PER_YEAR 31557600.0        /* s: Julian year of 365.25 days */
/* m/s^2: standard gravity (3rd CGPM, 1901), the one g of the currents and the ships; local gravity at
   41 N is 9.803 m/s^2, within 0.04 % of it */
#define BOGAZ_STANDARD_GRAVITY 9.80665
/* m: the largest sea-level difference across a strait the tools accept (--delta-eta, strait.json's sweep) */
#define BOGAZ_DELTA_ETA_LIMIT 2.0
/* Earth's rotation rate, rad/s (sidereal day), in the Coriolis parameter f = 2 Omega sin(latitude) */
#define BOGAZ_EARTH_ROTATION 7.2921e-5

/* ------------------------------------------------------------------------------------- */
/* Tools: arguments, errors, main()                                                       */
/* ------------------------------------------------------------------------------------- */
/* Split argv into the tool's GNU long options (--name[=value], or --name value when longopts says
   the option takes a value; -h; plain words) and PETSc options (single dash, with the next word
   as value unless it is an option) for PetscInitialize. Both arrays are calloc'ed, point into
   argv, and keep argv[0]. Returns non-zero only if out of memory. */
struct option;
int BogazToolSplitArgs(int argc, char **argv, const struct option *longopts, int *targc, char ***targv, int *pargc, char ***pargv);
/* Install an error handler that prints "<tool>: error: <message>" once instead of PETSc's
   traceback, and silence HDF5's automatic printing of its error stack (the messages carry its
   reason, see BogazH5Reason); -bogaz_traceback keeps both tracebacks. Installs the signal
   handlers (see BogazTempRegister). Call after PetscInitialize. */
PetscErrorCode BogazToolInitialize(const char tool[]);
/* PetscFinalize and the process exit status for an error code (0, or 1..125). After an HDF5 file
   could not be closed (its writes failed) the process ends here, with that status, without
   PETSc's and MPI's finalisation: HDF5 1.10 would crash on that file when it shuts down. */
int BogazToolFinalize(PetscErrorCode ierr);
/* The main() of every bogaz tool: split the arguments, initialise PETSc with the help line,
   install the error handler, call run(argc, argv) on the tool's own arguments, finalise, and
   return the exit status. */
int BogazToolMain(int argc, char **argv, const struct option *longopts, const char tool[], const char help[], PetscErrorCode (*run)(int, char **));
/* Strict number parsing for option values: the whole string must be a finite number
   (and, for the ranged form, within [lo, hi]). Errors name the option and the value. */
PetscErrorCode BogazParseReal(const char opt[], const char s[], PetscReal lo, PetscReal hi, PetscReal *v);
PetscErrorCode BogazParseInt(const char opt[], const char s[], PetscInt lo, PetscInt hi, PetscInt *v);
/* Comma-separated list of reals; *n in: capacity, out: count. */
PetscErrorCode BogazParseRealList(const char opt[], const char s[], PetscReal lo, PetscReal hi, PetscInt *n, PetscReal v[]);
/* Wall-clock time, s, from an arbitrary origin (monotonic: differences are elapsed times). */
double BogazToolWallTime(void);
/* A tool's default file name for a strait: the strait folder's name (the last component of geometry,
   trailing slashes dropped) followed by suffix, e.g. data/dardanelles and "-mesh.h5" give
   dardanelles-mesh.h5. Errors if it does not fit in len. */
PetscErrorCode BogazStraitFileName(const char geometry[], const char suffix[], char name[], size_t len);

/* ------------------------------------------------------------------------------------- */
/* Interrupt safety and atomic outputs                                                    */
/* ------------------------------------------------------------------------------------- */
/* BogazToolInitialize installs handlers of SIGINT, SIGTERM and SIGHUP: a signal unlinks every
   registered temporary file and ends the process with status 128 + the signal's number, so an
   interrupted tool leaves its completed outputs and no partial file (outputs are written to a
   temporary and renamed). BogazH5CreateTemp and BogazFileCreateTemp register their temporaries,
   their Commit and Discard unregister them. Between BogazToolHoldSignals and
   BogazToolReleaseSignals (nestable; used where several files must change together) the first
   signal waits for the release; a second one acts at once. Not collective. */
PetscErrorCode BogazTempRegister(const char path[]);
void           BogazTempUnregister(const char path[]);
void           BogazToolHoldSignals(void);
void           BogazToolReleaseSignals(void);
/* Atomic file creation: create "<path>.tmp-<pid>" for writing (HDF5), and later commit it by
   rename or discard it. The temporary is registered for removal on a signal (see
   BogazTempRegister) until it is committed or discarded. Errors name the file and give the
   system's reason. */
PetscErrorCode BogazH5CreateTemp(const char path[], char tmp[], size_t tmplen, hid_t *file);
PetscErrorCode BogazH5Commit(hid_t *file, const char tmp[], const char path[]);
PetscErrorCode BogazH5Discard(hid_t *file, const char tmp[]);
/* The same for a text file (XDMF, JSON, CSV, GeoJSON): Commit checks every write, closes and
   renames; Discard closes and removes. Both clear *fp. */
PetscErrorCode BogazFileCreateTemp(const char path[], char tmp[], size_t tmplen, FILE **fp);
PetscErrorCode BogazFileCommit(FILE **fp, const char tmp[], const char path[]);
PetscErrorCode BogazFileDiscard(FILE **fp, const char tmp[]);

/* ------------------------------------------------------------------------------------- */
/* Memory                                                                                 */
/* ------------------------------------------------------------------------------------- */
/* Memory the machine has available now, bytes: MemAvailable of /proc/meminfo, else free pages by
   sysconf; -1 if neither is known. */
PetscErrorCode BogazToolMemoryAvailable(double *bytes);
/* Refuse up front (PETSC_ERR_MEM, a message with both figures in GiB) a request whose estimated
   memory, bytes, exceeds what is available; what names the request ("meshing at 1.0 m", ...).
   Not collective: every rank calls it with the same estimate. */
PetscErrorCode BogazToolCheckMemory(double bytes, const char what[]);

/* ------------------------------------------------------------------------------------- */
/* HDF5                                                                                   */
/* ------------------------------------------------------------------------------------- */
/* Why the last HDF5 call of this thread failed, from its error stack, into buf (returned): the
   system's reason where HDF5 recorded one ("No space left on device", "File too large",
   "Permission denied"), else HDF5's innermost description ("file signature not found"); "" when
   the stack is empty. Call it before any other HDF5 call (each one clears the stack). */
const char *BogazH5Reason(char buf[], size_t len);
/* PetscCheck for HDF5 calls: on failure the message (printf-style) is followed by ": <reason>"
   (BogazH5Reason). Evaluate the HDF5 call in cond, e.g.
     BogazH5Check(H5Dwrite(...) >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot write dataset %s", name); */
#define BogazH5Check(cond, comm, ierr, ...)                      \
  do {                                                           \
    if (PetscUnlikely(!(cond))) {                                \
      char bz_h5msg_[PETSC_MAX_PATH_LEN + 512];                  \
      BogazH5Message(bz_h5msg_, sizeof(bz_h5msg_), __VA_ARGS__); \
      SETERRQ(comm, ierr, "%s", bz_h5msg_);                      \
    }                                                            \
  } while (0)
/* The message of BogazH5Check: fmt formatted, then ": <reason>" when HDF5 recorded one. */
void BogazH5Message(char buf[], size_t len, const char fmt[], ...) PETSC_ATTRIBUTE_FORMAT(3, 4);

/* Scalar attributes (string as UTF-8, float64, int64) and a list of UTF-8 strings on an HDF5
   object; errors name the attribute. Not collective. */
PetscErrorCode BogazH5WriteAttrString(hid_t obj, const char name[], const char value[]);
PetscErrorCode BogazH5WriteAttrReal(hid_t obj, const char name[], PetscReal value);
PetscErrorCode BogazH5WriteAttrInt(hid_t obj, const char name[], long long value);
PetscErrorCode BogazH5WriteAttrStrings(hid_t obj, const char name[], PetscInt n, const char *const values[]);
/* Read a scalar attribute of obj; where names obj in the messages ("file.h5:/mesh"). A missing
   attribute, or one of another kind, is an error naming it. The string (fixed or variable length,
   any character set) is allocated: PetscFree it. Not collective. */
PetscErrorCode BogazH5ReadAttrString(hid_t obj, const char where[], const char name[], char **value);
PetscErrorCode BogazH5ReadAttrInt(hid_t obj, const char where[], const char name[], long long *value);
PetscErrorCode BogazH5ReadAttrReal(hid_t obj, const char where[], const char name[], PetscReal *value);

/* ------------------------------------------------------------------------------------- */
/* JSON                                                                                   */
/* ------------------------------------------------------------------------------------- */
/* Print root formatted (cJSON_Print; non-finite numbers come out as null) and a newline to fp,
   and check the write (an error with the system's reason). Not collective: call on one rank. */
PetscErrorCode BogazJsonWrite(FILE *fp, const cJSON *root);

#if defined(__cplusplus)
}
#endif
#endif

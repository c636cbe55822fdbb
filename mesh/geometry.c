/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Strait geometry: GeoJSON reader (cJSON), projection (PROJ), centreline chainage, widths, depth model. */
#include "mesh_impl.h"
#include "bogaz_support.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <proj.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static PetscInt64 GeometrySerial = 0;

struct _p_BogazGeometry {
  MPI_Comm       comm;
  PetscInt64     serial; /* unique within the process, for caches of derived data */
  char           folder[PETSC_MAX_PATH_LEN];
  char           name[128];
  char           crs[256];
  char           end_name[2][128]; /* strait.json's `north` and `south`: what lies beyond the open ends */
  PetscReal      latitude;         /* deg: strait.json's `latitude_deg`, else the centreline's middle */
  PetscReal      resolution;       /* m: strait.json's `mesh_resolution_m`, else BOGAZ_MESH_DEFAULT_RESOLUTION */
  PetscInt       nsweep;           /* strait.json's `delta_eta_sweep_m`: the strait's default sweep (0 values: none given) */
  PetscReal     *sweep;
  PJ_CONTEXT    *pjctx;
  PJ            *pj; /* lon/lat -> projected, normalised to (lon, lat) axis order */
  BogazPolygon  *water;
  BogazLine      route[3]; /* centreline, northbound, southbound */
  PetscInt       nstation, ncheck, nmanoeuvre, nregion;
  BogazLine     *station, *check, *manoeuvre;
  BogazPolygon **region;
  char         **region_name;
  /* centreline measures */
  PetscReal *cum;    /* cumulative length at centreline vertices */
  PetscInt   nwidth; /* width table every width_ds metres of chainage */
  PetscReal  width_ds, *width;
  /* depth model (bathymetry.json's `model`) */
  const struct DepthModel *depth_model;
  char                     depth_label[256];
  PetscInt                 nthalweg;
  PetscReal               *thalweg; /* thalweg-parabolic: pairs (s, depth) */
  PetscReal                shore_depth;
  PetscInt                 grid_n[2]; /* xyz-grid: nodes in x and y */
  PetscReal                grid_x0[2], grid_dx[2], *grid_z, grid_min_depth;
  PetscBool                grid_lonlat; /* grid coordinates lon/lat (deg) rather than the strait's CRS */
};

static const char *route_roles[3] = {"centreline", "northbound", "southbound"};

/* ------------------------------------------------------------ JSON helpers */

static PetscErrorCode ReadJSON(const char folder[], const char file[], cJSON **root)
{
  char   path[PETSC_MAX_PATH_LEN];
  FILE  *fp;
  long   n;
  char  *buf;
  size_t got;

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/%s", folder, file));
  fp = fopen(path, "rb");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot open %s", path);
  fseek(fp, 0, SEEK_END);
  n = ftell(fp);
  fseek(fp, 0, SEEK_SET);
  PetscCheck(n > 0 && n < (1L << 30), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s is empty or too large", path);
  PetscCall(PetscMalloc1(n + 1, &buf));
  got = fread(buf, 1, (size_t)n, fp);
  fclose(fp);
  PetscCheck(got == (size_t)n, PETSC_COMM_SELF, PETSC_ERR_FILE_READ, "cannot read %s", path);
  buf[n] = 0;
  {
    const char *end = NULL;
    *root           = cJSON_ParseWithLengthOpts(buf, (size_t)n, &end, 0);
    if (!*root) {
      PetscInt line = 1;
      for (const char *c = buf; end && c < end; c++) line += (*c == '\n');
      PetscCall(PetscFree(buf));
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s is not valid JSON (error near line %" PetscInt_FMT ")", path, line);
    }
  }
  PetscCall(PetscFree(buf));
  PetscFunctionReturn(0);
}

static PetscErrorCode FeatureList(cJSON *root, const char file[], cJSON **features)
{
  cJSON *type = cJSON_GetObjectItemCaseSensitive(root, "type");

  PetscFunctionBegin;
  PetscCheck(cJSON_IsString(type) && !strcmp(type->valuestring, "FeatureCollection"), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: not a GeoJSON FeatureCollection", file);
  *features = cJSON_GetObjectItemCaseSensitive(root, "features");
  PetscCheck(cJSON_IsArray(*features), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: 'features' is missing or not an array", file);
  PetscFunctionReturn(0);
}

static const char *PropString(cJSON *feature, const char key[])
{
  cJSON *p = cJSON_GetObjectItemCaseSensitive(feature, "properties"), *v = p ? cJSON_GetObjectItemCaseSensitive(p, key) : NULL;
  return cJSON_IsString(v) ? v->valuestring : NULL;
}

static PetscBool PropNumber(cJSON *feature, const char key[], PetscReal *x)
{
  cJSON *p = cJSON_GetObjectItemCaseSensitive(feature, "properties"), *v = p ? cJSON_GetObjectItemCaseSensitive(p, key) : NULL;
  if (!cJSON_IsNumber(v)) return PETSC_FALSE;
  *x = v->valuedouble;
  return PETSC_TRUE;
}

static PetscErrorCode Geometry(cJSON *feature, const char file[], PetscInt k, const char type[], cJSON **coords)
{
  cJSON *g = cJSON_GetObjectItemCaseSensitive(feature, "geometry"), *t;

  PetscFunctionBegin;
  PetscCheck(cJSON_IsObject(g), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: feature %" PetscInt_FMT " has no geometry", file, k);
  t = cJSON_GetObjectItemCaseSensitive(g, "type");
  PetscCheck(cJSON_IsString(t) && !strcmp(t->valuestring, type), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: feature %" PetscInt_FMT " should be a %s, found %s", file, k, type, cJSON_IsString(t) ? t->valuestring : "(no type)");
  *coords = cJSON_GetObjectItemCaseSensitive(g, "coordinates");
  PetscCheck(cJSON_IsArray(*coords), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: feature %" PetscInt_FMT " has no coordinates array", file, k);
  PetscFunctionReturn(0);
}

static PetscErrorCode GeometryType(cJSON *feature, const char **type)
{
  cJSON *g = cJSON_GetObjectItemCaseSensitive(feature, "geometry"), *t = g ? cJSON_GetObjectItemCaseSensitive(g, "type") : NULL;

  PetscFunctionBegin;
  *type = cJSON_IsString(t) ? t->valuestring : "";
  PetscFunctionReturn(0);
}

/* A position [lon, lat] projected to (x, y). */
static PetscErrorCode Position(BogazGeometry G, cJSON *pos, const char file[], PetscInt k, PetscReal xy[2])
{
  cJSON   *a, *b;
  PJ_COORD c;

  PetscFunctionBegin;
  PetscCheck(cJSON_IsArray(pos) && cJSON_GetArraySize(pos) >= 2, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: feature %" PetscInt_FMT ": a position is not [lon, lat]", file, k);
  a = cJSON_GetArrayItem(pos, 0);
  b = cJSON_GetArrayItem(pos, 1);
  PetscCheck(cJSON_IsNumber(a) && cJSON_IsNumber(b), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: feature %" PetscInt_FMT ": a coordinate is not a number", file, k);
  PetscCheck(isfinite(a->valuedouble) && isfinite(b->valuedouble) && fabs(a->valuedouble) <= 180 && fabs(b->valuedouble) <= 90, PETSC_COMM_SELF,
             PETSC_ERR_FILE_UNEXPECTED, "%s: feature %" PetscInt_FMT ": position (%g, %g) is not a finite longitude/latitude", file, k,
             a->valuedouble, b->valuedouble);
  c = proj_trans(G->pj, PJ_FWD, proj_coord(a->valuedouble, b->valuedouble, 0, 0));
  PetscCheck(isfinite(c.xy.x) && isfinite(c.xy.y), PETSC_COMM_SELF, PETSC_ERR_LIB,
             "%s: feature %" PetscInt_FMT ": PROJ cannot project (%g, %g) to %s", file, k, a->valuedouble, b->valuedouble, G->crs);
  xy[0] = c.xy.x;
  xy[1] = c.xy.y;
  PetscFunctionReturn(0);
}

static PetscErrorCode LineFromCoords(BogazGeometry G, cJSON *coords, const char file[], PetscInt k, BogazLine *L)
{
  PetscInt n = cJSON_GetArraySize(coords), i = 0;
  cJSON   *pos;

  PetscFunctionBegin;
  PetscCheck(n >= 1, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: feature %" PetscInt_FMT " has no positions", file, k);
  L->n = n;
  PetscCall(PetscMalloc1(2 * n, &L->xy));
  cJSON_ArrayForEach(pos, coords)
  {
    PetscCall(Position(G, pos, file, k, &L->xy[2 * i]));
    i++;
  }
  PetscFunctionReturn(0);
}

/* Rings of a Polygon (or of every polygon of a MultiPolygon) appended to one BogazPolygon. Each
   GeoJSON ring must be closed (first position == last); the closing position is dropped. */
static PetscErrorCode PolygonFromRings(BogazGeometry G, cJSON *polys, PetscBool multi, const char file[], PetscInt k, BogazPolygon **poly)
{
  PetscInt nring = 0, *size, r = 0;
  cJSON   *p, *ring;

  PetscFunctionBegin;
  if (multi) {
    cJSON_ArrayForEach(p, polys) nring += cJSON_GetArraySize(p);
  } else nring = cJSON_GetArraySize(polys);
  PetscCheck(nring >= 1, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: feature %" PetscInt_FMT " has no rings", file, k);
  PetscCall(PetscMalloc1(nring, &size));
  for (PetscInt pass = 0; pass < 2; pass++) {
    r = 0;
    for (cJSON *pp = multi ? polys->child : polys; pp; pp = multi ? pp->next : NULL) {
      cJSON_ArrayForEach(ring, pp)
      {
        PetscInt n = cJSON_GetArraySize(ring);
        PetscCheck(cJSON_IsArray(ring) && n >= 4, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
                   "%s: feature %" PetscInt_FMT " ring %" PetscInt_FMT " has %" PetscInt_FMT " positions; a closed ring needs at least 4", file, k, r,
                   n);
        if (pass == 0) size[r] = n - 1;
        else {
          PetscReal first[2], last[2];
          PetscInt  i = 0;
          cJSON    *pos;
          PetscCall(Position(G, cJSON_GetArrayItem(ring, 0), file, k, first));
          PetscCall(Position(G, cJSON_GetArrayItem(ring, n - 1), file, k, last));
          PetscCheck(first[0] == last[0] && first[1] == last[1], PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
                     "%s: feature %" PetscInt_FMT " ring %" PetscInt_FMT " is not closed (its last position differs from its first)", file, k, r);
          cJSON_ArrayForEach(pos, ring)
          {
            if (i == n - 1) break;
            PetscCall(Position(G, pos, file, k, &(*poly)->xy[2 * ((*poly)->ring_start[r] + i)]));
            i++;
          }
        }
        r++;
      }
      if (!multi) break;
    }
    if (pass == 0) PetscCall(BogazPolygonCreate(nring, size, poly));
  }
  PetscCall(PetscFree(size));
  PetscFunctionReturn(0);
}

static PetscErrorCode LineDestroy(BogazLine *L)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(L->xy));
  PetscFunctionReturn(0);
}

static void LineInit(BogazLine *L)
{
  memset(L, 0, sizeof(*L));
  L->index    = -1;
  L->region   = -1;
  L->chainage = NAN;
  L->turn     = NAN;
}

static PetscErrorCode LineProperties(cJSON *f, BogazLine *L)
{
  const char *name = PropString(f, "name");
  PetscReal   x;

  PetscFunctionBegin;
  PetscCall(PetscStrncpy(L->name, name ? name : "", sizeof(L->name)));
  if (PropNumber(f, "index", &x)) L->index = (PetscInt)x;
  if (PropNumber(f, "region", &x)) L->region = (PetscInt)x;
  if (PropNumber(f, "chainage_m", &x)) L->chainage = x;
  if (PropNumber(f, "turn_deg", &x)) L->turn = x;
  PetscFunctionReturn(0);
}

/* Read every feature of a file that is a LineString (or Point, for points) into lines; an empty
   FeatureCollection is refused unless allow_empty (a straight strait has no manoeuvre points). */
static PetscErrorCode ReadLines(BogazGeometry G, const char file[], const char type[], PetscBool allow_empty, PetscInt *n, BogazLine **lines)
{
  cJSON   *root, *features, *f;
  PetscInt k = 0;

  PetscFunctionBegin;
  PetscCall(ReadJSON(G->folder, file, &root));
  PetscCall(FeatureList(root, file, &features));
  *n = cJSON_GetArraySize(features);
  PetscCheck(*n >= 1 || allow_empty, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: no features", file);
  PetscCall(PetscCalloc1(*n + 1, lines));
  cJSON_ArrayForEach(f, features)
  {
    cJSON *coords;
    LineInit(&(*lines)[k]);
    PetscCall(Geometry(f, file, k, type, &coords));
    if (!strcmp(type, "Point")) {
      (*lines)[k].n = 1;
      PetscCall(PetscMalloc1(2, &(*lines)[k].xy));
      PetscCall(Position(G, coords, file, k, (*lines)[k].xy));
    } else {
      PetscCall(LineFromCoords(G, coords, file, k, &(*lines)[k]));
      PetscCheck((*lines)[k].n >= 2, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
                 "%s: feature %" PetscInt_FMT " is a line with fewer than 2 positions", file, k);
    }
    PetscCall(LineProperties(f, &(*lines)[k]));
    k++;
  }
  cJSON_Delete(root);
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------ measures along the centreline */

static PetscErrorCode Project(BogazGeometry G, PetscReal x, PetscReal y, PetscReal *s, PetscReal *off)
{
  const BogazLine *c    = &G->route[0];
  PetscReal        best = PETSC_MAX_REAL;

  PetscFunctionBegin;
  *s   = 0;
  *off = 0;
  for (PetscInt i = 0; i + 1 < c->n; i++) {
    PetscReal ax = c->xy[2 * i], ay = c->xy[2 * i + 1], dx = c->xy[2 * i + 2] - ax, dy = c->xy[2 * i + 3] - ay;
    PetscReal l2 = dx * dx + dy * dy, t = l2 > 0 ? ((x - ax) * dx + (y - ay) * dy) / l2 : 0, d2;
    t  = PetscMax(0.0, PetscMin(1.0, t));
    d2 = PetscSqr(ax + t * dx - x) + PetscSqr(ay + t * dy - y);
    if (d2 < best) {
      PetscReal l = PetscSqrtReal(l2);
      best        = d2;
      *s          = G->cum[i] + t * l;
      *off        = l > 0 ? (dx * (y - ay) - dy * (x - ax)) / l : 0;
    }
  }
  PetscFunctionReturn(0);
}

PetscErrorCode BogazGeometryChainage(BogazGeometry G, PetscReal x, PetscReal y, PetscReal *s, PetscReal *offset)
{
  PetscReal o;

  PetscFunctionBegin;
  PetscCall(Project(G, x, y, s, &o));
  if (offset) *offset = o;
  PetscFunctionReturn(0);
}

/* Point of the centreline at chainage s. */
static void CentrelineAt(BogazGeometry G, PetscReal s, PetscReal p[2])
{
  const BogazLine *c = &G->route[0];
  PetscInt         i = 0;

  while (i + 2 < c->n && G->cum[i + 1] < s) i++;
  {
    PetscReal dx = c->xy[2 * i + 2] - c->xy[2 * i], dy = c->xy[2 * i + 3] - c->xy[2 * i + 1], l = PetscSqrtReal(dx * dx + dy * dy);
    PetscReal t = l > 0 ? (s - G->cum[i]) / l : 0;
    p[0]        = c->xy[2 * i] + t * dx;
    p[1]        = c->xy[2 * i + 1] + t * dy;
  }
}

/* Distance from p to the nearest edge of the water polygon whose tag is (open = false) or is not
   (open = true) a wall. */
static PetscReal EdgeDistance(const BogazPolygon *w, const PetscReal p[2], PetscBool open)
{
  PetscReal best = PETSC_MAX_REAL;
  for (PetscInt r = 0; r < w->nring; r++) {
    PetscInt s = w->ring_start[r], e = w->ring_start[r + 1];
    for (PetscInt i = s; i < e; i++) {
      PetscInt  j  = (i + 1 < e) ? i + 1 : s;
      PetscReal ax = w->xy[2 * i], ay = w->xy[2 * i + 1], dx = w->xy[2 * j] - ax, dy = w->xy[2 * j + 1] - ay;
      PetscReal l2 = dx * dx + dy * dy, t = l2 > 0 ? ((p[0] - ax) * dx + (p[1] - ay) * dy) / l2 : 0;
      if ((w->tag[i] != BOGAZ_BC_WALL) != open) continue;
      t    = PetscMax(0.0, PetscMin(1.0, t));
      best = PetscMin(best, PetscSqr(ax + t * dx - p[0]) + PetscSqr(ay + t * dy - p[1]));
    }
  }
  return PetscSqrtReal(best);
}

/* Distance from p to the nearest wall edge of the water polygon (open edges excluded). */
static PetscReal WallDistance(const BogazPolygon *w, const PetscReal p[2]) { return EdgeDistance(w, p, PETSC_FALSE); }

static PetscErrorCode BuildWidthTable(BogazGeometry G)
{
  const BogazLine *c = &G->route[0];
  PetscReal        L;

  PetscFunctionBegin;
  PetscCall(PetscMalloc1(c->n, &G->cum));
  G->cum[0] = 0;
  for (PetscInt i = 1; i < c->n; i++)
    G->cum[i] = G->cum[i - 1] + PetscSqrtReal(PetscSqr(c->xy[2 * i] - c->xy[2 * i - 2]) + PetscSqr(c->xy[2 * i + 1] - c->xy[2 * i - 1]));
  L = G->cum[c->n - 1];
  PetscCheck(L > 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "routes.geojson: the centreline has zero length");
  G->width_ds = 25.0;
  G->nwidth   = (PetscInt)(L / G->width_ds) + 2;
  PetscCall(PetscMalloc1(G->nwidth, &G->width));
  for (PetscInt k = 0; k < G->nwidth; k++) {
    PetscReal s = PetscMin(k * G->width_ds, L), p[2];
    CentrelineAt(G, s, p);
    if (k == 0 || k == G->nwidth - 1) {
      /* the ends lie on the open edges by the format, where the containment test's half-open rule
         and the rounding of the positions decide on which side: accept them within the tolerance */
      PetscReal d = EdgeDistance(G->water, p, PETSC_TRUE);
      PetscCheck(BogazPolygonContains_Private(G->water, p[0], p[1]) || d <= BOGAZ_OPEN_END_TOLERANCE, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
                 "routes.geojson: the centreline's %s (chainage %.0f m) lies outside the water, %.4g m from the nearest open edge "
                 "(an end may lie on an open edge within %g m)",
                 k == 0 ? "first position" : "last position", (double)s, (double)d, (double)BOGAZ_OPEN_END_TOLERANCE);
    } else
      PetscCheck(BogazPolygonContains_Private(G->water, p[0], p[1]), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
                 "routes.geojson: the centreline leaves the water at chainage %.0f m", (double)s);
    /* W(s): diameter of the largest wall-free circle centred on the centreline (data/bosphorus/README) */
    G->width[k] = 2 * WallDistance(G->water, p);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode BogazGeometryWidth(BogazGeometry G, PetscReal s, PetscReal *width)
{
  PetscReal f = s / G->width_ds;
  PetscInt  k;

  PetscFunctionBegin;
  f = PetscMax(0.0, PetscMin((PetscReal)(G->nwidth - 1), f));
  k = PetscMin((PetscInt)f, G->nwidth - 2);
  f -= k;
  *width = (1 - f) * G->width[k] + f * G->width[k + 1];
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------ depth models */

/* A depth model: bathymetry.json's `model` names one; Read takes the rest of the file, DepthAt gives
   the still-water depth (m, positive down) at (x, y) with d_wall the distance to the nearest wall. */
struct DepthModel {
  const char *name;
  PetscErrorCode (*Read)(BogazGeometry, cJSON *, const char[]);
  PetscErrorCode (*DepthAt)(BogazGeometry, PetscReal, PetscReal, PetscReal, PetscReal *);
};

static PetscErrorCode ReadThalweg(BogazGeometry G, cJSON *root, const char file[])
{
  cJSON   *t, *pair;
  PetscInt k = 0;

  PetscFunctionBegin;
  t = cJSON_GetObjectItemCaseSensitive(root, "shore_depth_m");
  PetscCheck(cJSON_IsNumber(t) && t->valuedouble > 0 && isfinite(t->valuedouble), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: 'shore_depth_m' must be a positive number", file);
  G->shore_depth = t->valuedouble;
  t              = cJSON_GetObjectItemCaseSensitive(root, "thalweg");
  PetscCheck(cJSON_IsArray(t) && cJSON_GetArraySize(t) >= 2, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: 'thalweg' must be a list of at least two [chainage_m, depth_m] pairs", file);
  G->nthalweg = cJSON_GetArraySize(t);
  PetscCall(PetscMalloc1(2 * G->nthalweg, &G->thalweg));
  cJSON_ArrayForEach(pair, t)
  {
    cJSON *a = cJSON_GetArrayItem(pair, 0), *b = cJSON_GetArrayItem(pair, 1);
    PetscCheck(cJSON_IsArray(pair) && cJSON_IsNumber(a) && cJSON_IsNumber(b) && isfinite(a->valuedouble) && b->valuedouble > 0, PETSC_COMM_SELF,
               PETSC_ERR_FILE_UNEXPECTED, "%s: thalweg entry %" PetscInt_FMT " is not [chainage_m, positive depth_m]", file, k);
    G->thalweg[2 * k]     = a->valuedouble;
    G->thalweg[2 * k + 1] = b->valuedouble;
    PetscCheck(k == 0 || G->thalweg[2 * k] > G->thalweg[2 * k - 2], PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s: thalweg chainages must increase (entry %" PetscInt_FMT ")", file, k);
    PetscCheck(G->thalweg[2 * k + 1] >= G->shore_depth, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s: thalweg entry %" PetscInt_FMT " is shallower than the shore depth", file, k);
    k++;
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode ThalwegDepthAt(BogazGeometry G, PetscReal x, PetscReal y, PetscReal d_wall, PetscReal *depth)
{
  PetscReal s, off, W, ht, r;
  PetscInt  k = 0;

  PetscFunctionBegin;
  PetscCall(Project(G, x, y, &s, &off));
  PetscCall(BogazGeometryWidth(G, s, &W));
  /* thalweg depth: piecewise linear in chainage, constant beyond the table */
  if (s <= G->thalweg[0]) ht = G->thalweg[1];
  else if (s >= G->thalweg[2 * G->nthalweg - 2]) ht = G->thalweg[2 * G->nthalweg - 1];
  else {
    while (G->thalweg[2 * k + 2] < s) k++;
    ht =
      G->thalweg[2 * k + 1] + (s - G->thalweg[2 * k]) / (G->thalweg[2 * k + 2] - G->thalweg[2 * k]) * (G->thalweg[2 * k + 3] - G->thalweg[2 * k + 1]);
  }
  /* parabolic cross-section: h = h_shore + (h_t - h_shore)(2r - r^2), r = d_wall / (W/2) */
  r      = PetscMin(1.0, d_wall / (0.5 * W));
  *depth = G->shore_depth + (ht - G->shore_depth) * (2 * r - r * r);
  PetscFunctionReturn(0);
}

/* Index of v in the lattice x0 + i dx (i = 0..n-1), -1 if it is not on it (to 1e-6 of a step). */
static PetscInt LatticeIndex(PetscReal v, PetscReal x0, PetscReal dx, PetscInt n)
{
  PetscReal f = (v - x0) / dx;
  PetscInt  i = (PetscInt)PetscFloorReal(f + 0.5);
  return (i >= 0 && i < n && PetscAbsReal(f - i) <= 1e-6) ? i : -1;
}

/* A regular grid of depths as x y z text lines (what `gmt grd2xyz` writes), in the strait's CRS
   (m) or in lon/lat (deg); see data/README.md for the format. */
static PetscErrorCode ReadGrid(BogazGeometry G, cJSON *root, const char file[])
{
  cJSON      *t;
  char        path[PETSC_MAX_PATH_LEN], line[512];
  const char *gfile;
  FILE       *fp;
  PetscInt    n = 0, cap = 1024, lineno = 0;
  PetscReal  *pts, lo[2] = {PETSC_MAX_REAL, PETSC_MAX_REAL}, hi[2] = {-PETSC_MAX_REAL, -PETSC_MAX_REAL}, sign;

  PetscFunctionBegin;
  t = cJSON_GetObjectItemCaseSensitive(root, "file");
  PetscCheck(cJSON_IsString(t) && t->valuestring[0], PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: 'file' (the x y z grid file) is missing", file);
  gfile = t->valuestring;
  t     = cJSON_GetObjectItemCaseSensitive(root, "coordinates");
  PetscCheck(cJSON_IsString(t) && (!strcmp(t->valuestring, "lonlat") || !strcmp(t->valuestring, "projected")), PETSC_COMM_SELF,
             PETSC_ERR_FILE_UNEXPECTED, "%s: 'coordinates' must be \"lonlat\" or \"projected\" (the strait's CRS)", file);
  G->grid_lonlat = (PetscBool)!strcmp(t->valuestring, "lonlat");
  t              = cJSON_GetObjectItemCaseSensitive(root, "z");
  PetscCheck(cJSON_IsString(t) && (!strcmp(t->valuestring, "depth") || !strcmp(t->valuestring, "elevation")), PETSC_COMM_SELF,
             PETSC_ERR_FILE_UNEXPECTED, "%s: 'z' must be \"depth\" (positive down) or \"elevation\" (positive up, GMT's convention)", file);
  sign = !strcmp(t->valuestring, "depth") ? 1.0 : -1.0;
  t    = cJSON_GetObjectItemCaseSensitive(root, "min_depth_m");
  PetscCheck(cJSON_IsNumber(t) && t->valuedouble > 0 && isfinite(t->valuedouble), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: 'min_depth_m' (the depth shallower grid values are raised to) must be a positive number", file);
  G->grid_min_depth = t->valuedouble;
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/%s", G->folder, gfile));
  fp = fopen(path, "r");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "%s: cannot open the grid file %s", file, path);
  PetscCall(PetscMalloc1(3 * cap, &pts));
  while (fgets(line, sizeof(line), fp)) {
    char  *c = line, *end;
    double v[3];
    lineno++;
    while (*c == ' ' || *c == '\t') c++;
    if (*c == '#' || *c == '\n' || *c == '\r' || !*c) continue;
    for (int k = 0; k < 3; k++) {
      while (*c == ' ' || *c == '\t' || *c == ',') c++;
      v[k] = strtod(c, &end);
      if (end == c) {
        fclose(fp);
        PetscCall(PetscFree(pts));
        SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s:%" PetscInt_FMT ": expected three numbers x y z", path, lineno);
      }
      c = end;
    }
    if (!isfinite(v[0]) || !isfinite(v[1])) {
      fclose(fp);
      PetscCall(PetscFree(pts));
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s:%" PetscInt_FMT ": x and y must be finite", path, lineno);
    }
    if (n == cap) {
      PetscReal *more;
      PetscCall(PetscMalloc1(6 * cap, &more));
      PetscCall(PetscArraycpy(more, pts, 3 * cap));
      PetscCall(PetscFree(pts));
      pts = more;
      cap *= 2;
    }
    pts[3 * n] = v[0], pts[3 * n + 1] = v[1], pts[3 * n + 2] = isfinite(v[2]) ? sign * v[2] : NAN;
    for (int k = 0; k < 2; k++) lo[k] = PetscMin(lo[k], v[k]), hi[k] = PetscMax(hi[k], v[k]);
    n++;
  }
  fclose(fp);
  PetscCheck(n >= 4, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: %" PetscInt_FMT " grid points; a grid needs at least 2 x 2", path, n);
  /* the spacing in each direction: the smallest positive gap to the grid's lowest coordinate */
  for (int k = 0; k < 2; k++) {
    PetscReal dmin = PETSC_MAX_REAL;
    for (PetscInt i = 0; i < n; i++)
      if (pts[3 * i + k] - lo[k] > 1e-9 * (hi[k] - lo[k])) dmin = PetscMin(dmin, pts[3 * i + k] - lo[k]);
    PetscCheck(dmin < PETSC_MAX_REAL, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: every grid point has the same %c", path, k ? 'y' : 'x');
    G->grid_x0[k] = lo[k];
    G->grid_dx[k] = dmin;
    G->grid_n[k]  = (PetscInt)PetscFloorReal((hi[k] - lo[k]) / dmin + 0.5) + 1;
  }
  PetscCheck(G->grid_n[0] * G->grid_n[1] == n, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s: %" PetscInt_FMT " points do not make a regular %" PetscInt_FMT " x %" PetscInt_FMT " grid (spacing %g, %g)", path, n, G->grid_n[0],
             G->grid_n[1], (double)G->grid_dx[0], (double)G->grid_dx[1]);
  PetscCall(PetscMalloc1(n, &G->grid_z));
  for (PetscInt i = 0; i < n; i++) G->grid_z[i] = PETSC_MAX_REAL; /* not yet seen */
  for (PetscInt i = 0; i < n; i++) {
    PetscInt ix = LatticeIndex(pts[3 * i], G->grid_x0[0], G->grid_dx[0], G->grid_n[0]);
    PetscInt iy = LatticeIndex(pts[3 * i + 1], G->grid_x0[1], G->grid_dx[1], G->grid_n[1]);
    if (ix < 0 || iy < 0 || G->grid_z[iy * G->grid_n[0] + ix] != PETSC_MAX_REAL) {
      PetscReal x = pts[3 * i], y = pts[3 * i + 1];
      PetscCall(PetscFree(pts));
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: point %" PetscInt_FMT " (%g, %g) is %s", path, i + 1, (double)x, (double)y,
              ix < 0 || iy < 0 ? "off the regular grid" : "a repeated grid node");
    }
    G->grid_z[iy * G->grid_n[0] + ix] = pts[3 * i + 2];
  }
  PetscCall(PetscFree(pts));
  PetscFunctionReturn(0);
}

/* Bilinear interpolation in the grid cell holding the point (in the grid's coordinates); a corner
   without a value (NaN) drops out and the others' weights are rescaled to sum to one. */
static PetscErrorCode GridDepthAt(BogazGeometry G, PetscReal x, PetscReal y, PetscReal d_wall, PetscReal *depth)
{
  PetscReal q[2] = {x, y}, f[2], sum = 0, wsum = 0;
  PetscInt  i[2];

  PetscFunctionBegin;
  (void)d_wall;
  if (G->grid_lonlat) {
    PetscReal xy[2] = {x, y};
    PetscCall(BogazGeometryToLonLat(G, 1, xy, q));
  }
  for (int k = 0; k < 2; k++) {
    PetscReal g = (q[k] - G->grid_x0[k]) / G->grid_dx[k];
    PetscCheck(g >= -1e-9 && g <= G->grid_n[k] - 1 + 1e-9, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "bathymetry.json: the point (%.2f, %.2f) m of the mesh lies outside the depth grid (%s %g to %g)", (double)x, (double)y, k ? "y" : "x",
               (double)G->grid_x0[k], (double)(G->grid_x0[k] + (G->grid_n[k] - 1) * G->grid_dx[k]));
    i[k] = PetscMin(PetscMax((PetscInt)PetscFloorReal(g), 0), G->grid_n[k] - 2);
    f[k] = PetscMin(1.0, PetscMax(0.0, g - i[k]));
  }
  for (int c = 0; c < 4; c++) {
    PetscInt  cx = c & 1, cy = c >> 1;
    PetscReal w = (cx ? f[0] : 1 - f[0]) * (cy ? f[1] : 1 - f[1]), z = G->grid_z[(i[1] + cy) * G->grid_n[0] + i[0] + cx];
    if (z != z || w == 0) continue;
    sum += w * z;
    wsum += w;
  }
  PetscCheck(wsum > 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "bathymetry.json: the depth grid has no value (NaN) around the point (%.2f, %.2f) m of the mesh", (double)x, (double)y);
  *depth = PetscMax(G->grid_min_depth, sum / wsum);
  PetscFunctionReturn(0);
}

static const struct DepthModel DepthModels[] = {
  {"thalweg-parabolic", ReadThalweg, ThalwegDepthAt},
  {"xyz-grid", ReadGrid, GridDepthAt},
};

static PetscErrorCode ReadBathymetry(BogazGeometry G)
{
  cJSON      *root, *t;
  const char *file = "bathymetry.json";

  PetscFunctionBegin;
  PetscCall(ReadJSON(G->folder, file, &root));
  t = cJSON_GetObjectItemCaseSensitive(root, "model");
  for (size_t m = 0; m < sizeof(DepthModels) / sizeof(DepthModels[0]); m++)
    if (cJSON_IsString(t) && !strcmp(t->valuestring, DepthModels[m].name)) G->depth_model = &DepthModels[m];
  if (!G->depth_model) {
    cJSON_Delete(root);
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: 'model' must be \"thalweg-parabolic\" or \"xyz-grid\"", file);
  }
  t = cJSON_GetObjectItemCaseSensitive(root, "label");
  PetscCall(PetscStrncpy(G->depth_label, cJSON_IsString(t) ? t->valuestring : G->depth_model->name, sizeof(G->depth_label)));
  {
    PetscErrorCode ierr = G->depth_model->Read(G, root, file);
    cJSON_Delete(root);
    PetscCall(ierr);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode BogazGeometryDepthAt_Private(BogazGeometry G, PetscReal x, PetscReal y, PetscReal d_wall, PetscReal *depth)
{
  PetscFunctionBegin;
  PetscCall(G->depth_model->DepthAt(G, x, y, d_wall, depth));
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------ loading */

static PetscErrorCode ReadStrait(BogazGeometry G)
{
  cJSON *root, *t;

  PetscFunctionBegin;
  PetscCall(ReadJSON(G->folder, "strait.json", &root));
  t = cJSON_GetObjectItemCaseSensitive(root, "name");
  PetscCall(PetscStrncpy(G->name, cJSON_IsString(t) ? t->valuestring : "", sizeof(G->name)));
  t = cJSON_GetObjectItemCaseSensitive(root, "crs");
  PetscCheck(cJSON_IsString(t), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "strait.json: 'crs' (the projected CRS, e.g. \"EPSG:32635\") is missing");
  PetscCheck(strlen(t->valuestring) < sizeof(G->crs), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "strait.json: 'crs' is longer than %d characters",
             (int)sizeof(G->crs) - 1);
  PetscCall(PetscStrncpy(G->crs, t->valuestring, sizeof(G->crs)));
  /* what lies beyond each open end: named in the tools' messages and files */
  for (int e = 0; e < 2; e++) {
    const char *key = e == 0 ? "north" : "south";
    t               = cJSON_GetObjectItemCaseSensitive(root, key);
    PetscCheck(!t || (cJSON_IsString(t) && t->valuestring[0]), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "strait.json: '%s' (what lies beyond the open-%s end) must be a non-empty string", key, key);
    PetscCall(PetscSNPrintf(G->end_name[e], sizeof(G->end_name[e]), "%s", t ? t->valuestring : (e == 0 ? "open-north end" : "open-south end")));
  }
  G->latitude = NAN;
  t           = cJSON_GetObjectItemCaseSensitive(root, "latitude_deg");
  if (t) {
    PetscCheck(cJSON_IsNumber(t) && PetscAbsReal(t->valuedouble) <= 90, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "strait.json: 'latitude_deg' must be a number in [-90, 90] (the latitude the Coriolis parameter is taken at)");
    G->latitude = t->valuedouble;
  }
  G->resolution = BOGAZ_MESH_DEFAULT_RESOLUTION;
  t             = cJSON_GetObjectItemCaseSensitive(root, "mesh_resolution_m");
  if (t) {
    PetscCheck(cJSON_IsNumber(t) && t->valuedouble >= 5 && t->valuedouble <= 1000, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "strait.json: 'mesh_resolution_m' must be a number in [5, 1000] (the default element size in the narrowest section, m)");
    G->resolution = t->valuedouble;
  }
  t = cJSON_GetObjectItemCaseSensitive(root, "delta_eta_sweep_m");
  if (t) {
    const cJSON *v;
    PetscInt     k = 0;
    PetscCheck(cJSON_IsArray(t) && cJSON_GetArraySize(t) > 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "strait.json: 'delta_eta_sweep_m' must be a non-empty array of numbers (the strait's default sweep of delta eta, m)");
    G->nsweep = cJSON_GetArraySize(t);
    PetscCall(PetscMalloc1(G->nsweep, &G->sweep));
    cJSON_ArrayForEach(v, t)
    {
      PetscCheck(cJSON_IsNumber(v) && PetscAbsReal(v->valuedouble) <= BOGAZ_DELTA_ETA_LIMIT, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
                 "strait.json: 'delta_eta_sweep_m' entry %" PetscInt_FMT " must be a number in [-%.1f, %.1f] m", k, (double)BOGAZ_DELTA_ETA_LIMIT,
                 (double)BOGAZ_DELTA_ETA_LIMIT);
      G->sweep[k++] = v->valuedouble;
    }
  }
  cJSON_Delete(root);
  {
    PJ *P = proj_create_crs_to_crs(G->pjctx, "EPSG:4326", G->crs, NULL);
    PetscCheck(P, PETSC_COMM_SELF, PETSC_ERR_LIB, "PROJ cannot build a transformation from EPSG:4326 to %s: %s", G->crs,
               proj_context_errno_string(G->pjctx, proj_context_errno(G->pjctx)));
    G->pj = proj_normalize_for_visualization(G->pjctx, P);
    proj_destroy(P);
    PetscCheck(G->pj, PETSC_COMM_SELF, PETSC_ERR_LIB, "PROJ cannot normalise the transformation to %s", G->crs);
  }
  PetscFunctionReturn(0);
}

static PetscReal PointLineDistance(const BogazLine *L, const PetscReal p[2])
{
  PetscReal best = PETSC_MAX_REAL;
  for (PetscInt i = 0; i + 1 < L->n; i++) {
    PetscReal ax = L->xy[2 * i], ay = L->xy[2 * i + 1], dx = L->xy[2 * i + 2] - ax, dy = L->xy[2 * i + 3] - ay;
    PetscReal l2 = dx * dx + dy * dy, t = l2 > 0 ? ((p[0] - ax) * dx + (p[1] - ay) * dy) / l2 : 0;
    t    = PetscMax(0.0, PetscMin(1.0, t));
    best = PetscMin(best, PetscSqr(ax + t * dx - p[0]) + PetscSqr(ay + t * dy - p[1]));
  }
  return PetscSqrtReal(best);
}

static PetscErrorCode ReadWater(BogazGeometry G)
{
  const char *file = "water.geojson";
  cJSON      *root, *features, *f;
  PetscInt    k = 0, nwater = 0;
  BogazLine   open[2];
  PetscBool   have[2] = {PETSC_FALSE, PETSC_FALSE};

  PetscFunctionBegin;
  LineInit(&open[0]);
  LineInit(&open[1]);
  PetscCall(ReadJSON(G->folder, file, &root));
  PetscCall(FeatureList(root, file, &features));
  cJSON_ArrayForEach(f, features)
  {
    const char *role = PropString(f, "role");
    cJSON      *coords;
    PetscCheck(role, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s: feature %" PetscInt_FMT " has no 'role' property (water, open-north or open-south)", file, k);
    if (!strcmp(role, "water")) {
      PetscCheck(nwater == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: more than one water polygon", file);
      PetscCall(Geometry(f, file, k, "Polygon", &coords));
      PetscCall(PolygonFromRings(G, coords, PETSC_FALSE, file, k, &G->water));
      nwater++;
    } else if (!strcmp(role, "open-north") || !strcmp(role, "open-south")) {
      PetscInt o = !strcmp(role, "open-south");
      PetscCheck(!have[o], PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: two %s lines", file, role);
      PetscCall(Geometry(f, file, k, "LineString", &coords));
      PetscCall(LineFromCoords(G, coords, file, k, &open[o]));
      PetscCheck(open[o].n >= 2, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: the %s line needs two positions", file, role);
      have[o] = PETSC_TRUE;
    } else SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: feature %" PetscInt_FMT " has unknown role '%s'", file, k, role);
    k++;
  }
  cJSON_Delete(root);
  PetscCheck(nwater == 1, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: no feature with role 'water'", file);
  PetscCheck(have[0] && have[1], PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: the open-north and open-south lines are both required", file);
  /* tag the ring edges lying on an open line (both ends and the midpoint within 1 mm) */
  for (PetscInt o = 0; o < 2; o++) {
    PetscInt ntag = 0;
    for (PetscInt r = 0; r < G->water->nring; r++) {
      PetscInt s = G->water->ring_start[r], e = G->water->ring_start[r + 1];
      for (PetscInt i = s; i < e; i++) {
        PetscInt  j      = (i + 1 < e) ? i + 1 : s;
        PetscReal mid[2] = {0.5 * (G->water->xy[2 * i] + G->water->xy[2 * j]), 0.5 * (G->water->xy[2 * i + 1] + G->water->xy[2 * j + 1])};
        if (PointLineDistance(&open[o], &G->water->xy[2 * i]) < 1e-3 && PointLineDistance(&open[o], &G->water->xy[2 * j]) < 1e-3 &&
            PointLineDistance(&open[o], mid) < 1e-3) {
          G->water->tag[i] = o == 0 ? BOGAZ_BC_OPEN_NORTH : BOGAZ_BC_OPEN_SOUTH;
          ntag++;
        }
      }
    }
    PetscCheck(ntag > 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: the %s line does not lie along an edge of the water polygon", file,
               o == 0 ? "open-north" : "open-south");
    PetscCall(LineDestroy(&open[o]));
  }
  {
    PetscErrorCode ierr = BogazPolygonValidate(G->water);
    PetscCheck(!ierr, PETSC_COMM_SELF, ierr, "%s: the water polygon is not valid", file);
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode ReadRoutes(BogazGeometry G)
{
  PetscInt   n;
  BogazLine *lines;
  cJSON     *root, *features, *f;
  PetscInt   k = 0;

  PetscFunctionBegin;
  PetscCall(ReadLines(G, "routes.geojson", "LineString", PETSC_FALSE, &n, &lines));
  /* roles are in the properties: read them again from the file */
  PetscCall(ReadJSON(G->folder, "routes.geojson", &root));
  PetscCall(FeatureList(root, "routes.geojson", &features));
  for (int r = 0; r < 3; r++) LineInit(&G->route[r]);
  cJSON_ArrayForEach(f, features)
  {
    const char *role = PropString(f, "role");
    for (int r = 0; r < 3; r++)
      if (role && !strcmp(role, route_roles[r])) {
        PetscCheck(!G->route[r].xy, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "routes.geojson: two routes with role '%s'", role);
        G->route[r] = lines[k];
        lines[k].xy = NULL;
      }
    k++;
  }
  cJSON_Delete(root);
  for (PetscInt i = 0; i < n; i++) PetscCall(LineDestroy(&lines[i]));
  PetscCall(PetscFree(lines));
  for (int r = 0; r < 3; r++)
    PetscCheck(G->route[r].xy, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "routes.geojson: no route with role '%s'", route_roles[r]);
  PetscFunctionReturn(0);
}

static PetscErrorCode ReadRegions(BogazGeometry G)
{
  const char *file = "regions.geojson";
  cJSON      *root, *features, *f;
  PetscInt    k = 0;

  PetscFunctionBegin;
  PetscCall(ReadJSON(G->folder, file, &root));
  PetscCall(FeatureList(root, file, &features));
  G->nregion = cJSON_GetArraySize(features);
  PetscCheck(G->nregion >= 1, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "%s: no regions", file);
  PetscCall(PetscCalloc2(G->nregion, &G->region, G->nregion, &G->region_name));
  cJSON_ArrayForEach(f, features)
  {
    const char *type, *name = PropString(f, "name");
    cJSON      *coords;
    PetscReal   idx;
    PetscCheck(PropNumber(f, "index", &idx) && idx == k, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s: feature %" PetscInt_FMT " must have index %" PetscInt_FMT " (regions are listed south to north)", file, k, k);
    PetscCall(GeometryType(f, &type));
    PetscCall(Geometry(f, file, k, !strcmp(type, "MultiPolygon") ? "MultiPolygon" : "Polygon", &coords));
    PetscCall(PolygonFromRings(G, coords, (PetscBool)!strcmp(type, "MultiPolygon"), file, k, &G->region[k]));
    PetscCall(PetscStrallocpy(name ? name : "", &G->region_name[k]));
    k++;
  }
  cJSON_Delete(root);
  PetscFunctionReturn(0);
}

PetscErrorCode BogazGeometryLoad(MPI_Comm comm, const char *folder, BogazGeometry *geom)
{
  BogazGeometry G;
  PetscBool     isdir;

  PetscFunctionBegin;
  *geom = NULL;
  PetscCall(PetscTestDirectory(folder, 'r', &isdir));
  PetscCheck(isdir, comm, PETSC_ERR_FILE_OPEN, "geometry folder %s does not exist or is not readable", folder);
  PetscCall(PetscNew(&G));
  G->comm   = comm;
  G->serial = ++GeometrySerial;
  PetscCall(PetscStrncpy(G->folder, folder, sizeof(G->folder)));
  G->pjctx = proj_context_create();
  PetscCheck(G->pjctx, comm, PETSC_ERR_LIB, "cannot create a PROJ context");
  proj_log_level(G->pjctx, PJ_LOG_NONE); /* errors are reported by bogaz, naming the file */
  *geom = G;                             /* so that BogazGeometryDestroy can clean up after an error below */
  PetscCall(ReadStrait(G));
  PetscCall(ReadWater(G));
  PetscCall(ReadRoutes(G));
  PetscCall(BuildWidthTable(G));
  if (G->latitude != G->latitude) {
    /* no latitude_deg: the latitude of the centreline's middle */
    PetscReal p[2], ll[2];
    CentrelineAt(G, 0.5 * G->cum[G->route[0].n - 1], p);
    PetscCall(BogazGeometryToLonLat(G, 1, p, ll));
    PetscCheck(PetscAbsReal(ll[1]) <= 90, comm, PETSC_ERR_LIB, "PROJ cannot project the centreline's middle back to latitude/longitude");
    G->latitude = ll[1];
  }
  PetscCall(ReadLines(G, "stations.geojson", "LineString", PETSC_FALSE, &G->nstation, &G->station));
  for (PetscInt i = 0; i < G->nstation; i++)
    PetscCheck(G->station[i].index == i, comm, PETSC_ERR_FILE_UNEXPECTED,
               "stations.geojson: feature %" PetscInt_FMT " must have index %" PetscInt_FMT " (stations are listed south to north)", i, i);
  PetscCall(ReadLines(G, "checklines.geojson", "LineString", PETSC_FALSE, &G->ncheck, &G->check));
  PetscCall(ReadLines(G, "manoeuvre_points.geojson", "Point", PETSC_TRUE, &G->nmanoeuvre, &G->manoeuvre));
  PetscCall(ReadRegions(G));
  PetscCheck(G->nregion == G->nstation - 1, comm, PETSC_ERR_FILE_UNEXPECTED,
             "%" PetscInt_FMT " regions between %" PetscInt_FMT " stations: there must be one region fewer than stations", G->nregion, G->nstation);
  for (PetscInt i = 0; i < G->ncheck; i++)
    PetscCheck(G->check[i].region >= 0 && G->check[i].region < G->nregion, comm, PETSC_ERR_FILE_UNEXPECTED,
               "checklines.geojson: feature %" PetscInt_FMT " has region %" PetscInt_FMT ", outside 0..%" PetscInt_FMT, i, G->check[i].region,
               G->nregion - 1);
  PetscCall(ReadBathymetry(G));
  PetscFunctionReturn(0);
}

PetscInt64 BogazGeometrySerial(BogazGeometry geom) { return geom ? geom->serial : 0; }

PetscErrorCode BogazGeometryDestroy(BogazGeometry *geom)
{
  BogazGeometry G;

  PetscFunctionBegin;
  if (!geom || !*geom) PetscFunctionReturn(0);
  G = *geom;
  PetscCall(BogazPolygonDestroy(&G->water));
  for (int r = 0; r < 3; r++) PetscCall(LineDestroy(&G->route[r]));
  for (PetscInt i = 0; i < G->nstation; i++) PetscCall(LineDestroy(&G->station[i]));
  for (PetscInt i = 0; i < G->ncheck; i++) PetscCall(LineDestroy(&G->check[i]));
  for (PetscInt i = 0; i < G->nmanoeuvre; i++) PetscCall(LineDestroy(&G->manoeuvre[i]));
  PetscCall(PetscFree(G->station));
  PetscCall(PetscFree(G->check));
  PetscCall(PetscFree(G->manoeuvre));
  for (PetscInt r = 0; r < G->nregion; r++) {
    if (G->region) PetscCall(BogazPolygonDestroy(&G->region[r]));
    if (G->region_name) PetscCall(PetscFree(G->region_name[r]));
  }
  PetscCall(PetscFree2(G->region, G->region_name));
  PetscCall(PetscFree(G->cum));
  PetscCall(PetscFree(G->width));
  PetscCall(PetscFree(G->thalweg));
  PetscCall(PetscFree(G->grid_z));
  PetscCall(PetscFree(G->sweep));
  if (G->pj) proj_destroy(G->pj);
  if (G->pjctx) proj_context_destroy(G->pjctx);
  PetscCall(PetscFree(*geom));
  PetscFunctionReturn(0);
}

PetscErrorCode BogazGeometryGetWater(BogazGeometry G, const BogazPolygon **water)
{
  PetscFunctionBegin;
  *water = G->water;
  PetscFunctionReturn(0);
}

PetscErrorCode BogazGeometryGetStations(BogazGeometry G, PetscInt *n, const BogazLine **stations)
{
  PetscFunctionBegin;
  *n        = G->nstation;
  *stations = G->station;
  PetscFunctionReturn(0);
}

PetscErrorCode BogazGeometryGetCheckLines(BogazGeometry G, PetscInt *n, const BogazLine **lines)
{
  PetscFunctionBegin;
  *n     = G->ncheck;
  *lines = G->check;
  PetscFunctionReturn(0);
}

PetscErrorCode BogazGeometryGetRoute(BogazGeometry G, const char role[], const BogazLine **route)
{
  PetscFunctionBegin;
  for (int r = 0; r < 3; r++)
    if (!strcmp(role, route_roles[r])) {
      *route = &G->route[r];
      PetscFunctionReturn(0);
    }
  SETERRQ(PETSC_COMM_SELF, PETSC_ERR_ARG_UNKNOWN_TYPE, "unknown route '%s' (centreline, northbound or southbound)", role);
}

PetscErrorCode BogazGeometryGetManoeuvrePoints(BogazGeometry G, PetscInt *n, const BogazLine **points)
{
  PetscFunctionBegin;
  *n      = G->nmanoeuvre;
  *points = G->manoeuvre;
  PetscFunctionReturn(0);
}

PetscErrorCode BogazGeometryGetRegions(BogazGeometry G, PetscInt *n, const BogazPolygon *const **regions, const char *const **names)
{
  PetscFunctionBegin;
  *n = G->nregion;
  if (regions) *regions = (const BogazPolygon *const *)G->region;
  if (names) *names = (const char *const *)G->region_name;
  PetscFunctionReturn(0);
}

PetscErrorCode BogazGeometryGetCRS(BogazGeometry G, const char **crs)
{
  PetscFunctionBegin;
  *crs = G->crs;
  PetscFunctionReturn(0);
}

PetscErrorCode BogazGeometryGetName(BogazGeometry G, const char **name)
{
  PetscFunctionBegin;
  *name = G->name;
  PetscFunctionReturn(0);
}

PetscErrorCode BogazGeometryGetEndNames(BogazGeometry G, const char **north, const char **south)
{
  PetscFunctionBegin;
  if (north) *north = G->end_name[0];
  if (south) *south = G->end_name[1];
  PetscFunctionReturn(0);
}

PetscErrorCode BogazGeometryGetLatitude(BogazGeometry G, PetscReal *latitude_deg)
{
  PetscFunctionBegin;
  *latitude_deg = G->latitude;
  PetscFunctionReturn(0);
}

PetscErrorCode BogazGeometryGetDefaultSweep(BogazGeometry G, PetscInt *n, const PetscReal **delta_eta)
{
  PetscFunctionBegin;
  *n         = G->nsweep;
  *delta_eta = G->sweep;
  PetscFunctionReturn(0);
}

PetscErrorCode BogazGeometryGetDefaultResolution(BogazGeometry G, PetscReal *resolution)
{
  PetscFunctionBegin;
  *resolution = G->resolution;
  PetscFunctionReturn(0);
}

PetscErrorCode BogazGeometryGetBathymetryLabel(BogazGeometry G, const char **label)
{
  PetscFunctionBegin;
  *label = G->depth_label;
  PetscFunctionReturn(0);
}

PetscErrorCode BogazGeometryToLonLat(BogazGeometry G, PetscInt n, const PetscReal xy[], PetscReal lonlat[])
{
  PetscFunctionBegin;
  for (PetscInt i = 0; i < n; i++) {
    PJ_COORD c        = proj_trans(G->pj, PJ_INV, proj_coord(xy[2 * i], xy[2 * i + 1], 0, 0));
    lonlat[2 * i]     = c.lp.lam;
    lonlat[2 * i + 1] = c.lp.phi;
  }
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------ size field */

PetscErrorCode BogazStraitSizeSetUp(BogazGeometry G, PetscReal resolution, PetscReal max_size, BogazStraitSize *ss)
{
  PetscReal wmin = PETSC_MAX_REAL;

  PetscFunctionBegin;
  PetscCheck(resolution > 0 && max_size >= resolution, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "resolution %g m must be positive and not above the maximum size %g m", (double)resolution, (double)max_size);
  for (PetscInt k = 0; k < G->nwidth; k++) wmin = PetscMin(wmin, G->width[k]);
  ss->geom       = G;
  ss->resolution = resolution;
  ss->max_size   = max_size;
  ss->min_width  = wmin;
  PetscFunctionReturn(0);
}

PetscReal BogazStraitSizeFn(PetscReal x, PetscReal y, void *ctx)
{
  BogazStraitSize *ss = (BogazStraitSize *)ctx;
  PetscReal        s, off, W;

  /* pure evaluation: the calls below cannot fail for a loaded geometry */
  if (Project(ss->geom, x, y, &s, &off) || BogazGeometryWidth(ss->geom, s, &W)) return ss->resolution;
  return PetscMin(ss->max_size, ss->resolution * W / ss->min_width);
}

/* ------------------------------------------------------------ meshes of the strait */

PetscErrorCode BogazMeshSetDepthFromGeometry(BogazMesh mesh, BogazGeometry geom)
{
  BogazLocator     loc;
  PetscInt         nv;
  const PetscReal *xy;
  PetscReal       *depth;

  PetscFunctionBegin;
  PetscCall(BogazMeshGetSizes(mesh, &nv, NULL, NULL));
  PetscCall(BogazMeshGetNodes(mesh, &xy));
  PetscCall(BogazLocatorCreate(mesh, &loc));
  PetscCall(PetscMalloc1(nv, &depth));
  for (PetscInt i = 0; i < nv; i++) {
    PetscReal d = BogazLocatorWallDistance(loc, xy[2 * i], xy[2 * i + 1], NULL);
    PetscCall(BogazGeometryDepthAt_Private(geom, xy[2 * i], xy[2 * i + 1], d, &depth[i]));
  }
  PetscCall(BogazMeshSetDepth(mesh, depth));
  PetscCall(PetscFree(depth));
  PetscCall(BogazLocatorDestroy(&loc));
  PetscFunctionReturn(0);
}

PetscErrorCode BogazMeshSetRegionsFromGeometry(BogazMesh mesh, BogazGeometry geom)
{
  PetscInt                   nreg, nt;
  const BogazPolygon *const *reg;
  const char *const         *names;
  const PetscReal           *xy;
  const PetscInt            *tri;
  PetscInt                  *treg;
  PetscReal(*box)[4];

  PetscFunctionBegin;
  PetscCall(BogazGeometryGetRegions(geom, &nreg, &reg, &names));
  PetscCall(BogazMeshGetSizes(mesh, NULL, &nt, NULL));
  PetscCall(BogazMeshGetNodes(mesh, &xy));
  PetscCall(BogazMeshGetTriangles(mesh, &tri));
  PetscCall(PetscMalloc1(nreg + 1, &box));
  for (PetscInt r = 0; r < nreg; r++) {
    box[r][0] = box[r][2] = PETSC_MAX_REAL;
    box[r][1] = box[r][3] = -PETSC_MAX_REAL;
    for (PetscInt i = 0; i < reg[r]->ring_start[reg[r]->nring]; i++) {
      box[r][0] = PetscMin(box[r][0], reg[r]->xy[2 * i]);
      box[r][1] = PetscMax(box[r][1], reg[r]->xy[2 * i]);
      box[r][2] = PetscMin(box[r][2], reg[r]->xy[2 * i + 1]);
      box[r][3] = PetscMax(box[r][3], reg[r]->xy[2 * i + 1]);
    }
  }
  PetscCall(PetscMalloc1(nt + 1, &treg));
  for (PetscInt t = 0; t < nt; t++) {
    PetscReal cx = 0, cy = 0;
    for (int k = 0; k < 3; k++) {
      cx += xy[2 * tri[3 * t + k]] / 3;
      cy += xy[2 * tri[3 * t + k] + 1] / 3;
    }
    treg[t] = -1;
    for (PetscInt r = 0; r < nreg; r++) {
      if (cx < box[r][0] || cx > box[r][1] || cy < box[r][2] || cy > box[r][3]) continue;
      if (BogazPolygonContains_Private(reg[r], cx, cy)) {
        treg[t] = r;
        break;
      }
    }
  }
  PetscCall(BogazMeshSetRegions_Private(mesh, nreg, treg, names));
  PetscCall(PetscFree(treg));
  PetscCall(PetscFree(box));
  PetscFunctionReturn(0);
}

PetscErrorCode BogazMeshCreateFromGeometry(MPI_Comm comm, BogazGeometry geom, PetscReal resolution, PetscReal max_size, PetscReal min_angle_deg,
                                           PetscInt lloyd_iterations, PetscInt max_nodes, const char provenance[], BogazMesh *mesh)
{
  const BogazPolygon *water;
  BogazMeshParams     params;
  BogazStraitSize     ss;
  char               *prov;
  size_t              len;
  PetscBool           curved = PETSC_TRUE;
  const char         *walls;

  PetscFunctionBegin;
  *mesh = NULL;
  PetscCall(BogazMeshParamsDefault(&params));
  if (min_angle_deg != (PetscReal)PETSC_DEFAULT) params.min_angle_deg = min_angle_deg;
  if (max_nodes == PETSC_DEFAULT) max_nodes = 20000000;
  params.lloyd_iterations = lloyd_iterations;
  params.max_vertices     = max_nodes;
  PetscCall(BogazGeometryGetWater(geom, &water));
  /* refuse up front what would not fit: too many nodes, or more memory than the machine has */
  PetscCall(BogazMeshCheckResolution(water, resolution, max_nodes, NULL));
  PetscCall(BogazStraitSizeSetUp(geom, resolution, max_size, &ss));
  params.size_fn  = BogazStraitSizeFn;
  params.size_ctx = &ss;
  /* the walls as a smooth curve sampled at the element size (BogazPolygonCurveWalls), unless
     -bogaz_mesh_curved_walls 0 keeps the water polygon's straight edges */
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-bogaz_mesh_curved_walls", &curved, NULL));
  if (curved) {
    BogazPolygon  *cw;
    PetscErrorCode ierr;
    PetscCall(BogazPolygonCurveWalls(water, BogazStraitSizeFn, &ss, BOGAZ_MESH_CORNER_DEG, &cw));
    ierr = BogazPolygonValidate(cw);
    if (!ierr) ierr = BogazMeshCreateFromPolygon(comm, cw, &params, mesh);
    PetscCall(BogazPolygonDestroy(&cw));
    PetscCall(ierr);
  } else PetscCall(BogazMeshCreateFromPolygon(comm, water, &params, mesh));
  PetscCall(BogazMeshSetDepthFromGeometry(*mesh, geom));
  PetscCall(BogazMeshSetRegionsFromGeometry(*mesh, geom));
  walls = curved ? ", curved walls" : ", polygon walls";
  len   = strlen(provenance ? provenance : "") + strlen(walls) + strlen(geom->depth_label) + 16;
  PetscCall(PetscMalloc1(len, &prov));
  PetscCall(PetscSNPrintf(prov, len, "%s%s; depth: %s", provenance ? provenance : "", walls, geom->depth_label));
  PetscCall(BogazMeshSetInfo(*mesh, geom->crs, prov));
  PetscCall(PetscFree(prov));
  PetscFunctionReturn(0);
}

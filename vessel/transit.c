/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One transit along a route with an autopilot: track, station and checkline crossings, shore clearance, contact events, lane keeping. */
#include "vessel_impl.h"
#include "bogaz_support.h"

#include <math.h>

#define NCOL 9

PetscErrorCode ShipTransitSpecDefault(ShipTransitSpec *s)
{
  PetscFunctionBegin;
  PetscCall(PetscMemzero(s, sizeof(*s)));
  s->dt_out          = 5;
  s->tmax            = 3 * 3600;
  s->northbound      = PETSC_TRUE;
  s->s_end           = -1;
  s->heading0        = NAN;
  s->speed0          = NAN;
  s->dt_control      = 2;
  s->stop_station    = -1;
  s->clearance_floor = PETSC_MAX_REAL;
  PetscFunctionReturn(0);
}

PetscErrorCode ShipTransitResultReset(ShipTransitResult *r)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(r->track));
  PetscCall(PetscFree(r->station));
  PetscCall(PetscFree(r->check));
  PetscCall(PetscMemzero(r, sizeof(*r)));
  PetscFunctionReturn(0);
}

PetscErrorCode ShipTransitLaneHalfWidth(BogazGeometry geom, PetscReal x, PetscReal y, PetscReal *half)
{
  PetscReal s, W;

  PetscFunctionBegin;
  PetscCall(BogazGeometryChainage(geom, x, y, &s, NULL));
  PetscCall(BogazGeometryWidth(geom, s, &W));
  *half = W / 8;
  PetscFunctionReturn(0);
}

/* Lane half-width along the route, tabulated lazily every LANE_DS m of route arc length and
   interpolated linearly: BogazGeometryChainage scans the whole centreline, and calling it at
   every control step cost a fifth of a transit. The table lives in the route, for the geometry
   it was computed for, so that the many runs of a risk study along one route share it. */
#define LANE_DS 25.0
static PetscErrorCode LaneTableHalf(ShipRoute R, BogazGeometry geom, PetscReal s, PetscReal *half)
{
  PetscInt  k = (PetscInt)PetscFloorReal(s / LANE_DS);
  PetscReal w;

  PetscFunctionBegin;
  k = PetscMax(0, PetscMin(R->nlane - 2, k));
  for (PetscInt j = k; j <= k + 1; j++)
    if (R->lane[j] != R->lane[j]) {
      PetscReal p[2];
      ShipRoutePoint(R, j * LANE_DS, p, NULL);
      PetscCall(ShipTransitLaneHalfWidth(geom, p[0], p[1], &R->lane[j]));
    }
  w     = PetscMax(0.0, PetscMin(1.0, s / LANE_DS - k));
  *half = (1 - w) * R->lane[k] + w * R->lane[k + 1];
  PetscFunctionReturn(0);
}

/* The wet range of the route: from the first to the last of its points, every 25 m, that lie in
   the water of the current field. Cached in the route for the current it was found in (it
   depends on the field's mesh only). */
static PetscErrorCode RouteWetRange(ShipRoute R, BogazCurrent cur, PetscReal wet[2])
{
  PetscReal len, uv[2], q[2], sw0 = -1, sw1 = -1;
  PetscInt  hint = -1;

  PetscFunctionBegin;
  if (R->wet_cur != cur->serial) {
    PetscCall(ShipRouteGetLength(R, &len));
    for (PetscReal ss = 0; ss <= len; ss += 25) {
      ShipRoutePoint(R, ss, q, NULL);
      if (!BogazCurrentSample(cur, 0, q[0], q[1], &hint, uv, NULL)) {
        if (sw0 < 0) sw0 = ss;
        sw1 = ss;
      }
    }
    R->wet[0]  = sw0;
    R->wet[1]  = sw1;
    R->wet_cur = cur->serial;
  }
  wet[0] = R->wet[0];
  wet[1] = R->wet[1];
  PetscFunctionReturn(0);
}

/* Crossing of the step a->b with the polyline of a line; returns 1 and the parameter w on the
   step and the distance along the line. */
static int CrossLine(const BogazLine *ln, const PetscReal a[2], const PetscReal b[2], PetscReal *w, PetscReal *along)
{
  PetscReal acc = 0;
  for (PetscInt i = 0; i + 1 < ln->n; i++) {
    const PetscReal *c = &ln->xy[2 * i], *d = &ln->xy[2 * i + 2];
    PetscReal        rx = b[0] - a[0], ry = b[1] - a[1], sx = d[0] - c[0], sy = d[1] - c[1], den = rx * sy - ry * sx, t, u,
              l = PetscSqrtReal(sx * sx + sy * sy);
    if (PetscAbsReal(den) > 1e-12) {
      t = ((c[0] - a[0]) * sy - (c[1] - a[1]) * sx) / den;
      u = ((c[0] - a[0]) * ry - (c[1] - a[1]) * rx) / den;
      if (t >= 0 && t < 1 && u >= 0 && u <= 1) {
        *w     = t;
        *along = acc + u * l;
        return 1;
      }
    }
    acc += l;
  }
  return 0;
}

/* Arc length of the route where the polyline ln first crosses it (NAN if it does not). */
static PetscReal LineRouteCrossing(ShipRoute R, const BogazLine *ln)
{
  PetscReal w, along;
  for (PetscInt j = 0; j + 1 < R->n; j++)
    if (CrossLine(ln, &R->xy[2 * j], &R->xy[2 * j + 2], &w, &along)) return R->cum[j] + w * (R->cum[j + 1] - R->cum[j]);
  return NAN;
}

/* The route's tables for a geometry: lane half-widths (filled lazily) and the stations' and
   checklines' crossings of the route. */
static PetscErrorCode RouteGeometryPrepare(ShipRoute R, BogazGeometry geom)
{
  PetscInt64       id = BogazGeometrySerial(geom);
  PetscReal        len;
  PetscInt         nst, nck;
  const BogazLine *st, *ck;

  PetscFunctionBegin;
  if (R->lane_geom == id && R->lane) PetscFunctionReturn(0);
  PetscCall(PetscFree(R->lane));
  PetscCall(PetscFree(R->line_s));
  PetscCall(ShipRouteGetLength(R, &len));
  R->nlane = (PetscInt)(len / LANE_DS) + 2;
  PetscCall(PetscMalloc1(R->nlane, &R->lane));
  for (PetscInt i = 0; i < R->nlane; i++) R->lane[i] = NAN;
  PetscCall(BogazGeometryGetStations(geom, &nst, &st));
  PetscCall(BogazGeometryGetCheckLines(geom, &nck, &ck));
  R->nline = nst + nck;
  PetscCall(PetscMalloc1(R->nline + 1, &R->line_s));
  for (PetscInt i = 0; i < nst + nck; i++) R->line_s[i] = LineRouteCrossing(R, i < nst ? &st[i] : &ck[i - nst]);
  R->lane_geom = id;
  PetscFunctionReturn(0);
}

PetscErrorCode ShipTransitRun(Ship ship, ShipAutopilot ap, BogazCurrent cur, ShipRoute route, BogazGeometry geom, const ShipTransitSpec *spec,
                              ShipTransitResult *res)
{
  ShipState         st;
  PetscReal         len, s0, s1, p[2], h, U, n, s, e, t_out, prev[2], prev_off, cmd = 0, stw, sog;
  PetscInt          cap = 1024, seg = -1, nst = 0, nck = 0;
  const BogazLine  *stations = NULL, *checks = NULL;
  const PetscReal   dtc = spec->dt_control; /* control interval, s */
  PetscBool         outside;
  PetscReal        *box  = NULL; /* bounding boxes of the stations and checklines */
  PetscInt         *cand = NULL, ncand = 0;
  PetscBool         done;
  ShipContactMemory contact;

  PetscFunctionBegin;
  PetscCall(PetscMemzero(res, sizeof(*res)));
  PetscCall(ShipRouteGetLength(route, &len));
  s0 = PetscMax(0.0, spec->s_start);
  s1 = spec->s_end < 0 ? len : PetscMin(len, spec->s_end);
  PetscCheck(s1 > s0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "transit range [%g, %g] m along the route is empty", (double)s0, (double)s1);
  {
    /* the route may reach beyond the water at the open ends: start and end where it is in the
       water (and 100 m inside), so that leaving through an open boundary is not a ramming */
    PetscReal wet[2] = {-1, -1};
    PetscCall(RouteWetRange(route, cur, wet));
    PetscCheck(wet[0] >= 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "the route lies entirely outside the water of the current field");
    /* the hull, not only midship, must stay inside: the bow of a long ship reaching the open
       boundary of the field is not a ramming */
    s0 = PetscMax(s0, wet[0] + 100 + 0.5 * ship->model.p.L);
    s1 = PetscMin(s1, wet[1] - 100 - 0.5 * ship->model.p.L);
    PetscCheck(s1 > s0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "transit range along the route is empty in the water");
  }
  ShipRoutePoint(route, s0, p, &h);
  p[0] += spec->offset * PetscCosReal(h);
  p[1] -= spec->offset * PetscSinReal(h);
  U = spec->speed > 0 ? spec->speed : (spec->northbound ? 12 : 8) * BOGAZ_KNOT;
  PetscCall(ShipPropellerForSpeed(ship, U, &n));
  /* the propeller keeps the calm-water revolutions; the ship may enter with another heading and
     speed (a risk study's fitted entrance state) */
  PetscCheck(spec->heading0 != spec->heading0 || PetscAbsReal(spec->heading0) < 1e3, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "initial heading %g rad is not a finite angle", (double)spec->heading0);
  PetscCheck(spec->dt_control > 0 && spec->dt_control <= 60, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "control interval %g s outside (0, 60]",
             (double)spec->dt_control);
  PetscCheck(!(spec->speed0 > 50), PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "initial speed %g m/s is implausible", (double)spec->speed0);
  PetscCall(ShipStateInit(ship, cur, 0, p[0], p[1], spec->heading0 == spec->heading0 ? spec->heading0 : h, spec->speed0 > 0 ? spec->speed0 : U, &st));
  res->n             = n;
  res->min_clearance = PETSC_MAX_REAL;
  res->lane_excess   = -PETSC_MAX_REAL;
  if (geom) {
    PetscCall(BogazGeometryGetStations(geom, &nst, &stations));
    PetscCall(BogazGeometryGetCheckLines(geom, &nck, &checks));
  }
  res->nstation = nst;
  res->ncheck   = nck;
  PetscCall(PetscCalloc1(nst + 1, &res->station));
  PetscCall(PetscCalloc1(nck + 1, &res->check));
  for (PetscInt i = 0; i < nst; i++) res->station[i].index = stations[i].index;
  for (PetscInt i = 0; i < nck; i++) res->check[i].index = checks[i].index;
  PetscCall(PetscMalloc1(NCOL * cap, &res->track));
  if (geom) PetscCall(RouteGeometryPrepare(route, geom));
  /* the lines this run can cross: those crossing the route within 2 km of its range, and any
     that do not cross the route; with their bounding boxes */
  PetscCall(PetscMalloc2(4 * (nst + nck) + 1, &box, nst + nck + 1, &cand));
  for (PetscInt i = 0; i < nst + nck; i++) {
    const BogazLine *ln = i < nst ? &stations[i] : &checks[i - nst];
    PetscReal       *b = &box[4 * i], sl = route->line_s[i];
    if (sl == sl && (sl < s0 - 2000 || sl > s1 + 2000)) continue;
    cand[ncand++] = i;
    b[0] = b[2] = PETSC_MAX_REAL;
    b[1] = b[3] = -PETSC_MAX_REAL;
    for (PetscInt j = 0; j < ln->n; j++) {
      b[0] = PetscMin(b[0], ln->xy[2 * j]), b[1] = PetscMax(b[1], ln->xy[2 * j]);
      b[2] = PetscMin(b[2], ln->xy[2 * j + 1]), b[3] = PetscMax(b[3], ln->xy[2 * j + 1]);
    }
  }
  PetscCall(PetscMemzero(&contact, sizeof(contact)));
  ShipRouteProject(route, st.x, st.y, &seg, &s, &e);
  prev[0] = st.x, prev[1] = st.y, prev_off = e;
  t_out = 0;
  for (;;) {
    ShipEvent ev;
    PetscReal clear, half = PETSC_MAX_REAL;
    /* the wall distances are exact wherever they could set a new closest approach (or a
       contact); elsewhere a bound from the last exact ones saves the search */
    PetscCall(ShipCheckContactBounded(ship, cur, &st, PetscMin(res->min_clearance, spec->clearance_floor), &contact, &ev, &clear));
    ShipRouteProject(route, st.x, st.y, &seg, &s, &e);
    if (clear < res->min_clearance) {
      res->min_clearance   = clear;
      res->min_clearance_x = st.x;
      res->min_clearance_y = st.y;
      res->min_clearance_t = st.t;
    }
    res->max_offset = PetscMax(res->max_offset, PetscAbsReal(e));
    if (geom) {
      PetscCall(LaneTableHalf(route, geom, s, &half));
      if (PetscAbsReal(e) - half > res->lane_excess) {
        res->lane_excess   = PetscAbsReal(e) - half;
        res->lane_excess_s = s;
      }
    }
    /* crossings of the step just made */
    if (st.t > 0) {
      PetscReal a[2] = {prev[0], prev[1]}, b[2] = {st.x, st.y}, w, along;
      for (PetscInt ic = 0; ic < ncand; ic++) {
        const PetscInt   i  = cand[ic];
        ShipCrossing    *c  = i < nst ? &res->station[i] : &res->check[i - nst];
        const BogazLine *ln = i < nst ? &stations[i] : &checks[i - nst];
        const PetscReal *bb = &box[4 * i];
        if (c->crossed) continue;
        if (PetscMax(a[0], b[0]) < bb[0] || PetscMin(a[0], b[0]) > bb[1] || PetscMax(a[1], b[1]) < bb[2] || PetscMin(a[1], b[1]) > bb[3]) continue;
        if (CrossLine(ln, a, b, &w, &along)) {
          c->crossed = PETSC_TRUE;
          c->t       = st.t - dtc * (1 - w);
          c->x       = a[0] + w * (b[0] - a[0]);
          c->y       = a[1] + w * (b[1] - a[1]);
          c->along   = along;
          c->offset  = prev_off + w * (e - prev_off);
          c->state   = st;
        }
      }
    }
    prev[0] = st.x, prev[1] = st.y, prev_off = e;
    /* the end of the range, or the crossing of the station the transit is to end at */
    done =
      (s >= s1 - 1 || (spec->stop_station >= 0 && spec->stop_station < nst && res->station[spec->stop_station].crossed)) ? PETSC_TRUE : PETSC_FALSE;
    if (st.t >= t_out - 1e-9 || ev.type != SHIP_EVENT_NONE || done) {
      PetscReal *q;
      if (res->ntrack == cap) {
        PetscReal *t;
        PetscCall(PetscMalloc1(2 * NCOL * cap, &t));
        PetscCall(PetscArraycpy(t, res->track, NCOL * cap));
        PetscCall(PetscFree(res->track));
        res->track = t;
        cap *= 2;
      }
      PetscCall(ShipStateSpeeds(ship, cur, &st, &stw, &sog));
      q    = &res->track[NCOL * res->ntrack++];
      q[0] = st.t, q[1] = st.x, q[2] = st.y, q[3] = st.psi, q[4] = stw, q[5] = sog, q[6] = st.delta, q[7] = e, q[8] = cmd;
      t_out += spec->dt_out;
    }
    if (ev.type != SHIP_EVENT_NONE) {
      res->event = ev;
      break;
    }
    if (done) {
      res->completed = PETSC_TRUE;
      break;
    }
    if (st.t >= spec->tmax) break;
    PetscCall(ShipAutopilotCommand(ap, cur, n, &st, &cmd));
    PetscCall(ShipAdvance(ship, cur, n, cmd, st.t + dtc, &st, &outside));
    if (outside) {
      /* the midship point left the water within the step: ramming at the last position */
      res->event.type    = SHIP_EVENT_RAMMING;
      res->event.t       = st.t;
      res->event.x       = st.x;
      res->event.y       = st.y;
      res->event.point   = 1;
      res->event.wall_m  = 0;
      res->event.depth_m = 0;
      break;
    }
  }
  res->duration = st.t;
  PetscCall(PetscFree2(box, cand));
  PetscCall(ShipAutopilotGetStats(ap, &res->stats));
  PetscFunctionReturn(0);
}

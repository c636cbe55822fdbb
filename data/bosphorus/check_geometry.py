#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Validate a strait folder (geometry, depth model and record files; the Bosphorus's by default);
exits non-zero on failure. The structural checks are the same for every strait; what is particular to
one (its named stations, its number of manoeuvre points, its checkline spacing, ...) is read from the
`validation` object of its strait.json (see data/bosphorus/README.md, "Validation")."""

import argparse
import json
import math
import os
import sys

import numpy as np
import pyproj
from shapely.geometry import LineString, Point, Polygon, shape

HERE = os.path.dirname(os.path.abspath(__file__))
TO_UTM = None  # lon/lat -> the folder's projected CRS (strait.json's crs), set by main

MIN_ANGLE_DEG = 45.0
MIN_EDGE_M = 8.0
MIN_CLEARANCE_M = 8.0
RECORD_FILES = ("casualties.json", "delta-eta-climatology.json", "failures.json")
KINDS = {"lighthouse", "place", "bridge", "bend"}

results = []


def check(name, ok, detail=""):
    results.append(bool(ok))
    print(("OK   " if ok else "FAIL ") + name + (f": {detail}" if detail else ""), flush=True)
    return ok


def load(outdir, name):
    with open(os.path.join(outdir, name), encoding="utf-8") as f:
        return json.load(f)


def xy(coords):
    return np.array([TO_UTM.transform(lon, lat) for lon, lat in coords])


def to_metric(geom):
    from shapely.ops import transform
    return transform(lambda x, y, z=None: TO_UTM.transform(x, y), geom)


def interior_angles(p):
    prev, nxt = np.roll(p, 1, axis=0), np.roll(p, -1, axis=0)
    e1, e2 = p - prev, nxt - p
    t = np.arctan2(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0], (e1 * e2).sum(1))
    return 180.0 - np.degrees(t)


def signed_area(p):
    x, y = p[:, 0], p[:, 1]
    return 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)


def min_clearance(rings):
    edges = [(ri, i, r[i], r[(i + 1) % len(r)]) for ri, r in enumerate(rings) for i in range(len(r))]
    ea = np.array([e[2] for e in edges])
    eb = np.array([e[3] for e in edges])
    ab = eb - ea
    best = math.inf
    for ri, r in enumerate(rings):
        n = len(r)
        for i in range(n):
            t = np.clip(((r[i] - ea) * ab).sum(1) / np.maximum((ab * ab).sum(1), 1e-300), 0, 1)
            d = np.linalg.norm(ea + t[:, None] * ab - r[i], axis=1)
            for k, e in enumerate(edges):
                if e[0] == ri and (e[1] == i or e[1] == (i - 1) % n):
                    d[k] = math.inf
            best = min(best, float(d.min()))
    return best


def wet_parts(water, line):
    g = water.intersection(line)
    parts = [g] if g.geom_type == "LineString" else \
        [x for x in getattr(g, "geoms", []) if x.geom_type == "LineString"]
    return [x for x in parts if x.length > 1e-6]


def check_crossing(label, coords, water, barriers):
    """A straight land-to-land line crossing the water once, not through an open edge or
    the Golden Horn wall.  Returns the wet part (metric) or None."""
    p = xy(coords)
    line = LineString(p)
    ok = len(p) == 2
    parts = wet_parts(water, line)
    ok = ok and len(parts) == 1
    if ok:
        wet = parts[0]
        for end in (p[0], p[-1]):
            ok = ok and not water.contains(Point(end))
            d = min(Point(end).distance(Point(wet.coords[0])), Point(end).distance(Point(wet.coords[-1])))
            ok = ok and 19.0 <= d <= 201.0
        for b in barriers:
            ok = ok and wet.distance(b) > 0.5
    if not ok:
        check(label, False, "not a single land-to-land crossing of the water")
        return None
    return parts[0]


# ---------------------------------------------------------------- record files
# casualties.json, delta-eta-climatology.json, failures.json: published figures with
# their sources.  The checks below recompute every derived number from the figures it
# is derived from, so that an edited figure cannot leave its consequences behind.

SHARE_TOL = 0.002          # shares published or derived to 3 decimals
HIST_TOL = 1e-6            # as risk/traffic.c for histogram probabilities
KN = 1.852                 # km/h per knot


def numbers(obj, path="$"):
    """Yield (path, value) for every number in a JSON value (bools are not numbers)."""
    if isinstance(obj, bool):
        return
    if isinstance(obj, (int, float)):
        yield path, obj
    elif isinstance(obj, dict):
        for k, v in obj.items():
            yield from numbers(v, f"{path}.{k}")
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from numbers(v, f"{path}[{i}]")


def close(a, b, rel=1e-3, abs_=0.0):
    return isinstance(a, (int, float)) and isinstance(b, (int, float)) and \
        abs(a - b) <= max(abs_, rel * max(abs(a), abs(b)))


def phi(z):
    return 0.5 * math.erfc(-z / math.sqrt(2.0))


def dist_cdf(d, x):
    """CDF of a bogaz distribution object (risk/traffic.c's four types)."""
    t = d["type"]
    if t == "normal":
        lo, hi = d.get("min", d["mean"] - 3 * d["sd"]), d.get("max", d["mean"] + 3 * d["sd"])
        if x <= lo:
            return 0.0
        if x >= hi:
            return 1.0
        a, b = phi((lo - d["mean"]) / d["sd"]), phi((hi - d["mean"]) / d["sd"])
        return (phi((x - d["mean"]) / d["sd"]) - a) / (b - a)
    if t == "uniform":
        return min(1.0, max(0.0, (x - d["min"]) / (d["max"] - d["min"])))
    if t == "histogram":
        e, p, c = d["edges"], d["probabilities"], 0.0
        for k in range(len(p)):
            if x >= e[k + 1]:
                c += p[k]
            elif x > e[k]:
                c += p[k] * (x - e[k]) / (e[k + 1] - e[k])
        return min(1.0, c)
    return 1.0 if x >= d["value"] else 0.0


def dist_ok(d):
    """A distribution risk/traffic.c would accept: normal, uniform, histogram or fixed."""
    try:
        t = d["type"]
        if t == "normal":
            lo, hi = d.get("min", d["mean"] - 3 * d["sd"]), d.get("max", d["mean"] + 3 * d["sd"])
            return d["sd"] > 0 and lo < hi and lo <= d["mean"] <= hi
        if t == "uniform":
            return d["min"] < d["max"]
        if t == "histogram":
            e, p = d["edges"], d["probabilities"]
            return len(e) >= 2 and len(p) == len(e) - 1 and \
                all(a < b for a, b in zip(e, e[1:])) and all(x >= 0 for x in p) and \
                abs(sum(p) - 1.0) <= HIST_TOL
        if t == "fixed":
            return isinstance(d["value"], (int, float))
    except (KeyError, TypeError):
        return False
    return False


def shares_sum_to_one(shares):
    return abs(sum(shares) - 1.0) <= SHARE_TOL


def check_record_file(d, name, fmt):
    """Format, version, finite numbers, sources; returns the parsed file (or None)."""
    try:
        rec = load(d, name)
    except (OSError, ValueError) as exc:
        check(f"{name} readable", False, str(exc))
        return None
    check(f"{name} format {fmt} version 1",
          rec.get("format") == fmt and rec.get("format_version") == 1)
    bad = [p for p, v in numbers(rec) if not math.isfinite(v)]
    check(f"{name} numbers finite", not bad, ", ".join(bad[:5]))
    src = rec.get("sources")
    ok = isinstance(src, dict) and len(src) > 0 and all(
        isinstance(v, dict) and isinstance(v.get("citation"), str) and v["citation"].strip()
        and isinstance(v.get("verified"), str) and v["verified"].strip()
        and isinstance(v.get("url", ""), str) for v in src.values())
    check(f"{name} sources each with a citation and what was verified", ok)
    return rec


def source_refs_ok(rec, entry):
    """entry['source'] is a non-empty list of keys of rec['sources']."""
    s = entry.get("source") if isinstance(entry, dict) else None
    return isinstance(s, list) and len(s) > 0 and all(k in rec.get("sources", {}) for k in s)


def entries_with_sources(obj):
    """Every dict that carries a 'status' or 'source' member, anywhere in obj."""
    if isinstance(obj, dict):
        if "status" in obj or "source" in obj:
            yield obj
        for v in obj.values():
            yield from entries_with_sources(v)
    elif isinstance(obj, list):
        for v in obj:
            yield from entries_with_sources(v)


def check_casualties(d, region_names):
    name = "casualties.json"
    rec = check_record_file(d, name, "bogaz-casualty-record")
    if rec is None:
        return
    types = rec.get("types", [])
    groups = rec.get("type_groups", {})
    check(f"{name} types", types == ["collision", "grounding", "stranding", "ramming", "fire", "other"])
    check(f"{name} type groups made of types",
          all(isinstance(g, list) and g and all(t in types for t in g) for g in groups.values()))
    kinds = set(types) | set(groups)
    periods = rec.get("periods", [])
    ids = [p.get("id") for p in periods]
    check(f"{name} periods with unique ids and sources",
          len(periods) > 0 and len(set(ids)) == len(ids) and all(ids) and
          all(source_refs_ok(rec, p) and isinstance(p.get("counted"), str) and p["counted"].strip()
              for p in periods))
    byid = dict(zip(ids, periods))
    ok, detail = True, ""
    for p in periods:
        a, b = p.get("first_year"), p.get("last_year")
        good = isinstance(a, int) and isinstance(b, int) and 1900 <= a <= b <= 2100
        if "years" in p:
            good = good and p["years"] == b - a + 1
        if "casualties" in p:
            good = good and isinstance(p["casualties"], int) and p["casualties"] >= 0
        if "per_year" in p:
            good = good and "casualties" in p and "years" in p and \
                abs(p["per_year"] - p["casualties"] / p["years"]) <= 0.0051
        if "dominant_type" in p:
            good = good and p["dominant_type"] in kinds
        if "share_of" in p:
            parent = byid.get(p["share_of"])
            good = good and parent is not None and 0 < p.get("share", -1) <= 1 and \
                abs(p["casualties"] - p["share"] * parent["casualties"]) <= 0.5 and \
                parent["first_year"] <= a and b <= parent["last_year"]
        if not good:
            ok, detail = False, p.get("id", "?")
            break
    check(f"{name} periods: years, counts and counts a year consistent", ok, detail)
    ok = True
    for parent in {p["share_of"] for p in periods if "share_of" in p}:
        parts = [p for p in periods if p.get("share_of") == parent]
        ok = ok and shares_sum_to_one([p["share"] for p in parts]) and \
            sum(p["casualties"] for p in parts) == byid[parent]["casualties"]
    check(f"{name} sub-period shares sum to 1 and counts to the whole", ok)
    ok = True
    for t in rec.get("type_shares", []):
        sh = t.get("shares", {})
        good = source_refs_ok(rec, t) and (t.get("period") is None or t.get("period") in byid) and \
            len(sh) > 0 and all(k in kinds and 0 <= v <= 1 for k, v in sh.items())
        if t.get("complete"):
            good = good and shares_sum_to_one(sh.values())
        else:
            good = good and sum(sh.values()) <= 1 + SHARE_TOL and t.get("bound") in ("lower", "upper")
        ok = ok and good
    check(f"{name} type shares within [0, 1], complete sets summing to 1", ok)
    dn = rec.get("day_night", {})
    sh = dn.get("shares", {})
    check(f"{name} day/night shares sum to 1 and match the ratio",
          source_refs_ok(rec, dn) and set(sh) == {"night", "day"} and shares_sum_to_one(sh.values())
          and close(sh["night"] / sh["day"], dn.get("night_to_day_ratio"), rel=0.01))
    locs = rec.get("locations", [])
    ok, detail = len(locs) > 0, ""
    for loc in locs:
        regs = loc.get("regions", [])
        good = source_refs_ok(rec, loc) and loc.get("kind") in ("grounding_stranding", "collision") \
            and isinstance(loc.get("tier"), int) and loc["tier"] >= 1 and bool(loc.get("name")) \
            and loc.get("region") in region_names and len(regs) > 0 \
            and all(r in region_names for r in regs) and loc.get("region") in regs
        if not good:
            ok, detail = False, f"{loc.get('name')}: {loc.get('region')}"
            break
    check(f"{name} every location a region of regions.geojson", ok, detail)
    tr = rec.get("traffic", [])
    check(f"{name} traffic counts", len(tr) > 0 and all(
        source_refs_ok(rec, t) and isinstance(t.get("passages"), int) and t["passages"] > 0 and
        t.get("transits_not_calling", 0) <= t["passages"] for t in tr))
    rs = rec.get("reference_study", {})
    ref_share = [t for t in rec.get("type_shares", []) if "collision" in t.get("shares", {})
                 and "ramming_grounding" in t.get("shares", {})]
    ok = source_refs_ok(rec, rs) and rs.get("study") in rec.get("sources", {}) and \
        rs.get("model", 0) > 0 and rs.get("statistics", 0) > 0 and len(ref_share) == 1
    if ok:
        r = rs["statistics"]
        ok = abs(ref_share[0]["shares"]["collision"] - r / (1 + r)) <= 0.0006
    check(f"{name} reference study ratios, and the shares derived from them", ok)
    check(f"{name} every entry with a source", all(source_refs_ok(rec, e)
                                                    for e in entries_with_sources(rec)))


def check_delta_eta(d):
    name = "delta-eta-climatology.json"
    rec = check_record_file(d, name, "bogaz-delta-eta-climatology")
    if rec is None:
        return
    pub = {p.get("quantity"): p for p in rec.get("published", [])}
    check(f"{name} published figures with sources and min <= max",
          len(pub) > 0 and all(source_refs_ok(rec, p) and p.get("min") <= p.get("max")
                               for p in pub.values()))
    dist = rec.get("distribution", {})
    ok = dist_ok(dist) and source_refs_ok(rec, dist)
    check(f"{name} distribution valid", ok)
    if not ok or "mean_m" not in pub or "observed_range_m" not in pub:
        return
    m, r = pub["mean_m"], pub["observed_range_m"]
    check(f"{name} distribution within the published mean and observed range",
          m["min"] <= dist["mean"] <= m["max"] and
          dist.get("min") == r["min"] and dist.get("max") == r["max"])
    # the mean of the truncated distribution, by the CDF on a fine grid
    lo, hi, n = dist["min"], dist["max"], 4000
    xs = [lo + (hi - lo) * k / n for k in range(n + 1)]
    cs = [dist_cdf(dist, x) for x in xs]
    mean = sum(0.5 * (xs[k] + xs[k + 1]) * (cs[k + 1] - cs[k]) for k in range(n))
    check(f"{name} truncated mean within the published mean", m["min"] <= mean <= m["max"],
          f"{mean:.4f} m")
    h = rec.get("histogram", {})
    ok = dist_ok(h) and h.get("type") == "histogram" and source_refs_ok(rec, h) and \
        h["edges"][0] == dist["min"] and h["edges"][-1] == dist["max"]
    if ok:
        want = [dist_cdf(dist, b) - dist_cdf(dist, a) for a, b in zip(h["edges"], h["edges"][1:])]
        worst = max(abs(a - b) for a, b in zip(want, h["probabilities"]))
        ok = worst <= 2e-4
    check(f"{name} histogram is the distribution integrated over its bins", ok)
    check(f"{name} alternatives valid", all(
        dist_ok(a.get("distribution", {})) and source_refs_ok(rec, a)
        for a in rec.get("alternatives", [])))
    ork = rec.get("orkoz_share_of_year", {})
    ok = source_refs_ok(rec, ork) and 0 <= ork.get("min", -1) <= ork.get("max", 2) <= 1
    if ok and "steady_share_delta_eta_negative" in ork:
        ok = abs(ork["steady_share_delta_eta_negative"] - dist_cdf(dist, 0.0)) <= 1e-4
        if h.get("edges", [None, None])[1] == 0.0:
            ok = ok and abs(h["probabilities"][0] - ork["steady_share_delta_eta_negative"]) <= 2e-4
    check(f"{name} orkoz share in [0, 1] and the P(delta eta < 0) of the distribution", ok)
    check(f"{name} every entry with a source", all(source_refs_ok(rec, e)
                                                    for e in entries_with_sources(rec)))


def check_failures(d, loa_edges):
    name = "failures.json"
    rec = check_record_file(d, name, "bogaz-failures")
    if rec is None:
        return
    statuses = {"published", "design brief only", "assumption"}
    ents = list(entries_with_sources(rec))
    check(f"{name} every entry with a source and a known status",
          all(source_refs_ok(rec, e) and e.get("status", "published") in statuses for e in ents))
    bo = rec.get("blackout", {})
    rates = {r.get("id"): r for r in bo.get("rates", [])}
    check(f"{name} blackout default is one of the rates", bo.get("default") in rates)
    ok = len(rates) > 0
    for r in rates.values():
        ok = ok and r.get("per_hour", -1) > 0
        if "per_ship_year_at_sea" in r:
            ok = ok and close(r["per_hour"], r["per_ship_year_at_sea"] / r["hours_per_year"])
    check(f"{name} blackout rates per hour = per ship-year / hours a year", ok)
    bm = rates.get("bosphorus_ministry")
    ok = bm is not None
    if ok:
        hours = bm["transit_length_km"] / (bm["transit_speed_kn"] * KN)
        q, q_lo_hi = bm["passages_per_year"], bm["passages_per_year_range"]
        ok = close(bm["breakdowns_per_year"], 12 * bm["breakdowns_per_month"], rel=1e-9) and \
            close(bm["hours_per_transit"], hours) and \
            close(bm["per_hour"], bm["breakdowns_per_year"] / (q * hours)) and \
            close(bm["per_transit"], bm["breakdowns_per_year"] / q) and \
            q_lo_hi[0] <= q <= q_lo_hi[1] and \
            close(bm["per_hour_range"][0], bm["breakdowns_per_year"] / (q_lo_hi[1] * hours)) and \
            close(bm["per_hour_range"][1], bm["breakdowns_per_year"] / (q_lo_hi[0] * hours)) and \
            close(bm["per_ship_year_at_sea_equivalent"], bm["per_hour"] * 8760, rel=0.005)
    check(f"{name} Bosphorus breakdown count converted to a rate per transit-hour", ok)
    rt = rec.get("repair_time_h", {})
    ok = rt.get("type") == "lognormal" and rt.get("s", 0) > 0 and rt.get("scale", 0) > 0 and \
        rt.get("loc", -1) >= 0
    if ok:
        s, loc, sc = rt["s"], rt["loc"], rt["scale"]
        ok = close(rt["median"], loc + sc) and close(rt["mean"], loc + sc * math.exp(s * s / 2)) and \
            close(rt["p_not_repaired_after_1h"], 1 - phi(math.log((1 - loc) / sc) / s), abs_=1e-3)
    check(f"{name} repair time lognormal: median, mean, P(not repaired after 1 h)", ok)
    an = rec.get("anchoring", {})
    check(f"{name} anchoring probability, depth rule and delay",
          0 <= an.get("probability", {}).get("value", -1) <= 1 and
          an.get("max_depth_per_draught", {}).get("value", 0) > 0 and
          dist_ok(an.get("delay_s", {}).get("distribution", {})))
    tug = rec.get("tug_response_s", {})
    td = tug.get("distribution", {})
    check(f"{name} tug response within the published bound",
          dist_ok(td) and dist_ok(tug.get("escorted_s", {})) and
          dist_cdf(td, tug.get("published", {}).get("value", -1)) == 1.0)
    st = rec.get("steering_failure", {})
    modes = st.get("modes", [])
    ok = len(modes) > 0 and shares_sum_to_one(m.get("share", -1) for m in modes) and \
        all(0 <= m["share"] <= 1 for m in modes) and st.get("relative_to_blackout", 0) > 0
    if ok and "iwrap_other" in rates and bm is not None:
        ps = st.get("press_sample", {})
        n_p, n_s = ps.get("propulsion", 0), ps.get("steering", 0)
        ok = n_p > 0 and n_s > 0 and abs(st["relative_to_blackout"] - n_s / n_p) <= 0.005 and \
            close(st["per_hour_iwrap_basis"],
                  st["relative_to_blackout"] * rates["iwrap_other"]["per_hour"], rel=0.02) and \
            close(st["per_hour_bosphorus_basis"], n_s / (n_p + n_s) * bm["per_hour"], rel=0.02)
    check(f"{name} steering failure: modes summing to 1, rate from the blackout rate", ok)
    check(f"{name} engine-stop reaction delay",
          dist_ok(rec.get("engine_stop_reaction_s", {}).get("distribution", {})))
    w = rec.get("windage", {})
    ok = True
    for key in ("wind_drag_coefficient", "water_drag_coefficient"):
        tab = w.get(key, {}).get("table", [])
        ok = ok and len(tab) >= 2 and all(a[0] < b[0] for a, b in zip(tab, tab[1:])) and \
            all(r[1] > 0 for r in tab) and w[key].get("above_last", 0) > 0
    if ok:
        ex = w.get("example", {})
        L, T, he = ex["L_m"], ex["T_m"], ex["exposed_height_m"]

        def interp(tab, x):
            for (x0, y0), (x1, y1) in zip(tab, tab[1:]):
                if x0 <= x <= x1:
                    return y0 + (y1 - y0) * (x - x0) / (x1 - x0)
            return None
        cf = interp(w["wind_drag_coefficient"]["table"], he)
        cd = interp(w["water_drag_coefficient"]["table"], 2 * T / L)
        ok = cf is not None and cd is not None and close(ex["C_f"], cf) and close(ex["C_d"], cd) \
            and close(ex["leeway_over_wind"],
                      math.sqrt(w["rho_air"] * cf * he / (w["rho_water"] * cd * T)), rel=0.01)
    check(f"{name} windage tables and the worked example", ok)
    sp = rec.get("transit_speed", {})
    bd = sp.get("by_direction", {})
    lc = sp.get("by_loa_class", {})
    check(f"{name} transit speeds per direction and LOA class",
          set(bd) == {"north", "south"} and all(dist_ok(v) for v in bd.values()) and
          all(0 < dist_cdf(v, sp.get("limit_kn", 0)) <= 1 for v in bd.values()) and
          lc.get("edges_m") == loa_edges and
          len(lc.get("mean_offset_kn", [])) == len(loa_edges) - 1)


def check_records(d, region_names):
    try:
        loa_edges = load(d, "traffic.json")["loa_m"]["edges"]
    except (OSError, ValueError, KeyError, TypeError):
        loa_edges = None
    # the record files are optional for a strait, unless its validation expectations list them
    if os.path.exists(os.path.join(d, "casualties.json")):
        check_casualties(d, region_names)
    if os.path.exists(os.path.join(d, "delta-eta-climatology.json")):
        check_delta_eta(d)
    if os.path.exists(os.path.join(d, "failures.json")):
        check_failures(d, loa_edges)
    if os.path.exists(os.path.join(d, "published.json")):
        check_published(d, region_names)


def check_published(d, region_names):
    """published.json (bogaz-published-figures): currents [low, high] m/s with 0 <= low <= high, each in a
    region of regions.geojson or the whole strait; casualty periods whose count a year is the count over
    the years (the members of a casualties.json period)."""
    name = "published.json"
    rec = check_record_file(d, name, "bogaz-published-figures")
    if rec is None:
        return
    cur = rec.get("currents", [])
    check(f"{name} currents: [low, high] m/s, 0 <= low <= high < 10, a region of regions.geojson or none",
          isinstance(cur, list) and len(cur) > 0 and all(
              isinstance(c.get("where"), str) and isinstance(c.get("speed_ms"), list) and len(c["speed_ms"]) == 2
              and all(isinstance(v, (int, float)) for v in c["speed_ms"]) and 0 <= c["speed_ms"][0] <= c["speed_ms"][1] < 10
              and (c.get("region") is None or c.get("region") in region_names) for c in cur))
    per = rec.get("casualties", [])
    check(f"{name} casualty periods: years, counts and counts a year consistent",
          isinstance(per, list) and all(
              isinstance(p.get("id"), str) and p.get("years") == p.get("last_year", 0) - p.get("first_year", 0) + 1
              and isinstance(p.get("casualties"), int) and abs(p["casualties"] / p["years"] - p.get("per_year", -1)) < 0.005 for p in per))
    check(f"{name} every entry with a source and a known status",
          all(source_refs_ok(rec, e) and e.get("status") in ("published", "design brief only", "assumption")
              for e in list(cur) + list(per)))


def left_to_right(coords, cl):
    """A line across runs from the left of the centreline to its right (looking along chainage),
    as the risk module reads positions across it (starboard of the northbound lane positive)."""
    p = xy(coords)
    s = cl.project(Point(p[0]))
    t = np.array(cl.interpolate(min(s + 50, cl.length)).coords[0]) - np.array(cl.interpolate(max(s - 50, 0)).coords[0])
    v = p[-1] - p[0]
    return t[0] * v[1] - t[1] * v[0] < 0


def check_bathymetry(d, b, water, expect):
    """bathymetry.json: the thalweg-parabolic model or an x y z grid (mesh/geometry.c reads both)."""
    model = b.get("model")
    check("bathymetry.json model is thalweg-parabolic or xyz-grid", model in ("thalweg-parabolic", "xyz-grid") and
          model == expect.get("depth_model", model), str(model))
    label = b.get("label", "")
    check("bathymetry.json label and sources", bool(label) and isinstance(b.get("sources"), list) and
          expect.get("depth_label_contains", "") in label)
    if model == "thalweg-parabolic":
        shore = b.get("shore_depth_m", 0)
        th = b.get("thalweg", [])
        deeper = expect.get("thalweg_deeper_than_shore", False)
        ok = b.get("cross_shape") == "parabolic" and len(th) >= 2 and all(a[0] < c[0] for a, c in zip(th, th[1:])) and \
            shore > 0 and all((r[1] > shore) if deeper else (r[1] >= shore) for r in th)
        check("bathymetry.json thalweg table" + (" deeper than the shore" if deeper else ""), ok)
    elif model == "xyz-grid":
        rows = []
        with open(os.path.join(d, b.get("file", "")), encoding="utf-8") as f:
            for line in f:
                if line.strip() and not line.lstrip().startswith("#"):
                    rows.append([float(v) for v in line.replace(",", " ").split()[:3]])
        g = np.array(rows)
        xs, ys = np.unique(g[:, 0]), np.unique(g[:, 1])
        regular = len(xs) * len(ys) == len(g) and len(xs) > 1 and len(ys) > 1 and \
            np.allclose(np.diff(xs), xs[1] - xs[0], rtol=1e-6) and np.allclose(np.diff(ys), ys[1] - ys[0], rtol=1e-6)
        check("bathymetry.json grid file is a regular x y z grid", regular, f"{len(xs)} x {len(ys)}, {len(g)} points")
        check("bathymetry.json coordinates, z and min_depth_m", b.get("coordinates") in ("lonlat", "projected") and
              b.get("z") in ("depth", "elevation") and b.get("min_depth_m", 0) > 0)
        x0, y0, x1, y1 = water.bounds
        if b.get("coordinates") == "lonlat":
            back = pyproj.Transformer.from_crs(TO_UTM.target_crs, "EPSG:4326", always_xy=True)
            corners = [back.transform(x, y) for x in (x0, x1) for y in (y0, y1)]
            x0, x1 = min(c[0] for c in corners), max(c[0] for c in corners)
            y0, y1 = min(c[1] for c in corners), max(c[1] for c in corners)
        check("bathymetry.json grid covers the water", xs[0] <= x0 and xs[-1] >= x1 and ys[0] <= y0 and ys[-1] >= y1)
    # the width table, where given, is the script's record of W(s) for readers: bogaz computes its own
    wd = b.get("width", [])
    check("bathymetry.json width table (if any) in chainage order, positive",
          all(a[0] < c[0] for a, c in zip(wd, wd[1:])) and all(r[1] > 0 for r in wd))


def densified(ring, ds=1.0):
    """Points along a closed ring, no two neighbours further apart than ds."""
    out = []
    for p, q in zip(ring, np.roll(ring, -1, axis=0)):
        n = max(1, int(math.ceil(np.linalg.norm(q - p) / ds)))
        out.extend(p + (q - p) * (k / n) for k in range(n))
    return out


def check_coast_source(d, ext, rings, limit):
    """The water's coast lies within `limit` metres of its source's (Hausdorff distance, both
    ways, to within 0.5 m) and keeps the source's open edges and walls (its first ring vertices
    and every vertex of the water's that is one of the source's)."""
    check("validation names coast_max_deviation_m", isinstance(limit, (int, float)) and limit > 0, str(limit))
    src = load(d, "coastline.geojson")["features"]
    ok = len(src) == 1 and src[0]["geometry"]["type"] == "Polygon" and src[0]["properties"].get("role") == "source-coast"
    check("coastline.geojson: one source-coast polygon", ok)
    if not ok or not isinstance(limit, (int, float)):
        return
    src_ll = src[0]["geometry"]["coordinates"]
    src_rings = [xy(r[:-1]) for r in src_ll]
    check("coastline.geojson has as many rings as the water", len(src_rings) == len(rings),
          f"{len(src_rings)} and {len(rings)}")
    shared = [v for v in ext if v in src_ll[0][:-1]]
    check("the water's ring starts with the source's open-south edge", ext[:2] == src_ll[0][:2])
    worst = 0.0
    for a, b in zip(src_rings, rings):
        la, lb = LineString(np.vstack([a, a[:1]])), LineString(np.vstack([b, b[:1]]))
        worst = max(worst, max(lb.distance(Point(p)) for p in densified(a)),
                    max(la.distance(Point(p)) for p in densified(b)))
    check(f"coast within {limit:g} m of its source (Hausdorff)", worst <= limit + 0.5,
          f"{worst:.1f} m, {len(shared)} source vertices kept")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--dir", default=HERE, help="folder with the files [%(default)s]")
    args = ap.parse_args(argv)
    d = args.dir

    # ---------------- strait.json: the CRS, the ends, the expectations of this strait
    global TO_UTM
    strait = load(d, "strait.json")
    TO_UTM = pyproj.Transformer.from_crs("EPSG:4326", strait["crs"], always_xy=True)
    expect = strait.get("validation", {})
    check("strait.json names the ends (north, south)",
          all(isinstance(strait.get(k), str) and strait[k] for k in ("north", "south")))
    flow = strait.get("mean_surface_flow")
    check("strait.json mean_surface_flow is north or south", flow in ("north", "south"), str(flow))
    lat = strait.get("latitude_deg")
    check("strait.json latitude_deg absent or in [-90, 90]", lat is None or (isinstance(lat, (int, float)) and abs(lat) <= 90))
    sweep = strait.get("delta_eta_sweep_m")
    check("strait.json delta_eta_sweep_m absent or a non-empty list of numbers within +-2 m (swe-solve's default sweep)",
          sweep is None or (isinstance(sweep, list) and sweep and all(isinstance(v, (int, float)) and abs(v) <= 2 for v in sweep)),
          str(sweep))
    for name in expect.get("record_files", []):
        check(f"{name} present", os.path.exists(os.path.join(d, name)))
    if os.path.exists(os.path.join(d, "delta-eta-climatology.json")):
        # a positive delta eta (open-north end higher) drives the surface water towards the south end
        mean = load(d, "delta-eta-climatology.json").get("distribution", {}).get("mean")
        check("mean_surface_flow agrees with the sign of the mean delta eta",
              isinstance(mean, (int, float)) and (mean > 0) == (flow == "south") and mean != 0, f"mean {mean} m, flow {flow}")

    # ---------------- water
    wfc = load(d, "water.geojson")
    feats = wfc["features"]
    check("water.geojson has 3 features", len(feats) == 3)
    wf = feats[0]
    check("feature 1 is the water polygon", wf["geometry"]["type"] == "Polygon"
          and wf["properties"].get("role") == "water")
    for key in ["name", "source", "area_km2"] + expect.get("water_properties", []):
        check(f"water property {key}", key in wf["properties"])
    rings_ll = wf["geometry"]["coordinates"]
    check("rings closed", all(r[0] == r[-1] for r in rings_ll))
    check("7-decimal coordinates", all(round(c, 7) == c for r in rings_ll for pt in r for c in pt))
    rings = [xy(r[:-1]) for r in rings_ll]
    check("exterior counter-clockwise", signed_area(rings[0]) > 0)
    check("holes clockwise", all(signed_area(h) < 0 for h in rings[1:]))
    water = Polygon(rings[0], rings[1:])
    check("water polygon valid (no self-intersection)", water.is_valid)
    ang = min(float(interior_angles(r).min()) for r in rings)
    check(f"water-side angles >= {MIN_ANGLE_DEG:g} deg", ang >= MIN_ANGLE_DEG, f"min {ang:.1f}")
    edge = min(float(np.linalg.norm(np.roll(r, -1, 0) - r, axis=1).min()) for r in rings)
    check(f"ring edges >= {MIN_EDGE_M:g} m", edge >= MIN_EDGE_M, f"min {edge:.1f} m")
    clr = min_clearance(rings)
    check(f"vertex to non-adjacent edge >= {MIN_CLEARANCE_M:g} m", clr >= MIN_CLEARANCE_M - 0.01,
          f"min {clr:.1f} m")
    area = water.area / 1e6
    check("area_km2 matches", abs(area - wf["properties"]["area_km2"]) < 0.01,
          f"{area:.3f} km2")
    ext = rings_ll[0][:-1]
    opens = {}
    for f in feats[1:]:
        role = f["properties"].get("role")
        c = f["geometry"]["coordinates"]
        ok = f["geometry"]["type"] == "LineString" and len(c) == 2
        idx = [ext.index(v) if v in ext else None for v in c] if ok else [None, None]
        ok = ok and None not in idx and (idx[1] - idx[0]) % len(ext) == 1
        check(f"{role} is one ring edge (two consecutive ring vertices)", ok)
        opens[role] = LineString(xy(c))
    check("open-north and open-south present", set(opens) == {"open-north", "open-south"})
    gh = wf["properties"].get("golden_horn_wall")
    barriers = list(opens.values())
    if gh:
        ghl = LineString(xy(gh))
        barriers.append(ghl)
        gi = [ext.index(v) if v in ext else None for v in gh]
        check("Golden Horn wall is one ring edge", None not in gi and
              (gi[1] - gi[0]) % len(ext) in (1, len(ext) - 1))

    # ---------------- the coast against its source (coastline.geojson: the water before smoothing)
    limit = expect.get("coast_max_deviation_m")
    if limit is not None or os.path.exists(os.path.join(d, "coastline.geojson")):
        check_coast_source(d, ext, rings, limit)

    # ---------------- routes
    rfc = load(d, "routes.geojson")
    routes = {f["properties"].get("role"): f for f in rfc["features"]}
    check("routes: centreline, northbound, southbound",
          set(routes) == {"centreline", "northbound", "southbound"})
    fat = water.buffer(0.5)
    cl = LineString(xy(routes["centreline"]["geometry"]["coordinates"]))
    north, south = opens["open-north"], opens["open-south"]
    for role, f in routes.items():
        line = LineString(xy(f["geometry"]["coordinates"]))
        check(f"{role} inside the water", fat.covers(line))
        check(f"{role} has name and source", "name" in f["properties"] and "source" in f["properties"])
        first, last = Point(line.coords[0]), Point(line.coords[-1])
        a, b = (north, south) if role == "southbound" else (south, north)
        check(f"{role} runs from open-{'north' if a is north else 'south'} to "
              f"open-{'south' if a is north else 'north'}",
              first.distance(a) < 1.0 and last.distance(b) < 1.0)
        if role != "centreline":
            walls = water.exterior.difference(north.buffer(0.5)).difference(south.buffer(0.5))
            # points every 50 m along the lane, its ends (on the open edges) left out: a lane may
            # have only two vertices
            pts = [line.interpolate(t).coords[0] for t in np.arange(50.0, line.length - 49.0, 50.0)] + \
                list(line.coords[1:-1])
            clear = min(walls.distance(Point(p)) for p in pts) if pts else math.inf
            check(f"{role} clearance to the shore", pts and clear >= 50.0, f"min {clear:.0f} m")
            side = []
            for p in pts:
                s = cl.project(Point(p))
                t = np.array(cl.interpolate(min(s + 50, cl.length)).coords[0]) - \
                    np.array(cl.interpolate(max(s - 50, 0)).coords[0])
                v = np.array(p) - np.array(cl.interpolate(s).coords[0])
                side.append(np.sign(t[0] * v[1] - t[1] * v[0]))   # +1 west/left
            want = -1 if role == "northbound" else 1
            check(f"{role} on its starboard side of the centreline "
                  f"({'right' if want < 0 else 'left'}, looking from open-south to open-north)",
                  all(x == want for x in side))

    # ---------------- stations
    sfc = load(d, "stations.geojson")
    st = sfc["features"]
    names = expect.get("station_names")
    nst = len(names) if names else len(st)
    check(f"{nst} stations", len(st) == nst and nst >= 2)
    check(f"station indices 0..{nst - 1} and names",
          [f["properties"].get("index") for f in st] == list(range(nst)) and
          all(f["properties"].get("name") for f in st) and
          (names is None or [f["properties"].get("name") for f in st] == names))
    ch = [f["properties"].get("chainage_m") for f in st]
    check("station chainages increase", all(a < b for a, b in zip(ch, ch[1:])))
    swet = []
    for f in st:
        p = f["properties"]
        w = check_crossing(f"station {p['index']} {p['name']}", f["geometry"]["coordinates"],
                           water, barriers)
        swet.append(w)
        if w is not None:
            x = w.intersection(cl)
            ok = x.geom_type == "Point" and abs(cl.project(x) - p["chainage_m"]) < 1.0
            check(f"station {p['index']} {p['name']} crosses the centreline once at chainage_m", ok)
            check(f"station {p['index']} {p['name']} runs from the left of the centreline to its right",
                  ok and left_to_right(f["geometry"]["coordinates"], cl))
    okx = all(w is not None for w in swet) and not any(
        swet[i].intersects(swet[j]) for i in range(len(swet)) for j in range(i + 1, len(swet)))
    check("stations do not cross each other in the water", okx)
    if swet[0] is not None and swet[-1] is not None:
        d0 = swet[0].distance(south)
        d10 = swet[-1].distance(north)
        lo, hi = expect.get("station_inset_m", [0, math.inf])
        check(f"stations 0 and {nst - 1} inside the open boundaries ({lo:g}-{hi:g} m)",
              lo < d0 < hi and lo < d10 < hi, f"{d0:.0f} m, {d10:.0f} m")

    # ---------------- regions
    gfc = load(d, "regions.geojson")
    rg = gfc["features"]
    nreg = nst - 1
    check(f"{nreg} regions (one fewer than stations)", len(rg) == nreg)
    ok = True
    polys = []
    for i, f in enumerate(rg):
        p = f["properties"]
        ok = ok and p.get("index") == i and p.get("station_south") == i and \
            p.get("station_north") == i + 1 and bool(p.get("name"))
        g = to_metric(shape(f["geometry"]))
        polys.append(g)
        ok = ok and g.is_valid and g.difference(water.buffer(0.5)).area < 1.0
    check("regions indexed, named, valid and inside the water", ok)
    overlap = sum(polys[i].intersection(polys[j]).area
                  for i in range(len(polys)) for j in range(i + 1, len(polys)))
    check("regions do not overlap", overlap < 1.0, f"{overlap:.2f} m2")

    # ---------------- checklines
    cfc = load(d, "checklines.geojson")
    cls = cfc["features"]
    check("checklines present", len(cls) > 0, f"{len(cls)}")
    ok_all = True
    cwet = []
    for f in cls:
        p = f["properties"]
        r = p.get("region")
        w = check_crossing(f"checkline region {r} index {p.get('index')}",
                           f["geometry"]["coordinates"], water, barriers)
        if w is None:
            ok_all = False
            continue
        s = p["chainage_m"]
        ok = isinstance(r, int) and 0 <= r < nreg and ch[r] < s < ch[r + 1]
        ok = ok and polys[r].buffer(0.5).covers(w)
        ok = ok and all(x is not None and not x.intersects(w) for x in (swet[r], swet[r + 1]))
        x = w.intersection(cl)
        ok = ok and x.geom_type == "Point" and abs(cl.project(x) - s) < 1.0
        if not ok:
            check(f"checkline region {r} index {p.get('index')} inside its region at its chainage", False)
        ok_all = ok_all and ok
        cwet.append(w)
        ok_all = ok_all and left_to_right(f["geometry"]["coordinates"], cl)
    check("checklines lie in their regions at their chainages, left to right of the centreline", ok_all)
    crossing = sum(1 for i in range(len(cwet)) for j in range(i + 1, len(cwet))
                   if cwet[i].intersects(cwet[j]))
    check("checklines do not cross each other in the water", crossing == 0, f"{crossing} crossings")
    ok, empty = True, []
    spacing = expect.get("checkline_spacing_m")
    for r in range(nreg):
        mine = [f["properties"] for f in cls if f["properties"]["region"] == r]
        empty += [] if mine else [r]
        ok = ok and [m["index"] for m in mine] == list(range(len(mine)))
        ss = [m["chainage_m"] for m in mine]
        ok = ok and all(a < b for a, b in zip(ss, ss[1:]))
        ok = ok and (spacing is None or all(abs(b - a - spacing) < 0.5 for a, b in zip(ss, ss[1:])))
    check("checklines " + (f"every {spacing:g} m, " if spacing else "in chainage order, ") + "indexed 0.. within each region", ok)
    check("every region has a checkline", not empty, f"regions without: {empty}" if empty else "")

    # ---------------- manoeuvre points, places
    mfc = load(d, "manoeuvre_points.geojson")
    mp = mfc["features"]
    nmp = expect.get("manoeuvre_points")
    check(f"{nmp if nmp is not None else len(mp)} manoeuvre points", nmp is None or len(mp) == nmp)
    check("manoeuvre points indexed, named, with turn_deg, in the water",
          all(f["properties"].get("index") == i and f["properties"].get("name") and
              isinstance(f["properties"].get("turn_deg"), (int, float)) and
              water.contains(Point(xy([f["geometry"]["coordinates"]])[0]))
              for i, f in enumerate(mp)))
    if expect.get("places") or os.path.exists(os.path.join(d, "places.geojson")):
        pfc = load(d, "places.geojson")
        check("places have name and kind",
              len(pfc["features"]) > 0 and all(f["properties"].get("name") and
                                               f["properties"].get("kind") in KINDS
                                               for f in pfc["features"]))

    # ---------------- depth model
    check_bathymetry(d, load(d, "bathymetry.json"), water, expect)

    # ---------------- record files
    check_records(d, {f["properties"].get("name") for f in rg})

    failed = results.count(False)
    print("FAIL: %d of %d checks failed" % (failed, len(results)) if failed else
          "OK: all %d checks" % len(results))
    return 1 if failed else 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except Exception as exc:  # a malformed file is a failure, not a crash
        print(f"FAIL: could not check the files: {type(exc).__name__}: {exc}")
        sys.exit(1)

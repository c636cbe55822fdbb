#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Validate the committed Bosphorus geometry files of this folder; exits non-zero on failure."""

import argparse
import json
import math
import os
import sys

import numpy as np
import pyproj
from shapely.geometry import LineString, Point, Polygon, shape

HERE = os.path.dirname(os.path.abspath(__file__))
TO_UTM = pyproj.Transformer.from_crs("EPSG:4326", "EPSG:32635", always_xy=True)

MIN_ANGLE_DEG = 45.0
MIN_EDGE_M = 8.0
MIN_CLEARANCE_M = 8.0
STATION_NAMES = ["Ahırkapı", "Üsküdar", "Ortaköy", "Arnavutköy", "Kandilli", "Kanlıca",
                 "Yeniköy", "Beykoz", "Büyükdere", "Rumeli Kavağı", "Rumeli Feneri"]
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


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--dir", default=HERE, help="folder with the files [%(default)s]")
    args = ap.parse_args(argv)
    d = args.dir

    # ---------------- water
    wfc = load(d, "water.geojson")
    feats = wfc["features"]
    check("water.geojson has 3 features", len(feats) == 3)
    wf = feats[0]
    check("feature 1 is the water polygon", wf["geometry"]["type"] == "Polygon"
          and wf["properties"].get("role") == "water")
    for key in ("name", "source", "licence", "simplify_tolerance_m", "area_km2", "golden_horn"):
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
            clear = min(walls.distance(Point(p)) for p in line.coords[1:-1])
            check(f"{role} clearance to the shore", clear >= 50.0, f"min {clear:.0f} m")
            side = []
            for p in line.coords[1:-1]:
                s = cl.project(Point(p))
                t = np.array(cl.interpolate(min(s + 50, cl.length)).coords[0]) - \
                    np.array(cl.interpolate(max(s - 50, 0)).coords[0])
                v = np.array(p) - np.array(cl.interpolate(s).coords[0])
                side.append(np.sign(t[0] * v[1] - t[1] * v[0]))   # +1 west/left
            want = -1 if role == "northbound" else 1
            check(f"{role} on the {'east' if want < 0 else 'west'} side of the centreline",
                  all(x == want for x in side))

    # ---------------- stations
    sfc = load(d, "stations.geojson")
    st = sfc["features"]
    check("11 stations", len(st) == 11)
    check("station indices 0..10 and names",
          [f["properties"].get("index") for f in st] == list(range(11)) and
          [f["properties"].get("name") for f in st] == STATION_NAMES)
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
    okx = all(w is not None for w in swet) and not any(
        swet[i].intersects(swet[j]) for i in range(len(swet)) for j in range(i + 1, len(swet)))
    check("stations do not cross each other in the water", okx)
    if swet[0] is not None and swet[-1] is not None:
        d0 = swet[0].distance(south)
        d10 = swet[-1].distance(north)
        check("stations 0 and 10 inside the open boundaries", 150 < d0 < 600 and 150 < d10 < 600,
              f"{d0:.0f} m, {d10:.0f} m")

    # ---------------- regions
    gfc = load(d, "regions.geojson")
    rg = gfc["features"]
    check("10 regions", len(rg) == 10)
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
        ok = isinstance(r, int) and 0 <= r <= 9 and ch[r] < s < ch[r + 1]
        ok = ok and polys[r].buffer(0.5).covers(w)
        ok = ok and all(x is not None and not x.intersects(w) for x in (swet[r], swet[r + 1]))
        x = w.intersection(cl)
        ok = ok and x.geom_type == "Point" and abs(cl.project(x) - s) < 1.0
        if not ok:
            check(f"checkline region {r} index {p.get('index')} inside its region at its chainage", False)
        ok_all = ok_all and ok
        cwet.append(w)
    check("checklines lie in their regions at their chainages", ok_all)
    crossing = sum(1 for i in range(len(cwet)) for j in range(i + 1, len(cwet))
                   if cwet[i].intersects(cwet[j]))
    check("checklines do not cross each other in the water", crossing == 0, f"{crossing} crossings")
    ok = True
    for r in range(10):
        mine = [f["properties"] for f in cls if f["properties"]["region"] == r]
        ok = ok and [m["index"] for m in mine] == list(range(len(mine)))
        ss = [m["chainage_m"] for m in mine]
        ok = ok and all(abs(b - a - 250.0) < 0.5 for a, b in zip(ss, ss[1:]))
    check("checklines every 250 m, indexed 0.. within each region", ok)

    # ---------------- manoeuvre points, places
    mfc = load(d, "manoeuvre_points.geojson")
    mp = mfc["features"]
    check("12 manoeuvre points", len(mp) == 12)
    check("manoeuvre points indexed, named, with turn_deg, in the water",
          all(f["properties"].get("index") == i and f["properties"].get("name") and
              isinstance(f["properties"].get("turn_deg"), (int, float)) and
              water.contains(Point(xy([f["geometry"]["coordinates"]])[0]))
              for i, f in enumerate(mp)))
    pfc = load(d, "places.geojson")
    check("places have name and kind",
          len(pfc["features"]) > 0 and all(f["properties"].get("name") and
                                           f["properties"].get("kind") in KINDS
                                           for f in pfc["features"]))

    # ---------------- depth model
    b = load(d, "bathymetry.json")
    ok = b.get("model") == "thalweg-parabolic" and b.get("cross_shape") == "parabolic" and \
        "not surveyed" in b.get("label", "") and isinstance(b.get("sources"), list)
    th = b.get("thalweg", [])
    ok = ok and len(th) >= 2 and all(a[0] < c[0] for a, c in zip(th, th[1:])) and \
        all(r[1] > b.get("shore_depth_m", 0) > 0 for r in th)
    wd = b.get("width", [])
    ok = ok and all(a[0] < c[0] for a, c in zip(wd, wd[1:])) and all(r[1] > 0 for r in wd)
    check("bathymetry.json model, thalweg and width tables", ok)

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

#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The mesh's curved walls against the source coast: swe-mesh meshes the strait at 20 m with its
walls as a curve through the water polygon's vertices (the default) and with the polygon's straight
edges (-bogaz_mesh_curved_walls 0); both walls must lie within the folder's
validation.coast_max_deviation_m (half a source cell, 35 m for the Bosphorus) of the unsmoothed
GSHHG coast, coastline.geojson, both ways (the mesh's wall nodes to the source's boundary, and the
source's boundary, sampled every 5 m away from the open edges, to the mesh's wall edges); the curved
walls must run off the polygon's straight edges, and the polygon walls on them.

Run: test_curved_coast.py SWE_MESH GEOMETRY_DIR
"""
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import bogaz_test as bt  # noqa: E402

swe_mesh, geo = bt.arguments(2)
h5py, np = bt.h5py_numpy()
try:
    from pyproj import Transformer
    from shapely.geometry import LineString, Point
    from shapely.ops import unary_union
except ImportError as e:
    print(f"FAIL test_curved_coast needs Debian's python3-shapely and python3-pyproj ({e})")
    sys.exit(1)

with open(os.path.join(geo, "strait.json")) as f:
    strait = json.load(f)
limit = strait["validation"]["coast_max_deviation_m"]
tr = Transformer.from_crs("EPSG:4326", strait.get("crs", "EPSG:32635"), always_xy=True)


def ring(path, role):
    with open(path) as f:
        feats = json.load(f)["features"]
    f = next(f for f in feats if f["geometry"]["type"] == "Polygon" and (role is None or f["properties"].get("role") == role))
    return LineString([tr.transform(x, y) for x, y in f["geometry"]["coordinates"][0]])


source = ring(os.path.join(geo, "coastline.geojson"), "source-coast")
water = ring(os.path.join(geo, "water.geojson"), None)
samples = [source.interpolate(s) for s in np.arange(0.0, source.length, 5.0)]

with tempfile.TemporaryDirectory() as tmp:
    for curved in (True, False):
        out = os.path.join(tmp, f"{curved}.h5")
        bt.run_ok([swe_mesh, "--geometry", geo, "--resolution", "20", "--out", out] + ([] if curved else ["-bogaz_mesh_curved_walls", "0"]),
                  f"swe-mesh at 20 m, {'curved' if curved else 'polygon'} walls")
        with h5py.File(out, "r") as f:
            xy, be, bt_ = f["mesh/nodes"][...], f["mesh/boundary_edges"][...], f["mesh/boundary_tags"][...]
            prov = bt.text(f["mesh"].attrs.get("provenance", f.attrs.get("provenance", "")))
        kind = "curved" if curved else "polygon"
        bt.expect((", curved walls;" in prov) == curved and (", polygon walls;" in prov) == (not curved), f"{kind} walls: the provenance says so ({prov[:160]})")
        nodes = xy[np.unique(be[bt_ == 1].ravel())]
        wall = unary_union([LineString([xy[a], xy[b]]) for (a, b), t in zip(be, bt_) if t == 1])
        opened = unary_union([LineString([xy[a], xy[b]]) for (a, b), t in zip(be, bt_) if t != 1])
        to_source = max(source.distance(Point(p)) for p in nodes)
        from_source = max(wall.distance(p) for p in samples if opened.distance(p) > 1.0)
        off_polygon = max(water.distance(Point(p)) for p in nodes)
        bt.expect(to_source <= limit and from_source <= limit,
                  f"{kind} walls within {limit} m of GSHHG: wall nodes to the source {to_source:.2f} m, the source to the walls {from_source:.2f} m")
        if curved:
            bt.expect(off_polygon > 1.0, f"curved walls: up to {off_polygon:.2f} m off the water polygon's straight edges")
        else:
            bt.expect(off_polygon < 1e-3, f"polygon walls: on the water polygon's edges ({off_polygon:.2g} m)")

bt.finish("curved coast")

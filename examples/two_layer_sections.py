#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The two layers at each station of a two-layer scenario: interface depth, layer thicknesses, the
layers' speeds across the station line and their composite Froude number, as a Markdown table.

Each station line (the strait folder's stations.geojson, projected with strait.json's crs) is
sampled at 2,000 points; the fields are the scenario's vertex values, linearly interpolated. The
section's "channel" is its part deeper than half its deepest point, and the table gives means over
it: the interface depth, the upper layer H1 = eta - zeta and the lower H2 = zeta + h (zeta clamped
at the bed), each layer's velocity across the line (positive southward, towards the open-south end,
as the scenario's station fluxes), and G^2 = u1^2/(g' H1) + u2^2/(g' H2), the two layers' composite
Froude number (Armi & Farmer 1986), with its largest value across the channel: G^2 < 1 everywhere
across a section is subcritical flow, not a hydraulic control. The last columns are each layer's flux
through the line from these samples beside the scenario's own (residual-consistent) station fluxes,
a check of the sampling.

  /usr/bin/python3 examples/two_layer_sections.py SCENARIO.h5 --delta-eta 0.325 [--geometry DIR] [--out T.md]
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bogaz_files as bf  # noqa: E402

TOOL = "two_layer_sections"
SAMPLES = 2000
# a section's channel: where it is deeper than this share of its deepest point
CHANNEL_SHARE = 0.5
# the thinnest layer G^2 divides by (m): a vanished layer's Froude number is not a control
H_FLOOR = 0.1


def stations_xy(geom):
    """Station names and line end points in the strait's projected coordinates (m), south to north."""
    try:
        import pyproj
    except ImportError as e:
        bf.fail(TOOL, f"{e}: install python3-pyproj")
    strait = bf.load_json(TOOL, os.path.join(geom, "strait.json"), "the strait's crs")
    if "crs" not in strait:
        bf.fail(TOOL, f"{geom}/strait.json has no crs")
    to_xy = pyproj.Transformer.from_crs("EPSG:4326", strait["crs"], always_xy=True)
    feats = bf.load_json(TOOL, os.path.join(geom, "stations.geojson"), "the station lines").get("features", [])
    out = []
    for k, ft in enumerate(feats):
        g = ft.get("geometry") or {}
        c = g.get("coordinates")
        if g.get("type") != "LineString" or not c or len(c) < 2:
            bf.fail(TOOL, f"{geom}/stations.geojson: station {k} is not a line")
        a, b = (to_xy.transform(float(p[0]), float(p[1])) for p in (c[0], c[-1]))
        out.append((str((ft.get("properties") or {}).get("name", f"station {k}")), a, b))
    if not out:
        bf.fail(TOOL, f"{geom}/stations.geojson has no stations")
    return out


def sections(np, mesh, depth, sc, gp, stations):
    """One row per station: the channel means, G^2 and the sampled fluxes (see the module's text)."""
    import matplotlib.tri as mtri
    tri = mtri.Triangulation(mesh["nodes"][:, 0], mesh["nodes"][:, 1], mesh["triangles"])
    zeta = np.maximum(sc["interface"], -depth)
    fields = {"h": depth, "eta": sc["eta"], "zeta": zeta, "u1": sc["u"], "v1": sc["v"], "u2": sc["u_lower"], "v2": sc["v_lower"]}
    interp = {k: mtri.LinearTriInterpolator(tri, v) for k, v in fields.items()}
    mids = [0.5 * (np.array(a) + np.array(b)) for _, a, b in stations]
    rows = []
    for k, (name, a, b) in enumerate(stations):
        a, b = np.array(a), np.array(b)
        length = float(np.linalg.norm(b - a))
        n = np.array([b[1] - a[1], a[0] - b[0]]) / length
        # southward: towards the station before (the stations run south to north), or away from the next
        toward = mids[k - 1] - mids[k] if k > 0 else (mids[k] - mids[k + 1] if len(mids) > 1 else None)
        if toward is None:
            bf.fail(TOOL, "one station: its southward side cannot be told")
        if np.dot(n, toward) < 0:
            n = -n
        s = np.linspace(0.0, 1.0, SAMPLES)
        px, py = a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])
        f = {key: np.ma.filled(it(px, py), np.nan) for key, it in interp.items()}
        wet = np.isfinite(f["h"])
        if wet.sum() < 2:
            bf.fail(TOOL, f"station {name}: its line does not cross the mesh")
        h1 = np.maximum(f["eta"] - f["zeta"], 0.0)
        h2 = np.maximum(f["zeta"] + f["h"], 0.0)
        u1 = f["u1"] * n[0] + f["v1"] * n[1]
        u2 = f["u2"] * n[0] + f["v2"] * n[1]
        ds = length / (SAMPLES - 1)
        q1 = float(np.trapz(np.where(wet, h1 * u1, 0.0), dx=ds))
        q2 = float(np.trapz(np.where(wet, h2 * u2, 0.0), dx=ds))
        chan = wet & (np.where(wet, f["h"], -np.inf) > CHANNEL_SHARE * np.nanmax(f["h"]))
        g2 = u1**2 / (gp * np.maximum(h1, H_FLOOR)) + u2**2 / (gp * np.maximum(h2, H_FLOOR))
        rows.append({"name": name, "depth": float(f["h"][chan].mean()), "interface": float(-f["zeta"][chan].mean()),
                     "h1": float(h1[chan].mean()), "h2": float(h2[chan].mean()), "u1": float(u1[chan].mean()),
                     "u2": float(u2[chan].mean()), "g2": float(g2[chan].mean()), "g2max": float(g2[chan].max()), "q1": q1, "q2": q2})
    return rows


def table(rows, flux, flux_lower, title):
    out = [title, "",
           "| station | depth (m) | interface depth (m) | H1 (m) | H2 (m) | u1, u2 across (m/s, + south) | G², mean (largest) "
           "| upper flux: sampled, file (m³/s) | lower flux: sampled, file (m³/s) |",
           "|---|---|---|---|---|---|---|---|---|"]
    for r, q1, q2 in zip(rows, flux, flux_lower):
        out.append(f"| {r['name']} | {r['depth']:.1f} | {r['interface']:.1f} | {r['h1']:.1f} | {r['h2']:.1f} | {r['u1']:.2f}, {r['u2']:.2f} "
                   f"| {r['g2']:.2f} ({r['g2max']:.2f}) | {r['q1']:,.0f}, {q1:,.0f} | {r['q2']:,.0f}, {q2:,.0f} |")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scenario", help="scenario file of swe-solve --column two-layer")
    ap.add_argument("--delta-eta", type=float, default=None, help="the steady scenario's delta eta (m)")
    ap.add_argument("--scenario-name", default=None, help="a scenario group by name (an event's, with --time)")
    ap.add_argument("--time", type=float, default=None, help="an event's output time (s)")
    ap.add_argument("--geometry", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "bosphorus"),
                    help="strait folder with stations.geojson and strait.json (default: the Bosphorus)")
    ap.add_argument("--out", default=None, help="write the table here (Markdown) instead of printing it")
    a = ap.parse_args()
    if (a.delta_eta is None) == (a.scenario_name is None):
        bf.fail(TOOL, "give one of --delta-eta and --scenario-name")
    np, _, _ = bf.modules(TOOL)
    mesh, sc = bf.read_scenario(TOOL, a.scenario, delta_eta=a.delta_eta, name=a.scenario_name, time=a.time)
    if sc["layers"] != 2:
        bf.fail(TOOL, f"scenario {sc['name']} of {a.scenario} is single-layer: the sections need a two-layer one (swe-solve --column two-layer)")
    for k in ("eta", "interface", "u_lower", "v_lower", "station_flux_m3s", "station_flux_lower_m3s"):
        if k not in sc:
            bf.fail(TOOL, f"scenario {sc['name']} of {a.scenario} has no dataset {k}")
    if "depth" not in mesh:
        bf.fail(TOOL, f"{a.scenario}: its mesh has no depth")
    depth, file_names = mesh["depth"], sc.get("station_names", [])
    if "reduced_gravity_ms2" not in sc["attrs"]:
        bf.fail(TOOL, f"scenario {sc['name']} of {a.scenario} has no attribute reduced_gravity_ms2")
    gp = float(sc["attrs"]["reduced_gravity_ms2"])
    if not gp > 0:
        bf.fail(TOOL, f"scenario {sc['name']}: reduced gravity {gp} m/s^2, the sections need two layers of different density")
    stations = stations_xy(a.geometry)
    if len(stations) != len(sc["station_flux_m3s"]) or (file_names and file_names != [s[0] for s in stations]):
        bf.fail(TOOL, f"the scenario's stations {file_names or len(sc['station_flux_m3s'])} are not {a.geometry}'s "
                      f"{[s[0] for s in stations]}: give the strait folder the scenario was solved on (--geometry)")
    rows = sections(np, mesh, depth, sc, gp, stations)
    when = f", t = {float(sc['attrs']['time_s']):g} s" if "time_s" in sc["attrs"] else ""
    title = f"Two layers at the stations: {a.scenario}, scenario {sc['name']}{when} (g' = {gp:.3f} m/s²)"
    text = table(rows, sc["station_flux_m3s"], sc["station_flux_lower_m3s"], title)
    if a.out:
        bf.write_text(a.out, text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""compare_straits.py on two synthetic straits with known answers: the risk per transit and km is a
region's accidents a year / transits a year / its length in km, at the summary nearest the mean delta
eta and over the year (annual_risk.py on the same summaries); the currents and the published figures
are those of the files; bad inputs are refused naming them.
Run: test_compare_straits.py EXAMPLES_DIR TESTS_DIR DATA_DIR
"""
import json
import os
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import bogaz_test as bt  # noqa: E402

ex, tests, data = bt.arguments(3)
sys.path.insert(0, tests)
import straight_strait as ss  # noqa: E402

py = sys.executable
h5py, np = bt.h5py_numpy()
CATS = ["overtaking", "failure_to_turn", "drift_grounding"]
LENGTHS = [b - a for a, b in zip(ss.STATIONS, ss.STATIONS[1:])]


def write(path, obj):
    with open(path, "w", encoding="utf-8") as f:
        json.dump(obj, f, ensure_ascii=False)
    return path


def summary(deta, q, scale):
    """Region i, category j: scale x (i + 1) x (j + 1) (1 + deta) accidents a year."""
    regions = []
    for i, name in enumerate(ss.REGION_NAMES):
        vals = {k: scale * (i + 1) * (j + 1) * (1 + deta) for j, k in enumerate(CATS)}
        regions.append({"index": i, "name": name, "collision": 0, "grounding": 0, "accidents_total": sum(vals.values()),
                        "accidents_total_interval": [None, None], "accidents_per_year": vals, "accidents_interval": {k: [None, None] for k in vals}})
    tot = {k: sum(r["accidents_per_year"][k] for r in regions) for k in CATS}
    return {"format": "bogaz-risk-summary", "format_version": 1, "scenario": "synthetic.h5", "scenario_name": f"deta_{deta:+.3f}",
            "scenario_kind": "steady", "entry_time_s": None, "delta_eta_m": deta, "method": "discrete", "shape": "linear", "bins": [6, 5, 5, 3],
            "samples": 2000, "seed": 1, "autopilot": "los-pid", "traffic": "synthetic", "transits_per_year": q, "regions": regions,
            "totals": {"collision": 0, "grounding": 0, "accidents_total": sum(tot.values()), "accidents_total_interval": [None, None],
                       "accidents_per_year": tot, "accidents_interval": {k: [None, None] for k in tot}}}


def strait(tmp, name, q, scale, flux):
    geom, out = os.path.join(tmp, name + "-data"), os.path.join(tmp, name + "-out")
    ss.build(geom)
    shutil.copy(os.path.join(data, "bosphorus", "delta-eta-climatology.json"), geom)
    write(os.path.join(geom, "published.json"), {
        "format": "bogaz-published-figures", "format_version": 1, "sources": {"s": {"citation": f"{name} survey. A journal", "url": "", "verified": "test"}},
        "currents": [{"where": "the narrows", "region": ss.REGION_NAMES[2], "speed_ms": [1.0, 1.5], "as_published": "1-1.5 m/s", "status": "published", "source": ["s"]}],
        "casualties": [{"id": f"{name} 2000-2009", "first_year": 2000, "last_year": 2009, "years": 10, "casualties": 42, "per_year": 4.2,
                        "status": "published", "source": ["s"]}]})
    os.makedirs(out)
    paths = [write(os.path.join(out, f"risk_{d:+.2f}.json"), summary(d, q, scale)) for d in (-0.05, 0.3, 0.77)]
    r = bt.run([py, os.path.join(ex, "annual_risk.py"), *paths, "--climatology", os.path.join(geom, "delta-eta-climatology.json"),
                "--out", os.path.join(out, "annual_risk")])
    bt.expect(r.returncode == 0, f"annual_risk.py for {name}: {bt.status(r)}")
    with h5py.File(os.path.join(out, f"{name}-scenarios.h5"), "w") as f:
        f.attrs["bogaz_format"] = "bogaz-scenario"
        f.attrs["bogaz_format_version"] = 2
        for d in (-0.05, 0.3, 0.77):
            g = f.create_group(f"scenarios/deta_{d:+.3f}")
            g.attrs["delta_eta_m"] = d
            g.attrs["kind"] = "steady"
            g["station_flux_m3s"] = np.full(6, flux * d)
            g["region_peak_speed_ms"] = np.arange(5) * 0.1 + 2 * d
    return geom, out


with tempfile.TemporaryDirectory() as tmp:
    a = strait(tmp, "alpha", 50000.0, 1.0, 10000.0)
    b = strait(tmp, "beta", 20000.0, 0.5, 5000.0)
    stem = os.path.join(tmp, "cmp")
    arg = lambda n, gd: f"{n}={gd[0]},{gd[1]}"  # noqa: E731
    r = bt.run([py, os.path.join(ex, "compare_straits.py"), "--strait", arg("alpha", a), "--strait", arg("beta", b), "--out", stem])
    bt.expect(r.returncode == 0, f"compare_straits on two straits: {bt.status(r)}")
    if r.returncode == 0:
        with open(stem + ".json", encoding="utf-8") as f:
            doc = json.load(f)
        with open(os.path.join(a[1], "annual_risk.json"), encoding="utf-8") as f:
            ann = json.load(f)
        rows = {(x["strait"], x["region"], x["category"]): x for x in doc["rows"]}
        # the mean of the climatology is 0.325 m: the summary at +0.30 m is the nearest
        bt.expect(doc["straits"][0]["at_delta_eta_m"] == 0.3, f"the summary nearest the mean: {doc['straits'][0]['at_delta_eta_m']}")
        ok = True
        for i, name in enumerate(ss.REGION_NAMES):
            for j, k in enumerate(CATS):
                x = rows[("beta", name, k)]
                want = 0.5 * (i + 1) * (j + 1) * 1.3 / 20000.0 / (LENGTHS[i] / 1000)
                ok &= abs(x["per_transit_km_at_mean"] / want - 1) < 1e-12 and abs(x["length_km"] - LENGTHS[i] / 1000) < 1e-12
            an = ann["regions"][i]["accidents_total"]
            ok &= abs(rows[("alpha", name, "all")]["per_transit_km_annual"] / (an / 50000.0 / (LENGTHS[i] / 1000)) - 1) < 1e-12
        bt.expect(ok, "per transit and km: accidents a year / transits a year / region length, at the mean and annual")
        tot = rows[("alpha", "whole strait (regions)", "all")]
        bt.expect(abs(tot["per_year_annual"] / ann["totals"]["accidents_total"] - 1) < 1e-12 and abs(tot["length_km"] - sum(LENGTHS) / 1000) < 1e-12,
                  "the whole strait: the annual total over the regions' length")
        cur = doc["straits"][1]["currents"]
        bt.expect([c[0] for c in cur] == [-0.05, 0.3, 0.77] and abs(cur[1][1] - 1500.0) < 1e-9 and abs(cur[2][2] - (0.4 + 1.54)) < 1e-12,
                  f"the currents against delta eta from the scenario file: {cur}")
        md = open(stem + ".md", encoding="utf-8").read()
        bt.expect("4.2 (beta 2000-2009)" in md and "beta survey" in md and "1.00–1.50" in md, "the published figures in the tables")
        bt.expect(os.path.getsize(stem + ".png") > 10000 and os.path.exists(stem + ".csv"), "figure and CSV written")
    # refusals
    r = bt.run([py, os.path.join(ex, "compare_straits.py"), "--strait", arg("alpha", a), "--out", stem + "1"])
    bt.expect(r.returncode != 0 and "two or more" in r.stderr and not os.path.exists(stem + "1.md"), f"one strait refused: {bt.status(r)}")
    r = bt.run([py, os.path.join(ex, "compare_straits.py"), "--strait", "alpha=" + a[0], "--strait", arg("beta", b), "--out", stem + "1"])
    bt.expect(r.returncode != 0 and "NAME=GEOMETRY_DIR,OUT_DIR" in r.stderr, f"a strait without its output folder refused: {bt.status(r)}")
    # the scenario file's version: 1 and 2 read, another refused naming it
    with h5py.File(os.path.join(a[1], "alpha-scenarios.h5"), "a") as f:
        f.attrs["bogaz_format_version"] = 3
    r = bt.run([py, os.path.join(ex, "compare_straits.py"), "--strait", arg("alpha", a), "--strait", arg("beta", b), "--out", stem + "1"])
    bt.expect(r.returncode != 0 and "scenario format version 3, this reader knows versions 1, 2" in r.stderr,
              f"a scenario file of version 3 refused: {bt.status(r)}")
    with h5py.File(os.path.join(a[1], "alpha-scenarios.h5"), "a") as f:
        f.attrs["bogaz_format_version"] = 2
    os.remove(os.path.join(b[0], "published.json"))
    r = bt.run([py, os.path.join(ex, "compare_straits.py"), "--strait", arg("alpha", a), "--strait", arg("beta", b), "--out", stem + "1"])
    bt.expect(r.returncode != 0 and "published.json does not exist" in r.stderr, f"missing published figures refused: {bt.status(r)}")
    r = bt.run([py, os.path.join(ex, "compare_straits.py"), "--strait", arg("alpha", a),
                "--strait", f"beta={os.path.join(data, 'bosphorus')},{b[1]}", "--out", stem + "1"])
    bt.expect(r.returncode != 0 and "are not those of" in r.stderr, f"results of another strait's regions refused: {bt.status(r)}")
bt.finish("compare_straits")

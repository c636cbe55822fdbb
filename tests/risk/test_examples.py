#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The example scripts on a small case: an analytic scenario and two traffic-risk runs.

Their numbers are checked against the files they read; bad inputs must give a clear message.
Run: test_examples.py TRAFFIC_RISK WRITE_SCENARIO EXAMPLES_DIR
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

tool, writer, ex = sys.argv[1], sys.argv[2], sys.argv[3]
py = sys.executable
failures, count = [], 0


def expect(cond, what):
    global count
    count += 1
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def script(name, *args):
    return subprocess.run([py, os.path.join(ex, name)] + list(args), capture_output=True, text=True, timeout=300)


with tempfile.TemporaryDirectory() as tmp:
    scen = os.path.join(tmp, "scen.h5")
    subprocess.run([writer, scen], check=True, capture_output=True, timeout=300)
    for d in ("0.35", "0.10"):
        r = subprocess.run([tool, "--scenario", scen, "--delta-eta", d, "--bins", "1,2,2,1", "--out", os.path.join(tmp, f"risk{d}.h5")],
                           capture_output=True, text=True, timeout=600)
        expect(r.returncode == 0, f"traffic-risk at {d} m: exit {r.returncode} {r.stderr[:200]}")
    r = script("plot_currents.py", scen, "--delta-eta", "0.35", "--out", os.path.join(tmp, "cur.png"))
    expect(r.returncode == 0 and os.path.getsize(os.path.join(tmp, "cur.png")) > 10000, f"plot_currents: {r.stderr[:200]}")
    r = script("plot_mesh.py", scen, "--out", os.path.join(tmp, "mesh.png"))
    expect(r.returncode == 0 and os.path.exists(os.path.join(tmp, "mesh.png")), f"plot_mesh on a scenario file: {r.stderr[:200]}")
    r = script("plot_risk_map.py", os.path.join(tmp, "risk0.35.geojson"), "--out", os.path.join(tmp, "map.png"))
    expect(r.returncode == 0 and os.path.exists(os.path.join(tmp, "map.png")), f"plot_risk_map: {r.stderr[:200]}")
    stem = os.path.join(tmp, "cmp")
    r = script("compare_risk.py", os.path.join(tmp, "risk0.35.json"), os.path.join(tmp, "risk0.10.json"), "--out", stem)
    expect(r.returncode == 0, f"compare_risk: {r.stderr[:200]}")
    if r.returncode == 0:
        with open(os.path.join(tmp, "risk0.35.json")) as f:
            s35 = json.load(f)
        with open(stem + ".csv") as f:
            rows = list(csv.DictReader(f))
        kinds = ["head_on", "overtaking", "failure_to_turn", "powered_grounding"]
        ok = all(abs(float(rows[i]["accidents +0.35"]) - sum(s35["regions"][i]["accidents_per_year"][k] or 0 for k in kinds)) <= 1e-9 * (1 + abs(float(rows[i]["accidents +0.35"]))) for i in range(10))
        expect(ok, "compare_risk CSV: accidents per region equal the sum of the summary's types")
        ok = all(abs(float(rows[i]["grounding +0.35"]) - (s35["regions"][i]["grounding"] or 0)) <= 1e-9 * (1 + abs(float(rows[i]["grounding +0.35"]))) for i in range(10))
        expect(ok, "compare_risk CSV: grounding equals the summary's Lambda")
        with open(stem + ".md") as f:
            md = f.read()
        expect(s35["regions"][4]["name"] in md and "Δη +0.35 m" in md, "compare_risk Markdown table names the regions and the scenarios")
    # bad inputs
    r = script("plot_currents.py", scen, "--delta-eta", "0.5")
    expect(r.returncode != 0 and "no scenario with delta_eta = +0.500" in r.stderr, f"plot_currents, missing delta eta: {r.stderr.strip()[:160]}")
    r = script("plot_currents.py", os.path.join(tmp, "none.h5"))
    expect(r.returncode != 0 and "does not exist" in r.stderr, f"plot_currents, missing file: {r.stderr.strip()[:160]}")
    bad = os.path.join(tmp, "bad.json")
    with open(bad, "w") as f:
        f.write("{\"format\": \"something\"}")
    r = script("compare_risk.py", bad, os.path.join(tmp, "risk0.35.json"))
    expect(r.returncode != 0 and "not a traffic-risk summary" in r.stderr, f"compare_risk, wrong file: {r.stderr.strip()[:160]}")
    r = script("compare_risk.py", os.path.join(tmp, "risk0.35.json"))
    expect(r.returncode != 0 and "two or more" in r.stderr, f"compare_risk, one summary: {r.stderr.strip()[:160]}")
    r = script("plot_risk_map.py", bad)
    expect(r.returncode != 0 and "error" in r.stderr, f"plot_risk_map, not GeoJSON: {r.stderr.strip()[:160]}")

print(f"example scripts: {count - len(failures)} of {count} checks pass")
sys.exit(1 if failures else 0)

#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The mesh error in the scenario files: swe-solve on a geometry folder with a mesh-convergence.json
writes, on every steady scenario, the study's relative error |C| h^p / |limit| at the mesh's
resolution; a folder without the file, or a resolution outside the studied levels, gives none; a bad
study is refused naming the member.

Run: test_mesh_error.py SWE_SOLVE GEOMETRY_DIR (the Bosphorus folder, copied to a temporary one)
"""
import copy
import json
import os
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import bogaz_test as bt  # noqa: E402

solve, source = bt.arguments(2)
h5py, _ = bt.h5py_numpy()
RES = 150.0  # m: coarse, so that each run takes seconds

# a study of two delta eta on levels 100-200 m: flux models of orders 2 and 1.5, a peak speed that
# oscillates at +0.35 m (no model: nothing written) and converges at order 1 at +0.77 m
STUDY = {
    "format": "bogaz-mesh-convergence", "format_version": 1,
    "levels": [{"resolution_m": 200.0}, {"resolution_m": 141.42}, {"resolution_m": 100.0}],
    "delta_eta": [
        {"delta_eta_m": 0.35, "quantities": [
            {"name": "flux", "status": "monotone", "limit": 9000.0, "C": 0.02, "p": 2.0},
            {"name": "peak_speed", "status": "oscillatory", "limit": None, "C": None, "p": None}]},
        {"delta_eta_m": 0.77, "quantities": [
            {"name": "flux", "status": "monotone", "limit": 14000.0, "C": -0.5, "p": 1.5},
            {"name": "peak_speed", "status": "monotone", "limit": 3.0, "C": 1e-4, "p": 1.0}]},
    ]}


def flux_err(k, h):
    q = STUDY["delta_eta"][k]["quantities"][0]
    return abs(q["C"]) * h ** q["p"] / abs(q["limit"])


def scenarios(path):
    with h5py.File(path, "r") as f:
        return {name: dict(g.attrs) for name, g in f["scenarios"].items()}


def close(a, b):
    return abs(a - b) <= 1e-12 * abs(b)


with tempfile.TemporaryDirectory() as tmp:
    geo = os.path.join(tmp, "strait")
    shutil.copytree(source, geo)
    study = os.path.join(geo, "mesh-convergence.json")
    if os.path.exists(study):
        os.remove(study)

    # without the file: no attribute
    out = os.path.join(tmp, "none.h5")
    r = bt.run_ok([solve, "--geometry", geo, "--resolution", f"{RES:g}", "--delta-eta", "0.35", "--out", out], "swe-solve without a study")
    attrs = scenarios(out)["deta_+0.350"]
    bt.expect(not [k for k in attrs if "rel_error" in k or k.startswith("mesh_error")] and "mesh error" not in r.stdout,
              "a folder without mesh-convergence.json: no mesh error attribute, nothing in the log")

    # with the file: C h^p at 150 m, the studied delta eta's own model or the largest of the studied ones
    with open(study, "w") as fp:
        json.dump(STUDY, fp)
    out = os.path.join(tmp, "study.h5")
    r = bt.run_ok([solve, "--geometry", geo, "--resolution", f"{RES:g}", "--delta-eta", "0.35,0.77,-0.2", "--out", out],
                  "swe-solve with a study")
    sc = scenarios(out)
    a, b, c = sc["deta_+0.350"], sc["deta_+0.770"], sc["deta_-0.200"]
    bt.expect(close(a.get("flux_rel_error_estimate", -1), flux_err(0, RES)) and "peak_speed_rel_error_estimate" not in a,
              f"+0.35 m: flux error {a.get('flux_rel_error_estimate')} = C h^p = {flux_err(0, RES):.6g}; no peak error (oscillatory)")
    bt.expect(close(b.get("flux_rel_error_estimate", -1), flux_err(1, RES))
              and close(b.get("peak_speed_rel_error_estimate", -1), 1e-4 * RES / 3.0),
              f"+0.77 m: flux error {b.get('flux_rel_error_estimate')}, peak error {b.get('peak_speed_rel_error_estimate')}")
    bt.expect(close(c.get("flux_rel_error_estimate", -1), max(flux_err(0, RES), flux_err(1, RES)))
              and "peak_speed_rel_error_estimate" not in c and "not studied" in bt.text(c.get("mesh_error_basis", "")),
              f"-0.20 m (not studied): the largest studied flux error {c.get('flux_rel_error_estimate')}, basis "
              f"'{bt.text(c.get('mesh_error_basis', ''))}'")
    bt.expect(all(close(float(x.get("mesh_error_resolution_m", -1)), RES) and bt.text(x.get("mesh_error_study", "")) == study
                  for x in (a, b, c)),
              f"every scenario names the study and the resolution {RES:g} m")
    bt.expect("mesh error: the scenarios carry" in r.stdout, "the log says the scenarios carry the study's errors")

    # outside the studied levels: nothing, and the log says so
    out = os.path.join(tmp, "outside.h5")
    r = bt.run_ok([solve, "--geometry", geo, "--resolution", "250", "--delta-eta", "0.35", "--out", out], "swe-solve outside the study")
    attrs = scenarios(out)["deta_+0.350"]
    bt.expect(not [k for k in attrs if "rel_error" in k] and "outside the 100.0-200.0 m levels" in r.stdout,
              "250 m, outside the 100-200 m levels: no attribute, the log says so")

    # bad studies: refused before meshing, naming the member
    def bad(edit, member):
        s = copy.deepcopy(STUDY)
        edit(s)
        with open(study, "w") as fp:
            json.dump(s, fp)
        r = bt.run([solve, "--geometry", geo, "--resolution", f"{RES:g}", "--delta-eta", "0.35", "--out", os.path.join(tmp, "bad.h5")])
        problems = bt.refusal(r, member)
        bt.expect(not problems and not os.path.exists(os.path.join(tmp, "bad.h5")), f"a study with a bad {member}: refused {problems}")

    bad(lambda s: s["delta_eta"][1]["quantities"][0].__setitem__("p", "two"), "member delta_eta[1].quantities[0].p is not a finite number")
    bad(lambda s: s["delta_eta"][0]["quantities"][0].__setitem__("p", -1.0), "member delta_eta[0].quantities[0].p = -1")
    bad(lambda s: s["delta_eta"][0]["quantities"][0].pop("C"), "member delta_eta[0].quantities[0].C is missing")
    bad(lambda s: s["delta_eta"][0]["quantities"][0].__setitem__("limit", 0.0), "member delta_eta[0].quantities[0].limit is 0")
    bad(lambda s: s["delta_eta"][0]["quantities"][1].__setitem__("status", "fine"), "member delta_eta[0].quantities[1].status 'fine'")
    bad(lambda s: s["delta_eta"][1]["quantities"].pop(1), "member delta_eta[1].quantities has no quantity named 'peak_speed'")
    bad(lambda s: s["levels"][2].__setitem__("resolution_m", -5), "member levels[2].resolution_m = -5")
    bad(lambda s: s.__setitem__("format_version", 2), "member format_version is 2")
    bad(lambda s: s.pop("delta_eta"), "member delta_eta is missing")
    with open(study, "w") as fp:
        fp.write("{\"format\": ")
    r = bt.run([solve, "--geometry", geo, "--resolution", f"{RES:g}", "--out", os.path.join(tmp, "bad.h5")])
    bt.expect(not bt.refusal(r, "is not valid JSON"), f"a truncated study: refused {bt.refusal(r, 'is not valid JSON')}")

bt.finish("swe-solve mesh error")

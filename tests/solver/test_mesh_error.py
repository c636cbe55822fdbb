#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The mesh error in the scenario files: swe-solve on a geometry folder with a mesh-convergence.json
writes, on every steady scenario, the study's relative error |C| h^p / |limit| at the mesh's
resolution, for the flux and the peak speed (attributes) and for every region's peak and mean speed
(datasets region_*_speed_rel_error_estimate, NaN where the study has no model); a folder without the
file, or a resolution outside the studied levels, gives none; a study without regional quantities
gives the scalar ones only; a bad study, or one of other regions than the mesh's, is refused naming
the member.

Run: test_mesh_error.py SWE_SOLVE GEOMETRY_DIR (the Bosphorus folder, copied to a temporary one)
"""
import copy
import json
import math
import os
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import bogaz_test as bt  # noqa: E402

solve, source = bt.arguments(2)
h5py, _ = bt.h5py_numpy()
RES = 150.0  # m: coarse, so that each run takes seconds

# a study of two delta eta on levels 100-200 m: flux models of orders 2 and 1.5, a peak speed that is
# not in the asymptotic range at +0.35 m (no model; lower bounds per level, written at a studied
# level only) and converges at order 1 at +0.77 m
STUDY = {
    "format": "bogaz-mesh-convergence", "format_version": 2,
    "levels": [{"resolution_m": 200.0}, {"resolution_m": 141.42}, {"resolution_m": 100.0}],
    "delta_eta": [
        {"delta_eta_m": 0.35, "quantities": [
            {"name": "flux", "status": "monotone", "limit": 9000.0, "C": 0.02, "p": 2.0},
            {"name": "peak_speed", "status": "not-asymptotic", "limit": None, "C": None, "p": 0.7,
             "rel_error_lower_bound": [0.03, 0.011, 0.0]}]},
        {"delta_eta_m": 0.77, "quantities": [
            {"name": "flux", "status": "monotone", "limit": 14000.0, "C": -0.5, "p": 1.5},
            {"name": "peak_speed", "status": "monotone", "limit": 3.0, "C": 1e-4, "p": 1.0}]},
    ]}


REGION_SETS = ("region_peak_speed_rel_error_estimate", "region_mean_speed_rel_error_estimate")
BOUND_SETS = ("region_peak_speed_rel_error_lower_bound", "region_mean_speed_rel_error_lower_bound")


def regional(names):
    """STUDY with regional quantities for the regions names: at +0.35 m the peak speed of region r
    monotone (r % 3 == 0), oscillatory (1) or converged (2), the mean speed monotone; at +0.77 m the
    peak speed monotone, the mean speed of region 0 not converging, of region 2 not in the asymptotic
    range (no model either) and the others monotone."""
    s = copy.deepcopy(STUDY)
    for r, name in enumerate(names):
        p1 = 0.6 + 0.15 * r
        kinds = ("monotone", "oscillatory", "converged")
        q35 = [{"name": f"region_peak_speed[{r}]", "where": name, "status": kinds[r % 3], "limit": None, "C": None, "p": None},
               {"name": f"region_mean_speed[{r}]", "where": name, "status": "monotone", "limit": 0.4 + 0.05 * r,
                "C": 3e-4 * (r + 1), "p": 0.8}]
        if r % 3 == 0:
            q35[0].update(limit=1.0 + 0.1 * r, C=(-1) ** r * 2e-3 * (r + 1) / 150.0 ** p1, p=p1)
        q77 = [{"name": f"region_peak_speed[{r}]", "where": name, "status": "monotone", "limit": 2.0 - 0.1 * r, "C": -1e-4 * (r + 2), "p": 1.2},
               {"name": f"region_mean_speed[{r}]", "where": name, "status": {0: "not-converging", 2: "not-asymptotic"}.get(r, "monotone"),
                "limit": None if r in (0, 2) else 0.9, "C": None if r in (0, 2) else 2e-5, "p": {0: None, 2: 0.6}.get(r, 1.7)}]
        if r == 2:
            q77[1]["rel_error_lower_bound"] = [0.02, 0.008, 0.0]
        # interleaved with the scalar quantities' entries, peak and mean apart: the reader finds them by name
        s["delta_eta"][0]["quantities"] = q35[1:] + s["delta_eta"][0]["quantities"] + q35[:1]
        s["delta_eta"][1]["quantities"] += q77
    return s


def model_err(q, h):
    """|C| h^p / |limit| of a study quantity at h, computed here from the study: 0 converged, NaN without a model."""
    if q["status"] == "converged":
        return 0.0
    if q["status"] != "monotone":
        return math.nan
    return abs(q["C"]) * h ** q["p"] / abs(q["limit"])


def region_err(s, k, which, r, h):
    """The error of region r's quantity which ("peak" or "mean") at delta_eta[k], or for k None (a delta
    eta not studied) the largest over the studied ones, NaN if one has no model."""
    find = lambda k: next(q for q in s["delta_eta"][k]["quantities"] if q["name"] == f"region_{which}_speed[{r}]")  # noqa: E731
    if k is not None:
        return model_err(find(k), h)
    es = [model_err(find(k), h) for k in range(len(s["delta_eta"]))]
    return math.nan if any(math.isnan(e) for e in es) else max(es)


def index_of(s, k, name):
    return next(i for i, q in enumerate(s["delta_eta"][k]["quantities"]) if q["name"] == name)


def region_sets(path, name):
    """The scenario's region error datasets: {dataset: (values, attrs)}."""
    with h5py.File(path, "r") as f:
        g = f["scenarios"][name]
        return {k: (g[k][...], dict(g[k].attrs)) for k in g if "rel_error" in k}


def same(a, b):
    return (math.isnan(a) and math.isnan(b)) or abs(a - b) <= 1e-12 * abs(b)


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
    bt.expect(not [k for k in attrs if "rel_error" in k or k.startswith("mesh_error")] and "mesh error" not in r.stdout
              and not region_sets(out, "deta_+0.350"),
              "a folder without mesh-convergence.json: no mesh error attribute or dataset, nothing in the log")
    with h5py.File(out, "r") as f:
        names = [bt.text(n) for n in f["scenarios/deta_+0.350/region_peak_speed_ms"].attrs["region_names"]]
    bt.expect(len(names) >= 3, f"the geometry has regions ({len(names)})")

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
    bt.expect(not region_sets(out, "deta_+0.350") and not region_sets(out, "deta_+0.770"),
              "a study without regional quantities: the scalar estimates only, no region dataset")

    # a study with every region's peak and mean speed: one dataset each per steady scenario, the
    # value computed here from the study's C, p and limit (0 converged, NaN without a model)
    RSTUDY = regional(names)
    with open(study, "w") as fp:
        json.dump(RSTUDY, fp)
    out = os.path.join(tmp, "regions.h5")
    r = bt.run_ok([solve, "--geometry", geo, "--resolution", f"{RES:g}", "--delta-eta", "0.35,0.77,-0.2", "--out", out],
                  "swe-solve with a regional study")
    for scen, k in (("deta_+0.350", 0), ("deta_+0.770", 1), ("deta_-0.200", None)):
        sets = region_sets(out, scen)
        bt.expect(sorted(sets) == sorted(REGION_SETS + BOUND_SETS),
                  f"{scen}: the datasets {', '.join(REGION_SETS + BOUND_SETS)} ({', '.join(sorted(sets))})")
        bt.expect(all(math.isnan(x) for k in BOUND_SETS if k in sets for x in sets[k][0]),
                  f"{scen}: at {RES:g} m, not a studied level, no region has a lower bound (all NaN)")
        for ds, which in zip(REGION_SETS, ("peak", "mean")):
            if ds not in sets:
                continue
            v, at = sets[ds]
            want = [region_err(RSTUDY, k, which, i, RES) for i in range(len(names))]
            bad = [(i, float(v[i]), w) for i, w in enumerate(want) if i >= len(v) or not same(float(v[i]), w)]
            bt.expect(len(v) == len(names) and not bad, f"{scen} {ds}: |C| h^p / |limit| per region from the study (wrong: {bad[:3]})")
            bt.expect(bt.text(at.get("location", "")) == "region" and bt.text(at.get("units", "")) == "1"
                      and [bt.text(n) for n in at.get("region_names", [])] == names
                      and bt.text(at.get("error_of", "")) == f"region_{which}_speed_ms",
                      f"{scen} {ds}: location region, units 1, the region names, error_of region_{which}_speed_ms")
    # the real numbers behind the checks above: a monotone, an oscillatory, a converged region
    v35 = region_sets(out, "deta_+0.350")[REGION_SETS[0]][0]
    q0 = RSTUDY["delta_eta"][0]["quantities"][index_of(RSTUDY, 0, "region_peak_speed[0]")]
    bt.expect(abs(v35[0] - abs(q0["C"]) * RES ** q0["p"] / q0["limit"]) <= 1e-12 * v35[0] and math.isnan(v35[1]) and v35[2] == 0.0,
              f"+0.35 m peak speed: region 0 (monotone) {v35[0]:.6g} = |C| h^p / |limit|, region 1 (oscillatory) NaN, "
              f"region 2 (converged) 0: {list(v35[:3])}")
    vm = region_sets(out, "deta_-0.200")[REGION_SETS[1]][0]
    bt.expect(math.isnan(vm[0]) and not math.isnan(vm[1]),
              f"-0.20 m (not studied) mean speed: NaN for region 0 (not converging at +0.77 m), a number for region 1: {list(vm[:2])}")
    # the scalar attributes are as without regions
    b = scenarios(out)["deta_+0.770"]
    bt.expect(close(b.get("flux_rel_error_estimate", -1), flux_err(1, RES)), "the regional study keeps the scalar estimates")

    # at a studied level (100 m): the not-asymptotic quantities' lower bounds there, nothing else new
    out = os.path.join(tmp, "level.h5")
    r = bt.run_ok([solve, "--geometry", geo, "--resolution", "100", "--delta-eta", "0.35,0.77,-0.2", "--out", out], "swe-solve at a studied level")
    sc = scenarios(out)
    a, b, c = sc["deta_+0.350"], sc["deta_+0.770"], sc["deta_-0.200"]
    bt.expect(a.get("peak_speed_rel_error_lower_bound", -1) == 0.0 and "flux_rel_error_lower_bound" not in a
              and close(a.get("flux_rel_error_estimate", -1), flux_err(0, 100.0)),
              f"100 m, +0.35 m: the peak speed's lower bound there, 0 ({a.get('peak_speed_rel_error_lower_bound')}), the flux's estimate, no flux bound")
    bt.expect(not [k for k in list(b) + list(c) if k.endswith("lower_bound")],
              "100 m, +0.77 m (modelled) and -0.20 m (not studied, a studied delta eta without a bound): no lower bound")
    lv = region_sets(out, "deta_+0.770")
    bt.expect(lv[BOUND_SETS[1]][0][2] == 0.0 and all(math.isnan(x) for i, x in enumerate(lv[BOUND_SETS[1]][0]) if i != 2)
              and bt.text(lv[BOUND_SETS[1]][1].get("error_of", "")) == "region_mean_speed_ms",
              f"100 m, +0.77 m: region 2's mean speed has its lower bound, the others none ({list(lv[BOUND_SETS[1]][0][:4])})")
    # the same study at 141.42 m, the middle level (its provenance prints 141.4 m)
    out = os.path.join(tmp, "level2.h5")
    r = bt.run_ok([solve, "--geometry", geo, "--resolution", "141.42", "--delta-eta", "0.35", "--out", out], "swe-solve at the middle level")
    a = scenarios(out)["deta_+0.350"]
    bt.expect(close(a.get("peak_speed_rel_error_lower_bound", -1), 0.011), f"141.42 m: the middle level's bound 0.011 ({a.get('peak_speed_rel_error_lower_bound')})")

    # a version 1 study (before the status not-asymptotic) is read as it is
    v1 = copy.deepcopy(STUDY)
    v1["format_version"] = 1
    v1["delta_eta"][0]["quantities"][1] = {"name": "peak_speed", "status": "oscillatory", "limit": None, "C": None, "p": None}
    with open(study, "w") as fp:
        json.dump(v1, fp)
    out = os.path.join(tmp, "v1.h5")
    r = bt.run_ok([solve, "--geometry", geo, "--resolution", f"{RES:g}", "--delta-eta", "0.35", "--out", out], "swe-solve with a version 1 study")
    a = scenarios(out)["deta_+0.350"]
    bt.expect(close(a.get("flux_rel_error_estimate", -1), flux_err(0, RES)),
              f"a version 1 study: the same flux error {a.get('flux_rel_error_estimate')}")

    # a transient event carries no estimate at all
    ev = os.path.join(tmp, "short.txt")
    with open(ev, "w") as fp:
        fp.write("name short\ntime_step_s 600\noutput_every_s 600\n0 0.35\n1200 0.40\n")
    out = os.path.join(tmp, "event.h5")
    r = bt.run_ok([solve, "--geometry", geo, "--resolution", f"{RES:g}", "--event", ev, "--out", out], "swe-solve event with a study")
    with h5py.File(out, "r") as f:
        g = f["scenarios/event_short"]
        found = [k for k in g.attrs if "rel_error" in k] + [f"{lv}/{k}" for lv in g if isinstance(g[lv], h5py.Group) for k in g[lv]
                                                            if "rel_error" in k]
    bt.expect(not found, f"a transient scenario: no mesh error attribute or dataset ({found})")

    # outside the studied levels: nothing, and the log says so
    out = os.path.join(tmp, "outside.h5")
    r = bt.run_ok([solve, "--geometry", geo, "--resolution", "250", "--delta-eta", "0.35", "--out", out], "swe-solve outside the study")
    attrs = scenarios(out)["deta_+0.350"]
    bt.expect(not [k for k in attrs if "rel_error" in k] and "outside the 100.0-200.0 m levels" in r.stdout
              and not region_sets(out, "deta_+0.350"),
              "250 m, outside the 100-200 m levels: no attribute or dataset, the log says so")

    # bad studies: refused before meshing, naming the member
    def bad(edit, member, base=None, extra=()):
        s = copy.deepcopy(base or STUDY)
        edit(s)
        with open(study, "w") as fp:
            json.dump(s, fp)
        if os.path.exists(os.path.join(tmp, "bad.h5")):  # left by a case that failed: each case judged on its own
            os.remove(os.path.join(tmp, "bad.h5"))
        r = bt.run([solve, "--geometry", geo, "--resolution", f"{RES:g}", "--delta-eta", "0.35", "--out", os.path.join(tmp, "bad.h5"), *extra])
        problems = bt.refusal(r, member)
        bt.expect(not problems and not os.path.exists(os.path.join(tmp, "bad.h5")), f"a study with a bad {member}: refused {problems}")

    bad(lambda s: s["delta_eta"][1]["quantities"][0].__setitem__("p", "two"), "member delta_eta[1].quantities[0].p is not a finite number")
    bad(lambda s: s["delta_eta"][0]["quantities"][0].__setitem__("p", -1.0), "member delta_eta[0].quantities[0].p = -1")
    bad(lambda s: s["delta_eta"][0]["quantities"][0].pop("C"), "member delta_eta[0].quantities[0].C is missing")
    bad(lambda s: s["delta_eta"][0]["quantities"][0].__setitem__("limit", 0.0), "member delta_eta[0].quantities[0].limit is 0")
    bad(lambda s: s["delta_eta"][0]["quantities"][1].__setitem__("status", "fine"), "member delta_eta[0].quantities[1].status 'fine'")
    bad(lambda s: s["delta_eta"][1]["quantities"].pop(1), "member delta_eta[1].quantities has no quantity named 'peak_speed'")
    bad(lambda s: s["levels"][2].__setitem__("resolution_m", -5), "member levels[2].resolution_m = -5")
    bad(lambda s: s.__setitem__("format_version", 3), "member format_version is 3")
    bad(lambda s: s.__setitem__("format_version", 1), "member delta_eta[0].quantities[1].status 'not-asymptotic' is of format_version 2, not 1")
    bad(lambda s: s["delta_eta"][0]["quantities"][1].pop("rel_error_lower_bound"), "member delta_eta[0].quantities[1].rel_error_lower_bound is missing")
    bad(lambda s: s["delta_eta"][0]["quantities"][1]["rel_error_lower_bound"].pop(), "member delta_eta[0].quantities[1].rel_error_lower_bound has 2 entries")
    bad(lambda s: s["delta_eta"][0]["quantities"][1]["rel_error_lower_bound"].__setitem__(0, -1),
        "member delta_eta[0].quantities[1].rel_error_lower_bound[0] is not a finite number >= 0")
    bad(lambda s: s.pop("delta_eta"), "member delta_eta is missing")

    # bad regional quantities
    R = RSTUDY
    n = len(names)
    k_mean3 = index_of(R, 1, "region_mean_speed[3]")
    k_peak0 = index_of(R, 0, "region_peak_speed[0]")
    k_mean2 = index_of(R, 0, "region_mean_speed[2]")

    def drop_last(s):
        for e in s["delta_eta"]:
            e["quantities"] = [q for q in e["quantities"] if not q["name"].endswith(f"[{n - 1}]")]
    bad(drop_last, f"the study has {n - 1} regions (region_peak_speed[0] to [{n - 2}]) but the geometry {geo} (regions.geojson) has {n}", R)
    bad(lambda s: s["delta_eta"][1]["quantities"].pop(k_mean3), "member delta_eta[1].quantities has no quantity named 'region_mean_speed[3]'", R)
    bad(lambda s: s["delta_eta"][0]["quantities"][k_peak0].__setitem__("C", "small"),
        f"member delta_eta[0].quantities[{k_peak0}].C is not a finite number", R)
    bad(lambda s: s["delta_eta"][0]["quantities"][k_mean2].__setitem__("status", 3),
        f"member delta_eta[0].quantities[{k_mean2}].status is not a string", R)
    bad(lambda s: s["delta_eta"][0]["quantities"][k_mean2].pop("where"), f"member delta_eta[0].quantities[{k_mean2}].where is missing", R)
    bad(lambda s: s["delta_eta"][1]["quantities"][k_mean3].__setitem__("where", "Elsewhere"),
        f"member delta_eta[1].quantities[{k_mean3}].where 'Elsewhere' is not region 3's name", R)

    def rename(s):
        for e in s["delta_eta"]:
            for q in e["quantities"]:
                if q["name"].endswith("[2]"):
                    q["where"] = "Nowhere Bay"
    bad(rename, f"region 2 of the study is 'Nowhere Bay' (member delta_eta[0].quantities[{index_of(R, 0, 'region_peak_speed[2]')}].where) "
        f"but region 2 of the geometry {geo} (regions.geojson) is '{names[2]}'", R)
    bad(lambda s: s["delta_eta"][0]["quantities"][k_mean2].__setitem__("name", "region_mean_speed[two]"),
        f"member delta_eta[0].quantities[{k_mean2}].name 'region_mean_speed[two]' is not region_mean_speed[INDEX]", R)
    bad(lambda s: s["delta_eta"][1]["quantities"].append(dict(s["delta_eta"][1]["quantities"][k_mean3])),
        f"member delta_eta[1].quantities[{len(R['delta_eta'][1]['quantities'])}] repeats 'region_mean_speed[3]' of quantities[{k_mean3}]", R)
    bad(lambda s: s["delta_eta"][1]["quantities"].append(dict(s["delta_eta"][1]["quantities"][k_mean3], name=f"region_mean_speed[{n}]")),
        f"member delta_eta[1].quantities[{len(R['delta_eta'][1]['quantities'])}] is 'region_mean_speed[{n}]' but delta_eta[0] has {n} regions", R)
    bad(lambda s: s["delta_eta"][1]["quantities"].append(dict(R["delta_eta"][1]["quantities"][k_mean3])),
        f"member delta_eta[1].quantities[2] is 'region_mean_speed[3]' but delta_eta[0] has no regional quantities")
    # a mesh file of other regions than the study's: refused naming both
    bad(drop_last, f"the study has {n - 1} regions (region_peak_speed[0] to [{n - 2}]) but the mesh file {os.path.join(tmp, 'none.h5')} has {n}",
        R, extra=("--mesh", os.path.join(tmp, "none.h5")))

    with open(study, "w") as fp:
        fp.write("{\"format\": ")
    r = bt.run([solve, "--geometry", geo, "--resolution", f"{RES:g}", "--out", os.path.join(tmp, "bad.h5")])
    bt.expect(not bt.refusal(r, "is not valid JSON"), f"a truncated study: refused {bt.refusal(r, 'is not valid JSON')}")

bt.finish("swe-solve mesh error")

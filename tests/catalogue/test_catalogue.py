#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The bad-input catalogue of every bogaz tool and example script.

Each case runs in a working directory of its own that holds output files with known content
(the ones the case names, and the tool's defaults). It must exit with a status in 1..127 (an
error, not a signal), name the problem on stderr (a specific substring, and no traceback), leave
every pre-existing output byte-identical and create no file at all (no temporary either), in its
working directory or beside its inputs.

Run: test_catalogue.py SWE_MESH SWE_SOLVE VESSEL_TURN VESSEL_TRACK TRAFFIC_RISK WRITE_SCENARIO DATA_DIR EXAMPLES_DIR
"""
import concurrent.futures
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import bogaz_test as bt  # noqa: E402

swe_mesh, swe_solve, vessel_turn, vessel_track, traffic_risk, write_scenario, data, examples = bt.arguments(8)
py = "/usr/bin/python3"
h5py, np = bt.h5py_numpy()

per_tool = {}


def snapshot(folder, content=True):
    """Name -> sha256 of every file below folder (or its size and modification time)."""
    out = {}
    for root, _, files in os.walk(folder):
        for n in files:
            p = os.path.join(root, n)
            if content:
                with open(p, "rb") as f:
                    out[os.path.relpath(p, folder)] = hashlib.sha256(f.read()).hexdigest()
            else:
                st = os.stat(p)
                out[os.path.relpath(p, folder)] = (st.st_size, st.st_mtime_ns)
    return out


cases = []


def case(tool, name, cmd, message, outputs=()):
    """Queue cmd (a list; the first word a tool or a script), to run in a fresh directory holding `outputs`."""
    per_tool[tool] = per_tool.get(tool, 0) + 1
    cases.append((len(cases) + 1, tool, name, cmd, message, outputs))


def run_case(number, tool, name, cmd, message, outputs):
    """Run one case; returns its report line and its problems. Most of a case's time is the start-up
    of MPI and PETSc, spent waiting: cases run four at a time."""
    work = os.path.join(root, f"case{number:03d}")
    os.makedirs(work)
    for o in outputs:
        with open(os.path.join(work, o), "wb") as f:
            f.write(f"sentinel of {o}: must not change\n".encode())
    before, fixtures_before = snapshot(work), snapshot(fix, content=False)
    t0 = time.time()
    try:
        r = bt.run(cmd, cwd=work, timeout=120)
        problems = []
    except subprocess.TimeoutExpired as e:
        err = (e.stderr or b"").decode(errors="replace") if isinstance(e.stderr, bytes) else (e.stderr or "")
        r = subprocess.CompletedProcess(cmd, None, "", err)
        problems = ["hung (no exit within 120 s)"]
    rc, err = r.returncode, r.stderr
    problems += bt.refusal(r, message)
    after = snapshot(work)
    changed = [o for o in outputs if after.get(o) != before.get(o)]
    new = sorted(set(after) - set(before))
    if changed:
        problems.append(f"changed {changed}")
    if new:
        problems.append(f"created {new}")
    if snapshot(fix, content=False) != fixtures_before:
        problems.append("changed or created files beside the inputs")
    first = next((l for l in err.strip().splitlines() if not l.startswith(("HDF5-DIAG", "  #"))), "")
    shutil.rmtree(work)
    line = f"{tool}: {name}: exit {rc} in {time.time() - t0:.1f} s; {first[:200]}"
    return line, ("; ".join(problems) + f"; stderr: {err.strip()[:300]!r}") if problems else None


def write(name, text, mode="w"):
    p = os.path.join(fix, name)
    with open(p, mode) as f:
        f.write(text)
    return p


def h5_copy(src, name, edit):
    p = os.path.join(fix, name)
    shutil.copy(src, p)
    with h5py.File(p, "r+") as f:
        edit(f)
    return p


def replace_dataset(f, path, value):
    """Replace a dataset by value, keeping its attributes (so that only its shape or values are wrong)."""
    attrs = dict(f[path].attrs)
    del f[path]
    f[path] = value
    for k, v in attrs.items():
        f[path].attrs[k] = v


def set_item(f, path, index, value):
    a = f[path][...]
    a[index] = value
    f[path][...] = a


def truncated(src, name):
    with open(src, "rb") as f:
        blob = f.read()
    return write(name, blob[: len(blob) // 3], "wb")


with tempfile.TemporaryDirectory() as tmp:
    fix = os.path.join(tmp, "fixtures")
    root = os.path.join(tmp, "cases")
    os.makedirs(fix)
    os.makedirs(root)
    # small inputs: a 150 m mesh, the analytic scenario file (+0.350, +0.100 m), one risk summary
    mesh = os.path.join(fix, "mesh.h5")
    scen = os.path.join(fix, "scen.h5")
    bt.run_ok([swe_mesh, "--resolution", "150", "--out", mesh], "150 m mesh")
    bt.run_ok([write_scenario, scen], "analytic scenario")
    bt.run_ok([traffic_risk, "--scenario", scen, "--bins", "1,1,1,1", "--out", os.path.join(fix, "risk.h5")], "risk summary")
    risk_json, risk_geojson = os.path.join(fix, "risk.json"), os.path.join(fix, "risk.geojson")
    with open(os.path.join(data, "bosphorus", "traffic.json")) as f:
        traffic_text = f.read()

    # damaged and mismatched inputs
    empty_file = write("empty.h5", "")
    text_h5 = write("text.h5", "this is not HDF5\n")
    mesh_trunc = truncated(mesh, "mesh-trunc.h5")
    scen_trunc = truncated(scen, "scen-trunc.h5")
    mesh_nan = h5_copy(mesh, "mesh-nan.h5", lambda f: set_item(f, "mesh/nodes", (7, 1), np.nan))
    mesh_inf_depth = h5_copy(mesh, "mesh-infdepth.h5", lambda f: set_item(f, "mesh/depth", 3, np.inf))
    mesh_shape = h5_copy(mesh, "mesh-shape.h5", lambda f: replace_dataset(f, "mesh/nodes", np.zeros((5, 3))))
    mesh_nodepth = h5_copy(mesh, "mesh-nodepth.h5", lambda f: f["mesh"].__delitem__("depth"))
    mesh_notags = h5_copy(mesh, "mesh-notags.h5", lambda f: f["mesh"].__delitem__("boundary_tags"))
    mesh_version = h5_copy(mesh, "mesh-version.h5", lambda f: f["mesh"].attrs.__setitem__("format_version", 99))
    # the same mesh 100 km east: a valid mesh, but not of the strait the geometry describes
    mesh_far = h5_copy(mesh, "mesh-far.h5", lambda f: f["mesh/nodes"].__setitem__(slice(None), f["mesh/nodes"][...] + [100000.0, 0.0]))
    scen_far = h5_copy(scen, "scen-far.h5", lambda f: f["mesh/nodes"].__setitem__(slice(None), f["mesh/nodes"][...] + [100000.0, 0.0]))
    scen_nou = h5_copy(scen, "scen-nou.h5", lambda f: f["scenarios/deta_+0.350"].__delitem__("u"))
    scen_ushape = h5_copy(scen, "scen-ushape.h5", lambda f: replace_dataset(f, "scenarios/deta_+0.350/u", np.zeros(3)))
    scen_unan = h5_copy(scen, "scen-unan.h5", lambda f: set_item(f, "scenarios/deta_+0.350/u", 3, np.nan))
    scen_vinf = h5_copy(scen, "scen-vinf.h5", lambda f: set_item(f, "scenarios/deta_+0.350/v", 11, -np.inf))
    traffic_trunc = write("traffic-trunc.json", traffic_text[: len(traffic_text) // 2])
    traffic_empty = write("traffic-empty.json", "")
    traffic_nan = write("traffic-nan.json", traffic_text.replace('"transits_per_year": 50000', '"transits_per_year": NaN'))
    traffic_inf = write("traffic-inf.json", traffic_text.replace('"transits_per_year": 50000', '"transits_per_year": 1e999'))
    traffic_str = write("traffic-str.json", traffic_text.replace('"transits_per_year": 50000', '"transits_per_year": "many"'))
    traffic_list = write("traffic-list.json", "[1, 2, 3]\n")
    good_event = "name ev\ntime_step_s 300\noutput_every_s 1800\n0 0.35\n3600 0.10\n"
    ev_nan = write("ev-nan.txt", "name ev\n0 0.35\n3600 nan\n")
    ev_inf = write("ev-inf.txt", "name ev\n0 0.35\n1e999 0.1\n")
    ev_order = write("ev-order.txt", "name ev\n0 0.35\n3600 0.1\n1800 0.2\n")
    ev_empty = write("ev-empty.txt", "")
    ev_one = write("ev-one.txt", "name ev\n0 0.35\n")
    ev_key = write("ev-key.txt", "name ev\nspeed_of_light 3e8\n0 0.35\n3600 0.1\n")
    ev_cols = write("ev-cols.txt", "name ev\n0 0.35 5\n3600 0.1 5\n")
    ev_name = write("ev-name.txt", "name a/b\n0 0.35\n3600 0.1\n")
    ev_long = write("ev-long.txt", "name ev\n0 0.35" + " " * 1100 + "\n3600 0.1\n")
    ev_steps = write("ev-steps.txt", "name ev\ntime_step_s 0.001\n0 0.35\n10000 0.1\n")
    ev_wind = write("ev-wind.txt", "name ev\n0 0.35 80 180\n3600 0.1 5 180\n")
    # 9e5 output levels of the 150 m mesh, each about 120 kB: far more memory than any machine has
    ev_levels = write("ev-levels.txt", "name ev\ntime_step_s 0.001\noutput_every_s 0.001\n0 0.35\n900 0.1\n")
    geo_empty = os.path.join(fix, "geo-empty")
    shutil.copytree(os.path.join(data, "bosphorus"), geo_empty)
    with open(os.path.join(geo_empty, "water.geojson"), "w"):
        pass
    risk_list = write("not-summary.json", json.dumps({"format": "something"}))
    risk_trunc = write("risk-trunc.json", open(risk_json).read()[:200])
    geojson_bad = write("not.geojson", "{\"type\": \"FeatureCollection\", \"features\": [")

    H5 = ["out.h5", "out.xdmf"]  # swe-mesh and swe-solve write an XDMF beside the HDF5 file
    RISK = ["out.h5", "out.json", "out.csv", "out.geojson"]
    M = [swe_mesh]
    S = [swe_solve, "--resolution", "150"]
    T = [traffic_risk, "--scenario", scen, "--bins", "1,1,1,1", "--out", "out.h5"]
    K = [vessel_track, "--scenario", scen, "--delta-eta", "0.35", "--loa", "100", "--csv", "track.csv", "--geojson", "track.geojson"]
    KO = ["track.csv", "track.geojson"]
    U = [vessel_turn, "--track", "track.csv"]

    # ---- swe-mesh
    case("swe-mesh", "non-numeric resolution", M + ["--resolution", "abc", "--out", "out.h5"], "'abc' is not a number", H5)
    case("swe-mesh", "NaN resolution", M + ["--resolution", "nan", "--out", "out.h5"], "not a finite number", H5)
    case("swe-mesh", "infinite max size", M + ["--max-size=inf", "--out", "out.h5"], "not a finite number", H5)
    case("swe-mesh", "resolution below the range", M + ["--resolution", "0.5", "--out", "out.h5"], "outside the allowed range", H5)
    case("swe-mesh", "fractional Lloyd count", M + ["--lloyd", "2.5", "--out", "out.h5"], "not an integer", H5)
    case("swe-mesh", "absurd resolution (memory)", M + ["--resolution", "1", "--max-nodes", "100000000", "--out", "out.h5"], "GiB are available", H5)
    case("swe-mesh", "unknown option", M + ["--frobnicate", "--out", "out.h5"], "unknown option --frobnicate", H5)
    case("swe-mesh", "empty water polygon file", M + ["--geometry", geo_empty, "--out", "out.h5"], "empty", H5)
    case("swe-mesh", "missing geometry folder", M + ["--geometry", os.path.join(fix, "nowhere"), "--out", "out.h5"], "does not exist", H5)
    case("swe-mesh", "check: empty file", M + ["--check", empty_file], "not a readable HDF5", ["bosphorus-mesh.h5"])
    case("swe-mesh", "check: truncated mesh", M + ["--check", mesh_trunc], "truncated", ["bosphorus-mesh.h5"])
    case("swe-mesh", "check: NaN node coordinate", M + ["--check", mesh_nan], "non-finite coordinate", ["bosphorus-mesh.h5"])
    case("swe-mesh", "check: infinite depth", M + ["--check", mesh_inf_depth], "depth", ["bosphorus-mesh.h5"])
    case("swe-mesh", "check: nodes n x 3", M + ["--check", mesh_shape], "nodes must be n x 2", ["bosphorus-mesh.h5"])
    case("swe-mesh", "check: missing boundary_tags", M + ["--check", mesh_notags], "boundary_tags", ["bosphorus-mesh.h5"])
    case("swe-mesh", "check: format version 99", M + ["--check", mesh_version], "version 99", ["bosphorus-mesh.h5"])

    # ---- swe-solve
    case("swe-solve", "non-numeric delta eta in a list", S + ["--delta-eta", "0,abc", "--out", "out.h5"], "'abc' is not a number", H5)
    case("swe-solve", "infinite delta eta", S + ["--delta-eta", "inf", "--out", "out.h5"], "not a finite number", H5)
    case("swe-solve", "basin's upper water denser than the lower layer", S + ["--column", "two-layer", "-swe_rho_basin_south", "1030", "--out", "out.h5"],
         "open-south basin's upper water (-swe_rho_basin_south), 1030. kg/m^3, must lie between the layers' densities", H5)
    case("swe-solve", "basin's upper water lighter than the upper layer", S + ["--column", "two-layer", "-swe_rho_basin_north", "1000", "--out", "out.h5"],
         "open-north basin's upper water (-swe_rho_basin_north), 1000. kg/m^3, must lie between", H5)
    case("swe-solve", "warm first pseudo-time step not positive", S + ["--column", "two-layer", "-swe_ptc_dt0_warm", "0", "--out", "out.h5"],
         "-swe_ptc_dt0_warm 0. is not a positive time step", H5)
    case("swe-solve", "first stage's thickness negative", S + ["--column", "two-layer", "-swe_ptc_h_start", "-1", "--out", "out.h5"],
         "-swe_ptc_h_start -1. is not a non-negative thickness", H5)
    case("swe-solve", "stage tolerance not below 1", S + ["--column", "two-layer", "-swe_ptc_stage_rtol", "1", "--out", "out.h5"],
         "-swe_ptc_stage_rtol 1. is not in (0, 1)", H5)
    case("swe-solve", "lower-layer density sweep with one layer", S + ["--rho-lower", "1027,1028", "--out", "out.h5"],
         "--rho-lower is a density of the two-layer column", H5)
    case("swe-solve", "non-numeric lower-layer density", S + ["--column", "two-layer", "--rho-lower", "1027,heavy", "--out", "out.h5"],
         "'heavy' is not a number", H5)
    case("swe-solve", "delta eta beyond 2 m", S + ["--delta-eta", "2.5", "--out", "out.h5"], "outside the allowed range", H5)
    case("swe-solve", "empty delta eta list entry", S + ["--delta-eta", "0.1,,0.2", "--out", "out.h5"], "empty list entry", H5)
    case("swe-solve", "NaN friction coefficient", S + ["--friction", "manning:nan", "--out", "out.h5"], "not a finite number", H5)
    case("swe-solve", "unknown friction law", S + ["--friction", "sand", "--out", "out.h5"], "'sand'", H5)
    case("swe-solve", "wind without direction", S + ["--wind", "12", "--out", "out.h5"], "SPEED@FROM_DEG", H5)
    case("swe-solve", "unknown option", S + ["--frobnicate", "--out", "out.h5"], "unknown or incomplete option", H5)
    case("swe-solve", "absurd resolution (memory)", [swe_solve, "--resolution", "5", "--out", "out.h5"], "GiB are available", H5)
    case("swe-solve", "missing mesh file", S + ["--mesh", os.path.join(fix, "none.h5"), "--out", "out.h5"], "none.h5 does not exist", H5)
    case("swe-solve", "truncated mesh file", S + ["--mesh", mesh_trunc, "--out", "out.h5"], "truncated", H5)
    case("swe-solve", "mesh without depth", S + ["--mesh", mesh_nodepth, "--out", "out.h5"], "has no /mesh/depth", H5)
    case("swe-solve", "mesh of another place than the geometry", S + ["--mesh", mesh_far, "--delta-eta", "0.1", "--out", "out.h5"], "does not separate the open ends", H5)
    case("swe-solve", "missing event file", S + ["--event", os.path.join(fix, "none.txt"), "--out", "out.h5"], "cannot open event file", H5)
    case("swe-solve", "empty event file", S + ["--event", ev_empty, "--out", "out.h5"], "at least 2 rows (has 0)", H5)
    case("swe-solve", "event with one row", S + ["--event", ev_one, "--out", "out.h5"], "at least 2 rows (has 1)", H5)
    case("swe-solve", "NaN in an event row", S + ["--event", ev_nan, "--out", "out.h5"], "ev-nan.txt:3: 'nan' is not a finite number", H5)
    case("swe-solve", "infinite event time", S + ["--event", ev_inf, "--out", "out.h5"], "ev-inf.txt:3: '1e999' is not a finite number", H5)
    case("swe-solve", "event times out of order", S + ["--event", ev_order, "--out", "out.h5"], "ev-order.txt:4: times must increase", H5)
    case("swe-solve", "unknown event key", S + ["--event", ev_key, "--out", "out.h5"], "unknown key 'speed_of_light'", H5)
    case("swe-solve", "event row of three values", S + ["--event", ev_cols, "--out", "out.h5"], "got 3 values", H5)
    case("swe-solve", "event name with a slash", S + ["--event", ev_name, "--out", "out.h5"], "event name 'a/b'", H5)
    case("swe-solve", "event line too long", S + ["--event", ev_long, "--out", "out.h5"], "ev-long.txt:2: line longer than", H5)
    case("swe-solve", "event of 1e7 time steps", S + ["--event", ev_steps, "--out", "out.h5"], "more than 1000000", H5)
    case("swe-solve", "event wind beyond 60 m/s", S + ["--event", ev_wind, "--out", "out.h5"], "wind speed 80 m/s is outside", H5)
    case("swe-solve", "event output levels beyond memory", S + ["--event", ev_levels, "--out", "out.h5"], "GiB are available", H5)

    # ---- vessel-turn
    case("vessel-turn", "non-numeric speed", U + ["--speed", "abc"], "'abc' is not a number", ["track.csv"])
    case("vessel-turn", "rudder beyond 90 deg", U + ["--rudder", "100"], "outside the allowed range", ["track.csv"])
    case("vessel-turn", "NaN beam", U + ["--length", "100", "--beam", "nan"], "--beam", ["track.csv"])
    case("vessel-turn", "LOA below the regressions", U + ["--loa", "45"], "LOA 45", ["track.csv"])
    case("vessel-turn", "unknown ship", U + ["--ship", "frigate"], "frigate", ["track.csv"])
    case("vessel-turn", "zig-zag of 15 deg", U + ["--zigzag", "15"], "--zigzag must be 10 or 20", ["track.csv"])

    # ---- vessel-track
    case("vessel-track", "no scenario file given", [vessel_track, "--delta-eta", "0.35", "--csv", "track.csv"], "--scenario FILE is required", KO)
    case("vessel-track", "delta eta not in the scenario file", K[:3] + ["--delta-eta", "0.2", "--loa", "100", "--csv", "track.csv", "--geojson", "track.geojson"], "0.200", KO)
    case("vessel-track", "scenario chosen by delta eta and by name", K[:3] + ["--delta-eta", "0.35", "--scenario-name", "deta_+0.350", "--csv", "track.csv"],
         "both choose the scenario", KO)
    case("vessel-track", "empty scenario file", [vessel_track, "--scenario", empty_file, "--delta-eta", "0.35", "--csv", "track.csv"], "cannot open scenario file", KO)
    case("vessel-track", "truncated scenario file", [vessel_track, "--scenario", scen_trunc, "--delta-eta", "0.35", "--csv", "track.csv"], "scen-trunc.h5", KO)
    case("vessel-track", "mesh file given as scenario", [vessel_track, "--scenario", mesh, "--delta-eta", "0.35", "--csv", "track.csv"], "not 'bogaz-scenario'", KO)
    case("vessel-track", "scenario of another place than the geometry", [vessel_track, "--scenario", scen_far, "--delta-eta", "0.35", "--csv", "track.csv"], "outside the water", KO)
    case("vessel-track", "direction east", K + ["--direction", "east"], "north or south", KO)
    case("vessel-track", "LOA 30 m", K[:5] + ["--loa", "30", "--csv", "track.csv"], "LOA 30", KO)
    case("vessel-track", "NaN current in the scenario", [vessel_track, "--scenario", scen_unan, "--delta-eta", "0.35", "--csv", "track.csv"], "non-finite value", KO)
    case("vessel-track", "negative re-plan acceptance", K + ["--autopilot", "study", "-ap_replan_accept", "-1"], "-ap_replan_accept", KO)
    case("vessel-track", "NaN longest re-plan interval", K + ["--autopilot", "study", "-ap_replan_max", "nan"], "-ap_replan_max", KO)

    # ---- traffic-risk
    case("traffic-risk", "three bins", [traffic_risk, "--scenario", scen, "--bins", "1,2,3", "--out", "out.h5"], "four numbers", RISK)
    case("traffic-risk", "zero bins", [traffic_risk, "--scenario", scen, "--bins", "0,1,1,1", "--out", "out.h5"], "outside the allowed range", RISK)
    case("traffic-risk", "fractional bins", [traffic_risk, "--scenario", scen, "--bins", "1.5,1,1,1", "--out", "out.h5"], "not a whole number", RISK)
    case("traffic-risk", "non-numeric samples", T + ["--method", "lhs", "--samples", "many"], "not an integer", RISK)
    case("traffic-risk", "unknown method", T + ["--method", "quantum"], "unknown method 'quantum'", RISK)
    case("traffic-risk", "unknown scenario name", [traffic_risk, "--scenario", scen, "--scenario-name", "nope", "--bins", "1,1,1,1", "--out", "out.h5"], "no scenario named 'nope'", RISK)
    case("traffic-risk", "delta eta not in the scenario file", T + ["--delta-eta", "0.2"], "0.200", RISK)
    case("traffic-risk", "empty scenario file", [traffic_risk, "--scenario", empty_file, "--out", "out.h5"], "cannot open scenario file", RISK)
    case("traffic-risk", "mesh file given as scenario", [traffic_risk, "--scenario", mesh, "--out", "out.h5"], "not 'bogaz-scenario'", RISK)
    case("traffic-risk", "scenario of another place than the geometry", [traffic_risk, "--scenario", scen_far, "--bins", "1,1,1,1", "--out", "out.h5"], "does not cross the water", RISK)
    case("traffic-risk", "scenario without u", [traffic_risk, "--scenario", scen_nou, "--out", "out.h5"], "has no dataset 'u'", RISK)
    case("traffic-risk", "scenario u of 3 values", [traffic_risk, "--scenario", scen_ushape, "--out", "out.h5"], "'u'", RISK)
    case("traffic-risk", "infinite v in the scenario", [traffic_risk, "--scenario", scen_vinf, "--out", "out.h5"], "field 'v' has a non-finite value", RISK)
    case("traffic-risk", "truncated traffic file", T + ["--traffic", traffic_trunc], "not valid JSON", RISK)
    case("traffic-risk", "empty traffic file", T + ["--traffic", traffic_empty], "is empty", RISK)
    case("traffic-risk", "NaN in the traffic file", T + ["--traffic", traffic_nan], "not valid JSON", RISK)
    case("traffic-risk", "infinite Q in the traffic file", T + ["--traffic", traffic_inf], "transits_per_year must be a finite number", RISK)
    case("traffic-risk", "Q as a string", T + ["--traffic", traffic_str], "transits_per_year", RISK)
    case("traffic-risk", "traffic file of the wrong shape", T + ["--traffic", traffic_list], "traffic", RISK)
    case("traffic-risk", "output not .h5", [traffic_risk, "--scenario", scen, "--out", "out.txt"], "must end in .h5", RISK + ["out.txt"])
    case("traffic-risk", "absurd density cells (memory)", T + ["-risk_cell", "1e-6"], "GiB are available", RISK)

    # ---- example scripts
    P = lambda s: [py, os.path.join(examples, s)]  # noqa: E731
    case("examples", "plot_currents: missing file", P("plot_currents.py") + [os.path.join(fix, "none.h5"), "--out", "out.png"], "does not exist", ["out.png"])
    case("examples", "plot_currents: empty file", P("plot_currents.py") + [empty_file, "--out", "out.png"], "not a readable HDF5 file", ["out.png"])
    case("examples", "plot_currents: mesh file, not a scenario", P("plot_currents.py") + [mesh, "--out", "out.png"], "not a bogaz scenario file", ["out.png"])
    case("examples", "plot_currents: delta eta not in the file", P("plot_currents.py") + [scen, "--delta-eta", "0.5", "--out", "out.png"], "no scenario with delta_eta = +0.500", ["out.png"])
    case("examples", "plot_currents: NaN current", P("plot_currents.py") + [scen_unan, "--delta-eta", "0.35", "--out", "out.png"], "non-finite values", ["out.png"])
    case("examples", "plot_currents: u of 3 values", P("plot_currents.py") + [scen_ushape, "--delta-eta", "0.35", "--out", "out.png"], "not one value per node", ["out.png"])
    case("examples", "two_layer_sections: single-layer scenario", P("two_layer_sections.py") + [scen, "--delta-eta", "0.35", "--out", "t.md"], "is single-layer", ["t.md"])
    case("examples", "two_layer_sections: delta eta not in the file", P("two_layer_sections.py") + [scen, "--delta-eta", "0.5", "--out", "t.md"], "no scenario with delta_eta = +0.500", ["t.md"])
    case("examples", "plot_mesh: nodes n x 3", P("plot_mesh.py") + [mesh_shape, "--out", "out.png"], "nodes must be n x 2", ["out.png"])
    case("examples", "plot_mesh: text file", P("plot_mesh.py") + [text_h5, "--out", "out.png"], "text.h5", ["out.png"])
    case("examples", "plot_risk_map: truncated GeoJSON", P("plot_risk_map.py") + [geojson_bad, "--out", "out.png"], "not a GeoJSON FeatureCollection", ["out.png"])
    case("examples", "compare_risk: one summary", P("compare_risk.py") + [risk_json, "--out", "cmp"], "two or more", ["cmp.md", "cmp.csv", "cmp.png"])
    case("examples", "compare_risk: not a summary", P("compare_risk.py") + [risk_list, risk_json, "--out", "cmp"], "not a traffic-risk summary", ["cmp.md", "cmp.csv", "cmp.png"])
    case("examples", "demo_report: missing folder", P("demo_report.py") + [os.path.join(fix, "no-such-folder")], "is not a folder", [])
    case("examples", "demo_report: folder without the sweep", P("demo_report.py") + ["."], "does not exist: run the sweep first", ["REPORT.md"])
    case("examples", "orkoz_event: steady file, no event", P("orkoz_event.py") + [scen, risk_json, "--mean", risk_json, "--out", "ev"], "0 transient scenarios", ["ev.md", "ev.csv", "ev_risk.png"])
    case("examples", "compare_risk: truncated summary", P("compare_risk.py") + [risk_trunc, risk_json, "--out", "cmp"], "not a readable JSON summary", ["cmp.md", "cmp.csv", "cmp.png"])

    with concurrent.futures.ThreadPoolExecutor(max_workers=4) as pool:
        for line, problem in pool.map(lambda c: run_case(*c), cases):
            bt.expect(problem is None, line + (f": {problem}" if problem else ""))

bt.finish("catalogue", "cases behave (" + ", ".join(f"{k} {v}" for k, v in per_tool.items()) + ")")

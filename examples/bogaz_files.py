# SPDX-License-Identifier: GPL-3.0-or-later
"""Readers of bogaz's files for the example scripts: scenario files, risk summaries, geometry."""
import json
import os
import sys


def fail(tool, msg):
    print(f"{tool}: error: {msg}", file=sys.stderr)
    sys.exit(2)


def modules(tool):
    """numpy, h5py and matplotlib from Debian's python3 (python3-numpy, -h5py, -matplotlib)."""
    try:
        import numpy
        import h5py
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot
        return numpy, h5py, matplotlib.pyplot
    except ImportError as e:
        fail(tool, f"{e}: run with Debian's /usr/bin/python3 (python3-numpy, python3-h5py, python3-matplotlib)")


def text(v):
    return v.decode("utf-8", "replace") if isinstance(v, bytes) else str(v)


def read_scenario(tool, path, delta_eta=None, name=None):
    """Mesh arrays and one steady scenario (by delta eta in m, or by group name)."""
    np, h5py, _ = modules(tool)
    if not os.path.exists(path):
        fail(tool, f"{path} does not exist")
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        fail(tool, f"{path} is not a readable HDF5 file ({e})")
    with f:
        if text(f.attrs.get("bogaz_format", "")) != "bogaz-scenario":
            fail(tool, f"{path} is not a bogaz scenario file (bogaz_format attribute)")
        m = f["mesh"]
        mesh = {k: m[k][...] for k in ("nodes", "triangles", "boundary_edges", "boundary_tags")}
        if "triangle_region" in m:
            mesh["triangle_region"] = m["triangle_region"][...]
            mesh["region_names"] = [text(s) for s in m["triangle_region"].attrs["region_names"]]
        groups = f["scenarios"]
        if name is None:
            found = [g for g in groups if abs(float(groups[g].attrs["delta_eta_m"]) - delta_eta) < 1e-6]
            if not found:
                avail = ", ".join(f"{float(groups[g].attrs['delta_eta_m']):+.3f}" for g in groups)
                fail(tool, f"{path} has no scenario with delta_eta = {delta_eta:+.3f} m (available: {avail})")
            name = found[0]
        elif name not in groups:
            fail(tool, f"{path} has no scenario '{name}'")
        g = groups[name]
        sc = {k: g[k][...] for k in g if isinstance(g[k], h5py.Dataset)}
        sc["attrs"] = {k: g.attrs[k] for k in g.attrs}
        sc["name"] = name
    n = len(mesh["nodes"])
    for k in ("u", "v"):
        if k not in sc or sc[k].shape != (n,):
            fail(tool, f"scenario {name}: dataset {k} is missing or not one value per node")
        if not np.all(np.isfinite(sc[k])):
            fail(tool, f"scenario {name}: dataset {k} has non-finite values")
    return mesh, sc


def scenario_list(tool, path):
    _, h5py, _ = modules(tool)
    with h5py.File(path, "r") as f:
        return sorted((float(f["scenarios"][g].attrs["delta_eta_m"]), g) for g in f["scenarios"])


def read_summary(tool, path):
    """A traffic-risk JSON summary (risk.json)."""
    if not os.path.exists(path):
        fail(tool, f"{path} does not exist")
    try:
        with open(path) as f:
            s = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        fail(tool, f"{path} is not a readable JSON summary ({e})")
    if s.get("format") != "bogaz-risk-summary" or not isinstance(s.get("regions"), list):
        fail(tool, f"{path} is not a traffic-risk summary (format bogaz-risk-summary with regions)")
    return s


def save(fig, out):
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=150)
    os.replace(tmp, out)

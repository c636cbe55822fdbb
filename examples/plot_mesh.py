#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Draw a bogaz mesh file (or the mesh of a scenario file): triangles, depth, boundary tags."""
import argparse
import os
import sys


def fail(msg):
    print(f"plot_mesh: error: {msg}", file=sys.stderr)
    sys.exit(2)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("mesh", help="mesh or scenario file (HDF5 with a /mesh group)")
    ap.add_argument("--out", default=None, help="PNG to write (default: MESH with .png)")
    ap.add_argument("--zoom", default=None,
                    help="x0,x1,y0,y1 in km of the projected grid for an inset of the mesh lines")
    ap.add_argument("--dpi", type=int, default=150, help="resolution of the PNG (default 150)")
    args = ap.parse_args()
    try:
        import h5py
        import numpy as np
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.collections import LineCollection
    except ImportError as e:
        fail(f"{e}: run with Debian's /usr/bin/python3 (packages python3-h5py, python3-numpy, python3-matplotlib)")
    if not os.path.exists(args.mesh):
        fail(f"{args.mesh} does not exist")
    try:
        with h5py.File(args.mesh, "r") as f:
            if "mesh" not in f:
                fail(f"{args.mesh} has no /mesh group")
            g = f["mesh"]
            xy = g["nodes"][...]
            tri = g["triangles"][...]
            be = g["boundary_edges"][...]
            bt = g["boundary_tags"][...]
            depth = g["depth"][...] if "depth" in g else None
            crs = g.attrs.get("crs", "")
            if isinstance(crs, bytes):
                crs = crs.decode("utf-8", "replace")
    except OSError as e:
        fail(f"cannot read {args.mesh}: {e}")
    if xy.ndim != 2 or xy.shape[1] != 2 or tri.ndim != 2 or tri.shape[1] != 3:
        fail("nodes must be n x 2 and triangles n x 3")
    if tri.size and (tri.min() < 0 or tri.max() >= len(xy)):
        fail("triangle indices out of range")
    out = args.out or os.path.splitext(args.mesh)[0] + ".png"
    km = xy / 1000.0
    fig, axes = plt.subplots(1, 2, figsize=(13, 9), gridspec_kw={"width_ratios": [1, 1]})
    ax = axes[0]
    if depth is not None:
        tpc = ax.tripcolor(km[:, 0], km[:, 1], tri, depth, shading="gouraud", cmap="viridis_r")
        fig.colorbar(tpc, ax=ax, shrink=0.7, label="depth (m, analytic model)")
    colours = {1: ("0.2", "wall"), 2: ("tab:blue", "open north (Black Sea)"), 3: ("tab:red", "open south (Marmara)")}
    for tag, (c, label) in colours.items():
        seg = km[be[bt == tag]]
        if len(seg):
            ax.add_collection(LineCollection(seg, colors=c, linewidths=1.5 if tag > 1 else 0.6, label=label))
    ax.set_aspect("equal")
    ax.set_xlabel(f"easting (km, {crs})")
    ax.set_ylabel("northing (km)")
    ax.set_title(f"{len(tri)} triangles, {len(xy)} nodes")
    ax.legend(loc="lower right", fontsize=8)
    ax.autoscale()
    ax = axes[1]
    if args.zoom:
        try:
            x0, x1, y0, y1 = (float(v) for v in args.zoom.split(","))
        except ValueError:
            fail("--zoom needs x0,x1,y0,y1 in km")
    else:
        # the narrowest part: the node farthest from the mesh's centroid is no guide, so take the
        # window around the smallest triangles' centroid
        c = km[tri].mean(axis=1)
        a = 0.5 * np.abs(np.cross(km[tri[:, 1]] - km[tri[:, 0]], km[tri[:, 2]] - km[tri[:, 0]]))
        k = np.argsort(a)[: max(1, len(a) // 50)]
        cx, cy = np.median(c[k, 0]), np.median(c[k, 1])
        x0, x1, y0, y1 = cx - 1.0, cx + 1.0, cy - 1.0, cy + 1.0
    ax.triplot(km[:, 0], km[:, 1], tri, lw=0.3, color="0.3")
    for tag, (c, label) in colours.items():
        seg = km[be[bt == tag]]
        if len(seg):
            ax.add_collection(LineCollection(seg, colors=c, linewidths=1.5))
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("easting (km)")
    ax.set_title("mesh lines, zoom on the finest part")
    fig.suptitle(os.path.basename(args.mesh))
    fig.tight_layout()
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=args.dpi)
    os.replace(tmp, out)
    print(f"plot_mesh: wrote {out}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Current map of a scenario: speed colours over the coastline, direction arrows, north-going (orkoz) areas outlined."""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bogaz_files as bf  # noqa: E402

TOOL = "plot_currents"


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("scenario", help="scenario file of swe-solve")
    ap.add_argument("--delta-eta", type=float, default=0.35, help="the scenario's delta eta, m (default 0.35)")
    ap.add_argument("--out", default=None, help="PNG to write (default currents_<delta eta>.png)")
    ap.add_argument("--vmax", type=float, default=None, help="top of the speed colour scale, m/s (default: the peak)")
    args = ap.parse_args()
    np, _, plt = bf.modules(TOOL)
    mesh, sc = bf.read_scenario(TOOL, args.scenario, args.delta_eta)
    out = args.out or f"currents_{args.delta_eta:+.2f}.png"
    xy = mesh["nodes"] / 1000.0
    tri = mesh["triangles"]
    u, v = sc["u"], sc["v"]
    speed = np.hypot(u, v)
    fig, ax = plt.subplots(figsize=(8, 11))
    tpc = ax.tripcolor(xy[:, 0], xy[:, 1], tri, speed, shading="gouraud", cmap="viridis", vmin=0,
                       vmax=args.vmax or max(float(speed.max()), 1e-3))
    fig.colorbar(tpc, ax=ax, shrink=0.6, label="surface current speed (m/s)")
    wall = mesh["boundary_edges"][mesh["boundary_tags"] == 1]
    from matplotlib.collections import LineCollection
    ax.add_collection(LineCollection(xy[wall], colors="k", linewidths=0.7))
    if "north_going" in sc and sc["north_going"].any():
        ax.tricontour(xy[:, 0], xy[:, 1], tri, sc["north_going"], levels=[0.5], colors="red", linewidths=1.0)
        ax.plot([], [], color="red", label="north-going current (orkoz)")
    # arrows on a regular grid of nodes: every k-th node sorted by position, thinned by distance
    rng = np.random.default_rng(1)
    pick = rng.choice(len(xy), size=min(600, len(xy)), replace=False)
    keep = speed[pick] > 0.02 * max(float(speed.max()), 1e-9)
    p = pick[keep]
    ax.quiver(xy[p, 0], xy[p, 1], u[p] / (speed[p] + 1e-12), v[p] / (speed[p] + 1e-12), color="white",
              scale=60, width=0.002, headwidth=4, alpha=0.8)
    a = sc["attrs"]
    flux = sc.get("station_flux_m3s")
    ax.set_title(f"delta eta {args.delta_eta:+.2f} m: peak {speed.max():.2f} m/s"
                 + (f", flux {np.median(flux):,.0f} m³/s (positive southward)" if flux is not None else "")
                 + f"\nwind {float(a.get('wind_speed_ms', 0)):.0f} m/s from {float(a.get('wind_from_deg', 0)):.0f}°")
    ax.set_aspect("equal")
    ax.set_xlabel(f"easting (km, {bf.text(mesh.get('crs', 'UTM 35N'))})")
    ax.set_ylabel("northing (km)")
    if "north_going" in sc and sc["north_going"].any():
        ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    bf.save(fig, out)
    print(f"{TOOL}: wrote {out}")


if __name__ == "__main__":
    main()

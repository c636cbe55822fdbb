#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Risk map: the regions of the strait coloured by expected accidents per year, over the coastline."""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bogaz_files as bf  # noqa: E402

TOOL = "plot_risk_map"


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("geojson", help="risk regions written by traffic-risk (risk.geojson)")
    ap.add_argument("--figure", choices=["accidents", "grounding", "collision"], default="accidents",
                    help="what colours the regions (default accidents: all types per year)")
    ap.add_argument("--out", default=None, help="PNG to write (default: GEOJSON with .png)")
    args = ap.parse_args()
    np, _, plt = bf.modules(TOOL)
    if not os.path.exists(args.geojson):
        bf.fail(TOOL, f"{args.geojson} does not exist")
    try:
        with open(args.geojson) as f:
            gj = json.load(f)
        feats = gj["features"]
    except (OSError, ValueError, KeyError) as e:
        bf.fail(TOOL, f"{args.geojson} is not a GeoJSON FeatureCollection ({e})")
    from matplotlib.collections import PolyCollection
    polys, vals, labels = [], [], []
    for ft in feats:
        p = ft["properties"]
        if args.figure == "accidents":
            # every category traffic-risk writes, as CATEGORY_per_year
            v = sum(float(x or 0) for k, x in p.items() if k.endswith("_per_year"))
        else:
            v = float(p.get(args.figure) or 0)
        polys.append(np.array(ft["geometry"]["coordinates"][0]))
        vals.append(v)
        labels.append((p["index"], p["name"]))
    vals = np.array(vals)
    fig, ax = plt.subplots(figsize=(8, 11))
    pc = PolyCollection(polys, array=vals, cmap="Reds", edgecolors="k", linewidths=0.5)
    ax.add_collection(pc)
    unit = {"accidents": "expected accidents per year", "grounding": "ramming/grounding Λ (ships/yr)", "collision": "collision ξ (1/yr²)"}[args.figure]
    fig.colorbar(pc, ax=ax, shrink=0.6, label=unit)
    for poly, (i, name), v in zip(polys, labels, vals):
        c = poly.mean(axis=0)
        ax.text(c[0] + 0.01, c[1], f"{i} {name.split(' (')[0]}\n{v:.3g}", fontsize=6.5, va="center")
    ax.autoscale()
    ax.set_aspect(1 / np.cos(np.radians(41.1)))
    ax.set_xlabel("longitude (°E)")
    ax.set_ylabel("latitude (°N)")
    d = feats[0]["properties"].get("delta_eta_m")
    ax.set_title(f"{unit} by region" + (f", Δη {d:+.2f} m" if d is not None else ""))
    fig.tight_layout()
    out = args.out or os.path.splitext(args.geojson)[0] + ".png"
    bf.save(fig, out)
    print(f"{TOOL}: wrote {out}")


if __name__ == "__main__":
    main()

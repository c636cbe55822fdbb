#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Two or more straits side by side: the current against delta eta, and the risk per transit and per
km by region and category, at each strait's mean delta eta and over its climatology, beside the
published currents and casualty totals of each strait.

Each strait is given as NAME=GEOMETRY_DIR,OUT_DIR: its data folder (strait.json, stations.geojson,
regions.geojson, delta-eta-climatology.json, published.json, casualties.json where it has one) and
the folder where `make demo STRAIT=NAME` wrote its results (NAME-scenarios.h5, risk_*.json,
annual_risk.json). Read from them:
- the current: per steady scenario of NAME-scenarios.h5, its delta eta, the station flux (median
  over the stations) and the largest region peak speed;
- the risk at the mean: the risk_*.json whose delta eta is nearest the climatology's mean;
- the risk over the year: annual_risk.json (annual_risk.py);
- the published figures: published.json's `currents` and `casualties` (format bogaz-published-figures
  version 1) and, where the folder has casualties.json, its `periods` (the same members).
Normalised risk: a region's expected accidents a year / the transits a year (per transit), and that
/ the region's length along the centreline in km (per transit and km; the length is the chainage
between its two stations).

Outputs: STEM.md (tables), STEM.csv (one row per strait, region and category), STEM.json
(bogaz-strait-comparison version 1) and STEM.png (current against delta eta; risk per transit and
km by region). Run with Debian's python3 (h5py, numpy, matplotlib):
  /usr/bin/python3 examples/compare_straits.py --strait bosphorus=data/bosphorus,out \\
      --strait dardanelles=data/dardanelles,out-dardanelles --out out/compare_straits
"""
import argparse
import csv
import io
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bogaz_files as bf  # noqa: E402

TOOL = "compare_straits"
FORMAT, VERSION = "bogaz-strait-comparison", 1
PUBLISHED = ("bogaz-published-figures", 1)


def parse_strait(text):
    name, sep, rest = text.partition("=")
    dirs = rest.split(",")
    if not sep or not name or len(dirs) != 2 or not all(dirs):
        bf.fail(TOOL, f"--strait '{text}': give NAME=GEOMETRY_DIR,OUT_DIR")
    for d in dirs:
        if not os.path.isdir(d):
            bf.fail(TOOL, f"--strait '{text}': {d} is not a folder")
    return name, dirs[0], dirs[1]


def region_lengths(geom):
    """Each region's length along the centreline (m): the chainage between its two stations."""
    st = bf.load_json(TOOL, os.path.join(geom, "stations.geojson"), "the stations")["features"]
    ch = {f["properties"]["index"]: float(f["properties"]["chainage_m"]) for f in st}
    out = []
    for f in bf.load_json(TOOL, os.path.join(geom, "regions.geojson"), "the regions")["features"]:
        p = f["properties"]
        a, b = ch.get(p.get("station_south")), ch.get(p.get("station_north"))
        if a is None or b is None or not b > a:
            bf.fail(TOOL, f"{geom}/regions.geojson: region {p.get('index')} has no stations with increasing chainage")
        out.append((p["name"], b - a))
    return out


def published(geom):
    """The strait's published currents and casualty periods (published.json; the periods of
    casualties.json where there is one)."""
    path = os.path.join(geom, "published.json")
    pub = bf.load_json(TOOL, path, "the published currents and casualty totals")
    if (pub.get("format"), pub.get("format_version")) != PUBLISHED:
        bf.fail(TOOL, f"{path}: not {PUBLISHED[0]} version {PUBLISHED[1]}")
    src = pub.get("sources", {})
    periods, psrc = pub.get("casualties", []), src
    cas = os.path.join(geom, "casualties.json")
    if os.path.exists(cas):
        rec = bf.load_json(TOOL, cas, "the casualty record")
        periods, psrc = rec.get("periods", []), rec.get("sources", {})

    def cite(table, keys):
        """Each source's citation up to its year, e.g. 'Akten, N. (2004)'."""
        out = []
        for k in keys:
            c = table.get(k, {}).get("citation", k)
            j = c.find(")")
            out.append(c[:j + 1] if 0 <= j < 80 else c[:80])
        return "; ".join(out)

    cur = [dict(c, cited=cite(src, c.get("source", []))) for c in pub.get("currents", [])]
    # the periods with a count a year (a record also lists shares of longer periods and counts without years)
    per = [dict(p, cited=cite(psrc, p.get("source", []))) for p in periods if isinstance(p.get("per_year"), (int, float))]
    return cur, per, pub.get("casualties_note", "")


def currents(np, h5py, path):
    """(delta eta, flux, peak speed) of every steady scenario of a scenario file."""
    if not os.path.exists(path):
        bf.fail(TOOL, f"{path} does not exist (the strait's demo scenario file)")
    rows = []
    with bf.open_scenario(TOOL, path) as f:
        for g in f["scenarios"].values():
            if "station_flux_m3s" not in g or "region_peak_speed_ms" not in g or g.attrs.get("kind", b"steady") not in (b"steady", "steady"):
                continue
            rows.append((float(g.attrs["delta_eta_m"]), float(np.median(g["station_flux_m3s"][()])), float(np.max(g["region_peak_speed_ms"][()]))))
    if not rows:
        bf.fail(TOOL, f"{path}: no steady scenario with station fluxes and region peak speeds")
    return sorted(rows)


def nearest_summary(out, mean):
    """The risk_*.json of a demo folder whose delta eta is nearest the mean."""
    best = None
    for name in sorted(os.listdir(out)):
        if name.startswith("risk_") and name.endswith(".json"):
            s = bf.read_summary(TOOL, os.path.join(out, name))
            d = s.get("delta_eta_m")
            if isinstance(d, (int, float)) and (best is None or abs(d - mean) < abs(best["delta_eta_m"] - mean)):
                best = s
    if best is None:
        bf.fail(TOOL, f"{out}: no risk_*.json (run the strait's demo first)")
    return best


def strait(np, h5py, name, geom, out):
    meta = bf.load_json(TOOL, os.path.join(geom, "strait.json"), "the strait's metadata")
    clim = bf.load_json(TOOL, os.path.join(geom, "delta-eta-climatology.json"), "the delta eta climatology")
    mean = clim.get("distribution", {}).get("mean")
    if not isinstance(mean, (int, float)) or not math.isfinite(mean):
        bf.fail(TOOL, f"{geom}/delta-eta-climatology.json: distribution.mean is not a number")
    lengths = region_lengths(geom)
    at = nearest_summary(out, mean)
    annual = bf.load_json(TOOL, os.path.join(out, "annual_risk.json"), "annual_risk.py's result")
    if annual.get("format") != "bogaz-annual-risk":
        bf.fail(TOOL, f"{out}/annual_risk.json is not an annual_risk.py result (format bogaz-annual-risk)")
    q = float(at["transits_per_year"])
    if float(annual.get("transits_per_year", q)) != q:
        bf.fail(TOOL, f"{name}: the annual risk counts {annual.get('transits_per_year')} transits a year, the summary {q}")
    for what, regs in (("the summary", at["regions"]), ("the annual risk", annual["regions"])):
        if [r["name"] for r in regs] != [n for n, _ in lengths]:
            bf.fail(TOOL, f"{name}: the regions of {what} are not those of {geom}/regions.geojson")
    cur, per, note = published(geom)
    return dict(name=name, title=meta.get("name", name), transits_per_year=q, mean_delta_eta_m=mean,
                at_delta_eta_m=float(at["delta_eta_m"]), lengths_m=[L for _, L in lengths],
                length_m=sum(L for _, L in lengths), at=at, annual=annual,
                currents=currents(np, h5py, os.path.join(out, f"{name}-scenarios.h5")),
                published_currents=cur, published_casualties=per, casualties_note=note)


def rows_of(S):
    """(strait, region, category, length km, a year at the mean, a year annual, per transit and km
    at the mean, per transit and km annual) for every region and category, and the strait's totals."""
    out = []
    cats = bf.categories(S["annual"]["totals"])
    q = S["transits_per_year"]
    for i, L in enumerate(S["lengths_m"]):
        ra, rn = S["at"]["regions"][i], S["annual"]["regions"][i]
        for c in cats + ["all"]:
            a = bf.accidents(ra)[0] if c == "all" else float(ra["accidents_per_year"].get(c) or 0)
            n = bf.accidents(rn)[0] if c == "all" else float(rn["accidents_per_year"].get(c) or 0)
            out.append((S["name"], rn["name"], c, L / 1000, a, n, a / q / (L / 1000), n / q / (L / 1000)))
    L = S["length_m"] / 1000
    for c in cats + ["all"]:
        a = bf.accidents(S["at"]["totals"])[0] if c == "all" else float(S["at"]["totals"]["accidents_per_year"].get(c) or 0)
        n = bf.accidents(S["annual"]["totals"])[0] if c == "all" else float(S["annual"]["totals"]["accidents_per_year"].get(c) or 0)
        out.append((S["name"], "whole strait (regions)", c, L, a, n, a / q / L, n / q / L))
    return out


def markdown(straits, rows):
    lines = ["# Straits side by side", ""]
    lines += ["| strait | regions' length (km) | transits a year | mean Δη (m) | flux at the mean Δη (m³/s) | peak speed there (m/s) | "
              "accidents a year, annual | per transit | per transit and km | published casualties a year |", "|---|---|---|---|---|---|---|---|---|---|"]
    for S in straits:
        d, fl, pk = min(S["currents"], key=lambda r: abs(r[0] - S["mean_delta_eta_m"]))
        tot = bf.accidents(S["annual"]["totals"])[0]
        pub = "; ".join(f"{p['per_year']:.3g} ({p['id']})" for p in S["published_casualties"]) or "none found"
        lines.append(f"| {S['title']} | {S['length_m'] / 1000:.1f} | {S['transits_per_year']:,.0f} | {S['mean_delta_eta_m']:+.3f} | "
                     f"{fl:,.0f} (Δη {d:+.2f}) | {pk:.2f} | {tot:.3g} | {tot / S['transits_per_year']:.2e} | "
                     f"{tot / S['transits_per_year'] / (S['length_m'] / 1000):.2e} | {pub} |")
    lines += ["", "Current against Δη (flux, median over the stations, + towards the open-south end; largest region peak speed):", ""]
    for S in straits:
        lines.append(f"- {S['title']}: " + ", ".join(f"{d:+.2f} m: {fl:,.0f} m³/s, {pk:.2f} m/s" for d, fl, pk in S["currents"]))
    lines += ["", "Published currents:", "", "| strait | where | speed (m/s) | as published | status | source |", "|---|---|---|---|---|---|"]
    for S in straits:
        for c in S["published_currents"]:
            lo, hi = c["speed_ms"]
            lines.append(f"| {S['title']} | {c['where']} | {lo:.2f}–{hi:.2f} | {c.get('as_published', '')} | {c.get('status', '')} | {c['cited']} |")
    lines += ["", "Published casualty totals:", "", "| strait | period | years | casualties | a year | counted | source |", "|---|---|---|---|---|---|---|"]
    for S in straits:
        for p in S["published_casualties"]:
            lines.append(f"| {S['title']} | {p['id']} | {p['years']} | {p['casualties']} | {p['per_year']:.3g} | {p.get('counted', '')} | {p['cited']} |")
        if S["casualties_note"]:
            lines.append(f"| {S['title']} | {S['casualties_note']} | | | | | |")
    lines += ["", "Risk per transit and km (expected accidents a year / transits a year / region length in km), at the mean Δη and "
              "over the climatology:", "", "| strait | region | category | length (km) | a year at the mean | a year, annual | "
              "per transit and km at the mean | per transit and km, annual |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if r[5] == 0 and r[4] == 0 and r[2] != "all":
            continue
        lines.append(f"| {r[0]} | {r[1]} | {bf.category_label(r[2])} | {r[3]:.2f} | {r[4]:.3g} | {r[5]:.3g} | {r[6]:.2e} | {r[7]:.2e} |")
    return "\n".join(lines) + "\n"


def figure(plt, straits, rows, out):
    fig, ax = plt.subplots(1, 3, figsize=(16, 5))
    for S in straits:
        d = [r[0] for r in S["currents"]]
        ax[0].plot(d, [r[1] for r in S["currents"]], "o-", label=S["title"])
        ax[1].plot(d, [r[2] for r in S["currents"]], "o-", label=S["title"])
        regs = [r for r in rows if r[0] == S["name"] and r[2] == "all" and not r[1].startswith("whole")]
        x = [sum(S["lengths_m"][:i]) / 1000 + S["lengths_m"][i] / 2000 for i in range(len(regs))]
        ax[2].plot(x, [r[7] for r in regs], "o-", label=S["title"])
    ax[0].set_xlabel("Δη (m)")
    ax[0].set_ylabel("flux (m³/s, + towards the open-south end)")
    ax[1].set_xlabel("Δη (m)")
    ax[1].set_ylabel("largest region peak speed (m/s)")
    ax[2].set_xlabel("region's middle, km from the first station (open-south side)")
    ax[2].set_ylabel("accidents per transit and km, annual")
    ax[2].set_yscale("log")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    fig.tight_layout()
    bf.save(fig, out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--strait", action="append", required=True, help="NAME=GEOMETRY_DIR,OUT_DIR (two or more)")
    ap.add_argument("--out", default="compare_straits", help="stem of the outputs (default compare_straits)")
    args = ap.parse_args()
    if len(args.strait) < 2:
        bf.fail(TOOL, "give two or more --strait")
    np, h5py, plt = bf.modules(TOOL)
    straits = [strait(np, h5py, *parse_strait(t)) for t in args.strait]
    rows = [r for S in straits for r in rows_of(S)]
    bf.write_text(args.out + ".md", markdown(straits, rows))
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(["strait", "region", "category", "length_km", "per_year_at_mean", "per_year_annual", "per_transit_km_at_mean", "per_transit_km_annual"])
    w.writerows(rows)
    bf.write_text(args.out + ".csv", buf.getvalue())
    doc = {"format": FORMAT, "format_version": VERSION, "generated_by": "examples/compare_straits.py",
           "straits": [{k: S[k] for k in ("name", "title", "transits_per_year", "mean_delta_eta_m", "at_delta_eta_m", "lengths_m",
                                          "length_m", "currents", "published_currents", "published_casualties")} for S in straits],
           "rows": [dict(zip(("strait", "region", "category", "length_km", "per_year_at_mean", "per_year_annual", "per_transit_km_at_mean",
                              "per_transit_km_annual"), r)) for r in rows]}
    bf.write_text(args.out + ".json", json.dumps(doc, ensure_ascii=False, indent=1) + "\n")
    figure(plt, straits, rows, args.out + ".png")
    print(f"{TOOL}: wrote {args.out}.md, .csv, .json, .png")


if __name__ == "__main__":
    main()

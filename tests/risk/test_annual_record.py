#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""annual_risk.py and compare_record.py on synthetic risk summaries with known answers.

The annual integration against exact cases (risk linear in delta eta over a truncated normal: the risk
at the truncated mean; constant risk: the constant; a histogram by hand; the end values held outside
the computed range, and the mass there), the refusal of bad summaries and of bad climatology
members (one per member), and compare_record's calibration factor, shares and rankings.
Run: test_annual_record.py EXAMPLES_DIR DATA_DIR
"""
import copy
import json
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import bogaz_test as bt  # noqa: E402

ex, data = bt.arguments(2)
py = sys.executable
CLIM = os.path.join(data, "bosphorus", "delta-eta-climatology.json")
RECORD = os.path.join(data, "bosphorus", "casualties.json")
with open(os.path.join(data, "bosphorus", "regions.geojson"), encoding="utf-8") as f:
    REGIONS = [ft["properties"]["name"] for ft in json.load(f)["features"]]
with open(CLIM, encoding="utf-8") as f:
    CLIMATOLOGY = json.load(f)
# the categories of the summaries after the sailed-failure change, and one the comparison does not know
CATS = ["head_on", "overtaking", "failure_to_turn", "powered_grounding", "drift_grounding", "drift_collision", "something_else"]


def script(name, *args):
    """Run an example with the data of this tree (the climatology, the record, the geometry) unless the call names its own."""
    args = [str(a) for a in args]
    if name == "annual_risk.py" and "--climatology" not in args:
        args += ["--climatology", CLIM]
    if name == "compare_record.py":
        args += [] if "--record" in args else ["--record", RECORD]
        args += ["--geometry", os.path.join(data, "bosphorus")]
    return bt.run([py, os.path.join(ex, name)] + args)


def close(a, b, rel=1e-9, abs_=1e-12):
    return a is not None and b is not None and abs(a - b) <= max(abs_, rel * max(abs(a), abs(b)))


def summary(deta, region_values, total_values=None, xi=0.0, lam=0.0, **over):
    """A traffic-risk summary: region_values[i] = {category: accidents a year}; totals summed unless given."""
    regions = []
    for i, vals in enumerate(region_values):
        regions.append({"index": i, "name": REGIONS[i], "collision": xi / len(region_values), "grounding": lam / len(region_values),
                        "accidents_total": sum(vals.values()), "accidents_total_interval": [None, None],
                        "accidents_per_year": dict(vals), "accidents_interval": {k: [None, None] for k in vals}})
    tot = total_values or {k: sum(v[k] for v in region_values) for k in region_values[0]}
    s = {"format": "bogaz-risk-summary", "format_version": 1, "scenario": "synthetic.h5", "scenario_name": f"deta_{deta:+.3f}",
         "scenario_kind": "steady", "entry_time_s": None, "delta_eta_m": deta, "method": "discrete", "shape": "linear",
         "bins": [6, 5, 5, 3], "samples": 2000, "seed": 1, "autopilot": "los-pid", "traffic": "synthetic", "transits_per_year": 50000,
         "regions": regions,
         "totals": {"collision": xi, "grounding": lam, "accidents_total": sum(tot.values()), "accidents_total_interval": [None, None],
                    "accidents_per_year": tot, "accidents_interval": {k: [None, None] for k in tot}}}
    s.update(over)
    return s


def write(path, obj):
    with open(path, "w", encoding="utf-8") as f:
        json.dump(obj, f, ensure_ascii=False)
    return path


def linear_set(tmp, knots, fn, tag, cats=CATS, **over):
    """Summaries at knots whose every category, in every region, is fn(delta eta) x (region + 1) x (category + 1)."""
    paths = []
    for d in knots:
        rv = [{k: fn(d) * (i + 1) * (j + 1) for j, k in enumerate(cats)} for i in range(len(REGIONS))]
        paths.append(write(os.path.join(tmp, f"{tag}{d:+.3f}.json"), summary(d, rv, xi=2 * fn(d), lam=fn(d), **over)))
    return paths


def annual(tmp, paths, stem, *extra):
    out = os.path.join(tmp, stem)
    r = script("annual_risk.py", *paths, "--out", out, *extra)
    if r.returncode != 0:
        return r, None
    with open(out + ".json", encoding="utf-8") as f:
        return r, json.load(f)


def quad_mean(d, n=200000):
    """E[X], P over the support, by the midpoint rule on the density (independent of the script's closed forms)."""
    a, b = d["min"], d["max"]
    h = (b - a) / n
    zs = [(a + (k + 0.5) * h - d["mean"]) / d["sd"] for k in range(n)]
    w = [math.exp(-0.5 * z * z) for z in zs]
    return sum((a + (k + 0.5) * h) * w[k] for k in range(n)) / sum(w)


def quad_mass(d, lo, hi, n=100000):
    """P(lo < X < hi) by the midpoint rule on [lo, hi] and on the whole support."""
    def integral(a, b):
        h = (b - a) / n
        return h * sum(math.exp(-0.5 * ((a + (k + 0.5) * h - d["mean"]) / d["sd"]) ** 2) for k in range(n))
    return integral(lo, hi) / integral(d["min"], d["max"])


with tempfile.TemporaryDirectory() as tmp:
    dist = CLIMATOLOGY["distribution"]
    mean = quad_mean(dist)
    # --- risk linear in delta eta, computed over the whole support: the risk at the truncated mean
    a0, b0 = 3.0, 5.0
    lin = linear_set(tmp, [-0.05, 0.2, 0.5, 0.77], lambda d: a0 + b0 * d, "lin")
    r, doc = annual(tmp, lin, "lin")
    if bt.expect(doc is not None, f"annual_risk on linear risk: {bt.status(r)}"):
        want = a0 + b0 * mean
        bt.expect(close(doc["climatology"]["mean_m"], mean, rel=1e-7), f"the truncated normal's mean {doc['climatology']['mean_m']:.6f} = quadrature {mean:.6f}")
        bt.expect(close(doc["totals"]["grounding"], want, rel=1e-7), f"linear Λ: annual {doc['totals']['grounding']:.9g} = risk at the mean {want:.9g}")
        ok = all(close(doc["regions"][i]["accidents_per_year"][k], want * (i + 1) * (j + 1), rel=1e-7)
                 for i in range(len(REGIONS)) for j, k in enumerate(CATS))
        bt.expect(ok, "linear risk: every region and category (new categories included) integrates to its value at the mean")
        bt.expect(doc["categories"] == CATS, f"the categories are the summaries' own: {doc['categories']}")
        bt.expect(close(doc["mass_outside_computed_range"]["total"], 0.0, abs_=1e-15), "computed over the whole support: no mass outside")
        bt.expect("warning" not in doc and "warning" not in r.stderr, "no warning when nothing lies outside")
        bt.expect(close(sum(x["weight"] for x in doc["inputs"]), 1.0, rel=1e-12), "the weights sum to 1")
        hist = next(s for s in doc["sensitivity"] if s["name"] == "histogram")
        hm = sum(p * 0.5 * (a + b) for p, a, b in zip(CLIMATOLOGY["histogram"]["probabilities"], CLIMATOLOGY["histogram"]["edges"],
                                                       CLIMATOLOGY["histogram"]["edges"][1:])) / sum(CLIMATOLOGY["histogram"]["probabilities"])
        bt.expect(close(hist["totals"]["grounding"], a0 + b0 * hm, rel=1e-9), "the histogram row: linear risk at the histogram's mean")
        uni = next(s for s in doc["sensitivity"] if s["distribution"]["type"] == "uniform")
        bt.expect(close(uni["totals"]["grounding"], a0 + b0 * 0.5 * (-0.05 + 0.77), rel=1e-9), "the uniform row: risk at the middle of the range")
        with open(os.path.join(tmp, "lin.csv"), encoding="utf-8") as f:
            csvtext = f.read()
        bt.expect("drift_collision" in csvtext and "annual narrow" in csvtext and "+0.77" in csvtext,
                  "the CSV has the categories, the alternatives and the single-Δη columns")
    # --- constant risk: the constant, under every distribution
    const = linear_set(tmp, [0.0, 0.35, 0.6], lambda d: 7.0, "const")
    r, doc = annual(tmp, const, "const")
    if bt.expect(doc is not None, f"annual_risk on constant risk: {bt.status(r)}"):
        bt.expect(close(doc["totals"]["grounding"], 7.0, rel=1e-12) and all(close(s["totals"]["grounding"], 7.0, rel=1e-12) for s in doc["sensitivity"]),
                  "constant risk: annual = the constant, for the distribution, the histogram and each alternative")
    # --- a histogram by hand: edges 0, 0.5, 1, probabilities 0.25, 0.75; risk 0, 1, 1 at 0, 0.5, 1
    hclim = {"format": "bogaz-delta-eta-climatology", "format_version": 1,
             "distribution": {"type": "histogram", "edges": [0.0, 0.5, 1.0], "probabilities": [0.25, 0.75]}}
    hpath = write(os.path.join(tmp, "hist_clim.json"), hclim)
    hand = []
    for d, v in ((0.0, 0.0), (0.5, 1.0), (1.0, 1.0)):
        hand.append(write(os.path.join(tmp, f"hand{d}.json"), summary(d, [{"head_on": v}] * len(REGIONS), lam=v)))
    r, doc = annual(tmp, hand, "hand", "--climatology", hpath)
    if bt.expect(doc is not None, f"annual_risk on a hand histogram: {bt.status(r)}"):
        # [0, 0.5]: r = 2x, density 0.5: integral 2 * 0.5 * 0.125 = 0.125; [0.5, 1]: 1 x 0.75
        bt.expect(close(doc["totals"]["grounding"], 0.875, rel=1e-12), f"hand histogram: {doc['totals']['grounding']} = 0.875")
        bt.expect(close(doc["totals"]["accidents_per_year"]["head_on"], 0.875 * len(REGIONS), rel=1e-12), "hand histogram, a category")
    # --- held end values and the mass outside: uniform on [-0.5, 1], risk 0 at 0 and 1 at 0.5
    uclim = {"format": "bogaz-delta-eta-climatology", "format_version": 1, "distribution": {"type": "uniform", "min": -0.5, "max": 1.0}}
    upath = write(os.path.join(tmp, "uni_clim.json"), uclim)
    held = [write(os.path.join(tmp, f"held{d}.json"), summary(d, [{"overtaking": v}] * len(REGIONS), lam=v)) for d, v in ((0.0, 0.0), (0.5, 1.0))]
    r, doc = annual(tmp, held, "held", "--climatology", upath)
    if bt.expect(doc is not None, f"annual_risk with mass outside the computed range: {bt.status(r)}"):
        bt.expect(close(doc["totals"]["grounding"], 0.5, rel=1e-12), f"end values held: {doc['totals']['grounding']} = 0 x 1/3 + 1/6 + 1 x 1/3 = 0.5")
        mo = doc["mass_outside_computed_range"]
        bt.expect(close(mo["below"], 1 / 3, rel=1e-12) and close(mo["above"], 1 / 3, rel=1e-12), f"mass outside: below {mo['below']}, above {mo['above']}")
        bt.expect("warning" in doc and "outside the computed range" in r.stderr and "66.67 %" in r.stderr, f"a warning above 1 %: {r.stderr.strip()[:160]}")
    # the normal's tails outside 0.0 .. 0.5, against quadrature
    part = linear_set(tmp, [0.0, 0.5], lambda d: 1.0, "part")
    r, doc = annual(tmp, part, "part")
    if bt.expect(doc is not None, f"annual_risk on part of the support: {bt.status(r)}"):
        want = 1 - quad_mass(dist, 0.0, 0.5)
        bt.expect(close(doc["mass_outside_computed_range"]["total"], want, rel=1e-6), f"normal mass outside 0..0.5: {doc['mass_outside_computed_range']['total']:.6f} = {want:.6f}")
        bt.expect("warning" in r.stderr, "the warning names the mass outside")

    # --- bad summaries
    with open(lin[1], encoding="utf-8") as f:
        dup = write(os.path.join(tmp, "dup.json"), json.load(f))
    r = script("annual_risk.py", *lin, dup, "--out", os.path.join(tmp, "bad"))
    bt.expect(not bt.refusal(r, "both at delta eta +0.200 m") and "dup.json" in r.stderr, f"duplicate delta eta refused, named: {r.stderr.strip()[:160]}")
    tr = write(os.path.join(tmp, "transient.json"), summary(0.1, [{"head_on": 1.0}] * len(REGIONS), scenario_kind="transient", entry_time_s=3600))
    st = write(os.path.join(tmp, "steady.json"), summary(0.3, [{"head_on": 1.0}] * len(REGIONS)))
    r = script("annual_risk.py", st, tr, "--out", os.path.join(tmp, "bad"))
    bt.expect(not bt.refusal(r, "transient.json is the risk of a transient scenario"), f"a transient summary refused, named: {r.stderr.strip()[:160]}")
    other = write(os.path.join(tmp, "othertraffic.json"), summary(0.5, [{"head_on": 1.0}] * len(REGIONS), transits_per_year=40000))
    r = script("annual_risk.py", st, other, "--out", os.path.join(tmp, "bad"))
    bt.expect(not bt.refusal(r, "othertraffic.json differs from") and "transits_per_year" in r.stderr, f"other traffic refused, named: {r.stderr.strip()[:160]}")
    othm = write(os.path.join(tmp, "othermethod.json"), summary(0.5, [{"head_on": 1.0}] * len(REGIONS), method="lhs"))
    r = script("annual_risk.py", st, othm, "--out", os.path.join(tmp, "bad"))
    bt.expect(not bt.refusal(r, "othermethod.json differs from") and "method" in r.stderr, f"another method refused, named: {r.stderr.strip()[:160]}")
    othc = write(os.path.join(tmp, "othercats.json"), summary(0.5, [{"overtaking": 1.0}] * len(REGIONS)))
    r = script("annual_risk.py", st, othc, "--out", os.path.join(tmp, "bad"))
    bt.expect(not bt.refusal(r, "categories of accidents_per_year"), f"other categories refused: {r.stderr.strip()[:160]}")
    r = script("annual_risk.py", st, "--out", os.path.join(tmp, "bad"))
    bt.expect(not bt.refusal(r, "two or more"), f"one summary refused: {r.stderr.strip()[:160]}")
    r = script("annual_risk.py", *lin, "--columns=0.31", "--out", os.path.join(tmp, "bad"))
    bt.expect(not bt.refusal(r, "--columns: no summary at delta eta +0.310"), f"a column without a summary refused: {r.stderr.strip()[:160]}")

    # --- bad climatology members, one per member: (what, edit, message)
    def with_dist(**kw):
        def f(c):
            c["distribution"].update(kw)
        return f

    def drop(member):
        def f(c):
            del c["distribution"][member]
        return f

    def hist(**kw):
        def f(c):
            c["histogram"].update(kw)
        return f

    def alt(k, **kw):
        def f(c):
            c["alternatives"][k]["distribution"].update(kw)
        return f

    BAD = [
        ("format", lambda c: c.update(format="bogaz-something"), "format must be 'bogaz-delta-eta-climatology'"),
        ("format_version", lambda c: c.update(format_version=2), "format_version must be 1"),
        ("no distribution", lambda c: c.pop("distribution"), "distribution is missing"),
        ("distribution type", with_dist(type="lognormal"), "distribution.type must be normal, uniform or histogram"),
        ("mean missing", drop("mean"), "distribution.mean is missing"),
        ("mean not finite", with_dist(mean=float("inf")), "distribution.mean must be a finite number"),
        ("mean a string", with_dist(mean="0.3"), "distribution.mean must be a finite number"),
        ("sd zero", with_dist(sd=0.0), "distribution.sd must be > 0"),
        ("sd negative", with_dist(sd=-0.1), "distribution.sd must be > 0"),
        ("sd not finite", with_dist(sd=float("nan")), "distribution.sd must be a finite number"),
        ("min missing", drop("min"), "distribution.min is missing"),
        ("max not finite", with_dist(max=float("inf")), "distribution.max must be a finite number"),
        ("min above max", with_dist(min=0.8), "distribution.min must be below max"),
        ("histogram edges not increasing", hist(edges=[-0.05, 0.1, 0.0, 0.2, 0.3, 0.4, 0.5, 0.6, 0.77]), "histogram.edges must increase strictly"),
        ("histogram edge not finite", hist(edges=[-0.05, 0.0, 0.1, "x", 0.3, 0.4, 0.5, 0.6, 0.77]), "histogram.edges[3] must be a finite number"),
        ("histogram negative probability", hist(probabilities=[-0.01, 0.0606, 0.1325, 0.2443, 0.2759, 0.1913, 0.0813, 0.0241]),
         "histogram.probabilities[0] must be a finite number >= 0"),
        ("histogram probabilities not summing to 1", hist(probabilities=[0.0065, 0.0441, 0.1325, 0.2443, 0.2759, 0.1913, 0.0813, 0.0341]),
         "histogram.probabilities must sum to 1 within 0.001"),
        ("histogram counts not matching", hist(probabilities=[0.0506, 0.1325, 0.2443, 0.2759, 0.1913, 0.0813, 0.0241]),
         "histogram.probabilities must hold one value per bin: 7 values for 8 bins"),
        ("histogram of another type", hist(type="normal"), "histogram.mean is missing"),
        ("alternative sd", alt(1, sd=-0.2), "alternatives[1].distribution.sd must be > 0"),
        ("alternative uniform range", alt(2, min=0.77, max=-0.05), "alternatives[2].distribution.min must be below max"),
        ("alternative without a name", lambda c: c["alternatives"][0].pop("name"), "alternatives[0].name must be a non-empty string"),
    ]
    for what, fn, msg in BAD:
        c = copy.deepcopy(CLIMATOLOGY)
        fn(c)
        p = os.path.join(tmp, "badclim.json")
        with open(p, "w", encoding="utf-8") as f:
            json.dump(c, f, ensure_ascii=False)  # non-finite numbers as NaN/Infinity, which Python's json reads
        r = script("annual_risk.py", *lin, "--climatology", p, "--out", os.path.join(tmp, "bad"))
        problems = bt.refusal(r, msg)
        bt.expect(not problems and "badclim.json" in r.stderr, f"bad climatology ({what}) refused naming the member: "
                  f"{'; '.join(problems) or 'ok'} {r.stderr.strip()[:140]}")
    with open(os.path.join(tmp, "notjson.json"), "w") as f:
        f.write("{")
    r = script("annual_risk.py", *lin, "--climatology", os.path.join(tmp, "notjson.json"), "--out", os.path.join(tmp, "bad"))
    bt.expect(not bt.refusal(r, "not a readable JSON file"), f"a climatology that is not JSON: {r.stderr.strip()[:140]}")

    # --- compare_record on a synthetic annual risk: k, shares, rankings
    with open(RECORD, encoding="utf-8") as f:
        rec = json.load(f)
    fit = next(p for p in rec["periods"] if p["id"] == "1994-2002 traffic separation scheme (Akten 2004)")
    # groundings (failure_to_turn, powered_grounding, drift_grounding) largest in regions 6 and 7 (the record's
    # two turns), collisions (head_on, overtaking, drift_collision) 3 in 5 of the year
    rv = []
    for i in range(len(REGIONS)):
        g = 4.0 if i in (6, 7) else 0.5 + 0.01 * i
        c = 3.0 if i in (1, 3, 5, 6, 8) else 0.2
        rv.append({"head_on": 0.2 * c, "overtaking": 0.3 * c, "failure_to_turn": 0.5 * g, "powered_grounding": 0.2 * g,
                   "drift_grounding": 0.3 * g, "drift_collision": 0.5 * c, "something_else": 0.1})
    syn = []
    for d in (0.0, 0.77):
        syn.append(write(os.path.join(tmp, f"syn{d}.json"), summary(d, rv, xi=2.62, lam=2.0)))
    r, doc = annual(tmp, syn, "syn")
    bt.expect(doc is not None, f"annual_risk on the synthetic record case: {bt.status(r)}")
    out = os.path.join(tmp, "rec")
    r = script("compare_record.py", os.path.join(tmp, "syn.json"), "--out", out)
    if bt.expect(r.returncode == 0, f"compare_record: {bt.status(r)}"):
        with open(out + ".json", encoding="utf-8") as f:
            cr = json.load(f)
        total = sum(sum(v.values()) for v in rv)
        coll = sum(v["head_on"] + v["overtaking"] + v["drift_collision"] for v in rv)
        grd = sum(v["failure_to_turn"] + v["powered_grounding"] + v["drift_grounding"] for v in rv)
        k = cr["calibration"]["k"]
        bt.expect(close(k, fit["per_year"] / total, rel=1e-9), f"k = record {fit['per_year']} / model {total:.6g} = {k}")
        bt.expect(cr["calibration"]["fitted_on"] == fit["id"], "k names the period it was fitted on")
        bt.expect(close(sum(cr["calibration"]["accidents_per_year"].values()), fit["per_year"], rel=1e-9),
                  "k x every category sums to the record's total")
        bt.expect(close(cr["shares"]["model"]["collision"], coll / (coll + grd), rel=1e-9), f"collision share {cr['shares']['model']['collision']:.6f}")
        bt.expect(cr["category_mapping"]["collisions"] == ["head_on", "overtaking", "drift_collision"]
                  and cr["category_mapping"]["groundings_strandings_rammings"] == ["failure_to_turn", "powered_grounding", "drift_grounding"]
                  and cr["category_mapping"]["in_the_total_only"] == ["something_else"], "the category mapping, said in the output")
        rk = cr["rankings"]["model_rank"]
        bt.expect(rk["grounding"][REGIONS[6]] in (1, 2) and rk["grounding"][REGIONS[7]] in (1, 2), "groundings ranked: regions 6 and 7 first")
        grow = next(x for x in cr["rankings"]["rows"] if x["group"] == "grounding")
        bt.expect(grow["verdict"] == "agrees", f"the record's first-tier grounding regions are the model's first two: {grow['verdict']}")
        crow = next(x for x in cr["rankings"]["rows"] if x["group"] == "collision")
        bt.expect(crow["verdict"] == "agrees" and set(crow["model_first"]) == {REGIONS[i] for i in (1, 3, 5, 6, 8)},
                  f"collisions ranked: {crow['model_first']}")
        share = next(x for x in cr["shares"]["rows"] if x["id"].startswith("1953-2002 majority collisions"))
        bt.expect(share["verdict"] == ("agrees" if coll / (coll + grd) >= 0.5 else "does not agree"), "the lower bound of the collision share")
        yen = next(x for x in cr["rankings"]["locations"] if x["name"].startswith("Yeniköy (80"))
        bt.expect(yen["model_region"] == REGIONS[6] and yen["mapped_by"].startswith("geometry"), f"Yeniköy's turn mapped by the geometry: {yen['mapped_by']}")
        xl = next(x for x in cr["xi_over_lambda"] if x["reference"] == "model")
        bt.expect(close(xl["model_ratio"], 2.62 / 2.0, rel=1e-9) and close(xl["ours_over_reference"], 1.31 / 1.31, rel=1e-9) and xl["verdict"] == "agrees",
                  f"ξ/Λ = 1.31, the reference study's: ratio {xl['ours_over_reference']}")
        with open(out + ".md", encoding="utf-8") as f:
            md = f.read()
        bt.expect("collisions = head_on + overtaking + drift_collision" in md and "k = " in md and "What does not" in md,
                  "the Markdown says the mapping, k and what does not agree")
        bt.expect("agrees:" in r.stdout and "does not agree:" in r.stdout, "compare_record prints what agrees and what does not")
        # k does not change the shares or the ranks: halve every category, the shares and ranks stay, k doubles
        half = [{k2: v / 2 for k2, v in x.items()} for x in rv]
        h2 = [write(os.path.join(tmp, f"half{d}.json"), summary(d, half, xi=1.31, lam=1.0)) for d in (0.0, 0.77)]
        annual(tmp, h2, "half")
        r = script("compare_record.py", os.path.join(tmp, "half.json"), "--out", out + "h")
        with open(out + "h.json", encoding="utf-8") as f:
            crh = json.load(f)
        bt.expect(close(crh["calibration"]["k"], 2 * k, rel=1e-9) and close(crh["shares"]["model"]["collision"], cr["shares"]["model"]["collision"], rel=1e-12)
                  and crh["rankings"]["model_rank"] == rk, "halved risk: k doubles, shares and ranks unchanged")
    # a single traffic-risk summary is compared too, and labelled as one Δη
    r = script("compare_record.py", syn[0], "--out", out + "1")
    bt.expect(r.returncode == 0 and "single scenario, not the year" in r.stdout, f"compare_record on one summary: {bt.status(r)}")
    # bad input
    r = script("compare_record.py", os.path.join(tmp, "syn.json"), "--fit-period", "1900-1901", "--out", out)
    bt.expect(not bt.refusal(r, "--fit-period: no period '1900-1901'"), f"an unknown fit period refused: {r.stderr.strip()[:140]}")
    r = script("compare_record.py", hpath, "--out", out)
    bt.expect(not bt.refusal(r, "neither an annual risk"), f"a file that is not the model's refused: {r.stderr.strip()[:140]}")
    r = script("compare_record.py", os.path.join(tmp, "syn.json"), "--record", hpath, "--out", out)
    bt.expect(not bt.refusal(r, "is not a casualty record"), f"a record that is not one refused: {r.stderr.strip()[:140]}")

bt.finish("annual risk and the record comparison")

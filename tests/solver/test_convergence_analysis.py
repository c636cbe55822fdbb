#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The mesh-convergence study's analysis (examples/mesh_convergence.py, analyse) on sequences whose
answer is known: f = 1 + 0.5 h^2 on five levels of ratio sqrt(2) gives order 2 and the limit 1 and is
in the asymptotic range; a sequence whose changes do not shrink below the coarser levels (the finest
three alone suggest an order) is not-asymptotic, with no limit and its change to the finest level as
the lower bound of its error; an alternating one is oscillatory; one whose changes grow with
refinement is not converging; equal levels are converged; with three levels only the range is not
checked.

Run: test_convergence_analysis.py EXAMPLES_DIR
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import bogaz_test as bt  # noqa: E402

(examples,) = bt.arguments(1)
sys.path.insert(0, examples)
import mesh_convergence as mc  # noqa: E402

r = math.sqrt(2)
hs = [10 * r ** i for i in range(5)]
H0 = hs[2]

a = mc.analyse(hs, [1 + 0.5 * h * h for h in hs], r, H0)
bt.expect(a["status"] == "monotone" and abs(a["p"] - 2) < 1e-9 and abs(a["limit"] - 1) < 1e-9 and abs(a["p_coarser"] - 2) < 1e-9,
          f"1 + 0.5 h^2: monotone, order {a['p']:.12f}, limit {a['limit']:.12f}, coarser order {a['p_coarser']:.12f}")
bt.expect(abs(a["rel_error_default"] - 0.5 * H0 ** 2) < 1e-9 * H0 ** 2 and abs(a["C"] - 0.5) < 1e-9,
          f"its error at {H0:g} m is 0.5 h^2 = {0.5 * H0 ** 2:g} ({a['rel_error_default']:.12g}), C = {a['C']:.12g}")

# changes 70, 87, 62, 67 from the finest level up (the Bosphorus flux at +0.35 m, 10 to 40 m, rounded)
fs = [10805, 10875, 10962, 11024, 11091]
a = mc.analyse(hs, fs, r, H0)
bt.expect(a["status"] == "not-asymptotic" and a["limit"] is None and a["C"] is None and a["p"] > 0 and a["p_coarser"] < 0,
          f"changes that do not shrink: not-asymptotic, no limit (order {a['p']:.2f} from the finest three, {a['p_coarser']:.2f} from the next)")
want = [abs(f - fs[0]) / fs[0] for f in fs]
bt.expect(all(abs(x - y) < 1e-15 for x, y in zip(a["rel_error_lower_bound"], want)) and abs(a["rel_error_default"] - want[2]) < 1e-15,
          f"its lower bounds are the changes to the finest level ({', '.join(f'{x:.4f}' for x in a['rel_error_lower_bound'])})")

fs = [1 + 0.5 * h * h for h in hs[:3]]
fs += [fs[2] + (fs[2] - fs[1]) * r ** 5, fs[2] + (fs[2] - fs[1]) * (r ** 5 + r ** 10)]  # the coarser triplet at order 5
a = mc.analyse(hs, fs, r, H0)
bt.expect(a["status"] == "not-asymptotic" and a["p_coarser"] is not None and a["p_coarser"] > 2 * a["p"],
          f"a coarser order more than twice the finer's ({a['p_coarser']:.2f} against {a['p']:.2f}): not-asymptotic")

a = mc.analyse(hs, [1.0, 1.1, 0.95, 1.05, 1.0], r, H0)
bt.expect(a["status"] == "oscillatory" and a["limit"] is None, f"alternating changes: {a['status']}")
a = mc.analyse(hs, [1.0, 1.04, 1.06, 1.07, 1.075], r, H0)
bt.expect(a["status"] == "not-converging" and a["p"] < 0, f"changes growing with refinement: {a['status']}, order {a['p']:.2f}")
a = mc.analyse(hs, [2.0] * 5, r, H0)
bt.expect(a["status"] == "converged" and a["rel_error_default"] == 0, f"equal levels: {a['status']}")
a = mc.analyse(hs[:3], [10805, 10875, 10962], r, hs[2])
bt.expect(a["status"] == "monotone" and "p_coarser" not in a, "three levels: monotone, the asymptotic range not checked")

bt.finish("convergence analysis")

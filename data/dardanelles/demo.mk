# SPDX-License-Identifier: GPL-3.0-or-later
# What `make demo STRAIT=dardanelles` computes for this strait (read by the top-level Makefile).
# The risk runs (and strait.json's delta_eta_sweep_m, swe-solve's sweep) cover the Δη climatology's
# support (-0.10 to +0.55 m, delta-eta-climatology.json), so that annual_risk.py interpolates
# between computed values over the whole distribution; the mean-state
# figures are drawn at +0.25 m (the upper end of the derived 0.20-0.25 m mean), the low state at
# -0.10 m (the bottom of the assumed range: a weak reversed surface flow).
DEMO_DETA      := 0.25 0.55 -0.10 0.00 0.10 0.20 0.30 0.40
ANNUAL_COLUMNS := -0.10,0.00,0.10,0.20,0.25,0.30,0.40,0.55
DEMO_MEAN      := 0.25
DEMO_LOW       := -0.10

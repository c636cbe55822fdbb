# SPDX-License-Identifier: GPL-3.0-or-later
# Thin wrapper: install the Debian packages bogaz needs, configure, build, run the demo or the tests.
BUILD      ?= build
MESONFLAGS ?=
PYTHON     := /usr/bin/python3

# Debian 12 packages: toolchain, PETSc 3.18 (with SuiteSparse, MUMPS, hypre, HDF5), CGAL 5.5,
# HDF5 (openmpi), Open MPI, PROJ, cJSON, OpenBLAS (2-3x faster LU than the reference BLAS),
# clang, clang-format and valgrind for CI's fuzzing, style check and memcheck run, and Debian's Python modules for the
# scripts and the geometry checks.
DEBS := gcc g++ make cmake pkg-config meson ninja-build \
        petsc-dev libpetsc-real3.18-dev libsuitesparse-dev libhdf5-openmpi-dev hdf5-tools \
        openmpi-bin libopenmpi-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev \
        libproj-dev proj-data libcjson-dev libopenblas0-pthread clang clang-format libclang-rt-14-dev valgrind \
        python3 python3-h5py python3-numpy python3-matplotlib python3-shapely python3-pyproj

.PHONY: all deps build demo demo-event compare-straits test bench clean

all: build

# Installs only what is missing (a no-op when everything is there): as root directly, else via sudo.
deps:
	@missing=""; for p in $(DEBS); do \
	  dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then SUDO=; else SUDO=sudo; fi; \
	  echo "bogaz: installing Debian packages:$$missing"; \
	  $$SUDO apt-get update -q && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -q --no-install-recommends $$missing; \
	fi

$(BUILD)/build.ninja:
	meson setup $(MESONFLAGS) $(BUILD)

build: deps $(BUILD)/build.ninja
	ninja -C $(BUILD)

# The strait of the demo: a folder of data/ (make demo STRAIT=dardanelles). The values below are the
# Bosphorus's; a strait folder with a demo.mk sets its own (its delta eta list, mean and low states).
STRAIT     ?= bosphorus
GEOM       := data/$(STRAIT)
# the results: out/ for the Bosphorus, out-NAME/ for another strait (so that the two demos can stand
# side by side for examples/compare_straits.py)
ifeq ($(STRAIT),bosphorus)
OUT        ?= out
else
OUT        ?= out-$(STRAIT)
endif

# The main job on the built-in Bosphorus data: mesh -> current sweep -> risk at the sweep's delta eta
# -> the annual risk over the delta eta climatology and the model against the casualty record ->
# a transient orkoz event and the risk during it -> figures and a report in $(OUT)/.
# The risk runs: the mean (+0.35), the observed high (+0.77), orkoz (-0.20), and the sweep's other
# values within the climatology's support (-0.05..+0.77 m), so that annual_risk.py interpolates
# between computed values over the whole distribution.
DEMO_DETA := 0.35 0.77 -0.20 -0.05 0.00 0.10 0.20 0.30 0.50 0.60
# the single-delta-eta columns of the annual table in the report: those within the climatology's
# support (-0.20 m carries no weight once -0.05 m is computed; every column is in the CSV)
ANNUAL_COLUMNS := -0.05,0.00,0.10,0.20,0.30,0.35,0.50,0.60,0.77
# The orkoz event (data/bosphorus/orkoz-event.txt) on an 80 m mesh, and the traffic entering at
# 0 h (its three calm hours: the mean state on the same mesh), 6 h (delta eta falling), 9 h (the
# reversal) and 12 h (recovery).
EVENT_RES   := 80
EVENT_ENTRY := 0 21600 32400 43200
# the event's risk by Latin hypercube sampling, with intervals: the default bins turned one
# node's grounding into a rate (README, the orkoz event)
EVENT_RISK  := --method lhs --samples 2000
# the state of the mean-current figures and risk map, and the low (reversed or weakest) state of the
# second current figure (the sweep itself is swe-solve's default: the strait's own, strait.json's
# delta_eta_sweep_m, else the Bosphorus's list)
DEMO_MEAN  := 0.35
DEMO_LOW   := -0.20
-include $(GEOM)/demo.mk
MEAN_TAG   := $(shell printf '%+.2f' $(DEMO_MEAN))
LOW_TAG    := $(shell printf '%+.2f' $(DEMO_LOW))
demo: build
	@[ -f $(GEOM)/strait.json ] || { echo "bogaz demo: STRAIT=$(STRAIT): $(GEOM)/strait.json does not exist (a strait folder of data/)"; exit 1; }
	@mkdir -p $(OUT)
	./$(BUILD)/mesh/swe-mesh --geometry $(GEOM) --out $(OUT)/$(STRAIT)-mesh.h5
	$(PYTHON) examples/plot_mesh.py $(OUT)/$(STRAIT)-mesh.h5 --out $(OUT)/$(STRAIT)-mesh.png
	./$(BUILD)/solver/swe-solve --geometry $(GEOM) --mesh $(OUT)/$(STRAIT)-mesh.h5 --out $(OUT)/$(STRAIT)-scenarios.h5
	for d in $(DEMO_DETA); do \
	  ./$(BUILD)/risk/traffic-risk --geometry $(GEOM) --scenario $(OUT)/$(STRAIT)-scenarios.h5 --delta-eta $$d --out $(OUT)/risk_$$(printf '%+.2f' $$d).h5 || exit 1; \
	done
	$(PYTHON) examples/plot_currents.py $(OUT)/$(STRAIT)-scenarios.h5 --delta-eta $(DEMO_MEAN) --out $(OUT)/currents_$(MEAN_TAG).png
	$(PYTHON) examples/plot_currents.py $(OUT)/$(STRAIT)-scenarios.h5 --delta-eta $(DEMO_LOW) --out $(OUT)/currents_$(LOW_TAG).png
	$(PYTHON) examples/plot_risk_map.py $(OUT)/risk_$(MEAN_TAG).geojson --out $(OUT)/risk_$(MEAN_TAG).png
	$(PYTHON) examples/compare_risk.py $(foreach d,$(DEMO_DETA),$(OUT)/risk_$(shell printf '%+.2f' $(d)).json) --out $(OUT)/risk_comparison
	$(PYTHON) examples/annual_risk.py $(foreach d,$(DEMO_DETA),$(OUT)/risk_$(shell printf '%+.2f' $(d)).json) \
	  --climatology $(GEOM)/delta-eta-climatology.json --columns=$(ANNUAL_COLUMNS) --figure --out $(OUT)/annual_risk
	@rm -f $(OUT)/record_comparison.md $(OUT)/orkoz_event.md
	@if [ -f $(GEOM)/casualties.json ]; then \
	  echo "$(PYTHON) examples/compare_record.py $(OUT)/annual_risk.json --record $(GEOM)/casualties.json --geometry $(GEOM) --out $(OUT)/record_comparison"; \
	  $(PYTHON) examples/compare_record.py $(OUT)/annual_risk.json --record $(GEOM)/casualties.json --geometry $(GEOM) --out $(OUT)/record_comparison || exit 1; \
	else echo "bogaz demo: $(GEOM) has no casualty record (casualties.json): the record comparison is skipped"; fi
	@if [ -f $(GEOM)/orkoz-event.txt ]; then $(MAKE) --no-print-directory demo-event STRAIT=$(STRAIT); \
	else echo "bogaz demo: $(GEOM) has no transient event (orkoz-event.txt): the event and its risk are skipped"; fi
	$(PYTHON) examples/demo_report.py $(OUT) --geometry $(GEOM) --mean-delta-eta $(DEMO_MEAN) --low-delta-eta $(DEMO_LOW)
	@echo "bogaz demo: look at $(OUT)/REPORT.md (figures and tables); scenario and risk files in $(OUT)/ (HDF5 + XDMF for ParaView, GeoJSON for QGIS)"

# The transient event of the demo's strait (its orkoz-event.txt) and the risk of the traffic entering during it.
demo-event:
	./$(BUILD)/solver/swe-solve --geometry $(GEOM) --resolution $(EVENT_RES) --event $(GEOM)/orkoz-event.txt --out $(OUT)/orkoz-event.h5
	for t in $(EVENT_ENTRY); do \
	  ./$(BUILD)/risk/traffic-risk --geometry $(GEOM) --scenario $(OUT)/orkoz-event.h5 --scenario-name event_orkoz --time $$t $(EVENT_RISK) --out $(OUT)/orkoz_risk_$$t.h5 > $(OUT)/orkoz_risk_$$t.txt || exit 1; \
	done
	$(PYTHON) examples/orkoz_event.py $(OUT)/orkoz-event.h5 $(foreach t,$(filter-out 0,$(EVENT_ENTRY)),$(OUT)/orkoz_risk_$(t).json) \
	  --mean $(OUT)/orkoz_risk_0.json --out $(OUT)/orkoz_event

# The Bosphorus and the Dardanelles side by side, from the two demos' results (make demo; make demo
# STRAIT=dardanelles): out/compare_straits.{md,csv,json,png}.
compare-straits:
	$(PYTHON) examples/compare_straits.py --strait bosphorus=data/bosphorus,out \
	  --strait dardanelles=data/dardanelles,out-dardanelles --out out/compare_straits

# Every test suite (benchmarks excluded: see `make bench`).
test: build
	meson test -C $(BUILD) --print-errorlogs

# Benchmarks on a release build.
bench: deps
	@[ -f build-release/build.ninja ] || meson setup --buildtype=release build-release
	ninja -C build-release
	meson test -C build-release --benchmark --print-errorlogs

clean:
	rm -rf $(BUILD) build-release $(OUT)

# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets (clang, -Dfuzz=true): every parser of user input. Run by `.ci/run`.
fuzz_args = ['-fsanitize=fuzzer']
fuzz_targets = {
  'fuzz_geojson' : bogaz_mesh_dep,
  'fuzz_options' : bogaz_mesh_dep,
  'fuzz_mesh_h5' : bogaz_mesh_dep,
  'fuzz_traffic' : bogaz_risk_dep,
  'fuzz_event' : bogaz_solver_dep,
}
foreach name, dep : fuzz_targets
  executable(name, name + '.c', dependencies : dep, c_args : fuzz_args, link_args : fuzz_args)
endforeach

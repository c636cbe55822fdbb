# SPDX-License-Identifier: GPL-3.0-or-later
# Tests of the mesh module: `meson test --suite mesh`.
test_inc = include_directories('..')
foreach t : ['test_bridge', 'test_io', 'test_locate', 'test_bosphorus', 'test_support', 'test_curve']
  exe = executable(t, t + '.c', dependencies : bogaz_mesh_dep, include_directories : test_inc)
  test(t, exe, suite : ['mesh', 'unit'], workdir : meson.current_build_dir(), timeout : 120)
endforeach
# the P2 kernels and the scenario-file format the solver, the vessel module and the tests share
foreach t : ['test_p2', 'test_scenario_io']
  exe = executable(t, t + '.c', dependencies : bogaz_mesh_dep, include_directories : test_inc)
  test(t, exe, suite : ['mesh', 'unit'], workdir : meson.current_build_dir(), timeout : 60)
endforeach

# Tool-level bad-input catalogue (needs Debian's python3 with h5py).
if python3.found()
  test('swe_mesh_cli', python3,
    args : [files('test_swe_mesh_cli.py'), swe_mesh, meson.project_source_root() / 'data'],
    suite : ['mesh', 'cli'], timeout : 300)
  # the mesh's curved walls stay within half a source cell of GSHHG's coast
  test('curved_coast', python3, args : [files('test_curved_coast.py'), swe_mesh, meson.project_source_root() / 'data' / 'bosphorus'],
       suite : ['mesh', 'cli'], timeout : 300)
  test('swe_mesh_write_error', python3,
    args : [files('test_swe_mesh_write_error.py'), swe_mesh],
    suite : ['mesh', 'cli'], timeout : 300)
  test('bosphorus_geometry', python3,
    args : [meson.project_source_root() / 'data' / 'bosphorus' / 'check_geometry.py'],
    suite : ['data'], timeout : 120)
  test('dardanelles_geometry', python3,
    args : [meson.project_source_root() / 'data' / 'bosphorus' / 'check_geometry.py',
            '--dir', meson.project_source_root() / 'data' / 'dardanelles'],
    suite : ['data'], timeout : 120)
  test('geometry_input', python3,
    args : [files('test_geometry_input.py'), meson.project_source_root() / 'data' / 'bosphorus' / 'make_geometry.py',
            meson.project_source_root() / 'data'],
    suite : ['data'], timeout : 120)
  test('bosphorus_records', python3,
    args : [files('test_bosphorus_records.py'),
            meson.project_source_root() / 'data' / 'bosphorus' / 'check_geometry.py'],
    suite : ['data'], timeout : 300)
endif

if get_option('benchmarks')
  foreach b : ['bench_mesh', 'bench_locate']
    exe = executable(b, b + '.c', dependencies : bogaz_mesh_dep, include_directories : test_inc)
    benchmark(b, exe, suite : 'mesh', timeout : 300)
  endforeach
endif

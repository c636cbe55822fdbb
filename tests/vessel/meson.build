# SPDX-License-Identifier: GPL-3.0-or-later
# Tests of the vessel module: `meson test --suite vessel`.
test_inc = include_directories('..')
foreach t : ['test_model', 'test_scenario', 'test_autopilot', 'test_autopilot_options']
  exe = executable(t, t + '.c', 'scenario_analytic.c', dependencies : bogaz_vessel_dep, include_directories : test_inc)
  test(t, exe, suite : ['vessel', 'unit'], workdir : meson.current_build_dir(), timeout : 120)
endforeach
# the current a hull feels in a two-layer scenario: the mean over her draught by layer, its rates, dead ships drifting with it
test_two_layer_current = executable('test_two_layer_current', 'test_two_layer_current.c', dependencies : bogaz_vessel_dep,
  include_directories : test_inc)
test('test_two_layer_current', test_two_layer_current, suite : ['vessel', 'unit'], workdir : meson.current_build_dir(), timeout : 120)
# lane keeping through the whole strait, in the analytic field and in a swe-solve scenario it makes;
# like check_cli it runs whole tools, so neither is in the unit suite (rerun by CI under the sanitizers)
test_transit = executable('test_transit', 'test_transit.c', 'scenario_analytic.c', dependencies : bogaz_vessel_dep,
  include_directories : test_inc)
test('test_transit', test_transit, args : [swe_solve], suite : ['vessel', 'cli'], workdir : meson.current_build_dir(),
  timeout : 300)
# the pilot's misjudged current: epsilon and tau act on the perceived current of both autopilots, the
# misjudgement is kept, and the lateral spread in the strongest currents grows with delta eta
test_perception = executable('test_perception', 'test_perception.c', dependencies : bogaz_vessel_dep,
  include_directories : test_inc)
test('test_perception', test_perception, args : [swe_solve], suite : ['vessel', 'unit'], workdir : meson.current_build_dir(),
  timeout : 300)

# currents as swe-solve writes them (the coarse sweep and the short event of tests/solver)
test_swe_current = executable('test_swe_current', 'test_swe_current.c', dependencies : bogaz_vessel_dep,
  include_directories : test_inc)
test('test_swe_current', test_swe_current, args : [swe_test_sweep[0], swe_test_event[0]], suite : ['vessel', 'unit'],
  workdir : meson.current_build_dir(), timeout : 120)

# failure runs: dead-ship drift in current and wind, blackout, steering failures, failure to turn,
# contact on the Bosphorus mesh of the coarse sweep, and the wind of the scenarios
test_failure = executable('test_failure', 'test_failure.c', 'scenario_analytic.c', dependencies : bogaz_vessel_dep,
  include_directories : test_inc)
test('test_failure', test_failure, args : [swe_test_sweep[0], swe_test_event[0]], suite : ['vessel', 'unit'],
  workdir : meson.current_build_dir(), timeout : 180)

write_scenario = executable('write_scenario', 'write_scenario.c', 'scenario_analytic.c', dependencies : bogaz_vessel_dep,
  include_directories : test_inc)
if python3.found()
  test('check_cli', python3, args : [files('check_cli.py'), vessel_turn, vessel_track, write_scenario],
    suite : ['vessel', 'cli'], workdir : meson.current_build_dir(), timeout : 120)
  test('track_report', python3, args : [files('test_track_report.py'), vessel_track, vessel_turn, write_scenario],
    suite : ['vessel', 'cli'], timeout : 300)
endif

if get_option('benchmarks')
  bench = executable('bench_vessel', 'bench_vessel.c', 'scenario_analytic.c', dependencies : bogaz_vessel_dep,
    include_directories : test_inc)
  benchmark('bench_vessel', bench, suite : 'vessel', workdir : meson.current_build_dir(), timeout : 300)
endif

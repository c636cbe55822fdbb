# SPDX-License-Identifier: GPL-3.0-or-later
# Tests of the mesh module: `meson test --suite mesh`.
test_inc = include_directories('..')
foreach t : ['test_bridge', 'test_io', 'test_locate']
  exe = executable(t, t + '.c', dependencies : bogaz_mesh_dep, include_directories : test_inc)
  test(t, exe, suite : ['mesh', 'unit'], workdir : meson.current_build_dir(), timeout : 120)
endforeach

# SPDX-License-Identifier: GPL-3.0-or-later
# solver module: shallow-water currents (P2-P1, slip walls, SNES/TS), scenario files, swe-solve.
solver_inc = include_directories('.')

bogaz_solver_lib = static_library('bogaz_solver',
  'swe.c', 'assemble.c', 'assemble_two.c', 'diagnostics.c', 'scenario_io.c', 'event.c', 'sweep.c', 'convergence.c',
  dependencies : bogaz_mesh_dep,
  # complex division inline, without libgcc's __divdc3 and its recovery of infinite and NaN results: the
  # complex-step derivatives of the two-layer element (assemble_two.c) divide finite values at every
  # quadrature point (a step whose residual or linear solve is not finite is rejected). Measured on the
  # Bosphorus at 80 m: a two-layer Jacobian 0.24-0.28 s -> 0.19-0.23 s, a residual 0.036 -> 0.023 s.
  c_args : meson.get_compiler('c').get_supported_arguments('-fcx-fortran-rules'),
)
bogaz_solver_dep = declare_dependency(link_with : bogaz_solver_lib, include_directories : solver_inc,
  dependencies : bogaz_mesh_dep)

swe_solve = executable('swe-solve', 'swe-solve.c', dependencies : bogaz_solver_dep, install : true)

# SPDX-License-Identifier: GPL-3.0-or-later
# vessel module: MMG ship model in a sampled current, standard manoeuvres, autopilots, transits.
vessel_inc = include_directories('.')

bogaz_vessel_lib = static_library('bogaz_vessel',
  'ship.c', 'mmg.c', 'current.c', 'manoeuvre.c', 'route.c', 'autopilot.c', 'transit.c', 'failure.c',
  dependencies : bogaz_mesh_dep,
)
bogaz_vessel_dep = declare_dependency(link_with : bogaz_vessel_lib, include_directories : vessel_inc,
  dependencies : bogaz_mesh_dep)

vessel_turn = executable('vessel-turn', 'vessel-turn.c', dependencies : bogaz_vessel_dep, install : true)
vessel_track = executable('vessel-track', 'vessel-track.c', dependencies : bogaz_vessel_dep, install : true)

# SPDX-License-Identifier: GPL-3.0-or-later
# risk module: traffic description, checkline distributions, propagation, casualty model, reports, traffic-risk.
risk_inc = include_directories('.')
bogaz_risk_lib = static_library('bogaz_risk',
  'traffic.c', 'density.c', 'study.c', 'failure.c', 'strait.c', 'report.c',
  dependencies : bogaz_vessel_dep,
)
bogaz_risk_dep = declare_dependency(link_with : bogaz_risk_lib, include_directories : risk_inc,
  dependencies : bogaz_vessel_dep)

traffic_risk = executable('traffic-risk', 'traffic-risk.c', dependencies : bogaz_risk_dep, install : true)

schema_version: 1
name: pinch_map
description: >
  Maximum external pull-out force of a pinch over vertex angle and friction coefficient, from
  eqs. (7)-(8), with and without suction (F_s = 1.2 N, 5.5 N maximum squeeze); the alpha_c line.
paper: "Sec. V-B, Fig. 14"
kind: pinch_map
engines: [analytic]
timing: {max_squeeze_n: 5.5}
sweep:
  vertex_angle_deg: [1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 25, 27, 29, 31, 33, 35, 37, 39, 41, 43, 45, 47, 49, 51, 53, 55, 57, 59, 61, 63, 65, 67, 69, 71, 73, 75, 77, 79, 81, 83, 85, 87, 89]
  mu: [0.05, 0.1, 0.2, 0.23, 0.3, 0.34, 0.4, 0.5, 0.58, 0.6, 0.76, 0.8, 0.9, 1.0, 1.16, 1.2]
claims:
  - pinch_map.critical_angle_deg.acrylic.water.static
  - pinch_map.critical_angle_deg.acrylic.water.dynamic
  - pinch_map.critical_angle_deg.acrylic.suction.static
  - pinch_map.critical_angle_deg.acrylic.suction.dynamic
  - pinch_map.critical_angle_deg.sandpaper.water.static
  - pinch_map.critical_angle_deg.sandpaper.water.dynamic
  - pinch_map.max_pullout_above_critical_no_suction_n
  - pinch_map.suction_holds_outside_slippery_corner
  - pinch_map.pullout_independent_of_mu_large_angle
tags: [paper, pinch, analytic]

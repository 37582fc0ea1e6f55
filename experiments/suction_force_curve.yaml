schema_version: 1
name: suction_force_curve
description: >
  The simplified suction law of eq. (5) from 0 to 10 mm, its transition distance (eq. 6) and
  blocked force, and the force each engine actually applies to a plate in front of an orifice.
  The sweep starts at 200 um, as the paper's measurements do (Sec. III-B): at contact each
  engine's contact force would mix into the measured force; F(0) = F_max is scored from eq. 5.
paper: "Sec. III-B, Fig. 5, eqs. 2-6"
kind: suction_curve
engines: [mujoco, pybullet, dart, klampt]
conditions: []
sweep:
  gap_m: {start: 0.0002, stop: 0.01, step: 0.0005}
claims:
  - suction_force_curve.max_flow_lpm
  - suction_force_curve.blocked_force_n
  - suction_force_curve.orifice_area_mm2
  - suction_force_curve.orifice_diameter_mm
  - suction_force_curve.transition_distance_m
  - suction_force_curve.force_at_transition_n
  - suction_force_curve.tangent_slope_rel_error
  - suction_force_curve.engine_force_rel_error
tags: [paper, physics]
profiles:
  quick:
    sweep: {gap_m: {start: 0.0002, stop: 0.01, step: 0.001}}
  ci:
    sweep: {gap_m: {start: 0.0002, stop: 0.01, step: 0.0025}}

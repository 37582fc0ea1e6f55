schema_version: 1
name: pvc_tube_grid
description: >
  Grasp region of a neutrally buoyant 48 mm, 110 g PVC tube on a 5 mm grid, without
  hydrodynamics, with drag, and with drag and fingertip suction; the 12 and 30 degree rays.
paper: "Sec. IV-A, Figs. 6-7"
kind: acquisition
engines: [mujoco, pybullet, dart, klampt]
object: {shape: cylinder, diameter_m: 0.048, length_m: 0.1, mass_kg: 0.110, buoyancy: neutral, material: acrylic}
conditions: [no_hydro, drag, drag_suction]
timing: {timestep_s: 0.001, close_time_s: 1.0, hold_time_s: 0.5}
# x reaches 18 cm: with drag and suction the region reaches x = 14 cm near the palm (quick
# profile, every engine), so a grid ending there would cut it (harness.scoring.truncation).
sweep:
  grid:
    x_m: {start: 0.0, stop: 0.18, step: 0.005}
    y_m: {start: 0.0, stop: 0.12, step: 0.005}
    mirror_x: true
# DART's default Dantzig solver holds only 0.8-0.9 of the set mu with two contacts on a free
# body (experiments/triangle_pinch.yaml); a grasp holds the object by many contacts, so the
# grasp trials use NSGS, which gives the set mu, at about 8x the wall time of a DART trial
# (docs/faithful_acquisition.md). Rerun with `solver: {}` to see the Dantzig numbers.
solver:
  dart: {lcp_solver: nsgs}
claims:
  - pvc_tube_grid.suction_gain_pct
  - pvc_tube_grid.drag_gain_pct
  - pvc_tube_grid.area_drag_suction_ge_drag
  - pvc_tube_grid.closing_time_s
  - pvc_tube_grid.max_fingertip_speed_ms
  - pvc_tube_grid.max_object_reynolds
  - pvc_tube_grid.ray_12deg_suction_reach
  - pvc_tube_grid.ray_30deg_suction_reach
tags: [paper, acquisition]
profiles:
  quick:
    sweep: {grid: {x_m: {start: 0.0, stop: 0.18, step: 0.02}, y_m: {start: 0.0, stop: 0.12, step: 0.02}}}
  ci:
    sweep: {grid: {x_m: {start: 0.0, stop: 0.16, step: 0.04}, y_m: {start: 0.0, stop: 0.12, step: 0.04}}}

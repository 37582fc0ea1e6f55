schema_version: 1
name: tilt_5deg
description: >
  Grasp region of a 100 g, 6 cm cylinder aligned with the grasping plane and tilted 5 degrees
  about +x, with and without suction; two-finger grasps marked.
paper: "Sec. IV-D, Fig. 11"
kind: acquisition
engines: [mujoco, pybullet, dart]
object: {shape: cylinder, diameter_m: 0.06, length_m: 0.1, mass_kg: 0.1, buoyancy: neutral, material: acrylic}
conditions: [drag, drag_suction]
timing: {timestep_s: 0.001, close_time_s: 1.0, hold_time_s: 0.5}
sweep:
  grid:
    x_m: {start: 0.0, stop: 0.14, step: 0.01}
    y_m: {start: 0.0, stop: 0.12, step: 0.01}
    mirror_x: true
    # The boundary searched from a 4 cm lattice down to 1 cm (harness.runs.sampling).
    refine: {coarse_step_m: 0.04}
  tilt_deg: [0.0, 5.0]
claims:
  - tilt_5deg.suction_gain_pct_aligned
  - tilt_5deg.suction_gain_pct_tilted
  - tilt_5deg.gain_reduced_by_tilt
  - tilt_5deg.two_finger_grasp_count_tilted
  - tilt_5deg.two_finger_grasps_near_edge
tags: [paper, acquisition]
profiles:
  quick:
    sweep:
      grid:
        x_m: {start: 0.0, stop: 0.12, step: 0.02}
        y_m: {start: 0.0, stop: 0.08, step: 0.02}
        refine: {coarse_step_m: 0.04}
  ci:
    sweep:
      grid: {x_m: {start: 0.0, stop: 0.12, step: 0.04}, y_m: {start: 0.0, stop: 0.08, step: 0.04}, refine: null}

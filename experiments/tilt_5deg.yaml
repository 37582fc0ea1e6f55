schema_version: 1
name: tilt_5deg
description: >
  Grasp region of a 100 g, 6 cm cylinder aligned with the grasping plane and tilted 5 degrees
  about +x, with and without suction; two-finger grasps marked.
paper: "Sec. IV-D, Fig. 11"
kind: acquisition
engines: [mujoco, pybullet, dart, klampt]
object: {shape: cylinder, diameter_m: 0.06, length_m: 0.1, mass_kg: 0.1, buoyancy: neutral, material: acrylic}
conditions: [drag, drag_suction]
timing: {close_time_s: 1.0, hold_time_s: 0.5}
# Not mirrored: the hand is symmetric only under a half turn about y, which maps a +5 deg tilt
# at -x onto a -5 deg tilt at +x, so the full x range is swept.
# The paper profile searches the boundary from a 4 cm lattice and grow it past the range
# wherever the region touches its edge (harness.runs.sampling), so their range only seeds the
# search. The quick and ci profiles sample a fixed 4 cm grid, wide enough that no region reaches its
# edge: x from -16 to 16 cm (the PVC tube's region reaches x = 14 cm near the palm) and y
# to 12 cm (harness.scoring.truncation scores a cut region's claims not_run).
sweep:
  grid:
    x_m: {start: -0.14, stop: 0.14, step: 0.01}
    y_m: {start: 0.0, stop: 0.12, step: 0.01}
    mirror_x: false
    # The boundary searched from a 4 cm lattice down to 1 cm (harness.runs.sampling).
    refine: {coarse_step_m: 0.04}
  tilt_deg: [0.0, 5.0]
# DART's default Dantzig solver holds only 0.8-0.9 of the set mu with two contacts on a free
# body (experiments/triangle_pinch.yaml); a grasp holds the object by many contacts, so the
# grasp trials use NSGS, which gives the set mu, at about 8x the wall time of a DART trial
# (docs/faithful_acquisition.md). Rerun with `solver: {dart: {lcp_solver: dantzig}}` for Dantzig.
solver:
  dart: {lcp_solver: nsgs}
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
      grid: {x_m: {start: -0.16, stop: 0.16, step: 0.04}, y_m: {start: 0.0, stop: 0.12, step: 0.04}, refine: null}
  ci:
    sweep:
      grid: {x_m: {start: -0.16, stop: 0.16, step: 0.04}, y_m: {start: 0.0, stop: 0.12, step: 0.04}, refine: null}

schema_version: 1
name: mass_sweep
description: >
  Grasp region of a neutrally buoyant 6 cm cylinder from 50 g to 10 kg on a 1 cm grid, with and
  without fingertip suction (drag on in both).
paper: "Sec. IV-B, Figs. 8-9"
kind: acquisition
engines: [mujoco, pybullet, dart, klampt]
object: {shape: cylinder, diameter_m: 0.06, length_m: 0.1, mass_kg: 0.1, buoyancy: neutral, material: acrylic}
conditions: [drag, drag_suction]
timing: {close_time_s: 1.0, hold_time_s: 0.5}
# The paper profile searches the boundary from a 4 cm lattice and grow it past the range
# wherever the region touches its edge (harness.runs.sampling), so their range only seeds the
# search. The quick and ci profiles sample a fixed 4 cm grid, wide enough that no region reaches its
# edge: x to 16 cm (the PVC tube's region reaches x = 14 cm near the palm) and y to 12 cm
# (harness.scoring.truncation scores a cut region's claims not_run).
sweep:
  grid:
    x_m: {start: 0.0, stop: 0.14, step: 0.01}
    y_m: {start: 0.0, stop: 0.12, step: 0.01}
    mirror_x: true
    # The boundary searched from a 4 cm lattice down to 1 cm (harness.runs.sampling).
    refine: {coarse_step_m: 0.04}
  mass_kg: [0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0]
  # Sec. IV-B: "no change" at 10 kg, along the 12 and 30 degree rays bisected to 2 mm.
  rays: {angles_deg: [12, 30], resolution_m: 0.002, max_reach_m: 0.16, mass_kg: [10.0]}
# DART's default Dantzig solver holds only 0.8-0.9 of the set mu with two contacts on a free
# body (experiments/triangle_pinch.yaml); a grasp holds the object by many contacts, so the
# grasp trials use NSGS, which gives the set mu, at about 8x the wall time of a DART trial
# (docs/faithful_acquisition.md). Rerun with `solver: {dart: {lcp_solver: dantzig}}` for Dantzig.
solver:
  dart: {lcp_solver: nsgs}
claims:
  - mass_sweep.area_no_suction_vs_mass
  - mass_sweep.area_suction_vs_mass
  - mass_sweep.suction_gain_vs_mass
  - mass_sweep.suction_gain_pct_at_10kg
  - mass_sweep.max_suction_gain_pct_above_2kg
  - mass_sweep.suction_gain_pct_at_1kg
  - mass_sweep.min_suction_gain_pct_below_1kg
  - mass_sweep.area_ratio_50g_to_100g
  - mass_sweep.suction_gain_plateau_50g_to_100g
  - mass_sweep.ray_12deg_suction_change_at_10kg
  - mass_sweep.ray_30deg_suction_change_at_10kg
tags: [paper, acquisition]
profiles:
  # The quick grid is the pump sweep's, so that the pump sweep reuses these trials.
  quick:
    sweep:
      grid: {x_m: {start: 0.0, stop: 0.2, step: 0.04}, y_m: {start: 0.0, stop: 0.12, step: 0.04}, refine: null}
      mass_kg: [0.05, 0.1, 1.0, 10.0]
  ci:
    sweep:
      grid: {x_m: {start: 0.0, stop: 0.16, step: 0.04}, y_m: {start: 0.0, stop: 0.12, step: 0.04}, refine: null}
      mass_kg: [0.1, 10.0]

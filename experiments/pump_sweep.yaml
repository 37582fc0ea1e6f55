schema_version: 1
name: pump_sweep
description: >
  Percentage gain of the grasp region with suction as the pump's blocked force and free flow are
  scaled together (the RSRX pump is 1x), against object mass, 6 cm neutrally buoyant cylinder.
paper: "Sec. IV-C, Fig. 10"
kind: acquisition
engines: [mujoco, pybullet, dart, klampt]
object: {shape: cylinder, diameter_m: 0.06, length_m: 0.1, mass_kg: 0.1, buoyancy: neutral, material: acrylic}
conditions: [drag, drag_suction]
timing: {close_time_s: 1.0, hold_time_s: 0.5}
# The paper profile searches the boundary from a 4 cm lattice and grow it past the range
# wherever the region touches its edge (harness.runs.sampling), so their range only seeds the
# search. The quick and ci profiles sample a fixed 4 cm grid, wide enough that no region reaches its
# edge: x to 20 cm (the PVC tube's region reaches x = 14 cm near the palm, the stronger
# pumps farther) and y to 12 cm (harness.scoring.truncation scores a cut region's claims
# not_run).
sweep:
  grid:
    x_m: {start: 0.0, stop: 0.14, step: 0.01}
    y_m: {start: 0.0, stop: 0.12, step: 0.01}
    mirror_x: true
    # The boundary searched from a 4 cm lattice down to 1 cm (harness.runs.sampling).
    refine: {coarse_step_m: 0.04}
  mass_kg: [0.1, 0.5, 1.0, 2.0, 5.0, 10.0]
  pump_scale: [1.0, 2.0, 5.0, 10.0]
# DART's default Dantzig solver holds only 0.8-0.9 of the set mu with two contacts on a free
# body (experiments/triangle_pinch.yaml); a grasp holds the object by many contacts, so the
# grasp trials use NSGS, which gives the set mu, at about 8x the wall time of a DART trial
# (docs/faithful_acquisition.md). Rerun with `solver: {dart: {lcp_solver: dantzig}}` for Dantzig.
solver:
  dart: {lcp_solver: nsgs}
claims:
  - pump_sweep.suction_gain_vs_pump_scale
  - pump_sweep.nonlinear_in_mass
  - pump_sweep.most_sensitive_mass_kg
  - pump_sweep.gain_at_10kg_with_strongest_pump
tags: [paper, acquisition]
profiles:
  # The quick grid is the mass sweep's: its drag and 1x-pump regions are the mass sweep's trials.
  quick:
    sweep:
      grid: {x_m: {start: 0.0, stop: 0.2, step: 0.04}, y_m: {start: 0.0, stop: 0.12, step: 0.04}, refine: null}
      mass_kg: [0.1, 1.0, 10.0]
      pump_scale: [1.0, 5.0]
  ci:
    sweep:
      grid: {x_m: {start: 0.0, stop: 0.2, step: 0.04}, y_m: {start: 0.0, stop: 0.12, step: 0.04}, refine: null}
      mass_kg: [1.0]
      pump_scale: [1.0, 5.0]

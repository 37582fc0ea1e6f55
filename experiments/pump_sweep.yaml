schema_version: 1
name: pump_sweep
description: >
  Percentage gain of the grasp region with suction as the pump's blocked force and free flow are
  scaled together (the RSRX pump is 1x), against object mass, 6 cm neutrally buoyant cylinder.
paper: "Sec. IV-C, Fig. 10"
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
  mass_kg: [0.1, 0.5, 1.0, 2.0, 5.0, 10.0]
  pump_scale: [1.0, 2.0, 5.0, 10.0]
claims:
  - pump_sweep.suction_gain_vs_pump_scale
  - pump_sweep.nonlinear_in_mass
  - pump_sweep.most_sensitive_mass_kg
  - pump_sweep.gain_at_10kg_with_strongest_pump
tags: [paper, acquisition]
profiles:
  quick:
    sweep:
      grid:
        x_m: {start: 0.0, stop: 0.12, step: 0.02}
        y_m: {start: 0.0, stop: 0.08, step: 0.02}
        refine: {coarse_step_m: 0.04}
      mass_kg: [0.1, 1.0, 10.0]
      pump_scale: [1.0, 5.0]
  ci:
    sweep:
      grid: {x_m: {start: 0.0, stop: 0.12, step: 0.04}, y_m: {start: 0.0, stop: 0.08, step: 0.04}, refine: null}
      mass_kg: [1.0]
      pump_scale: [1.0, 5.0]

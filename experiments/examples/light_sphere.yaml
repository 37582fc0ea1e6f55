# A new experiment of the kind users write, with no code: how far does fingertip suction
# reach for a light, neutrally buoyant 5 cm sphere (a float, a fruit, a sea urchin)?
schema_version: 1
name: light_sphere
description: >
  Grasp region of a neutrally buoyant 5 cm, 40 g sphere with drag only and with drag and
  fingertip suction, on a 2 cm grid.
paper: "not in the paper: an example of a user experiment"
kind: acquisition
engines: [mujoco, pybullet, dart, klampt]
object: {shape: sphere, diameter_m: 0.05, mass_kg: 0.04, buoyancy: neutral, material: acrylic}
conditions: [drag, drag_suction]
timing: {close_time_s: 1.0, hold_time_s: 0.5}
sweep:
  grid:
    x_m: {start: 0.0, stop: 0.12, step: 0.02}
    y_m: {start: 0.0, stop: 0.10, step: 0.02}
    mirror_x: true
tags: [example, acquisition]
profiles:
  quick:
    sweep: {grid: {x_m: {start: 0.0, stop: 0.12, step: 0.04}, y_m: {start: 0.0, stop: 0.08, step: 0.04}}}
  ci:
    sweep: {grid: {x_m: {start: 0.0, stop: 0.08, step: 0.08}, y_m: {start: 0.0, stop: 0.04, step: 0.04}}}

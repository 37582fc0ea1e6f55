schema_version: 1
name: friction_table
description: >
  A fingertip pad pressed on a flat acrylic or sandpaper plate with a set normal force, in air,
  water and water with suction, under a tangential force ramp: the breakaway and sliding ratios
  each engine produces when the harness holds Table I's static mu until slip and the dynamic mu
  while sliding.
paper: "Sec. V-A, Table I"
kind: friction
engines: [mujoco, pybullet, dart, klampt]
conditions: []
timing: {normal_force_n: 1.0, ramp_rate_ns: 1.0}
sweep:
  materials: [acrylic, sandpaper]
  media: [air, water, suction]
claims: []
tags: [paper, friction]

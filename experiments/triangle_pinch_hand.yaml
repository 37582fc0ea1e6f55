schema_version: 1
name: triangle_pinch_hand
description: >
  The pinch by the hand (Figs. 13-15): the two opposing rear fingers of the RSRX hand, locked
  straight, hold a neutrally buoyant triangular prism of vertex angle alpha flush on their
  distal pads; the tendon tension gives a gentle ~1 N pinch, then rises until the prism is
  ejected or the motor's cap (5.5 N at a straight finger's orifice) is reached, with and
  without suction (reaction on the fingers), with Table I's dynamic or static mu (acrylic,
  water). The squeezes are read from the engine's contacts (harness.trials.hand_pinch).
paper: "Sec. V-B, Figs. 13-15"
kind: pinch
rig: hand
engines: [mujoco, pybullet, dart, klampt]
# The prism's side and mass follow from alpha and the fingers (harness.trials.hand_pinch); its
# extrusion spans the pads.
object: {shape: prism, length_m: 0.03, buoyancy: neutral, material: acrylic}
conditions: [no_suction, suction]
# With suction the pads hold Table I's "water with suction" mu (Sec. V-A, V-B).
friction_under_suction: true
# normal_force_n and ramp_rate_ns are the ideal squeeze's (the tension's, at the orifice);
# max_squeeze_n sizes the tension cap, as Sec. II-A's 5.5 N maximum pinch with straight fingers.
timing: {normal_force_n: 1.0, ramp_rate_ns: 2.0, max_squeeze_n: 5.5}
# As in triangle_pinch: DART's Dantzig solver holds only 0.8-0.9 of the set mu in a two-sided
# pinch, NSGS the set mu. MuJoCo's contact stiffness scales with the effective mass of the bodies
# in contact, and a 26 g finger's tip has about 9 g: with the default 20 ms time constant a few N
# sink the fingertip by about 1 mm into the face, the finger tilts off flush and the prism leaves
# early (19 deg with suction: at 3.23 N measured where eq. 7 says 3.61 N); 2 ms, the adapter's
# joint-limit time constant (2 dt, MuJoCo's safe minimum), keeps the pads flush (3.612 N).
solver:
  dart: {lcp_solver: nsgs}
  mujoco: {contact_solref: [0.002, 1.0]}
# alpha at most 19.13 deg: beyond, the straight fingertips reach past the apex.
sweep:
  vertex_angle_deg: [4, 6, 8, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]
  friction_states: [static, dynamic]
claims:
  - triangle_pinch_hand.limit_angle_no_suction_deg
  - triangle_pinch_hand.limit_angle_higher_with_suction
  - triangle_pinch_hand.max_pinch_force_n
tags: [paper, pinch, hand]
profiles:
  quick:
    sweep:
      vertex_angle_deg: [8, 10, 11, 12, 14, 16, 18, 19]
      friction_states: [dynamic]
  ci:
    sweep:
      vertex_angle_deg: [8, 11, 12, 16, 18]
      friction_states: [dynamic]

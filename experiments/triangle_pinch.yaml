schema_version: 1
name: triangle_pinch
description: >
  Two opposing flat pads pinch a neutrally buoyant triangular prism of vertex angle alpha at
  about 1 N, then the squeeze rises until the prism is ejected or the 5.5 N actuator limit is
  reached, with and without suction, with Table I's static or dynamic mu (acrylic, water).
paper: "Sec. V-B, Figs. 13-15"
kind: pinch
engines: [mujoco, pybullet, dart, klampt]
object: {shape: prism, side_length_m: 0.06, length_m: 0.03, mass_kg: 0.03, buoyancy: neutral, material: acrylic}
conditions: [no_suction, suction]
# With suction the pads hold Table I's "water with suction" mu (Sec. V-A, V-B).
friction_under_suction: true
timing: {normal_force_n: 1.0, ramp_rate_ns: 2.0, max_squeeze_n: 5.5}
# The pinch is a friction-cone test on a free body held by two contacts. DART's default
# Dantzig solver (a pyramidal cone) holds only 0.8-0.9 of the set mu there: with mu = 0.20 it
# ejects at 10.5 deg where atan(mu) = 11.3 deg, whereas its one-contact breakaway is exact.
# NSGS gives the set mu (ejection at the eq. 7 limit within 0.02 N) at ~15x the step cost.
# The report's disagreement section lists these settings; rerun with
# `solver: {dart: {lcp_solver: dantzig}}` to see the Dantzig numbers.
solver:
  dart: {lcp_solver: nsgs}
sweep:
  # 1 deg steps around both eq. 7 limits (atan 0.20 = 11.3, atan 0.34 = 18.8 deg), as fine as
  # the limit-angle claims' 1 deg tolerance, so that the sweep does not decide them
  vertex_angle_deg: [4, 8, 10, 11, 12, 13, 14, 16, 17, 18, 19, 20, 25, 30, 40, 50, 60, 70, 80]
  friction_states: [static, dynamic]
claims:
  - triangle_pinch.limit_angle_no_suction_deg
  - triangle_pinch.limit_angle_higher_with_suction
  - triangle_pinch.limit_angle_increase_deg
  - triangle_pinch.squeeze_limit_rmse_dynamic_n
  - triangle_pinch.dynamic_mu_fits_better
  - triangle_pinch.dynamic_prediction_conservative
  - triangle_pinch.max_pinch_force_n
tags: [paper, pinch]
profiles:
  quick:
    sweep:
      vertex_angle_deg: [6, 9, 10, 11, 12, 14, 16, 18, 20, 25, 30, 50, 70]
  ci:
    sweep:
      vertex_angle_deg: [8, 10, 11, 12, 14, 16, 18, 20, 30]
      friction_states: [dynamic]

# Mechanical parameters of the RSRX hand that the harness needs and the URDF cannot carry.
# Stated once, here, each with its source: the paper's number, or a stated assumption where
# the paper gives none (Stuart et al., T-RO 2019; ASSUMED = not in the paper).
# Per-joint lists run proximal (j1) -> distal (j3).
schema_version: 1

tendon:
  moment_arms_m: [0.006, 0.005, 0.004]
  moment_arms_source: "ASSUMED: dowel-pin tendon routing of Fig. 3(a) at a few mm from each flexure; decreasing distally so the finger curls base first"
  closing_time_s: 1.0
  closing_time_source: "Sec. IV-A: 'the finger tendons were given a controlled speed to close the fingers completely in approximately 1 s'; Fig. 6: 'The hand is closed in 1 s'"
  servo_gain_n_per_m: 5000.0
  servo_damping_ns_per_m: 5.0
  servo_source: "ASSUMED: stiff tendon-speed servo (lag < 2 mm of the 24 mm stroke at free-closing tension), explicit-stable at dt = 1 ms for the 7 g distal phalanx"
  servo_alternative: >-
    A motor that stops advancing while stalled at the tension cap (servo 20 kN/m, preloads
    recalibrated to x0.5) was tried on 2026-12-12 and not adopted: at the paper's 5 mm PVC grid
    it gave suction gains of 27.0 / 10.7 / 3.6 % (MuJoCo / DART / PyBullet) against 33.4 /
    11.1 / 7.2 % with this ramp servo, and the fingertip speed peaks (3-5 m/s) did not fall.
  max_pinch_force_n: 5.5
  max_pinch_force_source: "Sec. II-A: 'The actuators provide approximately 5.5-N maximum pinch force'; the tension cap is sized from it with straight fingers by harness.kinematics (J^T f = tau)"

springs:
  preload_nm: [0.010, 0.015, 0.020]
  preload_source: >-
    Sec. II-A: 'Elastic bands are stretched in order to create preload at each joint, with the
    base joint having the smallest preload'. Magnitudes ASSUMED, then CALIBRATED (one common
    scale for all engines, on one claim: pvc_tube_grid.suction_gain_pct, 34 %) with
    `scripts/calibrate.py --profile paper --grid-step-m 0.02 --scales 0.5,1,2` on 2026-12-12:
    mean suction gain over the three engines 19.6 % (x0.5), 23.9 % (x1), 19.2 % (x2); x1 kept.
  stiffness_nm_per_rad: [0.015, 0.015, 0.015]
  stiffness_source: "ASSUMED: stiffness at the open pose, small next to the preload so the fingers are 'easy to close'"
  stiffness_drop_at_full_curl: 0.5
  stiffness_drop_source: "Sec. II-A: 'As each joint curls, the effective moment arm of the extension spring diminishes, reducing overall stiffness'; the 50 % drop over the joint range is ASSUMED"
  damping_nms_per_rad: [3.0e-4, 2.0e-4, 1.0e-4]
  damping_source: "ASSUMED: flexure and water damping of the joints, applied by the harness (explicit, c*dt/I < 0.2)"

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
  no_load_speed_ratio: 1.25
  no_load_speed_source: >-
    ASSUMED: the motor's no-load tendon speed is 1.25 x the nominal rate (full stroke / closing
    time, 32.1 mm/s at 1 s), i.e. the motor runs the nominal rate at 80 % of its no-load speed.
    It bounds the spool speed of the closing profile and how fast a released finger can close.
    Chosen on mechanics only: with it a 1 s stroke holds the orifice at 0.35 m/s along the free
    closing path (Sec. III-A: 'approximately 0.4 m/s'), and a base joint released late in the
    stroke closes at no more than 16.4 x 40 mm/s = 0.66 m/s. 2x would allow 1.05 m/s, 1x
    cannot shape the stroke at all (a constant rate: 0.53 m/s quasi-static, 0.72 m/s measured).
  motor_time_constant_s: 0.02
  motor_time_constant_source: "ASSUMED: mechanical time constant of a small geared DC motor (10-30 ms): the spool speed follows the profile's command as a first-order lag, and a stalled motor restarts from rest"
  closing_profile_source: >-
    harness.model.closing_profile: the spool speed is shaped over the spool's excursion so that
    the orifice moves at one constant speed along the free hand's quasi-static closing path
    (bounded by the no-load speed), the speed that completes the stroke in closing_time_s. Both
    of the paper's statements cannot hold for a constant tendon rate on this hand: shutting in
    1 s at a constant rate moves the orifice at 0.53 m/s while the base joint curls (2.95 rad of
    open pose); 0.4 m/s at a constant rate takes 1.3 s. The shaped profile keeps 1 s (stated
    twice, Sec. IV-A and Fig. 6) and 0.35 m/s quasi-static. The open pose is not moved.
  tendon_stiffness_n_per_m: 65000.0
  tendon_stiffness_source: >-
    ASSUMED: the tendon itself, about 0.3 m of 0.5 mm UHMWPE line (E about 100 GPa:
    EA / L = 65 kN/m), so that the stretch at the tension cap is 1.2 mm of the 32 mm stroke.
    harness.model.hand bounds it for the step so that omega dt <= 1 on the straight free
    finger's tendon-space inertia (72 kN/m at dt = 1 ms: not binding).
  tendon_damping_ratio: 0.5
  tendon_damping_source: "ASSUMED: half of critical damping of that tendon mode, stable for the explicit step (c dt / m = 0.95 < 2 - (omega dt)^2 / 2)"
  servo_retired: >-
    The excursion servo (5 kN/m, 5 N s/m, chasing a 1 s time ramp) was retired on 2026-12-13
    (issue 9): while a finger was blocked its lag built up to the tension cap (15.6 mm of
    stretch at 5 kN/m) and, when the contact let go, the light phalanges snapped through at
    0.3 N m: peak orifice speeds of 1.3 / 1.5 / 3.6 m/s (MuJoCo / PyBullet / DART) on the quick
    PVC grid. A real motor cannot reel in faster than its no-load speed. Its earlier
    alternative (a stalling motor at 20 kN/m, tried 2026-12-12) is retired with it: its 3.9 mm
    of stretch at the cap and its unbounded catch-up kept the same peaks.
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
  damping_source: "ASSUMED: flexure damping of the joints, applied by the harness (explicit, c*dt/I < 0.2); the water on the fingers is the finger_hydrodynamics switch (harness.model.finger_water), off as in the paper's simulation"

skin:
  # The orifice's rubber skin (Sec. II-B, Fig. 3c: "surrounded by a soft rubber skin", which
  # "helps the edge of the orifice to comply with various surfaces and provides some damping,
  # which reduces bouncing"). Active with the xacro argument skin=true: each distal pad rides
  # on a prismatic joint along its normal, and harness.model.skin applies this spring-damper.
  stiffness_n_per_m: 7900.0
  stiffness_source: >-
    ASSUMED, from mechanics: a soft silicone skin, Young's modulus E = 0.3 MPa (soft silicones
    run 0.05-1 MPa), thickness t = 2 mm (the xacro's skin_thickness_m), on the 48 mm PVC tube
    of Sec. IV-A (R = 24 mm) across the pad's width L = 16 mm. A thin layer pressed by a
    cylinder is a Winkler foundation (pressure E d(x) / t, d(x) = d - x^2 / 2R over
    |x| < sqrt(2 R d)), so F = (E / t) L (4/3) d sqrt(2 R d) = 7.01e5 N/m^1.5 x d^1.5; at the
    1 N press of a grasp d = 0.127 mm, the secant stiffness F / d = 7.9e3 N/m (tangent 1.18e4).
    The spring is linear at that value; E over 0.1-1 MPa gives 3.8e3-1.76e4 N/m
    (stiffness ~ E^(2/3)), which is why it is a sweep axis (hand.mechanics.skin_stiffness_n_per_m).
  damping_ratio: 0.1
  damping_source: >-
    ASSUMED, from the material: a soft silicone's loss factor tan(delta) is about 0.1-0.3 at
    10^2-10^3 Hz; a Kelvin-Voigt skin with loss factor eta damps the pad's mode at
    zeta = eta / 2, taken 0.1 (eta = 0.2): the "some damping" of Sec. II-B. It sets how fast
    a pad settles, never where (the resting deflection is F / k), and with it the explicit
    skin holds at 0.5 ms (harness.model.skin).

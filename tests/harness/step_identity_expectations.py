"""Recorded outcome numbers of ten acquisition trials, from the harness before issue 12's cheaper
steps (commit ae7faeb), for `test_step_identity.py`.

Recorded on the development container (2-core Intel Xeon; MuJoCo 4.0.1, pybullet 3.2.7, dartpy
6.20.0, Klamp't 0.10.1; numpy 2.4.6 on OpenBLAS 0.3.31, Haswell kernels). The engines and the
BLAS products of the harness (the tendon routing r . q, the drag's v . v and v R) fix the last
bits: another CPU whose OpenBLAS picks other kernels, or another engine release, may round
differently, and these numbers are then re-recorded from the same commit on that machine.

Since then one number was re-measured, not re-simulated: the fingertip speed is now a 10 ms
difference in the final window too (`_ContactSamples._tip_speed`), which changes
`klampt/suction_switch` alone.

`inputs_sha256` digests every engine input of the first 1500 steps in order: each
`set_joint_torques` vector, each `apply_force` (target, force, point, torque) and each
`set_pair_friction` (`inputs_digest` in the test).
"""

RECORDED_ON = {
    "blas": "OpenBLAS 0.3.31.188.0  USE64BITINT DYNAMIC_ARCH NO_AFFINITY Haswell MAX_THREADS=64",
    "cpu_flags": ("avx2", "avx512f", "amx_tile"),
    "cpu_model": "Intel(R) Xeon(R) Processor",
}
"""What the numbers depend on besides the code (`machine_fingerprint` in the test): the BLAS
build, the CPU features its DYNAMIC_ARCH dispatch chooses kernels by, and the CPU model."""

CASES = {
    "suction_switch": dict(
        condition="drag_suction", x_m=0.0, y_m=0.02, friction_under_suction=True
    ),
    "tilt_fingerwater": dict(
        condition="drag_suction", x_m=0.01, y_m=0.0, tilt_deg=20.0, finger_hydrodynamics=True
    ),
    "drag": dict(condition="drag", x_m=-0.01, y_m=0.03),
}
"""The trials: suction with the Table I friction switch; tilted, with the fingers' own drag; drag
only (the three code paths of the per-step hooks)."""

EXPECTED = {
    "mujoco/suction_switch": {
        "outcome": "power_grasp",
        "final_position_m": [-1.8742518554126835e-06, 0.021075782646807463, -2.530248949732098e-06],
        "peak_suction_n": 1.2,
        "peak_drag_n": 0.17997653856142046,
        "final_angular_speed_rads": 3.063160927045559e-05,
        "final_palm_gap_m": -0.0029279238716473713,
        "closing_time_s": 0.77,
        "peak_fingertip_speed_ms": 0.42034182255985447,
        "palm_contact": True,
        "steps": 1500,
        "finger_contacts": (3, 3, 3, 3),
        "inputs_sha256": "fda5287e583afc18cdf71ed2d4a5a73c20aa4ea861b2ab5424d8d11f4ea7989f",
    },
    "mujoco/tilt_fingerwater": {
        "outcome": "power_grasp",
        "final_position_m": [0.0009499133691139766, 0.021160938328750694, -0.007942492529223641],
        "peak_suction_n": 1.2,
        "peak_drag_n": 0.24727569994126908,
        "final_angular_speed_rads": 0.0015193979889395416,
        "final_palm_gap_m": -0.002869994968717225,
        "closing_time_s": 0.79,
        "peak_fingertip_speed_ms": 0.6425452521111498,
        "palm_contact": True,
        "steps": 1500,
        "finger_contacts": (3, 3, 3, 3),
        "inputs_sha256": "da7d220ea8224f848e726d859d510f208383a62d351c178eafc6ee1f1af15fc8",
    },
    "mujoco/drag": {
        "outcome": "power_grasp",
        "final_position_m": [0.0005519656138272171, 0.021273603654739584, 0.00023756031040097472],
        "peak_suction_n": 0.0,
        "peak_drag_n": 0.19715185475251942,
        "final_angular_speed_rads": 3.650411690485708e-05,
        "final_palm_gap_m": -0.0028134665753028025,
        "closing_time_s": 0.77,
        "peak_fingertip_speed_ms": 0.4203385639117442,
        "palm_contact": True,
        "steps": 1500,
        "finger_contacts": (3, 3, 3, 3),
        "inputs_sha256": "aac9e33fd19f964e5cb5370d263677326a2499dbdd95e4542dcb18cbfd845692",
    },
    "pybullet/suction_switch": {
        "outcome": "power_grasp",
        "final_position_m": [0.00011718311708024796, 0.02398997782270012, 3.617134981536534e-05],
        "peak_suction_n": 1.0474011035063828,
        "peak_drag_n": 0.1411885922567681,
        "final_angular_speed_rads": 4.966635644133714e-05,
        "final_palm_gap_m": -1.004647448818799e-05,
        "closing_time_s": 0.71,
        "peak_fingertip_speed_ms": 0.4295214193176814,
        "palm_contact": True,
        "steps": 1500,
        "finger_contacts": (2, 2, 2, 2),
        "inputs_sha256": "bf3342d404c5ef504ba5271fac52bf0021aefe3dacb8b548f7c023d3d9e4c0c1",
    },
    "pybullet/tilt_fingerwater": {
        "outcome": "power_grasp",
        "final_position_m": [0.02868127516837463, 0.05421756942440251, 0.005429675759828956],
        "peak_suction_n": 0.00412146417748041,
        "peak_drag_n": 0.681588218033347,
        "final_angular_speed_rads": 0.0927788735272013,
        "final_palm_gap_m": -0.018156254844026186,
        "closing_time_s": 1.0,
        "peak_fingertip_speed_ms": 0.5824104140712107,
        "palm_contact": True,
        "steps": 1500,
        "finger_contacts": (1, 1, 2, 1),
        "inputs_sha256": "9ca6c23b1536df43816531916916f54897e1a6e4b44bb56855785f1586dc7221",
    },
    "pybullet/drag": {
        "outcome": "power_grasp",
        "final_position_m": [0.0013415887244856003, 0.023979114744584938, 0.0006331127862708458],
        "peak_suction_n": 0.0,
        "peak_drag_n": 0.1998120695261708,
        "final_angular_speed_rads": 0.0017242614535796926,
        "final_palm_gap_m": -3.292673687353698e-05,
        "closing_time_s": 0.71,
        "peak_fingertip_speed_ms": 0.40394788603398357,
        "palm_contact": True,
        "steps": 1500,
        "finger_contacts": (2, 2, 2, 2),
        "inputs_sha256": "694a587059ba721038a34ba70239d7c1cd44f27b2700d3964ca813b7e12d4824",
    },
    "dart/suction_switch": {
        "outcome": "power_grasp",
        "final_position_m": [-2.0813527849182473e-15, 0.023999146763381652, 3.4770432608025145e-16],
        "peak_suction_n": 1.2,
        "peak_drag_n": 0.15386204985018884,
        "final_angular_speed_rads": 1.3975514808029811e-05,
        "final_palm_gap_m": -8.532366188203355e-07,
        "closing_time_s": 0.71,
        "peak_fingertip_speed_ms": 0.4303516445917926,
        "palm_contact": True,
        "steps": 1500,
        "finger_contacts": (3, 3, 3, 3),
        "inputs_sha256": "01d3b9cf06fe226763661e88b1fbe0491e15ab19624efdd850dac8f8263b9849",
    },
    "dart/tilt_fingerwater": {
        "outcome": "power_grasp",
        "final_position_m": [0.004170433997888519, 0.023999924673822094, 0.0016612550905992342],
        "peak_suction_n": 0.44617941161650115,
        "peak_drag_n": 0.020141776340871116,
        "final_angular_speed_rads": 9.060253052960344e-05,
        "final_palm_gap_m": -3.3403935975270804e-07,
        "closing_time_s": 0.71,
        "peak_fingertip_speed_ms": 0.38179220803566094,
        "palm_contact": True,
        "steps": 1500,
        "finger_contacts": (2, 2, 2, 2),
        "inputs_sha256": "0326182eb672b1f1a8214044fee62aeb825e9055f106167b1bf32a5b0cc53c5c",
    },
    "dart/drag": {
        "outcome": "power_grasp",
        "final_position_m": [0.0013782703034301996, 0.02399945378771146, 0.00010110503458595018],
        "peak_suction_n": 0.0,
        "peak_drag_n": 0.19664069928256245,
        "final_angular_speed_rads": 3.265037408041381e-05,
        "final_palm_gap_m": -5.602447594836579e-07,
        "closing_time_s": 0.71,
        "peak_fingertip_speed_ms": 0.43034100678108206,
        "palm_contact": True,
        "steps": 1500,
        "finger_contacts": (2, 3, 2, 2),
        "inputs_sha256": "9c66b5b6df0c332355363eb320427d32b6985a177ff69e35209c8f074ecd53eb",
    },
    "klampt/suction_switch": {
        "outcome": "power_grasp",
        "final_position_m": [0.02279292468958476, 0.02396291499319632, 0.00021749367996604896],
        "peak_suction_n": 1.2,
        "peak_drag_n": 1.2232023064148296,
        "final_angular_speed_rads": 1.1984219064369373e-05,
        "final_palm_gap_m": -3.71104128906001e-05,
        "closing_time_s": 1.26,
        # re-measured over the fixed 10 ms interval (was 1.0635334090585207, a one-step
        # difference in the final window); the trajectory is the one recorded at ae7faeb
        "peak_fingertip_speed_ms": 1.0591520742225773,
        "palm_contact": True,
        "steps": 1500,
        "finger_contacts": (1, 1, 2, 2),
        "inputs_sha256": "a966e7e4c039d41e3f672c4ebfcad1001e9a26b38e23174a62298cfa2c45db42",
    },
}

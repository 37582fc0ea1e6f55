"""`suctionbench reproduce`: every paper experiment, scored and reported.

Until the declarative experiments exist this runs what exists — the suction law of Fig. 5 and
the acquisition trial of Sec. IV (the centred 48 mm tube and one 30 cm away) in each engine —
and says plainly what it ran and what is not there yet.
"""

from __future__ import annotations

import sys

from harness.physics import SuctionModel


def reproduce(profile: str = "quick", engines=("mujoco", "pybullet", "dart"), out=None) -> int:
    """Run what exists; returns the exit code."""
    from harness.trial import AcquisitionTrial, run_acquisition

    model = SuctionModel()
    print(
        f"profile {profile}: suction law eq. (5): "
        f"delta_t = {model.transition_distance_m * 1e3:.3f} mm, "
        f"F(0) = {float(model.force(0.0)):.2f} N"
    )
    failures = 0
    for engine in engines:
        for label, x_m, expect in (("centred tube", 0.0, True), ("tube 30 cm away", 0.3, False)):
            result = run_acquisition(AcquisitionTrial(engine=engine, x_m=x_m))
            ok = result.success == expect
            failures += not ok
            print(
                f"  {engine:9s} {label:16s} -> {result.outcome:16s} "
                f"({result.wall_time_s:.1f} s wall) {'ok' if ok else 'UNEXPECTED'}"
            )
    print(
        "not there yet: the YAML experiments (pvc_tube_grid, mass_sweep, pump_sweep, tilt_5deg, "
        "triangle_pinch, pinch_map, friction_table), scoring against "
        "results/published/stuart2019.yaml and the report.",
        file=sys.stderr,
    )
    return 0 if failures == 0 else 1

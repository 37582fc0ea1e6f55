"""The paper's quantities from each experiment's trial table, per engine: one module per concern
(common, regions) and per experiment family, plus dispatch and the engines' disagreement.

May import `physics` (and numpy, pandas); nothing else of the harness, nothing above scoring."""

from suctionbench.harness.scoring.metrics.acquisition import (
    ACQUISITION_EXPERIMENTS,
    WATER_VISCOSITY_PAS,
    pump_gain_table,
)
from suctionbench.harness.scoring.metrics.common import (
    RESOLUTION_KEY,
    Metrics,
    Series,
    engine_spread,
    grid_steps_m,
    metric_key,
    reduce_series,
    scalar_metrics,
    slice_rows,
)
from suctionbench.harness.scoring.metrics.disagreement import acquisition_slices, disagreement
from suctionbench.harness.scoring.metrics.dispatch import claim_conditions, experiment_metrics
from suctionbench.harness.scoring.metrics.friction import measured_mu
from suctionbench.harness.scoring.metrics.pinch import (
    critical_angle_from_map_deg,
    initial_limit_angle_deg,
    limit_angle_deg,
    pinch_dataset,
    squeeze_limit_rmse_n,
)
from suctionbench.harness.scoring.metrics.regions import (
    cell_weights,
    drag_gain_pct,
    edge_distance_cells,
    gain_pct,
    ray_reach_m,
    region_area_m2,
    region_cells,
    region_iou,
    suction_gain_pct,
    two_finger_cells,
)
from suctionbench.harness.scoring.metrics.suction_curve import suction_inputs, suction_model_metrics

__all__ = [
    "ACQUISITION_EXPERIMENTS",
    "RESOLUTION_KEY",
    "WATER_VISCOSITY_PAS",
    "Metrics",
    "Series",
    "acquisition_slices",
    "cell_weights",
    "claim_conditions",
    "critical_angle_from_map_deg",
    "disagreement",
    "drag_gain_pct",
    "edge_distance_cells",
    "engine_spread",
    "experiment_metrics",
    "gain_pct",
    "grid_steps_m",
    "initial_limit_angle_deg",
    "limit_angle_deg",
    "measured_mu",
    "metric_key",
    "pinch_dataset",
    "pump_gain_table",
    "ray_reach_m",
    "reduce_series",
    "region_area_m2",
    "region_cells",
    "region_iou",
    "scalar_metrics",
    "slice_rows",
    "squeeze_limit_rmse_n",
    "suction_gain_pct",
    "suction_inputs",
    "suction_model_metrics",
    "two_finger_cells",
]

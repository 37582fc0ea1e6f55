"""A trial's rig, the same for every trial kind: its engine built on its scene, its suction law.

The engine comes from `adapters.make_adapter` with the trial's solver overrides (imported here,
lazily: trials sit above the adapters). The suction law is eq. (5) of Stuart et al., T-RO 2019,
for the trial's pump, scaled by `pump_scale` (the pump sweep of Fig. 10), and orifice (Fig. 4).
"""

from __future__ import annotations

from suctionbench.harness.model.scene import Scene
from suctionbench.harness.physics import Orifice, Pump, SuctionModel


def build_engine(trial, scene: Scene):
    """A fresh adapter for `trial.engine` with the overrides `trial.solver`, built on `scene`."""
    from suctionbench.adapters import make_adapter

    adapter = make_adapter(trial.engine, dict(trial.solver) or None)
    adapter.build(scene)
    return adapter


def suction_model(trial) -> SuctionModel:
    """Eq. (5)'s law for a trial's `max_flow_m3s`, `max_force_n`, `pump_scale`, d1, d2 and rho.

    `density_kgm3` is the medium's density rho of eqs. (2) and (6).
    """
    pump = Pump(trial.max_flow_m3s, trial.max_force_n).scaled(trial.pump_scale)
    orifice = Orifice(trial.orifice_diameter_m, trial.pad_width_m)
    return SuctionModel(pump, orifice, density_kgm3=trial.density_kgm3)

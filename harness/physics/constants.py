"""Physical constants shared by the force laws (Stuart et al., T-RO 2019, Sec. III-A)."""

WATER_DENSITY_KGM3 = 1000.0
"""Mass density of water, rho in eqs. (1), (2) and (6) [kg/m^3]."""

CYLINDER_DRAG_COEFFICIENT = 1.17
"""Drag coefficient of a cylinder for Re 1e4 to 1e6, C_d in eq. (1) (Sec. III-A, ref. [38])."""

FLAT_PLATE_DRAG_COEFFICIENT = 1.2
"""Drag coefficient of a finite flat plate normal to the flow, aspect ratio 1 to 5 (Hoerner,
Fluid-Dynamic Drag, 1965, Ch. 3: 1.17 square to 1.2 at 5), for a phalanx moving across its
face (`harness.model.finger_water`); not from the paper, which puts drag on the object only."""

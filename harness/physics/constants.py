"""Physical constants shared by the force laws (Stuart et al., T-RO 2019, Sec. III-A)."""

WATER_DENSITY_KGM3 = 1000.0
"""Mass density of water, rho in eqs. (1), (2) and (6) [kg/m^3]."""

CYLINDER_DRAG_COEFFICIENT = 1.17
"""Drag coefficient of a cylinder for Re 1e4 to 1e6, C_d in eq. (1) (Sec. III-A, ref. [38])."""

schema_version: 1
name: pvc_tube_grid
description: >
  Grasp region of a neutrally buoyant 48 mm, 110 g PVC tube on a 5 mm grid, without
  hydrodynamics, with drag, and with drag and fingertip suction; the 12 and 30 degree rays.
paper: "Sec. IV-A, Figs. 6-7"
kind: acquisition
engines: [mujoco, pybullet, dart, klampt]
object: {shape: cylinder, diameter_m: 0.048, length_m: 0.1, mass_kg: 0.110, buoyancy: neutral, material: acrylic}
conditions: [no_hydro, drag, drag_suction]
timing: {close_time_s: 1.0, hold_time_s: 0.5}
# The paper profile searches the boundary from a 4 cm lattice and grow it past the range
# wherever the region touches its edge (harness.runs.sampling), so their range only seeds the
# search. The quick and ci profiles sample a fixed 4 cm grid, wide enough that no region reaches its
# edge: x to 16 cm (with drag and suction the region reaches x = 14 cm near the palm) and y
# to 12 cm (harness.scoring.truncation scores a cut region's claims not_run).
sweep:
  grid:
    x_m: {start: 0.0, stop: 0.14, step: 0.005}
    y_m: {start: 0.0, stop: 0.12, step: 0.005}
    mirror_x: true
    # The boundary searched from a 4 cm lattice down to 5 mm (harness.runs.sampling); the
    # lattice also grows past the range wherever the region touches its edge.
    refine: {coarse_step_m: 0.04}
  # Sec. IV-A: the reach along the 12 and 30 degree rays of Fig. 7, bisected to 2 mm.
  rays: {angles_deg: [12, 30], resolution_m: 0.002, max_reach_m: 0.16}
# DART's default Dantzig solver holds only 0.8-0.9 of the set mu with two contacts on a free
# body (experiments/triangle_pinch.yaml); a grasp holds the object by many contacts, so the
# grasp trials use NSGS, which gives the set mu, at about 8x the wall time of a DART trial
# (docs/faithful_acquisition.md). Rerun with `solver: {dart: {lcp_solver: dantzig}}` for Dantzig.
solver:
  dart: {lcp_solver: nsgs}
claims:
  - pvc_tube_grid.suction_gain_pct
  - pvc_tube_grid.drag_gain_pct
  - pvc_tube_grid.area_drag_suction_ge_drag
  - pvc_tube_grid.closing_time_s
  - pvc_tube_grid.max_fingertip_speed_ms
  - pvc_tube_grid.max_object_reynolds
  - pvc_tube_grid.ray_12deg_suction_reach
  - pvc_tube_grid.ray_30deg_suction_reach
  - pvc_tube_grid.ray_12deg_drag_reach
  - pvc_tube_grid.ray_30deg_drag_reach
tags: [paper, acquisition]
profiles:
  quick:
    sweep: {grid: {x_m: {start: 0.0, stop: 0.16, step: 0.04}, y_m: {start: 0.0, stop: 0.12, step: 0.04}, refine: null}}
  ci:
    sweep: {grid: {x_m: {start: 0.0, stop: 0.16, step: 0.04}, y_m: {start: 0.0, stop: 0.12, step: 0.04}, refine: null}}

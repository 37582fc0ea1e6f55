# Published claims of Stuart et al., IEEE T-RO 2019, that a simulation experiment can check.
# Schema and metric vocabulary: harness/scoring/claims.py. Quotes are verbatim; " … " marks where a
# figure caption interrupts the sentence in the text. Gains are in %, their tolerances in
# percentage points. All claims are held-out validation except the one marked calibrated.
# evidence: paper_result (the paper found it; the harness reproduces it by simulation; only
# these make the headline), model_input (a number the harness takes from the paper: a check
# of its inputs), engine_fidelity (an engine honouring an input the harness sets; tolerances
# from engine physics, never from the paper's scatter).
schema_version: 1
paper:
  title: Tunable Contact Conditions and Grasp Hydrodynamics Using Gentle Fingertip Suction
  authors: [Hannah S. Stuart, Shiquan Wang, Mark R. Cutkosky]
  venue: IEEE Transactions on Robotics
  year: 2019
  doi: 10.1109/TRO.2018.2880094

claims:
  # ---------------------------------------------------------------- suction_force_curve
  - id: suction_force_curve.max_flow_lpm
    experiment: suction_force_curve
    metric: max_flow_lpm
    source: Sec. II-B
    quote: 'The system pulls 2.6 L/min of suction flow when the orifice is open and applies 1.2 N of force when clogged.'
    kind: value
    value: 2.6
    unit: L/min
    tolerance: 0.05
    tolerance_reason: Model input; half a unit of the last published digit.
    evidence: model_input
    required: true
    ci: true
    calibrated: false

  - id: suction_force_curve.blocked_force_n
    experiment: suction_force_curve
    metric: blocked_force_n
    source: Sec. II-B
    quote: 'The system pulls 2.6 L/min of suction flow when the orifice is open and applies 1.2 N of force when clogged.'
    kind: value
    value: 1.2
    unit: N
    tolerance: 0.05
    tolerance_reason: F(δ ≤ 0) = F_max is a model input; half a unit of the last published digit.
    evidence: model_input
    required: true
    ci: true
    calibrated: false

  - id: suction_force_curve.orifice_area_mm2
    experiment: suction_force_curve
    metric: orifice_area_mm2
    source: Sec. II-B
    quote: 'Given these considerations, the RSRX hand uses small centrifugal pumps (BLDC #DC40-2470) connected by flexible tubes to 21-mm² orifices at the fingertips.'
    kind: value
    value: 21.0
    unit: mm^2
    tolerance: 0.5
    tolerance_reason: Model input; half a unit of the last published digit.
    evidence: model_input
    required: true
    ci: true
    calibrated: false

  - id: suction_force_curve.orifice_diameter_mm
    experiment: suction_force_curve
    metric: orifice_diameter_mm
    source: Sec. V-A
    quote: 'While the pull-off force is consistent for the smooth fiberglass and kitchen sponge, it varies between tests on the perforated fiberglass likely due to variation in alignment between the hole pattern and the 5-mm-diameter fingertip orifice.'
    kind: value
    value: 5.0
    unit: mm
    tolerance: 0.5
    tolerance_reason: >-
      The text rounds to whole millimetres; the 21 mm² area gives d1 = 5.171 mm, which the
      model uses. Half a millimetre covers that rounding.
    evidence: model_input
    required: true
    ci: true
    calibrated: false

  - id: suction_force_curve.transition_distance_m
    experiment: suction_force_curve
    metric: transition_distance_m
    source: Sec. III-B, eq. (6)
    quote: 'The transition distance δ_t , when the suction force is $F_{\text{max}}/3$, is'
    kind: value
    value: 6.4958e-4
    unit: m
    tolerance: 6.5e-6
    tolerance_reason: >-
      1 % of the eq-6 value. It is closed form in the inputs, so the margin only absorbs the
      rounding of d1 and Q in this file.
    evidence: model_input
    required: true
    ci: true
    calibrated: false
    note: >-
      Computed with eq. (6): δ_t = sqrt(3 ρ Q_max² ln(d2/d1) / (4 π F_max)) with ρ = 1000 kg/m³,
      Q_max = 2.6 L/min = 4.3333e-5 m³/s, F_max = 1.2 N, d1 = 5.171 mm (from the 21 mm² area)
      and d2 = 16 mm. The paper gives no fingertip width, so 16 mm is this project's
      assumption. Result: δ_t = 6.4958e-4 m (0.650 mm).

  - id: suction_force_curve.force_at_transition_n
    experiment: suction_force_curve
    metric: force_at_transition_n
    source: Sec. III-B, eq. (5)-(6)
    quote: 'The transition distance δ_t , when the suction force is $F_{\text{max}}/3$, is'
    kind: value
    value: 0.4
    unit: N
    tolerance: 1.0e-6
    tolerance_reason: >-
      F(δ_t) = F_max/3 = 0.4 N holds by construction for both branches of eq. (5). Only
      floating-point rounding is allowed.
    evidence: model_input
    required: true
    ci: true
    calibrated: false

  - id: suction_force_curve.tangent_slope_rel_error
    experiment: suction_force_curve
    metric: tangent_slope_rel_error
    source: Sec. III-B
    quote: 'For a simpler model that requires less measurement, we can assume constant flow at large and intermediate distances, until the Bernoulli suction estimate becomes tangent with a line extending from the maximum suction force corresponding to blocked flow.'
    kind: threshold
    op: <=
    bound: 1.0e-6
    unit: '1'
    evidence: model_input
    required: true
    ci: true
    calibrated: false
    note: >-
      Relative mismatch between the slopes of the two eq-5 branches at δ_t. Both are
      −2 F_max / (3 δ_t) analytically.

  - id: suction_force_curve.engine_force_rel_error
    experiment: suction_force_curve
    metric: engine_force_rel_error
    source: Sec. IV-A
    quote: 'Suction flow was added between the finger and the object using (5), applied from the center of the finger-pad orifice to the closest point on the object''s surface, as in Fig. 4.'
    kind: threshold
    op: <=
    bound: 1.0e-6
    unit: '1'
    tolerance_reason: >-
      The harness computes eq. (5) once and hands the force to each engine as an external force
      on the two bodies; an engine applies an external force as given (it enters the momentum
      balance unchanged), so the force read back differs only by floating-point rounding, many
      orders of magnitude below 1e-6 F_max.
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false
    note: >-
      Max over engines and sampled gaps of |F_engine − F_model(δ)| / F_max. The engines must
      apply the shared eq-5 force; they must not approximate it.

  # ---------------------------------------------------------------- pvc_tube_grid
  - id: pvc_tube_grid.suction_gain_pct
    experiment: pvc_tube_grid
    metric: suction_gain_pct
    source: Sec. IV-A, Fig. 7
    quote: 'Suction increases the grasp region area by 34%.'
    kind: value
    value: 34.0
    unit: '%'
    tolerance: 20.0
    tolerance_reason: >-
      ±20 percentage points. The region is counted on a 5-mm grid, where one boundary cell
      pair is several % of the area. The hand model is not the paper's SimGrasp model: its
      contact model and joint stiffnesses are estimated. The paper's 34 % is one simulated
      number with no reported spread.
    evidence: paper_result
    required: true
    ci: true
    calibrated: true
    control: suction_off
    control_reason: >-
      Suction off gives a 0 % gain, 34 points from the claim. The run fails if the engine's
      pads do not seal or the eq. 5 force does not draw the tube in.
    note: >-
      Calibration target. The hand model's one fitted parameter, a common scale on the three
      spring preloads (hand_description/mechanics.yaml), was chosen on this claim with
      scripts/calibrate.py, the same value for every engine; so this claim is calibration, not
      agreement. All other claims are held-out validation. Scored in CI. At the CI
      profile's 4 cm grid a mirrored cell pair (32 cm²) is 13 % or
      more of a region, so the CI verdict is coarse; a CI failure is recorded in
      results/baselines/ci.json as an expected failure with its number, and the quick and paper
      profiles score it on finer grids.

  - id: pvc_tube_grid.drag_gain_pct
    experiment: pvc_tube_grid
    metric: drag_gain_pct
    source: Sec. IV-A, Fig. 7
    quote: 'Fluid drag on the object is necessary to match the grasp regions found experimentally and increases the grasp region.⁵'
    kind: trend
    direction: positive
    unit: '%'
    evidence: paper_result
    required: true
    ci: true
    calibrated: false
    control: drag_off
    control_reason: >-
      Drag off makes the drag region the no-hydrodynamics one: 0 % gain, which a strict
      positive trend fails. The run fails if drag pushes the tube out of the hand as often as
      it carries it in.
    note: >-
      100 (A_drag / A_no_hydrodynamics − 1). The paper gives no size for this effect, so a
      coarse grid may not resolve it. Scored in CI: every paper result of an
      acquisition experiment is scored at the CI profile, so that CI shows what it decides and
      what it does not.

  - id: pvc_tube_grid.area_drag_suction_ge_drag
    experiment: pvc_tube_grid
    metric: area_drag_suction_m2
    source: Sec. IV-A, Fig. 7
    quote: 'Suction increases the grasp region area by 34%.'
    kind: ordering
    op: '>'
    other_metric: area_drag_m2
    unit: m^2
    evidence: paper_result
    required: true
    ci: true
    calibrated: false
    control: suction_off
    control_reason: >-
      Suction off makes the suction slices the drag-only ones, so any gain is 0 and the claim,
      which needs suction to enlarge the region by more than one cell pair, fails; it fails in
      the run too if the engine's suction never pulls the tube into the hand (a pad that does
      not seal, a force that does not reach the object).
    note: >-
      Strict: the paper says suction increases the region, so equal areas (a 0 %
      gain) fail; the claim was '>=' until then. The id keeps its old name, which
      experiments/pvc_tube_grid.yaml and earlier runs refer to.

  - id: pvc_tube_grid.closing_time_s
    experiment: pvc_tube_grid
    metric: closing_time_s
    source: Sec. IV-A
    quote: 'In simulation, the finger tendons were given a controlled speed to close the fingers completely in $\approx 1~\rm s.$'
    kind: value
    value: 1.0
    unit: s
    tolerance: 0.2
    tolerance_reason: The paper says "≈ 1 s". ±20 % allows for the hand settling on the object.
    evidence: model_input
    required: true
    ci: true
    calibrated: false

  - id: pvc_tube_grid.max_fingertip_speed_ms
    experiment: pvc_tube_grid
    metric: max_fingertip_speed_ms
    source: Sec. III-A
    quote: 'In the application … of robotic grasping, where the fingertips move at a maximum speed of approximately 0.4 m/s relative to the palm and object sizes are usually at the 1–20-cm scale, Reynolds numbers will typically fall within or below this moderate range.'
    kind: value
    value: 0.4
    unit: m/s
    tolerance: 0.15
    tolerance_reason: >-
      The paper says "approximately", and the value describes the real hand. The simulated
      speed follows from the ≈ 1 s closing schedule and the finger geometry.
    evidence: model_input
    required: false
    ci: true
    calibrated: false
    note: >-
      Not required. This is an approximate description of the hardware, not a result. Read on
      the empty hand's closing (the trials no finger touched), like closing_time_s; the
      grid's 95th percentile and maximum, contacts included, are reported beside it as
      fingertip_speed_p95_ms and fingertip_speed_max_ms.

  - id: pvc_tube_grid.max_object_reynolds
    experiment: pvc_tube_grid
    metric: max_object_reynolds
    source: Sec. III-A
    quote: 'In the application … of robotic grasping, where the fingertips move at a maximum speed of approximately 0.4 m/s relative to the palm and object sizes are usually at the 1–20-cm scale, Reynolds numbers will typically fall within or below this moderate range.'
    kind: threshold
    op: <=
    bound: 1.0e+6
    unit: '1'
    evidence: model_input
    required: false
    ci: true
    calibrated: false
    note: >-
      Peak Re = ρ v D / μ_water of the object. It checks that the constant C_d = 1.17 is
      used where the paper says it is valid. Not required, because below Re 1e4 the paper
      accepts that drag is underestimated.

  - id: pvc_tube_grid.ray_12deg_suction_reach
    experiment: pvc_tube_grid
    metric: ray_reach_drag_suction_12deg_m
    source: Sec. IV-A, Fig. 7
    quote: 'two vectors, corresponding to 12° and 30° measured anticlockwise from the palm as shown in Fig. 7, were chosen for more detailed investigation of the effects of suction flow.'
    kind: ordering
    op: '>'
    other_metric: ray_reach_drag_12deg_m
    unit: m
    required: true
    ci: true
    calibrated: false
    control: suction_off
    control_reason: >-
      Suction off gives both rays the same reach. The run fails unless suction extends the 12°
      reach by more than the bisection's last bracket (1.25 mm).
    evidence: paper_result
    note: >-
      Reach of the region along the 12° ray, bisected to 2 mm (sweep.rays), with drag +
      suction vs drag only. Strict: suction must extend the reach by at least one bisection
      step, the effect the paper probed along the rays. Required: the reach is bisected to
      2 mm at every profile, which decides
      suction's effect; the CI grid's cells on the ray, 4 cm apart, could not.

  - id: pvc_tube_grid.ray_30deg_suction_reach
    experiment: pvc_tube_grid
    metric: ray_reach_drag_suction_30deg_m
    source: Sec. IV-A, Fig. 7
    quote: 'two vectors, corresponding to 12° and 30° measured anticlockwise from the palm as shown in Fig. 7, were chosen for more detailed investigation of the effects of suction flow.'
    kind: ordering
    op: '>'
    other_metric: ray_reach_drag_30deg_m
    unit: m
    required: true
    ci: true
    calibrated: false
    control: suction_off
    control_reason: >-
      Suction off gives both rays the same reach. The run fails unless suction extends the 30°
      reach by more than the bisection's last bracket (1.25 mm).
    evidence: paper_result
    note: >-
      Reach of the region along the 30° ray, bisected to 2 mm (sweep.rays), with drag +
      suction vs drag only. Strict: suction must extend the reach by at least one bisection
      step, the effect the paper probed along the rays. Required: the reach is bisected to
      2 mm at every profile, which decides
      suction's effect; the CI grid's cells on the ray, 4 cm apart, could not.

  - id: pvc_tube_grid.ray_12deg_drag_reach
    experiment: pvc_tube_grid
    metric: ray_reach_drag_12deg_m
    source: Sec. IV-A, Fig. 7
    quote: 'Fluid drag on the object is necessary to match the grasp regions found experimentally and increases the grasp region.'
    kind: ordering
    op: '>'
    other_metric: ray_reach_none_12deg_m
    unit: m
    required: true
    ci: true
    calibrated: false
    control: drag_off
    control_reason: >-
      Drag off gives the drag ray the no-hydrodynamics reach. The run fails unless drag
      extends the 12° reach by more than one bisection bracket.
    evidence: paper_result
    note: >-
      Reach along the 12° ray, bisected to 2 mm, with drag vs without hydrodynamics.
      Strict: drag must extend the reach by at least one bisection step.

  - id: pvc_tube_grid.ray_30deg_drag_reach
    experiment: pvc_tube_grid
    metric: ray_reach_drag_30deg_m
    source: Sec. IV-A, Fig. 7
    quote: 'Fluid drag on the object is necessary to match the grasp regions found experimentally and increases the grasp region.'
    kind: ordering
    op: '>'
    other_metric: ray_reach_none_30deg_m
    unit: m
    required: true
    ci: true
    calibrated: false
    control: drag_off
    control_reason: >-
      Drag off gives the drag ray the no-hydrodynamics reach. The run fails unless drag
      extends the 30° reach by more than one bisection bracket.
    evidence: paper_result
    note: >-
      Reach along the 30° ray, bisected to 2 mm, with drag vs without hydrodynamics.
      Strict: drag must extend the reach by at least one bisection step.

  # ---------------------------------------------------------------- mass_sweep
  # Not scored: "at this mass, maximum drag becomes an order of magnitude greater than object
  # inertia" (Sec. IV-B). The paper defines neither "object inertia" (m a at which instant, in
  # which direction?) nor "maximum drag" (over the closing, or the hold?), so no number from
  # the trials decides it, and a ratio of peaks would be decided by the contact impulses of
  # the fingers' strike, not by the hydrodynamics the sentence is about. The plateau it
  # explains is scored (area_ratio_50g_to_100g, suction_gain_plateau_50g_to_100g).
  - id: mass_sweep.area_no_suction_vs_mass
    experiment: mass_sweep
    metric: area_no_suction_m2_vs_mass
    source: Sec. IV-B, Figs. 8-9
    quote: 'The lightest object (blue) produces the largest overall grasp region, both with and without suction.'
    kind: trend
    direction: non_increasing
    unit: m^2
    tolerance: 2.0e-4
    tolerance_reason: >-
      One mirrored pair of 1-cm cells (2 × 1e-4 m²) per mass step. The paper notes that the
      region at intermediate mass is irregular.
    evidence: paper_result
    required: true
    ci: true
    calibrated: false
    control: mass_reversed
    control_reason: >-
      With the mass axis reversed a region that shrinks with mass grows with it, which fails
      unless the areas are equal within one cell pair (then the claim held without mass
      mattering, and is not discriminating). The run fails if a heavier cylinder is acquired
      from more places.
    note: >-
      The simulated value is the largest successive area increase as mass grows. Scored in
      CI: every paper result of an acquisition experiment is scored at the CI profile,
      so that CI shows what it decides and what it does not. The CI sweep has two masses (0.1
      and 10 kg): one step.

  - id: mass_sweep.area_suction_vs_mass
    experiment: mass_sweep
    metric: area_suction_m2_vs_mass
    source: Sec. IV-B, Figs. 8-9
    quote: 'The lightest object (blue) produces the largest overall grasp region, both with and without suction.'
    kind: trend
    direction: non_increasing
    unit: m^2
    tolerance: 2.0e-4
    tolerance_reason: One mirrored pair of 1-cm cells (2 × 1e-4 m²) per mass step.
    evidence: paper_result
    required: true
    ci: true
    calibrated: false
    control: mass_reversed
    control_reason: >-
      As area_no_suction_vs_mass, with suction: reversed, a shrinking region grows and the
      claim fails unless nothing changed with mass.
    note: >-
      Scored in CI: every paper result of an acquisition experiment is scored at the
      CI profile, so that CI shows what it decides and what it does not. The CI sweep has two
      masses (0.1 and 10 kg): one step.

  - id: mass_sweep.suction_gain_vs_mass
    experiment: mass_sweep
    metric: suction_gain_pct_vs_mass
    source: Fig. 9
    quote: 'As a cylindrical object increases in mass, but remains the same size, the influence of suction on grasp region diminishes.'
    kind: trend
    direction: non_increasing
    non_strict_reason: >-
      The quote's "increases" is said of the mass, the swept variable; the claim is that the
      gain diminishes, which can plateau at zero above 2 kg (Fig. 9), so the trend is
      non-increasing.
    unit: '%'
    tolerance: 5.0
    tolerance_reason: >-
      5 percentage points per mass step. A gain is a ratio of two grid counts, and the
      1-kg region is irregular (Sec. IV-B).
    evidence: paper_result
    required: false
    ci: true
    calibrated: false
    control: mass_reversed
    control_reason: >-
      Reversed, a gain that fades with mass grows with it and fails; a gain that stays flat
      within one cell's gain holds either way and is not discriminating.
    note: >-
      Not required. The gain is noisy at intermediate masses, and the pump sweep finds those
      masses the most sensitive. Scored in CI: every paper result of an acquisition
      experiment is scored at the CI profile, so that CI shows what it decides and what it does
      not. The CI sweep has two masses (0.1 and 10 kg): one step.

  - id: mass_sweep.suction_gain_pct_at_10kg
    experiment: mass_sweep
    metric: suction_gain_pct_at_10kg
    source: Sec. IV-B, Fig. 8
    quote: 'The 10-kg object (black) sees no change in the grasp region with the addition of suction.'
    kind: value
    value: 0.0
    unit: '%'
    tolerance: 5.0
    tolerance_reason: >-
      ±5 percentage points, about one boundary cell pair of the 10-kg region on the 1-cm
      grid.
    evidence: paper_result
    required: true
    ci: true
    calibrated: false
    control: suction_x10
    control_reason: >-
      Sec. IV-C: aggressive suction is what extends the region of the most massive objects.
      With the pump ten times stronger (Fig. 10's largest) the 10 kg gain must leave the no-
      change band; if it stays within it, the grid cannot tell suction from none at 10 kg and
      the pass is not evidence. The run fails if the RSRX pump already moves a 10 kg cylinder.
    note: >-
      Scored in CI. At the CI profile's 4 cm grid a
      mirrored cell pair (32 cm²) is 13 % or more of a region, so the CI verdict is coarse; a CI
      failure is recorded in results/baselines/ci.json as an expected failure with its number,
      and the quick and paper profiles score it on finer grids.

  - id: mass_sweep.max_suction_gain_pct_above_2kg
    experiment: mass_sweep
    metric: max_suction_gain_pct_above_2kg
    source: Fig. 9
    quote: 'For this implementation, suction has no notable effect over $2\ kg$.'
    kind: threshold
    op: <=
    bound: 10.0
    unit: '%'
    tolerance_reason: >-
      "No notable effect" is read as at most 10 % gain (twice the ±5 pp "no change" band at
      10 kg), since masses just above 2 kg still show a residual gain in Fig. 9.
    evidence: paper_result
    required: true
    ci: true
    calibrated: false
    control: suction_x10
    control_reason: >-
      With the pump ten times stronger the gain above 2 kg must exceed 10 % (Sec. IV-C); if it
      does not, the claim holds whatever suction does. The run fails if the RSRX pump moves
      the heavy cylinders.
    note: >-
      The maximum gain over swept masses > 2 kg. Scored in CI: every paper result of
      an acquisition experiment is scored at the CI profile, so that CI shows what it decides
      and what it does not. The CI sweep has only 10 kg above 2 kg, so at CI this is the 10 kg
      gain on the 4 cm grid; the masses near 2 kg are scored at the quick and paper profiles.

  - id: mass_sweep.suction_gain_pct_at_1kg
    experiment: mass_sweep
    metric: suction_gain_pct_at_1kg
    source: Sec. IV-B, Fig. 8
    quote: 'The intermediate mass … (red) sees a substantial increase in the grasp region with suction.'
    kind: threshold
    op: '>='
    bound: 10.0
    unit: '%'
    tolerance_reason: '"Substantial" is read as at least 10 % gain, twice the ±5 pp "no change" band.'
    evidence: paper_result
    required: true
    ci: true
    calibrated: false
    control: suction_off
    control_reason: >-
      Suction off gives 0 % at 1 kg. The run fails unless the 1 kg region grows by at least 10
      % plus one cell's gain.
    note: >-
      Scored in CI: every paper result of an acquisition experiment is scored at the
      CI profile, so that CI shows what it decides and what it does not. The CI sweep has no 1
      kg mass (0.1 and 10 kg only), so the CI row is not run and the baseline records that as an
      expected failure: CI does not decide this claim.

  - id: mass_sweep.min_suction_gain_pct_below_1kg
    experiment: mass_sweep
    metric: min_suction_gain_pct_below_1kg
    source: Sec. IV-B, Fig. 9
    quote: 'The effect of suction is substantial when the object mass is below 2 kg, a range that captures many relevant objects for humanoid grasping.'
    kind: threshold
    op: '>='
    bound: 10.0
    unit: '%'
    tolerance_reason: >-
      "Substantial" is read as at least 10 % gain. It is applied to masses below 1 kg
      rather than below 2 kg, because the gain must fade to "not notable" at 2 kg.
    evidence: paper_result
    required: true
    ci: true
    calibrated: false
    control: suction_off
    control_reason: >-
      Suction off gives 0 % below 1 kg. The run fails unless every light mass gains at least
      10 % plus one cell's gain.
    note: >-
      Scored in CI. At the CI profile's 4 cm grid a
      mirrored cell pair (32 cm²) is 13 % or more of a region, so the CI verdict is coarse; a CI
      failure is recorded in results/baselines/ci.json as an expected failure with its number,
      and the quick and paper profiles score it on finer grids.

  - id: mass_sweep.area_ratio_50g_to_100g
    experiment: mass_sweep
    metric: area_ratio_50g_to_100g
    source: Sec. IV-B, Fig. 9
    quote: 'The overall grasp region of the hand, and attractive effect due to suction, plateaus for objects less than 100 g; at this mass, maximum drag becomes an order of magnitude greater than object inertia.'
    kind: value
    value: 1.0
    unit: '1'
    tolerance: 0.1
    tolerance_reason: >-
      ±10 %, a few boundary cells of a region of order 100 cells on the 1-cm grid. The hand
      model differs from SimGrasp.
    evidence: paper_result
    required: true
    ci: true
    calibrated: false
    control: mass_reversed
    control_reason: >-
      Reversed, the 50 g and 100 g slots hold the two heaviest cylinders, whose regions differ
      if mass matters at all there; a ratio of 1 in both says the grid does not resolve mass.
      The run fails if the lighter cylinder is acquired from more or fewer places than the 100
      g one by over 10 %.
    note: >-
      Ratio of the no-suction region areas at 50 g and 100 g. Scored in CI: every
      paper result of an acquisition experiment is scored at the CI profile, so that CI shows
      what it decides and what it does not. The CI sweep has no 50 g mass, so the CI row is not
      run and the baseline records that as an expected failure: CI does not decide this claim.

  - id: mass_sweep.suction_gain_plateau_50g_to_100g
    experiment: mass_sweep
    metric: suction_gain_pct_diff_50g_to_100g
    source: Sec. IV-B, Fig. 9
    quote: 'The overall grasp region of the hand, and attractive effect due to suction, plateaus for objects less than 100 g; at this mass, maximum drag becomes an order of magnitude greater than object inertia.'
    kind: value
    value: 0.0
    unit: '%'
    tolerance: 5.0
    tolerance_reason: ±5 percentage points, the same "no change" band as at 10 kg.
    evidence: paper_result
    required: false
    ci: true
    calibrated: false
    control: mass_reversed
    control_reason: >-
      Reversed, the compared gains are those of the two heaviest cylinders; the claim must
      then fail unless suction's gain does not depend on mass anywhere.
    note: >-
      gain(50 g) − gain(100 g). Not required: it is a difference of two grid-count ratios, and
      the paper warns that flows induced by finger motion, which it does not model, matter most
      for light objects. Scored in CI: every paper result of an acquisition
      experiment is scored at the CI profile, so that CI shows what it decides and what it does
      not. The CI sweep has no 50 g mass, so the CI row is not run.

  - id: mass_sweep.ray_12deg_suction_change_at_10kg
    experiment: mass_sweep
    metric: ray_reach_suction_change_12deg_at_10kg_m
    source: Sec. IV-B, Fig. 8
    quote: 'The 10-kg object (black) sees no change in the grasp region with the addition of suction.'
    kind: threshold
    op: '<='
    bound: 0.002
    unit: m
    required: true
    ci: true
    calibrated: false
    control: suction_x10
    control_reason: >-
      With the pump ten times stronger (Sec. IV-C, Fig. 10) the 10 kg reach along 12° must
      change by more than one bisection bracket; otherwise the ray cannot see suction at 10 kg
      and the pass is not evidence. The run fails if the RSRX pump extends the 10 kg reach.
    evidence: paper_result
    note: >-
      |reach with suction - reach without| along the 12° ray at 10 kg, each bisected to
      2 mm (sweep.rays): "no change" within the resolution of the bisection.

  - id: mass_sweep.ray_30deg_suction_change_at_10kg
    experiment: mass_sweep
    metric: ray_reach_suction_change_30deg_at_10kg_m
    source: Sec. IV-B, Fig. 8
    quote: 'The 10-kg object (black) sees no change in the grasp region with the addition of suction.'
    kind: threshold
    op: '<='
    bound: 0.002
    unit: m
    required: true
    ci: true
    calibrated: false
    control: suction_x10
    control_reason: >-
      As the 12° ray: with the pump ten times stronger the 30° reach at 10 kg must change by
      more than one bisection bracket.
    evidence: paper_result
    note: >-
      |reach with suction - reach without| along the 30° ray at 10 kg, each bisected to
      2 mm (sweep.rays): "no change" within the resolution of the bisection.

  # ---------------------------------------------------------------- pump_sweep
  - id: pump_sweep.suction_gain_vs_pump_scale
    experiment: pump_sweep
    metric: suction_gain_pct_vs_pump_scale
    source: Sec. IV-C, Fig. 10
    quote: 'As expected, increasing the pump flow rate and maximum pressure improves the influence of suction.'
    kind: trend
    direction: increasing
    unit: '%'
    evidence: paper_result
    required: true
    ci: true
    calibrated: false
    control: suction_off
    control_reason: >-
      Suction off gives 0 % at every pump scale: no step up, which the strict trend fails. The
      run fails if a stronger pump does not enlarge the mass-averaged region by more than one
      cell's gain.
    note: >-
      The simulated value is the smallest successive step of the mass-averaged gain as the pump
      scale grows. The CI sweep has one mass (1 kg) and the scales 1 and 5. Scored in CI.
      At the CI profile's 4 cm grid a mirrored cell pair
      (32 cm²) is 13 % or more of a region, so the CI verdict is coarse; a CI failure is
      recorded in results/baselines/ci.json as an expected failure with its number, and the
      quick and paper profiles score it on finer grids.

  - id: pump_sweep.nonlinear_in_mass
    experiment: pump_sweep
    metric: sensitivity_vs_mass_linear_r2
    source: Sec. IV-C, Fig. 10
    quote: 'However, this change is not linear with object mass.'
    kind: threshold
    op: <=
    bound: 0.9
    unit: '1'
    tolerance_reason: >-
      R² ≤ 0.9 for a straight-line fit of sensitivity vs mass. A peaked curve, as in
      Fig. 10, fits a line poorly.
    evidence: paper_result
    required: false
    ci: true
    calibrated: false
    control: suction_off
    control_reason: >-
      Suction off leaves no sensitivity to fit. The run fails if the sensitivity is linear in
      mass (r² above 0.9).
    note: >-
      Sensitivity = d(gain)/d(pump scale) per mass (least squares over scales). Not required:
      this project, not the paper, defines the nonlinearity measure. Scored in CI:
      every paper result of an acquisition experiment is scored at the CI profile, so that CI
      shows what it decides and what it does not. The CI sweep has one mass (1 kg), so the CI
      row is not run.

  - id: pump_sweep.most_sensitive_mass_kg
    experiment: pump_sweep
    metric: most_sensitive_mass_kg
    source: Sec. IV-C, Fig. 10
    quote: 'Cylinders with intermediate masses (500 g–2 kg) are most sensitive to changing suction parameters.'
    kind: range
    low: 0.5
    high: 2.0
    unit: kg
    evidence: paper_result
    required: true
    ci: true
    calibrated: false
    control: suction_off
    control_reason: >-
      Suction off makes every mass equally insensitive, and the first mass, 0.1 kg, the most
      sensitive: outside [0.5, 2] kg. The run fails if the light or the heavy cylinders
      respond most to the pump.
    note: >-
      The mass with the largest sensitivity d(gain)/d(pump scale). The swept masses must include
      points inside [0.5, 2] kg and on both sides of it. Scored in CI: every paper
      result of an acquisition experiment is scored at the CI profile, so that CI shows what it
      decides and what it does not. The CI sweep has one mass (1 kg), so the CI row is not run
      and the baseline records that as an expected failure: CI does not decide this claim.

  - id: pump_sweep.gain_at_10kg_with_strongest_pump
    experiment: pump_sweep
    metric: suction_gain_pct_at_10kg_max_scale
    source: Sec. IV-C
    quote: 'Intuitively, aggressive suction will be needed to extend the grasp region of the most massive objects.'
    kind: trend
    direction: positive
    unit: '%'
    evidence: paper_result
    required: false
    ci: true
    calibrated: false
    control: suction_off
    control_reason: >-
      Suction off gives 0 % at 10 kg. The run fails unless the strongest pump enlarges the 10
      kg region by more than one cell pair.
    note: >-
      Gain at 10 kg with the largest pump scale in the sweep. Not required: the paper gives no
      Fig. 10 scale at which this appears. Scored in CI: every paper result of an
      acquisition experiment is scored at the CI profile, so that CI shows what it decides and
      what it does not. The CI sweep has no 10 kg mass, so the CI row is not run.

  # ---------------------------------------------------------------- tilt_5deg
  - id: tilt_5deg.suction_gain_pct_aligned
    experiment: tilt_5deg
    metric: suction_gain_pct_aligned
    source: Sec. IV-D, Fig. 11
    quote: 'The boundary of the acquisition region is evidently larger with suction flow, both for the aligned and slightly misaligned initial conditions.'
    kind: trend
    direction: positive
    unit: '%'
    evidence: paper_result
    required: true
    ci: true
    calibrated: false
    control: suction_off
    control_reason: >-
      Suction off gives 0 %. The run fails unless suction enlarges the aligned region by more
      than one cell pair.
    note: >-
      Scored in CI. At the CI profile's 4 cm grid a
      mirrored cell pair (32 cm²) is 13 % or more of a region, so the CI verdict is coarse; a CI
      failure is recorded in results/baselines/ci.json as an expected failure with its number,
      and the quick and paper profiles score it on finer grids.

  - id: tilt_5deg.suction_gain_pct_tilted
    experiment: tilt_5deg
    metric: suction_gain_pct_tilted
    source: Sec. IV-D, Fig. 11
    quote: 'The boundary of the acquisition region is evidently larger with suction flow, both for the aligned and slightly misaligned initial conditions.'
    kind: trend
    direction: positive
    unit: '%'
    evidence: paper_result
    required: true
    ci: true
    calibrated: false
    control: suction_off
    control_reason: >-
      Suction off gives 0 %. The run fails unless suction enlarges the tilted region by more
      than one cell pair.
    note: >-
      The tilted gain is smaller than the aligned one, so a coarse grid may not resolve it.
      Scored in CI: every paper result of an acquisition experiment is scored at the
      CI profile, so that CI shows what it decides and what it does not.

  - id: tilt_5deg.gain_reduced_by_tilt
    experiment: tilt_5deg
    metric: suction_gain_pct_tilted
    source: Sec. IV-D, Fig. 11
    quote: 'The effect of suction flow on the grasp region reduces with rotational misalignment.'
    kind: ordering
    op: <
    other_metric: suction_gain_pct_aligned
    unit: '%'
    evidence: paper_result
    required: true
    ci: true
    calibrated: false
    control: tilt_off
    control_reason: >-
      Tilt off makes the tilted regions the aligned ones: equal gains, which the strict
      ordering fails. The run fails unless the tilt lowers the gain by more than one cell's
      gain.
    note: >-
      Scored in CI: every paper result of an acquisition experiment is scored at the
      CI profile, so that CI shows what it decides and what it does not. Strict: the
      paper says the effect reduces, so an equal gain fails; the claim was '<=' until then.

  - id: tilt_5deg.two_finger_grasp_count_tilted
    experiment: tilt_5deg
    metric: two_finger_grasp_count_tilted
    source: Sec. IV-D, Fig. 11
    quote: 'Interestingly, for the perturbed initial conditions, the grasp can evolve to a stable asymmetric two-fingered grasp, highlighted with red asterisks and visualized in the inset in Fig. 7.'
    kind: threshold
    op: '>='
    bound: 1.0
    unit: count
    evidence: paper_result
    required: false
    ci: true
    calibrated: false
    control: tilt_off
    control_reason: >-
      Tilt off gives the aligned cylinder's two-finger grasps; if it has as many, tilt did not
      make them and the pass is not evidence. The run fails if the tilted cylinder never
      settles between two fingers.
    note: >-
      Not required. Two-finger grasps appear only at a few edge cells and depend on the contact
      details of the hand model. Scored in CI: every paper result of an acquisition
      experiment is scored at the CI profile, so that CI shows what it decides and what it does
      not.

  - id: tilt_5deg.two_finger_grasps_near_edge
    experiment: tilt_5deg
    metric: two_finger_grasp_mean_edge_distance_cells
    source: Sec. IV-D, Fig. 11
    quote: 'These cases tend to occur near the edges of the acquisition region.'
    kind: threshold
    op: <=
    bound: 2.0
    unit: cells
    tolerance_reason: '"Near the edges" is read as within two grid cells of the region boundary, on average.'
    evidence: paper_result
    required: false
    ci: true
    calibrated: false
    control: tilt_off
    control_reason: >-
      Tilt off gives the aligned cylinder's two-finger grasps; the pass is evidence only if
      they are not near the edge too, or absent. The run fails if the tilted two-finger grasps
      lie deep inside the region.
    note: >-
      Mean distance, in grid cells, from each two-finger grasp cell to the nearest cell outside
      the acquisition region. It is not run when there are no two-finger grasps. Not required,
      for the same reason as the count. Scored in CI: every paper result of an
      acquisition experiment is scored at the CI profile, so that CI shows what it decides and
      what it does not.

  # ---------------------------------------------------------------- triangle_pinch
  - id: triangle_pinch.limit_angle_no_suction_deg
    experiment: triangle_pinch
    metric: limit_angle_no_suction_deg
    source: Sec. V-B, Fig. 15
    quote: 'Without suction, the transition from maximum successful grasp force to failure is sudden and occurs between the corresponding estimated critical angles α_c for the dynamic and static coefficients of friction.'
    kind: range
    low: 11.31
    high: 18.78
    unit: deg
    tolerance: 1.0
    tolerance_reason: >-
      The fixture sets Table I's μ for acrylic in water; an engine honouring it ejects the prism
      at α = atan μ, inside [atan 0.20, atan 0.34]. An exact Coulomb cone adds no error of its
      own, so the 1° band is the resolution of the measurement, the vertex-angle step of the
      sweep (1-2° at the CI and quick profiles, 1° at the paper profile).
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false
    note: >-
      Bounds are atan(0.20) = 11.31° and atan(0.34) = 18.78°: the Table I dynamic and static μ for
      acrylic in water, assuming the triangles are acrylic. Scored in CI: the CI profile's pinch
      angles resolve it to 1-2 deg. Engine fidelity, not a paper result: the trial is
      the fixture pinch, two pads that press with the commanded squeeze and the μ set to Table
      I, so it checks that an engine honours eq. (7) with the inputs it was given; the pinch by the
      hand (Figs. 13-15), whose limit angles and pinch force are the paper's results, is
      triangle_pinch_hand.

  - id: triangle_pinch.limit_angle_higher_with_suction
    experiment: triangle_pinch
    metric: limit_angle_suction_deg
    source: Sec. V-B, Fig. 15
    quote: 'As predicted, the limiting object vertex angle is much higher.'
    kind: ordering
    op: '>'
    other_metric: limit_angle_no_suction_deg
    unit: deg
    tolerance_reason: >-
      With the suction reaction on the pads, eq. (7) raises the limit angle above atan μ for any
      μ; an engine that applies the harness's suction force as given reproduces the rise, and a
      rise smaller than one swept angle step would show as equal limits, so the comparison is
      strict with no tolerance.
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false
    note: >-
      Engine fidelity, not a paper result: the trial is the fixture pinch, two pads
      that press with the commanded squeeze and the μ set to Table I, so it checks that an engine
      honours eq. (7) with the inputs it was given; the pinch by the hand (Figs. 13-15), whose limit
      angles and pinch force are the paper's results, is triangle_pinch_hand.

  - id: triangle_pinch.limit_angle_increase_deg
    experiment: triangle_pinch
    metric: limit_angle_increase_deg
    source: Sec. V-B, Fig. 15
    quote: 'As predicted, the limiting object vertex angle is much higher.'
    kind: threshold
    op: '>='
    bound: 3.0
    unit: deg
    tolerance_reason: >-
      Eq. (7) with the fixture's inputs (dynamic μ 0.23 with suction, 0.20 without, 5.5 N
      squeeze, F_s = 1.2 N) predicts a rise of 16.39° − 11.31° = 5.08°. An engine honouring the
      inputs reproduces it to within one vertex-angle step of the sweep (2° at the CI and quick
      profiles), so at least 3° is required.
    evidence: engine_fidelity
    required: false
    ci: false
    calibrated: false
    note: >-
      limit_angle_suction_deg − limit_angle_no_suction_deg. The suction limit is from tan α = F_a μ
      / (F_a − F_s), with F_a = 5.5 N, F_s = 1.2 N and μ = 0.23 (acrylic, suction, dynamic), against
      atan(0.20) without suction. Not required: the real maximum pinch force changes with finger
      pose. Engine fidelity, not a paper result: the trial is the fixture pinch, two
      pads that press with the commanded squeeze and the μ set to Table I, so it checks that an
      engine honours eq. (7) with the inputs it was given; the pinch by the hand (Figs. 13-15),
      whose limit angles and pinch force are the paper's results, is triangle_pinch_hand.

  - id: triangle_pinch.squeeze_limit_rmse_dynamic_n
    experiment: triangle_pinch
    metric: squeeze_limit_rmse_dynamic_n
    source: Sec. V-B, Fig. 15
    quote: 'Sensor details can be found in [11]; estimated accuracy in the pinch force is approximately ± 0.3 N.'
    kind: threshold
    op: <=
    bound: 0.05
    unit: N
    tolerance: 0.0
    tolerance_reason: >-
      Engine physics, not the pinch sensor's ±0.3 N: the squeeze ramps at 2 N/s, 2 mN
      per 1 ms step, and the ejection is dated at the last step with the prism slower than 1
      mm/s; before slip the prism creeps at about 0.2 mm/s on the pads' tangential compliance,
      so an engine honouring eq. (7) with the set μ ejects within about 20 ms (0.04 N of ramp)
      of the predicted squeeze. 0.05 N bounds that; a larger RMS is the engine's contact
      (softness, cone, solver) moving the limit.
    evidence: engine_fidelity
    required: true
    ci: false
    calibrated: false
    note: >-
      RMS difference between the squeeze force at ejection with suction and the eq-7/Fig. 15 limit
      F_s sin α / (sin α − μ cos α), with the Table I dynamic μ (acrylic, suction), over the vertex
      angles above α_c. Engine fidelity, not a paper result: the trial is the fixture
      pinch, two pads that press with the commanded squeeze and the μ set to Table I, so it checks
      that an engine honours eq. (7) with the inputs it was given; the pinch by the hand (Figs.
      13-15), whose limit angles and pinch force are the paper's results, is triangle_pinch_hand.

  - id: triangle_pinch.dynamic_mu_fits_better
    experiment: triangle_pinch
    metric: squeeze_limit_rmse_dynamic_n
    source: Sec. V-B, Fig. 15
    quote: 'With suction, the data again fall closer to the predictions using the dynamic coefficient of friction.'
    kind: ordering
    op: <=
    other_metric: squeeze_limit_rmse_static_n
    unit: N
    tolerance_reason: >-
      The fixture's runs set the dynamic μ, whose eq-7 limit lies about 1.9 N from the static
      one, far beyond the 0.05 N an engine honouring μ may miss by; no tolerance.
    evidence: engine_fidelity
    required: false
    ci: false
    calibrated: false
    note: >-
      Not required. In the experiments, contact disturbances from the compliant hand keep the
      contact sliding. A simulated contact may stay static until ejection, in which case the
      static-μ prediction fits better. In the fixture pinch the runs are made with the dynamic μ and
      compared with the dynamic- and static-μ predictions, so this checks that the engine honours
      the μ it was given. Engine fidelity, not a paper result: the trial is the
      fixture pinch, two pads that press with the commanded squeeze and the μ set to Table I, so it
      checks that an engine honours eq. (7) with the inputs it was given; the pinch by the hand
      (Figs. 13-15), whose limit angles and pinch force are the paper's results, is
      triangle_pinch_hand.

  - id: triangle_pinch.dynamic_prediction_conservative
    experiment: triangle_pinch
    metric: frac_limits_at_or_above_dynamic_prediction
    source: Fig. 15
    quote: 'Predictions using the dynamic coefficient of friction give a better, mostly conservative fit.'
    kind: threshold
    op: '>='
    bound: 0.5
    unit: '1'
    tolerance_reason: >-
      An engine honouring the set μ ejects at the eq-7 limit, and the slip detector's lag only
      dates ejection later, so its limits lie at or above the prediction; at least half of the
      angles leaves room for soft-contact creep ejecting early at some of them.
    evidence: engine_fidelity
    required: false
    ci: false
    calibrated: false
    note: >-
      Fraction of the tested vertex angles where the simulated squeeze limit is at least the
      dynamic-μ prediction. Not required, for the same reason as dynamic_mu_fits_better. Engine
      fidelity, not a paper result: the trial is the fixture pinch, two pads that
      press with the commanded squeeze and the μ set to Table I, so it checks that an engine honours
      eq. (7) with the inputs it was given; the pinch by the hand (Figs. 13-15), whose limit angles
      and pinch force are the paper's results, is triangle_pinch_hand.

  - id: triangle_pinch.max_pinch_force_n
    experiment: triangle_pinch
    metric: max_pinch_force_n
    source: Sec. II-A
    quote: 'The actuators provide approximately 5.5-N maximum pinch force.'
    kind: threshold
    op: <=
    bound: 5.5
    unit: N
    tolerance: 0.3
    tolerance_reason: >-
      The paper says "approximately", and its pinch force was measured to ±0.3 N, so the
      bound is relaxed by 0.3 N.
    evidence: model_input
    required: true
    ci: true
    calibrated: false
    note: >-
      The largest squeeze force the simulated actuators reach over all vertex angles. The lower
      side is not scored, because the maximum pinch force changes with finger pose. Model
      input: a held pinch records the actuator limit the harness commands, so this reads
      back the 5.5 N input and cannot fail while the limit is set to it.

  # ---------------------------------------------------------------- triangle_pinch_hand
  - id: triangle_pinch_hand.limit_angle_no_suction_deg
    experiment: triangle_pinch_hand
    metric: limit_angle_no_suction_deg
    source: Sec. V-B, Fig. 15
    quote: 'Without suction, the transition from maximum successful grasp force to failure is sudden and occurs between the corresponding estimated critical angles α_c for the dynamic and static coefficients of friction.'
    kind: range
    low: 11.31
    high: 18.78
    unit: deg
    tolerance: 1.0
    tolerance_reason: >-
      The bounds are the paper's, atan(0.20) and atan(0.34) (Table I's dynamic and static μ for
      acrylic in water); the 1° band is the resolution of the measurement, the vertex-angle step
      of the sweep around α_c (1° at every profile).
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false
    note: >-
      The pinch by the hand (harness.trials.hand_pinch): two straight fingers closed by their
      tendons, the squeeze whatever the tension, the finger and the contact make of it. The
      limit is the largest vertex angle held at the motor's full tension. Engine fidelity, not a
      paper result: without suction eq. (7) puts the limit at atan μ whatever the squeeze, and
      μ is the Table I value the harness sets, so the angle checks that the engine's friction
      cone honours that μ under the hand's own squeeze. Scored in CI: the CI profile has 11° and
      12° either side of atan(0.20).

  - id: triangle_pinch_hand.limit_angle_higher_with_suction
    experiment: triangle_pinch_hand
    metric: limit_angle_suction_deg
    source: Sec. V-B, Fig. 15
    quote: 'As predicted, the limiting object vertex angle is much higher.'
    kind: ordering
    op: '>'
    other_metric: limit_angle_no_suction_deg
    unit: deg
    evidence: paper_result
    required: true
    ci: true
    calibrated: false
    control: suction_off
    control_reason: >-
      Suction off makes the suction pinch the plain one: the same limit angle, which the
      strict ordering fails. The run fails if suction's pull on the prism does not let the
      fingers hold a wider vertex angle.
    note: >-
      With suction (its reaction on the fingers, as in the acquisition trials), the largest
      vertex angle the hand holds at full tension, against the same without suction. Strict:
      "higher".

  - id: triangle_pinch_hand.max_pinch_force_n
    experiment: triangle_pinch_hand
    metric: max_pinch_force_n
    source: Sec. II-A
    quote: 'The actuators provide approximately 5.5-N maximum pinch force.'
    kind: threshold
    op: <=
    bound: 5.5
    unit: N
    tolerance: 0.3
    tolerance_reason: >-
      The paper says "approximately", and its pinch force was measured to ±0.3 N, so the bound
      is relaxed by 0.3 N.
    evidence: model_input
    required: true
    ci: true
    calibrated: false
    note: >-
      The largest squeeze the hand holds without suction, read from the engine's contacts (the
      mean of the two pads' normal forces over the final hold), not the tension's ideal squeeze.
      Model input, not a paper result: the motor's cap is sized on the paper's 5.5 N at a
      straight finger's orifice with the springs at their preload, so the measured maximum is
      bounded by the input and differs from it only by the pose's spring torque and where along
      the pad the contact force acts. The lower side is not scored: "maximum pinch force changes
      with object size" (Fig. 15).

  # ---------------------------------------------------------------- pinch_map
  - id: pinch_map.critical_angle_deg.acrylic.water.static
    experiment: pinch_map
    metric: critical_angle_deg
    condition: {mu: 0.34, material: acrylic, medium: water, state: static}
    source: Sec. V-B, Fig. 14
    quote: 'When attempting to maximize external force resistance, there will be a critical angle $\alpha_c = \tan^{-1}(\mu)$ below which squeeze force and friction should be maximized, but above which squeeze force should be minimized and failure will occur after $F_{\rm sc}$ reaches 0 N.'
    kind: value
    value: 18.778
    unit: deg
    tolerance: 0.5
    tolerance_reason: >-
      Half the pinch_map α grid step (1°). The scorer finds α_c where the optimal strategy
      switches on that grid.
    evidence: model_input
    required: true
    ci: true
    calibrated: false
    note: atan(0.34) = 18.778°.

  - id: pinch_map.critical_angle_deg.acrylic.water.dynamic
    experiment: pinch_map
    metric: critical_angle_deg
    condition: {mu: 0.2, material: acrylic, medium: water, state: dynamic}
    source: Sec. V-B, Fig. 14
    quote: 'When attempting to maximize external force resistance, there will be a critical angle $\alpha_c = \tan^{-1}(\mu)$ below which squeeze force and friction should be maximized, but above which squeeze force should be minimized and failure will occur after $F_{\rm sc}$ reaches 0 N.'
    kind: value
    value: 11.310
    unit: deg
    tolerance: 0.5
    tolerance_reason: Half the pinch_map α grid step (1°).
    evidence: model_input
    required: true
    ci: true
    calibrated: false
    note: atan(0.20) = 11.310°.

  - id: pinch_map.critical_angle_deg.acrylic.suction.static
    experiment: pinch_map
    metric: critical_angle_deg
    condition: {mu: 0.4, material: acrylic, medium: suction, state: static}
    source: Sec. V-B, Fig. 14
    quote: 'When attempting to maximize external force resistance, there will be a critical angle $\alpha_c = \tan^{-1}(\mu)$ below which squeeze force and friction should be maximized, but above which squeeze force should be minimized and failure will occur after $F_{\rm sc}$ reaches 0 N.'
    kind: value
    value: 21.801
    unit: deg
    tolerance: 0.5
    tolerance_reason: Half the pinch_map α grid step (1°).
    evidence: model_input
    required: true
    ci: true
    calibrated: false
    note: atan(0.40) = 21.801°.

  - id: pinch_map.critical_angle_deg.acrylic.suction.dynamic
    experiment: pinch_map
    metric: critical_angle_deg
    condition: {mu: 0.23, material: acrylic, medium: suction, state: dynamic}
    source: Sec. V-B, Fig. 14
    quote: 'When attempting to maximize external force resistance, there will be a critical angle $\alpha_c = \tan^{-1}(\mu)$ below which squeeze force and friction should be maximized, but above which squeeze force should be minimized and failure will occur after $F_{\rm sc}$ reaches 0 N.'
    kind: value
    value: 12.953
    unit: deg
    tolerance: 0.5
    tolerance_reason: Half the pinch_map α grid step (1°).
    evidence: model_input
    required: true
    ci: true
    calibrated: false
    note: atan(0.23) = 12.953°.

  - id: pinch_map.critical_angle_deg.sandpaper.water.static
    experiment: pinch_map
    metric: critical_angle_deg
    condition: {mu: 0.76, material: sandpaper, medium: water, state: static}
    source: Sec. V-B, Fig. 14
    quote: 'When attempting to maximize external force resistance, there will be a critical angle $\alpha_c = \tan^{-1}(\mu)$ below which squeeze force and friction should be maximized, but above which squeeze force should be minimized and failure will occur after $F_{\rm sc}$ reaches 0 N.'
    kind: value
    value: 37.235
    unit: deg
    tolerance: 0.5
    tolerance_reason: Half the pinch_map α grid step (1°).
    evidence: model_input
    required: true
    ci: true
    calibrated: false
    note: atan(0.76) = 37.235°.

  - id: pinch_map.critical_angle_deg.sandpaper.water.dynamic
    experiment: pinch_map
    metric: critical_angle_deg
    condition: {mu: 0.58, material: sandpaper, medium: water, state: dynamic}
    source: Sec. V-B, Fig. 14
    quote: 'When attempting to maximize external force resistance, there will be a critical angle $\alpha_c = \tan^{-1}(\mu)$ below which squeeze force and friction should be maximized, but above which squeeze force should be minimized and failure will occur after $F_{\rm sc}$ reaches 0 N.'
    kind: value
    value: 30.114
    unit: deg
    tolerance: 0.5
    tolerance_reason: Half the pinch_map α grid step (1°).
    evidence: model_input
    required: true
    ci: true
    calibrated: false
    note: atan(0.58) = 30.114°.

  - id: pinch_map.max_pullout_above_critical_no_suction_n
    experiment: pinch_map
    metric: max_pullout_above_critical_no_suction_n
    source: Sec. V-B, Fig. 14
    quote: 'Without suction, no object can be grasped above the critical angle (white dashed line).'
    kind: value
    value: 0.0
    unit: N
    tolerance: 1.0e-9
    tolerance_reason: Eqs. (7)-(8) give exactly zero there, so only rounding is allowed.
    evidence: model_input
    required: true
    ci: true
    calibrated: false
    note: The maximum of F_e over the map cells with α > α_c(μ) and F_s = 0.

  - id: pinch_map.suction_holds_outside_slippery_corner
    experiment: pinch_map
    metric: min_pullout_with_suction_outside_slippery_corner_n
    condition: {corner_mu_below: 0.1, corner_alpha_below_deg: 10.0}
    source: Sec. V-B, Fig. 14
    quote: 'With suction, any object can be acquired except for very slippery objects with small vertex angles.'
    kind: threshold
    op: '>'
    bound: 0.0
    unit: N
    evidence: model_input
    required: true
    ci: true
    calibrated: false
    note: >-
      The minimum of F_e with suction over the map cells outside the slippery, small-angle
      corner (μ < 0.1 and α < 10°). Above α_c, eq. (7) gives F_e = 2 F_s sin α > 0, which
      tends to 0 only as μ and α both tend to 0.

  - id: pinch_map.pullout_independent_of_mu_large_angle
    experiment: pinch_map
    metric: pullout_mu_spread_large_angle_n
    source: Sec. V-B, Fig. 14
    quote: 'In the region with large object sizes, the force resisted by the hand is independent of the friction coefficient.'
    kind: value
    value: 0.0
    unit: N
    tolerance: 1.0e-6
    tolerance_reason: >-
      F_e = 2 F_s sin α there, independent of μ by eq. (7), so only rounding is allowed.
    evidence: model_input
    required: true
    ci: true
    calibrated: false
    note: >-
      Over the α above α_c of the largest μ on the map, the maximum of
      max_μ F_e − min_μ F_e with suction.

  # ---------------------------------------------------------------- friction_table (Table I)
  - id: friction_table.acrylic.air.static
    experiment: friction_table
    metric: mu_static
    condition: {material: acrylic, medium: air}
    source: Table I
    quote: 'Averages from five trials in air, water, and water with suction flow are reported in Table I.'
    kind: value
    value: 0.51
    unit: '1'
    tolerance: 0.0255
    tolerance_reason: >-
      Engine physics, not Table I's scatter: the harness sets this μ and measures it
      back. The tangential ramp (1 N/s on N = 1 N) moves 1 mN per 1 ms step, and slip is
      detected at 1 mm/s or 0.2 mm, so an engine with an exact Coulomb cone gives the set μ back
      within a fraction of a per cent; 5 % of the set μ bounds that with room, and a larger
      departure is the engine's contact model (soft-contact creep, a linearised cone, a solver
      stopping short) not honouring the μ it was given.
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false

  - id: friction_table.acrylic.air.dynamic
    experiment: friction_table
    metric: mu_dynamic
    condition: {material: acrylic, medium: air}
    source: Table I
    quote: 'Averages from five trials in air, water, and water with suction flow are reported in Table I.'
    kind: value
    value: 0.21
    unit: '1'
    tolerance: 0.0105
    tolerance_reason: >-
      Engine physics, not Table I's scatter: the harness sets this μ and measures it
      back. The tangential ramp (1 N/s on N = 1 N) moves 1 mN per 1 ms step, and slip is
      detected at 1 mm/s or 0.2 mm, so an engine with an exact Coulomb cone gives the set μ back
      within a fraction of a per cent; 5 % of the set μ bounds that with room, and a larger
      departure is the engine's contact model (soft-contact creep, a linearised cone, a solver
      stopping short) not honouring the μ it was given.
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false

  - id: friction_table.sandpaper.air.static
    experiment: friction_table
    metric: mu_static
    condition: {material: sandpaper, medium: air}
    source: Table I
    quote: 'Averages from five trials in air, water, and water with suction flow are reported in Table I.'
    kind: value
    value: 0.85
    unit: '1'
    tolerance: 0.0425
    tolerance_reason: >-
      Engine physics, not Table I's scatter: the harness sets this μ and measures it
      back. The tangential ramp (1 N/s on N = 1 N) moves 1 mN per 1 ms step, and slip is
      detected at 1 mm/s or 0.2 mm, so an engine with an exact Coulomb cone gives the set μ back
      within a fraction of a per cent; 5 % of the set μ bounds that with room, and a larger
      departure is the engine's contact model (soft-contact creep, a linearised cone, a solver
      stopping short) not honouring the μ it was given.
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false

  - id: friction_table.sandpaper.air.dynamic
    experiment: friction_table
    metric: mu_dynamic
    condition: {material: sandpaper, medium: air}
    source: Table I
    quote: 'Averages from five trials in air, water, and water with suction flow are reported in Table I.'
    kind: value
    value: 0.56
    unit: '1'
    tolerance: 0.028
    tolerance_reason: >-
      Engine physics, not Table I's scatter: the harness sets this μ and measures it
      back. The tangential ramp (1 N/s on N = 1 N) moves 1 mN per 1 ms step, and slip is
      detected at 1 mm/s or 0.2 mm, so an engine with an exact Coulomb cone gives the set μ back
      within a fraction of a per cent; 5 % of the set μ bounds that with room, and a larger
      departure is the engine's contact model (soft-contact creep, a linearised cone, a solver
      stopping short) not honouring the μ it was given.
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false

  - id: friction_table.acrylic.water.static
    experiment: friction_table
    metric: mu_static
    condition: {material: acrylic, medium: water}
    source: Table I
    quote: 'Averages from five trials in air, water, and water with suction flow are reported in Table I.'
    kind: value
    value: 0.34
    unit: '1'
    tolerance: 0.017
    tolerance_reason: >-
      Engine physics, not Table I's scatter: the harness sets this μ and measures it
      back. The tangential ramp (1 N/s on N = 1 N) moves 1 mN per 1 ms step, and slip is
      detected at 1 mm/s or 0.2 mm, so an engine with an exact Coulomb cone gives the set μ back
      within a fraction of a per cent; 5 % of the set μ bounds that with room, and a larger
      departure is the engine's contact model (soft-contact creep, a linearised cone, a solver
      stopping short) not honouring the μ it was given.
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false

  - id: friction_table.acrylic.water.dynamic
    experiment: friction_table
    metric: mu_dynamic
    condition: {material: acrylic, medium: water}
    source: Table I
    quote: 'Averages from five trials in air, water, and water with suction flow are reported in Table I.'
    kind: value
    value: 0.20
    unit: '1'
    tolerance: 0.01
    tolerance_reason: >-
      Engine physics, not Table I's scatter: the harness sets this μ and measures it
      back. The tangential ramp (1 N/s on N = 1 N) moves 1 mN per 1 ms step, and slip is
      detected at 1 mm/s or 0.2 mm, so an engine with an exact Coulomb cone gives the set μ back
      within a fraction of a per cent; 5 % of the set μ bounds that with room, and a larger
      departure is the engine's contact model (soft-contact creep, a linearised cone, a solver
      stopping short) not honouring the μ it was given.
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false

  - id: friction_table.sandpaper.water.static
    experiment: friction_table
    metric: mu_static
    condition: {material: sandpaper, medium: water}
    source: Table I
    quote: 'Averages from five trials in air, water, and water with suction flow are reported in Table I.'
    kind: value
    value: 0.76
    unit: '1'
    tolerance: 0.038
    tolerance_reason: >-
      Engine physics, not Table I's scatter: the harness sets this μ and measures it
      back. The tangential ramp (1 N/s on N = 1 N) moves 1 mN per 1 ms step, and slip is
      detected at 1 mm/s or 0.2 mm, so an engine with an exact Coulomb cone gives the set μ back
      within a fraction of a per cent; 5 % of the set μ bounds that with room, and a larger
      departure is the engine's contact model (soft-contact creep, a linearised cone, a solver
      stopping short) not honouring the μ it was given.
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false

  - id: friction_table.sandpaper.water.dynamic
    experiment: friction_table
    metric: mu_dynamic
    condition: {material: sandpaper, medium: water}
    source: Table I
    quote: 'Averages from five trials in air, water, and water with suction flow are reported in Table I.'
    kind: value
    value: 0.58
    unit: '1'
    tolerance: 0.029
    tolerance_reason: >-
      Engine physics, not Table I's scatter: the harness sets this μ and measures it
      back. The tangential ramp (1 N/s on N = 1 N) moves 1 mN per 1 ms step, and slip is
      detected at 1 mm/s or 0.2 mm, so an engine with an exact Coulomb cone gives the set μ back
      within a fraction of a per cent; 5 % of the set μ bounds that with room, and a larger
      departure is the engine's contact model (soft-contact creep, a linearised cone, a solver
      stopping short) not honouring the μ it was given.
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false

  - id: friction_table.acrylic.suction.static
    experiment: friction_table
    metric: mu_static
    condition: {material: acrylic, medium: suction}
    source: Table I
    quote: 'Averages from five trials in air, water, and water with suction flow are reported in Table I.'
    kind: value
    value: 0.40
    unit: '1'
    tolerance: 0.02
    tolerance_reason: >-
      Engine physics, not Table I's scatter: the harness sets this μ and measures it
      back. The tangential ramp (1 N/s on N = 1 N) moves 1 mN per 1 ms step, and slip is
      detected at 1 mm/s or 0.2 mm, so an engine with an exact Coulomb cone gives the set μ back
      within a fraction of a per cent; 5 % of the set μ bounds that with room, and a larger
      departure is the engine's contact model (soft-contact creep, a linearised cone, a solver
      stopping short) not honouring the μ it was given.
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false

  - id: friction_table.acrylic.suction.dynamic
    experiment: friction_table
    metric: mu_dynamic
    condition: {material: acrylic, medium: suction}
    source: Table I
    quote: 'Averages from five trials in air, water, and water with suction flow are reported in Table I.'
    kind: value
    value: 0.23
    unit: '1'
    tolerance: 0.0115
    tolerance_reason: >-
      Engine physics, not Table I's scatter: the harness sets this μ and measures it
      back. The tangential ramp (1 N/s on N = 1 N) moves 1 mN per 1 ms step, and slip is
      detected at 1 mm/s or 0.2 mm, so an engine with an exact Coulomb cone gives the set μ back
      within a fraction of a per cent; 5 % of the set μ bounds that with room, and a larger
      departure is the engine's contact model (soft-contact creep, a linearised cone, a solver
      stopping short) not honouring the μ it was given.
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false

  - id: friction_table.sandpaper.suction.static
    experiment: friction_table
    metric: mu_static
    condition: {material: sandpaper, medium: suction}
    source: Table I
    quote: 'Averages from five trials in air, water, and water with suction flow are reported in Table I.'
    kind: value
    value: 1.16
    unit: '1'
    tolerance: 0.058
    tolerance_reason: >-
      Engine physics, not Table I's scatter: the harness sets this μ and measures it
      back. The tangential ramp (1 N/s on N = 1 N) moves 1 mN per 1 ms step, and slip is
      detected at 1 mm/s or 0.2 mm, so an engine with an exact Coulomb cone gives the set μ back
      within a fraction of a per cent; 5 % of the set μ bounds that with room, and a larger
      departure is the engine's contact model (soft-contact creep, a linearised cone, a solver
      stopping short) not honouring the μ it was given.
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false

  - id: friction_table.sandpaper.suction.dynamic
    experiment: friction_table
    metric: mu_dynamic
    condition: {material: sandpaper, medium: suction}
    source: Table I
    quote: 'Averages from five trials in air, water, and water with suction flow are reported in Table I.'
    kind: value
    value: 0.93
    unit: '1'
    tolerance: 0.0465
    tolerance_reason: >-
      Engine physics, not Table I's scatter: the harness sets this μ and measures it
      back. The tangential ramp (1 N/s on N = 1 N) moves 1 mN per 1 ms step, and slip is
      detected at 1 mm/s or 0.2 mm, so an engine with an exact Coulomb cone gives the set μ back
      within a fraction of a per cent; 5 % of the set μ bounds that with room, and a larger
      departure is the engine's contact model (soft-contact creep, a linearised cone, a solver
      stopping short) not honouring the μ it was given.
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false

  - id: friction_table.suction_increase_pct.sandpaper.static
    experiment: friction_table
    metric: suction_increase_pct
    condition: {material: sandpaper, state: static}
    source: Sec. V-A, Table I
    quote: 'This increase is most pronounced with the fine sandpaper, at 53% static and 60% dynamic, respectively.'
    kind: value
    value: 53.0
    unit: '%'
    tolerance: 16.4
    tolerance_reason: >-
      Engine physics: the harness sets Table I's μ_suction / μ_water = 1.5263; an
      engine honouring each μ within 5 % keeps the ratio within 10.5 % of it, 16.1 percentage
      points, plus the 0.37 pp between the text's 53 % and Table I's means.
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false
    note: 100 (μ_suction / μ_water − 1), where μ is the engine's measured value for that state.

  - id: friction_table.suction_increase_pct.sandpaper.dynamic
    experiment: friction_table
    metric: suction_increase_pct
    condition: {material: sandpaper, state: dynamic}
    source: Sec. V-A, Table I
    quote: 'This increase is most pronounced with the fine sandpaper, at 53% static and 60% dynamic, respectively.'
    kind: value
    value: 60.0
    unit: '%'
    tolerance: 17.2
    tolerance_reason: >-
      Engine physics: the harness sets Table I's μ_suction / μ_water = 1.6034; an
      engine honouring each μ within 5 % keeps the ratio within 10.5 % of it, 16.9 percentage
      points, plus the 0.34 pp between the text's 60 % and Table I's means.
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false

  - id: friction_table.suction_increase_pct.acrylic.static
    experiment: friction_table
    metric: suction_increase_pct
    condition: {material: acrylic, state: static}
    source: Sec. V-A, Table I
    quote: 'Acrylic friction increases by 17% and 15% for static and dynamic cases, respectively.'
    kind: value
    value: 17.0
    unit: '%'
    tolerance: 13
    tolerance_reason: >-
      Engine physics: the harness sets Table I's μ_suction / μ_water = 1.1765; an
      engine honouring each μ within 5 % keeps the ratio within 10.5 % of it, 12.4 percentage
      points, plus the 0.65 pp between the text's 17 % and Table I's means.
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false
    note: Table I's means give 17.6 %; the text rounds it to 17 %.

  - id: friction_table.suction_increase_pct.acrylic.dynamic
    experiment: friction_table
    metric: suction_increase_pct
    condition: {material: acrylic, state: dynamic}
    source: Sec. V-A, Table I
    quote: 'Acrylic friction increases by 17% and 15% for static and dynamic cases, respectively.'
    kind: value
    value: 15.0
    unit: '%'
    tolerance: 12.1
    tolerance_reason: >-
      Engine physics: the harness sets Table I's μ_suction / μ_water = 1.1500; an
      engine honouring each μ within 5 % keeps the ratio within 10.5 % of it, 12.1 percentage
      points, plus the 0.00 pp between the text's 15 % and Table I's means.
    evidence: engine_fidelity
    required: true
    ci: true
    calibrated: false

  - id: friction_table.water_change_pct.acrylic.static
    experiment: friction_table
    metric: water_change_pct
    condition: {material: acrylic, state: static}
    source: Sec. V-A, Table I
    quote: 'In general, water decreases the static coefficient of friction slightly, while the dynamic coefficient remains nearly unchanged.'
    kind: trend
    direction: negative
    unit: '%'
    tolerance_reason: >-
      Engine physics: the harness sets μ_water / μ_air = 0.667 (-33.3 %); an engine
      honouring each μ within 5 % keeps the ratio below 0.737, still a decrease, so no
      tolerance.
    evidence: engine_fidelity
    required: false
    ci: true
    calibrated: false
    note: >-
      100 (μ_water / μ_air − 1). Table I gives −33 %. Not required: this is a qualitative
      remark in the text, and Table I's entries are already scored.

  - id: friction_table.water_change_pct.sandpaper.static
    experiment: friction_table
    metric: water_change_pct
    condition: {material: sandpaper, state: static}
    source: Sec. V-A, Table I
    quote: 'In general, water decreases the static coefficient of friction slightly, while the dynamic coefficient remains nearly unchanged.'
    kind: trend
    direction: negative
    unit: '%'
    tolerance_reason: >-
      Engine physics: the harness sets μ_water / μ_air = 0.894 (-10.6 %); an engine
      honouring each μ within 5 % keeps the ratio below 0.988, still a decrease, so no
      tolerance.
    evidence: engine_fidelity
    required: false
    ci: true
    calibrated: false
    note: >-
      Table I gives −10.6 %, which is within the table's scatter. Not required: this is
      qualitative.

  - id: friction_table.water_change_pct.acrylic.dynamic
    experiment: friction_table
    metric: water_change_pct
    condition: {material: acrylic, state: dynamic}
    source: Sec. V-A, Table I
    quote: 'In general, water decreases the static coefficient of friction slightly, while the dynamic coefficient remains nearly unchanged.'
    kind: value
    value: 0.0
    unit: '%'
    tolerance: 14.8
    tolerance_reason: >-
      Engine physics: the harness sets μ_water / μ_air = 0.9524 (-4.76 %); an engine
      honouring each μ within 5 % keeps the ratio within 10.5 % of it, 10.0 percentage points,
      so |change| stays below 14.8 %.
    evidence: engine_fidelity
    required: false
    ci: true
    calibrated: false
    note: 'Table I gives −4.8 %. Not required: this is qualitative ("nearly unchanged").'

  - id: friction_table.water_change_pct.sandpaper.dynamic
    experiment: friction_table
    metric: water_change_pct
    condition: {material: sandpaper, state: dynamic}
    source: Sec. V-A, Table I
    quote: 'In general, water decreases the static coefficient of friction slightly, while the dynamic coefficient remains nearly unchanged.'
    kind: value
    value: 0.0
    unit: '%'
    tolerance: 14.5
    tolerance_reason: >-
      Engine physics: the harness sets μ_water / μ_air = 1.0357 (+3.57 %); an engine
      honouring each μ within 5 % keeps the ratio within 10.5 % of it, 10.9 percentage points,
      so |change| stays below 14.5 %.
    evidence: engine_fidelity
    required: false
    ci: true
    calibrated: false
    note: 'Table I gives +3.6 %. Not required: this is qualitative ("nearly unchanged").'

  # ---------------------------------------------------------------- pulloff (optional experiment)
  - id: pulloff.smooth_force_n
    experiment: pulloff
    metric: smooth_force_n
    source: Sec. V-A
    quote: 'For the RSRX system, this results in a 1.2-N normal pull-off force, tested by allowing suction to fully engage with a neutrally buoyant piece of the material and then pulling it off with a force scale normal to the fingertip''s surface.'
    kind: value
    value: 1.2
    unit: N
    tolerance: 0.1
    tolerance_reason: >-
      Engine physics: the harness applies eq. (5)'s blocked force F_max = 1.2 N on a sealed
      orifice, and no contact model holds in tension, so the pad comes off when the pull passes
      F_max; 0.1 N covers the pull ramp's overshoot while the gap opens past δ_t.
    evidence: engine_fidelity
    required: false
    ci: false
    calibrated: false
    note: Not required, because the pulloff experiment is optional and may not exist.

  - id: pulloff.smooth_gt_sponge
    experiment: pulloff
    metric: smooth_force_n
    source: Fig. 12
    quote: 'The pull-off force is highest for smooth, flat surfaces and lower for highly porous and perforated surfaces.'
    kind: ordering
    op: '>'
    other_metric: sponge_force_n
    unit: N
    evidence: model_input
    required: false
    ci: false
    calibrated: false
    note: >-
      Not required: the pulloff experiment is optional, and porosity has to be modelled as a
      reduced blocked force.

  - id: pulloff.smooth_gt_perforated
    experiment: pulloff
    metric: smooth_force_n
    source: Fig. 12
    quote: 'The pull-off force is highest for smooth, flat surfaces and lower for highly porous and perforated surfaces.'
    kind: ordering
    op: '>'
    other_metric: perforated_force_n
    unit: N
    evidence: model_input
    required: false
    ci: false
    calibrated: false
    note: Not required, for the same reason as smooth_gt_sponge.

  - id: pulloff.sponge_force_nonzero
    experiment: pulloff
    metric: sponge_force_n
    source: Sec. V-A, Fig. 12
    quote: 'For porous and rough objects, the pull-off force decreases, but it remains noticeable even for materials like sponge and a perforated panel with 1-mm-diameter holes filling 12% of the area (see Fig. 12).'
    kind: trend
    direction: positive
    unit: N
    evidence: model_input
    required: false
    ci: false
    calibrated: false
    note: Not required, because the pulloff experiment is optional.

  - id: pulloff.perforated_force_nonzero
    experiment: pulloff
    metric: perforated_force_n
    source: Sec. V-A, Fig. 12
    quote: 'For porous and rough objects, the pull-off force decreases, but it remains noticeable even for materials like sponge and a perforated panel with 1-mm-diameter holes filling 12% of the area (see Fig. 12).'
    kind: trend
    direction: positive
    unit: N
    evidence: model_input
    required: false
    ci: false
    calibrated: false
    note: Not required, because the pulloff experiment is optional.

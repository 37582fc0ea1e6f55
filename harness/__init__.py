"""Engine-independent core of suctionbench, in layers that import only downwards:
`physics` (eqs. 1-8, Table I) < `model` (hand, water, geometry, scene) < `trials` (one module per
trial kind) < `logs` (MCAP) < `runs` (schema, expansion, executors, store) < `scoring` (claims,
metrics, check, report) < `cli` and `reproduce`. `paths` (where the repository's data lives) is
below them all; engine adapters (`suctionbench.adapters`) sit between `model` and `trials`."""

"""Running sweeps: the experiment schema, expansion into trial records, adaptive sampling in
rounds (region search, ray bisection), executors (local pool, Dask), the resumable store of a
run directory, and the runner that ties them to the MCAP log.

May import `trials`, `logs`, `model`, `physics`, `paths` and the adapter registry; never scoring."""

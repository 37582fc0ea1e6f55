"""MCAP logs of recorded trials: worker samples (frames), SDK writer (mcap), read-back (decode).
Imports harness.model and harness.trials.records (acquisition lazily); never runs or scoring."""

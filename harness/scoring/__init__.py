"""Scoring a run against the paper: the published claims, the metrics each experiment's table
gives, the check (verdicts, baselines, exit code) and the report (text and figures).

May import `runs` (to read a run directory and its experiment), `physics` and `paths`."""

# Example CI workflow: copy to .github/workflows/suctionbench.yml in a project that changes the
# hand, the physics or an engine adapter. It goes red when a published claim marked for CI
# stops holding in any engine, or when a metric moves beyond its tolerance against the
# committed baseline (results/baselines/ci.json).
name: suctionbench
on: [push, pull_request]
jobs:
  agreement:
    runs-on: ubuntu-latest
    timeout-minutes: 60
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: Tests (sets up .venv with the pinned engines)
        run: make test
      - name: Reproduce the paper at the CI profile, all three engines
        run: .venv/bin/suctionbench reproduce --profile ci --out results/runs/ci
      - name: Score the CI claims and the baseline
        run: .venv/bin/suctionbench check results/runs/ci --ci
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: suctionbench-ci-report
          path: results/runs/ci/

# Example CI workflow for your own repository (not a fork of suctionbench): copy it to
# .github/workflows/suctionbench.yml beside your experiments (experiments/*.yaml) and the
# baselines you accepted for them (baselines/<experiment>/ci.json, one folder per experiment).
#
# Accept the baselines once, locally, from the same commands:
#   suctionbench run experiments/my_grasp.yaml --profile ci --out runs/my_grasp
#   suctionbench check runs/my_grasp --accept --baselines baselines/my_grasp
# and commit baselines/. The job then goes red when a metric of a run moves beyond its
# tolerance, a metric disappears, or an engine version differs from the accepted one.
name: suctionbench
on: [push, pull_request]
env:
  # Where you install suctionbench from: a release on your package index, or a pinned commit
  # of its git repository ("suctionbench @ git+https://HOST/OWNER/suctionbench@COMMIT").
  SUCTIONBENCH: ${{ vars.SUCTIONBENCH_REQUIREMENT }}
jobs:
  agreement:
    runs-on: ubuntu-latest
    timeout-minutes: 60
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: Install suctionbench with its pinned engines
        run: python -m pip install "$SUCTIONBENCH"
      - name: Validate every experiment (bad input is exit 2, naming file and field)
        run: for f in experiments/*.yaml; do suctionbench validate "$f"; done
      - name: Run every experiment at the ci profile and check it against its baseline
        run: |
          rc=0
          for f in experiments/*.yaml; do
            name=$(basename "$f" .yaml)
            suctionbench run "$f" --profile ci --out "runs/$name"
            suctionbench check "runs/$name" --baselines "baselines/$name" || rc=1
          done
          exit $rc
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: suctionbench-runs
          path: runs/

"""Fuzz: mutated experiment files end in exit 0 or a clean exit 2 within a second, no traceback.

Every shipped experiment file is mutated by the seeded `yaml_mutator` (text edits, hostile
values and keys, deep nesting, anchors and alias bombs, tags, oversized files, bytes that are not
UTF-8). `suctionbench validate` must answer 0 (`file: ok`) or 2 with one to a few lines
`file:line: field: what`; `suctionbench run` must refuse them with one line
and exit 2 too (or accept them when only the paper or ci profile is broken), and accept the
others (its trials are not run here); and a file that validates must load and expand at every
profile (what `run` does before its first trial). The default suite runs a few mutants per file; the
`paper`-marked variant runs 1000 and prints the slowest answer. Answer times are measured and
printed, never asserted (the project keeps speed out of pass/fail: a loaded machine is not a bug);
what keeps them short is structural: the limits of `harness.runs.yaml_input` are checked on the
event stream before any object is built.
"""

from __future__ import annotations

import contextlib
import io
import random
import re
import time
import traceback
from pathlib import Path

import pytest
from yaml_mutator import mutate

from suctionbench.harness.cli import MAX_SHOWN_PROBLEMS, main
from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.runs.experiments import expand
from suctionbench.harness.runs.schema import PROFILES, load_experiment

SHIPPED = sorted(EXPERIMENTS_DIR.glob("*.yaml")) + sorted(EXPERIMENTS_DIR.glob("examples/*.yaml"))


def _cli(argv: list[str]) -> tuple[int | None, str, str, str | None]:
    """(exit code, stdout, stderr, traceback or None) of `suctionbench ARGV`, in-process."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(argv)
        except SystemExit as exc:
            code = exc.code
        except BaseException:  # noqa: B036 - anything escaping main is a traceback to a user
            return None, out.getvalue(), err.getvalue(), traceback.format_exc()
    return code, out.getvalue(), err.getvalue(), None


def _run_accepts(path: Path, out_dir: Path) -> tuple[bool, list[str], float]:
    """Does `suctionbench run FILE` accept the file? (problems, seconds); no trial is run."""
    accepted = []

    def no_trials(experiment, out, **kwargs):
        accepted.append(experiment.name)
        return []

    start = time.perf_counter()
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr("suctionbench.harness.reproduce.run_experiment", no_trials)
        code, _, err, trace = _cli(["run", str(path), "--out", str(out_dir)])
    seconds = time.perf_counter() - start
    if trace is not None:
        return False, [f"run raised:\n{trace}"], seconds
    if accepted:
        return True, ([] if code == 0 else [f"run accepted the file but exit {code}"]), seconds
    if code != 2 or len(err.splitlines()) != 1:
        return False, [f"run refused the file with exit {code}, stderr {err!r}"], seconds
    return False, [], seconds


def check_mutant(path: Path, out_dir: Path) -> tuple[list[str], float]:
    """The problems of one mutant file (empty: it behaved) and the slowest answer in seconds."""
    start = time.perf_counter()
    code, out, err, trace = _cli(["validate", str(path)])
    slowest = time.perf_counter() - start
    if trace is not None:
        return [f"validate raised:\n{trace}"], slowest
    problems = []
    lines = err.splitlines()
    line_form = re.compile(rf"^{re.escape(str(path))}:\d+: \S[^\n]*?: \S")
    if code not in (0, 2):
        return [f"exit {code}, stderr {err[:500]!r}"], slowest
    if code == 0:
        if out.splitlines()[:1] != [f"{path}: ok"] or err:
            problems.append(f"exit 0 but stdout {out!r}, stderr {err!r}")
        for profile in (None, *PROFILES):
            t0 = time.perf_counter()
            try:
                expand(load_experiment(path, profile))
            except Exception:
                trace = traceback.format_exc()
                problems.append(f"validates, but profile {profile} fails:\n{trace}")
            slowest = max(slowest, time.perf_counter() - t0)
    else:
        if not 1 <= len(lines) <= MAX_SHOWN_PROBLEMS + 1:
            problems.append(f"exit 2 with {len(lines)} lines")
        problems += [f"not file:line: field: what: {line!r}" for line in lines
                     if not line_form.match(line)]  # fmt: skip
    accepted, run_problems, seconds = _run_accepts(path, out_dir)
    problems += run_problems
    slowest = max(slowest, seconds)
    # `run` checks the base and its profile (quick); `validate` checks every profile.
    if (
        accepted
        and code == 2
        and not all(
            re.search(r": profiles\.(paper|ci) -> ", line) for line in lines[:MAX_SHOWN_PROBLEMS]
        )
    ):
        problems.append(f"run accepted a file that validate refuses: {lines}")
    if code == 0 and not accepted and not run_problems:
        problems.append("run refused a file that validates")
    if out_dir.exists() and (not accepted or list(out_dir.iterdir())):
        problems.append("run wrote output")  # (an accepted run makes its empty --out)
    return problems, slowest


def fuzz(n: int, tmp_path: Path, seed: int = 0) -> tuple[dict[int, list[str]], float, int]:
    """`n` mutants, round-robin over the shipped files: (problems by seed, slowest answer in
    seconds, the seed of the slowest)."""
    failures: dict[int, list[str]] = {}
    slowest, slowest_seed = 0.0, seed
    texts = [p.read_text() for p in SHIPPED]
    for i in range(n):
        mutant_seed = seed + i
        rng = random.Random(mutant_seed)
        path = tmp_path / f"m{mutant_seed}_{SHIPPED[i % len(SHIPPED)].name}"
        path.write_bytes(mutate(texts[i % len(SHIPPED)], rng))
        problems, seconds = check_mutant(path, tmp_path / f"out{mutant_seed}")
        if seconds > slowest:
            slowest, slowest_seed = seconds, mutant_seed
        if problems:
            failures[mutant_seed] = problems
        path.unlink()
    return failures, slowest, slowest_seed


def mutant_file(seed: int, directory: Path) -> Path:
    """Write the mutant of `seed` (as `fuzz` makes it) to `directory`; its path."""
    i = seed % len(SHIPPED) if seed < 10_000 else (seed - 10_000) % len(SHIPPED)
    path = directory / f"m{seed}_{SHIPPED[i].name}"
    path.write_bytes(mutate(SHIPPED[i].read_text(), random.Random(seed)))
    return path


@pytest.fixture(autouse=True)
def _in_tmp(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # `run` writes nothing, but if it did, it would be here


def test_mutants_of_every_shipped_file_exit_0_or_2_without_traceback(tmp_path):
    failures, _, _ = fuzz(8 * len(SHIPPED), tmp_path)
    assert not failures, "\n".join(f"seed {s}: {p}" for s, ps in failures.items() for p in ps)


HOSTILE = {
    "deep_flow": "a: " + "[" * 3000 + "]" * 3000 + "\n",
    "deep_block": "".join(" " * i + f"k{i}:\n" for i in range(40)) + " " * 40 + "1\n",
    "alias_bomb": "a: &a [x, x, x, x, x, x, x, x, x]\n"
    + "".join(
        f"a{i}: &a{i} [{', '.join(['*a' if i == 1 else f'*a{i - 1}'] * 9)}]\n" for i in range(1, 8)
    ),
    "alias": "name: &n x\ndescription: *n\n",
    "big": "description: '" + "x" * 70_000 + "'\n",
    "bad_date": "schema_version: 1\nname: x\ndescription: 2019-13-45\n",
    "many_values": "tags: [" + ", ".join(["x"] * 6000) + "]\n",
}
EXPECTED = {
    "deep_flow": ":1: <yaml>: nested deeper than 12 levels",
    "deep_block": ":13: <yaml>: nested deeper than 12 levels",
    "alias_bomb": ":1: <yaml>: anchor &a not allowed",
    "alias": ":1: <yaml>: anchor &n not allowed",
    "big": ":1: <file>: 70016 bytes, over the limit of 32768 bytes",
    "bad_date": ":3: <yaml>: cannot read the value '2019-13-45': month must be in 1..12",
    "many_values": ":1: <yaml>: more than 2000 values in one file",
}


@pytest.mark.parametrize("case", HOSTILE)
def test_hostile_files_are_refused_with_one_line_before_building_objects(case, tmp_path):
    """Regression, issue 14: deep nesting ended in a RecursionError, an alias bomb took 10 s."""
    path = tmp_path / f"{case}.yaml"
    path.write_text(HOSTILE[case])
    code, _, err, trace = _cli(["validate", str(path)])
    assert trace is None and code == 2
    assert err.splitlines() == [err.strip()] and err.startswith(f"{path}{EXPECTED[case]}"), err


def _shipped(name: str) -> str:
    return (EXPERIMENTS_DIR / f"{name}.yaml").read_text()


UNRUNNABLE = {
    "prism_grasp": (
        _shipped("pvc_tube_grid").replace(
            "shape: cylinder, diameter_m: 0.048", "shape: prism, side_length_m: 0.05"
        ),
        "<experiment>: an acquisition object must be one of cylinder, sphere, box, not a prism",
    ),
    "pinch_without_angles": (
        re.sub(r"\n  vertex_angle_deg: \[4.*", "", _shipped("triangle_pinch")),
        "<experiment>: a pinch experiment needs a prism object and sweep.vertex_angle_deg",
    ),
    "curve_without_gaps": (
        re.sub(r"\n  gap_m: .*", "\n  seeds: [0]", _shipped("suction_force_curve")),
        "<experiment>: a suction_curve experiment needs sweep.gap_m",
    ),
    "map_without_mu": (
        re.sub(r"\n  mu: .*", "", _shipped("pinch_map")),
        "<experiment>: a pinch_map experiment needs sweep.vertex_angle_deg and sweep.mu",
    ),
    "orifice_wider_than_pad": (
        _shipped("pvc_tube_grid") + "orifice: {area_mm2: 500}\n",
        "orifice: the orifice of area_mm2 500 (diameter 25.2 mm) must be narrower than "
        "pad_width_m 0.016 m",
    ),
    "range_of_a_billion_points": (
        _shipped("pvc_tube_grid").replace("step: 0.005}", "step: 0.0000000001}", 1),
        "sweep.grid.x_m: more than 10000 points from start to stop by step",
    ),
    "too_many_trials": (
        # the shipped file lists 4 engines since Klamp't joined: 29 x 25 points, 3 conditions
        _shipped("pvc_tube_grid").replace("  rays: {", "  seeds: " + str(list(range(50)))
                                          + "\n  rays: {", 1),  # fmt: skip
        "<experiment>: the sweep gives up to 435000 trials, more than the 120000",
    ),
}


@pytest.mark.parametrize("case", UNRUNNABLE)
def test_files_that_expand_could_not_run_are_refused_by_validate_and_run(case, tmp_path):
    """Regression, issue 14: these validated, then `run` ended in a traceback (or expanded
    forever)."""
    text, expected = UNRUNNABLE[case]
    path = tmp_path / f"{case}.yaml"
    path.write_text(text)
    code, _, err, trace = _cli(["validate", str(path)])
    assert trace is None and code == 2
    assert expected in err.splitlines()[0], err
    code, _, err, trace = _cli(["run", str(path), "--out", str(tmp_path / "out")])
    assert trace is None and code == 2 and expected in err, err
    assert not (tmp_path / "out").exists()


def test_many_problems_are_cut_to_a_few_lines(tmp_path):
    path = tmp_path / "keys.yaml"
    path.write_text((EXPERIMENTS_DIR / "pvc_tube_grid.yaml").read_text()
                    + "".join(f"unknown_{i}: 1\n" for i in range(40)))  # fmt: skip
    code, _, err, _ = _cli(["validate", str(path)])
    lines = err.splitlines()
    assert code == 2 and len(lines) == MAX_SHOWN_PROBLEMS + 1
    assert lines[-1] == f"{path}:1: <file>: and {40 - MAX_SHOWN_PROBLEMS} more problems"


@pytest.mark.paper
def test_1000_mutants_give_no_traceback_and_print_the_slowest_answer(tmp_path):
    start = time.perf_counter()
    failures, slowest, slowest_seed = fuzz(1000, tmp_path, seed=10_000)
    print(f"\n1000 mutants: {len(failures)} with problems, slowest answer {slowest:.3f} s "
          f"(seed {slowest_seed}), {time.perf_counter() - start:.0f} s in all")  # fmt: skip
    assert not failures, "\n".join(f"seed {s}: {p}" for s, ps in failures.items() for p in ps)

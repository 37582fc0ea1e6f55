"""suctionbench: underwater grasping with fingertip suction (Stuart et al. 2019) replayed in
MuJoCo, PyBullet, DART and Klamp't, scored against the paper's results.

Exit codes (DESIGN.md): 0 ok, 1 a failed grasp or failed claims, 2 bad input (one clear line,
no traceback, nothing written), 3 engine or run failure.

Output directories: `run` and `reproduce` refuse an `--out` that cannot be a directory (a path
through a file) with exit 2 before anything runs, and one that cannot be written (read-only,
no permission) with exit 3. A write that fails during the run (the disk fills) stops it with
one line and exit 3; every file is written atomically, so the results written before stay
readable and the same command resumes once there is room.
"""

from __future__ import annotations

import argparse
import errno
import json
import math
import os
import sys
import tempfile
from pathlib import Path
from typing import Any

from suctionbench.adapters import ENGINES, REPRODUCE_ENGINES, engine_version
from suctionbench.adapters.contact_profiles import PROFILES as CONTACT_PROFILES

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_ENGINE = 0, 1, 2, 3
MAX_SHOWN_PROBLEMS = 8
"""`validate` prints at most this many problems, then one line counting the rest."""


class BadInput(Exception):
    """A user error: reported as one line, exit code 2."""


class CannotWrite(Exception):
    """A run that cannot write its results: reported as one line, exit code 3."""


_BAD_PATH_ERRNOS = (errno.ENOTDIR, errno.EISDIR, errno.EEXIST, errno.ENAMETOOLONG, errno.ELOOP)


def _usable_out_dir(out: Path) -> None:
    """Make `out` and check it can be written, before anything runs.

    Raises:
        BadInput: `out` cannot be a directory (it, or a parent, is a file).
        CannotWrite: the directory cannot be made or written (read-only, no permission, full).
    """
    if out.exists() and not out.is_dir():
        raise BadInput(f"--out {out}: exists and is not a directory")
    parent = out.absolute()
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if not parent.is_dir():
        raise BadInput(f"--out {out}: {parent} is not a directory")
    try:
        out.mkdir(parents=True, exist_ok=True)
        fd, probe = tempfile.mkstemp(dir=out, prefix=".write-probe.", suffix=".tmp")
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        if exc.errno in _BAD_PATH_ERRNOS:
            raise BadInput(f"--out {out}: {exc.strerror or exc}") from None
        raise CannotWrite(f"cannot write in {out}: {exc}") from None


def _stopped_writing(out: Path, exc: OSError) -> CannotWrite:
    return CannotWrite(
        f"run stopped: {exc} (the results written before are kept in {out}; "
        "run the same command again to resume)"
    )


class _HelpFormatter(argparse.HelpFormatter):
    """Every option's default in ``--help``, unless its help already says it (or it is off)."""

    def _get_help_string(self, action):
        text = action.help or ""
        if (
            not action.option_strings
            or "default" in text
            or action.default in (None, False, [], (), argparse.SUPPRESS)
        ):
            return text
        return f"{text} (default: %(default)s)"


class _Parser(argparse.ArgumentParser):
    def __init__(self, *args, **kwargs):
        kwargs.setdefault("formatter_class", _HelpFormatter)
        super().__init__(*args, **kwargs)

    def error(self, message: str):  # one clear line, exit 2 (argparse's own convention too)
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message}\n")


def _key_value(text: str) -> tuple[str, str]:
    if "=" not in text:
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE, got {text!r}")
    key, value = text.split("=", 1)
    return key.strip(), value.strip()


def _number(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number, got {text!r}") from None


def _positive(text: str) -> float:
    value = _number(text)
    if not (math.isfinite(value) and value > 0.0):
        raise argparse.ArgumentTypeError(f"must be a positive number, got {text!r}")
    return value


def _finite(text: str) -> float:
    value = _number(text)
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"must be a finite number, got {text!r}")
    return value


def _cmd_hand_export(args) -> int:
    from suctionbench.harness.model.hand_model import export

    try:
        out = export(args.format, Path(args.out), dict(args.arg or []))
    except ValueError as exc:
        raise BadInput(str(exc)) from None
    print(f"wrote {out}")
    return EXIT_OK


def _cmd_trial(args) -> int:
    from suctionbench.adapters.contact_profiles import grasp_solver_defaults
    from suctionbench.harness.trials.acquisition import (
        AcquisitionTrial,
        ObjectParams,
        run_acquisition,
    )

    if args.object == "cylinder":
        if args.length_m is None:
            raise BadInput("--length-m is required for a cylinder")
        dims = (("radius_m", 0.5 * args.diameter_m), ("length_m", args.length_m))
    else:
        dims = (("radius_m", 0.5 * args.diameter_m),)
    trial = AcquisitionTrial(
        engine=args.engine,
        condition=args.condition,
        object=ObjectParams(shape=args.object, dims=dims, mass_kg=args.mass_kg),
        x_m=args.x_m,
        y_m=args.y_m,
        tilt_deg=args.tilt_deg,
        pump_scale=args.pump_scale,
        end_when_settled=not args.full_hold,
        solver=tuple(sorted(grasp_solver_defaults(args.engine).items())),
    )
    recorder = None
    if args.mcap:
        from suctionbench.harness.logs.mcap import TrialRecorder

        recorder = TrialRecorder.for_single_trial(Path(args.mcap), trial)
    try:
        result = run_acquisition(trial, recorder=recorder)
        if recorder is not None:
            recorder.finish(result)
    except ImportError as exc:
        print(f"suctionbench: engine {args.engine!r} is not available: {exc}", file=sys.stderr)
        return EXIT_ENGINE
    finally:
        if recorder is not None:
            recorder.close()
    report = {"engine": args.engine, **result.to_dict()}
    if args.json:
        print(json.dumps(report, default=_json_default))
    else:
        pos = ", ".join(f"{x:+.4f}" for x in result.final_position_m)
        print(
            f"{args.engine} {result.engine_version}: {result.outcome} "
            f"(object at [{pos}] m after {result.sim_time_s:.3f} s simulated, "
            f"{result.wall_time_s:.2f} s wall; peak suction {result.peak_suction_n:.3f} N, "
            f"peak drag {result.peak_drag_n:.4f} N)"
        )
    if result.outcome == "diverged":
        return EXIT_ENGINE
    return EXIT_OK if result.success else EXIT_FAILED


def _json_default(value):
    if isinstance(value, float) and math.isnan(value):
        return None
    if hasattr(value, "tolist"):
        return value.tolist()
    return str(value)


def _cmd_validate(args) -> int:
    from suctionbench.harness.runs.schema import validate_file

    problems = validate_file(args.file)
    for line in problems[:MAX_SHOWN_PROBLEMS]:
        print(line, file=sys.stderr)
    if len(problems) > MAX_SHOWN_PROBLEMS:
        rest = len(problems) - MAX_SHOWN_PROBLEMS
        print(f"{args.file}:1: <file>: and {rest} more problems", file=sys.stderr)
    if problems:
        return EXIT_BAD_INPUT
    print(f"{args.file}: ok")
    for line in _trial_counts(args.file):
        print(line)
    return EXIT_OK


def _trial_counts(path: str) -> list[str]:
    """Per profile, the trials per engine: exact for a fixed sweep, the first round of an
    adaptive one (its search adds rounds only where a region's edge or a ray needs them)."""
    from collections import Counter

    from suctionbench.harness.runs.rounds import FixedPlan, experiment_plan
    from suctionbench.harness.runs.schema import load_experiment

    lines = []
    for profile in ("quick", "ci", "paper"):
        plan = experiment_plan(load_experiment(path, profile))
        counts = Counter(record.engine for record in plan.next_round({}))
        text = ", ".join(f"{engine} {n}" for engine, n in counts.items())
        if isinstance(plan, FixedPlan):
            lines.append(f"  --profile {profile}: {sum(counts.values())} trials ({text})")
        else:
            lines.append(
                f"  --profile {profile}: a search from {sum(counts.values())} trials ({text}), "
                "more rounds where a region's edge or a ray needs them"
            )
    return lines


def _cmd_schema(args) -> int:
    from suctionbench.harness.runs.schema import json_schema

    print(json.dumps(json_schema(), indent=2))
    return EXIT_OK


def _engines_arg(text: str) -> tuple[str, ...]:
    engines = tuple(e.strip() for e in text.split(",") if e.strip())
    if not engines:
        raise argparse.ArgumentTypeError(f"names no engine; valid: {', '.join(ENGINES)}")
    for engine in engines:
        if engine not in ENGINES:
            raise argparse.ArgumentTypeError(
                f"unknown engine {engine!r}; valid: {', '.join(ENGINES)}"
            )
    return engines


def _perturbation_arg(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a whole number >= 0, got {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be a whole number >= 0, got {text!r}")
    return value


def _add_perturbation_arg(parser) -> None:
    parser.add_argument(
        "--perturb",
        type=_perturbation_arg,
        default=0,
        metavar="K",
        help="perturbed member K of the sensitivity ensemble: every trial's seed is offset by "
        "K, so each free body starts 1 um off, a run that differs only in its rounding "
        "(results/baselines/README.md; default: 0, the nominal run)",
    )


def _workers_arg(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a whole number >= 1, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {text!r}")
    return value


def _cmd_run(args) -> int:
    from suctionbench.harness.reproduce import run_experiment, with_contact, with_perturbation
    from suctionbench.harness.runs.schema import ExperimentError, load_experiment

    try:
        experiment = with_perturbation(
            with_contact(load_experiment(args.file, args.profile), args.contact), args.perturb
        )
    except ExperimentError as exc:
        raise BadInput(str(exc).splitlines()[0]) from None
    if args.engines is not None:
        absent = [e for e in args.engines if e not in experiment.engines]
        if absent:
            raise BadInput(
                f"{args.file}: engines: {', '.join(absent)} not in the experiment's engines "
                f"[{', '.join(experiment.engines)}] (--engines only narrows them)"
            )
    out = Path(args.out) if args.out else Path("results/runs") / experiment.name
    _usable_out_dir(out)
    try:
        table = run_experiment(
            experiment, out, record=args.record, profile=args.profile, **_execution(args)
        )
    except OSError as exc:
        raise _stopped_writing(out, exc) from None
    if table is None:
        return EXIT_ENGINE
    print(f"results in {out}/trials.parquet ({len(table)} trials), run.json, log.mcap")
    if experiment.kind == "acquisition" and len(table) and (out / "run.json").is_file():
        from suctionbench.harness.scoring.run_summary import acquisition_summary

        for line in acquisition_summary(out):
            print(line)
    return EXIT_OK


def _cmd_check(args) -> int:
    from suctionbench.harness.scoring.check import run_from_args

    return run_from_args(args)


def _checked_skin(args) -> float | None:
    """`--skin`'s stiffness [N/m] (`default`: the hand's, hand_description/mechanics.yaml), None
    without it; a contact other than stiff under it, or a stiffness whose step some engine
    cannot hold, is bad input, before anything is written."""
    if args.skin is None:
        return None
    from suctionbench.harness.model.hand import HandMechanics
    from suctionbench.harness.paths import EXPERIMENTS_DIR
    from suctionbench.harness.reproduce import with_skin_option
    from suctionbench.harness.runs.catalogue import PAPER_EXPERIMENTS
    from suctionbench.harness.runs.experiments import trial_timestep_s
    from suctionbench.harness.runs.schema import load_experiment

    stiffness = HandMechanics.load().skin_stiffness_n_per_m if args.skin == "default" else args.skin
    given = args.skin if args.skin == "default" else f"{args.skin:g}"
    if args.contact not in (None, "stiff"):
        raise BadInput(
            f"--skin {given}: the skin needs the stiff contact under it (docs/skin.md), "
            f"not --contact {args.contact}"
        )
    for name in PAPER_EXPERIMENTS:
        experiment = load_experiment(EXPERIMENTS_DIR / f"{name}.yaml", args.profile)
        try:
            skinned = with_skin_option(experiment, stiffness)
            if skinned is not experiment:
                for engine in args.engines or skinned.engines:
                    trial_timestep_s(skinned, engine)
        except ValueError as exc:
            first = str(exc).splitlines()[0].removeprefix("Value error, ")
            raise BadInput(f"--skin {given}: {name}: {first}") from None
    return stiffness


def _cmd_reproduce(args) -> int:
    from suctionbench.harness.reproduce import reproduce

    skin_n_per_m = _checked_skin(args)
    out = Path(args.out) if args.out else Path("results/runs") / f"reproduce-{args.profile}"
    _usable_out_dir(out)
    try:
        return reproduce(
            profile=args.profile,
            out=out,
            contact=args.contact,
            skin_n_per_m=skin_n_per_m,
            perturbation=args.perturb,
            **_execution(args),
        )
    except OSError as exc:
        raise _stopped_writing(out, exc) from None


def _cmd_contact_study(args) -> int:
    from suctionbench.harness.contact_study import run_study

    out = Path(args.out) if args.out else Path("results/runs") / f"contact-study-{args.profile}"
    _usable_out_dir(out)
    try:
        return run_study(profile=args.profile, out=out, **_execution(args))
    except OSError as exc:
        raise _stopped_writing(out, exc) from None


def _stiffnesses_arg(text: str) -> list[float]:
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a list of numbers: {text!r}") from None
    if not values or not all(v > 0 and math.isfinite(v) for v in values):
        raise argparse.ArgumentTypeError(f"takes positive stiffnesses in N/m, got {text!r}")
    return values


def _skin_arg(text: str) -> float | str:
    if text.strip() == "default":
        return "default"
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"takes a stiffness in N/m or `default`, got {text!r}"
        ) from None
    if not (value > 0 and math.isfinite(value)):
        raise argparse.ArgumentTypeError(f"takes a positive stiffness in N/m, got {text!r}")
    return value


def _grid_step_arg(text: str) -> tuple[str, float]:
    engine, sep, value = text.partition("=")
    if not sep or engine.strip() not in ENGINES:
        raise argparse.ArgumentTypeError(
            f"takes ENGINE=METRES with ENGINE one of {', '.join(ENGINES)}, got {text!r}"
        )
    try:
        step = float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a step in metres: {value!r}") from None
    if not (step > 0.0 and math.isfinite(step)):
        raise argparse.ArgumentTypeError(f"takes a positive step in metres, got {value!r}")
    return engine.strip(), step


def _cmd_skin_study(args) -> int:
    from pydantic import ValidationError

    from suctionbench.harness.paths import EXPERIMENTS_DIR
    from suctionbench.harness.runs.experiments import trial_timestep_s
    from suctionbench.harness.runs.schema import load_experiment
    from suctionbench.harness.skin_study import GRID, run_study, with_grid_step, with_skin

    steps = dict(args.grid_step or [])
    engines = args.engines or list(ENGINES)
    missing = sorted(set(steps) - set(engines))
    if missing:
        raise BadInput(f"--grid-step: {', '.join(missing)} is not among --engines")
    base = load_experiment(EXPERIMENTS_DIR / f"{GRID}.yaml", args.profile)
    for stiffness in args.stiffnesses:
        try:
            skinned = with_skin(base, stiffness)
            for engine in engines:
                trial_timestep_s(skinned, engine)
        except ValueError as exc:
            raise BadInput(f"--stiffnesses {stiffness:g}: {exc}") from None
    for engine, step in steps.items():
        try:
            with_grid_step(base, step)
        except ValidationError as exc:
            first = exc.errors()[0]["msg"].removeprefix("Value error, ")
            raise BadInput(f"--grid-step {engine}={step:g}: {first}") from None
    out = Path(args.out) if args.out else Path("results/runs") / f"skin-study-{args.profile}"
    _usable_out_dir(out)
    try:
        return run_study(
            profile=args.profile, stiffnesses=args.stiffnesses, out=out, grid_steps_m=steps,
            **_execution(args),
        )  # fmt: skip
    except OSError as exc:
        raise _stopped_writing(out, exc) from None


def _versions_arg(text: str) -> list[str]:
    versions = [v.strip() for v in text.split(",") if v.strip()]
    if not versions:
        raise argparse.ArgumentTypeError("names no version")
    return versions


def _cmd_drift(args) -> int:
    from suctionbench.harness.drift import drift

    out = Path(args.out)
    _usable_out_dir(out)
    results = drift(args.engine, args.versions, args.profile, out, workers=args.workers)
    return EXIT_OK if any(r.status == "ok" for r in results) else EXIT_ENGINE


def _add_execution_args(
    parser,
    default_engines: tuple[str, ...] | None = None,
    contact: bool = True,
    default_out: str = "results/runs/<name>",
) -> None:
    parser.add_argument(
        "--engines",
        type=_engines_arg,
        default=default_engines,
        help="comma-separated engines (default: "
        + (",".join(default_engines) if default_engines else "the experiment file's engines")
        + ")",
    )
    parser.add_argument(
        "--profile",
        choices=("quick", "paper", "ci"),
        default="quick",
        help="sampling resolution: quick (minutes, shows the pipeline), ci (the CI gate's "
        "profile), paper (the resolution that decides a finding)",
    )
    parser.add_argument(
        "--workers", type=_workers_arg, default=None, help="worker processes (default: all cores)"
    )
    parser.add_argument(
        "--executor",
        choices=("local", "dask"),
        default="local",
        help="local processes, or a Dask cluster (--scheduler)",
    )
    parser.add_argument(
        "--scheduler", default=None, help="Dask scheduler address (default: a LocalCluster)"
    )
    parser.add_argument("--out", default=None, help=f"output directory (default: {default_out})")
    if not contact:
        return
    parser.add_argument(
        "--contact",
        choices=tuple(CONTACT_PROFILES),
        default=None,
        help="contact settings: the engines' defaults, the probe-matched profile "
        "(docs/contact_compliance.md) or the stiff one under the skin (docs/skin.md) "
        "(default: the experiment's `contact:`)",
    )


def _execution(args) -> dict[str, Any]:
    """Where and how to run, from `_add_execution_args`'s options: keywords of both runners."""
    return {
        "engines": args.engines,
        "workers": args.workers,
        "executor": args.executor,
        "scheduler": args.scheduler,
    }


def version_text() -> str:
    """``suctionbench X.Y.Z`` and one line per engine with its installed version."""
    from importlib.metadata import version

    lines = [f"suctionbench {version('suctionbench')}"]
    lines += [f"  {engine} {engine_version(engine)}" for engine in ENGINES]
    return "\n".join(lines)


class _VersionAction(argparse.Action):
    """``--version``: the lines of `version_text`, kept as lines (argparse's own would wrap)."""

    def __init__(self, option_strings, dest, **kwargs):
        super().__init__(option_strings, dest, nargs=0, **kwargs)

    def __call__(self, parser, namespace, values, option_string=None):
        print(version_text())
        parser.exit(0)


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of every subcommand."""
    parser = _Parser(prog="suctionbench", description=" ".join(__doc__.split("\n\n")[0].split()))
    parser.add_argument(
        "--version", action=_VersionAction, help="print the version and each engine's version"
    )
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    hand = sub.add_parser("hand", help="the hand description")
    hand_sub = hand.add_subparsers(dest="hand_command", required=True, parser_class=_Parser)
    exp = hand_sub.add_parser("export", help="write the compiled hand (xacrodoc, no ROS)")
    exp.add_argument("--format", choices=("urdf", "mjcf"), required=True, help="output format")
    exp.add_argument("--out", required=True, help="output file")
    exp.add_argument(
        "--arg", action="append", type=_key_value, metavar="NAME=VALUE", help="xacro argument"
    )
    exp.set_defaults(func=_cmd_hand_export)

    trial = sub.add_parser("trial", help="run one grasp-acquisition trial (Sec. IV)")
    trial.add_argument("--engine", choices=tuple(ENGINES), required=True, help="physics engine")
    trial.add_argument(
        "--object", choices=("cylinder", "sphere"), default="cylinder", help="object shape"
    )
    trial.add_argument(
        "--diameter-m", type=_positive, default=0.048, help="object diameter [m] (Sec. IV-A)"
    )
    trial.add_argument("--length-m", type=_positive, default=0.1, help="cylinder length [m]")
    trial.add_argument("--mass-kg", type=_positive, default=0.110, help="object mass [kg]")
    trial.add_argument(
        "--x-m", type=_finite, default=0.0, help="object start across the palm [m] (Fig. 6)"
    )
    trial.add_argument(
        "--y-m", type=_finite, default=0.0, help="object start away from the palm [m] (Fig. 6)"
    )
    trial.add_argument(
        "--tilt-deg", type=_finite, default=0.0, help="object tilt about x [deg] (Sec. IV-D)"
    )
    trial.add_argument(
        "--pump-scale", type=_finite, default=1.0, help="factor on the pump's Q_max and F_max"
    )
    trial.add_argument(
        "--condition",
        choices=("no_hydro", "drag", "drag_suction"),
        default="drag_suction",
        help="water model: none, drag only, or drag and fingertip suction (Sec. IV)",
    )
    trial.add_argument(
        "--full-hold",
        action="store_true",
        help="run the whole 0.5 s hold even when the grasp settles before it "
        "(default: a settled grasp is classified 0.1 s later; harness.trials.settling)",
    )
    trial.add_argument("--json", action="store_true", help="print one JSON object")
    trial.add_argument("--mcap", help="record the trial to this MCAP file")
    trial.set_defaults(func=_cmd_trial)

    val = sub.add_parser("validate", help="check an experiment file against the schema")
    val.add_argument("file", help="experiment YAML file")
    val.set_defaults(func=_cmd_validate)

    sch = sub.add_parser("schema", help="print the JSON Schema of experiment files")
    sch.set_defaults(func=_cmd_schema)

    run = sub.add_parser("run", help="run one experiment file")
    run.add_argument("file", help="experiment YAML file")
    _add_execution_args(run)
    _add_perturbation_arg(run)
    run.add_argument(
        "--record",
        choices=("default", "all", "failures", "none"),
        default="default",
        help="which trials go to log.mcap",
    )
    run.set_defaults(func=_cmd_run)

    from suctionbench.harness.scoring.check_args import add_check_arguments

    chk = sub.add_parser("check", help="score a run against the published claims")
    add_check_arguments(chk)
    chk.set_defaults(func=_cmd_check)

    rep = sub.add_parser("reproduce", help="run every paper experiment, score, report")
    _add_execution_args(rep, REPRODUCE_ENGINES, default_out="results/runs/reproduce-<profile>")
    _add_perturbation_arg(rep)
    rep.add_argument(
        "--skin",
        type=_skin_arg,
        default=None,
        metavar="N_PER_M",
        help="the orifice's skin on every grasp-acquisition experiment, on stiff contact: its "
        "stiffness in N/m, or `default` for the hand's (docs/skin.md; default: each "
        "experiment's hand, no skin in the paper experiments)",
    )
    rep.set_defaults(func=_cmd_reproduce)

    dft = sub.add_parser(
        "drift",
        help="run a profile under other releases of one engine (each in its own environment "
        "from PyPI) and record what moved",
    )
    dft.add_argument("--engine", choices=tuple(ENGINES), required=True, help="the engine")
    dft.add_argument(
        "--versions",
        type=_versions_arg,
        required=True,
        metavar="V1,V2,...",
        help="comma-separated releases of the engine's PyPI distribution",
    )
    dft.add_argument(
        "--profile", choices=("quick", "paper", "ci"), default="ci", help="the profile run"
    )
    dft.add_argument(
        "--workers", type=_workers_arg, default=None, help="worker processes (default: all cores)"
    )
    dft.add_argument(
        "--out", default="results/drift", help="environments, runs and what moved go here"
    )
    dft.set_defaults(func=_cmd_drift)

    study = sub.add_parser(
        "contact-study",
        help="the contact probe and the PVC grid with default and matched contact, and their "
        "report",
    )
    _add_execution_args(
        study, tuple(ENGINES), contact=False, default_out="results/runs/contact-study-<profile>"
    )
    study.set_defaults(func=_cmd_contact_study)
    from suctionbench.harness.skin_study import STIFFNESSES_N_PER_M

    skin = sub.add_parser(
        "skin-study",
        help="the PVC grid with the orifice's skin at several stiffnesses and without it, on "
        "stiff contact, and its report",
    )
    _add_execution_args(
        skin, tuple(ENGINES), contact=False, default_out="results/runs/skin-study-<profile>"
    )
    skin.add_argument(
        "--stiffnesses",
        type=_stiffnesses_arg,
        default=list(STIFFNESSES_N_PER_M),
        metavar="K1,K2,...",
        help="skin stiffnesses [N/m]",
    )
    skin.add_argument(
        "--grid-step",
        type=_grid_step_arg,
        action="append",
        metavar="ENGINE=METRES",
        help="an engine's own grid step, e.g. klampt=0.01 to search Klamp't's regions to 1 cm "
        "where the paper profile goes to 5 mm (its trials cost several times the others'); "
        "repeatable; the report names every engine's step",
    )
    skin.set_defaults(func=_cmd_skin_study)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except BadInput as exc:
        print(f"suctionbench: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except CannotWrite as exc:
        print(f"suctionbench: error: {exc}", file=sys.stderr)
        return EXIT_ENGINE
    except OSError as exc:  # another command's output path (`--mcap`, `hand export --out`)
        print(f"suctionbench: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT if exc.errno in _BAD_PATH_ERRNOS else EXIT_ENGINE
    except KeyboardInterrupt:
        print("suctionbench: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())

"""Command line: ``harness run | batch | paper | localize | bench | replot`` (``main(argv=None)``, registered as ``harness``)."""

from __future__ import annotations

import argparse
import contextlib
import os
import sys
from pathlib import Path

from harness import interrupts
from harness.errors import UserError, one_line

__all__ = ["main"]


class _Parser(argparse.ArgumentParser):
    """argparse with its errors on one line (``harness run: error: argument --grid: ...``), exit 2."""

    def error(self, message: str):
        self.exit(2, f"harness: error: {one_line(' '.join(message.split()))} (see {self.prog} --help)\n")


def _version() -> str:
    """The installed distribution's version, else ``pyproject.toml``'s of this source tree."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("coop-radar-harness")
    except PackageNotFoundError:
        import re

        try:
            text = (Path(__file__).resolve().parent.parent / "pyproject.toml").read_text()
        except OSError:
            return "unknown"
        m = re.search(r'^version\s*=\s*"([^"]+)"', text, re.M)
        return f"{m.group(1)} (source tree, not installed)" if m else "unknown"


def _grid(parser: argparse.ArgumentParser) -> None:
    from harness.preflight import number

    parser.add_argument(
        "--grid", nargs=2, type=number(int, ge=1), metavar=("M_TAU", "M_THETA"), default=None,
        help="FFT grid sizes over delay and angle (default: the estimator's own)",
    )


def _check_grid(grid) -> None:
    """A ``--grid`` of at most :data:`harness.config.MAX_GRID_CELLS` cells, else a one-line UserError."""
    from harness.config import grid_cells_problem

    if grid is not None and grid_cells_problem(grid):
        raise UserError(f"--grid {grid[0]} {grid[1]}: {grid_cells_problem(grid)}")


#: Most processes ``--workers`` may ask for.
MAX_WORKERS = 256
_WORKERS_HELP = ("processes working at once, 1 to " + str(MAX_WORKERS) + "; 1: no extra process ({what}; default: one per CPU)")


def default_scenario() -> Path:
    """``scenarios/default.yaml`` of the source tree this package runs from, else of the cwd."""
    here = Path(__file__).resolve().parent.parent / "scenarios" / "default.yaml"
    return here if here.is_file() else Path("scenarios") / "default.yaml"


def _cmd_run(args: argparse.Namespace) -> int:
    from concurrent.futures.process import BrokenProcessPool

    from harness.config import load_scenario
    from harness.errors import ToolError
    from harness.preflight import check_run_folder, check_scenario_files
    from harness.run import run_scenario

    path = Path(args.scenario) if args.scenario else default_scenario()
    overrides = list(args.set or [])
    if args.seed is not None:
        overrides.append(f"simulation.seed={args.seed}")
    # every check happens before anything is written or SUMO starts
    scenario = load_scenario(path, overrides)
    check_scenario_files(scenario, source=str(path))
    out = Path(args.out) if args.out else Path("results") / (scenario.name or path.stem)
    check_run_folder(out, option="--out" if args.out else "run folder")
    if args.format != "csv":
        from harness.io.parquet import require_pyarrow

        require_pyarrow()
    if args.check:
        print(f"{path}: ok; would run {scenario.name} into {out}/")
        return 0
    try:
        result = run_scenario(scenario, out=out, progress=not args.quiet, time_bin_s=args.time_bin,
                              workers=args.workers, table_format=args.format)
    except KeyboardInterrupt as exc:
        # the run was written into a temporary sibling, removed on the way out
        what = interrupts.signal_name(exc)
        if getattr(exc, "committed", False):
            print(f"harness: interrupted ({what}) as the run completed; {out}/ holds its results", file=sys.stderr)
        else:
            print(f"harness: interrupted ({what}); {out}/ is as it was before the run", file=sys.stderr)
        return interrupts.exit_status(exc)
    except BrokenProcessPool:
        print(f"harness: error: a localizer worker process died (killed, or out of memory: fewer --workers, "
              f"or 1, need less); {out}/ is as it was before the run", file=sys.stderr)
        return 1
    except ToolError as exc:  # a SUMO tool refused the inputs: nothing was kept
        raise UserError(f"{path}: {exc}; {out}/ is as it was before the run") from None
    m = result.manifest
    print(f"\n{scenario.name}: seed {m['seed']}, {m['counts']['frames']} frames "
          f"({m['counts']['frames_no_targets']} without targets, {m['counts']['frames_no_coop']} without a "
          f"cooperator), wall {m['wall_s']:.1f} s")
    print(result.summary.to_string(index=False, float_format=lambda v: f"{v:.4g}"))
    if m["counts"]["frames"] == 0:
        print(f"harness: warning: the run made no radar frame: no vehicle was driving from warmup_s "
              f"({scenario.simulation.warmup_s:g} s) to duration_s ({scenario.simulation.duration_s:g} s); look at the "
              f"demand (vehicle_class, min_distance_m, the route files' departures) and {out}/sumo/", file=sys.stderr)
    if not args.quiet:
        from harness.run import format_profile

        print(format_profile(m))
    tables = {"csv": "targets.csv, frames.csv", "parquet": "targets.parquet, frames.parquet",
              "both": "targets and frames as .csv and .parquet"}[args.format]
    print(f"wrote {out}/ ({tables}, summary.csv, timeseries.csv, plots, vehicles.npz, manifest.json, sumo/)")
    return 0


def _cmd_batch(args: argparse.Namespace) -> int:
    import os

    from harness.batch import aggregate, batch_table, dask_client, parse_seeds, plan_batch, run_batch
    from harness.io.atomic import atomic_path
    from harness.preflight import check_output_dir

    if args.scheduler and args.executor != "dask":
        raise UserError("--scheduler needs --executor dask")
    if args.scheduler and args.workers is not None:
        raise UserError("--workers does not apply to a running Dask scheduler (its workers are given)")
    cpus = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    workers = args.workers if args.workers is not None else cpus
    out = Path(args.out)
    check_output_dir(out)
    seeds = parse_seeds(args.seeds, limit=args.max_runs) if args.seeds is not None else None
    # every configuration and its files are checked (and the cluster too) before anything is written
    jobs = plan_batch(args.scenarios, out=out, seeds=seeds, overrides=list(args.set or []), max_runs=args.max_runs,
                      check_files=True)
    if args.check:
        print(f"ok: {len(jobs)} runs into {out}/")
        return 0
    with contextlib.ExitStack() as stack:
        client = (stack.enter_context(dask_client(args.scheduler, workers=workers))
                  if args.executor == "dask" else None)
        where = (f"Dask scheduler {client.scheduler.address}" if client is not None
                 else f"{workers} local process{'es' if workers > 1 else ''}")
        print(f"{len(jobs)} runs on {where}; out {out}/", file=sys.stderr)
        out.mkdir(parents=True, exist_ok=True)
        try:
            results = run_batch(jobs, executor=args.executor, workers=workers, client=client,
                                time_bin_s=args.time_bin, progress=not args.quiet)
        except KeyboardInterrupt as exc:
            print(f"harness: interrupted ({interrupts.signal_name(exc)}); finished runs are kept, the same "
                  f"command resumes the batch", file=sys.stderr)
            return interrupts.exit_status(exc)
    table = batch_table(jobs, results, out=out)
    with atomic_path(out / "batch_summary.csv") as tmp:
        table.to_csv(tmp, index=False, float_format="%.6g")
    counts = {s: sum(r["status"] == s for r in results) for s in ("done", "skipped", "failed")}
    agg = aggregate(table)
    if len(agg):
        print("\nacross seeds: mean and 95% interval (t-interval on the log scale)")
        agg["overrides"] = agg["overrides"].replace("", "-")
        print(agg.to_string(index=False, float_format=lambda v: f"{v:.4g}", na_rep="-"))
    for job, res in zip(jobs, results):
        if res["status"] == "failed":
            print(f"failed: {job.run_dir.relative_to(out.resolve())}: {res['error']}", file=sys.stderr)
    print(f"{counts['done']} done, {counts['skipped']} skipped (already complete), {counts['failed']} failed; "
          f"wrote {out}/batch_summary.csv")
    return 1 if counts["failed"] else 0


def _cmd_paper(args: argparse.Namespace) -> int:
    from harness.paper import run_paper
    from harness.preflight import check_output_dir

    _check_grid(args.grid)
    check_output_dir(args.out)
    run_paper(out=Path(args.out), trials=args.trials, snr_r_db=args.snr_r, grid=tuple(args.grid), seed=args.seed)
    return 0


def _cmd_localize(args: argparse.Namespace) -> int:
    from harness.offline import localize_files
    from harness.localize.pipeline import LocalizerOptions

    _check_grid(args.grid)
    try:
        options = LocalizerOptions(
            estimator=args.estimator, grid=None if args.grid is None else tuple(args.grid),
            association=args.association, fusion=args.fusion, pfa=args.pfa, cooperative=args.cooperative,
        )
    except ValueError as exc:
        raise UserError(str(exc)) from None
    if not 0 < args.pfa <= 0.1:
        raise UserError(f"--pfa must be in (0, 0.1], got {args.pfa:g}")
    if args.out is not None:
        from harness.preflight import check_output_file

        check_output_file(args.out)
    localize_files(args.files, options=options, out=None if args.out is None else Path(args.out),
                   max_targets=args.max_targets, detection=args.detection, progress=not args.quiet)
    return 0


def _cmd_bench(args: argparse.Namespace) -> int:
    from harness.bench import format_table, plot_scaling, run_bench, write_records
    from harness.preflight import check_output_file

    for option, value in (("--json", args.json), ("--csv", args.csv), ("--plot", args.plot)):
        if value is not None:
            check_output_file(value, option=option)
    try:
        records = run_bench(
            ks=tuple(args.k), frames=args.frames, frames_min=args.frames_min, frames_paper=args.frames_paper,
            frames_single=args.frames_single, two_step_k=tuple(args.two_step_k), repeats=args.repeats,
            max_seconds=args.max_seconds, cooperative=args.cooperative, detection=args.detection,
            snr_r_db=args.snr_r, seed=args.seed, workers=args.workers,
            progress=lambda r: print(f"bench: {r.method} K={r.K}: {r.frames_per_s:.1f} frames/s "
                                     f"({r.frames} frames)", file=sys.stderr),
        )
    except ValueError as exc:
        raise UserError(str(exc)) from None
    print(format_table(records))
    write_records(records, json_path=args.json, csv_path=args.csv)
    if args.plot is not None:
        plot_scaling(records, args.plot)
        print(f"wrote {args.plot}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    from harness.batch import MAX_RUNS
    from harness.localize.associate import ASSOCIATIONS
    from harness.localize.estimate import DETECTIONS, ESTIMATORS
    from harness.localize.pipeline import COOPERATIVE_METHODS
    from harness.localize.fuse import FUSIONS
    from harness.offline import MAX_TARGETS
    from harness.preflight import number

    pos_int, count = number(int, ge=1), number(int, ge=0)
    # each worker is a process holding numpy, scipy and its blocks (100-200 MB): more than
    # this is a typo, not a machine
    workers = number(int, ge=1, le=MAX_WORKERS)
    parser = _Parser(prog="harness", description=__doc__)
    parser.add_argument("--version", action="version", version=f"%(prog)s {_version()}")
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("run", help="run a SUMO scenario end to end (default: scenarios/default.yaml)")
    p.add_argument("scenario", nargs="?", default=None, metavar="SCENARIO.yaml")
    p.add_argument("--out", default=None, help="run folder (default results/<scenario name>)")
    p.add_argument("--seed", type=number(int, ge=0, le=2**31 - 1), default=None, help="override simulation.seed")
    p.add_argument("--set", action="append", metavar="KEY=VALUE", help="override a scenario field (repeatable)")
    p.add_argument("--time-bin", type=number(float, gt=0), default=10.0,
                   help="timeseries.csv bin width in s (default 10)")
    p.add_argument("--quiet", action="store_true", help="no progress bar, no report of where the time went")
    p.add_argument("--workers", type=workers, default=None,
                   help=_WORKERS_HELP.format(what="localize in the SUMO process"))
    p.add_argument("--format", choices=("csv", "parquet", "both"), default="csv",
                   help="files of the per-target and per-frame tables (default csv; parquet needs pyarrow)")
    p.add_argument("--check", action="store_true",
                   help="make every check a run makes before SUMO starts (scenario, network, routes, run folder), "
                        "then stop: nothing is written or run")
    p.set_defaults(func=_cmd_run)

    p = sub.add_parser("batch", help="scenarios x seeds x overrides as independent, resumable runs "
                                     "(local processes or a Dask cluster)")
    p.add_argument("scenarios", nargs="+", metavar="SCENARIO.yaml")
    p.add_argument("--seeds", default=None, metavar="SEEDS",
                   help="seeds as 1-20 or 1,3,5 (default: each scenario's simulation.seed)")
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a scenario field; a YAML list sweeps it, e.g. pairing.comm_range_m=[50,100] "
                        "(repeatable)")
    p.add_argument("--workers", type=workers, default=None,
                   help=_WORKERS_HELP.format(what="one run at a time") + "; runs at a time: local processes "
                        "or LocalCluster workers")
    p.add_argument("--max-runs", type=pos_int, default=MAX_RUNS,
                   help=f"refuse a batch of more runs than this (default {MAX_RUNS})")
    p.add_argument("--check", action="store_true",
                   help="check every run's configuration and files, then stop: nothing is written or run")
    p.add_argument("--executor", choices=("local", "dask"), default="local", help="default local")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="Dask scheduler, e.g. tcp://host:8786 (default with --executor dask: a local cluster)")
    p.add_argument("--out", default="results/batch", help="batch folder (default results/batch)")
    p.add_argument("--time-bin", type=number(float, gt=0), default=10.0,
                   help="timeseries.csv bin width in s (default 10)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=_cmd_batch)

    p = sub.add_parser("paper", help="reproduce the paper's Section IV (Fig. 2 and Fig. 3)")
    p.add_argument("--trials", type=pos_int, default=200, help="independent trials per SNR point (default 200)")
    p.add_argument(
        "--snr-r", type=number(float), nargs="+", metavar="DB", default=[float(s) for s in range(-10, 31, 5)],
        help="mono-static SNRs in dB (default -10 -5 ... 30)",
    )
    p.add_argument("--grid", nargs=2, type=pos_int, metavar=("M_TAU", "M_THETA"), default=[256, 256],
                   help="FFT grid of the paper's estimator (default 256 256)")
    p.add_argument("--seed", type=count, default=0, help="root random seed (default 0)")
    p.add_argument("--out", default="results/paper", help="output folder (default results/paper)")
    p.set_defaults(func=_cmd_paper)

    p = sub.add_parser("localize", help="localize targets in observation files (.npz, see CONVENTIONS.md)")
    p.add_argument("files", nargs="+", metavar="OBS.npz")
    p.add_argument("--out", default=None, help="CSV file (default: standard output)")
    p.add_argument("--estimator", choices=ESTIMATORS, default="nomp", help="delay/DOA estimator (default nomp)")
    _grid(p)
    p.add_argument("--association", choices=tuple(ASSOCIATIONS), default="hungarian", help="default hungarian")
    p.add_argument("--fusion", choices=tuple(FUSIONS), default="covariance",
                   help="default covariance; 'amplitude' is the paper's eq. (29)")
    p.add_argument("--max-targets", type=pos_int, default=MAX_TARGETS,
                   help=f"refuse files with num_targets above this (default {MAX_TARGETS}; the estimators' "
                        f"time grows about as K^3); with cfar, the cap on detections per frame")
    p.add_argument("--detection", choices=("known", "cfar"), default=None,
                   help="known: each frame's num_targets; cfar: detect (default: known if the file has "
                        "num_targets, else cfar)")
    p.add_argument("--pfa", type=float, default=1e-3,
                   help="cfar: probability that a noise-only frame gives a detection, per system (default 1e-3)")
    p.add_argument("--cooperative", choices=COOPERATIVE_METHODS, default="direct",
                   help="coop rows: direct, the joint position-domain fit of both systems (default, as in harness "
                        "run); two_step, the association and fusion of the single systems' estimates")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=_cmd_localize)

    p = sub.add_parser("bench", help="frames/s and MSE of the default cooperative localizer against the number of "
                                     "targets K, with the paper's method and the two-step localizer at K = 4")
    p.add_argument("--k", type=number(int, ge=1, le=MAX_TARGETS), nargs="+", default=[1, 2, 4, 10, 20, 40],
                   metavar="K", help=f"target counts of the sweep (default 1 2 4 10 20 40; at most {MAX_TARGETS})")
    p.add_argument("--frames", type=pos_int, default=2000,
                   help="frames of the sweep up to K = 4 and of the batched two-step rows; beyond K = 4 the sweep "
                        "takes FRAMES (4/K)^2, at least --frames-min (default 2000)")
    p.add_argument("--frames-min", type=pos_int, default=32, help="fewest frames of a sweep point (default 32)")
    p.add_argument("--max-seconds", type=number(float, gt=0), default=60.0, metavar="S",
                   help="a point's repeats stop once its timings took S seconds, one at least (default 60)")
    p.add_argument("--frames-single", type=pos_int, default=200,
                   help="frames of the two-step localizer frame by frame (default 200)")
    p.add_argument("--frames-paper", type=pos_int, default=100,
                   help="frames of the paper's method frame by frame (default 100)")
    p.add_argument("--two-step-k", type=number(int, ge=1, le=MAX_TARGETS), nargs="*", default=[4], metavar="K",
                   help="target counts of the batched two-step localizer (default 4)")
    p.add_argument("--cooperative", choices=COOPERATIVE_METHODS, default=None,
                   help="the swept cooperative method (default the scenarios' localizer.cooperative)")
    p.add_argument("--detection", choices=DETECTIONS, default=None,
                   help="the swept method's detection rule (default the scenarios' localizer.detection)")
    p.add_argument("--repeats", type=pos_int, default=5, help="timings per measurement, median kept (default 5)")
    p.add_argument("--snr-r", type=number(float), default=20.0, metavar="DB", help="mono-static SNR in dB (default 20)")
    p.add_argument("--seed", type=count, default=0, help="root random seed (default 0)")
    p.add_argument("--workers", type=workers, default=None,
                   help=_WORKERS_HELP.format(what="the batched localizers in this process"))
    p.add_argument("--json", default=None, metavar="FILE", help="write the table as a JSON list of records")
    p.add_argument("--csv", default=None, metavar="FILE", help="write the table as CSV")
    p.add_argument("--plot", default="results/bench/scaling.png", metavar="FILE",
                   help="PNG of frames/s and MSE per target against K, log-log (default results/bench/scaling.png)")
    p.set_defaults(func=_cmd_bench)

    from harness.viewcli import add_view_commands

    add_view_commands(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point; returns the exit status (2 for bad input, with a one-line message)."""
    try:
        # SIGINT and SIGTERM: exit 130 and 143, cleaned up; from before the (slow) imports on
        with interrupts.handling_signals():
            parser = build_parser()
            try:
                args = parser.parse_args(argv)
            except SystemExit as exc:  # --help, --version, or a one-line usage error (2)
                return exc.code if isinstance(exc.code, int) else 2
            return args.func(args)
    except UserError as exc:
        print(f"harness: error: {one_line(exc)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as exc:
        print(f"harness: interrupted ({interrupts.signal_name(exc)})", file=sys.stderr)
        return interrupts.exit_status(exc)
    except BrokenPipeError:
        # the reader of our output went away (`harness run | head`): whatever was being written
        # to files is complete; the rest of the printout has nowhere to go
        _silence_stdout()
        return 1
    except OSError as exc:
        # the machine, not the input: a full disk, standard output on /dev/full, an I/O error.
        # A run folder being written is removed by its staging (io/folder.py) before this.
        where = exc.filename if exc.filename is not None else "standard output"
        print(f"harness: error: {exc.strerror or exc}: {where}", file=sys.stderr)
        if exc.filename is None:
            _silence_stdout()
        return 1


def _silence_stdout() -> None:
    """Standard output to devnull (Python's recipe), so that the interpreter's own flush at exit
    does not fail a second time on a stream that already failed."""
    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    except Exception:  # noqa: BLE001  (stdout without a descriptor: nothing to redirect)
        pass


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())

"""``harness batch``: scenarios x seeds x overrides as independent, resumable runs.

Planning (:func:`plan_batch`) loads and checks every configuration before anything runs or
is written. Each run gets the folder ``<out>/<scenario>/seed<N>-<hash12>`` (the first 12
hex digits of :meth:`harness.config.Scenario.scenario_hash`, which covers the seed and the
overrides).

Execution (:func:`run_batch`): every run is :func:`execute_run`, which runs the scenario in
a fresh Python process (``python -m harness.batch``) -- on a local thread pool or as a
``dask.distributed`` task. A fresh process per run is the one way to honour libsumo's one
simulation per process, and it also contains crashes: libsumo dies with SIGSEGV on a
network file that is XML but not a SUMO network (SUMO 1.28), which in a
``ProcessPoolExecutor`` would break the pool and fail every pending run, and on Dask would
kill the worker and make the scheduler retry the run on the next one.

Atomic and resumable: a run writes into ``<out>/<scenario>/.<folder>.partial-<host>-<pid>-<id>``
and renames it to its folder only once every output is there (``manifest.json`` last). A
directory rename onto an existing non-empty folder fails, so whichever process finishes a
run first wins and a run folder is never replaced. A run whose folder holds a complete
output with a matching ``manifest.json`` scenario hash is skipped (status ``skipped``: not
recomputed); stale partial folders (from a killed batch) are removed unless a live process
holds their lock.
"""

from __future__ import annotations

import concurrent.futures
import contextlib
import errno
import fcntl
import itertools
import json
import logging
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
import uuid
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
import pandas as pd

from harness.config import ConfigError, Scenario, load_scenario
from harness.errors import UserError
from harness.preflight import check_scenario_files

__all__ = [
    "BATCH_COLUMNS", "RUN_OUTPUTS", "RunJob", "parse_seeds", "expand_overrides", "plan_batch",
    "execute_run", "run_batch", "batch_table", "aggregate", "check_single_threaded",
]

#: Columns of ``batch_summary.csv``: one row per run and method.
BATCH_COLUMNS = ("scenario", "seed", "overrides", "run_dir", "status", "error", "method", "frames",
                 "targets", "rmse_m", "median_m", "p90_m", "p95_m", "gain_vs_mono", "gain_vs_bi", "rmse_rel_m",
                 "median_rel_m", "p95_rel_m")
#: Files a complete run folder holds (``manifest.json`` is written last by ``run_scenario``).
RUN_OUTPUTS = ("targets.csv", "frames.csv", "gospa.csv", "summary.csv", "timeseries.csv", "vehicles.npz", "error_over_time.png",
               "error_ccdf.png", "sumo/run.sumocfg", "manifest.json")
_SUMMARY_COLUMNS = BATCH_COLUMNS[7:]
# BLAS/OpenMP pools of one thread per run: N runs already fill N cores. (Measured: the
# run's bytes do not depend on it, targets.csv is identical with 1 and 2 BLAS threads.)
_ONE_THREAD_ENV = {k: "1" for k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")}
_ERROR_CHARS = 400


# --------------------------------------------------------------------------------------
# Planning


@dataclass(frozen=True)
class RunJob:
    """One run of a batch.

    Attributes
    ----------
    scenario : Scenario
        The resolved scenario (seed and overrides applied).
    source : str
        The scenario file.
    seed : int
        ``scenario.simulation.seed``.
    overrides : tuple of str
        The ``--set`` overrides of this run (after sweep expansion), seed excluded.
    run_dir : Path
        Absolute run folder ``<out>/<scenario>/seed<N>-<hash12>``.
    """

    scenario: Scenario
    source: str
    seed: int
    overrides: tuple[str, ...]
    run_dir: Path

    @property
    def scenario_hash(self) -> str:
        return self.scenario.scenario_hash()

    def task(self, *, time_bin_s: float) -> dict[str, Any]:
        """Plain-data description for :func:`execute_run` (picklable, JSON-able)."""
        return {"scenario": self.scenario.to_dict(), "scenario_hash": self.scenario_hash,
                "source": self.source, "run_dir": str(self.run_dir), "time_bin_s": float(time_bin_s)}


#: Runs a batch may expand to without ``--max-runs`` (``max_runs=`` of :func:`plan_batch`).
MAX_RUNS = 10_000


def parse_seeds(text: str, *, limit: int | None = None) -> list[int]:
    """Seeds from ``"1-20"``, ``"1,3,5"`` or a mix (``"1-3,7"``), in the given order,
    duplicates dropped.

    Parameters
    ----------
    text : str
    limit : int, optional
        Refuse more than this many seeds (counted before any range is expanded).

    Raises
    ------
    UserError
        One line naming the bad part, or the count above `limit` and how to allow it.
    """
    ranges: list[tuple[int, int]] = []
    for part in str(text).split(","):
        part = part.strip()
        lo, dash, hi = part.partition("-")
        try:
            a = int(lo)
            b = int(hi) if dash else a
        except ValueError:
            raise UserError(f"--seeds: expected seeds like 1-20 or 1,3,5, got {part!r} in {text!r}") from None
        if a < 0 or b < a:
            raise UserError(f"--seeds: a range must be non-negative and ascending, got {part!r}")
        if b >= 2**31:
            raise UserError(f"--seeds: seeds must be < 2**31 (simulation.seed), got {part!r}")
        ranges.append((a, b))
    count = sum(b - a + 1 for a, b in ranges)
    if limit is not None and count > limit:
        raise UserError(f"--seeds {text}: {count} seeds exceed --max-runs {limit}; "
                        f"pass --max-runs {count} (or more) to allow them")
    seeds: list[int] = []
    for a, b in ranges:
        seeds.extend(range(a, b + 1))
    return list(dict.fromkeys(seeds))


def _format_value(value: Any) -> str:
    """A YAML spelling of one swept value that reads back as the same value."""
    import yaml

    from harness.config import yaml_load

    if isinstance(value, str):
        try:
            if yaml_load(value) == value and ";" not in value:
                return value
        except (yaml.YAMLError, RecursionError):
            pass
    return json.dumps(value)  # JSON is YAML


def _is_sweep(value: Any, annotation: Any) -> bool:
    import types
    import typing

    if not isinstance(value, list):
        return False
    args = typing.get_args(annotation)
    if typing.get_origin(annotation) in (typing.Union, types.UnionType):
        annotation = next(a for a in args if a is not type(None))
    if typing.get_origin(annotation) is tuple:
        # a list is the field's value; a list of lists sweeps it
        return len(value) > 0 and all(isinstance(v, list) or v is None for v in value)
    return True


def _override_choices(overrides: Sequence[str]) -> list[list[str]]:
    """Per override, the values it takes (one unless it sweeps)."""
    import yaml

    from harness.config import _schema_keys, yaml_load

    leaves = {**_schema_keys(), "network": str}
    choices: list[list[str]] = []
    for text in overrides:
        key, sep, value_text = str(text).partition("=")
        key = key.strip()
        try:
            value = yaml_load(value_text) if sep and value_text.strip() else None
        except (yaml.YAMLError, RecursionError):
            value = None
        if sep and key in leaves and _is_sweep(value, leaves[key]):
            if not value:
                raise UserError(f"--set {text!r}: an empty list sweeps over nothing")
            choices.append([f"{key}={_format_value(v)}" for v in value])
        else:
            choices.append([str(text)])
    return choices


def expand_overrides(overrides: Sequence[str]) -> list[tuple[str, ...]]:
    """The cross product of ``key=value`` overrides, a YAML list value sweeping its key.

    ``["a.b=[1,2]", "c.d=x"]`` gives ``[("a.b=1", "c.d=x"), ("a.b=2", "c.d=x")]``. A list
    for a list-typed field (``localizer.grid=[128,32]``) is one value; a list of lists
    sweeps it. Overrides that do not parse are passed on unchanged, for
    :func:`harness.config.load_scenario` to report.

    Raises
    ------
    UserError
        An empty sweep (``key=[]``).
    """
    return [tuple(c) for c in itertools.product(*_override_choices(overrides))]


def plan_batch(paths: Sequence[str | os.PathLike], *, out: str | os.PathLike, seeds: Sequence[int] | None = None,
               overrides: Sequence[str] = (), max_runs: int | None = MAX_RUNS, check_files: bool = False
               ) -> list[RunJob]:
    """Load and check every run of a batch; writes nothing.

    Parameters
    ----------
    paths : sequence of path-like
        Scenario files.
    out : path-like
        Batch folder; run folders are ``<out>/<scenario name>/seed<N>-<hash12>``.
    seeds : sequence of int, optional
        Seeds (``simulation.seed``); default each scenario's own.
    overrides : sequence of str
        ``key=value`` overrides (:func:`expand_overrides`: a YAML list sweeps its key).
    max_runs : int or None
        Refuse a batch of more runs (scenarios x override combinations x seeds, counted
        before anything is loaded); None: no limit. Default :data:`MAX_RUNS`.
    check_files : bool
        Also parse every network and route file (:func:`harness.preflight.check_scenario_files`),
        as ``harness batch`` does; otherwise a broken file fails its runs only.

    Returns
    -------
    list of RunJob
        In the order scenario, override combination, seed; identical configurations once.

    Raises
    ------
    ConfigError, UserError
        One line naming the file (and override) and key.
    """
    out = Path(out).resolve()
    choices = _override_choices(overrides)
    n_seeds = len(seeds) if seeds is not None else 1
    total = len(paths) * math.prod(len(c) for c in choices) * n_seeds
    if max_runs is not None and total > max_runs:
        raise UserError(
            f"batch: {total} runs ({len(paths)} scenario{'s' if len(paths) != 1 else ''} x "
            f"{math.prod(len(c) for c in choices)} override combinations x {n_seeds} seeds) exceed --max-runs "
            f"{max_runs}; pass --max-runs {total} (or more) to allow them")
    combos = [tuple(c) for c in itertools.product(*choices)]
    jobs: list[RunJob] = []
    hashes: set[str] = set()
    owners: dict[str, str] = {}
    for path in paths:
        source = os.fspath(path)
        for combo in combos:
            for seed in (list(seeds) if seeds is not None else [None]):
                extra = [f"simulation.seed={seed}"] if seed is not None else []
                sc = load_scenario(path, [*combo, *extra])
                if check_files:
                    check_scenario_files(sc, source=source)
                name = sc.name
                if not name or name.startswith(".") or "/" in name or os.sep in name:
                    raise ConfigError(f"{source}: name: must be a plain folder name, got {name!r}")
                owner = owners.setdefault(name, str(Path(path).resolve()))
                if owner != str(Path(path).resolve()):
                    raise ConfigError(f"{source}: name: scenario name {name!r} is also used by {owner}; "
                                      f"give one of them another name")
                h = sc.scenario_hash()
                if h in hashes:
                    continue
                hashes.add(h)
                s = sc.simulation.seed
                jobs.append(RunJob(sc, source, s, combo, out / name / f"seed{s}-{h[:12]}"))
    return jobs


# --------------------------------------------------------------------------------------
# One run (on the worker side)


def _one_line(text: str) -> str:
    text = " ".join(str(text).split())
    return text if len(text) <= _ERROR_CHARS else text[: _ERROR_CHARS - 3] + "..."


def _missing_outputs(run_dir: Path) -> list[str]:
    return [name for name in RUN_OUTPUTS if not (run_dir / name).is_file()]


def _is_complete(run_dir: Path, scenario_hash: str) -> bool:
    """All outputs present and ``manifest.json`` names this configuration."""
    if _missing_outputs(run_dir):
        return False
    try:
        manifest = json.loads((run_dir / "manifest.json").read_text())
    except (OSError, ValueError):
        return False
    return isinstance(manifest, dict) and manifest.get("scenario_hash") == scenario_hash


def _lock_dir(path: Path, *, wait: bool) -> int | None:
    """An fd holding an exclusive flock on directory `path`, or None if someone else holds it."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_DIRECTORY)
    except FileNotFoundError:
        return None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | (0 if wait else fcntl.LOCK_NB))
    except BlockingIOError:
        os.close(fd)
        return None
    return fd


def _remove_stale(run_dir: Path) -> None:
    """Remove partial folders of `run_dir` left by dead processes (a live one holds its lock),
    and `run_dir` itself if it is incomplete or of another configuration."""
    for partial in run_dir.parent.glob(f".{run_dir.name}.partial-*"):
        fd = _lock_dir(partial, wait=False)
        if fd is not None:
            try:
                shutil.rmtree(partial, ignore_errors=True)
            finally:
                os.close(fd)


def _clear_invalid(run_dir: Path, scenario_hash: str) -> None:
    if run_dir.exists() and not _is_complete(run_dir, scenario_hash):
        # move it out of the way first: a half-deleted folder must never look like a run
        trash = run_dir.with_name(f".{run_dir.name}.stale-{os.getpid()}-{uuid.uuid4().hex[:8]}")
        with contextlib.suppress(FileNotFoundError):
            os.rename(run_dir, trash)
            shutil.rmtree(trash, ignore_errors=True)


def _read_summary(run_dir: Path) -> list[dict[str, Any]]:
    s = pd.read_csv(run_dir / "summary.csv")
    return [{k: (None if pd.isna(v) else v) for k, v in row.items()} for row in s.to_dict("records")]


def _child_env() -> dict[str, str]:
    import harness

    env = {**os.environ, **_ONE_THREAD_ENV}
    # the child imports the same harness as this process, wherever it came from
    root = str(Path(harness.__file__).resolve().parent.parent)
    env["PYTHONPATH"] = os.pathsep.join([root, *filter(None, [os.environ.get("PYTHONPATH")])])
    return env


def _crash_message(returncode: int, stderr: str) -> str:
    if returncode < 0:
        try:
            what = f"killed by {signal.Signals(-returncode).name}"
        except ValueError:
            what = f"killed by signal {-returncode}"
    else:
        what = f"exited with status {returncode} without a result"
    lines = [ln for ln in stderr.strip().splitlines() if ln.strip()]
    tail = f"; last output: {lines[-1].strip()}" if lines else ""
    return _one_line(f"run process {what}{tail}")


def execute_run(task: Mapping[str, Any]) -> dict[str, Any]:
    """Run one batch task (:meth:`RunJob.task`) to its folder, in a fresh Python process.

    Safe to call from any thread or Dask worker: the simulation runs in a child process
    (``python -m harness.batch``), which dies with its caller.

    Returns
    -------
    dict
        ``status`` (``done``, ``skipped`` or ``failed``), ``error`` (one line, or ``""``),
        ``summary`` (the rows of the run's ``summary.csv``; empty if failed), ``wall_s``.
    """
    t0 = time.perf_counter()
    run_dir = Path(task["run_dir"])
    h = task["scenario_hash"]

    def result(status: str, error: str = "") -> dict[str, Any]:
        summary = _read_summary(run_dir) if status != "failed" else []
        return {"status": status, "error": error, "summary": summary, "wall_s": time.perf_counter() - t0,
                "host": socket.gethostname()}

    try:
        if _is_complete(run_dir, h):
            return result("skipped")
        run_dir.parent.mkdir(parents=True, exist_ok=True)
        _remove_stale(run_dir)
        _clear_invalid(run_dir, h)
        partial = run_dir.with_name(
            f".{run_dir.name}.partial-{socket.gethostname()}-{os.getpid()}-{uuid.uuid4().hex[:8]}")
        partial.mkdir()
        lock = _lock_dir(partial, wait=True)  # held (with the child) until the run ends
        try:
            child_task = {**task, "partial_dir": str(partial), "parent_pid": os.getpid()}
            proc = subprocess.run([sys.executable, "-m", "harness.batch"], input=json.dumps(child_task),
                                  capture_output=True, text=True, env=_child_env(), pass_fds=(lock,))
        finally:
            os.close(lock)
        try:
            reply = json.loads(proc.stdout.strip().splitlines()[-1])
        except (IndexError, ValueError):
            shutil.rmtree(partial, ignore_errors=True)
            return result("failed", _crash_message(proc.returncode, proc.stderr))
        if reply["status"] == "done":
            _remove_stale(run_dir)  # partials of processes that have died since we started
        return result(reply["status"], reply.get("error", ""))
    except Exception as exc:  # a run's failure is a table row, never the batch's
        return result("failed", _one_line(f"{type(exc).__name__}: {exc}"))


def _die_with_parent(parent_pid: int) -> None:
    """Linux: SIGKILL this process when its parent dies, so a killed batch leaves no
    orphan run that could commit behind the back of the batch that resumes it."""
    if sys.platform.startswith("linux"):
        import ctypes

        pr_set_pdeathsig = 1
        ctypes.CDLL(None, use_errno=True).prctl(pr_set_pdeathsig, int(signal.SIGKILL), 0, 0, 0)
    if os.getppid() != parent_pid:  # the parent died before prctl took effect
        os._exit(1)


def _commit(partial: Path, run_dir: Path, scenario_hash: str) -> bool:
    """Rename a complete `partial` to `run_dir`; False if another process committed the run
    first (its folder stays, ours is dropped: the same configuration gives the same bytes)."""
    missing = _missing_outputs(partial)
    if missing:
        raise RuntimeError(f"run incomplete, missing {', '.join(missing)}")
    try:
        os.rename(partial, run_dir)  # fails if run_dir exists and is not empty: first one wins
        return True
    except OSError as exc:
        if exc.errno not in (errno.ENOTEMPTY, errno.EEXIST) or not _is_complete(run_dir, scenario_hash):
            raise
        shutil.rmtree(partial, ignore_errors=True)
        return False


def _child_main() -> int:
    """``python -m harness.batch``: one run from the task on stdin; the result on stdout."""
    reply_fh = os.fdopen(os.dup(1), "w")
    os.dup2(2, 1)  # SUMO's own output goes to stderr; stdout carries only the reply
    task = json.loads(sys.stdin.read())
    _die_with_parent(int(task["parent_pid"]))
    partial, run_dir = Path(task["partial_dir"]), Path(task["run_dir"])
    try:
        from harness.config import parse_scenario
        from harness.run import run_scenario

        scenario = parse_scenario(task["scenario"], source=task["source"])
        if scenario.scenario_hash() != task["scenario_hash"]:
            raise RuntimeError(f"the resolved scenario differs on this worker (hash "
                               f"{scenario.scenario_hash()[:12]}, expected {task['scenario_hash'][:12]})")
        # Localized in the run's own process: the batch already runs a run per CPU.
        run_scenario(scenario, out=partial, progress=False, time_bin_s=task["time_bin_s"], workers=1,
                     in_place=True)
        _commit(partial, run_dir, task["scenario_hash"])
        reply = {"status": "done", "error": ""}  # computed here, whichever copy was kept
    except BaseException as exc:  # noqa: BLE001 -- the reply must report whatever stopped the run
        shutil.rmtree(partial, ignore_errors=True)
        reply = {"status": "failed", "error": _one_line(f"{type(exc).__name__}: {exc}")}
    reply_fh.write(json.dumps(reply) + "\n")
    reply_fh.flush()
    return 0


# --------------------------------------------------------------------------------------
# Executors


def check_single_threaded(nthreads: Mapping[str, int]) -> None:
    """Refuse Dask workers with more than one thread.

    Parameters
    ----------
    nthreads : mapping
        Worker address -> threads (``distributed.Client.nthreads()``).

    Raises
    ------
    UserError
        Naming a worker with more than one thread, or if there is none.
    """
    if not nthreads:
        raise UserError("the Dask cluster has no workers")
    multi = {w: n for w, n in nthreads.items() if n != 1}
    if multi:
        w, n = next(iter(multi.items()))
        raise UserError(
            f"Dask worker {w} runs {n} threads ({len(multi)} of {len(nthreads)} workers have more than one): "
            f"libsumo holds one simulation per process and two runs in one process corrupt each "
            f"other silently; start workers with --nthreads 1")


@contextlib.contextmanager
def dask_client(scheduler: str | None, *, workers: int, timeout_s: float = 30.0):
    """A checked ``distributed.Client``: of the scheduler at `scheduler`, else of a
    ``LocalCluster`` of `workers` single-threaded worker processes started here.

    Raises
    ------
    UserError
        Unreachable scheduler, no worker within `timeout_s`, or a multi-threaded worker.
    """
    from distributed import Client, LocalCluster

    with contextlib.ExitStack() as stack:
        if scheduler:
            try:
                client = stack.enter_context(Client(scheduler, timeout=f"{timeout_s}s"))
            except (OSError, TimeoutError) as exc:
                raise UserError(f"--scheduler {scheduler}: cannot connect: {_one_line(exc)}") from None
        else:
            cluster = stack.enter_context(LocalCluster(
                n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                silence_logs=logging.ERROR))
            client = stack.enter_context(Client(cluster))
        try:
            client.wait_for_workers(1, timeout=timeout_s)
        except TimeoutError:
            where = f"--scheduler {scheduler}" if scheduler else "the local Dask cluster"
            raise UserError(f"{where}: no Dask worker joined within {timeout_s:g} s") from None
        # Client.nthreads() lists every worker; scheduler_info()["workers"] is capped at five
        # workers in some distributed releases (2025.4 to mid 2026).
        check_single_threaded(client.nthreads())
        yield client


def _failed(exc: BaseException) -> dict[str, Any]:
    return {"status": "failed", "error": _one_line(f"{type(exc).__name__}: {exc}"), "summary": [], "wall_s": None}


def run_batch(jobs: Sequence[RunJob], *, executor: Literal["local", "dask"] = "local", workers: int = 1,
              client: Any = None, time_bin_s: float = 10.0, progress: bool = True,
              on_result: Callable[[int, dict[str, Any]], None] | None = None) -> list[dict[str, Any]]:
    """Execute `jobs` (:func:`execute_run` each); returns their results in job order.

    Parameters
    ----------
    jobs : sequence of RunJob
    executor : {"local", "dask"}
        ``local``: `workers` runs at a time from a thread pool, each in its own process;
        ``dask``: tasks of `client` (see :func:`dask_client`).
    workers : int
        Concurrent runs of the local executor.
    client : distributed.Client, optional
        Required for ``dask``.
    time_bin_s : float
        ``timeseries.csv`` bin width, seconds.
    progress : bool
        A progress bar over runs.
    on_result : callable, optional
        Called with (job index, result) as each run ends.
    """
    from tqdm import tqdm

    tasks = [job.task(time_bin_s=time_bin_s) for job in jobs]
    results: list[dict[str, Any] | None] = [None] * len(tasks)
    bar = tqdm(total=len(tasks), unit="run", desc="batch", disable=not progress)
    failed = 0

    def done(i: int, res: dict[str, Any]) -> None:
        nonlocal failed
        results[i] = res
        failed += res["status"] == "failed"
        bar.set_postfix(failed=failed, refresh=False)
        bar.update(1)
        if on_result is not None:
            on_result(i, res)

    try:
        if executor == "local":
            if workers < 1:
                raise ValueError(f"workers must be >= 1, got {workers}")
            # Threads suffice: each run is its own child process (see execute_run).
            pool = concurrent.futures.ThreadPoolExecutor(max_workers=workers)
            try:
                futures = {pool.submit(execute_run, t): i for i, t in enumerate(tasks)}
                for fut in concurrent.futures.as_completed(futures):
                    done(futures[fut], fut.result())
            finally:
                # on Ctrl-C start no further run (the running ones get the terminal's SIGINT too)
                pool.shutdown(wait=False, cancel_futures=True)
        elif executor == "dask":
            from distributed import as_completed

            if client is None:
                raise ValueError("executor 'dask' needs a client")
            futures = {client.submit(execute_run, t, pure=False, key=f"harness-run-{Path(t['run_dir']).name}-"
                                     f"{uuid.uuid4().hex[:8]}"): i for i, t in enumerate(tasks)}
            try:
                for fut in as_completed(list(futures)):
                    try:
                        res = fut.result()
                    except Exception as exc:  # e.g. KilledWorker: that run failed, the rest go on
                        res = _failed(exc)
                    done(futures[fut], res)
            except BaseException:
                client.cancel(list(futures))  # queued runs; a running task cannot be stopped
                raise
        else:
            raise ValueError(f"executor must be 'local' or 'dask', got {executor!r}")
    finally:
        bar.close()
    return [r if r is not None else _failed(RuntimeError("not run")) for r in results]


# --------------------------------------------------------------------------------------
# Tables


def batch_table(jobs: Sequence[RunJob], results: Sequence[Mapping[str, Any]], *, out: str | os.PathLike
                ) -> pd.DataFrame:
    """``batch_summary.csv``: one row per run and method (:data:`BATCH_COLUMNS`), in job order.

    A failed run has a row per method of :data:`harness.run.METHODS` with empty statistics.
    """
    from harness.run import METHODS

    out = Path(out).resolve()
    rows = []
    for job, res in zip(jobs, results):
        base = {"scenario": job.scenario.name, "seed": job.seed, "overrides": ";".join(job.overrides),
                "run_dir": job.run_dir.relative_to(out).as_posix(), "status": res["status"],
                "error": res.get("error", "")}
        summary = res.get("summary") or [{"method": m} for m in METHODS]
        for s in summary:
            rows.append({**base, "method": s["method"], **{c: s.get(c) for c in _SUMMARY_COLUMNS}})
    table = pd.DataFrame(rows, columns=list(BATCH_COLUMNS))
    for c in _SUMMARY_COLUMNS:
        table[c] = pd.to_numeric(table[c])
    return table


def _interval(x: np.ndarray) -> tuple[float, float, float]:
    """Mean and 95 % interval over independent seeds of a positive quantity (NaN if n < 2).

    The Student-t interval of the mean taken on the log scale (delta method):
    ``m / f .. m * f`` with ``f = exp(t_{0.975, n-1} * se / m)``, ``se = s / sqrt(n)``.
    It never goes below zero (a plain ``m +- t se`` does with few seeds and a large spread)
    and equals the plain interval to first order when ``se << m``.
    """
    from scipy import stats

    x = x[np.isfinite(x)]
    if x.size == 0:
        return np.nan, np.nan, np.nan
    m = float(x.mean())
    if x.size < 2:
        return m, np.nan, np.nan
    if m <= 0:  # all zero (non-negative input): no spread to show
        return m, m, m
    se = float(x.std(ddof=1) / np.sqrt(x.size))
    f = float(np.exp(stats.t.ppf(0.975, x.size - 1) * se / m))
    return m, m / f, m * f


def aggregate(table: pd.DataFrame) -> pd.DataFrame:
    """Across seeds per (scenario, overrides, method) of completed runs: the number of runs,
    and mean and 95 % interval (:func:`_interval`, log scale) of ``rmse_m`` and ``gain_vs_mono``."""
    ok = table[table["status"].isin(["done", "skipped"])]
    rows = []
    for (scenario, overrides, method), g in ok.groupby(["scenario", "overrides", "method"], sort=False):
        r = _interval(g["rmse_m"].to_numpy(float))
        gain = _interval(g["gain_vs_mono"].to_numpy(float))
        rows.append({"scenario": scenario, "overrides": overrides, "method": method, "runs": len(g),
                     "rmse_m": r[0], "rmse_lo": r[1], "rmse_hi": r[2],
                     "gain": gain[0], "gain_lo": gain[1], "gain_hi": gain[2]})
    return pd.DataFrame(rows, columns=["scenario", "overrides", "method", "runs", "rmse_m", "rmse_lo", "rmse_hi",
                                       "gain", "gain_lo", "gain_hi"])


if __name__ == "__main__":
    sys.exit(_child_main())

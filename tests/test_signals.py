"""SIGINT and SIGTERM during `harness run`: stopped within seconds, exit 130 / 143, and the run
folder as it was before (a previous run's files, byte for byte, or no folder), never two
runs mixed.

``python tests/test_signals.py TRIALS [SCENARIO.yaml]`` runs the experiment of issue 14 (50
signals at random times during a run of at least 30 s) and prints one line per trial; the
test below does a few on a small scenario.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import signal
import stat
import subprocess
import sys
import time
from concurrent.futures import Executor, Future
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from harness.sim.nets import REPO_ROOT  # noqa: E402

SMALL = f"""\
name: small
network: {REPO_ROOT / 'sumo_nets' / 'grid.net.xml'}
demand: {{period_s: 0.4}}
simulation: {{duration_s: 40, step_length_s: 0.1, frame_interval_s: 1.0, warmup_s: 15, seed: 4}}
pairing: {{max_egos: 6}}
"""


def _env():
    # faulthandler: a run that hangs is sent SIGABRT and prints every thread's stack (see interrupt)
    return {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
            "PYTHONFAULTHANDLER": "1"}


def group_members(pgid: int) -> list[str]:
    """``pid state command`` of each process left in the group (Linux's /proc; else [])."""
    found = []
    for d in Path("/proc").glob("[0-9]*"):
        try:
            fields = (d / "stat").read_text().rsplit(")", 1)[1].split()
            if int(fields[2]) == pgid:
                cmd = (d / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
                found.append(f"{d.name} {fields[0]} {cmd[:160]}")
        except (OSError, IndexError, ValueError):
            continue
    return found


def snapshot(folder: Path) -> dict[str, str] | None:
    """sha256 of every file under `folder` by relative path; None if there is no folder."""
    if not folder.exists():
        return None
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}


def start_run(scenario: Path, out: Path, *extra: str) -> subprocess.Popen:
    # its own process group, as a shell gives a foreground job: a Ctrl-C reaches all of it
    return subprocess.Popen([sys.executable, "-m", "harness.cli", "run", str(scenario), "--out", str(out),
                             "--quiet", *extra], env=_env(), cwd=ROOT, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)


def interrupt(proc: subprocess.Popen, sig: int, *, group: bool, timeout_s: float = 60.0):
    """Send `sig` (to the process group: a terminal's Ctrl-C; else the process: ``kill``);
    returns (exit status, seconds until it exited, stderr)."""
    t0 = time.perf_counter()
    if group:
        os.killpg(proc.pid, sig)
    else:
        os.kill(proc.pid, sig)
    try:
        _, err = proc.communicate(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        # Hung: which process holds the stderr pipe open (the run, or a child it left), and
        # where each stands (faulthandler's stacks on SIGABRT), for the failure's message.
        status, members = proc.poll(), group_members(proc.pid)
        for line in members:
            with contextlib.suppress(OSError):
                os.kill(int(line.split()[0]), signal.SIGABRT)
        time.sleep(2.0)
        with contextlib.suppress(OSError):
            os.killpg(proc.pid, signal.SIGKILL)
        _, err = proc.communicate()
        return None, time.perf_counter() - t0, f"{err}\nhung {timeout_s:.0f} s; run's exit {status}; group: {members}"
    return proc.returncode, time.perf_counter() - t0, err


def group_gone(pgid: int, wait_s: float = 5.0) -> bool:
    """True once no process of the group is left (the localizer workers die with the run)."""
    deadline = time.monotonic() + wait_s
    while time.monotonic() < deadline:
        try:
            os.killpg(pgid, 0)
        except ProcessLookupError:
            return True
        time.sleep(0.05)
    return False


def leftovers(out: Path) -> list[str]:
    return sorted(p.name for p in out.parent.glob(f".{out.name}.*"))


def trials(scenario: Path, work: Path, count: int, *, seed: int = 14, report=print) -> list[dict]:
    """A complete run into ``work/run``, then `count` reruns into it, each interrupted at a random
    time (uniform over the first 70 % of the reference run's wall time; a few into a new
    folder); returns one record per trial."""
    import numpy as np

    rng = np.random.default_rng(seed)
    out = work / "run"
    t0 = time.perf_counter()
    ref = subprocess.run([sys.executable, "-m", "harness.cli", "run", str(scenario), "--out", str(out), "--quiet"],
                         env=_env(), cwd=ROOT, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    assert ref.returncode == 0, ref.stderr
    records = []
    for i in range(count):
        fresh = i % 5 == 4  # every fifth into a folder that does not exist yet
        target = work / f"fresh{i}" if fresh else out
        sig = signal.SIGTERM if i % 4 == 3 else signal.SIGINT
        group = sig == signal.SIGINT and i % 3 != 2  # Ctrl-C at a terminal, else kill -INT / kill -TERM
        delay = float(rng.uniform(0.2, 0.7 * wall))
        for _ in range(3):  # a run that outpaced its signal is tried again, signalled twice as early
            # the previous trial's run if that one completed (or this trial's outpaced run)
            before = snapshot(target) if not fresh or target.exists() else None
            proc, at_s = start_run(scenario, target), delay
            time.sleep(delay)
            if proc.poll() is None:
                rc, stop_s, err = interrupt(proc, sig, group=group)
                # A new complete run in the folder within a second of the signal: the signal came
                # as the finished run exited (exit 0, or killed by it once the interpreter had
                # restored the default handlers). A run that ran on after it would take longer.
                after = snapshot(target)
                finished_first = (after != before and (target / "manifest.json").exists() and stop_s < 1.0)
            else:
                _, err = proc.communicate()
                rc, stop_s, finished_first = proc.returncode, 0.0, True
                after = snapshot(target)
            if not finished_first:
                break
            # the machine got faster than the reference run (a shared machine's load changes)
            delay = max(0.2, delay / 2)
        rec = {"trial": i, "signal": signal.Signals(sig).name, "to": "group" if group else "process",
               "at_s": round(at_s, 2), "exit": rc, "stop_s": round(stop_s, 2), "finished_first": finished_first,
               "folder_as_before": after == before, "leftovers": leftovers(target),
               "group_gone": group_gone(proc.pid), "stderr": err.strip().splitlines() if err else []}
        records.append(rec)
        report(rec)
    return records


def check(rec: dict) -> None:
    assert not rec["finished_first"], rec  # the signal landed during the run
    assert rec["exit"] == 128 + signal.Signals[rec["signal"]].value, rec
    assert rec["stop_s"] < 5.0, rec
    assert rec["folder_as_before"] and rec["leftovers"] == [] and rec["group_gone"], rec
    assert len(rec["stderr"]) == 1 and "interrupted" in rec["stderr"][0], rec


@pytest.mark.slow
def test_signals_during_runs_stop_them_and_leave_the_folder_as_it_was(tmp_path):
    (tmp_path / "small.yaml").write_text(SMALL)
    # each record is printed: pytest shows a failing test's output whole (its assertion message is cut)
    recs = trials(tmp_path / "small.yaml", tmp_path, 6, report=print)
    # a trial the run outpaced three times (the reference run was timed on a busier machine)
    # interrupted nothing: it is not a failure, but most must land
    landed = [r for r in recs if not r["finished_first"]]
    assert len(landed) >= 4, recs
    for rec in landed:
        check(rec)


def test_a_stopped_pool_leaves_no_worker_and_no_thread():
    """After :func:`stop_pool` (a run's teardown on a signal) nothing of the pool runs: its manager
    thread, left tearing the pipes down, raced the interpreter's exit hook, which then printed
    "OSError: [Errno 9] Bad file descriptor" after the run's one line (1 in 25 interrupts)."""
    from concurrent.futures import process

    from harness.localize.parallel import process_pool, stop_pool

    pool = process_pool(2)
    futures = [pool.submit(time.sleep, 60) for _ in range(6)]
    workers, manager = list(pool._processes.values()), pool._executor_manager_thread
    assert len(workers) == 2 and manager.is_alive()
    stop_pool(pool)
    assert not manager.is_alive()
    assert process._threads_wakeups[manager]._closed  # the exit hook has nothing left to write to
    assert [w.exitcode for w in workers] == [-signal.SIGKILL] * 2
    assert all(f.done() for f in futures)


def _send_part_of_a_result(flag: str) -> None:
    """In a worker: the start of a result message and no more, as a worker killed while it
    sends its result leaves the pipe (a chunk's estimates are larger than a pipe's buffer)."""
    import inspect
    import struct

    queue = next(f.frame.f_locals["result_queue"] for f in inspect.stack() if "result_queue" in f.frame.f_locals)
    with queue._wlock:
        os.write(queue._writer.fileno(), struct.pack("!i", 10**8) + b"x" * 100)
        Path(flag).touch()
        time.sleep(60)


def test_a_worker_killed_while_it_sends_a_result_leaves_no_thread(tmp_path):
    """The pool's manager thread, reading the rest of that message, ends when the pool is
    stopped: it read for ever (this process holds the pipe's writing end too), and the
    interpreter's exit, which joins it, hung after the run's one line (CI: a SIGINT to the
    process that did not end it within 60 s)."""
    from harness.localize.parallel import process_pool, stop_pool

    pool = process_pool(1)
    flag = tmp_path / "sent"
    pool.submit(_send_part_of_a_result, str(flag))
    manager = pool._executor_manager_thread
    deadline = time.monotonic() + 60
    while not flag.exists() and time.monotonic() < deadline:
        time.sleep(0.02)
    assert flag.exists()
    time.sleep(0.3)  # the manager sees the pipe readable and reads the message's first bytes
    results = pool._result_queue
    try:
        stop_pool(pool)
        assert not manager.is_alive()
    finally:  # on a failure, free the thread so that the test session can still exit
        results._writer.close()


@pytest.mark.slow
def test_ctrl_c_during_a_bench_kills_its_workers_at_once(tmp_path):
    """``harness bench``'s pool is stopped, not waited for: its ``with pool`` waited for every
    queued block of the point being timed (53 s here at K = 20, 2,000 frames) after a Ctrl-C."""
    proc = subprocess.Popen([sys.executable, "-m", "harness.cli", "bench", "--k", "40", "--frames", "2000",
                             "--frames-min", "2000", "--two-step-k", "--frames-single", "1", "--frames-paper", "1",
                             "--workers", "2", "--json", str(tmp_path / "b.json"), "--csv", str(tmp_path / "b.csv"),
                             "--plot", str(tmp_path / "b.png")], env=_env(), cwd=ROOT, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)
    deadline = time.monotonic() + 120
    while sum("spawn_main" in m for m in group_members(proc.pid)) < 2 and time.monotonic() < deadline:
        time.sleep(0.1)
    time.sleep(3.0)  # the workers are on the sweep's blocks (one timing of K = 40 takes tens of seconds)
    assert proc.poll() is None
    rc, stop_s, err = interrupt(proc, signal.SIGINT, group=True)
    assert rc == 130 and err.strip().splitlines()[-1] == "harness: interrupted (SIGINT)", (rc, err)
    assert stop_s < 5.0, stop_s
    assert group_gone(proc.pid) and not any(tmp_path.iterdir())


@pytest.mark.slow
def test_a_signal_replaced_by_a_c_extension_s_error_is_still_an_interrupt(tmp_path, monkeypatch, capsys):
    """A Ctrl-C while matplotlib's Agg drew a figure ended a run with exit 1 and a traceback:
    Agg turned the signal's exception into ``ValueError: Invalid bounding box`` (1 of 36
    trials). The error is now the interrupt it replaced: exit 130, one line, folder as before."""
    import harness.figures
    from harness.cli import main

    def drawing(*args, **kwargs):
        try:
            os.kill(os.getpid(), signal.SIGINT)  # its handler runs at once, as inside Agg's callback
        except KeyboardInterrupt:
            raise ValueError("Invalid bounding box") from None

    monkeypatch.setattr(harness.figures, "write_run_figures", drawing)
    (tmp_path / "small.yaml").write_text(SMALL.replace("duration_s: 40", "duration_s: 18"))
    out = tmp_path / "run"
    assert main(["run", str(tmp_path / "small.yaml"), "--out", str(out), "--quiet", "--workers", "1"]) == 130
    err = capsys.readouterr().err.strip()
    assert err.splitlines() == [f"harness: interrupted (SIGINT); {out}/ is as it was before the run"], err
    assert not out.exists() and leftovers(out) == []


class InterruptingExecutor(Executor):
    """An executor whose first submit is hit by a SIGINT (its handler runs at once, inside the
    submit), as a pool's first submits spawn its workers; it runs nothing (futures stay pending)."""

    def __init__(self):
        self.futures = []

    def submit(self, fn, /, *args, **kwargs):
        if not self.futures:
            os.kill(os.getpid(), signal.SIGINT)
        self.futures.append(Future())
        return self.futures[-1]


def test_map_blocks_raises_a_signal_among_its_submits_after_the_last():
    """``harness bench`` and ``harness paper`` submit their blocks through map_blocks: a signal
    inside the first submit (a pool's spawn) is raised once every block is submitted, and the
    blocks not yet running are cancelled."""
    from harness.interrupts import Interrupted, handling_signals
    from harness.localize.parallel import map_blocks

    ex = InterruptingExecutor()
    with pytest.raises(Interrupted), handling_signals():
        map_blocks(abs, range(5), executor=ex)
    assert len(ex.futures) == 5 and all(f.cancelled() for f in ex.futures)


def _lose_a_sigint() -> None:
    """A SIGINT whose KeyboardInterrupt is lost, as when its handler runs inside a finalizer
    or a C callback: only the signal's record (interrupts.check) is left."""
    try:
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(1.0)
    except KeyboardInterrupt:
        pass


@pytest.mark.slow
def test_a_signal_matplotlib_swallows_stops_the_run_at_the_next_figure(tmp_path, monkeypatch, capsys):
    """A Ctrl-C during a figure whose exception matplotlib lost (its handler ran inside a C
    callback) let the run draw the rest first: 5.6 s before it stopped, under load. Now the
    next figure is not drawn: exit 130, one line, folder as before."""
    import harness.plots
    from harness.cli import main

    real, drawn = harness.plots.binned_errors, []

    def swallowing(*args, **kwargs):
        drawn.append(1)
        _lose_a_sigint()
        return real(*args, **kwargs)

    monkeypatch.setattr(harness.plots, "binned_errors", swallowing)
    (tmp_path / "small.yaml").write_text(SMALL.replace("duration_s: 40", "duration_s: 18"))
    out = tmp_path / "run"
    assert main(["run", str(tmp_path / "small.yaml"), "--out", str(out), "--quiet", "--workers", "1"]) == 130
    assert drawn == [1]  # the first figure; the three after it were not drawn
    err = capsys.readouterr().err.strip()
    assert err.splitlines() == [f"harness: interrupted (SIGINT); {out}/ is as it was before the run"], err
    assert not out.exists() and leftovers(out) == []


@pytest.mark.slow
def test_a_signal_while_the_pool_starts_waits_for_the_submits(tmp_path, monkeypatch, capsys):
    """The first submits spawn the workers: a signal among them is raised once all are made (a
    worker cut half-way through its start is not the pool's, escapes the teardown and prints
    "EOFError: Ran out of input" on its own)."""
    import harness.run
    from harness.cli import main

    ex = InterruptingExecutor()
    monkeypatch.setattr(harness.run, "process_pool", lambda n: ex)
    (tmp_path / "small.yaml").write_text(SMALL)
    out = tmp_path / "run"
    assert main(["run", str(tmp_path / "small.yaml"), "--out", str(out), "--quiet", "--workers", "2"]) == 130
    assert len(ex.futures) > 1  # the chunk's other tasks were submitted after the signal
    err = capsys.readouterr().err.strip()
    assert err.splitlines() == [f"harness: interrupted (SIGINT); {out}/ is as it was before the run"], err
    assert not out.exists() and leftovers(out) == []


def test_a_swallowed_interrupt_still_stops_the_run(tmp_path, monkeypatch, capsys):
    """A signal whose KeyboardInterrupt is lost (raised inside a finalizer, say) stops the run at
    the next checkpoint: exit 130, the previous run's folder unchanged."""
    import harness.run
    from harness.cli import main

    out = tmp_path / "run"
    out.mkdir()
    (out / "manifest.json").write_text('{"scenario_hash": "previous"}\n')
    (out / "targets.csv").write_text("previous\n")
    before = snapshot(out)
    real = harness.run.make_frames
    calls = []

    def swallowing(*args, **kwargs):
        calls.append(1)
        if len(calls) == 3:
            _lose_a_sigint()
        return real(*args, **kwargs)

    monkeypatch.setattr(harness.run, "make_frames", swallowing)
    (tmp_path / "small.yaml").write_text(SMALL)
    assert main(["run", str(tmp_path / "small.yaml"), "--out", str(out), "--quiet", "--workers", "1"]) == 130
    assert 3 <= len(calls) <= 4  # stopped at the next frame, not at the end of the run
    err = capsys.readouterr().err.strip()
    assert err.splitlines() == [f"harness: interrupted (SIGINT); {out}/ is as it was before the run"], err
    assert snapshot(out) == before and leftovers(out) == []


def _startup_s() -> float:
    """Seconds this interpreter takes now to start and import ``harness.cli`` (whose main
    installs the handlers first thing, before the slow imports)."""
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", "import harness.cli"], env=_env(), cwd=ROOT, check=True)
    return time.perf_counter() - t0


@pytest.mark.parametrize("when", ["imports", "trials"])
def test_sigterm_early_or_during_work_is_one_line_and_143(tmp_path, when):
    """During the imports (the handler is installed first thing) or during the trials: exit
    143, one line, and harness paper (which writes at the end) has written nothing. Before
    the handler exists a signal ends Python as the default handler does; the interpreter's
    start takes 0.1-0.4 s by the machine's load, so the early signal waits 1.5 times it (the
    slow imports after the handler take seconds)."""
    delay_s = 1.5 * _startup_s() + 0.05 if when == "imports" else 2.0
    proc = subprocess.Popen([sys.executable, "-m", "harness.cli", "paper", "--trials", "100000", "--snr-r", "0",
                             "--out", str(tmp_path / "p")], env=_env(), cwd=ROOT, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    time.sleep(delay_s)
    rc, stop_s, err = interrupt(proc, signal.SIGTERM, group=False)
    # (the progress bar may have drawn itself before the message)
    assert rc == 143 and err.strip().splitlines()[-1] == "harness: interrupted (SIGTERM)", (rc, err)
    assert "Traceback" not in err
    assert not (tmp_path / "p").exists()


@pytest.mark.slow
def test_a_rerun_replaces_the_whole_folder(tmp_path):
    """A complete rerun leaves only its own files: none of the previous run's stays beside them."""
    from harness.cli import main

    (tmp_path / "small.yaml").write_text(SMALL)
    out = tmp_path / "run"
    out.mkdir()
    (out / "manifest.json").write_text('{"scenario_hash": "previous"}\n')
    for stale in ("error_cdf.png", "targets.parquet", "notes.txt"):  # an older version's files, and one added
        (out / stale).write_text("previous\n")
    assert main(["run", str(tmp_path / "small.yaml"), "--out", str(out), "--quiet", "--workers", "1"]) == 0
    names = {p.name for p in out.iterdir()}
    assert not names & {"error_cdf.png", "targets.parquet", "notes.txt"}, names
    assert {"targets.csv", "frames.csv", "manifest.json", "sumo"} <= names and leftovers(out) == []
    assert '"previous"' not in (out / "manifest.json").read_text()
    # every file of the run, the atomically written ones included, has the umask's mode
    mask = os.umask(0)
    os.umask(mask)
    modes = {str(p.relative_to(out)): stat.S_IMODE(p.stat().st_mode) for p in out.rglob("*") if p.is_file()}
    assert set(modes.values()) == {0o666 & ~mask}, modes


if __name__ == "__main__":
    import json

    n = int(sys.argv[1]) if len(sys.argv) > 1 else 50
    scenario = Path(sys.argv[2]) if len(sys.argv) > 2 else ROOT / "scenarios" / "rush_hour.yaml"
    import tempfile

    with tempfile.TemporaryDirectory() as d:
        recs = trials(scenario, Path(d), n, report=lambda r: print(json.dumps(r), flush=True))
    bad = []
    for r in recs:
        try:
            check(r)
        except AssertionError:
            bad.append(r["trial"])
    stops = sorted(r["stop_s"] for r in recs if not r["finished_first"])
    early = sum(r["finished_first"] for r in recs)
    print(f"{n} trials ({early} finished before the signal), {len(bad)} failed {bad}; stop time median "
          f"{stops[len(stops) // 2]:.2f} s, max {stops[-1]:.2f} s; load average {os.getloadavg()}")

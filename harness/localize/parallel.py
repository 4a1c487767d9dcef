"""Worker processes for the batched localizer.

Threads do not speed the estimators up: a block of frames is a few hundred numpy calls on
arrays of a few thousand elements, and the Python between them holds the GIL (two threads
on two cores measured 1.0-1.25x one thread). Separate processes have no shared lock, and a
block's inputs (a few MB) cost milliseconds to send against a block's hundreds of
milliseconds of work, so :func:`process_pool` gives every core a block at a time.

Any :class:`concurrent.futures.Executor` can take the blocks (``executor=`` of
:func:`harness.localize.estimate.estimate` and :func:`harness.localize.pipeline.localize`),
including a Dask client's ``get_executor()``; every block is independent and per frame, so
the results do not depend on it.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import resource
import signal
import sys
import time
from concurrent.futures import Executor, ProcessPoolExecutor, ThreadPoolExecutor

from harness import interrupts

__all__ = ["process_pool", "stop_pool", "shutting_down", "map_blocks", "thread_map", "resolve_workers",
           "resolve_threads", "peak_rss_mb", "pool_peak_rss_mb", "WorkerMemory"]


def resolve_workers(workers: int | None) -> int:
    """Worker count: ``workers``, None for all CPUs, negative counts back from the CPUs."""
    cpus = os.cpu_count() or 1
    n = cpus if workers is None else (int(workers) if workers >= 0 else cpus + 1 + int(workers))
    if n < 1:
        raise ValueError(f"workers must be a positive count or -1 .. -{cpus}, got {workers}")
    return n


def resolve_threads(workers: int | None, blocks: int) -> int:
    """Threads for ``blocks`` blocks of frames: ``workers`` (negative counts back from the
    number of CPUs, as in :mod:`scipy.fft`), None for all CPUs, never more than ``blocks``."""
    return min(resolve_workers(workers), blocks)


def thread_map(fn, items, threads: int) -> list:
    """``[fn(x) for x in items]`` on ``threads`` threads, in order, with BLAS on one thread meanwhile.

    numpy releases the GIL inside its loops only, so blocks of the estimators gain little
    (1.0-1.25x on two cores; :func:`process_pool` is the fast way). OpenBLAS would otherwise
    start its own threads inside each of ours and spin against them (2 x 2 threads on
    2 cores). The limit (:mod:`threadpoolctl`) is lifted on return.
    """
    items = list(items)
    if threads <= 1 or len(items) <= 1:
        return [fn(x) for x in items]
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=1, user_api="blas"), ThreadPoolExecutor(threads) as pool:
        return list(pool.map(fn, items))


def _init_worker() -> None:
    # Ctrl-C is the parent's to handle: it cancels the queue and shuts the pool down, where
    # workers of their own would die mid-task, each with a traceback.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    # started with SIGINT and SIGTERM blocked (harness.interrupts.masked_for_children): a
    # pending Ctrl-C is discarded now that it is ignored, a SIGTERM ends the worker
    signal.pthread_sigmask(signal.SIG_UNBLOCK, (signal.SIGINT, signal.SIGTERM))
    # One BLAS thread per worker for its whole life: the workers already fill the cores,
    # and OpenBLAS's own threads would spin against them. The variables reach BLAS
    # libraries loaded from now on (scipy's, say); threadpoolctl those loaded already (by
    # the parent's main module, which a spawned worker imports first), numpy's included.
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[var] = "1"
    import numpy  # noqa: F401
    from threadpoolctl import threadpool_limits

    threadpool_limits(limits=1, user_api="blas")


def process_pool(workers: int | None = None) -> ProcessPoolExecutor:
    """A pool of ``workers`` localizer processes (default: one per CPU); use it as a context manager.

    The processes are spawned, not forked: the caller may hold a SUMO simulation, BLAS
    threads or a progress-bar thread, none of which survive a fork. Spawning costs about a
    second (each worker imports numpy and scipy) once per pool, so make one pool for many
    calls.
    """
    return ProcessPoolExecutor(resolve_workers(workers), mp_context=multiprocessing.get_context("spawn"),
                               initializer=_init_worker)


def stop_pool(pool: ProcessPoolExecutor, *, timeout_s: float = 2.0) -> None:
    """Stop ``pool`` now, on an error or a signal: its workers are killed, not waited for.

    A worker's running task (seconds at large K) is not waited for, and the queue may hold
    a chunk's observations (MBs) in a full pipe no worker reads any more: its feeder thread
    would block the exit for ever unless its join is cancelled. The pool's manager thread
    is then joined (at most ``timeout_s``, as are the dying workers): left running, it tears
    the pool's pipes down while the interpreter's exit hook of :mod:`concurrent.futures`
    writes to one of them without a lock, and the exit prints a stray traceback
    (``OSError: [Errno 9] Bad file descriptor``) after the command's last line. A worker
    killed half-way through sending its result would keep that thread reading for ever (and
    the exit, which joins it, hanging): the result pipe's writing end in this process is
    closed, so the read ends. Call it with signals held back (:func:`harness.interrupts.deferred`).
    """
    queue = getattr(pool, "_call_queue", None)
    if queue is not None:
        queue.cancel_join_thread()
    procs = list((getattr(pool, "_processes", None) or {}).values())
    for proc in procs:
        proc.kill()
    manager = getattr(pool, "_executor_manager_thread", None)
    deadline = time.monotonic() + timeout_s
    for proc in procs:
        proc.join(max(deadline - time.monotonic(), 0.0))
    # A worker killed while it sent a result leaves the manager thread reading the rest of the
    # message for ever, and the interpreter's exit waits for that thread: this process holds
    # the result pipe's writing end too, so the read never sees end-of-file until it is closed.
    results = getattr(pool, "_result_queue", None)
    if results is not None:
        with contextlib.suppress(OSError):
            results._writer.close()
    pool.shutdown(wait=False, cancel_futures=True)
    if manager is not None:  # it sees the dead workers, fails what was pending and closes its pipes
        manager.join(max(deadline - time.monotonic(), 0.0))


@contextlib.contextmanager
def shutting_down(pool: ProcessPoolExecutor | None):
    """Shut ``pool`` down on the way out of the block (waiting for its tasks); on an error or
    a signal its workers are killed at once (:func:`stop_pool`) instead of finishing the
    queued tasks first (``with pool:`` would). None: nothing to shut down."""
    if pool is None:
        yield
        return
    try:
        yield pool
    except BaseException:
        with interrupts.deferred(raise_after=False):  # a second Ctrl-C does not cut the teardown short
            stop_pool(pool)
        raise
    pool.shutdown(wait=True)


def peak_rss_mb() -> float:
    """This process's resident-memory high-water mark, MiB.

    Linux's ``VmHWM`` where there is one: ``ru_maxrss`` survives ``exec``, so a spawned
    worker's would start at its parent's size when it was spawned.
    """
    try:
        with open("/proc/self/status") as fh:
            for line in fh:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024.0  # kB
    except OSError:
        pass
    # ru_maxrss is kilobytes on Linux, bytes on macOS
    scale = 1.0 if sys.platform == "darwin" else 1024.0
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * scale / 2**20


class WorkerMemory:
    """Peak resident memory per worker process, from the ``(pid, peak MiB)`` tasks report."""

    def __init__(self):
        self.peaks: dict[int, float] = {}

    def add(self, pid: int, peak_mb: float) -> None:
        self.peaks[pid] = max(peak_mb, self.peaks.get(pid, 0.0))

    @property
    def total_mb(self) -> float:
        """Sum of the workers' peaks: an upper bound of their memory at any one time."""
        return float(sum(self.peaks.values()))


def _report(seconds: float) -> tuple[int, float]:
    time.sleep(seconds)  # holds this worker so that the next report reaches another
    return os.getpid(), peak_rss_mb()


def pool_peak_rss_mb(executor: Executor, workers: int) -> dict[int, float]:
    """Peak resident memory (MiB) of each of the ``workers`` processes of ``executor``, by pid.

    Each worker is asked by a task that holds it for a moment, so that the ``2 workers``
    reports spread over all of them (in practice; a missing worker is simply absent).
    """
    return dict(executor.map(_report, [0.05] * (2 * workers)))


def map_blocks(fn, items, *, executor: Executor | None = None, threads: int = 1) -> list:
    """``[fn(x) for x in items]`` in order: on ``executor`` if given, else on ``threads`` threads.

    ``fn`` must be picklable for a process pool (a module-level function or a
    :func:`functools.partial` of one).
    """
    if executor is None:
        return thread_map(fn, items, threads)
    # As in harness run: a signal among the first submits (which spawn a pool's workers) is
    # raised once all are made, and workers start with the signals masked (_init_worker).
    futures = []
    try:
        with interrupts.deferred(), interrupts.masked_for_children():
            futures.extend(executor.submit(fn, x) for x in items)
        return [f.result() for f in futures]
    except BaseException:
        for f in futures:
            f.cancel()
        raise

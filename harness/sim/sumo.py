"""The libsumo session: the only module of the harness that imports libsumo.

libsumo runs one simulation per process, and ``libsumo.start`` on a running simulation
silently discards it (time restarts at 0), so :class:`SumoSession` refuses a second start
in the same process. libsumo is imported inside the functions, never at import time.

Vehicle state comes from context subscriptions: at a frame step the chosen egos are
subscribed with a radius that covers every neighbour the frames need, SUMO returns each
ego's neighbours with their position, angle, length, width and vehicle class in one call
(``getAllContextSubscriptionResults``), and the subscriptions are dropped again.

Why not subscribe every vehicle when it departs and keep the subscriptions: SUMO then
evaluates every context on every step, frame or not. On the rush-hour grid (600 vehicles,
100 m radius, frames every 5th step) that made SUMO 23x slower (92 s against 4 s for the
plain simulation); subscribing 40 sampled egos at frame steps only costs 6.4 s in total.
A subscription made between steps returns its results at once, so nothing is lost.

Time labels: after ``simulationStep()`` libsumo's ``simulation.getTime()`` is already the
*next* step's time, while SUMO's outputs (``--fcd-output``) label the same vehicle state
with the step that produced it, one step length earlier (checked on SUMO 1.28: after 150
steps of 0.1 s, getTime() = 15.0 and the positions are the FCD's ``time="14.90"``). The
session reports times in SUMO's output convention, so a snapshot at ``time_s`` equals the
FCD record at ``time_s`` of a plain ``sumo`` run of the same inputs.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from harness.errors import ToolError

__all__ = ["Snapshot", "SumoSession", "frame_snapshots", "sumo_version"]

# The process's single libsumo simulation. A module-level flag is the right scope: libsumo
# itself is process-global state, so one flag per process is exactly one per simulation.
_ACTIVE_SESSION: SumoSession | None = None


@dataclass(frozen=True)
class Snapshot:
    """Vehicle state at one simulation time, as plain arrays (V vehicles, E egos, M pairs).

    Attributes
    ----------
    time_s : float
        Simulation time after the step, seconds.
    ids : (V,) str ndarray
        Vehicle ids, sorted.
    xy_m : (V, 2) float ndarray
        Middle of the front bumper, world frame, metres (SUMO's position).
    heading_rad : (V,) float ndarray
        Heading in the math convention, ``radians(90 - angle)``, wrapped to (-pi, pi].
    length_m, width_m : (V,) float ndarray
        Vehicle dimensions, metres.
    ego_index : (E,) int ndarray
        Indices into `ids` of the vehicles with a context subscription (ego candidates),
        ascending.
    nbr_ptr : (E + 1,) int ndarray
        CSR row pointer: the neighbours of ego ``e`` are
        ``nbr_index[nbr_ptr[e]:nbr_ptr[e + 1]]``.
    nbr_index : (M,) int ndarray
        Indices into `ids` of the neighbours, the ego itself excluded, ascending per ego.
    vclass : (V,) str ndarray or None
        SUMO vehicle class (``passenger``, ``truck``, ...); None where unknown (hand-built
        snapshots), which the RCS table treats as ``passenger``.
    """

    time_s: float
    ids: np.ndarray
    xy_m: np.ndarray
    heading_rad: np.ndarray
    length_m: np.ndarray
    width_m: np.ndarray
    ego_index: np.ndarray
    nbr_ptr: np.ndarray
    nbr_index: np.ndarray
    vclass: np.ndarray | None = None

    @classmethod
    def all_pairs(cls, time_s: float, ids: Sequence[str], xy_m: np.ndarray, heading_rad: np.ndarray,
                  *, length_m: np.ndarray | float = 5.0, width_m: np.ndarray | float = 1.8,
                  vclass: Sequence[str] | None = None) -> Snapshot:
        """A snapshot in which every vehicle is an ego and sees all others (for tests and
        hand-built geometries)."""
        ids_a = np.asarray(ids, dtype=str)
        xy = np.asarray(xy_m, dtype=float)
        v = ids_a.shape[0]
        if xy.shape != (v, 2):
            raise ValueError(f"xy_m must have shape ({v}, 2), got {xy.shape}")
        order = np.argsort(ids_a, kind="stable")
        hd = np.broadcast_to(np.asarray(heading_rad, dtype=float), (v,))[order]
        ln = np.broadcast_to(np.asarray(length_m, dtype=float), (v,))[order]
        wd = np.broadcast_to(np.asarray(width_m, dtype=float), (v,))[order]
        ego = np.arange(v)
        nbr = np.array([j for i in range(v) for j in range(v) if j != i], dtype=np.intp)
        ptr = np.arange(v + 1, dtype=np.intp) * max(v - 1, 0)
        vc = None if vclass is None else np.broadcast_to(np.asarray(vclass, dtype=str), (v,))[order].copy()
        return cls(float(time_s), ids_a[order], xy[order], hd.copy(), ln.copy(), wd.copy(),
                   ego.astype(np.intp), ptr, nbr, vc)


def _import_libsumo():
    """``import libsumo`` without its note on stdout about the installed pyarrow's version.

    libsumo prints two lines at import (``print``, not a warning) when pyarrow is installed
    with another version than the libarrow it bundles. The wheels bundle libarrow under a
    mangled name, so both live in one process: a run that writes Parquet (``--format``)
    gives the same bytes in ``targets.csv`` as one that does not (tested). Anything else
    libsumo prints is passed on.
    """
    import io
    import sys

    if "libsumo" in sys.modules:
        return sys.modules["libsumo"]
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        import libsumo
    rest = [ln for ln in buf.getvalue().splitlines(keepends=True) if "pyarrow" not in ln]
    sys.stdout.write("".join(rest))
    return libsumo


def _heading_rad(angle_deg: np.ndarray) -> np.ndarray:
    """SUMO angle (degrees clockwise from north) -> math heading (rad, CCW from east)."""
    h = np.radians(90.0 - angle_deg)
    return np.angle(np.exp(1j * h))  # wrap to (-pi, pi]


class SumoSession:
    """A libsumo simulation as a context manager.

    Parameters
    ----------
    config_file : path-like
        The run's ``.sumocfg`` (see :func:`harness.sim.demand.write_sumo_inputs`); it holds
        the network, routes, times, step length and ``--seed``, so the same file replays
        the run in plain ``sumo``.
    context_range_m : float
        Radius of the context subscriptions, metres: must cover the farthest neighbour any
        consumer needs (targets and cooperators), measured between front bumpers.
    seed : int, optional
        Passed again as ``--seed`` on the command line (it overrides the file's value, so
        pass the same number).
    extra_args : sequence of str
        Further SUMO options.

    Examples
    --------
    >>> with SumoSession("out/sumo/run.sumocfg", context_range_m=150.0, seed=1) as s:  # doctest: +SKIP
    ...     s.step()
    ...     snap = s.snapshot()
    """

    def __init__(self, config_file: str | os.PathLike[str], *, context_range_m: float,
                 seed: int | None = None, extra_args: Sequence[str] = ()) -> None:
        if not (np.isfinite(context_range_m) and context_range_m > 0):
            raise ValueError(f"context_range_m must be positive, got {context_range_m!r}")
        self.config_file = Path(config_file)
        if not self.config_file.is_file():
            raise FileNotFoundError(f"SUMO configuration not found: {self.config_file}")
        self.context_range_m = float(context_range_m)
        self.seed = seed
        self.extra_args = tuple(extra_args)
        self._lib = None
        self._vars: list[int] = []

    # -- lifecycle -----------------------------------------------------------------------
    def __enter__(self) -> SumoSession:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def command(self) -> list[str]:
        """The SUMO command line the session starts."""
        cmd = ["sumo", "-c", str(self.config_file), "--no-step-log", "true"]
        if self.seed is not None:
            cmd += ["--seed", str(int(self.seed))]
        return cmd + list(self.extra_args)

    def start(self) -> None:
        """Start the simulation. Raises RuntimeError if this process already runs one."""
        global _ACTIVE_SESSION
        if _ACTIVE_SESSION is not None:
            raise RuntimeError(
                "a libsumo simulation is already running in this process "
                f"({_ACTIVE_SESSION.config_file}); libsumo runs one per process and a second "
                "start would silently discard it: close it first or use another process")
        libsumo = _import_libsumo()
        _ACTIVE_SESSION = self
        try:
            libsumo.start(self.command())
        except libsumo.TraCIException as exc:
            # SUMO refused its inputs (a route naming an unknown route or type, a duplicate id...):
            # bad input that the checks before it cannot all foresee, not a crash
            _ACTIVE_SESSION = None
            msg = str(exc).strip()
            detail = msg.rstrip(".") if msg and msg != "Process Error" else "see SUMO's message above"
            raise ToolError(f"SUMO refused the scenario at start: {detail}") from None
        except BaseException:
            # also a signal's exception, raised as start() returns: the simulation may be running
            # and __exit__ is not called for a failed __enter__ (close() of a stopped one is a no-op)
            _ACTIVE_SESSION = None
            with contextlib.suppress(Exception):
                libsumo.close()
            raise
        c = libsumo.constants
        self._lib = libsumo
        self._vars = [c.VAR_POSITION, c.VAR_ANGLE, c.VAR_LENGTH, c.VAR_WIDTH, c.VAR_VEHICLECLASS]

    def close(self) -> None:
        """Close the simulation (idempotent)."""
        global _ACTIVE_SESSION
        if self._lib is not None:
            try:
                self._lib.close()
            finally:
                self._lib = None
                if _ACTIVE_SESSION is self:
                    _ACTIVE_SESSION = None

    @property
    def running(self) -> bool:
        return self._lib is not None

    def _require(self):
        if self._lib is None:
            raise RuntimeError("the SUMO session is not running (use it as a context manager)")
        return self._lib


    # -- stepping ------------------------------------------------------------------------
    @property
    def time_s(self) -> float:
        """Time of the current vehicle state in SUMO's output convention (libsumo's
        ``getTime()`` minus one step; see the module docstring), seconds. Before the first
        step it is minus one step length."""
        sim = self._require().simulation
        return float(sim.getTime() - sim.getDeltaT())

    def min_expected_vehicles(self) -> int:
        """Vehicles running or waiting to be inserted (0 once the demand is exhausted)."""
        return int(self._require().simulation.getMinExpectedNumber())

    def step(self) -> float:
        """Advance one SUMO step. Returns the new state's :attr:`time_s` (the first step
        returns the begin time)."""
        self._require().simulationStep()
        return self.time_s

    def vehicle_ids(self) -> np.ndarray:
        """Ids of the vehicles in the network now, sorted, (V,) str array."""
        return np.array(sorted(self._require().vehicle.getIDList()), dtype=str)

    def snapshot(self, egos: Sequence[str] | None = None) -> Snapshot:
        """The current state of `egos` and their neighbours (see :class:`Snapshot`).

        Parameters
        ----------
        egos : sequence of str, optional
            Vehicles whose neighbourhoods are wanted; default every vehicle in the network.
            Each gets a context subscription of radius `context_range_m` for this call only.
        """
        lib = self._require()
        c = lib.constants
        domain = c.CMD_GET_VEHICLE_VARIABLE
        ego_ids = sorted(lib.vehicle.getIDList() if egos is None else {str(e) for e in egos})
        for vid in ego_ids:
            lib.vehicle.subscribeContext(vid, domain, self.context_range_m, self._vars)
        try:
            results = lib.vehicle.getAllContextSubscriptionResults()
        finally:
            # Drop them: a live context subscription costs SUMO work on every later step.
            for vid in ego_ids:
                lib.vehicle.unsubscribeContext(vid, domain, self.context_range_m)
        time_s = self.time_s
        state: dict[str, tuple[float, float, float, float, float]] = {}
        vclass: dict[str, str] = {}
        for nbrs in results.values():
            for vid, var in nbrs.items():
                if vid not in state:
                    x, y = var[c.VAR_POSITION]
                    state[vid] = (x, y, var[c.VAR_ANGLE], var[c.VAR_LENGTH], var[c.VAR_WIDTH])
                    vclass[vid] = var[c.VAR_VEHICLECLASS]
        ids = np.array(sorted(state), dtype=str)
        if ids.size == 0:
            e = np.zeros(0, dtype=np.intp)
            z = np.zeros(0)
            return Snapshot(time_s, ids, np.zeros((0, 2)), z, z, z, e, np.zeros(1, np.intp), e,
                            np.zeros(0, dtype=str))
        table = np.array([state[v] for v in ids], dtype=float)
        pos = {v: i for i, v in enumerate(ids)}
        egos = sorted(results)
        ego_index = np.array([pos[v] for v in egos], dtype=np.intp)
        counts = np.zeros(len(egos) + 1, dtype=np.intp)
        nbr: list[int] = []
        for e, vid in enumerate(egos):
            # The ego is among its own context results: drop it.
            row = sorted(pos[n] for n in results[vid] if n != vid)
            nbr.extend(row)
            counts[e + 1] = len(row)
        return Snapshot(
            time_s=time_s,
            ids=ids,
            xy_m=table[:, :2].copy(),
            heading_rad=_heading_rad(table[:, 2]),
            length_m=table[:, 3].copy(),
            width_m=table[:, 4].copy(),
            ego_index=ego_index,
            nbr_ptr=np.cumsum(counts),
            nbr_index=np.array(nbr, dtype=np.intp),
            vclass=np.array([vclass[v] for v in ids], dtype=str),
        )


def frame_snapshots(session: SumoSession, *, duration_s: float, step_length_s: float,
                    frame_interval_s: float, warmup_s: float = 0.0,
                    choose_egos: Callable[[np.ndarray], Sequence[str]] | None = None,
                    ) -> Iterator[Snapshot]:
    """Step `session` to `duration_s`, yielding a :class:`Snapshot` every frame interval.

    Frames are taken at the state times ``t`` (SUMO output convention, see
    :attr:`SumoSession.time_s`) in ``[warmup_s, duration_s)`` that are whole multiples of
    `frame_interval_s` (in steps: ``round(t / step_length_s) % every == 0``).

    Parameters
    ----------
    session : SumoSession
        A running session, at time 0 (or at its configured begin).
    duration_s, step_length_s, frame_interval_s, warmup_s : float
        As in :class:`harness.config.SimulationConfig`, seconds.
    choose_egos : callable, optional
        ``(V,) sorted vehicle ids -> ego ids`` at each frame (e.g.
        :func:`harness.frames.choose_egos` with a bound generator); default every vehicle.
    """
    every = round(frame_interval_s / step_length_s)
    if every < 1 or abs(every * step_length_s - frame_interval_s) > 1e-6 * frame_interval_s:
        raise ValueError(f"frame_interval_s must be a multiple of step_length_s, got "
                         f"{frame_interval_s!r} / {step_length_s!r}")
    n_steps = round(duration_s / step_length_s)
    start = round(session.time_s / step_length_s)   # -1 before the first step
    for k in range(start + 1, n_steps):
        t = session.step()
        if k % every == 0 and t >= warmup_s - 1e-9:
            egos = None if choose_egos is None else choose_egos(session.vehicle_ids())
            yield session.snapshot(egos)


def sumo_version() -> str:
    """Installed SUMO release (the ``eclipse-sumo`` and ``libsumo`` wheels), without starting it."""
    from importlib.metadata import PackageNotFoundError, version

    parts = []
    for dist in ("eclipse-sumo", "libsumo"):
        try:
            parts.append(f"{dist} {version(dist)}")
        except PackageNotFoundError:
            parts.append(f"{dist} not installed")
    return ", ".join(parts)

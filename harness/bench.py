"""``harness bench``: how the cooperative localizers' frames per second and MSE scale with K.

One run measures, on simulated frames of the paper's radar (N = 10, L = 50, 150 MHz,
SNR_c = 30 dB, the strongest target at ``snr_r_db``):

- the **sweep**: the cooperative method a scenario uses by default (``localizer.cooperative``,
  now ``direct``: :func:`harness.localize.direct.direct_estimate`; ``cooperative=``) with the
  default detection rule (``localizer.detection``; ``detection=``), at every K of ``ks``
  (default 1, 2, 4, 10, 20, 40), batched in blocks as ``harness run`` blocks it, on a pool
  of worker processes;
- at K = 4 (the paper's four targets, the same frames for every row):
  ``paper-literal``, the paper's method as a straightforward per-frame implementation
  (:func:`harness.localize.reference.paper_estimate_literal`: a double-precision 2-D FFT per
  cancellation step, 256 x 256, exhaustive association, eq. (29)); ``paper``, the paper's
  method (:data:`PAPER_OPTIONS`) called frame by frame; ``two-step-frame``, the refined
  two-step localizer (``nomp``, hungarian, covariance fusion: ``cooperative: two_step``)
  frame by frame; ``two-step``, the same on all frames in one call on the pool (also at
  ``two_step_k``), told K; with a ``cfar`` sweep (the default) also ``two-step+cfar``, the
  same under the sweep's detection rule (the batched two-step default, like for like).

A cooperative frame is one mono-static and one bi-static observation localized. Each timing
is the median of ``repeats`` (the machine may be shared), every repeat computing the same
estimates; compare rows of one run, not of different runs.

Scenes: K = 4 is the paper's; every other K has random targets (:func:`random_targets`,
drawn from the seed) in the paper's field of view (5-45 m, +-60 deg), pairwise at least
5 m and one mono-static resolution cell apart (``c / 2B`` = 1 m in range or ``2 / N`` = 0.2
in sin(DOA)), so that each pair is resolvable and the MSE measures the localizer, not
unresolvable pairs. Forty targets fit: the sector holds about 350 such cells.

Bounded time per point: the sweep's frames shrink with K (``frames`` up to K = 4, then
``frames (4 / K)^2``, at least ``frames_min`` and two of the estimator's blocks: the cost
grows faster than K), and a point's
repeats stop once its timings took ``max_seconds`` (at least one is made); both caps are
noted under the table.

Columns: ``mse_m2`` is the cooperative location MSE per target (mean over targets of the
mean over frames); ``crb_m2`` the joint (mono + bi) location CRB per target on the same
frames (:func:`harness.paper.trial_crb`, mean over targets): their ratio says whether the
localizer sits at the physical limit at every K. ``mse_common_m2``: the MSE of the K = 4
rows over the frames they all share (the first ``frames_paper``), the same noise for every
method. With ``detection="cfar"`` ``pd`` and ``false_per_frame`` are filled (GOSPA hits
within 2 m) and the MSE is over the hits.

Memory: ``peak_rss_mb`` is the process's resident high-water mark
(:func:`harness.localize.parallel.peak_rss_mb`) after the measurement, so it only grows
through the run; for the pooled rows each worker's high-water mark is added (Linux
``VmHWM``). ``peak_traced_mb`` is the peak of memory allocated during one run of that
measurement alone, in this process (:mod:`tracemalloc`, which sees numpy's buffers).
"""

from __future__ import annotations

import inspect
import json
import math
import time
import tracemalloc
from dataclasses import asdict, dataclass, field, replace
from functools import partial

import numpy as np

from harness.localize.direct import direct_block_frames, direct_estimate, direct_task
from harness.localize.estimate import DEFAULT_MAX_TARGETS
from harness.localize.parallel import (map_blocks, peak_rss_mb, pool_peak_rss_mb, process_pool, resolve_workers,
                                       shutting_down)
from harness.localize.pipeline import LOCALIZE_BLOCK, PAPER_OPTIONS, LocalizerOptions, combine, localize
from harness.localize.reference import paper_estimate_literal
from harness.metrics import gospa, match_to_truth
from harness.paper import PaperSetup, paper_codes, simulate_trials, trial_crb
from harness.radar.waveform import SPEED_OF_LIGHT_M_S

__all__ = ["BenchRecord", "run_bench", "random_targets", "sweep_frames", "fitted_exponent", "format_table",
           "write_records", "plot_scaling", "DEFAULT_KS"]

#: Target counts of the sweep.
DEFAULT_KS: tuple[int, ...] = (1, 2, 4, 10, 20, 40)
#: K at and beyond which the frames/s exponent is fitted.
FIT_MIN_K = 4


@dataclass(frozen=True)
class BenchRecord:
    """One row of the bench table."""

    # "paper-literal", "paper", "two-step-frame", "two-step", or the swept method: "direct",
    # "two-step+cfar" (its detection rule after a "+"), "two-step-sweep"
    method: str
    K: int
    frames: int
    frames_per_s: float  # cooperative frames per second, median over repeats
    mse_m2: float  # cooperative location MSE per target (mean over targets)
    peak_rss_mb: float
    peak_traced_mb: float
    # MSE over the frames all K = 4 rows share (the first ``min(frames)``), so that the
    # methods compare on the same noise; NaN for the other target counts.
    mse_common_m2: float = float("nan")
    crb_m2: float = float("nan")  # joint location CRB per target on the same frames (sweep rows)
    repeats: int = 0  # timings made (fewer than asked where the time cap stopped them)
    detection: str = "known"
    pd: float = float("nan")  # cfar: detected share of the targets (GOSPA hits)
    false_per_frame: float = float("nan")  # cfar: estimates that are no target's, per frame
    sweep: bool = False  # a row of the K sweep
    notes: tuple[str, ...] = field(default=())  # the caps that bounded this row


def random_targets(rng: np.random.Generator, num: int, *, min_sep_m: float = 5.0, min_cells: float = 0.0,
                   setup: PaperSetup = PaperSetup()):
    """``num`` targets in front of the radar, 5-45 m away and within +-60 deg, well apart.

    45 m keeps both delays unambiguous (mono range 50 m; bi-static excess path < 100 m with
    the transmitter 30 m away); 60 deg keeps them off the array's endfire.

    Parameters
    ----------
    rng : numpy.random.Generator
    num : int
    min_sep_m : float
        Least distance between two targets, metres.
    min_cells : float
        Least separation of two targets in mono-static resolution cells, in range
        (``c / 2B``) or in sin(DOA) (``2 / N``), whichever is larger: 1 makes every pair
        resolvable by the mono-static system alone. 0: no such condition.
    setup : PaperSetup
        Radar position, broadside and waveform.

    Returns
    -------
    ndarray, shape (num, 2)
        World coordinates in metres.
    """
    radar = np.asarray(setup.radar_xy, float)
    dr_m = SPEED_OF_LIGHT_M_S / (2.0 * setup.waveform.bandwidth_hz)
    du = 2.0 / setup.waveform.num_antennas
    pts, rs, us = np.empty((0, 2)), np.empty(0), np.empty(0)
    for _ in range(1000 * max(int(num), 1)):  # rejection sampling; the bound only stops a scene that cannot fit
        if len(pts) >= num:
            break
        rng_m = rng.uniform(5.0, 45.0)
        off = rng.uniform(-np.pi / 3, np.pi / 3)
        p = radar + rng_m * np.array([np.cos(setup.broadside_rad + off), np.sin(setup.broadside_rad + off)])
        apart = np.linalg.norm(pts - p, axis=1) >= min_sep_m
        if min_cells > 0:
            apart &= np.maximum(np.abs(rs - rng_m) / dr_m, np.abs(us - np.sin(off)) / du) >= min_cells
        if apart.all():
            pts, rs, us = np.vstack([pts, p]), np.append(rs, rng_m), np.append(us, np.sin(off))
    if len(pts) < num:
        raise ValueError(f"{num} targets {min_sep_m} m and {min_cells} cells apart do not fit the field of view")
    return pts


def _scene(num_targets: int, seed: int) -> PaperSetup:
    if num_targets == len(PaperSetup().targets_xy):
        return PaperSetup()
    rng = np.random.default_rng(np.random.SeedSequence([seed, num_targets]))
    targets = random_targets(rng, num_targets, min_cells=1.0)
    return PaperSetup(
        targets_xy=tuple(map(tuple, targets)), amplitude_ratios=tuple(np.linspace(1.0, 0.4, num_targets))
    )


def sweep_frames(k: int, frames: int, frames_min: int, block: int = 1) -> int:
    """Frames of the sweep's point at K targets.

    ``frames`` up to K = 4, then ``frames (4 / K)^2``, at least ``frames_min``, and at least
    two of the estimator's blocks of ``block`` frames (at most ``frames``), so that two
    workers both have a block.
    """
    n = int(frames) if k <= 4 else int(min(frames, max(frames_min, math.floor(frames * (4.0 / k) ** 2))))
    return max(n, min(2 * int(block), int(frames)))


def _literal(setup: PaperSetup, tr, frames: int):
    """The straightforward per-frame paper localizer (see the module docstring)."""
    K = len(setup.targets_xy)
    bw, n = setup.waveform.bandwidth_hz, setup.waveform.num_antennas
    out = []
    for f in range(frames):
        est = [paper_estimate_literal(y[f], c, bandwidth_hz=bw, num_targets=K)
               for y, c in ((tr.y_mono, tr.code_mono), (tr.y_bi, tr.code_bi))]
        loc = combine(*est, radar_xy=setup.radar_xy, coop_xy=setup.coop_xy, broadside_rad=setup.broadside_rad,
                      code_mono=tr.code_mono, code_bi=tr.code_bi, bandwidth_hz=bw, num_antennas=n,
                      association=PAPER_OPTIONS.association, fusion=PAPER_OPTIONS.fusion)
        out.append(loc.coop_xy)
    return np.concatenate(out)


def direct_supports_cfar() -> bool:
    """Whether the direct estimator takes a detection rule (``detection="cfar"``)."""
    return "detection" in inspect.signature(direct_estimate).parameters


def _direct(setup: PaperSetup, tr, options: LocalizerOptions, frames: int, executor=None):
    """The joint position-domain estimator on the first ``frames`` frames, in blocks (on ``executor``)."""
    K = len(setup.targets_xy)
    cfar = options.detection == "cfar"
    step = _block_frames(setup, options)  # two systems' worth of targets per frame, as harness run blocks it
    coop = np.asarray([setup.coop_xy], float)
    items = [([tr.y_mono[i : min(i + step, frames)], tr.y_bi[i : min(i + step, frames)]], [tr.code_mono, tr.code_bi],
              setup.radar_xy, coop, setup.broadside_rad, K) for i in range(0, frames, step)]
    fixed = dict(bandwidth_hz=setup.waveform.bandwidth_hz, grid=options.grid)
    if cfar:
        fixed.update(detection="cfar", pfa=options.pfa, max_targets=options.max_targets)
    parts = [est.xy_m for est, _ in map_blocks(partial(direct_task, fixed), items, executor=executor)]
    width = max(p.shape[1] for p in parts)  # cfar: blocks padded to their own most detections
    return np.concatenate([np.pad(p, ((0, 0), (0, width - p.shape[1]), (0, 0)), constant_values=np.nan)
                           for p in parts])


def _run(setup: PaperSetup, tr, options: LocalizerOptions | None, *, per_frame: bool, frames: int, executor=None):
    if options is None:
        return _literal(setup, tr, frames)
    if options.cooperative == "direct":
        if per_frame:
            raise ValueError("the bench runs the direct estimator batched only")
        return _direct(setup, tr, options, frames, executor)
    K = len(setup.targets_xy)
    kw = dict(
        code_mono=tr.code_mono, code_bi=tr.code_bi, bandwidth_hz=setup.waveform.bandwidth_hz,
        radar_xy=setup.radar_xy, coop_xy=setup.coop_xy, broadside_rad=setup.broadside_rad,
        num_mono=K, num_bi=K, options=options,
    )
    if not per_frame:
        return localize(tr.y_mono[:frames], tr.y_bi[:frames], executor=executor, **kw).coop_xy
    parts = [localize(tr.y_mono[f : f + 1], tr.y_bi[f : f + 1], **kw).coop_xy for f in range(frames)]
    width = max(p.shape[1] for p in parts)
    return np.concatenate([np.pad(p, ((0, 0), (0, width - p.shape[1]), (0, 0)), constant_values=np.nan)
                           for p in parts])


def _sq_errors(setup, xy) -> np.ndarray:
    K = len(setup.targets_xy)
    return match_to_truth(xy, np.broadcast_to(setup.targets, (len(xy), K, 2)))[1]


def _accuracy(setup, xy, detection: str) -> dict:
    """MSE per target (known: every target matched; cfar: over the GOSPA hits) and, for cfar, Pd and false estimates."""
    K = len(setup.targets_xy)
    if detection != "cfar":
        return dict(mse_m2=float(np.nanmean(np.nanmean(_sq_errors(setup, xy), 0))))
    g = gospa(xy, np.broadcast_to(setup.targets, (len(xy), K, 2)))
    return dict(mse_m2=float(np.nanmean(np.nanmean(g.dist_m**2, 0))), pd=float(g.hits.sum() / g.missed.size / K),
                false_per_frame=float(g.false.mean()))


def _block_frames(setup: PaperSetup, options: LocalizerOptions | None) -> int:
    """Frames per block of a pooled row (the two-step localizer's blocks, or the direct estimator's)."""
    if options is None or options.cooperative != "direct":
        return LOCALIZE_BLOCK
    cfar = options.detection == "cfar"
    return direct_block_frames(options.max_targets if cfar else len(setup.targets_xy), 2, detection=options.detection,
                               grid=options.grid, folds=1)  # the bench searches one delay window


def _measure(method, setup, tr, options, *, per_frame, frames, repeats, max_seconds=math.inf, workers=None,
             sweep=False) -> tuple[BenchRecord, np.ndarray]:
    n_workers = resolve_workers(workers)
    pool = None if per_frame or options is None or n_workers == 1 else process_pool(n_workers)
    with shutting_down(pool):  # a Ctrl-C kills the workers instead of waiting for the queued blocks
        run = lambda n, ex=pool: _run(setup, tr, options, per_frame=per_frame, frames=n, executor=ex)  # noqa: E731
        # Warm up caches and FFT plans outside the timing (on a pool: a block for each worker)
        block = _block_frames(setup, options)
        run(1 if pool is None else min(frames, n_workers * block))
        times, xy, spent = [], None, 0.0
        for _ in range(repeats):
            t0 = time.perf_counter()
            xy = run(frames)
            times.append(time.perf_counter() - t0)
            spent += times[-1]
            if spent >= max_seconds:
                break
        workers_mb = 0.0 if pool is None else sum(pool_peak_rss_mb(pool, n_workers).values())
    detection = "known" if options is None else options.detection
    notes = () if len(times) == repeats else (f"{len(times)} of {repeats} repeats (time cap {max_seconds:g} s)",)
    tracemalloc.start()
    # The working set (tracemalloc sees numpy's buffers, in this process only): of one block
    # for the pooled rows, the unit a worker holds at once; of ten frames frame by frame.
    run(min(frames, 10) if per_frame else min(frames, block), None)
    _, traced = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return BenchRecord(method, len(setup.targets_xy), frames, frames / float(np.median(times)),
                       peak_rss_mb=peak_rss_mb() + workers_mb, peak_traced_mb=traced / 2**20, repeats=len(times),
                       detection=detection, sweep=sweep, notes=notes, **_accuracy(setup, xy, detection)), xy


def _crb_per_target(setup: PaperSetup, tr, frames: int) -> float:
    """Mean over targets of the joint location CRB trace on the first ``frames`` trials, m^2."""
    sub = replace(tr, y_mono=tr.y_mono[:frames], y_bi=tr.y_bi[:frames], amp_mono=tr.amp_mono[:frames],
                  amp_bi=tr.amp_bi[:frames])
    return float(np.mean(trial_crb(setup, sub)["crb-joint"]))


def run_bench(
    *,
    ks: tuple[int, ...] = DEFAULT_KS,
    frames: int = 2000,
    frames_min: int = 32,
    frames_paper: int = 100,
    frames_single: int = 200,
    two_step_k: tuple[int, ...] = (4,),
    repeats: int = 5,
    max_seconds: float = 60.0,
    cooperative: str | None = None,
    detection: str | None = None,
    snr_r_db: float = 20.0,
    seed: int = 0,
    workers: int | None = None,
    progress=None,
) -> list[BenchRecord]:
    """Measure the bench table (see the module docstring).

    Parameters
    ----------
    ks : tuple of int
        Target counts of the sweep.
    frames : int
        Frames of the pooled rows (the sweep and ``two-step``) up to K = 4; beyond, see
        :func:`sweep_frames`.
    frames_min : int
        Fewest frames of a sweep point.
    frames_paper, frames_single : int
        Frames of the ``paper-literal`` and ``paper`` rows and of ``two-step-frame`` (the
        first frames of the K = 4 set).
    two_step_k : tuple of int
        Target counts of the batched two-step rows.
    repeats : int
        Timings per measurement; the median is reported.
    max_seconds : float
        A measurement's repeats stop once its timings add up to this, seconds (one at least).
    cooperative : {"direct", "two_step"}, optional
        The swept method; default the scenarios' default (``localizer.cooperative``).
    detection : {"known", "cfar"}, optional
        The swept method's detection rule; default the scenarios' (``localizer.detection``).
        With ``cfar`` and an estimator without it (``direct`` until it has one), the sweep
        runs what ``harness run`` runs then: the two-step localizer on each system's
        detections. ``max_targets`` is ``max(DEFAULT_MAX_TARGETS, 2 K)``.
    snr_r_db : float
        Mono-static SNR (eq. 30) of the strongest target, dB; SNR_c is the paper's 30 dB.
    seed : int
        Root of the codes, scenes, phases and noise.
    workers : int, optional
        Worker processes of the pooled rows (:func:`harness.localize.parallel.process_pool`,
        started once per row, outside the timing); default all CPUs; 1 runs them in this
        process.
    progress : callable, optional
        Called with each record as it is measured.
    """
    from harness.config import LocalizerConfig

    for name, value in (("frames", frames), ("frames_min", frames_min), ("frames_paper", frames_paper),
                        ("frames_single", frames_single), ("repeats", repeats)):
        if int(value) != value or value < 1:
            raise ValueError(f"{name} must be a positive integer, got {value}")
    for name, values in (("ks", ks), ("two_step_k", two_step_k)):
        if any(int(k) != k or k < 1 for k in values):
            raise ValueError(f"{name} must hold positive integers, got {list(values)}")
    if not max_seconds > 0:
        raise ValueError(f"max_seconds must be positive, got {max_seconds}")
    defaults = LocalizerConfig()
    cooperative = defaults.cooperative if cooperative is None else cooperative
    detection = defaults.detection if detection is None else detection
    if detection == "cfar" and cooperative == "direct" and not direct_supports_cfar():
        cooperative = "two_step"  # as harness run does
    two_step = LocalizerOptions(cooperative="two_step", workers=workers)
    swept = LocalizerOptions(cooperative=cooperative, detection=detection, workers=workers)
    sweep_name = cooperative.replace("_", "-") + ("+cfar" if detection == "cfar" else "")
    if sweep_name == "two-step":
        sweep_name = "two-step-sweep"  # not the K = 4 comparison row's name
    codes = paper_codes(seed)
    root = np.random.SeedSequence([seed, 1])
    setup4 = _scene(4, seed)
    n4 = max(frames_paper, frames_single, frames)
    tr4 = simulate_trials(setup4, snr_r_db, n4, np.random.default_rng(root.spawn(1)[0]), codes)
    records: list[BenchRecord] = []

    def measure(method, setup, tr, options, per_frame, n, *, sweep=False, notes=()):
        rec, xy = _measure(method, setup, tr, options, per_frame=per_frame, frames=n, repeats=repeats,
                           max_seconds=max_seconds, workers=workers, sweep=sweep)
        rec = replace(rec, notes=notes + rec.notes)
        if sweep:
            rec = replace(rec, crb_m2=_crb_per_target(setup, tr, n))
        records.append(rec)
        if progress is not None:
            progress(rec)
        return xy

    k4 = [measure("paper-literal", setup4, tr4, None, True, frames_paper),
          measure("paper", setup4, tr4, PAPER_OPTIONS, True, frames_paper),
          measure("two-step-frame", setup4, tr4, two_step, True, frames_single)]
    common = min(frames_paper, frames_single, frames)
    def sweep_options(k):
        return swept if detection != "cfar" else replace(swept, max_targets=max(DEFAULT_MAX_TARGETS, 2 * k))

    scenes, n_sweep = {}, {}
    for k in sorted(set(ks) | set(two_step_k)):
        setup_k = setup4 if k == 4 else _scene(k, seed)
        n_sweep[k] = sweep_frames(k, frames, frames_min, _block_frames(setup_k, sweep_options(k)))
        if k == 4:
            scenes[k] = setup4, tr4
            continue
        n = max(n_sweep[k] if k in ks else 0, frames if k in two_step_k else 0)
        # one noise stream per K, whatever else the run measures
        scenes[k] = setup_k, simulate_trials(setup_k, snr_r_db, n, np.random.default_rng(
            np.random.SeedSequence([seed, 2, k])), codes)
    # table order: the K = 4 comparison rows, the sweep, the other two-step rows
    if 4 in two_step_k:
        k4.append(measure("two-step", setup4, tr4, two_step, False, frames))
        if detection == "cfar" and cooperative != "two_step":
            # the batched two-step localizer under the sweep's detection rule: like for like
            # (with cfar a frame also pays for the search that finds nothing more)
            k4.append(measure("two-step+cfar", setup4, tr4, replace(two_step, detection="cfar"), False, frames))
    for k in sorted(set(ks)):
        n = n_sweep[k]
        cap = () if n == frames else (f"{n} frames (frames (4 / K)^2, at least {frames_min} and two blocks)",)
        xy = measure(sweep_name, *scenes[k], sweep_options(k), False, n, sweep=True, notes=cap)
        if k == 4:
            k4.append(xy)
    for k in sorted(set(two_step_k) - {4}):
        measure("two-step", *scenes[k], two_step, False, frames)
    # the MSE of the K = 4 rows over the frames they all share
    k4_rows = [i for i, r in enumerate(records) if r.K == 4]
    for i, xy in zip(k4_rows, k4):
        records[i] = replace(records[i], mse_common_m2=_accuracy(setup4, xy[:common], records[i].detection)["mse_m2"])
    return records


def fitted_exponent(records: list[BenchRecord], *, min_k: int = FIT_MIN_K) -> float:
    """Slope of log(frames/s) against log(K) over the sweep's rows with K >= ``min_k`` (least squares); NaN if < 2."""
    pts = [(r.K, r.frames_per_s) for r in records if r.sweep and r.K >= min_k and r.frames_per_s > 0]
    if len({k for k, _ in pts}) < 2:
        return float("nan")
    k, fps = np.log(np.array(pts, float)).T
    return float(np.polyfit(k, fps, 1)[0])


def format_table(records: list[BenchRecord]) -> str:
    """The bench table as text, with the speed ratios at K = 4, the fitted exponent and the caps."""
    lines = [f"{'method':15s} {'K':>3s} {'frames':>7s} {'rep':>4s} {'coop frames/s':>14s} {'MSE m^2':>10s} "
             f"{'CRB m^2':>10s} {'MSE common':>11s} {'pd':>6s} {'false/fr':>8s} {'peak RSS MB':>12s} "
             f"{'traced MB':>10s}"]
    for r in records:
        lines.append(f"{r.method:15s} {r.K:3d} {r.frames:7d} {r.repeats:4d} {r.frames_per_s:14.1f} {r.mse_m2:10.3g} "
                     f"{r.crb_m2:10.3g} {r.mse_common_m2:11.3g} {r.pd:6.3f} {r.false_per_frame:8.3f} "
                     f"{r.peak_rss_mb:12.1f} {r.peak_traced_mb:10.1f}")
    sweep = {r.K: r for r in records if r.sweep}
    fps = {r.method: r.frames_per_s for r in records if r.K == 4 and not r.sweep}
    if 4 in sweep and fps:
        s = sweep[4]
        lines.append(f"K = 4, same run: {s.method} / " + "; ".join(
            f"{m}: {s.frames_per_s / v:.2f}x" for m, v in fps.items()))
    if sweep:
        name = next(iter(sweep.values())).method
        exp = fitted_exponent(records)
        fit_k = [k for k in sorted(sweep) if k >= FIT_MIN_K]
        lines.append(f"{name} frames/s ~ K^{exp:.2f} (least squares on log-log over K = "
                     f"{', '.join(map(str, fit_k))})" if np.isfinite(exp) else
                     f"{name}: fewer than two K >= {FIT_MIN_K}, no exponent fitted")
        if 4 in sweep:
            per_target = [f"K = {k}: {r.mse_m2 / sweep[4].mse_m2:.2f}x" for k, r in sorted(sweep.items()) if k != 4]
            if per_target:
                lines.append(f"{name} MSE per target / K = 4: " + "; ".join(per_target))
    for r in records:
        for note in r.notes:
            lines.append(f"capped: {r.method} K = {r.K}: {note}")
    return "\n".join(lines)


def plot_scaling(records: list[BenchRecord], path) -> None:
    """Frames/s and MSE per target of the sweep against K (log-log), the K = 4 rows marked; PNG at ``path``."""
    from harness.io.atomic import atomic_path
    from harness.plots import _pyplot

    plt = _pyplot()
    sweep = sorted((r for r in records if r.sweep), key=lambda r: r.K)
    others = [r for r in records if not r.sweep]
    fig, (ax_f, ax_m) = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    markers = dict(zip(("paper-literal", "paper", "two-step-frame", "two-step"), ("v", "s", "D", "^")))
    fill = {"paper-literal": "none"}  # the paper rows' MSE coincide: one open marker over the filled one
    if sweep:
        k = np.array([r.K for r in sweep], float)
        name = sweep[0].method
        ax_f.loglog(k, [r.frames_per_s for r in sweep], "o-", color="tab:olive", label=name)
        exp = fitted_exponent(records)
        fit = np.array([r for r in sweep if r.K >= FIT_MIN_K])
        if np.isfinite(exp) and len(fit):
            kf = np.array([r.K for r in fit], float)
            c = np.mean(np.log([r.frames_per_s for r in fit]) - exp * np.log(kf))
            ax_f.loglog(kf, np.exp(c) * kf**exp, ":", color="0.3", label=f"fit K^{exp:.2f} (K >= {FIT_MIN_K})")
        ax_m.loglog(k, [r.mse_m2 for r in sweep], "o-", color="tab:olive", label=f"{name} MSE")
        ax_m.loglog(k, [r.crb_m2 for r in sweep], "--", color="black", label="joint CRB")
    for r in others:
        style = dict(marker=markers.get(r.method, "x"), linestyle="none", ms=7 if r.method not in fill else 11,
                     mfc=fill.get(r.method), label=f"{r.method} (K = {r.K})")
        ax_f.loglog([r.K], [r.frames_per_s], **style)
        ax_m.loglog([r.K], [r.mse_m2], **style)
    ax_f.set(xlabel="targets per frame K", ylabel="cooperative frames / s", title="speed")
    ax_m.set(xlabel="targets per frame K", ylabel="MSE per target (m$^2$)", title="accuracy")
    ks = sorted({r.K for r in records})
    for ax in (ax_f, ax_m):
        ax.set_xticks(ks, [str(k) for k in ks])
        ax.xaxis.set_minor_locator(plt.NullLocator())
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=120, format="png")
    plt.close(fig)


def write_records(records: list[BenchRecord], *, json_path=None, csv_path=None) -> None:
    """Write the records as a JSON list of objects and/or a CSV table (atomically)."""
    from harness.io.atomic import atomic_path

    rows = [dict(asdict(r), notes="; ".join(r.notes)) for r in records]
    if json_path is not None:
        with atomic_path(json_path) as tmp:
            tmp.write_text(json.dumps(rows, indent=2) + "\n")
    if csv_path is not None:
        import pandas as pd

        with atomic_path(csv_path) as tmp:
            pd.DataFrame(rows).to_csv(tmp, index=False, float_format="%.6g")

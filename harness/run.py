"""``harness run``: one scenario end to end.

SUMO (through :mod:`harness.sim.sumo`) drives the traffic; every frame interval the chosen
egos, their cooperators and the vehicles in their radar's view become frames
(:mod:`harness.frames`); frames are collected over several steps, simulated
(:mod:`harness.radar.signal`) and localized in batches grouped by target counts
(:mod:`harness.localize.pipeline`) with three methods:

- ``mono``: the ego's mono-static estimates, matched to the targets it sees;
- ``bi``: the bi-static estimates (frames with a cooperator);
- ``coop``: the cooperative localizer (frames with a cooperator).

Every (frame, ego, target, method) becomes a row of ``targets.csv``, streamed to disk.
The number of targets per system is taken as known (the paper's assumption): each system
extracts as many targets as it has in view.

Random streams (:func:`harness.sim.demand.derive_seeds`): ``egos`` samples the egos,
``phases`` the target phases, ``rcs`` the RCS fluctuation, ``pose`` the pose and clock
errors of the ego and the first cooperator, ``pose_extra`` those of the further cooperators, ``codes`` each frame's two spreading codes, ``noise`` the receiver noise; all are
drawn in frame order, so the results do not depend on how frames are batched.
"""

from __future__ import annotations

import contextlib
import dataclasses
import platform
import time
from concurrent.futures import Executor, Future
from dataclasses import dataclass
from functools import partial
from pathlib import Path

import numpy as np
import pandas as pd

from harness import interrupts
from harness.config import Scenario
from harness.frames import FrameBatch, choose_egos, concatenate_frames, make_frames, required_context_range_m
from harness.io.parquet import TableStreams, table_stream
from harness.io.results import FRAME_COLUMNS, GOSPA_COLUMNS, TARGET_COLUMNS, CsvStream, write_json
from harness.localize.direct import direct_block_frames, direct_task, search_folds
from harness.localize.estimate import Estimates, block_frames, default_grid, estimate_task
from harness.localize.parallel import WorkerMemory, peak_rss_mb, process_pool, resolve_workers, shutting_down
from harness.localize.geometry import bistatic_location, mono_location
from harness.localize.ghosts import (EchoPrior, bistatic_ghosts, joint_coincident, joint_duplicates, joint_fold_back,
                                     joint_ghosts, mono_ghosts)
from harness.localize.pipeline import LocalizerOptions, combine, combine_detected
from harness.metrics import ErrorAccumulator, SetAccumulator, gospa, match_to_truth
from harness.radar.signal import observe
from harness.radar.waveform import SPEED_OF_LIGHT_M_S, random_code
from harness.localize.geometry import radar_to_world, world_to_radar
from harness.scene.folding import fold_delay, window_start_bi_s, window_start_mono_s
from harness.scene.pose import (PoseUncertainty, bistatic_delay_var_s2, calibrated_ego_pose, draw_pose_errors,
                                 with_pose_errors)

__all__ = ["run_scenario", "RunResult", "METHODS", "CRB_COLUMNS", "localize_frames", "format_profile"]

METHODS = ("mono", "bi", "coop")


@dataclass(frozen=True)
class RunResult:
    """What :func:`run_scenario` wrote and measured."""

    out: Path
    summary: pd.DataFrame
    manifest: dict


class _Profile:
    """Wall time per stage, seconds."""

    def __init__(self):
        self.seconds: dict[str, float] = {}

    def add(self, stage: str, seconds: float) -> None:
        self.seconds[stage] = self.seconds.get(stage, 0.0) + seconds

    @contextlib.contextmanager
    def __call__(self, stage: str):
        t0 = time.perf_counter()
        try:
            yield
        finally:
            self.add(stage, time.perf_counter() - t0)


#: Stages of the main process in the order ``harness run`` reports them, with their labels.
_STAGES = (("sumo", "sumo"), ("frames", "frames"), ("radar", "radar"), ("localization", "localization"),
           ("bounds", "metrics (CRB)"), ("writing", "writing"), ("vehicles", "vehicles"))


def format_profile(manifest: dict) -> str:
    """Where a run's wall time went, from its manifest (``profile_s``, ``wall_s``): a short block of text.

    The stages are the main process's (they add up to the wall time but for ``other``);
    ``localization`` there is the time spent starting estimator tasks and waiting for
    their results, and the workers' own busy time, spent alongside, is given with it.
    """
    prof, wall = manifest.get("profile_s", {}), float(manifest["wall_s"])
    share = (lambda v: f" ({100 * v / wall:.0f} %)") if wall > 0 else (lambda v: "")  # noqa: E731
    parts = [f"{label} {prof[key]:.1f}{share(prof[key])}" for key, label in _STAGES if key in prof]
    other = max(wall - sum(prof.get(k, 0.0) for k, _ in _STAGES), 0.0)
    parts.append(f"other {other:.1f}{share(other)}")
    lines = [f"time in s (wall {wall:.1f}): " + ", ".join(parts)]
    more = []
    if "localization_workers" in prof:
        by_system = ", ".join(f"{name} {prof[f'localization_workers_{name}']:.1f}" for name in METHODS
                              if f"localization_workers_{name}" in prof)
        more.append(f"localizer workers ({manifest.get('localizer_workers', '?')}) busy "
                    f"{prof['localization_workers']:.1f} s alongside" + (f" ({by_system})" if by_system else ""))
    if prof.get("sumo", 0.0) > 0:
        more.append(f"wall / sumo {wall / prof['sumo']:.2f}")
    if more:
        lines.append("  " + "; ".join(more))
    return "\n".join(lines)


def _compact(mask: np.ndarray, count: int, *arrays):
    """Per row, the first `count` entries where `mask` holds (each row has exactly `count`)."""
    order = np.argsort(~mask, axis=1, kind="stable")[:, :count]
    out = []
    for a in arrays:
        idx = order.reshape(order.shape + (1,) * (a.ndim - 2))
        out.append(np.take_along_axis(a, idx, axis=1))
    return order, out


@dataclass
class _Job:
    """A frame batch whose estimation was started: what :func:`finish_frames` needs."""

    batch: FrameBatch
    codes: np.ndarray
    tasks: list  # (system, frame indices, K) per estimator task
    results: list  # Estimates per task, or futures of (Estimates, worker report)
    memory: WorkerMemory | None
    # (F, 2, N, L) observations for the two-step fallback's data rule (cooperative: two_step only)
    observations: np.ndarray | None = None
    # fused pairs and pairs of one true target (cooperative: two_step), filled by finish_frames
    association: list = dataclasses.field(default_factory=lambda: [0, 0])
    set_rows: dict | None = None  # gospa.csv columns, set by finish_frames


def localize_frames(batch: FrameBatch, *, scenario: Scenario, options: LocalizerOptions,
                    code_rng: np.random.Generator, noise_rng: np.random.Generator,
                    profile: _Profile | None = None, executor: Executor | None = None):
    """Simulate and localize a frame batch; the rows of ``targets.csv`` as columns.

    :func:`start_frames` then :func:`finish_frames`; :func:`run_scenario` runs the next
    chunk's simulation between the two, while ``executor``'s workers estimate.

    Parameters
    ----------
    batch : FrameBatch
        F frames, targets padded to K.
    scenario : Scenario
    options : LocalizerOptions
    code_rng, noise_rng : numpy.random.Generator
        Spreading codes (two per frame) and receiver noise, drawn in frame order.
    profile : optional
        Collects ``radar`` and ``localization`` wall times.
    executor : concurrent.futures.Executor, optional
        Runs the estimator tasks (:func:`harness.localize.parallel.process_pool`); default
        in this thread. The results do not depend on it.

    Returns
    -------
    columns : dict of column -> ndarray
        Columns :data:`harness.io.results.TARGET_COLUMNS`, rows ordered by frame, then
        method (mono, bi, coop), then target slot.
    keys : (frame, method, slot) int arrays
        Each row's frame index in ``batch``, index into :data:`METHODS`, and target slot.
    """
    profile = profile or _Profile()
    job = start_frames(batch, scenario=scenario, options=options, code_rng=code_rng, noise_rng=noise_rng,
                       profile=profile, executor=executor)
    return finish_frames(job, scenario=scenario, options=options, profile=profile)


def start_frames(batch: FrameBatch, *, scenario: Scenario, options: LocalizerOptions, code_rng: np.random.Generator,
                 noise_rng: np.random.Generator, profile: _Profile, executor: Executor | None = None,
                 memory: WorkerMemory | None = None) -> _Job:
    """First half of :func:`localize_frames`: draw codes and noise, simulate, start the estimators.

    With an ``executor`` the tasks are submitted and this returns at once; ``memory``
    collects the workers' peak memory when they finish.
    """
    radar = scenario.radar
    F, K = batch.target_mask.shape
    N, L, bw = radar.num_antennas, radar.code_length, radar.bandwidth_hz
    n_sys = 2 + batch.extra_coop_id.shape[1]  # mono, the first cooperator, the extra ones
    with profile("radar"):
        # one row of codes and noise per frame for all systems: the draws do not depend on
        # the chunking, and one cooperator gives the streams it always had
        codes = random_code(code_rng, L, size=(F, n_sys))
        noise = noise_rng.standard_normal((F, n_sys, N, L, 2)).view(complex)[..., 0]
        noise *= np.sqrt(batch.noise_var / 2.0)
    # Each system is estimated in groups of equal target count (its own K), which gives far
    # fewer, larger batches than grouping by the pair of counts; the pairs meet in combine().
    systems = (("mono", 0, batch.visible_mono, batch.delay_mono_s, batch.amp_mono),
               ("bi", 1, batch.visible_bi, batch.delay_bi_s + batch.clock_offset_s[:, None], batch.amp_bi))
    cfar = options.detection == "cfar"
    tasks = []
    systems += tuple((f"coop{x + 2}", x + 2, batch.extra_visible[:, x],
                      batch.extra_delay_s[:, x] + batch.extra_clock_offset_s[:, x, None], batch.extra_amp[:, x])
                     for x in range(n_sys - 2))
    y_all = noise  # (F, n_sys, N, L): each system's observation, noise plus its visible targets
    for name, col, vis, delay, amp in systems:
        counts = vis.sum(1)
        for k in np.unique(counts):
            idx = np.flatnonzero(counts == k)
            with profile("radar"):
                # The data hold every echo (targets out of view and vehicles beyond
                # max_range_m too, folded); the estimator extracts the k targets in view.
                echo = amp[idx] != 0
                n_echo = int(echo.sum(1).max())
                _, (tau_k, th_k, amp_k) = _compact(echo, n_echo, delay[idx], batch.doa_rad[idx], amp[idx])
                tau_k, th_k = np.where(amp_k != 0, tau_k, 0.0), np.where(amp_k != 0, th_k, 0.0)
                y = observe(tau_k, th_k, amp_k, codes[idx, col], bandwidth_hz=bw, num_antennas=N, noise_var=0.0,
                            rng=noise_rng) + noise[idx, col]
                y_all[idx, col] = y
            if k == 0:
                continue  # echoes but no target in view: data for the joint estimator only
            if col >= 2:
                continue  # the extra cooperators' systems are only used together (coop)
            if cfar:
                continue
            # Tasks of one estimator block each, so that groups of every size share the workers.
            step = block_frames(int(k))
            for i in range(0, idx.size, step):
                sl = slice(i, i + step)
                tasks.append(("est", name, idx[sl], int(k), (y[sl], codes[idx[sl], col])))
    if cfar:
        # Every frame is searched, those with no target in view too (their detections are false);
        # bi-static frames only where there is a cooperator.
        for name, col in (("mono", 0), ("bi", 1)):
            idx = np.arange(F) if col == 0 else np.flatnonzero(batch.coop_id != "")
            step = block_frames(options.max_targets, detection="cfar")
            for i in range(0, idx.size, step):
                f = idx[i : i + step]
                tasks.append(("est", name, f, None, (y_all[f, col], codes[f, col])))
    if options.cooperative == "direct":
        # The joint estimator sees every target any system sees, from all the frame's observations;
        # with cfar it searches every frame with a cooperator, as the bi-static system does.
        has_coop = (batch.coop_id != "") & (True if cfar else batch.visible_bi.any(1))  # where coop is reported
        k_union = np.where(has_coop, options.max_targets if cfar else coop_truth(batch).sum(1), 0)
        # delay windows the cfar search covers (direct_estimate's search_range_m)
        folds = search_folds(radar.max_echo_range_m if cfar else None, SPEED_OF_LIGHT_M_S * L / (2.0 * bw))
        # The localizer knows only the reported geometry (harness.scene.pose).
        for (k, s_f), idx in _groups(k_union, batch.num_coops):
            if k == 0 or s_f == 0:
                continue
            step = direct_block_frames(int(k), 1 + s_f, detection=options.detection, folds=folds,
                                       grid=options.grid or default_grid("direct", L, radar.num_antennas))
            for i in range(0, idx.size, step):
                f = idx[i : i + step]
                tasks.append(("direct", "coop", f, int(k), (list(y_all[f, : 1 + s_f].swapaxes(0, 1)),
                                                            list(codes[f, : 1 + s_f].swapaxes(0, 1)),
                                                            batch.reported_ego_xy_m[f],
                                                            batch.all_reported_coop_xy_m[f, :s_f],
                                                            batch.reported_ego_heading_rad[f])))
    # Every task is independent and per frame, so the results do not depend on where it runs.
    fixed = dict(bandwidth_hz=bw, method=options.estimator, grid=options.grid)
    if cfar:
        fixed.update(detection="cfar", pfa=options.pfa, max_targets=options.max_targets)
    # the joint fit trusts each bi-static delay as far as the reported geometry and clock allow
    fixed_direct = dict(bandwidth_hz=bw, grid=options.grid, pose=PoseUncertainty.from_config(scenario.pose),
                        max_doa_rad=np.radians(scenario.radar.fov_deg) / 2)  # echoes come from the field of view only
    if cfar:  # K of a direct task is then the cap
        # Searched out to the farthest echo: where a cooperator sees a folded echo, the systems
        # together place it beyond max_range_m (dropped from the sets) instead of as a ghost.
        fixed_direct.update(detection="cfar", pfa=options.pfa, max_targets=options.max_targets,
                            search_range_m=scenario.radar.max_echo_range_m,
                            merge_coincident=options.duplicates == "drop")
    with profile("localization"):
        if executor is None:
            results = [estimate_task(fixed, (*arrays, k))[0] if kind == "est"
                       else direct_task(fixed_direct, (*arrays, k))[0] for kind, _, _, k, arrays in tasks]
        else:
            # A pool spawns its workers in its first submits: a signal there would leave a half-
            # started worker the pool does not know (not killed; it fails on its own, printing
            # "EOFError: Ran out of input"), so it waits until the tasks are all submitted.
            # Workers start with the signals masked, so a Ctrl-C to the group during their
            # start-up is theirs to ignore, not a traceback.
            with interrupts.deferred(), interrupts.masked_for_children():
                results = [executor.submit(partial(estimate_task, fixed), (*arrays, k)) if kind == "est"
                           else executor.submit(partial(direct_task, fixed_direct), (*arrays, k))
                           for kind, _, _, k, arrays in tasks]
    return _Job(batch, codes, [(name, idx, k) for _, name, idx, k, _ in tasks], results, memory,
                y_all if options.cooperative == "two_step" else None)


def association_outcome(b: FrameBatch, loc) -> tuple[int, int]:
    """Fused pairs of a two-step localization and how many pair estimates of one true target.

    Each system's estimates are attributed to its visible targets by the same matching
    that scores them (:func:`harness.metrics.match_to_truth`); a pair is correct when both
    of its estimates are attributed to the same target. ``b`` holds frames of equal
    visible counts (Kr, Kc), both > 0.
    """
    owners = []
    for vis, xy in ((b.visible_mono, loc.mono_xy), (b.visible_bi, loc.bi_xy)):
        k = xy.shape[1]
        slots, (truth,) = _compact(vis, k, b.target_xy_m)
        match, _ = match_to_truth(xy, truth)  # estimate index per visible target
        owner = np.full(xy.shape[:2], -1)
        rows = np.broadcast_to(np.arange(len(xy))[:, None], match.shape)
        ok = match >= 0
        owner[rows[ok], match[ok]] = slots[ok]
        owners.append(owner)
    return _pairs_of_one_target(owners[0], owners[1], loc.match)


def _pairs_of_one_target(owner_mono, owner_bi, match) -> tuple[int, int]:
    """Fused pairs whose two estimates are scored, and those of them whose two estimates are
    hits of one true target. ``owner_*`` (F, K_s): the true target slot each estimate is a hit
    of, -1 for a false estimate, -2 for one not scored; ``match`` (F, K_mono) the bi-static
    index paired with each mono-static estimate, -1 if none."""
    if owner_bi.shape[1] == 0:
        return 0, 0
    partner = np.take_along_axis(owner_bi, np.maximum(match, 0), axis=1)
    paired = (match >= 0) & (owner_mono >= -1) & (partner >= -1)
    return int(paired.sum()), int((paired & (owner_mono == partner) & (owner_mono >= 0)).sum())


def _relative_error(batch: FrameBatch, frame, est_xy, true_xy, believed) -> np.ndarray:
    """The estimate in the ego's frame as it believes it, against the truth in its true frame, metres.

    ``believed``: the ego pose (xy, heading) per row that the estimate was placed with.
    """
    est_rel = world_to_radar(est_xy[:, None], *believed)
    true_rel = world_to_radar(true_xy[:, None], batch.ego_xy_m[frame], batch.ego_heading_rad[frame])
    return np.hypot(*(est_rel - true_rel)[:, 0].T)


def _task_results(job: _Job, profile: _Profile):
    """``(system, frame indices, K, estimates)`` of each task of ``job``, waiting for workers.

    A worker's report (seconds, peak memory) goes into ``profile`` and ``job.memory``.
    """
    for (name, idx, k), e in zip(job.tasks, job.results):
        if isinstance(e, Future):
            e, (pid, peak_mb, seconds) = e.result()
            profile.add("localization_workers", seconds)
            profile.add(f"localization_workers_{name}", seconds)
            if job.memory is not None:
                job.memory.add(pid, peak_mb)
        yield name, idx, k, e


def _direct_world(batch: FrameBatch, idx, e, pose: PoseUncertainty):
    """A direct task's estimates on the map: locations (n, K, 2) and the ego pose (n, 2), (n,) they use.

    The joint fit calibrates each cooperator's position in the radar frame; with the
    cooperators' own reports that is a second fix of the ego's pose
    (:func:`harness.scene.pose.calibrated_ego_pose`), which places the fit's radar-frame
    locations on the map. The relative estimate (in that pose's frame) is the fit's own.
    """
    ego, head = batch.reported_ego_xy_m[idx], batch.reported_ego_heading_rad[idx]
    if e.calibration_info is not None and e.calibration_info.shape[1]:
        S = e.calibration_info.shape[1] // 2
        ego, head = calibrated_ego_pose(ego, head, batch.all_reported_coop_xy_m[idx, :S], e.calibration_info,
                                        e.calibration_vec, pose)
    local = np.stack([e.range_m * np.cos(e.doa_rad), e.range_m * np.sin(e.doa_rad)], -1)
    return radar_to_world(local, ego, head), ego, head


def _believed_pose(batch: FrameBatch, frame, meth, believed, options):
    """Per row, the ego pose the method placed its estimate with: the calibrated one for direct coop."""
    coop = (meth == METHODS.index("coop")) & (options.cooperative == "direct")
    return (np.where(coop[:, None], believed[0][frame], batch.reported_ego_xy_m[frame]),
            np.where(coop, believed[1][frame], batch.reported_ego_heading_rad[frame]))


def coop_truth(batch: FrameBatch) -> np.ndarray:
    """(F, K) the targets in the ego's view: those any system of the frame sees (coop's truth; every
    method's with ``metrics.truth: scene``)."""
    return batch.visible_mono | batch.all_visible_bi.any(1)


def _beyond_range(batch: FrameBatch, range_m: float) -> np.ndarray:
    """(F, K) the "don't care" vehicles: echoing to the radar from beyond ``max_range_m``, out to ``range_m``."""
    with np.errstate(invalid="ignore"):
        return batch.scene_mask & ~batch.target_mask & ~batch.occluded_mono & (batch.range_mono_m <= range_m)


def _gated(est_xy: np.ndarray, ego_xy: np.ndarray, range_m: float) -> np.ndarray:
    """(F, M, 2) estimates with those farther than ``range_m`` from the (believed) ego set to NaN."""
    with np.errstate(invalid="ignore"):
        far = ~(np.hypot(est_xy[..., 0] - ego_xy[:, None, 0], est_xy[..., 1] - ego_xy[:, None, 1]) <= range_m)
    return np.where(far[..., None], np.nan, est_xy)


def _groups(*keys):
    """Frame indices grouped by equal values of every key array: ``[(key tuple, indices)]``."""
    stacked = np.stack([np.asarray(k) for k in keys], axis=1)
    uniq, inv = np.unique(stacked, axis=0, return_inverse=True)
    inv = inv.ravel()
    return [(tuple(int(v) for v in u), np.flatnonzero(inv == i)) for i, u in enumerate(uniq)]


def _read_in_windows(batch: FrameBatch, radar, d_mono, d_bi, th_bi):
    """Move the estimated delays (in place) into each system's delay window; the reported geometry.

    Estimates are read in each system's delay window (harness.scene.folding): no wrap to 0 m.
    The localizer knows only the reported geometry (harness.scene.pose). ``th_bi`` may hold NaN
    beyond a frame's detections. Returns the reported ego position, heading and cooperator
    position (the ego's where there is none).
    """
    period = radar.code_length / radar.bandwidth_hz
    ego_rep, head_rep = batch.reported_ego_xy_m, batch.reported_ego_heading_rad
    coop_seen = np.where(np.isfinite(batch.reported_coop_xy_m), batch.reported_coop_xy_m, ego_rep)
    d_mono[:] = fold_delay(d_mono, window_start_mono_s(radar.min_range_m, radar.bandwidth_hz), period)
    b_rel = world_to_radar(coop_seen[:, None], ego_rep, head_rep)[:, 0]
    d_bi[:] = fold_delay(d_bi, window_start_bi_s(np.nan_to_num(th_bi), b_rel, min_range_m=radar.min_range_m,
                                                 bandwidth_hz=radar.bandwidth_hz), period)
    return ego_rep, head_rep, coop_seen


def finish_frames(job: _Job, *, scenario: Scenario, options: LocalizerOptions, profile: _Profile):
    """Second half of :func:`localize_frames`: collect the estimates, associate, fuse, tabulate.

    Sets ``job.set_rows``, the columns of ``gospa.csv`` (one row per frame and method).
    """
    if options.detection == "cfar":
        return _finish_detected(job, scenario=scenario, options=options, profile=profile)
    batch, codes = job.batch, job.codes
    F = batch.num_frames
    N, bw = scenario.radar.num_antennas, scenario.radar.bandwidth_hz
    est = {}
    for name, vis in (("mono", batch.visible_mono), ("bi", batch.visible_bi)):
        counts = vis.sum(1)
        kmax = int(counts.max(initial=0))
        est[name] = (counts, np.zeros((F, kmax)), np.zeros((F, kmax)), np.zeros((F, kmax), complex), np.zeros(F))
    direct_xy = np.full((F, batch.max_targets, 2), np.nan)
    pose_unc = PoseUncertainty.from_config(scenario.pose)
    believed = [batch.reported_ego_xy_m.copy(), batch.reported_ego_heading_rad.copy()]  # coop's ego pose
    with profile("localization"):
        for name, idx, k, e in _task_results(job, profile):
            if name == "coop":
                direct_xy[idx, :k], believed[0][idx], believed[1][idx] = _direct_world(batch, idx, e, pose_unc)
                continue
            _, d, th, a, nv = est[name]
            d[idx, :k], th[idx, :k], a[idx, :k], nv[idx] = e.delay_s, e.doa_rad, e.amplitude, e.noise_var
    ego_rep, head_rep, coop_seen = _read_in_windows(batch, scenario.radar, est["mono"][1], est["bi"][1], est["bi"][2])

    pieces = []  # (frame index, method index, slot, est_xy, err)
    sets = []  # (frame indices, method index, estimates, truth) for gospa.csv
    for (kr, kc), idx in batch.groups_by_counts().items():
        if kr == 0 and kc == 0:
            continue
        b = batch.select(idx)
        with profile("localization"):
            part = {name: Estimates(d[idx, :k], th[idx, :k], a[idx, :k], nv[idx])
                    for name, k in (("mono", kr), ("bi", kc)) for (_, d, th, a, nv) in [est[name]]}
            coop_xy = coop_seen[idx]  # unused when kc = 0
            if options.cooperative == "two_step":
                loc = combine(
                    part["mono"], part["bi"], radar_xy=ego_rep[idx], coop_xy=coop_xy, broadside_rad=head_rep[idx],
                    code_mono=codes[idx, 0], code_bi=codes[idx, 1], bandwidth_hz=bw, num_antennas=N,
                    association=options.association, fusion=options.fusion, pose=pose_unc,
                    **({} if job.observations is None else dict(y_mono=job.observations[idx, 0],
                                                                y_bi=job.observations[idx, 1])),
                )
                mono_xy, bi_xy = loc.mono_xy, loc.bi_xy
            else:  # the single systems' locations only: no association or fusion to do
                mono_xy = mono_location(part["mono"].delay_s, part["mono"].doa_rad, ego_rep[idx], head_rep[idx])
                bi_xy = bistatic_location(part["bi"].delay_s, part["bi"].doa_rad, ego_rep[idx], coop_xy,
                                          head_rep[idx])
            if options.cooperative == "two_step" and kr and kc:
                pairs, correct = association_outcome(b, loc)
                job.association[0] += pairs
                job.association[1] += correct
            outputs = [("mono", b.visible_mono, mono_xy), ("bi", b.visible_bi, bi_xy)]
            if kc > 0:
                # coop reports every target either system sees
                coop_est = loc.coop_xy if options.cooperative == "two_step" else direct_xy[idx]
                outputs.append(("coop", coop_truth(b), coop_est))
            for method, vis, est_xy_all in outputs:
                n_true = vis.sum(1)
                for k in np.unique(n_true):
                    if k == 0:
                        continue
                    rows = np.flatnonzero(n_true == k)
                    slots, (truth,) = _compact(vis[rows], k, b.target_xy_m[rows])
                    est_rows = est_xy_all[rows]
                    if method == "coop" and options.cooperative == "direct":
                        est_rows = est_rows[:, :k]  # the joint estimator extracts the union's count
                    match, sq = match_to_truth(est_rows, truth)
                    sets.append((idx[rows], METHODS.index(method), est_rows, truth))
                    est_xy = np.take_along_axis(est_rows, np.maximum(match, 0)[..., None], axis=1)
                    est_xy = np.where((match >= 0)[..., None], est_xy, np.nan)
                    pieces.append((np.repeat(idx[rows], k), np.full(rows.size * k, METHODS.index(method)),
                                   slots.ravel(), est_xy.reshape(-1, 2), np.sqrt(sq).ravel()))
    c = scenario.metrics.gospa_c_m
    parts = [(f, m, gospa(e, t, c=c)) for f, m, e, t in sets]
    # frames a method runs on without a target to localize: GOSPA 0 (as with cfar, where they are searched)
    for m, frames in ((0, np.arange(F)), (1, np.flatnonzero(batch.coop_id != "")), (2, np.flatnonzero(batch.coop_id != ""))):
        done = np.concatenate([f for f, mm, _ in parts if mm == m] or [np.empty(0, np.int64)])
        rest = np.setdiff1d(frames, done)
        if rest.size:
            parts.append((rest, m, gospa(np.empty((rest.size, 0, 2)), np.empty((rest.size, 0, 2)), c=c)))
    job.set_rows = _gospa_rows(batch, parts, c)
    if not pieces:
        empty = np.empty(0, dtype=np.int64)
        return {c: np.empty(0) for c in TARGET_COLUMNS}, (empty, empty, empty)
    frame = np.concatenate([p[0] for p in pieces])
    meth = np.concatenate([p[1] for p in pieces])
    slot = np.concatenate([p[2] for p in pieces])
    est_xy = np.concatenate([p[3] for p in pieces])
    err = np.concatenate([p[4] for p in pieces])
    order = np.lexsort((slot, meth, frame))
    frame, meth, slot, est_xy, err = frame[order], meth[order], slot[order], est_xy[order], err[order]
    true_xy = batch.target_xy_m[frame, slot]
    err_rel = _relative_error(batch, frame, est_xy, true_xy, _believed_pose(batch, frame, meth, believed, options))
    columns = {
        "time_s": batch.time_s[frame],
        "ego_id": batch.ego_id[frame],
        "coop_id": batch.coop_id[frame],
        "target_id": batch.target_id[frame, slot],
        "method": np.asarray(METHODS)[meth],
        "ego_x_m": batch.ego_xy_m[frame, 0],
        "ego_y_m": batch.ego_xy_m[frame, 1],
        "coop_x_m": batch.coop_xy_m[frame, 0],
        "coop_y_m": batch.coop_xy_m[frame, 1],
        "true_x_m": true_xy[:, 0],
        "true_y_m": true_xy[:, 1],
        "est_x_m": est_xy[:, 0],
        "est_y_m": est_xy[:, 1],
        "err_m": err,
        "err_rel_m": err_rel,
        "range_m": batch.range_mono_m[frame, slot],
        "snr_mono_db": batch.snr_mono_db[frame, slot],
        "snr_bi_db": batch.snr_bi_db[frame, slot],
        "num_coops": batch.num_coops[frame],
        "outcome": np.where(np.isfinite(est_xy[:, 0]), "hit", "miss"),
    }
    with profile("bounds"):
        crb = frame_crbs(batch, codes, bandwidth_hz=bw, num_antennas=N, pose=pose_unc)
    for name, c in zip(CRB_COLUMNS, crb):
        columns[name] = c[frame, slot]
    return columns, (frame, meth, slot)


def _drop_detections(arrays, drop) -> None:
    """Remove detections (in place) from a system's ``[delay, doa, amplitude, noise_var, count]``.

    The remaining detections keep their order and come first; ``drop`` (F, M) bool.
    """
    d, th, a = arrays[:3]
    keep = np.isfinite(d) & ~drop
    order = np.argsort(~keep, axis=1, kind="stable")
    for x, fill in ((d, np.nan), (th, np.nan), (a, 0)):
        x[:] = np.where(np.take_along_axis(keep, order, 1), np.take_along_axis(x, order, 1), fill)
    arrays[4][:] = keep.sum(1)


def _gospa_rows(batch: FrameBatch, parts, c_m: float) -> dict[str, np.ndarray]:
    """``gospa.csv`` columns from ``(frame indices, method index, Gospa[, relative GOSPA])`` parts, ordered by
    frame, method (``gospa_rel_m`` NaN where a part has none)."""
    if not parts:
        return {c: np.empty(0) for c in GOSPA_COLUMNS}
    frame = np.concatenate([p[0] for p in parts])
    meth = np.concatenate([np.full(len(p[0]), p[1]) for p in parts])
    g = {k: np.concatenate([getattr(p[2], k) for p in parts]) for k in ("hits", "missed", "false", "localisation",
                                                                        "gospa_m")}
    g["gospa_rel_m"] = np.concatenate([p[3] if len(p) > 3 else np.full(len(p[0]), np.nan) for p in parts])
    order = np.lexsort((meth, frame))
    frame, meth = frame[order], meth[order]
    g = {k: v[order] for k, v in g.items()}
    return {"time_s": batch.time_s[frame], "ego_id": batch.ego_id[frame], "method": np.asarray(METHODS)[meth],
            "num_true": g["hits"] + g["missed"], "num_est": g["hits"] + g["false"], "hits": g["hits"],
            "missed": g["missed"], "false": g["false"], "localisation_m2": g["localisation"], "gospa_m": g["gospa_m"],
            "gospa_rel_m": g["gospa_rel_m"], "c_m": np.full(frame.size, float(c_m))}


def _path_std_m(range_m, doa_rad, pose_unc, *, radar_xy, coop_xy, broadside_rad) -> np.ndarray:
    """Standard deviation of each cooperator's bi-static path to the radar-frame locations
    (range_m, doa_rad) (n, K) that the reported geometry's errors allow, metres, (n, K, S)."""
    local = np.stack([range_m * np.cos(doa_rad), range_m * np.sin(doa_rad)], -1)
    xy = radar_to_world(np.nan_to_num(local), radar_xy, broadside_rad)
    return SPEED_OF_LIGHT_M_S * np.sqrt(np.stack(
        [bistatic_delay_var_s2(xy, radar_xy, coop_xy[:, s], pose_unc) for s in range(coop_xy.shape[1])], -1))


def _finish_detected(job: _Job, *, scenario: Scenario, options: LocalizerOptions, profile: _Profile):
    """:func:`finish_frames` with detected counts: one row per true target (hit or miss) and per false estimate.

    Each system's detections are located, and (coop) associated and fused with the other's in
    groups of equal counts (:func:`harness.localize.pipeline.combine_detected`). The sets of
    estimates and of the targets each method should see are assigned by GOSPA (cutoff
    ``metrics.gospa_c_m``): a pair at least c apart is a miss and a false estimate.
    """
    batch, codes = job.batch, job.codes
    F, K = batch.target_mask.shape
    N, bw = scenario.radar.num_antennas, scenario.radar.bandwidth_hz
    M = options.max_targets
    arrays = {name: [np.full((F, M), np.nan), np.full((F, M), np.nan), np.zeros((F, M), complex), np.ones(F),
                     np.zeros(F, dtype=np.int64)] for name in ("mono", "bi")}
    direct_xy = np.full((F, M, 2), np.nan)
    pose_unc = PoseUncertainty.from_config(scenario.pose)
    believed = [batch.reported_ego_xy_m.copy(), batch.reported_ego_heading_rad.copy()]  # coop's ego pose
    period = scenario.radar.code_length / bw
    prior = (EchoPrior.from_link_budget(scenario.link_budget) if options.fold_prior == "radar_equation" else None)
    noise_floor = 1.0 / (N * scenario.radar.code_length)  # |a|^2 / sigma^2 of an amplitude fitted to noise
    c = scenario.metrics.gospa_c_m
    r_gate = scenario.radar.max_range_m + scenario.metrics.guard_m
    with profile("localization"):
        for name, idx, _, e in _task_results(job, profile):
            if name == "coop":
                S = e.amplitude.shape[1] - 1
                geo = dict(radar_xy=batch.reported_ego_xy_m[idx], coop_xy=batch.all_reported_coop_xy_m[idx, :S],
                           broadside_rad=batch.reported_ego_heading_rad[idx])
                power = np.abs(e.amplitude) ** 2 / e.noise_var[..., None]
                if prior is not None:
                    kw = dict(geo, unambiguous_range_m=0.5 * SPEED_OF_LIGHT_M_S * period,
                              max_echo_range_m=scenario.radar.max_echo_range_m, prior=prior, noise_floor=noise_floor)
                    # where the pose leaves the folds' bi-static delays alike, their powers decide
                    path_std = _path_std_m(np.mod(e.range_m, kw["unambiguous_range_m"]), e.doa_rad, pose_unc, **geo)
                    e = dataclasses.replace(e, range_m=joint_fold_back(e.range_m, e.doa_rad, power, path_std_m=path_std,
                                                                       **kw))
                # NaN beyond each frame's count; what lies beyond the gate is not asked for
                far = ~(e.range_m <= r_gate)
                if prior is not None:
                    far |= joint_ghosts(e.range_m, e.doa_rad, power, **kw)
                if options.duplicates == "drop" and S > 0 and e.range_m.shape[1] > 1:
                    far |= joint_duplicates(e.range_m, e.doa_rad, power, **geo, num_antennas=N,
                                            path_cell_m=SPEED_OF_LIGHT_M_S / bw,
                                            path_std_m=_path_std_m(e.range_m, e.doa_rad, pose_unc, **geo))
                    far |= joint_coincident(np.where(far, np.nan, e.range_m), e.doa_rad, power, num_antennas=N,
                                            range_cell_m=SPEED_OF_LIGHT_M_S / (2.0 * bw))
                xy, believed[0][idx], believed[1][idx] = _direct_world(batch, idx, e, pose_unc)
                direct_xy[idx] = np.where(far[..., None], np.nan, xy)
                continue
            d, th, a, nv, cnt = arrays[name]
            d[idx], th[idx], a[idx], nv[idx], cnt[idx] = e.delay_s, e.doa_rad, e.amplitude, e.noise_var, e.count
        ego_rep, head_rep, coop_seen = _read_in_windows(batch, scenario.radar, arrays["mono"][0], arrays["bi"][0],
                                                        arrays["bi"][1])
        if prior is not None:
            # Echoes from beyond the window that a single system cannot place: the nearest fold
            # only where the power the radar equation predicts there makes it the likelier one.
            kw = dict(period_s=period, max_echo_range_m=scenario.radar.max_echo_range_m, prior=prior,
                      noise_floor=noise_floor)
            d, th, a, nv, cnt = arrays["mono"]
            _drop_detections(arrays["mono"], mono_ghosts(d, np.abs(a) ** 2 / nv[:, None], **kw))
            d, th, a, nv, cnt = arrays["bi"]
            ghost = bistatic_ghosts(d, th, np.abs(a) ** 2 / nv[:, None], radar_xy=ego_rep, coop_xy=coop_seen,
                                    broadside_rad=head_rep, **kw)
            _drop_detections(arrays["bi"], ghost & (batch.coop_id != "")[:, None])
        est = {name: Estimates(d, th, a, nv, count=cnt) for name, (d, th, a, nv, cnt) in arrays.items()}
        has_coop = batch.coop_id != ""
        loc = combine_detected(
            est["mono"], est["bi"], radar_xy=ego_rep, coop_xy=coop_seen, broadside_rad=head_rep,
            code_mono=codes[:, 0], code_bi=codes[:, 1], bandwidth_hz=bw, num_antennas=N,
            association=options.association, fusion=options.fusion, pose=PoseUncertainty.from_config(scenario.pose),
        )
        coop_est = direct_xy if options.cooperative == "direct" else _gated(loc.coop_xy, ego_rep, r_gate)
    scene = coop_truth(batch)
    view = scenario.metrics.truth == "view"
    outputs = [("mono", np.arange(F), batch.visible_mono if view else scene, _gated(loc.mono_xy, ego_rep, r_gate)),
               ("bi", np.flatnonzero(has_coop), batch.visible_bi if view else scene, _gated(loc.bi_xy, ego_rep, r_gate)),
               ("coop", np.flatnonzero(has_coop), scene, coop_est)]
    ignore_xy = np.where(_beyond_range(batch, r_gate + c)[..., None], batch.target_xy_m, np.nan)
    pieces, sets = [], []
    owners = {}  # mono and bi: the true target slot each estimate is a hit of, -1 if none
    for method, idx, vis_all, est_all in outputs:
        if idx.size == 0:
            continue
        vis, est_xy = vis_all[idx], est_all[idx]
        truth = np.where(vis[..., None], batch.target_xy_m[idx], np.nan)
        g = gospa(est_xy, truth, c=c, ignore_xy=ignore_xy[idx])
        if method != "coop":
            # -2: not scored (beyond the gate, or of a vehicle just beyond range), -1: false
            owner = np.full(est_all.shape[:2], -2)
            owner[idx] = np.where(g.false_est, -1, -2)
            f_h, k_h = np.nonzero(vis & (g.index >= 0))
            owner[idx[f_h], g.index[f_h, k_h]] = k_h
            owners[method] = owner
        # the same sets in the ego's frame: estimates as the ego believes it, truth in its true frame
        bel_xy, bel_head = _believed_pose(batch, idx, np.full(idx.size, METHODS.index(method)), believed, options)
        true_frame = (batch.ego_xy_m[idx], batch.ego_heading_rad[idx])
        g_rel = gospa(world_to_radar(est_xy, bel_xy, bel_head), world_to_radar(truth, *true_frame), c=c,
                      ignore_xy=world_to_radar(ignore_xy[idx], *true_frame))
        sets.append((idx, METHODS.index(method), g, g_rel.gospa_m))
        f, k = np.nonzero(vis)
        hit = g.index[f, k] >= 0
        # (a method may have no estimate in any frame of the chunk: nothing to index then)
        xy = (np.where(hit[:, None], est_xy[f, np.maximum(g.index[f, k], 0)], np.nan) if est_xy.shape[1]
              else np.full((f.size, 2), np.nan))
        fe, j = np.nonzero(g.false_est)
        m = METHODS.index(method)
        pieces.append((idx[f], np.full(f.size, m), k, xy, g.dist_m[f, k], np.where(hit, "hit", "miss")))
        pieces.append((idx[fe], np.full(fe.size, m), K + j, est_xy[fe, j], np.full(fe.size, np.nan),
                       np.full(fe.size, "false")))
    job.set_rows = _gospa_rows(batch, sets, c)
    if options.cooperative == "two_step" and len(owners) == 2:
        # as with known counts (association_outcome), by the matching that scores the estimates
        pairs, correct = _pairs_of_one_target(owners["mono"], owners["bi"], np.where(has_coop[:, None], loc.match, -1))
        job.association[0] += pairs
        job.association[1] += correct
    frame, meth, slot, est_xy, err, outcome = (np.concatenate([p[i] for p in pieces]) if pieces else np.empty(0)
                                               for i in range(6))
    frame, meth, slot = (np.asarray(x, dtype=np.int64) for x in (frame, meth, slot))
    est_xy = np.asarray(est_xy, dtype=float).reshape(-1, 2)
    order = np.lexsort((slot, meth, frame))
    frame, meth, slot, est_xy, err, outcome = (x[order] for x in (frame, meth, slot, est_xy, err, outcome))
    true = slot < K
    ts = np.where(true, slot, 0)
    pick = lambda a, fill: np.where(true, a[frame, ts], fill)  # noqa: E731  (true-target columns)
    true_xy = np.where(true[:, None], batch.target_xy_m[frame, ts], np.nan)
    with profile("bounds"):
        crb = frame_crbs(batch, codes, bandwidth_hz=bw, num_antennas=N, pose=PoseUncertainty.from_config(scenario.pose))
    columns = {
        "time_s": batch.time_s[frame], "ego_id": batch.ego_id[frame], "coop_id": batch.coop_id[frame],
        "target_id": pick(batch.target_id, ""), "method": np.asarray(METHODS)[meth],
        "ego_x_m": batch.ego_xy_m[frame, 0], "ego_y_m": batch.ego_xy_m[frame, 1],
        "coop_x_m": batch.coop_xy_m[frame, 0], "coop_y_m": batch.coop_xy_m[frame, 1],
        "true_x_m": true_xy[:, 0], "true_y_m": true_xy[:, 1], "est_x_m": est_xy[:, 0], "est_y_m": est_xy[:, 1],
        "err_m": np.asarray(err, dtype=float),
        "err_rel_m": _relative_error(batch, frame, est_xy, true_xy, _believed_pose(batch, frame, meth, believed,
                                                                                  options)),
        "range_m": pick(batch.range_mono_m, np.nan),
        "snr_mono_db": pick(batch.snr_mono_db, np.nan), "snr_bi_db": pick(batch.snr_bi_db, np.nan),
        "num_coops": batch.num_coops[frame],
        "outcome": np.asarray(outcome, dtype=str),
    }
    for name, c in zip(CRB_COLUMNS, crb):
        columns[name] = pick(c, np.nan)
    return columns, (frame, meth, slot)


#: targets.csv's bound columns, in :class:`harness.localize.bounds.LocationBounds` order: the
#: absolute (world-frame) bounds of mono, bi, coop, then the relative (ego-frame) ones.
CRB_COLUMNS = ("crb_mono_m", "crb_bi_m", "crb_coop_m", "crb_rel_mono_m", "crb_rel_bi_m", "crb_rel_coop_m")


def frame_crbs(batch: FrameBatch, codes: np.ndarray, *, bandwidth_hz: float, num_antennas: int,
               pose: PoseUncertainty | None = None):
    """Location CRB (sqrt of the trace) of every target slot, (F, K) each: mono, bi, all
    systems in the world frame, then the same in the ego's frame (:data:`CRB_COLUMNS`).

    At the true geometry, amplitudes and noise, each with every target of that system (of
    all systems, every cooperator included, for the joint bound) as nuisance, and with the
    pose and clock uncertainty `pose` as a Gaussian nuisance (each cooperator its own;
    :func:`harness.localize.bounds.system_location_bounds`); NaN where the system does not
    see the target. Frames are batched by target count, so a crowded frame does not pad the others.
    """
    from harness.localize.bounds import system_location_bounds

    F, K = batch.target_mask.shape
    out = [np.full((F, K), np.nan) for _ in CRB_COLUMNS]
    for k, idx in batch.groups_by_k().items():
        if k == 0:
            continue
        vis = np.concatenate([batch.visible_mono[idx, None, :k], batch.all_visible_bi[idx, :, :k]], axis=1)
        amp = np.concatenate([batch.amp_mono[idx, None, :k], batch.all_amp_bi[idx, :, :k]], axis=1)
        res = system_location_bounds(batch.target_xy_m[idx, :k], batch.ego_xy_m[idx], batch.all_coop_xy_m[idx],
                                     batch.ego_heading_rad[idx], amp, codes[idx], vis, bandwidth_hz=bandwidth_hz,
                                     num_antennas=num_antennas, noise_var=batch.noise_var, pose=pose)
        for o, r in zip(out, res):
            o[idx, :k] = r
    return out


def _frame_rows(batch: FrameBatch) -> dict[str, np.ndarray]:
    return {
        "time_s": batch.time_s, "ego_id": batch.ego_id, "coop_id": batch.coop_id,
        "coop_ids": np.array([";".join(x for x in row if x) for row in
                              np.concatenate([batch.coop_id[:, None], batch.extra_coop_id], axis=1)], dtype=str),
        "status": batch.status,
        "num_targets": batch.num_targets, "num_mono": batch.visible_mono.sum(1), "num_bi": batch.visible_bi.sum(1),
        "num_occluded": (batch.target_mask & batch.occluded_mono).sum(1),
        "num_occluded_bi": (batch.target_mask & batch.occluded_bi).sum(1),
    }


def _versions() -> dict[str, str]:
    from importlib.metadata import PackageNotFoundError, version

    import scipy

    from harness.sim.sumo import sumo_version

    out = {"python": platform.python_version(), "numpy": np.__version__, "scipy": scipy.__version__,
           "pandas": pd.__version__, "sumo": sumo_version()}
    try:
        out["coop-radar-harness"] = version("coop-radar-harness")
    except PackageNotFoundError:
        out["coop-radar-harness"] = "unknown (not installed)"
    return out


def run_scenario(scenario: Scenario, *, out: str | Path, progress: bool = True, chunk_frames: int = 2048,
                 time_bin_s: float = 10.0, workers: int | None = None, table_format: str = "csv",
                 in_place: bool = False) -> RunResult:
    """Run one scenario and write its outputs into ``out``.

    Parameters
    ----------
    scenario : Scenario
        A loaded scenario (:func:`harness.config.load_scenario`).
    out : path-like
        Run folder, replaced whole when the run is complete: the run is written into a
        temporary sibling and swapped in (:func:`harness.io.folder.replacing_folder`), so
        on an error or an interrupt ``out`` is as it was, and it never mixes two runs. It
        must be new, empty or a run folder (:func:`harness.preflight.check_run_folder`). Files: ``targets.csv``, ``frames.csv``,
        ``summary.csv``, ``timeseries.csv``, the figures of :data:`harness.figures.RUN_FIGURES`,
        ``sumo/`` (the exact SUMO inputs) and, written last, ``manifest.json``.
    progress : bool
        Show a progress bar over simulated time.
    chunk_frames : int
        Frames collected before they are localized together (memory stays bounded by it).
    time_bin_s : float
        Width of the bins of ``timeseries.csv``, seconds.
    workers : int, optional
        Processes localizing at once (``--workers``): default one per CPU; 1 (or 0) localizes
        in this process, more in a pool of that many worker processes
        (:func:`harness.localize.parallel.process_pool`), a chunk estimated while SUMO
        simulates the next. The results do not depend on it.
    table_format : {"csv", "parquet", "both"}
        Files of the per-target and per-frame tables (:mod:`harness.io.parquet`); the other
        outputs are the same either way.
    in_place : bool
        Write straight into ``out`` (new or empty) instead: the caller makes it atomic
        (``harness batch`` renames its own partial folder).

    Returns
    -------
    RunResult
    """
    from harness.io.folder import replacing_folder
    from harness.preflight import check_run_folder

    if not (isinstance(time_bin_s, (int, float)) and np.isfinite(time_bin_s) and time_bin_s > 0):
        raise ValueError(f"time_bin_s must be a positive number, got {time_bin_s!r}")
    kw = dict(progress=progress, chunk_frames=chunk_frames, time_bin_s=time_bin_s, workers=workers,
              table_format=table_format)
    out = Path(out)
    if in_place:
        return _run_into(scenario, out, **kw)
    check_run_folder(out)
    try:
        with replacing_folder(out) as tmp_dir:
            result = _run_into(scenario, tmp_dir, **kw)
    except Exception as exc:  # after a signal: its exception, replaced on the way by another
        interrupts.raise_if_received(exc)
        raise
    return dataclasses.replace(result, out=out)


def _run_into(scenario: Scenario, out: Path, *, progress: bool, chunk_frames: int, time_bin_s: float,
              workers: int | None, table_format: str) -> RunResult:
    """:func:`run_scenario`'s work, written into the folder ``out``."""
    from tqdm import tqdm

    from harness.figures import write_run_figures
    from harness.io.vehicles import VehicleRecorder
    from harness.sim.demand import derive_seeds, write_sumo_inputs
    from harness.sim.sumo import SumoSession, frame_snapshots

    t_start = time.perf_counter()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "manifest.json").unlink(missing_ok=True)  # the manifest marks a complete run
    sim = scenario.simulation
    seeds = derive_seeds(sim.seed)
    rng = {k: np.random.default_rng(seeds[k]) for k in ("egos", "phases", "codes", "noise", "rcs", "pose",
                                                        "pose_extra")}
    options = LocalizerOptions(**dataclasses.asdict(scenario.localizer))
    pose_unc = PoseUncertainty.from_config(scenario.pose)
    prof = _Profile()
    with prof("sumo"):
        inputs = write_sumo_inputs(scenario, out)
    counts = {"frames": 0, "frames_no_targets": 0, "frames_no_coop": 0, "rows": 0}
    pending: list[FrameBatch] = []
    stats = ErrorAccumulator(METHODS)  # summaries without reading targets.csv back
    set_stats = SetAccumulator(METHODS)  # Pd, false estimates and GOSPA per method
    n_workers = resolve_workers(workers) if workers not in (0, 1) else 0
    if n_workers == 1:  # one CPU: a pool of one would only add a process
        n_workers = 0
    pool = process_pool(n_workers) if n_workers > 0 else None
    memory = WorkerMemory()
    vehicles = VehicleRecorder()  # footprints for harness show
    started: list = []  # the chunk whose estimation runs while SUMO simulates the next

    association = [0, 0]  # fused pairs, pairs of one true target

    def finish(tw: TableStreams, fw: TableStreams):
        job = started.pop()
        rows, (frame, method, slot) = finish_frames(job, scenario=scenario, options=options, profile=prof)
        with prof("writing"):
            tw.write(rows)
            fw.write(_frame_rows(job.batch))
            gw.write(job.set_rows)
            set_stats.add(job.set_rows)
            crb = np.choose(method, [rows[c] for c in CRB_COLUMNS[:3]])
            crb_rel = np.choose(method, [rows[c] for c in CRB_COLUMNS[3:]])
            stats.add(time_s=rows["time_s"], method=method, err_m=rows["err_m"], frame=frame, slot=slot, crb_m=crb,
                      err_rel_m=rows["err_rel_m"], crb_rel_m=crb_rel)
            association[0] += job.association[0]
            association[1] += job.association[1]

    def flush(tw: TableStreams, fw: TableStreams):
        if pending:
            batch = concatenate_frames(pending) if len(pending) > 1 else pending[0]
            pending.clear()
            job = start_frames(batch, scenario=scenario, options=options, code_rng=rng["codes"],
                               noise_rng=rng["noise"], profile=prof, executor=pool, memory=memory)
            if started:
                finish(tw, fw)
            started.append(job)
            if pool is None:
                finish(tw, fw)

    bar = tqdm(total=sim.duration_s, unit="sim s", desc=f"{scenario.name or 'run'}", disable=not progress,
               bar_format="{l_bar}{bar}| {n:.0f}/{total:.0f} sim s [{elapsed}<{remaining}]")
    with shutting_down(pool), table_stream(out, "targets", TARGET_COLUMNS, table_format) as tw, \
            table_stream(out, "frames", FRAME_COLUMNS, table_format) as fw, \
            CsvStream(out / "gospa.csv", GOSPA_COLUMNS) as gw, \
            SumoSession(inputs.config_file, context_range_m=required_context_range_m(scenario.radar, scenario.pairing)) as session:
        snaps = frame_snapshots(
            session, duration_s=sim.duration_s, step_length_s=sim.step_length_s,
            frame_interval_s=sim.frame_interval_s, warmup_s=sim.warmup_s,
            choose_egos=lambda ids: choose_egos(ids, max_egos=scenario.pairing.max_egos, rng=rng["egos"]),
        )
        buffered = 0
        while True:
            interrupts.check()  # a signal whose exception a finalizer swallowed still stops the run
            with prof("sumo"):
                snap = next(snaps, None)
            if snap is None:
                break
            with prof("frames"):
                batch = make_frames(snap, radar=scenario.radar, link=scenario.link_budget,
                                    pairing=scenario.pairing, rng=rng["phases"], scene=scenario.scene,
                                    rcs_rng=rng["rcs"])
                if not pose_unc.is_zero:
                    batch = with_pose_errors(batch, draw_pose_errors(
                        batch.num_frames, pose_unc, rng=rng["pose"], num_extra=scenario.pairing.cooperators - 1,
                        extra_rng=rng["pose_extra"]))
            with prof("vehicles"):
                vehicles.add(snap)
            counts["frames"] += batch.num_frames
            counts["frames_no_targets"] += int(np.sum(batch.num_targets == 0))
            counts["frames_no_coop"] += int(np.sum(batch.coop_id == ""))
            pending.append(batch)
            buffered += batch.num_frames
            if buffered >= chunk_frames:
                flush(tw, fw)
                buffered = 0
            bar.update(snap.time_s - bar.n)
        flush(tw, fw)
        if started:
            finish(tw, fw)
        counts["rows"] = tw.rows
        bar.update(sim.duration_s - bar.n)
    bar.close()

    with prof("writing"):
        summary = set_stats.join_summary(stats.summary())
        # the share of fused pairs whose two estimates are of one true target (two-step only)
        summary["association_correct"] = np.where(
            (summary["method"] == "coop") & (association[0] > 0), association[1] / max(association[0], 1), np.nan)
        series = set_stats.join_timeseries(stats.timeseries(bin_s=time_bin_s), bin_s=time_bin_s)
        for name, table in (("summary.csv", summary), ("timeseries.csv", series)):
            from harness.io.atomic import atomic_path

            with atomic_path(out / name) as tmp:
                table.to_csv(tmp, index=False, float_format="%.9g")
        write_run_figures(out, scenario=scenario.to_dict(), time_bin_s=time_bin_s)
    with prof("vehicles"):
        vehicles.write(out / "vehicles.npz")
    counts["vehicle_rows"] = vehicles.rows
    wall = time.perf_counter() - t_start
    manifest = {
        "scenario": scenario.to_dict(),
        "scenario_hash": scenario.scenario_hash(),
        "seed": sim.seed,
        "sumo_seed": inputs.sumo_seed,
        "sumo_config": str(Path("sumo") / inputs.config_file.name),
        "network": str(inputs.net_file),
        "versions": _versions(),
        "counts": counts,
        "profile_s": {k: round(v, 3) for k, v in sorted(prof.seconds.items())},
        "wall_s": round(wall, 3),
        # this process's high-water mark plus each worker's: an upper bound of the total
        "peak_rss_mb": round(peak_rss_mb() + memory.total_mb, 1),
        "peak_rss_main_mb": round(peak_rss_mb(), 1),
        "peak_rss_workers_mb": [round(v, 1) for _, v in sorted(memory.peaks.items())],
        "localizer_workers": n_workers,
        "time_bin_s": time_bin_s,
        "table_format": table_format,
        # seconds spent formatting and writing targets and frames, and their sizes, per format
        "table_write_s": {f: round(tw.seconds[f] + fw.seconds[f], 3) for f in tw.seconds},
        "table_bytes": {f: sum((out / f"{n}.{f}").stat().st_size for n in ("targets", "frames")) for f in tw.seconds},
    }
    interrupts.check()
    write_json(out / "manifest.json", manifest)
    return RunResult(out=out, summary=summary, manifest=manifest)

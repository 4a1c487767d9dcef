"""SUMO state -> radar frames: egos, cooperators, targets, link budget.

One *frame* is one ego vehicle at one radar time. For each frame:

- **Radar** (the mono-static system, "Vehicle 1"): the receive array sits at the middle of
  the ego's front bumper (its SUMO position), broadside along the ego's heading
  (CONVENTIONS.md radar frame: x ahead, y to the left).
- **Cooperator** ("Vehicle 2"): chosen among the ego's neighbours by a named pairing policy
  (:data:`PAIRING_POLICIES`); its transmitter is isotropic, at the middle of its front
  bumper. No eligible neighbour -> the frame has no cooperator (status ``no_coop``): only
  the mono-static system sees targets.
- **Targets**: the other vehicles whose reference point (``radar.target_point``: default the
  vehicle centre, front bumper minus heading * length / 2) lies within
  ``[min_range_m, max_range_m]`` of the radar and within ``fov_deg`` centred on the
  broadside. The ego and the cooperator are never targets.
- **Cooperator echo and direct path**: the cooperator's position is known to the ego (it is
  communicated over V2V), so its echo in the mono-static system is assumed cancelled and is
  not simulated. The direct path cooperator -> ego is the bi-static delay reference (paper
  eq. 10: ``tau_c`` is measured relative to it) and is removed before estimation, so it is
  not simulated either.
- **Occlusion** (``scene.occlusion``, :mod:`harness.scene.visibility`): a target is in the
  mono-static view only if the segment radar -> target reference point crosses no other
  vehicle's footprint (the frame's neighbours and, for the cooperator leg, the ego), in the
  bi-static view only if the cooperator -> target segment is clear too.
- **Echoes and visibility**: every vehicle in the field of view out to
  ``radar.max_echo_range_m`` whose legs are clear sends an echo at its radar-equation
  amplitude; beyond the unambiguous delay ``code_length / bandwidth_hz`` (CONVENTIONS.md;
  333 ns, i.e. 50 m mono-static range, at the paper's values) it folds into the delay window
  (the signal model is cyclic). Only vehicles within ``max_range_m`` are targets (truth),
  and a target is in a system's view only if its delay lies in the window the localizer
  reads (:mod:`harness.scene.folding`) -- and, for the bi-static system, only if there is a
  cooperator.
- **Amplitudes** (radar equation, amplitude = sqrt(power)): mono-static
  ``|a| ~ sqrt(RCS) / R1^2``, bi-static ``|a| ~ sqrt(RCS) / (R1 R2)`` (R1 radar-target,
  R2 target-cooperator), scaled so that the reference target (``reference_rcs_m2`` at
  ``reference_range_m``, both legs for bi-static) has per-sample SNR ``snr_mono_db`` /
  ``snr_bi_db`` over ``noise_var`` (CONVENTIONS.md eq. 30). Ranges below ``min_range_m``
  are clipped to it in the amplitude. Phases are uniform, independent per frame, target and
  system, drawn from the generator passed in. RCS (:mod:`harness.scene.rcs`): the mean per
  SUMO vehicle class (or ``target_rcs_m2`` for all), times a power factor of mean 1 drawn
  per frame, target and system from ``rcs_rng`` by ``link_budget.rcs_model``.

Frames with no target or no cooperator are kept and flagged in ``status``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, fields
from typing import Literal

import numpy as np

from harness.config import LinkBudgetConfig, PairingConfig, RadarConfig, SceneConfig
from harness.localize.geometry import world_to_radar
from harness.radar.waveform import SPEED_OF_LIGHT_M_S
from harness.registry import Registry
from harness.scene.folding import in_window, window_start_bi_s, window_start_mono_s
from harness.scene.rcs import class_rcs_m2, rcs_factor
from harness.scene.visibility import frame_occluders, leg_blocked
from harness.sim.sumo import Snapshot

__all__ = [
    "PAIRING_POLICIES",
    "PairCandidates",
    "FrameBatch",
    "STATUS_VALUES",
    "target_reference_xy",
    "make_frames",
    "concatenate_frames",
    "required_context_range_m",
    "choose_egos",
]

#: Longest vehicle a target's reference point may lie behind its front bumper (a
#: truck/trailer is 16.25 m in SUMO's demos): neighbour lists are by front bumper.
_MAX_VEHICLE_LENGTH_M = 25.0

STATUS_VALUES = ("ok", "no_coop", "no_targets", "no_coop_no_targets")

PAIRING_POLICIES = Registry("pairing policy")


@dataclass(frozen=True)
class PairCandidates:
    """Ego-neighbour pairs offered to a pairing policy (P pairs).

    Attributes
    ----------
    rel_xy_m : (P, 2) ndarray
        Neighbour's front bumper in the ego's radar frame (x ahead, y left), metres.
    distance_m : (P,) ndarray
        Distance radar - neighbour front bumper, metres.
    rel_heading_rad : (P,) ndarray
        Neighbour heading minus ego heading, wrapped to (-pi, pi].
    """

    rel_xy_m: np.ndarray
    distance_m: np.ndarray
    rel_heading_rad: np.ndarray


@PAIRING_POLICIES.register("nearest")
def pair_nearest(c: PairCandidates, *, comm_range_m: float) -> np.ndarray:
    """Score = distance; the nearest neighbour within `comm_range_m` cooperates."""
    return np.where(c.distance_m <= comm_range_m, c.distance_m, np.inf)


@PAIRING_POLICIES.register("ahead")
def pair_ahead(c: PairCandidates, *, comm_range_m: float) -> np.ndarray:
    """The nearest neighbour in front of the ego's radar (x > 0) within `comm_range_m`."""
    ok = (c.distance_m <= comm_range_m) & (c.rel_xy_m[:, 0] > 0)
    return np.where(ok, c.distance_m, np.inf)


def target_reference_xy(front_xy_m: np.ndarray, heading_rad: np.ndarray, length_m: np.ndarray,
                        *, point: Literal["center", "rear", "front"] = "center") -> np.ndarray:
    """A vehicle's reference point from its front bumper (SUMO position).

    Parameters
    ----------
    front_xy_m : (V, 2) ndarray
    heading_rad, length_m : (V,) ndarray
    point : {'center', 'rear', 'front'}
        Centre = front - heading * length / 2; rear bumper = front - heading * length.

    Returns
    -------
    (V, 2) ndarray
    """
    back = {"front": 0.0, "center": 0.5, "rear": 1.0}
    if point not in back:
        raise ValueError(f"point must be one of {sorted(back)}, got {point!r}")
    u = np.stack([np.cos(heading_rad), np.sin(heading_rad)], axis=-1)
    return np.asarray(front_xy_m, dtype=float) - back[point] * np.asarray(length_m)[..., None] * u


@dataclass(frozen=True)
class FrameBatch:
    """F frames (one per ego and radar time), targets padded to K = max per frame.

    Padded target slots have ``target_mask`` False, id ``''``, NaN positions/ranges/delays,
    amplitude 0 and both visibility flags False.

    Attributes
    ----------
    time_s : (F,) float
        Simulation time, seconds.
    ego_id, coop_id : (F,) str
        Ego and cooperator ids; ``coop_id`` is ``''`` without a cooperator.
    ego_xy_m : (F, 2) float
        Radar position = ego's front bumper (SUMO position), world frame, metres.
    ego_heading_rad : (F,) float
        Broadside = ego heading, math convention.
    coop_xy_m : (F, 2) float
        Cooperator's transmitter = its front bumper; NaN without a cooperator.
    baseline_m : (F,) float
        ``|coop - radar|``; NaN without a cooperator.
    reported_ego_xy_m, reported_ego_heading_rad, reported_coop_xy_m : (F, 2), (F,), (F, 2) float
        The geometry the localizer is told (:mod:`harness.scene.pose`); equal to the true
        one until :func:`harness.scene.pose.with_pose_errors` draws errors.
    clock_offset_s : (F,) float
        Cooperator-ego clock offset, added to the bi-static delays the signal carries.
    status : (F,) str
        One of :data:`STATUS_VALUES`.
    num_targets : (F,) int
        Targets per frame (K_f <= K): scene vehicles within ``max_range_m``, the truth.
    scene_mask : (F, K) bool
        Slot holds a vehicle of the scene: in the field of view within
        ``[min_range_m, max_echo_range_m]``. Slots are ordered by increasing mono-static
        range, so the K_f targets come first; the others only send echoes.
    target_mask : (F, K) bool
        Slot holds a target (within ``max_range_m``).
    target_id : (F, K) str
    target_xy_m : (F, K, 2) float
        Target reference point, world frame, metres (the truth for localization).
    target_radar_xy_m : (F, K, 2) float
        Same in the ego's radar frame.
    range_mono_m : (F, K) float
        R1 = radar-target distance.
    range_bi_m : (F, K) float
        R2 = target-cooperator distance; NaN without a cooperator.
    doa_rad : (F, K) float
        ``atan2(y, x)`` in the radar frame, within the field of view.
    delay_mono_s, delay_bi_s : (F, K) float
        ``2 R1 / c`` and ``(R1 + R2 - baseline) / c``; NaN where undefined.
    occluded_mono, occluded_bi : (F, K) bool
        The target's ego leg (mono) or either of its legs (bi, with a cooperator) crosses
        another vehicle's footprint; always False with ``scene.occlusion`` off.
    visible_mono, visible_bi : (F, K) bool
        Target (not a mere scene vehicle) in the system's view: not occluded, its delay in
        the window the localizer reads (:mod:`harness.scene.folding`) and, bi-static, a
        cooperator exists. A system's truth.
    amp_mono, amp_bi : (F, K) complex
        Complex amplitudes of the echoes in the data: every scene vehicle with clear legs
        (targets or not, in the window or folded into it); 0 elsewhere.
    snr_mono_db, snr_bi_db : (F, K) float
        ``|a|^2 / noise_var`` in dB; NaN where there is no echo.
    num_coops : (F,) int
        Cooperators of the frame (``pairing.cooperators`` at most); the first is ``coop_*``.
    extra_coop_id : (F, X) str
        Cooperators 2..X+1 (X = ``pairing.cooperators - 1``), best first; ``''`` where absent.
    extra_coop_xy_m : (F, X, 2) float
        Their transmitters (front bumpers); NaN where absent.
    extra_delay_s : (F, X, K) float
        Bi-static delays of every target for each extra cooperator.
    extra_visible : (F, X, K) bool
        Target in that bi-static system's view (delay in its window, both legs clear).
    extra_amp : (F, X, K) complex
        Amplitudes of the echoes in that system (every scene vehicle with clear legs); 0 elsewhere.
    extra_reported_coop_xy_m : (F, X, 2) float
        Their positions as the localizer is told them (each with its own error,
        :func:`harness.scene.pose.with_pose_errors`); NaN where absent.
    extra_clock_offset_s : (F, X) float
        Each one's clock offset, added to the bi-static delays its system's signal carries;
        0 where absent.
    noise_var : float
        Noise variance per sample the amplitudes are scaled to.
    max_delay_s : float
        Unambiguous delay ``code_length / bandwidth_hz`` of both systems.
    """

    time_s: np.ndarray
    ego_id: np.ndarray
    coop_id: np.ndarray
    ego_xy_m: np.ndarray
    ego_heading_rad: np.ndarray
    coop_xy_m: np.ndarray
    baseline_m: np.ndarray
    reported_ego_xy_m: np.ndarray
    reported_ego_heading_rad: np.ndarray
    reported_coop_xy_m: np.ndarray
    clock_offset_s: np.ndarray
    status: np.ndarray
    num_targets: np.ndarray
    scene_mask: np.ndarray
    target_mask: np.ndarray
    target_id: np.ndarray
    target_xy_m: np.ndarray
    target_radar_xy_m: np.ndarray
    range_mono_m: np.ndarray
    range_bi_m: np.ndarray
    doa_rad: np.ndarray
    delay_mono_s: np.ndarray
    delay_bi_s: np.ndarray
    occluded_mono: np.ndarray
    occluded_bi: np.ndarray
    visible_mono: np.ndarray
    visible_bi: np.ndarray
    amp_mono: np.ndarray
    amp_bi: np.ndarray
    snr_mono_db: np.ndarray
    snr_bi_db: np.ndarray
    num_coops: np.ndarray
    extra_coop_id: np.ndarray
    extra_coop_xy_m: np.ndarray
    extra_delay_s: np.ndarray
    extra_visible: np.ndarray
    extra_amp: np.ndarray
    extra_reported_coop_xy_m: np.ndarray
    extra_clock_offset_s: np.ndarray
    noise_var: float
    max_delay_s: float

    @property
    def num_frames(self) -> int:
        return int(self.time_s.shape[0])

    @property
    def max_targets(self) -> int:
        return int(self.target_mask.shape[1])

    def groups_by_k(self) -> dict[int, np.ndarray]:
        """Frame indices grouped by target count: ``{K_f: (n,) int array}``, ascending K_f."""
        ks = np.unique(self.num_targets)
        return {int(k): np.flatnonzero(self.num_targets == k) for k in ks}

    def groups_by_counts(self) -> dict[tuple[int, int], np.ndarray]:
        """Frame indices grouped by the visible target counts ``(Kr, Kc)`` of the mono- and
        bi-static systems (what :func:`harness.localize.pipeline.localize` batches on)."""
        kr = self.visible_mono.sum(axis=1)
        kc = self.visible_bi.sum(axis=1)
        keys = sorted(set(zip(kr.tolist(), kc.tolist())))
        return {k: np.flatnonzero((kr == k[0]) & (kc == k[1])) for k in keys}

    def select(self, index: np.ndarray) -> FrameBatch:
        """Frames `index` (int or bool array along F), K trimmed to their maximum."""
        idx = np.arange(self.num_frames)[index]
        k = int(self.scene_mask[idx].sum(1).max()) if idx.size else 0
        out = {}
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, np.ndarray):
                v = v[idx]
                if v.ndim >= 2 and f.name.startswith(_PER_TARGET):
                    v = v[:, :k]
                elif f.name in _EXTRA_PER_TARGET:
                    v = v[:, :, :k]
            out[f.name] = v
        return FrameBatch(**out)

    @property
    def all_visible_bi(self) -> np.ndarray:
        """(F, 1 + X, K): the first cooperator's bi-static view, then the extra ones'."""
        return np.concatenate([self.visible_bi[:, None], self.extra_visible], axis=1)

    @property
    def all_amp_bi(self) -> np.ndarray:
        """(F, 1 + X, K) amplitudes of every bi-static system."""
        return np.concatenate([self.amp_bi[:, None], self.extra_amp], axis=1)

    @property
    def all_coop_xy_m(self) -> np.ndarray:
        """(F, 1 + X, 2) transmitters of every cooperator (NaN where absent)."""
        return np.concatenate([self.coop_xy_m[:, None], self.extra_coop_xy_m], axis=1)

    @property
    def all_reported_coop_xy_m(self) -> np.ndarray:
        """(F, 1 + X, 2) cooperators as the localizer is told them, each with its own pose
        error (:mod:`harness.scene.pose`); NaN where absent."""
        return np.concatenate([self.reported_coop_xy_m[:, None], self.extra_reported_coop_xy_m], axis=1)

    @property
    def all_clock_offset_s(self) -> np.ndarray:
        """(F, 1 + X) clock offset of every bi-static system, seconds (0 where absent)."""
        return np.concatenate([self.clock_offset_s[:, None], self.extra_clock_offset_s], axis=1)

    @property
    def all_delay_bi_s(self) -> np.ndarray:
        """(F, 1 + X, K) bi-static delays of every system."""
        return np.concatenate([self.delay_bi_s[:, None], self.extra_delay_s], axis=1)


_PER_TARGET = ("target_", "scene_", "range_", "doa_", "delay_", "occluded_", "visible_", "amp_", "snr_")
#: Per-target fields of the extra cooperators: targets on axis 2.
_EXTRA_PER_TARGET = ("extra_delay_s", "extra_visible", "extra_amp")


def choose_egos(vehicle_ids: np.ndarray, *, max_egos: int | None,
                rng: np.random.Generator) -> np.ndarray:
    """The egos of one frame time: every vehicle, or a uniform sample of `max_egos`.

    Parameters
    ----------
    vehicle_ids : (V,) str ndarray
        Vehicles in the network, sorted (:meth:`SumoSession.vehicle_ids`).
    max_egos : int or None
        ``pairing.max_egos``; None keeps every vehicle.
    rng : numpy.random.Generator
        Draws the sample (only when V > max_egos).

    Returns
    -------
    (E,) str ndarray
        Sorted ego ids, E = min(V, max_egos).
    """
    ids = np.asarray(vehicle_ids, dtype=str)
    if max_egos is None or ids.size <= max_egos:
        return ids
    if max_egos < 1:
        raise ValueError(f"max_egos must be >= 1 or None, got {max_egos!r}")
    return ids[np.sort(rng.choice(ids.size, size=max_egos, replace=False))]


def required_context_range_m(radar: RadarConfig, pairing: PairingConfig) -> float:
    """Context subscription radius covering every target and cooperator, metres.

    Targets and echoing vehicles (out to ``max_echo_range_m``) are gated on their reference
    point, up to a vehicle length behind the front bumper SUMO measures neighbours by;
    cooperators on their front bumper. The occluders of a leg lie within the same radius.
    """
    return float(max(pairing.comm_range_m, max(radar.max_range_m, radar.max_echo_range_m) + _MAX_VEHICLE_LENGTH_M))


def _segment_argmin(score: np.ndarray, group: np.ndarray, n_groups: int) -> np.ndarray:
    """Per group, the index of the smallest finite score (first on ties), else -1."""
    best = np.full(n_groups, -1, dtype=np.intp)
    ok = np.flatnonzero(np.isfinite(score))
    if ok.size:
        order = ok[np.lexsort((ok, score[ok], group[ok]))]
        g = group[order]
        first = np.ones(order.size, dtype=bool)
        first[1:] = g[1:] != g[:-1]
        best[g[first]] = order[first]
    return best


def _occlusion(snap: Snapshot, ego, pair_f, pair_v, tp, coops_v, ref_xy):
    """Blocked ego legs (T,) and cooperator legs (S, T) of the target pairs ``tp``.

    ``coops_v`` (S, F): each cooperator's vehicle index per frame, -1 where absent.
    """
    occ_ptr, occ_index = frame_occluders(snap.nbr_ptr, snap.nbr_index, ego)
    center = target_reference_xy(snap.xy_m, snap.heading_rad, snap.length_m, point="center")
    boxes = dict(center_xy=center, heading_rad=snap.heading_rad, length_m=snap.length_m, width_m=snap.width_m,
                 group_ptr=occ_ptr, group_index=occ_index)
    tf, tv = pair_f[tp], pair_v[tp]
    mono = leg_blocked(snap.xy_m[ego[tf]], ref_xy[tv], tf, exclude=np.stack([ego[tf], tv], 1), **boxes)
    coop = np.zeros((len(coops_v), tp.size), dtype=bool)
    for s, coop_v in enumerate(coops_v):  # a handful of cooperators; each call is vectorized
        with_coop = np.flatnonzero(coop_v[tf] >= 0)
        cf = tf[with_coop]
        cv = coop_v[cf]
        coop[s, with_coop] = leg_blocked(snap.xy_m[cv], ref_xy[tv[with_coop]], cf,
                                         exclude=np.stack([cv, tv[with_coop]], 1), **boxes)
    return mono, coop


def make_frames(snapshot: Snapshot, *, radar: RadarConfig, link: LinkBudgetConfig,
                pairing: PairingConfig, rng: np.random.Generator,
                scene: SceneConfig = SceneConfig(), rcs_rng: np.random.Generator | None = None,
                policies: Registry = PAIRING_POLICIES) -> FrameBatch:
    """Frames of one snapshot: egos, cooperators, targets, amplitudes.

    Parameters
    ----------
    snapshot : Snapshot
        Vehicle state and neighbour lists (from :class:`harness.sim.sumo.SumoSession` or
        :meth:`Snapshot.all_pairs`). Neighbour lists must cover ``max_range_m`` (plus a
        vehicle length) and ``comm_range_m``.
    radar, link, pairing : config sections
        See :mod:`harness.config`.
    rng : numpy.random.Generator
        Draws the phases.
    scene : SceneConfig
        Occlusion on or off.
    rcs_rng : numpy.random.Generator, optional
        Draws the RCS fluctuation (required unless ``link.rcs_model`` is ``constant``).
    policies : Registry
        Where ``pairing.policy`` is looked up.

    Returns
    -------
    FrameBatch
        One frame per ego of the snapshot (its ``ego_index``; choose them with
        :func:`choose_egos`), in ascending id order (see the module docstring for the
        semantics).
    """
    if not isinstance(rng, np.random.Generator):
        raise TypeError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")
    policy = policies.get(pairing.policy)
    snap = snapshot

    ego = np.asarray(snap.ego_index, dtype=np.intp)
    sel = np.arange(ego.size)
    n_f = ego.size

    # Flatten the selected egos' neighbour lists into P pairs (frame index, vehicle index).
    starts, stops = snap.nbr_ptr[sel], snap.nbr_ptr[sel + 1]
    counts = stops - starts
    pair_f = np.repeat(np.arange(n_f), counts)
    offs = np.arange(pair_f.size) - np.repeat(np.cumsum(counts) - counts, counts)
    pair_v = snap.nbr_index[np.repeat(starts, counts) + offs].astype(np.intp)

    radar_xy = snap.xy_m[ego]                     # (F, 2)
    broadside = snap.heading_rad[ego]             # (F,)

    # Pairing on the neighbours' transmitter positions (front bumpers).
    # geometry.world_to_radar maps (..., K, 2) points per radar: pairs are K = 1 groups.
    tx_rel = world_to_radar(snap.xy_m[pair_v, None], radar_xy[pair_f], broadside[pair_f])[:, 0]
    cand = PairCandidates(
        rel_xy_m=tx_rel,
        distance_m=np.hypot(tx_rel[:, 0], tx_rel[:, 1]),
        rel_heading_rad=np.angle(np.exp(1j * (snap.heading_rad[pair_v] - broadside[pair_f]))),
    )
    score = np.asarray(policy(cand, comm_range_m=pairing.comm_range_m), dtype=float)
    if score.shape != pair_f.shape:
        raise ValueError(f"pairing policy {pairing.policy!r} returned shape {score.shape}, "
                         f"expected {pair_f.shape}")
    coop_pair = _segment_argmin(score, pair_f, n_f)
    has_coop = coop_pair >= 0
    coop_v = np.where(has_coop, pair_v[np.maximum(coop_pair, 0)] if pair_v.size else -1, -1)
    coop_xy = np.full((n_f, 2), np.nan)
    coop_xy[has_coop] = snap.xy_m[coop_v[has_coop]]
    # Further cooperators: the policy's next best, one at a time (each pass excludes the
    # pairs already chosen).
    n_x = pairing.cooperators - 1
    extra_v = np.full((n_x, n_f), -1, dtype=np.intp)
    if n_x:
        sc = score.copy()
        chosen = coop_pair
        for x in range(n_x):
            sc[chosen[chosen >= 0]] = np.inf
            chosen = _segment_argmin(sc, pair_f, n_f)
            extra_v[x] = np.where(chosen >= 0, pair_v[np.maximum(chosen, 0)] if pair_v.size else -1, -1)
    extra_xy = np.full((n_x, n_f, 2), np.nan)
    for x in range(n_x):
        extra_xy[x, extra_v[x] >= 0] = snap.xy_m[extra_v[x][extra_v[x] >= 0]]
    # Only the first cooperator is left out of the targets (its echo is cancelled, as before);
    # a further cooperator stays a target of the other systems, so one and several
    # cooperators are compared on the same targets. In its own bi-static system its echo
    # arrives with the direct path, which is removed: it is not visible there.
    is_coop = pair_v == coop_v[pair_f]

    # Targets: reference points inside range and field of view, not the cooperator.
    ref_xy = target_reference_xy(snap.xy_m, snap.heading_rad, snap.length_m,
                                 point=radar.target_point)
    t_rel = world_to_radar(ref_xy[pair_v, None], radar_xy[pair_f], broadside[pair_f])[:, 0]
    r1 = np.hypot(t_rel[:, 0], t_rel[:, 1])
    theta = np.arctan2(t_rel[:, 1], t_rel[:, 0])
    half_fov = np.radians(radar.fov_deg) / 2
    # Scene: every vehicle that sends an echo (out to max_echo_range_m); the targets, the
    # truth, are those within max_range_m. Sorted by range, the targets come first.
    in_scene = ((r1 >= radar.min_range_m) & (r1 <= radar.max_echo_range_m)
                & (np.abs(theta) <= half_fov + 1e-12) & ~is_coop)
    tp = np.flatnonzero(in_scene)
    tp = tp[np.lexsort((r1[tp], pair_f[tp]))]     # per frame, by increasing range
    tf = pair_f[tp]
    n_scene = np.bincount(tf, minlength=n_f).astype(np.intp)
    k_f = np.bincount(tf[r1[tp] <= radar.max_range_m], minlength=n_f).astype(np.intp)
    k_max = int(n_scene.max()) if n_f else 0
    slot = np.arange(tp.size) - np.repeat(np.cumsum(n_scene) - n_scene, n_scene)

    def padded(values: np.ndarray, fill, dtype=None) -> np.ndarray:
        out = np.full((n_f, k_max) + values.shape[1:], fill, dtype=dtype or values.dtype)
        out[tf, slot] = values
        return out

    scene_mask = padded(np.ones(tp.size, bool), False)
    mask = padded(r1[tp] <= radar.max_range_m, False)
    tv = pair_v[tp]
    t_id = padded(snap.ids[tv].astype(str), "", dtype=snap.ids.dtype if snap.ids.size else "<U1")
    t_xy = padded(ref_xy[tv], np.nan, float)
    t_rxy = padded(t_rel[tp], np.nan, float)
    rng1 = padded(r1[tp], np.nan, float)
    doa = padded(theta[tp], np.nan, float)

    occ_mono = np.zeros((n_f, k_max), dtype=bool)
    occ_bi = np.zeros((n_f, k_max), dtype=bool)
    occ_extra = np.zeros((n_x, n_f, k_max), dtype=bool)
    if scene.occlusion and tp.size:
        occ_m, occ_c = _occlusion(snap, ego, pair_f, pair_v, tp, np.concatenate([coop_v[None], extra_v]), ref_xy)
        occ_mono[tf, slot] = occ_m
        occ_bi[tf, slot] = occ_m | occ_c[0]
        for x in range(n_x):
            occ_extra[x, tf, slot] = occ_m | occ_c[x + 1]

    baseline = np.hypot(*(coop_xy - radar_xy).T) if n_f else np.zeros(0)
    rng2 = np.hypot(t_xy[..., 0] - coop_xy[:, None, 0], t_xy[..., 1] - coop_xy[:, None, 1])
    c = SPEED_OF_LIGHT_M_S
    delay_mono = 2 * rng1 / c
    delay_bi = (rng1 + rng2 - baseline[:, None]) / c
    max_delay = radar.code_length / radar.bandwidth_hz
    # Echoes: every scene vehicle with clear legs, folded into the delay window by the signal.
    echo_mono = scene_mask & ~occ_mono
    echo_bi = scene_mask & has_coop[:, None] & ~occ_bi
    # In view (truth of a system): a target whose delay lies in the window the localizer
    # reads its estimates in (harness.scene.folding).
    start_mono = window_start_mono_s(radar.min_range_m, radar.bandwidth_hz)
    b_rel = world_to_radar(np.where(has_coop[:, None], coop_xy, radar_xy)[:, None], radar_xy, broadside)[:, 0]
    start_bi = window_start_bi_s(np.nan_to_num(doa), b_rel, min_range_m=radar.min_range_m,
                                 bandwidth_hz=radar.bandwidth_hz)
    vis_mono = mask & echo_mono & in_window(delay_mono, start_mono, max_delay)
    vis_bi = mask & echo_bi & in_window(delay_bi, start_bi, max_delay)

    # Radar equation, referenced to the stated target/range/SNR.
    lb = link
    if lb.target_rcs_m2 is None:
        vclass = snap.vclass if snap.vclass is not None else np.full(snap.ids.shape, "")
        rcs_m2 = padded(class_rcs_m2(vclass)[tv], np.nan, float)
    else:
        rcs_m2 = np.full((n_f, k_max), float(lb.target_rcs_m2))
    # Power factor per (system, frame, target): mono and bi see different aspects.
    fluct = rcs_factor(lb.rcs_model, (2, n_f, k_max), rng=rcs_rng)
    rcs_gain = np.sqrt(np.nan_to_num(rcs_m2, nan=0.0) / lb.reference_rcs_m2 * fluct)
    a_ref_mono = np.sqrt(lb.noise_var * 10 ** (lb.snr_mono_db / 10))
    a_ref_bi = np.sqrt(lb.noise_var * 10 ** (lb.snr_bi_db / 10))
    r_min = max(radar.min_range_m, 1e-3)
    r1c = np.maximum(np.nan_to_num(rng1, nan=1.0), r_min)
    r2c = np.maximum(np.nan_to_num(rng2, nan=1.0), r_min)
    phase = rng.uniform(0.0, 2 * np.pi, size=(2, n_f, k_max))
    amp_mono = np.where(echo_mono, a_ref_mono * rcs_gain[0] * (lb.reference_range_m / r1c) ** 2
                        * np.exp(1j * phase[0]), 0)
    amp_bi = np.where(echo_bi, a_ref_bi * rcs_gain[1] * lb.reference_range_m ** 2 / (r1c * r2c)
                      * np.exp(1j * phase[1]), 0)

    # Extra cooperators' systems, drawn after the first two so one cooperator gives the same
    # streams as before they existed.
    rng2_x = np.hypot(t_xy[None, ..., 0] - extra_xy[:, :, None, 0], t_xy[None, ..., 1] - extra_xy[:, :, None, 1])
    base_x = np.hypot(extra_xy[..., 0] - radar_xy[None, :, 0], extra_xy[..., 1] - radar_xy[None, :, 1])
    delay_x = (rng1[None] + rng2_x - base_x[..., None]) / c
    with np.errstate(invalid="ignore"):
        own = t_id[None] == np.where(extra_v >= 0, ids_x := snap.ids[np.maximum(extra_v, 0)] if snap.ids.size else "",
                                     "")[..., None]
        echo_x = scene_mask[None] & (extra_v >= 0)[..., None] & ~occ_extra & ~own
        vis_x = mask[None] & echo_x
        for x in range(n_x):
            b_x = world_to_radar(np.where((extra_v[x] >= 0)[:, None], extra_xy[x], radar_xy)[:, None], radar_xy,
                                 broadside)[:, 0]
            start_x = window_start_bi_s(np.nan_to_num(doa), b_x, min_range_m=radar.min_range_m,
                                        bandwidth_hz=radar.bandwidth_hz)
            vis_x[x] &= in_window(delay_x[x], start_x, max_delay)
    amp_x = np.zeros((n_x, n_f, k_max), dtype=complex)
    if n_x:
        fluct_x = rcs_factor(lb.rcs_model, (n_x, n_f, k_max), rng=rcs_rng)
        gain_x = np.sqrt(np.nan_to_num(rcs_m2, nan=0.0)[None] / lb.reference_rcs_m2 * fluct_x)
        phase_x = rng.uniform(0.0, 2 * np.pi, size=(n_x, n_f, k_max))
        r2x = np.maximum(np.nan_to_num(rng2_x, nan=1.0), r_min)
        amp_x = np.where(echo_x, a_ref_bi * gain_x * lb.reference_range_m ** 2 / (r1c[None] * r2x)
                         * np.exp(1j * phase_x), 0)

    def snr_db(a: np.ndarray, vis: np.ndarray) -> np.ndarray:
        out = np.full(a.shape, np.nan)
        out[vis] = 10 * np.log10(np.abs(a[vis]) ** 2 / lb.noise_var)
        return out

    status = np.array(STATUS_VALUES, dtype=str)[(~has_coop).astype(int) + 2 * (k_f == 0)]
    ids = snap.ids
    return FrameBatch(
        time_s=np.full(n_f, snap.time_s),
        ego_id=ids[ego].astype(str),
        coop_id=np.where(has_coop, ids[np.maximum(coop_v, 0)] if ids.size else "", "").astype(str),
        ego_xy_m=radar_xy.astype(float),
        ego_heading_rad=broadside.astype(float),
        coop_xy_m=coop_xy,
        baseline_m=baseline,
        reported_ego_xy_m=radar_xy.astype(float).copy(),
        reported_ego_heading_rad=broadside.astype(float).copy(),
        reported_coop_xy_m=coop_xy.copy(),
        clock_offset_s=np.zeros(n_f),
        status=status,
        num_targets=k_f,
        scene_mask=scene_mask,
        target_mask=mask,
        target_id=t_id,
        target_xy_m=t_xy,
        target_radar_xy_m=t_rxy,
        range_mono_m=rng1,
        range_bi_m=np.where(scene_mask, rng2, np.nan),
        doa_rad=doa,
        delay_mono_s=delay_mono,
        delay_bi_s=np.where(scene_mask, delay_bi, np.nan),
        occluded_mono=occ_mono,
        occluded_bi=occ_bi,
        visible_mono=vis_mono,
        visible_bi=vis_bi,
        amp_mono=amp_mono.astype(complex),
        amp_bi=amp_bi.astype(complex),
        snr_mono_db=snr_db(amp_mono, echo_mono),
        snr_bi_db=snr_db(amp_bi, echo_bi),
        num_coops=has_coop.astype(np.intp) + (extra_v >= 0).sum(0),
        extra_coop_id=np.where(extra_v >= 0, ids[np.maximum(extra_v, 0)] if ids.size else "", "").T.astype(str),
        extra_coop_xy_m=extra_xy.transpose(1, 0, 2),
        extra_delay_s=np.where(scene_mask[None], delay_x, np.nan).transpose(1, 0, 2),
        extra_visible=vis_x.transpose(1, 0, 2),
        extra_amp=amp_x.transpose(1, 0, 2),
        extra_reported_coop_xy_m=extra_xy.transpose(1, 0, 2).copy(),
        extra_clock_offset_s=np.zeros((n_f, n_x)),
        noise_var=float(lb.noise_var),
        max_delay_s=float(max_delay),
    )


def concatenate_frames(batches: Sequence[FrameBatch]) -> FrameBatch:
    """Join batches along F, padding targets to the largest K. All must share noise_var
    and max_delay_s."""
    if not batches:
        raise ValueError("need at least one FrameBatch, got 0")
    k = max(b.max_targets for b in batches)
    scal = {(b.noise_var, b.max_delay_s) for b in batches}
    if len(scal) != 1:
        raise ValueError(f"batches differ in (noise_var, max_delay_s): {sorted(scal)}")
    pad_fill = {"target_mask": False, "scene_mask": False, "visible_mono": False, "visible_bi": False,
                "occluded_mono": False, "occluded_bi": False,
                "target_id": "", "amp_mono": 0, "amp_bi": 0, "extra_visible": False, "extra_amp": 0}
    out = {}
    for f in fields(FrameBatch):
        first = getattr(batches[0], f.name)
        if not isinstance(first, np.ndarray):
            out[f.name] = first
            continue
        parts = []
        for b in batches:
            v = getattr(b, f.name)
            if f.name.startswith(_PER_TARGET) and v.shape[1] < k:
                width = [(0, 0), (0, k - v.shape[1])] + [(0, 0)] * (v.ndim - 2)
                fill = pad_fill.get(f.name, np.nan)
                v = np.pad(v, width, constant_values=fill)
            elif f.name in _EXTRA_PER_TARGET and v.shape[2] < k:
                v = np.pad(v, [(0, 0), (0, 0), (0, k - v.shape[2])], constant_values=pad_fill.get(f.name, np.nan))
            parts.append(v)
        out[f.name] = np.concatenate(parts, axis=0)
    return FrameBatch(**out)

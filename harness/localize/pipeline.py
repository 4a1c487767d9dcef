"""The two-step cooperative localizer: estimate per system -> locate -> associate -> fuse.

:func:`localize` runs on a batch of F frames that share the target counts (Kr mono-static,
Kc bi-static); :func:`combine` is its second step, for callers that reuse one set of
per-system estimates with several association or fusion rules.
"""

from __future__ import annotations

from concurrent.futures import Executor
from dataclasses import dataclass, field, replace
from functools import partial

import numpy as np

from harness.localize.associate import ASSOCIATIONS, COST_ASSOCIATIONS, associate
from harness.localize.detect import DEFAULT_PFA
from harness.localize.estimate import (DEFAULT_MAX_TARGETS, DETECTIONS, ESTIMATORS, Estimates, _Model,
                                       default_grid, estimate)
from harness.localize.parallel import map_blocks, resolve_threads
from harness.localize.fuse import FUSIONS, GATE_CHI2, FusionInputs, fuse, pair_chi2, parameter_covariances
from harness.localize.geometry import bistatic_location, mono_location
from harness.radar.waveform import code_spectrum
from harness.scene.pose import PoseUncertainty, bistatic_delay_var_s2

#: Cooperative estimates: the joint position-domain fit, or per-system estimates associated and fused.
COOPERATIVE_METHODS: tuple[str, ...] = ("direct", "two_step")

__all__ = ["COOPERATIVE_METHODS", "LocalizerOptions", "Localization", "localize", "combine", "PAPER_OPTIONS"]


#: How a detection's range fold is chosen where the delays leave it open (LocalizerOptions.fold_prior).
FOLD_PRIORS = ("radar_equation", "none")
#: What becomes of a joint detection that is another's displaced bi-static echo (LocalizerOptions.duplicates).
DUPLICATES = ("drop", "keep")


@dataclass(frozen=True)
class LocalizerOptions:
    """Choices of the localizer, each selectable by name.

    Attributes
    ----------
    estimator : {"fft", "nomp"}
        Delay/DOA estimator (see :mod:`harness.localize.estimate`).
    grid : (int, int) or None
        FFT grid (M_tau, M_theta); None takes the estimator's default.
    association : {"exhaustive", "greedy", "hungarian"}
    fusion : str
        A name in :data:`harness.localize.fuse.FUSIONS`.
    detection : {"known", "cfar"}
        ``known``: each system extracts its given count; ``cfar``: each detects its own
        (:mod:`harness.localize.detect`), at most ``max_targets``, false-alarm probability
        ``pfa`` per frame and system.
    pfa : float
    max_targets : int
    cooperative : {"direct", "two_step"}
        The cooperative estimate: ``direct``, one fit of target locations to both systems'
        data (:mod:`harness.localize.direct`), or ``two_step``, the per-system estimates
        associated and fused (``association``, ``fusion``).
    fold_prior : {"radar_equation", "none"}
        ``cfar`` in a scene with echoes beyond the window (``harness run``): a detection
        whose fold the delays do not tell goes to the fold the echo's power makes likelier
        (:mod:`harness.localize.ghosts`); ``none`` keeps the nearest.
    duplicates : {"drop", "keep"}
        ``cfar``, ``direct`` in ``harness run``: a joint detection that is another's bi-static
        echo, displaced along its bearing by the reported pose's error, is dropped
        (:func:`harness.localize.ghosts.joint_duplicates`), and so is one within a quarter
        of a resolution cell of a stronger one (:func:`~harness.localize.ghosts.joint_coincident`:
        a second atom on one echo); ``keep`` reports them.
    """

    estimator: str = "nomp"
    grid: tuple[int, int] | None = None
    association: str = "hungarian"
    fusion: str = "covariance"
    cooperative: str = "direct"
    detection: str = "known"
    pfa: float = DEFAULT_PFA
    max_targets: int = DEFAULT_MAX_TARGETS
    fold_prior: str = "radar_equation"
    duplicates: str = "drop"
    workers: int | None = field(default=None, compare=False)

    def __post_init__(self) -> None:
        for name, value, known in (
            ("estimator", self.estimator, ESTIMATORS),
            ("association", self.association, tuple(ASSOCIATIONS)),
            ("fusion", self.fusion, tuple(FUSIONS)),
            ("cooperative", self.cooperative, COOPERATIVE_METHODS),
            ("detection", self.detection, DETECTIONS),
            ("fold_prior", self.fold_prior, FOLD_PRIORS),
            ("duplicates", self.duplicates, DUPLICATES),
        ):
            if value not in known:
                raise ValueError(f"unknown {name} {value!r}; known: {', '.join(known)}")

    def grid_for(self, num_bins: int, num_antennas: int) -> tuple[int, int]:
        """The grid the estimator searches for L bins and N antennas: ``grid``, else its default
        scaled to the data (:func:`harness.localize.estimate.default_grid`)."""
        return default_grid(self.estimator, num_bins, num_antennas) if self.grid is None else tuple(self.grid)


#: The paper's method: on-grid FFT at 256 x 256, exhaustive association, eq. (29) fusion.
PAPER_OPTIONS = LocalizerOptions(estimator="fft", grid=(256, 256), association="exhaustive", fusion="amplitude",
                                 cooperative="two_step", detection="known")


@dataclass(frozen=True)
class Localization:
    """Result of :func:`localize` for F frames.

    Attributes
    ----------
    mono, bi : Estimates
        Per-system estimates, shapes (F, Kr) and (F, Kc), strongest first.
    mono_xy : ndarray, shape (F, Kr, 2)
    bi_xy : ndarray, shape (F, Kc, 2)
    match : ndarray of int, shape (F, Kr)
        Bi-static index paired with each mono-static estimate, -1 if none.
    coop_xy : ndarray, shape (F, max(Kr, Kc), 2)
        Cooperative estimates: the fused pairs in mono order, then mono estimates left
        unpaired (Kr > Kc) or bi estimates left unpaired (Kc > Kr), which keep their
        single-system location.
    """

    mono: Estimates
    bi: Estimates
    mono_xy: np.ndarray
    bi_xy: np.ndarray
    match: np.ndarray
    coop_xy: np.ndarray

    @property
    def coop_count(self) -> np.ndarray:
        """Cooperative estimates per frame, (F,): max(mono, bi) count."""
        return np.maximum(self.mono.counts, self.bi.counts)


#: Frames per thread task of :func:`localize`: each task runs both estimators and the fusion,
#: so the threads share no Python-level step (numpy releases the GIL only inside its loops).
LOCALIZE_BLOCK = 256


def _concat_estimates(parts: list[Estimates]) -> Estimates:
    count = None if all(p.count is None for p in parts) else np.concatenate([p.counts for p in parts])
    return Estimates(*(np.concatenate([getattr(p, f) for p in parts]) for f in
                       ("delay_s", "doa_rad", "amplitude", "noise_var")), count=count)


def _concat_padded(arrays, fill):
    """Concatenate along frames arrays whose second axis (targets) differs, padding with ``fill``."""
    width = max(a.shape[1] for a in arrays)
    out = []
    for a in arrays:
        pad = np.full((a.shape[0], width - a.shape[1]) + a.shape[2:], fill, dtype=a.dtype)
        out.append(np.concatenate([a, pad], axis=1))
    return np.concatenate(out)


def _frames(x, sl: slice):
    """Rows ``sl`` of a per-frame array, or ``x`` itself if it is shared by all frames."""
    x = np.asarray(x)
    return x[sl] if x.ndim >= 2 and x.shape[0] > 1 else x


def _take(est: Estimates, idx: np.ndarray) -> Estimates:
    t = lambda x: np.take_along_axis(x, idx, axis=1)  # noqa: E731
    return Estimates(t(est.delay_s), t(est.doa_rad), t(est.amplitude), est.noise_var)


def localize(
    y_mono,
    y_bi,
    *,
    code_mono,
    code_bi,
    bandwidth_hz: float,
    radar_xy,
    coop_xy,
    broadside_rad=0.0,
    num_mono: int | None = None,
    num_bi: int | None = None,
    options: LocalizerOptions = LocalizerOptions(),
    executor: Executor | None = None,
) -> Localization:
    """Cooperative localization of F frames with Kr mono- and Kc bi-static targets each.

    Parameters
    ----------
    y_mono : array_like, complex, shape (F, N, L)
        Mono-static frequency-domain observations.
    y_bi : array_like, complex, shape (F, N, L_c)
        Bi-static frequency-domain observations.
    code_mono, code_bi : array_like, shape (L,) / (L_c,) or (F, L) / (F, L_c)
        Time-domain spreading codes.
    bandwidth_hz : float
        Chip rate of both systems.
    radar_xy, coop_xy : array_like, shape (F, 2) or (2,)
        Receive array and cooperating transmitter positions, metres.
    broadside_rad : array_like, shape (F,) or scalar
        Array broadside direction, radians counter-clockwise from +x.
    num_mono, num_bi : int, optional
        Kr and Kc (``options.detection == "known"``; ignored with ``"cfar"``).
    options : LocalizerOptions
    executor : concurrent.futures.Executor, optional
        Runs blocks of :data:`LOCALIZE_BLOCK` frames (both estimators and :func:`combine`
        each) instead of ``options.workers`` threads; :func:`harness.localize.parallel.process_pool`
        is the fast one. Results do not depend on it.

    Returns
    -------
    Localization
        With ``"cfar"``, arrays padded to the most detections of any frame (NaN locations,
        ``match`` -1); ``mono.count``, ``bi.count`` and :attr:`Localization.coop_count` say
        how many rows of each frame are estimates.
    """
    y_mono = np.asarray(y_mono)
    y_bi = np.asarray(y_bi)
    if y_mono.ndim != 3 or y_bi.ndim != 3 or y_mono.shape[:2] != y_bi.shape[:2]:
        raise ValueError(f"y_mono and y_bi must be (F, N, L) with equal F and N, got {y_mono.shape}, {y_bi.shape}")
    F, N = y_mono.shape[:2]
    blocks = range(0, F, LOCALIZE_BLOCK)
    threads = 1 if executor is not None else resolve_threads(options.workers, len(blocks))
    if executor is not None and len(blocks) > 0 or threads > 1:
        bcast = np.broadcast_to(np.asarray(broadside_rad, dtype=float), (F,))
        fixed = dict(bandwidth_hz=bandwidth_hz, num_mono=num_mono, num_bi=num_bi, options=replace(options, workers=1))
        items = []
        for i in blocks:
            sl = slice(i, i + LOCALIZE_BLOCK)
            items.append(dict(y_mono=y_mono[sl], y_bi=y_bi[sl], code_mono=_frames(code_mono, sl),
                              code_bi=_frames(code_bi, sl), radar_xy=_frames(radar_xy, sl),
                              coop_xy=_frames(coop_xy, sl), broadside_rad=bcast[sl]))
        parts = map_blocks(partial(_localize_block, fixed), items, executor=executor, threads=threads)
        return Localization(
            mono=_concat_estimates([p.mono for p in parts]), bi=_concat_estimates([p.bi for p in parts]),
            **{f: _concat_padded([getattr(p, f) for p in parts], -1 if f == "match" else np.nan)
               for f in ("mono_xy", "bi_xy", "match", "coop_xy")},
        )
    common = dict(bandwidth_hz=bandwidth_hz, method=options.estimator, grid=options.grid, workers=options.workers,
                  detection=options.detection, pfa=options.pfa, max_targets=options.max_targets)
    est_r = estimate(y_mono, code_mono, num_targets=num_mono, **common)
    est_c = estimate(y_bi, code_bi, num_targets=num_bi, **common)
    if options.detection == "cfar":
        return combine_detected(
            est_r, est_c, radar_xy=radar_xy, coop_xy=coop_xy, broadside_rad=broadside_rad, code_mono=code_mono,
            code_bi=code_bi, bandwidth_hz=bandwidth_hz, num_antennas=N, association=options.association,
            fusion=options.fusion, y_mono=y_mono, y_bi=y_bi,
        )
    return combine(
        est_r, est_c, radar_xy=radar_xy, coop_xy=coop_xy, broadside_rad=broadside_rad, code_mono=code_mono,
        code_bi=code_bi, bandwidth_hz=bandwidth_hz, num_antennas=N, association=options.association,
        fusion=options.fusion, y_mono=y_mono, y_bi=y_bi,
    )


def _localize_block(fixed: dict, arrays: dict) -> Localization:
    """:func:`localize` on one block, in this thread or process: a picklable task."""
    return localize(**arrays, **fixed)


def _slice(est: Estimates, idx: np.ndarray, k: int) -> Estimates:
    return Estimates(est.delay_s[idx, :k], est.doa_rad[idx, :k], est.amplitude[idx, :k], est.noise_var[idx])


def combine_detected(est_r: Estimates, est_c: Estimates, *, radar_xy, coop_xy, broadside_rad, code_mono, code_bi,
                     y_mono=None, y_bi=None, **kw) -> Localization:
    """:func:`combine` of estimates whose counts differ per frame (``Estimates.count``).

    Frames are combined in groups of equal (mono, bi) counts; the outputs are padded to the
    largest count (NaN locations, ``match`` -1), and the estimates keep their counts.
    ``y_mono``, ``y_bi``: the observations, optional, as in :func:`combine`.
    """
    F, kr_max = est_r.delay_s.shape
    kc_max = est_c.delay_s.shape[1]
    cr, cc = est_r.counts, est_c.counts
    kr_pad, kc_pad = int(cr.max(initial=0)), int(cc.max(initial=0))
    mono_xy = np.full((F, kr_pad, 2), np.nan)
    bi_xy = np.full((F, kc_pad, 2), np.nan)
    match = np.full((F, kr_pad), -1)
    coop = np.full((F, max(kr_pad, kc_pad), 2), np.nan)
    radar_xy = np.broadcast_to(np.asarray(radar_xy, dtype=float), (F, 2))
    coop_xy = np.broadcast_to(np.asarray(coop_xy, dtype=float), (F, 2))
    broadside = np.broadcast_to(np.asarray(broadside_rad, dtype=float), (F,))
    code_mono, code_bi = np.asarray(code_mono), np.asarray(code_bi)
    key = cr * (kc_max + 1) + cc
    for k in np.unique(key):
        idx = np.flatnonzero(key == k)
        kr, kc = int(cr[idx[0]]), int(cc[idx[0]])
        loc = combine(_slice(est_r, idx, kr), _slice(est_c, idx, kc), radar_xy=radar_xy[idx], coop_xy=coop_xy[idx],
                      broadside_rad=broadside[idx], code_mono=code_mono if code_mono.ndim == 1 else code_mono[idx],
                      code_bi=code_bi if code_bi.ndim == 1 else code_bi[idx],
                      y_mono=None if y_mono is None else np.asarray(y_mono)[idx],
                      y_bi=None if y_bi is None else np.asarray(y_bi)[idx], **kw)
        mono_xy[idx, :kr], bi_xy[idx, :kc], match[idx, :kr] = loc.mono_xy, loc.bi_xy, loc.match
        coop[idx, : loc.coop_xy.shape[1]] = loc.coop_xy
    return Localization(mono=est_r, bi=est_c, mono_xy=mono_xy, bi_xy=bi_xy, match=match, coop_xy=coop)


def combine(
    est_r: Estimates,
    est_c: Estimates,
    *,
    radar_xy,
    coop_xy,
    broadside_rad,
    code_mono,
    code_bi,
    bandwidth_hz: float,
    num_antennas: int,
    association: str = "hungarian",
    fusion: str = "covariance",
    y_mono=None,
    y_bi=None,
    pose: PoseUncertainty | None = None,
) -> Localization:
    """Second step of the localizer: locate each system's estimates, associate and fuse them.

    Parameters are those of :func:`localize`, with the per-system estimates in place of the
    observations; ``radar_xy``, ``coop_xy`` (F, 2) and ``broadside_rad`` (F,) broadcast
    (the reported geometry). ``pose``: the uncertainty of that geometry and of the clock;
    each bi-static delay's variance gains what the ellipse's sensitivity to the cooperator's
    relative position and the clock makes of it
    (:func:`harness.scene.pose.bistatic_delay_var_s2`), so association and fusion weigh the
    bi-static system by what its pose allows. The mono-static estimates, in the ego's frame,
    carry no pose error of their own (the ego's is common to both systems).
    ``y_mono``, ``y_bi`` (F, N, L), optional: the observations the estimates came from. With
    both, a pair that fails the consistency gate of the ``covariance`` and ``wls`` fusions
    is decided by the data: it keeps the estimate whose location the other system's
    residual data confirm more strongly, or is fused where both systems' data hold the
    target at both locations; without them (or where the data cannot tell), it keeps the
    estimate with the smaller covariance trace (:mod:`harness.localize.fuse`).
    """
    F, kr = est_r.delay_s.shape
    kc = est_c.delay_s.shape[1]
    radar_xy = np.broadcast_to(np.asarray(radar_xy, dtype=float), (F, 2))
    coop_xy = np.broadcast_to(np.asarray(coop_xy, dtype=float), (F, 2))
    broadside = np.broadcast_to(np.asarray(broadside_rad, dtype=float), (F,))
    xy_r = mono_location(est_r.delay_s, est_r.doa_rad, radar_xy, broadside)
    xy_c = bistatic_location(est_c.delay_s, est_c.doa_rad, radar_xy, coop_xy, broadside)
    cov_r = cov_c = None
    code_mono, code_bi = np.asarray(code_mono), np.asarray(code_bi)
    if kr and kc and (fusion != "amplitude" or association in COST_ASSOCIATIONS):  # eq. (29) needs no covariances
        crb = dict(bandwidth_hz=bandwidth_hz, num_antennas=num_antennas)
        cov_r = parameter_covariances(est_r, code_mono, **crb)
        cov_c_all = parameter_covariances(est_c, code_bi, **crb)
        if pose is not None and not pose.is_zero:
            cov_c_all = cov_c_all.copy()
            cov_c_all[..., 0, 0] += bistatic_delay_var_s2(xy_c, radar_xy, coop_xy, pose)
        geo = dict(radar_xy=radar_xy, coop_xy=coop_xy, broadside_rad=broadside)
    cost = None
    if kr and kc and association in COST_ASSOCIATIONS:
        cost = np.minimum(pair_chi2(xy_r, xy_c, est_r, est_c, cov_r, cov_c_all, **geo), GATE_CHI2)
    match = associate(xy_r, xy_c, method=association, cost=cost)
    paired = match >= 0
    if kr and kc:
        idx = np.where(paired, match, 0)
        if cov_r is not None:
            cov_c = np.take_along_axis(cov_c_all, idx[..., None, None], axis=1)
        residuals = {}
        if y_mono is not None and y_bi is not None and fusion in ("covariance", "wls"):
            residuals = dict(residual_mono=_residual(y_mono, est_r, code_mono, bandwidth_hz),
                             residual_bi=_residual(y_bi, est_c, code_bi, bandwidth_hz))
        fused = fuse(
            FusionInputs(
                xy_mono=xy_r, xy_bi=np.take_along_axis(xy_c, idx[..., None], axis=1), mono=est_r,
                bi=_take(est_c, idx), radar_xy=radar_xy, coop_xy=coop_xy, broadside_rad=broadside,
                code_mono=code_mono, code_bi=code_bi, param_cov_mono=cov_r, param_cov_bi=cov_c,
                bandwidth_hz=bandwidth_hz, num_antennas=num_antennas, **residuals,
            ),
            method=fusion,
        )
        coop = np.where(paired[..., None], fused, xy_r)
    else:
        coop = xy_r
    if kc > kr:
        # Bi-static estimates nobody paired with keep their own location; with Kc > Kr the
        # assignment is complete, so exactly Kc - Kr are left in every frame.
        used = np.zeros((F, kc), dtype=bool)
        if kr:
            np.put_along_axis(used, np.where(paired, match, 0), paired, axis=1)
        rest = np.argsort(used, axis=1, kind="stable")[:, : kc - kr]
        coop = np.concatenate([coop, np.take_along_axis(xy_c, rest[..., None], axis=1)], axis=1)
    return Localization(mono=est_r, bi=est_c, mono_xy=xy_r, bi_xy=xy_c, match=match, coop_xy=coop)


def _residual(y, est: Estimates, code, bandwidth_hz: float) -> np.ndarray:
    """A system's observation minus the atoms of all its estimates, (F, N, L)."""
    y = np.asarray(y)
    F, N, L = y.shape
    if est.delay_s.shape[0] != F:
        raise ValueError(f"observations of {F} frames for estimates of {est.delay_s.shape[0]}, got {y.shape}")
    sp = code_spectrum(np.asarray(code))
    model = _Model(sp if sp.ndim == 2 else sp[None], N, L)
    a, b = model.phases(est.delay_s * (bandwidth_hz / L), np.sin(est.doa_rad))
    return model.residual(y.astype(complex), est.amplitude, a, b)

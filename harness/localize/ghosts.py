"""Which range fold an echo came from: the radar equation as a prior on the folds.

A PMCW system reads delays modulo its code period, so an echo from beyond the unambiguous
range ``R`` (the mono-static system's, or a bi-static path longer than a period) lands in
the window as a ghost at ``r mod R``. Where a cooperator sees the target from elsewhere the
delays tell the folds apart (:mod:`harness.localize.direct`); where they cannot (one system
alone, a cooperator near the radar's line of sight, a leg blocked) only the echo's power
can: a car folded in from 80 m to 30 m is about 17 dB weaker than a car at 30 m.

:func:`nearest_fold_likelier` weighs the folds of one detection by the power each system
measured against the power the radar equation predicts at each fold (:class:`EchoPrior`),
and keeps the nearest only where it is the maximum a posteriori fold:

- power: each system's fitted ``|a|^2 / sigma^2`` is exponential (Swerling 1, the most
  spread of the fluctuation models) with the mean of a reference target at the fold's
  legs, plus the fit's noise floor; with probability ``occlusion`` the system does not see
  the target at all (a blocked leg), and only the noise floor is left;
- position: every fold out to the farthest echo is as likely a priori. Traffic runs along
  roads, so the vehicles in a radar's view spread about evenly in range (not in area,
  which would favour far folds by ``r``), and the farther a vehicle the likelier a leg to
  it is blocked (measured in ``dense_city``: echo sources per metre of range fall from 1 at
  25 m to 0.6 at 75 m and 0.4 at 125 m). Measured on the same run's detections, the
  uniform prior made 8 % fewer wrong fold decisions than one proportional to ``r``.

The decision is the Bayes rule of the set metrics (:mod:`harness.metrics`), where a kept
ghost and a dropped target cost the same (a false estimate and a miss, ``c^2 / 2`` each).
It uses powers over the estimated noise, so scaling a frame does not change it.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harness.localize.geometry import SPEED_OF_LIGHT_M_S, bistatic_location, radar_to_world

__all__ = ["EchoPrior", "nearest_fold_likelier", "mono_ghosts", "bistatic_ghosts", "joint_ghosts",
           "joint_fold_back", "joint_duplicates", "joint_coincident", "DEFAULT_OCCLUSION"]

#: Prior probability that a system does not see a target the other systems see (a leg blocked).
DEFAULT_OCCLUSION = 0.2


@dataclass(frozen=True)
class EchoPrior:
    """The radar equation the localizer assumes: mean power of a reference target.

    Attributes
    ----------
    snr_mono, snr_bi : float
        Per-sample SNR (linear, ``|a|^2 / sigma^2``) of a target of the reference RCS at
        ``reference_range_m`` (bi-static: both legs), the link budget's
        ``snr_mono_db`` / ``snr_bi_db``.
    reference_range_m : float
    occlusion : float
        Probability in [0, 1) that a system misses a target the others see.
    """

    snr_mono: float
    snr_bi: float
    reference_range_m: float
    occlusion: float = DEFAULT_OCCLUSION

    def __post_init__(self):
        for name in ("snr_mono", "snr_bi", "reference_range_m"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be finite and positive, got {v!r}")
        if not 0 <= self.occlusion < 1:
            raise ValueError(f"occlusion must be in [0, 1), got {self.occlusion!r}")

    @classmethod
    def from_link_budget(cls, link, occlusion: float = DEFAULT_OCCLUSION) -> "EchoPrior":
        """From a :class:`harness.config.LinkBudgetConfig` (its dB SNRs and reference range)."""
        return cls(10 ** (link.snr_mono_db / 10), 10 ** (link.snr_bi_db / 10), float(link.reference_range_m),
                   occlusion)

    def mono_mean(self, r1_m) -> np.ndarray:
        """Mean ``|a|^2 / sigma^2`` of a mono-static echo from range ``r1_m``."""
        return self.snr_mono * (self.reference_range_m / np.asarray(r1_m, dtype=float)) ** 4

    def bi_mean(self, r1_m, r2_m) -> np.ndarray:
        """Mean ``|a|^2 / sigma^2`` of a bi-static echo with legs ``r1_m`` (receiver) and ``r2_m``."""
        return self.snr_bi * (self.reference_range_m ** 2 / (np.asarray(r1_m, float) * np.asarray(r2_m, float))) ** 2


def _log_exp(p, mean):
    return -np.log(mean) - p / mean


def nearest_fold_likelier(power, mean, *, noise_floor, occlusion: float = DEFAULT_OCCLUSION) -> np.ndarray:
    """Whether the first fold hypothesis of each detection is the maximum a posteriori one.

    Parameters
    ----------
    power : array_like, shape (..., S)
        Each system's fitted ``|a|^2 / sigma^2`` of the detection (S >= 1 systems).
    mean : array_like, shape (..., J, S)
        The radar equation's mean of the same under each of J fold hypotheses (the first the
        one to test, J >= 1); NaN where a hypothesis is impossible (beyond the echoes searched).
    noise_floor : float or array_like broadcasting to (..., S)
        ``|a|^2 / sigma^2`` that an amplitude fitted to noise alone has on average (``1 / (N L)``
        for an N-element array and L samples per element).
    occlusion : float
        Probability in [0, 1) that a system does not see the target.

    Returns
    -------
    ndarray of bool, shape (...)
        True where no other hypothesis has a higher posterior (ties keep the first).
    """
    power = np.asarray(power, dtype=float)
    mean = np.asarray(mean, dtype=float)
    if mean.ndim != power.ndim + 1 or mean.shape[:-2] != power.shape[:-1] or mean.shape[-1] != power.shape[-1]:
        raise ValueError(f"mean must have shape {power.shape[:-1] + ('J',) + power.shape[-1:]}, got {mean.shape}")
    if not 0 <= occlusion < 1:
        raise ValueError(f"occlusion must be in [0, 1), got {occlusion!r}")
    eps = np.broadcast_to(np.asarray(noise_floor, dtype=float), power.shape)[..., None, :]
    p = np.maximum(power, 0.0)[..., None, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        seen = np.log1p(-occlusion) + _log_exp(p, np.nan_to_num(mean, nan=1.0) + eps)
        ll = np.logaddexp(seen, np.log(occlusion) + _log_exp(p, eps)) if occlusion > 0 else seen
        ll = ll.sum(-1)
    ll = np.where(np.isnan(mean).any(-1), -np.inf, ll)
    return ll[..., 0] >= ll.max(-1)


def _folds(max_echo_range_m: float, unambiguous_range_m: float) -> int:
    """Hypotheses per detection: the window itself and every farther fold echoes can come from."""
    return 1 + max(0, int(np.ceil(max_echo_range_m / unambiguous_range_m)))


def mono_ghosts(delay_s, power, *, period_s: float, max_echo_range_m: float, prior: EchoPrior,
                noise_floor: float) -> np.ndarray:
    """Mono-static detections (F, K) more likely echoes from a farther fold, (F, K) bool.

    ``delay_s`` are read in the window (:mod:`harness.scene.folding`), ``power`` (F, K) the
    fitted ``|a|^2 / sigma^2``; folds are ``delay + j period_s`` out to ``max_echo_range_m``.
    NaN delays (no detection) are not ghosts.
    """
    r0 = 0.5 * SPEED_OF_LIGHT_M_S * np.asarray(delay_s, dtype=float)
    r_u = 0.5 * SPEED_OF_LIGHT_M_S * period_s
    r = r0[..., None] + r_u * np.arange(_folds(max_echo_range_m, r_u))
    r = np.where(r <= max_echo_range_m, r, np.nan)
    with np.errstate(divide="ignore", invalid="ignore"):
        mean = prior.mono_mean(r)
    keep = nearest_fold_likelier(np.asarray(power, float)[..., None], mean[..., None],
                                 noise_floor=noise_floor, occlusion=0.0)
    return np.isfinite(r0) & ~keep


def bistatic_ghosts(delay_s, doa_rad, power, *, radar_xy, coop_xy, broadside_rad, period_s: float,
                    max_echo_range_m: float, prior: EchoPrior, noise_floor: float) -> np.ndarray:
    """Bi-static detections (F, K) more likely echoes from a farther fold, (F, K) bool.

    As :func:`mono_ghosts`, the folds located on their ellipses along the DOA
    (:func:`harness.localize.geometry.bistatic_location`); ``radar_xy``, ``coop_xy`` (F, 2)
    and ``broadside_rad`` (F,) the reported geometry.
    """
    d0 = np.asarray(delay_s, dtype=float)
    th = np.asarray(doa_rad, dtype=float)
    radar_xy, coop_xy = np.asarray(radar_xy, float), np.asarray(coop_xy, float)
    J = _folds(max_echo_range_m, SPEED_OF_LIGHT_M_S * period_s / 2)
    d = d0[..., None] + period_s * np.arange(J)  # (F, K, J)
    F, K = d0.shape
    xy = bistatic_location(np.nan_to_num(d.reshape(F, K * J)), np.nan_to_num(np.repeat(th, J, axis=1)), radar_xy,
                           coop_xy, broadside_rad).reshape(F, K, J, 2)
    r1 = np.hypot(*np.moveaxis(xy - radar_xy[:, None, None], -1, 0))
    r2 = np.hypot(*np.moveaxis(xy - coop_xy[:, None, None], -1, 0))
    with np.errstate(divide="ignore", invalid="ignore"):
        mean = np.where((r1 <= max_echo_range_m) | (np.arange(J) == 0), prior.bi_mean(r1, r2), np.nan)
    keep = nearest_fold_likelier(np.asarray(power, float)[..., None], mean[..., None], noise_floor=noise_floor,
                                 occlusion=0.0)
    return np.isfinite(d0) & np.isfinite(th) & ~keep


def joint_ghosts(range_m, doa_rad, power, *, radar_xy, coop_xy, broadside_rad, unambiguous_range_m: float,
                 max_echo_range_m: float, prior: EchoPrior, noise_floor) -> np.ndarray:
    """Joint (mono plus S bi-static) detections more likely echoes from a farther fold, (F, K) bool.

    Parameters
    ----------
    range_m, doa_rad : (F, K)
        The detections' radar-target range and DOA (radar frame); NaN: no detection.
    power : (F, S + 1, K)
        Each system's fitted ``|a|^2 / sigma^2``, the mono-static system first.
    radar_xy : (F, 2); coop_xy : (F, S, 2); broadside_rad : (F,)
        The reported geometry.
    unambiguous_range_m : float
        The mono-static window's length in range; folds are ``range + j R``.
    noise_floor : float or (S + 1,)
    """
    r0 = np.asarray(range_m, dtype=float)
    th = np.asarray(doa_rad, dtype=float)
    J = _folds(max_echo_range_m, unambiguous_range_m)
    r = r0[..., None] + unambiguous_range_m * np.arange(J)  # (F, K, J)
    F, K = r0.shape
    local = np.stack([r * np.cos(th)[..., None], r * np.sin(th)[..., None]], -1)
    xy = radar_to_world(np.nan_to_num(local).reshape(F, K * J, 2), radar_xy, broadside_rad).reshape(F, K, J, 2)
    coop_xy = np.asarray(coop_xy, dtype=float)
    r2 = np.hypot(*np.moveaxis(xy[:, :, :, None] - coop_xy[:, None, None], -1, 0))  # (F, K, J, S)
    with np.errstate(divide="ignore", invalid="ignore"):
        mean = np.concatenate([prior.mono_mean(r)[..., None], prior.bi_mean(r[..., None], r2)], axis=-1)
    far = (r > max_echo_range_m) & (np.arange(J) > 0)
    mean = np.where(far[..., None], np.nan, mean)
    keep = nearest_fold_likelier(np.moveaxis(np.asarray(power, float), 1, 2), mean, noise_floor=noise_floor,
                                 occlusion=prior.occlusion)
    return np.isfinite(r0) & np.isfinite(th) & ~keep


def _path_excess(range_m, doa_rad, radar_xy, coop_xy, broadside_rad) -> np.ndarray:
    """Each cooperator's bi-static path excess (radar to target to cooperator, less the
    baseline) to the radar-frame locations (range_m, doa_rad) (F, K), metres, (F, K, S); NaN
    locations are taken at the radar."""
    local = np.stack([range_m * np.cos(doa_rad), range_m * np.sin(doa_rad)], -1)
    xy = radar_to_world(np.nan_to_num(local), radar_xy, broadside_rad)
    base = np.linalg.norm(coop_xy - radar_xy[:, None], axis=-1)[:, None]  # (F, 1, S)
    return (np.linalg.norm(xy - radar_xy[:, None], axis=-1)[..., None]
            + np.linalg.norm(xy[:, :, None] - coop_xy[:, None], axis=-1) - base)


def joint_fold_back(range_m, doa_rad, power, *, radar_xy, coop_xy, broadside_rad, unambiguous_range_m: float,
                    max_echo_range_m: float, prior: EchoPrior, noise_floor, path_std_m) -> np.ndarray:
    """Joint detections' ranges, each far-fold one moved to its alias in the first window where
    the bi-static delays cannot tell the two apart and the radar equation makes the alias the
    likelier fold, (F, K).

    The joint fit (:mod:`harness.localize.direct`) places a detection in a farther fold where
    that fold's bi-static delays explain the data better than the alias's. Where the two
    folds' bi-static paths differ, modulo the bi-static window (``2 R`` of path), by less than
    3 ``path_std_m`` for every cooperator, the reported geometry's error can flip that choice
    (with 1 m of GNSS error strong near echoes went to far folds and out of the asked-for
    region); there only the power tells the folds apart, and :func:`joint_ghosts`' rule, taken
    from the alias, decides. Elsewhere the fit's choice stands: the power rule's reference
    target is a car, and a truck in a far fold looks like a near car (``motorway``: moving
    every far-fold detection whose power fits the alias better raised coop's false estimates
    from 0.20 to 0.30 per frame).

    Parameters
    ----------
    range_m, doa_rad, power, radar_xy, coop_xy, broadside_rad, unambiguous_range_m, max_echo_range_m, prior, noise_floor
        As :func:`joint_ghosts`.
    path_std_m : array_like, shape (F, K, S) or broadcastable
        Standard deviation of each bi-static path that the reported geometry's errors allow
        (:func:`harness.scene.pose.bistatic_delay_var_s2` times c), metres; 0 where exact.
    """
    r = np.asarray(range_m, dtype=float)
    far = r > unambiguous_range_m  # NaN (no detection) compares False
    if not far.any():
        return r
    alias = np.where(far, np.mod(r, unambiguous_range_m), r)
    th = np.asarray(doa_rad, dtype=float)
    radar_xy, coop_xy = np.asarray(radar_xy, float), np.asarray(coop_xy, float)
    window = 2.0 * unambiguous_range_m
    gap = np.abs(np.mod(_path_excess(r, th, radar_xy, coop_xy, broadside_rad)
                        - _path_excess(alias, th, radar_xy, coop_xy, broadside_rad) + 0.5 * window, window)
                 - 0.5 * window)
    blind = np.all(gap < 3.0 * np.broadcast_to(np.asarray(path_std_m, float), gap.shape), axis=-1)
    ghost = joint_ghosts(alias, th, power, radar_xy=radar_xy, coop_xy=coop_xy, broadside_rad=broadside_rad,
                         unambiguous_range_m=unambiguous_range_m, max_echo_range_m=max_echo_range_m, prior=prior,
                         noise_floor=noise_floor)
    return np.where(far & blind & ~ghost, alias, r)


def joint_duplicates(range_m, doa_rad, power, *, radar_xy, coop_xy, broadside_rad, path_std_m,
                     num_antennas: int, path_cell_m: float) -> np.ndarray:
    """Joint detections that are another detection's bi-static echo, displaced by the reported
    geometry's error, (F, K) bool.

    With metres of GNSS error the cooperator's reported position puts a target's bi-static
    delay metres from where its mono-static delay and DOA put it, beyond what the frame's
    calibration absorbed. The joint fit then finds the target twice: where the radar sees it
    (mono-static power, little bi-static) and, along the same bearing, where the cooperator's
    delay says (bi-static power, little mono-static). In the ego's frame the second is a false
    estimate beside a hit (``rush_hour``, 180 s: coop's hits with another estimate within
    3 m were 48 at 0.1 m of GNSS error and 944 at 1 m, with 13,487 and 13,754 estimates).
    Detection j is such a copy of detection i where

    - their DOAs lie within half a main lobe (``|u_i - u_j| < 1 / N``),
    - i carries more mono-static power than any of its bi-static parts, and j more in some
      cooperator s than in its mono-static part and than i in s,
    - and the two locations' bi-static paths for that cooperator differ by less than 3 path
      sigma (``path_std_m`` at i), where 3 sigma exceeds a bi-static range cell
      (``path_cell_m``, c / B of path): the reported geometry cannot tell them apart, and it
      can displace an echo by more than the cell within which one fit absorbs it.

    The last condition leaves decimetre poses alone (3 sigma about 0.5 m at 0.1 m and 0.3 ns,
    against a 2 m cell at 150 MHz). Without it, `motorway`'s coop Pd fell 0.9765 -> 0.9718:
    within 1 / N in u, two vehicles' bi-static paths match to half a metre often enough.

    Parameters
    ----------
    range_m, doa_rad : (F, K)
        Radar-frame range and DOA; NaN: no detection.
    power : (F, S + 1, K)
        Each system's fitted ``|a|^2 / sigma^2``, the mono-static system first.
    radar_xy : (F, 2); coop_xy : (F, S, 2); broadside_rad : (F,)
        The reported geometry.
    path_std_m : (F, K, S)
        Standard deviation of each detection's bi-static path that the reported geometry's
        errors allow (:func:`harness.scene.pose.bistatic_delay_var_s2` times c).
    num_antennas : int
    path_cell_m : float
        A bi-static range cell in path, ``c / B``, metres.
    """
    r = np.asarray(range_m, dtype=float)
    th = np.asarray(doa_rad, dtype=float)
    p = np.asarray(power, dtype=float)
    F, K = r.shape
    if K < 2:
        return np.zeros((F, K), dtype=bool)
    valid = np.isfinite(r)
    path = _path_excess(r, th, np.asarray(radar_xy, float), np.asarray(coop_xy, float), broadside_rad)
    mono, bi = p[:, 0], np.moveaxis(p[:, 1:], 1, 2)  # (F, K), (F, K, S)
    u = np.sin(th)
    # pairs (i, j) as axes 1 and 2
    same_beam = np.abs(u[:, :, None] - u[:, None, :]) < 1.0 / num_antennas
    radar_i = np.all(mono[..., None] > bi, axis=-1)[:, :, None]  # (F, K, 1)
    spread = 3.0 * np.broadcast_to(np.asarray(path_std_m, float), path.shape)[:, :, None]  # (F, i, 1, S)
    close = (np.abs(path[:, :, None] - path[:, None, :]) < spread) & (spread > path_cell_m)
    echo_j = (bi[:, None, :] > mono[:, None, :, None]) & (bi[:, None, :] > bi[:, :, None])  # (F, i, j, S)
    copy = same_beam & radar_i & np.any(close & echo_j, axis=-1)
    copy &= valid[:, :, None] & valid[:, None, :] & ~np.eye(K, dtype=bool)
    return copy.any(axis=1)


#: Detections closer than this share of a mono-static resolution cell, in range (c / 2B) and in
#: sin(DOA) (2 / N) at once, are one echo (:func:`joint_coincident`).
COINCIDENT_CELLS = 0.25


def joint_coincident(range_m, doa_rad, power, *, num_antennas: int, range_cell_m: float,
                     cells: float = COINCIDENT_CELLS) -> np.ndarray:
    """Joint detections within a quarter of a resolution cell of a stronger one, (F, K) bool.

    Two atoms that close are not two vehicles: no pair of targets a radar resolves is a
    quarter of a cell apart in range and angle at once (at 50 m, 0.05 in sin(DOA) is 2.5 m
    across; cars in adjacent lanes are 3.2 m apart), and a vehicle behind another on one
    bearing is occluded. They are the fit's second atom on one strong echo that its model
    does not explain to the noise floor: with metres of GNSS error a strong car's bi-static
    delays disagree with its mono-static delay by more than the calibration absorbs, and the
    residual left at its location passes the tests again (`game/DRT`, two cooperators, 1 m of
    GNSS error: 29 % of coop's false estimates lay within 0.6 m of another coop estimate;
    `rush_hour` at the defaults: 17 %). The weaker (less power summed over the systems) is
    dropped, the stronger kept.

    Parameters
    ----------
    range_m, doa_rad : (F, K)
        Radar-frame range and DOA; NaN: no detection.
    power : (F, S + 1, K)
        Each system's fitted ``|a|^2 / sigma^2``.
    num_antennas : int
        N: a DOA cell is 2 / N in sin(DOA).
    range_cell_m : float
        A mono-static range cell, ``c / (2 B)``, metres.
    cells : float
        The share of a cell, in (0, 1).
    """
    if not 0 < cells < 1:
        raise ValueError(f"cells must be in (0, 1), got {cells}")
    r = np.asarray(range_m, dtype=float)
    u = np.sin(np.asarray(doa_rad, dtype=float))
    total = np.nansum(np.asarray(power, dtype=float), axis=1)  # (F, K)
    F, K = r.shape
    if K < 2:
        return np.zeros((F, K), dtype=bool)
    valid = np.isfinite(r) & np.isfinite(u)
    with np.errstate(invalid="ignore"):
        close = ((np.abs(r[:, :, None] - r[:, None, :]) < cells * range_cell_m)
                 & (np.abs(u[:, :, None] - u[:, None, :]) < cells * 2.0 / num_antennas))
    # i (axis 1) is stronger than j (axis 2); ties go to the earlier detection
    order = np.arange(K)
    stronger = (total[:, :, None] > total[:, None, :]) | (
        (total[:, :, None] == total[:, None, :]) & (order[:, None] < order[None, :]))
    return np.any(close & stronger & valid[:, :, None] & valid[:, None, :], axis=1)

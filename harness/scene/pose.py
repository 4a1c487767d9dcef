r"""Pose and clock errors: what the localizer believes about the geometry, and what that costs.

Model (``pose.*`` in the scenario, drawn per frame from the seeded ``pose`` stream,
independent per frame and per vehicle -- white, a per-frame estimator sees the same
statistics as with errors correlated over time):

- the ego's reported position ``e^ = e + de``, ``de ~ N(0, s_p^2 I)`` (``position_std_m``),
  and heading ``h^ = h + dh``, ``dh ~ N(0, s_h^2)`` (``heading_std_deg``);
- the cooperator's reported (V2V) position ``c^ = c + dc``, ``dc ~ N(0, s_p^2 I)``;
- the cooperator-ego clock offset ``dt ~ N(0, s_t^2)`` (``clock_std_ns``): the residual
  synchronisation error of the bi-static delay reference, a bias of the measured bi-static
  delay ``tau_c + dt`` (1 ns = 30 cm of path);
- each further cooperator (``pairing.cooperators > 1``) has its own reported position error
  and clock offset, independent of the others', with the same spreads, drawn from a stream
  of their own (``pose_extra``), so that the ego's and the first cooperator's draws are the
  same whatever the number of cooperators.

The signal is simulated with the true geometry (plus the clock offset); the localizer works
with the reported one.

What the errors do to each system, to first order (the API the localizers use)
-------------------------------------------------------------------------------
In the ego's believed frame (origin at ``e^``, x along ``h^``) the mono-static location is
exact: it depends on no pose. The bi-static ellipse has its foci at the radar and at the
believed cooperator, ``b^ = R(-h^)(c^ - e^)``, which is off the true relative position by
``R(-h)(dc - de) - dh J b`` (J: rotation by +90 deg). Along the measured look direction the
location moves exactly as it would for a delay error

    d tau_equiv = g^T db + dt,      g = d tau_c / d b = -(e_c + e_b) / c0,

with ``e_c`` the unit vector cooperator -> target and ``e_b`` radar -> cooperator, so the
pose errors enter the bi-static measurement as an added delay variance

    var_pose(tau_c) = g^T S_b g + s_t^2,      S_b = 2 s_p^2 I + s_h^2 |b|^2 n n^T

(``n`` the unit normal of the baseline): :func:`bistatic_delay_var_s2`. The DOA is measured
in the ego's frame and is unaffected. Adding ``var_pose`` to the bi-static (delay, DOA)
covariance is all a localizer that works in the ego's frame needs (the two-step fusion:
:func:`harness.localize.pipeline.combine` with ``pose=``; a joint position-domain estimator
weighs its bi-static delay residuals by ``1 / (var_crb + var_pose)``).

In the world frame every system's estimate is further moved by the ego's own pose error,
``de + dh J (x - e)``, the same for all systems (a combination with weights summing to one
passes it through unchanged, so it does not change the optimal weights):
:func:`ego_pose_covariance` gives its covariance ``s_p^2 I + s_h^2 rho^2 t t^T``.

Bound with pose uncertainty (hybrid / Bayesian CRB, per target)
---------------------------------------------------------------
With the pose a Gaussian nuisance with the prior above and the (tau, theta) of each system
as measurements with their CRB covariance ``C_s``, the hybrid information on the target's
location in the ego's frame is (Van Trees; the Schur complement of the nuisance, by the
Woodbury identity)

    J_rel = G_r^T C_r^-1 G_r + G_c^T (C_c + diag(var_pose, 0))^-1 G_c,

and the bound on the absolute (world) error adds the ego's pose covariance:
``B_abs = J_rel^-1 + ego_pose_covariance``. :func:`hybrid_location_crb` returns both. It is
a per-target bound: it does not let an estimator calibrate the common pose error from the
frame's other targets (a joint estimator could do better with many targets), and it treats
the heading error's share in the baseline and in the ego's frame as independent.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harness.radar.waveform import SPEED_OF_LIGHT_M_S as C0

__all__ = [
    "PoseUncertainty",
    "PoseErrors",
    "draw_pose_errors",
    "bistatic_delay_var_s2",
    "baseline_covariance",
    "ego_pose_covariance",
    "hybrid_location_crb",
    "calibrated_ego_pose",
    "with_pose_errors",
]


@dataclass(frozen=True)
class PoseUncertainty:
    """Standard deviations of the reported geometry, as the localizer knows them (SI units).

    Attributes
    ----------
    position_std_m : float
        Per axis, of the ego's and of each cooperator's reported position.
    heading_std_rad : float
        Of the ego's reported heading.
    clock_std_s : float
        Of the cooperator-ego clock offset (bi-static delay bias).
    """

    position_std_m: float = 0.0
    heading_std_rad: float = 0.0
    clock_std_s: float = 0.0

    def __post_init__(self) -> None:
        for name in ("position_std_m", "heading_std_rad", "clock_std_s"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v >= 0):
                raise ValueError(f"{name} must be finite and >= 0, got {v}")

    @property
    def is_zero(self) -> bool:
        return self.position_std_m == 0 and self.heading_std_rad == 0 and self.clock_std_s == 0

    @classmethod
    def from_config(cls, pose) -> PoseUncertainty:
        """From a :class:`harness.config.PoseConfig` (degrees and nanoseconds there)."""
        return cls(float(pose.position_std_m), float(np.radians(pose.heading_std_deg)),
                   float(pose.clock_std_ns) * 1e-9)


@dataclass(frozen=True)
class PoseErrors:
    """One draw of the errors for F frames.

    Attributes
    ----------
    ego_xy_m : (F, 2) ndarray
        Reported minus true radar position, metres.
    ego_heading_rad : (F,) ndarray
        Reported minus true heading, radians.
    coop_xy_m : (F, 2) ndarray
        Reported minus true cooperator position, metres.
    clock_s : (F,) ndarray
        Cooperator-ego clock offset: added to the measured bi-static delay, seconds.
    extra_coop_xy_m : (F, X, 2) ndarray
        Reported minus true position of each further cooperator, metres (X = 0: none).
    extra_clock_s : (F, X) ndarray
        Each further cooperator's clock offset, seconds.
    """

    ego_xy_m: np.ndarray
    ego_heading_rad: np.ndarray
    coop_xy_m: np.ndarray
    clock_s: np.ndarray
    extra_coop_xy_m: np.ndarray | None = None
    extra_clock_s: np.ndarray | None = None


def draw_pose_errors(num_frames: int, unc: PoseUncertainty, *, rng: np.random.Generator, num_extra: int = 0,
                     extra_rng: np.random.Generator | None = None) -> PoseErrors:
    """Independent Gaussian errors per frame and vehicle.

    Parameters
    ----------
    num_frames : int
        F.
    unc : PoseUncertainty
    rng : numpy.random.Generator
        The ego's and the first cooperator's errors: one (F, 6) draw.
    num_extra : int
        X, further cooperators per frame (``pairing.cooperators - 1``).
    extra_rng : numpy.random.Generator
        Their errors, one (F, X, 3) draw (position, clock); required when ``num_extra > 0``.
        A stream of its own: `rng`'s draws do not depend on X.

    Returns
    -------
    PoseErrors
    """
    if not isinstance(rng, np.random.Generator):
        raise TypeError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")
    if int(num_frames) != num_frames or num_frames < 0:
        raise ValueError(f"num_frames must be a non-negative integer, got {num_frames}")
    if int(num_extra) != num_extra or num_extra < 0:
        raise ValueError(f"num_extra must be a non-negative integer, got {num_extra}")
    f, x = int(num_frames), int(num_extra)
    z = rng.standard_normal((f, 6))
    if x and not isinstance(extra_rng, np.random.Generator):
        raise TypeError(f"extra_rng must be a numpy.random.Generator when num_extra > 0, got "
                        f"{type(extra_rng).__name__}")
    zx = extra_rng.standard_normal((f, x, 3)) if x else np.zeros((f, 0, 3))
    return PoseErrors(ego_xy_m=unc.position_std_m * z[:, 0:2], ego_heading_rad=unc.heading_std_rad * z[:, 2],
                      coop_xy_m=unc.position_std_m * z[:, 3:5], clock_s=unc.clock_std_s * z[:, 5],
                      extra_coop_xy_m=unc.position_std_m * zx[..., 0:2], extra_clock_s=unc.clock_std_s * zx[..., 2])


def _geometry(targets_xy, radar_xy, coop_xy=None):
    t = np.asarray(targets_xy, dtype=float)
    r = np.asarray(radar_xy, dtype=float)
    if t.ndim != 3 or t.shape[-1] != 2 or r.shape != (t.shape[0], 2):
        raise ValueError(f"targets_xy (F, K, 2) and radar_xy (F, 2) expected, got {t.shape}, {r.shape}")
    if coop_xy is None:
        return t, r
    c = np.asarray(coop_xy, dtype=float)
    if c.shape != r.shape:
        raise ValueError(f"coop_xy must have shape {r.shape}, got {c.shape}")
    return t, r, c


def _unit(v):
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.where(n > 0, n, 1.0)


def bistatic_delay_var_s2(targets_xy, radar_xy, coop_xy, unc: PoseUncertainty) -> np.ndarray:
    """Added variance of each bi-static delay from the reported geometry and the clock, s^2.

    Parameters
    ----------
    targets_xy : (F, K, 2) array_like
        Target locations (true ones for a bound, estimates for a localizer), metres.
    radar_xy, coop_xy : (F, 2) array_like
        Radar and cooperator positions (reported ones in a localizer), metres.
    unc : PoseUncertainty

    Returns
    -------
    (F, K) ndarray
        ``g^T S_b g + s_t^2`` (module docstring), seconds squared.
    """
    t, r, c = _geometry(targets_xy, radar_xy, coop_xy)
    bvec = c - r
    g = -(_unit(t - c[:, None, :]) + _unit(bvec)[:, None, :]) / C0  # (F, K, 2), s / m
    return np.einsum("fki,fij,fkj->fk", g, baseline_covariance(bvec, unc), g) + unc.clock_std_s**2


def baseline_covariance(baseline_xy, unc: PoseUncertainty) -> np.ndarray:
    """``S_b``, the covariance of a cooperator's believed position relative to the ego, (..., 2, 2), m^2.

    ``2 s_p^2 I + s_h^2 |b|^2 n n^T`` (module docstring): both vehicles' position errors and
    the heading error across the baseline ``b`` (..., 2), ``n`` its unit normal.
    :func:`bistatic_delay_var_s2` projects it on the delay's gradient.
    """
    b = np.asarray(baseline_xy, dtype=float)
    base2 = np.sum(b**2, -1)
    n = np.stack([-b[..., 1], b[..., 0]], -1) / np.sqrt(np.maximum(base2, 1e-18))[..., None]
    return (2 * unc.position_std_m**2 * np.eye(2)
            + unc.heading_std_rad**2 * base2[..., None, None] * n[..., :, None] * n[..., None, :])


def ego_pose_covariance(targets_xy, radar_xy, unc: PoseUncertainty) -> np.ndarray:
    """World-frame covariance the ego's own pose error adds to every system's estimate, (F, K, 2, 2), m^2.

    ``s_p^2 I + s_h^2 rho^2 t t^T`` with ``rho`` the target's range and ``t`` the unit
    vector across the line of sight (a heading error turns the whole picture about the radar).
    """
    t, r = _geometry(targets_xy, radar_xy)
    d = t - r[:, None, :]
    perp = np.stack([-d[..., 1], d[..., 0]], -1)                   # rho t
    return (unc.position_std_m**2 * np.eye(2)
            + unc.heading_std_rad**2 * perp[..., :, None] * perp[..., None, :])


def calibrated_ego_pose(ego_xy, heading_rad, coop_xy, info, vec, unc: PoseUncertainty):
    """The ego's pose refined by what its cooperators' signals say about their positions.

    A joint fit that calibrates each cooperator's position in the radar frame
    (:class:`harness.localize.direct.DirectEstimates`: the likelihood of the correction
    ``dq_s = b_s - b^_s``) measures, to first order,

        dq_s = R(-h^) de + dh J b^_s - R(-h^) dc_s,

    with ``de``, ``dh`` the ego's reported position and heading errors (reported minus true)
    and ``dc_s`` cooperator s's own, ``N(0, s_p^2 I)``: each cooperator's V2V report is a
    second, independent fix of the ego. The posterior mean of ``(de, dh)`` under the prior
    ``N(0, diag(s_p^2, s_p^2, s_h^2))`` is taken off the reported pose.

    Parameters
    ----------
    ego_xy : (F, 2); heading_rad : (F,); coop_xy : (F, S, 2)
        The reported geometry (world frame, metres, radians).
    info : (F, 2S, 2S); vec : (F, 2S)
        The data's information (1/m^2) and information vector (1/m) on the corrections
        ``dq`` (cooperator 1's x, y in the radar frame, then the next); zero: no evidence.
    unc : PoseUncertainty

    Returns
    -------
    ego_xy : (F, 2), heading_rad : (F,)
        The refined pose; the reported one where there is no evidence or no pose error.
    """
    ego_xy = np.asarray(ego_xy, dtype=float)
    heading = np.asarray(heading_rad, dtype=float)
    coop_xy = np.asarray(coop_xy, dtype=float)
    F, S = coop_xy.shape[:2]
    info, vec = np.asarray(info, dtype=float), np.asarray(vec, dtype=float)
    if info.shape != (F, 2 * S, 2 * S) or vec.shape != (F, 2 * S):
        raise ValueError(f"info and vec must have shapes {(F, 2 * S, 2 * S)} and {(F, 2 * S)}, "
                         f"got {info.shape} and {vec.shape}")
    if S == 0 or (unc.position_std_m == 0 and unc.heading_std_rad == 0):
        return ego_xy.copy(), heading.copy()
    c, sn = np.cos(heading), np.sin(heading)
    rot_t = np.stack([np.stack([c, sn], -1), np.stack([-sn, c], -1)], -2)  # R(-h^), (F, 2, 2)
    b = np.einsum("fij,fsj->fsi", rot_t, coop_xy - ego_xy[:, None])  # b^_s in the radar frame
    jb = np.stack([-b[..., 1], b[..., 0]], -1)
    B = np.concatenate([np.broadcast_to(rot_t[:, None], (F, S, 2, 2)), jb[..., None]], -1).reshape(F, 2 * S, 3)
    # the cooperators' own errors in the measurement: (s_p^2 I + I_data^-1)^-1 = I (I + s_p^2 I)^-1
    a = np.linalg.inv(np.eye(2 * S) + unc.position_std_m**2 * info)
    w_info, w_vec = info @ a, np.einsum("fij,fj->fi", a, vec)
    prior = 1.0 / (np.array([unc.position_std_m] * 2 + [unc.heading_std_rad]) ** 2 + 1e-18)
    lam = np.einsum("fki,fkl,flj->fij", B, w_info, B) + np.diag(prior)
    x = np.linalg.solve(lam, np.einsum("fki,fk->fi", B, w_vec)[..., None])[..., 0]
    # A calibration gone wrong (e.g. one fitted target that is two vehicles, one per system)
    # shows as a correction the prior makes implausible, or as data that disagree with the
    # reported geometry beyond their own spread: keep the reported pose there.
    wild = np.einsum("fi,i,fi->f", x, prior, x) > _CORRECTION_GATE
    wild |= _inconsistent(info, vec, B, 1.0 / prior, unc.position_std_m**2)
    x[wild] = 0.0
    return ego_xy - x[:, :2], heading - x[:, 2]


def _inconsistent(info, vec, B, prior_var, coop_var, pfa: float = 1e-3) -> np.ndarray:
    """Frames (F,) whose calibration data disagree with the reported geometry: the normalised
    innovation squared of the data's estimate of ``dq`` against its prior spread
    ``B P B^T + s_p^2 I`` beyond the ``pfa`` point of a chi-square of as many dof as the data
    inform (directions without information are left out)."""
    from scipy.stats import chi2

    w, v = np.linalg.eigh(info)
    keep = w > 1e-9 * np.maximum(w.max(-1, keepdims=True), 1e-300)
    proj = np.einsum("fij,fi->fj", v, vec)  # v^T vec
    m = np.where(keep, proj / np.where(keep, w, 1.0), 0.0)
    var = np.where(keep, 1.0 / np.where(keep, w, 1.0), 1e30)
    prior_q = np.einsum("fki,i,fli->fkl", B, prior_var, B) + coop_var * np.eye(B.shape[1])
    M = np.einsum("fik,fkl,flj->fij", np.swapaxes(v, 1, 2), prior_q, v) + var[:, :, None] * np.eye(B.shape[1])
    nis = np.einsum("fi,fi->f", m, np.linalg.solve(M, m[..., None])[..., 0])
    dof = keep.sum(-1)
    return (dof > 0) & (nis > chi2.isf(pfa, np.maximum(dof, 1)))


#: 1e-3 point of a chi-square of 3 dof: the largest ego-pose correction :func:`calibrated_ego_pose` accepts.
_CORRECTION_GATE = 16.27


def _inv2(m):
    a, b, c, d = m[..., 0, 0], m[..., 0, 1], m[..., 1, 0], m[..., 1, 1]
    det = a * d - b * c
    return np.stack([np.stack([d, -b], -1), np.stack([-c, a], -1)], -2) / det[..., None, None]


def hybrid_location_crb(param_cov_mono, param_cov_bi, jac_mono, jac_bi, *, pose_delay_var_s2, ego_cov_m2):
    """Per-target hybrid CRB of the location with pose uncertainty: relative and absolute.

    Parameters
    ----------
    param_cov_mono, param_cov_bi : (F, K, 2, 2) array_like or None
        CRB covariance of each system's (delay [s], DOA [rad]) for the target (the diagonal
        blocks of :func:`harness.localize.bounds.param_crb`); None where a system does not
        see the target (its information is then 0).
    jac_mono, jac_bi : (F, K, 2, 2) array_like
        ``d(tau, theta) / d(x, y)`` of each system (rows tau, theta:
        :func:`harness.localize.bounds.location_jacobians`).
    pose_delay_var_s2 : (F, K) array_like
        :func:`bistatic_delay_var_s2` at the true geometry.
    ego_cov_m2 : (F, K, 2, 2) array_like
        :func:`ego_pose_covariance` at the true geometry.

    Returns
    -------
    rel, abs : (F, K, 2, 2) ndarray
        Bounds on the covariance of the location in the ego's frame and in the world, m^2
        (``trace`` gives the bound on the mean squared error).
    """
    info = 0.0
    if param_cov_mono is not None:
        g = np.asarray(jac_mono, dtype=float)
        info = info + np.einsum("...mi,...mn,...nj->...ij", g, _inv2(np.asarray(param_cov_mono, dtype=float)), g)
    if param_cov_bi is not None:
        cov = np.array(param_cov_bi, dtype=float)
        cov[..., 0, 0] += np.asarray(pose_delay_var_s2, dtype=float)
        g = np.asarray(jac_bi, dtype=float)
        info = info + np.einsum("...mi,...mn,...nj->...ij", g, _inv2(cov), g)
    if np.isscalar(info):
        raise ValueError("need at least one system's parameter covariance")
    rel = _inv2(info)
    return rel, rel + np.asarray(ego_cov_m2, dtype=float)


def with_pose_errors(batch, errors: PoseErrors):
    """The :class:`harness.frames.FrameBatch` with its reported geometry and clock offsets
    moved by `errors` (absent cooperators keep a NaN position and a zero offset).

    The further cooperators' errors (``errors.extra_*``, shapes (F, X, 2) and (F, X) with X
    the batch's) are required when the batch has any; without them they keep the truth.
    """
    import dataclasses

    f = batch.num_frames
    x = batch.extra_coop_xy_m.shape[1]
    for name in ("ego_xy_m", "coop_xy_m"):
        if getattr(errors, name).shape != (f, 2):
            raise ValueError(f"errors.{name} must have shape ({f}, 2), got {getattr(errors, name).shape}")
    extra = {}
    if x:
        dxy, dt = errors.extra_coop_xy_m, errors.extra_clock_s
        if dxy is None or np.shape(dxy) != (f, x, 2) or np.shape(dt) != (f, x):
            raise ValueError(f"errors.extra_coop_xy_m and extra_clock_s must have shapes ({f}, {x}, 2) and "
                             f"({f}, {x}) for a batch with {x} further cooperators, got "
                             f"{None if dxy is None else np.shape(dxy)} and {None if dt is None else np.shape(dt)}")
        present = np.isfinite(batch.extra_coop_xy_m).all(-1)
        extra = dict(extra_reported_coop_xy_m=batch.extra_coop_xy_m + dxy,
                     extra_clock_offset_s=np.where(present, dt, 0.0))
    return dataclasses.replace(
        batch,
        reported_ego_xy_m=batch.ego_xy_m + errors.ego_xy_m,
        reported_ego_heading_rad=batch.ego_heading_rad + errors.ego_heading_rad,
        reported_coop_xy_m=batch.coop_xy_m + errors.coop_xy_m,
        clock_offset_s=np.where(np.isfinite(batch.baseline_m), errors.clock_s, 0.0),
        **extra,
    )

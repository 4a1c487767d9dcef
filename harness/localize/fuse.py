"""Fusion of associated mono- and bi-static location estimates.

Each method maps the paired estimates of F frames to one location per pair:

- ``amplitude``: the paper's eq. (29), weights ``|alpha_k|`` and ``|beta_k|``. It ignores
  that both systems measure the angle equally poorly (the same array) and the delay very
  well, so it averages along the direction where one estimate is far better than the other.
- ``covariance``: each system's location covariance ``C = J C_param J^T``, with ``C_param``
  the CRB of (tau, theta) evaluated at the estimates (estimated amplitudes and noise, all
  K estimates of the system together, so an estimate crowded by neighbours, or found twice,
  is trusted less; :func:`parameter_covariances`) and ``J`` the Jacobian of the location
  formula (eq. 23 or the ellipse) at the estimate; fused by inverse covariances,
  ``x = (C_r^-1 + C_c^-1)^-1 (C_r^-1 x_r + C_c^-1 x_c)``. A pair whose difference is
  implausible under ``C_r + C_c`` (chi-square above :data:`GATE_CHI2`) is not one target,
  and is decided instead of averaged:

  - with the systems' residuals (:class:`FusionInputs` ``residual_mono``,
    ``residual_bi``; :func:`harness.localize.pipeline.combine` forms them when given the
    observations), by the data. Each system is asked how strongly its data hold a target
    at each of the two locations: the least-squares drop of its residual power when one
    target, with a fitted amplitude, sits at the (delay, DOA) the location implies, over
    its noise variance, ``|h^H r|^2 / (||h||^2 sigma^2)`` (exponential with mean 1 where
    there is only noise); ``r`` is the system's data minus all of its estimates, with the
    pair's own estimate added back (one target at a time; its other estimates stay
    removed). The evidence is the share of a system's support for its own estimate that
    the other system's location retains. Where both systems support both locations (each
    share at least :data:`SAME_TARGET_SHARE`), the pair is one target after all (the gate,
    from the CRB at the estimates, was too tight) and is fused; otherwise the location
    with the larger share is kept, if that system's gain there exceeds :data:`CONFIRM_GAIN`
    (the gate's 99.9 %) and its share :data:`CONFIRM_SHARE` (below it, the leftovers of
    strong neighbours decide nothing). Otherwise the data cannot tell, and:
  - without residuals, or where the data cannot tell, the single-system estimate with the
    smaller covariance trace. That rule alone is often wrong in crowded frames: a merged
    or swapped estimate gets a small CRB, because the CRB is evaluated at the estimate.

  Why shares and not the likelihood of each hypothesis summed over both systems: each
  estimate fits its own system's data best by construction, and a merged estimate (two
  targets' energy in one atom) or a ghost fits them better than the true single target
  does, so the higher-SNR system's estimate wins regardless. At the bench's K = 20 scene
  (300 frames, 58 inconsistent pairs, the bi-static system merging targets) the summed
  likelihood put 13 of them more than 1 m off, the trace rule and this one none.
- ``wls``: one location fitted to both delays and both angles,
  ``min_x sum_s (z_s - h_s(x))^T C_param,s^-1 (z_s - h_s(x))`` over each system's
  ``z_s = (tau_s, theta_s)``, by
  Gauss-Newton from the ``covariance`` result. It uses the exact forward model, so it stays
  right where the location formulas are strongly non-linear (close to the baseline). Gated
  like ``covariance``, with the same fallback.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from harness.localize.bounds import location_jacobians, param_crb
from harness.localize.estimate import Estimates
from harness.localize.geometry import delay_bi_s, delay_mono_s, doa_rad
from harness.radar.signal import cis_powers
from harness.radar.waveform import SPEED_OF_LIGHT_M_S as C0
from harness.radar.waveform import code_spectrum

__all__ = ["FUSIONS", "FusionInputs", "fuse", "pair_chi2", "parameter_covariances", "GATE_CHI2", "CONFIRM_GAIN",
           "location_gains"]


@dataclass(frozen=True)
class FusionInputs:
    """Paired estimates of F frames and P pairs, with what a fusion rule may need.

    Attributes
    ----------
    xy_mono, xy_bi : ndarray, shape (F, P, 2)
        Paired location estimates, metres (world frame).
    mono, bi : Estimates
        The paired per-system estimates, arrays of shape (F, P).
    radar_xy, coop_xy : ndarray, shape (F, 2)
    broadside_rad : ndarray, shape (F,)
    code_mono, code_bi : ndarray, shape (L,) or (F, L)
        Time-domain spreading codes.
    param_cov_mono, param_cov_bi : ndarray, shape (F, P, 2, 2)
        Covariance of each estimate's (delay [s], DOA [rad]): the K-target CRB at the
        estimates (:func:`parameter_covariances`); infinite for an estimate that shares its
        (delay, DOA) with another one (a target found twice).
    bandwidth_hz : float
    num_antennas : int
    residual_mono, residual_bi : ndarray, complex, shape (F, N, L) / (F, N, L_c), optional
        Each system's observation minus the atoms of all of its estimates (frequency
        domain, not de-spread). With both, an inconsistent pair's fallback is chosen by the
        data (module docstring); without, by the smaller covariance trace.
    """

    xy_mono: np.ndarray
    xy_bi: np.ndarray
    mono: Estimates
    bi: Estimates
    radar_xy: np.ndarray
    coop_xy: np.ndarray
    broadside_rad: np.ndarray
    code_mono: np.ndarray
    code_bi: np.ndarray
    param_cov_mono: np.ndarray | None
    param_cov_bi: np.ndarray | None
    bandwidth_hz: float
    num_antennas: int
    residual_mono: np.ndarray | None = None
    residual_bi: np.ndarray | None = None


def _amplitude(inp: FusionInputs) -> np.ndarray:
    wa = np.abs(inp.mono.amplitude)[..., None]
    wb = np.abs(inp.bi.amplitude)[..., None]
    total = wa + wb
    safe = np.where(total > 0, total, 1.0)
    return np.where(total > 0, (wa * inp.xy_mono + wb * inp.xy_bi) / safe, 0.5 * (inp.xy_mono + inp.xy_bi))


# Keep angles off endfire, where the DOA bound diverges (1 / cos^2 theta).
_MAX_ABS_DOA = np.pi / 2 - 1e-3


def _mono_jacobian(est: Estimates, broadside):
    """d(x, y) / d(tau, theta) of eq. (23), (F, P, 2, 2), columns (tau, theta)."""
    rho = 0.5 * C0 * est.delay_s
    phi = broadside[:, None] + est.doa_rad
    e = np.stack([np.cos(phi), np.sin(phi)], -1)
    e_perp = np.stack([-np.sin(phi), np.cos(phi)], -1)
    return np.stack([0.5 * C0 * e, rho[..., None] * e_perp], -1)


def _bi_jacobian(est: Estimates, radar_xy, coop_xy, broadside):
    """d(x, y) / d(tau, theta) of the ellipse location, (F, P, 2, 2), columns (tau, theta)."""
    bvec = coop_xy - radar_xy
    base = np.linalg.norm(bvec, axis=-1)[:, None]
    phi_b = np.arctan2(bvec[:, 1], bvec[:, 0])[:, None]
    phi = broadside[:, None] + est.doa_rad
    D = C0 * np.clip(est.delay_s, 0, None) + base
    den = np.maximum(D - base * np.cos(phi - phi_b), 1e-9)
    d1 = (D**2 - base**2) / (2 * den)
    dd_dD = (2 * D * den - (D**2 - base**2)) / (2 * den**2)
    dd_dg = -(D**2 - base**2) * base * np.sin(phi - phi_b) / (2 * den**2)
    e = np.stack([np.cos(phi), np.sin(phi)], -1)
    e_perp = np.stack([-np.sin(phi), np.cos(phi)], -1)
    return np.stack([C0 * dd_dD[..., None] * e, dd_dg[..., None] * e + d1[..., None] * e_perp], -1)


def _inv2(m):
    """Inverses of 2 x 2 matrices (..., 2, 2) in closed form.

    Estimates on top of each other get an infinite or near-infinite covariance
    (:func:`parameter_covariances`), which overflows here to NaN or 0 as it always did; the
    warnings numpy prints for it are expected, not the user's concern, and are silenced.
    """
    a, b, c, d = m[..., 0, 0], m[..., 0, 1], m[..., 1, 0], m[..., 1, 1]
    with np.errstate(over="ignore", invalid="ignore"):
        det = a * d - b * c
        det = np.where(np.abs(det) > 0, det, np.finfo(float).tiny)
        return np.stack([np.stack([d, -b], -1), np.stack([-c, a], -1)], -2) / det[..., None, None]


def parameter_covariances(est: Estimates, code, *, bandwidth_hz: float, num_antennas: int) -> np.ndarray:
    """The K-target CRB of (delay, DOA) at a system's estimates, shape (F, K, 2, 2).

    The estimated amplitudes and noise variance stand in for the true ones (SNR capped at
    120 dB so noise-free data stay finite); estimates on top of each other get an infinite
    covariance.
    """
    floor = 1e-12 * np.max(np.abs(est.amplitude) ** 2, axis=1, initial=np.finfo(float).tiny)
    return param_crb(
        est.delay_s, np.clip(est.doa_rad, -_MAX_ABS_DOA, _MAX_ABS_DOA), est.amplitude, code,
        bandwidth_hz=bandwidth_hz, num_antennas=num_antennas, noise_var=np.maximum(est.noise_var, floor),
        singular="zero",
    )


# Covariance (m^2) given to a location the CRB cannot bound (a target found twice).
_NO_INFORMATION_M2 = 1e12


def _location_cov(cov_p, jac):
    """Location covariances ``J C_param J^T`` and parameter weights ``C_param^-1``, (..., 2, 2)."""
    finite = np.all(np.isfinite(cov_p), axis=(-2, -1))
    cov_p = np.where(finite[..., None, None], cov_p, 0.0)
    cov = np.einsum("...ik,...kl,...jl->...ij", jac, cov_p, jac)
    # A ridge far below any error that matters keeps degenerate geometry invertible.
    cov = np.where(finite[..., None, None], cov + 1e-12 * np.eye(2), _NO_INFORMATION_M2 * np.eye(2))
    weight = np.where(finite[..., None, None], _inv2(cov_p + 1e-300 * np.eye(2)), 0.0)
    return cov, weight


def _location_covariances(inp: FusionInputs):
    """Location covariances (F, P, 2, 2) and parameter weights (inverse covariances) per system."""
    return [
        _location_cov(inp.param_cov_mono, _mono_jacobian(inp.mono, inp.broadside_rad)),
        _location_cov(inp.param_cov_bi, _bi_jacobian(inp.bi, inp.radar_xy, inp.coop_xy, inp.broadside_rad)),
    ]


def pair_chi2(xy_mono, xy_bi, mono: Estimates, bi: Estimates, param_cov_mono, param_cov_bi, *, radar_xy, coop_xy,
              broadside_rad) -> np.ndarray:
    """Mahalanobis distance of every mono/bi pair, ``d^T (C_r + C_c)^-1 d``, shape (F, Kr, Kc).

    Parameters
    ----------
    xy_mono : (F, Kr, 2); xy_bi : (F, Kc, 2)
        All location estimates of each system, metres.
    mono, bi : Estimates
        Shapes (F, Kr) and (F, Kc).
    param_cov_mono, param_cov_bi : (F, Kr, 2, 2), (F, Kc, 2, 2)
        (delay, DOA) covariances (:func:`parameter_covariances`).
    radar_xy, coop_xy : (F, 2); broadside_rad : (F,)

    Chi-square with 2 degrees of freedom for a pair that is one
    target; the ``gnn`` association minimises its sum, capped at :data:`GATE_CHI2`.
    """
    c_r, _ = _location_cov(param_cov_mono, _mono_jacobian(mono, broadside_rad))
    c_c, _ = _location_cov(param_cov_bi, _bi_jacobian(bi, radar_xy, coop_xy, broadside_rad))
    d = xy_mono[:, :, None, :] - xy_bi[:, None, :, :]  # (F, Kr, Kc, 2)
    return np.einsum("fijk,fijkl,fijl->fij", d, _inv2(c_r[:, :, None] + c_c[:, None, :]), d)


#: Chi-square quantile (2 degrees of freedom, 99.9 %) beyond which a mono/bi pair is taken
#: to be two different objects (a wrong association, an unresolved pair, an outlier).
GATE_CHI2 = 13.8155


#: Inconsistent pairs scored together by the data rule: each gathers its frame's residuals
#: (N x L per system), so a chunk of 1024 holds ~16 MB at the paper's N = 10, L = 50.
_DATA_CHUNK = 1024
#: Detection statistic above which a system's data confirm a target at a location: the
#: 99.9 % quantile of its noise-only distribution (exponential, mean 1), as :data:`GATE_CHI2`.
CONFIRM_GAIN = float(np.log(1000.0))
#: Share of a system's evidence for its own estimate that the other system's location must
#: retain to count as confirmed (below it, leftovers of strong neighbours decide nothing) ...
CONFIRM_SHARE = 0.1
#: ... and that both locations must retain in both systems for the pair to be one target
#: after all (the gate, from the CRB at the estimates, can be too tight): then it is fused.
SAME_TARGET_SHARE = 0.5


def _hypothesis_gains(z, w, amp_own, nu_own, u_own, nu, u, noise_var):
    """Least-squares gain of a target at each hypothesis on one system's residual, (n, H).

    ``z`` (n, N, L) the de-spread residual of all the system's estimates, ``w`` (n or 1, L)
    ``|s_l|^2``; the pair's own estimate ``(amp_own, nu_own, u_own)`` (n,) is added back,
    and for each hypothesis ``(nu, u)`` (n, H) the gain ``|h^H r|^2 / (||h||^2 sigma^2)``
    is the drop of ``||r - a h||^2 / sigma^2`` when its amplitude ``a`` is fitted.
    """
    N, L = z.shape[1:]
    a = cis_powers(np.pi * u, N)  # (n, H, N): h^H r = sum_p,l A_p z_pl B_l (CONVENTIONS.md)
    b = cis_powers(2 * np.pi * nu, L)
    g = np.einsum("nhl,nhl->nh", a @ z, b)
    # h^H (a_own h_own) = a_own (sum_p A_p conj(A'_p)) (sum_l w_l B_l conj(B'_l))
    a_own = cis_powers(np.pi * u_own, N)[:, :, None].conj()
    b_own = (cis_powers(2 * np.pi * nu_own, L) * w).conj()[:, :, None]
    g += amp_own[:, None] * (a @ a_own)[..., 0] * (b @ b_own)[..., 0]
    norm = N * w.sum(-1)
    return np.abs(g) ** 2 / (norm * noise_var)[:, None]


def location_gains(inp: FusionInputs, which: np.ndarray) -> np.ndarray:
    """How strongly each system's data hold a target at each of the pair's two locations.

    Parameters
    ----------
    inp : FusionInputs
        With ``residual_mono`` and ``residual_bi``.
    which : ndarray of bool, shape (F, P)
        The pairs to score (the others get 0).

    Returns
    -------
    ndarray, shape (F, P, 2, 2)
        ``[..., s, h]``: system ``s`` (0 mono, 1 bi)'s gain (:func:`_hypothesis_gains`) at
        the location of hypothesis ``h`` (0 the mono-static estimate, 1 the bi-static one);
        dimensionless.
    """
    out = np.zeros(which.shape + (2, 2))
    f_all, p_all = np.nonzero(which)
    systems = []
    for res, code, est in ((inp.residual_mono, inp.code_mono, inp.mono), (inp.residual_bi, inp.code_bi, inp.bi)):
        sp = code_spectrum(code)
        sp = sp if sp.ndim == 2 else sp[None]
        # noise-free data: a floor far below any target keeps the weights finite
        floor = 1e-12 * np.max(np.abs(est.amplitude) ** 2, axis=1, initial=np.finfo(float).tiny)
        systems.append((res, sp, est, np.maximum(est.noise_var, floor), inp.bandwidth_hz / sp.shape[-1]))
    for i in range(0, f_all.size, _DATA_CHUNK):
        f, p = f_all[i : i + _DATA_CHUNK], p_all[i : i + _DATA_CHUNK]
        radar, coop = inp.radar_xy[f], inp.coop_xy[f]
        x = np.stack([inp.xy_mono[f, p], inp.xy_bi[f, p]], axis=1)  # (n, 2, 2)
        u = np.sin(doa_rad(x, radar, inp.broadside_rad[f]))
        for s, (res, sp, est, nv, df) in enumerate(systems):
            tau = delay_mono_s(x, radar) if s == 0 else delay_bi_s(x, radar, coop)
            spf = sp[f] if sp.shape[0] > 1 else sp
            z = spf.conj()[:, None, :] * res[f]
            out[f, p, s] = _hypothesis_gains(z, np.abs(spf) ** 2, est.amplitude[f, p], est.delay_s[f, p] * df,
                                             np.sin(est.doa_rad[f, p]), tau * df, u, nv[f])
    return out


def _data_rule(gains: np.ndarray):
    """The data's verdict on inconsistent pairs from :func:`location_gains` (F, P, 2, 2).

    Returns masks (F, P): keep the mono-static location, keep the bi-static one, fuse
    (each system's data hold a target at the other's location as well as at its own); where
    none is set the data cannot tell.
    """
    tiny = np.finfo(float).tiny
    # share of each system's evidence for its own estimate that the other location retains
    bi_at_mono = gains[..., 1, 0] / np.maximum(gains[..., 1, 1], tiny)
    mono_at_bi = gains[..., 0, 1] / np.maximum(gains[..., 0, 0], tiny)
    both = (bi_at_mono >= SAME_TARGET_SHARE) & (mono_at_bi >= SAME_TARGET_SHARE)
    seen = (np.maximum(gains[..., 1, 0], gains[..., 0, 1]) > CONFIRM_GAIN) & (
        np.maximum(bi_at_mono, mono_at_bi) >= CONFIRM_SHARE)
    mono = ~both & seen & (bi_at_mono >= mono_at_bi)
    bi = ~both & seen & (bi_at_mono < mono_at_bi)
    return mono, bi, both


def _covariance_fused(inp: FusionInputs):
    """Inverse-covariance fusion, the pair's consistency, and the fallback for inconsistent pairs.

    Returns the fused locations (F, P, 2), a mask (F, P) of pairs whose difference is
    within :data:`GATE_CHI2` of its covariance ``C_r + C_c``, the fallback location of each
    pair (F, P, 2; the module docstring says which rule applies), and each system's
    parameter weights (inverse (delay, DOA) covariances, (F, P, 2, 2)).
    """
    (c_r, w_r), (c_c, w_c) = _location_covariances(inp)
    i_r, i_c = _inv2(c_r), _inv2(c_c)
    rhs = np.einsum("fpij,fpj->fpi", i_r, inp.xy_mono) + np.einsum("fpij,fpj->fpi", i_c, inp.xy_bi)
    fused = np.einsum("fpij,fpj->fpi", _inv2(i_r + i_c), rhs)
    d = inp.xy_mono - inp.xy_bi
    chi2 = np.einsum("fpi,fpij,fpj->fp", d, _inv2(c_r + c_c), d)
    consistent = chi2 <= GATE_CHI2
    keep_mono = np.trace(c_r, axis1=-2, axis2=-1) <= np.trace(c_c, axis1=-2, axis2=-1)
    single = np.where(keep_mono[..., None], inp.xy_mono, inp.xy_bi)
    if inp.residual_mono is not None and inp.residual_bi is not None:
        mono, bi, both = _data_rule(location_gains(inp, ~consistent))
        single = np.where(mono[..., None], inp.xy_mono, np.where(bi[..., None], inp.xy_bi, single))
        single = np.where(both[..., None], fused, single)
    return fused, consistent, single, (w_r, w_c)


def _covariance(inp: FusionInputs) -> np.ndarray:
    fused, consistent, single, _ = _covariance_fused(inp)
    return np.where(consistent[..., None], fused, single)


def _wrap_angle(a):
    return np.mod(a + np.pi, 2 * np.pi) - np.pi


def _wls(inp: FusionInputs, *, iterations: int = 3) -> np.ndarray:
    x, consistent, single, (w_r, w_c) = _covariance_fused(inp)
    z_r = np.stack([inp.mono.delay_s, inp.mono.doa_rad], -1)  # (F, P, 2)
    z_c = np.stack([inp.bi.delay_s, inp.bi.doa_rad], -1)
    for _ in range(iterations):
        theta = doa_rad(x, inp.radar_xy, inp.broadside_rad)
        res_r = z_r - np.stack([delay_mono_s(x, inp.radar_xy), theta], -1)
        res_c = z_c - np.stack([delay_bi_s(x, inp.radar_xy, inp.coop_xy), theta], -1)
        for res in (res_r, res_c):
            res[..., 1] = _wrap_angle(res[..., 1])
        g_r, g_c = location_jacobians(x, inp.radar_xy, inp.coop_xy, inp.broadside_rad)  # rows (tau, theta)
        normal = np.einsum("fpmi,fpmn,fpnj->fpij", g_r, w_r, g_r) + np.einsum("fpmi,fpmn,fpnj->fpij", g_c, w_c, g_c)
        grad = np.einsum("fpmi,fpmn,fpn->fpi", g_r, w_r, res_r) + np.einsum("fpmi,fpmn,fpn->fpi", g_c, w_c, res_c)
        x = x + np.einsum("fpij,fpj->fpi", _inv2(normal), grad)
    return np.where(consistent[..., None], x, single)


FUSIONS: dict[str, Callable[[FusionInputs], np.ndarray]] = {
    "amplitude": _amplitude,
    "covariance": _covariance,
    "wls": _wls,
}


def fuse(inputs: FusionInputs, *, method: str) -> np.ndarray:
    """Fuse paired estimates; returns locations of shape (F, P, 2) in metres."""
    if method not in FUSIONS:
        raise ValueError(f"unknown fusion {method!r}; known: {', '.join(FUSIONS)}")
    if inputs.xy_mono.shape != inputs.xy_bi.shape:
        raise ValueError(f"paired estimates differ in shape: {inputs.xy_mono.shape} vs {inputs.xy_bi.shape}")
    return FUSIONS[method](inputs)

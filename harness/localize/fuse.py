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
  implausible under ``C_r + C_c`` (chi-square above :data:`GATE_CHI2`) is not one target:
  it keeps the single-system estimate with the smaller covariance instead of an average of
  two different objects.
- ``wls``: one location fitted to both delays and both angles,
  ``min_x sum_s (z_s - h_s(x))^T C_param,s^-1 (z_s - h_s(x))`` over each system's
  ``z_s = (tau_s, theta_s)``, by
  Gauss-Newton from the ``covariance`` result. It uses the exact forward model, so it stays
  right where the location formulas are strongly non-linear (close to the baseline). Gated
  like ``covariance``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from harness.localize.bounds import location_jacobians, param_crb
from harness.localize.estimate import Estimates
from harness.localize.geometry import delay_bi_s, delay_mono_s, doa_rad
from harness.radar.waveform import SPEED_OF_LIGHT_M_S as C0

__all__ = ["FUSIONS", "FusionInputs", "fuse", "pair_chi2", "parameter_covariances", "GATE_CHI2"]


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
    a, b, c, d = m[..., 0, 0], m[..., 0, 1], m[..., 1, 0], m[..., 1, 1]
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


def _covariance_fused(inp: FusionInputs):
    """Inverse-covariance fusion, the pair's consistency, and the fallback for inconsistent pairs.

    Returns the fused locations (F, P, 2), a mask (F, P) of pairs whose difference is
    within :data:`GATE_CHI2` of its covariance ``C_r + C_c``, the single-system estimate
    with the smaller covariance trace (F, P, 2), and each system's parameter weights
    (inverse (delay, DOA) covariances, (F, P, 2, 2)).
    """
    (c_r, w_r), (c_c, w_c) = _location_covariances(inp)
    i_r, i_c = _inv2(c_r), _inv2(c_c)
    rhs = np.einsum("fpij,fpj->fpi", i_r, inp.xy_mono) + np.einsum("fpij,fpj->fpi", i_c, inp.xy_bi)
    fused = np.einsum("fpij,fpj->fpi", _inv2(i_r + i_c), rhs)
    d = inp.xy_mono - inp.xy_bi
    chi2 = np.einsum("fpi,fpij,fpj->fp", d, _inv2(c_r + c_c), d)
    better_mono = np.trace(c_r, axis1=-2, axis2=-1) <= np.trace(c_c, axis1=-2, axis2=-1)
    single = np.where(better_mono[..., None], inp.xy_mono, inp.xy_bi)
    return fused, chi2 <= GATE_CHI2, single, (w_r, w_c)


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

r"""Cramér-Rao bounds on (delay, DOA) and on target location.

Signal model (CONVENTIONS.md, paper eqs. 7-14), one system, one frame::

    y[p, l] = sum_k a_k exp(-j pi p u_k) exp(-j 2 pi l nu_k) s[l] + n[p, l]

with ``p = 0..N-1`` (antenna), ``l = 0..L-1`` (frequency bin), ``u_k = sin(theta_k)``,
``nu_k = tau_k df`` (``df = bandwidth / L``), ``s = fft(code) / sqrt(L)`` and ``n``
circular complex Gaussian of variance ``sigma^2`` per sample. Stacked over (p, l),
``y = H a + n`` with columns ``h_k = a_R(u_k) kron (w(nu_k) * s)``.

Unknowns per target: ``(tau_k, theta_k, Re a_k, Im a_k)``, all deterministic.

Parameter FIM (amplitudes as nuisance)
--------------------------------------
Let ``D = [a_1 dh_1/dtau_1, a_1 dh_1/dtheta_1, ..., a_K dh_K/dtheta_K]`` (NL x 2K) and
``P = I - H (H^H H)^{-1} H^H``. The FIM of the real vector (tau, theta, Re a, Im a) for
the Gaussian mean ``H a`` is ``(2 / sigma^2) Re(M^H M)`` with ``M = [D, H, jH]``; its Schur
complement over the amplitudes (the information about (tau, theta) left after the
amplitudes are estimated) is the Slepian-Bangs / Stoica-Nehorai form

    J = (2 / sigma^2) Re(D^H P D)                                     (2K x 2K)

ordered target-major: ``[tau_1, theta_1, tau_2, theta_2, ...]``. With
``dh/dtau = a_R kron (-j 2 pi df l * w * s)`` and
``dh/dtheta = (-j pi cos(theta) p * a_R) kron (w * s)`` every inner product factors
into an antenna sum times a frequency sum, so the Gram matrices are built from

    A_m[k, k'] = sum_p p^m exp(-j pi p (u_k' - u_k)),
    B_m[k, k'] = sum_l l^m |s_l|^2 exp(-j 2 pi l (nu_k' - nu_k)),     m = 0, 1, 2,

at cost O(F K^2 (N + L)); no NL-long vectors are formed. The CRB covariance of
(tau, theta) is the inverse of the full J (inter-target interference included);
``param_crb`` returns its K diagonal 2x2 blocks.

Single target, closed form
--------------------------
For K = 1 write ``h = a kron v``, ``t = dh/dnu = a kron (c_nu l v)``,
``q = dh/dtheta = (c_th p a) kron v`` (``c_nu = -j 2 pi``, ``c_th = -j pi cos theta``).
The projection removes the mean of ``l`` (weighted by the code's power spectrum) and of
``p`` (uniform over the array), and the cross term vanishes exactly:
``t^H P q = t^H q - (t^H h)(h^H q) / h^H h``
``= conj(c_nu) c_th A_1 B_1 - conj(c_nu) A_0 B_1 c_th A_1 B_0 / (A_0 B_0) = 0``.
With ``snr = |a|^2 / sigma^2``, ``E_s = sum_l |s_l|^2`` (= L for a +-1 code), the code's spectral spread
``sigma_l^2 = sum_l l^2 w_l - (sum_l l w_l)^2`` with ``w_l = |s_l|^2 / E_s`` and the
array's ``sigma_p^2 = (N^2 - 1) / 12``:

    var(tau)   >= 1 / (2 snr N E_s (2 pi df)^2 sigma_l^2)                    [s^2]
    var(u)     >= 1 / (2 snr N E_s pi^2 sigma_p^2) = 6 / (snr pi^2 E_s N (N^2-1))
    var(theta) >= var(u) / cos(theta)^2                                    [rad^2]

and the two are uncorrelated. (For a flat spectrum sigma_l^2 = (L^2 - 1) / 12.) The
bins are labelled l = 0..L-1 as in the model the simulator draws from; for a non-flat
spectrum sigma_l^2 depends on that labelling, so the bound is the bound of that model.

Location
--------
Target location ``x = (x, y)`` (world frame), radar ``r``, cooperator ``c``, unit vectors
``e_r = (x - r) / |x - r|``, ``e_c = (x - c) / |x - c|``, ``rho = |x - r|``:

    d tau_mono / dx = 2 e_r / c0,
    d tau_bi   / dx = (e_r + e_c) / c0,
    d theta    / dx = (-(y - r_y), x - r_x) / rho^2     (broadside only shifts theta).

Each system's (tau_k, theta_k) depends on target k's location only, so the Jacobian is
block diagonal with 2x2 blocks ``G_k`` (rows tau, theta; columns x, y) and the location
FIM is ``J_loc[k, k'] = G_k^T J[k, k'] G_k'`` -- the full 2K x 2K matrix, off-diagonal
blocks included. The two systems have independent noise and separate amplitudes, so
``J_joint = J_loc,mono + J_loc,bi``. The location CRB is the diagonal 2x2 block of the
inverse; the bound on ``E|x_hat - x|^2`` is its trace (``crb_trace``).

Pose and clock uncertainty (hybrid bound, :func:`system_location_bounds`)
------------------------------------------------------------------------
The pose is a Gaussian nuisance common to a frame's targets: the ego's position ``e`` and
heading ``h``, each cooperator's position ``c_s`` and clock offset ``b_s``, with the prior
the reported geometry allows (``N(e^, s_p^2 I)``, ``N(h^, s_h^2)``, ``N(c^_s, s_p^2 I)``,
``N(0, s_t^2)``, :mod:`harness.scene.pose`). Each system's (tau, theta) Fisher matrix is
carried to the parameters (targets' world locations, e, h, every c_s and b_s) by the
measurement model's Jacobian (the mono-static delay and every DOA move with the ego, a
bi-static delay also with its cooperator and clock: :func:`_pose_jacobian`); the prior's
information is added and the whole inverted (Van Trees' Bayesian information). The world
bound of a target is its block of the inverse; the relative bound is that of the target in
the ego's frame, ``R(-h)(x - e)``. Without pose spreads this is the CRB above, the same
numbers (a zero PoseUncertainty takes that path). One frame's targets share the nuisance,
so several targets calibrate a cooperator together and the cooperators' reports fix the
ego: what the joint estimator does (:mod:`harness.localize.direct`).

Scaling: all inverses equilibrate by the diagonal first (tau is in seconds: FIM entries
~1e20 s^-2 next to ~1e5 rad^-2), so the inversion error is set by the conditioning of
the correlation structure, not by the units.
"""

from __future__ import annotations

from typing import Literal, NamedTuple

import numpy as np

from harness.radar.signal import cis_powers, weighted_grams
from harness.radar.waveform import SPEED_OF_LIGHT_M_S

__all__ = [
    "SPEED_OF_LIGHT_M_S",
    "param_fim",
    "param_crb",
    "single_target_param_crb",
    "location_jacobians",
    "location_fim",
    "location_crb",
    "crb_trace",
    "system_location_crbs",
    "system_location_bounds",
    "LocationBounds",
]


# --------------------------------------------------------------------------- checks
def _as_fk(x, name: str, *, complex_ok: bool = False) -> np.ndarray:
    arr = np.asarray(x)
    if arr.ndim == 1:
        arr = arr[None, :]
    if arr.ndim != 2 or arr.shape[1] < 1:
        raise ValueError(f"{name} must have shape (F, K) or (K,) with K >= 1, got {arr.shape}")
    if not complex_ok and np.iscomplexobj(arr):
        raise ValueError(f"{name} must be real, got dtype {arr.dtype}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {arr}")
    return arr.astype(complex if complex_ok else float)


def _code_power(code) -> np.ndarray:
    """|s_l|^2 of the unitary DFT of the code, shape (F or 1, L)."""
    code = np.asarray(code)
    if code.ndim == 1:
        code = code[None, :]
    if code.ndim != 2 or code.shape[1] < 2:
        raise ValueError(f"code must have shape (L,) or (F, L) with L >= 2, got {code.shape}")
    if not np.all(np.isfinite(code)):
        raise ValueError(f"code must be finite, got {code}")
    s = np.fft.fft(code, axis=-1) / np.sqrt(code.shape[-1])
    pw = np.abs(s) ** 2
    if np.any(pw.sum(axis=-1) == 0):
        raise ValueError("code must not be all zeros")
    return pw


def _positive(x, name: str) -> np.ndarray:
    arr = np.asarray(x, dtype=float)
    if not np.all(np.isfinite(arr)) or np.any(arr <= 0):
        raise ValueError(f"{name} must be finite and > 0, got {x}")
    return arr


def _num_antennas(n) -> int:
    if int(n) != n or n < 2:
        raise ValueError(f"num_antennas must be an integer >= 2, got {n}")
    return int(n)


def _per_frame(x, name: str, f: int) -> np.ndarray:
    """Scalar or (F,) -> (F,)."""
    arr = np.asarray(x, dtype=float)
    if arr.ndim == 0:
        return np.broadcast_to(arr, (f,))
    if arr.shape != (f,):
        raise ValueError(f"{name} must be a scalar or shape ({f},), got {arr.shape}")
    return arr


# --------------------------------------------------------------------------- linear algebra
def _inv_sym(m: np.ndarray) -> np.ndarray:
    """Inverse of a batch of symmetric positive (semi)definite matrices (..., n, n).

    Diagonal equilibration first: the parameters mix seconds and radians. A singular
    frame (coincident targets, theta = +-pi/2) gets an all-inf inverse instead of
    failing the whole batch.
    """
    d = np.sqrt(np.abs(np.diagonal(m, axis1=-2, axis2=-1)))
    d = np.where(d > 0, d, 1.0)
    scaled = m / (d[..., :, None] * d[..., None, :])
    try:
        inv = np.linalg.inv(scaled)
    except np.linalg.LinAlgError:
        flat = scaled.reshape((-1,) + scaled.shape[-2:])
        inv = np.empty_like(flat)
        for i, mat in enumerate(flat):  # rare path: only when some frame is singular
            try:
                inv[i] = np.linalg.inv(mat)
            except np.linalg.LinAlgError:
                inv[i] = np.inf
        inv = inv.reshape(scaled.shape)
    inv = inv / (d[..., :, None] * d[..., None, :])
    return 0.5 * (inv + np.swapaxes(inv, -1, -2))


def _diag_blocks(m: np.ndarray, k: int) -> np.ndarray:
    """(F, 2K, 2K) -> (F, K, 2, 2) diagonal blocks."""
    f = m.shape[0]
    m5 = m.reshape(f, k, 2, k, 2)
    idx = np.arange(k)
    return m5[:, idx, :, idx, :].transpose(1, 0, 2, 3)


# --------------------------------------------------------------------------- parameter FIM
def param_fim(
    delay_s,
    doa_rad,
    amplitude,
    code,
    *,
    bandwidth_hz: float,
    num_antennas: int,
    noise_var,
    singular: Literal["raise", "zero"] = "raise",
) -> np.ndarray:
    """Fisher information on (delay, DOA) of K targets, amplitudes as nuisance.

    Parameters
    ----------
    delay_s : array_like, shape (F, K) or (K,)
        Delays tau_k in seconds (any real value; the model is periodic in 1/df).
    doa_rad : array_like, shape (F, K) or (K,)
        DOAs theta_k in radians, strictly inside (-pi/2, pi/2).
    amplitude : array_like, complex, shape (F, K) or (K,)
        Complex amplitudes a_k. Only |a_k| and the relative phases between targets
        matter.
    code : array_like, shape (L,) or (F, L)
        Time-domain spreading code (+-1 in the paper; any non-zero code works).
    bandwidth_hz : float
        Chip rate 1/T_c; ``df = bandwidth_hz / L``.
    num_antennas : int
        N, receive ULA with half-wavelength spacing.
    noise_var : float or array_like (F,)
        sigma^2 per complex sample.
    singular : {"raise", "zero"}
        Frames whose targets coincide in (delay, DOA), so that their amplitudes cannot be
        told apart: raise ValueError, or give those frames zero information (an infinite
        bound), as wanted for estimates that may have landed on one object twice.

    Returns
    -------
    fim : ndarray, shape (F, 2K, 2K)
        ``(2/sigma^2) Re(D^H P_perp D)`` in target-major order
        ``[tau_1, theta_1, ..., tau_K, theta_K]``; units s^-2, s^-1 rad^-1, rad^-2.
        ``fim.reshape(F, K, 2, K, 2)`` gives the (k, k') blocks.
    """
    tau = _as_fk(delay_s, "delay_s")
    theta = _as_fk(doa_rad, "doa_rad")
    amp = _as_fk(amplitude, "amplitude", complex_ok=True)
    tau, theta, amp = np.broadcast_arrays(tau, theta, amp)
    if np.any(np.abs(theta) >= np.pi / 2):
        raise ValueError(f"doa_rad must lie strictly inside (-pi/2, pi/2), got {theta}")
    f, k = tau.shape
    pw = _code_power(code)
    if pw.shape[0] not in (1, f):
        raise ValueError(f"code must have shape (L,) or ({f}, L), got {np.shape(code)}")
    n_ant = _num_antennas(num_antennas)
    df = float(_positive(bandwidth_hz, "bandwidth_hz")) / pw.shape[1]
    sigma2 = _per_frame(_positive(noise_var, "noise_var"), "noise_var", f)

    if singular not in ("raise", "zero"):
        raise ValueError(f"singular must be 'raise' or 'zero', got {singular!r}")
    fim_nu = _fim_nu_theta(tau * df, theta, amp, pw, n_ant, singular)  # (F, 2K, 2K), nu units
    scale = np.tile(np.array([df, 1.0]), k)  # d nu / d tau = df
    fim = fim_nu * scale[:, None] * scale[None, :]
    return (2.0 / sigma2)[:, None, None] * fim


def _fim_nu_theta(nu, theta, amp, pw, n_ant, singular="raise", mask=None) -> np.ndarray:
    """Re(D^H P D) over (nu, theta), without the 2/sigma^2 factor. Shapes (F, K).

    ``mask`` (F, K) bool, optional: targets the system does not see. They are left out of
    the model (no column of H, zero information), so frames with different subsets of one
    padded target list share one batch.
    """
    f, k = nu.shape
    u = np.sin(theta)
    p = np.arange(n_ant, dtype=float)
    l = np.arange(pw.shape[1], dtype=float)
    # The sums over antennas and bins of exp(-j pi p (u_k' - u_k)) p^m and of
    # exp(-j 2 pi l (nu_k' - nu_k)) l^m |s_l|^2 are Gram products of per-target phase
    # vectors: O(K (N + L)) exponentials instead of O(K^2 (N + L)).
    ph_a = cis_powers(np.pi * u, n_ant)  # (F, K, N)
    ph_b = cis_powers(2 * np.pi * nu, pw.shape[1])  # (F, K, L)
    powers = np.arange(3)[:, None]
    a0, a1, a2 = np.moveaxis(weighted_grams(ph_a, p**powers), 1, 0)
    b0, b1, b2 = np.moveaxis(weighted_grams(ph_b, pw[:, None] * l**powers), 1, 0)

    c_nu = -2j * np.pi  # d/dnu of exp(-j 2 pi l nu) per unit l
    c_th = -1j * np.pi * np.cos(theta)  # (F, K): d/dtheta of exp(-j pi p sin theta) per p
    c_th_r = c_th[:, None, :]  # column target k'
    c_th_l = np.conj(c_th)[:, :, None]  # row target k (conjugated)

    # Gram of derivative directions t_k = dh_k/dnu, q_k = dh_k/dtheta, and with h.
    g_tt = abs(c_nu) ** 2 * a0 * b2
    g_tq = np.conj(c_nu) * c_th_r * a1 * b1
    g_qt = c_th_l * c_nu * a1 * b1
    g_qq = c_th_l * c_th_r * a2 * b0
    g_th = np.conj(c_nu) * a0 * b1  # t_k^H h_k'
    g_qh = c_th_l * a1 * b0  # q_k^H h_k'
    g_hh = a0 * b0

    dd = np.empty((f, k, 2, k, 2), dtype=complex)
    dd[:, :, 0, :, 0] = g_tt
    dd[:, :, 0, :, 1] = g_tq
    dd[:, :, 1, :, 0] = g_qt
    dd[:, :, 1, :, 1] = g_qq
    dh = np.stack([g_th, g_qh], axis=2)  # (F, K, 2, K')
    # Amplitudes multiply each derivative column: D = [a_k t_k, a_k q_k].
    ca = np.conj(amp)[:, :, None, None, None]
    dd = ca * dd * amp[:, None, None, :, None]
    dh = np.conj(amp)[:, :, None, None] * dh
    dd = dd.reshape(f, 2 * k, 2 * k)
    dh = dh.reshape(f, 2 * k, k)
    if mask is not None:
        m = mask.astype(float)
        # a left-out target's column of H is removed: unit Gram entry, no coupling
        g_hh = g_hh * (m[:, :, None] * m[:, None, :]) + np.eye(k) * (1.0 - m)[:, None, :]
        dh = dh * m[:, None, :]
    # Coincident targets make H rank deficient (amplitudes unidentifiable); rounding
    # would hide that from solve(), so test the normalised Gram's smallest eigenvalue.
    dg = np.sqrt(np.real(np.diagonal(g_hh, axis1=-2, axis2=-1)))
    min_ev = np.linalg.eigvalsh(g_hh / (dg[:, :, None] * dg[:, None, :]))[:, 0]
    bad = min_ev < 1e-12
    if np.any(bad) and singular == "raise":
        idx = np.flatnonzero(bad)
        raise ValueError(
            f"targets with identical (delay, DOA) make the amplitudes unidentifiable; "
            f"frames {idx.tolist()}, nu={nu[idx].tolist()}, theta={theta[idx].tolist()}"
        )
    g_hh = np.where(bad[:, None, None], np.eye(k), g_hh)  # placeholder; zeroed below
    proj = dh @ np.linalg.solve(g_hh, np.conj(np.swapaxes(dh, -1, -2)))
    out = np.real(dd - proj)
    out = np.where(bad[:, None, None], 0.0, out)
    return 0.5 * (out + np.swapaxes(out, -1, -2))


def param_crb(
    delay_s,
    doa_rad,
    amplitude,
    code,
    *,
    bandwidth_hz: float,
    num_antennas: int,
    noise_var,
    singular: Literal["raise", "zero"] = "raise",
) -> np.ndarray:
    """CRB covariance of (delay, DOA) per target, interference between targets included.

    Same parameters as :func:`param_fim`; with ``singular="zero"`` coincident targets get
    an infinite bound.

    Returns
    -------
    crb : ndarray, shape (F, K, 2, 2)
        Diagonal 2x2 blocks of ``inv(param_fim(...))``, order (tau [s], theta [rad]);
        ``crb[..., 0, 0]`` in s^2, ``crb[..., 1, 1]`` in rad^2. For K = 1 the
        off-diagonal vanishes and the diagonal equals :func:`single_target_param_crb`.
    """
    fim = param_fim(
        delay_s, doa_rad, amplitude, code,
        bandwidth_hz=bandwidth_hz, num_antennas=num_antennas, noise_var=noise_var, singular=singular,
    )
    return _diag_blocks(_inv_sym(fim), fim.shape[-1] // 2)


def single_target_param_crb(snr, doa_rad, code, *, bandwidth_hz: float, num_antennas: int):
    """Closed-form CRB of one target's delay and DOA (uncorrelated), for many frames.

    Parameters
    ----------
    snr : array_like
        Per-sample SNR ``|a|^2 / sigma^2`` (linear, not dB), e.g. estimated. Any shape;
        broadcast against ``doa_rad`` and the code's leading axes.
    doa_rad : array_like
        DOA theta in radians, |theta| < pi/2 (the angle bound grows as 1/cos^2 theta).
    code : array_like, shape (L,) or (F, L)
        Time-domain spreading code; a code per frame pairs with the leading axis of ``snr``
        (``snr`` of shape (F, K) with codes (F, L)).
    bandwidth_hz : float
        Chip rate; ``df = bandwidth_hz / L``.
    num_antennas : int
        N.

    Returns
    -------
    var_tau_s2 : ndarray
        ``1 / (2 snr N E_s (2 pi df)^2 sigma_l^2)`` in s^2.
    var_theta_rad2 : ndarray
        ``6 / (snr pi^2 E_s N (N^2 - 1) cos^2 theta)`` in rad^2.
    """
    snr = _positive(snr, "snr")
    theta = np.asarray(doa_rad, dtype=float)
    if not np.all(np.isfinite(theta)) or np.any(np.abs(theta) >= np.pi / 2):
        raise ValueError(f"doa_rad must lie strictly inside (-pi/2, pi/2), got {doa_rad}")
    code_arr = np.asarray(code)
    pw = _code_power(code_arr)
    n_ant = _num_antennas(num_antennas)
    length = pw.shape[1]
    df = float(_positive(bandwidth_hz, "bandwidth_hz")) / length
    l = np.arange(length, dtype=float)
    e_s = pw.sum(-1)
    w = pw / e_s[:, None]
    var_l = (w * l * l).sum(-1) - (w * l).sum(-1) ** 2
    if code_arr.ndim == 1:
        e_s, var_l = e_s[0], var_l[0]
    else:
        # A code per frame (F, L) pairs with the leading axis of snr (F, ...).
        extra = (1,) * max(np.ndim(snr) - 1, 0)
        e_s, var_l = e_s.reshape(e_s.shape + extra), var_l.reshape(var_l.shape + extra)
    var_p = (n_ant**2 - 1) / 12.0
    var_tau = 1.0 / (2.0 * snr * n_ant * e_s * (2 * np.pi * df) ** 2 * var_l)
    var_u = 1.0 / (2.0 * snr * n_ant * e_s * np.pi**2 * var_p)
    var_theta = var_u / np.cos(theta) ** 2
    return np.broadcast_arrays(var_tau, var_theta)


# --------------------------------------------------------------------------- geometry
def _points(x, name: str, f: int | None = None) -> np.ndarray:
    arr = np.asarray(x, dtype=float)
    if arr.ndim == 1:
        arr = arr[None, :]
    if arr.ndim != 2 or arr.shape[-1] != 2 or (f is not None and arr.shape[0] not in (1, f)):
        want = "(2,) or (F, 2)" if f is None else f"(2,) or ({f}, 2)"
        raise ValueError(f"{name} must have shape {want}, got {np.shape(x)}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {x}")
    return arr


def _targets(x) -> np.ndarray:
    arr = np.asarray(x, dtype=float)
    if arr.ndim == 2:
        arr = arr[None]
    if arr.ndim != 3 or arr.shape[-1] != 2 or arr.shape[1] < 1:
        raise ValueError(f"targets_xy must have shape (F, K, 2) or (K, 2), got {np.shape(x)}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"targets_xy must be finite, got {x}")
    return arr


def _geometry(targets_xy, radar_xy, coop_xy, broadside_rad):
    """Delays, DOA and their Jacobians w.r.t. the target's world (x, y).

    Returns tau_mono, tau_bi, theta (F, K) and G_mono, G_bi (F, K, 2, 2) with rows
    (tau, theta) and columns (x, y).
    """
    tgt = _targets(targets_xy)
    rad = _points(radar_xy, "radar_xy")[:, None, :]
    coop = _points(coop_xy, "coop_xy")[:, None, :]
    f = max(tgt.shape[0], rad.shape[0], coop.shape[0])
    for name, arr in (("targets_xy", tgt), ("radar_xy", rad), ("coop_xy", coop)):
        if arr.shape[0] not in (1, f):
            raise ValueError(f"{name} has {arr.shape[0]} frames, others have {f}")
    b = np.asarray(broadside_rad, dtype=float)
    if b.ndim > 1 or (b.ndim == 1 and b.shape[0] not in (1, f)) or not np.all(np.isfinite(b)):
        raise ValueError(f"broadside_rad must be a scalar or shape ({f},), got {broadside_rad}")
    b = np.broadcast_to(b.reshape(-1, 1) if b.ndim else b, (f, 1))

    d_r = tgt - rad
    d_c = tgt - coop
    rho_r = np.linalg.norm(d_r, axis=-1)
    rho_c = np.linalg.norm(d_c, axis=-1)
    if np.any(rho_r == 0) or np.any(rho_c == 0):
        raise ValueError("targets must not coincide with the radar or the cooperator")
    baseline = np.linalg.norm(coop - rad, axis=-1)
    tau_mono = 2.0 * rho_r / SPEED_OF_LIGHT_M_S
    tau_bi = (rho_r + rho_c - baseline) / SPEED_OF_LIGHT_M_S
    theta = np.angle(np.exp(1j * (np.arctan2(d_r[..., 1], d_r[..., 0]) - b)))
    e_r = d_r / rho_r[..., None]
    e_c = d_c / rho_c[..., None]
    g_theta = np.stack([-d_r[..., 1], d_r[..., 0]], axis=-1) / rho_r[..., None] ** 2
    g_mono = np.stack([2.0 * e_r / SPEED_OF_LIGHT_M_S, g_theta], axis=-2)
    g_bi = np.stack([(e_r + e_c) / SPEED_OF_LIGHT_M_S, g_theta], axis=-2)
    tau_mono, tau_bi, theta = np.broadcast_arrays(tau_mono, tau_bi, theta)
    return tau_mono, tau_bi, theta, g_mono, g_bi


def location_jacobians(targets_xy, radar_xy, coop_xy, broadside_rad):
    """Jacobians of (tau_mono, theta) and (tau_bi, theta) w.r.t. target location.

    Parameters
    ----------
    targets_xy : array_like, shape (F, K, 2) or (K, 2)
        Target positions, world frame, metres.
    radar_xy, coop_xy : array_like, shape (F, 2) or (2,)
        Receive array and cooperating transmitter positions, metres.
    broadside_rad : float or array_like (F,)
        Array broadside direction in the world frame (DOA = bearing - broadside).

    Returns
    -------
    jac_mono, jac_bi : ndarray, shape (F, K, 2, 2)
        Rows (tau [s], theta [rad]), columns (x, y): units s/m and rad/m.
    """
    _, _, _, g_mono, g_bi = _geometry(targets_xy, radar_xy, coop_xy, broadside_rad)
    return g_mono, g_bi


def _block_congruence(fim: np.ndarray, g: np.ndarray) -> np.ndarray:
    """G^T J G with block-diagonal G: (F, 2K, 2K), (F, K, 2, 2) -> (F, 2K, 2K)."""
    f, k = g.shape[:2]
    j5 = fim.reshape(f, k, 2, k, 2)
    out = np.einsum("fkai,fkalb,flbj->fkilj", g, j5, g)
    return out.reshape(f, 2 * k, 2 * k)


def location_fim(
    targets_xy, radar_xy, coop_xy, broadside_rad, amplitude, code,
    *,
    bandwidth_hz: float,
    num_antennas: int,
    noise_var,
    system: Literal["mono", "bi"],
) -> np.ndarray:
    """Location Fisher information of one system over all K targets.

    Parameters
    ----------
    targets_xy, radar_xy, coop_xy, broadside_rad
        As in :func:`location_jacobians`.
    amplitude : array_like, complex, shape (F, K) or (K,)
        Complex amplitudes of the chosen system.
    code : array_like, shape (L,) or (F, L)
        That system's spreading code.
    bandwidth_hz, num_antennas, noise_var
        As in :func:`param_fim`.
    system : {'mono', 'bi'}
        Which delay the system measures.

    Returns
    -------
    fim : ndarray, shape (F, 2K, 2K)
        ``G^T J G`` in target-major order ``[x_1, y_1, ..., x_K, y_K]``, m^-2,
        off-diagonal (inter-target) blocks included.
    """
    if system not in ("mono", "bi"):
        raise ValueError(f"system must be 'mono' or 'bi', got {system!r}")
    tau_m, tau_b, theta, g_m, g_b = _geometry(targets_xy, radar_xy, coop_xy, broadside_rad)
    tau, g = (tau_m, g_m) if system == "mono" else (tau_b, g_b)
    amp = _as_fk(amplitude, "amplitude", complex_ok=True)
    if amp.shape[1] != tau.shape[1] or amp.shape[0] not in (1, tau.shape[0]):
        raise ValueError(f"amplitude must have shape (F, {tau.shape[1]}), got {np.shape(amplitude)}")
    if np.any(np.abs(theta) >= np.pi / 2):
        raise ValueError(f"targets must lie in front of the array (|DOA| < pi/2), got DOA {theta}")
    fim = param_fim(
        tau, theta, np.broadcast_to(amp, tau.shape), code,
        bandwidth_hz=bandwidth_hz, num_antennas=num_antennas, noise_var=noise_var,
    )
    return _block_congruence(fim, g)


def location_crb(
    targets_xy, radar_xy, coop_xy, broadside_rad, amp_mono, amp_bi, code_mono, code_bi,
    *,
    bandwidth_hz: float,
    num_antennas: int,
    noise_var_mono,
    noise_var_bi,
    system: Literal["mono", "bi", "joint"],
) -> np.ndarray:
    """CRB covariance of each target's world location.

    Parameters
    ----------
    targets_xy : array_like, shape (F, K, 2) or (K, 2)
        True target positions, metres.
    radar_xy, coop_xy : array_like, shape (F, 2) or (2,)
        Receive array and cooperating transmitter, metres.
    broadside_rad : float or array_like (F,)
        Array broadside direction, world frame.
    amp_mono, amp_bi : array_like, complex, shape (F, K) or (K,)
        Amplitudes alpha_k, beta_k. ``amp_bi``/``code_bi`` are unused for 'mono' and
        ``amp_mono``/``code_mono`` for 'bi'.
    code_mono, code_bi : array_like, shape (L,) or (F, L)
        Spreading codes (lengths may differ).
    bandwidth_hz : float
        Chip rate of both systems.
    num_antennas : int
        N.
    noise_var_mono, noise_var_bi : float or array_like (F,)
        Noise variance per sample of each system.
    system : {'mono', 'bi', 'joint'}
        'joint' adds the two location FIMs (independent noise, separate amplitudes).

    Returns
    -------
    crb : ndarray, shape (F, K, 2, 2)
        Diagonal (x, y) blocks of the inverse of the full 2K x 2K location FIM, m^2.
    """
    if system not in ("mono", "bi", "joint"):
        raise ValueError(f"system must be 'mono', 'bi' or 'joint', got {system!r}")
    common = dict(bandwidth_hz=bandwidth_hz, num_antennas=num_antennas)
    geo = (targets_xy, radar_xy, coop_xy, broadside_rad)
    fim = 0.0
    if system in ("mono", "joint"):
        fim = fim + location_fim(*geo, amp_mono, code_mono, noise_var=noise_var_mono,
                                 system="mono", **common)
    if system in ("bi", "joint"):
        fim = fim + location_fim(*geo, amp_bi, code_bi, noise_var=noise_var_bi,
                                 system="bi", **common)
    return _diag_blocks(_inv_sym(fim), fim.shape[-1] // 2)


def crb_trace(crb) -> np.ndarray:
    """Scalar bound on E|x_hat - x|^2: the trace of (..., 2, 2) blocks -> (...)."""
    crb = np.asarray(crb)
    if crb.ndim < 2 or crb.shape[-2:] != (2, 2):
        raise ValueError(f"crb must have shape (..., 2, 2), got {crb.shape}")
    return np.trace(crb, axis1=-2, axis2=-1)


class LocationBounds(NamedTuple):
    """Location CRBs of every target per system (:func:`system_location_bounds`), metres, (F, K) each.

    ``mono``, ``bi``, ``joint``: the absolute (world-frame) bounds, what ``err_m`` is
    compared with; ``rel_mono``, ``rel_bi``, ``rel_joint``: the relative (ego-frame)
    bounds, what ``err_rel_m`` is compared with. Without pose uncertainty the two agree.
    """

    mono: np.ndarray
    bi: np.ndarray
    joint: np.ndarray
    rel_mono: np.ndarray
    rel_bi: np.ndarray
    rel_joint: np.ndarray


def system_location_bounds(
    targets_xy, radar_xy, coops_xy, broadside_rad, amplitude, codes, visible,
    *,
    bandwidth_hz: float,
    num_antennas: int,
    noise_var,
    pose=None,
) -> LocationBounds:
    r"""Location CRBs of every target, mono-static, first bi-static system and all systems,
    with the pose and clock uncertainty as a Gaussian nuisance (hybrid bound), absolute and relative.

    Each system's bound treats every target that system sees as a nuisance (amplitudes
    unknown, inter-target terms included); the joint bound adds all systems' location
    Fisher information over the union of their targets.

    With ``pose``, the pose is a Gaussian nuisance common to the frame's targets (the ego's
    position and heading, each cooperator's position and clock; module docstring): the
    Bayesian bound over the targets' locations with it, at the true geometry. The relative
    bounds are those of the targets in the ego's true frame; the absolute ones on the map,
    where the cooperators' reports also inform the ego's pose.

    Parameters
    ----------
    targets_xy : array_like, shape (F, K, 2)
        True locations, metres; entries where no system sees the target are ignored.
    radar_xy : array_like, shape (F, 2)
    coops_xy : array_like, shape (F, S, 2)
        Cooperators' transmitters (true positions), S >= 1 (rows of frames without one are
        ignored).
    broadside_rad : array_like, shape (F,)
    amplitude : array_like, complex, shape (F, S + 1, K)
        True amplitudes per system (0: mono-static).
    codes : array_like, shape (F, S + 1, L)
        Each system's code.
    visible : array_like of bool, shape (F, S + 1, K)
        Which targets each system sees.
    bandwidth_hz, num_antennas, noise_var
        As in :func:`param_fim` (one noise variance for all systems: one receiver).
    pose : harness.scene.pose.PoseUncertainty, optional
        Spreads of the reported geometry and of every cooperator's clock (each cooperator
        with its own, independent errors); None or all zero: the bounds without pose
        uncertainty, absolute and relative equal.

    Returns
    -------
    LocationBounds
        ``sqrt(trace)`` of each target's 2x2 location bound, metres; NaN where the
        system(s) do not see the target (or the geometry is singular).
    """
    tx = np.array(targets_xy, dtype=float)
    vis = np.asarray(visible, dtype=bool)
    F, K = tx.shape[:2]
    amp = np.asarray(amplitude, dtype=complex)
    radar = np.broadcast_to(np.asarray(radar_xy, float), (F, 2))
    coops = np.asarray(coops_xy, dtype=float)
    anyv = vis.any(1)
    with_pose = pose is not None and not pose.is_zero
    # placeholder positions for unseen slots: distinct points ahead of the array (masked out)
    ahead = np.stack([10.0 + np.arange(K), np.zeros(K)], -1)
    b = np.broadcast_to(np.asarray(broadside_rad, float), (F,))
    dummy = radar[:, None] + ahead[None, :, :1] * np.stack([np.cos(b), np.sin(b)], -1)[:, None]
    tx = np.where(anyv[..., None], tx, dummy)
    fims = []
    n_bi = vis.shape[1] - 1
    for s in range(vis.shape[1]):
        coop = coops[:, max(s - 1, 0)]
        coop = np.where(np.isfinite(coop), coop, radar + 1.0)
        tau_m, tau_b, theta, g_m, g_b = _geometry(tx, radar, coop, b)
        tau, g = (tau_m, g_m) if s == 0 else (tau_b, g_b)
        pw = _code_power(codes[:, s])
        df = float(bandwidth_hz) / pw.shape[1]
        theta = np.clip(theta, -np.pi / 2 + 1e-6, np.pi / 2 - 1e-6)
        fim = _fim_nu_theta(tau * df, theta, np.where(vis[:, s], amp[:, s], 0), pw, _num_antennas(num_antennas),
                            singular="zero", mask=vis[:, s])
        scale = np.tile(np.array([df, 1.0]), K)
        fim = fim * scale[:, None] * scale[None, :] * (2.0 / float(noise_var))
        if with_pose:
            jac = _pose_jacobian(tx, radar, coop, g, s, n_bi)
            fims.append(np.einsum("fip,fij,fjq->fpq", jac, fim, jac, optimize=True))
        else:
            fims.append(_block_congruence(fim, g))
    if with_pose:
        return _pose_bounds(fims, vis, tx, radar, pose)

    def traces(fim, seen):
        # targets without information get a unit placeholder, then NaN
        d = np.repeat(~seen, 2, axis=1).astype(float)
        inv = _inv_sym(fim + d[:, :, None] * np.eye(2 * K))
        return crb_trace(_diag_blocks(inv, K))

    seen = (vis[:, 0], vis[:, 1], anyv)
    rel = [_root(traces(fim, v), v) for fim, v in zip((fims[0], fims[1], sum(fims)), seen)]
    return LocationBounds(*rel, *rel)


def _root(trace, seen):
    """``sqrt(trace)`` of the seen targets' bounds, NaN elsewhere and where singular."""
    out = np.sqrt(np.maximum(trace, 0.0))
    return np.where(seen & np.isfinite(out), out, np.nan)


def _pose_jacobian(tx, radar, coop, g, s: int, n_bi: int) -> np.ndarray:
    """d (tau_k, theta_k) of system s / d (targets, ego position, heading, each cooperator's position and clock).

    Shape (F, 2K, 2K + 3 + 3 n_bi); columns: x_1, y_1, ..., x_K, y_K, the ego's x, y and
    heading, then per cooperator x, y and clock offset; ``g`` (F, K, 2, 2) the system's
    Jacobian in the targets (:func:`_geometry`). Everything is a function of the true world
    geometry: the delays of the target and ego legs move with the ego, the DOA with the
    ego and its heading, a bi-static delay with its cooperator's position and clock.
    """
    F, K = tx.shape[:2]
    P = 2 * K + 3 + 3 * n_bi
    jac = np.zeros((F, K, 2, P))
    kk = np.arange(K)
    jac5 = jac[..., :2 * K].reshape(F, K, 2, K, 2)
    jac5[:, kk, :, kk, :] = np.moveaxis(g, 1, 0)
    jac[..., :2 * K] = jac5.reshape(F, K, 2, 2 * K)
    d_r = tx - radar[:, None]
    e_r = d_r / np.linalg.norm(d_r, axis=-1, keepdims=True)
    jac[:, :, 1, 2 * K:2 * K + 2] = -g[:, :, 1]  # the DOA: of x - e
    jac[:, :, 1, 2 * K + 2] = -1.0  # and less the heading
    if s == 0:
        jac[:, :, 0, 2 * K:2 * K + 2] = -g[:, :, 0]
    else:
        e_b = (coop - radar) / np.maximum(np.linalg.norm(coop - radar, axis=-1, keepdims=True), 1e-9)
        d_c = tx - coop[:, None]
        e_c = d_c / np.linalg.norm(d_c, axis=-1, keepdims=True)
        c = 2 * K + 3 + 3 * (s - 1)
        jac[:, :, 0, 2 * K:2 * K + 2] = (-e_r + e_b[:, None]) / SPEED_OF_LIGHT_M_S
        jac[:, :, 0, c:c + 2] = -(e_c + e_b[:, None]) / SPEED_OF_LIGHT_M_S
        jac[:, :, 0, c + 2] = 1.0
    return jac.reshape(F, 2 * K, P)


def _pose_bounds(fims, vis, tx, radar, pose) -> LocationBounds:
    """:class:`LocationBounds` with the pose as a Gaussian nuisance, from each system's FIM
    over (targets, ego pose, cooperators' positions and clocks) (:func:`_pose_jacobian`).

    The Bayesian information adds the pose prior (the ego's reported position and heading,
    each cooperator's reported position: ``s_p^2``, ``s_h^2``; each clock ``s_t^2``); a spread
    of 0 holds that parameter (a precision far above the data's). The world bound of target
    k is its block of the inverse; the relative bound is that of ``R(-h)(x_k - e)``, the
    target in the ego's frame.
    """
    F, K = tx.shape[:2]
    P = fims[0].shape[-1]
    n_bi = (P - 2 * K - 3) // 3
    var = np.array([pose.position_std_m**2] * 2 + [pose.heading_std_rad**2]
                   + [pose.position_std_m**2, pose.position_std_m**2, pose.clock_std_s**2] * n_bi)
    floor = np.array([1e-18] * 3 + [1e-18, 1e-18, 1e-36] * n_bi)  # m^2, rad^2, s^2: ~1e-9 of a bound
    prior = np.diag(np.concatenate([np.zeros(2 * K), 1.0 / (var + floor)]))
    d_r = tx - radar[:, None]
    rel_jac = np.zeros((F, K, 2, P))  # d R(-h)(x_k - e), in world-aligned axes
    kk = np.arange(K)
    rel_jac[:, kk, 0, 2 * kk] = 1.0
    rel_jac[:, kk, 1, 2 * kk + 1] = 1.0
    rel_jac[:, :, 0, 2 * K] = rel_jac[:, :, 1, 2 * K + 1] = -1.0
    rel_jac[:, :, :, 2 * K + 2] = -np.stack([-d_r[..., 1], d_r[..., 0]], -1)

    def bounds(fim, seen):
        unseen = np.concatenate([np.repeat(~seen, 2, axis=1), np.zeros((F, P - 2 * K), bool)], axis=1)
        inv = _inv_sym(fim + prior + unseen[:, :, None] * np.eye(P))
        world = crb_trace(_diag_blocks(inv[:, :2 * K, :2 * K], K))
        rel = np.einsum("fkap,fpq,fkaq->fk", rel_jac, inv, rel_jac, optimize=True)
        return _root(world, seen), _root(rel, seen)

    out = [bounds(fim, v) for fim, v in zip((fims[0], fims[1], sum(fims)), (vis[:, 0], vis[:, 1], vis.any(1)))]
    return LocationBounds(*(w for w, _ in out), *(r for _, r in out))


def system_location_crbs(
    targets_xy, radar_xy, coops_xy, broadside_rad, amplitude, codes, visible,
    *,
    bandwidth_hz: float,
    num_antennas: int,
    noise_var,
    pose=None,
    relative: bool = False,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Location CRB traces of every target: mono-static, first bi-static system, all systems.

    :func:`system_location_bounds` (same parameters), one frame of reference.

    Parameters
    ----------
    relative : bool
        The ego-frame bounds (``err_rel_m``'s) instead of the world-frame ones (``err_m``'s);
        the same without ``pose``.

    Returns
    -------
    mono, bi, joint : ndarray, shape (F, K)
        ``sqrt(trace)`` of each target's 2x2 location CRB, metres; NaN where the system(s)
        do not see the target (or the geometry is singular).
    """
    res = system_location_bounds(targets_xy, radar_xy, coops_xy, broadside_rad, amplitude, codes, visible,
                                 bandwidth_hz=bandwidth_hz, num_antennas=num_antennas, noise_var=noise_var,
                                 pose=pose)
    return (res.rel_mono, res.rel_bi, res.rel_joint) if relative else (res.mono, res.bi, res.joint)

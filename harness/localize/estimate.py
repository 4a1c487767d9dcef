"""Delay/DOA estimation: sequential 2-D FFT search (paper eqs. 19-26) and its off-grid refinement.

Both estimators work on a batch of F frames that share the target count K and process one
target index at a time, vectorized over frames.

Internally the parameters are normalised: ``nu = tau df`` (delay in cycles per frequency
bin, in [0, 1)) and ``u = sin(theta)`` (in (-1, 1]). In these units the matched filter of
eq. (20) on the de-spread matrix ``z[f, p, l] = conj(s[l]) y[f, p, l]`` is::

    G(nu, u) = sum_{p, l} z[p, l] exp(+j pi p u) exp(+j 2 pi l nu)

and a zero-padded 2-D FFT evaluates it on the grid (CONVENTIONS.md: the FFT computes
``exp(-j ...)`` sums, so FFT bin ``i_tau`` maps to ``nu = (M_tau - i_tau) / M_tau`` and bin
``i_theta`` to ``u = -2 f`` with ``f = i_theta / M_theta`` wrapped into [-1/2, 1/2)).

``fft`` is the paper's method: grid peak, least-squares amplitude of that one target,
successive cancellation. ``nomp`` adds the Newtonized-OMP steps of Mamandipoor, Ramasamy
and Madhow (IEEE TSP 2016) in 2-D: Newton steps on ``|G|^2`` from each grid peak, then,
after each detection, a joint re-fit of every target found so far (Levenberg-Marquardt on
all delays, angles and complex amplitudes; NOMP's cyclic refinement, done jointly so it
converges quadratically). With it a grid a few times oversampled serves as well as a fine
one.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
import scipy.fft

from harness.radar.waveform import code_spectrum

__all__ = ["Estimates", "estimate", "ESTIMATORS", "DEFAULT_GRID"]

EstimatorName = Literal["fft", "nomp"]
ESTIMATORS: tuple[str, ...] = ("fft", "nomp")
#: Default (M_tau, M_theta) per estimator: the paper's fine grid; for nomp about 3x oversampled
#: (L = 50, N = 10), which refines to the CRB as well as a fine grid does (README).
DEFAULT_GRID: dict[str, tuple[int, int]] = {"fft": (256, 256), "nomp": (128, 32)}


@dataclass(frozen=True)
class Estimates:
    """Per-target estimates of one system for F frames, strongest target first.

    Attributes
    ----------
    delay_s : ndarray, shape (F, K)
        Delays in seconds.
    doa_rad : ndarray, shape (F, K)
        DOAs in radians, in [-pi/2, pi/2].
    amplitude : ndarray of complex, shape (F, K)
        Least-squares complex amplitudes.
    noise_var : ndarray, shape (F,)
        Residual power per sample after removing the K targets (an estimate of sigma^2).
    """

    delay_s: np.ndarray
    doa_rad: np.ndarray
    amplitude: np.ndarray
    noise_var: np.ndarray


def _grid_to_params(idx_tau, idx_theta, m_tau: int, m_theta: int):
    nu = np.mod(m_tau - idx_tau, m_tau) / m_tau
    f = idx_theta / m_theta
    f = np.where(f >= 0.5, f - 1.0, f)
    return nu, -2.0 * f


def _wrap(nu, u):
    return np.mod(nu, 1.0), np.mod(u + 1.0, 2.0) - 1.0


class _Model:
    """Matched-filter algebra of one batch: de-spread data and index vectors."""

    def __init__(self, spectrum: np.ndarray, num_antennas: int, num_bins: int):
        self.w = np.abs(spectrum) ** 2  # (F or 1, L): |s_l|^2
        self.p = np.arange(num_antennas, dtype=float)
        self.l = np.arange(num_bins, dtype=float)
        self.norm = num_antennas * self.w.sum(-1)  # ||h||^2, (F or 1,)

    def phases(self, nu, u):
        """A_p = exp(j pi p u), B_l = exp(j 2 pi l nu): shapes (..., N), (..., L)."""
        return np.exp(1j * np.pi * self.p * u[..., None]), np.exp(2j * np.pi * self.l * nu[..., None])

    def matched(self, z, nu, u):
        """G(nu, u) for each frame, shape (F,)."""
        a, b = self.phases(nu, u)
        return np.einsum("fn,fnl,fl->f", a, z, b)

    def atom_z(self, nu, u):
        """De-spread unit-amplitude atom conj(s) h = w_l conj(A_p) conj(B_l), (F, N, L)."""
        a, b = self.phases(nu, u)
        return a.conj()[:, :, None] * (b.conj() * self.w)[:, None, :]

    def newton(self, z, nu, u, *, steps: int, max_step):
        """Newton ascent of |G|^2 from (nu, u), one target per frame, kept only where it improves."""
        two_pi_l = 2j * np.pi * self.l
        pi_p = 1j * np.pi * self.p
        dn_max, du_max = max_step
        for _ in range(steps):
            a, b = self.phases(nu, u)
            zb = z @ np.stack([b, b * two_pi_l, b * two_pi_l**2], -1)  # (F, N, 3)
            g = np.einsum("fn,fnk->fk", a, zb)  # G, G_nu, G_nunu
            gu = np.einsum("fn,fnk->fk", a * pi_p, zb[..., :2])  # G_u, G_unu
            guu = np.einsum("fn,fn->f", a * pi_p**2, zb[..., 0])
            G, Gn, Gnn = g[:, 0], g[:, 1], g[:, 2]
            Gu, Gun = gu[:, 0], gu[:, 1]
            cg = G.conj()
            grad_n = 2 * np.real(cg * Gn)
            grad_u = 2 * np.real(cg * Gu)
            h_nn = 2 * np.real(np.abs(Gn) ** 2 + cg * Gnn)
            h_uu = 2 * np.real(np.abs(Gu) ** 2 + cg * guu)
            h_nu = 2 * np.real(Gn.conj() * Gu + cg * Gun)
            det = h_nn * h_uu - h_nu**2
            concave = (det > 0) & (h_nn < 0)
            safe = np.where(concave, det, 1.0)
            step_n = -(h_uu * grad_n - h_nu * grad_u) / safe
            step_u = -(-h_nu * grad_n + h_nn * grad_u) / safe
            step_n = np.where(concave, np.clip(step_n, -dn_max, dn_max), 0.0)
            step_u = np.where(concave, np.clip(step_u, -du_max, du_max), 0.0)
            nu_new, u_new = _wrap(nu + step_n, u + step_u)
            better = np.abs(self.matched(z, nu_new, u_new)) > np.abs(G)
            nu = np.where(better, nu_new, nu)
            u = np.where(better, u_new, u)
        return nu, u

    def atoms(self, nu, u, weight):
        """K atoms per frame, conj(A_p) conj(B_l) weight_l, (F, K, N, L).

        ``weight`` is ``w = |s|^2`` for de-spread atoms and ``s`` for observation-domain ones.
        """
        a, b = self.phases(nu, u)
        return a.conj()[..., :, None] * (b.conj() * weight[:, None, :])[..., None, :]

    def joint_refine(self, y, spectrum, nu, u, amp, *, iterations: int):
        """Levenberg-Marquardt on all K targets at once: min ||y - sum_k a_k h_k(nu_k, u_k)||^2.

        The real parameters per target are (Re a, Im a, nu, u). Every Jacobian column is
        ``c p^mp l^ml h_k`` for small powers (mp, ml), so the normal matrix factors into
        antenna sums times frequency sums (O(K^2 (N + L)) per frame) and only the gradient
        touches the data. Converges quadratically where cyclic single-target passes crawl.
        """
        F, K = nu.shape
        p, l = self.p, self.l
        w = np.broadcast_to(self.w, (F, len(l)))
        mp = np.array([0, 0, 0, 1])  # columns: Re a, Im a, d/dnu, d/du
        ml = np.array([0, 0, 1, 0])

        def residual(nu, u, amp):
            a, b = self.phases(nu, u)
            return y - np.einsum("fk,fkn,fkl->fnl", amp, a.conj(), b.conj() * spectrum[:, None, :])

        r = residual(nu, u, amp)
        cost = np.sum(np.abs(r) ** 2, axis=(1, 2))
        lam = np.full(F, 1e-3)
        eye = np.eye(4 * K)
        for _ in range(iterations):
            a, b = self.phases(nu, u)  # (F, K, N), (F, K, L)
            ap = np.stack([np.einsum("fkn,fjn->fkj", a * p**m, a.conj()) for m in range(3)])
            bl = np.stack([np.einsum("fkl,fjl->fkj", b * (w * l**m)[:, None, :], b.conj()) for m in range(3)])
            gamma = np.stack([np.ones_like(amp), 1j * np.ones_like(amp), -2j * np.pi * amp, -1j * np.pi * amp], 1)
            prod = ap[mp[:, None] + mp[None, :]] * bl[ml[:, None] + ml[None, :]]  # (4, 4, F, K, K)
            gram = gamma.conj()[:, :, :, None, None] * np.transpose(prod, (2, 0, 3, 1, 4)) * gamma[:, None, None, :, :]
            normal = gram.real.reshape(F, 4 * K, 4 * K)
            zr = spectrum.conj()[:, None, :] * r
            t = zr @ np.concatenate([np.swapaxes(b, 1, 2), np.swapaxes(b * l, 1, 2)], axis=2)  # (F, N, 2K)
            q00 = np.einsum("fkn,fnk->fk", a, t[..., :K])
            q01 = np.einsum("fkn,fnk->fk", a, t[..., K:])
            q10 = np.einsum("fkn,fnk->fk", a * p, t[..., :K])
            grad = np.real(gamma.conj() * np.stack([q00, q00, q01, q10], 1)).reshape(F, 4 * K)
            diag = np.diagonal(normal, axis1=1, axis2=2)
            # Marquardt scaling, plus a tiny ridge for degenerate columns (a zero amplitude)
            damped = normal + (lam[:, None] * diag + 1e-12 * diag.max(1, keepdims=True) + 1e-300)[:, :, None] * eye
            step = np.linalg.solve(damped, grad[..., None])[..., 0].reshape(F, 4, K)
            amp_new = amp + step[:, 0] + 1j * step[:, 1]
            nu_new, u_new = _wrap(nu + step[:, 2], u + step[:, 3])
            r_new = residual(nu_new, u_new, amp_new)
            cost_new = np.sum(np.abs(r_new) ** 2, axis=(1, 2))
            ok = cost_new < cost
            nu, u = np.where(ok[:, None], nu_new, nu), np.where(ok[:, None], u_new, u)
            amp = np.where(ok[:, None], amp_new, amp)
            r = np.where(ok[:, None, None], r_new, r)
            cost = np.where(ok, cost_new, cost)
            lam = np.where(ok, lam / 10, lam * 10)
        return nu, u, amp, r

    def gram(self, nu, u):
        """Atom Gram matrix h_i^H h_j for K atoms per frame, (F, K, K)."""
        dn = nu[:, :, None] - nu[:, None, :]
        du = u[:, :, None] - u[:, None, :]
        sp = np.exp(1j * np.pi * du[..., None] * self.p).sum(-1)
        sl = (np.exp(2j * np.pi * dn[..., None] * self.l) * self.w[:, None, None, :]).sum(-1)
        return sp * sl


def estimate(
    y,
    code,
    *,
    bandwidth_hz: float,
    num_targets: int,
    method: EstimatorName = "nomp",
    grid: tuple[int, int] | None = None,
    newton_steps: int = 3,
    joint_iterations: int = 2,
    final_iterations: int = 2,
    workers: int | None = None,
) -> Estimates:
    """Estimate K delays, DOAs and amplitudes per frame by successive cancellation.

    Parameters
    ----------
    y : array_like, complex, shape (F, N, L) or (N, L)
        Frequency-domain observations (eq. 7 or 12).
    code : array_like, shape (L,) or (F, L)
        Time-domain spreading code(s) of the transmitter.
    bandwidth_hz : float
        Chip rate in Hz; ``df = bandwidth_hz / L``.
    num_targets : int
        K, the number of targets to extract (>= 0).
    method : {"fft", "nomp"}
        ``"fft"``: the paper's on-grid sequential estimator. ``"nomp"``: with Newton
        refinement of each detection and a joint re-fit of all detected targets.
    grid : (M_tau, M_theta), optional
        FFT sizes over delay and angle; at least (L, N). Default :data:`DEFAULT_GRID`.
    newton_steps : int
        Newton iterations per refinement (``nomp``).
    joint_iterations : int
        Levenberg-Marquardt iterations on all targets detected so far, after each new
        detection (``nomp``).
    final_iterations : int
        Extra iterations once all K targets are detected (``nomp``).
    workers : int, optional
        Passed to :func:`scipy.fft.fft2`.

    Returns
    -------
    Estimates
        Arrays of shape (F, K) (F = 1 for a 2-D input), sorted by decreasing ``|amplitude|``.
    """
    y = np.asarray(y)
    if y.ndim == 2:
        y = y[None]
    if y.ndim != 3 or not np.iscomplexobj(y) and not np.isrealobj(y):
        raise ValueError(f"y must have shape (F, N, L), got {y.shape}")
    F, N, L = y.shape
    code = np.asarray(code)
    if code.shape not in ((L,), (F, L)):
        raise ValueError(f"code must have shape ({L},) or ({F}, {L}) to match y {y.shape}, got {code.shape}")
    if method not in ESTIMATORS:
        raise ValueError(f"method must be one of {ESTIMATORS}, got {method!r}")
    if int(num_targets) != num_targets or num_targets < 0:
        raise ValueError(f"num_targets must be a non-negative integer, got {num_targets}")
    K = int(num_targets)
    m_tau, m_theta = DEFAULT_GRID[method] if grid is None else (int(grid[0]), int(grid[1]))
    if m_tau < L or m_theta < N:
        raise ValueError(f"grid (M_tau, M_theta) must be at least (L, N) = ({L}, {N}), got {(m_tau, m_theta)}")
    df = bandwidth_hz / L

    spectrum = code_spectrum(code)
    spectrum = spectrum if spectrum.ndim == 2 else spectrum[None]
    model = _Model(spectrum, N, L)
    z_full = spectrum.conj()[:, None, :] * y  # de-spread data, eq. (20) matrix Y (transposed)
    z = z_full.copy()  # residual, de-spread
    nu = np.zeros((F, K))
    u = np.zeros((F, K))
    amp = np.zeros((F, K), dtype=complex)
    max_step = (1.0 / m_tau, 2.0 / m_theta)  # one grid cell: stay in the peak's basin
    refine = method == "nomp"

    r = y
    for k in range(K):
        spec = scipy.fft.fft2(z, s=(m_theta, m_tau), axes=(1, 2), workers=workers)
        flat = np.argmax(np.abs(spec).reshape(F, -1), axis=1)
        i_theta, i_tau = np.divmod(flat, m_tau)
        nu[:, k], u[:, k] = _grid_to_params(i_tau, i_theta, m_tau, m_theta)
        if refine:
            nu[:, k], u[:, k] = model.newton(z, nu[:, k], u[:, k], steps=newton_steps, max_step=max_step)
        amp[:, k] = model.matched(z, nu[:, k], u[:, k]) / model.norm
        if refine:
            # Re-fit every target found so far against the others before looking for the
            # next: a strong target biased by an undetected neighbour would otherwise leave
            # a residual peak stronger than a weak target (NOMP's cyclic step, done jointly).
            n_iter = joint_iterations + (final_iterations if k == K - 1 else 0)
            nu[:, : k + 1], u[:, : k + 1], amp[:, : k + 1], r = model.joint_refine(
                y, spectrum, nu[:, : k + 1], u[:, : k + 1], amp[:, : k + 1], iterations=n_iter)
            z = spectrum.conj()[:, None, :] * r
        else:
            z = z - amp[:, k, None, None] * model.atom_z(nu[:, k], u[:, k])
    if not refine:
        # Residual in the observation domain: r = y - sum_k a_k h_k.
        r = y - np.einsum("fk,fknl->fnl", amp, model.atoms(nu, u, spectrum))
    dof = max(N * L - 2 * K, 1)
    noise_var = np.sum(np.abs(r) ** 2, axis=(1, 2)) / dof

    order = np.argsort(-np.abs(amp), axis=1, kind="stable")
    take = lambda x: np.take_along_axis(x, order, axis=1)  # noqa: E731
    return Estimates(
        delay_s=take(nu) / df,
        doa_rad=np.arcsin(np.clip(take(u), -1.0, 1.0)),
        amplitude=take(amp),
        noise_var=noise_var,
    )


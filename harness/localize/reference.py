"""A literal, unoptimized transcription of the paper's estimator (eqs. 19-26), one frame.

Each successive-cancellation step de-spreads the residual, takes a full double-precision
2-D FFT of it on the (M_tau, M_theta) grid, reads the peak through eqs. (21)-(22) (0-based
indices, CONVENTIONS.md), fits the amplitude by least squares and subtracts the target.
It is the test oracle of :func:`harness.localize.estimate.estimate` with ``method="fft"``
(which gets the same peaks from one single-precision FFT and rank-1 updates) and the
"straightforward per-frame implementation" baseline of ``harness bench``.
"""

from __future__ import annotations

import numpy as np

from harness.localize.estimate import Estimates

__all__ = ["paper_estimate_literal"]


def paper_estimate_literal(y, code, *, bandwidth_hz: float, num_targets: int,
                           grid: tuple[int, int] = (256, 256)) -> Estimates:
    """The paper's sequential 2-D FFT estimator for one frame, as written.

    Parameters
    ----------
    y : array_like, complex, shape (N, L)
        One frame of frequency-domain observations.
    code : array_like, shape (L,)
        Time-domain +-1 code.
    bandwidth_hz : float
    num_targets : int
    grid : (M_tau, M_theta)

    Returns
    -------
    Estimates
        Shapes (1, K), in detection order (strongest first).
    """
    y = np.asarray(y, dtype=complex)
    N, L = y.shape
    m_tau, m_theta = grid
    df = bandwidth_hz / L
    s = np.fft.fft(np.asarray(code, float)) / np.sqrt(L)
    p, l = np.arange(N), np.arange(L)
    r = y.copy()
    taus, thetas, amps = [], [], []
    for _ in range(num_targets):
        Y = np.conj(s)[None, :] * r  # eq. (20)'s matrix, antennas x bins
        G = np.fft.fft2(Y, s=(m_theta, m_tau))
        v, u = np.unravel_index(np.argmax(np.abs(G)), G.shape)
        tau = ((m_tau - u) % m_tau) / (m_tau * df)  # eq. (21), 0-based
        kappa = v - m_theta / 2
        # eq. (22); its sign(0) = 0 would put endfire (kappa = 0) at broadside: take +pi/2
        theta = (np.sign(kappa) or 1.0) * np.arcsin(2 * (m_theta / 2 - abs(kappa)) / m_theta)
        h = np.exp(-1j * np.pi * p * np.sin(theta))[:, None] * (np.exp(-2j * np.pi * l * tau * df) * s)[None, :]
        a = np.vdot(h, r) / np.vdot(h, h)  # least squares amplitude
        r = r - a * h  # successive cancellation
        taus.append(tau)
        thetas.append(theta)
        amps.append(a)
    noise = np.sum(np.abs(r) ** 2) / max(N * L - 2 * num_targets, 1)
    return Estimates(np.array([taus]), np.array([thetas]), np.array([amps]), np.array([noise]))

"""PMCW frequency-domain observations, paper eqs. (1)-(14).

For frame f, antenna p (0-based) and frequency bin l (0-based) (CONVENTIONS.md)::

    y[f, p, l] = sum_k a[f, k] exp(-j pi p sin(theta[f, k])) exp(-j 2 pi l tau[f, k] df) s[f, l]
                 + n[f, p, l]

with ``s`` the unitary DFT of the +-1 code and ``n`` circular complex Gaussian noise of
variance ``noise_var`` per sample. The same function serves the mono-static system
(``tau`` round-trip, code of Vehicle 1) and the bi-static one (``tau`` relative to the direct
path, code of Vehicle 2). Padded targets are expressed by a zero amplitude.
"""

from __future__ import annotations

import numpy as np

from harness.radar.waveform import code_spectrum

__all__ = ["atoms", "observe", "noise_var_for_snr", "cis_powers", "weighted_grams"]


def cis_powers(x, n: int) -> np.ndarray:
    """``exp(j m x)`` for ``m = 0 .. n-1``, shape ``x.shape + (n,)``: steering and delay phase vectors.

    Repeated multiplication by ``exp(j x)`` costs one complex product per entry where
    ``np.exp`` costs a complex exponential (six times slower); the phase error grows as
    ``m eps``, below 1e-13 rad for the sizes used here.
    """
    if int(n) != n or n < 1:
        raise ValueError(f"n must be a positive integer, got {n}")
    n = int(n)
    x = np.asarray(x, dtype=float)
    if n > 16:
        # m = q r + s: exp(j m x) = exp(j q r x) exp(j s x) from two short recurrences and
        # one vectorized outer product; numpy's cumprod is a scalar loop, 4x slower at n = 50.
        r = next((d for d in range(int(np.sqrt(n)), 1, -1) if n % d == 0), int(np.ceil(np.sqrt(n))))
        lo = cis_powers(x, r)
        hi = cis_powers(r * x, -(-n // r))
        out = (hi[..., :, None] * lo[..., None, :]).reshape(x.shape + (-1,))
        return out if out.shape[-1] == n else np.ascontiguousarray(out[..., :n])
    out = np.empty(x.shape + (n,), dtype=complex)
    out[..., 0] = 1.0
    if n > 1:
        step = out[..., 1:]
        np.cos(x, out=step.real[..., 0])
        np.sin(x, out=step.imag[..., 0])
        step[...] = step[..., :1]
        np.cumprod(step, axis=-1, out=step)
    return out


def weighted_grams(x, weights, right=None) -> np.ndarray:
    """``out[f, m, i, j] = sum_k weights[f, m, k] x[f, i, k] conj(right[f, j, k])``, shape (F, M, K, J).

    Inner products of phase vectors (antenna or bin index ``k``) under M weightings at once,
    e.g. the powers ``(pi p)^m`` of a derivative: one batched product ``(F, M K, n) @ (F, n, J)``.
    ``x`` (F, K, n) complex, ``weights`` (M, n) or (F or 1, M, n) real, ``right`` (F, J, n)
    (default ``x``).
    """
    right = x if right is None else right
    F, K, n = x.shape
    weights = np.asarray(weights)
    M = weights.shape[-2]
    left = (x[:, None] * weights[..., :, None, :]).reshape(F, M * K, n)
    return (left @ np.swapaxes(right.conj(), 1, 2)).reshape(F, M, K, -1)


def _frames_targets(x, name: str) -> np.ndarray:
    x = np.asarray(x)
    if x.ndim != 2:
        raise ValueError(f"{name} must have shape (F, K), got {x.shape}")
    return x


def atoms(delay_s, doa, spectrum, *, bandwidth_hz: float, num_antennas: int) -> np.ndarray:
    """Noise-free unit-amplitude responses ``h(tau, theta)`` (eq. 9) for each target.

    Parameters
    ----------
    delay_s, doa : array_like, shape (F, K)
        Delays in seconds and DOAs in radians.
    spectrum : array_like, shape (L,) or (F, L)
        Frequency-domain code ``s`` (see :func:`~harness.radar.waveform.code_spectrum`).
    bandwidth_hz : float
        Chip rate; ``df = bandwidth_hz / L``.
    num_antennas : int
        ULA size N.

    Returns
    -------
    ndarray of complex128, shape (F, K, N, L)
    """
    delay_s = _frames_targets(delay_s, "delay_s").astype(float)
    doa = _frames_targets(doa, "doa").astype(float)
    spectrum = np.asarray(spectrum)
    L = spectrum.shape[-1]
    df = bandwidth_hz / L
    p = np.arange(num_antennas)
    l = np.arange(L)
    steer = np.exp(-1j * np.pi * p * np.sin(doa)[..., None])  # (F, K, N)
    ramp = np.exp(-2j * np.pi * l * (delay_s * df)[..., None])  # (F, K, L)
    s = spectrum if spectrum.ndim == 2 else spectrum[None, :]
    return steer[..., :, None] * (ramp * s[:, None, :])[..., None, :]


def noise_var_for_snr(amplitude, snr_db) -> np.ndarray:
    """Noise variance giving ``|a_1|^2 / sigma^2 = SNR`` (eq. 30) for the strongest target.

    Parameters
    ----------
    amplitude : array_like, shape (F, K)
    snr_db : float or array_like, shape (F,)

    Returns
    -------
    ndarray, shape (F,)
    """
    amplitude = _frames_targets(amplitude, "amplitude")
    peak = np.max(np.abs(amplitude) ** 2, axis=-1)
    return peak / 10.0 ** (np.asarray(snr_db, dtype=float) / 10.0)


def observe(
    delay_s,
    doa,
    amplitude,
    code,
    *,
    bandwidth_hz: float,
    num_antennas: int,
    noise_var,
    rng: np.random.Generator,
) -> np.ndarray:
    """Simulate frequency-domain observations of K targets for F frames.

    Parameters
    ----------
    delay_s : array_like, shape (F, K)
        Target delays in seconds (mono: eq. 1, bi-static: eq. 2). Values beyond
        ``L / bandwidth_hz`` alias cyclically.
    doa : array_like, shape (F, K)
        DOAs in radians in the radar frame.
    amplitude : array_like, shape (F, K), complex
        Complex target amplitudes; zero for padded targets.
    code : array_like, shape (L,) or (F, L)
        Time-domain +-1 spreading code(s).
    bandwidth_hz : float
        Chip rate in Hz.
    num_antennas : int
        ULA size N.
    noise_var : float or array_like, shape (F,)
        Noise variance sigma^2 per complex sample; 0 gives noise-free data.
    rng : numpy.random.Generator
        Source of the noise.

    Returns
    -------
    y : ndarray of complex128, shape (F, N, L)
        Frequency-domain samples, eq. (7) / (12) stacked over antennas.
    """
    delay_s = _frames_targets(delay_s, "delay_s")
    doa = _frames_targets(doa, "doa")
    amplitude = _frames_targets(amplitude, "amplitude")
    if not (delay_s.shape == doa.shape == amplitude.shape):
        raise ValueError(
            f"delay_s, doa and amplitude must share shape (F, K), got "
            f"{delay_s.shape}, {doa.shape}, {amplitude.shape}"
        )
    code = np.asarray(code)
    if code.ndim not in (1, 2) or (code.ndim == 2 and code.shape[0] != delay_s.shape[0]):
        raise ValueError(f"code must have shape (L,) or (F, L) with F={delay_s.shape[0]}, got {code.shape}")
    if not (np.isfinite(bandwidth_hz) and bandwidth_hz > 0):
        raise ValueError(f"bandwidth_hz must be positive, got {bandwidth_hz}")
    if int(num_antennas) != num_antennas or num_antennas < 1:
        raise ValueError(f"num_antennas must be a positive integer, got {num_antennas}")
    F = delay_s.shape[0]
    noise_var = np.broadcast_to(np.asarray(noise_var, dtype=float), (F,))
    if np.any(~np.isfinite(noise_var)) or np.any(noise_var < 0):
        raise ValueError(f"noise_var must be finite and >= 0, got {noise_var}")
    spectrum = code_spectrum(code)
    L = spectrum.shape[-1]
    h = atoms(delay_s, doa, spectrum, bandwidth_hz=bandwidth_hz, num_antennas=num_antennas)
    y = np.einsum("fk,fknl->fnl", amplitude.astype(complex), h)
    std = np.sqrt(noise_var / 2.0)[:, None, None]
    noise = rng.standard_normal((F, num_antennas, L)) + 1j * rng.standard_normal((F, num_antennas, L))
    return y + std * noise

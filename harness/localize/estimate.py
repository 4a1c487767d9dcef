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
successive cancellation. ``nomp`` follows the Newtonized OMP of Mamandipoor, Ramasamy and
Madhow (IEEE TSP 2016) in 2-D: each grid peak is placed between the cells by a parabola
through its neighbours, and after each detection every target found so far is re-fit
jointly (Levenberg-Marquardt on all delays, angles and complex amplitudes; NOMP's Newton
and cyclic refinement steps, done jointly so they converge quadratically). With it a grid
a few times oversampled serves as well as a fine one. (Newton steps on each new peak
before the joint fit, as in NOMP, left the bench's MSE unchanged once the start was
interpolated, and took 14 % of the time.)
"""

from __future__ import annotations

import math
import os
import time
from concurrent.futures import Executor
from dataclasses import dataclass
from functools import partial
from typing import Literal

import numpy as np
import scipy.fft

from harness.localize.detect import DEFAULT_PFA, peak_statistic, search_threshold
from harness.localize.parallel import map_blocks, peak_rss_mb, resolve_threads
from harness.radar.signal import cis_powers, weighted_grams
from harness.radar.waveform import code_spectrum

__all__ = ["Estimates", "estimate", "ESTIMATORS", "DETECTIONS", "DEFAULT_GRID", "default_grid", "DEFAULT_MAX_TARGETS",
           "FRAME_BLOCK", "CFAR_BLOCK", "fit_group_frames", "block_frames"]

EstimatorName = Literal["fft", "nomp"]
ESTIMATORS: tuple[str, ...] = ("fft", "nomp")
DetectionName = Literal["known", "cfar"]
DETECTIONS: tuple[str, ...] = ("known", "cfar")
#: Default cap on the detections per frame and system (``detection="cfar"``): above the most
#: echoes a frame holds in the shipped scenarios, the vehicles beyond ``max_range_m`` that
#: fold into the window included (they are detections too, dropped only once located):
#: ``junction`` (170 deg field of view) has 14 in the median frame, 34 at the 99th
#: percentile and 38 at most. A cap of 20 stopped a fifth of its joint searches early
#: (coop Pd 0.945 there, 0.958 with a cap of 32); a frame pays only for what it detects.
DEFAULT_MAX_TARGETS = 40
#: Default (M_tau, M_theta) per estimator: the paper's fine grid; for nomp about 3x oversampled
#: (L = 50, N = 10), which refines to the CRB as well as a fine grid does (README); the joint
#: estimator's search (harness.localize.direct) about 2x: its peaks are only starts, placed
#: between cells and tested at the interpolated location, then refined.
DEFAULT_GRID: dict[str, tuple[int, int]] = {"fft": (256, 256), "nomp": (128, 32), "direct": (96, 24)}
#: The (L, N) the default grids are sized for (the paper's code length and array).
GRID_REFERENCE = (50, 10)
#: Frames processed together: a block's arrays (a few MB) stay in cache, and results do not
#: depend on it (every step is per frame).
FRAME_BLOCK = 256
#: Grid cells searched at a time (:func:`_grid_peaks`): 512 KiB of single-precision grid.
GRID_CELLS = 2**16


def default_grid(method: str, num_bins: int, num_antennas: int) -> tuple[int, int]:
    """The search grid (M_tau, M_theta) an estimator uses when none is given, for L bins and N antennas.

    :data:`DEFAULT_GRID` wherever it covers (L, N), as for every code and array it was chosen for.
    An axis it does not cover is scaled by the power of two that keeps the oversampling the
    default has at :data:`GRID_REFERENCE` (nomp, L = 256: 128 x 8 = 1024 delay cells, 4x).
    """
    if method not in DEFAULT_GRID:
        raise ValueError(f"method must be one of {tuple(DEFAULT_GRID)}, got {method!r}")
    out = []
    for cells, size, ref in zip(DEFAULT_GRID[method], (int(num_bins), int(num_antennas)), GRID_REFERENCE):
        if size < 1:
            raise ValueError(f"num_bins and num_antennas must be positive, got {(num_bins, num_antennas)}")
        out.append(cells if cells >= size else cells * 2 ** math.ceil(math.log2(size / ref)))
    return out[0], out[1]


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
    count : ndarray of int, shape (F,), optional
        Targets detected per frame (``detection="cfar"``); entries beyond a frame's count
        are NaN (delay, DOA) and 0 (amplitude). None: every frame has all K.
    """

    delay_s: np.ndarray
    doa_rad: np.ndarray
    amplitude: np.ndarray
    noise_var: np.ndarray
    count: np.ndarray | None = None

    @property
    def counts(self) -> np.ndarray:
        """Targets per frame, (F,): :attr:`count`, or K for every frame."""
        F, K = self.delay_s.shape
        return np.full(F, K, dtype=np.int64) if self.count is None else np.asarray(self.count)


def _grid_to_params(idx_tau, idx_theta, m_tau: int, m_theta: int):
    nu = np.mod(m_tau - idx_tau, m_tau) / m_tau
    f = idx_theta / m_theta
    f = np.where(f >= 0.5, f - 1.0, f)
    return nu, -2.0 * f


#: Frames per block of a CFAR search at most (:func:`block_frames`): its counts are mostly far
#: below the cap, and its fits go in groups of bounded memory (:func:`_refine`).
CFAR_BLOCK = 512
#: Bytes of normal matrices one joint fit holds at a time (:func:`fit_group_frames`).
FIT_BYTES = 48 * 2**20


def fit_group_frames(unknowns: int) -> int:
    """Frames whose joint fit of ``unknowns`` real parameters each stays within :data:`FIT_BYTES`.

    A fit holds about four copies of each frame's dense normal matrix (the assembly, its square
    form, the solve's), 8 bytes an entry.
    """
    return max(1, FIT_BYTES // (32 * int(unknowns) ** 2))


def block_frames(num_targets: int, *, detection: str = "known") -> int:
    """Frames per block for K targets: :data:`FRAME_BLOCK`, fewer where K is large.

    A block's working set grows as K^2 per frame (the (4 K)^2 normal matrices of the joint
    fit and their solve): one 256-frame block peaks at 24, 39, 97 and 319 MiB for K = 4, 10,
    20 and 40 (tracemalloc). ``FRAME_BLOCK (14 / K)^2`` frames (at least 16) keep a block
    near 50 MiB beyond K = 14, so two threads of crowded frames stay far from a gigabyte;
    at those K a frame costs milliseconds, so smaller blocks cost no speed.

    With ``detection="cfar"`` K is only the cap: the block is :data:`CFAR_BLOCK` frames and
    its fits are grouped by memory instead (rush_hour's mono-static and bi-static frames, one
    process: 1,031 frames/s in blocks of 125, 1,453 in blocks of 512).
    """
    if detection == "cfar":
        return CFAR_BLOCK
    return int(max(16, min(FRAME_BLOCK, FRAME_BLOCK * 196 // max(int(num_targets), 1) ** 2)))


def _refine(model, z, yy, nu, u, amp, *, phases, prev=None, **kw):
    """``model.joint_refine`` in groups of frames whose normal matrices stay within
    :data:`FIT_BYTES`; every step is per frame, so the groups change nothing but the memory."""
    F, K = nu.shape
    step = fit_group_frames(4 * K)
    if F <= step:
        return model.joint_refine(z, yy, nu, u, amp, phases=phases, prev=prev, **kw)
    parts = []
    for i in range(0, F, step):
        sl = slice(i, i + step)
        parts.append(model.take(np.arange(F)[sl]).joint_refine(
            z[sl], yy[sl], nu[sl], u[sl], amp[sl], phases=tuple(x[sl] for x in phases),
            prev=None if prev is None else tuple(x[sl] for x in prev), **kw))
    out = [np.concatenate(x) for x in zip(*(p[:5] for p in parts))]
    return (*out, tuple(np.concatenate(x) for x in zip(*(p[5] for p in parts))))


def _peak_offsets(vals):
    """Sub-cell offsets of grid peaks: a parabola through each peak and its neighbours per axis.

    ``vals`` (F, 5) holds ``|G|`` at the peak cell, then at its two neighbours along theta
    and its two along tau (lower index first). Returns the offsets in cells along theta
    and tau (F,), in [-1/2, 1/2].
    """
    c, lo, hi = vals[:, 0], vals[:, 1::2], vals[:, 2::2]
    curv = lo - 2 * c[:, None] + hi  # < 0 at a strict peak; no offset where it is not
    d = np.clip(0.5 * (lo - hi) / np.where(curv < 0, curv, -np.inf), -0.5, 0.5)
    return d[:, 0], d[:, 1]


def _wrap(nu, u):
    return np.mod(nu, 1.0), np.mod(u + 1.0, 2.0) - 1.0


def _grid_spectrum(z, m_tau: int, m_theta: int, workers) -> np.ndarray:
    """Zero-padded 2-D FFT of de-spread data in single precision, shape (F, M_theta, M_tau).

    The paper's method keeps it and takes its peak as the on-grid estimate (the refined
    path searches chunks instead, :func:`_grid_peaks`). Single precision can move that peak
    only between two cells equal to ~1e-7. The axes
    are padded and transformed one at a time, so the delay FFT runs on N rows, not M_theta.
    """
    F, N, L = z.shape
    rows = np.zeros((F, N, m_tau), dtype=np.complex64)
    rows[..., :L] = z
    rows = scipy.fft.fft(rows, axis=2, overwrite_x=True, workers=workers)
    grid = np.zeros((F, m_theta, m_tau), dtype=np.complex64)
    grid[:, :N] = rows
    return scipy.fft.fft(grid, axis=1, overwrite_x=True, workers=workers)


def angle_dft(num_antennas: int, m_theta: int) -> np.ndarray:
    """The zero-padded DFT over the antennas as a matrix, (M_theta, N) complex64.

    ``angle_dft(N, M) @ x`` is ``scipy.fft.fft(x, n=M, axis=-2)`` for x (..., N, M_tau): with
    N antennas far fewer than M_theta angle cells, one small matrix product per frame beats
    the FFT along the strided antenna axis (2.6x at N = 10, M = 32, 128 delay cells: 12.6
    against 32.2 us a frame, one thread, delay FFT included).
    """
    k = np.arange(m_theta)[:, None] * np.arange(num_antennas)[None, :]
    return np.exp(-2j * np.pi * (k % m_theta) / m_theta).astype(np.complex64)


def grid_fft(z, m_tau: int, dft: np.ndarray, workers=None) -> np.ndarray:
    """Zero-padded 2-D DFT of de-spread data ``z`` (F, N, L) in single precision, (F, M_theta, M_tau).

    The delay FFT runs on the N antenna rows, the angle transform is the matrix ``dft``
    (:func:`angle_dft`).
    """
    g = scipy.fft.fft(z.astype(np.complex64, copy=False), n=m_tau, axis=2, workers=workers)
    return np.matmul(dft, g)


def _grid_peaks(z, m_tau: int, m_theta: int, workers):
    """Peak of ``|G|`` on the zero-padded grid of each frame, with its sub-cell offsets.

    The grid is only searched, never kept: it is computed for a few frames at a time, so
    that each chunk's grid stays in the core's cache (the whole block's grid would not).
    Returns the peak cells ``i_theta``, ``i_tau`` (F,) and the offsets of the peak
    interpolated between neighbouring cells (:func:`_peak_offsets`), in cells.
    """
    F = len(z)
    chunk = max(1, GRID_CELLS // (m_tau * m_theta))
    dft = angle_dft(z.shape[1], m_theta)
    flat = np.empty(F, dtype=np.intp)
    vals = np.empty((F, 5), dtype=np.float32)
    for s in range(0, F, chunk):
        # single precision: only the peak's cell and its offset (to ~1e-6 of a cell) are used,
        # as the start of the joint fit
        mag = np.abs(grid_fft(z[s : s + chunk], m_tau, dft, workers)).reshape(-1, m_tau * m_theta)
        top = np.argmax(mag, axis=1)
        flat[s : s + chunk] = top
        vals[s : s + chunk] = np.take_along_axis(mag, _neighbours(top, m_tau, m_theta), axis=1)
    i_theta, i_tau = np.divmod(flat, m_tau)
    return i_theta, i_tau, *_peak_offsets(vals.astype(float))


def _neighbours(flat, m_tau: int, m_theta: int) -> np.ndarray:
    """Flat indices of grid cells ``flat`` (F,) and their four neighbours (both axes periodic), (F, 5)."""
    i_theta, i_tau = np.divmod(flat, m_tau)
    row = i_theta * m_tau
    return np.stack([flat, (row - m_tau) % (m_tau * m_theta) + i_tau, (row + m_tau) % (m_tau * m_theta) + i_tau,
                     row + (i_tau - 1) % m_tau, row + (i_tau + 1) % m_tau], axis=1)


def _remove_atom(spec, amp, a, bw) -> None:
    """Subtract atoms ``amp conj(A_p) conj(B_l) w_l`` from their grid spectrum, in place.

    The atom is separable, so its 2-D FFT is the outer product of two short 1-D FFTs:
    a rank-1 update (M_theta M_tau products) instead of a new FFT of the residual.
    ``spec`` (F, M_theta, M_tau), ``amp`` (F,), ``a`` (F, N), ``bw = conj(B) w`` (F, L).
    """
    _, m_theta, m_tau = spec.shape
    r_theta = scipy.fft.fft(a.conj() * amp[:, None], n=m_theta, axis=-1).astype(np.complex64)
    r_tau = scipy.fft.fft(bw, n=m_tau, axis=-1).astype(np.complex64)
    spec -= r_theta[:, :, None] * r_tau[:, None, :]


class _Model:
    """Matched-filter algebra of one batch: de-spread data and index vectors.

    Phase vectors ``A_p = exp(j pi p u)`` (antennas) and ``B_l = exp(j 2 pi l nu)``
    (frequency bins) are computed once per parameter value and passed around; every sum
    over antennas or bins is a batched matrix product.
    """

    def __init__(self, spectrum: np.ndarray, num_antennas: int, num_bins: int):
        self.s = spectrum  # (F or 1, L)
        self.w = np.abs(spectrum) ** 2  # (F or 1, L): |s_l|^2
        self.p = np.arange(num_antennas, dtype=float)
        self.l = np.arange(num_bins, dtype=float)
        self.norm = num_antennas * self.w.sum(-1)  # ||h||^2, (F or 1,)
        # Gram factor weights (pi p)^m and w_l (2 pi l)^m: the derivative scales folded in
        self._p_pow = (np.pi * self.p) ** np.arange(3)[:, None]  # (3, N)
        self._wl_pow = self.w[:, None, :] * (2 * np.pi * self.l) ** np.arange(3)[:, None]  # (F or 1, 3, L)
        self._l_pow = ((2 * np.pi * self.l[:, None]) ** np.arange(2)).astype(complex)  # (L, 2)

    def phases(self, nu, u):
        """A_p = exp(j pi p u), B_l = exp(j 2 pi l nu): shapes (..., N), (..., L)."""
        return cis_powers(np.pi * u, len(self.p)), cis_powers(2 * np.pi * nu, len(self.l))

    @staticmethod
    def matched(z, a, b):
        """G = sum_{p, l} A_p z[p, l] B_l for each frame, (F,); a (F, N), b (F, L)."""
        return (a[:, None, :] @ (z @ b[:, :, None]))[:, 0, 0]

    def atom_z(self, a, b):
        """De-spread unit-amplitude atom conj(s) h = w_l conj(A_p) conj(B_l), (F, N, L)."""
        return a.conj()[:, :, None] * (b.conj() * self.w)[:, None, :]

    def residual(self, y, amp, a, b):
        """y - sum_k amp_k h_k with h_k = conj(A_k) conj(B_k) s, (F, N, L); a (F, K, N), b (F, K, L)."""
        r = np.swapaxes(a.conj() * amp[..., None], 1, 2) @ (b.conj() * self.s[:, None, :])
        return np.subtract(y, r, out=r)  # in place: a fresh (F, N, L) array costs page faults

    def gram_factors(self, a, b):
        """Antenna and bin factors of atom inner products for powers 0, 1, 2, each (F, 3, K, K).

        ``ap[f, m, i, j] = sum_p (pi p)^m A_i conj(A_j)`` and ``bl[f, m, i, j] = sum_l
        (2 pi l)^m w_l B_i conj(B_j)``; the Gram matrix is ``h_i^H h_j = ap[:, 0] bl[:, 0]``.
        """
        return weighted_grams(a, self._p_pow), weighted_grams(b, self._wl_pow)

    def normal_matrix(self, amp, a, b) -> np.ndarray:
        """Gauss-Newton normal matrix ``Re(J^H J)`` of :meth:`joint_refine`, (F, 4 K, 4 K).

        Parameters are ordered type-major, ``(Re a_1..K, Im a_1..K, nu_1..K, u_1..K)``.
        """
        return self._normal(amp, *self.gram_factors(a, b))

    @staticmethod
    def _normal(amp, ap, bl) -> np.ndarray:
        """:meth:`normal_matrix` from the Gram factors ``ap``, ``bl`` of :meth:`gram_factors`."""
        F, K = amp.shape
        # Jacobian columns h_k, j h_k, -j a_k (2 pi l) h_k, -j a_k (pi p) h_k: three complex
        # column types, whose Gram blocks (products of the factors) give every real block.
        # Only the upper blocks are computed; the lower ones are their transposes.
        outer = amp.conj()[:, :, None] * amp[:, None, :]
        c00 = ap[:, 0] * bl[:, 0]
        x_n = ap[:, 0] * bl[:, 1] * amp[:, None, :]  # h_i^H (2 pi l) h_j a_j
        x_u = ap[:, 1] * bl[:, 0] * amp[:, None, :]
        out = np.empty((F, 4, K, 4, K))
        out[:, 0, :, 0] = out[:, 1, :, 1] = c00.real
        out[:, 1, :, 0] = c00.imag
        np.negative(c00.imag, out=out[:, 0, :, 1])
        out[:, 0, :, 2], out[:, 0, :, 3] = x_n.imag, x_u.imag  # Re(-j x) = Im x
        np.negative(x_n.real, out=out[:, 1, :, 2])
        np.negative(x_u.real, out=out[:, 1, :, 3])
        out[:, 2, :, 2] = (outer * (ap[:, 0] * bl[:, 2])).real
        out[:, 2, :, 3] = (outer * (ap[:, 1] * bl[:, 1])).real
        out[:, 3, :, 3] = (outer * (ap[:, 2] * bl[:, 0])).real
        for i, j in ((0, 2), (1, 2), (0, 3), (1, 3), (2, 3)):
            out[:, j, :, i] = np.swapaxes(out[:, i, :, j], 1, 2)
        return out.reshape(F, 4 * K, 4 * K)

    def take(self, idx) -> "_Model":
        """The model of frames ``idx`` (itself when all frames share one code)."""
        return self if len(self.s) == 1 else _Model(self.s[idx], len(self.p), len(self.l))

    def data_terms(self, z, a, b):
        """Data projections ``c^H y`` of the three Jacobian column types, (F, 3, K).

        ``[:, 0]`` holds ``h_k^H y``, ``[:, 1]`` ``((2 pi l) h_k)^H y`` and ``[:, 2]``
        ``((pi p) h_k)^H y``; ``z`` is the de-spread data, ``a`` (F, K, N), ``b`` (F, K, L).
        Each target's terms depend on its own phase vectors only.
        """
        F, K, _ = a.shape
        # Antenna sums first (one product for A and pi p A), then both bin sums at once.
        az = np.concatenate([a, a * (np.pi * self.p)], axis=1) @ z  # (F, 2K, L)
        az.reshape(F, 2, K, -1)[...] *= b[:, None]
        qy = az @ self._l_pow  # (F, 2K, 2)
        return np.stack([qy[:, :K, 0], qy[:, :K, 1], qy[:, K:, 0]], axis=1)

    @staticmethod
    def residual_terms(yy, amp, ap, bl, qy):
        """``q = c^H r`` (F, 3, K) and the cost ``||r||^2`` (F,) from data and Gram terms (:meth:`point`)."""
        # Gram terms (c^H h_j) amp_j for the three column types, in one product
        gram = np.stack([ap[:, 0] * bl[:, 0], ap[:, 0] * bl[:, 1], ap[:, 1] * bl[:, 0]], axis=1)
        g_amp = (gram @ amp[:, None, :, None])[..., 0]  # (F, 3, K)
        ca = amp.conj()
        cost = yy - 2 * np.einsum("fk,fk->f", ca, qy[:, 0]).real + np.einsum("fk,fk->f", ca, g_amp[:, 0]).real
        return qy - g_amp, cost

    def point(self, z, yy, nu, u, amp, *, phases=None):
        """What one LM step needs at (nu, u, amp), without forming the (F, N, L) residual.

        With ``r = y - sum_j amp_j h_j``, every data term is a projection of the de-spread
        data ``z`` minus a Gram term: ``c^H r = c^H y - sum_j (c^H h_j) amp_j`` for the
        Jacobian columns c, and ``||r||^2 = ||y||^2 - 2 Re(amp^H H^H y) + amp^H G amp``.
        One (F, 2 K, N) x (F, N, L) product per step touches the data, where an explicit
        residual costs two, a subtraction and a copy. The cost loses digits to cancellation
        (~1e-16 ||y||^2 absolute), far below the noise power of any noisy frame; it only
        decides whether a step is accepted.

        ``phases = (a, b)`` at (nu, u), if known, are not computed again.
        Returns ``(a, b, ap, bl, qy, q, cost)``: the phase vectors, the Gram factors, the
        data terms (:meth:`data_terms`), ``q`` (F, 3, K) holding ``h_k^H r``,
        ``((2 pi l) h_k)^H r`` and ``((pi p) h_k)^H r``, and the cost (F,).
        """
        a, b = self.phases(nu, u) if phases is None else phases
        ap, bl = self.gram_factors(a, b)
        qy = self.data_terms(z, a, b)
        return (a, b, ap, bl, qy, *self.residual_terms(yy, amp, ap, bl, qy))

    def extend(self, z, yy, amp, a, b, prev):
        """:meth:`point` of n targets from that of the first n0 < n at the same parameters.

        ``prev = (ap, bl, qy)`` of the first n0 (:meth:`point`); ``a``, ``b`` the phase
        vectors of all n. The data terms of a target and the Gram factors of a pair do not
        depend on the others, so only the new targets' terms and their columns of Gram
        factors are computed (the factors are Hermitian: ``ap[m, j, i] = conj(ap[m, i, j])``).
        """
        ap0, bl0, qy0 = prev
        F, n, _ = a.shape
        n0 = qy0.shape[-1]
        new_a, new_b = a[:, n0:], b[:, n0:]
        # Columns n0.. of the factors: sum_p (pi p)^m A_i conj(A_j), sum_l (2 pi l)^m w_l B_i conj(B_j)
        cols_ap = weighted_grams(a, self._p_pow, new_a)
        cols_bl = weighted_grams(b, self._wl_pow, new_b)
        out = []
        for old, cols in ((ap0, cols_ap), (bl0, cols_bl)):
            full = np.empty((F, 3, n, n), dtype=complex)
            full[:, :, :n0, :n0] = old
            full[:, :, :, n0:] = cols
            full[:, :, n0:, :n0] = np.swapaxes(cols[:, :, :n0], 2, 3).conj()
            out.append(full)
        ap, bl = out
        qy = np.concatenate([qy0, self.data_terms(z, new_a, new_b)], axis=2)
        return (a, b, ap, bl, qy, *self.residual_terms(yy, amp, ap, bl, qy))

    def lm_step(self, z, yy, nu, u, amp, a, b, ap, bl, qy, q, cost, lam, *, rtol: float = 0.0):
        """One Levenberg-Marquardt step of :meth:`joint_refine` on every frame given.

        A frame whose step the Gauss-Newton model predicts to lower the cost by at most
        ``rtol`` (relative), taken undamped or nearly (``lam <= 1e-3``), has converged: its
        step is not evaluated and its state stays.

        The state is ``(nu, u, amp)``, :meth:`point` there, and the damping ``lam``.
        Returns the new state, the relative cost decrease per frame (0 where the step was
        rejected or not taken) and the converged frames.
        """
        F, K = nu.shape
        # Re(column^H r) for the columns h, j h, -j a (2 pi l) h, -j a (pi p) h
        grad = np.concatenate(
            [q[:, 0].real, q[:, 0].imag, -(amp.conj() * q[:, 1]).imag, -(amp.conj() * q[:, 2]).imag], axis=1
        )
        damped = self._normal(amp, ap, bl)
        diag = np.diagonal(damped, axis1=1, axis2=2).copy()
        # Marquardt scaling, plus a tiny ridge for degenerate columns (a zero amplitude),
        # added in place on the diagonal
        damped.reshape(F, -1)[:, :: 4 * K + 1] += lam[:, None] * diag + 1e-12 * diag.max(1, keepdims=True) + 1e-300
        step = np.linalg.solve(damped, grad[..., None])[..., 0]
        # Model decrease ||r||^2 - ||r - J d||^2 = 2 g.d - d.H d = g.d + lam d.D d
        predicted = np.einsum("fi,fi->f", grad, step) + lam * np.einsum("fi,fi,fi->f", diag, step, step)
        converged = (predicted <= rtol * np.abs(cost)) & (lam <= 1e-3)
        step = step.reshape(F, 4, K)
        amp_new = amp + step[:, 0] + 1j * step[:, 1]
        nu_new, u_new = _wrap(nu + step[:, 2], u + step[:, 3])
        idx = np.flatnonzero(~converged)
        state = [nu, u, amp, a, b, ap, bl, qy, q, cost, lam]
        decrease = np.zeros(F)
        if idx.size == 0:
            return state, decrease, converged
        if idx.size < F:  # evaluate only the frames still moving
            sub = self.take(idx).lm_step_eval(z[idx], yy[idx], nu_new[idx], u_new[idx], amp_new[idx],
                                              predicted[idx], *(x[idx] for x in state))
            state = [x.copy() for x in state]
            for x, x_sub in zip(state, sub[0]):
                x[idx] = x_sub
            decrease[idx] = sub[1]
            return state, decrease, converged
        new_state, decrease = self.lm_step_eval(z, yy, nu_new, u_new, amp_new, predicted, *state)
        return new_state, decrease, converged

    def lm_step_eval(self, z, yy, nu_new, u_new, amp_new, predicted, *state):
        """Evaluate a proposed step; accept where it lowers the cost.

        Damping update: x10 after a rejected step; after an accepted one, by the gain ratio
        rho = actual / predicted decrease, ``max(1/3, 1 - (2 rho - 1)^3)`` (Nielsen 1999).
        """
        *old, cost, lam = state
        *new, cost_new = (nu_new, u_new, amp_new, *self.point(z, yy, nu_new, u_new, amp_new))
        ok = cost_new < cost
        decrease = np.where(ok, (cost - cost_new) / np.maximum(np.abs(cost), np.finfo(float).tiny), 0.0)
        kept = [np.where(ok.reshape((-1,) + (1,) * (x.ndim - 1)), x_new, x) for x_new, x in zip(new, old)]
        rho = (cost - cost_new) / np.maximum(predicted, np.finfo(float).tiny)
        shrink = np.maximum(1 / 3, 1 - (2 * np.clip(rho, 0.0, 1.0) - 1) ** 3)
        return [*kept, np.where(ok, cost_new, cost), np.where(ok, lam * shrink, lam * 10)], decrease

    def joint_refine(self, z, yy, nu, u, amp, *, iterations: int, max_iterations: int = 0, rtol: float = 1e-5,
                     phases=None, prev=None):
        """Levenberg-Marquardt on all K targets at once: min ||y - sum_k a_k h_k(nu_k, u_k)||^2.

        The real parameters per target are (Re a, Im a, nu, u). Every Jacobian column is
        ``c p^mp l^ml h_k`` for small powers (mp, ml), so the normal matrix factors into
        antenna sums times frequency sums (O(K^2 (N + L)) per frame) and only the gradient
        touches the data (:meth:`point`). Converges quadratically where cyclic
        single-target passes crawl.

        Every frame takes ``iterations`` steps; up to ``max_iterations`` in all, a frame goes
        on until a step is accepted that lowers the cost by less than ``rtol`` (relative; a
        rejected step raises the damping and tries again), or until the Gauss-Newton model
        predicts its next (lightly damped) step to do so: that step is then not evaluated,
        which saves the confirming evaluation of most frames (a third of all evaluations at
        the paper's setup, with locations within 0.5 mm of the evaluated steps'). Near the
        optimum the cost is ~ sigma^2 N L, so a 1e-5 decrease is a step of about
        sqrt(1e-5 N L) ~ 0.07 CRB standard deviations, and LM converges quadratically from
        there. Close targets make
        the fit slow (many small accepted steps), which is why the count adapts per frame.
        Each frame's steps depend only on its own data, so the results do not depend on the
        other frames of the batch.

        ``z`` is the de-spread data ``conj(s) y`` and ``yy`` its power ``||y||^2`` (F,).
        ``phases = (a, b)`` of the starting point saves computing them; with them, ``prev``
        (the last element of a previous call's result, for the first K - 1 targets at
        these parameters) saves all but the new target's terms (:meth:`extend`).

        Returns the refined (nu, u, amp), their phase vectors (a, b) and ``(ap, bl, qy)``
        there, for ``prev`` of the next call.
        """
        F, K = nu.shape
        if phases is None or prev is None:
            start = self.point(z, yy, nu, u, amp, phases=phases)
        else:
            start = self.extend(z, yy, amp, *phases, prev)
        state = [nu, u, amp, *start, np.full(F, 1e-3)]
        going = np.ones(F, dtype=bool)
        for it in range(max(iterations, max_iterations)):
            if it < iterations:
                state, decrease, converged = self.lm_step(z, yy, *state, rtol=rtol)
                going &= ~converged & ((decrease > rtol) | (decrease == 0.0))
                continue
            idx = np.flatnonzero(going)
            if idx.size == 0:
                break
            # Only the frames still converging take the step (a fraction, typically).
            sub, decrease, converged = self.take(idx).lm_step(z[idx], yy[idx], *(x[idx] for x in state),
                                                              rtol=rtol)
            for x, x_sub in zip(state, sub):
                x[idx] = x_sub
            going[idx] = ~converged & ((decrease > rtol) | (decrease == 0.0))
        nu, u, amp, a, b, ap, bl, qy = state[:8]
        return nu, u, amp, a, b, (ap, bl, qy)


def _power(x) -> np.ndarray:
    """sum |x|^2 over all but the first axis, for complex x (a dot product, no |x| array)."""
    v = np.ascontiguousarray(x).view(float).reshape(x.shape[0], -1)
    return np.einsum("fi,fi->f", v, v)


def detection_count(detection, *, num_targets, pfa, max_targets) -> tuple[bool, int]:
    """Check an estimator's detection options; returns (whether it is ``"cfar"``, K to extract or cap at)."""
    if detection not in DETECTIONS:
        raise ValueError(f"detection must be one of {DETECTIONS}, got {detection!r}")
    cfar = detection == "cfar"
    if cfar:
        if int(max_targets) != max_targets or max_targets < 1:
            raise ValueError(f"max_targets must be a positive integer, got {max_targets}")
        if not 0 < pfa <= 0.1:
            raise ValueError(f"pfa must be in (0, 0.1], got {pfa}")
        return True, int(max_targets)
    if num_targets is None or int(num_targets) != num_targets or num_targets < 0:
        raise ValueError(f"num_targets must be a non-negative integer, got {num_targets}")
    return False, int(num_targets)


def estimate(
    y,
    code,
    *,
    bandwidth_hz: float,
    num_targets: int | None = None,
    method: EstimatorName = "nomp",
    grid: tuple[int, int] | None = None,
    detection: DetectionName = "known",
    pfa: float = DEFAULT_PFA,
    max_targets: int = DEFAULT_MAX_TARGETS,
    joint_iterations: int = 1,
    final_iterations: int = 1,
    max_joint_iterations: int = 20,
    max_iterations: int = 30,
    workers: int | None = None,
    executor: Executor | None = None,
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
    num_targets : int, optional
        K, the number of targets to extract (>= 0), for ``detection="known"``.
    method : {"fft", "nomp"}
        ``"fft"``: the paper's on-grid sequential estimator. ``"nomp"``: each detection
        interpolated between grid cells, then a joint re-fit of all detected targets.
    grid : (M_tau, M_theta), optional
        FFT sizes over delay and angle; at least (L, N). Default :data:`DEFAULT_GRID`.
    detection : {"known", "cfar"}
        ``"known"``: extract exactly ``num_targets``. ``"cfar"``: stop each frame's loop at
        the first peak whose statistic (:mod:`harness.localize.detect`: ``|G|^2`` over the
        atom norm and the residual's power, so no noise level is needed) is below the
        threshold that gives a noise-only frame a detection with probability ``pfa``, or
        after ``max_targets``.
    pfa : float
        Per-frame false-alarm probability of ``"cfar"``, in (0, 0.1].
    max_targets : int
        Cap on the detections per frame of ``"cfar"`` (>= 1).
    joint_iterations : int
        Levenberg-Marquardt iterations on all targets detected so far, after each new
        detection (``nomp``).
    final_iterations : int
        Extra iterations once all K targets are detected (``nomp``).
    max_joint_iterations, max_iterations : int
        Caps on the iterations of the fits after each detection and of the final fit:
        frames not yet converged go on up to them (``nomp``; see ``_Model.joint_refine``).
    workers : int, optional
        Threads over blocks of :func:`block_frames` frames (a single block passes it to
        :mod:`scipy.fft` instead); negative values count back from the number of CPUs as in
        :mod:`scipy.fft`. Default: all CPUs. Results do not depend on it.
    executor : concurrent.futures.Executor, optional
        Runs the blocks instead of threads, e.g. :func:`harness.localize.parallel.process_pool`
        (threads gain little here: the GIL, see :mod:`harness.localize.parallel`).

    Returns
    -------
    Estimates
        Arrays of shape (F, K) (F = 1 for a 2-D input), sorted by decreasing ``|amplitude|``;
        with ``"cfar"``, K = ``max_targets`` and ``count`` says how many are detections.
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
    cfar, K = detection_count(detection, num_targets=num_targets, pfa=pfa, max_targets=max_targets)
    m_tau, m_theta = default_grid(method, L, N) if grid is None else (int(grid[0]), int(grid[1]))
    if m_tau < L or m_theta < N:
        raise ValueError(f"grid (M_tau, M_theta) must be at least (L, N) = ({L}, {N}), got {(m_tau, m_theta)}")
    df = bandwidth_hz / L

    y = y.astype(complex, copy=False)
    spectrum = code_spectrum(code)
    spectrum = spectrum if spectrum.ndim == 2 else spectrum[None]
    opts = dict(num_targets=K, refine=method == "nomp", grid=(m_tau, m_theta),
                joint_iterations=joint_iterations, final_iterations=final_iterations,
                max_joint_iterations=max_joint_iterations, max_iterations=max_iterations,
                pfa=float(pfa) if cfar else None)
    blk = block_frames(K, detection="cfar" if cfar else "known")
    items = [(y[i : i + blk], spectrum if len(spectrum) == 1 else spectrum[i : i + blk]) for i in range(0, F, blk)]
    # Blocks of frames whose working set stays in cache run faster than one pass over all
    # F. Every step is per frame, so the results depend on neither the block size nor
    # where the blocks run.
    threads = 1 if executor is not None else resolve_threads(workers, len(items))
    # Where blocks run side by side, each FFT runs on one thread.
    fft_workers = 1 if executor is not None or threads > 1 else workers
    parts = map_blocks(partial(_sequential_block, dict(opts, fft_workers=fft_workers)), items, executor=executor,
                       threads=threads)
    nu, u, amp, power, count = (np.concatenate(x) for x in zip(*parts))
    dof = np.maximum(N * L - 2 * count, 1)
    order = np.argsort(-np.abs(amp), axis=1, kind="stable")  # undetected slots (amplitude 0) last
    take = lambda x: np.take_along_axis(x, order, axis=1)  # noqa: E731
    return Estimates(
        delay_s=take(nu) / df,
        doa_rad=np.arcsin(np.clip(take(u), -1.0, 1.0)),
        amplitude=take(amp),
        noise_var=power / dof,
        count=count if cfar else None,
    )


def estimate_task(fixed: dict, item):
    """:func:`estimate` of ``item = (y, code, K)`` with options ``fixed``, for a worker process.

    Returns the estimates and the worker's report ``(pid, peak RSS MiB, seconds)``.
    """
    t0 = time.perf_counter()
    y, code, k = item
    est = estimate(y, code, num_targets=k, workers=1, **fixed)  # k is ignored by detection="cfar"
    return est, (os.getpid(), peak_rss_mb(), time.perf_counter() - t0)


def _sequential_block(opts: dict, item):
    """:func:`_sequential` (or :func:`_sequential_cfar`) on ``item = (y, spectrum)``: a picklable task."""
    opts = dict(opts)
    pfa = opts.pop("pfa")
    if pfa is not None:
        return _sequential_cfar(*item, pfa=pfa, **opts)
    nu, u, amp, power = _sequential(*item, **opts)
    return nu, u, amp, power, np.full(len(nu), opts["num_targets"], dtype=np.int64)


def _sequential(y, spectrum, *, num_targets, refine, grid, joint_iterations, final_iterations,
                max_joint_iterations, max_iterations,
                fft_workers):
    """Successive detection and cancellation on one block of frames.

    Returns (nu, u, amp) of shape (F, K) in detection order and the residual power (F,).
    """
    F, N, L = y.shape
    K = num_targets
    m_tau, m_theta = grid
    model = _Model(spectrum, N, L)
    z = spectrum.conj()[:, None, :] * y  # residual, de-spread: eq. (20) matrix Y (transposed)
    nu = np.zeros((F, K))
    u = np.zeros((F, K))
    amp = np.zeros((F, K), dtype=complex)
    a = np.zeros((F, K, N), dtype=complex)  # phase vectors of each target's current estimate
    b = np.zeros((F, K, L), dtype=complex)

    # The paper's method keeps its grid and subtracts each detection from it (a rank-1 update
    # costs less than a 256 x 256 FFT); the refined path searches small grids of the residual.
    spec = None if refine else _grid_spectrum(z, m_tau, m_theta, fft_workers)
    z0, yy, fit = z, _power(y), None  # the data, for the joint fits; the last fit's terms
    for k in range(K):
        if refine:
            i_theta, i_tau, d_theta, d_tau = _grid_peaks(z, m_tau, m_theta, fft_workers)
            nu[:, k], u[:, k] = _grid_to_params(i_tau + d_tau, i_theta + d_theta, m_tau, m_theta)
        else:
            flat = np.argmax(np.abs(spec).reshape(F, -1), axis=1)
            i_theta, i_tau = np.divmod(flat, m_tau)
            nu[:, k], u[:, k] = _grid_to_params(i_tau, i_theta, m_tau, m_theta)
        a[:, k], b[:, k] = model.phases(nu[:, k], u[:, k])
        amp[:, k] = model.matched(z, a[:, k], b[:, k]) / model.norm
        n = k + 1
        # The first of several detections is only cancelled, at its interpolated position: the
        # joint fit after the second refines both.
        if not refine or (n == 1 and K > 1):
            z = z - amp[:, k, None, None] * model.atom_z(a[:, k], b[:, k])
            if spec is not None and n < K:
                _remove_atom(spec, amp[:, k], a[:, k], b[:, k].conj() * model.w)
            continue
        # Re-fit every target found so far against the others before looking for the next:
        # a strong target biased by an undetected neighbour would otherwise leave a residual
        # peak stronger than a weak target (NOMP's cyclic step, done jointly).
        last = n == K
        nu[:, :n], u[:, :n], amp[:, :n], a[:, :n], b[:, :n], fit = model.joint_refine(
            z0, yy, nu[:, :n], u[:, :n], amp[:, :n],
            iterations=joint_iterations + (final_iterations if last else 0),
            max_iterations=max_iterations if last else max_joint_iterations,
            phases=(a[:, :n], b[:, :n]), prev=fit,
        )
        r = model.residual(y, amp[:, :n], a[:, :n], b[:, :n])
        if last:
            return nu, u, amp, _power(r)  # exact, not the fit's expanded cost
        z = spectrum.conj()[:, None, :] * r
    return nu, u, amp, _power(model.residual(y, amp, a, b))


def _sequential_cfar(y, spectrum, *, num_targets, refine, grid, joint_iterations, final_iterations,
                     max_joint_iterations, max_iterations, fft_workers, pfa):
    """:func:`_sequential` with the CFAR stopping rule, up to ``num_targets`` detections.

    Each frame stops at the first candidate peak whose statistic (:func:`detect.peak_statistic`
    of ``|G|^2``, the atom norm and the residual power before the candidate is removed) is
    below its threshold (:func:`detect.search_threshold`). Only frames still searching take the
    next step, and every step is per frame, so a frame's result does not depend on the others.
    The refined path re-fits each frame jointly after each detection (capped by
    ``max_joint_iterations``) and once more when it stops (``final_iterations``, capped by
    ``max_iterations``), as the last fit of the known-K loop. Unlike that loop it also fits
    the first detection before the next test: the interpolated peak alone leaves a residual
    of a strong target well above the threshold (a false second detection next to it, seen
    in single-target frames above ~30 dB).

    Returns (nu, u, amp) of shape (F, num_targets) in detection order (NaN, NaN, 0 beyond a
    frame's count), the residual power (F,) and the counts (F,).
    """
    F, N, L = y.shape
    K = num_targets
    m_tau, m_theta = grid
    model = _Model(spectrum, N, L)
    eta = search_threshold(pfa, weights=model.w, num_antennas=N, grid=grid, interpolated=refine, noise_dof=N * L)
    eta = np.broadcast_to(eta, (F,))
    nu = np.full((F, K), np.nan)
    u = np.full((F, K), np.nan)
    amp = np.zeros((F, K), dtype=complex)
    a = np.zeros((F, K, N), dtype=complex)
    b = np.zeros((F, K, L), dtype=complex)
    count = np.zeros(F, dtype=np.int64)
    yy = _power(y)
    power = yy.copy()  # residual power of each frame's current residual
    z = spectrum.conj()[:, None, :] * y  # residual, de-spread, of the frames in `act`
    spec = None if refine else _grid_spectrum(z, m_tau, m_theta, fft_workers)
    act = np.arange(F)  # frames still searching, ascending
    fit = None  # the last joint fit's terms, rows of `act`
    norm = np.broadcast_to(model.norm, (F,))

    def final_fit(idx, n):
        """Refit frames ``idx`` (all with ``n`` targets) as the known-K loop's last fit, in place."""
        if not refine or n == 0:
            return
        sub = model.take(idx)
        res = _refine(sub, z_data(idx), yy[idx], nu[idx, :n], u[idx, :n], amp[idx, :n],
                               iterations=joint_iterations + final_iterations, max_iterations=max_iterations,
                               phases=(a[idx, :n], b[idx, :n]))
        nu[idx, :n], u[idx, :n], amp[idx, :n], a[idx, :n], b[idx, :n], _ = res
        power[idx] = _power(sub.residual(y[idx], amp[idx, :n], a[idx, :n], b[idx, :n]))

    spec_all = spectrum.conj()[:, None, :]

    def z_data(idx):
        return (spec_all if len(spec_all) == 1 else spec_all[idx]) * y[idx]

    for k in range(K):
        sub = model.take(act)
        if refine:
            i_theta, i_tau, d_theta, d_tau = _grid_peaks(z, m_tau, m_theta, fft_workers)
            cand = _grid_to_params(i_tau + d_tau, i_theta + d_theta, m_tau, m_theta)
        else:
            flat = np.argmax(np.abs(spec).reshape(len(act), -1), axis=1)
            i_theta, i_tau = np.divmod(flat, m_tau)
            cand = _grid_to_params(i_tau, i_theta, m_tau, m_theta)
        ca, cb = sub.phases(*cand)
        g = sub.matched(z, ca, cb)
        fitted = k if not refine else 2 * k
        stat = peak_statistic(np.abs(g) ** 2, norm[act], power[act] / (N * L - fitted))
        hit = stat > eta[act]
        keep = np.flatnonzero(hit)
        if keep.size < hit.size:
            final_fit(act[~hit], k)  # frames that stop here: their k targets get the last fit
            act = act[keep]
            if act.size == 0:
                break
            z, g, ca, cb, cand = z[keep], g[keep], ca[keep], cb[keep], (cand[0][keep], cand[1][keep])
            if spec is not None:
                spec = spec[keep]
            if fit is not None:
                fit = tuple(x[keep] for x in fit)
            sub = model.take(act)
        nu[act, k], u[act, k] = cand
        a[act, k], b[act, k] = ca, cb
        amp[act, k] = g / sub.norm
        count[act] = k + 1
        n = k + 1
        if not refine:
            # on-grid: cancel it; LS amplitude, so the residual power drops by |G|^2 / ||h||^2 exactly
            z = z - amp[act, k, None, None] * sub.atom_z(ca, cb)
            power[act] = power[act] - np.abs(g) ** 2 / norm[act]
            if spec is not None:
                _remove_atom(spec, amp[act, k], ca, cb.conj() * sub.w)
            continue
        zd = z_data(act)
        nu[act, :n], u[act, :n], amp[act, :n], a[act, :n], b[act, :n], fit = _refine(
            sub, zd, yy[act], nu[act, :n], u[act, :n], amp[act, :n], iterations=joint_iterations,
            max_iterations=max_joint_iterations, phases=(a[act, :n], b[act, :n]), prev=fit,
        )
        r = sub.residual(y[act], amp[act, :n], a[act, :n], b[act, :n])
        power[act] = _power(r)
        z = (spectrum.conj()[:, None, :] if len(spectrum) == 1 else spectrum[act].conj()[:, None, :]) * r
    else:
        final_fit(act, K)  # frames that reached the cap
    return nu, u, amp, power, count

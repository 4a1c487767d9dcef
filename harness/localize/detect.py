"""CFAR stopping rule of the successive-cancellation loops: thresholds, noise estimate, decision.

Every estimator's loop asks, frame by frame, whether the strongest peak left in its residual
is a target. This module answers with pure functions over arrays with a leading frame axis.

The statistic (what the caller passes)
--------------------------------------
At step k the caller has a residual ``r`` (complex, the y-domain samples of eq. 7 or 12
minus the k targets found so far; ``n`` complex samples per frame, ``n = N L`` for one
system) and the candidate peak: the atom ``h`` (unit amplitude, y-domain, e.g. ``conj(A_p)
conj(B_l) s_l``) at the searched maximum of ``|h^H r|``. It passes::

    stat = |h^H r|^2 / (||h||^2 * sigma_hat^2),   sigma_hat^2 = noise_power(r, fitted=...)

:func:`noise_power` is ``||r||^2 / (n - fitted)``: the residual power, the candidate's own
energy included. ``stat`` is homogeneous of degree 0 in the data, so scaling a frame by any
constant changes no decision. For the delay/DOA estimators, ``|h^H r|`` is the matched
filter ``|G|`` of :mod:`harness.localize.estimate` and ``||h||^2 = N sum_l |s_l|^2``.
:func:`peak_statistic` forms ``stat`` from these pieces.

The threshold (what the caller gets)
------------------------------------
:func:`search_threshold` returns, per frame, ``eta`` with ``P(max over the search of stat >
eta | noise only) = pfa``; :func:`is_detection` is ``stat > eta``. The first step of a
noise-only frame then detects something with probability ``pfa`` (the Pfa of CONVENTIONS.md:
per frame, per system, over the whole search); later steps reuse the same ``eta``.

How ``eta`` is computed (no Monte Carlo at run time)
----------------------------------------------------
1. *Known noise, continuous search.* With ``sigma`` known, ``stat`` is a chi-square field
   with ``dof`` real degrees of freedom (``dof = 2``: one complex matched filter; ``dof = 2 S``
   for S such fields summed, each normalised to unit mean per complex dof) over the search
   domain, in units of ``chi2 / 2``. The expected Euler characteristic of its excursion set
   (Adler & Taylor 2007; chi-square EC densities of Worsley 1994) approximates the
   exceedance to exponentially small relative error at small ``pfa``::

       P(max > T) ~ sum_j L_j rho_j(2 T),  j = 0, 1, 2,

   with the Lipschitz-Killing curvatures ``lkc = (L_0, L_1, L_2)`` of the domain in the
   field's metric (:func:`exceedance`). The delay/DOA search runs over a torus (``nu = tau
   df`` in [0, 1), ``u = sin theta`` in [-1, 1), both periodic), so ``L_0 = L_1 = 0`` and
   ``L_2 = area * sqrt(det Lambda) = 2 (pi sigma_p) (2 pi sigma_l)``, where ``sigma_p^2 =
   (N^2 - 1) / 12`` is the variance of the antenna index and ``sigma_l^2`` the variance of
   the bin index weighted by the code's power spectrum ``w_l = |s_l|^2`` (per frame: each
   random code has its own) (:func:`torus_lkc`). For L = 50, N = 10 and ``pfa = 1e-3`` this
   is about 13x the number of cells of the critically sampled grid (``N L``), the factor
   by which a continuous search finds higher noise peaks.
2. *A grid instead of the continuum.* A grid cell lies at a uniform offset ``delta`` (in
   cells, per axis) from each noise peak, and near a high peak the field follows the
   correlation function (Slepian model): the grid sees ``T |rho(delta)|^2``, ``|rho|^2 =
   |rho_l|^2 |rho_p|^2`` the separable correlation of the matched filter. So ``P_grid(T) =
   E_delta[P(T / |rho(delta)|^2)]`` (:func:`lattice_loss` gives ``|rho(delta)|^2`` on
   Gauss-Legendre nodes). This tends to the continuum for a fine grid and to ``N L`` independent
   cells for the critically sampled one (the two limits are exact asymptotically). With
   ``interpolated=True`` the statistic is taken where a parabola through the peak cell
   and its neighbours puts the peak (the refined estimator), and ``delta`` is the
   interpolation's residual offset instead.
3. *Noise from the data.* With ``sigma_hat^2 = ||r||^2 / n``, ``stat = n T / (T + G')``,
   where ``T`` is the known-noise statistic and ``G' ~ Gamma(n - dof / 2)`` the noise energy
   outside the peak, independent of it (exact for a fixed cell, where ``stat`` is then an F
   variable). So ``P(stat > eta) = E_G'[P_grid(eta G' / (n - eta))]`` (Gauss-Hermite
   quadrature of the Wilson-Hilferty normal of ``G'``). ``noise_dof=None`` means sigma known.

tests/test_detect.py checks the resulting Pfa against Monte Carlo searches of noise frames
on the estimators' grids. Measured (70,000 noise-only frames, random code per frame, the
``nomp`` search on its 128 x 32 grid with interpolation, N = 10, L = 50): measured / nominal
Pfa = 0.99, 0.97, 1.01 at pfa = 1e-2, 3e-3, 1e-3.

Use in a batched loop (F frames; ``going`` marks the frames still searching)::

    eta = search_threshold(pfa, weights=abs(s) ** 2, num_antennas=N, grid=(m_tau, m_theta),
                           interpolated=refined, noise_dof=N * L)           # (F,), once
    for k in range(max_targets):
        # ... find each frame's peak of |h^H r|, its atom norm, the residual r ...
        stat = peak_statistic(abs(G) ** 2, norm, noise_power(r, fitted=fitted_k))
        going &= is_detection(stat, eta)       # a frame that stops never resumes
        if not going.any(): break

For a search over another domain (e.g. positions, several systems summed) pass that
domain's ``lkc`` and ``dof`` to :func:`threshold`; the EC densities are exact for fields
whose components share one correlation structure, an approximation otherwise (check by
simulation), and ``lkc`` may be computed by numerical integration of ``sqrt(det Lambda)``.
With several systems each normalised by its own ``sigma_hat``, the noise-estimate term
above models one common estimate from ``noise_dof`` samples.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import special

__all__ = [
    "noise_power", "peak_statistic", "is_detection", "exceedance", "threshold", "torus_lkc",
    "lattice_loss", "search_threshold", "DEFAULT_PFA",
]

#: Default per-frame, per-system false-alarm probability.
DEFAULT_PFA = 1e-3
_LEGENDRE = np.polynomial.legendre.leggauss(6)  # nodes on [-1, 1]: offsets on [0, 1/2] by symmetry
_HERMITE = np.polynomial.hermite_e.hermegauss(10)  # probabilists' Hermite: E over N(0, 1)


def noise_power(r, *, fitted: int | np.ndarray = 0) -> np.ndarray:
    """Noise power estimate ``||r||^2 / (n - fitted)`` of residuals ``r``, per frame.

    Parameters
    ----------
    r : array_like, complex, shape (F, ...)
        Residual samples (y-domain: white noise of variance sigma^2 per sample).
    fitted : int or ndarray of int, shape (F,)
        Complex degrees of freedom already fitted to ``r`` (e.g. one amplitude per on-grid
        target, two per refined target).

    Returns
    -------
    ndarray, shape (F,)
        ``sigma_hat^2``; scales as ``|c|^2`` when ``r`` is scaled by ``c``.
    """
    r = np.asarray(r)
    if r.ndim < 2:
        raise ValueError(f"r must have a leading frame axis, shape (F, ...), got {r.shape}")
    n = math.prod(r.shape[1:])
    dof = n - np.asarray(fitted)
    if np.any(dof < 1):
        raise ValueError(f"fitted must be below the {n} samples per frame, got {fitted}")
    v = r.reshape(len(r), -1)
    return np.einsum("fi,fi->f", v.real, v.real) / dof + np.einsum("fi,fi->f", v.imag, v.imag) / dof


def peak_statistic(peak_power, atom_norm, noise_var) -> np.ndarray:
    """``|h^H r|^2 / (||h||^2 sigma_hat^2)``, the statistic :func:`search_threshold` is for.

    Parameters
    ----------
    peak_power : array_like, shape (F,)
        ``|h^H r|^2`` at the candidate peak (``|G|^2`` of the matched filter).
    atom_norm : array_like, shape (F,) or scalar
        ``||h||^2`` (``N sum_l |s_l|^2`` for the delay/DOA atoms).
    noise_var : array_like, shape (F,)
        ``sigma_hat^2`` (:func:`noise_power`). A zero estimate (an all-zero frame) gives 0.
    """
    num = np.asarray(peak_power, dtype=float)
    den = np.asarray(atom_norm, dtype=float) * np.asarray(noise_var, dtype=float)
    return np.divide(num, den, out=np.zeros(np.broadcast(num, den).shape), where=den > 0)


def is_detection(stat, eta) -> np.ndarray:
    """Per frame: is the candidate a detection (``stat > eta``)? Shapes broadcast, (F,)."""
    return np.asarray(stat) > np.asarray(eta)


def _ec_terms(t, dof: int):
    """Worsley's EC densities rho_0, rho_1, rho_2 of a chi-square field (``dof`` dof) at chi2 = ``t``,
    and their derivatives in ``t``: two tuples of arrays shaped like ``t``."""
    k = dof
    t = np.maximum(t, 1e-300)
    log_c = -t / 2 - (k - 2) / 2 * math.log(2) - special.gammaln(k / 2)
    e0 = np.exp(log_c + (k / 2 - 1) * np.log(t)) / 2  # the chi2 density: -d rho_0 / dt
    rho0 = special.gammaincc(k / 2, t / 2)
    rho1 = np.exp(log_c + (k - 1) / 2 * np.log(t)) / math.sqrt(2 * math.pi)
    base2 = np.exp(log_c + (k - 2) / 2 * np.log(t)) / (2 * math.pi)
    rho2 = base2 * (t - (k - 1))
    d1 = rho1 * ((k - 1) / (2 * t) - 0.5)
    d2 = base2 * (1 + (t - (k - 1)) * ((k - 2) / (2 * t) - 0.5))
    return (rho0, rho1, rho2), (-e0, d1, d2)


def _nodes(noise_dof, dof: int, loss, shape):
    """Scale nodes ``x`` (..., M) and weights (M,) with ``P(stat > eta) = sum_m W_m P_known(s x_m)``.

    ``s = eta / (n - eta)`` with noise from the data (``x = G' / q``: Wilson-Hilferty nodes
    of the outside-peak energy G' over the lattice losses q), ``s = eta`` with known noise
    (``x = 1 / q``).
    """
    if loss is None:
        x, wq = np.ones(shape + (1,)), np.ones(1)
    else:
        q, wq = loss
        x = np.broadcast_to(1.0 / q, shape + q.shape[-1:])
    if noise_dof is None:
        return x, wq
    m = np.broadcast_to(np.asarray(noise_dof, dtype=float) - dof / 2, shape)
    z, wz = _HERMITE
    v = 1.0 / (9.0 * m[..., None])
    g = m[..., None] * (1.0 - v + z * np.sqrt(v)) ** 3  # (..., Z): nodes of Gamma(m)
    return (g[..., :, None] * x[..., None, :]).reshape(shape + (-1,)), np.outer(wz / wz.sum(), wq).ravel()


def _shape(lkc, noise_dof, loss):
    return np.broadcast_shapes(np.shape(lkc)[:-1], np.shape(noise_dof) if noise_dof is not None else (),
                               (loss[0].shape[0],) if loss is not None else ())


def _mixture(s, x, wn, lkc, dof):
    """``sum_m W_m P_known(s x_m)`` and its derivative in ``s``; ``s`` (...,), ``x`` (..., M)."""
    t = 2 * s[..., None] * x  # chi2 = 2 T, T = s x
    lk = np.asarray(lkc, dtype=float)[..., None, :]
    used = [j for j in range(3) if np.any(lk[..., j] != 0)]
    if used == [2] and dof == 2:  # the delay/DOA torus: rho_2 = (t - 1) exp(-t / 2) / (2 pi)
        # (exponents clipped above the subnormal range, where exp is slow and P negligible)
        e = np.exp(np.maximum(-0.5 * t, -700.0)) * (lk[..., 2] / (2 * math.pi))
        return (e * (t - 1)) @ wn, (e * (1.5 - 0.5 * t) * 2 * x) @ wn
    rho, drho = _ec_terms(t, dof)
    p = sum(lk[..., j] * rho[j] for j in used)
    dp = sum(lk[..., j] * drho[j] for j in used) * 2 * x
    return p @ wn, dp @ wn


def _check_lkc(lkc) -> np.ndarray:
    lkc = np.asarray(lkc, dtype=float)
    if lkc.ndim < 1 or lkc.shape[-1] != 3 or np.any(~np.isfinite(lkc)):
        raise ValueError(f"lkc must be finite with shape (..., 3), got {lkc.shape}")
    # A field that does not vary over the domain (e.g. a code whose power sits in one bin) is one
    # chi-square variable: its maximum is its value at a point, L_0 = 1.
    flat = np.all(lkc == 0, axis=-1, keepdims=True)
    return np.where(flat, np.array([1.0, 0.0, 0.0]), lkc)


def exceedance(eta, *, lkc, dof: int = 2, noise_dof=None, loss=None) -> np.ndarray:
    """Probability that the maximum of the statistic over the search exceeds ``eta`` under noise.

    Parameters
    ----------
    eta : array_like, shape (F,) or broadcastable
        Threshold on the statistic (units of chi2 / 2: mean 1 per complex dof).
    lkc : array_like, shape (F, 3) or (3,)
        Lipschitz-Killing curvatures (L_0, L_1, L_2) of the search domain in the field's
        metric (:func:`torus_lkc` for the delay/DOA torus).
    dof : int
        Real chi-square degrees of freedom of the statistic at a point (2 per complex
        matched filter summed).
    noise_dof : int or array_like (F,), optional
        ``n``, the complex samples of the noise estimate (the candidate's energy included);
        None: noise power known.
    loss : (ndarray (F, Q), ndarray (Q,)), optional
        ``|rho(delta)|^2`` at lattice offsets and their quadrature weights
        (:func:`lattice_loss`); None: a continuous search.

    Returns
    -------
    ndarray
        The EC approximation of the probability (accurate below ~0.1; it may exceed 1 at
        low thresholds).
    """
    lkc = _check_lkc(lkc)
    eta = np.asarray(eta, dtype=float)
    shape = np.broadcast_shapes(eta.shape, _shape(lkc, noise_dof, loss))
    x, wn = _nodes(noise_dof, dof, loss, shape)
    eta = np.broadcast_to(eta, shape)
    if noise_dof is None:
        s = eta
    else:
        n = np.broadcast_to(np.asarray(noise_dof, dtype=float), shape)
        s = np.where(eta < n, eta / np.maximum(n - eta, 1e-300), np.inf)
    return _mixture(s, x, wn, lkc, dof)[0]


def threshold(pfa, *, lkc, dof: int = 2, noise_dof=None, loss=None) -> np.ndarray:
    """``eta`` with :func:`exceedance` ``(eta) = pfa``, per frame (arguments as there; ``pfa``
    a float or one per frame).

    Newton steps on ``log P`` (nearly linear in the threshold), kept inside a bracket.

    Raises
    ------
    ValueError
        ``pfa`` outside (0, 0.1] (the EC approximation is for small probabilities).
    """
    pfa = np.asarray(pfa, dtype=float)
    if not np.all((pfa > 0) & (pfa <= 0.1)):
        raise ValueError(f"pfa must be in (0, 0.1], got {pfa if pfa.ndim == 0 else pfa[(pfa <= 0) | (pfa > 0.1)]}")
    if int(dof) != dof or dof < 1:
        raise ValueError(f"dof must be a positive integer, got {dof}")
    lkc = _check_lkc(lkc)
    shape = np.broadcast_shapes(_shape(lkc, noise_dof, loss), pfa.shape)
    x, wn = _nodes(noise_dof, dof, loss, shape)
    target = np.log(np.broadcast_to(pfa, shape))
    # s is eta (known noise) or eta / (n - eta); P falls like exp(-s x). Start where the
    # leading term L_2 (2 T) exp(-T) / (2 pi) of one unmixed field equals pfa.
    total = np.broadcast_to(np.maximum(lkc.sum(-1), 1e-300), shape)
    t0 = np.full(shape, 10.0)
    for _ in range(3):
        t0 = np.maximum(np.log(total * np.maximum(t0, 1.0) / (math.pi * pfa)), 1.0)
    xm = np.broadcast_to(x @ wn, shape)
    s = t0 / xm
    lo_s = np.zeros(shape)
    hi_s = (t0 + dof + 50.0) / np.min(x, axis=-1) * 4
    for _ in range(100):
        p, dp = _mixture(s, x, wn, lkc, dof)
        val = np.log(np.maximum(p, 1e-300)) - target
        if np.all(np.abs(val) < 1e-11):
            break
        lo_s = np.where(val > 0, s, lo_s)
        hi_s = np.where(val > 0, hi_s, s)
        slope = dp / np.maximum(p, 1e-300)
        new = s - val / np.where(slope < 0, slope, -np.inf)
        s = np.where((new >= lo_s) & (new <= hi_s), new, 0.5 * (lo_s + hi_s))
    if noise_dof is None:
        return s
    n = np.broadcast_to(np.asarray(noise_dof, dtype=float), shape)
    return n * s / (1.0 + s)


def torus_lkc(num_antennas: int, weights) -> np.ndarray:
    """LKCs of the delay/DOA search torus (nu in [0, 1), u in [-1, 1)), per frame.

    Parameters
    ----------
    num_antennas : int
        N.
    weights : array_like, shape (F, L) or (L,)
        The code's power spectrum ``w_l = |s_l|^2`` (:func:`harness.radar.waveform.code_spectrum`
        squared).

    Returns
    -------
    ndarray, shape (F, 3) (F = 1 for 1-D weights)
        ``(0, 0, 4 pi^2 sigma_p sigma_l)``.
    """
    w = np.atleast_2d(np.asarray(weights, dtype=float))
    if w.ndim != 2 or w.shape[1] < 1 or np.any(w < 0) or np.any(w.sum(1) <= 0):
        raise ValueError(f"weights must be non-negative, shape (F, L) or (L,), got {np.shape(weights)}")
    N = int(num_antennas)
    if N < 1:
        raise ValueError(f"num_antennas must be >= 1, got {num_antennas}")
    l = np.arange(w.shape[1], dtype=float)
    mean = w @ l / w.sum(1)
    var_l = w @ l**2 / w.sum(1) - mean**2
    sigma_p = math.sqrt((N**2 - 1) / 12.0)
    out = np.zeros((len(w), 3))
    out[:, 2] = 4 * math.pi**2 * sigma_p * np.sqrt(np.maximum(var_l, 0.0))
    return out


def _parabola_residual(rho_abs, offsets):
    """Offset (cells) left by the parabolic interpolation of ``|G|`` when the peak is ``offsets`` from the cell.

    ``rho_abs(x)`` is ``|rho|`` at x cells; mirrors ``estimate._peak_offsets``.
    """
    c, lo, hi = rho_abs(offsets), rho_abs(offsets - 1.0), rho_abs(offsets + 1.0)
    curv = lo - 2 * c + hi
    d = np.clip(0.5 * (lo - hi) / np.where(curv < 0, curv, -np.inf), -0.5, 0.5)
    return offsets + d  # the cell sits at -offsets from the peak; the parabola moves it by d


def lattice_loss(weights, num_antennas: int, grid: tuple[int, int], *, interpolated: bool = False):
    """``|rho(delta)|^2`` at Gauss-Legendre offsets within a grid cell, with the quadrature weights.

    Parameters
    ----------
    weights : array_like, shape (F, L) or (L,)
        Code power spectrum ``|s_l|^2``.
    num_antennas : int
        N.
    grid : (M_tau, M_theta)
        FFT sizes over delay (nu in [0, 1)) and angle (u in [-1, 1)).
    interpolated : bool
        The statistic is evaluated at the parabola-interpolated peak (``nomp``), not at the cell.

    Returns
    -------
    (ndarray (F, Q), ndarray (Q,))
        Loss factors in (0, 1] and weights summing to 1 (uniform offsets over the cell).
    """
    w = np.atleast_2d(np.asarray(weights, dtype=float))
    m_tau, m_theta = int(grid[0]), int(grid[1])
    N = int(num_antennas)
    x, wx = _LEGENDRE
    off = 0.25 * (x + 1.0)  # [0, 1/2]: |rho| is even in the offset
    l = np.arange(w.shape[1], dtype=float)
    p = np.arange(N, dtype=float)

    def rho_l(d):  # |rho_l| at d delay cells: d (Q,) shared or (F, Q) per frame -> (F, Q)
        d = np.broadcast_to(d, (len(w), np.shape(d)[-1]))
        ph = np.exp(2j * np.pi * d[..., None] * l / m_tau)  # (F, Q, L)
        return np.abs(np.einsum("fl,fql->fq", w, ph)) / w.sum(1)[:, None]

    def rho_p(d):  # |rho_p| at d angle cells (u spacing 2 / M_theta), (Q,)
        return np.abs(np.exp(1j * np.pi * np.multiply.outer(d, p) * 2.0 / m_theta).sum(-1)) / N

    if interpolated:
        ql = rho_l(_parabola_residual(rho_l, off))  # (F, 6)
        qp = rho_p(_parabola_residual(rho_p, off))
    else:
        ql = rho_l(off)
        qp = rho_p(off)
    q = (ql[:, :, None] ** 2 * qp[None, None, :] ** 2).reshape(len(w), -1)
    wq = (wx[:, None] * wx[None, :]).ravel() / 4.0
    return np.maximum(q, 1e-12), wq


def search_threshold(pfa, *, weights, num_antennas: int, grid: tuple[int, int] | None,
                     interpolated: bool = False, noise_dof: int | None = None) -> np.ndarray:
    """Threshold on :func:`peak_statistic` for the delay/DOA search of one system, per frame.

    Parameters
    ----------
    pfa : float
        Probability that a noise-only frame gives a detection, in (0, 0.1].
    weights : array_like, shape (F, L) or (L,)
        Code power spectrum ``|s_l|^2`` of each frame (or one for all).
    num_antennas : int
        N.
    grid : (M_tau, M_theta) or None
        The searched grid; None: a continuous search.
    interpolated : bool
        The statistic is taken at the parabola-interpolated peak (``nomp``).
    noise_dof : int, optional
        Complex samples behind ``sigma_hat^2`` (``N L`` with :func:`noise_power` of the
        observation); None: noise power known.

    Returns
    -------
    ndarray, shape (F,)
    """
    w = np.atleast_2d(np.asarray(weights, dtype=float))
    # a block's frames share a few codes (one per ego): each distinct spectrum is solved once
    w_u, inverse = np.unique(w, axis=0, return_inverse=True)
    lkc = torus_lkc(num_antennas, w_u)
    loss = None if grid is None else lattice_loss(w_u, num_antennas, grid, interpolated=interpolated)
    return threshold(pfa, lkc=lkc, dof=2, noise_dof=noise_dof, loss=loss)[inverse.ravel()]

r"""Direct position determination: one fit of target locations to every system's data.

The two-step localizer estimates (delay, DOA) per system, turns each estimate into a
location and then has to decide which mono-static estimate belongs to which bi-static one.
In crowded frames the two systems resolve different targets and that association fails.
Here (in the sense of Weiss, IEEE SPL 2004, direct position determination) a target is a
location and one complex amplitude per system; its location predicts every system's delay
and the common DOA (one receive array), so there is nothing to associate.

Systems and model
-----------------
System 0 is the mono-static radar, systems ``1..S`` are bi-static with the cooperators'
transmitters at ``q_s``. In the radar frame (origin at the receive array, x along
broadside) a target at range ``r`` and ``u = sin(theta)`` sits at
``p = r (sqrt(1 - u^2), u)`` and has the normalised delays (``nu = tau df``)::

    nu_0 = 2 r df_0 / c,        nu_s = (r + |p - q_s| - |q_s|) df_s / c,

and every system sees it through the same steering vector ``A(u)``. The observations
follow CONVENTIONS.md per system; all systems are received by the ego's array, so they
share one noise variance. The estimator minimises

    sum_s || y_s - sum_k a_{s,k} h_s(nu_s(r_k, u_k), u_k) ||^2

over the K locations ``(r_k, u_k)`` and the ``(S + 1) K`` complex amplitudes: the maximum
likelihood estimate for white Gaussian noise of one variance. A target that a system does
not see gets a negligible amplitude there.

Detection and refinement (NOMP-style, batched over frames)
----------------------------------------------------------
Each detection is the peak of the combined statistic on a polar grid

    T(r, u) = sum_s |G_s(nu_s(r, u), u)|^2 / ||h_s||^2

of the residuals (``G_s`` the matched filter of :mod:`harness.localize.estimate`): each
system's normalised matched-filter power at the delay and DOA the location implies, the
generalised likelihood ratio for a new target with free amplitudes. The range cells are
the mono-static delay grid, so the mono-static term is read directly off its FFT grid; the
bi-static terms are interpolated linearly along delay. A target unresolved in one system's
delay is often resolved in another's, so the peak finds it. The peak is placed between
cells by a parabola through its neighbours, and all targets found so far are re-fit jointly
(Levenberg-Marquardt on all locations and amplitudes; the normal matrix is assembled from
each system's (nu, u) normal matrix by the chain rule through ``d nu_s / d(r, u)``).
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass
from typing import Literal

import numpy as np

from harness.localize import detect
from harness.localize.detect import DEFAULT_PFA
from harness.localize.estimate import (CFAR_BLOCK, DEFAULT_GRID, DEFAULT_MAX_TARGETS, GRID_CELLS, _Model,
                                       _peak_offsets, _power, angle_dft, block_frames, default_grid,
                                       detection_count, fit_group_frames, grid_fft)
from harness.localize.parallel import peak_rss_mb
from harness.localize.geometry import radar_to_world, world_to_radar
from harness.localize.ghosts import joint_coincident
from harness.radar.signal import cis_powers, weighted_grams
from harness.radar.waveform import SPEED_OF_LIGHT_M_S, code_spectrum
from harness.scene.pose import PoseUncertainty, baseline_covariance

__all__ = ["DirectEstimates", "direct_estimate", "direct_task", "search_threshold", "direct_block_frames",
           "search_folds"]

#: cos(theta) is kept above this in the bi-static delay's derivative in u, which grows as
#: 1 / cos(theta) at endfire (u = +-1).
_MIN_COS = 1e-3
_MIN_RANGE_M = 0.05
#: Relative noise levels this far from the guess make a frame detect again under them.
_REDETECT_RATIO = 30.0
#: Levenberg-Marquardt steps on the first detection alone before it is cancelled.
_SINGLE_ITERATIONS = 20


#: Bytes of a CFAR block's cell maps (:func:`_bi_cell_maps`, 12 bytes per polar cell and
#: cooperator: 84 KiB a frame at the defaults, three windows of 96 x 24 cells). A block
#: has at most :data:`harness.localize.estimate.CFAR_BLOCK` frames: beyond, the per-call
#: overhead is already amortised (rush_hour's frames, one process: 139, 250, 378 and 374
#: frames/s at 31, 128, 512 and 2048).
_SEARCH_BYTES = 96 * 2**20


def search_folds(search_range_m: float | None, unambiguous_range_m: float) -> int:
    """Mono-static delay windows :func:`direct_estimate` searches for ``search_range_m``.

    Whole windows; one that would only add the last 1 % of R is left out (R = 49.97 m at the
    paper's L and bandwidth: a search to 150 m is three windows, not four). None: one.
    """
    if search_range_m is None:
        return 1
    return max(1, int(np.ceil(search_range_m / unambiguous_range_m - 0.01)))


def direct_block_frames(num_targets: int, num_systems: int = 2, *, detection: str = "known",
                        grid: tuple[int, int] | None = None, folds: int = 3) -> int:
    """Frames per block of :func:`direct_estimate` for K targets and S + 1 systems.

    ``"known"``: :func:`harness.localize.estimate.block_frames` of ``(S + 1) K`` targets: the
    joint fits' normal matrices grow as K^2 per frame. ``"cfar"``: K is only the cap and most
    frames stop far below it, so the block is sized by the search's cell maps of ``folds``
    windows of ``grid`` (default the ``direct`` grid), at most :data:`CFAR_BLOCK`; the fits
    within go in groups of bounded memory whatever the counts (:func:`_fit`).
    """
    if detection != "cfar":
        return block_frames(max(int(num_targets), 1) * max(int(num_systems), 1))
    m_tau, m_theta = DEFAULT_GRID["direct"] if grid is None else grid
    per_frame = 12 * max(int(folds), 1) * m_tau * m_theta * max(int(num_systems) - 1, 1)
    return int(max(16, min(CFAR_BLOCK, _SEARCH_BYTES // per_frame)))


def _fit(joint: "_Joint", r, u, amp, theta, *, iterations: int):
    """``joint.lm`` in groups of frames whose normal matrices stay within
    :data:`harness.localize.estimate.FIT_BYTES` (:func:`~harness.localize.estimate.fit_group_frames`).

    Every step of the fit is per frame, so the groups change nothing but the memory.
    """
    F, n_sys, K = amp.shape
    P = 2 * n_sys + 2 + (n_sys - 1 if joint.fits_offsets else 0)
    step = fit_group_frames(P * K)
    if F <= step:
        return joint.lm(r, u, amp, theta, iterations=iterations)
    parts = [joint.take(np.arange(i, min(F, i + step))).lm(r[i:i + step], u[i:i + step], amp[i:i + step],
                                                           theta[i:i + step], iterations=iterations)
             for i in range(0, F, step)]
    return tuple(np.concatenate(x) for x in zip(*parts))


@dataclass(frozen=True)
class DirectEstimates:
    """Locations and per-system amplitudes of K targets in F frames, strongest first.

    Attributes
    ----------
    xy_m : ndarray, shape (F, K, 2)
        Target locations, world frame, metres.
    range_m, doa_rad : ndarray, shape (F, K)
        Range from the receive array and DOA in the radar frame.
    amplitude : ndarray of complex, shape (F, S + 1, K)
        Least-squares amplitude per system (0: mono-static, s >= 1: cooperator s).
    noise_var : ndarray, shape (F, S + 1)
        Each system's residual power per degree of freedom after removing the targets.
    count : ndarray of int, shape (F,), or None
        Detections per frame (``detection="cfar"``); entries beyond a frame's count are NaN
        (locations) and 0 (amplitudes).
    calibration_info, calibration_vec : ndarray, shapes (F, 2S, 2S) and (F, 2S), or None
        With a ``pose``: what the data say about the correction ``dq`` of each cooperator's
        reported position in the radar frame (cooperator 1's x, y, then the next), as the
        information (1/m^2) and information vector (1/m) of its likelihood
        ``exp(-dq^T I dq / 2 + v^T dq)``, the prior taken out
        (:func:`harness.scene.pose.calibrated_ego_pose` turns it into the ego's pose).
        Zero where the pose is exact or nothing was detected.
    """

    xy_m: np.ndarray
    range_m: np.ndarray
    doa_rad: np.ndarray
    amplitude: np.ndarray
    noise_var: np.ndarray
    count: np.ndarray | None = None
    calibration_info: np.ndarray | None = None
    calibration_vec: np.ndarray | None = None


def _delays(r, u, q, df, off=None):
    """Normalised delays of every system and their derivatives in (r, u).

    ``r``, ``u`` (F, K); ``q`` (F, S, 2) transmitters in the radar frame; ``df`` (S + 1,);
    ``off`` (F, S, K) or (F, S, 1): offsets added to the bi-static delays (normalised), or None.
    Returns ``nu``, ``dnu_dr``, ``dnu_du``, each (F, S + 1, K).
    """
    c = SPEED_OF_LIGHT_M_S
    cos = np.sqrt(np.maximum(1.0 - u**2, _MIN_COS**2))
    px, py = r * cos, r * u
    dx = px[:, None] - q[:, :, None, 0]  # (F, S, K)
    dy = py[:, None] - q[:, :, None, 1]
    d = np.maximum(np.hypot(dx, dy), 1e-9)
    base = np.hypot(q[..., 0], q[..., 1])[..., None]
    nu = np.empty((r.shape[0], q.shape[1] + 1, r.shape[1]))
    dr = np.empty_like(nu)
    du = np.empty_like(nu)
    nu[:, 0] = 2.0 * r * df[0] / c
    dr[:, 0] = 2.0 * df[0] / c
    du[:, 0] = 0.0
    dfb = df[1:, None] / c
    nu[:, 1:] = (r[:, None] + d - base) * dfb
    dr[:, 1:] = (1.0 + (dx * cos[:, None] + dy * u[:, None]) / d) * dfb
    du[:, 1:] = (r[:, None] * (dy - dx * (u / cos)[:, None]) / d) * dfb
    if off is not None:
        nu[:, 1:] += off
    return nu, dr, du


class _Joint:
    """The systems of one block: per-system matched-filter models and the joint LM fit.

    With ``pose`` (a :class:`harness.scene.pose.PoseUncertainty`) the bi-static delays carry
    the errors of the reported geometry: cooperator s's position in the radar frame is off by
    ``dq_s`` (2-D: both vehicles' GNSS errors and the ego's heading error) and its clock by
    ``b_s``, common to all of the frame's targets. The calibration ``theta_s = (dq_s, b_s)``
    has the Gaussian prior the pose allows (``S_b`` and the clock variance of
    :func:`harness.scene.pose.bistatic_delay_var_s2`) and is fitted with the locations, at a
    cost ``prior_scale * theta^T S^-1 theta / 2`` (``prior_scale`` (F,): the weighted cost of
    one unit of negative log-likelihood, 1 when the weights are the inverse noise
    variances). Every bi-static delay is computed with the cooperator at ``q + dq_s`` and the
    clock ``b_s`` (exactly, not linearised: a metre of pose error 8 m from the radar bends
    the path by 6 cm, many standard deviations of a strong target's delay): one frame's
    targets calibrate their cooperator together, where independent offsets per target would
    each discard that target's bi-static range.
    """

    def __init__(self, zs, yys, models, q, df, weights, pose=None, prior_scale=None):
        self.zs, self.yys, self.models, self.q, self.df = zs, yys, models, q, df
        self.weights = weights  # (F, S + 1): 1 / noise variance of each system
        self.pose = pose if pose is not None and len(models) > 1 and not pose.is_zero else None
        self.prior_scale = np.ones(len(q)) if prior_scale is None else prior_scale
        self.prec = None  # (F, S, 3, 3): theta's prior precision, set by lm

    @property
    def fits_offsets(self) -> bool:
        return self.pose is not None

    def take(self, idx) -> "_Joint":
        j = _Joint([z[idx] for z in self.zs], [yy[idx] for yy in self.yys],
                   [m.take(idx) for m in self.models], self.q[idx], self.df, self.weights[idx], self.pose,
                   self.prior_scale[idx])
        j.prec = None if self.prec is None else self.prec[idx]
        return j

    def geometry(self, theta):
        """The cooperators in the radar frame (F, S, 2) and their clocks (F, S, 1) under calibration ``theta``."""
        if not self.fits_offsets:
            return self.q, None
        return self.q + theta[..., :2], theta[..., 2:]

    def model_delays(self, r, u, theta):
        """:func:`_delays` of every system at (r, u) under calibration ``theta`` (F, S, 3)."""
        q, clock = self.geometry(theta)
        return _delays(r, u, q, self.df, clock)

    def offset_jac(self, r, u, theta):
        """``d nu_s / d theta_s`` at (r, u, theta): (F, S, K, 3), ``theta = (dq_x, dq_y [m], b [normalised delay])``."""
        q, _ = self.geometry(theta)
        cos = np.sqrt(np.maximum(1.0 - u**2, _MIN_COS**2))
        p = np.stack([r * cos, r * u], -1)  # (F, K, 2)
        d = p[:, None] - q[:, :, None]  # (F, S, K, 2)
        e_c = d / np.maximum(np.linalg.norm(d, axis=-1, keepdims=True), 1e-9)
        e_b = q / np.maximum(np.linalg.norm(q, axis=-1, keepdims=True), 1e-9)
        gq = -(e_c + e_b[:, :, None]) * (self.df[1:] / SPEED_OF_LIGHT_M_S)[None, :, None, None]
        return np.concatenate([gq, np.ones(gq.shape[:-1] + (1,))], axis=-1)

    def theta_precision(self):
        """Prior precision of theta (F, S, 3, 3): both vehicles' position errors and the heading
        error move the cooperator in the radar frame (``S_b``), the clock shifts the delay."""
        cov = np.zeros(self.q.shape[:2] + (3, 3))
        cov[..., :2, :2] = baseline_covariance(self.q, self.pose)
        cov[..., 2, 2] = self.pose.clock_std_s**2 * self.df[1:] ** 2
        # a component the pose leaves exact is held (nearly) fixed: 0.1 mm, 1 mm of path
        cov += np.diag([1e-8, 1e-8, 1e-10])
        return np.linalg.inv(cov)

    def point(self, r, u, amp, theta):
        """Per-system terms at (r, u, amp, theta): list of (a, b, ap, bl, qy, q, cost), the delays'
        derivatives ``(d nu / dr, d nu / du[, d nu / d theta])``, weighted cost."""
        nu, dr, du = self.model_delays(r, u, theta)
        jac = (dr, du, self.offset_jac(r, u, theta)) if self.fits_offsets else (dr, du)
        # one receive array: the steering vectors and their antenna Gram factors are the
        # same for every system (all models share N), so they are computed once
        m0 = self.models[0]
        a = cis_powers(np.pi * u, len(m0.p))
        ap = weighted_grams(a, m0._p_pow)
        terms = []
        for s, (m, z, yy) in enumerate(zip(self.models, self.zs, self.yys)):
            b = cis_powers(2 * np.pi * nu[:, s], len(m.l))
            bl = weighted_grams(b, m._wl_pow)
            qy = m.data_terms(z, a, b)
            terms.append((a, b, ap, bl, qy, *m.residual_terms(yy, amp[:, s], ap, bl, qy)))
        cost = sum(self.weights[:, s] * t[-1] for s, t in enumerate(terms))
        if self.fits_offsets:
            cost = cost + 0.5 * self.prior_scale * np.einsum("fsc,fscd,fsd->f", theta, self.prec, theta)
        return terms, jac, cost

    def normal(self, amp, theta, terms, jac):
        """Gauss-Newton normal matrix and gradient over (amplitudes per system, r, u[, theta]).

        Parameters are type-major: ``Re a_0, Im a_0, ..., Re a_S, Im a_S, r, u``, K each,
        then, when the pose is fitted, ``theta_1 .. theta_S``, 3 each. The matrix is built
        over per-target offsets ``d_1 .. d_S`` (one enters its system's delay with derivative
        1, so its rows are that system's delay rows) and contracted with ``G = d nu / d theta``.
        """
        dr, du = jac[:2]
        F, n_sys, K = amp.shape
        geo = 2 * n_sys  # index of r; u is geo + 1
        nl = geo + 2
        S = n_sys - 1 if self.fits_offsets else 0
        n = nl * K + 3 * S
        # The (amplitude, geometry) block is built in place in the returned matrix, through a
        # view of it (F, nl, K, nl, K); the per-target offsets d_s only where the contraction
        # with G reads them: their columns and their own blocks (their rows are transposes).
        out = np.empty((F, n, n))
        st = out.strides
        H = np.lib.stride_tricks.as_strided(out, shape=(F, nl, K, nl, K),
                                            strides=(st[0], K * st[1], st[1], K * st[2], st[2]))
        H[...] = 0.0
        g = np.zeros((F, nl, K))
        if S:
            h_d = np.zeros((F, nl, K, S, K))  # (amplitude, geometry) rows, offset columns
            h_dd = np.zeros((F, S, K, S, K))  # offsets with offsets: one system's with its own only
            g_d = np.zeros((F, S, K))
        for s, (a, b, ap, bl, qy, q, cost) in enumerate(terms):
            am = amp[:, s]
            w = self.weights[:, s]
            M = _Model._normal(am, ap, bl).reshape(F, 4, K, 4, K)
            M *= w[:, None, None, None, None]  # in place: a copy of 16 K^2 doubles a frame otherwise
            q = q * w[:, None, None]
            # chain rule through (nu, u) = (nu_s(r, u), u): d nu / dr, d nu / du; d u / du = 1
            a_, b_ = dr[:, s], du[:, s]
            ai, aj, bi, bj = a_[:, :, None], a_[:, None, :], b_[:, :, None], b_[:, None, :]
            i = 2 * s
            H[:, i:i + 2, :, i:i + 2] = M[:, :2, :, :2]
            m_an, m_au = M[:, :2, :, 2], M[:, :2, :, 3]  # (F, 2, K, K): amplitude rows, nu / u columns
            H[:, i:i + 2, :, geo] = m_an * aj[:, None]
            H[:, i:i + 2, :, geo + 1] = m_an * bj[:, None] + m_au
            m_nn, m_nu, m_un, m_uu = M[:, 2, :, 2], M[:, 2, :, 3], M[:, 3, :, 2], M[:, 3, :, 3]
            H[:, geo, :, geo] += ai * m_nn * aj
            H[:, geo, :, geo + 1] += ai * (m_nn * bj + m_nu)
            H[:, geo + 1, :, geo] += (bi * m_nn + m_un) * aj
            H[:, geo + 1, :, geo + 1] += bi * (m_nn * bj + m_nu) + m_un * bj + m_uu
            g_nu = -(am.conj() * q[:, 1]).imag
            g[:, i], g[:, i + 1] = q[:, 0].real, q[:, 0].imag
            g[:, geo] += dr[:, s] * g_nu
            g[:, geo + 1] += du[:, s] * g_nu - (am.conj() * q[:, 2]).imag
            if s and S:
                # an offset enters its system's delay with derivative 1: its rows are that
                # system's delay rows
                h_d[:, i:i + 2, :, s - 1] = m_an
                h_dd[:, s - 1, :, s - 1] = m_nn
                h_d[:, geo, :, s - 1] = ai * m_nn
                h_d[:, geo + 1, :, s - 1] = bi * m_nn + m_un
                g_d[:, s - 1] = g_nu
        # the lower geometry-amplitude blocks are the upper ones' transposes
        H[:, geo:, :, :geo] = np.transpose(H[:, :geo, :, geo:], (0, 3, 4, 1, 2))
        if not S:
            return out, g.reshape(F, nl * K)
        # offsets d = G theta (G at the current theta): contract their rows and columns with G
        G = jac[2]
        # as batched matrix products (einsum's loops took a third of this function at K = 20, S = 2)
        h_lt = np.swapaxes(np.transpose(h_d, (0, 3, 1, 2, 4)).reshape(F, S, nl * K, K) @ G, 1, 2)
        h_lt = h_lt.reshape(F, nl * K, 3 * S)  # (f, p i, s c)
        y_g = np.transpose(h_dd, (0, 1, 3, 2, 4)) @ G[:, None]  # (f, s, t, k, d)
        h_tt = np.swapaxes(G, 2, 3)[:, :, None] @ y_g  # (f, s, t, c, d)
        h_tt = np.transpose(h_tt, (0, 1, 3, 2, 4)).reshape(F, 3 * S, 3 * S)
        g_t = np.einsum("fskc,fsk->fsc", G, g_d)
        # the prior's half Hessian and half negative gradient: scale theta^T S^-1 theta / 2
        half = 0.5 * self.prior_scale[:, None, None, None] * self.prec  # (F, S, 3, 3)
        for s in range(S):
            h_tt[:, 3 * s:3 * s + 3, 3 * s:3 * s + 3] += half[:, s]
        g_t = g_t - np.einsum("fscd,fsd->fsc", half, theta)
        out[:, :nl * K, nl * K:] = h_lt
        out[:, nl * K:, :nl * K] = np.swapaxes(h_lt, 1, 2)
        out[:, nl * K:, nl * K:] = h_tt
        return out, np.concatenate([g.reshape(F, nl * K), g_t.reshape(F, 3 * S)], axis=1)

    def lm(self, r, u, amp, theta, *, iterations: int, rtol: float = 1e-5):
        """Levenberg-Marquardt on all K locations, amplitudes (and offsets) of every frame.

        Frames stop when an accepted step lowers the cost by less than ``rtol`` (relative)
        or the Gauss-Newton model predicts that the next lightly damped one would; damping
        x10 after a rejected step, by the gain ratio after an accepted one (Nielsen 1999),
        as in :meth:`harness.localize.estimate._Model.lm_step_eval`. ``theta`` (F, S, 3): the
        calibration to start from (returned as it is where the pose is exact).
        """
        F = r.shape[0]
        r, u, amp = r.copy(), u.copy(), amp.copy()
        K = r.shape[1]
        theta_in = theta
        if self.fits_offsets:
            self.prec = self.theta_precision()
            theta = theta.copy()
        else:
            theta = np.zeros((F, 0, 3))
        terms, jac, cost = self.point(r, u, amp, theta)
        lam = np.full(F, 1e-3)
        going = np.arange(F)
        sub = self
        n_sys = amp.shape[1]
        geo = 2 * n_sys
        for _ in range(iterations):
            if going.size == 0:
                break
            if going.size < len(sub.q):  # frames only ever leave: a new subset when one has
                sub = self.take(going)
            rs, us, amps, ths, costs, lams = r[going], u[going], amp[going], theta[going], cost[going], lam[going]
            ts = terms if going.size == F else [tuple(x[going] for x in t) for t in terms]
            js = jac if going.size == F else tuple(x[going] for x in jac)
            H, grad = sub.normal(amps, ths, ts, js)
            n_par = H.shape[-1]
            diag = np.diagonal(H, axis1=1, axis2=2).copy()
            # the floor keeps a parameter without information (a zero amplitude) solvable; it is
            # scaled by the targets' parameters, not the calibration's, whose prior precision is
            # huge where the pose leaves a component exact
            floor = 1e-12 * diag[:, :(geo + 2) * K].max(1, keepdims=True)
            H.reshape(len(going), -1)[:, :: n_par + 1] += lams[:, None] * diag + floor + 1e-300
            step = _solve_spd(H, grad)
            predicted = np.einsum("fi,fi->f", grad, step) + lams * np.einsum("fi,fi,fi->f", diag, step, step)
            done = (predicted <= rtol * np.abs(costs)) & (lams <= 1e-3)
            if done.any():
                # A frame that is done takes no step and leaves: its trial point is not evaluated
                # (the fits end with every frame done at once, so this saves a whole evaluation).
                left = np.flatnonzero(~done)
                going = going[left]
                if going.size == 0:
                    break
                sub = self.take(going)
                rs, us, amps, ths, costs, lams = rs[left], us[left], amps[left], ths[left], costs[left], lams[left]
                step, diag, predicted, done = step[left], diag[left], predicted[left], done[left]
            st = step[:, :(geo + 2) * K].reshape(len(going), geo + 2, K)
            amp_new = amps + st[:, 0:geo:2] + 1j * st[:, 1:geo:2]
            r_new = np.maximum(rs + st[:, geo], _MIN_RANGE_M)
            # A step past endfire is reflected back (u -> +-2 - u), not wrapped as in the single-
            # system estimator: the array response is periodic in u, but the location is not (u = 1
            # and u = -1 are opposite sides, where the bi-static delays differ by metres), and a
            # wrapped estimate lands on the mirror side, a local minimum the fit does not leave.
            # junction, 1,800 frames (170 deg field of view): errors above 1 m 60 -> 37, misses
            # 57 -> 51, RMSE of the targets beyond |u| = 0.9 0.43-0.46 -> 0.36-0.39 m.
            u_new = us + st[:, geo + 1]
            u_new = np.where(u_new > 1.0, 2.0 - u_new, np.where(u_new < -1.0, -2.0 - u_new, u_new))
            th_new = ths + step[:, (geo + 2) * K:].reshape(ths.shape)
            terms_new, jac_new, cost_new = sub.point(r_new, u_new, amp_new, th_new)
            ok = (cost_new < costs) & ~done
            rho = (costs - cost_new) / np.maximum(predicted, np.finfo(float).tiny)
            shrink = np.maximum(1 / 3, 1 - (2 * np.clip(rho, 0.0, 1.0) - 1) ** 3)
            decrease = np.where(ok, (costs - cost_new) / np.maximum(np.abs(costs), np.finfo(float).tiny), 0.0)
            gi = going[ok]
            r[gi], u[gi], amp[gi], theta[gi], cost[gi] = r_new[ok], u_new[ok], amp_new[ok], th_new[ok], cost_new[ok]
            for t, t_new in zip(terms, terms_new):
                for x, x_new in zip(t, t_new):
                    x[gi] = x_new[ok]
            for x, x_new in zip(jac, jac_new):
                x[gi] = x_new[ok]
            lam[going] = np.where(ok, lams * shrink, lams * 10)
            keep = ~done & ((decrease > rtol) | ~ok) & (lam[going] < 1e12)
            going = going[keep]
        return r, u, amp, theta if self.fits_offsets else theta_in, cost


#: From this many unknowns a frame's damped normal equations are solved by Cholesky one frame
#: at a time (LAPACK ``posv``) rather than by the batched LU of ``np.linalg.solve``: 1.4-2x
#: faster at 72-240 unknowns (12-40 targets, two systems), the loop's cost negligible there.
_CHOLESKY_FROM = 64


def _solve_spd(H, g):
    """``H^-1 g`` for symmetric positive definite H (F, n, n) and g (F, n); LU where a factor fails."""
    if H.shape[-1] < _CHOLESKY_FROM:
        return np.linalg.solve(H, g[..., None])[..., 0]
    from scipy.linalg import lapack

    out = np.empty_like(g)
    for f in range(len(H)):
        _, x, info = lapack.dposv(H[f], g[f], lower=1)
        out[f] = x if info == 0 else np.linalg.solve(H[f], g[f])
    return out


def _to_params(i_r, i_theta, m_r: int, m_theta: int, dr_m: float, u_max: float = 1.0):
    """Range (m) and u of grid positions; u within the field of view ``|u| <= u_max`` (a peak's
    sub-cell offset may reach past it)."""
    f = np.mod(i_theta / m_theta + 0.5, 1.0) - 0.5
    return np.mod(i_r, m_r) * dr_m, np.clip(-2.0 * f, -u_max, u_max)


def _bi_cell_maps(q, df, grid, dr_m, folds: int = 1):
    """Where each polar cell falls on each bi-static system's delay grid, for a block of frames.

    The bi-static delay of a cell depends on the geometry only, so it is computed once per
    block and reused for every detection. The polar grid has ``folds * M_tau`` range cells
    (``folds`` mono-static delay windows). Returns per bi-static system the flat indices of
    the two delay cells around it (F, M_theta folds M_tau) (into each frame's grid (M_theta,
    M_tau), flattened) and the weight of the upper one, float32.
    """
    m_tau, m_theta = grid
    F, S = q.shape[:2]
    _, u_cells = _to_params(np.zeros(m_theta), np.arange(m_theta), m_tau, m_theta, dr_m)
    m_r = folds * m_tau
    rr = np.broadcast_to(np.arange(m_r) * dr_m, (m_theta, m_r)).ravel()
    uu = np.broadcast_to(u_cells[:, None], (m_theta, m_r)).ravel()
    row = (np.arange(m_theta)[:, None] * m_tau).repeat(m_r, 1).ravel().astype(np.int32)
    px, py = (rr * np.sqrt(1.0 - uu**2)).astype(np.float32), (rr * uu).astype(np.float32)
    rr = rr.astype(np.float32)
    maps = [(np.empty((F, rr.size), np.int32), np.empty((F, rr.size), np.int32), np.empty((F, rr.size), np.float32))
            for _ in range(S)]
    step = max(1, GRID_CELLS // rr.size)  # frames at a time: the temporaries stay in cache
    for f0 in range(0, F, step):
        sl = slice(f0, min(F, f0 + step))
        for s in range(S):
            # only the delay is needed here, not its derivatives (_delays): path r + |p - q| - |q|;
            # single precision places a cell to ~1e-5 of a delay cell
            qx, qy = q[sl, s, 0:1].astype(np.float32), q[sl, s, 1:2].astype(np.float32)
            pos = rr + np.hypot(px - qx, py - qy) - np.hypot(qx, qy)
            pos *= np.float32(-df[s + 1] * m_tau / SPEED_OF_LIGHT_M_S)  # FFT bin of nu: (M - nu M) mod M
            lo = np.floor(pos)
            np.subtract(pos, lo, out=maps[s][2][sl])
            lo_i = lo.astype(np.int32) % m_tau
            flat = lo_i + row  # into the frame's (M_theta M_tau) grid, flattened
            maps[s][0][sl] = flat
            maps[s][1][sl] = flat + np.where(lo_i == m_tau - 1, 1 - m_tau, 1)
    return maps


def _offset_windows(q, df, grid, pose):
    """Half-widths, in delay cells of each bi-static system's grid, of the search over its pose offset.

    Two standard deviations of the largest delay offset the pose and clock allow anywhere in
    the frame (``|g| <= 2 / c`` in :func:`harness.scene.pose.bistatic_delay_var_s2`);
    (F, S) int, 0 without pose.
    """
    F, S = q.shape[:2]
    if pose is None or pose.is_zero or S == 0:
        return np.zeros((F, S), dtype=int)
    c = SPEED_OF_LIGHT_M_S
    base2 = np.sum(q**2, axis=-1)
    path_std_m = np.sqrt(8 * pose.position_std_m**2 + 4 * pose.heading_std_rad**2 * base2 + (c * pose.clock_std_s)**2)
    cell_m = c / (df[1:] * grid[0])  # path length of one grid cell of each bi-static system
    return np.floor(2.0 * path_std_m / cell_m).astype(int)


def _max_along_delay(pw, m_tau, windows, *, with_shift: bool = False):
    """Running maximum over +-w delay cells (circular) of grids (F, M_theta M_tau), w (F,) per frame.

    With ``with_shift`` also the shift (F, M_theta M_tau) int8, in delay cells, from each cell
    to the cell the maximum came from, as a normalised-delay offset times M_tau (a cell's FFT
    bin is ``-nu M_tau``: the maximum ``h`` bins down is ``+h`` cells of delay up).
    """
    w_max = int(windows.max(initial=0))
    if w_max == 0:
        return (pw, np.zeros(pw.shape, np.int8)) if with_shift else pw
    g = pw.reshape(len(pw), -1, m_tau)
    out = g.copy()
    shift = np.zeros(g.shape, np.int8) if with_shift else None
    for h in range(1, w_max + 1):
        on = (windows >= h)[:, None, None]
        for sign in (1, -1):
            cand = np.where(on, np.roll(g, sign * h, axis=2), 0)
            if with_shift:
                shift[cand > out] = sign * h
            np.maximum(out, cand, out=out)
    if with_shift:
        return out.reshape(pw.shape), shift.reshape(pw.shape)
    return out.reshape(pw.shape)


def _statistic_peaks(zs, scales, maps, grid, windows=None, folds: int = 1, *, rows=None, with_shift: bool = False,
                     top=0, keep=None, kept=None, u_max: float = 1.0):
    """Peak of the combined statistic T(r, u) per frame, with sub-cell offsets.

    ``zs`` de-spread residuals per system (F, N, L_s); ``scales`` (F, S + 1) the weight of
    each system's matched-filter power (1 / (sigma_s^2 ||h_s||^2)); ``maps`` the bi-static
    systems' cell maps (:func:`_bi_cell_maps`), ``rows`` (F,) each frame's row of them
    (default the first F; read a few frames at a time, not copied whole: a block's maps are
    tens of MB); ``grid`` (M_tau, M_theta) of every system.
    The range cells are the mono-static delay cells, ``folds`` delay windows of them (an echo
    from beyond the first window folds into it in every system, each its own way: the
    systems together can tell where it is). ``windows`` (F, S): where the pose
    leaves a bi-static delay uncertain by more than a cell, its power is maximised over
    that many cells either side (the likelihood ratio maximised over the unknown offset).
    Returns the peak of each fold (its range and angle cells, offsets included), (F, folds)
    each: the grid's interpolation errors are larger than what tells a folded echo's aliases
    apart, so the caller compares them exactly (:func:`_pick_fold`). With ``top`` > 0, the
    ``top`` highest local maxima of the nearest window instead, highest first, (F, top) each.

    Several searches of the same residuals (W weightings, ``scales`` (F, W, S + 1), ``top``
    one per weighting) share each system's transforms: a list of W such pairs is returned.

    ``keep``, a list of one float32 array (>= F, M_theta M_tau) per system, receives each
    system's unweighted power grids (after the offset windows), frame i in row i;
    ``kept = (keep, idx)`` searches those of rows ``idx`` (F,) instead of transforming ``zs``
    again (a later search of the same residuals; the same values as computing them).
    ``u_max`` < 1: no peak at an angle cell with ``|u| > u_max`` (the field of view); those
    cells still place an edge cell's peak between cells.
    """
    F = zs[0].shape[0]
    m_tau, m_theta = grid
    m_r = folds * m_tau
    chunk = max(1, GRID_CELLS // (m_r * m_theta))
    many = np.ndim(scales) == 3
    scales = np.asarray(scales, dtype=float).reshape(F, -1, len(zs))
    n_look = scales.shape[1]
    tops = list(top) if many and np.ndim(top) else [int(top)] * n_look
    if with_shift and (many or top):
        raise ValueError("with_shift is for one search of the folds' peaks")
    # per frame and fold: the peak's cells and |T|^2 there and at its four neighbours, whose
    # sub-cell offsets are taken for the whole block at once after the search
    widths = [t if t else folds for t in tops]
    peak_t = [np.empty((F, w), dtype=np.intp) for w in widths]
    peak_r = [np.empty((F, w), dtype=np.intp) for w in widths]
    vals = [np.empty((F, w, 5), dtype=np.float32) for w in widths]
    out_s = np.zeros((F, folds, len(zs) - 1))  # each bi-static system's delay shift at the peak, cells
    # Only the scales' ratios place a peak: relative to each frame's largest, so that weights
    # decades apart stay inside single precision (the data are at unit RMS, direct_estimate).
    scales = (scales / np.max(scales, axis=2, keepdims=True)).astype(np.float32)
    used = np.any(scales != 0, axis=(0, 1))  # systems some search weighs
    if keep is not None:  # a later search may weigh any system
        used[:] = True
    rows = np.arange(F) if rows is None else np.asarray(rows)
    dft = angle_dft(zs[0].shape[1], m_theta)
    blind = None  # the angle rows outside the field of view
    if u_max < 1.0:
        blind = np.flatnonzero(np.abs(_to_params(0, np.arange(m_theta), 1, m_theta, 1.0)[1]) > u_max)
        blind = blind if blind.size else None
    for s0 in range(0, F, chunk):
        sl = slice(s0, min(F, s0 + chunk))
        n = sl.stop - sl.start
        rs = rows[sl]
        frame = (np.arange(n, dtype=np.int32) * np.int32(m_theta * m_tau))[:, None]  # maps are per frame
        gathers = {}  # each bi-static system's cell map of these frames, read once
        powers, shifts = [], []
        for s, z in enumerate(zs):
            if not used[s]:
                powers.append(None)
                continue
            if kept is not None:  # rows of an earlier search's grids (gathered: a copy)
                powers.append(kept[0][s][kept[1][sl]])
                continue
            g = grid_fft(z[sl], m_tau, dft).reshape(n, -1)
            pw = g.real**2
            pw += g.imag**2
            if keep is not None:
                # unweighted (a positive weight commutes with the maximum over the windows,
                # to the bit: rounding is monotonic)
                keep[s][sl] = pw if s == 0 or windows is None else _max_along_delay(pw, m_tau, windows[sl, s - 1])
                if not with_shift:  # (the shifts' ties are those of the weighted grid)
                    powers.append(keep[s][sl] * scales[sl, 0, s, None] if n_look == 1 else keep[s][sl])
                    continue
            if n_look == 1:  # one search: weighted in place
                pw *= scales[sl, 0, s, None]
            if s > 0 and windows is not None:
                if with_shift:
                    pw, sh = _max_along_delay(pw, m_tau, windows[sl, s - 1], with_shift=True)
                    shifts.append(sh)
                else:
                    pw = _max_along_delay(pw, m_tau, windows[sl, s - 1])
            powers.append(pw)
        for v in range(n_look):
            weighed = [pw is not None and bool(np.any(scales[sl, v, s])) for s, pw in enumerate(powers)]
            mono = None
            if weighed[0]:
                # range cell j is mono-static delay cell nu = j / M: FFT bin (M - j) mod M
                # (CONVENTIONS.md), the same in every fold: the bins reversed but bin 0
                pw = powers[0] if n_look == 1 else powers[0] * scales[sl, v, 0, None]
                mono = pw.reshape(n, m_theta, 1, m_tau)
            total = None
            for s in range(1, len(zs)):
                if not weighed[s]:
                    continue
                pw = powers[s] if n_look == 1 else powers[s] * scales[sl, v, s, None]
                if s not in gathers:  # flat indices into the chunk's grids
                    lo, hi, w = (x[rs] for x in maps[s - 1])
                    gathers[s] = (lo + frame, hi + frame, w)
                lo, hi, w = gathers[s]
                flat_pw = pw.ravel()
                p_lo = np.take(flat_pw, lo)
                part = np.take(flat_pw, hi)
                part -= p_lo
                part *= w
                part += p_lo
                if total is not None:
                    total += part
                    continue
                total = part
                if mono is not None:  # the sums in the order mono, then each bi-static system
                    by = total.reshape(n, m_theta, folds, m_tau)
                    by[..., 0] += mono[..., 0]
                    by[..., 1:] += mono[..., :0:-1]
            if total is None:
                total = np.zeros((n, m_theta, folds, m_tau), dtype=np.float32)
                if mono is not None:
                    total[..., 0] = mono[..., 0]
                    total[..., 1:] = mono[..., :0:-1]
                total = total.reshape(n, -1)
            if blind is not None:
                # no peak outside the field of view; its cells still place a peak at the edge
                # between cells (left out there too, the edge's targets start off their lobes:
                # default scenario, 13 % more false estimates)
                seen = total.reshape(n, m_theta, m_r)[:, blind].copy()
                total.reshape(n, m_theta, m_r)[:, blind] = 0.0
            if tops[v]:
                g = total.reshape(n, m_theta, m_r)
                up, down = np.roll(g, 1, axis=1), np.roll(g, -1, axis=1)
                peak = (g >= up) & (g > down)
                peak[:, :, 1:] &= g[:, :, 1:] >= g[:, :, :-1]
                peak[:, :, :-1] &= g[:, :, :-1] > g[:, :, 1:]
                peak[:, :, m_tau:] = False
                cand = np.where(peak, g, -np.inf).reshape(n, -1)
                flat = np.argpartition(-cand, tops[v] - 1, axis=1)[:, : tops[v]]
                flat = np.take_along_axis(flat, np.argsort(-np.take_along_axis(cand, flat, 1), axis=1), 1)
                it, ir = flat // m_r, flat % m_r
            else:
                # each fold's peak: the first maximum in (angle, range) order, as one argmax would find it
                by_fold = total.reshape(n, m_theta, folds, m_tau)
                in_row = np.argmax(by_fold, axis=3)  # (n, M_theta, folds)
                it = np.argmax(np.take_along_axis(by_fold, in_row[..., None], axis=3)[..., 0], axis=1)  # (n, folds)
                ir = np.take_along_axis(in_row, it[:, None, :], axis=1)[:, 0] + np.arange(folds) * m_tau
                flat = it * m_r + ir
            if blind is not None:
                total.reshape(n, m_theta, m_r)[:, blind] = seen
            nb = np.stack([flat, ((it - 1) % m_theta) * m_r + ir, ((it + 1) % m_theta) * m_r + ir,
                           it * m_r + np.maximum(ir - 1, 0), it * m_r + np.minimum(ir + 1, m_r - 1)], axis=2)
            vals[v][sl] = np.take_along_axis(total, nb.reshape(n, -1), axis=1).reshape(n, widths[v], 5)
            peak_t[v][sl], peak_r[v][sl] = it, ir
        for s, sh in enumerate(shifts):  # at the bi-static cell below the peak's polar cell
            lo = maps[s][0][rs[:, None], flat]
            out_s[sl, :, s] = sh[np.arange(n)[:, None], lo]
    out = []
    for v in range(n_look):
        d_t, d_r = _peak_offsets(np.sqrt(vals[v].reshape(-1, 5).astype(float)))
        out.append((peak_r[v] + d_r.reshape(F, widths[v]), peak_t[v] + d_t.reshape(F, widths[v])))
    if with_shift:
        return out[0] + (out_s,)
    return out if many else out[0]


def search_lkc(spectra, q, df, *, num_antennas: int, folds: int = 1, cells: tuple[int, int] = (64, 32),
               per_system: bool = False) -> np.ndarray:
    """Lipschitz-Killing curvatures of the combined statistic's search, per frame, (F, 3).

    The search runs over r in ``folds`` mono-static delay windows and u = sin(theta) in [-1, 1). Each
    system's normalised matched filter is a unit-variance field whose gradient covariance in
    (nu_s, u) is ``diag((2 pi sigma_l)^2, (pi sigma_p)^2)`` (:func:`detect.torus_lkc`); in
    (r, u) it is that carried by ``J_s = d(nu_s, u) / d(r, u)``, ``Lambda_s``. The combined
    statistic is a chi-square field of 2 (S + 1) degrees of freedom whose components have
    different metrics: at a high peak system s carries a share ``a_s`` of it (Dirichlet(1, ...,
    1)) and the peak's curvature is ``sum_s a_s Lambda_s``, so ``L_2`` integrates the mean over
    the shares of ``sqrt(det(sum_s a_s Lambda_s))`` (:func:`_simplex_rule`; exact to leading
    order in the threshold, checked against noise-only searches in tests/test_direct.py), by
    the midpoint rule on ``cells`` (r, u) points. The mono-static window is periodic in r and u
    is periodic, so the boundary terms are dropped as on the single-system torus.

    With ``per_system``, also each system's own field over the same search, (F, S + 1, 3): the
    mono-static one is its torus, a bi-static one covers as much of its delay window as the
    searched ranges reach (about half of it for a cooperator near the radar: the bi-static
    window is 2 R of path).
    """
    F = q.shape[0]
    r_max = folds * SPEED_OF_LIGHT_M_S / (2.0 * df[0])
    q_r, q_u = cells[0] * folds, cells[1]
    rr = (np.arange(q_r) + 0.5) / q_r * r_max
    uu = (np.arange(q_u) + 0.5) / q_u * 2.0 - 1.0
    rg = np.broadcast_to(np.repeat(rr, q_u), (F, q_r * q_u))
    ug = np.broadcast_to(np.tile(uu, q_r), (F, q_r * q_u))
    _, d_r, d_u = _delays(rg, ug, q, df)  # (F, S + 1, Q)
    sigma_p = np.sqrt((num_antennas**2 - 1) / 12.0)
    n = len(spectra)
    lam = np.zeros((n, 3, F, rg.shape[1]))  # each system's metric: (0, 0), (0, 1), (1, 1) entries
    for s, sp in enumerate(spectra):
        w = np.abs(np.atleast_2d(sp)) ** 2
        l = np.arange(w.shape[1], dtype=float)
        mean = w @ l / w.sum(1)
        a2 = ((2 * np.pi) ** 2 * np.maximum(w @ l**2 / w.sum(1) - mean**2, 0.0))[:, None]  # (F or 1, 1)
        lam[s, 0] = a2 * d_r[:, s] ** 2
        lam[s, 1] = a2 * d_r[:, s] * d_u[:, s]
        lam[s, 2] = a2 * d_u[:, s] ** 2 + (np.pi * sigma_p) ** 2
    # det(sum_s a_s Lambda_s) = a^T D a for 2 x 2 metrics
    dmat = (0.5 * (lam[:, None, 0] * lam[None, :, 2] + lam[None, :, 0] * lam[:, None, 2])
            - lam[:, None, 1] * lam[None, :, 1])  # (n, n, F, Q)
    nodes, weights = _simplex_rule(n)
    acc = np.zeros((F, rg.shape[1]))
    for a, wt in zip(nodes, weights):
        acc += wt * np.sqrt(np.maximum(np.einsum("s,stfq,t->fq", a, dmat, a, optimize=True), 0.0))
    area = r_max * 2.0
    out = np.zeros((F, 3))
    out[:, 2] = acc.mean(1) * area
    if not per_system:
        return out
    own = np.zeros((F, n, 3))
    own[:, :, 2] = np.sqrt(np.maximum(np.einsum("ssfq->fsq", dmat), 0.0)).mean(-1) * area
    return out, own


def _simplex_rule(n: int):
    """Nodes (P, n) and weights (P,) of the mean over Dirichlet(1, ..., 1) shares ``a``.

    At a high peak of the combined statistic its 2 n real components point in a direction
    uniform on the sphere, so system s carries the share ``a_s`` of it, Dirichlet(1, ..., 1),
    and the peak's curvature is ``sum_s a_s Lambda_s``: the EC density takes the mean of
    ``sqrt(det(.))`` over the shares (by Jensen, the metric of the mean shares, used before,
    over-counts the peaks: about 2x on the paper's geometry).
    """
    if n == 1:
        return np.ones((1, 1)), np.ones(1)
    if n == 2:
        x, w = np.polynomial.legendre.leggauss(16)
        x = 0.5 * (x + 1.0)
        return np.stack([x, 1.0 - x], axis=1), 0.5 * w
    m = max(3, min(8, int(256 ** (1.0 / (n - 1)))))  # nodes per axis: 8 for S = 2, 6 for S = 3
    if m ** (n - 1) <= 1024:
        # Stick-breaking, v_i ~ Beta(1, n - 1 - i), a_i = v_i prod_{j < i} (1 - v_j): a product of
        # Gauss-Jacobi rules, exact for polynomials of degree 2 m - 1 in each v_i. The integrand
        # (the square root of a positive quadratic form) is smooth: at S = 2 the L_2 of SUMO
        # frames is within 3e-5 of a 32 x 32 rule's, where 256 Halton points were 5e-3 off at
        # 5x the time (1,024 nodes per frame and cell).
        from scipy.special import roots_sh_jacobi

        axes = []
        for i in range(n - 1):
            x, w = roots_sh_jacobi(m, n - 1 - i, 1)  # weight (1 - v)^(n - 2 - i) on [0, 1]
            axes.append((x, w / w.sum()))
        v = np.stack(np.meshgrid(*[x for x, _ in axes], indexing="ij"), -1).reshape(-1, n - 1)
        weights = np.prod(np.stack(np.meshgrid(*[w for _, w in axes], indexing="ij"), -1).reshape(-1, n - 1), 1)
        rest = np.concatenate([np.ones((len(v), 1)), np.cumprod(1.0 - v, axis=1)], axis=1)
        nodes = np.concatenate([v * rest[:, :-1], rest[:, -1:]], axis=1)
        return nodes, weights
    # many systems: spacings of sorted points of a Halton sequence (uniform on the simplex)
    from scipy.stats import qmc

    u = np.sort(qmc.Halton(d=n - 1, scramble=False).random(257)[1:], axis=1)
    edges = np.concatenate([np.zeros((len(u), 1)), u, np.ones((len(u), 1))], axis=1)
    return np.diff(edges, axis=1), np.full(len(u), 1.0 / len(u))


def _distinct_rows(key):
    """Rows of ``key`` (F, D) computed once: the first frame of each distinct row and each
    frame's distinct row, (U,) and (F,)."""
    _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    return first, inverse.ravel()


def search_threshold(pfa, spectra, q, df, *, num_antennas: int, grid: tuple[int, int]) -> np.ndarray:
    """Thresholds of :func:`direct_estimate`'s CFAR rule, per frame: (F, S + 2).

    ``spectra`` the S + 1 systems' code spectra ((F or 1, L_s) each), ``q`` (F, S, 2) the
    transmitters in the radar frame, ``df`` (S + 1,). A candidate is a detection if the
    combined statistic exceeds column 0 or any one system's part of it exceeds that system's
    column (1 + s): a target that only one system sees is not diluted by the others' noise.
    The tests are taken at the statistic's local maximum (:func:`_refined_tests`), so the
    thresholds are those of the continuous search.

    The combined statistic is a sum of S + 1 chi-square fields of 2 degrees of freedom, each
    normalised by its own noise estimate (modelled as one estimate from all systems'
    samples), over the search of :func:`search_lkc`. Each system's own part is bounded by the
    maximum of its own field over the same search (``search_lkc(per_system=True)``: for a
    bi-static system, the part of its delay window that the searched ranges reach).
    Each test gets the same level p, set so that the union of the S + 2 tests has ``pfa``:
    (S + 2) p less the frames where a part and the combined statistic both pass
    (:func:`_overlap`).

    Measured (``harness localize``, S = 1, 20,000 noise-only frames per file, each system's
    own peak and, before its first detection, the nearest window's four highest peaks tested
    before a frame stops):
    frames with a detection 189 and 178 at pfa 1e-2 (noise variance 1 and 100; nominal 200,
    95 % interval [173, 228]), 17 and 16 at 1e-3 (nominal 20, [12, 29]). The combined test
    is the conservative one: the grid samples some of its continuous peaks low (testing
    the four highest peaks, not the grid's maximum alone, took back most of what a 4x finer
    grid finds), and where the bi-static field is elongated in range (the
    path grows slowly with range between the radar and a cooperator ahead) its exceedances
    come in clumps that the expected EC counts one by one: the EC density itself is exact
    for mixed metrics to 0.2-3 % (README, "Pfa").
    """
    n_sys = len(spectra)
    # The curvatures depend on the frame's geometry and codes only: frames that share both (a
    # fixed scene, as in harness bench) are integrated once.
    per_frame = [np.atleast_2d(sp) for sp in spectra]
    key = np.concatenate([q.reshape(len(q), -1)] + [np.broadcast_to(np.abs(sp) ** 2, (len(q), sp.shape[1]))
                                                     for sp in per_frame], axis=1)
    first, inverse = _distinct_rows(key)
    distinct = [sp if len(sp) == 1 else sp[first] for sp in per_frame]
    lkc, own = search_lkc(distinct, q[first], df, num_antennas=num_antennas, per_system=True)  # one window (see caller)
    noise_dof = sum(num_antennas * sp.shape[1] for sp in per_frame)

    def levels(p):
        eta = np.empty((len(first), n_sys + 1))
        eta[:, 0] = detect.threshold(p, lkc=lkc, dof=2 * n_sys, noise_dof=noise_dof)
        for s, sp in enumerate(per_frame):
            eta[:, 1 + s] = detect.threshold(p, lkc=own[:, s], dof=2, noise_dof=num_antennas * sp.shape[1])
        return eta

    if n_sys == 1:  # the radar alone: its part is the combined statistic, one test
        return levels(pfa)[inverse]
    # Each test at level p: the union is (S + 2) p less the frames where a system's part and
    # the combined statistic both pass (:func:`_overlap`), a tenth of those where a part does.
    p = np.full(len(first), pfa / (n_sys + 1))
    for _ in range(3):
        eta = levels(p)
        p = pfa / (n_sys + 1 - _overlap(eta, n_sys).sum(1))
    return levels(p)[inverse]


def _overlap(eta, n_sys: int):
    """Share of the noise-only frames whose system-s part passes (``eta[:, 1 + s]``) that pass
    the combined test (``eta[:, 0]``) too, (F, S + 1).

    Above a high threshold a chi-square maximum overshoots by an exponential of mean 1 (in
    units of chi2 / 2), and the other S systems' parts at the same point add a Gamma(S) of
    noise, so the combined statistic exceeds the part's threshold by a Gamma(S + 1):
    ``P(Gamma(S + 1) > eta_0 - eta_s)``. (S = 1, pfa 1e-2, 20,000 noise frames: 14 frames
    passed both tests of 134 that passed a part's; this gives 0.14.)
    """
    from scipy.special import gammaincc

    return gammaincc(n_sys, np.maximum(eta[:, :1] - eta[:, 1:], 0.0))


def direct_estimate(
    ys,
    codes,
    *,
    bandwidth_hz: float,
    radar_xy,
    coop_xy,
    broadside_rad=0.0,
    num_targets: int | None = None,
    detection: Literal["known", "cfar"] = "known",
    pfa: float = DEFAULT_PFA,
    max_targets: int = DEFAULT_MAX_TARGETS,
    noise_var=None,
    grid: tuple[int, int] | None = None,
    pose: PoseUncertainty | None = None,
    search_range_m: float | None = None,
    max_doa_rad: float | None = None,
    max_joint_iterations: int = 20,
    max_iterations: int = 30,
    merge_coincident: bool = True,
) -> DirectEstimates:
    """Joint position-domain estimate of K targets from the mono- and S bi-static systems.

    Parameters
    ----------
    ys : sequence of S + 1 array_like, complex, shapes (F, N, L_s)
        Frequency-domain observations: the mono-static system first, then one per cooperator.
    codes : sequence of S + 1 array_like, shapes (L_s,) or (F, L_s)
        The systems' time-domain spreading codes, in the same order.
    bandwidth_hz : float
        Chip rate of every system; ``df_s = bandwidth_hz / L_s``.
    radar_xy : array_like, shape (F, 2) or (2,)
        Receive array (and mono-static transmitter), metres.
    coop_xy : array_like, shape (F, S, 2) or (S, 2)
        Cooperators' transmitters, metres (S = 0: the mono-static system alone).
    broadside_rad : array_like, shape (F,) or scalar
        Array broadside, radians counter-clockwise from +x.
    num_targets : int, optional
        K, the number of targets to extract (``detection="known"``; ignored by ``"cfar"``).
    detection : {"known", "cfar"}
        ``"known"``: extract exactly ``num_targets``. ``"cfar"``: each frame stops when
        neither the search's peak nor any system's own peak passes the tests: the combined
        statistic (each system's matched-filter power at the location over its residual
        noise power, summed) or one system's part of it above the threshold at which a
        frame of noise alone gives a detection with probability ``pfa``
        (:func:`search_threshold`); after at most ``max_targets``.
    pfa : float
        Per-frame false-alarm probability of ``"cfar"``, in (0, 0.1].
    max_targets : int
        Cap on the detections per frame of ``"cfar"`` (>= 1).
    noise_var : array_like, shape (F, S + 1) or (S + 1,), optional
        A first guess of each system's noise variance, which weighs the systems during
        detection (e.g. the single-system estimators' residual power). Default: equal.
        Whatever the guess, the fit ends with each system's noise variance re-estimated
        from its own residual and a re-fit weighted by it (the maximum-likelihood weights);
        frames whose estimated relative noise levels differ from the guess by more than 30x
        are detected again under the estimated ones.
    grid : (M_tau, M_theta), optional
        FFT grid of every system (the range cells are the mono-static delay cells);
        default ``DEFAULT_GRID["direct"]`` (:func:`~harness.localize.estimate.default_grid`).
    pose : PoseUncertainty, optional
        How far the reported geometry (``radar_xy``, ``coop_xy``, ``broadside_rad``) and the
        cooperators' clocks may be off (:mod:`harness.scene.pose`). Each bi-static delay of
        each target then gets an offset with the prior variance they allow, fitted with the
        locations (a hybrid maximum-a-posteriori fit): a system is trusted as far as its
        geometry is known. The mono-static system is pose-free in the radar frame. Default
        (or all zero): the geometry is exact.
    search_range_m : float, optional
        Ranges searched: ``[0, n R)``, ``R = c / (2 df_0)`` the mono-static unambiguous range
        and ``n = ceil(search_range_m / R - 0.01)``. Echoes from beyond ``R`` fold into every
        system's delay window, each its own way (the bi-static path grows differently), so
        where a cooperator sees the target the systems together place it at its true range;
        one system alone cannot tell the folds apart. Default ``R`` (one window).
    max_doa_rad : float, optional
        The receive array's field of view, ``|DOA| <= max_doa_rad`` (in (0, pi/2]): no
        detection starts at a search peak outside it (no echo comes from where the antennas
        have no gain; near endfire a peak is often the alias of a location's mirror, whose
        steering vector is within a beamwidth of it). The fits are not bounded by it: a bound
        at the edge split the edge's targets in two. `junction` (170 deg), seed 1: 63 of
        coop's 443 false estimates lay outside the field of view; with it coop's errors above
        1 m 88 -> 70, false estimates 0.0615 -> 0.0593 a frame. The CFAR thresholds stay those
        of the whole u range: the smaller search's false-alarm probability is at most ``pfa``.
        Default: the whole half plane.
    max_joint_iterations, max_iterations : int
        Levenberg-Marquardt step caps of the re-fits after each detection and of the last.
    merge_coincident : bool
        ``"cfar"``: where two detections lie within a quarter of a resolution cell of each
        other in range and in sin(DOA) at once (one echo,
        :func:`harness.localize.ghosts.joint_coincident`), the weaker is removed and the
        frame re-fitted without it. ``False`` reports both as the fit left them.

    Returns
    -------
    DirectEstimates
        With ``"cfar"``, K = ``max_targets`` and ``count`` says how many are detections
        (NaN locations and zero amplitudes beyond).
    """
    ys = [np.asarray(y) for y in ys]
    if not ys or any(y.ndim != 3 for y in ys):
        raise ValueError(f"ys must be a non-empty sequence of (F, N, L_s) arrays, got {[y.shape for y in ys]}")
    F, N = ys[0].shape[:2]
    if any(y.shape[:2] != (F, N) for y in ys):
        raise ValueError(f"every system needs the same F and N, got {[y.shape for y in ys]}")
    if len(codes) != len(ys):
        raise ValueError(f"need one code per system ({len(ys)}), got {len(codes)}")
    spectra = []
    for y, code in zip(ys, codes):
        code = np.asarray(code)
        if code.shape not in ((y.shape[2],), (F, y.shape[2])):
            raise ValueError(f"code must have shape ({y.shape[2]},) or ({F}, {y.shape[2]}), got {code.shape}")
        sp = code_spectrum(code)
        spectra.append(sp if sp.ndim == 2 else sp[None])
    n_sys = len(ys)
    radar_xy = np.broadcast_to(np.asarray(radar_xy, dtype=float), (F, 2))
    coop = np.asarray(coop_xy, dtype=float)
    if coop.shape not in ((n_sys - 1, 2), (F, n_sys - 1, 2)):
        raise ValueError(f"coop_xy must have shape ({n_sys - 1}, 2) or ({F}, {n_sys - 1}, 2) for {n_sys} systems, "
                         f"got {coop.shape}")
    coop = np.broadcast_to(coop, (F, n_sys - 1, 2))
    broadside = np.broadcast_to(np.asarray(broadside_rad, dtype=float), (F,))
    cfar, K = detection_count(detection, num_targets=num_targets, pfa=pfa, max_targets=max_targets)
    if pose is not None and not isinstance(pose, PoseUncertainty):
        raise TypeError(f"pose must be a PoseUncertainty or None, got {type(pose).__name__}")
    m_tau, m_theta = (default_grid("direct", max(y.shape[2] for y in ys), N) if grid is None
                      else (int(grid[0]), int(grid[1])))
    if m_tau < max(y.shape[2] for y in ys) or m_theta < N:
        raise ValueError(f"grid (M_tau, M_theta) must be at least (L, N), got {(m_tau, m_theta)}")
    nv = np.ones((F, n_sys)) if noise_var is None else np.broadcast_to(np.asarray(noise_var, float), (F, n_sys))
    if not np.all(np.isfinite(nv) & (nv > 0)):
        raise ValueError(f"noise_var must be finite and positive, got {noise_var}")
    # Each frame's systems at unit RMS, the guess in the same units: the fit's damping floor is
    # relative to its largest curvature, which mixes amplitudes (whose curvature does not scale
    # with the data) and locations (whose does), and the search runs in single precision; the
    # estimate is not to depend on the data's scale (a system recorded at 1e-15 froze its
    # locations and detected up to the cap).
    rms = np.stack([np.sqrt(_power(y) / (y.shape[1] * y.shape[2])) for y in ys], axis=1)
    rms = np.where(rms > 0, rms, 1.0)
    ys = [y / rms[:, s, None, None] for s, y in enumerate(ys)]
    nv = nv / rms**2
    df = np.array([bandwidth_hz / y.shape[2] for y in ys])
    q = world_to_radar(coop, radar_xy, broadside) if n_sys > 1 else np.zeros((F, 0, 2))
    r_unamb = SPEED_OF_LIGHT_M_S / (2.0 * df[0])
    if search_range_m is not None and not (np.isfinite(search_range_m) and search_range_m > 0):
        raise ValueError(f"search_range_m must be finite and positive, got {search_range_m}")
    folds = search_folds(search_range_m, r_unamb)
    if max_doa_rad is not None and not (0.0 < max_doa_rad <= np.pi / 2):
        raise ValueError(f"max_doa_rad must be in (0, pi/2], got {max_doa_rad}")
    u_max = 1.0 if max_doa_rad is None else min(1.0, float(np.sin(max_doa_rad)))

    # One window's threshold for any number of folds: the folds share the mono-static field and
    # a far fold must beat the nearest (_pick_fold), so the search's noise peaks are those of
    # one window (measured, S = 1, pfa 1e-2, 6,000 noise frames: 30 detections with one
    # window's threshold over three folds, 9 with three windows'; 94 / 20,000 with one fold).
    eta = (search_threshold(pfa, spectra, q, df, num_antennas=N, grid=(m_tau, m_theta)) if cfar
           else np.full((F, n_sys + 1), np.nan))
    r = np.zeros((F, K))
    u = np.zeros((F, K))
    amp = np.zeros((F, n_sys, K), dtype=complex)
    nv_out = np.zeros((F, n_sys))
    count = np.zeros(F, dtype=np.int64)
    info, vec = np.zeros((F, 2 * (n_sys - 1), 2 * (n_sys - 1))), np.zeros((F, 2 * (n_sys - 1)))
    blk = direct_block_frames(K, n_sys, detection="cfar" if cfar else "known", grid=(m_tau, m_theta), folds=folds)
    for i in range(0, F, blk):
        sl = slice(i, i + blk)
        args = ([y[sl].astype(complex, copy=False) for y in ys], [sp if len(sp) == 1 else sp[sl] for sp in spectra],
                q[sl], df, K, (m_tau, m_theta), folds)
        r[sl], u[sl], amp[sl], nv_out[sl], count[sl], info[sl], vec[sl] = _block(
            *args, 1.0 / nv[sl], max_joint_iterations, max_iterations, pose, eta[sl] if cfar else None, u_max,
            merge_coincident)
        # Detection weighs the systems by the first guess; where the residuals show the noise
        # levels differ by more than 30x from it (e.g. no guess, one system 40 dB noisier:
        # its noise swamps the combined statistic), detect again under the estimated weights.
        # Smaller differences only re-weigh the last fit (last_fit and the polish in _block).
        rel = (nv_out[sl] / nv_out[sl, :1]) / (nv[sl] / nv[sl, :1])
        redo = np.flatnonzero(np.max(np.abs(np.log(rel)), axis=1) > np.log(_REDETECT_RATIO))
        if redo.size:
            sub = ([y[redo] for y in args[0]], [sp if len(sp) == 1 else sp[redo] for sp in args[1]], args[2][redo],
                   *args[3:])
            fr = np.arange(F)[sl][redo]
            r[fr], u[fr], amp[fr], nv_out[fr], count[fr], info[fr], vec[fr] = _block(
                *sub, 1.0 / nv_out[fr], max_joint_iterations, max_iterations, pose, eta[fr] if cfar else None,
                u_max, merge_coincident)
    amp *= rms[:, :, None]
    nv_out *= rms**2
    order = np.argsort(-np.sqrt((np.abs(amp) ** 2 / nv_out[:, :, None]).sum(1)), axis=1, kind="stable")
    r = np.take_along_axis(r, order, axis=1)
    u = np.take_along_axis(u, order, axis=1)
    amp = np.take_along_axis(amp, order[:, None], axis=2)
    local = np.stack([r * np.sqrt(1 - u**2), r * u], axis=-1)
    return DirectEstimates(xy_m=radar_to_world(local, radar_xy, broadside), range_m=r, doa_rad=np.arcsin(u),
                           amplitude=amp, noise_var=nv_out, count=count if cfar else None,
                           calibration_info=info, calibration_vec=vec)


#: A candidate in a farther fold must explain the data better than its alias in the nearest
#: fold by the matched-filter power that noise exceeds at one location with this
#: probability (:func:`_pick_fold`).
_FOLD_PFA = 1e-3
#: Levenberg-Marquardt steps on each of the two fold hypotheses before they are compared.
_FOLD_ITERATIONS = 5


def _candidate_stats(joint, res_z, noise, r, u, theta):
    """Combined statistic (F, C) and matched filters (F, S + 1, C) at candidates (r, u) (F, C),
    the bi-static delays under the frames' calibration ``theta`` (F, S, 3)."""
    nu, _, _ = joint.model_delays(r, u, theta)
    g = np.empty((r.shape[0], len(joint.models), r.shape[1]), dtype=complex)
    stats = np.zeros(r.shape)
    for s, m in enumerate(joint.models):
        a, b = m.phases(nu[:, s], u)
        g[:, s] = np.einsum("fjp,fpl,fjl->fj", a, res_z[s], b, optimize=True)
        stats += np.abs(g[:, s]) ** 2 / (np.asarray(m.norm).reshape(-1, 1) * noise[:, s, None])
    return stats, g


def _alone_costs(cur, res_z, res, idx, noise, norms, theta, r, u, g0=None):
    """Cost of each hypothesis (columns of ``r``, ``u`` (n, H)) for frames ``idx`` of ``cur``,
    each refined alone on the residual for :data:`_FOLD_ITERATIONS` steps: list of H (n,) arrays.

    ``res_z``, ``res`` the residuals (de-spread and not), ``noise`` (., S + 1), ``norms`` and
    ``theta`` already taken at ``idx``; ``g0`` (n, S + 1, H) the matched filters at the
    hypotheses, if known. The hypotheses go through one fit as H copies of the frames (every
    step is per frame): a fit's fixed cost is paid once, not H times.
    """
    n, H = r.shape
    rep = np.tile(idx, H)  # hypothesis-major: row h n + i is frame idx[i] under hypothesis h
    single = _Joint([z[rep] for z in res_z], [_power(y[rep]) for y in res], [m.take(rep) for m in cur.models],
                    cur.q[rep], cur.df, cur.weights[rep], cur.pose, cur.prior_scale[rep])
    r_h, u_h = r.T.reshape(-1, 1), u.T.reshape(-1, 1)
    theta_h = np.tile(theta, (H, 1, 1))
    if g0 is None:
        _, g0 = _candidate_stats(single, single.zs, np.tile(noise[idx], (H, 1)), r_h, u_h, theta_h)
    else:  # (n, S + 1, H) -> hypothesis-major rows (H n, S + 1, 1)
        g0 = np.transpose(g0, (2, 0, 1)).reshape(H * n, -1, 1)
    cost = single.lm(r_h, u_h, g0 / np.tile(norms, (H, 1))[:, :, None], theta_h, iterations=_FOLD_ITERATIONS)[-1]
    return list(cost.reshape(H, n))


def _refined_tests(cur, res_z, res, idx, noise, norms, theta, r, u, g0, eta):
    """The CFAR tests of candidates ``idx`` at the local maximum of the statistic near (r, u) (n,).

    The grid's interpolated peak lies below the continuous maximum by an amount that depends
    on how each system's delay cells fall on the range grid, which no closed form follows; the
    thresholds are those of the continuous search (:func:`search_threshold`). Each candidate is
    refined alone on its residual for :data:`_FOLD_ITERATIONS` steps, weighted by the systems'
    noise estimates (so the fit's cost falls as the statistic rises), and tested there. The
    calibration stays the frame's. Returns the refined r, u, statistic, amplitudes
    (n, S + 1) and the tests' outcome (n,) bool.
    """
    single = _Joint([z[idx] for z in res_z], [_power(y[idx]) for y in res], [m.take(idx) for m in cur.models],
                    cur.q[idx], cur.df, 1.0 / noise[idx], cur.pose, np.ones(idx.size))
    r1, u1, _, _, _ = single.lm(r[:, None], u[:, None], (g0 / norms)[:, :, None], theta,
                                iterations=_FOLD_ITERATIONS)
    st, g = _candidate_stats(cur.take(idx), [z[idx] for z in res_z], noise[idx], r1, u1, theta)
    amp = g[:, :, 0] / norms
    return r1[:, 0], u1[:, 0], st[:, 0], amp, _passes(st[:, 0], amp, norms, noise[idx], eta)


#: Candidates that fail the tests on the grid but reach this fraction of a threshold are
#: refined and tested again (:func:`_refined_tests`). On 20,000 noise-only frames (S = 1,
#: pfa 1e-2) refining every failing candidate and refining those above 0.7 detected in the
#: same 171 frames (refinement raised the statistic by 1.4 % at the median).
_REFINE_FROM = 0.7

#: Local maxima of the search's nearest window looked at before a frame with no detection
#: stops (:func:`_block`).
#: Noise-only frames (S = 1, cooperator at (30, 0) m, 40,000 frames at pfa 1e-2, nominal
#: 400): frames with a detection 325 with the search's peak alone, 343 with 4, 344 with 16.
_TOP_PEAKS = 4


def _near(stat, amp, norms, noise, eta):
    """Whether a candidate's statistic or a system's part reaches :data:`_REFINE_FROM` of its threshold, (n,)."""
    part = np.abs(amp) ** 2 * norms / noise
    return (stat > _REFINE_FROM * eta[:, 0]) | np.any(part > _REFINE_FROM * eta[:, 1:], axis=1)


def _passes(stat, amp, norms, noise, eta):
    """The CFAR tests of candidates (:func:`search_threshold`): the combined statistic ``stat``
    (n,) over ``eta[:, 0]``, or any system's share (amplitudes ``amp`` (n, S + 1)) over its own."""
    part = np.abs(amp) ** 2 * norms / noise
    return (stat > eta[:, 0]) | np.any(part > eta[:, 1:], axis=1)


def _pick_fold(gain, n_sys: int):
    """Whether a candidate in a farther fold goes to its alias in the nearest fold instead, (F,) bool.

    ``gain`` (F,): how much better the far candidate explains the data than its alias
    (``r mod R``, same u), each fitted alone, in units of the statistic (chi2 / 2).

    Every system's delay is periodic, so a target at ``r`` explains the mono-static data as
    well at ``r mod R + j R`` for every fold j; the bi-static paths of the folds differ, by
    about ``R (1 + cos alpha)`` (alpha between the look direction and the cooperator's path
    to the target), a whole bi-static period when the cooperator is near the radar. A farther
    fold is kept only where it beats its alias in the nearest fold by more than the
    ``_FOLD_PFA`` point of a chi-square of 2 (S + 1) dof (in units of chi2 / 2): an echo that
    one system alone sees, or whose folds the geometry cannot tell apart, stays where a
    single radar would put it, and a nearer target is the likelier (radar equation).
    """
    from scipy.special import gammainccinv

    return gain <= gammainccinv(n_sys, _FOLD_PFA)


def _residual_powers(joint, ys, r, u, amp, theta):
    """||y_s - model_s||^2 per system, (F, S + 1)."""
    nu, _, _ = joint.model_delays(r, u, theta)
    out = []
    for s, (m, y) in enumerate(zip(joint.models, ys)):
        a, b = m.phases(nu[:, s], u)
        out.append(_power(m.residual(y, amp[:, s], a, b)))
    return np.stack(out, axis=1)


def _block(ys, spectra, q, df, K, grid, folds, weights, max_joint_iterations, max_iterations, pose=None, eta=None,
           u_max=1.0, merge_coincident=True):
    """Successive detection in the position domain and joint re-fits, one block of frames.

    With ``eta`` (F, S + 2), the CFAR thresholds (:func:`search_threshold`),
    each frame stops at the first candidate that passes none of the tests, after at most K
    detections; without, every frame extracts K. Returns r, u (F, K) (NaN beyond a frame's
    count), amplitudes (F, S + 1, K) (0 beyond), each system's noise estimate (F, S + 1) and
    the counts (F,). ``u_max``: the field of view (|sin DOA| <= u_max) searched.
    ``merge_coincident`` (CFAR): two detections on one echo are re-fitted as one
    (:func:`_merge_coincident`).
    """
    F, N = ys[0].shape[:2]
    m_tau, m_theta = grid
    models = [_Model(sp, N, y.shape[2]) for y, sp in zip(ys, spectra)]
    zs = [sp.conj()[:, None, :] * y for y, sp in zip(ys, spectra)]
    joint = _Joint(zs, [_power(y) for y in ys], models, q, df, weights, pose)
    n_sys = len(ys)
    n_obs = np.array([N * y.shape[2] for y in ys], dtype=float)
    dr_m = SPEED_OF_LIGHT_M_S / (2.0 * df[0] * m_tau)
    r = np.full((F, K), np.nan)
    u = np.full((F, K), np.nan)
    amp = np.zeros((F, n_sys, K), dtype=complex)
    theta = np.zeros((F, n_sys - 1, 3))  # each frame's calibration (harness.scene.pose)
    count = np.zeros(F, dtype=np.int64)
    if K == 0:
        s2 = 2 * (n_sys - 1)
        return (r, u, amp, np.stack([_power(y) for y in ys], axis=1) / n_obs, count, np.zeros((F, s2, s2)),
                np.zeros((F, s2)))
    norms = np.stack([np.broadcast_to(m.norm, (F,)) for m in models], axis=1)
    # The maps depend on the transmitters' positions only: frames that share them (a fixed
    # scene, an observation file's frames) share one map.
    first, at = _distinct_rows(q.reshape(F, -1))
    maps = _bi_cell_maps(q[first], df, grid, dr_m, folds)
    windows = _offset_windows(q, df, grid, joint.pose)
    prior_used = joint.prior_scale.copy()  # the prior's scale of each frame's last fit
    act = np.arange(F)  # frames still detecting
    cur = joint  # their systems
    res = list(ys)  # their residuals, not de-spread

    w_used = joint.weights.copy()  # the weights of each frame's last fit
    # each system's power grids of the latest search, row i for frame act[i] (CFAR only)
    grids = [np.empty((F, m_theta * m_tau), np.float32) for _ in ys] if eta is not None else None

    def last_fit(idx, n, noise_n):
        """The last fit (max_iterations) of frames ``idx`` that stop with n targets, weighted
        by their residuals' noise estimates ``noise_n`` (the maximum-likelihood weights: the
        polish below then has nothing to re-weigh)."""
        if n < 2:
            return  # the first detection was fitted alone already
        sub = joint.take(idx)
        sub.weights, sub.prior_scale = 1.0 / noise_n, np.ones(idx.size)
        w_used[idx], prior_used[idx] = sub.weights, 1.0
        r[idx, :n], u[idx, :n], amp[idx, :, :n], theta[idx], _ = _fit(
            sub, r[idx, :n], u[idx, :n], amp[idx, :, :n], theta[idx], iterations=max_iterations)

    for k in range(K):
        res_z = [m.s.conj()[:, None, :] * y for y, m in zip(res, cur.models)]
        warm = k == 0 and cur.fits_offsets and windows.max(initial=0) > 0
        # the search's power grids are kept (``grids``) for the searches before a frame stops (below)
        if warm:
            i_r, i_t, i_s = _statistic_peaks(res_z, cur.weights / norms[act], maps, grid, windows[act], folds,
                                             rows=at[act], with_shift=True, keep=grids, u_max=u_max)
        else:
            i_r, i_t = _statistic_peaks(res_z, cur.weights / norms[act], maps, grid, windows[act], folds,
                                        rows=at[act], keep=grids, u_max=u_max)
        rc, uc = _to_params(i_r, i_t, folds * m_tau, m_theta, dr_m, u_max)  # (F, folds): each fold's peak
        if folds > 1:  # and each peak's alias in the nearest fold
            rc = np.concatenate([rc, np.mod(rc, dr_m * m_tau)], axis=1)
            uc = np.concatenate([uc, uc], axis=1)
        rc = np.maximum(rc, _MIN_RANGE_M)
        # each system's matched-filter power over its noise estimate (the residual with the
        # candidate in it: homogeneous of degree 0 in the data, harness.localize.detect)
        noise = np.stack([np.maximum(_power(x), 1e-300) for x in res], axis=1) / (n_obs - 2 * k)
        stats, gc = _candidate_stats(cur, res_z, noise, rc, uc, theta[act])
        if folds > 1:
            best = np.argmax(stats[:, :folds], axis=1)
            far = np.flatnonzero(best > 0)
            alias = np.zeros(act.size, dtype=bool)
            # the hypotheses: the far fold's peak, its alias in the nearest fold, the nearest's own
            cols = np.stack([best, folds + best, np.zeros_like(best)], axis=1)
            pair_r, pair_u = np.take_along_axis(rc[far], cols[far], 1), np.take_along_axis(uc[far], cols[far], 1)
            pair_g, pair_n = np.take_along_axis(gc[far], cols[far, None], 2), norms[act][far]
            if far.size and eta is not None:
                # A frame whose candidate fails every test under all three stops whichever the
                # decision picks (none near endfire, where the mirror is compared next): no fits.
                pair_st = np.take_along_axis(stats[far], cols[far], 1)
                hope = np.any([_passes(pair_st[:, h], pair_g[:, :, h] / pair_n, pair_n, noise[far], eta[act[far]])
                               for h in range(3)], axis=0)
                hope |= np.any(np.abs(pair_u) > 1.0 - 1.0 / N, axis=1)
                far, pair_r, pair_u, pair_g, pair_n = far[hope], pair_r[hope], pair_u[hope], pair_g[hope], pair_n[hope]
            if far.size:
                # A far fold against the nearest fold (its own peak and the far one's alias), each
                # refined alone first: at their grid positions they differ by more than the
                # margin for strong echoes.
                cost = _alone_costs(cur, res_z, res, far, noise, pair_n, theta[act[far]], pair_r, pair_u, pair_g)
                # the weighted cost of one unit of the statistic (chi2 / 2): w_0 sigma_0^2
                unit = cur.weights[far, 0] * noise[far, 0]
                alias[far] = _pick_fold((np.minimum(cost[1], cost[2]) - cost[0]) / unit, n_sys)
                # the nearest fold's better hypothesis: the alias, or its own peak (column 0)
                own = alias[far] & (cost[2] < cost[1])
                rc[far[own], folds + best[far[own]]] = rc[far[own], 0]
                uc[far[own], folds + best[far[own]]] = uc[far[own], 0]
                gc[far[own], :, folds + best[far[own]]] = gc[far[own], :, 0]
                stats[far[own], folds + best[far[own]]] = stats[far[own], 0]
            j = (best + folds * alias)[:, None]
        else:
            j = np.zeros((act.size, 1), dtype=int)
        rk, uk = np.take_along_axis(rc, j, 1)[:, 0], np.take_along_axis(uc, j, 1)[:, 0]
        if warm:  # the bi-static shift at the chosen peak (an alias: its fold's peak)
            sh0 = i_s[np.arange(len(i_s)), j[:, 0] % folds]
        stat = np.take_along_axis(stats, j, 1)[:, 0]
        ak = np.take_along_axis(gc, j[:, None], 2)[:, :, 0] / norms[act]
        # Near endfire a location and its mirror across broadside (u -> -u) have steering
        # vectors within half a main lobe of each other, and the grid has one column (u = 1)
        # for both sides. Each side is refined alone for a few steps and the better fit kept:
        # the bi-static delays, metres apart, pick the side where the cooperator sees the
        # target, the array's own phase where it does not (a statistic alone would follow the
        # bi-static noise there).
        mir = np.flatnonzero(np.abs(uk) > 1.0 - 1.0 / N)
        if mir.size:
            cost = _alone_costs(cur, res_z, res, mir, noise, norms[act[mir]], theta[act[mir]],
                                np.repeat(rk[mir, None], 2, 1), uk[mir, None] * np.array([1.0, -1.0]))
            flip = mir[cost[1] < cost[0]]
            if flip.size:  # (rk, uk, stat, ak and sh0 are this iteration's own arrays)
                st_m, g_m = _candidate_stats(cur.take(flip), [z[flip] for z in res_z], noise[flip], rk[flip, None],
                                             -uk[flip, None], theta[act[flip]])
                uk[flip], stat[flip] = -uk[flip], st_m[:, 0]
                ak[flip] = g_m[:, :, 0] / norms[act[flip]]
                if warm:  # the search's shift was the other side's
                    sh0[flip] = 0.0
        if eta is not None:
            hit = _passes(stat, ak, norms[act], noise, eta[act])
            near = np.flatnonzero(~hit & _near(stat, ak, norms[act], noise, eta[act]))
            if near.size:
                r_n, u_n, st_n, a_n, ok_n = _refined_tests(cur, res_z, res, near, noise, norms[act[near]],
                                                          theta[act[near]], rk[near], uk[near],
                                                          ak[near] * norms[act[near]], eta[act[near]])
                j_n = near[ok_n]
                rk[j_n], uk[j_n], stat[j_n], ak[j_n] = r_n[ok_n], u_n[ok_n], st_n[ok_n], a_n[ok_n]
                hit[j_n] = True

            # Before a frame stops, its residuals are searched again under other weights (below,
            # in this order): the searches share each system's transforms. First with the
            # search weighted as the tests are (each system by its residual's noise): under the
            # first-guess weights a system whose residual still holds much power (a strong echo
            # the fit has not yet calibrated) owns every peak of the search, and none passes the
            # tests while the other system's targets do. Only where the residuals weigh the
            # systems 1.5x or more away from the search's weights (elsewhere it finds the first
            # search's peak).
            rel = noise * cur.weights
            miss = np.flatnonzero(~hit & (np.ptp(np.log(rel), axis=1) > np.log(1.5)))
            pend = np.flatnonzero(~hit)
            if pend.size:
                n_p = norms[act[pend]]
                tests_w = 1.0 / (noise[pend] * n_p)  # each system by its residual's noise, as the tests are
                specs = (([("tests", tests_w, 0)] if miss.size else [])
                         + [(s, np.where(np.arange(n_sys) == s, 1.0 / n_p, 0.0), 0) for s in range(n_sys) if n_sys > 1]
                         + ([("top", tests_w, _TOP_PEAKS)] if k == 0 else []))
                searches = {name: v for v, (name, _, _) in enumerate(specs)}  # name -> index into ``found``
                if specs:
                    found = _statistic_peaks([z[pend] for z in res_z], np.stack([w for _, w, _ in specs], axis=1),
                                             maps, grid, windows[act[pend]], folds, rows=at[act[pend]],
                                             top=[t for _, _, t in specs], kept=(grids, pend), u_max=u_max)

            def take(idx, r_, u_, a_):
                """Frames ``idx`` (of ``act``) detect (r_, u_) with amplitudes a_."""
                rk[idx], uk[idx], ak[idx] = r_, u_, a_
                if warm:  # not the first search's peak: its bi-static shift is not this one's
                    sh0[idx] = 0.0
                hit[idx] = True

            def candidates(idx, name, width):
                """The first ``width`` peaks of search ``name`` in frames ``idx`` (of ``act``): r, u
                (n, width), the combined statistic (n, width) and the matched filters (n, S + 1,
                width) there."""
                at_p = np.searchsorted(pend, idx)
                i_r, i_t = found[searches[name]]
                r_, u_ = _to_params(i_r[at_p, :width], i_t[at_p, :width], folds * m_tau, m_theta, dr_m, u_max)
                r_ = np.maximum(r_, _MIN_RANGE_M)
                st_, g_ = _candidate_stats(cur.take(idx), [z[idx] for z in res_z], noise[idx], r_, u_, theta[act[idx]])
                return r_, u_, st_, g_

            def look(idx, name):
                """Test the nearest window's peak of search ``name`` in frames ``idx`` (of ``act``),
                taking it where it passes; returns which passed."""
                r2, u2, st2, g2 = candidates(idx, name, 1)  # the nearest window's peak
                a2 = g2[:, :, 0] / norms[act[idx]]
                ok = _passes(st2[:, 0], a2, norms[act[idx]], noise[idx], eta[act[idx]])
                take(idx[ok], r2[ok, 0], u2[ok, 0], a2[ok])
                return ok

            if miss.size:
                look(miss, "tests")
            # Then each system's own peak: a part's threshold is for that part's maximum over
            # the search (search_threshold), which need not be where the combined statistic
            # peaks. The search maximises a bi-static residual over the offsets the pose allows,
            # so the leftover of an echo the calibration does not explain yet can own its peak
            # and fail the tests there while the radar's own targets wait (rush_hour, 1 m of
            # GNSS error: frames stopped at 2 of the 7 targets the radar alone detects). The
            # radar alone (S = 0): the search's peak is its own.
            alone = np.flatnonzero(~hit) if n_sys > 1 else np.empty(0, dtype=int)
            for s in range(n_sys):
                if alone.size == 0:
                    break
                alone = alone[~look(alone, s)]
            # Last, while a frame has no detection yet, the nearest window's highest peaks under
            # the tests' weights, each refined where it comes near a threshold: the thresholds
            # are for the continuous maximum, and where the grid samples that maximum's peak low,
            # another peak owns the grid's maximum (the combined test fired at 0.75x its share).
            # Before any detection the residual is the data, whose maximum the thresholds are
            # for; after one, its next peaks are more often the fit's leftovers (two cooperators
            # each 1 m off, game/DRT: 17 % more false estimates with the look at every stop).
            rest = np.flatnonzero(~hit) if k == 0 else np.empty(0, dtype=int)
            if rest.size:
                n_r = norms[act[rest]]
                r3, u3, st3, g3 = candidates(rest, "top", _TOP_PEAKS)
                open_ = np.ones(rest.size, dtype=bool)
                for c in range(_TOP_PEAKS):  # highest first
                    a3 = g3[:, :, c] / n_r
                    ok = open_ & _passes(st3[:, c], a3, n_r, noise[rest], eta[act[rest]])
                    nr = np.flatnonzero(open_ & ~ok & _near(st3[:, c], a3, n_r, noise[rest], eta[act[rest]]))
                    take(rest[ok], r3[ok, c], u3[ok, c], a3[ok])
                    open_ &= ~ok
                    if nr.size:
                        jn = rest[nr]
                        r_n, u_n, _, a_n, ok_n = _refined_tests(cur, res_z, res, jn, noise, n_r[nr], theta[act[jn]],
                                                                r3[nr, c], u3[nr, c], a3[nr] * n_r[nr], eta[act[jn]])
                        take(jn[ok_n], r_n[ok_n], u_n[ok_n], a_n[ok_n])
                        open_[nr[ok_n]] = False
                    if not open_.any():
                        break
            if not hit.all():
                last_fit(act[~hit], k, noise[~hit])
                keep = np.flatnonzero(hit)
                act = act[keep]
                if act.size == 0:
                    break
                cur = cur.take(keep)
                res, res_z = [x[keep] for x in res], [x[keep] for x in res_z]
                rk, uk, ak = rk[keep], uk[keep], ak[keep]
                if warm:
                    sh0 = sh0[keep]
        r[act, k], u[act, k], amp[act, :, k] = rk, uk, ak
        theta_warm = None
        if warm:
            # A second start for the first detection's calibration: where the search found its
            # bi-static power (beyond a chip of path the fit has no gradient towards the echo),
            # the shift spread over theta as the prior would (the least-cost theta giving it).
            g_c = cur.offset_jac(rk[:, None], uk[:, None], theta[act])[:, :, 0]  # (F, S, 3)
            cov = np.linalg.inv(cur.theta_precision())
            sg = np.einsum("fscd,fsd->fsc", cov, g_c)
            theta_warm = sg * ((sh0 / m_tau) / np.maximum(np.einsum("fsc,fsc->fs", g_c, sg), 1e-300))[..., None]
        count[act] = k + 1
        n = k + 1
        if cur.fits_offsets:
            # The prior is in units of the negative log-likelihood: the weighted cost's scale is
            # w_0 sigma_0^2, with sigma_0^2 the mono-static residual power once the new target's
            # matched-filter energy is taken out.
            left = _power(res[0]) - np.abs(ak[:, 0]) ** 2 * norms[act, 0]
            cur.prior_scale = cur.weights[:, 0] * np.maximum(left, 1e-300) / max(n_obs[0] - 2 * n, 1.0)
            prior_used[act] = cur.prior_scale
        if n == 1:
            # The bi-static terms of the statistic are interpolated between delay cells, which
            # places the peak only to ~0.1 m; the first detection is cancelled before any joint
            # fit, so a few steps on it alone (NOMP's Newton step) keep a strong target's
            # leftover from masking the next. Later ones start the joint fit, which refines them.
            single = _Joint(res_z, [_power(y) for y in res], cur.models, cur.q, df, cur.weights, pose,
                            cur.prior_scale)
            fit0 = single.lm(r[act, :1], u[act, :1], amp[act, :, :1], theta[act], iterations=_SINGLE_ITERATIONS)
            if theta_warm is not None:  # the start that explains the data better
                fit1 = single.lm(r[act, :1], u[act, :1], amp[act, :, :1], theta_warm, iterations=_SINGLE_ITERATIONS)
                better = fit1[-1] < fit0[-1]
                fit0 = tuple(np.where(better.reshape((-1,) + (1,) * (a.ndim - 1)), b, a) for a, b in zip(fit0, fit1))
            r[act, :1], u[act, :1], amp[act, :, :1], theta[act], _ = fit0
        last = n == K
        if n > 1:
            r[act, :n], u[act, :n], amp[act, :, :n], theta[act], _ = _fit(
                cur, r[act, :n], u[act, :n], amp[act, :, :n], theta[act],
                iterations=max_iterations if last else max_joint_iterations)
        if last:
            break
        nu, _, _ = cur.model_delays(r[act, :n], u[act, :n], theta[act])
        for s, (m, y) in enumerate(zip(cur.models, ys)):
            a, b = m.phases(nu[:, s], u[act, :n])
            res[s] = m.residual(y if act.size == F else y[act], amp[act, s, :n], a, b)
    # With a known count, two estimates that no system resolves (within one delay cell of every
    # system and one beamwidth) may be one target the fit split while another is left out, and
    # a strong target's sidelobe can take a slot too: the weaker of such a pair, else the
    # weakest, moves to the residual's strongest peak where that explains the data better. (With
    # CFAR the same test re-seated or dropped next to nothing in junction, 60 s: Pd 0.946 ->
    # 0.947, false per frame 0.126 -> 0.128, for 23 % more time in rush_hour.)
    if eta is None:
        _reseat_unresolved(joint, ys, grid, r, u, amp, theta, count, prior_used, max_iterations=max_iterations,
                           u_max=u_max)
    elif merge_coincident:
        _merge_coincident(joint, r, u, amp, theta, count, w_used, prior_used, eta,
                          range_cell_m=dr_m * m_tau / ys[0].shape[2], num_antennas=N, max_iterations=max_iterations)
    # The maximum-likelihood weights are the inverse noise variances: re-estimate each
    # system's from its residual and polish the fit under them. Frames are fitted in groups
    # of equal counts.
    nv = np.empty((F, n_sys))
    info, vec = np.zeros((F, 2 * (n_sys - 1), 2 * (n_sys - 1))), np.zeros((F, 2 * (n_sys - 1)))
    for n in np.unique(count):
        idx = np.flatnonzero(count == n)
        if n == 0:
            nv[idx] = np.stack([_power(y[idx]) for y in ys], axis=1) / n_obs
            continue
        sub = joint if idx.size == F else joint.take(idx)
        sub_ys = ys if idx.size == F else [y[idx] for y in ys]
        dof = (n_obs - 2 * n).clip(1)
        rr, uu, aa, oo = r[idx, :n], u[idx, :n], amp[idx, :, :n], theta[idx]
        nv_n = np.maximum(_residual_powers(sub, sub_ys, rr, uu, aa, oo) / dof, 1e-300)
        # The fit depends on the systems' relative weights only (and, with pose offsets, on the
        # prior's scale): frames where these moved by less than 5 % keep their fit (one
        # receiver, equal noise: most of them).
        w_old = w_used[idx]
        moved = np.max(np.abs(np.log((nv_n[:, :1] / nv_n) / (w_old / w_old[:, :1]))), axis=1) > 0.05
        if sub.fits_offsets:
            # the fit used sigma_0^2 = prior_scale / w_0; the residual now says nv_0
            moved |= np.abs(np.log(prior_used[idx] / w_old[:, 0] / nv_n[:, 0])) > 0.05
        mv = np.flatnonzero(moved)
        if mv.size:
            pol = sub.take(mv)
            pol.weights = 1.0 / nv_n[mv]
            pol.prior_scale = np.ones(mv.size)
            rr[mv], uu[mv], aa[mv], oo[mv], _ = _fit(pol, rr[mv], uu[mv], aa[mv], oo[mv], iterations=max_iterations)
            nv_n[mv] = np.maximum(_residual_powers(pol, [y[mv] for y in sub_ys], rr[mv], uu[mv], aa[mv], oo[mv])
                                  / dof, 1e-300)
        r[idx, :n], u[idx, :n], amp[idx, :, :n], theta[idx] = rr, uu, aa, oo
        nv[idx] = nv_n
        if joint.fits_offsets:
            cal = joint.take(idx)
            cal.weights, cal.prior_scale = 1.0 / nv_n, np.ones(idx.size)
            info[idx], vec[idx] = _calibration(cal, rr, uu, aa, oo)
    return r, u, amp, nv, count, info, vec



def _unresolved_weaker(r, u, snr, q, df, count, chips, num_antennas: int) -> np.ndarray:
    """Per frame, the weaker estimate of a pair that no system resolves, or -1: (F,) int.

    A pair is unresolved when its delays are within one cell (a chip) of each other in every
    system and its DOAs within one beamwidth (``2 / N`` in sin(DOA)): no system's data could
    tell it from one target. Of all such pairs' members the weakest (``snr`` (F, K), the
    combined SNR, inf beyond a frame's count) is named.
    """
    F, K = r.shape
    valid = np.arange(K) < count[:, None]
    rr, uu = np.where(valid, r, 1.0), np.where(valid, u, 0.0)
    nu, _, _ = _delays(rr, uu, q, df)  # (F, S + 1, K), in windows
    cells = np.abs(nu[..., :, None] - nu[..., None, :]) * chips[None, :, None, None]
    cells = np.minimum(cells, chips[None, :, None, None] - np.mod(cells, chips[None, :, None, None]))
    close = np.all(cells < 1.0, axis=1) & (np.abs(uu[:, :, None] - uu[:, None, :]) * num_antennas / 2 < 1.0)
    close &= valid[:, :, None] & valid[:, None, :] & ~np.eye(K, dtype=bool)
    snr = np.where(close.any(2), snr, np.inf)
    j = np.argmin(snr, axis=1)
    return np.where(np.isfinite(snr[np.arange(F), j]), j, -1)


def _reseat_unresolved(joint, ys, grid, r, u, amp, theta, count, prior_used, *, max_iterations: int,
                       u_max: float = 1.0) -> None:
    """Re-seat the weaker of each frame's unresolved pair (:func:`_unresolved_weaker`), or its
    weakest estimate, in place.

    That estimate is taken out and the others refitted; its slot goes to the strongest peak of
    the combined statistic of that residual (one delay window), and the frame keeps the
    re-seated fit where its cost is lower: a target the split pair or a sidelobe left out.
    The count does not change (a known count).
    """
    chips = np.array([y.shape[2] for y in ys], dtype=float)
    N = ys[0].shape[1]
    snr = np.where(np.arange(r.shape[1]) < count[:, None], (np.abs(amp) ** 2 * joint.weights[:, :, None]).sum(1),
                   np.inf)  # combined, of each estimate
    j = _unresolved_weaker(r, u, snr, joint.q, joint.df, count, chips, N)
    # elsewhere the weakest estimate (a sidelobe of a strong target can take a slot too)
    j = np.where(j >= 0, j, np.argmin(snr, axis=1))
    fr = np.flatnonzero(count >= 2)
    for n in np.unique(count[fr]):
        idx = fr[count[fr] == n]
        sub = joint.take(idx)
        sub.prior_scale = prior_used[idx]
        sub_ys = [y[idx] for y in ys]
        keep = np.arange(n)[None, :] != j[idx, None]  # (G, n)
        order = np.argsort(~keep, axis=1, kind="stable")[:, : n - 1]  # the kept slots, in order

        def take(x):
            return np.take_along_axis(x[idx, ..., :n], order.reshape((len(idx),) + (1,) * (x.ndim - 2) + (n - 1,)),
                                      axis=-1)

        r0, u0, a0, t0 = r[idx, :n], u[idx, :n], amp[idx, :, :n], theta[idx]
        _, _, _, _, cost0 = sub.lm(r0, u0, a0, t0, iterations=0)
        r1, u1, a1, t1, _ = _fit(sub, take(r), take(u), take(amp), t0, iterations=max_iterations)
        # the residual's strongest peak of the combined statistic, fitted with the others
        nu, _, _ = sub.model_delays(r1, u1, t1)
        res_z = []
        for s, (m, y) in enumerate(zip(sub.models, sub_ys)):
            a, b = m.phases(nu[:, s], u1)
            res_z.append(m.s.conj()[:, None, :] * m.residual(y, a1[:, s], a, b))
        norms = np.stack([np.broadcast_to(m.norm, (len(idx),)) for m in sub.models], axis=1)
        m_tau = grid[0]
        dr_m = SPEED_OF_LIGHT_M_S / (2.0 * sub.df[0] * m_tau)
        i_r, i_t = _statistic_peaks(res_z, sub.weights / norms, _bi_cell_maps(sub.q, sub.df, grid, dr_m, 1), grid,
                                    _offset_windows(sub.q, sub.df, grid, sub.pose), 1, u_max=u_max)
        rc, uc = _to_params(i_r[:, 0], i_t[:, 0], m_tau, grid[1], dr_m, u_max)
        rc = np.maximum(rc, _MIN_RANGE_M)
        _, g = _candidate_stats(sub, res_z, np.ones((len(idx), len(ys))), rc[:, None], uc[:, None], t1)
        r2, u2, a2, o2, cost2 = _fit(sub, np.concatenate([r1, rc[:, None]], 1), np.concatenate([u1, uc[:, None]], 1),
                                     np.concatenate([a1, g / norms[:, :, None]], 2), t1, iterations=max_iterations)
        better = cost2 < cost0
        g_idx = idx[better]
        r[g_idx, :n], u[g_idx, :n], amp[g_idx, :, :n], theta[g_idx] = r2[better], u2[better], a2[better], o2[better]


def _merge_coincident(joint, r, u, amp, theta, count, weights, prior_scale, eta, *, range_cell_m: float,
                      num_antennas: int, max_iterations: int, rounds: int = 3):
    """Re-fit without the weaker of two detections on one echo where it is no detection, in place (CFAR).

    Two atoms within :data:`~harness.localize.ghosts.COINCIDENT_CELLS` of a resolution cell in
    range and in sin(DOA) at once are not two vehicles (:func:`harness.localize.ghosts.
    joint_coincident`, the same rule, drops the weaker after the fit). Either the pair explains an echo the
    model does not (metres of GNSS error: the radar's and the cooperator's delays place one
    car apart), and the stronger atom sits where the radar sees the car; or it is a pair the
    fit cannot tell apart, large amplitudes of opposite phase, that drags the stronger atom
    off its echo: `dense_city`, seed 1, the middle car of three 3.3 m apart at 31 m was
    fitted by two atoms 1.1 m off it, the weaker lowering the cost by 1.9 (units of the
    noise: what an extra atom gains on noise alone); the stronger, reported, missed the car
    by 1.2 m, and the re-fit without the weaker put the other 0.08 m from it. The re-fit is
    kept where the cost rises by less than the frame's lowest CFAR threshold (``eta`` (F,
    S + 2)): without the rest of the fit, the weaker atom would fail every test. Re-fitted
    unconditionally, `junction`'s coop errors above 1 m rose 70 -> 76 (the first kind).
    One atom a frame per round (the weakest of the frame's weaker partners), frames of equal
    counts fitted together under the weights (``weights``, ``prior_scale``) of their last fit.
    """
    F, K = r.shape
    slot = np.arange(K)
    open_ = np.ones(F, dtype=bool)  # frames whose pairs may still merge
    for _ in range(rounds):
        power = np.abs(amp) ** 2 * weights[:, :, None]
        with np.errstate(invalid="ignore"):  # NaN beyond a frame's count
            doa = np.arcsin(u)
        drop = joint_coincident(r, doa, power, num_antennas=num_antennas, range_cell_m=range_cell_m) & open_[:, None]
        frames = np.flatnonzero(drop.any(axis=1))
        if frames.size == 0:
            return
        j = np.argmin(np.where(drop[frames], power[frames].sum(axis=1), np.inf), axis=1)
        # the dropped slot to the end, the others in their order
        order = np.argsort(slot[None, :] == j[:, None], axis=1, kind="stable")
        r2, u2 = np.take_along_axis(r[frames], order, 1), np.take_along_axis(u[frames], order, 1)
        a2, th2 = np.take_along_axis(amp[frames], order[:, None], 2), theta[frames].copy()
        n_old = count[frames]
        rows = np.arange(frames.size)
        for end in (n_old - 1, K - 1):  # the vacated slot and the dropped atom
            r2[rows, end] = u2[rows, end] = np.nan
            a2[rows, :, end] = 0.0
        rise = np.empty(frames.size)
        for n in np.unique(n_old):
            g = np.flatnonzero(n_old == n)
            idx = frames[g]
            sub = joint.take(idx)
            sub.weights, sub.prior_scale = weights[idx], prior_scale[idx]
            before = _fit(sub, r[idx, :n], u[idx, :n], amp[idx, :, :n], theta[idx], iterations=0)[-1]
            r2[g, :n - 1], u2[g, :n - 1], a2[g, :, :n - 1], th2[g], after = _fit(
                sub, r2[g, :n - 1], u2[g, :n - 1], a2[g, :, :n - 1], th2[g], iterations=max_iterations)
            rise[g] = after - before
        ok = rise < np.min(eta[frames], axis=1)
        acc = frames[ok]
        r[acc], u[acc], amp[acc], theta[acc] = r2[ok], u2[ok], a2[ok], th2[ok]
        count[acc] -= 1
        open_[frames[~ok]] = False


def _calibration(joint, r, u, amp, theta):
    """What the frames' data say about each cooperator's position in the radar frame.

    At the fit (ML weights, ``prior_scale`` 1: the cost is the negative log-likelihood), the
    Gauss-Newton information on theta with the locations and amplitudes marginalised out,
    less the prior on the positions (the clock keeps its prior and is marginalised out).
    Returns the information (F, 2S, 2S), 1/m^2, and the information vector (F, 2S), 1/m,
    of the correction ``dq`` (cooperator 1's x, y, then cooperator 2's...): the data's
    likelihood of a correction is ``exp(-dq^T I dq / 2 + v^T dq)``.
    """
    joint.prec = joint.theta_precision()
    terms, jac, _ = joint.point(r, u, amp, theta)
    H, _ = joint.normal(amp, theta, terms, jac)
    F, S = theta.shape[:2]
    nl = H.shape[1] - 3 * S
    h_lt = H[:, :nl, nl:]
    lam = 2.0 * (H[:, nl:, nl:] - np.swapaxes(h_lt, 1, 2) @ np.linalg.solve(H[:, :nl, :nl], h_lt))
    lam = 0.5 * (lam + np.swapaxes(lam, 1, 2))
    eta = np.einsum("fij,fj->fi", lam, theta.reshape(F, 3 * S))
    for s in range(S):
        lam[:, 3 * s:3 * s + 2, 3 * s:3 * s + 2] -= joint.prec[:, s, :2, :2]
    qi = np.array([3 * s + c for s in range(S) for c in (0, 1)])
    bi = np.arange(S) * 3 + 2
    lqb = lam[:, qi][:, :, bi]
    lbb = lam[:, bi][:, :, bi]
    info = lam[:, qi][:, :, qi] - lqb @ np.linalg.solve(lbb, np.swapaxes(lqb, 1, 2))
    vec = eta[:, qi] - np.einsum("fij,fj->fi", lqb, np.linalg.solve(lbb, eta[:, bi, None])[..., 0])
    # linearisation and round-off can leave the difference slightly indefinite
    w, v = np.linalg.eigh(0.5 * (info + np.swapaxes(info, 1, 2)))
    info = np.einsum("fij,fj,fkj->fik", v, np.maximum(w, 0.0), v)
    return info, vec


def direct_task(fixed: dict, item):
    """:func:`direct_estimate` of ``item = (ys, codes, radar_xy, coop_xy, broadside_rad, K)`` for a worker.

    Returns the estimates and the worker's report ``(pid, peak RSS MiB, seconds)``.
    """
    t0 = time.perf_counter()
    ys, codes, radar_xy, coop_xy, broadside, k = item
    est = direct_estimate(ys, codes, radar_xy=radar_xy, coop_xy=coop_xy, broadside_rad=broadside, num_targets=k,
                          **fixed)
    return est, (os.getpid(), peak_rss_mb(), time.perf_counter() - t0)

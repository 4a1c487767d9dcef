"""The crb_* columns' bound with pose and clock uncertainty (hybrid bound): absolute and relative."""

import numpy as np
import pytest

from harness.localize.bounds import (
    _delay_nuisance,
    _inv_sym,
    location_crb,
    location_jacobians,
    param_crb,
    param_fim,
    system_location_bounds,
    system_location_crbs,
)
from harness.localize.geometry import delay_bi_s, delay_mono_s, doa_rad
from harness.radar.waveform import random_code
from harness.scene.pose import PoseUncertainty, bistatic_delay_var_s2, ego_pose_covariance, hybrid_location_crb

BW, N, L, NV = 150e6, 10, 50, 1.0
RADAR, HEAD = np.array([2.0, -1.0]), 0.3
COOPS = np.array([[25.0, 9.0], [-6.0, 12.0]])
TX = np.array([[[14.0, 6.0], [22.0, -5.0], [31.0, 11.0]]])
UNC = PoseUncertainty(0.2, np.radians(0.5), 0.5e-9)


def scene(seed=5, *, k=3, systems=3):
    rng = np.random.default_rng(seed)
    vis = np.ones((1, systems, k), dtype=bool)
    amp = (2.0 + rng.random((1, systems, k))) * np.exp(2j * np.pi * rng.random((1, systems, k)))
    codes = random_code(rng, L, size=(1, systems))
    return TX[:, :k], vis, amp, codes


def bounds(tx, vis, amp, codes, pose, coops=COOPS):
    return system_location_bounds(tx, RADAR[None], coops[None, : vis.shape[1] - 1], np.array([HEAD]), amp, codes,
                                  vis, bandwidth_hz=BW, num_antennas=N, noise_var=NV, pose=pose)


def test_without_pose_the_bounds_are_the_old_ones():
    tx, vis, amp, codes = scene(systems=2)
    vis[0, 1, 1] = False  # the bi-static system misses target 1
    amp = amp * vis
    none = bounds(tx, vis, amp, codes, None)
    zero = bounds(tx, vis, amp, codes, PoseUncertainty())
    for a, b in zip(none, zero):
        np.testing.assert_array_equal(a, b)  # a zero PoseUncertainty takes the same path
    for a, r in zip(none[:3], none[3:]):
        np.testing.assert_array_equal(a, r)  # absolute = relative
    assert system_location_crbs(tx, RADAR[None], COOPS[None, :1], np.array([HEAD]), amp, codes, vis,
                                bandwidth_hz=BW, num_antennas=N, noise_var=NV, relative=True)[2].tolist() \
        == none.rel_joint.tolist()
    # against the independent implementation of the bound (location_crb: param_fim and the
    # location congruence), where both systems see every target: inversions of the same
    # matrices in a different order agree to rounding (1e-12 relative)
    _, full, amp2, _ = scene(systems=2)
    a2 = bounds(tx, full, amp2, codes, None)
    ref = location_crb(tx, RADAR, COOPS[0], HEAD, amp2[:, 0], amp2[:, 1], codes[:, 0], codes[:, 1], bandwidth_hz=BW,
                       num_antennas=N, noise_var_mono=NV, noise_var_bi=NV, system="joint")
    np.testing.assert_allclose(a2.joint, np.sqrt(np.trace(ref, axis1=-2, axis2=-1)), rtol=1e-12)
    # the Schur step itself is exact at zero variance
    fim = param_fim(delay_bi_s(tx, RADAR, COOPS[0]), doa_rad(tx, RADAR, HEAD), amp2[:, 1], codes[:, 1],
                    bandwidth_hz=BW, num_antennas=N, noise_var=NV)
    np.testing.assert_array_equal(_delay_nuisance(fim, np.zeros((1, 3))), fim)


def test_hybrid_fisher_matches_brute_force_over_location_and_delay_nuisance():
    # Two targets seen by the bi-static system: the Fisher matrix over (x1, y1, x2, y2, d1, d2),
    # the d's entering as tau_k + d_k with prior information 1 / v_k, inverted numerically.
    # Same matrices, different algebra (Woodbury vs a 6x6 inverse): rounding only; 1e-9.
    tx, vis, amp, codes = scene(k=2, systems=2)
    coop = COOPS[0]
    v = bistatic_delay_var_s2(tx, RADAR[None], coop[None], UNC)[0]
    fim = param_fim(delay_bi_s(tx, RADAR, coop), doa_rad(tx, RADAR, HEAD), amp[:, 1], codes[:, 1], bandwidth_hz=BW,
                    num_antennas=N, noise_var=NV)[0]
    _, g = location_jacobians(tx, RADAR, coop, HEAD)
    t = np.zeros((4, 6))  # d(tau1, th1, tau2, th2) / d(x1, y1, x2, y2, d1, d2)
    t[0:2, 0:2], t[2:4, 2:4] = g[0, 0], g[0, 1]
    t[0, 4] = t[2, 5] = 1.0
    full = t.T @ fim @ t + np.diag([0, 0, 0, 0, 1 / v[0], 1 / v[1]])
    inv = _inv_sym(full[None])[0]
    want = np.sqrt([np.trace(inv[0:2, 0:2]), np.trace(inv[2:4, 2:4])])
    got = bounds(tx, vis, amp, codes, UNC, coops=COOPS[:1])
    np.testing.assert_allclose(got.rel_bi[0], want, rtol=1e-9)
    # and the world-frame bound adds the ego's own pose covariance
    ego = np.trace(ego_pose_covariance(tx, RADAR[None], UNC), axis1=-2, axis2=-1)[0]
    np.testing.assert_allclose(got.bi[0] ** 2, want**2 + ego, rtol=1e-9)


def test_single_isolated_target_agrees_with_the_per_target_hybrid_bound():
    tx, vis, amp, codes = scene(k=1, systems=2)
    coop = COOPS[0]
    th = doa_rad(tx, RADAR, HEAD)
    pc_m = param_crb(delay_mono_s(tx, RADAR), th, amp[:, 0], codes[:, 0], bandwidth_hz=BW, num_antennas=N,
                     noise_var=NV)
    pc_b = param_crb(delay_bi_s(tx, RADAR, coop), th, amp[:, 1], codes[:, 1], bandwidth_hz=BW, num_antennas=N,
                     noise_var=NV)
    g_m, g_b = location_jacobians(tx, RADAR, coop, HEAD)
    rel, ab = hybrid_location_crb(pc_m, pc_b, g_m, g_b,
                                  pose_delay_var_s2=bistatic_delay_var_s2(tx, RADAR[None], coop[None], UNC),
                                  ego_cov_m2=ego_pose_covariance(tx, RADAR[None], UNC))
    got = bounds(tx, vis, amp, codes, UNC, coops=COOPS[:1])
    # two algebraic routes (information Schur complement vs covariance plus variance, 2x2
    # inverses of ~1e20-scaled entries): rounding at ~1e-12; 1e-9 allowed
    np.testing.assert_allclose(got.rel_joint[0, 0], np.sqrt(np.trace(rel[0, 0])), rtol=1e-9)
    np.testing.assert_allclose(got.joint[0, 0], np.sqrt(np.trace(ab[0, 0])), rtol=1e-9)


def test_bound_grows_with_the_pose_spreads_and_the_clock_leaves_only_the_angle():
    tx, vis, amp, codes = scene()
    base = bounds(tx, vis, amp, codes, None)
    for field, values in (("position_std_m", [0.0, 0.03, 0.1, 0.3, 1.0]),
                          ("clock_std_s", [0.0, 0.1e-9, 0.3e-9, 1e-9, 3e-9]),
                          ("heading_std_rad", [0.0, 1e-3, 3e-3, 1e-2])):
        res = [bounds(tx, vis, amp, codes, PoseUncertainty(**{field: x})) for x in values]
        for name in ("bi", "joint", "rel_bi", "rel_joint", "mono"):
            series = np.array([getattr(r, name)[0] for r in res])  # (values, K)
            if name == "mono" and field == "clock_std_s":
                np.testing.assert_array_equal(series, series[:1].repeat(len(values), 0))  # no clock in mono
                continue
            assert np.all(np.diff(series, axis=0) > 0), (field, name, series)
        # the mono-static system is pose-free in the ego's frame
        for r in res:
            np.testing.assert_array_equal(r.rel_mono, base.rel_mono)
    # each cooperator's own variance: an extra cooperator's information helps, but less so with a poor clock
    good = bounds(tx, vis, amp, codes, PoseUncertainty(clock_std_s=0.1e-9))
    assert np.all(good.rel_joint < bounds(tx, vis[:, :2], amp[:, :2], codes[:, :2],
                                          PoseUncertainty(clock_std_s=0.1e-9)).rel_joint)
    # A clock of 1 us (300 m of path): the bi-static delays carry no information, the bi-static
    # systems only their angles, so the joint bound is that of mono plus the bi-static DOAs
    # alone (for a target both see: below mono alone, not equal to it). The remaining delay
    # information is 1/v ~ 1e12 s^-2 against ~1e22 without the clock: 1e-6 relative allowed.
    blind = bounds(tx, vis, amp, codes, PoseUncertainty(clock_std_s=1e-6))
    jm = param_fim(delay_mono_s(tx, RADAR), doa_rad(tx, RADAR, HEAD), amp[:, 0], codes[:, 0], bandwidth_hz=BW,
                   num_antennas=N, noise_var=NV)[0]
    info = np.zeros((6, 6))
    for s in range(3):
        c = COOPS[max(s - 1, 0)]
        g_m, g_b = location_jacobians(tx, RADAR, c, HEAD)
        g = (g_m if s == 0 else g_b)[0]
        tau = delay_mono_s(tx, RADAR) if s == 0 else delay_bi_s(tx, RADAR, c)
        j = jm if s == 0 else param_fim(tau, doa_rad(tx, RADAR, HEAD), amp[:, s], codes[:, s], bandwidth_hz=BW,
                                        num_antennas=N, noise_var=NV)[0]
        if s > 0:  # the delays as nuisances without a prior: the angles' Schur complement
            d, a = np.arange(0, 6, 2), np.arange(1, 6, 2)
            j_aa = j[np.ix_(a, a)] - j[np.ix_(a, d)] @ np.linalg.solve(j[np.ix_(d, d)], j[np.ix_(d, a)])
            j = np.zeros((6, 6))
            j[np.ix_(a, a)] = j_aa
        gbd = np.zeros((6, 6))
        for k in range(3):
            gbd[2 * k : 2 * k + 2, 2 * k : 2 * k + 2] = g[k]
        info += gbd.T @ j @ gbd
    inv = _inv_sym(info[None])[0]
    want = np.sqrt([np.trace(inv[2 * k : 2 * k + 2, 2 * k : 2 * k + 2]) for k in range(3)])
    np.testing.assert_allclose(blind.rel_joint[0], want, rtol=1e-6)
    assert np.all(blind.rel_joint[0] < base.rel_mono[0])
    assert np.all(blind.rel_bi[0] > 100 * base.rel_bi[0])  # bi alone loses its range

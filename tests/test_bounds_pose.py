"""The crb_* columns' bound with pose and clock uncertainty (hybrid bound): absolute and relative."""

import numpy as np
import pytest

from harness.localize.bounds import (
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


def _measurements(p, k, n_bi):
    """(tau, theta) of every system and target as functions of the parameter vector
    (x_1, y_1, ..., x_k, y_k, ego x, y, heading, per cooperator x, y, clock): the model the
    bound's Jacobian (bounds._pose_jacobian) encodes, written out independently."""
    x = p[: 2 * k].reshape(k, 2)
    e, head = p[2 * k : 2 * k + 2], p[2 * k + 2]
    th = doa_rad(x[None], e, head)[0]
    out = [np.stack([delay_mono_s(x[None], e)[0], th], -1).ravel()]
    for s in range(n_bi):
        c, clock = p[2 * k + 3 + 3 * s : 2 * k + 5 + 3 * s], p[2 * k + 5 + 3 * s]
        out.append(np.stack([delay_bi_s(x[None], e, c)[0] + clock, th], -1).ravel())
    return out


def test_pose_bound_matches_a_finite_difference_fisher_information():
    # Three targets, the mono-static and two bi-static systems: the Bayesian information over
    # (targets, ego position and heading, each cooperator's position and clock) from central
    # differences of the measurement model, each system's (tau, theta) Fisher matrix, and the
    # pose prior, inverted numerically. Central differences of smooth functions with a 1e-6
    # step: relative error ~1e-9; 1e-6 allowed.
    tx, vis, amp, codes = scene()
    k, n_bi = 3, 2
    p0 = np.concatenate([tx[0].ravel(), RADAR, [HEAD], COOPS[0], [0.0], COOPS[1], [0.0]])
    steps = np.concatenate([np.full(2 * k + 2, 1e-6), [1e-8], [1e-6, 1e-6, 1e-15] * n_bi])
    jac = [np.zeros((2 * k, p0.size)) for _ in range(1 + n_bi)]
    for i, h in enumerate(steps):
        up, dn = p0.copy(), p0.copy()
        up[i] += h
        dn[i] -= h
        for s, (a, b) in enumerate(zip(_measurements(up, k, n_bi), _measurements(dn, k, n_bi))):
            jac[s][:, i] = (a - b) / (2 * h)
    info = np.diag(np.concatenate([np.zeros(2 * k), 1 / np.array([UNC.position_std_m**2] * 2 + [UNC.heading_std_rad**2]
                                                              + [UNC.position_std_m**2] * 2 + [UNC.clock_std_s**2]
                                                              + [UNC.position_std_m**2] * 2 + [UNC.clock_std_s**2])]))
    for s in range(1 + n_bi):
        tau = delay_mono_s(tx, RADAR) if s == 0 else delay_bi_s(tx, RADAR, COOPS[s - 1])
        fim = param_fim(tau, doa_rad(tx, RADAR, HEAD), amp[:, s], codes[:, s], bandwidth_hz=BW, num_antennas=N,
                        noise_var=NV)[0]
        info += jac[s].T @ fim @ jac[s]
    inv = _inv_sym(info[None])[0]
    world = [np.trace(inv[2 * j : 2 * j + 2, 2 * j : 2 * j + 2]) for j in range(k)]
    rel = []
    for j in range(k):  # the target in the ego's frame, R(-h)(x_j - e), by differences too
        f = lambda p: np.array([np.cos(p[2 * k + 2]) * (p[2 * j] - p[2 * k]) + np.sin(p[2 * k + 2]) * (p[2 * j + 1] - p[2 * k + 1]),  # noqa: E731,E501
                                -np.sin(p[2 * k + 2]) * (p[2 * j] - p[2 * k]) + np.cos(p[2 * k + 2]) * (p[2 * j + 1] - p[2 * k + 1])])  # noqa: E501
        a = np.stack([(f(p0 + h * np.eye(p0.size)[i]) - f(p0 - h * np.eye(p0.size)[i])) / (2 * h)
                      for i, h in enumerate(steps)], 1)
        rel.append(np.trace(a @ inv @ a.T))
    got = bounds(tx, vis, amp, codes, UNC)
    np.testing.assert_allclose(got.joint[0], np.sqrt(world), rtol=1e-6)
    np.testing.assert_allclose(got.rel_joint[0], np.sqrt(rel), rtol=1e-6)
    # the cooperators' reports fix the ego too: on the map below the relative bound plus the
    # ego's own pose covariance, above the relative bound
    ego = np.trace(ego_pose_covariance(tx, RADAR[None], UNC), axis1=-2, axis2=-1)[0]
    assert np.all(got.joint[0] ** 2 < got.rel_joint[0] ** 2 + ego)
    assert np.all(got.joint[0] > got.rel_joint[0])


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
    # on the map the per-target bound adds the ego's pose covariance; the bound with the pose
    # as a common nuisance also lets the cooperator's report fix the ego: lower, not higher
    assert got.joint[0, 0] ** 2 <= np.trace(ab[0, 0]) * (1 + 1e-9)
    assert got.joint[0, 0] > got.rel_joint[0, 0]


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
                np.testing.assert_allclose(series, series[:1].repeat(len(values), 0), rtol=1e-9)  # no clock in mono
                continue
            assert np.all(np.diff(series, axis=0) > 0), (field, name, series)
        # the mono-static system is pose-free in the ego's frame
        # (to 1e-5: the relative bound is a projection of the full inverse, whose ego-pose
        # part is up to ~1e3 times larger at 1 m: cancellation costs digits)
        for r in res:
            np.testing.assert_allclose(r.rel_mono, base.rel_mono, rtol=1e-5)
    # each cooperator's own variance: an extra cooperator's information helps, but less so with a poor clock
    good = bounds(tx, vis, amp, codes, PoseUncertainty(clock_std_s=0.1e-9))
    assert np.all(good.rel_joint < bounds(tx, vis[:, :2], amp[:, :2], codes[:, :2],
                                          PoseUncertainty(clock_std_s=0.1e-9)).rel_joint)
    # A clock of 1 us (300 m of path): each bi-static system's delays are known only up to
    # their common offset (one clock per cooperator), so the joint bound is that of mono plus
    # each bi-static system with that offset a free nuisance: its DOAs and its delay
    # differences (for a target both see: below mono alone). The remaining information on the
    # offset is 1/v ~ 1e12 s^-2 against ~1e22 without the clock: 1e-6 relative allowed.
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
        if s > 0:  # a common delay offset without a prior: its Schur complement
            e = np.zeros(6)
            e[0::2] = 1.0
            je = j @ e
            j = j - np.outer(je, je) / (e @ je)
        gbd = np.zeros((6, 6))
        for k in range(3):
            gbd[2 * k : 2 * k + 2, 2 * k : 2 * k + 2] = g[k]
        info += gbd.T @ j @ gbd
    inv = _inv_sym(info[None])[0]
    want = np.sqrt([np.trace(inv[2 * k : 2 * k + 2, 2 * k : 2 * k + 2]) for k in range(3)])
    np.testing.assert_allclose(blind.rel_joint[0], want, rtol=1e-6)
    assert np.all(blind.rel_joint[0] < base.rel_mono[0])
    assert np.all(blind.rel_bi[0] > 2 * base.rel_bi[0])  # bi alone keeps only range differences

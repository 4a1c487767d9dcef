"""The joint fit calibrates the cooperator's position; its report is then a second fix of the ego."""

import numpy as np
import pytest

from harness.localize.direct import direct_estimate
from harness.localize.geometry import delay_bi_s, delay_mono_s, doa_rad, radar_to_world
from harness.radar.signal import observe
from harness.radar.waveform import random_code
from harness.scene.pose import PoseUncertainty, calibrated_ego_pose

BW, N, L = 150e6, 10, 50


def test_exact_calibration_halves_the_ego_position_error():
    # With the cooperator's position in the radar frame known exactly (a huge information),
    # its report is an independent fix with the same spread: the posterior error variance per
    # axis is s^2 / 2. 4,000 draws: the MSE's 99.9 % chi-square interval is about +-7 %.
    rng = np.random.default_rng(3)
    F, s = 4000, 0.3
    unc = PoseUncertainty(position_std_m=s)
    coop = np.array([20.0, 5.0])
    de, dc = s * rng.standard_normal((F, 2)), s * rng.standard_normal((F, 2))
    ego_rep, coop_rep = de, coop + dc  # the true ego at the origin, heading 0
    dq = (coop - 0.0) - (coop_rep - ego_rep)  # true minus believed cooperator, radar frame
    info = np.broadcast_to(1e12 * np.eye(2), (F, 2, 2))
    vec = np.einsum("fij,fj->fi", info, dq)
    xy, head = calibrated_ego_pose(ego_rep, np.zeros(F), coop_rep[:, None], info, vec, unc)
    mse = np.mean(xy**2, axis=0)
    np.testing.assert_allclose(mse, s**2 / 2, rtol=0.07)
    np.testing.assert_allclose(head, 0.0, atol=1e-12)  # no heading error allowed: the heading stays
    # no evidence: the reported pose
    xy0, head0 = calibrated_ego_pose(ego_rep, np.zeros(F), coop_rep[:, None], np.zeros((F, 2, 2)), np.zeros((F, 2)),
                                     unc)
    np.testing.assert_array_equal(xy0, ego_rep)
    with pytest.raises(ValueError, match="shapes"):
        calibrated_ego_pose(ego_rep, np.zeros(F), coop_rep[:, None], np.zeros((F, 4, 4)), np.zeros((F, 2)), unc)


def test_joint_fit_calibrates_the_cooperator_and_moves_the_ego_toward_the_truth():
    # Six targets, the ego's and the cooperator's reports each 0.3 m off per axis, 0.3 ns of
    # clock: the bi-static delays of the six pin the cooperator's position in the radar
    # frame, so the calibrated pose's world error is close to s^2 / 2 per axis instead of
    # s^2. Asserted: world MSE below 0.75 of the reported pose's (300 frames: the MSE
    # scatters by about 8 %), and the fit's relative (radar-frame) locations unchanged by it.
    rng = np.random.default_rng(4)
    F = 300
    unc = PoseUncertainty(position_std_m=0.3, clock_std_s=0.3e-9)
    coop = np.array([8.0, 12.0])
    targets = np.array([[20.0, 5.0], [35.0, -8.0], [15.0, -3.0], [28.0, 12.0], [40.0, 3.0], [12.0, 8.0]])
    K = len(targets)
    tx = np.broadcast_to(targets, (F, K, 2))
    theta = doa_rad(tx, np.zeros(2), 0.0)
    codes = random_code(rng, L, size=(2, F))
    ph = np.exp(2j * np.pi * rng.random((2, F, K)))
    clock = unc.clock_std_s * rng.standard_normal(F)
    kw = dict(bandwidth_hz=BW, num_antennas=N)
    ys = [observe(delay_mono_s(tx, np.zeros(2)), theta, 3.0 * ph[0], codes[0], noise_var=1.0, rng=rng, **kw),
          observe(delay_bi_s(tx, np.zeros(2), coop) + clock[:, None], theta, 3.0 * ph[1], codes[1], noise_var=1.0,
                  rng=rng, **kw)]
    de = 0.3 * rng.standard_normal((F, 2))
    ego_rep, coop_rep = de, coop + 0.3 * rng.standard_normal((F, 2))
    est = direct_estimate(ys, list(codes), bandwidth_hz=BW, radar_xy=ego_rep, coop_xy=coop_rep[:, None],
                          num_targets=K, pose=unc)
    xy, head = calibrated_ego_pose(ego_rep, np.zeros(F), coop_rep[:, None], est.calibration_info,
                                   est.calibration_vec, unc)
    assert np.mean(np.sum(xy**2, -1)) < 0.75 * np.mean(np.sum(ego_rep**2, -1))
    local = np.stack([est.range_m * np.cos(est.doa_rad), est.range_m * np.sin(est.doa_rad)], -1)
    world = radar_to_world(local, xy, head)
    err_cal = np.sum((np.sort(world[..., 0], 1) - np.sort(targets[:, 0]))**2, 1).mean()
    err_rep = np.sum((np.sort(est.xy_m[..., 0], 1) - np.sort(targets[:, 0]))**2, 1).mean()
    assert err_cal < 0.75 * err_rep


def test_calibration_that_contradicts_the_reported_geometry_is_refused():
    # Data consistent with the prior pass the innovation test (chi-square of 2 dof at 1e-3:
    # at most ~0.1 % refused, asserted below 0.5 % of 4,000); a calibration 1 m off with
    # 0.1 m spreads (a fit pulled by a wrong target) leaves the reported pose.
    from harness.scene.pose import _inconsistent

    rng = np.random.default_rng(6)
    F, s = 4000, 0.1
    unc = PoseUncertainty(position_std_m=s, heading_std_rad=np.radians(0.2))
    coop = np.array([20.0, 5.0])
    ego_rep = s * rng.standard_normal((F, 2))
    coop_rep = coop + s * rng.standard_normal((F, 2))
    head_rep = unc.heading_std_rad * rng.standard_normal(F)  # the true heading is 0
    c, sn = np.cos(head_rep), np.sin(head_rep)
    b_true = coop  # the cooperator in the true radar frame
    b_rep = np.stack([c * (coop_rep - ego_rep)[:, 0] + sn * (coop_rep - ego_rep)[:, 1],
                      -sn * (coop_rep - ego_rep)[:, 0] + c * (coop_rep - ego_rep)[:, 1]], -1)
    info = np.broadcast_to(np.diag([1e4, 1e4]), (F, 2, 2))  # 1 cm of calibration noise
    dq = b_true - b_rep + 0.01 * rng.standard_normal((F, 2))
    vec = np.einsum("fij,fj->fi", info, dq)
    xy, _ = calibrated_ego_pose(ego_rep, head_rep, coop_rep[:, None], info, vec, unc)
    refused = np.all(xy == ego_rep, axis=1)
    assert refused.mean() < 5e-3
    bad = vec + np.einsum("fij,j->fi", info, np.array([1.0, 0.0]))
    xy_bad, head_bad = calibrated_ego_pose(ego_rep, head_rep, coop_rep[:, None], info, bad, unc)
    np.testing.assert_array_equal(xy_bad, ego_rep)
    np.testing.assert_array_equal(head_bad, head_rep)
    assert not _inconsistent(np.zeros((1, 2, 2)), np.zeros((1, 2)), np.zeros((1, 2, 3)), np.ones(3), 0.01).any()

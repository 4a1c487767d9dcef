"""The joint position-domain cooperative estimator (harness.localize.direct) against ground truth and the CRB."""

from pathlib import Path

import numpy as np
import pytest

from harness.localize.bounds import crb_trace, location_crb
from harness.localize.direct import direct_estimate
from harness.localize.estimate import estimate
from harness.localize.geometry import delay_bi_s, delay_mono_s, doa_rad, mono_location
from harness.metrics import match_to_truth
from harness.radar.signal import observe
from harness.radar.waveform import random_code
from harness.scene.pose import PoseUncertainty

BW = 150e6
N, L = 10, 50


def _simulate(rng, targets, radar, coops, amps, noise_var, F):
    """Observations of F frames: the mono-static system, then one bi-static system per cooperator."""
    K = len(targets)
    tx = np.broadcast_to(np.asarray(targets, float), (F, K, 2))
    theta = doa_rad(tx, radar, 0.0)
    codes = random_code(rng, L, size=(len(coops) + 1, F))
    phases = np.exp(2j * np.pi * rng.random((len(coops) + 1, F, K)))
    ys = [observe(delay_mono_s(tx, radar), theta, amps[0] * phases[0], codes[0], bandwidth_hz=BW,
                  num_antennas=N, noise_var=noise_var, rng=rng)]
    for s, c in enumerate(coops):
        ys.append(observe(delay_bi_s(tx, radar, np.asarray(c, float)), theta, amps[s + 1] * phases[s + 1],
                          codes[s + 1], bandwidth_hz=BW, num_antennas=N, noise_var=noise_var, rng=rng))
    return ys, list(codes), tx, phases


def _joint_crb(tx, radar, coops, amps, phases, codes, noise_var):
    """Per-target CRB trace (F, K) of all systems together (Fisher information added)."""
    from harness.localize.bounds import location_fim, _diag_blocks, _inv_sym

    kw = dict(bandwidth_hz=BW, num_antennas=N, noise_var=noise_var)
    fim = location_fim(tx, radar, np.asarray(coops[0], float), 0.0, amps[0] * phases[0], codes[0], system="mono", **kw)
    for s, c in enumerate(coops):
        fim = fim + location_fim(tx, radar, np.asarray(c, float), 0.0, amps[s + 1] * phases[s + 1], codes[s + 1],
                                 system="bi", **kw)
    return crb_trace(_diag_blocks(_inv_sym(fim), tx.shape[1]))


def test_resolves_targets_the_mono_static_system_cannot():
    # Two targets at the same range, 10 degrees apart: inside one mono-static range cell and one
    # angle cell (a 10-element ULA resolves ~11.5 degrees at broadside). A cooperator to the
    # side puts them 5 m apart in bi-static path length (2.6 cells of c / B = 2 m).
    rng = np.random.default_rng(7)
    radar = np.zeros(2)
    ang = np.radians([5.0, -5.0])
    targets = 30.0 * np.stack([np.cos(ang), np.sin(ang)], -1)
    coops = [(30.0, 10.0)]
    amps = np.array([[1.0, 0.9], [1.0, 0.9]])
    F, nv = 100, 10 ** (-15 / 10)
    ys, codes, tx, phases = _simulate(rng, targets, radar, coops, amps, nv, F)
    tau_c = delay_bi_s(tx[:1], radar, np.asarray(coops[0]))[0]
    assert abs(tau_c[0] - tau_c[1]) * BW > 2.5  # separated by more than 2.5 bi-static cells

    est = direct_estimate(ys, codes, bandwidth_hz=BW, radar_xy=radar, coop_xy=np.asarray(coops), num_targets=2)
    mse = match_to_truth(est.xy_m, tx)[1].mean(0)
    crb = _joint_crb(tx, radar, coops, amps, phases, codes, nv).mean(0)
    # 100 frames: the MSE / CRB of an efficient estimator scatters by ~ +-0.15 (chi-square with
    # ~200 degrees of freedom); 2x leaves room for the ~1 dB threshold region, not for a merge.
    assert np.all(mse <= 2.0 * crb), (mse, crb)

    mono = estimate(ys[0], codes[0], bandwidth_hz=BW, num_targets=2)
    mono_mse = match_to_truth(mono_location(mono.delay_s, mono.doa_rad, radar, 0.0), tx)[1].mean(0)
    # the scene is one the mono-static system alone does not resolve
    assert np.all(mono_mse > 10 * mse), (mono_mse, mse)


@pytest.mark.parametrize("snr_r_db", [-10.0, 20.0])
def test_reaches_the_joint_crb_at_the_paper_setup(snr_r_db):
    # At -10 dB the mono-static noise is 40 dB above the bi-static (SNR_c = 30 dB): without a
    # noise guess the systems must be weighed by the noise their residuals show.
    from harness.paper import PaperSetup, paper_codes, simulate_trials, trial_crb

    setup = PaperSetup()
    tr = simulate_trials(setup, snr_r_db, 200, np.random.default_rng(3), paper_codes(0))
    est = direct_estimate([tr.y_mono, tr.y_bi], [tr.code_mono, tr.code_bi], bandwidth_hz=BW,
                          radar_xy=setup.radar_xy, coop_xy=np.array([setup.coop_xy]), num_targets=4)
    mse = match_to_truth(est.xy_m, np.broadcast_to(setup.targets, (200, 4, 2)))[1].mean(0)
    ratio = mse / trial_crb(setup, tr)["crb-joint"]
    # 200 trials: an efficient estimator's MSE / CRB has a spread of ~ +-0.1 per target
    # (README); 1.35 is more than three of those above 1.
    assert np.all(ratio < 1.35), ratio


def test_second_cooperator_helps():
    # The same frames and targets seen by one cooperator, then by that one and a second: the
    # second's data can only add information, so the mean over targets and frames of the squared
    # error must not grow (beyond sampling noise: 200 frames x 3 targets, paired, so the
    # tolerance is 10 % of the one-cooperator MSE).
    rng = np.random.default_rng(11)
    radar = np.zeros(2)
    targets = np.array([[18.0, 6.0], [25.0, -4.0], [35.0, 12.0]])
    coops = [(30.0, 0.0), (10.0, -20.0)]
    amps = np.array([[1.0, 0.7, 0.5]] * 3)
    F, nv = 200, 0.05
    ys, codes, tx, phases = _simulate(rng, targets, radar, coops, amps, nv, F)
    one = direct_estimate(ys[:2], codes[:2], bandwidth_hz=BW, radar_xy=radar, coop_xy=np.asarray(coops[:1]),
                          num_targets=3)
    two = direct_estimate(ys, codes, bandwidth_hz=BW, radar_xy=radar, coop_xy=np.asarray(coops), num_targets=3)
    mse1 = match_to_truth(one.xy_m, tx)[1].mean()
    mse2 = match_to_truth(two.xy_m, tx)[1].mean()
    assert mse2 <= 1.1 * mse1, (mse1, mse2)
    crb2 = _joint_crb(tx, radar, coops, amps, phases, codes, nv).mean()
    assert mse2 <= 1.5 * crb2, (mse2, crb2)


def test_mono_only_and_checks():
    rng = np.random.default_rng(2)
    ys, codes, tx, _ = _simulate(rng, [[20.0, 3.0]], np.zeros(2), [], np.ones((1, 1)), 0.01, 5)
    est = direct_estimate(ys, codes, bandwidth_hz=BW, radar_xy=np.zeros(2), coop_xy=np.zeros((0, 2)), num_targets=1)
    assert est.amplitude.shape == (5, 1, 1)
    assert np.all(np.hypot(*(est.xy_m - tx).reshape(-1, 2).T) < 0.1)
    with pytest.raises(ValueError, match="coop_xy"):
        direct_estimate(ys, codes, bandwidth_hz=BW, radar_xy=np.zeros(2), coop_xy=np.zeros((1, 2)), num_targets=1)
    with pytest.raises(ValueError, match="one code per system"):
        direct_estimate(ys, codes * 2, bandwidth_hz=BW, radar_xy=np.zeros(2), coop_xy=np.zeros((0, 2)),
                        num_targets=1)


def test_crb_columns_match_finite_difference_fisher_information():
    # The bound behind targets.csv's crb_* columns, against the Fisher information of the
    # noise-free model differentiated numerically: J = (2 / sigma^2) Re(dmu^H dmu) over every
    # target's (x, y) and every seen amplitude (Re, Im), inverted. Central differences of a
    # smooth model are accurate to ~1e-7 relative here; 1e-4 is far above that and far below
    # any modelling error (a missing nuisance or a wrong Jacobian changes the bound by >1 %).
    from harness.localize.bounds import system_location_crbs
    from harness.radar.waveform import code_spectrum

    rng = np.random.default_rng(5)
    radar, coop, nv = np.array([2.0, -1.0]), np.array([25.0, 9.0]), 0.3
    tx = np.array([[[14.0, 6.0], [22.0, -5.0], [31.0, 11.0]]])
    vis = np.array([[[True, True, True], [True, False, True]]])  # the bi-static system misses target 2
    amp = (0.5 + rng.random((1, 2, 3))) * np.exp(2j * np.pi * rng.random((1, 2, 3))) * vis
    codes = random_code(rng, L, size=(1, 2))
    b = 0.3
    mono, bi, joint = system_location_crbs(tx, radar[None], coop[None, None], np.array([b]), amp, codes, vis,
                                           bandwidth_hz=BW, num_antennas=N, noise_var=nv)

    def mean(x, a, s):
        t = x.reshape(1, -1, 2)
        if s == 0:
            tau = delay_mono_s(t, radar)
        else:
            tau = delay_bi_s(t, radar, coop)
        return observe(tau, doa_rad(t, radar, b), a[None], codes[0, s], bandwidth_hz=BW, num_antennas=N,
                       noise_var=0.0, rng=rng)[0].ravel()

    def fd_crb(systems):
        cols = []
        x0 = tx[0].ravel()
        for s in systems:
            a0 = amp[0, s]
            def mu(x, a, s=s):
                return mean(x, a, s)
            blocks = []
            for i in range(x0.size):
                h = 1e-4
                e = np.zeros(x0.size); e[i] = h
                blocks.append((mu(x0 + e, a0) - mu(x0 - e, a0)) / (2 * h))
            amp_cols = []
            for other in systems:
                for k in np.flatnonzero(vis[0, other]):
                    for unit in (1.0, 1j):
                        if other == s:
                            e = np.zeros(3, complex); e[k] = unit
                            amp_cols.append(mu(x0, a0 + e) - mu(x0, a0))  # linear in a
                        else:
                            amp_cols.append(np.zeros_like(blocks[0]))
            cols.append(np.stack(blocks + amp_cols, axis=1))
        J = np.concatenate(cols, axis=0)
        fim = 2.0 / nv * (J.conj().T @ J).real
        seen = np.flatnonzero(vis[0, systems].any(0))
        loc = np.concatenate([[2 * k, 2 * k + 1] for k in range(3)])
        keep = np.concatenate([[2 * k, 2 * k + 1] for k in seen] + [np.arange(6, fim.shape[0])])
        inv = np.linalg.inv(fim[np.ix_(keep, keep)])
        out = np.full(3, np.nan)
        for j, k in enumerate(seen):
            out[k] = np.sqrt(inv[2 * j, 2 * j] + inv[2 * j + 1, 2 * j + 1])
        return out

    np.testing.assert_allclose(mono[0], fd_crb([0]), rtol=1e-4)
    np.testing.assert_allclose(bi[0], fd_crb([1]), rtol=1e-4, equal_nan=True)
    np.testing.assert_allclose(joint[0], fd_crb([0, 1]), rtol=1e-4)
    assert np.isnan(bi[0, 1]) and np.all(joint[0] < mono[0])


def test_pose_aware_fit_reaches_the_hybrid_bound():
    # The cooperator's reported position is off by 0.3 m per axis and its clock by 1 ns
    # (30 cm of path): the bi-static delays carry offsets of ~0.5 m of path, far above their
    # CRB. Told the pose uncertainty, the joint fit weighs them by what the pose allows and
    # reaches the per-target hybrid CRB (harness.scene.pose.hybrid_location_crb); not told,
    # it trusts biased delays.
    from harness.localize.bounds import location_jacobians, param_crb
    from harness.scene.pose import PoseUncertainty, bistatic_delay_var_s2, hybrid_location_crb

    rng = np.random.default_rng(5)
    F = 300
    radar, coop = np.zeros(2), np.array([25.0, 30.0])
    targets = np.array([[20.0, 5.0], [35.0, -8.0], [15.0, -3.0]])
    K = len(targets)
    amps = np.array([[1.0, 0.8, 0.6], [1.0, 0.8, 0.6]])
    nv = 0.1
    unc = PoseUncertainty(position_std_m=0.3, clock_std_s=1e-9)
    tx = np.broadcast_to(targets, (F, K, 2))
    theta = doa_rad(tx, radar, 0.0)
    codes = random_code(rng, L, size=(2, F))
    ph = np.exp(2j * np.pi * rng.random((2, F, K)))
    clock = unc.clock_std_s * rng.standard_normal(F)
    coop_rep = coop + unc.position_std_m * rng.standard_normal((F, 2))
    kw = dict(bandwidth_hz=BW, num_antennas=N)
    ys = [observe(delay_mono_s(tx, radar), theta, amps[0] * ph[0], codes[0], noise_var=nv, rng=rng, **kw),
          observe(delay_bi_s(tx, radar, coop) + clock[:, None], theta, amps[1] * ph[1], codes[1], noise_var=nv,
                  rng=rng, **kw)]

    def mse(pose, systems=2):
        est = direct_estimate(ys[:systems], list(codes[:systems]), bandwidth_hz=BW, radar_xy=radar,
                              coop_xy=coop_rep[:, None] if systems == 2 else np.zeros((F, 0, 2)), num_targets=K,
                              pose=pose)
        return match_to_truth(est.xy_m, tx)[1].mean(0)

    pm = param_crb(delay_mono_s(tx, radar), theta, amps[0] * ph[0], codes[0], noise_var=nv, **kw)
    pb = param_crb(delay_bi_s(tx, radar, coop), theta, amps[1] * ph[1], codes[1], noise_var=nv, **kw)
    gm, gb = location_jacobians(tx, radar, coop, 0.0)
    v = bistatic_delay_var_s2(tx, np.zeros((F, 2)), np.broadcast_to(coop, (F, 2)), unc)
    rel, _ = hybrid_location_crb(pm, pb, gm, gb, pose_delay_var_s2=v, ego_cov_m2=np.zeros((F, K, 2, 2)))
    bound = np.trace(rel, axis1=-2, axis2=-1).mean(0)
    aware, ignorant, mono = mse(unc), mse(None), mse(None, systems=1)
    # 300 trials: the MSE of an efficient estimator scatters by ~ sqrt(2 / 300) = 0.08 of
    # its bound (a 2-D error); 1.3 is more than three of those above 1.
    assert np.all(aware < 1.3 * bound), aware / bound
    assert np.all(aware < mono), (aware, mono)  # cooperation still pays
    assert np.all(ignorant > 3 * aware), (ignorant, aware)


@pytest.mark.parametrize("noise_scale", [1.0, 10.0])
def test_cfar_noise_only_frames_rarely_detect(noise_scale):
    # The stopping rule (search_threshold: S + 2 tests at the refined candidate, EC thresholds
    # over the position search, their overlap taken out of the union) was measured at
    # 0.89-0.95x pfa on 2 x 20,000 frames at pfa 1e-2 (S = 1); before the candidates were refined
    # and the overlap counted it was 0.44-0.59x. Asserted: inside the 95 % binomial interval
    # of pfa on 3,000 frames (fixed seed); a threshold 2x too high falls below it. The
    # statistic is homogeneous of degree 0 in the data: scaling the noise changes no count.
    from scipy.stats import binom

    rng = np.random.default_rng(11)
    F, pfa = 3000, 1e-2
    codes = random_code(rng, L, size=(2, F))
    ys = [noise_scale * (rng.standard_normal((F, N, L)) + 1j * rng.standard_normal((F, N, L))) for _ in range(2)]
    est = direct_estimate(ys, list(codes), bandwidth_hz=BW, radar_xy=np.zeros(2), coop_xy=np.array([[25.0, 30.0]]),
                          detection="cfar", pfa=pfa, max_targets=4)
    n = int((est.count > 0).sum())
    assert binom.ppf(0.025, F, pfa) <= n <= binom.ppf(0.975, F, pfa), n
    assert np.all(np.isnan(est.xy_m[est.count == 0]))


def test_cfar_at_the_paper_setup_finds_every_target_and_little_else():
    from harness.metrics import gospa
    from harness.paper import PaperSetup, paper_codes, simulate_trials

    setup = PaperSetup()
    F = 300
    tr = simulate_trials(setup, 20.0, F, np.random.default_rng(20), paper_codes(0))
    kw = dict(bandwidth_hz=BW, radar_xy=setup.radar_xy, coop_xy=np.array([setup.coop_xy]))
    ys, cs = [tr.y_mono, tr.y_bi], [tr.code_mono, tr.code_bi]
    known = direct_estimate(ys, cs, num_targets=4, **kw)
    cfar = direct_estimate(ys, cs, detection="cfar", max_targets=8, **kw)
    truth = np.broadcast_to(setup.targets, (F, 4, 2))
    g = gospa(cfar.xy_m, truth, c=2.0)
    assert np.all((g.index >= 0).mean(0) >= 0.99)
    # pfa 1e-3 per frame: 0.3 false detections expected in 300 frames; P(>= 4) < 4e-4
    assert g.false.sum() <= 3
    mse_cfar = np.nanmean(np.where(g.index >= 0, g.dist_m**2, np.nan), axis=0)
    mse_known = match_to_truth(known.xy_m, truth)[1].mean(0)
    assert np.all(mse_cfar <= 1.2 * mse_known), mse_cfar / mse_known


def test_a_folded_echo_is_placed_at_its_true_range_where_a_cooperator_sees_it():
    # A target at 1.4 unambiguous ranges folds to 0.4 R in both systems, each its own way; the
    # cooperator to the side makes the two folds' bi-static paths differ by far more than a
    # cell, so together they place it at 70 m. The radar alone cannot tell: it reports the
    # folded range, as a single radar would.
    rng = np.random.default_rng(4)
    F = 100
    radar = np.zeros(2)
    r_unamb = 299792458.0 / (2 * BW / L)
    ang = np.radians(10.0)
    targets = 1.4 * r_unamb * np.array([[np.cos(ang), np.sin(ang)]])
    coops = [(10.0, -30.0)]
    ys, codes, tx, _ = _simulate(rng, targets, radar, coops, np.array([[1.0], [1.0]]), 10 ** (-15 / 10), F)
    both = direct_estimate(ys, codes, bandwidth_hz=BW, radar_xy=radar, coop_xy=np.asarray(coops), detection="cfar",
                           max_targets=3, search_range_m=150.0)
    alone = direct_estimate(ys[:1], codes[:1], bandwidth_hz=BW, radar_xy=radar, coop_xy=np.zeros((0, 2)),
                            detection="cfar", max_targets=3, search_range_m=150.0)
    assert np.mean(np.abs(both.range_m[:, 0] - 1.4 * r_unamb) < 1.0) >= 0.95
    assert np.mean(np.abs(alone.range_m[:, 0] - 0.4 * r_unamb) < 1.0) >= 0.95


def test_search_threshold_is_per_frame_whatever_the_frames_share():
    # Frames that share geometry and codes are integrated once; each frame's threshold is
    # still the one it has alone.
    from harness.localize.direct import search_threshold
    from harness.radar.waveform import code_spectrum, random_code

    rng = np.random.default_rng(3)
    q = np.array([[[10.0, -30.0]], [[-5.0, 2.0]], [[10.0, -30.0]], [[30.0, 40.0]]])  # frames 0 and 2 share
    codes = [random_code(rng, 50, size=(4,)) for _ in range(2)]
    codes[0][2] = codes[0][0]
    codes[1][2] = codes[1][0]
    spectra = [code_spectrum(c) for c in codes]
    df = np.full(2, 150e6 / 50)
    eta = search_threshold(1e-3, spectra, q, df, num_antennas=10, grid=(128, 32))
    alone = np.concatenate([search_threshold(1e-3, [sp[f:f + 1] for sp in spectra], q[f:f + 1], df, num_antennas=10,
                                             grid=(128, 32)) for f in range(4)])
    np.testing.assert_allclose(eta, alone, rtol=1e-12)
    np.testing.assert_array_equal(eta[0], eta[2])
    assert not np.allclose(eta[0], eta[1])


@pytest.mark.parametrize("coop, bi_gain", [((-8.0, 3.0), 1.0), ((10.0, -20.0), 3.0)], ids=["behind", "aside"])
def test_a_metre_of_pose_error_neither_splits_nor_loses_targets(coop, bi_gain):
    # Cooperators reported off by a metre (both vehicles, per axis). Behind the radar (8 m) the
    # bi-static paths bend by centimetres against a linearised calibration (|dq|^2 / 2|q|),
    # many standard deviations of these strong targets' delays: a fit that linearised the pose
    # split each target into a mono-static and a bi-static estimate (44 % of frames had an
    # extra detection). Aside, a tail error of 3 m puts the bi-static echo more than a chip of
    # path from where the reported geometry does: a calibration started at zero has no gradient
    # towards it and the frame stopped after its first target (5 % of frames). At pfa 1e-3
    # about 0.3 of the 300 frames should have an extra detection; at most 2 % either way.
    from harness.scene.pose import PoseUncertainty

    rng = np.random.default_rng(1)
    F, radar = 300, np.zeros(2)
    coop = np.asarray(coop)
    targets = np.array([[15.0, 2.0], [30.0, -6.0], [22.0, 8.0]])
    amps = np.array([[30.0, 20.0, 10.0], [30.0 * bi_gain, 20.0 * bi_gain, 10.0 * bi_gain]])
    ys, codes, tx, _ = _simulate(rng, targets, radar, [coop], amps, 1.0, F)
    reported = coop + rng.normal(0, np.sqrt(2) * 1.0, size=(F, 2))  # both vehicles 1 m per axis
    pose = PoseUncertainty(position_std_m=1.0, heading_std_rad=0.0, clock_std_s=1e-12)
    est = direct_estimate(ys, codes, bandwidth_hz=BW, radar_xy=radar, coop_xy=reported[:, None], detection="cfar",
                          pose=pose)
    assert np.mean(est.count > 3) <= 0.02, np.mean(est.count > 3)
    assert np.mean(est.count < 3) <= 0.02, np.mean(est.count < 3)
    hit = match_to_truth(np.where(np.isnan(est.xy_m[:, :3]), 1e3, est.xy_m[:, :3]), tx)[1]
    assert np.median(np.sqrt(hit)) < 0.05  # metres: the mono-static system places them


@pytest.mark.parametrize("angle_deg", [88.0, -88.0])
def test_a_target_near_endfire_is_placed_on_its_own_side(angle_deg):
    # 88 deg from broadside, u = +-0.999: the steering vectors of u and -u are within half a
    # main lobe (1 - |u| < 1 / N), so the array alone cannot tell the sides; the cooperator,
    # off the array's axis, puts them 20 m of bi-static path apart. A fit that wraps u at
    # endfire (the single-system estimator's periodicity) jumps to the mirror side and stays
    # there (was: 84 % and 87 % of frames within 0.5 m, 0.2-0.3 other estimates a frame).
    # 0.5 m is hundreds of CRBs at this SNR (statistic ~37 dB): any miss is a gross error;
    # 200 frames, a 95 % floor against 97.5-100 % measured.
    rng = np.random.default_rng(5)
    radar = np.zeros(2)
    targets = 25.0 * np.array([[np.cos(np.radians(angle_deg)), np.sin(np.radians(angle_deg))]])
    coops = [(8.0, -12.0)]
    ys, codes, tx, _ = _simulate(rng, targets, radar, coops, np.ones((2, 1)), 0.1, 200)
    est = direct_estimate(ys, codes, bandwidth_hz=BW, radar_xy=radar, coop_xy=np.asarray(coops), detection="cfar")
    d = np.nan_to_num(np.linalg.norm(est.xy_m - tx, axis=-1), nan=np.inf)  # (F, max_targets)
    near = d.min(1) < 0.5
    assert near.mean() >= 0.95
    assert (est.count - near).mean() <= 0.1  # no mirror-side estimate beside it


def test_the_search_finds_no_peak_outside_the_field_of_view():
    # The scene sends no echo from outside the field of view; near endfire a location's
    # steering vector is within a beamwidth of its mirror's, so peaks there are aliases and
    # the search must not start a detection at one (junction, 170 deg: 63 of coop's 443
    # false estimates lay outside). A tone at the grid's endfire row (u = 1): unrestricted,
    # the peak is there; with |u| <= 0.95 it is the edge row (u = 0.9375), placed between
    # cells towards the true maximum (the edge's neighbours still place a peak).
    from harness.localize.direct import _statistic_peaks, _to_params

    F, grid = 3, (64, 32)
    m_tau, m_theta = grid
    z = np.zeros((F, N, L), complex)
    z[:, :, 7] = (-1.0) ** np.arange(N)  # DFT bin M_theta / 2 of the antennas: u = 1
    _, u_free = _to_params(0, _statistic_peaks([z], np.ones((F, 1)), [], grid)[1], 1, m_theta, 1.0)
    assert np.all(np.abs(u_free) > 0.99), u_free
    i_r, i_t = _statistic_peaks([z], np.ones((F, 1)), [], grid, u_max=0.95)
    _, u_fov = _to_params(0, i_t, 1, m_theta, 1.0)
    assert np.all((np.abs(u_fov) > 1.0 - 2.0 / m_theta) & (np.abs(u_fov) < 0.99)), u_fov
    with pytest.raises(ValueError, match="max_doa_rad"):
        direct_estimate([z, z], [np.ones(L), np.ones(L)], bandwidth_hz=BW, radar_xy=np.zeros(2),
                        coop_xy=np.array([[8.0, -12.0]]), max_doa_rad=2.0, num_targets=1)


def _replay_frame(name, **options):
    """A real frame saved from ``harness run`` (``tests/data/<name>``) through the default joint
    estimator as the run calls it (CFAR at 1e-3, the pose it was drawn with, 150 m of echoes,
    the field of view where the file has one): the file's arrays and the estimates."""
    d = np.load(Path(__file__).with_name("data") / name)
    pose = PoseUncertainty(position_std_m=float(d["position_std_m"]), heading_std_rad=float(d["heading_std_rad"]),
                           clock_std_s=float(d["clock_std_s"]))
    if "max_doa_rad" in d:
        options.setdefault("max_doa_rad", float(d["max_doa_rad"]))
    est = direct_estimate([d["y_mono"][None], d["y_bi"][None]], [d["code_mono"], d["code_bi"]], bandwidth_hz=150e6,
                          radar_xy=d["radar_xy"], coop_xy=d["coop_xy"], broadside_rad=float(d["broadside_rad"]),
                          detection="cfar", pfa=1e-3, max_targets=40, pose=pose, search_range_m=150.0, **options)
    return d, est


def test_a_real_frame_whose_bistatic_residual_owns_the_search_finds_every_target():
    # One frame of game/kuehne (eclipse-sumo), 170 deg field of view, seed 3, t = 97.5 s, ego
    # 7: a car 7.8 m ahead (36 / 44 dB per sample) and eight along a cross street 18-45 m
    # away; the cooperator 4 m beside the radar, reported 0.2 m off. Its bi-static echo is
    # left in the residual until the calibration settles, and under the first-guess weights
    # it owned every peak of the search, none of which passed the tests: the frame stopped
    # with 3 of its 9 targets within 0.5 m (mono and bi alone each found all 9). The search
    # weighted as the tests are (each system by its residual noise), before a frame stops,
    # finds them all. Tolerance: 0.5 m is twice the largest CRB of the nine (0.26 m; 0.10-0.22 m
    # for the other eight).
    d, est = _replay_frame("kuehne_frame.npz")
    dist = np.nan_to_num(np.linalg.norm(est.xy_m[0][None] - d["targets_xy"][:, None], axis=-1), nan=np.inf)
    assert dist.min(1).max() < 0.5, dist.min(1)


def test_a_real_frame_whose_search_a_bistatic_leftover_owns_finds_the_radars_targets():
    # One frame of rush_hour (seed 3, t = 177.5 s, ego 674) with 1 m of GNSS error on the ego
    # and the cooperator (pose.position_std_m = 1, heading 0.2 deg): seven cars 14-41 m away,
    # the cooperator 18 m off to the left and seeing one of them. After two detections the
    # bi-static residual still held an echo the calibration did not explain; the search,
    # which maximises it over the offsets the pose allows, put its peak there (78 m, bi-static
    # part 6.6 against a threshold of 16.5), and the frame stopped with 2 of the 7 cars, which
    # the radar alone detects. Each system's own peak is tested before a frame stops.
    # Tolerance: 0.5 m in the radar frame, 5x the largest relative CRB of the seven (0.10 m).
    d, est = _replay_frame("rush_hour_stop_frame.npz")
    local = np.stack([est.range_m[0] * np.cos(est.doa_rad[0]), est.range_m[0] * np.sin(est.doa_rad[0])], -1)
    dist = np.nan_to_num(np.linalg.norm(local[None] - d["targets_local"][:, None], axis=-1), nan=np.inf)
    assert dist.min(1).max() < 0.5, dist.min(1)


def test_two_detections_on_one_echo_are_refitted_as_one():
    # One frame of dense_city (seed 1, t = 150.5 s, ego 186, 120 deg field of view): three cars
    # 3.3 m apart across the lanes 31-32 m away, within one beamwidth, the cooperator 4 m
    # beside the radar (its delays separate them no better). The fit put two atoms 0.02 m apart
    # on the middle car, both 1.1 m off it; the run reports the stronger (the weaker is one
    # echo's second atom, harness.localize.ghosts.joint_coincident): a 1.13 m error. Re-fitted
    # without the weaker, every car is within 0.5 m: 2x the largest CRB of the seven cars the
    # radar sees (0.25 m, the far one of the three; the reported pose is 0.1 m off).
    d, est = _replay_frame("dense_city_stack_frame.npz")
    n = est.count[0]
    dist = np.linalg.norm(est.xy_m[0, :n][None] - d["targets_xy"][:, None], axis=-1)
    assert dist.min(1).max() < 0.5, dist.min(1)
    r, u = est.range_m[0, :n], np.sin(est.doa_rad[0, :n])
    apart = (np.abs(r[:, None] - r[None]) >= 0.25 * 1.0) | (np.abs(u[:, None] - u[None]) >= 0.25 * 2.0 / 10)
    assert (apart | np.eye(n, dtype=bool)).all()  # no two within a quarter cell (c / 2B = 1 m, 2 / N)
    # as the fit left them, the pair is there
    _, kept = _replay_frame("dense_city_stack_frame.npz", merge_coincident=False)
    assert kept.count[0] == n + 1


@pytest.mark.parametrize("n", [24, 80])
def test_the_normal_equations_are_solved_as_lu_solves_them_cholesky_or_not(n):
    from harness.localize.direct import _CHOLESKY_FROM, _solve_spd

    rng = np.random.default_rng(3)
    J = rng.standard_normal((5, 2 * n, n))
    H = J.transpose(0, 2, 1) @ J + 1e-3 * np.eye(n)  # positive definite, condition ~1e4
    H[-1] = -H[-1]  # negative definite: no Cholesky factor, LU must take over
    g = rng.standard_normal((5, n))
    x = _solve_spd(H.copy(), g)
    ref = np.linalg.solve(H, g[..., None])[..., 0]
    # backward-stable solves of a condition-1e4 system agree to ~1e4 eps relative
    assert np.allclose(x, ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())
    assert (n >= _CHOLESKY_FROM) == (n == 80)  # both paths are exercised


def test_systems_decades_apart_in_scale_are_found_as_at_unit_scale():
    # The search squares its grids in single precision: a system recorded at 1e-15 and one at
    # 1e15 (within the observation files' 1e-30 .. 1e30) must neither overflow nor vanish. The
    # detection statistic is homogeneous of degree 0 in each system's data, so the targets are
    # the same four, at the same locations up to where the fits stop: they start from
    # single-precision grids that differ in the last bits and stop at a relative decrease of
    # 1e-5, about 0.01 of the cost's noise units here (N L = 500 samples a system), i.e.
    # within ~0.15 of a CRB sigma of the optimum each. Tolerance: the two estimates' RMS
    # difference under 0.2 of their RMS error (measured 0.053; a fixed 1 mm, 0.4 of the
    # smallest target's CRB sigma, was met by 0.98 mm on one grid and missed by 1.08 on another).
    from harness.paper import PaperSetup, paper_codes, simulate_trials

    setup = PaperSetup()
    F = 40
    tr = simulate_trials(setup, 20.0, F, np.random.default_rng(21), paper_codes(0))
    kw = dict(bandwidth_hz=BW, radar_xy=setup.radar_xy, coop_xy=np.array([setup.coop_xy]), detection="cfar",
              max_targets=8)
    cs = [tr.code_mono, tr.code_bi]
    with np.errstate(over="raise", invalid="raise"):
        unit = direct_estimate([tr.y_mono, tr.y_bi], cs, **kw)
        far = direct_estimate([1e-15 * tr.y_mono, 1e15 * tr.y_bi], cs, **kw)
    np.testing.assert_array_equal(far.count, unit.count)
    assert (unit.count == 4).mean() > 0.95
    assert np.array_equal(np.isnan(far.xy_m), np.isnan(unit.xy_m))
    err = match_to_truth(unit.xy_m[:, :4], np.broadcast_to(setup.targets, (F, 4, 2)))[1]
    diff = np.nansum((far.xy_m - unit.xy_m) ** 2, axis=-1)
    assert np.sqrt(diff.sum() / np.isfinite(unit.xy_m[..., 0]).sum()) < 0.2 * np.sqrt(np.nanmean(err))


def test_each_systems_search_curvature_is_its_field_over_the_searched_ranges():
    # The mono-static field covers its delay torus once: its L_2 is the torus's. A bi-static
    # field covers what the searched ranges reach of its window, so its L_2 is the torus's
    # times the mean over u of the window share between r = 0 and r = R (the path grows
    # monotonically with r): for a cooperator 30 m ahead, under half of it.
    from harness.localize import detect
    from harness.localize.direct import search_lkc
    from harness.radar.waveform import code_spectrum, random_code

    rng = np.random.default_rng(5)
    sp = [code_spectrum(random_code(rng, L))[None] for _ in range(2)]
    q = np.array([[[30.0, 0.0]]])
    df = np.full(2, BW / L)
    comb, own = search_lkc(sp, q, df, num_antennas=N, per_system=True, cells=(256, 128))
    torus = [detect.torus_lkc(N, np.abs(s) ** 2)[0, 2] for s in sp]
    np.testing.assert_allclose(own[0, 0, 2], torus[0], rtol=1e-9)
    r_u = 299792458.0 / (2 * df[0])
    u = (np.arange(4096) + 0.5) / 4096 * 2 - 1
    far = np.hypot(r_u * np.sqrt(1 - u**2) - 30.0, r_u * u)
    share = np.mean((r_u + far - 30.0) / (2 * r_u))  # bi-static window: 2 R of path
    assert 0.3 < share < 0.6
    np.testing.assert_allclose(own[0, 1, 2], share * torus[1], rtol=0.02)
    # the combined field is rougher than either of its parts
    assert max(own[0, :, 2]) < comb[0, 2]


@pytest.mark.parametrize("folds", [1, 2])
def test_the_searchs_highest_peaks_are_its_local_maxima_highest_first(folds):
    # Before a frame stops it tests the nearest window's highest local maxima, not only the
    # grid's maximum (the thresholds are for the continuous maximum, whose peak the grid can
    # sample low). Checked on the grid itself (the radar's field alone, whose grid is its
    # delay/angle FFT): the first is the plain search's peak, all lie in the nearest window,
    # each is a local maximum, and they come highest first.
    from harness.localize.direct import _bi_cell_maps, _statistic_peaks
    from harness.localize.estimate import angle_dft, grid_fft
    from harness.radar.waveform import SPEED_OF_LIGHT_M_S

    rng = np.random.default_rng(5)
    F, (m_tau, m_theta), top = 8, (64, 32), 5
    zs = [(rng.standard_normal((F, N, L)) + 1j * rng.standard_normal((F, N, L))).astype(np.complex64)
          for _ in range(2)]
    df = np.array([BW / L, BW / L])
    dr_m = SPEED_OF_LIGHT_M_S / (2.0 * df[0] * m_tau)
    maps = _bi_cell_maps(np.tile([[[30.0, 0.0]]], (F, 1, 1)), df, (m_tau, m_theta), dr_m, folds)
    scales = np.array([[1.0, 0.0]] * F)
    r1, t1 = _statistic_peaks(zs, scales, maps, (m_tau, m_theta), folds=folds)
    rt, tt = _statistic_peaks(zs, scales, maps, (m_tau, m_theta), folds=folds, top=top)
    assert rt.shape == tt.shape == (F, top)
    np.testing.assert_allclose(rt[:, 0], r1[:, 0])
    np.testing.assert_allclose(tt[:, 0], t1[:, 0])
    assert np.all(rt < m_tau + 0.5), rt.max()
    pw = np.abs(grid_fft(zs[0], m_tau, angle_dft(N, m_theta))) ** 2  # (F, M_theta, M_tau), FFT bins
    field = pw[:, :, (-np.arange(m_tau)) % m_tau]  # range cell j is FFT bin -j
    ir, it = np.rint(rt).astype(int) % m_tau, np.rint(tt).astype(int) % m_theta
    at = field[np.arange(F)[:, None], it, ir]
    assert np.all(np.diff(at, axis=1) < 0), at
    for d_t, d_r in ((1, 0), (-1, 0), (0, 1), (0, -1)):
        nb_r = np.clip(ir + d_r, 0, m_tau - 1)
        assert np.all(at >= field[np.arange(F)[:, None], (it + d_t) % m_theta, nb_r])


def _search_scene(rng, F, grid, folds):
    """Noise residuals of three systems (two cooperators) for F frames, their cell maps and
    random delay windows of 0-2 cells: what the search tests feed :func:`_statistic_peaks`."""
    from harness.localize.direct import _bi_cell_maps
    from harness.radar.waveform import SPEED_OF_LIGHT_M_S

    zs = [(rng.standard_normal((F, N, L)) + 1j * rng.standard_normal((F, N, L))).astype(np.complex64)
          for _ in range(3)]
    df = np.array([BW / L] * 3)
    q = np.tile([[[30.0, 0.0], [-10.0, 20.0]]], (F, 1, 1))
    maps = _bi_cell_maps(q, df, grid, SPEED_OF_LIGHT_M_S / (2.0 * df[0] * grid[0]), folds)
    return zs, maps, rng.integers(0, 3, size=(F, 2))


def test_searches_that_share_their_transforms_find_what_each_finds_alone():
    # Before a frame stops, its residuals are searched under several weightings in one call
    # (the transforms computed once, each weighting applied after the pose's delay windows):
    # every search must find exactly what it finds alone, peaks and sub-cell offsets.
    from harness.localize.direct import _statistic_peaks

    rng = np.random.default_rng(8)
    F, grid, folds = 12, (64, 32), 2
    zs, maps, windows = _search_scene(rng, F, grid, folds)
    looks = [rng.random((F, 3)) + 0.1, np.tile([1.0, 0.0, 0.0], (F, 1)), np.tile([0.0, 0.0, 2.0], (F, 1)),
             rng.random((F, 3)) * [1.0, 10.0, 0.1]]
    tops = [0, 0, 3, 4]
    together = _statistic_peaks(zs, np.stack(looks, axis=1), maps, grid, windows, folds, top=tops)
    for v, (sc, top) in enumerate(zip(looks, tops)):
        alone = _statistic_peaks(zs, sc, maps, grid, windows, folds, top=top)
        for a, b in zip(alone, together[v]):
            np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("with_shift", [False, True])
def test_searches_of_kept_grids_find_what_a_fresh_search_finds(with_shift):
    # A frame about to stop searches the residuals its last search transformed: that search
    # keeps its power grids (``keep``, unweighted, after the delay windows) and the later one
    # reads the rows of the frames it needs (``kept``). Peaks and sub-cell offsets must be
    # those of transforming again, bit for bit, and the keeping search's own peaks unchanged.
    from harness.localize.direct import _statistic_peaks

    rng = np.random.default_rng(9)
    F, grid, folds = 12, (64, 32), 2
    zs, maps, windows = _search_scene(rng, F, grid, folds)
    # the first search's weights, one system's decades below (single precision takes it as 0)
    first = rng.random((F, 3)) + 0.1
    first[:, 2] *= 1e-60
    grids = [np.full((F + 3, grid[0] * grid[1]), np.nan, np.float32) for _ in zs]
    plain = _statistic_peaks(zs, first, maps, grid, windows, folds, with_shift=with_shift)
    kept_peaks = _statistic_peaks(zs, first, maps, grid, windows, folds, with_shift=with_shift, keep=grids)
    for a, b in zip(plain, kept_peaks):
        np.testing.assert_array_equal(a, b)
    idx = np.array([1, 4, 5, 11])
    looks = [rng.random((idx.size, 3)) + 0.1, np.tile([0.0, 0.0, 1.0], (idx.size, 1)),
             np.tile([1.0, 0.0, 0.0], (idx.size, 1))]
    tops = [0, 0, 4]
    sub = [z[idx] for z in zs]
    fresh = _statistic_peaks(sub, np.stack(looks, axis=1), maps, grid, windows[idx], folds, rows=idx, top=tops)
    again = _statistic_peaks(sub, np.stack(looks, axis=1), maps, grid, windows[idx], folds, rows=idx, top=tops,
                             kept=(grids, idx))
    for v in range(len(looks)):
        for a, b in zip(fresh[v], again[v]):
            np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("n", [2, 3, 4, 5, 7])
def test_the_shares_rule_integrates_dirichlet_moments_exactly(n):
    """The mean over a peak's Dirichlet(1, ..., 1) shares (search_lkc's EC density): the
    product Gauss rules are exact for these low moments to rounding (the Halton points used
    before for three or more systems were off by up to 1e-2 at n = 8)."""
    from harness.localize.direct import _simplex_rule

    a, w = _simplex_rule(n)
    assert np.all(a >= 0) and np.allclose(a.sum(1), 1.0) and np.isclose(w.sum(), 1.0)
    np.testing.assert_allclose(w @ a, np.full(n, 1.0 / n), atol=1e-13)
    np.testing.assert_allclose(w @ a[:, 0] ** 2, 2.0 / (n * (n + 1)), atol=1e-13)
    np.testing.assert_allclose(w @ (a[:, 0] * a[:, -1]), 1.0 / (n * (n + 1)), atol=1e-13)
    np.testing.assert_allclose(w @ a[:, -1] ** 3, 6.0 / (n * (n + 1) * (n + 2)), atol=1e-13)

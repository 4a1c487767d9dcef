"""Fusion rules on synthetic paired estimates."""

import numpy as np

from harness.localize.bounds import single_target_param_crb
from harness.localize.estimate import Estimates
from harness.localize.fuse import FusionInputs, fuse, parameter_covariances
from harness.localize.geometry import bistatic_location, delay_bi_s, delay_mono_s, doa_rad, mono_location
from harness.radar.waveform import random_code


def _inputs(rng, F=200, noise=True):
    radar = np.zeros((F, 2))
    coop = np.tile([30.0, 0.0], (F, 1))
    b = np.zeros(F)
    t = np.broadcast_to(np.array([[15.81, 11.87], [33.8, -25.3]]), (F, 2, 2))
    code = random_code(rng, 50)
    tau_r, tau_c, th = delay_mono_s(t, radar), delay_bi_s(t, radar, coop), doa_rad(t, radar, b)
    amp = np.ones((F, 2), complex) * 10.0  # SNR 20 dB with noise_var 1
    # errors of an efficient estimator: Gaussian with the single-target CRB as variance
    var_tau, var_th = single_target_param_crb(100.0, th, code, bandwidth_hz=150e6, num_antennas=10)
    g = (lambda: rng.standard_normal(th.shape)) if noise else (lambda: 0.0)
    er = Estimates(tau_r + np.sqrt(var_tau) * g(), th + np.sqrt(var_th) * g(), amp, np.ones(F))
    ec = Estimates(tau_c + np.sqrt(var_tau) * g(), th + np.sqrt(var_th) * g(), amp, np.ones(F))
    cov = dict(bandwidth_hz=150e6, num_antennas=10)
    inp = FusionInputs(
        xy_mono=mono_location(er.delay_s, er.doa_rad, radar, b), xy_bi=bistatic_location(ec.delay_s, ec.doa_rad, radar, coop, b),
        mono=er, bi=ec, radar_xy=radar, coop_xy=coop, broadside_rad=b, code_mono=code, code_bi=code,
        param_cov_mono=parameter_covariances(er, code, **cov), param_cov_bi=parameter_covariances(ec, code, **cov),
        bandwidth_hz=150e6, num_antennas=10,
    )
    return inp, t


def test_noise_free_fixed_point(rng):
    inp, t = _inputs(rng, F=3, noise=False)
    for method in ("amplitude", "covariance", "wls"):
        np.testing.assert_allclose(fuse(inp, method=method), t, atol=1e-6)


def test_covariance_beats_amplitude(rng):
    # At 20 dB the delay CRB is ~1 cm of range and the angle CRB ~10 cm across range: the
    # covariance rule takes each system's range and beats eq. (29) by far more than 2x.
    inp, t = _inputs(rng)
    mse = {m: np.mean(np.sum((fuse(inp, method=m) - t) ** 2, -1)) for m in ("amplitude", "covariance", "wls")}
    assert mse["covariance"] < 0.5 * mse["amplitude"], mse
    assert mse["wls"] < 0.5 * mse["amplitude"], mse


def test_gate_keeps_inconsistent_pairs_apart(rng):
    # A bi-static estimate 5 m off (a wrong pairing) is not averaged in: the covariance
    # rule returns the mono-static estimate, which has the smaller covariance here.
    inp, t = _inputs(rng, F=3, noise=False)
    bad = inp.xy_bi + np.array([5.0, 0.0])
    import dataclasses

    out = fuse(dataclasses.replace(inp, xy_bi=bad), method="covariance")
    np.testing.assert_allclose(out, t, atol=1e-6)


def test_gnn_keeps_the_consistent_pair_that_distance_breaks_up():
    # Targets A, B; the bi-static system replaced its estimate of B by a spurious one, G,
    # placed so that the least total squared distance pairs mono A with G and mono B with
    # bi A (eq. 28), breaking the consistent pair (A, A). The gated chi-square cost of
    # ``gnn`` keeps (A, A): a pair beyond the gate costs the gate, whatever its distance.
    from harness.localize.pipeline import combine

    radar, coop, b = np.zeros((1, 2)), np.array([[30.0, 0.0]]), np.zeros(1)
    mono_t = np.array([[[15.0, 5.0], [16.0, 9.0]]])  # A, B
    bi_t = np.array([[[15.0, 5.0], [14.5, 1.5]]])  # A, G
    est = lambda tau, t: Estimates(tau, doa_rad(t, radar, b), np.full((1, 2), 10.0 + 0j), np.ones(1))  # noqa: E731
    er, ec = est(delay_mono_s(mono_t, radar), mono_t), est(delay_bi_s(bi_t, radar, coop), bi_t)
    kw = dict(radar_xy=radar, coop_xy=coop, broadside_rad=b, code_mono=random_code(np.random.default_rng(1), 50),
              code_bi=random_code(np.random.default_rng(2), 50), bandwidth_hz=150e6, num_antennas=10)
    assert combine(er, ec, association="hungarian", **kw).match.tolist() == [[1, 0]]
    loc = combine(er, ec, association="gnn", **kw)
    assert loc.match.tolist() == [[0, 1]]
    np.testing.assert_allclose(loc.coop_xy[0, 0], mono_t[0, 0], atol=1e-6)


def test_infinite_covariances_invert_without_warnings():
    # Estimates on top of each other get infinite covariances by design; inverting them must
    # not print numpy's overflow warnings into a run's output (it did, game/DRT, 2 cooperators).
    import warnings

    from harness.localize.fuse import _inv2

    m = np.array([[[np.inf, 0.0], [0.0, np.inf]], [[1e200, 1.0], [1.0, 1e200]], [[2.0, 0.0], [0.0, 4.0]]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        out = _inv2(m)
    np.testing.assert_allclose(out[2], [[0.5, 0.0], [0.0, 0.25]])

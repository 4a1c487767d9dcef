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

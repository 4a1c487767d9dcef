"""Fusion rules on synthetic paired estimates."""

import numpy as np

from harness.localize.estimate import Estimates
from harness.localize.fuse import FusionInputs, fuse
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
    # perturb by the per-parameter CRB scale so the estimates look like real ones
    s_tau, s_th = (1e-10, 5e-3) if noise else (0.0, 0.0)
    er = Estimates(tau_r + s_tau * rng.standard_normal(tau_r.shape), th + s_th * rng.standard_normal(th.shape), amp, np.ones(F))
    ec = Estimates(tau_c + s_tau * rng.standard_normal(tau_c.shape), th + s_th * rng.standard_normal(th.shape), amp, np.ones(F))
    inp = FusionInputs(
        xy_mono=mono_location(er.delay_s, er.doa_rad, radar, b), xy_bi=bistatic_location(ec.delay_s, ec.doa_rad, radar, coop, b),
        mono=er, bi=ec, radar_xy=radar, coop_xy=coop, broadside_rad=b, code_mono=code, code_bi=code,
        bandwidth_hz=150e6, num_antennas=10,
    )
    return inp, t


def test_noise_free_fixed_point(rng):
    inp, t = _inputs(rng, F=3, noise=False)
    for method in ("amplitude", "covariance", "wls"):
        np.testing.assert_allclose(fuse(inp, method=method), t, atol=1e-6)


def test_covariance_beats_amplitude(rng):
    # Delay errors of 1e-10 s are 1.5 cm of range, angle errors 5 mrad are ~10 cm across
    # range: the covariance rule trusts each system's range and beats eq. (29) clearly.
    inp, t = _inputs(rng)
    mse = {m: np.mean(np.sum((fuse(inp, method=m) - t) ** 2, -1)) for m in ("amplitude", "covariance", "wls")}
    assert mse["covariance"] < 0.5 * mse["amplitude"], mse
    assert mse["wls"] < 0.5 * mse["amplitude"], mse

"""Tests of harness.localize.bounds: analytic FIM, Monte Carlo against the CRB, geometry."""

import numpy as np
import pytest
from scipy.optimize import minimize

from harness.localize import bounds
from harness.paper import PaperSetup
from harness.radar.signal import observe
from harness.localize.bounds import SPEED_OF_LIGHT_M_S as C0

BW_HZ = 150e6
L = 50
N = 10
DF_HZ = BW_HZ / L


def _code(seed=0, length=L):
    return 2.0 * np.random.default_rng(seed).integers(0, 2, size=length) - 1.0


def _mean(delay_s, doa_rad, amp, code, num_antennas=N):
    """Noise-free y (N, L) of one frame from the simulator itself (harness.radar.signal)."""
    row = lambda x: np.atleast_1d(np.asarray(x))[None]  # noqa: E731
    return observe(row(delay_s), row(doa_rad), row(amp).astype(complex), code, bandwidth_hz=BW_HZ,
                   num_antennas=num_antennas, noise_var=0.0, rng=np.random.default_rng(0))[0]


def _noise(rng, shape, noise_var):
    return np.sqrt(noise_var / 2) * (rng.standard_normal(shape) + 1j * rng.standard_normal(shape))


def _ml_single(y, code, *, oversample=4):
    """ML (delay, DOA) of one target with unknown amplitude: argmax |h^H y|^2 / ||h||^2.

    ||h||^2 = N ||s||^2 does not depend on (tau, u), so the criterion is |h^H y|^2: a
    zero-padded 2-D FFT for the start, then Nelder-Mead in resolution-cell units.
    """
    n, length = y.shape
    s = np.fft.fft(code) / np.sqrt(length)
    ys = y * np.conj(s)
    m_u, m_nu = oversample * n, oversample * length
    z = np.abs(np.fft.ifft2(ys, s=(m_u, m_nu))) ** 2  # ifft: exp(+j...) sums
    ku, knu = np.unravel_index(np.argmax(z), z.shape)
    u0 = ((2.0 * ku / m_u + 1.0) % 2.0) - 1.0
    nu0 = knu / m_nu
    p = np.arange(n)
    l = np.arange(length)

    def neg(x):
        nu, u = x[0] / length, x[1] * 2.0 / n
        val = np.exp(1j * np.pi * p * u) @ ys @ np.exp(2j * np.pi * l * nu)
        return -(val.real**2 + val.imag**2)

    res = minimize(neg, [nu0 * length, u0 * n / 2.0], method="Nelder-Mead",
                   options={"xatol": 1e-7, "fatol": 1e-9, "initial_simplex": None})
    nu, u = res.x[0] / length, res.x[1] * 2.0 / n
    return nu / (BW_HZ / length), np.arcsin(np.clip(u, -1, 1))


# ---- (a) analytic FIM against finite differences
def _numerical_fim(delay_s, doa_rad, amp, code, noise_var):
    """Schur-complemented FIM from central differences of the noise-free model.

    Full real parameter vector per target (tau, theta, Re a, Im a); FIM_full =
    (2/sigma^2) Re(M^H M) with M the (NL x 4K) Jacobian of the mean; then the Schur
    complement over the amplitudes.
    """
    k = len(delay_s)
    steps = np.array([1e-6 / DF_HZ, 1e-6, 1e-6, 1e-6])

    def mean(theta):
        t = theta.reshape(k, 4)
        return _mean(t[:, 0], t[:, 1], t[:, 2] + 1j * t[:, 3], code).ravel()

    x0 = np.stack([delay_s, doa_rad, np.real(amp), np.imag(amp)], axis=1).ravel()
    cols = []
    for i in range(4 * k):
        h = steps[i % 4] * (1.0 if i % 4 < 2 else max(1.0, abs(x0[i])))
        e = np.zeros_like(x0)
        e[i] = h
        cols.append((mean(x0 + e) - mean(x0 - e)) / (2 * h))
    m = np.stack(cols, axis=1)
    full = 2.0 / noise_var * np.real(m.conj().T @ m)
    idx = np.arange(4 * k).reshape(k, 4)
    keep, nuis = idx[:, :2].ravel(), idx[:, 2:].ravel()
    a, b, c = full[np.ix_(keep, keep)], full[np.ix_(keep, nuis)], full[np.ix_(nuis, nuis)]
    return a - b @ np.linalg.solve(c, b.T)


def _equilibrated(m):
    d = np.sqrt(np.diag(m))
    return m / np.outer(d, d)


@pytest.mark.parametrize("k", [1, 3])
def test_param_fim_matches_finite_differences(k):
    # Central differences with a step of 1e-6 (nu units / rad / amplitude) have truncation
    # error ~ (2 pi L h)^2 / 6 ~ 2e-8 relative and rounding ~ eps / (2 pi L h) ~ 1e-12,
    # so 1e-6 leaves two orders of margin while any wrong factor (2, cos theta, df, a
    # missed projection term) is O(1).
    rng = np.random.default_rng(1)
    code = _code(1)
    delay = rng.uniform(0.05, 0.95, k) / DF_HZ
    doa = rng.uniform(-1.0, 1.0, k)
    amp = rng.uniform(0.5, 2.0, k) * np.exp(2j * np.pi * rng.uniform(size=k))
    noise_var = 0.7
    num = _numerical_fim(delay, doa, amp, code, noise_var)
    ana = bounds.param_fim(delay, doa, amp, code, bandwidth_hz=BW_HZ, num_antennas=N,
                           noise_var=noise_var)
    assert ana.shape == (1, 2 * k, 2 * k)
    np.testing.assert_allclose(np.diag(ana[0]), np.diag(num), rtol=1e-6)
    np.testing.assert_allclose(_equilibrated(ana[0]), _equilibrated(num), atol=1e-6)


def test_single_target_closed_form_matches_fim_and_decouples():
    rng = np.random.default_rng(2)
    f = 6
    code = 2.0 * rng.integers(0, 2, size=(f, L)) - 1.0
    delay = rng.uniform(0, 1, (f, 1)) / DF_HZ
    doa = rng.uniform(-1.3, 1.3, (f, 1))
    snr = 10 ** rng.uniform(-1, 3, f)
    amp = np.sqrt(snr)[:, None] * np.exp(1j * rng.uniform(0, 6, (f, 1)))
    crb = bounds.param_crb(delay, doa, amp, code, bandwidth_hz=BW_HZ, num_antennas=N,
                           noise_var=1.0)
    var_tau, var_theta = bounds.single_target_param_crb(
        snr, doa[:, 0], code, bandwidth_hz=BW_HZ, num_antennas=N)
    assert crb.shape == (f, 1, 2, 2)
    np.testing.assert_allclose(crb[:, 0, 0, 0], var_tau, rtol=1e-10)
    np.testing.assert_allclose(crb[:, 0, 1, 1], var_theta, rtol=1e-10)
    corr = crb[:, 0, 0, 1] / np.sqrt(crb[:, 0, 0, 0] * crb[:, 0, 1, 1])
    np.testing.assert_allclose(corr, 0.0, atol=1e-10)


def test_single_target_flat_spectrum_formula():
    # A code with a flat power spectrum (a Frank/Zadoff-Chu-like chirp) must give
    # sigma_l^2 = (L^2 - 1)/12 in the closed form.
    length = 16
    code = np.exp(1j * np.pi * np.arange(length) ** 2 / length)
    var_tau, var_theta = bounds.single_target_param_crb(
        100.0, 0.0, code, bandwidth_hz=BW_HZ, num_antennas=4)
    df = BW_HZ / length
    want_tau = 1 / (2 * 100 * 4 * length * (2 * np.pi * df) ** 2 * (length**2 - 1) / 12)
    want_theta = 6 / (100 * np.pi**2 * length * 4 * 15)
    np.testing.assert_allclose([var_tau, var_theta], [want_tau, want_theta], rtol=1e-10)


# ---- (b), (c) Monte Carlo with an ML estimator
MC_TRIALS = 400
MC_SNR_DB = 25.0
MC_RADAR = np.array([2.0, -1.0])
MC_BROADSIDE = 0.4
MC_DOA = 0.7  # cos^2 = 0.58: a missing 1/cos^2 would be a 1.7x error, outside the band
MC_RANGE = 17.0
MC_TARGET = MC_RADAR + MC_RANGE * np.array([np.cos(MC_BROADSIDE + MC_DOA),
                                            np.sin(MC_BROADSIDE + MC_DOA)])
# For n trials the ratio (MSE about truth) / CRB of an efficient estimator is
# chi^2_n / n with std sqrt(2/n) (0.071 for n = 400); 4 std keep a correct bound
# failing with probability ~1e-4 while an error of 30 % or more is caught. At 25 dB per
# sample (52 dB integrated over N L = 500 samples) the ML is far above its threshold, so
# it is efficient to well within that band.
BAND = 4 * np.sqrt(2 / MC_TRIALS)


@pytest.fixture(scope="module")
def mono_mc():
    rng = np.random.default_rng(12345)
    code = _code(3)
    tau = 2 * MC_RANGE / C0
    amp = np.sqrt(10 ** (MC_SNR_DB / 10)) * np.exp(0.3j)
    y0 = _mean(tau, MC_DOA, amp, code)
    est = np.array([_ml_single(y0 + _noise(rng, y0.shape, 1.0), code)
                    for _ in range(MC_TRIALS)])
    return dict(code=code, tau=tau, amp=amp, tau_hat=est[:, 0], theta_hat=est[:, 1])


def test_ml_variance_matches_param_crb(mono_mc):
    mc = mono_mc
    crb = bounds.param_crb([mc["tau"]], [MC_DOA], [mc["amp"]], mc["code"],
                           bandwidth_hz=BW_HZ, num_antennas=N, noise_var=1.0)[0, 0]
    mse_tau = np.mean((mc["tau_hat"] - mc["tau"]) ** 2)
    mse_theta = np.mean((mc["theta_hat"] - MC_DOA) ** 2)
    assert 1 - BAND < mse_tau / crb[0, 0] < 1 + BAND, mse_tau / crb[0, 0]
    assert 1 - BAND < mse_theta / crb[1, 1] < 1 + BAND, mse_theta / crb[1, 1]


def test_ml_location_covariance_matches_location_crb(mono_mc):
    mc = mono_mc
    rng_m = C0 * mc["tau_hat"] / 2
    bearing = mc["theta_hat"] + MC_BROADSIDE
    loc = MC_RADAR + rng_m[:, None] * np.stack([np.cos(bearing), np.sin(bearing)], axis=1)
    err = loc - MC_TARGET
    emp = err.T @ err / MC_TRIALS
    coop = np.array([25.0, 8.0])  # unused by 'mono'
    crb = bounds.location_crb(MC_TARGET[None], MC_RADAR, coop, MC_BROADSIDE, [mc["amp"]],
                              [1.0], mc["code"], mc["code"], bandwidth_hz=BW_HZ,
                              num_antennas=N, noise_var_mono=1.0, noise_var_bi=1.0,
                              system="mono")[0, 0]
    # Whitened by the CRB the empirical covariance should be I: each diagonal entry is
    # chi^2_n / n (std sqrt(2/n)), each off-diagonal one ~ N(0, 1/n).
    w = np.linalg.inv(np.linalg.cholesky(crb))
    white = w @ emp @ w.T
    assert np.all(np.abs(np.diag(white) - 1) < BAND), white
    assert abs(white[0, 1]) < 4 / np.sqrt(MC_TRIALS), white
    ratio = bounds.crb_trace(emp) / bounds.crb_trace(crb)
    assert 1 - BAND < ratio < 1 + BAND, ratio


# ---- (c) geometry and joint bound
def test_location_jacobians_match_finite_differences():
    rng = np.random.default_rng(4)
    f, k = 3, 4
    radar = rng.uniform(-5, 5, (f, 2))
    coop = radar + rng.uniform(5, 30, (f, 2))
    broadside = rng.uniform(-np.pi, np.pi, f)
    bearing = broadside[:, None] + rng.uniform(-1.2, 1.2, (f, k))
    tgt = radar[:, None] + rng.uniform(5, 40, (f, k, 1)) * np.stack(
        [np.cos(bearing), np.sin(bearing)], axis=-1)
    g_mono, g_bi = bounds.location_jacobians(tgt, radar, coop, broadside)
    assert g_mono.shape == g_bi.shape == (f, k, 2, 2)

    def fwd(t):
        d_r = np.linalg.norm(t - radar[:, None], axis=-1)
        d_c = np.linalg.norm(t - coop[:, None], axis=-1)
        base = np.linalg.norm(coop - radar, axis=-1)[:, None]
        v = t - radar[:, None]
        th = np.arctan2(v[..., 1], v[..., 0]) - broadside[:, None]
        return 2 * d_r / C0, (d_r + d_c - base) / C0, np.unwrap(th)

    h = 1e-5
    for j in range(2):
        e = np.zeros(2)
        e[j] = h
        plus, minus = fwd(tgt + e), fwd(tgt - e)
        d = [(a - b) / (2 * h) for a, b in zip(plus, minus)]
        np.testing.assert_allclose(g_mono[..., 0, j], d[0], rtol=1e-7, atol=1e-18)
        np.testing.assert_allclose(g_bi[..., 0, j], d[1], rtol=1e-7, atol=1e-18)
        np.testing.assert_allclose(g_mono[..., 1, j], d[2], rtol=1e-6, atol=1e-12)
        np.testing.assert_allclose(g_bi[..., 1, j], d[2], rtol=1e-6, atol=1e-12)


def _paper_args(snr_r_db=(0.0, 20.0)):
    f = len(snr_r_db)
    ratios = np.asarray(PaperSetup().amplitude_ratios)
    amp_m = np.sqrt(10 ** (np.asarray(snr_r_db) / 10))[:, None] * ratios
    amp_b = np.broadcast_to(np.sqrt(1e3) * ratios * np.exp(0.5j), (f, 4))
    return (np.broadcast_to(PaperSetup().targets, (f, 4, 2)), np.zeros(2),
            np.array([30.0, 0.0]), 0.0, amp_m, amp_b, _code(0), _code(1))


def _psd_min_eig(m):
    """Smallest eigenvalue of symmetric (..., 2, 2), relative to the largest."""
    ev = np.linalg.eigvalsh(m)
    return ev[..., 0] / np.abs(ev).max(axis=-1)


def test_joint_bound_below_each_system():
    args = _paper_args()
    kw = dict(bandwidth_hz=BW_HZ, num_antennas=N, noise_var_mono=1.0, noise_var_bi=1.0)
    crb = {s: bounds.location_crb(*args, system=s, **kw) for s in ("mono", "bi", "joint")}
    for s in ("mono", "bi"):
        assert crb[s].shape == (2, 4, 2, 2)
        assert np.all(_psd_min_eig(crb[s] - crb["joint"]) > -1e-9)
    # Strictly better where the other system carries real information: the bi-static
    # system (30 dB) always helps the mono-static one; the mono-static one helps the
    # bi-static one at SNR_r = 20 dB (at 0 dB it is 30 dB weaker and adds ~5 %).
    tr = {s: bounds.crb_trace(c) for s, c in crb.items()}
    assert np.all(tr["joint"] < 0.9 * tr["mono"])
    assert np.all(tr["joint"][1] < 0.9 * tr["bi"][1])


def test_joint_location_fim_is_sum():
    args = _paper_args()
    tgt, radar, coop, b, amp_m, amp_b, c_m, c_b = args
    kw = dict(bandwidth_hz=BW_HZ, num_antennas=N)
    j_m = bounds.location_fim(tgt, radar, coop, b, amp_m, c_m, noise_var=1.0, system="mono", **kw)
    j_b = bounds.location_fim(tgt, radar, coop, b, amp_b, c_b, noise_var=2.0, system="bi", **kw)
    joint = bounds.location_crb(*args, noise_var_mono=1.0, noise_var_bi=2.0, system="joint", **kw)
    inv = np.linalg.inv(j_m + j_b).reshape(2, 4, 2, 4, 2)
    want = np.stack([inv[:, k, :, k, :] for k in range(4)], axis=1)
    np.testing.assert_allclose(joint, want, rtol=1e-8)


# ---- (d) interference only increases the bound
def test_multi_target_bound_not_below_single_target():
    rng = np.random.default_rng(5)
    f, k = 20, 4
    code = _code(2)
    delay = rng.uniform(0, 1, (f, k)) / DF_HZ
    doa = rng.uniform(-1.2, 1.2, (f, k))
    amp = rng.uniform(0.3, 3, (f, k)) * np.exp(2j * np.pi * rng.uniform(size=(f, k)))
    kw = dict(bandwidth_hz=BW_HZ, num_antennas=N, noise_var=1.0)
    multi = bounds.param_crb(delay, doa, amp, code, **kw)
    single = bounds.param_crb(delay.reshape(-1, 1), doa.reshape(-1, 1), amp.reshape(-1, 1),
                              code, **kw).reshape(f, k, 2, 2)
    # Scale tau to nu so that the 2x2 difference is well conditioned for eigvalsh.
    s = np.array([DF_HZ, 1.0])
    diff = (multi - single) * s[:, None] * s[None, :]
    assert np.all(np.linalg.eigvalsh(diff)[..., 0] > -1e-9 * np.abs(single * s[:, None] * s).max())


def test_well_separated_targets_nearly_decouple_close_ones_do_not():
    code = _code(0)
    kw = dict(bandwidth_hz=BW_HZ, num_antennas=N, noise_var=1.0)
    amp = np.array([1.0, 0.8j])
    single = bounds.param_crb([[0.2 / DF_HZ]], [[0.1]], [[1.0]], code, **kw)[0, 0]
    # Well separated: 20 delay cells (1/L each) and 4 beamwidths (2/N in u) apart.
    far = bounds.param_crb([0.2 / DF_HZ, 0.6 / DF_HZ], [0.1, np.arcsin(np.sin(0.1) + 0.8)],
                           amp, code, **kw)[0, 0]
    # A quarter resolution cell apart in both delay (1/L) and angle (2/N in u).
    near = bounds.param_crb([0.2 / DF_HZ, 0.205 / DF_HZ], [0.1, np.arcsin(np.sin(0.1) + 0.05)],
                            amp, code, **kw)[0, 0]
    far_ratio = np.diag(far) / np.diag(single)
    near_ratio = np.diag(near) / np.diag(single)
    assert np.all(far_ratio >= 1 - 1e-12) and np.all(far_ratio < 1.05), far_ratio
    assert np.all(near_ratio > 5.0), near_ratio


# ---- input checking
def test_bad_inputs_raise_with_value():
    code = _code(0)
    kw = dict(bandwidth_hz=BW_HZ, num_antennas=N, noise_var=1.0)
    with pytest.raises(ValueError, match="doa_rad"):
        bounds.param_fim([1e-7], [1.6], [1.0], code, **kw)
    with pytest.raises(ValueError, match=r"\(3, 4, 5\)"):
        bounds.param_fim(np.zeros((3, 4, 5)), [0.1], [1.0], code, **kw)
    with pytest.raises(ValueError, match="identical"):
        bounds.param_fim([[1e-7, 1e-7]], [[0.1, 0.1]], [[1.0, 2.0]], code, **kw)
    with pytest.raises(ValueError, match="noise_var"):
        bounds.param_fim([1e-7], [0.1], [1.0], code, bandwidth_hz=BW_HZ, num_antennas=N,
                         noise_var=-1.0)
    with pytest.raises(ValueError, match="front"):
        bounds.location_crb([[-10.0, 1.0]], [0.0, 0.0], [30.0, 0.0], 0.0, [1.0], [1.0], code,
                            code, bandwidth_hz=BW_HZ, num_antennas=N, noise_var_mono=1.0,
                            noise_var_bi=1.0, system="mono")
    with pytest.raises(ValueError, match="'both'"):
        bounds.location_crb([[10.0, 1.0]], [0.0, 0.0], [30.0, 0.0], 0.0, [1.0], [1.0], code,
                            code, bandwidth_hz=BW_HZ, num_antennas=N, noise_var_mono=1.0,
                            noise_var_bi=1.0, system="both")


def test_paper_setup_crb_table():
    args = _paper_args((0.0, 10.0))
    kw = dict(bandwidth_hz=BW_HZ, num_antennas=N, noise_var_mono=1.0, noise_var_bi=1.0)
    table = {s: bounds.crb_trace(bounds.location_crb(*args, system=s, **kw)) for s in ("mono", "bi", "joint")}
    assert table["mono"].shape == table["bi"].shape == table["joint"].shape == (2, 4)
    # All mono-static amplitudes scale together, so its bound scales as 1 / SNR_r exactly;
    # the bi-static one does not depend on SNR_r.
    np.testing.assert_allclose(table["mono"][0], 10 * table["mono"][1], rtol=1e-9)
    np.testing.assert_allclose(table["bi"][0], table["bi"][1], rtol=1e-12)
    assert np.all(table["joint"] < np.minimum(table["mono"], table["bi"]))


def test_per_frame_noise_var_and_code_broadcast():
    rng = np.random.default_rng(6)
    f, k = 3, 2
    codes = 2.0 * rng.integers(0, 2, size=(f, L)) - 1.0
    delay = rng.uniform(0, 1, (f, k)) / DF_HZ
    doa = rng.uniform(-1, 1, (f, k))
    amp = rng.uniform(1, 2, (f, k)) + 0j
    noise = np.array([0.5, 1.0, 4.0])
    fim = bounds.param_fim(delay, doa, amp, codes, bandwidth_hz=BW_HZ, num_antennas=N,
                           noise_var=noise)
    for i in range(f):
        one = bounds.param_fim(delay[i], doa[i], amp[i], codes[i], bandwidth_hz=BW_HZ,
                               num_antennas=N, noise_var=1.0)[0]
        np.testing.assert_allclose(fim[i], one / noise[i], rtol=1e-12)

"""CFAR thresholds of harness.localize.detect against their definitions and against simulation."""

import math

import numpy as np
import pytest
from scipy import stats

from harness.localize import detect as D
from harness.localize import estimate as E
from harness.radar.waveform import code_spectrum, random_code

N, L = 10, 50


def binomial_interval(p: float, n: int, level: float = 0.95) -> tuple[int, int]:
    """Central interval of Binomial(n, p) holding at least ``level`` of its mass."""
    return int(stats.binom.ppf((1 - level) / 2, n, p)), int(stats.binom.isf((1 - level) / 2, n, p))


def test_statistic_is_scale_invariant():
    rng = np.random.default_rng(0)
    r = rng.standard_normal((3, N, L)) + 1j * rng.standard_normal((3, N, L))
    peak = rng.random(3) * 100
    base = D.peak_statistic(peak, 500.0, D.noise_power(r))
    for c in (1e-3, 7.5 - 2j, 1e4):
        scaled = D.peak_statistic(peak * abs(c) ** 2, 500.0, D.noise_power(c * r))
        np.testing.assert_allclose(scaled, base, rtol=1e-12)
    np.testing.assert_allclose(D.noise_power(r, fitted=4), np.sum(np.abs(r) ** 2, axis=(1, 2)) / (N * L - 4))
    assert D.peak_statistic([1.0], 500.0, [0.0])[0] == 0.0  # an all-zero frame detects nothing


def test_threshold_inverts_exceedance():
    w = np.abs(code_spectrum(random_code(np.random.default_rng(1), L, size=(5,)))) ** 2
    lkc = D.torus_lkc(N, w)
    for kw in ({}, {"noise_dof": N * L}, {"loss": D.lattice_loss(w, N, (128, 32), interpolated=True)},
               {"noise_dof": N * L, "loss": D.lattice_loss(w, N, (256, 256))}):
        for pfa in (1e-2, 1e-3, 1e-5):
            eta = D.threshold(pfa, lkc=lkc, **kw)
            assert eta.shape == (5,)
            np.testing.assert_allclose(D.exceedance(eta, lkc=lkc, **kw), pfa, rtol=1e-8)
    # more systems summed (dof 4) and a domain with a boundary: the general EC terms
    eta = D.threshold(1e-3, lkc=(1.0, 30.0, 800.0), dof=4)
    np.testing.assert_allclose(D.exceedance(eta, lkc=(1.0, 30.0, 800.0), dof=4), 1e-3, rtol=1e-8)


def test_lkc_of_a_flat_spectrum():
    lkc = D.torus_lkc(N, np.ones(L))
    expected = 4 * math.pi**2 * math.sqrt((N**2 - 1) / 12) * math.sqrt((L**2 - 1) / 12)
    np.testing.assert_allclose(lkc, [[0.0, 0.0, expected]], rtol=1e-12)


def test_lattice_limits():
    """A fine grid approaches the continuum; the critically sampled grid, N L independent cells."""
    w = np.ones(L)
    lkc = D.torus_lkc(N, w)
    cont = D.threshold(1e-3, lkc=lkc)[0]
    fine = D.threshold(1e-3, lkc=lkc, loss=D.lattice_loss(w, N, (50 * 64, 10 * 64)))[0]
    assert abs(fine - cont) < 1e-3 * cont
    # N L independent Exp(1) cells: 1 - (1 - exp(-eta))^(N L) = pfa; the lattice model holds
    # asymptotically there, to a few per cent of eta at pfa = 1e-3
    critical = D.threshold(1e-3, lkc=lkc, loss=D.lattice_loss(w, N, (L, N)))[0]
    independent = -math.log(1 - (1 - 1e-3) ** (1 / (N * L)))
    assert abs(critical - independent) < 0.03 * independent
    assert critical < cont


def _noise_search(frames: int, method: str, grid, rng):
    """The first-step statistic of ``estimate`` on noise-only frames (its own grid search)."""
    codes = random_code(rng, L, size=(frames,))
    s = code_spectrum(codes)
    y = (rng.standard_normal((frames, N, L)) + 1j * rng.standard_normal((frames, N, L))) / math.sqrt(2)
    z = s.conj()[:, None, :] * y
    model = E._Model(s, N, L)
    it, ia, dt, da = E._grid_peaks(z, *grid, 1)
    if method == "fft":  # the grid cell itself
        dt, da = 0.0, 0.0
    a, b = model.phases(*E._grid_to_params(ia + da, it + dt, *grid))
    peak = np.abs(model.matched(z, a, b)) ** 2
    stat = D.peak_statistic(peak, model.norm, D.noise_power(y))
    eta = D.search_threshold(1e-2, weights=np.abs(s) ** 2, num_antennas=N, grid=grid,
                             interpolated=method == "nomp", noise_dof=N * L)
    return stat > eta


@pytest.mark.parametrize("method,grid,frames", [("nomp", (128, 32), 20000), ("fft", (64, 16), 20000)])
def test_pfa_of_the_grid_search(method, grid, frames):
    """Noise-only frames: the fraction with a detection lies in the 95 % binomial interval of pfa = 1e-2."""
    hits = int(np.sum(_noise_search(frames, method, grid, np.random.default_rng(12))))
    lo, hi = binomial_interval(1e-2, frames)
    assert lo <= hits <= hi, (hits, lo, hi)


def test_inputs_are_checked():
    with pytest.raises(ValueError, match="pfa"):
        D.threshold(0.5, lkc=(0, 0, 100))
    with pytest.raises(ValueError, match="lkc"):
        D.threshold(1e-3, lkc=(0, 100))
    with pytest.raises(ValueError, match="frame axis"):
        D.noise_power(np.ones(5))
    with pytest.raises(ValueError, match="weights"):
        D.torus_lkc(N, -np.ones(L))


@pytest.mark.parametrize("snr_db", [-17.5, -16.0, -14.5])
def test_pd_of_an_on_grid_target_follows_theory(snr_db):
    """One target on a cell of the critically sampled grid (L, N): the cells are nearly
    independent, so a detection is the target's cell above the threshold, or a noise cell.

    At the target's cell the statistic n X / (X + Y) is a noncentral F variable: X the
    cell's energy (2 X noncentral chi-square, 2 dof, noncentrality 2 |a|^2 ||h||^2 / sigma^2),
    Y ~ Gamma(n - 1) the rest, independent of it. Theory: Pd = 1 - (1 - P(F > (n - 1) eta /
    (n - eta))) (1 - pfa), with the detector's own eta per frame. Tolerance: the 95 %
    binomial interval of 1000 frames around it.
    """
    trials, pfa, n = 1000, 1e-3, N * L
    rng = np.random.default_rng(int(100 - 10 * snr_db))
    codes = random_code(rng, L, size=(trials,))
    s = code_spectrum(codes)
    nu = rng.integers(0, L, trials) / L
    f = rng.integers(0, N, trials) / N
    u = -2 * np.where(f >= 0.5, f - 1, f)
    amp = 10 ** (snr_db / 20) * np.exp(2j * np.pi * rng.random(trials))
    A = np.exp(1j * np.pi * np.arange(N) * u[:, None])
    B = np.exp(2j * np.pi * np.arange(L) * nu[:, None])
    y = amp[:, None, None] * A.conj()[:, :, None] * (B.conj() * s)[:, None, :]
    y = y + (rng.standard_normal(y.shape) + 1j * rng.standard_normal(y.shape)) / math.sqrt(2)
    est = E.estimate(y, codes, bandwidth_hz=150e6, method="fft", grid=(L, N), detection="cfar", pfa=pfa,
                     max_targets=1)
    w = np.abs(s) ** 2
    eta = D.search_threshold(pfa, weights=w, num_antennas=N, grid=(L, N), noise_dof=n)
    p_cell = stats.ncf.sf((n - 1) * eta / (n - eta), 2, 2 * (n - 1), 2 * np.abs(amp) ** 2 * N * w.sum(1))
    pd_theory = float(np.mean(1 - (1 - p_cell) * (1 - pfa)))
    lo, hi = binomial_interval(pd_theory, trials)
    assert 0.1 < pd_theory < 0.95  # a point on the slope of the curve
    assert lo <= int(np.sum(est.count > 0)) <= hi, (int(np.sum(est.count > 0)), lo, hi, pd_theory)


def test_threshold_takes_one_pfa_per_frame():
    # search_threshold (direct) solves each frame's level at once: an array of pfa must give
    # what each scalar gives alone
    lkc = np.array([[0.0, 0.0, 1500.0], [0.0, 0.0, 2500.0], [0.0, 0.0, 900.0]])
    pfa = np.array([1e-2, 3e-3, 1e-3])
    eta = D.threshold(pfa, lkc=lkc, dof=4, noise_dof=1000)
    alone = [D.threshold(p, lkc=l, dof=4, noise_dof=1000) for p, l in zip(pfa, lkc)]
    np.testing.assert_allclose(eta, np.ravel(alone), rtol=1e-10)
    np.testing.assert_allclose(D.exceedance(eta, lkc=lkc, dof=4, noise_dof=1000), pfa, rtol=1e-8)
    with pytest.raises(ValueError, match="pfa"):
        D.threshold(np.array([1e-3, 0.5]), lkc=lkc[:2], dof=4)

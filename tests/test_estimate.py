"""Estimators recover synthetic ground truth: exact on grid, within half a cell off grid."""

import numpy as np
import pytest

from harness.localize.estimate import estimate
from harness.radar.signal import observe
from harness.radar.waveform import random_code

B = 150e6
L, N = 50, 10
DF = B / L


def _obs(nu, u, amp, code, rng, noise_var=0.0):
    nu, u, amp = (np.atleast_2d(np.asarray(x)) for x in (nu, u, amp))
    return observe(nu / DF, np.arcsin(u), amp, code, bandwidth_hz=B, num_antennas=N, noise_var=noise_var, rng=rng)


@pytest.mark.parametrize("method", ["fft", "nomp"])
def test_on_grid_exact(method, rng):
    grid = (200, 40)
    code = random_code(rng, L)
    # well separated on-grid targets: nu = i / M_tau, u = -2 f with f = j / M_theta
    nu = np.array([[12, 90, 150]]) / grid[0]
    u = np.array([[-10, 2, 14]]) * (-2.0 / grid[1])
    amp = np.array([[1.0, 0.7j, -0.5]])
    y = _obs(nu, u, amp, code, rng)
    e = estimate(y, code, bandwidth_hz=B, num_targets=3, method=method, grid=grid)
    order = np.argsort(-np.abs(amp[0]))
    np.testing.assert_allclose(e.delay_s[0], nu[0, order] / DF, rtol=0, atol=1e-9 / DF)
    np.testing.assert_allclose(np.sin(e.doa_rad[0]), u[0, order], atol=1e-9)
    if method == "nomp":  # joint LS amplitudes are exact on noise-free data
        np.testing.assert_allclose(e.amplitude[0], amp[0, order], atol=1e-9)


def test_off_grid_within_half_cell(rng):
    grid = (128, 32)
    F = 200
    code = random_code(rng, L)
    nu = rng.uniform(0, 1, (F, 1))
    u = rng.uniform(-0.95, 0.95, (F, 1))
    y = _obs(nu, u, np.ones((F, 1)), code, rng)
    e = estimate(y, code, bandwidth_hz=B, num_targets=1, method="fft", grid=grid)
    dnu = np.abs((e.delay_s * DF - nu + 0.5) % 1 - 0.5)
    du = np.abs(np.sin(e.doa_rad) - u)
    assert np.all(dnu <= 0.5 / grid[0] + 1e-12)
    assert np.all(du <= 0.5 * (2.0 / grid[1]) + 1e-12)  # a u-cell is 2 / M_theta wide


def test_interpolated_grid_peak_within_a_twentieth_of_a_cell(rng):
    # The refined estimator starts each detection at the grid peak moved between cells by a
    # parabola through its neighbours. On noise-free single targets that start must be far
    # closer than the on-grid half cell: 0.05 cells is a tenth of it (the largest error seen
    # over 2000 random positions at this grid was 0.018 cells in delay, 0.009 in angle).
    from harness.localize.estimate import _grid_peaks, _grid_to_params
    from harness.radar.waveform import code_spectrum

    grid = (128, 32)
    F = 500
    code = random_code(rng, L)
    nu = rng.uniform(0, 1, F)
    u = rng.uniform(-0.95, 0.95, F)
    y = _obs(nu[:, None], u[:, None], np.ones((F, 1)), code, rng)
    z = code_spectrum(code).conj() * y
    i_theta, i_tau, d_theta, d_tau = _grid_peaks(z, *grid, 1)
    assert np.all(np.abs(d_tau) <= 0.5) and np.all(np.abs(d_theta) <= 0.5)
    nu_hat, u_hat = _grid_to_params(i_tau + d_tau, i_theta + d_theta, *grid)
    cells_nu = np.abs((nu_hat - nu + 0.5) % 1 - 0.5) * grid[0]
    cells_u = np.abs(u_hat - u) * grid[1] / 2  # a u-cell is 2 / M_theta wide
    assert cells_nu.max() < 0.05 and cells_u.max() < 0.05, (cells_nu.max(), cells_u.max())
    # without the offsets the start is up to half a cell off: the test can tell them apart
    nu_0, _ = _grid_to_params(i_tau, i_theta, *grid)
    assert (np.abs((nu_0 - nu + 0.5) % 1 - 0.5) * grid[0]).max() > 0.3


def test_nomp_off_grid_noise_free(rng):
    F = 100
    code = random_code(rng, L)
    nu = np.stack([rng.uniform(0.05, 0.45, F), rng.uniform(0.55, 0.95, F)], -1)
    u = rng.uniform(-0.9, 0.9, (F, 2))
    amp = np.array([1.0, 0.6]) * np.exp(2j * np.pi * rng.random((F, 2)))
    y = _obs(nu, u, amp, code, rng)
    e = estimate(y, code, bandwidth_hz=B, num_targets=2, method="nomp", grid=(128, 32))
    # strongest first: target 0 then 1 (amplitudes 1 and 0.6). 1e-6 cycles is 50 um of range,
    # far below the CRB at any SNR studied here: the cyclic refinement has converged.
    np.testing.assert_allclose(e.delay_s * DF, nu, atol=1e-6)
    np.testing.assert_allclose(np.sin(e.doa_rad), u, atol=1e-6)


def test_noise_variance_estimate(rng):
    code = random_code(rng, L)
    F = 400
    y = _obs(np.full((F, 1), 0.3), np.full((F, 1), 0.2), np.ones((F, 1)), code, rng, noise_var=0.1)
    e = estimate(y, code, bandwidth_hz=B, num_targets=1, method="nomp")
    # mean of F chi-square estimates over N L - 2 dof: relative std ~ 1 / sqrt(F (N L - 2)) < 0.3 %
    assert abs(e.noise_var.mean() / 0.1 - 1) < 0.02


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(num_targets=-1), "num_targets"),
        (dict(num_targets=1, grid=(20, 40)), "grid"),
        (dict(num_targets=1, method="music"), "method"),
    ],
)
def test_bad_arguments(kwargs, match, rng):
    code = random_code(rng, L)
    y = np.zeros((1, N, L), complex)
    with pytest.raises(ValueError, match=match):
        estimate(y, code, bandwidth_hz=B, **kwargs)


def test_code_shape_checked(rng):
    with pytest.raises(ValueError, match=r"code must have shape"):
        estimate(np.zeros((2, N, L), complex), np.ones(L + 1), bandwidth_hz=B, num_targets=1)


def test_joint_normal_matrix_is_jtj(rng):
    """The factored Levenberg-Marquardt normal matrix equals J^T J of a finite-difference Jacobian.

    Model ``sum_k a_k conj(A_k) conj(B_k) s`` as a real vector (Re, Im), parameters ordered
    (Re a_1..K, Im a_1..K, nu_1..K, u_1..K). It is linear in a, so those columns are exact;
    central differences in (nu, u) with step 1e-6 err by ~h^2 (2 pi L)^2 / 6 < 1e-8 relative
    and by eps/h ~ 1e-10 from rounding, far below the 1e-6 tolerance.
    """
    from harness.localize.estimate import _Model
    from harness.radar.waveform import code_spectrum

    F, K, n, l = 2, 3, 4, 8
    model = _Model(code_spectrum(random_code(rng, l, size=(F,))), n, l)
    nu, u = rng.random((F, K)), rng.uniform(-1, 1, (F, K))
    amp = rng.normal(size=(F, K)) + 1j * rng.normal(size=(F, K))

    def signal(theta):  # theta (F, 4 K) -> (F, 2 n l)
        th = theta.reshape(F, 4, K)
        a, b = model.phases(th[:, 2], th[:, 3])
        r = model.residual(np.zeros((F, n, l), complex), th[:, 0] + 1j * th[:, 1], a, b)
        return np.concatenate([-r.real, -r.imag], axis=1).reshape(F, -1)

    theta = np.concatenate([amp.real, amp.imag, nu, u], axis=1)
    h = 1e-6
    jac = np.stack([(signal(theta + h * e) - signal(theta - h * e)) / (2 * h) for e in np.eye(4 * K)], axis=2)
    jtj = np.swapaxes(jac, 1, 2) @ jac
    a, b = model.phases(nu, u)
    normal = model.normal_matrix(amp, a, b)
    assert normal.shape == (F, 4 * K, 4 * K)
    np.testing.assert_allclose(normal, jtj, rtol=0, atol=1e-6 * np.abs(jtj).max())


@pytest.mark.parametrize("per_frame_codes", [False, True])
def test_lm_point_equals_explicit_residual(rng, per_frame_codes):
    """The fit's residual-free terms equal those of the explicit residual r = y - sum_k a_k h_k.

    ``point`` expands ``||r||^2`` and ``c^H r`` into data projections minus Gram terms; the
    expansion is exact algebra, so they agree to rounding: 1e-10 relative to ``||y||^2``
    (the cost) and to the largest projection (the gradient terms).
    """
    from harness.localize.estimate import _Model
    from harness.radar.waveform import code_spectrum

    F, K, n, l = 3, 3, 10, 50
    code = random_code(rng, l, size=(F,) if per_frame_codes else ())
    s = code_spectrum(code)
    model = _Model(s if s.ndim == 2 else s[None], n, l)
    nu, u = rng.random((F, K)), rng.uniform(-1, 1, (F, K))
    amp = rng.normal(size=(F, K)) + 1j * rng.normal(size=(F, K))
    y = rng.normal(size=(F, n, l)) + 1j * rng.normal(size=(F, n, l))
    z = model.s.conj()[:, None, :] * y
    *_, q, cost = model.point(z, np.sum(np.abs(y) ** 2, axis=(1, 2)), nu, u, amp)

    a, b = model.phases(nu, u)
    r = model.residual(y, amp, a, b)
    h = a.conj()[:, :, :, None] * (b.conj() * model.s[:, None, :])[:, :, None, :]  # (F, K, n, l)
    cols = [h, h * (2 * np.pi * np.arange(l)), h * (np.pi * np.arange(n))[:, None]]
    q_ref = np.stack([np.einsum("fkpl,fpl->fk", c.conj(), r) for c in cols], axis=1)
    cost_ref = np.sum(np.abs(r) ** 2, axis=(1, 2))
    np.testing.assert_allclose(cost, cost_ref, rtol=0, atol=1e-10 * np.sum(np.abs(y) ** 2))
    np.testing.assert_allclose(q, q_ref, rtol=0, atol=1e-10 * np.abs(q_ref).max())


@pytest.mark.parametrize("sep_cells", [0.5, 0.7])
def test_close_targets_reach_crb(sep_cells):
    # Two targets closer than one resolution cell in both delay (1/L in nu) and angle (2/N
    # in u), 20 dB: the joint fit converges slowly here, so it must run to convergence per
    # frame; a fixed few steps stay ~1000x above the bound. Over T = 300 trials the ratio
    # MSE/CRB of one scalar parameter has a relative std of about sqrt(2 / T) = 0.08, so
    # [0.7, 1.4] is about 4 std either side of efficiency.
    from harness.localize.bounds import param_crb

    rng = np.random.default_rng(11)
    T, nv = 300, 1e-2
    code = random_code(rng, L)
    nu = np.array([0.30, 0.30 + sep_cells / L])
    u = np.array([0.1, 0.1 + sep_cells * 2 / N])
    amp = np.array([1.0, 0.8]) * np.exp(2j * np.pi * rng.random((T, 2)))
    tau, th = np.broadcast_to(nu / DF, (T, 2)), np.broadcast_to(np.arcsin(u), (T, 2))
    y = observe(tau, th, amp, code, bandwidth_hz=B, num_antennas=N, noise_var=nv, rng=rng)
    crb = param_crb(tau, th, amp, code, bandwidth_hz=B, num_antennas=N, noise_var=nv).mean(0)

    def ratios(**kw):
        e = estimate(y, code, bandwidth_hz=B, num_targets=2, **kw)
        d, a = e.delay_s, e.doa_rad
        # label estimates by the nearer true target (in CRB units)
        cost = lambda d, a: ((d - tau) ** 2 / crb[:, 0, 0] + (a - th) ** 2 / crb[:, 1, 1]).sum(1)  # noqa: E731
        swap = (cost(d[:, ::-1], a[:, ::-1]) < cost(d, a))[:, None]
        d, a = np.where(swap, d[:, ::-1], d), np.where(swap, a[:, ::-1], a)
        return np.concatenate([((d - tau) ** 2).mean(0) / crb[:, 0, 0], ((a - th) ** 2).mean(0) / crb[:, 1, 1]])

    r = ratios()
    assert np.all((r > 0.7) & (r < 1.4)), r
    fixed = ratios(joint_iterations=2, final_iterations=2, max_joint_iterations=0, max_iterations=0)
    assert np.all(fixed > 10), fixed  # the geometry is hard: what the convergence test buys


def test_crowded_fit_converges_within_its_iteration_cap():
    # 20 targets of the bench's crowded scene seen by the bi-static system (several near the
    # baseline, where delays bunch up): the joint fit must reach, within its default caps,
    # the residual that 1000 iterations reach. A residual 1e-3 above that is far from
    # converged (the fit stops at relative decreases of 1e-5). With Marquardt's /10 after
    # every accepted step the damping oscillated and no frame got there (0 of 24; median
    # 2.7 % above); the gain-ratio update gets 23 of 24. Fixed seeds, so the count is exact.
    from harness.bench import random_targets
    from harness.paper import PaperSetup, paper_codes, simulate_trials

    K = 20
    rng = np.random.default_rng(np.random.SeedSequence([0, K]))
    setup = PaperSetup(targets_xy=tuple(map(tuple, random_targets(rng, K))),
                       amplitude_ratios=tuple(np.linspace(1.0, 0.4, K)))
    tr = simulate_trials(setup, 20.0, 24, np.random.default_rng(1), paper_codes(0))
    kw = dict(bandwidth_hz=setup.waveform.bandwidth_hz, num_targets=K, workers=1)
    capped = estimate(tr.y_bi, tr.code_bi, **kw)
    long = estimate(tr.y_bi, tr.code_bi, max_iterations=1000, max_joint_iterations=1000, **kw)
    excess = (capped.noise_var - long.noise_var) / long.noise_var
    assert np.mean(excess < 1e-3) >= 0.9, np.sort(excess)


@pytest.mark.parametrize("n, m", [(10, 32), (8, 8), (3, 64)])
def test_angle_dft_is_the_zero_padded_fft_over_antennas(n, m):
    # the search grids' angle transform (a matrix product) against scipy's FFT of the same
    # single-precision rows; complex64 rounding of sums of n terms of magnitude ~1: 1e-5
    import scipy.fft

    from harness.localize.estimate import angle_dft, grid_fft

    rng = np.random.default_rng(7)
    z = (rng.standard_normal((5, n, 20)) + 1j * rng.standard_normal((5, n, 20))).astype(np.complex64)
    ref = scipy.fft.fft(scipy.fft.fft(z, n=48, axis=2), n=m, axis=1)
    got = grid_fft(z, 48, angle_dft(n, m))
    assert got.shape == (5, m, 48) and got.dtype == np.complex64
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-5 * np.abs(ref).max())


def test_default_grid_grows_with_the_code_and_the_array():
    from harness.localize.estimate import DEFAULT_GRID, GRID_REFERENCE, default_grid

    for method, grid in DEFAULT_GRID.items():
        assert default_grid(method, *GRID_REFERENCE) == grid
        assert default_grid(method, *grid) == grid  # covered: as it always was
    # an axis not covered keeps the reference's oversampling, by a power of two (nomp: 2.56 -> 4)
    assert default_grid("nomp", 256, 16) == (1024, 32)  # 32 angle cells cover 16 antennas
    assert default_grid("fft", 300, 10) == (2048, 256)
    with pytest.raises(ValueError, match="num_bins"):
        default_grid("nomp", 0, 10)


def test_nomp_recovers_a_long_code_and_a_large_array_on_its_default_grid(rng):
    """L = 256, N = 16 is beyond the (128, 32) default: it grows (1024 x 32) instead of failing.
    Noise-free, two targets: the refinement converges to 1e-6 cycles as at the paper's size."""
    L2, N2, F = 256, 16, 20
    code = random_code(rng, L2)
    nu = np.stack([rng.uniform(0.05, 0.45, F), rng.uniform(0.55, 0.95, F)], -1)
    u = rng.uniform(-0.9, 0.9, (F, 2))
    amp = np.array([1.0, 0.6]) * np.exp(2j * np.pi * rng.random((F, 2)))
    y = observe(nu / (B / L2), np.arcsin(u), amp, code, bandwidth_hz=B, num_antennas=N2, noise_var=0.0, rng=rng)
    e = estimate(y, code, bandwidth_hz=B, num_targets=2, method="nomp")
    np.testing.assert_allclose(e.delay_s * (B / L2), nu, atol=1e-6)
    np.testing.assert_allclose(np.sin(e.doa_rad), u, atol=1e-6)

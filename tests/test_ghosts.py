"""Folded echoes told from near targets by their power (harness.localize.ghosts)."""

import numpy as np
import pytest

from harness.localize.direct import direct_estimate
from harness.localize.estimate import estimate
from harness.localize.ghosts import EchoPrior, joint_ghosts, mono_ghosts, nearest_fold_likelier
from harness.radar.signal import observe
from harness.radar.waveform import SPEED_OF_LIGHT_M_S as C0
from harness.radar.waveform import random_code
from harness.scene.folding import fold_delay, window_start_mono_s

BW, L, N = 150e6, 50, 10
T = L / BW
R_U = 0.5 * C0 * T  # 49.97 m
PRIOR = EchoPrior(snr_mono=100.0, snr_bi=10 ** 2.5, reference_range_m=20.0)  # the link budget's defaults


def _mono_frames(range_m, f, rng, *, swerling: bool):
    g = rng.exponential(size=(f, 1)) if swerling else np.ones((f, 1))
    amp = np.sqrt(PRIOR.mono_mean(range_m) * g) * np.exp(1j * rng.uniform(0, 2 * np.pi, (f, 1)))
    code = random_code(rng, L, size=(f,))
    y = observe(np.full((f, 1), 2 * range_m / C0), np.full((f, 1), 0.2), amp, code, bandwidth_hz=BW, num_antennas=N,
                noise_var=1.0, rng=rng)
    return y, code


def _mono_decisions(y, code, *, max_echo_range_m):
    est = estimate(y, code, bandwidth_hz=BW, detection="cfar", pfa=1e-3, max_targets=4)
    d = fold_delay(est.delay_s, window_start_mono_s(1.0, BW), T)
    ghost = mono_ghosts(d, np.abs(est.amplitude) ** 2 / est.noise_var[:, None], period_s=T,
                        max_echo_range_m=max_echo_range_m, prior=PRIOR, noise_floor=1.0 / (N * L))
    first = est.count > 0
    return first, ghost[:, 0]


def test_swerling_echoes_follow_the_map_fold_rule():
    # A car at 15 m and one at 65 m (folded onto 15 m), Swerling 1, echoes out to 100 m (two
    # folds). With exponential powers of means m0 (15 m) and m1 (65 m), the MAP rule keeps
    # the near fold iff p >= p* = ln(m0 / m1) / (1 / m1 - 1 / m0): a near car is dropped with
    # probability 1 - exp(-p* / m0) (1.7 %), a far one kept with exp(-p* / m1) (0.3 %).
    rng = np.random.default_rng(7)
    m0, m1 = PRIOR.mono_mean(15.0), PRIOR.mono_mean(15.0 + R_U)
    p_star = np.log(m0 / m1) / (1 / m1 - 1 / m0)
    f = 3000
    for r, expect_ghost in ((15.0, 1 - np.exp(-p_star / m0)), (15.0 + R_U, 1 - np.exp(-p_star / m1))):
        y, code = _mono_frames(r, f, rng, swerling=True)
        found, ghost = _mono_decisions(y, code, max_echo_range_m=100.0)
        n = int(found.sum())
        assert n > 0.9 * f  # a 65 m car is 26 dB over the noise after integration: detected
        # the rate within its binomial 99.9 % interval (3.3 sigma), plus 0.3 % for the fitted
        # power's own noise and the noise floor, which the closed form leaves out
        tol = 3.3 * np.sqrt(expect_ghost * (1 - expect_ghost) / n) + 3e-3
        assert ghost[found].mean() == pytest.approx(expect_ghost, abs=tol)


def test_scaling_the_data_changes_no_fold_decision():
    rng = np.random.default_rng(8)
    y, code = _mono_frames(15.0 + R_U, 300, rng, swerling=True)
    a = _mono_decisions(y, code, max_echo_range_m=150.0)
    b = _mono_decisions(1e3 * y, code, max_echo_range_m=150.0)
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_array_equal(a[1], b[1])


def test_no_farther_fold_no_ghost():
    # Echoes only out to max_range: no hypothesis beyond the window, nothing is dropped.
    rng = np.random.default_rng(9)
    y, code = _mono_frames(15.0 + R_U, 50, rng, swerling=False)
    found, ghost = _mono_decisions(y, code, max_echo_range_m=R_U)
    assert found.all() and not ghost.any()


@pytest.mark.parametrize("range_m, ghost_expected", [(15.0, False), (15.0 + R_U, True)])
def test_joint_fit_drops_a_fold_its_geometry_cannot_place(range_m, ghost_expected):
    # The cooperator 1 m beside the radar: its bi-static path folds with the mono-static one
    # (a 100 m period of path for 50 m of range), so the delays cannot tell 15 m from 65 m;
    # the powers can (constant RCS: no fade to blur them).
    rng = np.random.default_rng(10)
    f = 60
    coop = np.array([[0.0, 1.0]])
    t = np.array([range_m * np.cos(0.2), range_m * np.sin(0.2)])
    r2 = np.hypot(*(t - coop[0]))
    d_mono = np.full((f, 1), 2 * range_m / C0)
    d_bi = np.full((f, 1), (range_m + r2 - 1.0) / C0)
    phase = np.exp(1j * rng.uniform(0, 2 * np.pi, (2, f, 1)))
    a_mono = np.sqrt(PRIOR.mono_mean(range_m)) * phase[0]
    a_bi = np.sqrt(PRIOR.bi_mean(range_m, r2)) * phase[1]
    codes = [random_code(rng, L, size=(f,)) for _ in range(2)]
    ys = [observe(d, np.full((f, 1), 0.2), a, c, bandwidth_hz=BW, num_antennas=N, noise_var=1.0, rng=rng)
          for d, a, c in ((d_mono, a_mono, codes[0]), (d_bi, a_bi, codes[1]))]
    est = direct_estimate(ys, codes, bandwidth_hz=BW, radar_xy=np.zeros(2), coop_xy=coop, detection="cfar",
                          search_range_m=150.0)
    ghost = joint_ghosts(est.range_m, est.doa_rad, np.abs(est.amplitude) ** 2 / est.noise_var[..., None],
                         radar_xy=np.zeros((f, 2)), coop_xy=np.broadcast_to(coop, (f, 1, 2)),
                         broadside_rad=np.zeros(f), unambiguous_range_m=R_U, max_echo_range_m=150.0, prior=PRIOR,
                         noise_floor=1.0 / (N * L))
    reported = (est.range_m <= R_U) & ~ghost  # what the run keeps: inside the window and not a ghost
    strongest = reported[:, 0]
    if ghost_expected:
        assert strongest.mean() < 0.05
    else:
        assert strongest.all()
        np.testing.assert_allclose(est.range_m[:, 0], range_m, atol=0.2)


def test_nearest_fold_likelier_checks_shapes_and_handles_impossible_folds():
    p = np.array([[1.0]])
    # a lone hypothesis is always the likelier; an impossible (NaN) alternative never wins
    assert nearest_fold_likelier(p, np.array([[[1.0]]]), noise_floor=0.002).tolist() == [True]
    assert nearest_fold_likelier(p, np.array([[[1.0], [np.nan]]]), noise_floor=0.002).tolist() == [True]
    # a power far below the near fold's mean and at the far fold's: the far fold
    assert nearest_fold_likelier(np.array([[0.01]]), np.array([[[100.0], [0.01]]]), noise_floor=0.002).tolist() == [False]
    with pytest.raises(ValueError, match="mean must have shape"):
        nearest_fold_likelier(p, np.ones((1, 2)), noise_floor=0.002)
    with pytest.raises(ValueError, match="occlusion"):
        nearest_fold_likelier(p, np.ones((1, 1, 1)), noise_floor=0.002, occlusion=1.0)
    with pytest.raises(ValueError, match="snr_mono"):
        EchoPrior(snr_mono=0.0, snr_bi=1.0, reference_range_m=20.0)


@pytest.mark.parametrize("path_std_m", [1.0, 0.0])
def test_joint_fold_back_returns_a_strong_echo_to_the_first_window(path_std_m):
    # Two detections the joint fit put in the second fold, the cooperator 1 m beside the radar
    # (its paths to a fold and to the alias differ by about a whole bi-static window): one
    # with the power of a car at its alias (15 m), one with that of a car at its own range
    # (65 m). Where the pose leaves the paths 1 m uncertain, the first goes back to 15 m and
    # the second stays; with an exact pose the fit's choice stands for both. No detection
    # (NaN) and a first-window one are untouched.
    from harness.localize.ghosts import joint_fold_back

    coop = np.array([[[0.0, 1.0]]])
    r = np.array([[15.0 + R_U, 15.0 + R_U, np.nan, 30.0]])
    th = np.full((1, 4), 0.2)
    leg2 = lambda rr: np.hypot(rr * np.cos(0.2), rr * np.sin(0.2) - 1.0)
    power = np.array([[[PRIOR.mono_mean(15.0), PRIOR.mono_mean(r[0, 1]), 0.0, PRIOR.mono_mean(30.0)],
                       [PRIOR.bi_mean(15.0, leg2(15.0)), PRIOR.bi_mean(r[0, 1], leg2(r[0, 1])), 0.0, 1.0]]])
    kw = dict(radar_xy=np.zeros((1, 2)), coop_xy=coop, broadside_rad=np.zeros(1), unambiguous_range_m=R_U,
              max_echo_range_m=150.0, prior=PRIOR, noise_floor=1.0 / (N * L))
    out = joint_fold_back(r, th, power, path_std_m=path_std_m, **kw)
    first = 15.0 if path_std_m > 0 else 15.0 + R_U
    np.testing.assert_allclose(out[0, [0, 1, 3]], [first, 15.0 + R_U, 30.0])
    assert np.isnan(out[0, 2])


def _pair(u_j=0.0, mono=(100.0, 1.0), bi=(1.0, 100.0), r=(20.0, 22.0)):
    """Two joint detections of one frame: the radar at the origin looking along +x, one
    cooperator 30 m ahead; i carries mono-static power ``mono[0]``, j bi-static ``bi[1]``."""
    th = np.array([[0.0, np.arcsin(u_j)]])
    power = np.array([[list(mono), list(bi)]])  # (F, S + 1, K)
    kw = dict(radar_xy=np.zeros((1, 2)), coop_xy=np.array([[[30.0, 0.0]]]), broadside_rad=np.zeros(1),
              num_antennas=10, path_cell_m=2.0)
    return np.array([list(r)]), th, power, kw


@pytest.mark.parametrize("path_std_m, dropped", [(2.5, True), (1.0, False), (0.0, False)])
def test_joint_duplicates_drops_a_displaced_bistatic_echo_only_where_the_pose_allows_it(path_std_m, dropped):
    """j lies 3 m behind i on i's bearing, beyond the cooperator, with the bi-static power
    that i lacks: bi-static paths 40 + 10 = 50 m and 43 + 13 = 56 m. j is i's copy where
    that 6 m gap is within 3 path sigma (2.5 m: 7.5 m), not where the pose pins the path
    down (1 m: 3 m; exact)."""
    from harness.localize.ghosts import joint_duplicates

    r, th, power, kw = _pair(r=(40.0, 43.0))
    out = joint_duplicates(r, th, power, path_std_m=np.full((1, 2, 1), path_std_m), **kw)
    assert out[0, 1] == dropped
    assert not out[0, 0]  # the radar's detection always stays


@pytest.mark.parametrize("change", ["other_beam", "j_mono_dominated", "i_bi_dominated", "j_weaker_in_bi", "nan"])
def test_joint_duplicates_keeps_what_is_not_a_copy(change):
    from harness.localize.ghosts import joint_duplicates

    args = dict(r=(40.0, 43.0))
    if change == "other_beam":
        args["u_j"] = 0.15  # 1.5 / N away: another bearing
    elif change == "j_mono_dominated":
        args["mono"] = (100.0, 200.0)
    elif change == "i_bi_dominated":
        args["bi"] = (150.0, 100.0)
        args["mono"] = (100.0, 1.0)
    elif change == "j_weaker_in_bi":
        args["bi"] = (90.0, 80.0)
        args["mono"] = (100.0, 1.0)
    elif change == "nan":
        args["r"] = (40.0, np.nan)
    r, th, power, kw = _pair(**args)
    out = joint_duplicates(r, th, power, path_std_m=np.full((1, 2, 1), 5.0), **kw)
    assert not out.any()


@pytest.mark.parametrize("path_cell_m, dropped", [(2.0, False), (1.0, True)])
def test_joint_duplicates_leaves_poses_within_a_range_cell_alone(path_cell_m, dropped):
    """Paths 50 and 51 m, 0.6 m of path sigma: within 3 sigma (1.8 m), but an echo displaced
    by less than a 2 m cell is absorbed by one fit, so a second detection there is another
    vehicle; with a 1 m cell it is the copy."""
    from harness.localize.ghosts import joint_duplicates

    r, th, power, kw = _pair(r=(40.0, 40.5))
    kw["path_cell_m"] = path_cell_m
    out = joint_duplicates(r, th, power, path_std_m=np.full((1, 2, 1), 0.6), **kw)
    assert out[0, 1] == dropped


def test_joint_duplicates_with_two_cooperators_follows_the_one_that_carries_the_copy():
    """S = 2: j carries cooperator 2's power. Cooperator 1 (30 m ahead) pins its path down
    (sigma 0); cooperator 2 (40 m ahead) does not (2.5 m), so j is the copy through 2."""
    from harness.localize.ghosts import joint_duplicates

    r, th = np.array([[45.0, 48.0]]), np.zeros((1, 2))
    power = np.array([[[100.0, 1.0], [1.0, 1.0], [1.0, 100.0]]])  # (F, S + 1, K)
    kw = dict(radar_xy=np.zeros((1, 2)), coop_xy=np.array([[[30.0, 0.0], [40.0, 0.0]]]), broadside_rad=np.zeros(1),
              num_antennas=10, path_cell_m=2.0)
    std = np.zeros((1, 2, 2))
    std[..., 1] = 2.5
    assert joint_duplicates(r, th, power, path_std_m=std, **kw).tolist() == [[False, True]]
    std = std[..., ::-1].copy()  # the uncertain cooperator carries no power of j
    assert not joint_duplicates(r, th, power, path_std_m=std, **kw).any()


def test_joint_coincident_drops_the_weaker_of_two_atoms_on_one_echo_and_nothing_resolvable():
    from harness.localize.ghosts import joint_coincident

    cell, N = 1.0, 10  # c / 2B at 150 MHz, and 2 / N = 0.2 in sin(DOA)
    # frame 0: two atoms 0.1 m and 0.01 in u apart, the second stronger -> the first goes
    # frame 1: 0.3 m apart in range (over a quarter cell) -> both stay
    # frame 2: cars in adjacent lanes at 50 m, the same range: 3.2 m across -> both stay
    # frame 3: equal power on one spot -> the later goes; a NaN slot is nobody's copy
    u_lane = 3.2 / 50.0
    r = np.array([[20.0, 20.1, 35.0], [20.0, 20.3, np.nan], [50.0, 50.0, np.nan], [12.0, 12.0, np.nan]])
    u = np.array([[0.30, 0.31, -0.5], [0.30, 0.30, 0.0], [0.0, u_lane, 0.0], [0.1, 0.1, 0.1]])
    p = np.zeros((4, 2, 3))
    p[:, 0] = [[5.0, 1.0, 2.0], [5.0, 1.0, 0.0], [5.0, 4.0, 0.0], [3.0, 3.0, 0.0]]
    p[:, 1] = [[0.0, 9.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1.0, 1.0, 0.0]]
    drop = joint_coincident(r, np.arcsin(u), p, num_antennas=N, range_cell_m=cell)
    assert drop.tolist() == [[True, False, False], [False, False, False], [False, False, False],
                             [False, True, False]]
    with pytest.raises(ValueError, match="cells"):
        joint_coincident(r, np.arcsin(u), p, num_antennas=N, range_cell_m=cell, cells=1.5)

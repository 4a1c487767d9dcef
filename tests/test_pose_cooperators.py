"""Further cooperators' pose and clock errors: their own draws, their own stream, in the signal."""

import dataclasses

import numpy as np
import pytest
from scipy import stats

from harness.config import LinkBudgetConfig, PairingConfig, RadarConfig, SceneConfig, parse_scenario
from harness.frames import concatenate_frames, make_frames
from harness.radar.signal import observe
from harness.scene.pose import PoseUncertainty, draw_pose_errors, with_pose_errors
from harness.sim.nets import REPO_ROOT
from harness.sim.sumo import Snapshot

RADAR = RadarConfig(target_point="front", max_echo_range_m=50.0)
LINK = LinkBudgetConfig(target_rcs_m2=10.0, rcs_model="constant")
UNC = PoseUncertainty(0.3, np.radians(0.5), 0.7e-9)


def two_coop_frames(cooperators=2, repeat=1):
    """Ego 'a' at the origin; 'b' behind (first cooperator), 'c' and 'd' ahead."""
    ids = ["a", "b", "c", "d"]
    xy = np.array([[0.0, 0.0], [-5.0, 0.0], [20.0, 0.0], [30.0, 5.0]])
    snap = Snapshot.all_pairs(0.0, ids, xy, np.zeros(4), length_m=0.0)
    fb = make_frames(snap, radar=RADAR, link=LINK, pairing=PairingConfig(cooperators=cooperators),
                     rng=np.random.default_rng(0), scene=SceneConfig(occlusion=False))
    fb = fb.select(fb.ego_id == "a")
    return concatenate_frames([fb] * repeat) if repeat > 1 else fb


def test_extra_cooperators_are_reported_with_their_own_spread():
    n = 4000
    fb = two_coop_frames(4, repeat=n)  # four cooperators are asked for; there are three candidates
    assert fb.extra_coop_id[0].tolist() == ["c", "d", ""]
    err = draw_pose_errors(n, UNC, rng=np.random.default_rng(1), num_extra=3, extra_rng=np.random.default_rng(2))
    got = with_pose_errors(fb, err)
    d = got.extra_reported_coop_xy_m[:, :2] - fb.extra_coop_xy_m[:, :2]
    dt = got.extra_clock_offset_s[:, :2]
    # Zero-mean Gaussian errors of known spread: sum(e^2) / s^2 is chi-square with as many
    # degrees of freedom as errors; each must lie in its central 99 % interval.
    for e, s in ((d[:, 0].ravel(), UNC.position_std_m), (d[:, 1].ravel(), UNC.position_std_m),
                 (dt[:, 0], UNC.clock_std_s), (dt[:, 1], UNC.clock_std_s)):
        q = np.sum(e**2) / s**2
        lo, hi = stats.chi2.ppf([0.005, 0.995], e.size)
        assert lo < q < hi, (q, lo, hi)
    # independent of the first cooperator's and of each other (|r| < 0.05: 3.2 sigma at n = 4000)
    assert abs(np.corrcoef(d[:, 0, 0], got.reported_coop_xy_m[:, 0] - fb.coop_xy_m[:, 0])[0, 1]) < 0.05
    assert abs(np.corrcoef(d[:, 0, 0], d[:, 1, 0])[0, 1]) < 0.05
    assert abs(np.corrcoef(dt[:, 0], got.clock_offset_s)[0, 1]) < 0.05
    assert abs(np.corrcoef(dt[:, 0], dt[:, 1])[0, 1]) < 0.05
    # an absent cooperator stays absent: NaN position, no clock offset
    assert np.isnan(got.extra_reported_coop_xy_m[:, 2]).all() and (got.extra_clock_offset_s[:, 2] == 0).all()
    # what the localizer is told, all systems together
    assert got.all_reported_coop_xy_m.shape == (n, 4, 2) and got.all_clock_offset_s.shape == (n, 4)
    np.testing.assert_array_equal(got.all_reported_coop_xy_m[:, 1], got.extra_reported_coop_xy_m[:, 0])
    np.testing.assert_array_equal(got.all_clock_offset_s[:, 0], got.clock_offset_s)
    # select() and concatenate_frames() carry the new fields
    sel = got.select(np.arange(3))
    np.testing.assert_array_equal(sel.extra_clock_offset_s, got.extra_clock_offset_s[:3])
    both = concatenate_frames([sel, sel])
    np.testing.assert_array_equal(both.extra_reported_coop_xy_m[3:], sel.extra_reported_coop_xy_m)


def test_first_cooperator_draws_do_not_depend_on_the_number_of_cooperators():
    one = draw_pose_errors(50, UNC, rng=np.random.default_rng(7))
    two = draw_pose_errors(50, UNC, rng=np.random.default_rng(7), num_extra=2, extra_rng=np.random.default_rng(8))
    for name in ("ego_xy_m", "ego_heading_rad", "coop_xy_m", "clock_s"):
        np.testing.assert_array_equal(getattr(one, name), getattr(two, name))
    assert one.extra_coop_xy_m.shape == (50, 0, 2) and two.extra_clock_s.shape == (50, 2)
    with pytest.raises(TypeError, match="extra_rng"):
        draw_pose_errors(5, UNC, rng=np.random.default_rng(0), num_extra=1)
    with pytest.raises(ValueError, match="extra_coop_xy_m"):
        with_pose_errors(two_coop_frames(), draw_pose_errors(1, UNC, rng=np.random.default_rng(0)))
    # a batch of one cooperator: the first cooperator's errors exactly as before
    fb = two_coop_frames(1)
    got = with_pose_errors(fb, draw_pose_errors(1, UNC, rng=np.random.default_rng(3)))
    ref = draw_pose_errors(1, UNC, rng=np.random.default_rng(3))
    np.testing.assert_array_equal(got.reported_coop_xy_m, fb.coop_xy_m + ref.coop_xy_m)
    assert got.extra_reported_coop_xy_m.shape == (1, 0, 2)


def test_each_extra_cooperator_signal_carries_its_clock_offset():
    from harness.localize.pipeline import LocalizerOptions
    from harness.run import _Profile, start_frames

    sc = parse_scenario({"network": str(REPO_ROOT / "sumo_nets" / "grid.net.xml"),
                         "pairing": {"cooperators": 2}, "localizer": {"cooperative": "two_step"},
                         "radar": {"target_point": "front", "max_echo_range_m": 50.0}})
    options = LocalizerOptions(**dataclasses.asdict(sc.localizer))
    fb = two_coop_frames(2)
    err = draw_pose_errors(1, UNC, rng=np.random.default_rng(4), num_extra=1, extra_rng=np.random.default_rng(5))
    moved = with_pose_errors(fb, err)
    still = dataclasses.replace(moved, extra_clock_offset_s=np.zeros_like(moved.extra_clock_offset_s))

    def data(batch):
        job = start_frames(batch, scenario=sc, options=options, code_rng=np.random.default_rng(9),
                           noise_rng=np.random.default_rng(10), profile=_Profile())
        return job.observations, job.codes

    y1, codes = data(moved)
    y0, _ = data(still)
    np.testing.assert_array_equal(y1[:, :2], y0[:, :2])  # the ego's and the first cooperator's data
    # the second cooperator's: the echoes moved by its own offset (noise and codes are the same draws)
    dt = err.extra_clock_s[0, 0]
    assert abs(dt) > 0
    vis = fb.extra_amp[0, 0] != 0
    tau, th, amp = fb.extra_delay_s[0, 0][vis], fb.doa_rad[0][vis], fb.extra_amp[0, 0][vis]
    r = sc.radar
    kw = dict(bandwidth_hz=r.bandwidth_hz, num_antennas=r.num_antennas, noise_var=0.0, rng=np.random.default_rng(0))
    want = observe((tau + dt)[None], th[None], amp[None], codes[:1, 2], **kw) - observe(
        tau[None], th[None], amp[None], codes[:1, 2], **kw)
    # float64 sums of a few 10-amplitude echoes: agreement to 1e-9 of their size
    np.testing.assert_allclose(y1[:, 2] - y0[:, 2], want, atol=1e-9 * np.abs(amp).max())

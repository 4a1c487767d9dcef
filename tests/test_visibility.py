"""Occlusion by vehicle footprints on hand-built geometries."""

import numpy as np
import pytest

from harness.config import LinkBudgetConfig, PairingConfig, RadarConfig, SceneConfig
from harness.frames import make_frames
from harness.scene.visibility import frame_occluders, leg_blocked, segments_cross_boxes
from harness.sim.sumo import Snapshot


def test_segment_box_cases():
    # Unit box at the origin (2 m long along x, 1 m wide), heading 0.
    box = dict(center_xy=[0.0, 0.0], heading_rad=0.0, half_length_m=1.0, half_width_m=0.5)
    cross = lambda a, b, **kw: bool(segments_cross_boxes(a, b, **{**box, **kw}))  # noqa: E731
    assert cross([-5.0, 0.0], [5.0, 0.0])            # straight through
    assert not cross([-5.0, 0.6], [5.0, 0.6])        # passes beside it
    assert not cross([-5.0, 0.0], [-1.1, 0.0])       # stops short
    assert cross([0.0, -3.0], [0.0, 3.0])            # across
    assert cross([-5.0, 0.0], [5.0, 0.0], heading_rad=np.pi / 2)  # rotated: 1 m wide along x now
    # Rotated by 90 deg the box spans |y| <= 1: a segment at y = 0.8 crosses, at 1.2 it does not.
    assert cross([-5.0, 0.8], [5.0, 0.8], heading_rad=np.pi / 2)
    assert not cross([-5.0, 1.2], [5.0, 1.2], heading_rad=np.pi / 2)
    # A diagonal that clips the corner region only outside the box.
    assert not cross([1.2, -2.0], [3.0, 2.0])
    # Vectorized over broadcast shapes.
    got = segments_cross_boxes(np.zeros((3, 2)) + [-5, 0], [[5, 0], [5, 2], [5, -0.4]],
                               center_xy=[0, 0], heading_rad=0.0, half_length_m=1.0, half_width_m=0.5)
    assert got.tolist() == [True, False, True]


def snapshot(xy, heading, length=4.5, width=1.8):
    ids = [f"v{i}" for i in range(len(xy))]
    return Snapshot.all_pairs(0.0, ids, np.asarray(xy, float), np.asarray(heading, float),
                              length_m=length, width_m=width)


RADAR = RadarConfig(target_point="center")


def frames(snap, scene=SceneConfig(), pairing=PairingConfig(comm_range_m=1.0)):
    fb = make_frames(snap, radar=RADAR, link=LinkBudgetConfig(rcs_model="constant"), pairing=pairing,
                     rng=np.random.default_rng(0), scene=scene)
    return fb.select(fb.ego_id == "v0")


def test_car_straight_behind_another_is_occluded():
    # Ego v0 at the origin heading +x; v1 10 m ahead in the lane, v2 25 m ahead behind it.
    snap = snapshot([[0.0, 0.0], [10.0, 0.0], [25.0, 0.0]], [0.0, 0.0, 0.0])
    fb = frames(snap)
    ids = fb.target_id[0, : fb.num_targets[0]].tolist()
    occ = dict(zip(ids, fb.occluded_mono[0, : fb.num_targets[0]].tolist()))
    assert occ == {"v1": False, "v2": True}
    assert fb.visible_mono[0].sum() == 1
    # Occlusion off: both are seen.
    off = frames(snap, scene=SceneConfig(occlusion=False))
    assert off.visible_mono[0].sum() == 2 and not off.occluded_mono.any()


def test_car_beside_a_gap_is_not_occluded():
    # Two parked cars at x = 10 with a 3 m gap between them (y = +-2.4, widths 1.8: gap
    # |y| < 1.5); a target at x = 25 straight ahead is seen through the gap, one at y = 6
    # behind the left car is hidden.
    xy = [[0.0, 0.0], [12.25, 2.4], [12.25, -2.4], [27.25, 0.0], [27.25, 7.2]]
    snap = snapshot(xy, [0.0] * 5)
    fb = frames(snap)
    k = fb.num_targets[0]
    occ = dict(zip(fb.target_id[0, :k].tolist(), fb.occluded_mono[0, :k].tolist()))
    assert occ == {"v1": False, "v2": False, "v3": False, "v4": True}


def test_bistatic_view_needs_both_legs():
    # Cooperator v1 at (-3, 8) (the nearest neighbour); a 10 m truck v3 lies along the
    # cooperator leg to target v2 (centre (20, 5)), its centre on that leg and 4 m off the
    # ego leg: mono sees v2, bi does not.
    h = np.arctan2(-3.0, 23.0)
    truck_center = np.array([8.5, 6.5])
    xy = [[0.0, 0.0], [-3.0, 8.0], [22.25, 5.0], truck_center + 5.0 * np.array([np.cos(h), np.sin(h)])]
    snap = snapshot(xy, [0.0, 0.0, 0.0, h], length=np.array([4.5, 4.5, 4.5, 10.0]),
                    width=np.array([1.8, 1.8, 1.8, 2.5]))
    fb = frames(snap, pairing=PairingConfig(comm_range_m=30.0))
    assert fb.coop_id[0] == "v1"
    k = fb.num_targets[0]
    ids = fb.target_id[0, :k].tolist()
    i = ids.index("v2")
    assert (fb.visible_mono[0, i], fb.visible_bi[0, i]) == (True, False)
    assert fb.occluded_bi[0, i] and not fb.occluded_mono[0, i]
    off = frames(snap, scene=SceneConfig(occlusion=False), pairing=PairingConfig(comm_range_m=30.0))
    assert off.visible_bi[0, off.target_id[0].tolist().index("v2")]


def test_leg_blocked_excludes_its_own_vehicles_and_matches_a_loop():
    rng = np.random.default_rng(3)
    v = 40
    center = rng.uniform(-30, 30, (v, 2))
    heading = rng.uniform(-np.pi, np.pi, v)
    length, width = rng.uniform(3, 12, v), rng.uniform(1.5, 2.6, v)
    ptr, index = frame_occluders(np.array([0, v - 1, 2 * (v - 1)]),
                                 np.r_[np.arange(1, v), np.arange(v - 1)], np.array([0, v - 1]))
    assert ptr.tolist() == [0, v, 2 * v] and index[v - 1] == 0 and index[-1] == v - 1
    sensor = np.repeat(center[[0, v - 1]], 10, axis=0)
    tgt_v = rng.integers(1, v - 1, 20)
    group = np.repeat([0, 1], 10)
    excl = np.stack([np.where(group == 0, 0, v - 1), tgt_v], 1)
    got = leg_blocked(sensor, center[tgt_v], group, center_xy=center, heading_rad=heading, length_m=length,
                      width_m=width, group_ptr=ptr, group_index=index, exclude=excl)
    want = [any(segments_cross_boxes(sensor[i], center[tgt_v[i]], center[j], heading[j], length[j] / 2,
                                     width[j] / 2) for j in index[ptr[group[i]]:ptr[group[i] + 1]] if j not in excl[i])
            for i in range(20)]
    assert got.tolist() == want
    assert 0 < sum(want) < 20  # the random scene has both kinds of legs
    with pytest.raises(ValueError, match="sensor_xy"):
        leg_blocked(sensor[:3], center[:2], group[:2], center_xy=center, heading_rad=heading, length_m=length,
                    width_m=width, group_ptr=ptr, group_index=index, exclude=excl[:2])


def test_leg_blocked_prefilter_changes_nothing_far_vehicles_and_grazes():
    # leg_blocked skips the slab test for footprints too far from a leg to touch it; against
    # the slab test on every pair the answers must be identical: vehicles spread over
    # +-150 m (most far from the 5-50 m legs) and legs that only graze a footprint's edge or
    # corner (a graze counts as blocked).
    rng = np.random.default_rng(8)
    v = 300
    center = rng.uniform(-150, 150, (v, 2))
    heading = rng.uniform(-np.pi, np.pi, v)
    length, width = rng.uniform(3, 12, v), rng.uniform(1.5, 2.6, v)
    # three groups (frames) of 100 vehicles each, the last one without legs
    ptr, index = np.array([0, 100, 200, 300]), rng.permutation(v)
    sensor = rng.uniform(-40, 40, (400, 2))
    ang = rng.uniform(-np.pi, np.pi, 400)
    target = sensor + rng.uniform(5, 50, 400)[:, None] * np.stack([np.cos(ang), np.sin(ang)], 1)
    # grazes: along vehicle 0's long edge, and ending on its corner
    c, h, hl, hw = center[0], heading[0], length[0] / 2, width[0] / 2
    ax, ay = np.array([np.cos(h), np.sin(h)]), np.array([-np.sin(h), np.cos(h)])
    sensor[:2] = [c + hw * ay - 3 * hl * ax, c + 5 * ay + 5 * ax]
    target[:2] = [c + hw * ay + 3 * hl * ax, c + hl * ax + hw * ay]
    group = rng.integers(0, 2, 400)
    group[:2] = np.flatnonzero(index == 0)[0] // 100  # the grazes' group holds vehicle 0 (group 0 here)
    excl = np.full((400, 1), -1)
    got = leg_blocked(sensor, target, group, center_xy=center, heading_rad=heading, length_m=length,
                      width_m=width, group_ptr=ptr, group_index=index, exclude=excl)
    cross = segments_cross_boxes(sensor[:, None], target[:, None], center[None], heading[None], length[None] / 2,
                                 width[None] / 2)  # (legs, vehicles), every pair
    member = np.zeros((3, v), dtype=bool)
    member[np.repeat(np.arange(3), 100), index] = True
    want = (cross & member[group]).any(1)
    assert got.tolist() == want.tolist()
    assert want[:2].all() and 0 < want.sum() < 400

"""Geometry: world <-> radar frame, target -> (delay, DOA) -> location round trips."""

import numpy as np
import pytest

from harness.localize.geometry import (
    bistatic_location, delay_bi_s, delay_mono_s, doa_rad, mono_location, radar_to_world, world_to_radar,
)
from harness.radar.waveform import SPEED_OF_LIGHT_M_S as C


def test_world_to_radar_hand_built():
    # Ego at (10, 5) heading north (+y): a point 3 m ahead and 2 m to its left (west).
    p = world_to_radar(np.array([[[8.0, 8.0]]]), np.array([[10.0, 5.0]]), np.array([np.pi / 2]))
    np.testing.assert_allclose(p, [[[3.0, 2.0]]], atol=1e-12)
    np.testing.assert_allclose(doa_rad(np.array([[[8.0, 8.0]]]), np.array([[10.0, 5.0]]), np.array([np.pi / 2])),
                               [[np.arctan2(2, 3)]])


def test_world_radar_inverse(rng):
    pts = rng.uniform(-100, 100, (7, 5, 2))
    radar = rng.uniform(-50, 50, (7, 2))
    b = rng.uniform(-np.pi, np.pi, 7)
    np.testing.assert_allclose(radar_to_world(world_to_radar(pts, radar, b), radar, b), pts, atol=1e-9)


def test_paper_delays():
    t = np.array([[[15.81, 11.87]]])
    r = np.zeros((1, 2))
    c = np.array([[30.0, 0.0]])
    d1 = np.hypot(15.81, 11.87)
    d2 = np.hypot(15.81 - 30, 11.87)
    np.testing.assert_allclose(delay_mono_s(t, r), 2 * d1 / C)
    np.testing.assert_allclose(delay_bi_s(t, r, c), (d1 + d2 - 30) / C)


@pytest.mark.parametrize("case", ["paper", "off-axis coop", "rotated broadside", "general"])
def test_round_trip(case, rng):
    F, K = 50, 6
    radar = rng.uniform(-200, 200, (F, 2)) if case == "general" else np.zeros((F, 2))
    broad = rng.uniform(-np.pi, np.pi, F) if case in ("rotated broadside", "general") else np.zeros(F)
    if case == "paper":
        coop = np.tile([30.0, 0.0], (F, 1))
    else:
        ang = rng.uniform(-np.pi, np.pi, F)
        dist = rng.uniform(2, 60, F)
        coop = radar + dist[:, None] * np.stack([np.cos(ang), np.sin(ang)], -1)
    # targets in front of the array (|theta| < 80 deg), 2-50 m away
    th = rng.uniform(-1.4, 1.4, (F, K))
    rr = rng.uniform(2, 50, (F, K))
    local = np.stack([rr * np.cos(th), rr * np.sin(th)], -1)
    targets = radar_to_world(local, radar, broad)
    theta = doa_rad(targets, radar, broad)
    np.testing.assert_allclose(theta, th, atol=1e-12)
    np.testing.assert_allclose(mono_location(delay_mono_s(targets, radar), theta, radar, broad), targets, atol=1e-9)
    np.testing.assert_allclose(
        bistatic_location(delay_bi_s(targets, radar, coop), theta, radar, coop, broad), targets, atol=1e-7
    )


def test_bistatic_matches_paper_eq27():
    # Eq. (27) for the transmitter on the +x axis, radar at the origin.
    tau = np.array([[80e-9, 150e-9]])
    th = np.array([[0.3, -0.9]])
    uc = 30.0
    rho = (C * tau + uc) / 2
    eps = uc / (C * tau + uc)
    d = rho * (1 - eps**2) / (1 - eps * np.cos(th))
    ref = np.stack([d * np.cos(th), d * np.sin(th)], -1)
    got = bistatic_location(tau, th, np.zeros((1, 2)), np.array([[uc, 0.0]]), np.zeros(1))
    np.testing.assert_allclose(got, ref, rtol=1e-12)


def test_bad_shapes():
    with pytest.raises(ValueError, match=r"radar_xy.*\(3,\)"):
        delay_mono_s(np.zeros((1, 2, 2)), np.zeros(3))

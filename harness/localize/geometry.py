"""Target geometry: locations <-> (delay, DOA) for the mono- and bi-static systems.

Frames (CONVENTIONS.md): world x east / y north in metres. The radar frame of the ego has
its origin at the receive array, x along the broadside direction ``broadside_rad`` (measured
counter-clockwise from world +x) and y to the left. The DOA is ``theta = atan2(y, x)`` in that
frame; a ULA cannot tell theta from pi - theta, so only |theta| <= pi/2 is meaningful.

Every function broadcasts: targets ``(..., K, 2)`` against radar / cooperator positions
``(..., 2)`` and broadside angles ``(...)``, where ``...`` is typically a frame axis F.
"""

from __future__ import annotations

import numpy as np

from harness.radar.waveform import SPEED_OF_LIGHT_M_S

__all__ = [
    "rotation",
    "world_to_radar",
    "radar_to_world",
    "delay_mono_s",
    "delay_bi_s",
    "doa_rad",
    "mono_location",
    "bistatic_location",
]


def _points(x: np.ndarray, name: str) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    if x.ndim < 1 or x.shape[-1] != 2:
        raise ValueError(f"{name} must have a last axis of length 2 (x, y), got shape {x.shape}")
    return x


def rotation(angle_rad: np.ndarray) -> np.ndarray:
    """Counter-clockwise rotation matrices, shape ``angle.shape + (2, 2)``."""
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)


def world_to_radar(points_xy, radar_xy, broadside_rad=0.0) -> np.ndarray:
    """World points into the radar frame of each frame's ego.

    Parameters
    ----------
    points_xy : array_like, shape (..., K, 2)
        Points in the world frame, metres.
    radar_xy : array_like, shape (..., 2)
        Receive-array position, metres.
    broadside_rad : array_like, shape (...)
        Broadside direction, radians counter-clockwise from world +x.

    Returns
    -------
    ndarray, shape (..., K, 2)
        Points in the radar frame (x along broadside, y to the left), metres.
    """
    p = _points(points_xy, "points_xy")
    r = _points(radar_xy, "radar_xy")
    b = np.asarray(broadside_rad, dtype=float)
    d = p - r[..., None, :]
    c, s = np.cos(b)[..., None], np.sin(b)[..., None]
    return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], -1)


def radar_to_world(points_radar, radar_xy, broadside_rad=0.0) -> np.ndarray:
    """Inverse of :func:`world_to_radar`; same shapes."""
    p = _points(points_radar, "points_radar")
    r = _points(radar_xy, "radar_xy")
    b = np.asarray(broadside_rad, dtype=float)
    c, s = np.cos(b)[..., None], np.sin(b)[..., None]
    x = c * p[..., 0] - s * p[..., 1]
    y = s * p[..., 0] + c * p[..., 1]
    return np.stack([x, y], -1) + r[..., None, :]


def delay_mono_s(targets_xy, radar_xy) -> np.ndarray:
    """Round-trip mono-static delay ``2 |u_k - u_r| / c`` (eq. 1), shape (..., K), seconds."""
    t = _points(targets_xy, "targets_xy")
    r = _points(radar_xy, "radar_xy")
    return 2.0 * np.linalg.norm(t - r[..., None, :], axis=-1) / SPEED_OF_LIGHT_M_S


def delay_bi_s(targets_xy, radar_xy, coop_xy) -> np.ndarray:
    """Bi-static delay relative to the direct path (eq. 2), shape (..., K), seconds."""
    t = _points(targets_xy, "targets_xy")
    r = _points(radar_xy, "radar_xy")
    c = _points(coop_xy, "coop_xy")
    d1 = np.linalg.norm(t - r[..., None, :], axis=-1)
    d2 = np.linalg.norm(t - c[..., None, :], axis=-1)
    base = np.linalg.norm(c - r, axis=-1)[..., None]
    return (d1 + d2 - base) / SPEED_OF_LIGHT_M_S


def doa_rad(targets_xy, radar_xy, broadside_rad=0.0) -> np.ndarray:
    """Direction of arrival ``atan2(y, x)`` in the radar frame (eq. 3), shape (..., K), radians."""
    q = world_to_radar(targets_xy, radar_xy, broadside_rad)
    return np.arctan2(q[..., 1], q[..., 0])


def mono_location(delay_s, doa, radar_xy, broadside_rad=0.0) -> np.ndarray:
    """Mono-static location from (delay, DOA), eq. (23) in any frame.

    Parameters
    ----------
    delay_s, doa : array_like, shape (..., K)
        Round-trip delay in seconds and DOA in radians (radar frame).
    radar_xy : array_like, shape (..., 2)
    broadside_rad : array_like, shape (...)

    Returns
    -------
    ndarray, shape (..., K, 2)
        World locations, metres.
    """
    rng_m = 0.5 * SPEED_OF_LIGHT_M_S * np.asarray(delay_s, dtype=float)
    doa = np.asarray(doa, dtype=float)
    local = np.stack([rng_m * np.cos(doa), rng_m * np.sin(doa)], -1)
    return radar_to_world(local, radar_xy, broadside_rad)


def bistatic_location(delay_s, doa, radar_xy, coop_xy, broadside_rad=0.0) -> np.ndarray:
    """Bi-static location: the ellipse with foci at radar and transmitter, along the DOA.

    Eq. (27) generalised to any baseline (CONVENTIONS.md): with the path sum
    ``D = c tau + B``, baseline length ``B = |u_c - u_r|`` and ``gamma`` the angle between
    the look direction and the baseline direction, the receiver-target distance is
    ``d1 = (D^2 - B^2) / (2 (D - B cos gamma))``, which equals the paper's
    ``rho (1 - eps^2) / (1 - eps cos theta)`` for a transmitter on the +x axis.

    Parameters
    ----------
    delay_s, doa : array_like, shape (..., K)
        Bi-static delay (relative to the direct path) in seconds and DOA in radians.
    radar_xy, coop_xy : array_like, shape (..., 2)
    broadside_rad : array_like, shape (...)

    Returns
    -------
    ndarray, shape (..., K, 2)
        World locations, metres. A negative delay (impossible geometry) is clipped to 0.
    """
    r = _points(radar_xy, "radar_xy")
    c = _points(coop_xy, "coop_xy")
    doa = np.asarray(doa, dtype=float)
    b = np.asarray(broadside_rad, dtype=float)
    base_vec = c - r
    base = np.linalg.norm(base_vec, axis=-1)[..., None]
    phi_base = np.arctan2(base_vec[..., 1], base_vec[..., 0])[..., None]
    look = b[..., None] + doa
    path = SPEED_OF_LIGHT_M_S * np.clip(np.asarray(delay_s, dtype=float), 0.0, None) + base
    denom = path - base * np.cos(look - phi_base)
    # denom >= path - base = c tau >= 0; it is 0 only for tau = 0 looking along the baseline.
    with np.errstate(divide="ignore", invalid="ignore"):
        d1 = np.where(denom > 0, (path**2 - base**2) / (2.0 * denom), 0.0)
    xy = np.stack([d1 * np.cos(look), d1 * np.sin(look)], -1)
    return xy + r[..., None, :]

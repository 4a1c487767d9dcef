"""Line of sight between a sensor and a target past the other vehicles' footprints.

A *leg* is the straight segment from a sensor (the ego's receive array or a cooperator's
transmitter) to a target's reference point. It is *blocked* when it crosses the footprint of
any other vehicle of the frame: the rectangle of the vehicle's SUMO length and width,
from its front bumper (SUMO position) back along its heading. The vehicles the leg joins
(the sensor's own and the target's) are never occluders; the radar sits on the ego's
front bumper and only looks ahead, and a transmitter's own body shadowing the back of an
isotropic antenna is not modelled. Heights are not modelled: a car hides a car, and a car
hides a bus, as Artery's line-of-sight check does (outlines in the ground plane). Buildings
are not modelled (the shipped grid and the SUMO demo networks ship no polygon files).

A target is in the mono-static view only if its ego leg is clear, in a bi-static view only if
both its legs (ego and that system's cooperator) are clear; :func:`leg_blocked` checks
one leg per (frame, target) for any sensor, so every bi-static system (one per cooperator)
gates its own cooperator leg with the same call.

Everything is vectorized over (leg, occluder) pairs, in chunks of :data:`PAIR_CHUNK` pairs so
memory stays bounded; there is no Python loop per leg.
"""

from __future__ import annotations

import numpy as np

__all__ = ["segments_cross_boxes", "leg_blocked", "frame_occluders", "PAIR_CHUNK"]

#: (leg, occluder) pairs tested at a time (about 20 float arrays of this length live at once).
PAIR_CHUNK = 1 << 19


def segments_cross_boxes(start_xy, end_xy, center_xy, heading_rad, half_length_m, half_width_m) -> np.ndarray:
    """Whether each segment crosses its oriented rectangle (slab test), element-wise.

    Parameters
    ----------
    start_xy, end_xy : (..., 2) array_like
        Segment ends, metres.
    center_xy : (..., 2) array_like
        Rectangle centres, metres.
    heading_rad : (...) array_like
        Direction of each rectangle's long axis, radians counter-clockwise from +x.
    half_length_m, half_width_m : (...) array_like
        Half extents along and across the heading, metres.

    Returns
    -------
    (...) bool ndarray
        True where the segment has a point strictly inside the rectangle or on its
        boundary (a graze counts as blocked); a segment of zero length is tested as a point.
    """
    p0 = np.asarray(start_xy, dtype=float)
    p1 = np.asarray(end_xy, dtype=float)
    c = np.asarray(center_xy, dtype=float)
    for name, v in (("start_xy", p0), ("end_xy", p1), ("center_xy", c)):
        if v.ndim < 1 or v.shape[-1] != 2:
            raise ValueError(f"{name} must have a last axis of length 2, got {v.shape}")
    cos, sin = np.cos(heading_rad), np.sin(heading_rad)
    d0 = p0 - c
    d = p1 - p0
    # Segment in the rectangle's frame: a(t) = a0 + t da along the heading, b(t) across it.
    a0 = d0[..., 0] * cos + d0[..., 1] * sin
    b0 = -d0[..., 0] * sin + d0[..., 1] * cos
    da = d[..., 0] * cos + d[..., 1] * sin
    db = -d[..., 0] * sin + d[..., 1] * cos
    lo = np.zeros(np.broadcast(a0, b0, half_length_m).shape)
    hi = np.ones_like(lo)
    with np.errstate(divide="ignore", invalid="ignore"):
        for x0, dx, h in ((a0, da, np.asarray(half_length_m, float)), (b0, db, np.asarray(half_width_m, float))):
            # Liang-Barsky: the slab |x0 + t dx| <= h is t in [t1, t2] (all t or none if dx = 0).
            moving = dx != 0
            t1 = np.where(moving, (-h - x0) / dx, -np.inf)
            t2 = np.where(moving, (h - x0) / dx, np.inf)
            enter = np.minimum(t1, t2)
            leave = np.maximum(t1, t2)
            inside = np.abs(x0) <= h
            enter = np.where(moving, enter, np.where(inside, -np.inf, np.inf))
            leave = np.where(moving, leave, np.where(inside, np.inf, -np.inf))
            lo = np.maximum(lo, enter)
            hi = np.minimum(hi, leave)
    return lo <= hi


def leg_blocked(sensor_xy, target_xy, leg_group, *, center_xy, heading_rad, length_m, width_m,
                group_ptr, group_index, exclude) -> np.ndarray:
    """Whether each leg sensor -> target crosses the footprint of an occluder of its group.

    Parameters
    ----------
    sensor_xy, target_xy : (P, 2) array_like
        Leg ends (transmitter or receive array; target reference point), world frame, metres.
    leg_group : (P,) int array_like
        Group (frame) of each leg: its occluders are that group's vehicles.
    center_xy : (V, 2) array_like
        Footprint centres of all vehicles (front bumper minus heading x length / 2), metres.
    heading_rad, length_m, width_m : (V,) array_like
        Vehicle heading (radians, counter-clockwise from +x), length and width, metres.
    group_ptr : (G + 1,) int array_like
        CSR row pointer: group ``g``'s vehicles are ``group_index[group_ptr[g]:group_ptr[g+1]]``.
    group_index : (M,) int array_like
        Vehicle indices into the (V,) arrays.
    exclude : (P, E) int array_like
        Per leg, vehicle indices that cannot block it (its sensor's and its target's
        vehicles); -1 pads.

    Returns
    -------
    (P,) bool ndarray
        True where some vehicle of the leg's group, not excluded, crosses the leg.
    """
    sensor_xy = np.asarray(sensor_xy, dtype=float)
    target_xy = np.asarray(target_xy, dtype=float)
    leg_group = np.asarray(leg_group, dtype=np.intp)
    p = leg_group.shape[0]
    if sensor_xy.shape != (p, 2) or target_xy.shape != (p, 2) or leg_group.ndim != 1:
        raise ValueError(f"sensor_xy and target_xy must be (P, 2) with P = len(leg_group) = {p}, "
                         f"got {sensor_xy.shape}, {target_xy.shape}")
    exclude = np.asarray(exclude, dtype=np.intp)
    exclude = exclude.reshape(p, exclude.shape[-1] if exclude.ndim == 2 else -1)
    center_xy = np.asarray(center_xy, dtype=float)
    heading_rad = np.asarray(heading_rad, dtype=float)
    half_l = 0.5 * np.asarray(length_m, dtype=float)
    half_w = 0.5 * np.asarray(width_m, dtype=float)
    group_ptr = np.asarray(group_ptr, dtype=np.intp)
    group_index = np.asarray(group_index, dtype=np.intp)
    blocked = np.zeros(p, dtype=bool)
    # A footprint can only touch a leg if its centre is within the leg's half length plus the
    # footprint's half diagonal of the leg's midpoint: a cheap test that drops most pairs (the
    # frame's vehicles reach far beyond the legs) before the slab test; the result is the same.
    mid = 0.5 * (sensor_xy + target_xy)
    half_leg = 0.5 * np.hypot(*(target_xy - sensor_xy).T)
    half_diag = np.hypot(half_l, half_w)
    counts = (group_ptr[1:] - group_ptr[:-1])[leg_group] if p else np.zeros(0, np.intp)
    # Legs in chunks whose (leg, occluder) pairs stay under PAIR_CHUNK.
    ends = np.cumsum(counts)
    start = 0
    while start < p:
        base = ends[start - 1] if start else 0
        stop = max(int(np.searchsorted(ends, base + PAIR_CHUNK, side="right")), start + 1)
        legs = np.arange(start, stop)
        n = counts[legs]
        leg = np.repeat(legs, n)
        first = group_ptr[leg_group[legs]]
        offs = np.arange(leg.size) - np.repeat(np.cumsum(n) - n, n)
        veh = group_index[np.repeat(first, n) + offs]
        gap = center_xy[veh] - mid[leg]
        reach = (half_leg[leg] + half_diag[veh]) * (1 + 1e-9) + 1e-9  # a margin for rounding: grazes count
        near = gap[:, 0] ** 2 + gap[:, 1] ** 2 <= reach**2
        leg, veh = leg[near], veh[near]
        keep = ~np.any(veh[:, None] == exclude[leg], axis=1)
        leg, veh = leg[keep], veh[keep]
        hit = segments_cross_boxes(sensor_xy[leg], target_xy[leg], center_xy[veh], heading_rad[veh],
                                   half_l[veh], half_w[veh])
        blocked[np.unique(leg[hit])] = True
        start = stop
    return blocked


def frame_occluders(nbr_ptr, nbr_index, ego_index) -> tuple[np.ndarray, np.ndarray]:
    """Each frame's possible occluders: its ego's neighbours and the ego itself, as CSR.

    Parameters
    ----------
    nbr_ptr : (F + 1,) int array_like
        Row pointer of the frames' neighbour lists (:class:`harness.sim.sumo.Snapshot`).
    nbr_index : (M,) int array_like
        Neighbour vehicle indices.
    ego_index : (F,) int array_like
        Each frame's ego vehicle index.

    Returns
    -------
    group_ptr : (F + 1,) int ndarray
    group_index : (M + F,) int ndarray
        Frame ``f``'s neighbours followed by its ego.
    """
    nbr_ptr = np.asarray(nbr_ptr, dtype=np.intp)
    ego_index = np.asarray(ego_index, dtype=np.intp)
    counts = nbr_ptr[1:] - nbr_ptr[:-1]
    if counts.shape != ego_index.shape:
        raise ValueError(f"nbr_ptr (F + 1,) and ego_index (F,) disagree: {nbr_ptr.shape}, {ego_index.shape}")
    ptr = np.concatenate([[0], np.cumsum(counts + 1)]).astype(np.intp)
    index = np.empty(int(ptr[-1]), dtype=np.intp)
    last = ptr[1:] - 1
    is_nbr = np.ones(index.size, dtype=bool)
    is_nbr[last] = False
    index[is_nbr] = np.asarray(nbr_index, dtype=np.intp)[nbr_ptr[0]:nbr_ptr[-1]]
    index[last] = ego_index
    return ptr, index

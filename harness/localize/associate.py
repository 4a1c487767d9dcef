"""Association of mono-static to bi-static location estimates (paper Section III-C).

Every method takes the two estimate sets of F frames, mono ``(F, Kr, 2)`` sorted strongest
first and bi ``(F, Kc, 2)``, and returns ``match`` of shape ``(F, Kr)``: the bi-static index
paired with each mono-static estimate, or -1 where none is left (``Kr > Kc``). The cost is
the total squared distance between paired estimates (eq. 28 squared, same minimiser).

- ``exhaustive``: all ``Kc! / (Kc - Kr)!`` assignments (eq. 28), vectorized over frames.
- ``greedy``: mono estimates strongest first, each takes its nearest unused bi estimate.
- ``gnn``: global nearest neighbour, the optimal assignment on the pairs' chi-square
  distance under their error covariances, capped at the gate (the caller's ``cost``).
- ``hungarian``: the optimal assignment by :func:`scipy.optimize.linear_sum_assignment`,
  equal to ``exhaustive`` in cost, polynomial in K; for a few targets (at most
  :data:`SMALL_ASSIGNMENTS` assignments) it enumerates them, which is faster.
"""

from __future__ import annotations

import itertools
from typing import Callable

import numpy as np
from scipy.optimize import linear_sum_assignment

__all__ = ["ASSOCIATIONS", "associate", "pair_cost"]

#: Largest number of assignments ``exhaustive`` enumerates before refusing.
MAX_EXHAUSTIVE_ASSIGNMENTS = 1_000_000
#: ``hungarian`` enumerates up to this many assignments instead of solving frame by frame.
SMALL_ASSIGNMENTS = 120


def pair_cost(loc_mono, loc_bi) -> np.ndarray:
    """Squared distances between every mono and bi estimate, shape (F, Kr, Kc), m^2."""
    return np.sum((loc_mono[:, :, None, :] - loc_bi[:, None, :, :]) ** 2, axis=-1)


def _num_assignments(kr: int, kc: int) -> float:
    """Number of ways to pair min(kr, kc) estimates: max! / (max - min)!."""
    lo, hi = sorted((kr, kc))
    return float(np.prod(np.arange(hi - lo + 1, hi + 1), dtype=float))


def _exhaustive(cost: np.ndarray) -> np.ndarray:
    F, kr, kc = cost.shape
    if kr > kc:
        # Assign each bi estimate a mono one, then invert.
        inv = _exhaustive(np.swapaxes(cost, 1, 2))
        match = np.full((F, kr), -1)
        rows = np.repeat(np.arange(F), kc)
        match[rows, inv.reshape(-1)] = np.tile(np.arange(kc), F)
        return match
    n = _num_assignments(kr, kc)
    if n > MAX_EXHAUSTIVE_ASSIGNMENTS:
        raise ValueError(f"exhaustive association of {kr} x {kc} estimates needs {n:.3g} assignments; use 'hungarian'")
    perms = np.array(list(itertools.permutations(range(kc), kr)), dtype=int).reshape(-1, kr)
    total = cost[:, np.arange(kr)[None, :], perms].sum(-1)  # (F, M)
    return perms[np.argmin(total, axis=1)]


def _greedy(cost: np.ndarray) -> np.ndarray:
    F, kr, kc = cost.shape
    cost = cost.astype(float, copy=True)
    match = np.full((F, kr), -1)
    frames = np.arange(F)
    for k in range(min(kr, kc)):  # mono estimates are sorted strongest first
        j = np.argmin(cost[:, k, :], axis=1)
        match[:, k] = j
        cost[frames, :, j] = np.inf
    return match


def _linear_sum_assignment(cost: np.ndarray) -> np.ndarray:
    F, kr, kc = cost.shape
    match = np.full((F, kr), -1)
    for f in range(F):  # scipy solves one matrix per call; each is O(K^3) in C
        rows, cols = linear_sum_assignment(cost[f])
        match[f, rows] = cols
    return match


def _hungarian(cost: np.ndarray) -> np.ndarray:
    # Up to ~5 x 5 estimates, enumerating every assignment vectorized over frames is 1.5-5x
    # faster than one scipy call per frame (measured at F = 2000), with the same optimal cost.
    if _num_assignments(*cost.shape[1:]) <= SMALL_ASSIGNMENTS:
        return _exhaustive(cost)
    return _linear_sum_assignment(cost)


ASSOCIATIONS: dict[str, Callable[[np.ndarray], np.ndarray]] = {
    "exhaustive": _exhaustive,
    "greedy": _greedy,
    "hungarian": _hungarian,
    "gnn": _hungarian,  # on the caller's cost: the gated Mahalanobis distance
}
#: Methods that need the caller's cost matrix (``associate(..., cost=...)``).
COST_ASSOCIATIONS = ("gnn",)


def associate(loc_mono, loc_bi, *, method: str = "hungarian", cost=None) -> np.ndarray:
    """Pair mono-static with bi-static location estimates.

    Parameters
    ----------
    loc_mono : array_like, shape (F, Kr, 2)
        Mono-static estimates, strongest first (the order ``greedy`` uses), metres.
    loc_bi : array_like, shape (F, Kc, 2)
        Bi-static estimates, metres.
    method : {"exhaustive", "greedy", "hungarian", "gnn"}
        ``gnn`` (global nearest neighbour) is the optimal assignment on ``cost``.
    cost : array_like, shape (F, Kr, Kc), optional
        Pair costs in place of the squared distances; required by ``gnn``, where it is the
        pairs' chi-square distance capped at the gate
        (:func:`harness.localize.fuse.pair_chi2`), so that a pair beyond the gate costs
        as much as no pair and cannot pull a consistent pair apart.

    Returns
    -------
    match : ndarray of int, shape (F, Kr)
        Bi-static index for each mono-static estimate, -1 if unpaired.
    """
    loc_mono = np.asarray(loc_mono, dtype=float)
    loc_bi = np.asarray(loc_bi, dtype=float)
    if loc_mono.ndim != 3 or loc_mono.shape[-1] != 2:
        raise ValueError(f"loc_mono must have shape (F, Kr, 2), got {loc_mono.shape}")
    if loc_bi.ndim != 3 or loc_bi.shape[-1] != 2 or loc_bi.shape[0] != loc_mono.shape[0]:
        raise ValueError(f"loc_bi must have shape ({loc_mono.shape[0]}, Kc, 2), got {loc_bi.shape}")
    if method not in ASSOCIATIONS:
        raise ValueError(f"unknown association {method!r}; known: {', '.join(ASSOCIATIONS)}")
    F, kr, kc = loc_mono.shape[0], loc_mono.shape[1], loc_bi.shape[1]
    if kr == 0 or kc == 0:
        return np.full((F, kr), -1)
    if cost is None and method in COST_ASSOCIATIONS:
        raise ValueError(f"association {method!r} needs a cost matrix")
    if cost is not None:
        cost = np.asarray(cost, dtype=float)
        if cost.shape != (F, kr, kc):
            raise ValueError(f"cost must have shape ({F}, {kr}, {kc}), got {cost.shape}")
    return ASSOCIATIONS[method](pair_cost(loc_mono, loc_bi) if cost is None else cost)

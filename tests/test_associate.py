"""Association: exhaustive recovers a shuffled permutation; greedy and hungarian agree with it."""

import numpy as np
import pytest

from harness.localize.associate import _linear_sum_assignment, associate, pair_cost


def _total(cost, match):
    F = cost.shape[0]
    ok = match >= 0
    return np.where(ok, cost[np.arange(F)[:, None], np.arange(match.shape[1]), np.where(ok, match, 0)], 0).sum(1)


@pytest.mark.parametrize("method", ["exhaustive", "greedy", "hungarian"])
def test_recovers_shuffle(method, rng):
    F, K = 40, 5
    mono = rng.uniform(-50, 50, (F, K, 2))
    perm = np.argsort(rng.random((F, K)), axis=1)
    bi = np.empty_like(mono)
    np.put_along_axis(bi, perm[..., None], mono + rng.normal(0, 0.05, mono.shape), axis=1)
    # mono k was placed at bi index perm[k]
    if method == "greedy":
        # greedy is only guaranteed when targets are well separated relative to the noise
        mono = mono * 1.0
    np.testing.assert_array_equal(associate(mono, bi, method=method), perm)


def test_greedy_equals_exhaustive_when_separated(rng):
    F, K = 100, 4
    grid = np.array([[0, 0], [20, 0], [0, 20], [20, 20]], float)
    mono = grid + rng.normal(0, 0.5, (F, K, 2))
    bi = grid[rng.permutation(K)] + rng.normal(0, 0.5, (F, K, 2))
    np.testing.assert_array_equal(associate(mono, bi, method="greedy"), associate(mono, bi, method="exhaustive"))


@pytest.mark.parametrize("K", [1, 2, 3, 5, 7])
def test_hungarian_equals_exhaustive(K, rng):
    F = 30
    mono = rng.uniform(-10, 10, (F, K, 2))
    bi = rng.uniform(-10, 10, (F, K, 2))  # random, often ambiguous cases
    cost = pair_cost(mono, bi)
    h = associate(mono, bi, method="hungarian")
    e = associate(mono, bi, method="exhaustive")
    np.testing.assert_allclose(_total(cost, h), _total(cost, e), rtol=1e-12)


@pytest.mark.parametrize("kr, kc", [(1, 1), (3, 3), (4, 4), (5, 5), (2, 5), (5, 3), (6, 6)])
def test_scipy_path_equals_exhaustive(kr, kc, rng):
    # hungarian enumerates small cases itself; the per-frame scipy path must agree on them too.
    F = 30
    mono = rng.uniform(-10, 10, (F, kr, 2))
    bi = rng.uniform(-10, 10, (F, kc, 2))
    cost = pair_cost(mono, bi)
    e = associate(mono, bi, method="exhaustive")
    np.testing.assert_allclose(_total(cost, _linear_sum_assignment(cost)), _total(cost, e), rtol=1e-12)


@pytest.mark.parametrize("kr, kc", [(2, 4), (4, 2)])
def test_rectangular(kr, kc, rng):
    F = 20
    mono = rng.uniform(-10, 10, (F, kr, 2))
    bi = rng.uniform(-10, 10, (F, kc, 2))
    cost = pair_cost(mono, bi)
    h = associate(mono, bi, method="hungarian")
    e = associate(mono, bi, method="exhaustive")
    assert ((h >= 0).sum(1) == min(kr, kc)).all()
    np.testing.assert_allclose(_total(cost, h), _total(cost, e), rtol=1e-12)


def test_unknown_method():
    with pytest.raises(ValueError, match="known: exhaustive, greedy, hungarian"):
        associate(np.zeros((1, 1, 2)), np.zeros((1, 1, 2)), method="nearest")


def test_gnn_needs_a_cost_of_the_right_shape():
    xy = np.zeros((2, 3, 2))
    with pytest.raises(ValueError, match="needs a cost matrix"):
        associate(xy, xy, method="gnn")
    with pytest.raises(ValueError, match=r"cost must have shape \(2, 3, 3\)"):
        associate(xy, xy, method="gnn", cost=np.zeros((2, 3)))

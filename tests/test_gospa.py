"""GOSPA against its definition (a brute force over partial assignments) and Stone Soup's check values."""

import itertools

import numpy as np
import pytest

from harness.metrics import gospa


def _gospa_by_definition(x, y, c, p):
    """min over partial assignments gamma of sum d^p + c^p / 2 (|X| + |Y| - 2 |gamma|), by enumeration.

    Independent of harness.metrics.gospa: no cutoff on distances and no assignment solver;
    every injection of a subset of X into Y is tried.
    """
    best = c**p / 2 * (len(x) + len(y))
    for k in range(1, min(len(x), len(y)) + 1):
        for xs in itertools.combinations(range(len(x)), k):
            for ys in itertools.permutations(range(len(y)), k):
                cost = sum(np.linalg.norm(x[i] - y[j]) ** p for i, j in zip(xs, ys))
                best = min(best, cost + c**p / 2 * (len(x) + len(y) - 2 * k))
    return best ** (1 / p)


def test_stone_soup_check_values():
    """Stone Soup's GOSPAMetric tests: c = 10, p = 1, truths at 0..4, estimates offset by 0.5 -> 2.5, by 1 -> 5."""
    truth = np.stack([np.arange(5.0), np.zeros(5)], axis=1)[None]
    for offset, expected in ((0.5, 2.5), (1.0, 5.0)):
        g = gospa(truth + [offset, 0.0], truth, c=10.0, p=1.0)
        np.testing.assert_allclose(g.gospa_m, [expected], rtol=0, atol=1e-12)
        assert g.hits[0] == 5 and g.missed[0] == 0 and g.false[0] == 0


@pytest.mark.parametrize("p", [1.0, 2.0, 3.0])
def test_random_sets_match_the_definition(p):
    rng = np.random.default_rng(int(p))
    c = 2.0
    for _ in range(150):
        kt, ke = rng.integers(0, 5, size=2)
        x = rng.random((kt, 2)) * 6
        y = rng.random((ke, 2)) * 6
        # pad both to 5 with NaN rows (absent), as frames of a batch are
        X = np.full((1, 5, 2), np.nan)
        Y = np.full((1, 5, 2), np.nan)
        X[0, :kt], Y[0, :ke] = x, y
        g = gospa(Y, X, c=c, p=p)
        np.testing.assert_allclose(g.gospa_m[0], _gospa_by_definition(x, y, c, p), rtol=1e-9, atol=1e-12)
        assert g.hits[0] + g.missed[0] == kt and g.hits[0] + g.false[0] == ke
        assert g.false_est.sum() == g.false[0] and not np.any(g.false_est[0, ke:])
        np.testing.assert_allclose(g.gospa_m[0] ** p, g.localisation[0] + c**p / 2 * (g.missed[0] + g.false[0]))


def test_empty_sets():
    truth = np.array([[[0.0, 0.0], [5.0, 0.0]]])
    none = np.full((1, 3, 2), np.nan)
    g = gospa(none, truth, c=2.0)
    assert g.missed[0] == 2 and g.false[0] == 0 and g.hits[0] == 0
    np.testing.assert_allclose(g.gospa_m, [np.sqrt(2.0**2 / 2 * 2)])
    g = gospa(truth, np.empty((1, 0, 2)), c=2.0)
    assert g.false[0] == 2 and g.missed[0] == 0
    np.testing.assert_allclose(g.gospa_m, [2.0])
    g = gospa(np.empty((1, 0, 2)), np.empty((1, 0, 2)), c=2.0)
    assert g.gospa_m[0] == 0.0
    g = gospa(np.empty((1, 0, 2)), truth, c=2.0)  # no estimate slot at all
    assert g.missed[0] == 2 and g.false[0] == 0 and np.all(g.index == -1)
    np.testing.assert_allclose(g.gospa_m, [2.0])


def test_a_pair_beyond_the_cutoff_is_a_miss_and_a_false():
    g = gospa(np.array([[[3.0, 0.0]]]), np.array([[[0.0, 0.0]]]), c=2.0)
    assert (g.hits[0], g.missed[0], g.false[0]) == (0, 1, 1) and g.index[0, 0] == -1
    np.testing.assert_allclose(g.gospa_m, [2.0])


def test_inputs_checked():
    with pytest.raises(ValueError, match="c must"):
        gospa(np.zeros((1, 1, 2)), np.zeros((1, 1, 2)), c=0.0)
    with pytest.raises(ValueError, match="expected"):
        gospa(np.zeros((1, 2)), np.zeros((1, 1, 2)))


def test_dont_care_objects_absorb_only_unassigned_estimates():
    # frame 0: truth at 0, estimates at 0.3 (hit) and 10.2 (near the don't-care vehicle at 10);
    # frame 1: the only estimate is near both the truth and a don't-care vehicle: it is the hit;
    # frame 2: an estimate 3 m from the don't-care vehicle (beyond c) stays false.
    truth = np.array([[[0.0, 0.0]], [[0.0, 0.0]], [[0.0, 0.0]]])
    est = np.array([[[0.3, 0.0], [10.2, 0.0]], [[0.5, 0.0], [np.nan, np.nan]], [[0.1, 0.0], [13.0, 0.0]]])
    ignore = np.array([[[10.0, 0.0], [np.nan, np.nan]], [[1.0, 0.0], [np.nan, np.nan]], [[10.0, 0.0], [np.nan, np.nan]]])
    g = gospa(est, truth, c=2.0, ignore_xy=ignore)
    plain = gospa(est, truth, c=2.0)
    np.testing.assert_array_equal(g.hits, [1, 1, 1])
    np.testing.assert_array_equal(g.false, [0, 0, 1])
    np.testing.assert_array_equal(plain.false, [1, 0, 1])
    np.testing.assert_array_equal(g.ignored, [[False, True], [False, False], [False, False]])
    np.testing.assert_array_equal(g.false_est, [[False, False], [False, False], [False, True]])
    np.testing.assert_array_equal(g.missed, [0, 0, 0])  # a don't-care vehicle is never missed
    np.testing.assert_allclose(g.gospa_m, [0.3, 0.5, np.sqrt(0.01 + 2.0)])
    np.testing.assert_array_equal(g.index, plain.index)  # the assignment is the one without them
    empty = gospa(est, truth, c=2.0, ignore_xy=np.empty((3, 0, 2)))
    np.testing.assert_array_equal(empty.false, plain.false)
    with pytest.raises(ValueError, match="ignore_xy"):
        gospa(est, truth, c=2.0, ignore_xy=np.zeros((2, 1, 2)))

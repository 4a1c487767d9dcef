"""Phase vectors of the signal model."""

import numpy as np
import pytest

from harness.radar.signal import cis_powers


@pytest.mark.parametrize("n", [1, 2, 10, 17, 50, 53, 256])
def test_cis_powers_equal_complex_exponentials(n, rng):
    # The recurrences lose about m eps of phase at power m: 1e-12 bounds that for m < 256
    # and |x| <= 2 pi with a margin of 10x.
    x = rng.uniform(-2 * np.pi, 2 * np.pi, (7, 3))
    out = cis_powers(x, n)
    assert out.shape == (7, 3, n)
    np.testing.assert_allclose(out, np.exp(1j * x[..., None] * np.arange(n)), rtol=0, atol=1e-12)


@pytest.mark.parametrize("n", [0, -1, 2.5])
def test_cis_powers_rejects_bad_n(n):
    with pytest.raises(ValueError, match="positive integer"):
        cis_powers(np.zeros(3), n)


@pytest.mark.parametrize("shared_weights", [True, False])
def test_weighted_grams_equal_their_sums(shared_weights, rng):
    from harness.radar.signal import weighted_grams

    F, K, J, n, M = 4, 3, 2, 7, 3
    x = cis_powers(rng.uniform(-np.pi, np.pi, (F, K)), n)
    right = cis_powers(rng.uniform(-np.pi, np.pi, (F, J)), n)
    w = rng.random((M, n)) if shared_weights else rng.random((F, M, n))
    ref = np.einsum("fmk,fik,fjk->fmij", np.broadcast_to(w, (F, M, n)), x, right.conj())
    np.testing.assert_allclose(weighted_grams(x, w, right), ref, rtol=1e-13, atol=1e-13)
    gram = weighted_grams(x, w)  # right defaults to x: Hermitian in (i, j)
    np.testing.assert_allclose(gram, np.conj(np.swapaxes(gram, 2, 3)), rtol=1e-13, atol=1e-13)

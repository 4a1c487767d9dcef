"""The optimized paper estimator against a literal transcription of eqs. (19)-(26)."""

import numpy as np

from harness.localize.estimate import estimate
from harness.localize.reference import paper_estimate_literal
from harness.paper import PaperSetup, paper_codes, simulate_trials


def test_fft_estimator_matches_literal_paper():
    setup = PaperSetup()
    codes = paper_codes(2)
    agree = []
    for snr in (0.0, 30.0):
        tr = simulate_trials(setup, snr, 60, np.random.default_rng(int(snr) + 9), codes)
        fast = estimate(tr.y_mono, codes[0], bandwidth_hz=150e6, num_targets=4, method="fft", grid=(256, 256))
        for f in range(tr.y_mono.shape[0]):
            ref = paper_estimate_literal(tr.y_mono[f], codes[0], bandwidth_hz=150e6, num_targets=4)
            # same peaks (both sorted strongest first); the fast path reads the peak from a
            # single-precision FFT, which may pick the other of two cells equal to ~1e-7
            o = np.argsort(-np.abs(ref.amplitude[0]), kind="stable")
            agree.append(np.allclose(fast.delay_s[f], ref.delay_s[0, o], rtol=0, atol=1e-15)
                         and np.allclose(fast.doa_rad[f], ref.doa_rad[0, o], atol=1e-12))
    # ties are rare (0.2-0.4 % of frames measured); allow 3 of 120
    assert np.mean(agree) >= 1 - 3 / len(agree), np.mean(agree)

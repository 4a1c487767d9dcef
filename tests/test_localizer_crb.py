"""The refined localizer against the Cramér-Rao bound, and the paper's cooperative gain."""

import numpy as np
import pytest

from harness.paper import ALL_METHODS, PaperSetup, _run_methods, paper_codes, simulate_trials, trial_crb

SETUP = PaperSetup()


def _sq_errors(snr_r_db, trials, seed):
    tr = simulate_trials(SETUP, snr_r_db, trials, np.random.default_rng(seed), paper_codes(seed))
    return _run_methods(SETUP, tr, ALL_METHODS, (256, 256)), trial_crb(SETUP, tr)


@pytest.mark.parametrize("method, bound", [("mono-nomp", "crb-mono"), ("coop-nomp", "crb-joint")])
def test_refined_on_crb_at_high_snr(method, bound):
    # At 20 dB the estimator is efficient: each target's squared error / CRB averages to ~1.
    # Over T trials the ratio of a 2-D Gaussian error's MSE to its CRB has a relative std of
    # about sqrt(2 / (2 T)) (two coordinates), 0.07 for T = 200; [0.7, 1.35] is ~4 std either
    # side, and far below the paper's method (hundreds of times the bound, see README).
    sq, crb = _sq_errors(20.0, 200, seed=7)
    ratio = np.nanmean(sq[method], axis=0) / crb[bound]
    assert np.all((ratio > 0.7) & (ratio < 1.35)), ratio


def test_cooperative_beats_mono_at_low_snr():
    # The paper's claim at low SNR_r, with its own method (fft 256 x 256, exhaustive, eq. 29).
    # Paired per-trial differences mono - coop: their mean must exceed 3 standard errors
    # (one-sided test at ~0.1 % false-alarm rate), for every target.
    sq, _ = _sq_errors(0.0, 200, seed=3)
    diff = sq["mono"] - sq["coop-exhaustive"]
    mean = diff.mean(0)
    se = diff.std(0, ddof=1) / np.sqrt(diff.shape[0])
    assert np.all(mean > 3 * se), (mean, se)


def test_paper_method_is_grid_limited():
    # At high SNR the on-grid estimator's MSE stops falling, far above the bound.
    sq, crb = _sq_errors(30.0, 50, seed=5)
    assert np.all(np.nanmean(sq["coop-exhaustive"], 0) > 20 * crb["crb-joint"])

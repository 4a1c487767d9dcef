"""The paper experiment's two-cooperator variant: its CRB and its data."""

import numpy as np
import pytest

from harness.paper import (SECOND_COOP_XY, PaperSetup, cooperator_codes, paper_codes, simulate_cooperators,
                           simulate_trials, systems_crb, trial_crb)


def _trials(setup, trials=20, snr=10.0):
    return simulate_trials(setup, snr, trials, np.random.default_rng(4), paper_codes(0, setup))


def test_three_system_crb_adds_information_and_reduces_to_the_joint_crb():
    setup = PaperSetup(extra_coops_xy=(SECOND_COOP_XY,))
    tr = _trials(setup)
    codes = cooperator_codes(0, 1, setup)
    _, amp = simulate_cooperators(setup, 20, np.random.default_rng(5), codes)
    joint = trial_crb(setup, tr)["crb-joint"]
    three = systems_crb(setup, tr, amp, codes)
    # Fisher information only adds: every target's bound shrinks, and this transmitter
    # (off the radar-cooperator axis) shrinks each by well over the rounding of the inverse.
    assert np.all(three < 0.9 * joint), (three, joint)
    # A cooperator that sees nothing (zero amplitudes) adds no information.
    assert systems_crb(setup, tr, np.zeros_like(amp), codes) == pytest.approx(joint, rel=1e-9)


def test_further_cooperators_do_not_change_the_paper_trials():
    base = PaperSetup()
    two = PaperSetup(extra_coops_xy=(SECOND_COOP_XY,))
    a, b = _trials(base, 3), _trials(two, 3)
    assert np.array_equal(a.y_mono, b.y_mono) and np.array_equal(a.y_bi, b.y_bi)
    y, amp = simulate_cooperators(two, 3, np.random.default_rng(5), cooperator_codes(0, 1, two))
    assert y.shape == (1, 3, 10, 50) and amp.shape == (1, 3, 4)
    assert not np.array_equal(cooperator_codes(0, 1, two)[0], paper_codes(0)[1])


def test_two_cooperators_reach_their_three_system_crb():
    # The paper's setup with a second transmitter (issue 11): the direct estimator on three
    # systems within 1.2x of their joint CRB for every target at 10, 20 and 30 dB. 1,000
    # trials: an MSE of 2-D errors has a relative standard error of about 1 / sqrt(1000) =
    # 3 %, so an efficient estimator sits far below 1.2 and a gross error in a single trial
    # (a target left out, ~1 m^2 against a CRB of ~1e-5 m^2) fails by orders of magnitude.
    # Seed 0 as in `harness paper`; at 10 dB, before the weakest estimate was re-seated, one
    # trial in 200 split a target into two unresolved estimates and another in 1,000 spent
    # a slot on a sidelobe 2.5 m from a target, each leaving target 4 out.
    from dataclasses import replace

    from harness.localize.direct import direct_estimate
    from harness.metrics import match_to_truth

    setup = replace(PaperSetup(), extra_coops_xy=(SECOND_COOP_XY,))
    snrs = tuple(range(-10, 31, 5))
    codes = paper_codes(0, setup)
    streams = np.random.SeedSequence(0).spawn(2)[1].spawn(len(snrs))
    extra = np.random.SeedSequence(0).spawn(5)[4].spawn(len(snrs))
    codes_x = cooperator_codes(0, 1, setup)
    T = 1000
    for snr in (10, 20, 30):
        i = snrs.index(snr)
        tr = simulate_trials(setup, float(snr), T, np.random.default_rng(streams[i]), codes)
        y_x, amp_x = simulate_cooperators(setup, T, np.random.default_rng(extra[i]), codes_x)
        est = direct_estimate([tr.y_mono, tr.y_bi, *y_x], [tr.code_mono, tr.code_bi, *codes_x],
                              bandwidth_hz=setup.waveform.bandwidth_hz, radar_xy=setup.radar_xy,
                              coop_xy=np.array([setup.coop_xy, SECOND_COOP_XY]), broadside_rad=setup.broadside_rad,
                              num_targets=4)
        mse = match_to_truth(est.xy_m, np.broadcast_to(setup.targets, (T, 4, 2)))[1].mean(0)
        ratio = mse / systems_crb(setup, tr, amp_x, codes_x)
        assert np.all(ratio <= 1.2), (snr, ratio)

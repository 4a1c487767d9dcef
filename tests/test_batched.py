"""The batched localizer equals the same localizer called frame by frame."""

import numpy as np
import pytest

from harness.localize.estimate import FRAME_BLOCK
from harness.localize.pipeline import PAPER_OPTIONS, LocalizerOptions, localize
from harness.paper import PaperSetup, paper_codes, simulate_trials

SETUP = PaperSetup()
SNRS_DB = (0.0, 10.0, 20.0, 30.0)
# Every step of the localizer is computed per frame, so batching may change only rounding.
# 1e-9 m is six orders of magnitude below the smallest CRB standard deviation here (about
# 1 mm, cooperative at 30 dB) and far above double-precision rounding of ~50 m locations.
ATOL_M = 1e-9


def _batch(frames_per_snr: int, seed: int):
    """Paper-setup trials at several SNRs in one batch, more frames than one block."""
    rng = np.random.default_rng(seed)
    codes = paper_codes(seed)
    trials = [simulate_trials(SETUP, snr, frames_per_snr, rng, codes) for snr in SNRS_DB]
    return np.concatenate([t.y_mono for t in trials]), np.concatenate([t.y_bi for t in trials]), codes


def _localize(y_mono, y_bi, codes, options):
    return localize(
        y_mono, y_bi, code_mono=codes[0], code_bi=codes[1], bandwidth_hz=SETUP.waveform.bandwidth_hz,
        radar_xy=SETUP.radar_xy, coop_xy=SETUP.coop_xy, broadside_rad=SETUP.broadside_rad, num_mono=4, num_bi=4,
        options=options,
    )


@pytest.mark.parametrize("options", [LocalizerOptions(), PAPER_OPTIONS], ids=["default", "paper"])
def test_batched_equals_per_frame(options):
    frames_per_snr = FRAME_BLOCK // len(SNRS_DB) + 3  # two blocks, the second one partial
    y_mono, y_bi, codes = _batch(frames_per_snr, seed=21)
    F = y_mono.shape[0]
    assert F > FRAME_BLOCK
    batched = _localize(y_mono, y_bi, codes, options)
    single = [_localize(y_mono[f : f + 1], y_bi[f : f + 1], codes, options) for f in range(F)]
    np.testing.assert_array_equal(batched.match, np.concatenate([s.match for s in single]))
    for name in ("mono_xy", "bi_xy", "coop_xy"):
        per_frame = np.concatenate([getattr(s, name) for s in single])
        np.testing.assert_allclose(getattr(batched, name), per_frame, rtol=0, atol=ATOL_M, err_msg=name)
    amp = np.concatenate([s.mono.amplitude for s in single])
    np.testing.assert_allclose(batched.mono.amplitude, amp, rtol=1e-9, atol=0)


def test_thread_count_does_not_change_results():
    y_mono, y_bi, codes = _batch(2 * FRAME_BLOCK // len(SNRS_DB) + 1, seed=22)  # three blocks
    one = _localize(y_mono, y_bi, codes, LocalizerOptions(workers=1))
    two = _localize(y_mono, y_bi, codes, LocalizerOptions(workers=2))
    np.testing.assert_array_equal(one.match, two.match)
    np.testing.assert_array_equal(one.coop_xy, two.coop_xy)


@pytest.fixture(scope="module")
def pool():
    from harness.localize.parallel import process_pool

    with process_pool(2) as ex:
        yield ex


def test_process_pool_gives_the_same_results(pool):
    # Blocks sent to worker processes run the same code on the same frames: identical bytes.
    from harness.localize.estimate import estimate

    y_mono, y_bi, codes = _batch(2 * FRAME_BLOCK // len(SNRS_DB) + 1, seed=23)  # three blocks
    inline = _localize(y_mono, y_bi, codes, LocalizerOptions(workers=1))
    pooled = localize(
        y_mono, y_bi, code_mono=codes[0], code_bi=codes[1], bandwidth_hz=SETUP.waveform.bandwidth_hz,
        radar_xy=SETUP.radar_xy, coop_xy=SETUP.coop_xy, broadside_rad=SETUP.broadside_rad, num_mono=4, num_bi=4,
        options=LocalizerOptions(), executor=pool,
    )
    np.testing.assert_array_equal(inline.match, pooled.match)
    np.testing.assert_array_equal(inline.coop_xy, pooled.coop_xy)
    np.testing.assert_array_equal(inline.bi.amplitude, pooled.bi.amplitude)
    one = estimate(y_mono, codes[0], bandwidth_hz=SETUP.waveform.bandwidth_hz, num_targets=4, workers=1)
    many = estimate(y_mono, codes[0], bandwidth_hz=SETUP.waveform.bandwidth_hz, num_targets=4, executor=pool)
    for name in ("delay_s", "doa_rad", "amplitude", "noise_var"):
        np.testing.assert_array_equal(getattr(one, name), getattr(many, name), err_msg=name)


def _blas_threads(_):
    import threadpoolctl

    return [d["num_threads"] for d in threadpoolctl.threadpool_info() if d["user_api"] == "blas"]


def test_pool_workers_run_one_blas_thread(pool):
    # Two workers on two cores with OpenBLAS's own threads inside each oversubscribe the
    # machine (the limit must be set after numpy has loaded its BLAS, or it finds nothing).
    for threads in pool.map(_blas_threads, range(4)):
        assert threads and set(threads) == {1}, threads


def test_large_k_blocks_are_smaller_and_change_nothing(monkeypatch):
    # Crowded frames are split into smaller blocks (memory grows as K^2 per frame); the
    # estimates are computed per frame, so several blocks give what one call per frame gives.
    import harness.localize.estimate as E

    assert E.block_frames(4) == E.FRAME_BLOCK and E.block_frames(10) == E.FRAME_BLOCK
    assert E.block_frames(20) < E.FRAME_BLOCK and E.block_frames(40) < E.block_frames(20)
    assert E.block_frames(1000) == 16
    monkeypatch.setattr(E, "FRAME_BLOCK", 32)  # K = 16: 24-frame blocks, so 40 frames make two
    assert E.block_frames(16) == 24
    rng = np.random.default_rng(5)
    n, l, F, K = 10, 50, 40, 16
    y = rng.normal(size=(F, n, l)) + 1j * rng.normal(size=(F, n, l))
    code = np.where(rng.random((F, l)) < 0.5, -1.0, 1.0)
    batched = E.estimate(y, code, bandwidth_hz=150e6, num_targets=K, workers=1)
    single = [E.estimate(y[f], code[f], bandwidth_hz=150e6, num_targets=K, workers=1) for f in range(F)]
    for name in ("delay_s", "doa_rad", "amplitude", "noise_var"):
        np.testing.assert_array_equal(getattr(batched, name), np.concatenate([getattr(s, name) for s in single]),
                                      err_msg=name)


def test_cfar_fits_grouped_by_memory_change_nothing(monkeypatch):
    # A CFAR block is large (its counts are mostly below the cap) and its joint fits run in
    # groups of frames of bounded memory; every step is per frame, so groups of one frame
    # give the same bytes as one group of all.
    import harness.localize.direct as D
    import harness.localize.estimate as E
    from harness.scene.pose import PoseUncertainty

    y_mono, y_bi, codes = _batch(12, seed=24)  # 48 frames, 0 to 30 dB
    bw = SETUP.waveform.bandwidth_hz
    pose = PoseUncertainty(position_std_m=0.1, heading_std_rad=np.radians(0.2), clock_std_s=0.3e-9)
    kw = dict(bandwidth_hz=bw, radar_xy=SETUP.radar_xy, coop_xy=np.array([SETUP.coop_xy]), detection="cfar",
              max_targets=6, pose=pose)

    def run():
        return (D.direct_estimate([y_mono, y_bi], list(codes), **kw),
                E.estimate(y_mono, codes[0], bandwidth_hz=bw, detection="cfar", max_targets=6, workers=1))

    grouped_d, grouped_e = run()
    assert grouped_d.count.max() >= 2 and grouped_e.count.max() >= 2  # joint fits happened
    monkeypatch.setattr(E, "FIT_BYTES", 1)  # both estimators group their fits by it
    single_d, single_e = run()
    for name in ("xy_m", "amplitude", "noise_var", "count", "calibration_info"):
        np.testing.assert_array_equal(getattr(grouped_d, name), getattr(single_d, name), err_msg=name)
    for name in ("delay_s", "doa_rad", "amplitude", "noise_var", "count"):
        np.testing.assert_array_equal(getattr(grouped_e, name), getattr(single_e, name), err_msg=name)


def test_direct_frames_sharing_a_geometry_equal_frames_alone():
    # The search's bi-static cell maps are built once per distinct cooperator position in a
    # block (frames of one geometry share one): a block mixing two geometries, in an order
    # that is not sorted, gives what each frame gives alone (a block of one, its own map).
    import harness.localize.direct as D

    y_mono, y_bi, codes = _batch(2, seed=25)  # 8 frames, 0 to 30 dB
    F = y_mono.shape[0]
    coop = np.where((np.arange(F) % 3 == 0)[:, None], np.array([SETUP.coop_xy]) + [4.0, -3.0],
                    np.array([SETUP.coop_xy]))[:, None, :]  # (F, 1, 2): frames 0, 3, 6 elsewhere
    kw = dict(bandwidth_hz=SETUP.waveform.bandwidth_hz, radar_xy=SETUP.radar_xy, detection="cfar", max_targets=6)
    together = D.direct_estimate([y_mono, y_bi], list(codes), coop_xy=coop, **kw)
    alone = [D.direct_estimate([y_mono[f : f + 1], y_bi[f : f + 1]], list(codes), coop_xy=coop[f], **kw)
             for f in range(F)]
    np.testing.assert_array_equal(together.count, np.concatenate([a.count for a in alone]))
    assert together.count.min() >= 1
    np.testing.assert_allclose(together.xy_m, np.concatenate([a.xy_m for a in alone]), rtol=0, atol=ATOL_M)

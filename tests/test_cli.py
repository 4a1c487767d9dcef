"""The command line, in-process: harness paper and harness localize (good and malformed files)."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from harness.cli import main
from harness.io.observations import Observation, write_observation
from harness.paper import PaperSetup, paper_codes, simulate_trials


@pytest.fixture
def obs_file(tmp_path):
    setup = PaperSetup()
    codes = paper_codes(1)
    tr = simulate_trials(setup, 30.0, 1, np.random.default_rng(2), codes)
    obs = Observation(tr.y_mono[0], tr.y_bi[0], codes[0], codes[1], 150e6, np.zeros(2), np.array([30.0, 0.0]), 4)
    path = tmp_path / "obs.npz"
    write_observation(path, obs)
    return path


def test_localize_writes_rows(obs_file, tmp_path):
    out = tmp_path / "est.csv"
    assert main(["localize", str(obs_file), str(obs_file), "--out", str(out)]) == 0
    t = pd.read_csv(out)
    assert list(t.columns) == ["file", "frame", "system", "rank", "x_m", "y_m", "delay_s", "doa_rad", "amplitude"]
    assert len(t) == 2 * 3 * 4
    coop = t[(t.system == "coop") & (t.file == str(obs_file))][["x_m", "y_m"]].to_numpy()
    truth = PaperSetup().targets
    # every true target has a cooperative estimate within 10 cm at SNR_r = 30 dB (CRB ~ mm)
    d = np.linalg.norm(coop[:, None] - truth[None], axis=-1).min(0)
    assert np.all(d < 0.1), d


def test_localize_coop_rows_are_the_chosen_cooperative_method(obs_file, tmp_path):
    # the default is the joint fit of harness run (direct); two_step is the fusion of the single
    # systems' estimates: both place every target within 10 cm at 30 dB, not at the same points
    truth = PaperSetup().targets
    coop = {}
    for method in ("direct", "two_step"):
        out = tmp_path / f"{method}.csv"
        argv = ["localize", str(obs_file), "--out", str(out)] + ([] if method == "direct" else ["--cooperative", method])
        assert main(argv) == 0
        t = pd.read_csv(out)
        coop[method] = t[t.system == "coop"][["x_m", "y_m"]].to_numpy()
        assert len(coop[method]) == 4
        assert np.all(np.linalg.norm(coop[method][:, None] - truth[None], axis=-1).min(0) < 0.1)
    d = np.linalg.norm(coop["direct"][:, None] - coop["two_step"][None], axis=-1).min(1)
    assert np.all(d > 0) and np.all(d < 0.05)
    for mode in (["--detection", "cfar"], []):
        assert main(["localize", str(obs_file), "--out", str(tmp_path / "c.csv"), *mode]) == 0
        t = pd.read_csv(tmp_path / "c.csv")
        assert (t.system == "coop").sum() == 4  # (30 dB: cfar finds the four, and nothing else here)


def test_localize_paper_method_option(obs_file, capsys):
    assert main(["localize", str(obs_file), "--estimator", "fft", "--grid", "256", "256",
                 "--association", "exhaustive", "--fusion", "amplitude"]) == 0
    assert capsys.readouterr().out.startswith("file,frame,system,rank")


def _corrupt(path, **changes):
    with np.load(path) as z:
        d = {k: z[k] for k in z.files}
    for k, v in changes.items():
        if v is None:
            d.pop(k)
        else:
            d[k] = v
    np.savez(path, **d)


@pytest.mark.parametrize(
    "change, key, words",
    [
        (dict(y_bi=None), "y_bi", "missing"),
        (dict(y_mono=np.zeros((2, 10, 50, 2), complex)), "y_mono", "shape"),
        (dict(y_mono=np.zeros((3, 10, 50), complex)), "y_bi", "shape"),  # frames, y_bi one frame
        (dict(code_mono=np.ones(49)), "code_mono", "shape"),
        (dict(code_bi=np.full(50, 0.5)), "code_bi", "+1 and -1"),
        (dict(num_targets=np.float64(2.5)), "num_targets", "positive integer"),
        (dict(num_targets=np.int64(0)), "num_targets", "positive integer"),
        (dict(radar_xy=np.array([0.0, np.nan])), "radar_xy", "non-finite"),
        (dict(y_mono=np.full((10, 50), np.inf, complex)), "y_mono", "non-finite"),
        (dict(bandwidth_hz=np.float64(-1.0)), "bandwidth_hz", "positive"),
        (dict(coop_xy=np.zeros(3)), "coop_xy", "shape"),
        (dict(y_mono=np.ones((10, 50))), "y_mono", "must be complex"),  # real: amplitudes came out halved
    ],
)
def test_localize_malformed(obs_file, tmp_path, capsys, change, key, words):
    _corrupt(obs_file, **change)
    out = tmp_path / "est.csv"
    assert main(["localize", str(obs_file), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    assert str(obs_file) in err and f": {key}:" in err and words in err, err
    assert not out.exists()


@pytest.mark.parametrize("content", [b"this is not a zip", None])
def test_localize_not_npz(tmp_path, capsys, content):
    path = tmp_path / "bad.npz"
    if content is None:
        np.save(tmp_path / "bad.npy", np.zeros(3))
        path = tmp_path / "bad.npy"
    else:
        path.write_bytes(content)
    assert main(["localize", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and str(path) in err and "npz" in err


def test_localize_missing_file(tmp_path, capsys):
    assert main(["localize", str(tmp_path / "nope.npz")]) == 2
    assert "no such file" in capsys.readouterr().err


def test_paper_small_run(tmp_path):
    out = tmp_path / "paper"
    assert main(["paper", "--trials", "4", "--snr-r", "0", "20", "--grid", "128", "64", "--out", str(out)]) == 0
    for name in ("fig2.png", "fig3.png", "fig3_mse.csv", "crb_ratio.csv", "crb_ratio_two_coops.csv"):
        assert (out / name).stat().st_size > 0
    t = pd.read_csv(out / "fig3_mse.csv")
    assert list(t.columns) == ["snr_r_db", "target", "method", "mse_m2", "mse_se_m2"]
    assert set(t.method) >= {"mono", "bi", "coop-exhaustive", "coop-greedy", "mono-nomp", "coop-nomp", "coop-direct",
                             "crb-mono", "crb-joint", "coop-direct-2coops", "crb-3systems"}
    assert len(t) == 2 * 4 * t.method.nunique()
    assert "coop-direct" in set(pd.read_csv(out / "crb_ratio.csv").method)
    two = pd.read_csv(out / "crb_ratio_two_coops.csv")
    assert [tuple(r) for r in two[["method", "bound"]].drop_duplicates().values] == [
        ("coop-direct", "crb-joint"), ("coop-direct-2coops", "crb-3systems")]
    bound = t.method.str.startswith("crb")
    assert t[bound].mse_se_m2.isna().all() and (t[~bound].mse_se_m2.dropna() >= 0).all()
    assert t[~bound].mse_se_m2.notna().mean() > 0.9  # NaN only where a method had no estimate


def test_paper_bad_grid(tmp_path, capsys):
    assert main(["paper", "--grid", "10", "10", "--out", str(tmp_path / "p")]) == 2
    assert "--grid" in capsys.readouterr().err


def test_huge_grid_is_one_line_before_any_work(tmp_path, capsys, obs_file):
    # 10^6 x 10^6 was a numpy MemoryError traceback (7.3 TiB) in localize and paper
    for argv in (["paper", "--out", str(tmp_path / "p")], ["localize", str(obs_file), "--out", str(tmp_path / "o.csv")]):
        assert main([*argv, "--grid", "1000000", "1000000"]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "--grid 1000000 1000000: 1000000 x 1000000 = 1,000,000,000,000 cells is more than " \
            "4,194,304" in err[0], err
    assert not (tmp_path / "p").exists() and not (tmp_path / "o.csv").exists()
    assert not (tmp_path / "p" / "fig2.png").exists()


def test_bench_tiny_run_writes_records(tmp_path, capsys):
    # Schema only: no test asserts a speed (timings belong in the benchmark itself).
    out, csv, png = tmp_path / "bench.json", tmp_path / "bench.csv", tmp_path / "plots" / "scaling.png"
    argv = ["bench", "--k", "1", "4", "6", "--frames", "6", "--frames-min", "3", "--frames-single", "2",
            "--frames-paper", "2", "--repeats", "2", "--max-seconds", "1e-6", "--json", str(out), "--csv", str(csv),
            "--plot", str(png), "--detection", "known"]
    assert main(argv) == 0
    import json

    records = json.loads(out.read_text())
    assert [(r["method"], r["K"], r["frames"]) for r in records] == [
        ("paper-literal", 4, 2), ("paper", 4, 2), ("two-step-frame", 4, 2), ("two-step", 4, 6), ("direct", 1, 6),
        ("direct", 4, 6), ("direct", 6, 6)]  # K = 6: 6 (4/6)^2 = 2.7 frames, but two blocks (at most 6)
    for r in records:
        assert {"method", "K", "frames_per_s", "mse_m2", "peak_rss_mb", "repeats", "detection"} <= set(r)
        assert r["frames_per_s"] > 0 and r["peak_rss_mb"] > 0 and np.isfinite(r["mse_m2"]) and r["mse_m2"] >= 0
        assert r["repeats"] == 1 and r["detection"] == "known"  # the time cap stopped each after one
        # the sweep's rows carry the joint CRB of their frames, a lower bound of the MSE here
        # (20 dB: the estimates sit near it; 3-6 frames, so only the order of magnitude)
        assert r["sweep"] == (r["method"] == "direct")
        if r["sweep"]:
            assert 0 < r["crb_m2"] < 10 * r["mse_m2"] and r["mse_m2"] < 1e-3
    # The batched and frame-by-frame two-step localizer compute the same estimates on the
    # shared frames, so their common-frame MSE agrees to rounding; the two paper rows likewise.
    common = {r["method"]: r["mse_common_m2"] for r in records if r["K"] == 4}
    assert common["two-step"] == pytest.approx(common["two-step-frame"], rel=1e-6)
    assert common["paper"] == pytest.approx(common["paper-literal"], rel=1e-6)
    assert list(pd.read_csv(csv).method) == [r["method"] for r in records]
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    text = capsys.readouterr().out
    assert "K = 4, same run: direct / paper-literal" in text and "two-step: " in text
    assert "direct frames/s ~ K^" in text and "least squares on log-log over K = 4, 6" in text
    assert "capped: direct K = 6: 1 of 2 repeats (time cap 1e-06 s)" in text


def test_bench_cfar_sweep(tmp_path):
    # --detection cfar: the sweep detects (direct once it has the rule, else the two-step
    # localizer, as harness run) and fills Pd and false estimates per frame. At 20 dB and
    # 8 frames of 2 well-separated targets every one is found and there is no false one
    # (a false alarm has probability 1e-3 per frame and system).
    import json

    from harness.bench import direct_supports_cfar

    out = tmp_path / "b.json"
    assert main(["bench", "--k", "2", "--frames", "8", "--frames-single", "1", "--frames-paper", "1", "--repeats", "1",
                 "--detection", "cfar", "--json", str(out), "--plot", str(tmp_path / "b.png")]) == 0
    records = json.loads(out.read_text())
    (sweep,) = [r for r in records if r["sweep"]]
    assert sweep["method"] == ("direct+cfar" if direct_supports_cfar() else "two-step+cfar")
    assert sweep["detection"] == "cfar" and sweep["pd"] == 1.0 and sweep["false_per_frame"] == 0.0
    assert 0 < sweep["mse_m2"] < 1e-3
    # the batched two-step comparison rows at K = 4: told K, and under the sweep's rule
    rows = {r["method"]: r for r in records if r["K"] == 4 and not r["sweep"]}
    assert rows["two-step"]["detection"] == "known"
    if direct_supports_cfar():
        two = rows["two-step+cfar"]
        # 8 frames of the paper's 4 targets at 20 dB: Pd >= 0.99 there (issue 12), so 0.3
        # misses are expected of 32 and 4 or more have probability 4e-4 (Poisson)
        assert two["detection"] == "cfar" and two["pd"] >= 0.9 and two["frames"] == 8


def test_bench_exponent_and_frame_schedule():
    from harness.bench import BenchRecord, fitted_exponent, sweep_frames

    # frames/s exactly 5000 K^-2.5 beyond K = 4; the K = 1, 2 points and a non-sweep row are not fitted
    recs = [BenchRecord("direct", k, 10, 5000.0 * k**-2.5 * (3.0 if k < 4 else 1.0), 0.0, 1.0, 1.0, sweep=True)
            for k in (1, 2, 4, 10, 20, 40)] + [BenchRecord("paper", 4, 10, 1.0, 0.0, 1.0, 1.0)]
    assert fitted_exponent(recs) == pytest.approx(-2.5, abs=1e-9)
    assert np.isnan(fitted_exponent(recs[:3]))
    assert [sweep_frames(k, 2000, 32) for k in (1, 2, 4, 10, 20, 40)] == [2000, 2000, 2000, 320, 80, 32]
    # at least two blocks of the estimator (both workers busy), at most the frames asked for
    assert [sweep_frames(k, 2000, 32, b) for k, b in ((10, 256), (20, 213), (40, 53))] == [512, 426, 106]
    assert sweep_frames(40, 20, 3, 53) == 20


def test_bench_targets_resolvable():
    # The sweep's scenes: 40 targets fit the paper's field of view with every pair 5 m and one
    # mono-static resolution cell (1 m in range or 0.2 in sin DOA) apart.
    from harness.bench import _scene, random_targets

    setup = _scene(40, 0)
    xy = setup.targets
    r, u = np.hypot(*xy.T), xy[:, 1] / np.hypot(*xy.T)
    i, j = np.triu_indices(len(xy), 1)
    assert len(xy) == 40 and np.all((r >= 5) & (r <= 45) & (np.abs(u) <= np.sin(np.pi / 3) + 1e-12))
    assert np.all(np.hypot(*(xy[i] - xy[j]).T) >= 5.0)
    assert np.all(np.maximum(np.abs(r[i] - r[j]) / 1.0, np.abs(u[i] - u[j]) / 0.2) >= 1.0 - 1e-9)
    # without the cell condition the same seed gives pairs in one cell (the scene before)
    old = random_targets(np.random.default_rng(np.random.SeedSequence([0, 40])), 40)
    r, u = np.hypot(*old.T), old[:, 1] / np.hypot(*old.T)
    assert np.any((np.abs(r[i] - r[j]) < 1.0) & (np.abs(u[i] - u[j]) < 0.2))
    with pytest.raises(ValueError, match="do not fit"):
        random_targets(np.random.default_rng(0), 100, min_sep_m=20.0)


def test_run_reports_where_the_time_went_unless_quiet(tmp_path, capsys, monkeypatch):
    # run_scenario replaced by a finished run's result: what main prints from its manifest
    import harness.run
    from harness.run import RunResult

    manifest = {"seed": 1, "counts": {"frames": 10, "frames_no_targets": 2, "frames_no_coop": 3}, "wall_s": 20.0,
                "localizer_workers": 2, "profile_s": {"sumo": 8.0, "frames": 1.0, "radar": 0.5, "localization": 6.0,
                                                      "localization_workers": 11.0, "localization_workers_mono": 2.5,
                                                      "localization_workers_coop": 8.5, "bounds": 1.5, "writing": 2.0}}
    summary = pd.DataFrame({"method": ["mono", "bi", "coop"], "rmse_m": [0.3, 0.2, 0.1]})
    monkeypatch.setattr(harness.run, "run_scenario", lambda *a, out, **k: RunResult(out, summary, manifest))
    tiny = tmp_path / "tiny.yaml"
    tiny.write_text(f"name: tiny\nnetwork: {Path(__file__).resolve().parent.parent / 'sumo_nets' / 'grid.net.xml'}\n")
    assert main(["run", str(tiny), "--out", str(tmp_path / "a")]) == 0
    out = capsys.readouterr().out
    assert ("time in s (wall 20.0): sumo 8.0 (40 %), frames 1.0 (5 %), radar 0.5 (2 %), localization 6.0 (30 %), "
            "metrics (CRB) 1.5 (8 %), writing 2.0 (10 %), other 1.0 (5 %)") in out
    assert "localizer workers (2) busy 11.0 s alongside (mono 2.5, coop 8.5); wall / sumo 2.50" in out
    assert out.index("time in s") > out.index("rmse_m")
    assert main(["run", str(tiny), "--out", str(tmp_path / "b"), "--quiet"]) == 0
    out = capsys.readouterr().out
    assert "rmse_m" in out and "time in s" not in out and "wall / sumo" not in out


def test_bench_bad_count(capsys):
    assert main(["bench", "--repeats", "0"]) == 2
    assert "repeats" in capsys.readouterr().err


def _framed_file(path, frames: int, *, noise_only: np.ndarray, num_targets=True, scale: float = 1.0, seed: int = 3):
    """A file with a frame axis: paper-setup frames at 20 dB, those in `noise_only` without targets."""
    setup = PaperSetup()
    codes = paper_codes(seed)
    rng = np.random.default_rng(seed)
    tr = simulate_trials(setup, 20.0, frames, rng, codes)
    y_r, y_c = tr.y_mono.copy(), tr.y_bi.copy()
    for y, nv in ((y_r, tr.noise_var_mono), (y_c, tr.noise_var_bi)):
        y[noise_only] = np.sqrt(nv / 2) * (rng.standard_normal(y[noise_only].shape)
                                           + 1j * rng.standard_normal(y[noise_only].shape))
    k = np.where(noise_only, 1, 4) if num_targets else None
    obs = Observation(scale * y_r, scale * y_c, np.tile(codes[0], (frames, 1)), codes[1], 150e6,
                      np.zeros((frames, 2)), np.array([30.0, 0.0]), k, np.zeros(frames), framed=True)
    write_observation(path, obs)


def test_localize_frames_detect_without_num_targets(tmp_path):
    noise_only = np.arange(12) % 3 == 0
    for scale, name in ((1.0, "a"), (1e3, "b")):
        _framed_file(tmp_path / f"{name}.npz", 12, noise_only=noise_only, num_targets=False, scale=scale)
        assert main(["localize", str(tmp_path / f"{name}.npz"), "--out", str(tmp_path / f"{name}.csv")]) == 0
    a, b = pd.read_csv(tmp_path / "a.csv"), pd.read_csv(tmp_path / "b.csv")
    # detections per frame and system: 4 where there are targets (20 dB), none in noise-only frames
    # (a false alarm has probability 1e-3 per frame and system); scaling by 1e3 changes none of them
    per = a.groupby(["frame", "system"]).size().unstack(fill_value=0)
    assert (per.loc[~noise_only[per.index], ["mono", "bi"]] == 4).all().all()
    assert set(per.index) == set(np.flatnonzero(~noise_only))  # (this seed: no false alarm)
    pd.testing.assert_series_equal(a.groupby(["frame", "system"]).size(), b.groupby(["frame", "system"]).size())
    # the fits stop on relative criteria but start from a single-precision grid search: the
    # locations of the scaled data agree to 0.5 mm here (1 mm allowed), not to rounding
    np.testing.assert_allclose(a["x_m"], b["x_m"], rtol=0, atol=1e-3)


def test_localize_frames_known_counts(tmp_path):
    noise_only = np.arange(6) % 2 == 0
    _framed_file(tmp_path / "k.npz", 6, noise_only=noise_only)
    assert main(["localize", str(tmp_path / "k.npz"), "--out", str(tmp_path / "k.csv")]) == 0
    t = pd.read_csv(tmp_path / "k.csv")
    sizes = t[t.system == "mono"].groupby("frame").size()
    np.testing.assert_array_equal(sizes.to_numpy(), np.where(noise_only, 1, 4))
    assert main(["localize", str(tmp_path / "k.npz"), "--detection", "cfar", "--out", str(tmp_path / "c.csv")]) == 0
    c = pd.read_csv(tmp_path / "c.csv")
    assert set(c.frame) <= set(range(6)) and (c[c.system == "mono"].groupby("frame").size() >= 4).all()


def test_localize_chunks_do_not_change_the_table(tmp_path, capsys):
    """The frames go through the estimators ``chunk_frames`` at a time (the progress bar's
    step): each frame's estimate is its own, so the table is the same as from one call."""
    from harness.localize.pipeline import LocalizerOptions
    from harness.offline import localize_files

    noise_only = np.arange(7) % 3 == 0
    _framed_file(tmp_path / "c.npz", 7, noise_only=noise_only, num_targets=False)
    whole = localize_files([tmp_path / "c.npz"], options=LocalizerOptions(), chunk_frames=1000)
    parts = localize_files([tmp_path / "c.npz"], options=LocalizerOptions(), chunk_frames=3, progress=True)
    pd.testing.assert_frame_equal(whole, parts)
    assert "localize" in capsys.readouterr().err  # the bar
    with pytest.raises(ValueError, match="chunk_frames"):
        localize_files([tmp_path / "c.npz"], chunk_frames=0)


def test_localize_quiet_has_no_bar(tmp_path, capsys):
    _framed_file(tmp_path / "q.npz", 2, noise_only=np.zeros(2, bool), num_targets=False)
    assert main(["localize", str(tmp_path / "q.npz"), "--out", str(tmp_path / "q.csv"), "--quiet"]) == 0
    assert "frame/s" not in capsys.readouterr().err
    assert main(["localize", str(tmp_path / "q.npz"), "--out", str(tmp_path / "q2.csv")]) == 0
    assert "localize" in capsys.readouterr().err


def test_a_reader_that_goes_away_is_not_a_traceback(monkeypatch, capsys):
    """`harness run --check | head -0`: the print meets a closed pipe; exit 1, no traceback."""
    import io

    class Closed(io.StringIO):
        def write(self, text):
            raise BrokenPipeError(32, "Broken pipe")

    monkeypatch.setattr("sys.stdout", Closed())
    assert main(["run", "--check"]) == 1
    assert "Traceback" not in capsys.readouterr().err


def test_a_full_standard_output_is_one_line(monkeypatch, capsys):
    """`harness run --check > /dev/full`: ENOSPC on the print; one line naming standard output, exit 1."""
    import errno
    import io

    class Full(io.StringIO):
        def write(self, text):
            raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr("sys.stdout", Full())
    assert main(["run", "--check"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["harness: error: No space left on device: standard output"], err


def test_localize_a_long_code_and_a_large_array_without_grid(tmp_path):
    """A radar unlike the paper's (L = 256, N = 16): `harness localize` without --grid searches
    the default grown to the data and detects the paper's four targets. 30 dB SNR_r: the CRB is
    ~1 mm, so 2 cm is many standard deviations and still far below a grid cell (0.25 m)."""
    from harness.radar.waveform import Waveform

    setup = PaperSetup(waveform=Waveform(bandwidth_hz=150e6, code_length=256, num_antennas=16))
    codes = paper_codes(3, setup)
    tr = simulate_trials(setup, 30.0, 4, np.random.default_rng(3), codes)
    path = tmp_path / "big.npz"
    write_observation(path, Observation(y_mono=tr.y_mono, y_bi=tr.y_bi, code_mono=codes[0], code_bi=codes[1],
                                        bandwidth_hz=150e6, radar_xy=np.zeros(2), coop_xy=np.array([30.0, 0.0]),
                                        num_targets=None, framed=True))
    assert main(["localize", str(path), "--out", str(tmp_path / "big.csv"), "--quiet"]) == 0
    coop = pd.read_csv(tmp_path / "big.csv").query("system == 'coop'")
    assert coop.groupby("frame").size().tolist() == [4] * 4
    d = np.hypot(coop.x_m.to_numpy()[:, None] - setup.targets[:, 0], coop.y_m.to_numpy()[:, None] - setup.targets[:, 1])
    assert d.min(axis=1).max() < 0.02, d.min(axis=1)

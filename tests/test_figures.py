"""The run's figures from its tables: binned statistics against pandas, CCDF points, fonts."""

import json
import warnings

import numpy as np
import pandas as pd
import pytest

from harness.figures import RUN_FIGURES, binned, describe_config, load_errors, write_run_figures
from harness.io.results import CsvStream
from harness.plots import ccdf_points, error_ccdf, text_support

SCENARIO = {"name": "東京 rush", "simulation": {"seed": 3}, "radar": {"max_range_m": 50.0},
            "localizer": {"estimator": "nomp", "grid": None, "association": "hungarian", "fusion": "covariance"},
            "link_budget": {"snr_mono_db": 20.0, "snr_bi_db": 25.0},
            "pairing": {"policy": "nearest", "comm_range_m": 100.0}}


def fake_run(path, rng, *, frames=200, crb=True, misses=True, max_targets=5):
    """A run folder with targets/frames tables as harness run writes them (random values)."""
    t_rows, f_rows = [], []
    for i in range(frames):
        time_s, ego = 0.5 * (i // 4), f"e{i % 4}"
        k = int(rng.integers(0, max_targets + 1))
        f_rows.append({"time_s": time_s, "ego_id": ego, "coop_id": "c", "status": "ok" if k else "no_targets",
                       "num_targets": k, "num_mono": k, "num_bi": k})
        for j in range(k):
            r = rng.uniform(1, 50)
            for m, s in (("mono", 0.02), ("bi", 0.01), ("coop", 0.008)):
                err = s * r / 10 * rng.lognormal(0, 1)
                if misses and rng.random() < 0.02:
                    err = np.nan
                row = {"time_s": time_s, "ego_id": ego, "target_id": f"v{j}", "method": m, "err_m": err,
                       "range_m": r}
                if crb:
                    row.update(crb_mono_m=0.01 * r / 10, crb_bi_m=0.005 * r / 10, crb_coop_m=0.004 * r / 10)
                t_rows.append(row)
    t = pd.DataFrame(t_rows, columns=["time_s", "ego_id", "target_id", "method", "err_m", "range_m",
                                      *(["crb_mono_m", "crb_bi_m", "crb_coop_m"] if crb else [])])
    f = pd.DataFrame(f_rows)
    path.mkdir(parents=True, exist_ok=True)
    with CsvStream(path / "targets.csv", t.columns) as w:
        w.write({c: t[c].to_numpy() for c in t.columns})
    with CsvStream(path / "frames.csv", f.columns) as w:
        w.write({c: f[c].to_numpy() for c in f.columns})
    (path / "manifest.json").write_text(json.dumps({"scenario": SCENARIO}))
    return t, f


def test_binned_equals_pandas(tmp_path, rng):
    t, f = fake_run(tmp_path, rng)
    e = load_errors(tmp_path, chunk_rows=97)  # chunks split frames: the result must not depend on it
    t = t[t.err_m.notna()].merge(f[["time_s", "ego_id", "num_targets"]], on=["time_s", "ego_id"])
    assert len(e.err_m) == len(t)
    got = binned(e, e.num_targets.astype(float), name="num_targets").set_index(["num_targets", "method"])
    g = t.groupby(["num_targets", "method"]).err_m
    want = pd.DataFrame({"rmse_m": g.apply(lambda x: np.sqrt(np.mean(x ** 2))), "median_m": g.median(),
                         "targets": g.size()})
    want.index = want.index.set_levels(want.index.levels[0].astype(float), level=0)
    joined = got.merge(want, left_index=True, right_index=True, how="outer", suffixes=("", "_pd"))
    assert len(joined) == len(want) == len(got)
    # float32 storage: relative 1e-6
    np.testing.assert_allclose(joined.rmse_m, joined.rmse_m_pd, rtol=1e-6)
    np.testing.assert_allclose(joined.median_m, joined.median_m_pd, rtol=1e-6)
    assert (joined.targets == joined.targets_pd).all()
    crb = t.assign(crb=np.select([t.method == "mono", t.method == "bi"], [t.crb_mono_m, t.crb_bi_m], t.crb_coop_m))
    np.testing.assert_allclose(got.crb_median_m, crb.groupby(["num_targets", "method"]).crb.median()
                               .reindex(got.index, level=None).to_numpy(), rtol=1e-6)


def test_figures_written_without_optional_columns(tmp_path, rng):
    fake_run(tmp_path, rng, crb=False, misses=False)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no glyph warnings for the CJK scenario name, none else
        written = write_run_figures(tmp_path, time_bin_s=5.0)
    assert [p.name for p in written] == list(RUN_FIGURES)
    for p in written:
        assert p.stat().st_size > 10_000, p


def test_figures_of_a_run_without_targets_draw_no_warnings(tmp_path, rng):
    """Nothing in view all run: no curves, so no legend (matplotlib warns of an empty one)."""
    fake_run(tmp_path, rng, frames=20, max_targets=0)
    assert len(load_errors(tmp_path).err_m) == 0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        written = write_run_figures(tmp_path, time_bin_s=5.0)
    assert [p.name for p in written] == list(RUN_FIGURES)


def test_ccdf_points_tail():
    e = np.r_[np.arange(1.0, 100_001.0), np.nan]
    x, p = ccdf_points(e)
    assert p[0] == 1.0 and p[-1] == pytest.approx(1e-5)  # every error from the smallest to the largest
    assert x[-1] == 100_000.0 and x[0] == 1.0
    assert np.all(np.diff(x) > 0) and np.all(np.diff(p) < 0)
    # the tail is sampled: at least 100 points above the 99.9th percentile (linear spacing gives 2)
    assert np.sum(p <= 1e-3) >= 100
    # each point is the exact empirical fraction of errors >= x
    np.testing.assert_allclose(p, [(e[np.isfinite(e)] >= v).mean() for v in x])
    assert len(x) <= 4000


def test_text_support_covers_or_escapes():
    families, clean = text_support("東京 rush hour", "Ελλάδα")
    assert families[0] == "DejaVu Sans"
    out = clean("東京 rush hour")
    assert "rush hour" in out
    # either a fallback font draws the ideographs, or they are written as code points
    assert ("東京" in out) == (len(families) > 1) or "U+6771" in out
    assert clean("Ελλάδα") == "Ελλάδα"  # the base font has Greek


def test_ccdf_no_glyph_warnings(tmp_path):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        error_ccdf(tmp_path / "c.png", {"mono": np.geomspace(1e-3, 1, 100)}, title="渋谷 seed 1", subtitle="x")
    assert (tmp_path / "c.png").stat().st_size > 0


def test_describe_config_uses_present_fields():
    s = describe_config(SCENARIO)
    assert "nomp" in s and "hungarian / covariance" in s and "SNR mono 20 dB, bi 25 dB" in s
    assert "known target count" in s and "1 cooperator" in s
    s = describe_config({**SCENARIO, "detection": {"method": "cfar", "pfa": 1e-4},
                         "pairing": {"policy": "nearest", "comm_range_m": 100.0, "num_coops": 3}})
    assert "detection cfar (pfa=0.0001)" in s and "3 cooperators" in s
    s = describe_config({**SCENARIO, "localizer": {**SCENARIO["localizer"], "cooperative": "direct",
                                                   "detection": "cfar", "pfa": 0.001},
                         "link_budget": {"snr_mono_db": 20.0, "snr_bi_db": 25.0, "rcs_model": "swerling1"},
                         "scene": {"occlusion": True}})
    assert "coop direct" in s and "hungarian" not in s and "detection cfar (pfa=0.001)" in s
    assert "RCS swerling1" in s and "· occlusion ·" in s
    s = describe_config({**SCENARIO, "localizer": {**SCENARIO["localizer"], "cooperative": "two_step",
                                                   "detection": "known"}})
    assert "coop two-step: hungarian / covariance" in s and "known target count" in s


def test_replot_cli(tmp_path, rng, capsys):
    from harness.cli import main

    fake_run(tmp_path / "run", rng, frames=40)
    assert main(["replot", str(tmp_path / "run"), "--time-bin", "2"]) == 0
    assert all((tmp_path / "run" / n).is_file() for n in RUN_FIGURES)
    (tmp_path / "half").mkdir()
    assert main(["replot", str(tmp_path / "half")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "manifest.json missing" in err[0]
    assert not list((tmp_path / "half").iterdir())  # nothing written
    # damaged tables and manifests: one line naming the file and the key, not a traceback
    run = tmp_path / "run"
    before = {p.name: p.stat().st_mtime_ns for p in run.iterdir()}
    for name, text, needle in (("targets.csv", "time_s,ego\n1,", "targets.csv: ego_id: column missing"),
                               ("targets.csv", b"\xff\xfe\x00junk", "targets.csv: not a readable table"),
                               ("frames.csv", "time_s\n1\n", "frames.csv: ego_id: column missing"),
                               ("manifest.json", '{"scenario": [1]}', "manifest.json: scenario: expected")):
        keep = (run / name).read_bytes()
        (run / name).write_bytes(text if isinstance(text, bytes) else text.encode())
        assert main(["replot", str(run)]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and needle in err[0], (name, err)
        (run / name).write_bytes(keep)
        before[name] = (run / name).stat().st_mtime_ns
    assert {p.name: p.stat().st_mtime_ns for p in run.iterdir()} == before  # no figure redrawn

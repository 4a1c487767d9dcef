"""`harness run` end to end on a small grid scenario (SUMO in the loop)."""

import json
import subprocess

import numpy as np
import pandas as pd
import pytest

from harness.cli import main
from harness.io.results import FRAME_COLUMNS, TARGET_COLUMNS, summarize, timeseries
from harness.sim.nets import REPO_ROOT, sumo_binary
from sumo_fcd import read_fcd

pytestmark = pytest.mark.slow

SMALL = f"""\
name: small
network: {REPO_ROOT / 'sumo_nets' / 'grid.net.xml'}
demand: {{period_s: 0.4}}
simulation: {{duration_s: 40, step_length_s: 0.1, frame_interval_s: 1.0, warmup_s: 15, seed: 4}}
pairing: {{max_egos: 6}}
"""


@pytest.fixture(scope="module")
def small_run(tmp_path_factory):
    d = tmp_path_factory.mktemp("small")
    (d / "small.yaml").write_text(SMALL)
    assert main(["run", str(d / "small.yaml"), "--out", str(d / "run"), "--quiet", "--time-bin", "5"]) == 0
    return d


def test_outputs_complete(small_run):
    out = small_run / "run"
    for name in ("targets.csv", "frames.csv", "summary.csv", "timeseries.csv", "error_over_time.png",
                 "error_ccdf.png", "error_vs_range.png", "error_vs_targets.png", "manifest.json", "sumo/run.sumocfg"):
        assert (out / name).stat().st_size > 0, name
    t = pd.read_csv(out / "targets.csv")
    assert tuple(t.columns) == TARGET_COLUMNS and len(t) > 0
    assert set(t.method) == {"mono", "bi", "coop"}
    f = pd.read_csv(out / "frames.csv", keep_default_na=False)
    assert tuple(f.columns) == FRAME_COLUMNS
    m = json.loads((out / "manifest.json").read_text())
    assert m["counts"]["frames"] == len(f)  # every frame recorded, with or without targets
    assert {"sumo", "numpy", "coop-radar-harness"} <= set(m["versions"])
    assert len(m["scenario_hash"]) == 64 and m["seed"] == 4
    assert {"sumo", "frames", "radar", "localization", "writing"} <= set(m["profile_s"])
    s = pd.read_csv(out / "summary.csv")
    assert list(s.method) == ["mono", "bi", "coop"]
    # the streamed statistics equal those recomputed from the written file (9 printed digits)
    again = summarize(out / "targets.csv", ["mono", "bi", "coop"])
    common = list(again.columns[1:])  # association_correct needs both systems' estimates: not in the file
    np.testing.assert_allclose(s[common].to_numpy(float), again[common].to_numpy(float), rtol=1e-7)
    np.testing.assert_allclose(pd.read_csv(out / "timeseries.csv").iloc[:, 2:].to_numpy(float),
                               timeseries(out / "targets.csv", bin_s=5).iloc[:, 2:].to_numpy(float), rtol=1e-7)
    # the paired gains: over the targets both methods localized, from the rows themselves
    key = ["time_s", "ego_id", "target_id"]
    for ref in ("mono", "bi"):
        both = t[t.method == "coop"].merge(t[t.method == ref], on=key, suffixes=("", "_ref")).dropna(
            subset=["err_m", "err_m_ref"])
        want = np.sqrt((both.err_m_ref ** 2).mean() / (both.err_m ** 2).mean())
        np.testing.assert_allclose(s.set_index("method").loc["coop", f"gain_vs_{ref}"], want, rtol=1e-6)
        np.testing.assert_allclose(s.set_index("method").loc[ref, f"gain_vs_{ref}"], 1.0, rtol=1e-12)
    # summary counts equal the rows of targets.csv
    assert s.set_index("method")["targets"].to_dict() == t.groupby("method").err_m.count().to_dict()
    ts = pd.read_csv(out / "timeseries.csv")
    assert ts.targets.sum() == t.err_m.notna().sum()
    # frames without a cooperator have mono rows only
    no_coop = f[f.coop_id == ""]
    if len(no_coop):
        rows = t.merge(no_coop[["time_s", "ego_id"]], on=["time_s", "ego_id"])
        assert set(rows.method) <= {"mono"}


def test_targets_are_in_view(small_run):
    t = pd.read_csv(small_run / "run" / "targets.csv")
    t = t[t.outcome != "false"]  # false estimates have no true target
    assert len(t) > 10
    assert (t.range_m <= 50.0 + 1e-9).all() and (t.range_m >= 1.0).all()
    d = np.hypot(t.true_x_m - t.ego_x_m, t.true_y_m - t.ego_y_m)
    np.testing.assert_allclose(d, t.range_m, rtol=1e-7, atol=1e-5)  # CSV keeps 9 digits


def test_ego_positions_match_plain_sumo(small_run, tmp_path):
    run = small_run / "run"
    fcd_file = tmp_path / "fcd.xml"
    subprocess.run([sumo_binary("sumo"), "-c", str(run / "sumo" / "run.sumocfg"), "--fcd-output", str(fcd_file),
                    "--precision", "6"], check=True, capture_output=True)
    fcd = read_fcd(fcd_file)
    t = pd.read_csv(run / "targets.csv", dtype={"ego_id": str}).drop_duplicates(["time_s", "ego_id"])
    assert len(t) > 10
    for row in t.itertuples():
        x, y, _ = fcd[round(row.time_s, 6)][row.ego_id]
        assert abs(row.ego_x_m - x) < 2e-6 and abs(row.ego_y_m - y) < 2e-6  # fcd --precision 6


def test_same_seed_same_bytes(small_run, capsys):
    # (without --quiet, so it also reports where the time went, from the manifest)
    again = small_run / "again"
    assert main(["run", str(small_run / "small.yaml"), "--out", str(again), "--time-bin", "5"]) == 0
    for name in ("targets.csv", "frames.csv", "summary.csv", "timeseries.csv", "vehicles.npz"):
        assert (again / name).read_bytes() == (small_run / "run" / name).read_bytes(), name
    out = capsys.readouterr().out
    prof = json.loads((again / "manifest.json").read_text())["profile_s"]
    m = json.loads((again / "manifest.json").read_text())
    line = next(x for x in out.splitlines() if x.startswith("time in s"))
    assert line.startswith(f"time in s (wall {m['wall_s']:.1f}): sumo {prof['sumo']:.1f} (")
    for key, label in (("localization", "localization"), ("writing", "writing"), ("frames", "frames")):
        assert f"{label} {prof[key]:.1f} (" in line
    assert f"wall / sumo {m['wall_s'] / prof['sumo']:.2f}" in out
    assert out.index("time in s") > out.index("coop")  # after the summary table


def test_parquet_holds_the_csv_values(small_run):
    """--format both: the Parquet tables hold the CSV's values (to its 9 printed digits), and
    writing them (pyarrow in the SUMO process) leaves targets.csv byte for byte the same."""
    import pyarrow.parquet as pq

    from harness.io.tables import STRING_COLUMNS

    pq_run = small_run / "pq"
    assert main(["run", str(small_run / "small.yaml"), "--out", str(pq_run), "--quiet", "--time-bin", "5",
                 "--format", "both"]) == 0
    for name in ("targets.csv", "frames.csv", "summary.csv"):
        assert (pq_run / name).read_bytes() == (small_run / "run" / name).read_bytes(), name
    for name, columns in (("targets", TARGET_COLUMNS), ("frames", FRAME_COLUMNS)):
        strings = {c: str for c in columns if c in STRING_COLUMNS}
        c = pd.read_csv(pq_run / f"{name}.csv", dtype=strings, keep_default_na=False,
                        na_values={k: [""] for k in columns if k not in STRING_COLUMNS})
        p = pq.read_table(pq_run / f"{name}.parquet").to_pandas()
        assert tuple(p.columns) == columns and len(p) == len(c) > 0
        for col in columns:
            if col in strings:
                assert (p[col] == c[col]).all(), col
            else:
                np.testing.assert_allclose(p[col].to_numpy(float), c[col].to_numpy(float), rtol=5e-9, atol=0,
                                           equal_nan=True, err_msg=col)
    m = json.loads((pq_run / "manifest.json").read_text())
    assert set(m["table_bytes"]) == {"csv", "parquet"} and m["table_bytes"]["parquet"] > 0


def test_show_frames_and_animation(small_run, capsys):
    from PIL import Image

    from harness.io.vehicles import read_vehicles

    run = small_run / "run"
    track = read_vehicles(run / "vehicles.npz")
    f = pd.read_csv(run / "frames.csv", dtype={"ego_id": str, "coop_id": str}, keep_default_na=False)
    assert np.array_equal(track.time_s, np.unique(f.time_s))  # every frame time recorded
    for t, ego in f[["time_s", "ego_id"]].drop_duplicates().itertuples(index=False):
        assert ego in track.at(t)[0]  # every ego's footprint is in its frame
    assert main(["show", str(run)]) == 0  # the worst frame, no options
    out = capsys.readouterr().out
    assert "wrote" in out and (run / "show").is_dir() and len(list((run / "show").glob("*.png"))) == 1
    row = f[f.status == "ok"].iloc[0]
    png = small_run / "named.png"
    assert main(["show", str(run), "--time", str(row.time_s), "--ego", row.ego_id, "--out", str(png)]) == 0
    assert Image.open(png).size[0] > 800
    ego = f.ego_id.value_counts().index[0]
    times = f[f.ego_id == ego].time_s
    gif = small_run / "anim.gif"
    assert main(["show", str(run), "--ego", ego, "--animate", str(times.min()), str(times.max()),
                 "--out", str(gif)]) == 0
    im = Image.open(gif)
    assert im.format == "GIF" and im.n_frames == len(times)


@pytest.mark.parametrize(
    "yaml_text, needle",
    [
        ("network: nowhere.net.xml\n", "network"),
        ("network: sumo_nets/grid.net.xml\nsimulation: {duration_s: -5}\n", "simulation.duration_s"),
        ("network: sumo_nets/grid.net.xml\nlocalizer: {estimator: music}\n", "localizer.estimator"),
        ("network: sumo_nets/grid.net.xml\nradar: {colour: red}\n", "radar.colour"),
    ],
)
def test_bad_scenario_writes_nothing(tmp_path, capsys, yaml_text, needle):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml_text)
    out = tmp_path / "out"
    assert main(["run", str(path), "--out", str(out), "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and str(path) in err and needle in err, err
    assert not out.exists()


def test_inputs_sumo_refuses_at_start_give_one_line_and_leave_nothing(tmp_path, capsys):
    """A route file that passes the checks (its edges are in the network) but names a route
    that does not exist: SUMO refuses it when it starts, which is bad input (exit 2, one line),
    not a traceback, and the run folder is not created."""
    (tmp_path / "bad.rou.xml").write_text('<routes><vehicle id="v" depart="0" route="nope"/></routes>')
    path = tmp_path / "bad.yaml"
    path.write_text(SMALL.replace("demand: {period_s: 0.4}", "demand: {kind: routes, route_files: [bad.rou.xml]}"))
    out = tmp_path / "run"
    assert main(["run", str(path), "--out", str(out), "--quiet", "--workers", "1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    mine = [line for line in err if line.startswith("harness:")]
    assert len(mine) == 1 and "SUMO refused" in mine[0] and "'nope'" in mine[0], err
    assert "Traceback" not in "\n".join(err) and not out.exists()


def test_a_run_without_frames_says_so(tmp_path, capsys):
    """No trip is as long as the minimum distance asked: no vehicle, no frame; the run completes
    and says why its tables are empty."""
    path = tmp_path / "empty.yaml"
    # few trips: randomTrips tries each many times before it gives up on it
    path.write_text(SMALL.replace("demand: {period_s: 0.4}", "demand: {period_s: 4.0, min_distance_m: 1.0e6}"))
    assert main(["run", str(path), "--out", str(tmp_path / "run"), "--quiet", "--workers", "1"]) == 0
    assert len(pd.read_csv(tmp_path / "run" / "frames.csv")) == 0
    assert "warning: the run made no radar frame" in capsys.readouterr().err


def test_a_run_with_nothing_in_view_warns_nothing(tmp_path, capsys):
    """Targets only between 0.5 and 0.6 m: every frame is empty, the run still completes,
    and its figures (no curves, so no legends) raise no warning of any kind."""
    import warnings

    path = tmp_path / "none.yaml"
    path.write_text(SMALL.replace("duration_s: 40", "duration_s: 18") + "radar: {max_range_m: 0.6, min_range_m: 0.5}\n")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert main(["run", str(path), "--out", str(tmp_path / "run"), "--quiet", "--workers", "1"]) == 0
    frames = pd.read_csv(tmp_path / "run" / "frames.csv")
    assert len(frames) > 0 and (frames["num_targets"] == 0).all()
    assert "Warning" not in capsys.readouterr().err


def test_a_run_whose_methods_detect_nothing_scores_every_target_a_miss(tmp_path):
    """Targets in view but 40 dB below the noise: no method detects anything in any frame (a
    chunk whose estimates have no column at all), and every true target is a miss."""
    path = tmp_path / "blind.yaml"
    path.write_text(SMALL.replace("duration_s: 40", "duration_s: 20")
                    + "link_budget: {snr_mono_db: -40, snr_bi_db: -40}\n")
    assert main(["run", str(path), "--out", str(tmp_path / "run"), "--quiet", "--workers", "1"]) == 0
    t = pd.read_csv(tmp_path / "run" / "targets.csv", dtype={"ego_id": str, "target_id": str})
    g = pd.read_csv(tmp_path / "run" / "gospa.csv", dtype={"ego_id": str})
    assert len(t) > 0 and (g.num_true > 0).any()
    # pfa 1e-3 per frame: a false estimate or two may appear in a run of ~100 frames, no hit
    assert (t.outcome != "hit").all() and (t.outcome == "miss").sum() == g.num_true.sum()
    assert t.loc[t.outcome == "miss", ["est_x_m", "est_y_m", "err_m"]].isna().all().all()


def test_interrupted_run_exits_130_and_leaves_no_results(tmp_path, capsys, monkeypatch):
    import harness.run

    real, calls = harness.run.start_frames, []

    def interrupt_second_chunk(*args, **kwargs):
        calls.append(1)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return real(*args, **kwargs)

    monkeypatch.setattr(harness.run, "start_frames", interrupt_second_chunk)
    (tmp_path / "small.yaml").write_text(SMALL)
    out = tmp_path / "run"
    # 100-frame chunks: the second chunk's localization is interrupted, after rows were streamed
    monkeypatch.setattr(harness.run.run_scenario, "__kwdefaults__",
                        {**harness.run.run_scenario.__kwdefaults__, "chunk_frames": 100})
    assert main(["run", str(tmp_path / "small.yaml"), "--out", str(out), "--quiet"]) == 130
    assert len(calls) == 2
    err = capsys.readouterr().err
    assert "interrupted" in err and "Traceback" not in err
    left = sorted(p.name for p in out.iterdir() if p.is_file()) if out.exists() else []
    assert left == [], left  # no partial or half-written result files


def test_dead_worker_gives_one_line_and_exit_1(tmp_path, capsys, monkeypatch):
    # A worker killed mid-run (by the OOM killer, say) breaks the pool; what the user sees is
    # one line, not the pool's traceback. (Killing a real worker: the same BrokenProcessPool.)
    from concurrent.futures.process import BrokenProcessPool

    import harness.run

    def broken(*args, **kwargs):
        raise BrokenProcessPool("A process in the process pool was terminated abruptly")

    monkeypatch.setattr(harness.run, "run_scenario", broken)
    (tmp_path / "small.yaml").write_text(SMALL)
    assert main(["run", str(tmp_path / "small.yaml"), "--out", str(tmp_path / "run"), "--quiet"]) == 1
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "worker process died" in err and "Traceback" not in err, err


@pytest.fixture(scope="module")
def cfar_run(small_run):
    out = small_run / "cfar"
    # No echo from beyond the targets (radar.max_echo_range_m = max_range_m): a frame with no
    # target in view is then noise alone, which test_cfar_outcome_rows_add_up's last check is about.
    assert main(["run", str(small_run / "small.yaml"), "--out", str(out), "--quiet", "--set",
                 "localizer.detection=cfar", "--set", "radar.max_echo_range_m=50"]) == 0
    return out


def test_cfar_outcome_rows_add_up(cfar_run):
    """With detection: cfar, targets.csv's outcome rows and gospa.csv's counts agree frame by frame."""
    out = cfar_run
    t = pd.read_csv(out / "targets.csv", dtype={"ego_id": str, "target_id": str})
    g = pd.read_csv(out / "gospa.csv", dtype={"ego_id": str})
    assert set(t.outcome) <= {"hit", "miss", "false"}
    assert (g.hits + g.missed == g.num_true).all() and (g.hits + g.false == g.num_est).all()
    c = t.groupby(["time_s", "ego_id", "method", "outcome"]).size().unstack(fill_value=0)
    m = g.set_index(["time_s", "ego_id", "method"])
    m = m[m.num_true + m.num_est > 0]
    c = c.reindex(m.index, fill_value=0)
    for col in ("hit", "miss", "false"):
        if col not in c:
            c[col] = 0
    np.testing.assert_array_equal(c["hit"], m.hits)
    np.testing.assert_array_equal(c["miss"], m.missed)
    np.testing.assert_array_equal(c["false"], m["false"])
    # the rows say what they are: a miss has no estimate, a false no truth, neither an error
    assert t[t.outcome == "miss"][["est_x_m", "err_m"]].isna().all().all()
    assert t[t.outcome == "false"][["true_x_m", "err_m"]].isna().all().all()
    assert t[t.outcome == "false"].target_id.isna().all()
    assert t[t.outcome == "hit"].err_m.lt(2.0).all()
    np.testing.assert_allclose(g.gospa_m ** 2, g.localisation_m2 + g.c_m ** 2 / 2 * (g.missed + g.false))
    # most frames have no target in view; each system searches them all, and stays silent in nearly all
    quiet = g[(g.num_true == 0)]
    assert len(quiet) > 0 and (quiet.num_est == 0).mean() > 0.98
    s = pd.read_csv(out / "summary.csv")
    assert {"pd", "false_per_frame", "gospa_mean_m"} <= set(s.columns)


def test_every_method_is_scored_on_the_scene_and_within_the_gate(cfar_run, small_run):
    """metrics.truth: scene gives mono, bi and coop the same true targets per frame; view gives bi its own
    (both legs clear), never more; no estimate lies beyond max_range_m + guard_m; the relative GOSPA is filled."""
    g = pd.read_csv(cfar_run / "gospa.csv", dtype={"ego_id": str})
    n = g.pivot_table(index=["time_s", "ego_id"], columns="method", values="num_true").dropna()
    assert len(n) > 0 and (n.bi == n.coop).all() and (n.mono == n.coop).all()
    assert g.gospa_rel_m.notna().all() and (g.gospa_rel_m >= 0).all()
    t = pd.read_csv(cfar_run / "targets.csv", dtype={"ego_id": str, "target_id": str})
    est = t[t.outcome != "miss"]
    # the gate is taken from the ego's reported position: 0.1 m per axis (default pose), so 1 m is > 7 sigma
    assert (np.hypot(est.est_x_m - est.ego_x_m, est.est_y_m - est.ego_y_m) <= 50.0 + 1.0 + 1.0).all()
    view = small_run / "cfar_view"
    assert main(["run", str(small_run / "small.yaml"), "--out", str(view), "--quiet", "--set",
                 "localizer.detection=cfar", "--set", "radar.max_echo_range_m=50", "--set", "metrics.truth=view"]) == 0
    v = pd.read_csv(view / "gospa.csv", dtype={"ego_id": str})
    nv = v.pivot_table(index=["time_s", "ego_id"], columns="method", values="num_true").dropna()
    assert (nv.bi <= nv.coop).all() and (nv.bi < nv.coop).any()  # this scene has blocked cooperator legs
    assert (nv.coop == n.coop.reindex(nv.index)).all()
    # the same estimates, scored on fewer targets: bi's misses can only fall
    assert v[v.method == "bi"].missed.sum() <= g[g.method == "bi"].missed.sum()



def test_association_correctness_is_reported_with_detected_counts(tmp_path):
    """Two-step coop under CFAR (the default detection): the share of fused pairs whose two
    estimates are hits of one true target is in summary.csv (it was NaN: only the known-count
    path counted it). On this sparse grid scene wrong pairs are rare (1.0 at 40 s, 0.96 at
    120 s when measured): at least 0.8. The single systems and the direct estimator have
    no association: NaN."""
    path = tmp_path / "two.yaml"
    path.write_text(SMALL + "localizer: {cooperative: two_step}\n")
    assert main(["run", str(path), "--out", str(tmp_path / "run"), "--quiet", "--workers", "1"]) == 0
    s = pd.read_csv(tmp_path / "run" / "summary.csv").set_index("method").association_correct
    assert 0.8 <= s["coop"] <= 1.0 and s[["mono", "bi"]].isna().all(), s

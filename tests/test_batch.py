"""`harness batch`: planning and its errors, resumable atomic runs, local pool vs Dask cluster."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy import stats

import harness
from harness.batch import (
    BATCH_COLUMNS, RUN_OUTPUTS, _commit, _lock_dir, _remove_stale, aggregate, check_single_threaded,
    expand_overrides, parse_seeds, plan_batch,
)
from harness.cli import main
from harness.errors import UserError
from harness.sim.nets import REPO_ROOT

ROOT = Path(harness.__file__).resolve().parent.parent
# Tiny scenarios (30 s simulated, frames from 10 s, 4 egos): ~2 s of SUMO and localization each.
TINY = """\
name: {name}
network: {net}
demand: {{period_s: 0.5}}
simulation: {{duration_s: 30, step_length_s: 0.1, frame_interval_s: 1.0, warmup_s: 10}}
pairing: {{max_egos: 4}}
"""
GRID = REPO_ROOT / "sumo_nets" / "grid.net.xml"
SPIDER = REPO_ROOT / "sumo_nets" / "spider.net.xml"


def _env():
    return {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}


@pytest.fixture(scope="module")
def scenarios(tmp_path_factory):
    d = tmp_path_factory.mktemp("scenarios")
    (d / "grid.yaml").write_text(TINY.format(name="tgrid", net=GRID))
    (d / "spider.yaml").write_text(TINY.format(name="tspider", net=SPIDER))
    return [d / "grid.yaml", d / "spider.yaml"]


def _run_dirs(out: Path) -> dict[str, Path]:
    """scenario/folder -> path of every entry inside the scenario folders (partials included)."""
    return {f"{s.name}/{r.name}": r for s in out.iterdir() if s.is_dir() for r in s.iterdir()}


def _targets(out: Path) -> dict[str, bytes]:
    return {k: (p / "targets.csv").read_bytes() for k, p in _run_dirs(out).items()}


# --------------------------------------------------------------------------------------
# Planning (no SUMO)


def test_parse_seeds():
    assert parse_seeds("1-3,7") == [1, 2, 3, 7]
    assert parse_seeds("5,5,2") == [5, 2]
    for bad in ("1-x", "3-1", "", "-2"):
        with pytest.raises(UserError, match="--seeds"):
            parse_seeds(bad)


def test_expand_overrides_sweeps_lists_but_not_list_fields():
    assert expand_overrides(["pairing.comm_range_m=[50, 100]", "localizer.estimator=fft"]) == [
        ("pairing.comm_range_m=50", "localizer.estimator=fft"),
        ("pairing.comm_range_m=100", "localizer.estimator=fft")]
    assert expand_overrides(["localizer.grid=[128, 32]"]) == [("localizer.grid=[128, 32]",)]
    assert expand_overrides(["localizer.grid=[[64, 16], [128, 32]]"]) == [
        ("localizer.grid=[64, 16]",), ("localizer.grid=[128, 32]",)]
    assert expand_overrides(["localizer.estimator=[fft, nomp]", "pairing.max_egos=[1,2]"]) == [
        ("localizer.estimator=fft", "pairing.max_egos=1"), ("localizer.estimator=fft", "pairing.max_egos=2"),
        ("localizer.estimator=nomp", "pairing.max_egos=1"), ("localizer.estimator=nomp", "pairing.max_egos=2")]
    with pytest.raises(UserError, match="sweeps over nothing"):
        expand_overrides(["pairing.max_egos=[]"])


def test_plan_folders_hash_seed_and_overrides(scenarios, tmp_path):
    jobs = plan_batch(scenarios, out=tmp_path / "o", seeds=[1, 2], overrides=["pairing.comm_range_m=[50,100]"])
    assert len(jobs) == 2 * 2 * 2 and not (tmp_path / "o").exists()
    assert len({j.run_dir for j in jobs}) == 8
    for j in jobs:
        assert j.run_dir == (tmp_path / "o" / j.scenario.name / f"seed{j.seed}-{j.scenario_hash[:12]}").resolve()
        assert j.scenario.simulation.seed == j.seed
    assert {j.overrides for j in jobs} == {("pairing.comm_range_m=50",), ("pairing.comm_range_m=100",)}
    # the same configuration twice is one run
    assert len(plan_batch([scenarios[0], scenarios[0]], out=tmp_path, seeds=[1, 1])) == 1


def test_aggregate_is_a_log_scale_t_interval_over_seeds():
    rmse = np.array([1.0, 2.0, 4.0])
    table = pd.DataFrame({"scenario": "s", "overrides": "", "status": ["done", "skipped", "done", "failed"],
                          "method": "coop", "rmse_m": [*rmse, np.nan], "gain_vs_mono": [1.5, 1.5, 1.5, np.nan]})
    row = aggregate(table).iloc[0]
    m, se = 7 / 3, rmse.std(ddof=1) / np.sqrt(3)
    f = np.exp(stats.t.ppf(0.975, 2) * se / m)
    assert row.runs == 3
    np.testing.assert_allclose([row.rmse_m, row.rmse_lo, row.rmse_hi], [m, m / f, m * f])
    np.testing.assert_allclose([row.gain, row.gain_lo, row.gain_hi], 1.5)


def test_interval_of_two_spread_seeds_stays_positive_and_is_the_t_interval_when_tight():
    # two seeds, a factor 10 apart: the plain t-interval (12.7 x the half range) goes below zero
    wide = pd.DataFrame({"scenario": "s", "overrides": "", "status": "done", "method": "coop",
                         "rmse_m": [0.1, 1.0], "gain_vs_mono": [0.5, 3.0]})
    row = aggregate(wide).iloc[0]
    plain_lo = 0.55 - stats.t.ppf(0.975, 1) * 0.45
    assert plain_lo < 0 < row.rmse_lo < row.rmse_m < row.rmse_hi and 0 < row.gain_lo
    # a spread of 1 % of the mean: first-order equal to m +- t se (second order: (t se / m)^2 / 2)
    x = 1.0 + 0.01 * np.array([-1.0, 0.0, 1.0, 0.5, -0.5])
    tight = wide.iloc[:1].merge(pd.DataFrame({"rmse_m": x}), how="cross", suffixes=("_", ""))
    row = aggregate(tight).iloc[0]
    h = stats.t.ppf(0.975, 4) * x.std(ddof=1) / np.sqrt(5)
    np.testing.assert_allclose([row.rmse_lo, row.rmse_hi], [x.mean() - h, x.mean() + h], rtol=h**2)


BAD_FILES = [
    ("network: [unclosed\n", [], "YAML syntax error"),
    (f"network: {GRID}\nradar: {{colour: red}}\n", [], "radar.colour: unknown key"),
    (f"network: {GRID}\nsimulation: {{duration_s: long}}\n", [], "simulation.duration_s: expected a number"),
    (f"network: {GRID}\nsimulation: {{duration_s: -5}}\n", [], "simulation.duration_s: must be > 0"),
    ("network: nowhere.net.xml\n", [], "network.file"),
    (f"network: {GRID}\nlocalizer: {{estimator: music}}\n", [], "localizer.estimator: unknown"),
]
BAD_OVERRIDES = [
    (["--set", "radar.colour=red"], "radar.colour: override 'radar.colour=red' names no field"),
    (["--set", "pairing.comm_range_m=[50, -1]"], "pairing.comm_range_m: must be > 0, got -1.0 (from override"),
    (["--set", "radar.fov_deg=[1,"], "value is not YAML"),
    (["--set", "pairing.max_egos=[]"], "sweeps over nothing"),
    (["--seeds", "1-x"], "--seeds"),
    (["--workers", "0"], "--workers"),
    (["--scheduler", "tcp://127.0.0.1:1"], "--scheduler needs --executor dask"),
]


@pytest.mark.parametrize("yaml_text, args, needle", BAD_FILES + [(None, a, n) for a, n in BAD_OVERRIDES])
def test_malformed_inputs_exit_2_and_write_nothing(scenarios, tmp_path, capsys, yaml_text, args, needle):
    files = [str(scenarios[0])]  # a good file first: it must not run before the bad one is seen
    if yaml_text is not None:
        (tmp_path / "bad.yaml").write_text(yaml_text)
        files.append(str(tmp_path / "bad.yaml"))
    out = tmp_path / "out"
    assert main(["batch", *files, "--seeds", "1,2", "--out", str(out), "--quiet", *args]) == 2
    captured = capsys.readouterr()
    err = captured.err.strip()
    assert len(err.splitlines()) == 1 and needle in err, err
    assert err.startswith("harness: error: ") and captured.out == ""
    if yaml_text is not None:
        assert str(tmp_path / "bad.yaml") in err
    assert not out.exists()


def test_refuses_multithreaded_dask_cluster(scenarios, tmp_path, capsys):
    with pytest.raises(UserError, match="w2 runs 2 threads"):
        check_single_threaded({"w1": 1, "w2": 2})
    with pytest.raises(UserError, match="no workers"):
        check_single_threaded({})
    from distributed import LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None) as cluster:
        out = tmp_path / "out"
        assert main(["batch", str(scenarios[0]), "--executor", "dask", "--scheduler", cluster.scheduler_address,
                     "--out", str(out), "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "runs 2 threads" in err and "--nthreads 1" in err, err
    assert not out.exists()


def _fake_run(path: Path, scenario_hash: str) -> None:
    for name in RUN_OUTPUTS:
        (path / name).parent.mkdir(parents=True, exist_ok=True)
        (path / name).write_text("x")
    (path / "manifest.json").write_text(json.dumps({"scenario_hash": scenario_hash}))


def test_commit_first_one_wins_and_locked_partials_stay(tmp_path):
    final = tmp_path / "s" / "seed1-abc"
    mine, theirs = tmp_path / "s" / ".seed1-abc.partial-a", tmp_path / "s" / ".seed1-abc.partial-b"
    for p in (mine, theirs):
        p.mkdir(parents=True)
        _fake_run(p, "h")
    (mine / "targets.csv").write_text("mine")
    assert _commit(mine, final, "h") is True
    (theirs / "frames.csv").unlink()
    with pytest.raises(RuntimeError, match="missing frames.csv"):
        _commit(theirs, final, "h")  # an incomplete folder is never renamed into place
    _fake_run(theirs, "h")
    assert _commit(theirs, final, "h") is False  # the run exists: theirs is dropped, mine stays
    assert (final / "targets.csv").read_text() == "mine" and not theirs.exists()
    # a partial folder whose lock is held belongs to a live process: left alone
    live = tmp_path / "s" / ".seed1-abc.partial-c"
    live.mkdir()
    fd = _lock_dir(live, wait=False)
    try:
        _remove_stale(final)
        assert live.exists()
    finally:
        os.close(fd)
    _remove_stale(final)
    assert not live.exists() and final.exists()


# --------------------------------------------------------------------------------------
# Runs (SUMO)


@pytest.fixture(scope="module")
def local_batch(scenarios, tmp_path_factory):
    out = tmp_path_factory.mktemp("local") / "out"
    assert main(["batch", *map(str, scenarios), "--seeds", "1-2", "--workers", "2", "--out", str(out),
                 "--quiet"]) == 0
    return out


@pytest.mark.slow
def test_local_pool_batch(local_batch):
    dirs = _run_dirs(local_batch)
    assert len(dirs) == 4 and all(not k.split("/")[1].startswith(".") for k in dirs), sorted(dirs)
    for p in dirs.values():
        assert not [n for n in RUN_OUTPUTS if not (p / n).is_file()]
        m = json.loads((p / "manifest.json").read_text())
        assert p.name == f"seed{m['seed']}-{m['scenario_hash'][:12]}"
    t = pd.read_csv(local_batch / "batch_summary.csv", keep_default_na=False)
    assert tuple(t.columns) == BATCH_COLUMNS and len(t) == 4 * 3
    assert set(t.status) == {"done"} and set(t.error) == {""}
    assert sorted(set(t.run_dir)) == sorted(dirs)
    # the table's numbers are each run's summary.csv
    for run_dir, g in t.groupby("run_dir"):
        s = pd.read_csv(local_batch / run_dir / "summary.csv")
        np.testing.assert_allclose(g.rmse_m.astype(float), s.rmse_m, rtol=1e-5)
        assert list(g.targets) == list(s.targets)


@pytest.mark.slow
def test_batch_equals_plain_run(local_batch, scenarios, tmp_path):
    assert main(["run", str(scenarios[1]), "--seed", "2", "--out", str(tmp_path / "plain"), "--quiet"]) == 0
    (folder,) = (local_batch / "tspider").glob("seed2-*")
    assert (folder / "targets.csv").read_bytes() == (tmp_path / "plain" / "targets.csv").read_bytes()


@pytest.fixture
def dask_cluster(tmp_path):
    """A scheduler and two single-threaded workers, each its own process, on loopback."""
    sched_file = tmp_path / "scheduler.json"
    common = dict(cwd=tmp_path, env=_env(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    procs = [subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1",
                               "--port", "0", "--no-dashboard", "--scheduler-file", str(sched_file)], **common)]
    try:
        deadline = time.monotonic() + 60
        while not sched_file.is_file() and time.monotonic() < deadline:
            time.sleep(0.1)
        address = json.loads(sched_file.read_text())["address"]
        for _ in range(2):
            procs.append(subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", address,
                                           "--nthreads", "1", "--nworkers", "1", "--no-dashboard"], **common))
        from distributed import Client

        with Client(address, timeout="30s") as c:
            c.wait_for_workers(2, timeout=60)
            assert set(c.nthreads().values()) == {1}
        yield address
    finally:
        # workers first, then the scheduler (a worker that lost its scheduler retries for seconds)
        for group in (procs[1:], procs[:1]):
            for p in group:
                p.terminate()
            for p in group:
                try:
                    p.wait(timeout=20)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait()


@pytest.mark.slow
def test_dask_cluster_same_bytes_as_local_pool(local_batch, scenarios, dask_cluster, tmp_path):
    out = tmp_path / "dask"
    assert main(["batch", *map(str, scenarios), "--seeds", "1-2", "--executor", "dask",
                 "--scheduler", dask_cluster, "--out", str(out), "--quiet"]) == 0
    got, want = _targets(out), _targets(local_batch)
    assert sorted(got) == sorted(want) and len(got) == 4
    for k in want:
        assert got[k] == want[k], k
    t = pd.read_csv(out / "batch_summary.csv")
    assert set(t.status) == {"done"}


def _bad_network_scenarios(d: Path) -> list[Path]:
    """A network file that exists but is no SUMO network (one edge, one unrestricted lane, no
    junctions: it passes the preflight's checks), with random trips (randomTrips fails) and
    with a route file (libsumo dies with SIGSEGV on it, SUMO 1.28)."""
    (d / "bad.net.xml").write_text('<net><edge id="e"><lane id="e_0" length="10"/></edge></net>\n')
    (d / "bad.rou.xml").write_text('<routes><vehicle id="v" depart="0"><route edges="e"/></vehicle></routes>\n')
    (d / "trips.yaml").write_text(TINY.format(name="badtrips", net=d / "bad.net.xml"))
    (d / "routes.yaml").write_text(TINY.format(name="badroutes", net=d / "bad.net.xml")
                                   .replace("demand: {period_s: 0.5}", f"demand: {{kind: routes, route_files: "
                                                                       f"[{d / 'bad.rou.xml'}]}}"))
    return [d / "trips.yaml", d / "routes.yaml"]


@pytest.mark.slow
def test_failed_runs_are_recorded_and_the_rest_go_on(scenarios, tmp_path, capsys):
    bad = _bad_network_scenarios(tmp_path)
    out = tmp_path / "out"
    assert main(["batch", str(bad[0]), str(scenarios[0]), str(bad[1]), "--seeds", "3", "--workers", "2",
                 "--out", str(out), "--quiet"]) == 1
    t = pd.read_csv(out / "batch_summary.csv", keep_default_na=False)
    status = t.groupby("scenario").status.agg(set).to_dict()
    assert status == {"badtrips": {"failed"}, "tgrid": {"done"}, "badroutes": {"failed"}}
    err = t.groupby("scenario").error.first()
    assert "randomTrips.py failed" in err["badtrips"], err["badtrips"]
    assert "run process killed by SIGSEGV" in err["badroutes"], err["badroutes"]
    assert (t[t.status == "failed"].rmse_m == "").all()
    assert "failed: badtrips/seed3-" in capsys.readouterr().err
    # a failed run leaves no folder, partial or not
    assert sorted(_run_dirs(out)) == sorted(t[t.status == "done"].run_dir.unique())


@pytest.mark.slow
def test_sigkill_then_resume_completes_each_run_once(local_batch, scenarios, tmp_path):
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "harness.cli", "batch", *map(str, scenarios), "--seeds", "1-2", "--workers", "2",
           "--out", str(out), "--quiet"]
    proc = subprocess.Popen(cmd, env=_env(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 120
    finished = {}
    while not finished and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.05)
        if out.is_dir():
            finished = {k: p for k, p in _run_dirs(out).items() if not p.name.startswith(".")}
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    assert 1 <= len(finished) < 4, finished  # killed partway
    before = {k: ((p / "manifest.json").stat().st_ino, (p / "manifest.json").stat().st_mtime_ns, p.stat().st_ino)
              for k, p in finished.items()}

    assert subprocess.run(cmd, env=_env(), capture_output=True).returncode == 0
    dirs = _run_dirs(out)
    assert sorted(dirs) == sorted(_run_dirs(local_batch)), sorted(dirs)  # one folder per run, no partials
    for k, p in dirs.items():
        assert not [n for n in RUN_OUTPUTS if not (p / n).is_file()], k
    after = {k: ((p / "manifest.json").stat().st_ino, (p / "manifest.json").stat().st_mtime_ns, p.stat().st_ino)
             for k, p in finished.items()}
    assert after == before  # not recomputed
    t = pd.read_csv(out / "batch_summary.csv")
    status = t.drop_duplicates("run_dir").set_index("run_dir").status.to_dict()
    assert status == {k: "skipped" if k in finished else "done" for k in dirs}
    assert _targets(out) == _targets(local_batch)  # resumed or not, the same bytes


@pytest.mark.slow
def test_dask_local_cluster_started_by_the_batch(local_batch, scenarios, tmp_path):
    out = tmp_path / "lc"
    assert main(["batch", str(scenarios[0]), "--seeds", "1", "--executor", "dask", "--workers", "1",
                 "--out", str(out), "--quiet"]) == 0
    (key,) = _targets(out)
    assert _targets(out)[key] == _targets(local_batch)[key]

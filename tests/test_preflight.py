"""Bad input of every command: one line naming the file or option (and the key), exit 2, nothing written.

One test per row of issue 14's table (the signals are in test_signals.py), then the
"also seen" items: numbers such as 2e8, --workers, --version, file modes.
"""

import gzip
import os
import stat
import sys

import numpy as np
import pytest

from harness.cli import build_parser, main
from harness.io.observations import Observation, write_observation
from harness.sim.nets import REPO_ROOT

GRID = REPO_ROOT / "sumo_nets" / "grid.net.xml"
TINY = f"""\
name: tiny
network: {GRID}
demand: {{period_s: 0.5}}
simulation: {{duration_s: 20, step_length_s: 0.1, frame_interval_s: 1.0, warmup_s: 10}}
pairing: {{max_egos: 2}}
"""


def _tree(root):
    return sorted(str(p.relative_to(root)) for p in root.rglob("*"))


def refused(argv, tmp_path, capsys, *needles):
    """Run the CLI; assert exit 2, one line naming every needle, and no new file under tmp_path."""
    before = _tree(tmp_path)
    rc = main([str(a) for a in argv])
    captured = capsys.readouterr()
    err = captured.err.strip()
    assert rc == 2, (rc, err)
    assert len(err.splitlines()) == 1 and err.startswith("harness: error: ") and "Traceback" not in err, err
    for n in needles:
        assert str(n) in err, (n, err)
    assert _tree(tmp_path) == before, "something was written"
    return err


@pytest.fixture
def tiny(tmp_path):
    p = tmp_path / "tiny.yaml"
    p.write_text(TINY)
    return p


# --------------------------------------------------------------------------------------
# The table of issue 14, row by row


def test_binary_scenario_file(tmp_path, capsys):
    p = tmp_path / "junk.yaml"
    p.write_bytes(bytes(range(256)) * 4)
    refused(["run", p, "--out", tmp_path / "out", "--quiet"], tmp_path, capsys, p, "not UTF-8")


@pytest.mark.parametrize("kind", ["text", "truncated_gz", "not_a_net", "empty"])
def test_network_not_a_sumo_network(tmp_path, capsys, kind):
    if kind == "text":
        net = tmp_path / "bad.net.xml"
        net.write_text("this is not XML\n")
        words = "not well-formed XML"
    elif kind == "truncated_gz":
        net = tmp_path / "bad.net.xml.gz"
        data = gzip.compress(GRID.read_bytes())
        net.write_bytes(data[: len(data) // 2])
        words = "truncated or corrupt gzip"
    elif kind == "not_a_net":
        net = tmp_path / "routes.net.xml"
        net.write_text("<routes/>\n")
        words = "not a SUMO network"
    else:
        net = tmp_path / "empty.net.xml"
        net.write_text("")
        words = "XML"
    p = tmp_path / "s.yaml"
    p.write_text(TINY.replace(str(GRID), str(net)))
    refused(["run", p, "--out", tmp_path / "out", "--quiet"], tmp_path, capsys, p, "network.file", words)


def test_route_naming_a_missing_edge(tmp_path, capsys):
    (tmp_path / "r.rou.xml").write_text(
        '<routes>\n  <vehicle id="v0" depart="0"><route edges="A0B0 nowhere"/></vehicle>\n</routes>\n')
    p = tmp_path / "s.yaml"
    p.write_text(TINY.replace("demand: {period_s: 0.5}", "demand: {kind: routes, route_files: [r.rou.xml]}"))
    refused(["run", p, "--out", tmp_path / "out", "--quiet"], tmp_path, capsys,
            p, "demand.route_files[0]", "vehicle 'v0'", "'nowhere'")


def test_route_file_not_xml(tmp_path, capsys):
    (tmp_path / "r.rou.xml").write_text("<routes><vehicle id='v0'")
    p = tmp_path / "s.yaml"
    p.write_text(TINY.replace("demand: {period_s: 0.5}", "demand: {kind: routes, route_files: [r.rou.xml]}"))
    refused(["run", p, "--out", tmp_path / "out", "--quiet"], tmp_path, capsys, "demand.route_files[0]", "XML")


def test_one_antenna(tiny, tmp_path, capsys):
    refused(["run", tiny, "--out", tmp_path / "out", "--set", "radar.num_antennas=1"], tmp_path, capsys,
            "radar.num_antennas: must be >= 2, got 1")


def test_code_length_above_the_default_grid(tiny, tmp_path, capsys):
    # the default grid grows with the code (harness.localize.estimate.default_grid); only where
    # the grown one is past the cells limit is the user asked for a grid
    from harness.config import load_scenario

    sc = load_scenario(tiny, ["radar.code_length=200"])
    assert sc.radar.code_length == 200 and sc.localizer.grid is None
    refused(["run", tiny, "--out", tmp_path / "out", "--set", "radar.code_length=100000"], tmp_path, capsys,
            "localizer.grid: not given, and the nomp default for (code_length, num_antennas) = (100000, 10)",
            "262144 x 32")
    sc = load_scenario(tiny, ["radar.code_length=200", "localizer.grid=[256, 32]"])
    assert sc.localizer.grid == (256, 32)


def test_out_is_an_existing_file(tiny, tmp_path, capsys):
    f = tmp_path / "taken"
    f.write_text("mine\n")
    refused(["run", tiny, "--out", f], tmp_path, capsys, "--out", "exists and is not a folder")
    refused(["run", tiny, "--out", f / "sub"], tmp_path, capsys, "is a file, not a folder")
    assert f.read_text() == "mine\n"


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="needs /proc")
def test_out_where_nothing_can_be_written(tiny, tmp_path, capsys):
    # as root, permission bits do not stop a write; /proc refuses everyone
    refused(["run", tiny, "--out", "/proc/harness-test/run"], tmp_path, capsys, "--out", "cannot write into /proc")


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only folders")
def test_out_under_a_read_only_folder(tiny, tmp_path, capsys):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    try:
        refused(["run", tiny, "--out", ro / "run"], tmp_path, capsys, "--out", "cannot write into", "ro")
    finally:
        ro.chmod(0o755)


@pytest.mark.parametrize("value", ["0", "-5", "nan", "inf"])
def test_time_bin_not_positive(tiny, tmp_path, capsys, value):
    refused(["run", tiny, "--out", tmp_path / "out", "--time-bin", value], tmp_path, capsys, "--time-bin")
    refused(["batch", tiny, "--out", tmp_path / "out", "--time-bin", value], tmp_path, capsys, "--time-bin")


@pytest.fixture
def obs(tmp_path):
    """An observation file writer: shape (N, L), K targets (noise only: the checks come first)."""

    def make(n=10, l=50, k=4, name="obs.npz"):
        rng = np.random.default_rng(0)
        y = rng.standard_normal((n, l)) + 1j * rng.standard_normal((n, l))
        code = np.where(rng.random(l) < 0.5, -1.0, 1.0)
        path = tmp_path / name
        write_observation(path, Observation(y, y, code, code, 150e6, np.zeros(2), np.array([30.0, 0.0]), k))
        return path

    return make


def test_localize_k_far_above_what_the_data_holds(obs, tmp_path, capsys):
    f = obs(k=1000)
    refused(["localize", f, "--out", tmp_path / "est.csv"], tmp_path, capsys,
            f, "num_targets: 1000 is more than an observation of shape (10, 50)", "at most 249")
    # below the identifiability bound but above --max-targets: refused with how to allow it
    f = obs(k=200, name="k200.npz")
    refused(["localize", f, "--out", tmp_path / "est.csv"], tmp_path, capsys,
            f, "num_targets: 200 is above --max-targets 64", "pass --max-targets 200")


def test_localize_one_antenna_one_chip_and_zero_grid(obs, tmp_path, capsys):
    f = obs(n=1, l=1, k=1)
    refused(["localize", f, "--out", tmp_path / "est.csv"], tmp_path, capsys, f, "y_mono", "N >= 2")
    f = obs(name="ok.npz")
    refused(["localize", f, "--grid", "0", "0", "--out", tmp_path / "est.csv"], tmp_path, capsys,
            "argument --grid: must be >= 1, got 0")
    refused(["localize", f, "--grid", "16", "4", "--out", tmp_path / "est.csv"], tmp_path, capsys,
            f, "--grid 16 4 is smaller than the observation (L, N) = (50, 10)")


@pytest.mark.parametrize("value, needle", [("nan", "--snr-r: must be finite"), ("inf", "--snr-r: must be finite"),
                                           ("x", "--snr-r: expected a number"), ("-inf", "-inf")])
def test_paper_snr_not_a_number(tmp_path, capsys, value, needle):
    refused(["paper", "--snr-r", "10", value, "--trials", "1", "--out", tmp_path / "p"], tmp_path, capsys, needle)


def test_batch_huge_expansions_refused_at_once(tiny, tmp_path, capsys):
    import time

    t0 = time.perf_counter()
    refused(["batch", tiny, "--seeds", "1-1000000", "--out", tmp_path / "b"], tmp_path, capsys,
            "1000000 seeds exceed --max-runs 10000", "--max-runs 1000000")
    refused(["batch", tiny, "--seeds", "1-1000000000000", "--out", tmp_path / "b"], tmp_path, capsys,
            "--seeds", "2**31")
    # a sweep: 3 scenarios' worth of values x 2 seeds above an explicit cap
    refused(["batch", tiny, "--seeds", "1-2", "--set", "pairing.comm_range_m=[10,20,30]", "--max-runs", "5",
             "--out", tmp_path / "b"], tmp_path, capsys, "6 runs (1 scenario x 3 override combinations x 2 seeds)",
            "--max-runs 6")
    assert time.perf_counter() - t0 < 60  # not a speed test: the expansions used to take ~27 min


def test_set_name_leading_out_of_results(tiny, tmp_path, capsys):
    for name in ("../../x", ".hidden", "a/b"):
        refused(["run", tiny, "--set", f"name={name}", "--quiet"], tmp_path, capsys, "name: must be a plain folder name")
    assert not (REPO_ROOT.parent / "x").exists()


# --------------------------------------------------------------------------------------
# Also seen


def test_numbers_as_people_write_them(tiny, tmp_path):
    from harness.config import load_scenario

    p = tmp_path / "n.yaml"
    p.write_text(TINY + "radar: {bandwidth_hz: 2e8}\nlink_budget: {noise_var: 1.5e-1, snr_mono_db: -3e-2}\n")
    sc = load_scenario(p, ["link_budget.snr_bi_db=-3e-2", "pairing.comm_range_m=1.5e2"])
    assert sc.radar.bandwidth_hz == 2e8 and sc.link_budget.noise_var == 0.15
    assert sc.link_budget.snr_mono_db == sc.link_budget.snr_bi_db == -0.03 and sc.pairing.comm_range_m == 150.0
    # and sweeps of them are numbers too
    from harness.batch import expand_overrides

    assert expand_overrides(["radar.bandwidth_hz=[1e8, 2e8]"]) == [("radar.bandwidth_hz=100000000.0",),
                                                                  ("radar.bandwidth_hz=200000000.0",)]


def test_workers_means_the_same_in_every_command(tiny, tmp_path, capsys):
    parser = build_parser()
    for cmd in (["run", str(tiny)], ["batch", str(tiny)], ["bench"]):
        assert parser.parse_args([*cmd, "--workers", "1"]).workers == 1
        err = refused([*cmd, "--workers", "0", "--out" if cmd[0] != "bench" else "--json", tmp_path / "o"],
                      tmp_path, capsys, "argument --workers: must be >= 1, got 0")
        assert err
        # a typo for thousands of processes is refused before any start (each holds 100-200 MB)
        from harness.cli import MAX_WORKERS

        assert parser.parse_args([*cmd, "--workers", str(MAX_WORKERS)]).workers == MAX_WORKERS
        refused([*cmd, "--workers", "100000", "--out" if cmd[0] != "bench" else "--json", tmp_path / "o"],
                tmp_path, capsys, f"argument --workers: must be <= {MAX_WORKERS}, got 100000")
    # run_scenario: 1 (and 0) localize in the SUMO process, no pool
    import harness.run

    assert "1 (or 0) localizes" in harness.run.run_scenario.__doc__


def test_version(capsys):
    assert main(["--version"]) == 0
    out = capsys.readouterr().out.strip()
    assert out.startswith("harness ") and out.split()[1][0].isdigit(), out


@pytest.mark.parametrize("umask, mode", [(0o022, 0o644), (0o027, 0o640), (0o002, 0o664)])
def test_atomic_files_honour_the_umask(tmp_path, umask, mode):
    from harness.io.atomic import atomic_path
    from harness.io.results import write_json

    old = os.umask(umask)
    try:
        with atomic_path(tmp_path / "a.csv") as tmp:
            tmp.write_text("x\n")
        write_json(tmp_path / "m.json", {"a": 1})
        with open(tmp_path / "plain.csv", "w") as fh:
            fh.write("x\n")
    finally:
        os.umask(old)
    for name in ("a.csv", "m.json", "plain.csv"):
        assert stat.S_IMODE((tmp_path / name).stat().st_mode) == mode, name


def test_run_folder_holding_other_files_is_not_replaced(tiny, tmp_path, capsys):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "thesis.tex").write_text("months of work\n")
    refused(["run", tiny, "--out", mine], tmp_path, capsys, "--out", "holds files that are not a run's (thesis.tex)")
    assert (mine / "thesis.tex").read_text() == "months of work\n"


@pytest.mark.parametrize("override", ["link_budget.noise_var=1e25", "link_budget.noise_var=1e300",
                                      "link_budget.target_rcs_m2=1e300"])
def test_link_budget_beyond_single_precision(tiny, tmp_path, capsys, override):
    # these ran SUMO and then failed (or warned) in the estimator: refused before it starts
    refused(["run", tiny, "--out", tmp_path / "out", "--set", override], tmp_path, capsys,
            "link_budget: a target at radar.min_range_m would have power", "above 1e+30")


def test_every_message_is_one_line(tmp_path, capsys):
    # a key holding a line break (found by the fuzz): escaped, not printed
    p = tmp_path / "s.yaml"
    p.write_text(TINY + 'radar: {"a\\u001eb\\nc": 1}\n')
    err = refused(["run", p, "--out", tmp_path / "out"], tmp_path, capsys, "unknown key")
    assert "a\\x1eb\\nc" in err


@pytest.mark.parametrize("scale, words", [(1e300, "e+300 is outside 1e-30 .. 1e+30"),
                                          (0.0, "largest magnitude 0 is outside")])
def test_localize_magnitudes_the_search_cannot_hold(tmp_path, capsys, scale, words):
    rng = np.random.default_rng(0)
    y = (rng.standard_normal((10, 50)) + 0j) * scale
    code = np.ones(50)
    f = tmp_path / "o.npz"
    write_observation(f, Observation(y, y, code, code, 150e6, np.zeros(2), np.array([30.0, 0.0]), 2))
    refused(["localize", f, "--out", tmp_path / "e.csv"], tmp_path, capsys, f, "y_mono", words)


def test_check_runs_nothing(tiny, tmp_path, capsys):
    before = _tree(tmp_path)
    assert main(["run", str(tiny), "--out", str(tmp_path / "out"), "--check"]) == 0
    assert "ok" in capsys.readouterr().out and _tree(tmp_path) == before
    assert main(["batch", str(tiny), "--seeds", "1-3", "--out", str(tmp_path / "b"), "--check"]) == 0
    assert "ok: 3 runs" in capsys.readouterr().out and _tree(tmp_path) == before


def test_a_key_given_twice_is_refused(tmp_path, capsys):
    # YAML keeps the last one silently: a pasted section would override the first unseen
    p = tmp_path / "s.yaml"
    p.write_text(TINY + "radar: {fov_deg: 90}\nradar: {fov_deg: 100}\n")
    refused(["run", p, "--out", tmp_path / "out"], tmp_path, capsys, p, "key 'radar' appears twice (lines 6 and 7)")
    from harness.config import yaml_load

    assert yaml_load("base: &b {x: 1}\nother:\n  <<: *b\n  x: 2\n") == {"base": {"x": 1}, "other": {"x": 2}}


def test_unknown_vehicle_class(tiny, tmp_path, capsys):
    # randomTrips used to fail on it after the run folder was made
    refused(["run", tiny, "--out", tmp_path / "out", "--set", "demand.vehicle_class=spaceship"], tmp_path, capsys,
            "demand.vehicle_class: unknown SUMO vehicle class 'spaceship'; known: passenger")


def test_names_longer_than_the_file_system_takes_are_refused(tiny, tmp_path, capsys):
    # they passed --check, then the run's temporary sibling (.<name>.partial-<pid>) failed to be made
    refused(["run", tiny, "--out", tmp_path / ("b" * 250)], tmp_path, capsys, "is 250 bytes, more than 235")
    refused(["run", tiny, "--set", "name=" + "a" * 300], tmp_path, capsys, "run folder", "is 300 bytes")


def test_a_file_too_large_to_be_a_scenario_is_refused_unread(tmp_path, capsys):
    big = tmp_path / "big.yaml"
    big.write_text("# " + "x" * 1_000_000 + "\n")
    refused(["run", big, "--check"], tmp_path, capsys, "more than 1,000,000 bytes: not a scenario file")


def test_a_network_whose_lanes_do_not_allow_the_vehicle_class(tmp_path, capsys):
    # a rail network with the default passenger demand: randomTrips.py failed with "Trips
    # couldn't be generated as requested"; now named before anything runs
    net = tmp_path / "rail.net.xml"
    net.write_text('<net><edge id="a"><lane id="a_0" allow="rail" length="100"/></edge>'
                   '<edge id=":j_0" function="internal"><lane id=":j_0_0" length="1"/></edge>'
                   '<edge id="b"><lane id="b_0" disallow="all" length="100"/></edge></net>')
    p = tmp_path / "rail.yaml"
    p.write_text(TINY.replace(str(GRID), str(net)))
    refused(["run", p, "--out", tmp_path / "out"], tmp_path, capsys,
            "demand.vehicle_class: no lane of the network rail.net.xml allows 'passenger' (its lanes allow: rail)")
    # the class the lanes allow passes this check (the internal edge's unrestricted lane does not count)
    from harness.config import load_scenario
    from harness.preflight import check_scenario_files, network_vehicle_classes

    assert network_vehicle_classes(net) == {"rail"}
    check_scenario_files(load_scenario(p, ["demand.vehicle_class=rail"]), source=str(p))

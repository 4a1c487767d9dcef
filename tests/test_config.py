"""Scenario loading: defaults, overrides, hashing and the one-line errors."""

from pathlib import Path

import pytest

from harness.config import ConfigError, Scenario, load_scenario, schema_table
from harness.registry import Registry
from harness.sim.nets import REPO_ROOT

GRID = "sumo_nets/grid.net.xml"
SCENARIOS = sorted((REPO_ROOT / "scenarios").glob("*.yaml"))


def write(tmp_path: Path, text: str, name: str = "x.yaml") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def expect_error(path: Path, pattern: str, **kw) -> str:
    with pytest.raises(ConfigError) as info:
        load_scenario(path, **kw)
    msg = str(info.value)
    assert "\n" not in msg
    assert msg.startswith(f"{path}: "), msg
    assert pattern in msg, msg
    return msg


def test_minimal_scenario_has_paper_defaults(tmp_path):
    sc = load_scenario(write(tmp_path, f"network: {GRID}\n"))
    assert isinstance(sc, Scenario)
    assert sc.name == "x"
    assert sc.network.file == GRID  # repo-relative: machine independent
    assert (sc.radar.bandwidth_hz, sc.radar.code_length, sc.radar.num_antennas) == (150e6, 50, 10)
    assert sc.radar.max_range_m == 50.0
    assert sc.pairing.policy == "nearest"
    assert sc.frame_every_steps == 1


def test_mapping_form_and_sumo_prefix(tmp_path):
    sc = load_scenario(write(tmp_path, "network:\n  file: sumo:game/fkk_in/ingolstadt.net.xml.gz\n"))
    assert sc.network.file == "sumo:game/fkk_in/ingolstadt.net.xml.gz"


def test_network_relative_to_scenario_file(tmp_path):
    (tmp_path / "my.net.xml").write_text("<net/>")
    sc = load_scenario(write(tmp_path, "network: my.net.xml\n"))
    assert sc.network.file == str((tmp_path / "my.net.xml").resolve())


def test_to_dict_and_hash(tmp_path):
    a = load_scenario(write(tmp_path, f"network: {GRID}\n"))
    b = load_scenario(write(tmp_path, f"network: {GRID}\nradar: {{fov_deg: 120}}\n", "y.yaml"))
    d = a.to_dict()
    assert d["localizer"]["grid"] is None and d["pairing"]["max_egos"] is None
    assert len(a.scenario_hash()) == 64
    # Same resolved content (explicit default), different name -> different hash;
    # same name -> same hash.
    assert a.scenario_hash() != b.scenario_hash()
    b2 = load_scenario(write(tmp_path, f"name: x\nnetwork: {GRID}\nradar: {{fov_deg: 120.0}}\n", "z.yaml"))
    assert b2.scenario_hash() == a.scenario_hash()
    c = load_scenario(write(tmp_path, f"network: {GRID}\n"), ["simulation.seed=2"])
    assert c.scenario_hash() != a.scenario_hash()


def test_overrides(tmp_path):
    p = write(tmp_path, f"network: {GRID}\n")
    sc = load_scenario(p, ["radar.fov_deg=90", "pairing.max_egos=5", "localizer.grid=[64, 32]",
                           "demand.end_s=null", "network=sumo:game/bs3d/bs.net.xml"])
    assert sc.radar.fov_deg == 90.0 and isinstance(sc.radar.fov_deg, float)
    assert sc.pairing.max_egos == 5
    assert sc.localizer.grid == (64, 32)
    assert sc.network.file == "sumo:game/bs3d/bs.net.xml"
    expect_error(p, "radar.fov: override 'radar.fov=3' names no field", overrides=["radar.fov=3"])
    expect_error(p, "radar.fov_deg: must be in (0, 180], got 200.0 (from override "
                    "'radar.fov_deg=200')", overrides=["radar.fov_deg=200"])
    expect_error(p, "override must look like key.path=value", overrides=["radar.fov_deg"])


@pytest.mark.parametrize("body, message", [
    ("radar:\n  fov_deg: 200\n", "radar.fov_deg: must be in (0, 180], got 200.0"),
    ("radar:\n  fovdeg: 20\n", "radar.fovdeg: unknown key; known keys here: bandwidth_hz"),
    ("colour: red\n", "colour: unknown key; known keys here: name, network"),
    ("radar:\n  code_length: 50.5\n", "radar.code_length: expected an integer, got float 50.5"),
    ("radar:\n  num_antennas: true\n", "radar.num_antennas: expected an integer, got bool True"),
    ("radar:\n  bandwidth_hz: fast\n", "radar.bandwidth_hz: expected a number, got str 'fast'"),
    ("localizer:\n  grid: [64]\n", "localizer.grid: expected a list of 2 items, got 1"),
    ("localizer:\n  grid: [64, 0]\n", "localizer.grid[1]: must be >= 1, got 0"),
    ("localizer:\n  grid: [32, 32]\n",
     "localizer.grid: must be at least (code_length, num_antennas) = (50, 10), got [32, 32]"),
    ("localizer:\n  fusion: average\n",
     "localizer.fusion: unknown name 'average'; known: amplitude, covariance, wls"),
    ("localizer:\n  estimator: music\n", "localizer.estimator: unknown name 'music'; known: fft, nomp"),
    ("radar:\n  target_point: middle\n", "radar.target_point: must be one of center, rear, front"),
    ("radar: 3\n", "radar: expected a mapping, got int 3"),
    ("simulation:\n  duration_s: -5\n", "simulation.duration_s: must be > 0, got -5.0"),
    ("simulation:\n  seed: -1\n", "simulation.seed: must be in [0, 2147483648), got -1"),
    ("simulation:\n  frame_interval_s: 0.15\n",
     "simulation.frame_interval_s: must be a whole multiple of step_length_s = 0.1, got 0.15"),
    ("demand:\n  validate: 1\n", "demand.validate: expected true or false, got int 1"),
    ("demand:\n  kind: routes\n", "demand.route_files: kind 'routes' needs at least one route file"),
    ("demand:\n  kind: routes\n  route_files: [nowhere.rou.xml]\n",
     "demand.route_files[0]: file not found: 'nowhere.rou.xml'"),
    ("pairing:\n  policy: closest\n",
     "pairing.policy: unknown pairing policy 'closest'; known: ahead, nearest"),
    ("pairing:\n  max_egos: 0\n", "pairing.max_egos: must be >= 1, got 0"),
    ("scene:\n  occlusion: 1\n", "scene.occlusion: expected true or false, got int 1"),
    ("link_budget:\n  rcs_model: swerling2\n", "link_budget.rcs_model: must be one of constant, swerling1, swerling3"),
    ("link_budget:\n  target_rcs_m2: 0\n", "link_budget.target_rcs_m2: must be > 0, got 0.0"),
    ("radar:\n  max_echo_range_m: 40\n", "radar.max_echo_range_m: must be >= max_range_m = 50, got 40"),
    ("pose:\n  position_std_m: -0.1\n", "pose.position_std_m: must be in [0, 100], got -0.1"),
    ("pose:\n  heading_std_deg: 200\n", "pose.heading_std_deg: must be in [0, 180], got 200.0"),
    ("pose:\n  clock_std_ns: .nan\n", "pose.clock_std_ns: must be finite, got nan"),
    # randomTrips.py would write them all before SUMO starts (1e9 s: 2.4 GB of memory in 6 s)
    ("simulation:\n  duration_s: 1e9\n", "demand.period_s: 1e+09 random trips ((end_s - begin_s) / period_s = "
                                         "(1e+09 - 0) / 1) are more than 1,000,000"),
    ("demand:\n  period_s: 1e-6\n", "demand.period_s: 3e+08 random trips"),
    ("localizer:\n  grid: [100000, 100000]\n",
     "localizer.grid: 100000 x 100000 = 10,000,000,000 cells is more than 4,194,304"),
    # finite but absurd values that passed the checks and then failed after SUMO had started
    ("simulation:\n  step_length_s: 1e-6\n", "simulation.step_length_s: must be in [0.001, 10], got 1e-06"),
    ("radar:\n  bandwidth_hz: 1e15\n", "radar.bandwidth_hz: must be in [1000000, 10000000000]"),
    ("radar:\n  max_echo_range_m: 1e9\n", "radar.max_echo_range_m: must be at most 16 unambiguous ranges of c "
                                          "code_length / (2 bandwidth_hz) = 49.97 m (799.4 m), got 1e+09"),
    ("localizer:\n  max_targets: 100000\n", "localizer.max_targets: must be in [1, 64], got 100000"),
    ("metrics:\n  gospa_c_m: 1e300\n", "metrics.gospa_c_m: must be in (0, 1000], got 1e+300"),
    ("link_budget:\n  snr_bi_db: -1e300\n", "link_budget.snr_bi_db: must be in [-100, 100], got -1e+300"),
    ("demand:\n  route_files: [a.rou.xml]\n", "demand.route_files: read only with demand.kind: routes"),
])
def test_one_line_errors(tmp_path, body, message):
    expect_error(write(tmp_path, f"network: {GRID}\n{body}"), message)


def test_missing_network(tmp_path):
    p = write(tmp_path, "network: sumo_nets/nope.net.xml\n")
    expect_error(p, "network.file: file not found: 'sumo_nets/nope.net.xml' (tried ")
    expect_error(write(tmp_path, "radar: {fov_deg: 90}\n", "n.yaml"),
                 "network.file: required: name the SUMO network")
    expect_error(write(tmp_path, "network: sumo:game/nope.net.xml\n", "s.yaml"),
                 "network.file: file not found: 'sumo:game/nope.net.xml'")


def test_yaml_syntax_error_is_one_line(tmp_path):
    p = write(tmp_path, f"network: {GRID}\nradar:\n  fov_deg: [1, 2\n  bad: : :\n")
    msg = expect_error(p, "YAML syntax error: line ")
    assert "column" in msg


def test_not_a_mapping_and_unreadable(tmp_path):
    expect_error(write(tmp_path, "- a\n- b\n"), "(top level): expected a mapping of sections")
    missing = tmp_path / "absent.yaml"
    with pytest.raises(ConfigError, match=r"absent.yaml: cannot read scenario"):
        load_scenario(missing)


def test_localizer_section_builds_pipeline_options(tmp_path):
    import dataclasses

    from harness.localize.pipeline import LocalizerOptions

    sc = load_scenario(write(tmp_path, f"network: {GRID}\n"))
    # a scenario detects its targets; the pipeline function's default uses the counts it is given
    assert LocalizerOptions(**dataclasses.asdict(sc.localizer)) == dataclasses.replace(LocalizerOptions(),
                                                                                       detection="cfar")
    paper = load_scenario(write(tmp_path, f"network: {GRID}\nlocalizer: {{estimator: fft, grid: [256, 256], "
                                          "association: exhaustive, fusion: amplitude, cooperative: two_step, "
                                          "detection: known}\n", "p.yaml"))
    from harness.localize.pipeline import PAPER_OPTIONS
    assert LocalizerOptions(**dataclasses.asdict(paper.localizer)) == PAPER_OPTIONS


def test_custom_registries(tmp_path):
    est = Registry("estimator")
    est.register("fft")(lambda: None)
    p = write(tmp_path, f"network: {GRID}\nlocalizer: {{estimator: nomp}}\n")
    expect_error(p, "localizer.estimator: unknown estimator 'nomp'; known: fft",
                 registries={"localizer.estimator": est})
    sc = load_scenario(p, registries={"localizer.estimator": {"nomp", "mine"}})
    assert sc.localizer.estimator == "nomp"


def test_registry_get_lists_known_names():
    reg = Registry("fusion")
    reg.register("amplitude")(len)
    assert reg.get("amplitude") is len
    with pytest.raises(ConfigError, match=r"^unknown fusion 'x'; known: amplitude$"):
        reg.get("x")
    with pytest.raises(ValueError, match="already registered"):
        reg.register("amplitude")(len)


def test_schema_table_documents_every_field():
    table = schema_table()
    for key in ("radar.fov_deg", "simulation.frame_interval_s", "link_budget.snr_mono_db",
                "pairing.comm_range_m", "localizer.fusion", "demand.period_s"):
        assert f"`{key}`" in table
    assert "| `radar.bandwidth_hz` | `150000000.0` | Hz |" in table
    assert table.splitlines()[2].startswith("| `name` |")


def test_readme_field_table_is_the_schema_table():
    # the README reproduces schema_table(): a new or changed field is documented there too
    assert schema_table() in (REPO_ROOT / "README.md").read_text()


@pytest.mark.parametrize("path", SCENARIOS, ids=[p.name for p in SCENARIOS])
def test_shipped_scenarios_load(path):
    sc = load_scenario(path)
    assert sc.name == path.stem


def test_localizer_defaults_are_the_estimators_defaults():
    # the YAML default and the functions' keyword default are one number (harness localize, bench)
    from harness.config import LocalizerConfig
    from harness.localize.detect import DEFAULT_PFA
    from harness.localize.estimate import DEFAULT_MAX_TARGETS

    cfg = LocalizerConfig()
    assert (cfg.max_targets, cfg.pfa) == (DEFAULT_MAX_TARGETS, DEFAULT_PFA)

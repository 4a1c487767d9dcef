"""SUMO: demand and replayable inputs, the libsumo session, against a plain `sumo` run."""

import subprocess
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from harness.config import load_scenario
from harness.frames import choose_egos, make_frames, required_context_range_m
from harness.sim.demand import derive_seeds, write_sumo_inputs
from harness.sim.nets import REPO_ROOT, generate_nets, resolve_reference, sumo_binary
from harness.sim.sumo import SumoSession, frame_snapshots
from sumo_fcd import read_fcd

pytestmark = pytest.mark.slow

TINY = """\
network: sumo_nets/grid.net.xml
demand: {period_s: 0.5}
simulation: {duration_s: 25, step_length_s: 0.1, frame_interval_s: 1.0, warmup_s: 5, seed: 3}
"""


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    d = tmp_path_factory.mktemp("tiny")
    (d / "tiny.yaml").write_text(TINY)
    sc = load_scenario(d / "tiny.yaml")
    return sc, write_sumo_inputs(sc, d / "run"), d


def vehicles_of(route_file):
    return [ET.tostring(v) for v in ET.parse(route_file).getroot().iter("vehicle")]


def test_sumo_inputs_written(tiny):
    sc, inputs, d = tiny
    assert inputs.config_file == (d / "run" / "sumo" / "run.sumocfg").resolve()
    cfg = ET.parse(inputs.config_file).getroot()
    assert cfg.find("input/net-file").get("value") == str(REPO_ROOT / "sumo_nets/grid.net.xml")
    assert cfg.find("input/route-files").get("value") == "routes.rou.xml"
    assert cfg.find("time/end").get("value") == "25"
    assert cfg.find("time/step-length").get("value") == "0.1"
    assert cfg.find("random_number/seed").get("value") == str(inputs.sumo_seed)
    assert len(vehicles_of(inputs.route_files[0])) > 10


def test_demand_deterministic_from_seed(tiny, tmp_path):
    sc, inputs, _ = tiny
    again = write_sumo_inputs(sc, tmp_path / "again")
    assert vehicles_of(again.route_files[0]) == vehicles_of(inputs.route_files[0])
    assert again.sumo_seed == inputs.sumo_seed
    other = load_scenario(REPO_ROOT / "scenarios/default.yaml",
                          ["simulation.duration_s=25", "simulation.warmup_s=0", "simulation.seed=4",
                           "demand.period_s=0.5"])
    diff = write_sumo_inputs(other, tmp_path / "other")
    assert vehicles_of(diff.route_files[0]) != vehicles_of(inputs.route_files[0])
    assert diff.sumo_seed != inputs.sumo_seed


def test_derive_seeds_stable_and_independent():
    a, b = derive_seeds(1), derive_seeds(1)
    assert list(a) == ["sumo", "demand", "egos", "phases", "codes", "noise", "rcs", "pose", "pose_extra"]
    # Streams added at the end leave the earlier ones' seeds unchanged (six streams, then rcs
    # and pose, then pose_extra were appended).
    first = np.random.SeedSequence(1).spawn(8)
    assert [c.entropy == f.entropy and c.spawn_key == f.spawn_key for c, f in zip(a.values(), first)] == [True] * 8
    for c, f in zip(a.values(), first):
        np.testing.assert_array_equal(c.generate_state(4), f.generate_state(4))
    x = np.random.default_rng(a["phases"]).random(3)
    np.testing.assert_array_equal(x, np.random.default_rng(b["phases"]).random(3))
    assert not np.allclose(x, np.random.default_rng(a["noise"]).random(3))
    with pytest.raises(ValueError, match="got -1"):
        derive_seeds(-1)


def test_session_matches_plain_sumo_fcd(tiny, tmp_path):
    sc, inputs, _ = tiny
    sim = sc.simulation
    recorded = []  # (time, ids, xy, heading) of egos and neighbours as the session saw them
    frames = []
    rng_egos = np.random.default_rng(derive_seeds(sim.seed)["egos"])
    rng_phase = np.random.default_rng(derive_seeds(sim.seed)["phases"])
    with SumoSession(inputs.config_file, context_range_m=required_context_range_m(sc.radar, sc.pairing),
                     seed=inputs.sumo_seed) as session:
        for snap in frame_snapshots(session, duration_s=sim.duration_s,
                                    step_length_s=sim.step_length_s,
                                    frame_interval_s=sim.frame_interval_s, warmup_s=sim.warmup_s,
                                    choose_egos=lambda ids: choose_egos(ids, max_egos=6, rng=rng_egos)):
            recorded.append(snap)
            frames.append(make_frames(snap, radar=sc.radar, link=sc.link_budget,
                                      pairing=sc.pairing, rng=rng_phase, rcs_rng=rng_phase))
    assert [s.time_s for s in recorded] == pytest.approx(np.arange(5.0, 24.5, 1.0))
    assert max(len(s.ego_index) for s in recorded) == 6
    assert any(f.num_frames and f.target_mask.any() for f in frames)

    fcd_file = tmp_path / "fcd.xml"
    subprocess.run([sumo_binary("sumo"), "-c", str(inputs.config_file), "--fcd-output", str(fcd_file),
                    "--precision", "6"], check=True, capture_output=True)
    fcd = read_fcd(fcd_file)
    checked = 0
    for snap, fb in zip(recorded, frames):
        ref = fcd[round(snap.time_s, 6)]
        for vid, xy, h in zip(snap.ids, snap.xy_m, snap.heading_rad):
            x, y, angle = ref[vid]
            np.testing.assert_allclose(xy, [x, y], atol=2e-6)
            assert np.exp(1j * h) == pytest.approx(np.exp(1j * np.radians(90 - angle)), abs=1e-6)
            checked += 1
        # The frames' ego positions are the SUMO front bumpers of the plain run.
        for vid, xy in zip(fb.ego_id, fb.ego_xy_m):
            np.testing.assert_allclose(xy, ref[vid][:2], atol=2e-6)
        # Context subscription: every vehicle of the plain run within the radius is a
        # neighbour (margin 1 m for SUMO's own distance rule), and the ego is not.
        for e, ei in enumerate(snap.ego_index):
            ego = snap.ids[ei]
            nbrs = set(snap.ids[snap.nbr_index[snap.nbr_ptr[e]:snap.nbr_ptr[e + 1]]])
            assert ego not in nbrs
            ex, ey, _ = ref[ego]
            near = {v for v, (x, y, _) in ref.items()
                    if v != ego and np.hypot(x - ex, y - ey) < session.context_range_m - 1.0}
            assert near <= nbrs, (ego, near - nbrs)
    assert checked > 50


def test_second_simulation_in_process_refused(tiny):
    _, inputs, _ = tiny
    with SumoSession(inputs.config_file, context_range_m=50.0) as first:
        first.step()
        first.step()
        t = first.time_s
        with pytest.raises(RuntimeError, match="already running in this process"):
            SumoSession(inputs.config_file, context_range_m=50.0).start()
        assert first.time_s == pytest.approx(t)  # the running one was not reset
        assert first.step() == pytest.approx(t + 0.1)
    assert not first.running
    # Closed: a new one may start (state times in SUMO's output convention: 0 first).
    with SumoSession(inputs.config_file, context_range_m=50.0) as again:
        assert again.step() == pytest.approx(0.0)


def test_a_signal_as_the_simulation_starts_closes_it(tiny, monkeypatch):
    """A signal's exception raised as ``libsumo.start`` returns (its handler runs at the next
    bytecode) leaves no simulation running: ``__exit__`` is not called for a failed ``__enter__``."""
    from harness.interrupts import Interrupted
    from harness.sim import sumo

    _, inputs, _ = tiny
    libsumo = sumo._import_libsumo()
    real_start = libsumo.start

    def start_then_signal(cmd):
        real_start(cmd)
        raise Interrupted()

    monkeypatch.setattr(libsumo, "start", start_then_signal)
    with pytest.raises(Interrupted):
        with SumoSession(inputs.config_file, context_range_m=50.0):
            pass
    monkeypatch.undo()
    with pytest.raises(libsumo.FatalTraCIError):  # closed, not left running
        libsumo.simulation.getTime()
    with SumoSession(inputs.config_file, context_range_m=50.0) as again:  # and not refused as "already running"
        assert again.step() == pytest.approx(0.0)


def test_session_requires_running():
    with pytest.raises(FileNotFoundError):
        SumoSession("/nonexistent/run.sumocfg", context_range_m=10.0)


def test_route_file_demand_copied(tmp_path):
    sc = load_scenario(REPO_ROOT / "scenarios/motorway.yaml", ["simulation.duration_s=5", "simulation.warmup_s=0"])
    inputs = write_sumo_inputs(sc, tmp_path)
    assert [p.name for p in inputs.route_files] == [f"routes_{i}.rou.xml" for i in range(6)]
    assert inputs.net_file == resolve_reference("sumo:game/A10KW/osm.net.xml")
    with SumoSession(inputs.config_file, context_range_m=80.0, seed=inputs.sumo_seed) as s:
        while s.step() < 5.0:
            pass
        assert s.vehicle_ids().size > 0


def test_generated_nets_match_committed(tmp_path):
    (path,) = generate_nets(tmp_path, names=["grid.net.xml"])

    def body(p):  # without the generation-time header comment
        text = p.read_text()
        return text[text.index("-->") :]

    assert body(path) == body(REPO_ROOT / "sumo_nets/grid.net.xml")

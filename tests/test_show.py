"""The scene view: footprints, bi-static ellipses, the recorded vehicles, frame choice, drawing."""

import json

import numpy as np
import pandas as pd
import pytest

from harness.errors import UserError
from harness.io.results import CsvStream
from harness.io.vehicles import VehicleRecorder, footprints, read_vehicles
from harness.show import bistatic_ellipse, load_run, pick_frame, show_frame, worst_frame
from harness.sim.nets import REPO_ROOT
from harness.sim.sumo import Snapshot


def test_footprint_is_behind_the_front_bumper():
    c = footprints([[10.0, 5.0]], [np.pi / 2], [4.0], [2.0])[0]  # heading north
    np.testing.assert_allclose(c, [[9, 5], [11, 5], [11, 1], [9, 1]], atol=1e-12)
    with pytest.raises(ValueError, match="xy_m"):
        footprints([1.0, 2.0], [0.0], [4.0], [2.0])


def test_bistatic_ellipse_keeps_the_bistatic_range(rng):
    rx, tx, p = rng.normal(size=(3, 2)) * 20
    el = bistatic_ellipse(rx, tx, p)
    s = np.linalg.norm(el - rx, axis=1) + np.linalg.norm(el - tx, axis=1)
    np.testing.assert_allclose(s, np.linalg.norm(p - rx) + np.linalg.norm(p - tx), rtol=1e-9)
    # and passes through the point (to the spacing of its samples)
    assert np.min(np.linalg.norm(bistatic_ellipse(rx, tx, p, num=20001) - p, axis=1)) < 0.01 * np.linalg.norm(p - rx)


def _snapshot(t, ids, xy, heading):
    return Snapshot.all_pairs(t, ids, np.asarray(xy, float), np.asarray(heading, float), length_m=4.5, width_m=1.8)


def test_recorder_round_trip_and_same_bytes(tmp_path):
    snaps = [_snapshot(0.0, ["b", "a"], [[0, 0], [5, 1]], [0.0, 0.5]),
             _snapshot(1.0, ["a", "c", "b"], [[6, 1], [30, 2], [1, 0]], [0.5, 3.0, 0.0])]
    for name in ("v1.npz", "v2.npz"):
        rec = VehicleRecorder()
        for s in snaps:
            rec.add(s)
        rec.write(tmp_path / name)
    assert (tmp_path / "v1.npz").read_bytes() == (tmp_path / "v2.npz").read_bytes()
    track = read_vehicles(tmp_path / "v1.npz")
    ids, xy, h, ln, wd = track.at(1.0)
    assert list(ids) == ["a", "b", "c"]  # the snapshot's sorted order
    np.testing.assert_allclose(xy, [[6, 1], [1, 0], [30, 2]])
    np.testing.assert_allclose(h, [0.5, 0.0, 3.0], rtol=1e-7)
    assert (ln == 4.5).all() and (wd == pytest.approx(1.8))
    with pytest.raises(KeyError):
        track.at(0.5)


def fake_run(path):
    """Two frames of ego 'e' on the shipped grid network, with a cooperator and two targets."""
    path.mkdir()
    rec = VehicleRecorder()
    frames, rows = [], []
    for t in (10.0, 10.5):
        ego, coop, tgt = np.array([300.0 + 5 * t, 445.2]), np.array([290.0 + 5 * t, 448.4]), \
            np.array([[330.0 + 5 * t, 445.2], [320.0 + 5 * t, 448.4]])
        rec.add(_snapshot(t, ["e", "c", "t1", "t2", "x"], [ego, coop, *tgt, [0.0, 0.0]], 0.0))
        frames.append({"time_s": t, "ego_id": "e", "coop_id": "c", "status": "ok", "num_targets": 2,
                       "num_mono": 2, "num_bi": 2})
        for k, tid in enumerate(("t1", "t2")):
            for m, d in (("mono", 0.03 * (1 + t - 10)), ("bi", 0.02), ("coop", 0.01 * (k + 1) * (1 + 2 * (t - 10)))):
                rows.append({"time_s": t, "ego_id": "e", "coop_id": "c", "target_id": tid, "method": m,
                             "ego_x_m": ego[0], "ego_y_m": ego[1], "coop_x_m": coop[0], "coop_y_m": coop[1],
                             "true_x_m": tgt[k, 0], "true_y_m": tgt[k, 1], "est_x_m": tgt[k, 0] + d,
                             "est_y_m": tgt[k, 1], "err_m": d})
    rec.write(path / "vehicles.npz")
    for name, table in (("frames.csv", pd.DataFrame(frames)), ("targets.csv", pd.DataFrame(rows))):
        with CsvStream(path / name, table.columns) as w:
            w.write({c: table[c].to_numpy() for c in table.columns})
    (path / "manifest.json").write_text(json.dumps({
        "network": str(REPO_ROOT / "sumo_nets" / "grid.net.xml"),
        "scenario": {"name": "fake", "simulation": {"frame_interval_s": 0.5, "seed": 1},
                     "radar": {"max_range_m": 50.0, "fov_deg": 120.0}}}))
    return path


def test_frame_choice(tmp_path):
    run = load_run(fake_run(tmp_path / "run"))
    assert worst_frame(run.targets) == (10.5, "e")  # the largest coop error: target t2 at 10.5 s
    assert pick_frame(run, None, None) == (10.5, "e")
    assert pick_frame(run, 10.1, None) == (10.0, "e")  # nearest frame within half an interval
    with pytest.raises(UserError, match="--time: no frame near 20"):
        pick_frame(run, 20.0, None)
    with pytest.raises(UserError, match="--ego: 'zz'"):
        pick_frame(run, 10.0, "zz")


def test_show_frame_draws(tmp_path):
    run = load_run(fake_run(tmp_path / "run"))
    info = show_frame(run, 10.5, "e", tmp_path / "f.png")
    assert info["worst"] == ("t2", "coop", pytest.approx(0.04))
    assert info["coops"] == ["c"]
    # several cooperators: frames.csv's coop_ids, ";"-separated
    run.frames["coop_ids"] = "c;x"
    info = show_frame(run, 10.0, "e", tmp_path / "g.png")
    assert info["coops"] == ["c", "x"]
    assert (tmp_path / "f.png").stat().st_size > 20_000


def test_show_cli_checks_before_writing(tmp_path, capsys):
    from harness.cli import main

    run = fake_run(tmp_path / "run")
    for argv, needle in ((["--animate", "5", "1"], "END must be after START"),
                         (["--animate", "0", "20", "--out", str(tmp_path / "a.avi")], ".mp4 or .gif"),
                         (["--time", "3"], "no frame near 3"),
                         (["--out", str(tmp_path / "f.jpg")], ".png")):
        assert main(["show", str(run), *argv]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and needle in err[0], err
    assert not (run / "show").exists() and not list(tmp_path.glob("a.*")) and not list(tmp_path.glob("f.*"))
    (run / "vehicles.npz").unlink()
    assert main(["show", str(run)]) == 2
    assert "vehicles.npz missing" in capsys.readouterr().err


def test_show_cli_refuses_non_finite_options_and_damaged_runs(tmp_path, capsys):
    from harness.cli import main

    run = fake_run(tmp_path / "run")
    targets, manifest = (run / "targets.csv").read_text(), (run / "manifest.json").read_text()
    cases = [(["--time", "nan"], None, "--time: must be finite, got nan"),  # picked a frame and drew it
             (["--animate", "0", "inf"], None, "--animate: must be finite"),
             (["--animate", "9", "11", "--fps", "inf"], None, "--fps: must be finite"),
             (["--time", "10"], ("manifest.json", "[]"), "manifest.json: scenario: expected a JSON object"),
             (["--time", "10"], ("manifest.json", '{"scenario": 5}'), "got int"),
             (["--time", "10"], ("targets.csv", "time_s,ego\n1,a\n"), "targets.csv: ego_id: column missing"),
             (["--time", "10"], ("targets.csv", ""), "targets.csv: not a readable table (EmptyDataError)")]
    for argv, damage, needle in cases:
        (run / "targets.csv").write_text(targets)
        (run / "manifest.json").write_text(manifest)
        if damage:
            (run / damage[0]).write_text(damage[1])
        out = str(tmp_path / ("a.gif" if "--animate" in argv else "f.png"))
        assert main(["show", str(run), *argv, "--out", out]) == 2, argv
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and needle in err[0], (argv, damage, err)
    assert not (run / "show").exists() and not list(tmp_path.glob("[af].*"))


def test_viewers_refuse_damaged_contents_in_one_line(tmp_path, capsys):
    """Columns all there but the contents damaged: text in a number column (replot), a
    truncated vehicles.npz (show). One line and exit 2, not a traceback."""
    from harness.cli import main

    run = fake_run(tmp_path / "run")
    targets = pd.read_csv(run / "targets.csv")
    targets["range_m"] = 20.0  # what replot reads beside show's columns
    targets["time_s"] = targets["time_s"].astype(str)
    targets.loc[0, "time_s"] = "abc"
    targets.to_csv(run / "targets.csv", index=False)
    assert main(["replot", str(run)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "a file of the run is damaged" in err[0], err
    run2 = fake_run(tmp_path / "run2")
    (run2 / "vehicles.npz").write_bytes((run2 / "vehicles.npz").read_bytes()[:200])
    assert main(["show", str(run2), "--out", str(tmp_path / "f.png")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "damaged (BadZipFile" in err[0], err

"""The run folder's staging (harness.io.folder): a run appears whole or not at all."""

import os

import pytest

from harness.io.folder import replacing_folder


def test_a_new_folder_appears_only_when_the_block_succeeds(tmp_path):
    out = tmp_path / "a" / "b" / "run"
    with pytest.raises(RuntimeError):
        with replacing_folder(out) as part:
            (part / "x.csv").write_text("1")
            raise RuntimeError("failed half-way")
    assert not (tmp_path / "a").exists()  # the parents it made are gone too
    with replacing_folder(out) as part:
        (part / "x.csv").write_text("2")
    assert (out / "x.csv").read_text() == "2" and sorted(os.listdir(out.parent)) == ["run"]


def test_an_old_run_is_replaced_without_leftovers(tmp_path):
    out = tmp_path / "run"
    out.mkdir()
    (out / "old.csv").write_text("old")
    with replacing_folder(out) as part:
        (part / "new.csv").write_text("new")
    assert os.listdir(out) == ["new.csv"] and os.listdir(tmp_path) == ["run"]


def test_a_link_as_the_output_is_replaced_and_its_target_kept(tmp_path):
    """--out a symbolic link to a folder: the link becomes the run folder; the folder it pointed
    to is left as it was, and no hidden `.run.old-<pid>` link stays behind."""
    target = tmp_path / "elsewhere"
    target.mkdir()
    (target / "keep.txt").write_text("mine")
    out = tmp_path / "run"
    out.symlink_to(target)
    with replacing_folder(out) as part:
        (part / "new.csv").write_text("new")
    assert not out.is_symlink() and os.listdir(out) == ["new.csv"]
    assert (target / "keep.txt").read_text() == "mine"
    assert sorted(os.listdir(tmp_path)) == ["elsewhere", "run"]

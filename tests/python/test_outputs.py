"""The CLI's output guard applies to every file the Python layer writes:
Env.save_record and vomcts.write_gif (run_episode is in test_planners.py).
An output never replaces an input (the scenario or its data files, by device
and inode, links included), a folder, a read-only file or a hard-linked
one, and a replaced file keeps its mode."""
import json
import os
import shutil
import stat

import numpy as np
import pytest

import vomcts
from conftest import PAPER, ROOT

PLAYBACK = ROOT / "scenarios" / "regression" / "playback_stopped.yaml"


def copied_playback(tmp_path):
    """playback_stopped.yaml and its CSV, copied so that the test may try to overwrite them."""
    (tmp_path / "data").mkdir()
    shutil.copy(ROOT / "scenarios" / "regression" / "data" / "approach.csv", tmp_path / "data" / "approach.csv")
    scenario = tmp_path / "playback_stopped.yaml"
    shutil.copy(PLAYBACK, scenario)
    return scenario, tmp_path / "data" / "approach.csv"


def stepped_env(scenario, steps=3):
    env = vomcts.Env(scenario)
    env.reset(seed=1)
    for _ in range(steps):
        env.step((0.0, 0.0))
    return env


def snapshot(path):
    st = os.stat(path)
    return path.read_bytes(), stat.S_IMODE(st.st_mode), st.st_nlink, st.st_ino


def frames():
    return [np.full((8, 8, 3), 40 * k, dtype=np.uint8) for k in range(3)]


@pytest.mark.parametrize("which", ["scenario", "data", "symlink", "dot"])
def test_save_record_refuses_an_input(tmp_path, which):
    scenario, csv = copied_playback(tmp_path)
    env = stepped_env(scenario)
    target = {"scenario": scenario, "data": csv, "dot": tmp_path / "data" / ".." / "data" / "approach.csv",
              "symlink": tmp_path / "link.json"}[which]
    if which == "symlink":
        target.symlink_to(scenario)
    before = {p: snapshot(p) for p in (scenario, csv)}
    with pytest.raises(vomcts.Error, match=r"save_record .*is the input .*the same file"):
        env.save_record(target)
    assert {p: snapshot(p) for p in (scenario, csv)} == before
    assert sorted(os.listdir(tmp_path)) == sorted(["data", "playback_stopped.yaml"] +
                                                  (["link.json"] if which == "symlink" else []))


@pytest.mark.parametrize("which", ["scenario", "data", "symlink"])
def test_write_gif_refuses_a_loaded_input(tmp_path, which):
    scenario, csv = copied_playback(tmp_path)
    stepped_env(scenario)  # loads the scenario: its files are inputs of this process
    target = {"scenario": scenario, "data": csv, "symlink": tmp_path / "link.gif"}[which]
    if which == "symlink":
        target.symlink_to(csv)
    before = {p: snapshot(p) for p in (scenario, csv)}
    with pytest.raises(vomcts.Error, match=r"write_gif .*is the input .*the same file"):
        vomcts.write_gif(frames(), target)
    assert {p: snapshot(p) for p in (scenario, csv)} == before


def write_both(tmp_path, target):
    """Tries both writers on `target`; returns their two errors' texts (None when it was written)."""
    env = stepped_env(PAPER)
    out = []
    for write in (lambda: env.save_record(target), lambda: vomcts.write_gif(frames(), target)):
        try:
            write()
            out.append(None)
        except vomcts.Error as e:
            out.append(str(e))
    return out


def test_outputs_refuse_a_folder(tmp_path):
    folder = tmp_path / "out"
    folder.mkdir()
    (folder / "keep.txt").write_text("keep")
    for err in write_both(tmp_path, folder):
        assert err is not None and "is a directory" in err
    assert folder.is_dir() and os.listdir(folder) == ["keep.txt"]


def test_outputs_keep_a_hard_linked_pair(tmp_path):
    a, b = tmp_path / "a.out", tmp_path / "b.out"
    a.write_text("old")
    os.link(a, b)
    for err in write_both(tmp_path, a):
        assert err is not None and "hard links" in err
    assert a.read_text() == b.read_text() == "old" and os.stat(a).st_nlink == 2
    assert os.stat(a).st_ino == os.stat(b).st_ino
    assert sorted(os.listdir(tmp_path)) == ["a.out", "b.out"]


def test_outputs_refuse_a_read_only_target(tmp_path):
    target = tmp_path / "r.out"
    target.write_text("keep")
    target.chmod(0o444)
    before = snapshot(target)
    for err in write_both(tmp_path, target):
        assert err is not None and "not writable" in err
    assert snapshot(target) == before
    assert os.listdir(tmp_path) == ["r.out"]


def test_replaced_output_keeps_its_mode(tmp_path):
    record, gif = tmp_path / "r.json", tmp_path / "r.gif"
    for p in (record, gif):
        p.write_text("old")
        p.chmod(0o640)
    env = stepped_env(PAPER)
    env.save_record(record)
    assert json.loads(record.read_text())["summary"]["hash"] == env.episode_hash
    assert stat.S_IMODE(os.stat(record).st_mode) == 0o640
    vomcts.write_gif(frames(), gif)
    assert gif.read_bytes()[:6] == b"GIF89a" and stat.S_IMODE(os.stat(gif).st_mode) == 0o640
    assert sorted(os.listdir(tmp_path)) == ["r.gif", "r.json"]

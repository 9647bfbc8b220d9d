"""read_run() reads a CLI run into pandas and refuses a mangled run directory."""

import json
import shutil

import pytest

import starling


def copy_of(run, tmp_path):
    out = tmp_path / "run"
    shutil.copytree(run, out)
    return out


def test_reads_a_cli_run(dense_cli_run):
    run = starling.read_run(dense_cli_run)
    assert list(run.trajectory.columns) == ["t", "id", "x", "y", "h", "psi", "V", "hdot", "mode"]
    assert len(run.trajectory) == 50 * 21 and run.trajectory.id.dtype == "int64"
    assert set(run.trajectory["mode"]) <= {"collective", "evasion", "following"}
    assert list(run.leader.columns) == ["t", "x", "y", "h", "vx", "vy", "vh"] and len(run.leader) == 21
    assert len(run.obstacles) == 21 * run.summary["obstacle_count"]
    assert list(run.metrics.columns)[:3] == ["t", "order", "safety"] and len(run.metrics) == 21
    assert run.summary == json.loads((dense_cli_run / "summary.json").read_text())
    assert run.scenario["seed"] == 3 and run.scenario["duration"] == 2.0
    assert run.timing["threads"] == 1
    # The summary's minimum is over every step, the CSV's over the recorded samples.
    assert run.metrics.order.min() >= run.summary["order"]["min"]
    assert run.metrics.order.iloc[-1] == run.summary["final"]["order"]


def mangle_last_line(d):
    f = d / "metrics.csv"
    f.write_bytes(f.read_bytes()[:-5])


def drop_column(d):
    f = d / "leader.csv"
    lines = f.read_text().splitlines(keepends=True)
    f.write_text("".join(",".join(l.rstrip("\n").split(",")[:-1]) + "\n" for l in lines))


def replace_in(file, line, old, new):
    def mangle(d):
        lines = (d / file).read_text().splitlines(keepends=True)
        assert old in lines[line - 1]
        lines[line - 1] = lines[line - 1].replace(old, new, 1)
        (d / file).write_text("".join(lines))
    return mangle


def other_version(d):
    s = json.loads((d / "summary.json").read_text())
    s["format_version"] = 2
    (d / "summary.json").write_text(json.dumps(s))


def empty(d):
    (d / "obstacles.csv").write_text("")


@pytest.mark.parametrize("mangle, where", [
    (mangle_last_line, "metrics.csv:22"),
    (drop_column, "leader.csv:1: missing column \"vh\""),
    (replace_in("trajectory.csv", 5, ",0.", ",abc"), "trajectory.csv:5"),
    (replace_in("leader.csv", 3, ",", ",nan"), "leader.csv:3"),
    (other_version, "summary.json"),
    (empty, "obstacles.csv:1: empty file"),
    (replace_in("metrics.csv", 4, ",0,", ",1.5,"), "metrics.csv:4"),
])
def test_refuses_a_mangled_run_with_file_and_line(dense_cli_run, tmp_path, mangle, where):
    d = copy_of(dense_cli_run, tmp_path)
    mangle(d)
    with pytest.raises(starling.RunDirError) as e:
        starling.read_run(d)
    assert where in str(e.value)


def test_tolerates_extra_columns(dense_cli_run, tmp_path):
    d = copy_of(dense_cli_run, tmp_path)
    f = d / "leader.csv"
    lines = f.read_text().splitlines()
    f.write_text("\n".join([lines[0] + ",extra"] + [l + ",1" for l in lines[1:]]) + "\n")
    run = starling.read_run(d)
    assert list(run.leader.columns) == ["t", "x", "y", "h", "vx", "vy", "vh"] and len(run.leader) == 21


def test_refuses_a_directory_that_is_not_a_run(tmp_path):
    with pytest.raises(starling.RunDirError, match="summary.json"):
        starling.read_run(tmp_path)

"""The examples in examples/ run (short), headless."""

import subprocess
import sys

from conftest import SOURCE


def example(name, *args):
    return subprocess.run([sys.executable, str(SOURCE / "examples" / name), *args], check=True, capture_output=True,
                          text=True).stdout


def test_python_controller_then_plot(tmp_path):
    out = tmp_path / "run"
    text = example("python_controller.py", "--out", str(out), "--duration", "2")
    assert "80 steps" in text and (out / "summary.json").exists()
    png = tmp_path / "run.png"
    assert example("plot_run.py", str(out), "--out", str(png)).strip() == str(png)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_random_policy_episode():
    assert "steps of 4 x dt" in example("random_policy.py", "--duration", "1")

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


def test_estimates_under_noise_sees_the_cylinders():
    # Without noise the typical estimate of obstacle_dense's 10 m cylinders is 10 m.
    lines = example("estimates_under_noise.py", "--noise", "0", "--seconds", "12").strip().splitlines()
    assert "radii in the file: 10 m" in lines[0]
    noise, held, radii, count = (cell.strip() for cell in lines[-1].split("|"))
    assert noise == "0" and float(held) > 0 and int(count) > 0
    assert radii.split(" / ")[1] == "10.00"

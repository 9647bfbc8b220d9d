"""scripts/track_errors.py, perception's estimates against the truth over a run: exact
ranges give static cylinders no velocity, range noise gives them some, and weighing fitted
centres by the fit's own covariance (`sensor.track_fit_covariance`) gives them less."""

import importlib.util
import subprocess
import sys

import numpy as np

from conftest import SOURCE, scenario_path

SCRIPT = str(SOURCE / "scripts" / "track_errors.py")


def load_script():
    spec = importlib.util.spec_from_file_location("track_errors", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def static_velocity_errors(*overrides):
    import starling

    te = load_script()
    scenario = starling.load_scenario(scenario_path("obstacle_dense"), ["duration=8", *overrides])
    rows, unmatched = te.collect(starling.Simulation(scenario, seed=2, threads=1), match=5.0, moving_speed=0.1)
    assert unmatched == 0
    errors = np.array([r[4] for r in rows if not r[3]])
    assert len(errors) > 1000, "the flock meets the first cylinders within 8 s"
    return errors


def test_exact_ranges_see_static_cylinders_standing_still():
    assert np.percentile(static_velocity_errors(), 90) < 0.05


def test_the_fit_covariance_halves_the_velocity_error_range_noise_causes():
    fixed = static_velocity_errors("sensor.range_noise=0.03", "sensor.track_fit_covariance=false")
    weighed = static_velocity_errors("sensor.range_noise=0.03", "sensor.track_fit_covariance=true")
    assert np.percentile(fixed, 90) > 1.0
    assert np.percentile(weighed, 50) < 0.6 * np.percentile(fixed, 50)
    assert np.percentile(weighed, 99) < 0.5 * np.percentile(fixed, 99)


def test_a_bad_scenario_is_an_error_not_a_traceback(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nduration: -1\n")
    r = subprocess.run([sys.executable, SCRIPT, str(bad)], capture_output=True, text=True)
    assert r.returncode == 2
    assert "bad.yaml" in r.stderr and "Traceback" not in r.stderr

"""scripts/random_scenes.py, the generator of the unseen scenes docs/RESULTS.md reports on:
every scene it draws is one the simulator accepts and flies, the same seed draws the same
scenes, and `report` summarises a sweep over them."""

import csv
import importlib.util
import json
import math
import subprocess
import sys

from conftest import EXE, SOURCE

SCRIPT = str(SOURCE / "scripts" / "random_scenes.py")


def generate(out, *args):
    subprocess.run([sys.executable, SCRIPT, "generate", "--out", str(out), *args], check=True, capture_output=True)
    return sorted(out.glob("scene_*.yaml"))


def test_every_generated_scene_loads_and_flies(tmp_path):
    scenes = generate(tmp_path, "--count", "10", "--seed", "11", "--urban", "0.5")
    assert len(scenes) == 10
    rows = list(csv.DictReader(open(tmp_path / "scenes.csv")))
    assert [r["scene"] + ".yaml" for r in rows] == [s.name for s in scenes]
    assert any(r["ground"] for r in rows), "--urban 0.5 draws some urban scenes"
    for scene in scenes:
        subprocess.run([EXE, "run", str(scene), "--out", str(tmp_path / "runs" / scene.stem), "--quiet",
                        "--set", "duration=0.5", "--threads", "1"], check=True, capture_output=True, text=True)


def test_the_same_seed_draws_the_same_scenes(tmp_path):
    a = generate(tmp_path / "a", "--count", "6", "--seed", "4")
    b = generate(tmp_path / "b", "--count", "6", "--seed", "4")
    assert [p.read_text() for p in a] == [p.read_text() for p in b]
    c = generate(tmp_path / "c", "--count", "6", "--seed", "5")
    assert [p.read_text() for p in a] != [p.read_text() for p in c]


def test_report_summarises_a_sweep_over_the_scenes(tmp_path):
    generate(tmp_path, "--count", "4", "--seed", "2")
    runs = []
    for name in ("filtered", "filtered_flat"):  # the directory's name labels the profile
        sweep = (tmp_path / f"sweep_{name}.yaml").read_text().replace("set:\n", "set:\n  duration: 0.5\n")
        (tmp_path / f"short_{name}.yaml").write_text(sweep)
        runs.append(tmp_path / name)
        subprocess.run([EXE, "sweep", str(tmp_path / f"short_{name}.yaml"), "--out", str(runs[-1]), "--jobs", "1",
                        "--no-plots"], check=True, capture_output=True, text=True)
    done = subprocess.run([sys.executable, SCRIPT, "report", str(tmp_path), *(str(r / "runs.csv") for r in runs)],
                          check=True, capture_output=True, text=True)
    for profile in ("safety_filter", "safety_filter_flat"):
        rows = [line.split("|") for line in done.stdout.splitlines() if line.startswith(f"| olfati_saber | {profile} |")]
        table = [r for r in rows if ":" in r[3]]  # feasible: N, leader makes it impossible: N
        scenes = sum(int(r[3].split(":")[1]) for r in table)
        assert scenes == 4, done.stdout
        # The feasible scenes again, split by whether a moving obstacle passes through another.
        feasible = sum(int(r[3].split(":")[1]) for r in table if r[3].strip().startswith("feasible"))
        split = [r for r in rows if r[3].strip() in ("yes", "no")]
        assert len(split) == 2 and sum(int(r[4]) for r in split) == feasible, done.stdout


def test_explain_finds_every_uav_that_touched_an_obstacle(tmp_path):
    # A box across the path of a swarm that only tracks its leader, in the generator's format.
    (tmp_path / "scene_000.yaml").write_text(
        "name: scene_000\nseed: 3\nduration: 4\nrecord_every: 1\n"
        "swarm:\n  count: 6\n  init: {x: [0, 4], y: [0, 4], h: [0, 4]}\n"
        "controller: {type: leader_tracking}\nsensor: {type: oracle}\n"
        "leader:\n  start: [2, 2, 2]\n  velocity: [8, 0, 0]\n"
        "obstacles:\n"
        '  - {shape: "box", center: [25.0, 2.0, 2.0], size: [4.0, 30.0, 30.0]}\n'
        '  - {shape: "sphere", center: [10.0, 60.0, 2.0], radius: 3.0}\n')
    run = tmp_path / "runs" / "scene_000"
    subprocess.run([EXE, "run", str(tmp_path / "scene_000.yaml"), "--out", str(run), "--quiet"], check=True)
    touched = json.load(open(run / "summary.json"))["contacts"]["uavs_ever_in_obstacle_zone"]
    assert touched > 0
    done = subprocess.run([sys.executable, SCRIPT, "explain", str(tmp_path), str(run)],
                          check=True, capture_output=True, text=True)
    assert f"scene_000 {touched}" in done.stdout
    assert f"| box | static | side | collective | {touched} |" in done.stdout


def test_explain_measures_a_building_by_its_triangles():
    spec = importlib.util.spec_from_file_location("random_scenes", SCRIPT)
    scenes = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(scenes)
    obj = SOURCE / "assets" / "buildings" / "lshape.obj"  # x in [-14, 14], y in [-12, 12], 40 m, the corner x > -4, y < 2 cut out
    building = {"shape": "mesh", "position": [0, 0, 0], "yaw": 0.0, "scale": 1.0,
                "_bounds": scenes.obj_bounds(obj), "_triangles": scenes.obj_triangles(obj)}
    in_the_notch = (5.0, -5.0, 10.0)
    assert scenes.surface_distance(building, in_the_notch, 0.0) < 0, "inside the bounding box"
    distance, _ = scenes.mesh_contact(building, in_the_notch, 0.0)
    assert abs(distance - 7.0) < 1e-9  # to the face y = 2
    assert scenes.where_touched(building, (0.0, 5.0, 40.3), 0.0) == "above"
    assert scenes.where_touched(building, (5.0, 1.7, 10.0), 0.0) == "side"
    # Turned a quarter and doubled, the same point of the building is as far, times two.
    turned = dict(building, yaw=math.pi / 2, scale=2.0)
    assert abs(scenes.mesh_contact(turned, (10.0, 10.0, 20.0), 0.0)[0] - 14.0) < 1e-9


def test_a_moving_obstacle_that_passes_through_another_is_flagged():
    spec = importlib.util.spec_from_file_location("random_scenes", SCRIPT)
    scenes = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(scenes)
    cylinder = {"shape": "cylinder", "center": [0.0, 0.0], "radius": 5.0, "z": [0.0, 20.0]}
    # A 4-m box 20 m from the axis of a 5-m cylinder, moving back and forth toward it: sent to
    # x = 8 its near face stops at x = 6, 1 m short of the surface; sent to x = 6 it reaches x = 4.
    box = lambda to_x: {"shape": "box", "center": [20.0, 0.0, 10.0], "size": [4.0, 4.0, 4.0],
                        "motion": {"type": "back_and_forth", "to": [to_x, 0.0, 10.0], "speed": 5.0}}
    assert not scenes.moving_crosses([cylinder, box(8.0)], 10.0)
    assert scenes.moving_crosses([cylinder, box(6.0)], 10.0)
    # Above the cylinder's top it passes over, not through; a static overlap is not a crossing.
    high = dict(box(0.0), center=[20.0, 0.0, 23.0], motion={"type": "back_and_forth", "to": [0.0, 0.0, 23.0], "speed": 5.0})
    assert not scenes.moving_crosses([cylinder, high], 10.0)
    assert not scenes.moving_crosses([cylinder, dict(cylinder, center=[3.0, 0.0])], 10.0)


def test_no_crossings_draws_scenes_where_no_moving_obstacle_passes_through_another(tmp_path):
    plain = generate(tmp_path / "plain", "--count", "12", "--seed", "1")
    clear = generate(tmp_path / "clear", "--count", "12", "--seed", "1", "--no-crossings")
    rows = lambda d: list(csv.DictReader(open(d / "scenes.csv")))
    assert any(r["moving_crosses_obstacle"] == "1" for r in rows(tmp_path / "plain")), \
        "the plain scenes must have crossings for this test to mean something"
    assert all(r["moving_crosses_obstacle"] == "0" for r in rows(tmp_path / "clear"))
    # The same swarms, leaders and obstacle counts; moving obstacles are kept, not dropped.
    for a, b in zip(rows(tmp_path / "plain"), rows(tmp_path / "clear")):
        assert (a["uavs"], a["leader_path"], a["obstacles"]) == (b["uavs"], b["leader_path"], b["obstacles"])
    moving = lambda d: sum(int(r["moving"]) for r in rows(d))
    assert moving(tmp_path / "clear") >= 0.8 * moving(tmp_path / "plain")
    assert "--no-crossings" in (tmp_path / "clear" / "sweep_safe.yaml").read_text()
    assert [p.read_text() for p in plain] != [p.read_text() for p in clear]

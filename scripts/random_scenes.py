#!/usr/bin/env python3
"""Random complex scenes for testing controllers on scenes nobody tuned them to.

    python3 scripts/random_scenes.py generate --count 200 --seed 1 --out out/scenes
    build/src/cli/starling sweep out/scenes/sweep_safe.yaml --out out/scenes/safe --jobs 2
    build/src/cli/starling sweep out/scenes/sweep_calibrated.yaml --out out/scenes/calibrated --jobs 2
    build/src/cli/starling sweep out/scenes/sweep_filtered.yaml --out out/scenes/filtered --jobs 2
    python3 scripts/random_scenes.py report out/scenes out/scenes/safe/runs.csv out/scenes/calibrated/runs.csv \
        out/scenes/filtered/runs.csv

`generate` writes scene_NNN.yaml (docs/SCENARIOS.md), a catalogue scenes.csv (one row per
scene: what was drawn, the leader-path checks below, and whether a moving obstacle ever passes
through another one, `moving_crosses_obstacle`) and six sweep files: the starling
safe profile with the plain baseline, the calibrated profile, the baseline with the safety
filter (docs/MODEL.md, "The safety filter"; its runs are a sweep directory named `filtered`), and
the safe profile and the filtered baseline again with `sensor.chains: flat` (docs/MODEL.md,
Sensing, "Walls and buildings"; directories `safe_flat` and `filtered_flat`), and the safe profile
over the circle fits' two model-error settings, `sensor.fit_min_hits` and `sensor.track_fit_hit_sigma`
(`sweep_fit_model.yaml`; docs/MODEL.md, Sensing, Tracking, "Manoeuvres"). Each scene
draws, from its own seeded stream:
  - a swarm of 10-200 UAVs (log-uniform), its initial box grown with the cube root of the count;
  - a leader path: straight, turning (constant turn rate), climbing, or an expression path
    of sines like the paper's third experiment; 6-10 m/s;
  - 0.25, 0.5 or 1 obstacle per 20 m of path (density), placed along the path within
    +-30 m of it, at least 15 m of path from the start: cylinders of radius 2-20 m (tall or
    short), spheres of radius 2-12 m and boxes of 4-30 m edges at the path's altitude; a
    fifth of them move (back and forth or at constant velocity, 2-10 m/s);
  - with --urban F, a fraction F of the scenes is urban (drawn from a stream of its own, so
    the other scenes are those of --urban 0): a ground plane 15 m below the leader's lowest
    point, and half of the obstacles OBJ buildings from assets/buildings/ standing on it
    (scale 0.6-1.5, any yaw, never moving);
  - with --no-crossings, an obstacle that a moving one would pass through, or that would pass
    through another while it moves, is redrawn (the test of `moving_crosses_obstacle`), so no
    gap between two obstacles closes to nothing; a moving one is redrawn until a moving one
    fits, so the scenes keep their share of moving obstacles. The scenes differ from those
    without it from the first redrawn obstacle on.
The leader-path checks flag, and `report` lists apart, scenes whose leader itself makes
safety impossible: the leader ends the run within 1 m of an obstacle surface (the swarm
converges on a point it may not enter), or passes, outside both, between two obstacle surfaces
whose distances from it add up to less than 2 m (a gap narrower than two UAV bodies). A
building's distance is taken to its bounding box, so these checks are conservative there.

`report` prints a Markdown summary per (controller, profile): scenes fully safe (min safety
1), the rule-of-three 95 % upper bound on the unsafe fraction when none failed, UAV-UAV
contacts, and the unsafe scenes with what they contain. `explain` reads recorded runs of
the scenes (`starling run scene_NNN.yaml --out DIR/scene_NNN`) and classifies each UAV's
first contact with an obstacle: its shape, whether it moves, the part touched (side, top or
bottom) and the UAV's recorded mode; contacts are looked for at the recorded samples
(`record_every`), a building's against its OBJ triangles, the ground's not at all. Python 3
standard library only.
"""

import argparse
import csv
import json
import math
import os
import pathlib
import random
import re
import sys

SAMPLE_DT = 0.1  # s, leader-path sampling for placement and checks
ROOT = pathlib.Path(__file__).resolve().parent.parent
BUILDINGS = ROOT / "assets" / "buildings"


def obj_bounds(path):
    """(min, max) corners of an OBJ file's vertices."""
    vs = [tuple(float(x) for x in line.split()[1:4]) for line in open(path) if line.startswith("v ")]
    return tuple(min(v[k] for v in vs) for k in range(3)), tuple(max(v[k] for v in vs) for k in range(3))


def obj_triangles(path):
    """The triangles of an OBJ file (each polygon a fan), as vertex triples."""
    vs, tris = [], []
    for line in open(path):
        w = line.split()
        if w and w[0] == "v":
            vs.append(tuple(float(x) for x in w[1:4]))
        elif w and w[0] == "f":
            idx = [int(x.split("/")[0]) for x in w[1:]]
            idx = [i - 1 if i > 0 else len(vs) + i for i in idx]
            tris += [(vs[idx[0]], vs[idx[k]], vs[idx[k + 1]]) for k in range(1, len(idx) - 1)]
    return tris


def closest_on_triangle(p, a, b, c):
    """The point of triangle abc nearest p (Ericson, Real-Time Collision Detection, 5.1.5)."""
    sub3 = lambda u, v: (u[0] - v[0], u[1] - v[1], u[2] - v[2])
    dot = lambda u, v: u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
    at = lambda o, u, k: (o[0] + k * u[0], o[1] + k * u[1], o[2] + k * u[2])
    ab, ac, ap = sub3(b, a), sub3(c, a), sub3(p, a)
    d1, d2 = dot(ab, ap), dot(ac, ap)
    if d1 <= 0 and d2 <= 0:
        return a
    bp = sub3(p, b)
    d3, d4 = dot(ab, bp), dot(ac, bp)
    if d3 >= 0 and d4 <= d3:
        return b
    vc = d1 * d4 - d3 * d2
    if vc <= 0 and d1 >= 0 and d3 <= 0:
        return at(a, ab, d1 / (d1 - d3))
    cp = sub3(p, c)
    d5, d6 = dot(ab, cp), dot(ac, cp)
    if d6 >= 0 and d5 <= d6:
        return c
    vb = d5 * d2 - d1 * d6
    if vb <= 0 and d2 >= 0 and d6 <= 0:
        return at(a, ac, d2 / (d2 - d6))
    va = d3 * d6 - d5 * d4
    if va <= 0 and d4 - d3 >= 0 and d5 - d6 >= 0:
        return at(b, sub3(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6)))
    denom = 1.0 / (va + vb + vc)
    v, w = vb * denom, vc * denom
    return tuple(a[k] + ab[k] * v + ac[k] * w for k in range(3))


def mesh_contact(o, p, t):
    """(distance, p less the nearest point) from p to a building's triangles, in metres. Unsigned:
    a UAV wholly inside a building touches no triangle, as in Bullet (docs/MODEL.md)."""
    c = centre_at(o, t)
    yaw, sc = o.get("yaw", 0.0), o.get("scale", 1.0)
    dx, dy, dz = p[0] - c[0], p[1] - c[1], p[2] - c[2]
    local = ((math.cos(yaw) * dx + math.sin(yaw) * dy) / sc, (-math.sin(yaw) * dx + math.cos(yaw) * dy) / sc, dz / sc)
    best = None
    for tri in o["_triangles"]:
        q = closest_on_triangle(local, *tri)
        off = tuple(sc * (local[k] - q[k]) for k in range(3))  # a turn about the vertical keeps heights and lengths
        d = math.sqrt(sum(x * x for x in off))
        if best is None or d < best[0]:
            best = (d, off)
    return best


def leader_path(rng):
    """(kind, velocity expressions, python velocity function of t)."""
    speed = rng.uniform(6, 10)
    heading = rng.uniform(0.1, 1.4)  # into the first quadrant, away from the initial box
    kind = rng.choice(["straight", "turning", "climbing", "expression"])
    if kind == "straight":
        vx, vy, vh = speed * math.cos(heading), speed * math.sin(heading), rng.uniform(-0.5, 1.5)
        return kind, [round(vx, 4), round(vy, 4), round(vh, 4)], lambda t: (vx, vy, vh)
    if kind == "climbing":
        vx, vy, vh = speed * math.cos(heading), speed * math.sin(heading), rng.uniform(2, 4)
        return kind, [round(vx, 4), round(vy, 4), round(vh, 4)], lambda t: (vx, vy, vh)
    if kind == "turning":
        w = rng.choice([-1, 1]) * rng.uniform(0.02, 0.06)  # rad/s
        s, h0, w = round(speed, 4), round(heading, 4), round(w, 4)
        exprs = [f"{s}*cos({h0}+{w}*t)", f"{s}*sin({h0}+{w}*t)", 0]
        return kind, exprs, lambda t: (s * math.cos(h0 + w * t), s * math.sin(h0 + w * t), 0.0)
    a, b, c = round(speed, 4), round(rng.uniform(3, 6), 4), round(rng.uniform(0.5, 2), 4)
    t1, t2, t3 = round(rng.uniform(12, 24), 3), round(rng.uniform(12, 24), 3), round(rng.uniform(4, 8), 3)
    exprs = [f"{a}*cos(t/{t1})", f"{b}+{b}*sin(t/{t2})", f"{c}*sin(t/{t3})"]
    return kind, exprs, lambda t: (a * math.cos(t / t1), b + b * math.sin(t / t2), c * math.sin(t / t3))


def integrate(velocity, duration):
    """Leader positions at t = 0, SAMPLE_DT, ... (midpoint rule)."""
    p, out, t = [0.0, 0.0, 0.0], [(0.0, 0.0, 0.0)], 0.0
    while t < duration - 1e-9:
        v = velocity(t + 0.5 * SAMPLE_DT)
        p = [p[k] + SAMPLE_DT * v[k] for k in range(3)]
        t += SAMPLE_DT
        out.append(tuple(p))
    return out


def centre_at(o, t):
    """Obstacle centre (x, y, h) at time t for the motions the generator writes."""
    if "position" in o:  # a building: its mesh origin, never moving
        return list(o["position"])
    c = list(o["center"]) + ([0.0] if len(o["center"]) == 2 else [])
    m = o.get("motion")
    if not m:
        return c
    if m["type"] == "constant_velocity":
        v = list(m["velocity"]) + ([0.0] if len(m["velocity"]) == 2 else [])
        return [c[k] + v[k] * t for k in range(3)]
    to = list(m["to"]) + ([c[2]] if len(m["to"]) == 2 else [])
    length = math.dist(c, to)
    s = (m["speed"] * t) % (2 * length)
    f = (s if s <= length else 2 * length - s) / length
    return [c[k] + f * (to[k] - c[k]) for k in range(3)]


def surface_distance(o, p, t):
    """Distance from point p to obstacle o's surface (negative inside), at time t."""
    c = centre_at(o, t)
    if o["shape"] == "cylinder":
        radial = math.hypot(p[0] - c[0], p[1] - c[1]) - o["radius"]
        lo, hi = o["z"]
        vertical = max(lo - p[2], p[2] - hi)
        return max(radial, vertical) if radial < 0 or vertical < 0 else math.hypot(max(radial, 0), max(vertical, 0))
    if o["shape"] == "sphere":
        return math.dist(p, c) - o["radius"]
    if o["shape"] == "mesh":  # the bounding box, in the building's frame
        lo, hi = o["_bounds"]
        yaw, sc = o.get("yaw", 0.0), o.get("scale", 1.0)
        dx, dy, dz = p[0] - c[0], p[1] - c[1], p[2] - c[2]
        lx, ly = math.cos(yaw) * dx + math.sin(yaw) * dy, -math.sin(yaw) * dx + math.cos(yaw) * dy
        mid = [0.5 * (lo[k] + hi[k]) for k in range(3)]
        return sc * box_distance((lx / sc, ly / sc, dz / sc), mid, [hi[k] - lo[k] for k in range(3)])
    return box_distance(p, c, o["size"])


def box_distance(p, centre, size):
    """Distance from p to the surface of an axis-aligned box (negative inside)."""
    d = [abs(p[k] - centre[k]) - 0.5 * size[k] for k in range(3)]
    outside = math.sqrt(sum(max(x, 0) ** 2 for x in d))
    return outside if outside > 0 else max(d)


def make_obstacle(rng, p, direction, box_hi):
    """One obstacle near path point p (x, y, h) with unit horizontal path direction."""
    side = (-direction[1], direction[0])
    kind = rng.choices(["cylinder", "sphere", "box"], weights=[0.5, 0.25, 0.25])[0]
    lateral = rng.uniform(-30, 30)
    x, y = p[0] + lateral * side[0], p[1] + lateral * side[1]
    h = p[2] + rng.uniform(-5, 5)
    if kind == "cylinder":
        r = round(rng.uniform(2, 20), 2)
        tall = rng.random() < 0.7
        z = [-50, 400] if tall else [round(h - rng.uniform(5, 20), 2), round(h + rng.uniform(2, 20), 2)]
        o = {"shape": "cylinder", "center": [round(x, 2), round(y, 2)], "radius": r, "z": z}
        reach = r
    elif kind == "sphere":
        r = round(rng.uniform(2, 12), 2)
        o = {"shape": "sphere", "center": [round(x, 2), round(y, 2), round(h, 2)], "radius": r}
        reach = r
    else:
        size = [round(rng.uniform(4, 30), 2) for _ in range(3)]
        o = {"shape": "box", "center": [round(x, 2), round(y, 2), round(h, 2)], "size": size}
        reach = 0.5 * math.hypot(size[0], size[1])
    if rng.random() < 0.2:
        speed = round(rng.uniform(2, 10), 2)
        a = rng.uniform(0, 2 * math.pi)
        if rng.random() < 0.5:
            dist = rng.uniform(20, 50)
            to = [round(o["center"][0] + dist * math.cos(a), 2), round(o["center"][1] + dist * math.sin(a), 2)]
            if kind != "cylinder":
                to.append(o["center"][2])
            o["motion"] = {"type": "back_and_forth", "to": to, "speed": speed}
        else:
            v = [round(speed * math.cos(a), 2), round(speed * math.sin(a), 2)] + ([] if kind == "cylinder" else [0])
            o["motion"] = {"type": "constant_velocity", "velocity": v}
    return o, reach


def make_building(rng, p, direction, ground, files):
    """One OBJ building standing on the ground near path point p."""
    side = (-direction[1], direction[0])
    lateral = rng.uniform(-30, 30)
    name = rng.choice(sorted(files))
    scale, yaw = round(rng.uniform(0.6, 1.5), 3), round(rng.uniform(0, 2 * math.pi), 4)
    o = {"shape": "mesh", "file": files[name][0],
         "position": [round(p[0] + lateral * side[0], 2), round(p[1] + lateral * side[1], 2), ground],
         "yaw": yaw, "scale": scale, "_bounds": files[name][1]}
    lo, hi = files[name][1]
    reach = scale * max(math.hypot(x, y) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]))
    return o, reach


def clear_of_start(o, reach, box_hi):
    """The loader refuses obstacles over the initial box; keep a wide berth (and of moving paths)."""
    c = o["center"] if "center" in o else o["position"]
    span = 0.0
    m = o.get("motion")
    if m:
        span = 60.0
    return math.hypot(c[0] - 0.5 * box_hi, c[1] - 0.5 * box_hi) > reach + box_hi + 10.0 + span


def yaml_value(v):
    if isinstance(v, list):
        return "[" + ", ".join(yaml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {yaml_value(x)}" for k, x in v.items()) + "}"
    if isinstance(v, str):
        return '"' + v + '"'
    return repr(v) if isinstance(v, float) else str(v)


def leader_checks(obstacles, path, duration):
    """(ends_at_obstacle, pinched_gap): the leader-made impossibilities of the module doc."""
    end = path[-1]
    ends = any(surface_distance(o, end, duration) < 1.0 for o in obstacles)
    pinched = False
    for i, p in enumerate(path[::5]):
        t = 5 * i * SAMPLE_DT
        gaps = sorted(d for d in (surface_distance(o, p, t) for o in obstacles) if d > 0)
        if len(gaps) >= 2 and gaps[0] + gaps[1] < 2.0:
            pinched = True  # between two surfaces less than 2 m apart (approximately: along the line through p)
            break
    return ends, pinched


def footprint(o, t):
    """(kind, centre or lower corner, radius or upper corner, z range) of o at time t: a circle
    for cylinders and spheres (a sphere over its heights), a rectangle for boxes, the bounding
    circle of a building's footprint."""
    c = centre_at(o, t)
    if o["shape"] == "cylinder":
        return "circle", c[:2], o["radius"], tuple(o["z"])
    if o["shape"] == "sphere":
        return "circle", c[:2], o["radius"], (c[2] - o["radius"], c[2] + o["radius"])
    if o["shape"] == "mesh":
        lo, hi = o["_bounds"]
        sc = o.get("scale", 1.0)
        r = sc * max(math.hypot(x, y) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]))
        return "circle", c[:2], r, (c[2] + sc * lo[2], c[2] + sc * hi[2])
    h = [0.5 * v for v in o["size"]]
    return "rect", (c[0] - h[0], c[1] - h[1]), (c[0] + h[0], c[1] + h[1]), (c[2] - h[2], c[2] + h[2])


def overlap(a, b):
    """Whether two footprints from footprint() share a point (their heights and their shapes)."""
    if a[3][1] <= b[3][0] or b[3][1] <= a[3][0]:
        return False
    if a[0] == "rect" and b[0] == "rect":
        return all(a[1][k] < b[2][k] and b[1][k] < a[2][k] for k in range(2))
    if a[0] == "circle" and b[0] == "circle":
        return math.dist(a[1], b[1]) < a[2] + b[2]
    circle, rect = (a, b) if a[0] == "circle" else (b, a)
    near = [min(max(circle[1][k], rect[1][k]), rect[2][k]) for k in range(2)]
    return math.dist(near, circle[1]) < circle[2]


def crossing_times(duration):
    return [k * 0.25 for k in range(int(duration / 0.25) + 1)]


def moving_crosses(obstacles, duration):
    """Whether some moving obstacle ever overlaps another obstacle (sampled every 0.25 s): the
    generator lets obstacles pass through each other, and a UAV between the two then has a gap
    that closes to nothing (generated scene_153, docs/RESULTS.md)."""
    for t in crossing_times(duration):
        shapes = [footprint(o, t) for o in obstacles]
        for i, o in enumerate(obstacles):
            if "motion" in o and any(overlap(shapes[i], shapes[j]) for j in range(len(obstacles)) if j != i):
                return True
    return False


def crosses_any(o, obstacles, duration):
    """Whether o and one of `obstacles`, one of the two moving, ever overlap (the test of
    moving_crosses, for one obstacle more)."""
    others = obstacles if "motion" in o else [b for b in obstacles if "motion" in b]
    if not others:
        return False
    return any(overlap(footprint(o, t), footprint(b, t)) for t in crossing_times(duration) for b in others)


def generate_scene(index, seed, urban_fraction=0.0, scene_dir=None, no_crossings=False):
    rng = random.Random(seed * 1_000_003 + index)
    # Urban draws come from a stream of their own: --urban 0 gives the scenes it always gave.
    city = random.Random(seed * 1_000_003 + index + 0x5EED_0000)
    urban = city.random() < urban_fraction
    count = int(round(math.exp(rng.uniform(math.log(10), math.log(200)))))
    box = round(10.0 * (count / 50.0) ** (1.0 / 3.0), 2)
    duration = round(rng.uniform(40, 60), 1)
    kind, exprs, velocity = leader_path(rng)
    path = integrate(velocity, duration)
    density = rng.choice([0.25, 0.5, 1.0])
    length = sum(math.dist(path[i], path[i + 1]) for i in range(len(path) - 1))
    wanted = max(1, int(round(density * length / 20.0)))
    ground, files = None, {}
    if urban:
        ground = round(min(p[2] for p in path) - 15.0, 2)
        rel = lambda f: os.path.relpath(f, scene_dir).replace(os.sep, "/")
        files = {f.stem: (rel(f), obj_bounds(f)) for f in BUILDINGS.glob("*.obj")}
    obstacles, attempts = [], 0
    owe_moving = False  # a moving obstacle was redrawn for --no-crossings and is still to be placed
    while len(obstacles) < wanted and attempts < 50 * wanted:
        attempts += 1
        i = rng.randrange(len(path) - 1)
        if i * SAMPLE_DT * 6.0 < 15.0:
            continue  # the first 15 m (at least) of the path stay free
        d = (path[i + 1][0] - path[i][0], path[i + 1][1] - path[i][1])
        n = math.hypot(*d)
        if n < 1e-9:
            continue
        if urban and city.random() < 0.5:
            o, reach = make_building(city, path[i], (d[0] / n, d[1] / n), ground, files)
        else:
            o, reach = make_obstacle(rng, path[i], (d[0] / n, d[1] / n), box)
        if not clear_of_start(o, reach, box):
            continue
        if no_crossings:
            # A moving obstacle sweeps more ground and would be redrawn more often than a
            # static one: one that is redrawn is owed, and is placed before any static one.
            if owe_moving and "motion" not in o:
                continue
            if crosses_any(o, obstacles, duration):
                owe_moving = owe_moving or "motion" in o
                continue
            owe_moving = False
        obstacles.append(o)
    ends, pinched = leader_checks(obstacles, path, duration)
    lines = [
        f"# Generated by scripts/random_scenes.py (seed {seed}, scene {index}); leader path: {kind}.",
        f"name: scene_{index:03d}",
        "seed: 1",
        f"duration: {duration}",
        "swarm:",
        f"  count: {count}",
        f"  init: {{x: [0, {box}], y: [0, {box}], h: [0, {box}]}}",
        "sensor: {type: raycast}",
    ] + ([f"ground: {{height: {ground}}}"] if urban else []) + [
        "leader:",
        "  start: [0, 0, 0]",
        f"  velocity: {yaml_value(exprs)}",
        "obstacles:",
    ]
    written = lambda o: {k: v for k, v in o.items() if not k.startswith("_")}
    lines += [f"  - {yaml_value(written(o))}" for o in obstacles]
    moving = sum(1 for o in obstacles if "motion" in o)
    shapes = {s: sum(1 for o in obstacles if o["shape"] == s) for s in ("cylinder", "sphere", "box", "mesh")}
    row = {"scene": f"scene_{index:03d}", "uavs": count, "duration": duration, "leader_path": kind,
           "density": density, "obstacles": len(obstacles), "moving": moving, **shapes,
           "ground": "" if ground is None else ground,
           "leader_ends_at_obstacle": int(ends), "leader_pinched_gap": int(pinched),
           "moving_crosses_obstacle": int(moving_crosses(obstacles, duration))}
    return "\n".join(lines) + "\n", row


def generate(args):
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for k in range(args.count):
        text, row = generate_scene(k, args.seed, args.urban, out.resolve(), args.no_crossings)
        (out / f"{row['scene']}.yaml").write_text(text)
        rows.append(row)
    with open(out / "scenes.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    bases = "\n".join(f"  - {r['scene']}.yaml" for r in rows)
    urban = f" --urban {args.urban}" if args.urban else ""
    urban += " --no-crossings" if args.no_crossings else ""
    head = f"# Generated by scripts/random_scenes.py --count {args.count} --seed {args.seed}{urban}.\nbase:\n{bases}\nseeds: 1\n"
    (out / "sweep_safe.yaml").write_text(head + "controllers: [starling, olfati_saber]\nset:\n  controller.profile: safe\n")
    (out / "sweep_calibrated.yaml").write_text(head + "controllers: [starling]\nset:\n  controller.profile: calibrated\n")
    (out / "sweep_filtered.yaml").write_text(head + "controllers: [olfati_saber]\nset:\n  controller.safety_filter: true\n")
    # The two safety configurations with chains of flat clusters only (docs/MODEL.md, Sensing).
    flat = "  sensor.chains: flat\n"
    (out / "sweep_safe_flat.yaml").write_text(head + "controllers: [starling]\nset:\n  controller.profile: safe\n" + flat)
    (out / "sweep_filtered_flat.yaml").write_text(
        head + "controllers: [olfati_saber]\nset:\n  controller.safety_filter: true\n" + flat)
    # The circle fits' model error (docs/MODEL.md, Sensing, Tracking, "Manoeuvres"): a fourth hit
    # to test roundness, a per-hit error floor in the fit covariance. Measured before the overhang
    # split (Sensing, "Overhangs"), which it keeps off: its corner 3, 0 was sweep_safe's then.
    (out / "sweep_fit_model.yaml").write_text(
        head + "controllers: [starling]\nset:\n  controller.profile: safe\n  sensor.split_overhangs: false\n"
        "grid:\n  sensor.fit_min_hits: [3, 4]\n  sensor.track_fit_hit_sigma: [0, 0.05]\n")
    print(f"{args.count} scenes in {out}; catalogue {out / 'scenes.csv'}; sweeps sweep_safe.yaml, sweep_calibrated.yaml, "
          "sweep_filtered.yaml, sweep_safe_flat.yaml, sweep_filtered_flat.yaml, sweep_fit_model.yaml")


def report(args):
    scenes = {r["scene"]: r for r in csv.DictReader(open(pathlib.Path(args.scenes) / "scenes.csv"))}
    groups = {}
    for runs in args.runs:
        label = pathlib.Path(runs).parent.name
        for r in csv.DictReader(open(runs)):
            if r["status"] != "complete":
                sys.exit(f"{runs}: run {r['run_id']} of {r['scenario']} is {r['status']}: {r['message']}")
            groups.setdefault((r["controller"], label), []).append(r)
    print("| controller | profile | scenes | fully safe | unsafe, 95 % upper bound | scenes with UAV-UAV contact | mean order |")
    print("|---|---|---|---|---|---|---|")
    failures = []
    for apart in (False, True):
        for (controller, label), rows in sorted(groups.items()):
            chosen = [r for r in rows if impossible(scenes[r["scenario"]]) == apart]
            if not chosen:
                continue
            unsafe = [r for r in chosen if float(r["safety.min"]) < 1.0]
            n, k = len(chosen), len(unsafe)
            bound = f"0 (rule of three: < {3 / n:.3f})" if k == 0 else f"{k / n:.3f} (Wilson: < {wilson_upper(k, n):.3f})"
            touching = sum(1 for r in chosen if float(r["contacts.uav_contact_steps"]) > 0)
            order = sum(float(r["order.mean"]) for r in chosen) / n
            profile = profile_of(controller, label)
            kind = "leader makes it impossible" if apart else "feasible"
            print(f"| {controller} | {profile} | {kind}: {n} | {n - k} | {bound} | {touching} | {order:.3f} |")
            if not apart:
                failures += [(controller, profile, r) for r in unsafe]
    # Catalogues before the column lack it; scenes of --no-crossings all have none.
    crossings = {s.get("moving_crosses_obstacle") for s in scenes.values()}
    if crossings == {"0", "1"}:
        print("\nFeasible scenes by whether a moving obstacle ever passes through another one "
              "(`moving_crosses_obstacle` of scenes.csv):\n")
        print("| controller | profile | a moving obstacle crosses another | scenes | fully safe | UAVs ever in a zone |")
        print("|---|---|---|---|---|---|")
        for (controller, label), rows in sorted(groups.items()):
            for crossing in ("1", "0"):
                chosen = [r for r in rows if not impossible(scenes[r["scenario"]])
                          and scenes[r["scenario"]]["moving_crosses_obstacle"] == crossing]
                safe = sum(1 for r in chosen if float(r["safety.min"]) >= 1.0)
                touched = sum(int(r["contacts.uavs_ever_in_obstacle_zone"]) for r in chosen)
                print(f"| {controller} | {profile_of(controller, label)} | {'yes' if crossing == '1' else 'no'} "
                      f"| {len(chosen)} | {safe} | {touched} |")
    apart = [s for s in scenes.values() if impossible(s)]
    print(f"\nScenes whose leader makes safety impossible, reported apart ({len(apart)}): "
          + (", ".join(f"{s['scene']} ({'ends at an obstacle' if s['leader_ends_at_obstacle'] == '1' else 'gap under 2 m'})"
                       for s in apart) or "none"))
    if failures:
        print("\nUnsafe scenes:\n")
        print("| controller | profile | scene | UAVs | leader path | obstacles (moving) | min safety | UAVs ever in a zone |")
        print("|---|---|---|---|---|---|---|---|")
        for controller, profile, r in failures:
            s = scenes[r["scenario"]]
            print(f"| {controller} | {profile} | {s['scene']} | {s['uavs']} | {s['leader_path']} | {s['obstacles']} ({s['moving']}) "
                  f"| {float(r['safety.min']):.3f} | {r['contacts.uavs_ever_in_obstacle_zone']} |")


def scene_obstacles(path):
    """The obstacles of a scene this script wrote, read back from its flow-style lines."""
    obstacles = []
    for line in open(path):
        if line.startswith("  - {"):
            o = json.loads(re.sub(r"([{,]\s*)(\w+):", r'\1"\2":', line.strip()[2:]))
            if o["shape"] == "mesh":
                o["_bounds"] = obj_bounds(path.parent / o["file"])
                o["_triangles"] = obj_triangles(path.parent / o["file"])
            obstacles.append(o)
    return obstacles


def where_touched(o, p, t):
    """Which part of the obstacle a UAV at p touches: side, above (its top) or below (its bottom)."""
    if o["shape"] == "mesh":  # from the nearest point of its triangles, as for a sphere
        off = mesh_contact(o, p, t)[1]
        rise = math.atan2(off[2], math.hypot(off[0], off[1]))
        return "above" if rise > math.pi / 4 else "below" if rise < -math.pi / 4 else "side"
    c = centre_at(o, t)
    if o["shape"] == "sphere":
        rise = math.atan2(p[2] - c[2], math.hypot(p[0] - c[0], p[1] - c[1]))
        return "above" if rise > math.pi / 4 else "below" if rise < -math.pi / 4 else "side"
    if o["shape"] == "cylinder":
        lo, hi = o["z"]
    elif o["shape"] == "box":
        lo, hi = c[2] - 0.5 * o["size"][2], c[2] + 0.5 * o["size"][2]
    return "above" if p[2] > hi else "below" if p[2] < lo else "side"


def explain(args):
    """First contact of every UAV that touched an obstacle, from recorded runs of the scenes."""
    counts, scenes = {}, []
    for run in map(pathlib.Path, args.runs):
        obstacles = scene_obstacles(pathlib.Path(args.scenes) / f"{run.name}.yaml")
        first = {}
        for r in csv.DictReader(open(run / "trajectory.csv")):
            uav = r["id"]
            if uav in first:
                continue
            t, p = float(r["t"]), (float(r["x"]), float(r["y"]), float(r["h"]))
            for o in obstacles:
                # A building's bounding box holds it: only near the box are its triangles looked at.
                near = surface_distance(o, p, t) < args.body_radius
                if near and o["shape"] == "mesh":
                    near = mesh_contact(o, p, t)[0] < args.body_radius
                if near:
                    first[uav] = (o["shape"], "moving" if "motion" in o else "static", where_touched(o, p, t), r["mode"])
                    break
        for key in first.values():
            counts[key] = counts.get(key, 0) + 1
        scenes.append((run.name, len(first)))
    print("| obstacle | motion | part touched | UAV's mode | UAVs |")
    print("|---|---|---|---|---|")
    for key, n in sorted(counts.items(), key=lambda kv: (-kv[1], kv[0])):
        print("| " + " | ".join(key) + f" | {n} |")
    print("\nUAVs that touched an obstacle, per scene: " + ", ".join(f"{name} {n}" for name, n in scenes))


def profile_of(controller, label):
    """A sweep directory's name labels the profile: filtered* is the baseline with the filter."""
    if controller == "starling":
        return label
    return "safety_filter" + label[len("filtered"):] if label.startswith("filtered") else "-"


def impossible(scene):
    return scene["leader_ends_at_obstacle"] == "1" or scene["leader_pinched_gap"] == "1"


def wilson_upper(k, n, z=1.96):
    p = k / n
    centre = p + z * z / (2 * n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return (centre + half) / (1 + z * z / n)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    g = sub.add_parser("generate", help="write the scenes, their catalogue and the sweep files")
    g.add_argument("--count", type=int, default=200)
    g.add_argument("--seed", type=int, default=1)
    g.add_argument("--out", required=True)
    g.add_argument("--urban", type=float, default=0.0, help="fraction of urban scenes: ground and OBJ buildings")
    g.add_argument("--no-crossings", action="store_true",
                   help="redraw an obstacle that a moving one would pass through (or that would pass through "
                        "another): no gap between obstacles ever closes to nothing")
    r = sub.add_parser("report", help="summarise the sweeps' runs.csv over the scenes")
    r.add_argument("scenes", help="the directory `generate` wrote")
    r.add_argument("runs", nargs="+", help="runs.csv of each sweep (its directory name labels the profile)")
    e = sub.add_parser("explain", help="classify each UAV's first contact in recorded runs of the scenes")
    e.add_argument("scenes", help="the directory `generate` wrote")
    e.add_argument("runs", nargs="+", help="run directories of `starling run`, each named as its scene")
    e.add_argument("--body-radius", type=float, default=0.5, help="m, the vehicle's body_radius")
    args = ap.parse_args()
    {"generate": generate, "report": report, "explain": explain}[args.command](args)


if __name__ == "__main__":
    main()

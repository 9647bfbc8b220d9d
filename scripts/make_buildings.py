#!/usr/bin/env python3
"""Writes the building meshes of scenarios/urban.yaml to assets/buildings/*.obj.

Each building is a closed, outward-wound prism: a footprint polygon (metres,
counter-clockwise seen from above, origin at the footprint's middle on the
ground) extruded from z = 0 to its height. Closed surfaces keep the metrics'
inside/outside test (ray parity) meaningful. Run from anywhere:
    python3 scripts/make_buildings.py
"""
from pathlib import Path

OUT = Path(__file__).resolve().parent.parent / "assets" / "buildings"

# name: (footprint, height)
BUILDINGS = {
    "tower": ([(-10, -8), (10, -8), (10, 8), (-10, 8)], 50),
    "block": ([(-15, -7), (15, -7), (15, 7), (-15, 7)], 28),
    # An L: a long wing along x and a short one toward -y (the street side when placed at +y).
    "lshape": ([(-14, -12), (-4, -12), (-4, 2), (14, 2), (14, 12), (-14, 12)], 40),
    # A wedge: a trapezoid footprint whose street face is oblique.
    "wedge": ([(-12, -10), (12, -4), (12, 10), (-12, 10)], 34),
}


def area2(poly):
    return sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(poly, poly[1:] + poly[:1]))


def ear_clip(poly):
    """Triangles (index triples, counter-clockwise) of a simple CCW polygon."""
    idx = list(range(len(poly)))
    tris = []

    def inside(p, a, b, c):
        def s(u, v, w):
            return (v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0])
        return s(a, b, p) > 0 and s(b, c, p) > 0 and s(c, a, p) > 0

    while len(idx) > 3:
        for k in range(len(idx)):
            i, j, l = idx[k - 1], idx[k], idx[(k + 1) % len(idx)]
            a, b, c = poly[i], poly[j], poly[l]
            convex = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) > 0
            if convex and not any(inside(poly[m], a, b, c) for m in idx if m not in (i, j, l)):
                tris.append((i, j, l))
                idx.pop(k)
                break
        else:
            raise ValueError("polygon is not simple")
    tris.append(tuple(idx))
    return tris


def prism_obj(name, poly, height):
    assert area2(poly) > 0, f"{name}: footprint must be counter-clockwise"
    n = len(poly)
    lines = [f"# {name}: footprint extruded to {height} m (scripts/make_buildings.py)", f"o {name}"]
    lines += [f"v {x:g} {y:g} 0" for x, y in poly]
    lines += [f"v {x:g} {y:g} {height:g}" for x, y in poly]
    caps = ear_clip(poly)
    for a, b, c in caps:  # roof, seen from above: counter-clockwise
        lines.append(f"f {a + n + 1} {b + n + 1} {c + n + 1}")
    for a, b, c in caps:  # floor, seen from below: reversed
        lines.append(f"f {a + 1} {c + 1} {b + 1}")
    for i in range(n):  # walls: outward for a counter-clockwise footprint
        j = (i + 1) % n
        lines.append(f"f {i + 1} {j + 1} {j + n + 1} {i + n + 1}")
    return "\n".join(lines) + "\n"


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    for name, (poly, height) in BUILDINGS.items():
        (OUT / f"{name}.obj").write_text(prism_obj(name, poly, height))
        print(OUT / f"{name}.obj")


if __name__ == "__main__":
    main()

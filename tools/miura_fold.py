#!/usr/bin/env python3
"""Write a partly folded Miura-ori sheet as a FOLD file, without lasmp (the standard library only).

The sheet is the translational surface of two zig-zags (Schenk & Guest, PNAS 110:3276, 2013):
with panels of sides a (along y) and b (along x), sector angle α and fold angle θ (every
panel's dihedral angle to the xy-plane),

    H = a sin θ sin α,   S = b cos θ tan α / √(1 + cos²θ tan²α),
    L = a √(1 − sin²θ sin²α),   V = b / √(1 + cos²θ tan²α),

node (i, j), i = 0 … 2m, j = 0 … 2n, is vertex i (2n + 1) + j at (i S, j L + V [i odd], H [j odd]).
Faces are the parallelograms (i, j) → (i+1, j) → (i+1, j+1) → (i, j+1), counter-clockwise seen
from +z; each crease's ``edges_foldAngle`` is measured from the faces' normals (valley > 0)
and its assignment follows the sign.  Coordinates in ``--unit`` (FOLD ``frame_unit``).

    python tools/miura_fold.py config/patterns/miura.fold --cells 2 2 --a 20 --b 20
"""

import argparse
import json
import math


def _sub(p, q):
    return [p[0] - q[0], p[1] - q[1], p[2] - q[2]]


def _cross(p, q):
    return [p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]]


def _dot(p, q):
    return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]


def _unit(p):
    n = math.sqrt(_dot(p, p))
    return [c / n for c in p]


def _normal(x, face):
    total = [0.0, 0.0, 0.0]
    for k in range(len(face)):
        c = _cross(x[face[k]], x[face[(k + 1) % len(face)]])
        total = [t + v for t, v in zip(total, c)]
    return _unit(total)


def miura(m, n, a, b, sector_deg, fold_deg):
    """The FOLD dictionary of an m × n-cell Miura-ori sheet folded to ``fold_deg``."""
    al, th = math.radians(sector_deg), math.radians(fold_deg)
    root = math.sqrt(1.0 + math.cos(th) ** 2 * math.tan(al) ** 2)
    S, V = b * math.cos(th) * math.tan(al) / root, b / root
    L, H = a * math.sqrt(1.0 - math.sin(th) ** 2 * math.sin(al) ** 2), a * math.sin(th) * math.sin(al)
    rows = 2 * n + 1
    x = [[i * S, j * L + V * (i % 2), H * (j % 2)] for i in range(2 * m + 1) for j in range(rows)]
    faces = [[i * rows + j, (i + 1) * rows + j, (i + 1) * rows + j + 1, i * rows + j + 1]
             for i in range(2 * m) for j in range(2 * n)]
    edges, runs = [], {}  # runs: directed side (u, v) -> face that runs it
    for f, face in enumerate(faces):
        for k in range(4):
            u, v = face[k], face[(k + 1) % 4]
            runs[(u, v)] = f
            if (v, u) not in runs:
                edges.append([u, v])
    assignment, angles = [], []
    for u, v in edges:
        f, g = runs.get((u, v)), runs.get((v, u))
        if f is None or g is None:
            assignment.append("B")
            angles.append(0.0)
            continue
        nf, ng = _normal(x, faces[f]), _normal(x, faces[g])
        t = _unit(_sub(x[v], x[u]))
        rho = math.degrees(math.atan2(-_dot(_cross(nf, ng), t), _dot(nf, ng)))
        assignment.append("V" if rho > 0 else "M")
        angles.append(round(rho, 12))
    return {"file_spec": 1.2, "file_creator": "tools/miura_fold.py (independent of lasmp)",
            "file_title": f"Miura-ori {m} x {n} cells", "file_classes": ["singleModel"],
            "frame_classes": ["foldedForm"], "frame_attributes": ["3D", "manifold", "orientable", "convexFaces"],
            "frame_unit": None, "vertices_coords": x, "edges_vertices": edges, "edges_assignment": assignment,
            "edges_foldAngle": angles, "faces_vertices": faces}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out", help="the .fold file to write")
    parser.add_argument("--cells", type=int, nargs=2, default=(2, 2), metavar=("M", "N"))
    parser.add_argument("--a", type=float, default=20.0, help="panel side along y (unit)")
    parser.add_argument("--b", type=float, default=20.0, help="panel side along x (unit)")
    parser.add_argument("--sector", type=float, default=60.0, help="sector angle (deg)")
    parser.add_argument("--fold-angle", type=float, default=30.0, help="panels' angle to the xy-plane (deg)")
    parser.add_argument("--unit", default="mm", help="frame_unit of the coordinates")
    args = parser.parse_args(argv)
    data = miura(*args.cells, args.a, args.b, args.sector, args.fold_angle)
    data["frame_unit"] = args.unit
    with open(args.out, "w", encoding="utf-8") as handle:
        json.dump(data, handle, indent=1)
        handle.write("\n")


if __name__ == "__main__":
    main()

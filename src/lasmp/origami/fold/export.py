"""Writing FOLD (spec 1.2) and OBJ: a problem's pattern and, with a cycle's result, one frame
per converged increment.

The key frame is the pattern as given: ``vertices_coords`` of the input nodes (N5B8's added
nodes are not FOLD vertices), ``faces_vertices`` of the input panels (not their triangles),
consistently oriented — counter-clockwise seen from +z for a flat pattern — with
``faces_lasmp:flip`` marking the faces that are lasmp's panel reversed, ``edges_vertices`` of
the panel sides, ``edges_assignment`` (a fold: ``V``/``M`` by the sign of its angle, ``U`` when
flat; a bend between panels ``J`` — or the assignments of the FOLD file the problem was read
from), ``edges_foldAngle`` (deg, valley > 0).  lasmp's own fields (``lasmp:`` namespace):

* ``vertices_lasmp:fixed`` — [fix_x, fix_y, fix_z] (0/1) per vertex;
* ``edges_lasmp:restAngle`` — stress-free fold angle θ0 (deg, FOLD convention; null on
  edges without a folding hinge), measured on the triangles of the scheme that
  ``file_lasmp:structure`` records (beside a bent face the schemes' triangles read the
  geometry differently; :meth:`~lasmp.origami.fold.pattern.FoldPattern.problem` with another
  scheme keeps each hinge's offset from the key frame's geometry);
* ``file_lasmp:pattern``, ``file_lasmp:loads``, ``file_lasmp:response``,
  ``file_lasmp:materials`` (SI, rad), ``file_lasmp:structure`` (scheme, KB, flatFolds,
  extraBars), ``file_lasmp:solverOptions``, ``file_lasmp:parameters``, and with a result
  ``file_lasmp:cycle`` (status, message, K*, removed residual);
* per frame ``frame_lasmp:step``, ``frame_lasmp:loadFactor``, ``frame_lasmp:phase``
  ("loading"/"unloading"), ``frame_lasmp:response``, ``frame_lasmp:iterations``,
  ``frame_lasmp:addedNodesCoords`` (N5B8's nodes, m), and every other history variable: over
  ``step`` as ``frame_lasmp:<name>``, over (``step``, ``fold``) as ``edges_lasmp:<name>`` of the
  frame, over ``fold`` as ``edges_lasmp:<name>`` of the key frame (angles in FOLD degrees).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from lasmp import __version__
from lasmp.files import atomic_path
from lasmp.origami.dihedral import dihedral_angle
from lasmp.origami.fold import serial
from lasmp.origami.fold.hinges import hinge_edges, hinge_signs, to_fold_angle
from lasmp.origami.fold.spec import SPEC_VERSION, _plain
from lasmp.params.checks import check_flag

#: below this (deg) a fold angle is written as 0 and the fold as unassigned/flat
FLAT_TOLERANCE = 1e-9


def orient_panels(panels, nodes) -> list:
    """``flip`` per panel such that the panels, reversed where ``flip``, are consistently
    oriented (every shared side run both ways); each piece keeps its first panel's
    orientation, except that a flat pattern (z = 0) faces +z (counter-clockwise from above).

    Raises
    ------
    ValueError
        If the panels cannot be oriented consistently (a non-orientable surface).
    """
    uses: dict = {}
    for p, panel in enumerate(panels):
        for a in range(len(panel)):
            u, v = panel[a], panel[(a + 1) % len(panel)]
            uses.setdefault((min(u, v), max(u, v)), []).append((p, u < v))
    flat = bool(np.all(nodes[:, 2] == 0))
    flip = [None] * len(panels)
    for root, panel in enumerate(panels):
        if flip[root] is not None:
            continue
        x = nodes[list(panel)]
        flip[root] = flat and np.cross(x[1] - x[0], x[2] - x[0])[2] + sum(
            np.cross(x[a], x[(a + 1) % len(x)])[2] for a in range(len(x))) < 0
        queue = [root]
        while queue:
            p = queue.pop()
            panel = panels[p]
            for a in range(len(panel)):
                u, v = panel[a], panel[(a + 1) % len(panel)]
                for q, fwd in uses[(min(u, v), max(u, v))]:
                    if q == p:
                        continue
                    runs = (u < v) != flip[p]  # p's face runs the side min→max
                    want = fwd == runs  # q must run it the other way
                    if flip[q] is None:
                        flip[q] = want
                        queue.append(q)
                    elif flip[q] != want:
                        raise ValueError(f"panels {p} and {q} cannot be oriented consistently (a non-orientable "
                                         "surface); FOLD's valley and mountain need an orientation")
    return [bool(f) for f in flip]


def _edges_of(panels) -> list:
    out: dict = {}
    for panel in panels:
        for a in range(len(panel)):
            u, v = panel[a], panel[(a + 1) % len(panel)]
            out.setdefault((min(u, v), max(u, v)), [u, v])
    return list(out.values())


def _camel(name: str) -> str:
    head, *rest = name.split("_")
    return head + "".join(w[:1].upper() + w[1:] for w in rest)


def _nan_to_none(values):
    return [None if v is None or (isinstance(v, float) and not np.isfinite(v)) else v for v in values]


class _Layout:
    """The FOLD edges and faces of a problem and how its hinges map onto them."""

    def __init__(self, problem):
        s = problem.structure
        info = s.info.get("fold")
        self.flip = info["flip"] if info else orient_panels(s.panels, s.nodes)
        self.faces = info["faces"] if info else [list(p[:1] + p[:0:-1]) if f else list(p)
                                                 for p, f in zip(s.panels, self.flip)]
        self.edges = info["edges"] if info else _edges_of(s.panels)
        self.given = info["assignment"] if info else None
        self.hinge_edge = hinge_edges(s, self.edges)
        self.sigma = hinge_signs(s, self.flip)
        on_edge = self.hinge_edge >= 0
        self.folds = np.flatnonzero(on_edge[: s.n_folds])  # hinges that are folds on a FOLD edge
        self.bends = s.n_folds + np.flatnonzero(on_edge[s.n_folds :])
        self.structure = s

    def fold_angles(self, fold_theta) -> list:
        """edges_foldAngle (deg) of the folds' angles ``fold_theta`` (rad, per fold)."""
        out = np.zeros(len(self.edges))
        rho = to_fold_angle(np.asarray(fold_theta)[self.folds], self.sigma[self.folds])
        out[self.hinge_edge[self.folds]] = np.where(np.abs(rho) < FLAT_TOLERANCE, 0.0, rho)
        return out.tolist()

    def assignment(self, angles, key=False) -> list:
        """Per edge: B without a hinge, J on a bend (the file's where given), and for folds the
        file's assignment in the key frame, else V/M/U by the sign of ``angles``."""
        out = ["B"] * len(self.edges)
        for h in self.bends:
            out[self.hinge_edge[h]] = "J"
        for h in self.folds:
            e = self.hinge_edge[h]
            out[e] = "V" if angles[e] > 0 else "M" if angles[e] < 0 else "U"
        if self.given:
            out = [g if (key or out[e] in "BJ") else out[e] for e, g in enumerate(self.given)]
        return out


def to_dict(problem, result=None, *, lasmp: bool = True) -> dict:
    """The FOLD dictionary of ``problem`` (and of the cycle ``result``'s history as frames);
    ``lasmp=False`` leaves out lasmp's namespaced fields (a plain FOLD file, which
    :func:`~lasmp.origami.fold.read` reads as any other; a bool, ``"no"`` is not one)."""
    lasmp = check_flag("lasmp", lasmp)
    _check_problem(problem)
    _check_result(result, problem)
    s = problem.structure
    lay = _Layout(problem)
    n = s.n_input_nodes
    theta0 = dihedral_angle(s.nodes[s.folds]) if s.n_folds else np.zeros(0)
    angles = lay.fold_angles(theta0)
    rest = [None] * len(lay.edges)
    for h, r in zip(lay.folds, to_fold_angle(s.hinge_rest_angle[lay.folds], lay.sigma[lay.folds])):
        rest[lay.hinge_edge[h]] = float(r)
    flat = bool(np.all(s.nodes[:n, 2] == 0))
    data = {
        "file_spec": SPEC_VERSION, "file_creator": f"lasmp {__version__}", "file_title": problem.name,
        "file_classes": ["singleModel"] + (["animation"] if result is not None else []),
        "frame_title": f"{problem.name}: initial (stress-free) state", "frame_unit": "m",
        "frame_classes": ["creasePattern" if flat else "foldedForm"],
        "frame_attributes": ["2D" if flat else "3D", "manifold", "orientable", "convexFaces"],
        "vertices_coords": s.nodes[:n].tolist(), "edges_vertices": [list(e) for e in lay.edges],
        "edges_assignment": lay.assignment(angles, key=True), "edges_foldAngle": angles,
        "faces_vertices": lay.faces,
        "faces_lasmp:flip": lay.flip, "vertices_lasmp:fixed": s.fixed[:n].astype(int).tolist(),
        "edges_lasmp:restAngle": rest, **(_lasmp_file_fields(problem) if lasmp else {}),
    }
    if result is not None:
        data.update(_cycle_fields(problem, result, lay))
    if not lasmp:
        data = {k: v for k, v in data.items() if ":" not in k}
        for frame in data.get("file_frames", []):
            for k in [k for k in frame if ":" in k]:
                del frame[k]
    return _plain(data)


def _uniform(name, values):
    values = np.asarray(values, dtype=float)
    if values.size and np.any(values != values[0]):
        raise ValueError(f"cannot write {name} to FOLD: it differs between elements (lasmp's FOLD fields hold one value)")
    return float(values[0]) if values.size else None


def _lasmp_file_fields(problem) -> dict:
    s = problem.structure
    tri_edges = {tuple(sorted((t[a], t[(a + 1) % 3]))) for t in s.triangles.tolist() for a in range(3)}
    info = s.info.get("fold", {})
    return {
        "file_lasmp:pattern": problem.name,
        "file_lasmp:loads": [serial.load_to_json(load) for load in problem.loads],
        "file_lasmp:response": serial.response_to_json(problem.response),
        "file_lasmp:materials": {"mu": _uniform("mu", s.bar_mu), "KF": float(problem.KF),
                                 "Kstar": float(problem.Kstar), "area": _uniform("area", s.bar_area),
                                 "theta1": _uniform("theta1", s.theta1), "theta2": _uniform("theta2", s.theta2)},
        "file_lasmp:structure": {"scheme": s.scheme, "KB": _uniform("KB", s.hinge_modulus[s.n_folds :]),
                                 "flatFolds": info.get("flatFolds", "bending"),
                                 "extraBars": [b for b in s.bars.tolist() if tuple(sorted(b)) not in tri_edges]},
        "file_lasmp:solverOptions": dict(problem.solver_options),
        "file_lasmp:parameters": dict(problem.parameters),
    }


def _cycle_fields(problem, result, lay) -> dict:
    s, h = problem.structure, result.history
    n = s.n_input_nodes
    x = s.nodes[None] + h["displacement"].values
    from lasmp.origami.history import PHASES

    phases = dict(enumerate(PHASES))  # by code: a history's flag_values name only the phases it has
    meanings = str(h["phase"].attrs.get("flag_meanings", "")).split()
    phases.update(zip(np.atleast_1d(h["phase"].attrs.get("flag_values", [])).tolist(), meanings))
    known = {"load_factor", "phase", "displacement", "fold_angle", "response", "iterations"}
    # the history's arrays taken out of xarray once: indexing its variables step by step was most of
    # an export's time (2.6 of 3.6 s for the default study's 44 cycles of origami_T)
    phase, load_factor, response, iterations, fold_angle = (
        h[name].values for name in ("phase", "load_factor", "response", "iterations", "fold_angle"))
    extra = [(name, var, var.values) for name, var in h.data_vars.items()
             if name not in known and var.dims in (("step",), ("step", "fold"))]
    frames = []
    for i in range(h.sizes["step"]):
        angles = lay.fold_angles(fold_angle[i])
        what = phases[int(phase[i])]
        frame = {
            "frame_parent": 0, "frame_inherit": True, "frame_classes": ["foldedForm"],
            "frame_attributes": ["3D", "manifold", "orientable"],
            "frame_title": f"step {i}: {what}, load factor {float(load_factor[i]):.6g}",
            "vertices_coords": x[i, :n].tolist(), "edges_foldAngle": angles,
            "edges_assignment": lay.assignment(angles),
            "frame_lasmp:step": i, "frame_lasmp:loadFactor": float(load_factor[i]),
            "frame_lasmp:phase": what, "frame_lasmp:response": float(response[i]),
            "frame_lasmp:iterations": int(iterations[i]),
        }
        if s.n_nodes > n:
            frame["frame_lasmp:addedNodesCoords"] = x[i, n:].tolist()
        for name, var, values in extra:
            if var.dims == ("step",):
                frame[f"frame_lasmp:{_camel(name)}"] = values[i].item()
            else:
                frame[f"edges_lasmp:{_camel(name)}"] = _per_edge(lay, var, values[i])
        frames.append(frame)
    out = {"file_frames": frames,
           "file_lasmp:cycle": {"status": int(result.status), "message": result.message,
                                "Kstar": float(h.attrs.get("Kstar", problem.Kstar)),
                                "irradiationResidual": _nan_to_none([float(result.irradiation_residual)])[0]}}
    for name, var in h.data_vars.items():
        if var.dims == ("fold",):
            out[f"edges_lasmp:{_camel(name)}"] = _per_edge(lay, var, var.values)
    return out


def _per_edge(lay, var, values) -> list:
    """A per-fold variable as a per-edge list (null off the folds); angles (rad) in FOLD degrees."""
    out = [None] * len(lay.edges)
    values = np.asarray(values)
    if var.attrs.get("units") == "rad":
        values = to_fold_angle(values, lay.sigma[: len(values)])
    for h in lay.folds:
        out[lay.hinge_edge[h]] = values[h].item()
    return _nan_to_none(out)


def write(path, problem, result=None, *, lasmp: bool = True) -> Path:
    """Write ``problem`` (and the frames of the cycle ``result``) as a FOLD file (see module
    docstring; ``lasmp=False``: without lasmp's fields); returns the path.  Coordinates in
    metres (``frame_unit: "m"``), written exactly (shortest round-trip floats)."""
    path = Path(path)
    data = to_dict(problem, result, lasmp=lasmp)
    _write_atomic(path, json.dumps(data, allow_nan=False, separators=(",", ":")))
    return path


def _check_problem(problem) -> None:
    """Refuse what is not an :class:`~lasmp.origami.problem.OrigamiProblem` (a pattern's name, a model: an
    AttributeError deep in the export)."""
    if not hasattr(problem, "structure") or not hasattr(problem, "name"):
        hint = f" (build it: lasmp.origami.patterns.{problem}())" if isinstance(problem, str) else ""
        raise ValueError(f"problem = {problem!r} is not an OrigamiProblem{hint}")


def _check_result(result, problem) -> None:
    """Refuse what is not a cycle of ``problem`` (a text, a number: an AttributeError deep in the export; another
    pattern's cycle: numpy's broadcasting error): None, a :class:`~lasmp.origami.cycle.CycleResult` or a
    :class:`~lasmp.origami.fold.stored.StoredCycle` whose history has the problem's nodes."""
    if result is None:
        return
    history = getattr(result, "history", None)
    if not all(hasattr(result, a) for a in ("status", "message", "irradiation_residual")) or \
            "displacement" not in getattr(history, "data_vars", {}):
        raise ValueError(f"result = {result!r:.200} is not a cycle's result: give what shape_memory_cycle(problem) "
                         "returns (a CycleResult), lasmp.origami.fold.stored.stored_cycle(...) or None")
    nodes, expected = history["displacement"].shape[1], problem.structure.n_nodes
    if nodes != expected:
        raise ValueError(f"result is the cycle of a structure of {nodes} nodes, problem {problem.name!r} has {expected}: "
                         "give the result of shape_memory_cycle(problem) for this problem")


def _write_atomic(path: Path, text: str) -> None:
    """Write ``text`` to ``<path>.tmp`` and rename it onto ``path`` (never a half-written file;
    :func:`lasmp.files.atomic_path`)."""
    if path.is_dir():  # (os.replace's IsADirectoryError named no parameter)
        raise ValueError(f"path {str(path)!r} is a directory: give the file to write")
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")


def write_obj(path, nodes, problem) -> Path:
    """Write one shape of ``problem`` as Wavefront OBJ: a ``v`` line per input node of ``nodes``
    (m; shape (n_nodes, 3) or (n_input_nodes, 3)) and an ``f`` line per input panel, oriented
    as the FOLD faces; returns the path."""
    _check_problem(problem)
    s = problem.structure
    x = np.asarray(nodes, dtype=float)[: s.n_input_nodes]
    if x.shape != (s.n_input_nodes, 3) or not np.all(np.isfinite(x)):
        raise ValueError(f"nodes: expected finite coordinates of shape ({s.n_input_nodes}, 3) or "
                         f"({s.n_nodes}, 3), got {np.shape(nodes)}")
    lines = [f"# {problem.name}, written by lasmp {__version__} (metres)"]
    lines += [f"v {a!r} {b!r} {c!r}" for a, b, c in x.tolist()]
    lines += ["f " + " ".join(str(v + 1) for v in face) for face in _Layout(problem).faces]
    path = Path(path)
    _write_atomic(path, "\n".join(lines) + "\n")
    return path

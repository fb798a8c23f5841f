"""Reading a FOLD file into a pattern lasmp can solve: :func:`read` → :class:`FoldPattern`,
whose :meth:`~FoldPattern.problem` adds supports, loads, response and materials.

How the FOLD edges become bars and hinges (every face side is a bar):

=========  =====================================================================
``B``      boundary: a bar only (the edge must bound one face)
``M, V``   crease: a folding hinge (the edge must join two faces)
``U``      unassigned crease: a folding hinge (its direction is left to the
           mechanics); on a boundary edge it is a boundary
``F``      flat crease: a bending hinge (``flat_folds="bending"``, modulus KB) or a
           folding hinge (``flat_folds="fold"``); on a boundary edge a boundary
``J``      join: a bending hinge — the two faces act as one panel
``C``      cut: the faces on either side are separated (each vertex of the slit
           gets a copy per side, :func:`~.topology.split_cuts`), each side a
           boundary; a cut edge of one face is a boundary
=========  =====================================================================
"""

from __future__ import annotations

import dataclasses
import warnings
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from lasmp.origami.builder import PatternBuilder
from lasmp.origami.fold import serial, spec, topology
from lasmp.origami.fold.hinges import (SAME_ANGLE, angle_distance, edge_fold_readings, hinge_edges, hinge_signs,
                                       model_fold_angles, to_fold_angle, to_theta, wrap_fold_angle)
from lasmp.origami.structure import discretise
from lasmp.params.checks import check_choice, check_number

FLAT_FOLDS = ("bending", "fold")
FOLD_ANGLES = ("fold", "rest", "ignore")


@dataclasses.dataclass(frozen=True, eq=False)
class FoldPattern:
    """A FOLD pattern ready for lasmp: geometry in metres, panels, and what each edge is.

    Attributes
    ----------
    name : str
        Pattern name (``file_lasmp:pattern``, ``file_title``, the file's stem or "fold").
    nodes : ndarray, shape (n_nodes, 3)
        Initial (stress-free) coordinates (m): the file's ``vertices_coords`` × scale, folded
        rigidly to ``edges_foldAngle`` if the file is flat and ``fold_angles="fold"``; vertices
        copied by cuts follow the file's.
    faces : tuple of tuple of int
        The faces as FOLD orients them (counter-clockwise, consistently).
    panels : tuple of tuple of int
        lasmp's panels: the faces, reversed where ``faces_lasmp:flip`` says lasmp had them so.
    flip : tuple of bool
        Per face: the panel is the face reversed.
    edges : ndarray of int, shape (n_edges, 2)
        Every face side once; ``edge_origin`` gives its edge in the file.
    assignment : tuple of str
        FOLD assignment per edge (cut edges are ``"C"`` on both copies).
    kind : tuple of str
        Per edge ``"boundary"`` (bar), ``"fold"`` (folding hinge) or ``"bend"`` (bending hinge).
    fold_angle : ndarray, shape (n_edges,)
        Fold angle of ``nodes`` per edge (deg, FOLD convention: valley > 0; NaN on boundaries)
        as lasmp's model measures it: on the triangles of the default scheme (:attr:`scheme`),
        by the model's own dihedral routine (:meth:`model_fold_angle`).  Beside a bent
        (non-planar) face the angle depends on the triangles, so on the scheme.
    rest_angle : ndarray, shape (n_edges,)
        Stress-free fold angle per edge (deg, FOLD convention) where it is not that of
        ``nodes`` (``fold_angles="rest"``, ``edges_lasmp:restAngle``); NaN elsewhere (the
        hinge is stress-free in ``nodes``, its θ0 the model's angle there).
    rest_scheme : tuple of (str or None)
        Per edge, the discretisation on whose triangles ``rest_angle`` was measured: the file's
        ``file_lasmp:structure`` scheme (else N5B8) where it comes from ``edges_lasmp:restAngle``
        (lasmp wrote θ0 of its model); None where it is the file's ``edges_foldAngle`` or there
        is none.  Beside a bent face the triangles' angles differ: :meth:`problem` with another
        scheme keeps the hinge's offset from the geometry (:meth:`_rest_angles`).
    rest_nodes : ndarray, shape (n_nodes, 3), or None
        The geometry (m) on which the ``rest_scheme`` angles were measured: the key frame's
        coordinates (``nodes`` when frame 0 is read); None without ``edges_lasmp:restAngle``, or
        when the key frame has other vertices than the frame read.
    vertex_origin, edge_origin : ndarray of int
        The file's vertex of each node and edge of each edge.
    flat : bool
        The file's coordinates are 2D (z = 0).
    frame : int
        The frame read (0 = key frame).
    scale : float
        Metres per file unit.
    lasmp : dict
        lasmp's fields of the file (``file_lasmp:*`` without the prefix, ``fixed`` from
        ``vertices_lasmp:fixed``), the defaults of :meth:`problem`.
    """

    name: str
    nodes: np.ndarray
    faces: tuple
    panels: tuple
    flip: tuple
    edges: np.ndarray
    assignment: tuple
    kind: tuple
    rest_angle: np.ndarray
    rest_scheme: tuple
    rest_nodes: np.ndarray | None
    vertex_origin: np.ndarray
    edge_origin: np.ndarray
    flat: bool
    frame: int
    scale: float
    lasmp: dict = dataclasses.field(default_factory=dict)
    #: discretisations of ``nodes`` by (scheme, extra bars), built once (:meth:`_geometry`)
    _geometries: dict = dataclasses.field(default_factory=dict, init=False, repr=False, compare=False)

    @property
    def fold_angle(self) -> np.ndarray:
        """See the class docstring: :meth:`model_fold_angle` of the default scheme."""
        return self.model_fold_angle()

    @property
    def n_nodes(self) -> int:
        return self.nodes.shape[0]

    @property
    def scheme(self) -> str:
        """The default discretisation of :meth:`problem`: ``file_lasmp:structure``'s, else N5B8."""
        return _default_scheme(self.lasmp)

    def model_fold_angle(self, scheme=None) -> np.ndarray:
        """Fold angle of ``nodes`` per edge (deg, FOLD convention: valley > 0; NaN without a
        hinge) as the model of ``scheme`` ("N5B8" or "N4B5", default :attr:`scheme`) measures
        it: :func:`~lasmp.origami.fold.hinges.model_fold_angles` on the structure the panels
        discretise to.  Where the faces beside an edge are planar every scheme gives the same
        angle; beside a bent face N5B8 measures the triangle to its added node and N4B5 the one
        its diagonal leaves at the edge."""
        return model_fold_angles(self._geometry(scheme or self.scheme), self.edges, self.flip)

    def _geometry(self, scheme, extra_bars=()):
        """The structure :meth:`problem` builds for ``scheme`` (and ``extra_bars``) before its
        supports and materials (:func:`~lasmp.origami.structure.discretise`: its panels, its bends),
        built once per pattern: :func:`read` measures the fold angles on it, every
        :meth:`problem` equips it (for 900 faces the build is 0.2–0.5 s)."""
        return _discretised(self.nodes, self.panels, self.edges, self.kind, scheme, extra_bars, self._geometries)

    def edges_of(self, kind: str) -> np.ndarray:
        """Indices of the edges of ``kind`` ("boundary", "fold", "bend")."""
        return np.flatnonzero(np.array(self.kind) == kind)

    def select_nodes(self, selector) -> np.ndarray:
        """Nodes chosen by ``selector`` (see :func:`lasmp.origami.fold.select.select_nodes`)."""
        from lasmp.origami.fold.select import select_nodes

        return select_nodes(self.nodes, selector)

    def select_edges(self, selector) -> np.ndarray:
        """Edges chosen by ``selector`` (see :func:`lasmp.origami.fold.select.select_edges`)."""
        from lasmp.origami.fold.select import select_edges

        return select_edges(self, selector)

    def problem(self, supports=None, loads=None, response=None, materials=None, *, scheme=None, KB=None,
                name=None, parameters=None, **options):
        """The :class:`~lasmp.origami.problem.OrigamiProblem` of this pattern.

        Parameters
        ----------
        supports : sequence, optional
            Rows ``(node, fix_x, fix_y, fix_z)`` as :func:`~lasmp.origami.structure.build_structure`,
            or selector entries ``{"nodes": <selector>, "fix": "xyz" | [1, 1, 1]}``
            (:func:`~lasmp.origami.fold.select.supports_from`).  Default: the file's
            ``vertices_lasmp:fixed``.
        loads : sequence, optional
            Load families (:mod:`lasmp.origami.loads`), or selector entries
            (:func:`~lasmp.origami.fold.select.loads_from`).  Default: ``file_lasmp:loads``.
        response : callable or dict, optional
            The response measure, or its stored form ``{"type": "module:Class", ...}``.
            Default: ``file_lasmp:response``, else :class:`~.serial.MeanFoldAngleOffset`.
        materials : Materials or mapping, optional
            A :class:`~lasmp.origami.builder.Materials`, or the pattern keywords ``mu``, ``KF``,
            ``Kstar`` (required) and ``area``, ``theta1``, ``theta2`` (Pa, N, N, m², deg, deg).
            Default: ``file_lasmp:materials``.
        scheme : {"N5B8", "N4B5"}, optional
            Discretisation of quadrilaterals (default ``file_lasmp:structure`` or N5B8).
        KB : float, optional
            Bending modulus per length (N); default the file's, else KF.
        name, parameters : optional
            Problem name and provenance parameters.
        **options
            Material overrides and path options, as :class:`~lasmp.origami.builder.PatternBuilder`.

        Raises
        ------
        ValueError
            Missing supports or materials (for a file without lasmp's fields), bad selectors,
            supports leaving a rigid-body mode.
        """
        from lasmp.origami.fold.select import loads_from, response_from, supports_from

        stored = self.lasmp
        built = stored.get("structure", {})
        scheme = scheme or self.scheme
        KB = KB if KB is not None else built.get("KB")
        base, overrides = serial.materials_from(materials, stored)
        b = PatternBuilder(name or self.name, base, **{**stored.get("solverOptions", {}), **overrides, **options})
        if supports is None:
            if "fixed" not in stored:
                raise ValueError("supports: none given and the file has no vertices_lasmp:fixed; give rows "
                                 "(node, fix_x, fix_y, fix_z) or selectors {'nodes': ..., 'fix': 'xyz'}")
            supports = [(v, *row) for v, row in enumerate(stored["fixed"]) if any(row)]
        elif any(isinstance(row, Mapping) for row in supports):
            supports = supports_from(self, supports)
        s = b.equip(self._geometry(scheme, built.get("extraBars", ())), supports, KB=KB)
        s = dataclasses.replace(s, hinge_rest_angle=self._rest_angles(s), info={**s.info, "fold": self._info()})
        if loads is None:
            loads = [serial.load_from_json(spec_, s.nodes) for spec_ in stored.get("loads", [])]
        elif any(isinstance(load, Mapping) for load in loads):
            loads = loads_from(self, loads, s.nodes)
        if response is None:
            response = stored.get("response") or serial.MeanFoldAngleOffset()
        if isinstance(response, Mapping):
            response = (serial.response_from_json(response) if "type" in response
                        else response_from(self, s, response))
        given = {**stored.get("parameters", {}), **dict(parameters or {})}
        return b.problem(s, loads=loads, response=response, parameters=given)

    def _rest_angles(self, s) -> np.ndarray:
        """θ0 (rad) of every hinge of ``s``: the structure's (the geometry's, as the model measures
        it), replaced on the folds whose rest angle differs from it by more than
        :data:`~lasmp.origami.fold.hinges.SAME_ANGLE` (1e-9°, round the ±180° seam; so a
        stress-free state stays exactly stress-free).

        A rest angle measured on another scheme's triangles (:attr:`rest_scheme`; it matters
        beside a bent face, where the schemes read the geometry differently) is carried over as
        its offset from the geometry it was measured on (:attr:`rest_nodes`): with ρ_w and ρ_s
        that geometry's fold angles on the written scheme's triangles and on ``s``'s, the file's
        ρ0 becomes ρ0 + (ρ_s − ρ_w) (the difference taken within ±180°).  The hinge's moment
        L K (θ − θ0) there is then the file's: zero for a hinge that was stress-free.

        Raises
        ------
        ValueError
            If ``s`` has another scheme than the rest angles' and :attr:`rest_nodes` is None.
        """
        rest = s.hinge_rest_angle.copy()
        sigma, edge = hinge_signs(s, self.flip), hinge_edges(s, self.edges)
        target = self.rest_angle.copy()
        for written in {w for w in self.rest_scheme if w is not None and w != s.scheme}:
            on = np.array([w == written for w in self.rest_scheme]) & np.isfinite(target)
            if self.rest_nodes is None:
                raise ValueError(f"scheme = {s.scheme!r}: the file's rest angles (edges_lasmp:restAngle) were "
                                 f"measured on {written}'s triangles of its key frame, which has other vertices "
                                 f"than frame {self.frame}; give scheme={written!r}")
            if self.rest_nodes is self.nodes:  # (the key frame read: the pattern's own discretisations)
                there, here = self.model_fold_angle(written), model_fold_angles(s, self.edges, self.flip)
            else:
                there, here = (_measure(self.rest_nodes, self.panels, self.edges, self.flip, self.kind, scheme)
                               for scheme in (written, s.scheme))
            shift = (here - there + 180.0) % 360.0 - 180.0
            moved = on & (angle_distance(here, there) > SAME_ANGLE)  # (the same angle on planar faces)
            target[moved] += shift[moved]
        for h in range(s.n_folds):
            e = edge[h]
            if np.isfinite(target[e]) and angle_distance(target[e], to_fold_angle(rest[h], sigma[h])) > SAME_ANGLE:
                rest[h] = to_theta(target[e], sigma[h])
        return rest

    def _info(self) -> dict:
        """What :func:`lasmp.origami.fold.write` needs to write the pattern as it was read."""
        flat_folds = "fold" if any(a == "F" and k == "fold" for a, k in zip(self.assignment, self.kind)) else "bending"
        return {"edges": self.edges.tolist(), "assignment": list(self.assignment), "flip": list(self.flip),
                "faces": [list(f) for f in self.faces], "flatFolds": flat_folds}


def read(source, *, scale=None, flat_folds=None, fold_angles="fold", frame=0, angle_tol=0.05,
         name=None) -> FoldPattern:
    """Read a FOLD file (spec 1.1/1.2) or a FOLD dict in memory.

    Parameters
    ----------
    source : str, Path or mapping
        A ``.fold`` file or its dictionary.
    scale : float, optional
        Metres per coordinate unit; overrides ``frame_unit``.  Required when the file has no
        physical ``frame_unit`` (missing or ``"unit"``).
    flat_folds : {"bending", "fold"}, optional
        ``"F"`` creases as bending hinges (KB) or folding hinges; default the file's
        ``file_lasmp:structure`` or "bending".
    fold_angles : {"fold", "rest", "ignore"}
        What ``edges_foldAngle`` (deg, FOLD convention) means.  "fold": the initial,
        stress-free fold state — a flat pattern is folded rigidly to it, a 3D pattern must
        already have it (within ``angle_tol``); "rest": the folds' stress-free angles, the
        geometry as given (pre-stressed if they differ; the cycle expects an equilibrium at
        ε = 0, so equilibrate first); "ignore".  Beside a bent (non-planar) face the geometry
        has no one fold angle: any triangle a discretisation may put at the edge gives one, and
        so do the faces' (Newell) normals, as a tool that reads a face's normal writes it
        (:func:`~lasmp.origami.fold.hinges.edge_fold_readings`), and the model measures its
        own.  A 3D file's angle is then checked against all of them ("fold"), and a rest angle
        within ``angle_tol`` of one of them is the geometry's ("rest"): the hinge is
        stress-free, θ0 the model's own angle (N5B8's or N4B5's triangle).  A rest angle off
        every reading is the file's (pre-stressed, as on a planar face, measured on lasmp's
        triangle) with a ``UserWarning``.  Beside planar faces a rest angle counts as the
        geometry's only within 1e-9° (:data:`~lasmp.origami.fold.hinges.SAME_ANGLE`).  Every
        comparison goes round the ±180° seam (:func:`~lasmp.origami.fold.hinges.angle_distance`:
        179.98° and a measured −179.98°, a fold 0.04° past shut, are 0.04° apart).
    frame : int
        Frame to read, 0 … n − 1 (0 = key frame; frame k > 0 is ``file_frames[k-1]`` with what it
        inherits); a negative frame is refused, not counted from the end.
    angle_tol : float
        Tolerance of the fold-angle check of a 3D file (deg): one finite number > 0; with
        ``fold_angles="rest"``, how near a reading of a bent face's geometry a rest angle is
        that reading.
    name : str, optional
        Pattern name.

    Returns
    -------
    FoldPattern

    Raises
    ------
    ValueError
        Naming field, index (and frame) and what was expected: wrong types, indices out of
        range, NaN, missing fields, faces that are not simple (or not convex), non-manifold
        edges, edges in no face, unknown assignments, a missing unit and scale, fold angles
        that do not match the geometry or do not fold rigidly; a non-positive or non-finite
        ``angle_tol``; a ``frame`` outside 0 … n − 1; panels the model cannot discretise
        (:func:`~lasmp.origami.structure.build_structure`'s message).

    Warns
    -----
    UserWarning
        ``fold_angles="rest"``: a rest angle beside a bent face that no reading of the geometry
        gives (the hinge is pre-stressed at the geometry read in).
    """
    check_choice("fold_angles", fold_angles, FOLD_ANGLES)
    angle_tol = check_number("angle_tol", angle_tol, lower=0.0, lower_inclusive=False, unit="deg")
    data = spec.load(source)
    k = spec.check_frame(data, frame)
    props = spec.resolve_frame(data, k)
    lasmp = {key.split(":", 1)[1]: v for key, v in data.items() if key.startswith("file_lasmp:")}
    flat_folds = flat_folds or lasmp.get("structure", {}).get("flatFolds", "bending")
    check_choice("flat_folds", flat_folds, FLAT_FOLDS)
    x, metres = spec.scaled_coords(props, scale, k)  # (m; within build_structure's bounds)
    n = len(x)
    flat = bool(np.all(x[:, 2] == 0))
    edges = spec.check_index_lists(props, "edges_vertices", n, k, size=2, required=False)
    faces = spec.check_index_lists(props, "faces_vertices", n, k, minimum=3, required=False)
    if edges is None and faces is None:
        raise spec.fold_error("faces_vertices", frame=k, message="missing, and so is edges_vertices; expected faces "
                                                                  "(or, for a 2D file, the edges to rebuild them from)")
    if edges is not None:
        seen = {}
        for e, (u, v) in enumerate(edges):
            if (min(u, v), max(u, v)) in seen:
                raise spec.fold_error("edges_vertices", e, k, f"edge {[u, v]} repeats edge {seen[(min(u, v), max(u, v))]}")
            seen[(min(u, v), max(u, v))] = e
    if faces is None:
        if not flat:
            raise spec.fold_error("faces_vertices", frame=k, message="missing; faces can be rebuilt from the edges "
                                                                      "only for a 2D (flat) pattern")
        faces = topology.rebuild_faces(x, edges, k)
    if edges is None:
        if "edges_assignment" in props or "edges_foldAngle" in props:
            raise spec.fold_error("edges_vertices", frame=k, message="missing, but edges_assignment or "
                                                                      "edges_foldAngle is given; expected edges_vertices")
        edges = list({tuple(sorted((f[a], f[(a + 1) % len(f)]))): None for f in faces for a in range(len(f))})
        edges = [list(e) for e in edges]
    E = len(edges)
    raw = spec.check_per_edge(props, "edges_assignment", E, k, kind="str")
    angle_key = "edges_foldAngle" if "edges_foldAngle" in props else "edges_foldAngles"  # the 1.0 name
    rho = spec.check_per_edge(props, angle_key, E, k, kind="number")
    for f, face in enumerate(faces):
        if not topology.check_face(x, face, f, k):
            raise spec.fold_error("faces_vertices", f, k, f"{face} is not convex; lasmp discretises convex faces "
                                                          "only: split it into convex faces joined by 'J' edges")
    uses = topology.edge_faces(faces, edges, k, raw and [a.upper() for a in raw])
    assignment = spec.check_assignments(raw, k) if raw else ["U" if len(u) == 2 else "B" for u in uses]
    rho = spec.check_fold_angles(rho, assignment, k) if rho else np.full(E, np.nan)
    for e, use in enumerate(uses):
        a = assignment[e]
        if (len(use) == 2 and a == "B") or (len(use) == 1 and a in "MVJ"):
            expected = "bounds one face" if a == "B" else "joins two faces"
            raise spec.fold_error("edges_assignment", e, k,
                                  f"{a!r} ({spec.ASSIGNMENTS[a]}) but the edge {edges[e]} is a side of {len(use)} "
                                  f"face(s); a {spec.ASSIGNMENTS[a]} edge {expected}")
    used = np.zeros(n, dtype=bool)
    used[[v for face in faces for v in face]] = True
    if not used.all():
        v = int(np.argmin(used))
        raise spec.fold_error("vertices_coords", v, k, "the vertex is in no face; expected every vertex on a face")
    flip = spec.check_flags(props, "faces_lasmp:flip", len(faces), k)
    fixed = props.get("vertices_lasmp:fixed")
    origin = np.arange(n)
    edge_origin = np.arange(E)
    if any(a == "C" and len(u) == 2 for a, u in zip(assignment, uses)):
        old_faces = faces
        faces, origin_list = topology.split_cuts(faces, uses, edges, assignment, n)
        origin = np.array(origin_list)
        x = x[origin]
        edges, edge_origin = _cut_edges(old_faces, faces, uses, edges, assignment)
        uses = topology.edge_faces(faces, edges, k)
        assignment, rho = [assignment[e] for e in edge_origin], rho[edge_origin]
    kind = [_kind(a, len(u), flat_folds) for a, u in zip(assignment, uses)]
    panels = tuple(tuple(f[:1] + f[:0:-1] if r else f) for f, r in zip(faces, flip))
    scheme = _default_scheme(lasmp)
    built = {}  # (the structure the messages measure on, kept for the pattern)
    rest = np.full(len(edges), np.nan)
    if fold_angles == "rest":
        rest = np.where([kd == "fold" for kd in kind], rho, np.nan)
        off, spread, lo, hi = _off_geometry(x, edges, uses, faces, rho)
        bent = np.isfinite(rest) & (spread > SAME_ANGLE)  # (planar faces: _rest_angles compares to 1e-9°)
        rest = np.where(bent & (off <= angle_tol), np.nan, rest)  # the geometry's: stress-free, the model's θ0
        stressed = np.flatnonzero(bent & (off > angle_tol))
        if stressed.size:
            e, model = int(stressed[0]), _measure(x, panels, edges, flip, kind, scheme, built)
            more = f" (and {stressed.size - 1} more edge(s))" if stressed.size > 1 else ""
            warnings.warn(str(spec.fold_error(
                "edges_foldAngle", e, k, f"{rho[e]:g}° as a rest angle beside a bent (non-planar) face, whose "
                f"triangles and normals at the edge fold it to {lo[e]:g}° … {hi[e]:g}° ({scheme}'s: {model[e]:g}°), "
                f"none within angle_tol = {angle_tol:g}°: the hinge is pre-stressed at the geometry read in{more}")),
                UserWarning, stacklevel=2)
    elif fold_angles == "fold" and np.any(np.nan_to_num(rho) != 0):
        if flat:
            x = topology.fold_rigidly(x, faces, uses, edges, np.radians(rho), k)
        else:
            checked = np.array([kd == "fold" and not (a == "U" and r == 0) for kd, a, r in zip(kind, assignment, rho)])
            off, spread, lo, hi = _off_geometry(x, edges, uses, faces, rho)  # a bent face: any reading at the edge
            off = np.where(checked, off, np.nan)
            if np.any(off > angle_tol):
                e = int(np.flatnonzero(off > angle_tol)[0])
                geometric = _measure(x, panels, edges, flip, kind, scheme, built)
                bent = (f" ({scheme}'s triangles; any triangle at the edge or the faces' normals: {lo[e]:g}° … "
                        f"{hi[e]:g}°)" if spread[e] > SAME_ANGLE else "")
                raise spec.fold_error("edges_foldAngle", e, k, f"{rho[e]:g}° but the geometry folds the edge to "
                                                               f"{geometric[e]:g}°{bent}; give fold_angles='rest' "
                                                               "(stress-free angles) or 'ignore'")
    stored_rest = props.get("edges_lasmp:restAngle")
    if stored_rest is not None:
        given = spec.check_per_edge(props, "edges_lasmp:restAngle", len(edges), k, kind="number")
        given = spec.check_angle_range(given, "edges_lasmp:restAngle", k)
        lasmps = np.array([kd == "fold" for kd in kind]) & np.isfinite(given)
        rest = np.where(lasmps, given, rest)
        rest_scheme = tuple(scheme if own else None for own in lasmps)  # (θ0 of the model on these triangles)
        rest_nodes = x if k == 0 else _key_nodes(data, scale, origin, n)
    else:
        rest_scheme, rest_nodes = (None,) * len(edges), None
    if fixed is not None:
        rows = spec.check_fixed(fixed, n, k)
        lasmp["fixed"] = [rows[o] for o in origin]
    faces = tuple(tuple(f) for f in faces)
    pattern = FoldPattern(
        name=name or lasmp.get("pattern") or data.get("file_title") or
        (Path(source).stem if not isinstance(source, Mapping) else "fold"),
        nodes=x, faces=faces, panels=panels, flip=tuple(flip), edges=np.array(edges, dtype=np.int64).reshape(-1, 2),
        assignment=tuple(assignment), kind=tuple(kind), rest_angle=rest, rest_scheme=rest_scheme,
        rest_nodes=rest_nodes, vertex_origin=origin, edge_origin=edge_origin, flat=flat, frame=k, scale=metres,
        lasmp=lasmp)
    pattern._geometries.update(built)
    pattern._geometry(scheme)  # (built here: panels the model cannot discretise are refused by read)
    return pattern


def _key_nodes(data, scale, origin, n):
    """The key frame's coordinates (m) on the nodes of a frame read (``origin``: each node's
    vertex, of ``n``); None when the key frame has another number of vertices (or none)."""
    props = spec.resolve_frame(data, 0)
    try:
        x = spec.scaled_coords(props, scale, 0)[0]
    except ValueError:
        return None
    return x[origin] if len(x) == n else None


def _default_scheme(lasmp) -> str:
    """The scheme :meth:`FoldPattern.problem` uses unless given one: the file's, else N5B8."""
    return lasmp.get("structure", {}).get("scheme", "N5B8")


def _measure(nodes, panels, edges, flip, kind, scheme, built=None) -> np.ndarray:
    """Fold angle (deg, FOLD convention) of every edge as the model of ``scheme`` measures it in
    ``nodes`` (m): the structure :meth:`FoldPattern.problem` builds (its panels, its bends; the
    materials do not change the geometry: :func:`~lasmp.origami.structure.discretise`),
    measured by :func:`~lasmp.origami.fold.hinges.model_fold_angles`; the structure is kept in
    ``built`` (a dict, as :meth:`FoldPattern._geometry` keys it) if given."""
    edges = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
    return model_fold_angles(_discretised(nodes, panels, edges, kind, scheme, built=built), edges, flip)


def _discretised(nodes, panels, edges, kind, scheme, extra_bars=(), built=None):
    """The structure :meth:`FoldPattern.problem` builds for ``scheme`` before its supports and materials
    (:func:`~lasmp.origami.structure.discretise`: the panels, the edges of ``kind`` "bend" as bends), kept in
    ``built`` (a dict keyed by scheme and extra bars, :attr:`FoldPattern._geometries`) if given."""
    key = (scheme, tuple(tuple(int(v) for v in bar) for bar in extra_bars))
    built = {} if built is None else built
    if key not in built:
        bends = [tuple(edges[e]) for e in np.flatnonzero(np.array(kind) == "bend")]
        built[key] = discretise(nodes, panels, scheme=scheme, extra_bars=extra_bars, bend_edges=bends)
    return built[key]


def _off_geometry(x, edges, uses, faces, rho):
    """How far (deg, round the ±180° seam: :func:`~lasmp.origami.fold.hinges.angle_distance`) each
    edge's fold angle ``rho`` lies from the nearest reading of the geometry
    (:func:`~lasmp.origami.fold.hinges.edge_fold_readings`; inf without one, or for a NaN
    ``rho``); how far the readings spread (deg, 0 without any; round the seam too, where a face
    folded shut reads 180° or −180°): beside a bent face more than
    :data:`~lasmp.origami.fold.hinges.SAME_ANGLE`; and the two ends of the arc the readings span
    (deg, in [−180, 180], for the messages: ``lo`` … ``hi`` may run through ±180°)."""
    readings = edge_fold_readings(x, edges, uses, faces)
    diff = angle_distance(readings, rho[:, None])
    off = np.where(np.isnan(diff), np.inf, diff).min(axis=1)
    first = np.take_along_axis(readings, np.argmax(np.isfinite(readings), axis=1)[:, None], axis=1)
    turn = (readings - first + 180.0) % 360.0 - 180.0  # signed, from the first reading, within ±180°
    spread = np.where(np.isnan(turn), 0.0, np.abs(turn)).max(axis=1)
    with np.errstate(invalid="ignore"):
        lo = wrap_fold_angle(first[:, 0] + np.where(np.isnan(turn), np.inf, turn).min(axis=1))
        hi = wrap_fold_angle(first[:, 0] + np.where(np.isnan(turn), -np.inf, turn).max(axis=1))
    return off, spread, lo, hi


def _kind(assignment, n_faces, flat_folds) -> str:
    if n_faces == 1 or assignment in "BC":
        return "boundary"
    if assignment == "J" or (assignment == "F" and flat_folds == "bending"):
        return "bend"
    return "fold"


def _cut_edges(old_faces, faces, uses, edges, assignment):
    """Edges on the cut faces: a cut edge once per face beside it, every other edge once (its
    vertices renumbered as the face beside it has them)."""
    out, origin = [], []
    for e, use in enumerate(uses):
        for f, _ in (use if (assignment[e] == "C" and len(use) == 2) else use[:1]):
            out.append([faces[f][old_faces[f].index(v)] for v in edges[e]])
            origin.append(e)
    return out, np.array(origin, dtype=np.int64)

"""lasmp's own data in a FOLD file (the ``lasmp:`` namespace): loads, response, materials.

A load family or a response is stored as ``{"type": <class name>, ...}``; only the classes
listed here (and response dataclasses of lasmp's own modules) are read back, so a file cannot
make the reader import or call anything else.
"""

from __future__ import annotations

import dataclasses
import importlib
from collections.abc import Mapping

import numpy as np

from lasmp.origami.builder import MATERIAL_KEYWORDS, Materials
from lasmp.origami.loads import ArmFollowerLoad, NodalLoad, PanelFollowerLoad


def _field(name, message):
    return ValueError(f"FOLD {name}: {message}")


def load_to_json(load) -> dict:
    """A load family as a JSON-able dict (the state that rebuilds it exactly)."""
    if isinstance(load, NodalLoad):
        return {"type": "NodalLoad", "nodes": load.nodes.tolist(), "forces": load.forces.tolist()}
    if isinstance(load, PanelFollowerLoad):
        return {"type": "PanelFollowerLoad", "nodes": load.nodes.tolist(), "panels": load.depends_on.tolist(),
                "magnitude": np.asarray(load.magnitude, dtype=float).tolist(),
                "sign": np.broadcast_to(load.sign, load.nodes.shape).tolist()}
    if isinstance(load, ArmFollowerLoad):
        out = {"type": "ArmFollowerLoad", "tails": load.depends_on[:, 0].tolist(), "heads": load.nodes.tolist(),
               "magnitude": np.asarray(load.magnitude, dtype=float).tolist(),
               "sign": np.broadcast_to(load.sign, load.nodes.shape).tolist()}
        if load.plane_nodes is None:
            out["planeNormals"] = load.plane_normal.tolist()
        else:
            out["planeNodes"] = load.plane_nodes.tolist()
        return out
    raise TypeError(f"cannot write a load of type {type(load).__name__} to FOLD: known are NodalLoad, "
                    "PanelFollowerLoad and ArmFollowerLoad")


def load_from_json(spec, nodes, where="file_lasmp:loads"):
    """The load family of :func:`load_to_json` (``nodes``: the structure's reference coordinates,
    where the follower loads' directions were fixed)."""
    try:
        kind = spec["type"]
        if kind == "NodalLoad":
            return NodalLoad(spec["nodes"], spec["forces"])
        if kind == "PanelFollowerLoad":
            return PanelFollowerLoad(spec["nodes"], spec["panels"], spec["magnitude"], nodes, sign=spec["sign"])
        if kind == "ArmFollowerLoad":
            plane = {"plane_nodes": spec["planeNodes"]} if "planeNodes" in spec else {}
            normals = spec.get("planeNormals") if not plane else None
            return ArmFollowerLoad(spec["tails"], spec["heads"], normals, spec["magnitude"], nodes, sign=spec["sign"],
                                   **plane)
    except (KeyError, TypeError, IndexError, ValueError) as err:
        raise _field(where, f"cannot rebuild the load {spec!r:.200}: {err}") from None
    raise _field(where, f"unknown load type {kind!r}; expected NodalLoad, PanelFollowerLoad or ArmFollowerLoad")


def response_to_json(response) -> dict:
    """A response measure (a dataclass of a lasmp module) as ``{"type": "module:Class", ...fields}``."""
    cls = type(response)
    if not dataclasses.is_dataclass(response) or not cls.__module__.startswith("lasmp."):
        raise TypeError(f"cannot write the response {cls.__name__} to FOLD: only dataclasses of lasmp's modules")
    fields = {f.name: getattr(response, f.name) for f in dataclasses.fields(response)}
    return {"type": f"{cls.__module__}:{cls.__qualname__}",
            **{k: np.asarray(v).tolist() if isinstance(v, (tuple, np.ndarray)) else v for k, v in fields.items()}}


def response_from_json(spec, where="file_lasmp:response"):
    """The response of :func:`response_to_json`."""
    if not isinstance(spec, dict) or not isinstance(spec.get("type"), str) or ":" not in spec["type"]:
        raise _field(where, f"expected {{'type': 'module:Class', ...}}, got {spec!r:.200}")
    module, name = spec["type"].split(":", 1)
    if not module.startswith("lasmp."):
        raise _field(where, f"response type {spec['type']!r} is not of a lasmp module")
    try:
        cls = getattr(importlib.import_module(module), name)
    except (ImportError, AttributeError):
        raise _field(where, f"unknown response type {spec['type']!r}") from None
    if not dataclasses.is_dataclass(cls):
        raise _field(where, f"response type {spec['type']!r} is not a response dataclass")
    kwargs = {k: tuple(v) if isinstance(v, list) else v for k, v in spec.items() if k != "type"}
    try:
        return cls(**kwargs)
    except TypeError as err:
        raise _field(where, f"cannot rebuild {spec['type']}: {err}") from None


def materials_from_json(spec, where="file_lasmp:materials") -> Materials:
    """:class:`Materials` from its ``as_dict()`` (SI units, angles in rad)."""
    names = [f.name for f in dataclasses.fields(Materials)]
    if not isinstance(spec, dict) or any(k not in names for k in spec) or \
            not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in spec.values()):
        raise _field(where, f"expected numbers for {', '.join(names)}, got {spec!r:.200}")
    return Materials(**spec)


def materials_from(materials, stored):
    """(base :class:`Materials`, keyword overrides of the builder) from the argument of
    :meth:`FoldPattern.problem` or, without one, the file's ``file_lasmp:materials``."""
    if materials is None:
        if "materials" not in stored:
            raise ValueError("materials: none given and the file has no file_lasmp:materials; give "
                             "Materials(mu=..., KF=..., Kstar=...) or a mapping of mu, KF, Kstar (area, theta1, theta2)")
        return materials_from_json(stored["materials"]), {}
    if isinstance(materials, Materials):
        return materials, {}
    if not isinstance(materials, Mapping):
        raise ValueError(f"materials = {materials!r}: expected Materials or a mapping")
    unknown = [k for k in materials if k not in MATERIAL_KEYWORDS]
    missing = [k for k in ("mu", "KF", "Kstar") if k not in materials]
    if unknown or missing:
        raise ValueError(f"materials: unknown {unknown} / missing {missing}; keys are {', '.join(MATERIAL_KEYWORDS)}")
    base = Materials(mu=materials["mu"], KF=materials["KF"], Kstar=materials["Kstar"])
    return base, {k: materials[k] for k in ("area", "theta1", "theta2") if k in materials}


@dataclasses.dataclass(frozen=True)
class MeanFoldAngleOffset:
    """The default response of a FOLD pattern: mean |θ − π| over the folds, in degrees
    (0 when every fold is flat; 0 for a pattern without folds)."""

    name: str = "mean_fold_angle_offset"
    long_name: str = "mean fold angle offset from flat"
    units: str = "degree"

    def __call__(self, x, fold_angles):
        angles = np.asarray(fold_angles, dtype=float)
        return float(np.degrees(np.mean(np.abs(angles - np.pi)))) if angles.size else 0.0

"""Geometries: the bodies lasmp solves, as a registry.

A geometry names its *family* — which solver computes it — and what the scene's
``light_source: central`` stands for on it.  The hollow cylinder and ball of chapter 2 are
one family, ``inflation``, that differs only in the dimension k (2 and 3): the solver has
one code path parametrised by k (docs/architecture.md).

A new geometry registers itself here with :meth:`lasmp.registry.Registry.register`; its
parameters are declared in the vocabulary (:mod:`lasmp.params.vocabulary`) with
``cases=(name,)``.
"""

from __future__ import annotations

from dataclasses import dataclass

from lasmp.registry import Registry


@dataclass(frozen=True)
class Geometry:
    """One body lasmp can solve.

    Attributes
    ----------
    name : str
        As in the API and the configs (``"cylinder"``).
    family : str
        Which solver computes it: ``"inflation"`` (hollow bodies, :mod:`lasmp.inflation`),
        ``"strip"`` (the flat strip, :mod:`lasmp.strip`).
    k : int or None
        Dimension of the hollow body's cross-section measure (2 cylinder, 3 ball).
    central_source : str
        The light source that ``light_source: central`` means here (``"line"``, ``"point"``,
        ``"face"``).
    long_name : str
    """

    name: str
    family: str
    k: int | None
    central_source: str
    long_name: str


GEOMETRIES: Registry[Geometry] = Registry("geometry", order=("cylinder", "ball"))

GEOMETRIES.register(Geometry("cylinder", "inflation", 2, "line", "hollow cylinder (plane strain), line source"))
GEOMETRIES.register(Geometry("ball", "inflation", 3, "point", "hollow ball, point source"))
GEOMETRIES.register(Geometry("strip", "strip", None, "face", "strip (plane strain) irradiated from one face"))

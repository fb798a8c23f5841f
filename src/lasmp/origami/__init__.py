"""Bar-and-hinge origami made of light-activated shape-memory polymers (thesis ch. 3–4).

Layers, from the top:

* :mod:`~lasmp.origami.patterns` — one module per pattern, registered in
  ``patterns.PATTERNS`` (name, builder function, default materials): ``bird()``,
  ``beelze()``, ``beelze_n()``, ``kresling()`` (Table 4.1) and ``miura()``;
* :class:`~lasmp.origami.builder.PatternBuilder` — materials, discretisation and solver
  options → :class:`OrigamiProblem`, for the patterns and a user's own;
* :func:`shape_memory_cycle` — load, irradiate (the scene's light-reactive families get
  a second network), unload (§3.5), in stages and with a recovery; the light's dose makes
  the networks (:mod:`~lasmp.origami.irradiation`, its input :mod:`~lasmp.origami.lighting`),
  panels passing through each other are reported (:mod:`~lasmp.origami.intersections`),
  the history is built in :mod:`~lasmp.origami.history`;
* :func:`follow_path` — one equilibrium path; the path controls (MGDCM, load,
  displacement) are strategy objects in :data:`CONTROLS`
  (:mod:`~lasmp.origami.controls`); Newton's shared pieces and :func:`equilibrate` in
  :mod:`~lasmp.origami.equilibrium`;
* :class:`Model` — loops over element families (:mod:`~lasmp.origami.families`: bars,
  folds, bends — topology composed with a law) and assembles energy, internal force and
  tangent on a precomputed sparsity pattern;
* :func:`build_structure` — nodes, panels, supports → bars and hinges (N4B5/N5B8);
* element laws: :mod:`~lasmp.origami.bars` (Ogden, and with light-made networks),
  :mod:`~lasmp.origami.hinges`
  (enhanced-linear, (3.22)), :mod:`~lasmp.origami.dihedral`; loads:
  :mod:`~lasmp.origami.loads`.
"""

# The names below are imported on first use (PEP 562): planning a study lists the patterns
# (lasmp.origami.patterns) without loading the solver (scipy.sparse, xarray).
_EXPORTS = {
    "Model": "assembly", "Materials": "builder", "PatternBuilder": "builder", "CONTROLS": "controls",
    "CycleResult": "cycle", "shape_memory_cycle": "cycle", "STATUS_MESSAGES": "equilibrium",
    "EquilibriumResult": "equilibrium", "check_tangent": "equilibrium", "equilibrate": "equilibrium",
    "BarFamily": "families", "HingeFamily": "families", "Irradiated": "families", "SecondNetwork": "families",
    "ArmFollowerLoad": "loads", "NodalLoad": "loads", "PanelFollowerLoad": "loads", "PathResult": "mgdcm",
    "follow_path": "mgdcm", "ArmAngleOffset": "problem", "FoldAngleOffset": "problem",
    "OrigamiProblem": "problem", "RelativeHeight": "problem", "Structure": "structure",
    "build_structure": "structure", "check_supports": "structure", "MultiNetworkOgdenLaw": "bars",
    "Light": "lighting", "Stage": "lighting", "Recovery": "lighting", "IntersectionCheck": "intersections",
    "triangles_intersect": "intersections",
}


def __getattr__(name):
    import importlib

    if name == "patterns":
        return importlib.import_module("lasmp.origami.patterns")
    if name in _EXPORTS:
        return getattr(importlib.import_module(f"lasmp.origami.{_EXPORTS[name]}"), name)
    raise AttributeError(f"module 'lasmp.origami' has no attribute {name!r}")


__all__ = [
    "ArmAngleOffset", "ArmFollowerLoad", "BarFamily", "CONTROLS", "CycleResult", "EquilibriumResult",
    "FoldAngleOffset", "HingeFamily", "IntersectionCheck", "Irradiated", "Light", "Materials", "Model",
    "MultiNetworkOgdenLaw", "NodalLoad", "OrigamiProblem", "PanelFollowerLoad", "PathResult", "PatternBuilder",
    "Recovery", "RelativeHeight", "STATUS_MESSAGES", "SecondNetwork", "Stage", "Structure",
    "build_structure", "check_supports", "check_tangent", "equilibrate", "follow_path", "patterns",
    "shape_memory_cycle", "triangles_intersect",
]

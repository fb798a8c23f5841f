"""Bar-and-hinge origami made of light-activated shape-memory polymers (thesis ch. 3–4).

Layers, from the top:

* :mod:`~lasmp.origami.patterns` — ``bird()``, ``beelze()``, ``beelze_n()``,
  ``kresling()``: the thesis's patterns with Table 4.1 defaults;
* :func:`shape_memory_cycle` — load, irradiate, unload (§3.5);
* :func:`follow_path` — one equilibrium path, MGDCM / load / displacement control;
* :class:`Model` — energy, internal force and tangent stiffness, sparse assembly;
* :func:`build_structure` — nodes, panels, supports → bars and hinges (N4B5/N5B8);
* element laws: :mod:`~lasmp.origami.bars`, :mod:`~lasmp.origami.hinges`,
  :mod:`~lasmp.origami.dihedral`; loads: :mod:`~lasmp.origami.loads`.
"""

from lasmp.origami import patterns
from lasmp.origami.assembly import Model
from lasmp.origami.cycle import CycleResult, shape_memory_cycle
from lasmp.origami.loads import ArmFollowerLoad, NodalLoad, PanelFollowerLoad
from lasmp.origami.controls import CONTROLS
from lasmp.origami.equilibrium import STATUS_MESSAGES, EquilibriumResult, check_tangent, equilibrate
from lasmp.origami.families import BarFamily, HingeFamily, Irradiated, SecondNetwork
from lasmp.origami.mgdcm import PathResult, follow_path
from lasmp.origami.problem import ArmAngleOffset, FoldAngleOffset, OrigamiProblem, RelativeHeight
from lasmp.origami.structure import Structure, build_structure, check_supports

__all__ = [
    "ArmAngleOffset", "ArmFollowerLoad", "BarFamily", "CONTROLS", "CycleResult", "EquilibriumResult",
    "FoldAngleOffset", "HingeFamily", "Irradiated", "Model", "NodalLoad", "SecondNetwork",
    "OrigamiProblem", "PanelFollowerLoad", "PathResult", "RelativeHeight", "STATUS_MESSAGES", "Structure",
    "build_structure", "check_supports", "check_tangent", "equilibrate", "follow_path", "patterns",
    "shape_memory_cycle",
]

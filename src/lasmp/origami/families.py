"""Element families: the bars, folding hinges and bending hinges of a model, behind one protocol.

A family is *topology* — which nodes each element joins and its reference geometry
(bar rest length L0, hinge length L) — composed with a *law*, the constitutive data
(:class:`~lasmp.origami.bars.OgdenLaw`: μ, A; :class:`~lasmp.origami.hinges.
EnhancedLinearLaw`: K, θ0, θ1, θ2).  :class:`~lasmp.origami.assembly.Model` loops over
its families without knowing what they are; every family offers

* ``name`` — ``"bars"``, ``"folds"`` or ``"bends"`` (what a scene's ``light_reactive``
  selects);
* ``connectivity`` — node indices of each element, shape (n, nodes per element);
* ``has_angles`` — whether its elements carry an angle that is unwrapped against the
  last converged state (the hinges; their angles make up the model's angle vector);
* ``evaluate(x, reference, rows)`` → :class:`Evaluation` (energy, internal force,
  tangent and, for hinges, the angles) of the elements ``rows``;
* ``measure(x, reference)`` — the state a second network remembers: bar lengths ℓ (m)
  or hinge angles θ (rad);
* ``angle_limits()`` (hinge families) — the poles of the law per element (rad), which an
  iterate may not reach: 0 and 2π, or ∓∞ where the law has no stiffening zone;
* ``with_second_network(second)`` — a *new* family, composed from this one and the
  light-made network's :class:`SecondNetwork` data (its modulus and the measure at
  irradiation).  Nothing is copied and mutated: :class:`Irradiated` keeps the original
  family and the second network and evaluates the law ``law.with_second_network
  (second)`` on the original topology.

For hinges that law is the thesis's: the same enhanced-linear law with K̄ = K + K* and
θ̄ = (K θ0 + K* θ*)/K̄ (3.22–3.24) — folds and bending hinges alike.  For bars it is
:class:`lasmp.origami.bars.MultiNetworkOgdenLaw`: the same Ogden law in the strain from
L*, on the bar's original volume.  An irradiated family may be irradiated again (a later
stage of a sequential irradiation): ``Irradiated.with_second_network`` composes once
more, one network per stage.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from lasmp.origami.bars import OgdenLaw
from lasmp.origami.dihedral import dihedral_angle
from lasmp.origami.hinges import EnhancedLinearLaw, poles

#: every slice
ALL = slice(None)

#: what a family offers (module docstring); hinge families (``has_angles``) also ``angle_limits``
FAMILY_ATTRIBUTES = ("name", "connectivity", "has_angles", "evaluate", "measure")


@dataclass
class Evaluation:
    """Element values of a family (or of some of its elements).

    Attributes
    ----------
    energy : ndarray, shape (n,)
        Strain energy of each element (J).
    force : ndarray, shape (n, 3k)
        Internal force ∂U/∂x on the element's k nodes (N).
    stiffness : ndarray, shape (n, 3k, 3k)
        Tangent ∂²U/∂x² (N/m).
    angles : ndarray, shape (n,), or None
        Current angles (rad, unwrapped) of hinge families; None for bars.
    """

    energy: np.ndarray
    force: np.ndarray
    stiffness: np.ndarray
    angles: np.ndarray | None = None


class ElementFamily(Protocol):
    """What :class:`~lasmp.origami.assembly.Model` needs of a family (see module docstring)."""

    name: str
    connectivity: np.ndarray
    has_angles: bool

    def evaluate(self, x, reference=None, rows=ALL) -> Evaluation: ...

    def measure(self, x, reference=None) -> np.ndarray: ...

    def with_second_network(self, second: "SecondNetwork") -> "ElementFamily": ...


@dataclass(frozen=True)
class SecondNetwork:
    """The light-made network of a family, formed at irradiation (§3.5).

    Attributes
    ----------
    modulus : float or ndarray, shape (n,)
        Its modulus: K* (N) for hinges, μ2 (Pa) for bars.
    memory : ndarray, shape (n,)
        The family's measure when the network formed: θ* (rad) for hinges, L* (m) for bars.
    """

    modulus: float | np.ndarray
    memory: np.ndarray


@dataclass(frozen=True)
class BarFamily:
    """Bars: end nodes and rest lengths (topology) with the Ogden law.

    Attributes
    ----------
    connectivity : ndarray of int, shape (n, 2)
    rest_length : ndarray, shape (n,)
        L0 (m).
    law : OgdenLaw
    name : str
    """

    connectivity: np.ndarray
    rest_length: np.ndarray
    law: OgdenLaw
    name: str = "bars"
    has_angles = False

    def evaluate(self, x, reference=None, rows=ALL) -> Evaluation:
        """Elements ``rows``; ``x``: their end-node coordinates, shape (m, 2, 3) (m)."""
        return self.evaluate_law(self.law, x, reference, rows)

    def evaluate_law(self, law, x, reference=None, rows=ALL) -> Evaluation:
        energy, force, stiffness = law.elements(x, self.rest_length[rows], rows)
        return Evaluation(energy, force, stiffness)

    def measure(self, x, reference=None) -> np.ndarray:
        """Current lengths ℓ (m) of bars with end nodes ``x``, shape (n, 2, 3)."""
        return np.linalg.norm(x[:, 1, :] - x[:, 0, :], axis=1)

    def with_second_network(self, second: SecondNetwork) -> "Irradiated":
        return Irradiated(self, second)


@dataclass(frozen=True)
class HingeFamily:
    """Rotational springs (folds or bends): nodes (i, j, k, l), hinge j–k, and hinge length
    (topology) with the enhanced-linear law.

    Attributes
    ----------
    connectivity : ndarray of int, shape (n, 4)
    length : ndarray, shape (n,)
        Undeformed hinge length L (m).
    law : EnhancedLinearLaw
    name : str
        ``"folds"`` or ``"bends"``.
    """

    connectivity: np.ndarray
    length: np.ndarray
    law: EnhancedLinearLaw
    name: str = "folds"
    has_angles = True

    def evaluate(self, x, reference=None, rows=ALL) -> Evaluation:
        """Elements ``rows``; ``x``: their node coordinates, shape (m, 4, 3) (m); ``reference``:
        their last converged angles (rad) for unwrapping (default: the neutral angles)."""
        return self.evaluate_law(self.law, x, reference, rows)

    def evaluate_law(self, law, x, reference=None, rows=ALL) -> Evaluation:
        if reference is None:
            reference = law.theta0[rows]
        theta, energy, force, stiffness = law.elements(x, reference, self.length[rows], rows)
        return Evaluation(energy, force, stiffness, theta)

    def measure(self, x, reference=None) -> np.ndarray:
        """Current angles θ (rad), unwrapped against ``reference`` if given."""
        return dihedral_angle(x, reference)

    def angle_limits(self):
        """The poles of the law, (lower, upper) per hinge (rad): see :func:`lasmp.origami.hinges.poles`."""
        return poles(self.law.theta1, self.law.theta2)

    def with_second_network(self, second: SecondNetwork) -> "Irradiated":
        return Irradiated(self, second)


@dataclass(frozen=True)
class Irradiated:
    """A family with a light-made network: the family before composed with its
    :class:`SecondNetwork` data.

    It has the original's topology and evaluates the law
    ``original.law.with_second_network(second)`` — for hinges K̄, θ̄ of (3.22) in the
    enhanced-linear law (3.23–3.24), for bars one more Ogden term in the strain from L*.
    ``original`` may itself be irradiated (an earlier stage): the networks compose.

    Attributes
    ----------
    original : BarFamily, HingeFamily or Irradiated
    second : SecondNetwork
    """

    original: object
    second: SecondNetwork
    law: object = field(init=False, repr=False)

    def __post_init__(self):
        object.__setattr__(self, "law", self.original.law.with_second_network(self.second))

    @property
    def name(self) -> str:
        return self.original.name

    @property
    def connectivity(self) -> np.ndarray:
        return self.original.connectivity

    @property
    def has_angles(self) -> bool:
        return self.original.has_angles

    @property
    def base(self):
        """The family before any irradiation (topology and original law)."""
        return self.original.base if isinstance(self.original, Irradiated) else self.original

    @property
    def networks(self) -> tuple:
        """Every light-made network, oldest first."""
        before = self.original.networks if isinstance(self.original, Irradiated) else ()
        return before + (self.second,)

    def evaluate(self, x, reference=None, rows=ALL) -> Evaluation:
        return self.original.evaluate_law(self.law, x, reference, rows)

    def evaluate_law(self, law, x, reference=None, rows=ALL) -> Evaluation:
        return self.original.evaluate_law(law, x, reference, rows)

    def measure(self, x, reference=None) -> np.ndarray:
        return self.original.measure(x, reference)

    def angle_limits(self):
        return self.original.angle_limits()

    def with_second_network(self, second: SecondNetwork) -> "Irradiated":
        return Irradiated(self, second)


def check_families(families, n_nodes: int) -> tuple:
    """``families`` as a tuple of element families whose elements join nodes of a structure of ``n_nodes``.

    Raises
    ------
    ValueError
        Naming the family (its position and class) and what is wrong: ``families`` not a list, an empty
        one (a model without elements has no stiffness), not a family (:data:`FAMILY_ATTRIBUTES`, and
        ``angle_limits`` for a hinge family), a connectivity that is not a 2-D array of node indices, or a
        node that is not in 0 … n_nodes − 1 (the family of another structure).
    """
    from lasmp.origami.structure import node_indices  # (structure imports this module on use)

    if isinstance(families, (str, bytes, Mapping)) or not hasattr(families, "__iter__") or _is_family(families):
        raise ValueError(f"families {_described(families)} is not allowed: give a list of element families "
                         "(BarFamily, HingeFamily, Irradiated from lasmp.origami.families), e.g. "
                         "structure.families(), or None for the structure's own")
    families = tuple(families)
    if not families:
        raise ValueError("families = [] is not allowed: a model needs at least one element family "
                         "(None: the structure's own, structure.families())")
    for k, fam in enumerate(families):
        if not _is_family(fam) or fam.has_angles and not hasattr(fam, "angle_limits"):
            raise ValueError(f"family {k} {_described(fam)} is not an element family: give BarFamily, HingeFamily or "
                             f"Irradiated (lasmp.origami.families), or an object with {', '.join(FAMILY_ATTRIBUTES)}"
                             " (and angle_limits if it has angles)")
        what = f"family {k} ({type(fam).__name__} {fam.name!r}) connectivity"
        if np.ndim(fam.connectivity) != 2:
            raise ValueError(f"{what} has shape {np.shape(fam.connectivity)}: must be (elements, nodes per element)")
        node_indices(what, fam.connectivity, n_nodes)
    return families


def _is_family(value) -> bool:
    return all(hasattr(value, a) for a in FAMILY_ATTRIBUTES)


def _described(value) -> str:
    """``= <repr> (<type>)`` for a short repr, else ``of type <type>`` (a family's or a problem's repr runs
    to pages)."""
    text = repr(value)
    return f"= {text} ({type(value).__name__})" if len(text) <= 60 else f"of type {type(value).__name__}"

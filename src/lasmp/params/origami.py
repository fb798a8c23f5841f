"""Material defaults of the origami patterns (thesis Table 4.1 and §4.1).

μ is the Ogden shear modulus of the bars (Pa), KF and K* the rotational moduli
per length of the folding hinges from the original and the light-made network
(N).  All patterns: bar area A = 1 mm², θ1 = 15°, θ2 = 345° (Liu & Paulino 2017).
"""

from __future__ import annotations

import math

#: pattern → (mu [Pa], KF [N], Kstar [N]), Table 4.1
TABLE_4_1 = {
    "bird": (25e9, 1.0, 2.0),
    "beelze": (25e9, 1.0, 1.0),
    "beelze_n": (0.25e9, 1.0, 8.0),
    "kresling": (0.25e9, 1.0, 8.0),
}

#: bar cross-section A (m²), §4.1
BAR_AREA = 1e-6
#: limits of the linear zone of the enhanced-linear spring law (rad), §4.1
THETA1 = math.radians(15.0)
THETA2 = math.radians(345.0)

# The ranges of a pattern's real inputs besides its lengths (which lie in lasmp.params.vocabulary.LENGTH_RANGE,
# as the hollow bodies' and the strip's) and its angles (their geometric ranges).  Each bound is far beyond any
# physical value and far below where a product the model forms (a bar's stiffness μA/ℓ, a hinge's moment L K θ, a
# load ε f) leaves the doubles: at 1e300 they leaked numpy's overflow warnings.

#: the largest shear modulus μ of the bars [Pa]: 10³ times diamond's Young modulus (about 1.2e12 Pa), above any
#: polymer (Table 4.1: 2.5e8 to 2.5e10 Pa) or metal
MAX_MODULUS = 1e15
#: the largest rotational modulus per length of a hinge, KF, KB, K* or K2 [N]: 10¹⁴ times Table 4.1's (1 to 8 N)
MAX_HINGE_MODULUS = 1e15
#: the largest force on a node [N], and so the largest moment per arm length a load makes: 10¹¹ times the
#: thesis's (11 to 28.6 N, §4.2–4.5)
MAX_FORCE = 1e12
#: the largest load factor ε a path or a stage may ask for [-]: ε multiplies the pattern's reference load, so 10⁶
#: times it is far past any path lasmp follows (the cycles end at ε = 1)
MAX_LOAD_FACTOR = 1e6
#: the largest coordinate (in magnitude) and the smallest extent (the bounding box's largest side) of the nodes
#: given to build_structure [m]: 10⁶ beyond LENGTH_RANGE each way, so that every pattern the builders make from
#: lengths in LENGTH_RANGE lies inside (a Kresling tower of 10⁵ rings 10⁹ m high is 10¹⁴ m tall), and far inside
#: where the elements' products (L⁴ in a dihedral's derivatives) leave the doubles, about 1e±77 m: at 1e200 m the
#: bars' stiffness overflowed (numpy's warning leaked), at 1e-200 m a panel's area was 0 ("degenerate")
MAX_COORDINATE = 1e15
MIN_EXTENT = 1e-15
#: the most nodes a built-in pattern may have: 10× the 10⁵ degrees of freedom the project benchmarks
#: (benchmarks/bench_origami_scale.py), about 3·10⁶ DOFs; checked from the counts before anything is allocated
MAX_PATTERN_NODES = 10**6


def table_4_1(pattern: str) -> dict:
    """Defaults ``{"mu", "KF", "Kstar", "area", "theta1", "theta2"}`` of a pattern."""
    from lasmp.params.checks import check_choice

    check_choice("pattern", pattern, TABLE_4_1)
    mu, KF, Kstar = TABLE_4_1[pattern]
    return {"mu": mu, "KF": KF, "Kstar": Kstar, "area": BAR_AREA, "theta1": THETA1, "theta2": THETA2}

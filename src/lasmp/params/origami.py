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


def table_4_1(pattern: str) -> dict:
    """Defaults ``{"mu", "KF", "Kstar", "area", "theta1", "theta2"}`` of a pattern."""
    from lasmp.params.checks import check_choice

    check_choice("pattern", pattern, TABLE_4_1)
    mu, KF, Kstar = TABLE_4_1[pattern]
    return {"mu": mu, "KF": KF, "Kstar": Kstar, "area": BAR_AREA, "theta1": THETA1, "theta2": THETA2}

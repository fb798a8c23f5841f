r"""Multi-stage programming of the strip: one light-made network per stage, from either face.

A *programme* is an ordered list of stages ``[{"stretch": λ_1, "T": T_1, "face": "front",
"I0": I0_1}, {"stretch": λ_2, "T": T_2, "face": "back"}, ...]``.  In stage j the block is held
at the stretch λ_j (plane strain, its width held) and irradiated for T_j through the named face
— ``front`` is X = 0, ``back`` X = H — with surface intensity I0_j; the chromophores it bonds
form network j, stress-free in that configuration, out of the groups no earlier stage took.
After the last stage the strip is released.  A key a stage leaves out takes the call's own
parameter of that name (``face``: ``front``).

Each stage's configuration is the flat, uniformly stretched block
-------------------------------------------------------------------
The grips impose a homogeneous deformation in every stage: length stretch λ_j, thickness
stretch 1/λ_j (1/√λ_j with a free width), whatever networks earlier stages made.  That is an
equilibrium: the planes X = const are traction-free because the pressure field p(X) takes up
σ_XX (dσ_XX/dx = 0 with σ_XX = 0 on the faces), and the length stress σ_YY(X) that the earlier
networks' graded stiffness leaves is carried by the grips as a force *and a moment* — they hold
the ends flat and parallel.  So during stage j the material plane X lies at the depth

    d_j(X) = X/λ_j below the front face,   d_j(X) = (H − X)/λ_j below the back face,

i.e. d_j = (H/λ_j) ξ or (H/λ_j)(1 − ξ) with ξ = X/H (:attr:`lasmp.strip.problem.Stage.depth_scale`,
``face``), and the light there is I_j = I0_j e^{−σ0 d_j} (Beer–Lambert, 1.15): a stage's light
depends on its own stretch and face only, not on the networks already there.

*A stage irradiated in a curled state* (not done here: a strip released between stages and lit
in its temporary shape): the depth would be that of the flexure, d(X) = ∫₀ˣ dX'/λ(X') =
2X/(λ(0) + λ(X)) (:func:`lasmp.strip.recovery.flexure_depth`), and the network would be
stress-free in that *bent* configuration — a rest state with a rest curvature as well as a rest
stretch, s_j(X) = s0_j − 2κ_j X.  The mechanics (F2–F3 of :mod:`lasmp.strip.flexure`) already
takes a rest s_j per node; only the programme's rests would become fields in X (the Networks'
``rests`` accept (N, M) arrays).

Kinetics (1.16–1.22, one term per network; :func:`lasmp.photochem.stage_extent`)
-------------------------------------------------------------------------------
With f = 1 − Σ_m α_m the free fraction, stage j forms α_j at ∂α_j/∂t = A I_j f² while every
other α_m stays; at the constant I_j of the stage, from f0 = 1 − Σ_{m<j} α_m,

    α_j = f0² d / (1 + f0 d),   d = A I_j T_j,   Σ_m α_m = 1 − f ≤ 1,

and the stage leaves f = f0/(1 + f0 d) free — computed so, to a few ε of itself, not as f0 − α_j
(which keeps only ε f0 of it where the stage nearly saturates; :meth:`lasmp.strip.problem.Stage.extent`).

Two stages on one face at one stretch and intensity compose to one of the summed time
(f = 1/(1 + d1 + d2)); from the two faces with mirrored doses d2(X) = d1(H − X) the groups
bonded, 1 − 1/(1 + d1 + d2), are symmetric about the mid-plane, and with one stretch the strip
comes out flat.

*One stage is today's model exactly*: a programme of one stage is the call's parameters with the
stage's values put in, α from the scene's law (:func:`lasmp.strip.problem.set_up`).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from lasmp.params.checks import stage_mappings, suggest
from lasmp.params.vocabulary import as_float_array, check_value

#: what a stage may give: the stretch, time and intensity of its irradiation, and the face it enters
STAGE_KEYS = ("stretch", "T", "face", "I0")

#: ``face``: the light enters X = 0 (``front``, ξ = 0) or X = H (``back``, ξ = 1)
FACES = ("front", "back")

FORM = "{'stretch': ... (-), 'T': ... (s), 'face': 'front' or 'back', 'I0': ... (W/m^2)}"


def face_index(name, where: str = "face") -> int:
    """0 for ``front``, 1 for ``back`` (ValueError naming ``where``, the value and what is allowed)."""
    if not isinstance(name, str) or name not in FACES:
        hint = suggest(name, FACES) if isinstance(name, str) else ""
        raise ValueError(f"{where} {name!r} is not allowed{hint}; allowed values: 'front', 'back'")
    return FACES.index(name)


def parse_program(program) -> list[dict] | None:
    """The stages of ``program`` checked for form: numbers as float arrays, a key left out None, ``face`` 0 or 1.

    Raises
    ------
    ValueError
        If ``program`` is not an ordered sequence of mappings, is empty, or a stage has an
        unknown key, a value that is not a number, a face other than ``front``/``back``, or a
        value out of range (stretch ≤ 0, T < 0, I0 < 0): the message names the stage, the key,
        the value and what is allowed.
    """
    stages = stage_mappings(program, STAGE_KEYS, FORM)
    if stages is None:
        return None
    out = []
    for j, stage in enumerate(stages, 1):
        where = f"program stage {j}"
        one = {"face": face_index(stage.get("face", "front"), f"{where}: face")}
        for key in ("stretch", "T", "I0"):
            if key in stage:
                try:
                    one[key] = check_value(key, as_float_array(key, stage[key]))
                except ValueError as error:
                    raise ValueError(f"{where}: {error}") from None
            else:
                one[key] = None
        out.append(one)
    return out


def stage_arrays(stages) -> dict:
    """The stages' values by name, ``"program stage j: key"`` → array (none without a programme): what the
    call's parameters broadcast with (:func:`lasmp.strip.problem.strip_parameters`, which names each)."""
    return {f"program stage {j}: {k}": v for j, s in enumerate(stages or (), 1) for k, v in s.items()
            if k != "face" and v is not None}


def check_law(chem, params: Mapping, n: int) -> None:
    """A programme of ``n`` > 1 stages needs a law it can split into stages (as the hollow bodies')."""
    if chem.name == "kinetics" and params.get("schedule") is not None or not chem.reads_light and chem.uniform is None:
        raise ValueError(f"program= with {n} stages needs a photochemistry law that forms each stage's network from "
                         "the light (closed_form, kinetics without a schedule) or fixes it (saturated, none); got "
                         f"{chem.name!r}" + (" with a schedule" if chem.name == "kinetics" else ""))


def stage_values(stage: Mapping, p: Mapping, read, shape, size: int) -> dict:
    """The flat arrays (N,) one stage overrides: its ``stretch`` always, ``T`` and ``I0`` where the effects read them."""
    out = {}
    for key in ("stretch", "T", "I0"):
        value = stage[key]
        if value is None or (key != "stretch" and key not in read):
            continue
        out[key] = np.ascontiguousarray(np.broadcast_to(value, shape), dtype=float).reshape(size)
    return out

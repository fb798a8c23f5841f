"""The light that programs an origami: dose → extent α → the second networks' moduli.

A light-reactive element's second network gets its extent α from the same photochemistry
as the inflation solvers — the scene's ``photochemistry`` member of
:data:`lasmp.photochem.LAWS` and its ``attenuation`` member of
:data:`lasmp.light.ATTENUATIONS`, called through their protocols, not re-implemented.

**The light at an element.**  The light falls on one face of the sheet with intensity I0
(W/m², uniform, or only on the elements a ``mask`` names) and is attenuated through the
thickness t_hinge of the hinge or panel: at the depth fraction s ∈ [0, 1] from the lit
face, I(s) = I0 · attenuation.factor(s t_hinge) — Beer–Lambert, I0 e^{−σ0 s t_hinge}
(1.15), for ``beer_lambert``.  Irradiated for the time T, α(s) = law.extent(I(s)):
A I T/(1 + A I T) (2.5) for ``closed_form``, the kinetics (1.22) for ``kinetics``, 1 for
``saturated``.

**Averaging α over the thickness.**  Write the element's cross-section as layers at
ζ = s − ½ ∈ [−½, ½] (ζ t from the mid-surface); the second network in a layer has the
modulus α(ζ) E2, E2 that of the fully formed network.

* A hinge (fold or bending hinge) in bending.  The bar-and-hinge model rotates the two
  panels about the hinge line, which joins nodes on the mid-surface; the bars (far stiffer
  in tension than the hinge in bending) keep the mid-surface from stretching, so a
  rotation δθ over the hinge's width w strains the layer at ζ by ε = ζ t δθ/w.  The
  second network's bending energy is then ½ (δθ/w)² t³ ∫ α(ζ) E2 ζ² dζ (per length), the
  fully formed network's ½ (δθ/w)² t³ E2/12, so its rotational modulus is

      K* = K2 ᾱ_b,    ᾱ_b = 12 ∫_{−½}^{½} α(ζ) ζ² dζ,

  the squared distance from the mid-surface weighting α (ᾱ_b = α for a uniform α).  A
  strip free to stretch would bend about its own, shifted neutral axis instead, which
  subtracts 12 r m1²/(1 + r m0) (r = E2/E1, m_k = ∫ α ζ^k dζ); the bar-and-hinge
  kinematics hold the rotation axis on the mid-surface, so that term does not apply —
  and without it ᾱ_b is linear in α, so the networks of several stages and their
  cleavage add up exactly.
* A bar in tension: every layer stretches alike, so the second network's axial stiffness
  is E2 A ∫ α dζ: the mean, ᾱ_m = ∫_{−½}^{½} α(ζ) dζ.

The moduli of the fully formed network follow the thesis's parameters: K2 (N) for the
folds (default: the pattern's K* of Table 4.1, the saturated value); the bars' and the
bending hinges' stand to their first networks as the folds' do (MERLIN2.LUX's rule):

    folds  K* = K2 ᾱ_b,    bends  K*_B = KB (K2/KF) ᾱ_b,    bars  μ2 = μ (K2/KF) ᾱ_m.

``Kstar=`` given directly is the saturated, uniform case: α ≡ 1, K2 = K* (so μ2 = μ K*/KF).
Since ᾱ_b and ᾱ_m are monotone in α(ζ) pointwise and α is monotone in the dose, K* grows
with T and I0; it falls with σ0 and t_hinge, through their product σ0 t_hinge only.

**Stages** (sequential irradiation): stage j irradiates the elements of its mask with
intensity I0_j for T_j.  The formation light leaves the networks already formed alone
(Φ_B = 0, 1.18a), so the total extent after stage j is the law's α after the history of
the stages so far, and stage j's new network has Δα_j = α_j − α_{j−1}, stress-free in the
state at stage j.  The history reaches each law through its own parameters: a schedule of
phases (``kinetics``: :class:`lasmp.photochem.Phase`, scale I0_k/I0, 0 where masked), the
time at the reference intensity, Σ (I0_k/I0) T_k, where the law reads only ``T``
(``closed_form``: exact, since d(1/(1 − α))/dt = A I(t) with B off integrates to
α = D/(1 + D), D = A ∫ I dt), and nothing for a law that ignores the light (``saturated``:
α = 1 once an element has been lit).

**Recovery**: the cleaving light (intensity I_r, attenuated the same way) acts on every
network formed: (1.22) with formation off, α_j(s, t) = α_j(s) e^{−B I_r(s) t}
(:func:`lasmp.photochem.kinetics_step` with a = 0).

Quadrature over the thickness: with no attenuation (σ0 t_hinge = 0, or ``none``), or a law
whose α does not depend on the light (its ``uniform``: ``saturated``), α does not depend on
s and one node is exact — so the saturated light and ``Kstar=`` give the same moduli to the
last bit; otherwise Gauss–Legendre, 8 nodes on each of equal intervals half an e-folding of the
light wide (4 nodes per e-folding), in x = σ0 t_hinge s, from the lit face to x = ln D + 40 (D the
largest photo-dose of any process at the lit face, at most 1e100: every light front lies at
x ≤ ln D), or to the far face if that comes first; beyond, α ≤ D e^{−x} < e^{−40} and one interval
covers the rest.  (A cap of 256 intervals over the whole thickness, as before, lost accuracy from
σ0 t_hinge ≈ 128 on without a word: 3e-5 at 3000, 99 % at 1e5, an independent audit found.)
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from lasmp.origami.lighting import (  # noqa: F401  (re-exported: the input of the light)
    LIGHT_PARAMETERS, REACTIVE_FAMILIES, RECOVERY_PARAMETERS, Light, Recovery, Stage, light_value, lit_elements,
)
from lasmp.origami.structure import MATERIAL_RANGES
from lasmp.params.checks import check_number, check_range
from lasmp.params.origami import MAX_LOAD_FACTOR
from lasmp.photochem import check_doses

#: Gauss–Legendre nodes per interval of the thickness quadrature
NODES_PER_INTERVAL = 8

#: e-foldings of the light resolved beyond the deepest front (x = ln D): α < e^{−40} D e^{−ln D} there
FRONT_TAIL = 40.0


@dataclass(frozen=True)
class Thickness:
    """Quadrature over the thickness of an element: depth fractions s from the lit face and the
    weights of the mean (membrane) and of the bending average 12 ζ² (ζ = s − ½); both sum to 1."""

    depth: np.ndarray
    membrane: np.ndarray
    bending: np.ndarray

    @classmethod
    def for_decay(cls, optical_thickness: float, dose: float = 1.0) -> "Thickness":
        """The quadrature for σ0 t_hinge = ``optical_thickness`` and a largest photo-dose ``dose`` at the
        lit face (module docstring): intervals half an e-folding wide to x = ln(dose) + FRONT_TAIL."""
        if optical_thickness <= 0.0:
            return cls(np.zeros(1), np.ones(1), np.ones(1))  # α uniform: one node is exact
        from lasmp.photochem import MAX_DOSE

        front = float(np.log(min(max(dose, 1.0), MAX_DOSE)))  # (T_recovery = ∞: every front within ln 1e100)
        resolved = min(optical_thickness, front + FRONT_TAIL)
        n = int(np.ceil(2.0 * resolved))
        x, w = np.polynomial.legendre.leggauss(NODES_PER_INTERVAL)
        edges = np.linspace(0.0, resolved / optical_thickness, n + 1)
        if resolved < optical_thickness:  # the rest, where α < e^{−40} of its value at the fronts: one interval
            edges = np.append(edges, 1.0)
        half = 0.5 * np.diff(edges)[:, None]
        s = ((edges[:-1, None] + edges[1:, None]) / 2 + half * x).ravel()
        ws = (half * w).ravel()
        return cls(s, ws, 12.0 * (s - 0.5) ** 2 * ws)


@dataclass
class Programme:
    """How the light programs one cycle: the photochemistry, the light at depth and the moduli.

    Built by :func:`programme`; :meth:`stage` gives each stage's new networks, :meth:`cleaved`
    the networks after a time of the cleaving light.

    Attributes
    ----------
    law, attenuation
        The scene's members of :data:`lasmp.photochem.LAWS` and :data:`lasmp.light.ATTENUATIONS`.
    values : dict
        The light and photochemistry parameters (see :class:`Light`).
    thickness : Thickness
    stages : list of Stage
        With every default filled in.
    lit : list of dict
        Per stage: family name → boolean array of its lit elements.
    scale : dict
        Family name → (n_elements, n_stages) intensity of each stage relative to the brightest
        stage's (``reference``, W/m²); 0 where masked.
    first_moduli : dict
        Family name → the first network's modulus per element (KF or KB, N; μ, Pa).
    full_ratio : dict
        Family name → the fully formed second network's modulus over the first's (K2/KF).
    weights : dict
        Family name → the thickness weights of its average (bending for hinges, membrane for bars).
    direct : bool
        Whether K* was given directly (saturated, uniform).
    """

    law: object
    attenuation: object
    values: dict
    thickness: Thickness
    stages: list
    lit: list
    first_moduli: dict
    full_ratio: dict
    weights: dict
    direct: bool = False
    scale: dict = field(default_factory=dict)

    def __post_init__(self):
        #: the intensity the stages' scales refer to (W/m²): the brightest stage's
        self.reference = max(s.I0 for s in self.stages)
        ref = self.reference if self.reference > 0 else 1.0
        for name in self.first_moduli:
            cols = [np.where(lit[name], s.I0 / ref, 0.0) for s, lit in zip(self.stages, self.lit)]
            self.scale[name] = np.stack(cols, axis=1)
        self._check_dose()

    def _check_dose(self) -> None:
        """The photo-dose of the brightest history (:func:`check_light_dose`), unless K* is given directly."""
        if not self.direct:
            check_light_dose(self.law, self.values["A"], self.stages)

    def used(self) -> dict:
        """The light and cleaving-light parameters this cycle read: name → value, NaN where not read.

        The formation light's (I0, T, A, σ0, t_hinge, K2) where it made the networks (not with K*
        given directly); T and I0 where one value held for every stage (not where each stage names
        its own); the cleaving light's (T_recovery always; I_recovery, B, and σ0, t_hinge through
        which it is attenuated, where T_recovery > 0).
        """
        v = self.values
        read = set() if self.direct else set(LIGHT_PARAMETERS)
        for name in ("T", "I0"):
            if {getattr(s, name) for s in self.stages} != {v[name]}:
                read.discard(name)
        read.add("T_recovery")
        if v["T_recovery"] > 0:
            read |= {"I_recovery", "B", "sigma0", "t_hinge"}
        return {n: (float(v[n]) if n in read else np.nan) for n in (*LIGHT_PARAMETERS, *RECOVERY_PARAMETERS)}

    def intensity(self, I0) -> np.ndarray:
        """Intensity (W/m²) at the thickness nodes for ``I0`` on the lit face."""
        depth = self.thickness.depth * self.values["t_hinge"]
        return I0 * np.asarray(self.attenuation.factor(depth, {"sigma0": self.values["sigma0"]}), dtype=float)

    def extent(self, name: str, upto: int) -> np.ndarray:
        """Total α after stages 0 … ``upto`` of family ``name``, shape (n_elements, n_nodes)."""
        scale = self.scale[name][:, : upto + 1]
        alpha = np.zeros((scale.shape[0], self.thickness.depth.size))
        ever = scale.max(axis=1) > 0 if scale.size else np.zeros(scale.shape[0], dtype=bool)
        if not ever.any():
            return alpha
        signatures, inverse = np.unique(scale[ever], axis=0, return_inverse=True)
        I = self.intensity(self.reference)
        rows = np.stack([self._history_extent(I, sig, upto) for sig in signatures])
        alpha[ever] = rows[inverse.ravel()]
        return alpha

    def _history_extent(self, I, signature, upto) -> np.ndarray:
        """α at the nodes after the stages with relative intensities ``signature`` (module docstring)."""
        v = self.values
        times = [s.T for s in self.stages[: upto + 1]]
        params = {"A": v["A"], "B": v["B"], "T": float(np.dot(signature, times))}
        if "schedule" in self.law.parameters:
            from lasmp.photochem import Phase

            params["schedule"] = [Phase(duration=t, scale=float(k)) for t, k in zip(times, signature)]
        return np.broadcast_to(np.asarray(self.law.extent(I, params), dtype=float), I.shape)

    def stage(self, j: int) -> dict[str, np.ndarray]:
        """Family name → the new network's extent Δα_j at the nodes, shape (n_elements, n_nodes)."""
        out = {}
        for name in self.first_moduli:
            now = self.extent(name, j)
            out[name] = now if j == 0 else np.maximum(now - self.extent(name, j - 1), 0.0)
        return out

    def moduli(self, name: str, extent: np.ndarray) -> np.ndarray:
        """The modulus of a network with ``extent`` at the nodes (K* in N; μ2 in Pa), per element."""
        average = extent @ self.weights[name]  # ᾱ_b or ᾱ_m
        with np.errstate(over="ignore", invalid="ignore"):
            out = self.full_ratio[name] * self.first_moduli[name] * average
        if not np.all(np.isfinite(out)):  # (a NaN modulus would reach the mechanics as a singular tangent)
            bad = int(np.flatnonzero(~np.isfinite(out))[0])
            raise ValueError(f"the {name}' second network: the modulus of element {bad} is {out[bad]} (not finite): "
                             f"K2/KF = {self.full_ratio[name]:g} (K2 = {self.values['K2']:g} N), first network's "
                             f"modulus {self.first_moduli[name][bad]:g}, extent ᾱ = {average[bad]:g}")
        return out

    def cleaved(self, extent: np.ndarray, time: float) -> np.ndarray:
        """A network's extent after ``time`` (s) of the cleaving light (1.22 with formation off)."""
        from lasmp.photochem import kinetics_step

        b = self.values["B"] * self.intensity(self.values["I_recovery"])
        return kinetics_step(extent, 0.0, b, min(time, np.finfo(float).max))


def check_light_dose(law, A: float, stages) -> None:
    """The photo-dose A·T·I0 of the brightest history: :func:`lasmp.photochem.check_doses` (at most 1e100).

    An overflowing dose made α = inf/inf = NaN, and the cycle reported a singular tangent with
    K* = NaN.  Checked for a law that reads the light and its ``A`` (not for ``Kstar=``, nor
    ``saturated``, which accepts any A without effect), over every stage lit: no element's dose
    is larger.  T is the stages' time at the brightest stage's I0, Σ T_j I0_j / I0.  ``stages``:
    :class:`Stage` with their T and I0 filled in.  The cycle runs it (:class:`Programme`) and so
    does planning an ``origami_cycle`` study, at its grid's corners.
    """
    if not law.reads_light or "A" not in law.parameters:
        return
    ref = max(s.I0 for s in stages)
    T = brightest_exposure(stages) / ref if ref > 0 else 0.0
    what = "the light" if len(stages) == 1 else f"the light's {len(stages)} stages"
    with np.errstate(over="ignore"):
        exposure = np.asarray(A * T)
    check_doses(f"{what} ({law.name} law)", [exposure], ref, {"A": A, "T": T, "I0": ref})


def brightest_exposure(stages) -> float:
    """Σ_j T_j I0_j [J/m²]: the light an element lit in every stage receives at its lit face, the most any does."""
    return float(sum(s.T * s.I0 for s in stages))


def programme(problem, families: Mapping[str, object], reactive: Sequence[str], scene, *, Kstar=None, light=None,
              stages=None, recovery=None) -> Programme:
    """The :class:`Programme` of a cycle.

    Parameters
    ----------
    problem : OrigamiProblem
    families : mapping
        Family name → the model's family (for the number of elements and first moduli).
    reactive : sequence of str
        The scene's light-reactive families (``"folds"``, ``"bars"``, ``"bending"``) present in
        the model.
    scene : lasmp.scene.Scene
        Its ``photochemistry`` and ``attenuation`` apply (not with ``Kstar``).
    Kstar : float, optional
        K* given directly: the saturated, uniform case with K2 = K*.
    light : Light or mapping, optional
    stages : sequence of Stage or mapping, optional
        Default: one stage at ε = 1 with the light's T and mask.
    recovery : Recovery, mapping or float, optional
        The cleaving light (see :class:`Recovery`); default none.
    """
    from lasmp.light import ATTENUATIONS
    from lasmp.photochem import LAWS

    light = Light.coerce(light)
    values = {**light.values(problem), **Recovery.coerce(recovery).values()}
    direct = Kstar is not None
    if direct:
        if np.ndim(Kstar) != 0:
            raise ValueError(f"parameter 'Kstar' = {Kstar!r}: must be one number (N) per cycle; sweep K* in a "
                             "study (origami_cycle) or call shape_memory_cycle once per value")
        values["K2"] = float(check_range("Kstar", Kstar, **MATERIAL_RANGES["Kstar"]))
        law, attenuation = LAWS["saturated"](), ATTENUATIONS["none"]()
    else:
        law, attenuation = LAWS[scene["photochemistry"]](), ATTENUATIONS[scene["attenuation"]]()
    recovering = values["T_recovery"] > 0
    if direct and recovering:  # the cleaving light is attenuated through the thickness all the same
        attenuation = ATTENUATIONS[scene["attenuation"]]()
    optical = float(np.asarray(attenuation.decay_rate({"sigma0": values["sigma0"]})) * values["t_hinge"])
    if law.uniform is not None and not recovering:
        optical = 0.0  # α does not depend on the light, so not on the depth either: one node is exact
    if stages is None:
        stages = [Stage()]
    if isinstance(stages, (str, bytes, Mapping)) or not isinstance(stages, Sequence) or not len(stages):
        raise ValueError(f"stages = {stages!r} is not allowed: give a non-empty list of stages "
                         "(mappings of load_factor, T, mask, I0)")
    sizes = {n: len(families[REACTIVE_FAMILIES[n]].connectivity) for n in reactive}
    filled, lit = [], []
    for k, stage in enumerate(map(Stage.coerce, stages)):
        eps = check_number(f"stage {k}: load_factor", stage.load_factor, lower=-MAX_LOAD_FACTOR,
                           upper=MAX_LOAD_FACTOR)  # (one number, |ε| at most 1e6: 1e300 overflowed)
        T = values["T"] if stage.T is None else light_value("T", stage.T)
        I0 = values["I0"] if stage.I0 is None else light_value("I0", stage.I0)
        filled.append(Stage(eps, T, stage.mask, I0))
        lit.append(lit_elements(light.mask if stage.mask is None else stage.mask, sizes))
    # the largest photo-dose at the lit face: formation (and a kinetics law's cleavage) of an element lit in
    # every stage, and the cleaving light's (Programme._check_dose bounds the programming's)
    exposure = brightest_exposure(filled)
    with np.errstate(over="ignore", invalid="ignore"):
        dose = max(values["A"] * exposure, values.get("B", 0.0) * exposure,
                   values.get("B", 0.0) * values["I_recovery"] * values["T_recovery"] if recovering else 0.0)
    thickness = Thickness.for_decay(optical, dose if np.isfinite(dose) else np.inf)
    KF = problem.KF
    first, ratio, weights = {}, {}, {}
    for n in reactive:
        name = REACTIVE_FAMILIES[n]
        fam = families[name]
        law0 = fam.base.law if hasattr(fam, "base") else fam.law
        if name == "folds":
            first[name], ratio[name] = np.ones(len(fam.connectivity)), values["K2"]  # K* = K2 ᾱ_b
        else:
            if KF <= 0:
                raise ValueError(f"light-reactive {n}: their second network stands to the first as the folds' "
                                 f"(K2/KF), which needs KF > 0; got KF = {KF:g} N")
            first[name] = np.asarray(law0.mu if name == "bars" else law0.modulus, dtype=float)
            ratio[name] = values["K2"] / KF
        weights[name] = thickness.membrane if name == "bars" else thickness.bending
    return Programme(law, attenuation, values, thickness, filled, lit, first, ratio, weights, direct)

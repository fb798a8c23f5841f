"""Multi-stage programming: one light-made network per stage (thesis Ch. 1 and Conclusion; Sodhi & Rao).

A *program* is an ordered sequence of stages ``[{"Rbar_i": R̄i_1, "T": T_1}, {"Rbar_i": R̄i_2,
"T": T_2}, ...]``.  In stage j the body is held at inner radius R̄i_j and irradiated from the
central source with light below the critical frequency for the time T_j; the chromophores
bonded then form network j, stress-free in configuration j, out of the groups no earlier stage
took.  After the last stage the body is unloaded.

*Kinetics* (1.16–1.22 with one term per network; :func:`lasmp.photochem.stage_extent`):
with f = 1 − Σ_m α_m the free fraction, stage j forms α_j at ∂α_j/∂t = A I_j f² while
every other α_m stays, so at the constant intensity I_j of stage j, from f0 = 1 − Σ_{m<j} α_m,

    α_j = f0² d_j / (1 + f0 d_j),   d_j = A I_j T_j,   Σ_m α_m ≤ 1.

The light of stage j is computed in stage j's configuration: the material point Z (the volume
coordinate of :mod:`lasmp.inflation.material`) sat at R̄_j = (R̄i_j^k + Z)^(1/k), where
I_j = source(R̄_j) · attenuation(R̄_j − R̄i_j) (2.22, 2.46, 1.15).

*Equilibrium*: the strain energy is W = W1(B) + Σ_j α_j W2(B̃_j), with B̃_j the left
Cauchy–Green tensor from configuration j (1.27–1.29, one term per network, each stress-free
where it formed).  The radial equilibrium of the unloaded body then adds one term per network
to (2.19–2.27, 2.43–2.51):

    ΔP1(ri) + Σ_j ΔP_j(ri) = 0,

where ΔP_j is (2.26, 2.50) with R̄i → R̄i_j and α → α_j.  Each ΔP_j increases with ri and
vanishes at R̄i_j, so the root lies in [Ri, max_j R̄i_j] and is unique.

*One stage is today's model exactly*: a body with one stage and the homogeneous light is
solved by the thesis's solver unchanged (:meth:`Body.temporary`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace

import numpy as np

from lasmp import light, photochem
from lasmp.inflation import kinematics, quadrature, root_search
from lasmp.inflation.material import MaterialGaussLegendre, Networks, radius_and_depth, to_depth, to_material
from lasmp.inflation.problem import Problem, check_light_doses, set_up
from lasmp.inflation.second_network import layer_centres
from lasmp.params.checks import stage_mappings
from lasmp.params.inflation import inflation_parameters
from lasmp.params.vocabulary import QUANTITIES, as_float_array, check_value
from lasmp.photochem.formulas import stage_extent, stage_free

#: what a stage may give (each defaults to the call's own parameter of that name)
STAGE_KEYS = ("Rbar_i", "T")

#: the arrays derived from a configuration's R̄i (as Problem derives them): outer radius, wall, ū, Ē
CONFIGURATION = ("Rbar_o", "wall", "ubar", "Ebar")

#: a stage, for the messages
FORM = "{'Rbar_i': ... (m), 'T': ... (s)}"


def parse_program(program) -> list[dict] | None:
    """The stages of ``program`` as float arrays (a key a stage leaves out is None), checked for form.

    Raises
    ------
    ValueError
        If ``program`` is not an ordered sequence of mappings, is empty, or a stage has an
        unknown key or a value that is not a number (the message names the stage).
    """
    stages = stage_mappings(program, STAGE_KEYS, FORM)
    if stages is None:
        return None
    return [{key: as_float_array(f"program stage {j}: {key}", stage[key]) if key in stage else None
             for key in STAGE_KEYS} for j, stage in enumerate(stages, 1)]


@dataclass
class _Solved(Problem):
    """The body's problem as the root search sees it: ū = max_j ū_j and its networks' integrator."""

    integrator: object = None

    def second_network(self, rtol: float):
        return self.integrator


@dataclass
class Body:
    """A programmed body: the call's problem and the stages that formed its networks.

    Attributes
    ----------
    prob : Problem
        The call's parameters (flat) and assembled effects (:func:`lasmp.inflation.problem.set_up`).
    stages : list of dict
        Per stage, flat arrays (N,): ``Rbar_i``, ``T`` and the configuration's ``Rbar_o``,
        ``wall``, ``ubar``, ``Ebar`` (as :class:`Problem` derives them for R̄i).
    single : bool
        One stage given by the call's own ``Rbar_i`` and ``T``, its α from the scene's law
        exactly as the thesis's solver computes it.
    """

    prob: Problem
    stages: list
    single: bool

    @property
    def k(self) -> int:
        return self.prob.k

    @property
    def size(self) -> int:
        return self.prob.size

    @property
    def ubar(self):
        """ū = max_j R̄i_j/Ri − 1: the root lies in [0, ū]."""
        return np.max([s["ubar"] for s in self.stages], axis=0)

    def distinct(self, ignore=()):
        """Points whose bodies are the same: the first point of each group of equal ones, and each point's group.

        Two points are one body where every flat parameter but ``ignore`` (names the caller's
        solve does not read) and every stage's R̄i and T are equal bit for bit; the derived
        arrays (W, R̄o, wall, ū, Ē) are functions of those.  Only the columns that vary are
        compared, ordered by ``numpy.lexsort`` (``np.unique(axis=0)`` sorts rows as opaque byte
        strings, about 10× slower on 10⁴ points).

        Returns
        -------
        first : ndarray of int, shape (G,)
            One point of each of the G distinct bodies.
        group : ndarray of int, shape (N,)
            The index into ``first`` of each point's body.
        """
        N = self.size
        derived = ("W", *CONFIGURATION)
        cols = [v for n, v in self.prob.p.items()
                if n not in derived and n not in ignore and isinstance(v, np.ndarray) and v.shape == (N,)]
        cols += [s[key] for s in self.stages for key in STAGE_KEYS if key in s]
        bits = [c.view(np.int64) for c in map(np.ascontiguousarray, cols) if N and np.any(c != c[0])]
        if not bits:
            return np.arange(min(N, 1)), np.zeros(N, dtype=int)
        order = np.lexsort(bits)
        new = np.zeros(N, dtype=bool)
        new[0] = True
        for b in bits:
            ranked = b[order]
            new[1:] |= ranked[1:] != ranked[:-1]
        group = np.empty(N, dtype=int)
        group[order] = np.cumsum(new) - 1
        return order[new], group

    def take(self, points) -> Body:
        """The body of the points ``points`` only (an integer array): every flat array taken there."""
        N = self.size

        def part(values):
            return {n: v[points] if isinstance(v, np.ndarray) and v.shape == (N,) else v for n, v in values.items()}

        prob = replace(self.prob, p=part(self.prob.p), shape=(len(points),))
        return Body(prob, [part(s) for s in self.stages], self.single)

    @property
    def last_Rbar_i(self):
        """R̄i of the last stage: the shape the body is unloaded from [m]."""
        return self.stages[-1]["Rbar_i"]

    def view(self, j: int) -> Problem:
        """The problem as network j sees it: R̄i, T and the derived radii of stage j."""
        views = self.__dict__.setdefault("_views", {})
        if j not in views:
            views[j] = replace(self.prob, p={**self.prob.p, **self.stages[j]})
        return views[j]

    def stage(self, j: int, Z, points, free=1.0, own=None):
        """(α_j, f): what stage j forms from the free fraction ``free`` at material points Z (rows ``points``),
        and what it leaves free (``own``: (R̄_j, R̄_j − R̄i_j) at Z if the caller has them).

        f = f0/(1 + f0 d_j) from the stage's own kinetics (:func:`lasmp.photochem.stage_free`), not
        f0 − α_j, which after a nearly saturating stage loses the later stages' α to ~ε f0/f.  A law
        that reads no light (or the single stage) leaves f0 − α_j, exact there or never read.
        """
        view = self.view(j)
        Rbi = view.p["Rbar_i"][points, None]
        Rbar, depth = radius_and_depth(self.k, Z, Rbi) if own is None else own
        if self.single:  # the scene's law, as the thesis's solver evaluates it
            a = view.alpha(Rbar, points[:, None], depth=depth)
            return a, free - a
        q = view.gather(points[:, None])
        chem = view.fx.photochemistry
        if not chem.reads_light:  # saturated: everything bonds in stage 1; none: nothing ever does
            a = np.full(np.broadcast_shapes(np.shape(Z), np.shape(free)), chem.uniform if j == 0 else 0.0)
            return a, free - a
        dose = q["A"] * q["T"] * light.intensity(view.fx.source, view.fx.attenuation, Rbar, Rbi, q, depth)  # (2.22, 2.46)
        return stage_extent(free, dose), stage_free(free, dose)

    def alpha(self, j: int, Z, points, own=None):
        """α_j at material points Z: the stages before j take their share of the groups first.

        ``own``: network j's (R̄_j, depth) at Z, if known.
        """
        free = 1.0
        for m in range(j):
            free = self.stage(m, Z, points, free)[1]
        return self.stage(j, Z, points, free, own)[0]

    def breakpoints(self, rtol: float, decays=None, extra=()) -> np.ndarray:
        """Panel ends in Z [m^k] (N, M): every stage's boundary layer and kernel grading, and ``extra``.

        Each stage's panels are those of :func:`lasmp.inflation.quadrature.depth_breakpoints` in
        its own depth (with attenuation rate ``decays`` — one set per rate — else the scene's),
        taken to Z; the integral stops at the farthest stage's cut-off.  ``extra``: further
        breakpoint arrays in Z (the recovery light's).

        Stage j's cut-off lies :func:`lasmp.inflation.quadrature.layer_cutoff` beyond the farthest
        layer centre *of the stages m ≤ j seen in stage j's depth* (:meth:`earlier_centres`), not
        beyond its own alone: the tail bound of α_j = d_j/((1 + S)(1 + S + d_j)), S = Σ_{m<j} d_m,
        rests on α_j ≥ d_j e^{−(2S + d_j)} over the L past a depth where every dose acting on it is
        at most 1, and an earlier stage's dose, lit in its own configuration, can be far above 1
        deep into stage j's (there it took the groups: α_j ≈ 0).  With its own centre alone a later
        stage's tail came out up to 580× its bound (random programmes), and a cylinder programmed
        at Ri (dose 4e7) and then at 0.0484 m (dose 1) was 9e-6 off at rtol 1e-6, 67× its estimate,
        with status 0 (tests/inflation/test_program.py).
        """
        k, p = self.k, self.prob.p
        rows, ends = [], []
        for j in range(len(self.stages)):
            view = self.view(j)
            for decay in decays or [view.fx.attenuation.decay_rate(view.p)]:
                s = quadrature.depth_breakpoints(k, p["Ri"], view.p["Rbar_i"], view.p["wall"], decay,
                                                 layer_centres(view), rtol, reach=self.earlier_centres(j, decay))
                rows.append(to_material(k, s, view.p["Rbar_i"][:, None]))
                ends.append(rows[-1][:, -1])
        end = np.minimum(np.max(ends, axis=0), p["W"])
        if len(rows) == 1 and not extra:  # one stage's own panels: sorted, no repeats
            return rows[0]
        return quadrature.merge_breakpoints(rows + list(extra), end)

    def earlier_centres(self, j: int, decay) -> list:
        """The layer centres of the stages before j as depths of stage j's configuration (units of 1/``decay``).

        A centre x0 of stage m is the material point Z = (R̄i_m + x0/σ)^k − R̄i_m^k, which in stage
        j's configuration lies at the depth σ ((R̄i_j^k + Z)^(1/k) − R̄i_j) (σ = ``decay``, the same
        rate in both: one material).  Z is capped at the wall's W (a centre beyond the wall cuts
        nothing off).  None where σ = 0 (no layer).
        """
        k, W = self.k, self.prob.p["W"]
        decay = np.broadcast_to(np.asarray(decay, dtype=float), W.shape)
        safe = np.where(decay > 0, decay, 1.0)
        Rbi = self.view(j).p["Rbar_i"]
        out = []
        for m in range(j):
            inner = self.view(m).p["Rbar_i"]
            for x0 in layer_centres(self.view(m)):
                x0 = quadrature.centre_depth(x0)
                with np.errstate(over="ignore"):
                    Z = np.minimum(to_material(k, x0 / safe, inner), W)
                out.append(np.where(decay > 0, decay * to_depth(k, Z, Rbi), 0.0))
        return out

    def reach_past(self, Z, rtol: float, decays=None):
        """Z [m^k] down to which every stage's panels must go for a layer centred at the material point ``Z`` (N,).

        The tail bound of :func:`lasmp.inflation.quadrature.layer_cutoff` for network j needs its cut-off
        L = ``layer_cutoff(rtol)`` beyond the farthest point where a dose acting on α_j is still above 1,
        *in network j's own depth at its own rate* σ_j: its formation dose d_j ∝ e^{−σ_j s_j} is what makes
        the tail beyond small, ∫_end d_j ≤ e^{−L} d_j(Z), against ∫ α_j ≥ d_j(Z) ∫ e^{−t − c e^{−t}} dt over the
        L that follow.  So the centre Z (another light's, lit in another configuration: the cleaving light's,
        :meth:`lasmp.inflation.recovery.RecoveryLight.reach`) is taken to stage j's depth
        s_j = (R̄i_j^k + Z)^(1/k) − R̄i_j, L/σ_j added, and brought back to Z; the farthest over the stages (and
        over ``decays``, default each stage's scene rate), at most the wall's W.  0 where Z = 0, and from a
        stage whose rate is 0 (no layer: its panels go to the wall).
        """
        k, W = self.k, self.prob.p["W"]
        Z = np.asarray(Z, dtype=float)
        L = quadrature.layer_cutoff(rtol)
        out = np.zeros_like(W)
        for j in range(len(self.stages)):
            view = self.view(j)
            Rbi = view.p["Rbar_i"]
            for decay in decays or [view.fx.attenuation.decay_rate(view.p)]:
                decay = np.broadcast_to(np.asarray(decay, dtype=float), W.shape)
                safe = np.where(decay > 0, decay, 1.0)
                with np.errstate(over="ignore"):
                    Zj = to_material(k, to_depth(k, Z, Rbi) + L / safe, Rbi)
                out = np.maximum(out, np.where((decay > 0) & (Z > 0), Zj, 0.0))
        return np.minimum(out, W)

    def networks(self, rtol: float, breaks, alpha, n: int | None = None, cleaved: bool = False):
        """The second-network integrator: one :class:`MaterialGaussLegendre` per network (``alpha(j)``: its field).

        ``cleaved``: the fields are a recovery's, α_j e^{−D}, whose cleaving dose adds 1 to the weight of
        the bound on the tail past the cut-off (:func:`lasmp.inflation.quadrature.layer_cutoff`).
        """
        n = quadrature.nodes_for_rtol(rtol) if n is None else n
        members = [MaterialGaussLegendre(self.view(j), n, rtol, breaks, alpha(j), self.tail_weight(j) + cleaved)
                   for j in range(len(self.stages))]
        if len(members) == 1:
            return members[0]
        return Networks(members, [s["ubar"] for s in self.stages])

    def tail_weight(self, j: int) -> float:
        """c of the tail bound of network j (:func:`lasmp.inflation.quadrature.layer_cutoff`): the law's for the
        first or only stage; 1 + 2j for a later one, α_j = d_j/((1 + S)(1 + S + d_j)) ≥ d_j e^{−(d_j + 2S)} with S the
        earlier stages' doses (:func:`lasmp.photochem.formulas.stage_extent`: 1/f = 1 + Σ_m d_m)."""
        return photochem.tail_weight(self.prob.fx.photochemistry) if self.single or j == 0 else 1.0 + 2.0 * j

    def solve(self, integrator, rtol: float, maxiter=None, start=None):
        """ri of ΔP1 + Σ_j ΔP_j = 0 with ``integrator`` (:func:`lasmp.inflation.root_search.solve`).

        ``start``: displacement ratios u to start Newton from (default ū/2).
        """
        prob = _Solved(self.prob.fx, {**self.prob.p, "ubar": self.ubar}, self.prob.shape, self.prob.scene,
                       integrator=integrator)
        return root_search.solve(prob, rtol, maxiter, start)

    def temporary(self, rtol: float, maxiter=None, n: int | None = None):
        """The temporary radius after unloading (homogeneous light): one stage by the thesis's solver."""
        if self.single and n is None:
            return self.prob.fx.solver(self.prob, rtol, maxiter)
        breaks = self.breakpoints(rtol)
        return self.solve(self.networks(rtol, breaks, self.field(), n), rtol, maxiter)

    def field(self):
        """``alpha(j)``: the callable ``(n, Z, points) -> α_j`` of network j (closed form)."""
        return lambda j: (lambda n, Z, points, own=None: self.alpha(j, Z, points, own))


def stage_arrays(stage: Mapping, prob: Problem) -> dict:
    """One stage's flat arrays (its given values already checked: :func:`check_stages`)."""
    p, k = prob.p, prob.k
    out = {}
    for key in STAGE_KEYS:
        if stage[key] is None:  # the call's own value (T: 0 where the law does not read it)
            out[key] = p[key] if key in p else np.zeros(prob.size)
        else:
            out[key] = np.ascontiguousarray(np.broadcast_to(stage[key], prob.shape)).reshape(-1)
    out["Rbar_o"] = kinematics.outer_radius(k, out["Rbar_i"], p["W"])
    out["wall"] = kinematics.wall_thickness(k, out["Rbar_i"], out["Rbar_o"], p["W"])
    out["ubar"] = kinematics.displacement_ratio(p["Ri"], out["Rbar_i"])
    out["Ebar"] = kinematics.stretch_ratio(k, out["ubar"])
    return out


def check_stages(stages, geometry: str, params: Mapping) -> None:
    """The values the parsed ``stages`` give, checked against the vocabulary's ranges, on the arrays as given.

    Cheap at any size (nothing is broadcast to the call's shape), so a blocked call runs it
    before any work (:func:`lasmp.inflation.problem.check`) and a bad stage value is named with its index in
    the array the user gave.  A stage's R̄i must not be below the call's Ri (``params``' or its
    default for ``geometry``).
    """
    Ri = params.get("Ri", QUANTITIES["Ri"].default_for(geometry))
    for j, stage in enumerate(stages or ()):
        for key in STAGE_KEYS:
            if stage[key] is None:
                continue
            try:
                check_value(key, stage[key], {"Ri": Ri})
            except ValueError as error:
                raise ValueError(f"program stage {j + 1}: {error}") from None


def check_stage_doses(fx, geometry: str, params: Mapping, stages) -> None:
    """Each stage's photo-dose at its own R̄i (:func:`lasmp.inflation.problem.check_light_doses`), naming the stage."""
    for j, stage in enumerate(stages or ()):
        given = {key: v for key, v in stage.items() if v is not None}
        if not given:
            continue
        try:  # (a schedule takes no stages: set_up_body refuses it; the stage's own T is its time)
            stage_params = {n: v for n, v in {**params, **given}.items() if n != "schedule"}
            check_light_doses(fx, inflation_parameters(geometry, fx.parameters, stage_params))
        except ValueError as error:
            raise ValueError(f"program stage {j + 1}: {error}") from None


def set_up_body(geometry, model="general", scene=None, params=None, program=None, *, quadrature="gauss_legendre",
                shape=()) -> Body:
    """The call's problem (:func:`lasmp.inflation.problem.set_up`) with its stages (``program``, or one).

    Stage values may be arrays; they broadcast with the parameters (and ``shape``).

    Raises
    ------
    ValueError
        Bad parameters (as :func:`set_up`), a malformed program (:func:`parse_program`), a stage
        out of range (R̄i_j < Ri, T_j < 0: the message names the stage), or a program of several
        stages with a law it cannot split into stages (``uniform``, ``kinetics`` with a schedule).
    """
    stages = parse_program(program)
    params = dict(params or {})
    if stages is not None:
        shape = np.broadcast_shapes(shape, *(np.shape(v) for s in stages for v in s.values() if v is not None))
    prob = set_up(geometry, model, scene, params, quadrature=quadrature, shape=shape)
    check_stages(stages, geometry, params)
    if stages is None or len(stages) == 1 and all(v is None for v in stages[0].values()):
        own = {key: prob.p[key] for key in (*CONFIGURATION, *STAGE_KEYS) if key in prob.p}
        return Body(prob, [own], single=True)
    if len(stages) == 1:  # one stage: the call's parameters with the stage's values put in
        one = {key: v for key, v in stages[0].items() if v is not None}
        return set_up_body(geometry, model, scene, {**params, **one}, None, quadrature=quadrature, shape=shape)
    chem = prob.fx.photochemistry
    if chem.name == "kinetics" and params.get("schedule") is not None or not chem.reads_light and chem.uniform is None:
        raise ValueError(f"program= with {len(stages)} stages needs a photochemistry law that forms each stage's "
                         f"network from the light (closed_form, kinetics without a schedule) or fixes it "
                         f"(saturated, none); got {chem.name!r}" + (" with a schedule" if chem.name == "kinetics"
                                                                     else ""))
    check_stage_doses(prob.fx, geometry, params, stages)
    return Body(prob, [stage_arrays(s, prob) for s in stages], single=False)

"""The public strip API: the temporary shape, with and without per-point status.

Each call sets the problem up (:func:`lasmp.strip.problem.set_up`: parameters → flat arrays,
scene → effects, the irradiation → a programme of networks) and hands it to the solver of its
mode: the flexure (:func:`lasmp.strip.newton.solve`) in plane strain, the closed form with a
free width (:func:`uniaxial`).  The keyword defaults are the vocabulary's
(:mod:`lasmp.params.vocabulary`), filled into the signatures here so they are declared once.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from lasmp.params.checks import check_plain_arrays, solver_settings
from lasmp.params.vocabulary import as_float_array, check_value
from lasmp.scene import resolve
from lasmp.status import usable
from lasmp.strip import flexure, quadrature
from lasmp.strip.newton import solve
from lasmp.strip.problem import GEOMETRY, Problem, check_recovery_light, set_up
from lasmp.strip.program import face_index
from lasmp.strip.recovery import RecoveredShapeResult, check_recovery_doses, recover, recovery_parameters
from lasmp.strip.result import STATUS, StripShapeResult

#: keywords of the signatures whose defaults are the vocabulary's (for the strip)
KEYWORDS = ("stretch", "H", "I0", "sigma0", "A", "T", "mu1", "mu2")


def temporary_shape_result(*, stretch=None, H=None, I0=None, sigma0=None, A=None, T=None, mu1=None, mu2=None,
                           mode: str = "plane_strain", rtol: float = 1e-10, scene=None, model: str = "general",
                           program=None, maxiter: int | None = None, **params) -> StripShapeResult:
    """Temporary shape of the released strip, per point, with status and error estimate.

    A strip of thickness ``H`` is stretched by ``stretch`` along its length (width held),
    irradiated from the face X = 0 with surface intensity ``I0`` (Beer–Lambert through the
    current depth X/λ̄, α from the scene's photochemistry: (2.5) by default), and released; the
    light-made network (modulus μ2 α) is stress-free in the stretched configuration.  In plane
    strain the temporary shape is the exact Rivlin flexure of (F3) (:mod:`lasmp.strip.flexure`).

    Parameters
    ----------
    stretch : array_like
        Programming stretch λ̄ [-] (> 0; default 1.5).
    H : array_like
        Thickness of the original strip [m] (> 0; default 1e-3).
    I0 : array_like
        Intensity on the irradiated face [W/m²] (≥ 0; default 1000).
    sigma0, A, T : array_like
        Extinction coefficient [1/m], formation constant [m²/(W s)], irradiation time [s]
        (defaults 5000, 2e-5, 600; read where the scene's effects read them).
    mu1, mu2 : array_like
        Moduli of the original and of the light-made network [Pa] (defaults 1e6, 5e6).
    mode : {"plane_strain", "uniaxial"}
        Width held (the flexure) or free (uniaxial stress: closed form, α uniform only — a graded
        α there has no exact solution and is a ValueError).
    rtol : float
        Relative tolerance of curvature and stretch: sets the Gauss–Legendre nodes per panel
        (:func:`lasmp.inflation.quadrature.nodes_for_rtol`) and Newton's stopping test (step
        below rtol/10 relative, or below the rounding bound of a zero curvature).
    scene : Scene, mapping or str, optional
        Effects to include (:mod:`lasmp.scene`): ``light_source`` ``central`` (= ``face``) or
        ``none``, the attenuations ``beer_lambert`` and ``none``, any photochemistry.
    model : {"general", "simple"}
        A named scene instead of ``scene`` (as the hollow bodies' solvers take it; give one of them).
    program : sequence of mapping, optional
        Multi-stage programming (:mod:`lasmp.strip.program`): stages ``{"stretch": λ_j, "T": T_j,
        "face": "front" | "back", "I0": I0_j}``, each forming a network from the groups still
        unreacted, stress-free in its flat block at λ_j, lit through the named face; a key left
        out takes the call's own parameter (``face``: ``front``).  One stage is the model without
        a programme exactly; the strip is released from the last stage's stretch.
    maxiter : int, optional
        Newton iterations per stage (default :data:`lasmp.strip.newton.NEWTON_MAXITER`).
    **params
        Further parameters the scene's effects read (``B``, ``schedule`` for the kinetics,
        ``alpha0`` for the uniform law).

    Returns
    -------
    StripShapeResult
        Arrays of the parameters' broadcast shape.

    Raises
    ------
    ValueError
        A parameter out of its range (naming it, its value and what is allowed), an unknown
        parameter, mode or scene option, a malformed programme or stage (naming the stage), or a
        graded α in uniaxial mode.
    """
    rtol, maxiter = solver_settings(rtol, maxiter)[:2]
    given = {n: v for n, v in zip(KEYWORDS, (stretch, H, I0, sigma0, A, T, mu1, mu2)) if v is not None}
    check_plain_arrays({**given, **params}, program)
    prob = set_up({**given, **params}, resolve(model, scene), mode, program)
    return solve_problem(prob, rtol, maxiter)


def solve_problem(prob: Problem, rtol: float, maxiter: int | None = None) -> StripShapeResult:
    """The shape of the problem ``prob`` (set up, programmed, possibly cleaved) by the solver of its mode."""
    if prob.mode == "uniaxial":
        return uniaxial(prob, rtol)
    return solve(prob, rtol, maxiter)


class TemporaryShape(NamedTuple):
    """Curvature [1/m], angle per length [rad/m], mid-surface stretch [-] and thickness [m], per point."""

    curvature: np.ndarray
    angle_per_length: np.ndarray
    stretch_mid: np.ndarray
    thickness: np.ndarray


def temporary_shape(*, stretch=None, H=None, I0=None, sigma0=None, A=None, T=None, mu1=None, mu2=None,
                    mode: str = "plane_strain", rtol: float = 1e-10, scene=None, model: str = "general",
                    program=None, **params) -> TemporaryShape:
    """The temporary shape of the released strip: curvature, angle per length, stretch, thickness.

    Same arguments as :func:`temporary_shape_result`.  Points that did not converge are NaN
    here, with a RuntimeWarning saying how many and why — use ``temporary_shape_result`` for
    their status and the error estimates.
    """
    res = temporary_shape_result(stretch=stretch, H=H, I0=I0, sigma0=sigma0, A=A, T=T, mu1=mu1, mu2=mu2, mode=mode,
                                 rtol=rtol, scene=scene, model=model, program=program, **params)
    return converged_or_nan(res, "temporary_shape")


def converged_or_nan(res: StripShapeResult, name: str) -> TemporaryShape:
    """The shape of ``res``, NaN where its solve did not converge (with a RuntimeWarning saying how many and why)."""
    ok = usable(res, name, f"{name}_result", STATUS)
    return TemporaryShape(*(np.where(ok, getattr(res, f), np.nan) for f in TemporaryShape._fields))


def recovered_shape_result(*, T_recovery, B=None, I0_recovery=None, sigma0_recovery=None, face: str = "front",
                           stretch=None, H=None, I0=None, sigma0=None, A=None, T=None, mu1=None, mu2=None,
                           mode: str = "plane_strain", rtol: float = 1e-10, scene=None, model: str = "general",
                           program=None, maxiter: int | None = None, **params) -> RecoveredShapeResult:
    """Shape of the strip after recovery by cleaving light, per point, with the temporary shape and the ratios.

    The released strip (its temporary shape, :func:`temporary_shape_result`) is irradiated
    through ``face`` with cleaving light for ``T_recovery``; every network keeps the fraction
    exp(−B I T_rec) at the light of the temporary shape, frozen (depth along the normal of the
    flexure, :mod:`lasmp.strip.recovery`), stays stress-free in its own flat block, and the
    recovered shape is the flexure of (F3) with the reduced α.

    Parameters
    ----------
    T_recovery : array_like
        Recovery irradiation time [s] (≥ 0; 0 returns the temporary shape itself).
    B : array_like, optional
        Cleavage constant (1.23b) [m²/(W s)] (≥ 0), of the cleaving light and, where a kinetics
        schedule cleaves while programming, of the programming too; default: A (the formation
        constant) for the recovery, 0 for the programming — the temporary shape is always
        :func:`temporary_shape_result`'s with the same arguments.
    I0_recovery : array_like, optional
        Intensity of the cleaving light on the lit face [W/m²] (≥ 0); default: I0.
    sigma0_recovery : array_like, optional
        Extinction coefficient of the cleaving light [1/m] (≥ 0); default: sigma0.
    face : {"front", "back"}
        The face the cleaving light enters: X = 0 (the programming light's, by default) or X = H.
    stretch, H, I0, sigma0, A, T, mu1, mu2, mode, rtol, scene, program, maxiter, **params
        As for :func:`temporary_shape_result` (the programme, its light and the solver);
        ``rtol`` is the tolerance of both solves.  The scene's ``recovery_light`` must be
        ``temporary`` (the light frozen in the temporary shape).

    Returns
    -------
    RecoveredShapeResult
        The recovered shape (arrays of the broadcast shape of every parameter), its status and
        error estimates (which include the temporary shape's), ``temporary``, ``programmed``
        (the stretch released from) and the ratios ``fixity``, ``recovery`` (stretch) and
        ``recovery_curvature``.

    Raises
    ------
    ValueError
        As :func:`temporary_shape_result`, and a recovery parameter out of range (T_recovery,
        B, I0_recovery, sigma0_recovery < 0), an unknown ``face`` or ``recovery_light``.
    """
    rtol, maxiter = solver_settings(rtol, maxiter)[:2]
    lit = face_index(face, "parameter 'face'")
    sc = resolve(model, scene)
    check_recovery_light(sc)
    given = {n: v for n, v in zip(KEYWORDS, (stretch, H, I0, sigma0, A, T, mu1, mu2)) if v is not None}
    rec = {n: v for n, v in (("T_recovery", T_recovery), ("B", B), ("I0_recovery", I0_recovery),
                             ("sigma0_recovery", sigma0_recovery)) if v is not None}
    check_plain_arrays({**given, **params, **rec}, program)
    prob, rec = set_up_recovery({**given, **params}, rec, sc, mode, program)
    return recover(prob, solve_problem(prob, rtol, maxiter), rec, lit, rtol, maxiter)


def set_up_recovery(params, rec, sc, mode: str = "plane_strain", program=None) -> tuple[Problem, dict]:
    """The problem of a :func:`recovered_shape_result` call and its recovery light's flat arrays, checked
    (the doses of the programming, of each stage and of the cleaving light too), without solving.

    ``params``: the programming's parameters; ``rec``: the recovery light's given (``T_recovery``, ``B``,
    ``I0_recovery``, ``sigma0_recovery``); ``sc``: the resolved scene.  Planning a ``strip_cycle`` study
    runs it at the corners of its grid (:mod:`lasmp.studies.strip_cycle`).
    """
    rec = {n: check_value(n, as_float_array(n, v)) for n, v in rec.items()}
    B = rec.get("B")
    programming = {**params, **({"B": B} if B is not None else {})}  # a given B is the material's: both lights
    prob = set_up(programming, sc, mode, program, extra=rec)
    rec = recovery_parameters(params, rec, prob.shape, prob.size)
    check_recovery_doses(sc, rec, prob.shape)
    return prob, rec


def recovered_shape(*, T_recovery, B=None, I0_recovery=None, sigma0_recovery=None, face: str = "front", stretch=None,
                    H=None, I0=None, sigma0=None, A=None, T=None, mu1=None, mu2=None, mode: str = "plane_strain",
                    rtol: float = 1e-10, scene=None, model: str = "general", program=None,
                    **params) -> TemporaryShape:
    """The shape after recovery by cleaving light: curvature, angle per length, stretch, thickness.

    Same arguments as :func:`recovered_shape_result`; NaN where a solve did not converge (with a
    RuntimeWarning; use ``recovered_shape_result`` for the status, the temporary shape and the ratios).
    """
    res = recovered_shape_result(T_recovery=T_recovery, B=B, I0_recovery=I0_recovery, sigma0_recovery=sigma0_recovery,
                                 face=face, stretch=stretch, H=H, I0=I0, sigma0=sigma0, A=A, T=T, mu1=mu1, mu2=mu2,
                                 mode=mode, rtol=rtol, scene=scene, model=model, program=program, **params)
    return converged_or_nan(res, "recovered_shape")


def _vocabulary_defaults(*functions) -> None:
    """Show the vocabulary's defaults (for the strip) in the signatures of ``functions``."""
    from lasmp.params.vocabulary import QUANTITIES

    for fn in functions:
        fn.__kwdefaults__.update({n: QUANTITIES[n].default_for(GEOMETRY) for n in KEYWORDS})


_vocabulary_defaults(temporary_shape_result, temporary_shape, recovered_shape_result, recovered_shape)


def uniaxial(prob: Problem, rtol: float) -> StripShapeResult:
    """The free-width strip: λ³ = Σ μ_j λ_j / Σ μ_j λ_j⁻² (:func:`lasmp.strip.flexure.uniaxial_stretch`), flat.

    Raises
    ------
    ValueError
        Where α varies through the thickness: the free width would then curl anticlastically,
        and the uniaxial state is no solution (nor is any known closed form).
    """
    N = prob.size
    every = np.arange(N)
    breaks = np.concatenate([prob.breakpoints(every, rtol), np.zeros((N, 1)), np.ones((N, 1))], axis=1)
    xi, _w = quadrature.rule(breaks, quadrature.nodes_for_rtol(rtol))
    xi = np.concatenate([np.zeros((N, 1)), xi, np.ones((N, 1))], axis=1)  # the faces too
    networks = prob.networks(xi, every[:, None])
    for j, (stage, (beta, _lam)) in enumerate(zip(prob.stages, networks)):
        beta = np.broadcast_to(beta, xi.shape)
        graded = np.ptp(beta, axis=1) > 2 * flexure.EPS * np.max(np.abs(beta), axis=1)
        if np.any(graded):
            i = int(np.flatnonzero(graded)[0])
            alpha = np.broadcast_to(prob.extents(xi[i:i + 1, [0, -1]], np.array([[i]]))[j], (1, 2))[0]
            faces = ("irradiated", "back") if stage.face == 0 else ("unlit front", "irradiated back")
            light = "; ".join(part for part in (_light(stage, i), *(f"cleaving light {c.describe(i)}"
                                                                     for c in prob.cleavages)) if part)
            which = f"the extent α of stage {j + 1}" if len(prob.stages) > 1 else "α"
            where = f" at index {tuple(int(j) for j in np.unravel_index(i, prob.shape))}," if prob.shape else ""
            raise ValueError(
                f"mode 'uniaxial' is not allowed with a graded extent α:{where} {which} varies from "
                f"{float(alpha[0]):.6g} at the {faces[0]} face to {float(alpha[-1]):.6g} at the {faces[1]} face "
                f"({light}); a strip "
                "with a free width and a graded α has no exact solution (its width would curl too), so it is not "
                "approximated; allowed: mode 'plane_strain', or a uniform α in mode 'uniaxial' (attenuation "
                "'none', photochemistry 'uniform' or 'saturated', sigma0 = 0)")
    lam = flexure.uniaxial_stretch([np.broadcast_to(b, xi.shape)[:, 0] for b, _ in networks],
                                   [np.broadcast_to(s, (N, 1))[:, 0] for _, s in networks], prob.weights(every)[0])
    zero = np.zeros(N)
    shape = flexure.Shape(curvature=zero, angle_per_length=zero, stretch_mid=lam, stretch_front=lam, stretch_back=lam,
                          thickness=prob.p["H"] / np.sqrt(lam))
    return StripShapeResult.from_flat(prob, shape, status=np.zeros(N, dtype=int), error=zero, stretch_error=4 * flexure.EPS * lam,
                                      nit=np.zeros(N, dtype=int), neval=np.zeros(N, dtype=int))


def _light(stage, i: int) -> str:
    """The light parameters of point i of a stage, for a message (``sigma0 = 5000 1/m, ...``)."""
    from lasmp.params.vocabulary import QUANTITIES

    names = stage.fx.source.parameters + stage.fx.attenuation.parameters
    return ", ".join(f"{n} = {float(stage.p[n][i]):g} {QUANTITIES[n].unit_text}".rstrip() for n in names)

"""The public inflation API: temporary radius (with and without status), ΔP(ri) and α(depth).

Each function sets the problem up (:func:`lasmp.inflation.problem.set_up`: parameters →
flat arrays, scene → effects and numerics, :mod:`lasmp.inflation.assemble`) and hands it to
the submodel the assembly chose; none of them knows which effects or integrator it holds.
"""

from __future__ import annotations


import numpy as np

from lasmp.inflation import blocks, kinematics
from lasmp.inflation.assemble import METHODS
from lasmp.inflation.problem import check, set_up
from lasmp.inflation.result import STATUS, TemporaryRadiusResult
from lasmp.params.checks import check_choice, check_plain_arrays, check_range, check_tolerance, solver_settings
from lasmp.params.inflation import check_ri
from lasmp.status import usable

#: values of ``quadrature=`` (the first is the default)
QUADRATURES = tuple(METHODS)
#: values of ``network=`` of :func:`pressure_difference`
NETWORKS = ("total", "original", "second")


def temporary_radius_result(
    geometry: str,
    *,
    model: str = "general",
    rtol: float = 1e-10,
    scene=None,
    quadrature: str = "gauss_legendre",
    maxiter: int | None = None,
    program=None,
    nodes: int | None = None,
    time_rtol: float | None = None,
    **params,
) -> TemporaryRadiusResult:
    """Solve ΔP(ri) = 0 (2.28, 2.52) for the temporary inner radius, per point, with status.

    Parameters
    ----------
    geometry : {"cylinder", "ball"}
    model : {"general", "simple"}
        The thesis's two solutions (named scenes); ignored if ``scene`` is given.
    rtol : float
        Relative tolerance on the displacement ri − Ri (hence also on ri).
        ``gauss_legendre``: sets the nodes per panel (``quadrature.NODES_FOR_RTOL``),
        the boundary layer's cut-off (``quadrature.layer_cutoff``), Newton's stopping
        test (predicted relative error of u below rtol/10) and find_root's ``xrtol``.  ``tanhsinh``: tanhsinh's ``rtol`` on every
        panel and find_root's ``xrtol``.  ``quad``: quad's ``epsrel`` and brentq's
        ``rtol`` (``rtol=None`` there means the library defaults — the naive baseline).
    scene : Scene, mapping or str, optional
        Effects to include (:mod:`lasmp.scene`).
    quadrature : {"gauss_legendre", "tanhsinh", "quad"}
        Method for the second network's integral (where α is uniform through the wall the
        first two use the closed form instead).  ``quad`` is the naive per-point loop of
        scipy.integrate.quad + scipy.optimize.brentq on the thesis's r-form integrands
        (the baseline).
    maxiter : int, optional
        Root-search iteration limit: Newton's (at most ``NEWTON_MAXITER``), and what is
        left of it for find_root (default: find_root's own).  Not used by ``quad``.
    program : sequence of mapping, optional
        Multi-stage programming ``[{"Rbar_i": m, "T": s}, ...]``, one light-made network per
        stage (:mod:`lasmp.inflation.program`); a stage leaving a key out takes the call's
        parameter; values may be arrays (they broadcast).  One stage is the thesis's model.
    nodes : int, optional
        Gauss–Legendre nodes per panel instead of those ``rtol`` implies (the integral is then
        taken over the material coordinate, :mod:`lasmp.inflation.material`).
    time_rtol : float, optional
        Tolerance of the depth integration of the coupled extinction (``attenuation: coupled``,
        :mod:`lasmp.inflation.coupled`; default ``rtol``).
    **params
        ``Ri, Ro, Rbar_i, mu1, mu2`` and those the scene's effects read (for the
        defaults: ``sigma0, A, power, T``; ``B`` and ``schedule`` for the kinetics), SI,
        scalars or broadcastable arrays; defaults: thesis Tables 2.1–2.3.

    Returns
    -------
    TemporaryRadiusResult
        Arrays of the broadcast parameter shape.
    """
    check_choice("quadrature", quadrature, QUADRATURES)
    if quadrature == "quad" and rtol is None:  # (the naive baseline at the libraries' defaults)
        maxiter, nodes, time_rtol = solver_settings(1e-10, maxiter, nodes, time_rtol)[1:]
    else:
        rtol, maxiter, nodes, time_rtol = solver_settings(rtol, maxiter, nodes, time_rtol)
    kw = dict(model=model, rtol=rtol, scene=scene, quadrature=quadrature, maxiter=maxiter, nodes=nodes,
              time_rtol=time_rtol)
    scenes = []

    def solve(q, prog, _):
        res = _temporary_radius_result(geometry, q, prog, **kw)
        scenes.append(res.scene)
        return res.fields()

    blocked = blocks.run(solve, params, program, check=lambda: check(geometry, model, scene, params,
                                                                     quadrature=quadrature, program=program))
    if blocked is None:
        return _temporary_radius_result(geometry, params, program, **kw)
    return TemporaryRadiusResult.from_flat(blocked[1], scenes[0], **blocked[0])


def _temporary_radius_result(geometry, params, program, *, model, rtol, scene, quadrature, maxiter, nodes, time_rtol):
    """:func:`temporary_radius_result` on one batch of points (all of them, or one block)."""
    if program is None and nodes is None:
        prob = set_up(geometry, model, scene, params, quadrature=quadrature)
        if not couples(prob):
            return prob.fx.solver(prob, rtol, maxiter)
    body = body_for(geometry, model, scene, params, program, quadrature)
    if couples(body.prob):
        from lasmp.inflation import coupled

        return coupled.temporary(body, rtol, maxiter, nodes, time_rtol)[0]
    return body.temporary(rtol, maxiter, nodes)


def couples(prob) -> bool:
    """Whether the problem's attenuation depends on α (``attenuation: coupled``, 1.24)."""
    return getattr(prob.fx.attenuation, "couples", False)


def body_for(geometry, model, scene, params, program, quadrature, shape=()):
    """The programmed body (:func:`lasmp.inflation.program.set_up_body`); only ``gauss_legendre`` integrates it."""
    from lasmp.inflation.program import set_up_body

    if quadrature != "gauss_legendre":
        raise ValueError(f"quadrature {quadrature!r} is not available with program=, nodes= or the coupled "
                         "extinction; allowed: 'gauss_legendre'")
    return set_up_body(geometry, model, scene, params, program, quadrature=quadrature, shape=shape)


def converged_or_nan(res, name: str, variant: str):
    """``res.x`` with NaN where the solve did not converge, and a RuntimeWarning saying how many and why."""
    return np.where(usable(res, name, variant, STATUS), res.x, np.nan)


def temporary_radius(geometry: str, *, model: str = "general", rtol: float = 1e-10, scene=None,
                     quadrature: str = "gauss_legendre", program=None, **params):
    """Inner radius [m] of the unloaded irradiated body: the root of ΔP(ri) = 0 (2.28, 2.52).

    Same arguments as :func:`temporary_radius_result`; returns only ``x``
    (an array of the broadcast parameter shape; 0-d for scalars).  Points that
    did not converge are NaN here, with a RuntimeWarning saying how many and
    why — use ``temporary_radius_result`` for their status.
    """
    res = temporary_radius_result(geometry, model=model, rtol=rtol, scene=scene, quadrature=quadrature,
                                  program=program, **params)
    return converged_or_nan(res, "temporary_radius", "temporary_radius_result")


def pressure_difference(geometry: str, ri, *, network: str = "total", model: str = "general", scene=None,
                        rtol: float = 1e-12, quadrature: str = "gauss_legendre", program=None, **params):
    """Pressure difference ΔP = Pi − Po [Pa] needed to hold the inner radius ``ri`` (2.27, 2.51).

    Parameters
    ----------
    geometry : {"cylinder", "ball"}
    ri : array_like
        Current inner radius [m] (in ``LENGTH_RANGE``, 1e-9 to 1e9 m, as the radii), broadcast with the
        parameters.
    network : {"total", "original", "second"}
        ΔP1 + ΔP2, the original network's ΔP1 (2.20, 2.44, closed form) or the
        second network's ΔP2 (2.26, 2.50).
    model, scene, **params
        As for :func:`temporary_radius_result`.
    rtol : float
        Tolerance of the second network's quadrature.
    quadrature : {"gauss_legendre", "tanhsinh"}
        The methods with an integrator of their own (not the per-point ``quad``).
    program : sequence of mapping, optional
        Multi-stage programming (as :func:`temporary_radius_result`); ``second`` is then Σ_j ΔP_j.

    Returns
    -------
    numpy.ndarray
        ΔP [Pa], shape of ``ri`` broadcast with the parameters.
    """
    check_choice("network", network, NETWORKS)
    check_choice("quadrature", quadrature, [q for q, m in METHODS.items() if m.integrator is not None])
    check_plain_arrays({"ri": ri, **params}, program)  # (before ri becomes a plain array below)
    ri = check_ri("ri", ri)
    rtol = check_tolerance("rtol", rtol)
    kw = dict(network=network, model=model, scene=scene, rtol=rtol, quadrature=quadrature)
    blocked = blocks.run(lambda q, prog, ex: {"dP": _pressure_difference(geometry, ex["ri"], q, prog, **kw)},
                         params, program, {"ri": ri},
                         check=lambda: check(geometry, model, scene, params, quadrature=quadrature,
                                             program=program))
    if blocked is None:
        return _pressure_difference(geometry, ri, params, program, **kw)
    return blocked[0]["dP"].reshape(blocked[1])


def _pressure_difference(geometry, ri, params, program, *, network, model, scene, rtol, quadrature):
    """:func:`pressure_difference` on one batch of points."""
    prob = set_up(geometry, model, scene, params, quadrature=quadrature, shape=ri.shape)
    second = None
    if program is not None or couples(prob):  # the body's networks, on panels in Z
        body = body_for(geometry, model, scene, params, program, quadrature, shape=ri.shape)
        prob = body.prob
        if network != "original":
            from lasmp.inflation import coupled

            second = (coupled.networks(body, rtol) if couples(prob)
                      else body.networks(rtol, body.breakpoints(rtol), body.field()))
    u = kinematics.displacement_ratio(prob.p["Ri"], np.broadcast_to(ri, prob.shape).reshape(-1))
    idx = np.arange(u.size)
    out = np.zeros(u.size)
    if network in ("total", "original"):
        out += prob.original_pressure(u, idx)
    if network in ("total", "second"):
        out += (second or prob.second_network(rtol)).pressure(u, idx)
    return out.reshape(prob.shape)


def alpha_profile(geometry: str, depth, *, model: str = "general", scene=None, **params):
    """Extent α of the second network against normalised depth d (2.29, 2.53).

    Parameters
    ----------
    geometry : {"cylinder", "ball"}
    depth : array_like
        d = (R̄ − R̄i)/(R̄o − R̄i) ∈ [0, 1] in the irradiation configuration.
    model, scene, **params
        As for :func:`temporary_radius_result`.

    Returns
    -------
    numpy.ndarray
        α, shape of ``depth`` broadcast with the parameters.
    """
    check_plain_arrays({"depth": depth, **params})  # (before depth becomes a plain array below)
    d = check_range("depth", depth, lower=0.0, upper=1.0)
    blocked = blocks.run(lambda q, _, ex: {"alpha": _alpha_profile(geometry, ex["depth"], model, scene, q)}, params,
                         extra={"depth": d}, check=lambda: check(geometry, model, scene, params))
    if blocked is None:
        return _alpha_profile(geometry, d, model, scene, params)
    return blocked[0]["alpha"].reshape(blocked[1])


def _alpha_profile(geometry, d, model, scene, params):
    """:func:`alpha_profile` on one batch of points."""
    prob = set_up(geometry, model, scene, params, shape=d.shape)
    p = prob.p
    if couples(prob):  # α and the light evolved together: the depth integration of lasmp.inflation.coupled
        from lasmp.inflation import coupled

        body = body_for(geometry, model, scene, params, None, "gauss_legendre", shape=d.shape)
        return coupled.alpha_profile(body, np.broadcast_to(d, prob.shape).reshape(-1)).reshape(prob.shape)
    Rbar = p["Rbar_i"] + np.broadcast_to(d, prob.shape).reshape(-1) * p["wall"]
    return prob.alpha(Rbar, np.arange(Rbar.size)).reshape(prob.shape)

"""Origami patterns: one module per pattern, each registered in :data:`PATTERNS`.

The thesis's four (§4.2–4.5, Table 4.1 materials): :func:`bird`, :func:`beelze`,
:func:`beelze_n`, :func:`kresling`; and any module added to this package.  Every
pattern is a function returning an :class:`~lasmp.origami.problem.OrigamiProblem`,
built by :class:`~lasmp.origami.builder.PatternBuilder`; all geometry, material and
load parameters are keywords so sweeps can vary them.  Node numbers are 0-based (the
thesis's node k is node k − 1 here); angles in the arguments are in degrees as in the
thesis, internally everything is SI/rad.

A new pattern is one module here (docs/architecture.md, "Extending lasmp: a new
pattern")::

    from lasmp.origami.builder import Materials, PatternBuilder
    from lasmp.origami.patterns import pattern

    @pattern(Materials(mu=1e9, KF=1.0, Kstar=2.0))
    def my_sheet(*, width=0.1, initial_step=0.1, **options):
        b = PatternBuilder.registered("my_sheet", initial_step=initial_step, **options)
        s = b.structure(nodes, panels, supports)
        return b.problem(s, loads=(...), response=..., parameters={"width": width})

``PATTERNS[name]`` is a :class:`Pattern` (its name, builder function and default
materials), so the pipeline can list the patterns and their defaults without running
them; ``patterns.<name>(**kw)`` calls the builder.

All modules are imported when this package is: each pattern function is published
as an attribute of the package under its own name, which is also its module's name
(``patterns.bird`` is the function, not the module ``patterns/bird.py``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from lasmp.registry import Registry


@dataclass(frozen=True)
class Pattern:
    """A registered pattern.

    Attributes
    ----------
    name : str
        Its name (``"bird"``), also the attribute of :mod:`lasmp.origami.patterns`.
    build : callable
        ``build(**keywords)`` → :class:`~lasmp.origami.problem.OrigamiProblem`.
    materials : lasmp.origami.builder.Materials
        Its default materials (μ, KF, K*, A, θ1, θ2).
    """

    name: str
    build: Callable
    materials: object

    def __call__(self, **keywords):
        return self.build(**keywords)


#: name → Pattern
PATTERNS: Registry[Pattern] = Registry(what="pattern", package="lasmp.origami.patterns",
                                       order=("bird", "beelze", "beelze_n", "kresling"))


def pattern(materials, name: str | None = None):
    """Decorator: register a pattern function with its default ``materials``
    (name: the function's)."""

    def register(build):
        PATTERNS.register(Pattern(name or build.__name__, build, materials))
        return build

    return register


PATTERNS.names()  # import the pattern modules: each registers itself
for _name in PATTERNS:  # the functions shadow their modules' names
    globals()[_name] = PATTERNS[_name].build
del _name

__all__ = ["PATTERNS", "Pattern", "pattern", *PATTERNS]

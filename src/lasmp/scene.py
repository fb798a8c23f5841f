"""Scenes: which effects a computation includes (docs/architecture.md, "Effects").

A scene is a validated mapping of effect options, modelled on PyBaMM's model options.
Unknown option names get a "did you mean …" error, invalid values the list of allowed
ones.  The solvers are assembled from exactly the effects a scene names (for inflation:
:func:`lasmp.inflation.assemble.effects`), and the parameters of inactive effects are never
asked for.

Each option is one effect family; its allowed values are the members registered in that
family's registry, so a new member (a module in the family's package) is a new value here
without an edit:

``light_source``   :data:`lasmp.light.SOURCES` — ``central`` (the geometry's own source: a
                   line source on the cylinder's axis, a point source at the ball's centre),
                   ``line`` (cylinder only), ``point`` (ball only), ``none`` (dark: α ≡ 0).
``attenuation``    :data:`lasmp.light.ATTENUATIONS` — ``beer_lambert`` (1.15, homogeneous
                   σ0), ``none`` (transparent).
``photochemistry`` :data:`lasmp.photochem.LAWS` — ``closed_form`` (2.5), ``kinetics``
                   (1.22, with cleavage and an irradiation schedule), ``saturated`` (α = 1,
                   the "simple" model), ``uniform`` (α = α0 given, an optically thin body),
                   ``none`` (no network: the null member the dark scene maps to), and any
                   law added to :mod:`lasmp.photochem`.
``recovery_light`` inflation, recovery by cleaving light (:func:`lasmp.inflation.recovered_radius`):
                   ``temporary`` (the light field computed once, in the temporary shape),
                   ``current`` (the light follows the body as it recovers).
``light_reactive`` origami: which element families react to light — one of ``folds``,
                   ``bars``, ``bending`` or a list of them (``["folds", "bars"]``); a
                   single family is stored as its name, several as a tuple in this
                   order (``("folds", "bars")``), so a scene compares, hashes and
                   serialises the same however the list was written.

The first value listed is the default.  Named scenes: ``general`` (all defaults, the
thesis's general solution) and ``simple`` (``photochemistry: saturated``, the thesis's
simple solution); the solvers' ``model=`` keyword is an alias of ``scene=`` for these two.

Scenes are immutable, hashable and comparable (equal options ⇔ equal scenes),
and serialise to a plain dict / JSON for provenance::

    >>> s = Scene({"attenuation": "none"})
    >>> Scene.from_json(s.to_json()) == s
    True
"""

from __future__ import annotations

import json
from collections.abc import Iterator, Mapping
from dataclasses import dataclass

from lasmp.params.checks import suggest


@dataclass(frozen=True)
class Option:
    """One scene option: an effect family and its allowed values.

    Attributes
    ----------
    name : str
        The option's name in a scene.
    registry : str
        ``"module:attribute"`` of the family's :class:`~lasmp.registry.Registry` (loaded on
        first use), or ``""`` for a fixed tuple of ``values``.
    values : tuple of str
        The allowed values when there is no registry.
    not_supported : tuple of str
        Values that are part of the vocabulary but have no implementation yet.
    multiple : bool
        The option takes a list of its values too (``light_reactive``).
    """

    name: str
    registry: str = ""
    values: tuple[str, ...] = ()
    not_supported: tuple[str, ...] = ()
    multiple: bool = False

    def allowed(self) -> tuple[str, ...]:
        if not self.registry:
            return self.values
        import importlib

        module, attribute = self.registry.split(":")
        return tuple(getattr(importlib.import_module(module), attribute))


#: the scene options, in the order they are listed; each value list starts with its default
_OPTIONS = (
    Option("light_source", registry="lasmp.light:SOURCES"),
    Option("attenuation", registry="lasmp.light:ATTENUATIONS"),
    Option("photochemistry", registry="lasmp.photochem:LAWS"),
    Option("recovery_light", values=("temporary", "current")),
    Option("light_reactive", values=("folds", "bars", "bending"), multiple=True),
)


class _Options(Mapping):
    """option name → allowed values (read from the registries on use)."""

    def __getitem__(self, name: str) -> tuple[str, ...]:
        for option in _OPTIONS:
            if option.name == name:
                return option.allowed()
        raise KeyError(name)

    def __iter__(self) -> Iterator[str]:
        return iter(o.name for o in _OPTIONS)

    def __len__(self) -> int:
        return len(_OPTIONS)


#: option name → allowed values; the first value is the default.
OPTIONS: Mapping[str, tuple[str, ...]] = _Options()

#: values that are part of the vocabulary but have no implementation yet.
NOT_SUPPORTED: dict[str, tuple[str, ...]] = {o.name: o.not_supported for o in _OPTIONS if o.not_supported}
#: options that take a list of their values (stored as a tuple in the order of the allowed values)
MULTIPLE: tuple[str, ...] = tuple(o.name for o in _OPTIONS if o.multiple)


def as_values(name: str, value) -> tuple[str, ...]:
    """The value(s) of option ``name`` as a tuple (``"folds"`` → ``("folds",)``)."""
    return (value,) if isinstance(value, str) else tuple(value)


def _canonical_list(name: str, value, allowed):
    """A list-valued option's value: checked, its single member as a str, several as a tuple in
    the order of ``allowed`` (ValueError naming the option, the value and what is allowed)."""
    if isinstance(value, (list, tuple)):
        values = list(value)
        if not values:
            raise ValueError(f"scene option {name!r} = {value!r} is empty; give one or more of "
                             f"{', '.join(repr(v) for v in allowed)}")
        for v in values:
            if not isinstance(v, str) or v not in allowed:
                raise ValueError(f"scene option {name!r}: {v!r} is not allowed{suggest(str(v), allowed)}; "
                                 f"allowed values: {', '.join(repr(a) for a in allowed)} (or a list of them)")
        if len(set(values)) != len(values):
            raise ValueError(f"scene option {name!r} = {value!r} repeats a value")
        ordered = tuple(v for v in allowed if v in values)
        return ordered[0] if len(ordered) == 1 else ordered
    return value


def defaults() -> dict[str, str]:
    """Option name → default value."""
    return {name: values[0] for name, values in OPTIONS.items()}


#: the thesis's two solutions, as named scenes.
NAMED: dict[str, dict[str, str]] = {
    "general": {},
    "simple": {"photochemistry": "saturated"},
}


class Scene(Mapping):
    """A validated, immutable set of effect options.

    Parameters
    ----------
    options : mapping of str to str, optional
        Option name → value; missing options take their defaults (see module docstring).

    Raises
    ------
    ValueError
        For an unknown option name (with a "did you mean" suggestion), a value
        that is not allowed (listing the allowed ones) or a value that is not
        supported yet.
    """

    __slots__ = ("_options",)

    def __init__(self, options: Mapping[str, str] | None = None):
        if options is not None and not isinstance(options, Mapping):
            raise ValueError(f"scene options {options!r} are not a mapping of option names to values")
        options = dict(options or {})
        for name, value in options.items():
            if name not in OPTIONS:
                raise ValueError(
                    f"unknown scene option {name!r}{suggest(name, OPTIONS)}; "
                    f"known options: {', '.join(repr(o) for o in OPTIONS)}"
                )
            allowed = OPTIONS[name]
            if name in MULTIPLE:
                value = options[name] = _canonical_list(name, value, allowed)
            if name in MULTIPLE and isinstance(value, tuple):
                continue
            if not isinstance(value, str) or value not in allowed:
                raise ValueError(
                    f"scene option {name!r} = {value!r} is not allowed{suggest(value, allowed)}; "
                    f"allowed values: {', '.join(repr(v) for v in allowed)}"
                )
            if value in NOT_SUPPORTED.get(name, ()):
                supported = [v for v in allowed if v not in NOT_SUPPORTED[name]]
                raise ValueError(
                    f"scene option {name!r} = {value!r} is not supported yet; "
                    f"supported values: {', '.join(repr(v) for v in supported)}"
                )
        self._options = {**defaults(), **options}

    # --- Mapping protocol
    def __getitem__(self, name: str) -> str:
        return self._options[name]

    def __iter__(self):
        return iter(self._options)

    def __len__(self) -> int:
        return len(self._options)

    def __getattr__(self, name: str) -> str:
        if name.startswith("_"):
            raise AttributeError(name)
        try:
            return self._options[name]
        except KeyError:
            raise AttributeError(name) from None

    # --- identity
    def __eq__(self, other) -> bool:
        return isinstance(other, Scene) and self._options == other._options

    def __hash__(self) -> int:
        return hash(tuple(sorted(self._options.items())))

    def __repr__(self) -> str:
        base = defaults()
        changed = {k: v for k, v in self._options.items() if v != base[k]}
        return f"Scene({changed!r})"

    @property
    def name(self) -> str:
        """The named scene this equals (``"general"``, ``"simple"``), else a compact label."""
        for name, opts in NAMED.items():
            if self == Scene(opts):
                return name
        base = defaults()
        return ",".join(f"{k}={'+'.join(as_values(k, v))}" for k, v in self._options.items() if v != base[k])

    # --- construction and serialisation
    @classmethod
    def named(cls, name: str) -> Scene:
        """One of the named scenes (``"general"``, ``"simple"``)."""
        if name not in NAMED:
            raise ValueError(
                f"unknown scene {name!r}{suggest(name, NAMED)}; named scenes: {', '.join(repr(n) for n in NAMED)}"
            )
        return cls(NAMED[name])

    @classmethod
    def coerce(cls, scene) -> Scene:
        """A Scene from a Scene, a mapping of options, a scene name or a JSON object string."""
        if isinstance(scene, Scene):
            return scene
        if isinstance(scene, str):
            return cls.from_json(scene) if scene.lstrip().startswith("{") else cls.named(scene)
        if isinstance(scene, Mapping):
            return cls(scene)
        raise ValueError(f"scene {scene!r} is not a Scene, a mapping of options or a scene name")

    def to_dict(self) -> dict[str, str]:
        """All options (defaults included) as a plain dict."""
        return dict(self._options)

    def to_json(self) -> str:
        """JSON object with sorted keys: stable text for provenance attrs and hashing."""
        return json.dumps(self._options, sort_keys=True)

    @classmethod
    def from_json(cls, text: str) -> Scene:
        try:
            options = json.loads(text)
        except json.JSONDecodeError as error:
            raise ValueError(f"scene {text!r:.80} is not valid JSON ({error}); give a mapping of scene options, "
                             "its JSON text or a named scene") from None
        if not isinstance(options, dict):
            raise ValueError(f"scene {text!r:.80}: expected a JSON object of scene options")
        return cls(options)

    def replace(self, **options: str) -> Scene:
        """A copy with some options changed."""
        return Scene({**self._options, **options})


def scene_for_model(model: str) -> Scene:
    """The named scene that a solver's ``model=`` stands for (``model`` is an alias of ``scene``)."""
    if not isinstance(model, str) or model not in NAMED:  # (a mapping is unhashable: scene= takes one)
        raise ValueError(
            f"model {model!r} is not allowed{suggest(model, NAMED)}; allowed values: "
            f"{', '.join(repr(n) for n in NAMED)}"
        )
    return Scene.named(model)


def resolve(model: str = "general", scene=None) -> Scene:
    """The scene of a solver call from its ``model=`` and ``scene=`` keywords (give one of them)."""
    if scene is None:
        return scene_for_model(model)
    if model != "general":
        raise ValueError(f"give either model= ({model!r}) or scene=, not both")
    return Scene.coerce(scene)

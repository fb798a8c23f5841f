"""Registries: the named plug-ins of one kind, each found in its own module.

lasmp grows by adding modules, not by editing lists (docs/architecture.md, "Extending lasmp").
Every family of plug-ins — photochemistry laws, light sources, attenuations, geometries,
origami patterns, study kinds — is a :class:`Registry`: a read-only mapping from a name to
the object registered under it.  A registry may name a *package*: on first use every module
of that package is imported, and each registers what it defines with the decorator
:meth:`Registry.register`.  A new law is then one new module in the package, with nothing to
edit elsewhere.

Lookups of an unknown name raise the project's usual error::

    ValueError: photochemistry 'kinetic' is not allowed (did you mean 'kinetics'?);
    allowed values: 'closed_form', 'kinetics', 'saturated'

Discovery imports only the package's own modules; they keep heavy imports (scipy's solvers,
matplotlib, mpmath) inside functions, so that a registry is cheap to load (the Snakefile
loads several at parse time).
"""

from __future__ import annotations

import importlib
import pkgutil
from collections.abc import Callable, Iterator, Mapping
from typing import Generic, TypeVar

from lasmp.params.checks import suggest

T = TypeVar("T")


class Registry(Mapping, Generic[T]):
    """Named plug-ins of one kind.

    Parameters
    ----------
    what : str
        What a member is, for messages (``"photochemistry"``, ``"study kind"``).
    package : str, optional
        Dotted name of the package whose modules register the members; imported on
        first use (modules whose name starts with ``_`` are skipped).
    order : sequence of str, optional
        Names listed first, in this order (e.g. the default first); the others follow
        in the order they were registered.
    """

    def __init__(self, what: str, package: str | None = None, order=()):
        self.what = what
        self.package = package
        self.order = tuple(order)
        self._members: dict[str, T] = {}
        self._loaded = package is None
        self._loading = False

    # -- registration ---------------------------------------------------------------------
    def register(self, obj: T | None = None, *, name: str | None = None):
        """Register ``obj`` under ``name`` (default: ``obj.name``); usable as a decorator.

        Raises
        ------
        ValueError
            If the name is taken by another object.
        """

        def add(member: T) -> T:
            key = name if name is not None else getattr(member, "name")
            if not isinstance(key, str) or not key:
                raise ValueError(f"a {self.what} needs a non-empty name; got {key!r}")
            old = self._members.get(key)
            if old is not None and old is not member:
                raise ValueError(f"{self.what} {key!r} is registered twice ({old!r} and {member!r})")
            self._members[key] = member
            return member

        return add if obj is None else add(obj)

    def _load(self) -> None:
        if self._loaded or self._loading:
            return
        self._loading = True
        try:
            package = importlib.import_module(self.package)
            for info in sorted(pkgutil.iter_modules(package.__path__), key=lambda m: m.name):
                if not info.name.startswith("_"):
                    importlib.import_module(f"{self.package}.{info.name}")
            self._loaded = True
        finally:
            self._loading = False

    # -- Mapping protocol -----------------------------------------------------------------
    def names(self) -> tuple[str, ...]:
        """Member names: ``order`` first, then in registration order."""
        self._load()
        first = [n for n in self.order if n in self._members]
        return tuple(first + [n for n in self._members if n not in first])

    def __iter__(self) -> Iterator[str]:
        return iter(self.names())

    def __len__(self) -> int:
        self._load()
        return len(self._members)

    def __contains__(self, name) -> bool:
        self._load()
        try:
            return name in self._members
        except TypeError:  # an unhashable value (a list, a mapping) names no member
            return False

    def __getitem__(self, name: str) -> T:
        self._load()
        try:
            return self._members[name]
        except (KeyError, TypeError):
            raise ValueError(self.not_allowed(name)) from None

    def not_allowed(self, name, label: str | None = None) -> str:
        """The message for a name that is not registered."""
        names = self.names()
        return (f"{label or self.what} {name!r} is not allowed{suggest(name, names)}; "
                f"allowed values: {', '.join(repr(n) for n in names)}")

    def check(self, name, label: str | None = None) -> str:
        """``name`` if it is registered, else the :meth:`not_allowed` ValueError."""
        if name not in self:
            raise ValueError(self.not_allowed(name, label))
        return name

    def select(self, predicate: Callable[[T], bool]) -> tuple[str, ...]:
        """Names of the members for which ``predicate(member)`` holds."""
        return tuple(n for n in self.names() if predicate(self._members[n]))

    def __repr__(self) -> str:
        return f"Registry({self.what!r}: {', '.join(self.names())})"

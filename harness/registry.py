"""Named method registries: the YAML names a method, the code looks it up here.

Each stage owns its registries (pairing policies in :mod:`harness.frames`, estimators,
association and fusion in :mod:`harness.localize`); this module only provides the type.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any

from harness.errors import ConfigError

__all__ = ["Registry"]


class Registry:
    """A mapping from method names to callables, filled by a decorator.

    Parameters
    ----------
    name : str
        What the registry holds, used in error messages (e.g. ``"pairing policy"``).

    Examples
    --------
    >>> POLICIES = Registry("pairing policy")
    >>> @POLICIES.register("nearest")
    ... def nearest(x):
    ...     return x
    >>> POLICIES.get("nearest") is nearest
    True
    """

    def __init__(self, name: str) -> None:
        self.name = name
        self._items: dict[str, Callable[..., Any]] = {}

    def register(self, name: str) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
        """Decorator registering a callable under `name`; a duplicate name is an error."""
        if not isinstance(name, str) or not name:
            raise ValueError(f"{self.name} name must be a non-empty string, got {name!r}")

        def decorator(fn: Callable[..., Any]) -> Callable[..., Any]:
            if name in self._items:
                raise ValueError(f"{self.name} {name!r} is already registered")
            self._items[name] = fn
            return fn

        return decorator

    def get(self, name: str) -> Callable[..., Any]:
        """The callable registered as `name`.

        Raises
        ------
        ConfigError
            If `name` is unknown; the message lists the known names.
        """
        try:
            return self._items[name]
        except (KeyError, TypeError):
            raise ConfigError(
                f"unknown {self.name} {name!r}; known: {', '.join(self.names()) or '(none)'}"
            ) from None

    def names(self) -> tuple[str, ...]:
        """Registered names, sorted."""
        return tuple(sorted(self._items))

    def __contains__(self, name: object) -> bool:
        return name in self._items

    def __iter__(self) -> Iterator[str]:
        return iter(self.names())

    def __len__(self) -> int:
        return len(self._items)

    def __repr__(self) -> str:
        return f"Registry({self.name!r}, names={list(self.names())})"

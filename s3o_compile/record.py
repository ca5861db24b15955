"""Frozen records: what `@dataclass(frozen=True)` gives the stage-boundary classes, without
importing `dataclasses` on the start-up path of `s3o solve`.

`dataclasses` imports `inspect` (and `ast`, `dis`, `tokenize` behind it), and every frozen
dataclass compiles half a dozen methods with `exec` when its module is imported: measured
together at about 70 M instructions of `s3o solve`'s own start-up (callgrind; the raw
`python -m clingo` on a restaurant partition is 196 M in all). A `Record` subclass gets the
same behaviour from generic methods: the constructor (positional or keyword, defaults,
`field(default_factory=...)`, `__post_init__`), equality and hash over the fields in order,
the dataclass repr, `__match_args__`, frozenness (an `AttributeError`, as
`dataclasses.FrozenInstanceError` is). `__dataclass_fields__` is built by `dataclasses` itself
on first access, so `dataclasses.replace`, `fields`, `asdict` and `is_dataclass` keep
working for the callers that import it; mypy sees a dataclass (PEP 681 `dataclass_transform`).
"""

from __future__ import annotations

from collections.abc import Callable
from operator import attrgetter
from typing import TYPE_CHECKING, Any, ClassVar, TypeVar, dataclass_transform

if TYPE_CHECKING:
    from dataclasses import Field

T = TypeVar("T")
_MISSING: Any = object()
_VALUES: dict[type, Callable[[Any], tuple[Any, ...]]] = {}  # record class -> its fields as a tuple


class _Factory:
    __slots__ = ("make",)

    def __init__(self, make: Callable[[], Any]) -> None:
        self.make = make


def field(*, default_factory: Callable[[], T]) -> T:
    """A field whose default is made per instance, as `dataclasses.field(default_factory=...)`."""
    return _Factory(default_factory)  # type: ignore[return-value]


class FrozenRecordError(AttributeError):
    """Assignment to a field of a frozen record."""


class _DataclassFields:
    """`__dataclass_fields__` of a record, made by `dataclasses.make_dataclass` on first access
    (by then the caller has imported `dataclasses`), then stored on the class in its place."""

    def __get__(self, obj: object, owner: type[Record]) -> dict[str, Any]:
        import dataclasses

        spec: list[tuple[str, Any] | tuple[str, Any, Any]] = []
        for name in owner._record_fields:
            default = owner._record_defaults.get(name, _MISSING)
            if isinstance(default, _Factory):
                spec.append((name, Any, dataclasses.field(default_factory=default.make)))
            elif default is _MISSING:
                spec.append((name, Any))
            else:
                spec.append((name, Any, dataclasses.field(default=default)))
        twin: Any = dataclasses.make_dataclass(owner.__name__, spec, frozen=True)
        fields: dict[str, Any] = twin.__dataclass_fields__
        type.__setattr__(owner, "__dataclass_fields__", fields)
        type.__setattr__(owner, "__dataclass_params__", twin.__dataclass_params__)
        return fields


def _tuple_getter(names: tuple[str, ...]) -> Callable[[Any], tuple[Any, ...]]:
    if len(names) == 1:
        one = attrgetter(names[0])
        return lambda obj: (one(obj),)
    return attrgetter(*names) if names else (lambda obj: ())


@dataclass_transform(frozen_default=True, field_specifiers=(field,))
class Record:
    """Base of a frozen record; the fields are the subclass's annotations, in order."""

    __slots__ = ()
    _record_fields: ClassVar[tuple[str, ...]] = ()
    _record_defaults: ClassVar[dict[str, Any]] = {}
    if TYPE_CHECKING:
        __dataclass_fields__: ClassVar[dict[str, Field[Any]]]

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        own = cls.__dict__.get("__annotations__", {})
        names = tuple(n for n, a in own.items() if not str(a).startswith(("ClassVar", "typing.ClassVar")))
        names = tuple(n for n in cls._record_fields if n not in names) + names
        defaults = dict(cls._record_defaults)
        for name in names:
            if name in cls.__dict__:
                defaults[name] = cls.__dict__[name]
                if isinstance(defaults[name], _Factory):
                    type.__delattr__(cls, name)
            elif defaults and name not in defaults:
                raise TypeError(f"{cls.__name__}: non-default field {name!r} follows a default field")
        cls._record_fields, cls._record_defaults = names, defaults
        _VALUES[cls] = _tuple_getter(names)
        type.__setattr__(cls, "__match_args__", names)
        type.__setattr__(cls, "__dataclass_fields__", _DataclassFields())

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        cls = type(self)
        names = cls._record_fields
        if len(args) > len(names):
            raise TypeError(f"{cls.__name__}() takes {len(names)} arguments but {len(args)} were given")
        values = self.__dict__
        for name, value in zip(names, args):
            values[name] = value
        for name in names[len(args) :]:
            if name in kwargs:
                values[name] = kwargs.pop(name)
                continue
            default = cls._record_defaults.get(name, _MISSING)
            if default is _MISSING:
                raise TypeError(f"{cls.__name__}() missing required argument: {name!r}")
            values[name] = default.make() if isinstance(default, _Factory) else default
        if kwargs:
            raise TypeError(f"{cls.__name__}() got unexpected or repeated arguments: {', '.join(sorted(kwargs))}")
        post = getattr(self, "__post_init__", None)
        if post is not None:
            post()

    def __repr__(self) -> str:
        inner = ", ".join(f"{n}={getattr(self, n)!r}" for n in self._record_fields)
        return f"{type(self).__qualname__}({inner})"

    def __eq__(self, other: object) -> bool:
        if other.__class__ is self.__class__:
            values = _VALUES[type(self)]
            return bool(values(self) == values(other))
        return NotImplemented

    def __hash__(self) -> int:
        return hash(_VALUES[type(self)](self))

    def __setattr__(self, name: str, value: Any) -> None:
        raise FrozenRecordError(f"cannot assign to field {name!r}")

    def __delattr__(self, name: str) -> None:
        raise FrozenRecordError(f"cannot delete field {name!r}")

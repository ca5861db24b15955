"""The one shared name map from scene ids to PDDL- and ASP-safe symbols, and back.

PDDL names are case-insensitive and may hold `-`; ASP constants must start with a lower-case
letter and may not hold `-`. Both files therefore use the same symbols, `[a-z][a-z0-9_]*`,
with a kind prefix (`l_` for locations, `o_` for items) that keeps them clear of every
reserved word of either language. Ids that fold to the same symbol (`Cup-1`, `cup_1`) are
told apart by a numeric suffix given in sorted id order, so the map is deterministic and
bijective; `names.json` records it so that plans map back to the scene's own ids.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from typing import Any

from s3o_compile.record import Record

FORMAT = "s3o-names/1"
PREFIX = {"location": "l_", "item": "o_"}
SYMBOL = re.compile(r"[a-z][a-z0-9_]*\Z")
# Reserved words of PDDL 3.1 and of clingo's input language, checked as a safety net.
RESERVED = frozenset(
    "and or not imply exists forall when either object number define domain problem "
    "requirements types constants predicates functions action parameters precondition effect "
    "objects init goal metric minimize maximize increase decrease assign scale-up scale-down "
    "total-cost total-time at over start end always sometime within preference "
    "inf sup count sum min max minimise maximise show program external const include "
    "heuristic project edge theory false true".split()
)


def fold(text: str) -> str:
    """Lower-case `text` and replace every character outside `[a-z0-9_]` with `_`."""
    return re.sub(r"[^a-z0-9_]", "_", text.lower())


def safe_symbol(text: str, prefix: str = "d_") -> str:
    """A single safe symbol for a free-standing name (the domain name): folded, prefixed
    when it would not start with a letter or is reserved."""
    s = fold(text)
    if not SYMBOL.match(s) or s in RESERVED:
        s = prefix + s
    return s


def _assign(ids: Iterable[str], prefix: str) -> dict[str, str]:
    ids = sorted(set(ids))
    base = {i: prefix + fold(i) for i in ids}
    groups: dict[str, list[str]] = {}
    for i in ids:
        groups.setdefault(base[i], []).append(i)
    taken = set(base.values())
    out: dict[str, str] = {}
    for sym, members in sorted(groups.items()):
        out[members[0]] = sym  # the smallest id keeps the plain symbol
        n = 1
        for i in members[1:]:
            n += 1
            while f"{sym}_{n}" in taken:
                n += 1
            out[i] = f"{sym}_{n}"
            taken.add(out[i])
    return out


class NameMap(Record):
    """Scene id <-> symbol, per kind (`location`, `item`)."""

    locations: tuple[tuple[str, str], ...]
    items: tuple[tuple[str, str], ...]

    @classmethod
    def build(cls, locations: Iterable[str], items: Iterable[str]) -> NameMap:
        loc = _assign(locations, PREFIX["location"])
        itm = _assign(items, PREFIX["item"])
        nm = cls(tuple(sorted(loc.items())), tuple(sorted(itm.items())))
        nm.check()
        return nm

    @classmethod
    def for_task(cls, task: Any) -> NameMap:
        return cls.build(task.locations, task.goal)

    def check(self) -> None:
        """Raise ValueError unless the map is injective and every symbol is safe."""
        symbols = [s for _, s in self.locations] + [s for _, s in self.items]
        if len(set(symbols)) != len(symbols):
            raise ValueError("name map is not injective")
        for s in symbols:
            if not SYMBOL.match(s) or s in RESERVED:
                raise ValueError(f"unsafe symbol {s!r}")

    def loc(self, scene_id: str) -> str:
        return dict(self.locations)[scene_id]

    def item(self, scene_id: str) -> str:
        return dict(self.items)[scene_id]

    def scene_id(self, symbol: str) -> str:
        """The scene id of a symbol of either kind (symbols are case-insensitive in PDDL)."""
        return self.reverse()[symbol.lower()]

    def reverse(self) -> dict[str, str]:
        return {s: i for i, s in self.locations + self.items}

    def to_json(self) -> dict[str, Any]:
        return {
            "format": FORMAT,
            "locations": dict(self.locations),
            "items": dict(self.items),
            "symbols": {
                s: {"kind": k, "id": i}
                for k, pairs in (("location", self.locations), ("item", self.items))
                for i, s in pairs
            },
        }

    @classmethod
    def from_json(cls, d: Any) -> NameMap:
        """The map of a `names.json` document; ValueError naming the bad field otherwise."""
        if not isinstance(d, dict):
            raise ValueError(f"expected an object with format {FORMAT!r}, got {type(d).__name__}")
        if d.get("format") != FORMAT:
            raise ValueError(f"format: expected {FORMAT!r}, got {d.get('format')!r}")
        tables = []
        for key in ("locations", "items"):
            table = d.get(key)
            if not isinstance(table, dict) or not all(
                isinstance(k, str) and isinstance(v, str) for k, v in table.items()
            ):
                raise ValueError(f"{key}: expected an object mapping scene ids to symbols")
            tables.append(tuple(sorted(table.items())))
        nm = cls(tables[0], tables[1])
        nm.check()
        return nm

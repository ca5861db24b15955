"""Tidy goals of a symbolic task: place goals, a bin with a capacity, a drop-off.

A collect-only task (the paper's "pick up every dish into an unlimited bin") is a visit
order. Place goals and a capacity make it a pickup-and-delivery problem: an object to be
placed is carried in the gripper, which holds one object, so its `pick` is followed by its
`place` with nothing picked in between; collected objects fill the bin, which holds
`capacity` of them and is emptied at the drop-off by `unload` (with the gripper empty).

Every plan of this class is therefore a sequence of *events*, each with the location where
it starts and the one where it ends:

- `collect(o)`: at o's location;
- `deliver(o)`: `pick(o)` at o's location, then (after a goto if the target lies in another
  location) `place(o)` at the target's location;

with an optional `unload` at the drop-off between two events. Consecutive events at one
location need no goto, and a leg between locations costs the shortest-path closure of the
travel matrix (`travel.closure`), so the sequence determines the plan and its cost:
this is what the ASP encoding chooses and what the reference search enumerates.
"""

from __future__ import annotations

from typing import Any

from s3o_compile.record import Record

COLLECT, DELIVER = "collect", "deliver"


class TidyGoals(Record):
    """What a tidy task adds to a visit-and-pick task, in the scene's own ids.

    `places` maps each object to be placed to the location holding its target (its pick
    location is in the task's `placement`, like every goal object's); the other goal
    objects are collected. `capacity` is None for an unlimited bin; `drop_off` is the
    location whose region serves the drop-off table (None when there is no drop-off).
    """

    places: tuple[tuple[str, str], ...] = ()
    capacity: int | None = None
    drop_off: str | None = None

    def __post_init__(self) -> None:
        if self.capacity is not None and self.capacity < 1:
            raise ValueError("capacity must be at least 1")

    @property
    def placed(self) -> frozenset[str]:
        return frozenset(o for o, _ in self.places)

    def target_of(self, object_id: str) -> str:
        return dict(self.places)[object_id]

    def to_json(self) -> dict[str, Any]:
        return {"places": [list(p) for p in self.places], "capacity": self.capacity, "drop_off": self.drop_off}

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> TidyGoals:
        cap = d.get("capacity")
        return cls(
            places=tuple((str(o), str(l)) for o, l in d.get("places", ())),
            capacity=None if cap is None else int(cap),
            drop_off=d.get("drop_off"),
        )


class Event(Record):
    """One node of the event sequence: `kind` collect or deliver, its object, and the
    locations where it starts (the pick) and ends (the pick for collect, the place for deliver)."""

    kind: str
    obj: str
    entry: str
    exit: str

    @property
    def fills_bin(self) -> bool:
        return self.kind == COLLECT

    @property
    def manipulations(self) -> int:
        return 1 if self.kind == COLLECT else 2


def events(placement: tuple[tuple[str, str], ...], goals: TidyGoals) -> tuple[Event, ...]:
    """The events of a task, in placement order (the task's goal order)."""
    out = []
    for obj, loc in placement:
        if obj in goals.placed:
            out.append(Event(DELIVER, obj, loc, goals.target_of(obj)))
        else:
            out.append(Event(COLLECT, obj, loc, loc))
    return tuple(out)


def needs_unload(placement: tuple[tuple[str, str], ...], goals: TidyGoals) -> bool:
    """True when the bin cannot hold every collect goal at once."""
    n_collect = sum(1 for o, _ in placement if o not in goals.placed)
    return goals.capacity is not None and goals.capacity < n_collect


def leg_walk(task: Any, frm: str, to: str) -> list[tuple[str, str]]:
    """The gotos of the cheapest walk frm -> to over the travel matrix (none when frm == to)."""
    from s3o_compile import travel  # numpy-only; kept lazy so this module stays light

    if frm == to:
        return []
    index = {l: i for i, l in enumerate(task.locations)}
    _, nxt = travel.closure(task.travel)
    hops = travel.path(nxt, index[frm], index[to])
    return [(task.locations[a], task.locations[b]) for a, b in zip(hops, hops[1:])]


def event_steps(task: Any, goals: TidyGoals, order: list[Event], unload_before: set[int]) -> list[tuple[str, ...]]:
    """The plan of an event sequence: `order` in execution order, `unload_before` the indices
    of the events preceded by an unload at the drop-off. Steps as (action, *args)."""
    steps: list[tuple[str, ...]] = []
    here = task.start
    for k, event in enumerate(order):
        if k in unload_before:
            if goals.drop_off is None:
                raise ValueError("an unload needs a drop-off")
            steps += [("goto", a, b) for a, b in leg_walk(task, here, goals.drop_off)]
            steps.append(("unload", goals.drop_off))
            here = goals.drop_off
        steps += [("goto", a, b) for a, b in leg_walk(task, here, event.entry)]
        if event.kind == COLLECT:
            steps.append(("collect", event.obj, event.entry))
        else:
            steps.append(("pick", event.obj, event.entry))
            steps += [("goto", a, b) for a, b in leg_walk(task, event.entry, event.exit)]
            steps.append(("place", event.obj, event.exit))
        here = event.exit
    return steps

"""Tidy-task manipulation in the executor: collect into the bin, pick into the gripper, place
on the target's table, unload the bin at the drop-off.

The rules are the scene format's (and `s3o_compile.task`'s plan replay): the gripper holds
one object and nothing is picked or collected while it is full; the bin holds
`robot.capacity` objects; `unload` (gripper empty) empties the bin onto the drop-off table.
A pick or collect that breaks a rule is *refused* (an event, no arm motion, no time); a place
is an IK of the arm to the target point (`DartWorld.place`: arm and carried object
collision-checked), then the object is released onto the table top and counts as placed when
it rests on the target's table within `robot.place_tolerance` of the target (its distance is
recorded either way). After an unreachable goal every manipulation up to the next goto is
`skipped`; so is the place of an object whose pick failed. In a tidy run a `pickup` step is
a `collect`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from shapely.geometry import Point
from shapely.ops import nearest_points

from s3o_compile.errors import InputError
from s3o_compile.scene import Scene, Table
from s3o_compile.scene.model import PlaceGoal

if TYPE_CHECKING:
    from s3o_exec.executor import Executor, Step, _State
    from s3o_exec.trace import TraceData

TIDY_ACTIONS = ("collect", "pick", "place", "unload")
REFUSALS = ("gripper full", "bin full")
DROP_MARGIN = 0.05  # m: the bin is emptied this far inside the edge of the drop-off table's top


def is_tidy(scene: Scene, steps: Sequence[Step]) -> bool:
    """A tidy run: the scene has tidy goals or the plan uses a tidy action."""
    return scene.is_tidy or any(s.action in TIDY_ACTIONS for s in steps)


def parse_step(raw: dict[str, Any], where: str, scene: Scene) -> dict[str, Any]:
    """The fields of a tidy plan step (`collect`/`pick`/`place` {object}, `unload`); InputError
    naming the field when the scene cannot run it."""
    action = raw["action"]
    location = raw.get("location")
    fields: dict[str, Any] = {"action": action, "location": location if isinstance(location, str) else None}
    if action == "unload":
        if scene.drop_off is None:
            raise InputError(f"{where}.action: unload needs a drop_off table in the scene")
        return fields
    oid = raw.get("object")
    if not isinstance(oid, str):
        raise InputError(f"{where}.object: expected an object id")
    if oid not in {o.id for o in scene.objects}:
        raise InputError(f"{where}.object: no object {oid!r} in the scene")
    placed = {g.object for g in scene.places}
    if action == "collect" and oid in placed:
        raise InputError(f"{where}.object: {oid!r} has a place goal (goal.place): pick and place it")
    if action in ("pick", "place") and oid not in placed:
        raise InputError(f"{where}.object: {oid!r} has no place goal (goal.place): {action} needs one")
    return fields | {"object": oid}


def manipulate(ex: Executor, st: _State, step: Step, trace: TraceData, i: int) -> bool:
    """Run one manipulation step of a tidy run; True on success."""
    if step.action == "unload":
        return _unload(ex, st, i)
    assert step.object is not None
    if step.action == "place":
        return _place(ex, st, step.object, trace, i)
    return _take(ex, st, "pick" if step.action == "pick" else "collect", step.object, trace, i)


def skip(ex: Executor, st: _State, step: Step, i: int) -> None:
    """A manipulation after an unreachable goal: not attempted."""
    action = "collect" if step.action == "pickup" else step.action
    event: dict[str, Any] = {"t": st.time, "step": i, "event": action}
    if step.object is not None:
        oid = step.object
        event["object"] = oid
        if oid in st.collected or oid in st.place_error:
            return
        if action == "place" and ex.world.gripped != oid:
            st.events.append(event | {"ok": False, "reason": "skipped", "note": "not held"})
            return
        st.failed[oid] = "skipped"
        st.skipped.append(oid)
    st.events.append(event | {"ok": False, "reason": "skipped"})


def _take(ex: Executor, st: _State, action: str, oid: str, trace: TraceData, i: int) -> bool:
    """`collect` (into the bin) or `pick` (into the gripper) of `oid`."""
    world, capacity = ex.world, ex.scene.robot.capacity
    event: dict[str, Any] = {"t": st.time, "step": i, "event": action, "object": oid}
    if oid in st.collected or oid == world.gripped or oid in st.place_error:
        st.events.append(event | {"ok": True, "note": "already placed" if oid in st.place_error else "already held"})
        return True
    refusal = None
    if world.gripped is not None:
        refusal = "gripper full"
    elif action == "collect" and capacity is not None and len(st.in_bin) >= capacity:
        refusal = "bin full"
    if refusal is not None:
        st.failed[oid] = refusal
        st.events.append(event | {"ok": False, "reason": refusal})
        return False
    outcome = world.pick(oid, st.pose)
    st.time += ex.pick_time(oid, st.pose)
    if outcome.ok:
        if action == "collect":
            world.attach(oid)
            st.collected.append(oid)
            st.in_bin.append(oid)
        else:
            world.grip(oid)
        st.failed.pop(oid, None)
    else:
        st.failed[oid] = str(outcome.reason)
    world.retract()
    trace.picks.append((oid, st.pose[:2], outcome.ok))
    event.update(t=st.time, ok=outcome.ok)
    if not outcome.ok:
        event["reason"] = outcome.reason
    if action == "collect":
        event["bin"] = len(st.in_bin)
    st.events.append(event)
    return outcome.ok


def _place(ex: Executor, st: _State, oid: str, trace: TraceData, i: int) -> bool:
    world, scene = ex.world, ex.scene
    event: dict[str, Any] = {"t": st.time, "step": i, "event": "place", "object": oid}
    if world.gripped != oid:
        if oid in st.place_error:
            st.events.append(event | {"ok": True, "note": "already placed"})
            return True
        if oid in st.failed:  # its pick failed, was refused or skipped: nothing to place
            st.events.append(event | {"ok": False, "reason": "skipped", "note": "not held"})
        else:
            st.failed[oid] = "not held"
            st.events.append(event | {"ok": False, "reason": "not held"})
        return False
    goal = place_goal(scene, oid)
    table = scene.table(goal.table)
    outcome = world.place(goal.at, table.height, st.pose)
    st.time += _arm_time(ex, "place", goal.at, table.height, st.pose)
    within = False
    event["t"] = st.time
    if outcome.ok:
        x, y = world.release(table.height)
        error = math.hypot(x - goal.at[0], y - goal.at[1])
        within = error <= scene.robot.place_tolerance and table.footprint().covers(Point(x, y))
        st.place_error[oid] = error
        if within:
            st.placed.append(oid)
        st.failed.pop(oid, None)
        event.update(ok=True, error_m=error, within=within)
    else:
        st.failed[oid] = str(outcome.reason)
        event.update(ok=False, reason=outcome.reason)
    world.retract()
    trace.places.append((oid, st.pose[:2], goal.at, within))
    st.events.append(event)
    return within


def _unload(ex: Executor, st: _State, i: int) -> bool:
    world, scene = ex.world, ex.scene
    event: dict[str, Any] = {"t": st.time, "step": i, "event": "unload"}
    if world.gripped is not None:
        st.events.append(event | {"ok": False, "reason": "gripper full"})
        return False
    assert scene.drop_off is not None
    table = scene.table(scene.drop_off)
    point = drop_point(table, st.pose[:2])
    world.set_base(*st.pose)
    outcome = world.reach(point, table.height)
    st.time += _arm_time(ex, "unload", point, table.height, st.pose)
    event["t"] = st.time
    if outcome.ok:
        objects = world.unload(point, table.height)
        st.in_bin.clear()
        st.unloaded.extend(objects)
        event.update(ok=True, objects=objects)
    else:
        event.update(ok=False, reason=outcome.reason)
    world.retract()
    st.events.append(event)
    return outcome.ok


def _arm_time(
    ex: Executor, kind: str, xy: tuple[float, float], table_h: float, base: tuple[float, float, float]
) -> float:
    prof = ex.profile
    if prof.kinematic:
        return prof.manipulation_time_s if ex.config.manipulation_time_s is None else ex.config.manipulation_time_s
    timing = prof.place_time if kind == "place" else prof.unload_time
    return timing(ex.world.model, base, xy, table_h)


def place_goal(scene: Scene, oid: str) -> PlaceGoal:
    return next(g for g in scene.places if g.object == oid)


def drop_point(table: Table, base_xy: tuple[float, float]) -> tuple[float, float]:
    """The point of the drop-off table's top nearest the base, `DROP_MARGIN` inside its edge
    (its centre when the top is narrower than twice the margin)."""
    foot = table.footprint()
    inner = foot.buffer(-DROP_MARGIN)
    if inner.is_empty:
        return (float(table.center[0]), float(table.center[1]))
    p = nearest_points(inner, Point(base_xy))[0]
    return (float(p.x), float(p.y))


def outcomes(scene: Scene, st: _State, gripped: str | None) -> dict[str, str]:
    """The outcome of every goal object (`s3o_exec.result.GOAL_OUTCOMES`), sorted by id."""
    out: dict[str, str] = {}
    for oid in scene.goal:
        out[oid] = "collected" if oid in st.collected else _failure(st, oid)
    for g in scene.places:
        oid = g.object
        if oid in st.placed:
            out[oid] = "placed"
        elif oid in st.place_error:
            out[oid] = "misplaced"
        elif oid in st.failed:
            out[oid] = _failure(st, oid)
        else:
            out[oid] = "held" if oid == gripped else "unplanned"
    return {k: out[k] for k in sorted(out)}


def _failure(st: _State, oid: str) -> str:
    reason = st.failed.get(oid)
    if reason is None:
        return "unplanned"
    if reason == "skipped":
        return "skipped"
    return "refused" if reason in REFUSALS else "failed"


def result_fields(scene: Scene, st: _State, gripped: str | None) -> dict[str, Any]:
    """The tidy keys of the result and the completion that counts every goal."""
    goals = outcomes(scene, st, gripped)
    done = sum(1 for v in goals.values() if v in ("collected", "placed"))
    return {
        "completion": done / len(goals) if goals else 1.0,
        "success": done == len(goals),
        "placed": tuple(st.placed),
        "goals": goals,
        "place_error_m": {k: st.place_error[k] for k in sorted(st.place_error)},
    }

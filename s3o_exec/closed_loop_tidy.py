"""Closed-loop re-grounding of the rest of a tidy plan (collect, pick, place, unload).

Called by `ClosedLoop.replan` for tidy scenes, after a failed or refused manipulation, an
unreachable goal (its manipulations were skipped) or a blocked next pose. The rest of the
task is rebuilt from what the robot holds now, then re-grounded like a collect-only task
(`s3o_ground.replan.reground` over `Visit`s with their manipulations; a place is scored at
its `place:<object>` site):

1. the object in the gripper, if any, is placed first at its target's location (nothing
   else can be picked while the gripper is full);
2. a missed unload (failed or skipped with objects in the bin) is redone at the drop-off's
   location; it earns nothing itself, so it is never dropped for its utility;
3. every failed, refused or skipped object is retried once per re-grounding, at most
   `retries` times: a collect at its location, a delivery as its pick then its place;
   a retry whose own expected utility (its visits' gotos, Fea^m-weighted rewards and
   manipulation costs) is not positive is given up;
4. then the plan's remaining visits, without what is done, held or already retried (a place
   is kept only when its object will be in the gripper).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from s3o_compile.errors import InputError
from s3o_compile.statespace.sites import drop_off_site, place_site
from s3o_compile.task import Step as Symbolic

if TYPE_CHECKING:
    from s3o_exec.closed_loop import ClosedLoop
    from s3o_exec.executor import Executor, Step, _State

UNLOAD = ""  # the retry key of a missed unload (object ids are never empty)
Chunk = tuple[str, list[tuple[str, list[tuple[str, str | None]]]]]  # (retry key, [(location, [(action, object)])])


def replan_tidy(
    loop: ClosedLoop, executor: Executor, st: _State, remaining: list[Step], retry: list[str], reason: str, step: int
) -> list[Step]:
    from s3o_exec.executor import Step as Grounded
    from s3o_ground.replan import reground
    from s3o_ground.sequence import Visit

    scene, world = loop.ctx.scene, executor.world
    where = loop._location  # site id -> symbolic location of the plan's state space
    held = world.gripped
    done = set(st.collected) | set(st.place_error)
    placed_goals = {g.object for g in scene.places}

    def allowed(key: str) -> bool:
        return loop.attempts.get(key, 0) < loop.retries

    chunks: list[Chunk] = []
    scheduled: set[str] = set()
    if held is not None and allowed(held) and place_site(held) in where:
        chunks.append((held, [(where[place_site(held)], [("place", held)])]))
        scheduled.add(held)
    drop = where.get(drop_off_site(scene.drop_off)) if scene.drop_off is not None else None
    if UNLOAD in retry and st.in_bin and drop is not None and allowed(UNLOAD):
        chunks.append((UNLOAD, [(drop, [("unload", None)])]))
    for oid in dict.fromkeys(o for o in retry if o):
        if oid in done or oid in scheduled or oid == held or oid not in where or not allowed(oid):
            continue
        if oid in placed_goals:
            pick_at, place_at = where[oid], where[place_site(oid)]
            if pick_at == place_at:
                chunks.append((oid, [(pick_at, [("pick", oid), ("place", oid)])]))
            else:
                chunks.append((oid, [(pick_at, [("pick", oid)]), (place_at, [("place", oid)])]))
        else:
            chunks.append((oid, [(where[oid], [("collect", oid)])]))
        scheduled.add(oid)

    kept: list[tuple[str, list[tuple[str, str | None]]]] = []
    will_hold = {held} if held is not None else set()
    for s in remaining:
        if s.action == "goto":
            if s.location is None:
                raise InputError("steps: closed loop needs every goto's symbolic location ('to', as in s3o-plan/1)")
            kept.append((s.location, []))
            continue
        if not kept:
            continue
        obj = s.object
        action = "collect" if s.action == "pickup" else s.action
        if action == "unload":
            kept[-1][1].append(("unload", None))
        elif obj is None or obj in done or obj in scheduled:
            continue
        elif action == "collect":
            kept[-1][1].append(("collect", obj))
        elif action == "pick" and obj != held:
            kept[-1][1].append(("pick", obj))
            will_hold.add(obj)
        elif action == "place" and obj in will_hold:
            kept[-1][1].append(("place", obj))
    kept = [(loc, ms) for loc, ms in kept if ms]

    todo = [v for _, vs in chunks for v in vs] + kept
    if not todo:
        return []

    def visit(loc: str, ms: list[tuple[str, str | None]]) -> Any:
        sym = tuple(Symbolic("unload", (loc,)) if o is None else Symbolic(a, (o, loc)) for a, o in ms)
        return Visit(loc, tuple(o for a, o in ms if o is not None), sym)

    ss = np.random.SeedSequence(loop.seed, spawn_key=(st.regrounds,))
    r = reground(
        loop.ctx,
        loop.rank,
        [visit(loc, ms) for loc, ms in todo],
        st.pose[:2],
        executor.known_map,
        int(ss.generate_state(1)[0]),
        loop.generations(),
    )
    charged = loop.charge(st)
    p, speed = scene.params, scene.robot.speed
    steps: list[Step] = []
    tried: list[str] = []
    dropped: list[str] = []
    i = 0
    for key, vs in chunks + [("", [v]) for v in kept]:
        first, i = i, i + len(vs)
        is_retry = first < sum(len(c[1]) for c in chunks)
        if is_retry:
            loop.attempts[key] = loop.attempts.get(key, 0) + 1
            manipulations = sum(len(ms) for _, ms in vs)
            utility = sum(r.visit_utility(j, speed, p.gamma, p.delta, p.lam) for j in range(first, i))
            # visit_utility charges delta per scored manipulation; an unload costs delta too
            utility -= p.delta * (manipulations - sum(len(r.feasibility[j]) for j in range(first, i)))
            if key != UNLOAD and utility <= 0:
                dropped.append(key)
                loop.attempts[key] = loop.retries
                continue
            tried.append(key)
        for (loc, ms), pose in zip(vs, r.poses[first:i]):
            steps.append(Grounded("goto", pose=pose, location=loc))
            steps += [Grounded(a, object=o, location=loc) for a, o in ms]
    loop.record(st, step, reason, charged, [k if k else "unload" for k in tried], steps, dropped)
    return steps

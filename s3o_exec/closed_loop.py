"""Closed-loop execution: re-ground the rest of the task when execution deviates from the plan.

The executor calls `ClosedLoop.replan` after a failed goto (`goal unreachable`) or a failed
pick (once the visit's other pickups are done), and when a newly sensed chair covers the
next planned pose on the robot's map. The rest of the task keeps its symbolic order and its
compiled state space (`GroundingContext`, no recompilation); `s3o_ground.replan.reground`
gives every remaining location a new pose by CMA-ES from where the robot stands, on the map
it has now. A failed object is retried first, from a new pose of its location, at most
`retries` times and only while the retry's own expected utility (Eq. 2-3: λ·Fea^m − δ for
its pickups minus its goto's len/v + γ) is positive.

Planning time: the CMA-ES runs `generations()` generations, the number that fits the
`budget_s` at `SECONDS_PER_GENERATION` (measured by `python -m benchmarks exec`), and the
robot's clock is charged that modelled time, not the wall clock, so results stay
byte-identical for the same seed; the benchmark reports the wall clock beside it.

Tidy scenes (place goals, capacity, drop-off) are re-grounded by `closed_loop_tidy`: the held
object is placed first, a missed unload redone, failed objects retried as collects or as
pick-then-place, under the same retry and utility rules.
"""

from __future__ import annotations

import argparse
import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from s3o_compile.errors import InputError
from s3o_exec.executor import Step
from s3o_exec.profile import DEFAULT_PROFILE, PROFILES

if TYPE_CHECKING:
    from s3o_exec.executor import Executor, _State
    from s3o_ground.context import GroundingContext

DEFAULT_BUDGET_S = 1.0
DEFAULT_RETRIES = 2
# Wall seconds of one GROP* generation (population 10) of a re-grounding, including its
# share of the new map's geodesic queries: benchmarks/bench_exec.py measures it (2 cores).
SECONDS_PER_GENERATION = 0.05


@dataclass
class ClosedLoop:
    """The re-grounding policy of one execution (make a new one per run: it counts retries)."""

    ctx: GroundingContext
    rank: int
    seed: int
    budget_s: float = DEFAULT_BUDGET_S
    retries: int = DEFAULT_RETRIES
    attempts: dict[str, int] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self._location = {o: loc.id for loc in self.ctx.space(self.rank).partition.locations for o in loc.objects}

    def generations(self) -> int:
        cap = self.ctx.scene.params.generations
        return max(1, min(cap, int(math.floor(self.budget_s / SECONDS_PER_GENERATION + 1e-9))))

    def charged_s(self) -> float:
        return self.generations() * SECONDS_PER_GENERATION

    def replan(
        self, executor: Executor, st: _State, remaining: list[Step], retry: list[str], reason: str, step: int
    ) -> list[Step]:
        from s3o_ground.replan import reground

        if self.ctx.scene.is_tidy:
            from s3o_exec.closed_loop_tidy import replan_tidy

            return replan_tidy(self, executor, st, remaining, retry, reason, step)
        visits: list[tuple[str, list[str]]] = []
        for s in remaining:
            if s.action == "goto":
                if s.location is None:
                    raise InputError("steps: closed loop needs every goto's symbolic location ('to', as in s3o-plan/1)")
                visits.append((s.location, []))
            elif visits and s.object not in st.collected:
                visits[-1][1].append(str(s.object))
        again = [
            o
            for o in dict.fromkeys(retry)
            if o not in st.collected and o in self._location and self.attempts.get(o, 0) < self.retries
        ]
        retry_visits: list[tuple[str, list[str]]] = []
        for o in again:  # one visit per location of the failed objects, before the rest
            loc = self._location[o]
            for v in retry_visits:
                if v[0] == loc:
                    v[1].append(o)
                    break
            else:
                retry_visits.append((loc, [o]))
        todo = [(loc, objs) for loc, objs in retry_visits + visits if objs]
        if not todo:
            return []
        ss = np.random.SeedSequence(self.seed, spawn_key=(st.regrounds,))
        r = reground(
            self.ctx, self.rank, todo, st.pose[:2], executor.known_map, int(ss.generate_state(1)[0]), self.generations()
        )
        charged = self.charge(st)
        p, speed = self.ctx.scene.params, self.ctx.scene.robot.speed
        dropped: list[str] = []
        steps: list[Step] = []
        for i, ((loc, objs), pose) in enumerate(zip(todo, r.poses)):
            if i < len(retry_visits):
                for o in objs:
                    self.attempts[o] = self.attempts.get(o, 0) + 1
                if r.visit_utility(i, speed, p.gamma, p.delta, p.lam) <= 0:
                    dropped += objs
                    for o in objs:
                        self.attempts[o] = self.retries
                    continue
            steps.append(Step("goto", pose=pose, location=loc))
            steps += [Step("pickup", object=o, location=loc) for o in objs]
        self.record(st, step, reason, charged, [o for o in again if o not in dropped], steps, dropped)
        return steps

    def charge(self, st: _State) -> float:
        """Charge one re-grounding's modelled planning time on the robot's clock."""
        charged = self.charged_s()
        st.time += charged
        st.planning_time += charged
        st.regrounds += 1
        return charged

    def record(
        self,
        st: _State,
        step: int,
        reason: str,
        charged: float,
        retried: list[str],
        steps: list[Step],
        dropped: list[str],
    ) -> None:
        """The `reground` event: why, the planning time, what is retried, the new poses."""
        event: dict[str, Any] = {
            "t": st.time,
            "step": step,
            "event": "reground",
            "reason": reason,
            "planning_s": charged,
            "retry": retried,
            "poses": [list(s.pose) for s in steps if s.pose is not None],
        }
        if dropped:
            event["given_up"] = dropped
        st.events.append(event)


# -- command-line options shared by s3o-exec, s3o run and s3o eval -----------------------
def add_execution_arguments(parser: argparse.ArgumentParser) -> None:
    from s3o_compile.cli import types as T

    parser.add_argument(
        "--profile",
        choices=tuple(PROFILES),
        default=DEFAULT_PROFILE,
        help=f"robot time model (default {DEFAULT_PROFILE}; `s3o-exec --help` lists the parameters)",
    )
    parser.add_argument(
        "--closed-loop",
        action="store_true",
        help="re-ground the rest of the task after a failed goto or pick, or when a sensed chair blocks the next pose",
    )
    parser.add_argument(
        "--replan-budget",
        type=T.seconds(maximum=60.0),
        default=DEFAULT_BUDGET_S,
        help=f"closed loop: planning seconds per re-grounding, (0, 60] (default {DEFAULT_BUDGET_S:g})",
    )
    parser.add_argument(
        "--retries",
        type=T.count(minimum=0, maximum=100),
        default=DEFAULT_RETRIES,
        help=f"closed loop: pick retries per object, 0 to 100 (default {DEFAULT_RETRIES})",
    )

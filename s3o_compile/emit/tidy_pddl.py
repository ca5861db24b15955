"""PDDL writer for tidy tasks: pick, place, collect into a bin of bounded capacity, unload.

STRIPS with typing and action costs only, so Fast Downward's optimal configurations apply:
the bin's fill level is a chain of `level` objects (`lvl0 ... lvlC`, `(succ ?n ?m)`) instead
of a numeric fluent. Collect-only tasks without a capacity keep `emit.pddl`'s domain (their
files stay what they were); this writer is used as soon as a task has a place goal or a
capacity. Every manipulation costs delta; goto costs the travel matrix as before.
"""

from __future__ import annotations

from typing import Any

from s3o_compile.emit.header import comment, header_lines
from s3o_compile.emit.names import NameMap, safe_symbol
from s3o_compile.emit.pddl import TRAVEL_AND_GOTO, problem_name
from s3o_compile.tidy import TidyGoals


def _level(k: int) -> str:
    return f"lvl{k}"


def domain_pddl(task: Any, goals: TidyGoals, names: NameMap) -> str:
    """The domain: identical for every partition of a scene except its header."""
    cost = int(task.pickup_cost)
    bounded = goals.capacity is not None
    level_params = " ?n ?m - level" if bounded else ""
    level_pre = " (bin-level ?n) (succ ?n ?m)" if bounded else ""
    level_eff = " (not (bin-level ?n)) (bin-level ?m)" if bounded else ""
    types = "location item level" if bounded else "location item"
    level_preds = (
        "\n    (bin-level ?n - level)\n    (succ ?n ?m - level)\n    (empty-level ?n - level)\n    (drop-off ?l - location)"
        if bounded
        else ""
    )
    unload = (
        f"""
  (:action unload
    :parameters (?l - location ?n ?z - level)
    :precondition (and (robot-at ?l) (drop-off ?l) (hand-empty) (bin-level ?n) (empty-level ?z))
    :effect (and (not (bin-level ?n)) (bin-level ?z) (increase (total-cost) {cost})))"""
        if bounded
        else ""
    )
    body = f"""(define (domain {safe_symbol(task.domain_name)})
  (:requirements :strips :typing :action-costs)
  (:types {types})
  (:predicates
    (robot-at ?l - location)
    (at ?o - item ?l - location)
    (to-collect ?o - item)
    (to-place ?o - item)
    (target ?o - item ?l - location)
    (hand-empty)
    (holding ?o - item)
    (collected ?o - item)
    (placed ?o - item){level_preds})
{TRAVEL_AND_GOTO}  (:action collect
    :parameters (?o - item ?l - location{level_params})
    :precondition (and (robot-at ?l) (at ?o ?l) (to-collect ?o) (hand-empty){level_pre})
    :effect (and (not (at ?o ?l)) (collected ?o){level_eff} (increase (total-cost) {cost})))
  (:action pick
    :parameters (?o - item ?l - location)
    :precondition (and (robot-at ?l) (at ?o ?l) (to-place ?o) (hand-empty))
    :effect (and (not (at ?o ?l)) (not (hand-empty)) (holding ?o) (increase (total-cost) {cost})))
  (:action place
    :parameters (?o - item ?l - location)
    :precondition (and (robot-at ?l) (holding ?o) (target ?o ?l))
    :effect (and (not (holding ?o)) (hand-empty) (placed ?o) (increase (total-cost) {cost}))){unload})
"""
    return comment(header_lines(task, "PDDL domain (tidy)"), ";") + body


def problem_pddl(task: Any, goals: TidyGoals, names: NameMap) -> str:
    """Objects, placements, targets, bin levels, the travel matrix, the goal, the metric."""
    sym = {l: names.loc(l) for l in task.locations}
    index = {l: i for i, l in enumerate(task.locations)}
    placed = goals.placed
    items = sorted(names.item(o) for o in task.goal)
    init = [f"(robot-at {sym[task.start]})", "(hand-empty)"]
    init += sorted(f"(at {names.item(o)} {sym[l]})" for o, l in task.placement)
    init += sorted(f"({'to-place' if o in placed else 'to-collect'} {names.item(o)})" for o in task.goal)
    init += sorted(f"(target {names.item(o)} {sym[l]})" for o, l in goals.places)
    levels: list[str] = []
    if goals.capacity is not None:
        levels = [_level(k) for k in range(goals.capacity + 1)]
        init += ["(bin-level lvl0)", "(empty-level lvl0)"] + [f"(succ {a} {b})" for a, b in zip(levels, levels[1:])]
        if goals.drop_off is not None:
            init.append(f"(drop-off {sym[goals.drop_off]})")
    init += sorted(
        f"(= (travel {sym[a]} {sym[b]}) {int(task.travel[index[a]][index[b]])})"
        for a in task.locations
        for b in task.locations
    )
    init.append("(= (total-cost) 0)")
    lines = [f"(define (problem {problem_name(task)})", f"  (:domain {safe_symbol(task.domain_name)})", "  (:objects"]
    lines += [f"    {s} - location" for s in sorted(sym.values())] + [f"    {s} - item" for s in items]
    lines += [f"    {lv} - level" for lv in levels]
    lines += ["  )", "  (:init"] + [f"    {f}" for f in init] + ["  )"]
    goal = sorted(f"({'placed' if o in placed else 'collected'} {names.item(o)})" for o in task.goal)
    lines += [f"  (:goal (and {' '.join(goal)}))", "  (:metric minimize (total-cost)))"]
    return comment(header_lines(task, "PDDL problem (tidy)"), ";") + "\n".join(lines) + "\n"

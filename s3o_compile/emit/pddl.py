"""PDDL writer: `:strips :typing :action-costs` only, so that Fast Downward's translator,
unified-planning's PDDLReader and the AI-Planning `pddl` parser all read it.

The pickup cost is a literal in `(increase (total-cost) N)` (FD and UP accept constants
there; `pddl` needs `:numeric-fluents` added in memory for any cost, which FD rejects, so it
is never written). Without `:equality` goto(l, l) is a legal action, so every ordered pair,
self pairs included, gets a `travel` value.
"""

from __future__ import annotations

import re
from typing import Any

from s3o_compile.emit.header import comment, header_lines
from s3o_compile.emit.names import NameMap, safe_symbol

INDENT = "  "
# The travel functions and the goto action, shared by the collect and the tidy domain.
TRAVEL_AND_GOTO = """  (:functions
    (travel ?from ?to - location) - number
    (total-cost) - number)
  (:action goto
    :parameters (?from ?to - location)
    :precondition (robot-at ?from)
    :effect (and (not (robot-at ?from)) (robot-at ?to) (increase (total-cost) (travel ?from ?to))))
"""


def domain_pddl(task: Any, names: NameMap) -> str:
    """The domain file: identical for every partition of a scene except its header."""
    name = safe_symbol(task.domain_name)
    body = f"""(define (domain {name})
  (:requirements :strips :typing :action-costs)
  (:types location item)
  (:predicates
    (robot-at ?l - location)
    (at ?o - item ?l - location)
    (inhand ?o - item))
{TRAVEL_AND_GOTO}  (:action pickup
    :parameters (?o - item ?l - location)
    :precondition (and (robot-at ?l) (at ?o ?l))
    :effect (and (not (at ?o ?l)) (inhand ?o) (increase (total-cost) {int(task.pickup_cost)}))))
"""
    return comment(header_lines(task, "PDDL domain"), ";") + body


def restrict_gotos(domain: str, problem: str, forbidden: list[tuple[str, str]]) -> tuple[str, str]:
    """The collect domain and problem with goto limited to the legs not `forbidden` (PDDL
    symbols): a static `(leg ?from ?to)` precondition and one fact per allowed pair. Used at
    solve time by backends that have proven the forbidden legs unnecessary (`backends.prune`);
    the committed files are never restricted."""
    plain = "    :precondition (robot-at ?from)\n"
    if plain not in domain or "(:init\n" not in problem:
        raise ValueError("not a collect domain written by emit.pddl")
    domain = domain.replace(plain, "    :precondition (and (robot-at ?from) (leg ?from ?to))\n", 1)
    domain = domain.replace("    (inhand ?o - item))", "    (inhand ?o - item)\n    (leg ?from ?to - location))", 1)
    locs = re.findall(r"^    (\S+) - location$", problem, flags=re.MULTILINE)
    banned = set(forbidden)
    facts = "".join(f"    (leg {a} {b})\n" for a in locs for b in locs if a != b and (a, b) not in banned)
    return domain, problem.replace("(:init\n", "(:init\n" + facts, 1)


def problem_name(task: Any) -> str:
    return f"{safe_symbol(task.domain_name)}-k{int(task.rank)}"


def problem_pddl(task: Any, names: NameMap) -> str:
    """The problem file: objects, placements, the full travel matrix, the goal, the metric."""
    locs = sorted(names.loc(l) for l in task.locations)
    items = sorted(names.item(o) for o in task.goal)
    index = {l: i for i, l in enumerate(task.locations)}
    sym = {l: names.loc(l) for l in task.locations}
    init = [f"(robot-at {sym[task.start]})"]
    init += sorted(f"(at {names.item(o)} {sym[l]})" for o, l in task.placement)
    init += sorted(
        f"(= (travel {sym[a]} {sym[b]}) {int(task.travel[index[a]][index[b]])})"
        for a in task.locations
        for b in task.locations
    )
    init.append("(= (total-cost) 0)")
    lines = [f"(define (problem {problem_name(task)})", f"  (:domain {safe_symbol(task.domain_name)})", "  (:objects"]
    lines += [f"    {s} - location" for s in locs] + [f"    {s} - item" for s in items]
    lines += ["  )", "  (:init"] + [f"    {f}" for f in init] + ["  )"]
    goal = " ".join(f"(inhand {s})" for s in items)
    lines += [f"  (:goal (and {goal}))" if items else "  (:goal (and))", "  (:metric minimize (total-cost)))"]
    return comment(header_lines(task, "PDDL problem"), ";") + "\n".join(lines) + "\n"

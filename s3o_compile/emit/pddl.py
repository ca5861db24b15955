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
# The travel functions and the goto action.
TRAVEL_AND_GOTO = """  (:functions
    (travel ?from ?to - location) - number
    (total-cost) - number)
  (:action goto
    :parameters (?from ?to - location)
    :precondition (robot-at ?from)
    :effect (and (not (robot-at ?from)) (robot-at ?to) (increase (total-cost) (travel ?from ?to))))
"""


def domain_pddl(task: Any, names: NameMap) -> str:
    """The domain: identical for every partition of a scene except its header.

    A collect-only task has `pickup` into the bin (`inhand`). Place goals add the one-object
    gripper (`pick`, `place`, `hand-empty`; `pickup` only for collect goals and with the hand
    empty); a capacity adds the bin's fill level, a chain of `level` objects (`lvl0 ... lvlC`, C at most the number of collect goals,
    `(succ ?n ?m)`) instead of a numeric fluent so Fast Downward's optimal configurations apply,
    and `unload` at the drop-off. A place target occupied by another goal object (`task.after`)
    adds `(gone ?o)` (the object has left its spot: picked up or picked) and a third `place`
    argument, the object its target waits for: `(clears ?o ?b) (gone ?b)`, with `(clears o o)`
    for a target that waits for nothing (o is gone once held). STRIPS, so Fast Downward's
    LM-cut applies (a universal precondition becomes an axiom, which it refuses)."""
    cost = int(task.pickup_cost)
    gripper, bounded = bool(task.places), task.capacity is not None
    preds = ["(robot-at ?l - location)", "(at ?o - item ?l - location)", "(inhand ?o - item)"]
    params, pre, eff = "", "", ""
    hand = ""
    actions = []
    gone, waits, by = ("", "", "") if not task.after else (" (gone ?o)", " (clears ?o ?b) (gone ?b)", " ?b - item")
    if gripper:
        preds += ["(to-collect ?o - item)", "(to-place ?o - item)", "(target ?o - item ?l - location)"]
        preds += ["(hand-empty)", "(holding ?o - item)", "(placed ?o - item)"]
        preds += ["(gone ?o - item)", "(clears ?o ?b - item)"] if task.after else []
        pre, hand = " (to-collect ?o) (hand-empty)", " (hand-empty)"
        actions += [
            f"""  (:action pick
    :parameters (?o - item ?l - location)
    :precondition (and (robot-at ?l) (at ?o ?l) (to-place ?o) (hand-empty))
    :effect (and (not (at ?o ?l)) (not (hand-empty)) (holding ?o){gone} (increase (total-cost) {cost})))""",
            f"""  (:action place
    :parameters (?o - item ?l - location{by})
    :precondition (and (robot-at ?l) (holding ?o) (target ?o ?l){waits})
    :effect (and (not (holding ?o)) (hand-empty) (placed ?o) (increase (total-cost) {cost})))""",
        ]
    if bounded:
        preds += ["(bin-level ?n - level)", "(succ ?n ?m - level)", "(empty-level ?n - level)"]
        preds += ["(drop-off ?l - location)"]
        params, pre = " ?n ?m - level", pre + " (bin-level ?n) (succ ?n ?m)"
        eff = " (not (bin-level ?n)) (bin-level ?m)"
        actions.append(
            f"""  (:action unload
    :parameters (?l - location ?n ?z - level)
    :precondition (and (robot-at ?l) (drop-off ?l){hand} (bin-level ?n) (empty-level ?z))
    :effect (and (not (bin-level ?n)) (bin-level ?z) (increase (total-cost) {cost})))"""
        )
    pickup = f"""  (:action pickup
    :parameters (?o - item ?l - location{params})
    :precondition (and (robot-at ?l) (at ?o ?l){pre})
    :effect (and (not (at ?o ?l)) (inhand ?o){eff}{gone} (increase (total-cost) {cost})))"""
    predicates = "".join(f"\n    {p}" for p in preds)
    body = f"""(define (domain {safe_symbol(task.domain_name)})
  (:requirements :strips :typing :action-costs)
  (:types location item{" level" if bounded else ""})
  (:predicates{predicates})
{TRAVEL_AND_GOTO}{chr(10).join([pickup] + actions)})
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
    """Objects, placements, targets, bin levels, the full travel matrix, the goal, the metric."""
    loc, item = dict(names.locations), dict(names.items)
    sym = {l: loc[l] for l in task.locations}
    placed = task.placed
    items = sorted(item[o] for o in task.goal)
    init = [f"(robot-at {sym[task.start]})"] + (["(hand-empty)"] if task.places else [])
    init += sorted(f"(at {item[o]} {sym[l]})" for o, l in task.placement)
    if task.places:
        init += sorted(f"({'to-place' if o in placed else 'to-collect'} {item[o]})" for o in task.goal)
        init += sorted(f"(target {item[o]} {sym[l]})" for o, l in task.places)
        if task.after:
            waits = dict(task.after)
            init += sorted(f"(clears {item[o]} {item[waits.get(o, o)]})" for o in placed)
    levels: list[str] = []
    if task.capacity is not None:
        # a fill level beyond the number of collect goals is never reached: a capacity at or above
        # it is no limit, and the chain stops there (1,000,000 no longer writes a million objects)
        levels = [f"lvl{k}" for k in range(min(task.capacity, len(task.collected)) + 1)]
        init += ["(bin-level lvl0)", "(empty-level lvl0)"] + [f"(succ {a} {b})" for a, b in zip(levels, levels[1:])]
        if task.drop_off is not None:
            init.append(f"(drop-off {sym[task.drop_off]})")
    # every ordered pair's travel (~190,000 at 436 locations), in sorted order without sorting:
    # symbols are [a-z0-9_], all above " " and ")", so the lines sort as the pairs of symbols
    order = sorted(range(len(task.locations)), key=lambda i: sym[task.locations[i]])
    syms = [sym[task.locations[i]] for i in order]
    travel = []
    for a, i in zip(syms, order):
        row = [int(task.travel[i][j]) for j in order]
        travel.append("\n".join([f"    (= (travel {a} {b}) {v})" for b, v in zip(syms, row)]))
    lines = [f"(define (problem {problem_name(task)})", f"  (:domain {safe_symbol(task.domain_name)})", "  (:objects"]
    lines += [f"    {s} - location" for s in sorted(sym.values())] + [f"    {s} - item" for s in items]
    lines += [f"    {lv} - level" for lv in levels]
    lines += ["  )", "  (:init"] + [f"    {f}" for f in init] + [block for block in travel if block]
    lines += ["    (= (total-cost) 0)", "  )"]
    goal = " ".join(sorted(f"({'placed' if o in placed else 'inhand'} {names.item(o)})" for o in task.goal))
    lines += [f"  (:goal (and {goal}))" if goal else "  (:goal (and))", "  (:metric minimize (total-cost)))"]
    return comment(header_lines(task, "PDDL problem"), ";") + "\n".join(lines) + "\n"

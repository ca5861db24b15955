"""ASP writer: two horizon-free encodings, solved to optimality by `#minimize`, chosen by the task.

**Visit order** (a collect-only task: no place goals, no capacity).

`clingo domain.lp problem.lp` alone yields a cost-optimal plan. The encoding chooses the
order in which the goal locations are visited, each exactly once, as a Hamiltonian path from
the start (successor choice + reachability); this is exact because the leg costs are the
shortest-path closure of the travel matrix (`travel.closure`): when the matrix violates the
triangle inequality a leg is routed through other locations (`via/5` facts), and the plan
atoms expand it. Costs are written as regrets — cost(A,B) minus the cheapest way into B —
plus a constant lower bound, so core-guided optimisation (`--opt-strategy=usc`) starts
from a tight bound and only the non-zero regrets enter its cores.

Plan atoms: `visit(L,N)`, the N-th location visited (0 = the start); the plan is the gotos
of each leg (`via/5` where a leg is indirect) followed by the pickups of every object at L.
(Step-numbered `step(N, Action)` atoms were measured: they make grounding superlinear, 5 s at
40 locations, because the grounder cannot bound the step counter along cyclic successors.)

**Event sequence** (place goals or a capacity). A location may now be visited several times
(carry the apple away, unload, come back), so the visit order no longer covers the task.
Instead the encoding orders the task's *events* (`s3o_compile.task`): one `pickup` per collect
goal and one `deliver` (pick, carry, place) per place goal, as a Hamiltonian path from the
start. This is exact for the class: the gripper holds one object, so nothing is picked between
a pick and its place and the pair is one event; an unload needs the gripper empty, so it
happens between two events, which is the optional `unload(A,B)` on the edge A -> B;
consecutive events at one location need no goto, and every other leg is the shortest-path
closure of the travel matrix. Events between two unloads form a trip, and each trip picks up at
most `capacity` objects. Leg costs are regrets over the events plus the relaxation's bound, as
above; an unload adds its detour through the drop-off plus delta. Unlike the visit order,
clingo's default branch-and-bound (not `usc`) is the strategy that proves these tasks
(measured: usc finds no model within 40 s on 12 events). Plan atoms: `order(E,N)`, the N-th
event (the start is 0), and `unload(A,B)`.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from typing import Any

import numpy as np

from s3o_compile import travel
from s3o_compile.emit.header import comment, header_lines
from s3o_compile.emit.names import NameMap
from s3o_compile.task import PICKUP, Event, Step

VISIT_RULES = """\
% --- locations the plan must visit; objects lying at the start are picked first ---
target(L) :- at(O,L), not start(L).
node(L) :- start(L).
node(L) :- target(L).

% --- a Hamiltonian path from the start over the targets, ending anywhere ---
{ next(A,B) : node(A), A != B } = 1 :- target(B).
{ next(A,B) : target(B), A != B ; last(A) } = 1 :- node(A).
reach(S) :- start(S).
reach(B) :- reach(A), next(A,B).
:- target(L), not reach(L).

% --- cost = lower bound + regrets (reduced costs of the assignment relaxation) ---
#minimize { R,A,B : next(A,B), regret(A,B,R) }.
#minimize { R,A,end : last(A), end_regret(A,R) }.
#minimize { K,bound : bound(K) }.
#minimize { D,O,pick : at(O,_), pickup_cost(D) }.
#heuristic next(A,B) : regret(A,B,0). [1,true]

% --- the plan: visit(L,N) = L is the N-th location visited (the start is 0); a leg A->B
% is one goto(A,B), or the gotos via(A,B,I,X,Y) when it is routed through other locations;
% at each location every object lying there is picked up ---
ntargets(T) :- T = #count { L : target(L) }.
visit(S,0) :- start(S).
visit(B,N+1) :- visit(A,N), next(A,B), ntargets(T), N < T.
#show visit/2.
#defined via/5.
"""


EVENT_RULES = """\
% --- a Hamiltonian path from the start over every event, ending anywhere ---
node(s).
node(E) :- event(E).
{ next(A,B) : node(A), A != B } = 1 :- event(B).
{ next(A,B) : event(B), A != B ; last(A) } = 1 :- node(A).
reach(s).
reach(B) :- reach(A), next(A,B).
:- event(E), not reach(E).

% --- an optional unload at the drop-off between two events (the gripper is empty there) ---
{ unload(A,B) } :- next(A,B), unload_extra(A,B,_).

% --- the bin, by trips: the events between two unloads form a trip of at most C pickups
% (a cardinality constraint per trip propagates far better than a fill level along the path) ---
npickup(N) :- N = #count { E : pickup(E) }.
ntrips(N) :- npickup(N), unload_extra(_,_,_).
ntrips(1) :- not unload_extra(_,_,_).
tripn(1..N) :- ntrips(N).
1 { trip(E,T) : tripn(T) } 1 :- event(E).
trip(s,1).
:- next(A,B), not unload(A,B), trip(A,T), not trip(B,T).
:- next(A,B), unload(A,B), trip(A,T), not trip(B,T+1).
:- capacity(C), tripn(T), #count { E : trip(E,T), pickup(E) } > C.
% implied: at least ceil(N/C) - 1 unloads
:- capacity(C), npickup(N), N > C, #count { A,B : unload(A,B) } < (N + C - 1) / C - 1.

% --- pickups at one location are interchangeable: take consecutive ones in id order ---
:- next(A,B), pickup(A), pickup(B), exit(A,L), entry(B,L), A > B.

% --- cost = lower bound + regrets of the legs + unload detours + manipulations ---
#minimize { R,A,B : next(A,B), regret(A,B,R) }.
#minimize { R,A,end : last(A), end_regret(A,R) }.
% every plan makes at least ceil(N/C) - 1 unloads: their cheapest possible detour is charged up
% front and only the excess per unload is left to the search (the sum is unchanged), so
% branch-and-bound prunes before the unloads are chosen (measured: 12 pickups with capacity 3
% proven in 10-23 s instead of not within 40 s)
min_extra(M) :- M = #min { X,A,B : unload_extra(A,B,X) }, unload_extra(_,_,_).
umin(U) :- capacity(C), npickup(N), N > C, U = (N + C - 1) / C - 1.
umin(0) :- not umin_pos.
umin_pos :- capacity(C), npickup(N), N > C.
nunloads(K) :- K = #count { A,B : unload(A,B) }.
#minimize { X-M,A,B,unload : unload(A,B), unload_extra(A,B,X), min_extra(M) }.
#minimize { M*U,unload_floor : min_extra(M), umin(U) }.
#minimize { M,I,unload_more : min_extra(M), umin(U), nunloads(K), I = U+1..K }.
#minimize { K,bound : bound(K) }.
#minimize { D,E,manipulate : event(E), manipulation_cost(E,D) }.
#heuristic next(A,B) : regret(A,B,0). [1,true]
#heuristic unload(A,B) : unload_extra(A,B,_). [1,false]

% --- the plan: order(E,N) = E is the N-th event (the start is 0); the legs between events
% are the shortest walks of the travel matrix (via/5 where a leg is indirect) ---
nevents(T) :- T = #count { E : event(E) }.
order(s,0).
order(B,N+1) :- order(A,N), next(A,B), nevents(T), N < T.
#show order/2.
#show unload/2.
#defined via/5.
#defined capacity/1.
#defined unload_extra/3.
#defined pickup/1.
"""

# Only for tasks whose place targets are occupied by other goal objects (task.after): an event
# that places an object comes after the event that takes away the one standing on its target.
AFTER_RULES = """\
% --- after(A,B): A places its object where B's object stands, so B's event comes first ---
:- after(A,B), order(A,N), order(B,M), M > N.
"""


def domain_lp(task: Any) -> str:
    if task.collect_only:
        head = header_lines(task, "ASP domain (clingo 5)", ("run: clingo domain.lp problem.lp",))
        return comment(head, "%") + VISIT_RULES
    lines = ("run: clingo domain.lp problem.lp", "events: c(O) pick up O, d(O) deliver O (pick, carry, place)")
    rules = EVENT_RULES + (AFTER_RULES if task.after else "")
    return comment(header_lines(task, "ASP domain (events, clingo 5)", lines), "%") + rules


def problem_lp(task: Any, names: NameMap, closed: bool = False) -> str:
    """`closed`: the travel matrix is known to be its own closure (`travel.closure`)."""
    return visit_problem_lp(task, names, closed) if task.collect_only else event_problem_lp(task, names, closed)


def via_facts(task: Any, names: NameMap, nxt: np.ndarray, pairs: np.ndarray) -> tuple[list[str], int]:
    """`via/5` facts of the legs between location index pairs (`pairs` a boolean matrix:
    which legs count) that the cheapest walk routes through other locations, and how many
    legs that is. Only the indirect legs are walked (nxt[i, j] != j), so the usual direct
    matrix costs one array comparison."""
    loc = dict(names.locations)
    sym = [loc[l] for l in task.locations]
    vias, indirect = [], 0
    rows, cols = np.nonzero(pairs & (nxt != np.arange(len(nxt))))
    for i, j in zip(rows.tolist(), cols.tolist()):
        hops = travel.path(nxt, i, j)
        if len(hops) > 2:
            indirect += 1
            vias += [
                f"via({sym[i]},{sym[j]},{h + 1},{sym[a]},{sym[b]})." for h, (a, b) in enumerate(zip(hops, hops[1:]))
            ]
    return vias, indirect


def visit_problem_lp(task: Any, names: NameMap, closed: bool = False) -> str:
    """Facts: start, placements, leg costs (closure), via hops where a leg is indirect.

    The leg and regret facts (two per ordered pair of goal locations: ~380,000 at 436
    locations) are written in sorted order without sorting them: symbols are `[a-z0-9_]`,
    all above `,` and `)`, so `leg(A,B,C).` sorts as the pair (A, B), and `end_regret` <
    `leg` < `regret`; the pairs are walked in the order of the sorted symbols."""
    dist, nxt = travel.closure(task.travel, known_closed=closed)
    direct = bool((dist == np.array(task.travel)).all())
    loc, item = dict(names.locations), dict(names.items)
    sym = [loc[l] for l in task.locations]
    goal_locs = {l for _, l in task.placement} | {task.start}
    idx = [i for i, l in enumerate(task.locations) if l in goal_locs]  # start = index 0
    facts = [f"start({loc[task.start]}).", f"pickup_cost({int(task.pickup_cost)})."]
    facts += sorted(f"at({item[o]},{loc[l]})." for o, l in task.placement)
    table, end, bound = travel.regret_table(dist, idx, 0)
    order = sorted(range(len(idx)), key=lambda p: sym[idx[p]])  # positions in idx, by symbol
    syms = [sym[idx[p]] for p in order]
    at = np.asarray([idx[p] for p in order], dtype=np.int64)
    costs = dist[np.ix_(at, at)].tolist()
    regs = table[np.ix_(order, order)].tolist()  # -1: no leg (p == q, or into the start)
    ends = end[order].tolist()
    legs = ["\n".join(f"end_regret({a},{r})." for a, r in zip(syms, ends))]
    for a, crow, rrow in zip(syms, costs, regs):
        legs.append("\n".join([f"leg({a},{b},{c})." for b, c, r in zip(syms, crow, rrow) if r >= 0]))
    for a, rrow in zip(syms, regs):
        legs.append("\n".join([f"regret({a},{b},{r})." for b, r in zip(syms, rrow) if r >= 0]))
    pairs = np.zeros(dist.shape, dtype=bool)
    pairs[np.ix_(idx, idx)] = True
    pairs[:, 0] = False
    np.fill_diagonal(pairs, False)
    vias, indirect = via_facts(task, names, nxt, pairs)
    facts.append(f"bound({bound}).")
    note = (
        "travel satisfies the triangle inequality: every leg is one goto"
        if direct
        else f"travel violates the triangle inequality: {indirect} legs routed through other locations (via/5)"
    )
    head = comment(header_lines(task, "ASP problem (clingo 5)", (note,)), "%")
    return head + "\n".join(facts + [block for block in legs if block] + sorted(vias)) + "\n"


def event_term(event: Event, names: NameMap) -> str:
    return f"{'c' if event.kind == PICKUP else 'd'}({names.item(event.obj)})"


def leg_matrix(task: Any, closed: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """(leg, next hop): closure costs between locations, 0 on the diagonal (no goto needed)."""
    dist, nxt = travel.closure(task.travel, known_closed=closed)
    leg = dist.copy()
    np.fill_diagonal(leg, 0)
    return leg, nxt


def event_problem_lp(task: Any, names: NameMap, closed: bool = False) -> str:
    """Facts: the events with their locations and costs, regrets, unload detours, capacity."""
    leg, nxt = leg_matrix(task, closed)
    index = {l: i for i, l in enumerate(task.locations)}
    evs = task.events
    terms = ["s"] + [event_term(e, names) for e in evs]
    exits = [index[task.start]] + [index[e.exit] for e in evs]
    entries = [index[task.start]] + [index[e.entry] for e in evs]
    n = len(terms)
    node_cost = np.array([[leg[exits[a], entries[b]] for b in range(n)] for a in range(n)], dtype=np.int64)
    edge, end, bound = travel.regrets(node_cost, list(range(n)), 0)
    delta = int(task.pickup_cost)
    facts = []
    for e, term in zip(evs, terms[1:]):
        facts.append(f"event({term}).")
        if e.kind == PICKUP:
            facts.append(f"pickup({term}).")
        facts.append(f"entry({term},{names.loc(e.entry)}).")
        facts.append(f"exit({term},{names.loc(e.exit)}).")
        facts.append(f"manipulation_cost({term},{e.manipulations * delta + int(leg[index[e.entry], index[e.exit]])}).")
    by_obj = {e.obj: term for e, term in zip(evs, terms[1:])}
    facts += sorted(f"after({by_obj[a]},{by_obj[b]})." for a, b in task.after)
    regrets = [f"regret({terms[a]},{terms[b]},{r})." for (a, b), r in edge.items()]
    regrets += [f"end_regret({terms[a]},{r})." for a, r in end.items()]
    unloads = []
    if task.capacity is not None:
        facts.append(f"capacity({task.capacity}).")
        if task.drop_off is not None and task.needs_unload:
            drop = index[task.drop_off]
            for a in range(n):
                for b in range(1, n):
                    if a != b:
                        extra = leg[exits[a], drop] + leg[drop, entries[b]] + delta - node_cost[a, b]
                        unloads.append(f"unload_extra({terms[a]},{terms[b]},{int(extra)}).")
    facts.append(f"bound({bound}).")
    vias, _ = via_facts(task, names, nxt, ~np.eye(len(task.locations), dtype=bool))
    note = f"{len(evs)} events, capacity {task.capacity}, drop-off {task.drop_off}"
    head = comment(header_lines(task, "ASP problem (events, clingo 5)", (note,)), "%")
    return head + "\n".join(facts + sorted(regrets) + sorted(unloads) + sorted(vias)) + "\n"


_ORDER = re.compile(r"order\(((?:[cd]\([a-z0-9_]+\))|s),(\d+)\)")
_UNLOAD = re.compile(r"unload\(((?:[cd]\([a-z0-9_]+\))|s),([cd]\([a-z0-9_]+\))\)")


def model_steps(task: Any, names: NameMap, atoms: Iterable[str]) -> list[Step]:
    """The plan of an event-sequence model's shown atoms (`order/2`, `unload/2`, as text): the
    event sequence expanded into steps (`Task.event_steps`). ValueError on a foreign model."""
    by_term = {event_term(e, names): e for e in task.events}
    ranked, unloads = [], []
    for atom in atoms:
        if m := _ORDER.fullmatch(atom):
            ranked.append((int(m.group(2)), m.group(1)))
        elif m := _UNLOAD.fullmatch(atom):
            unloads.append(m.group(2))
    ranked.sort()
    try:
        sequence = [by_term[t] for _, t in ranked if t != "s"]
    except KeyError as exc:
        raise ValueError(f"the model names an event this task does not have: {exc}") from None
    position = {event_term(e, names): i for i, e in enumerate(sequence)}
    if len(sequence) != len(by_term) or any(t not in position for t in unloads):
        raise ValueError("the model's event order does not cover the task's events")
    return task.event_steps(sequence, {position[t] for t in unloads})

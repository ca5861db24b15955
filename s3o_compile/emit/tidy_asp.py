"""ASP writer for tidy tasks: an event-sequence encoding, exact and horizon-free.

A location may now be visited several times (carry the apple away, unload, come back), so
the visit-order encoding of `emit.asp` no longer covers the task. Instead the encoding
orders the task's *events* (`s3o_compile.tidy`): one `collect` per collect goal and one
`deliver` (pick, carry, place) per place goal, as a Hamiltonian path from the start. This is
exact for the class: the gripper holds one object, so nothing is picked between a pick and
its place and the pair is one event; an unload needs the gripper empty, so it happens
between two events, which is the optional `unload(A,B)` on the edge A -> B; consecutive
events at one location need no goto, and every other leg is the shortest-path closure of the
travel matrix. Events between two unloads form a trip, and each trip collects at most `capacity`
objects.

As in the collect encoding, leg costs are written as regrets (reduced costs of the
assignment relaxation over the events) plus the relaxation's bound, so core-guided
optimisation can start from a tight bound; an unload adds its detour through the drop-off plus
delta. Unlike the collect encoding, clingo's default branch-and-bound (not `usc`) is the
strategy that proves these tasks (measured: usc finds no model within 40 s on 12 events).
Plan atoms: `order(E,N)`, the N-th event (the start is 0), and `unload(A,B)`.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from typing import Any

import numpy as np

from s3o_compile import travel
from s3o_compile.emit.header import comment, header_lines
from s3o_compile.emit.names import NameMap
from s3o_compile.tidy import COLLECT, Event, TidyGoals, event_steps, events, needs_unload

DOMAIN_RULES = """\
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

% --- the bin, by trips: the events between two unloads form a trip of at most C collects
% (a cardinality constraint per trip propagates far better than a fill level along the path) ---
ncollect(N) :- N = #count { E : collect(E) }.
ntrips(N) :- ncollect(N), unload_extra(_,_,_).
ntrips(1) :- not unload_extra(_,_,_).
tripn(1..N) :- ntrips(N).
1 { trip(E,T) : tripn(T) } 1 :- event(E).
trip(s,1).
:- next(A,B), not unload(A,B), trip(A,T), not trip(B,T).
:- next(A,B), unload(A,B), trip(A,T), not trip(B,T+1).
:- capacity(C), tripn(T), #count { E : trip(E,T), collect(E) } > C.
% implied: at least ceil(N/C) - 1 unloads
:- capacity(C), ncollect(N), N > C, #count { A,B : unload(A,B) } < (N + C - 1) / C - 1.

% --- collects at one location are interchangeable: take consecutive ones in id order ---
:- next(A,B), collect(A), collect(B), exit(A,L), entry(B,L), A > B.

% --- cost = lower bound + regrets of the legs + unload detours + manipulations ---
#minimize { R,A,B : next(A,B), regret(A,B,R) }.
#minimize { R,A,end : last(A), end_regret(A,R) }.
% every plan makes at least ceil(N/C) - 1 unloads: their cheapest possible detour is charged up
% front and only the excess per unload is left to the search (the sum is unchanged), so
% branch-and-bound prunes before the unloads are chosen (measured: 12 collects with capacity 3
% proven in 10-23 s instead of not within 40 s)
min_extra(M) :- M = #min { X,A,B : unload_extra(A,B,X) }, unload_extra(_,_,_).
umin(U) :- capacity(C), ncollect(N), N > C, U = (N + C - 1) / C - 1.
umin(0) :- not umin_pos.
umin_pos :- capacity(C), ncollect(N), N > C.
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
#defined collect/1.
"""


def domain_lp(task: Any) -> str:
    lines = ("run: clingo domain.lp problem.lp", "events: c(O) collect O, d(O) deliver O (pick, carry, place)")
    return comment(header_lines(task, "ASP domain (tidy, clingo 5)", lines), "%") + DOMAIN_RULES


def event_term(event: Event, names: NameMap) -> str:
    return f"{'c' if event.kind == COLLECT else 'd'}({names.item(event.obj)})"


def leg_matrix(task: Any) -> tuple[np.ndarray, np.ndarray]:
    """(leg, next hop): closure costs between locations, 0 on the diagonal (no goto needed)."""
    dist, nxt = travel.closure(task.travel)
    leg = dist.copy()
    np.fill_diagonal(leg, 0)
    return leg, nxt


def problem_lp(task: Any, goals: TidyGoals, names: NameMap) -> str:
    """Facts: the events with their locations and costs, regrets, unload detours, capacity."""
    leg, nxt = leg_matrix(task)
    index = {l: i for i, l in enumerate(task.locations)}
    evs = events(task.placement, goals)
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
        if e.kind == COLLECT:
            facts.append(f"collect({term}).")
        facts.append(f"entry({term},{names.loc(e.entry)}).")
        facts.append(f"exit({term},{names.loc(e.exit)}).")
        facts.append(f"manipulation_cost({term},{e.manipulations * delta + int(leg[index[e.entry], index[e.exit]])}).")
    regrets = [f"regret({terms[a]},{terms[b]},{r})." for (a, b), r in edge.items()]
    regrets += [f"end_regret({terms[a]},{r})." for a, r in end.items()]
    unloads = []
    if goals.capacity is not None:
        facts.append(f"capacity({goals.capacity}).")
        if goals.drop_off is not None and needs_unload(task.placement, goals):
            drop = index[goals.drop_off]
            for a in range(n):
                for b in range(1, n):
                    if a != b:
                        extra = leg[exits[a], drop] + leg[drop, entries[b]] + delta - node_cost[a, b]
                        unloads.append(f"unload_extra({terms[a]},{terms[b]},{int(extra)}).")
    facts.append(f"bound({bound}).")
    vias = []
    for i, a in enumerate(task.locations):
        for j, b in enumerate(task.locations):
            hops = travel.path(nxt, i, j) if i != j else [i]
            if len(hops) > 2:
                vias += [
                    f"via({names.loc(a)},{names.loc(b)},{h + 1},{names.loc(task.locations[x])},"
                    f"{names.loc(task.locations[y])})."
                    for h, (x, y) in enumerate(zip(hops, hops[1:]))
                ]
    note = f"{len(evs)} events, capacity {goals.capacity}, drop-off {goals.drop_off}"
    head = comment(header_lines(task, "ASP problem (tidy, clingo 5)", (note,)), "%")
    return head + "\n".join(facts + sorted(regrets) + sorted(unloads) + sorted(vias)) + "\n"


_ORDER = re.compile(r"order\(((?:[cd]\([a-z0-9_]+\))|s),(\d+)\)")
_UNLOAD = re.compile(r"unload\(((?:[cd]\([a-z0-9_]+\))|s),([cd]\([a-z0-9_]+\))\)")


def model_steps(task: Any, goals: TidyGoals, names: NameMap, atoms: Iterable[str]) -> list[tuple[str, ...]]:
    """The plan of a model's shown atoms (`order/2`, `unload/2`, as text): the event sequence
    expanded into steps (`s3o_compile.tidy.event_steps`). ValueError on a foreign model."""
    by_term = {event_term(e, names): e for e in events(task.placement, goals)}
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
    return event_steps(task, goals, sequence, {position[t] for t in unloads})

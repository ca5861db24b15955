"""ASP writer: a horizon-free visit-order encoding, solved to optimality by `#minimize`.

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
"""

from __future__ import annotations

from typing import Any

from s3o_compile import travel
from s3o_compile.emit.header import comment, header_lines
from s3o_compile.emit.names import NameMap

DOMAIN_RULES = """\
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


def domain_lp(task: Any) -> str:
    return (
        comment(header_lines(task, "ASP domain (clingo 5)", ("run: clingo domain.lp problem.lp",)), "%") + DOMAIN_RULES
    )


def problem_lp(task: Any, names: NameMap) -> str:
    """Facts: start, placements, leg costs (closure), via hops where a leg is indirect."""
    dist, nxt = travel.closure(task.travel)
    direct = bool((dist == travel.np.array(task.travel)).all())
    sym = [names.loc(l) for l in task.locations]
    goal_locs = {l for _, l in task.placement} | {task.start}
    idx = [i for i, l in enumerate(task.locations) if l in goal_locs]  # start = index 0
    facts = [f"start({names.loc(task.start)}).", f"pickup_cost({int(task.pickup_cost)})."]
    facts += sorted(f"at({names.item(o)},{names.loc(l)})." for o, l in task.placement)
    legs, vias, indirect = [], [], 0
    edge, end, bound = travel.regrets(dist, idx, 0)
    for i in idx:
        for j in idx:
            if i == j or j == 0:
                continue
            legs.append(f"leg({sym[i]},{sym[j]},{int(dist[i, j])}).")
            legs.append(f"regret({sym[i]},{sym[j]},{edge[i, j]}).")
            hops = travel.path(nxt, i, j)
            if len(hops) > 2:
                indirect += 1
                vias += [
                    f"via({sym[i]},{sym[j]},{h + 1},{sym[a]},{sym[b]})." for h, (a, b) in enumerate(zip(hops, hops[1:]))
                ]
        legs.append(f"end_regret({sym[i]},{end[i]}).")
    facts.append(f"bound({bound}).")
    note = (
        "travel satisfies the triangle inequality: every leg is one goto"
        if direct
        else f"travel violates the triangle inequality: {indirect} legs routed through other locations (via/5)"
    )
    head = comment(header_lines(task, "ASP problem (clingo 5)", (note,)), "%")
    return head + "\n".join(facts + sorted(legs) + sorted(vias)) + "\n"

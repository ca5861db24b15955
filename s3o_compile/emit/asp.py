"""ASP writer: a horizon-free visit-order encoding, solved to optimality by `#minimize`.

`clingo domain.lp problem.lp` alone yields a cost-optimal plan. The encoding chooses the
order in which the goal locations are visited, each exactly once, as a Hamiltonian path from
the start (successor choice + reachability); this is exact because the leg costs are the
shortest-path closure of the travel matrix (`metric.closure`): when the matrix violates the
triangle inequality a leg is routed through other locations (`via/5` facts), and the plan
atoms expand it. Costs are written as regrets — cost(A,B) minus the cheapest way into B —
plus a constant lower bound, so core-guided optimisation (`--opt-strategy=usc`) starts
from a tight bound and only the non-zero regrets enter its cores.

Plan atoms: `step(N, goto(A,B))` and `step(N, pickup(O,L))`, N = 1, 2, ... in plan order;
`visit(L,N)` gives the visit order.
"""
from __future__ import annotations

from typing import Any

from . import metric
from .header import comment, header_lines
from .names import NameMap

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

% --- the plan in step order ---
npick(L,K) :- node(L), K = #count { O : at(O,L) }.
ntargets(T) :- T = #count { L : target(L) }.
nsteps(T) :- T = #sum { 1,O : at(O,_) ; H,A,B : via(A,B,H,_,_) ; 1,L : target(L) }.
visit(S,0) :- start(S).
visit(B,N+1) :- visit(A,N), next(A,B), ntargets(T), N < T.
hops(A,B,1) :- next(A,B), not via(A,B,_,_,_).
hops(A,B,H) :- next(A,B), H = #max { I : via(A,B,I,_,_) }, via(A,B,_,_,_).
done(S,K) :- start(S), npick(S,K).
done(B,P+H+K) :- done(A,P), next(A,B), hops(A,B,H), npick(B,K), nsteps(T), P+H+K <= T.
step(P+1,goto(A,B)) :- done(A,P), next(A,B), not via(A,B,_,_,_).
step(P+I,goto(X,Y)) :- done(A,P), next(A,B), via(A,B,I,X,Y).
step(P+H+I,pickup(O,B)) :- done(A,P), next(A,B), hops(A,B,H), at(O,B),
                           I = #count { O2 : at(O2,B), O2 <= O }.
step(I,pickup(O,S)) :- start(S), at(O,S), I = #count { O2 : at(O2,S), O2 <= O }.
#show step/2.
#show visit/2.
#defined via/5.
"""


def domain_lp(task: Any) -> str:
    return comment(header_lines(task, "ASP domain (clingo 5)", ("run: clingo domain.lp problem.lp",)), "%") + DOMAIN_RULES


def problem_lp(task: Any, names: NameMap) -> str:
    """Facts: start, placements, leg costs (closure), via hops where a leg is indirect."""
    dist, nxt = metric.closure(task.travel)
    direct = bool((dist == metric.np.array(task.travel)).all())
    sym = [names.loc(l) for l in task.locations]
    goal_locs = {l for _, l in task.placement} | {task.start}
    idx = [i for i, l in enumerate(task.locations) if l in goal_locs]  # start = index 0
    facts = [f"start({names.loc(task.start)}).", f"pickup_cost({int(task.pickup_cost)})."]
    facts += sorted(f"at({names.item(o)},{names.loc(l)})." for o, l in task.placement)
    legs, vias, indirect = [], [], 0
    edge, end, bound = metric.regrets(dist, idx, 0)
    for i in idx:
        for j in idx:
            if i == j or j == 0:
                continue
            legs.append(f"leg({sym[i]},{sym[j]},{int(dist[i, j])}).")
            legs.append(f"regret({sym[i]},{sym[j]},{edge[i, j]}).")
            hops = metric.path(nxt, i, j)
            if len(hops) > 2:
                indirect += 1
                vias += [f"via({sym[i]},{sym[j]},{h + 1},{sym[a]},{sym[b]})." for h, (a, b) in enumerate(zip(hops, hops[1:]))]
        legs.append(f"end_regret({sym[i]},{end[i]}).")
    facts.append(f"bound({bound}).")
    note = "travel satisfies the triangle inequality: every leg is one goto" if direct else \
        f"travel violates the triangle inequality: {indirect} legs routed through other locations (via/5)"
    head = comment(header_lines(task, "ASP problem (clingo 5)", (note,)), "%")
    return head + "\n".join(facts + sorted(legs) + sorted(vias)) + "\n"

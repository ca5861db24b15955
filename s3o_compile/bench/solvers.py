"""The solvers of the comparison: short names for long configurations, and what each proves.

A benchmark name is any `s3o_compile.backends` name (`clingo`, `fd:<alias or search>`,
`up:<engine>`) or one of `ALIASES`: FD search strings too long for a table, and clingo's
optimisation strategies (the backend appends extra options to its defaults, and clingo
refuses a repeated option, so a strategy replaces the default `--opt-strategy=bb` here).
`PROVES` labels each solver of the committed comparison with what its result establishes.
"""

from __future__ import annotations

from s3o_compile.backends import SymbolicBackend, get_backend

MERGE_AND_SHRINK = (
    "astar(merge_and_shrink(shrink_strategy=shrink_bisimulation(greedy=false),"
    "merge_strategy=merge_sccs(order_of_sccs=topological,merge_selector=score_based_filtering("
    "scoring_functions=[goal_relevance(),dfp(),total_order()])),"
    "label_reduction=exact(before_shrinking=true,before_merging=false),max_states=50000,"
    "threshold_before_merge=1))"
)  # FD's seq-opt-merge-and-shrink without its portfolio (which needs a driver time limit)

ALIASES = {
    "fd:blind": "fd:astar(blind())",
    "fd:merge-and-shrink": f"fd:{MERGE_AND_SHRINK}",
    "clingo:usc": "clingo:--opt-strategy=usc",
}

PROVES = {
    "clingo": "optimal: branch-and-bound (default), proof of optimality; incumbent on timeout",
    "milp": "optimal: exact MILP (scipy HiGHS, lazy subtour cuts), collect tasks only; best path known on timeout",
    "clingo:usc": "optimal: core-guided (unsatisfiable-core) optimisation, lower bounds from below",
    "fd:seq-opt-lmcut": "optimal: A* with LM-cut (admissible)",
    "fd:merge-and-shrink": "optimal: A* with merge-and-shrink (bisimulation, admissible)",
    "fd:blind": "optimal: A* with the blind heuristic (the floor of optimal search)",
    "fd:lama-first": "satisficing: LAMA's first iteration (greedy), never claims optimality",
    "fd:seq-sat-lama-2011": "satisficing, anytime: LAMA 2011 until its weighted A* runs end or time is up",
    "up:symk-opt": "optimal: SymK's symbolic bidirectional search",
    "up:enhsp-opt": "optimal: ENHSP's A* with an admissible heuristic (claimed by UP)",
    "up:enhsp": "satisficing: ENHSP's greedy search",
    "up:tamer": "satisficing: TAMER's heuristic search",
}


def resolve(name: str) -> str:
    """The backend name behind a benchmark name."""
    return ALIASES.get(name, name)


def bench_backend(name: str) -> SymbolicBackend:
    """The backend of a benchmark name (BackendUnavailable / UnknownBackend as `get_backend`)."""
    real = resolve(name)
    backend = get_backend(real)
    kind, _, extra = real.partition(":")
    if kind == "clingo" and extra:
        from s3o_compile.backends.clingo_backend import DEFAULT_OPTIONS

        given = extra.split()
        keys = {o.split("=")[0] for o in given}
        backend.options = tuple(o for o in DEFAULT_OPTIONS if o.split("=")[0] not in keys) + tuple(given)  # type: ignore[attr-defined]
    return backend


def split_names(text: str) -> list[str]:
    """Comma-separated names, commas inside parentheses or brackets kept (FD search strings)."""
    out, depth, cur = [], 0, ""
    for c in text:
        depth += (c in "([") - (c in ")]")
        if c == "," and depth == 0:
            out.append(cur)
            cur = ""
        else:
            cur += c
    out.append(cur)
    return [n.strip() for n in out if n.strip()]

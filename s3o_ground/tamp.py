"""The TAMP loop (the paper's Section V) and the six methods of its Section VI-A by name.

Each iteration i draws one of the kept state spaces (by probability for S3O, uniformly for
S3O-Random, the single Voronoi partition for V), takes its task-level plans (up to n from
the backend, computed once per partition before the loop), grounds every plan with the
method's sampler and returns its best. The loop keeps the argmax over all iterations
(PETLON: the least navigation cost, since it has no feasibility). Iterations run in worker
processes (fork; never threads) until `budget_s` seconds are over, or exactly `iterations`
of them: iteration i's randomness comes only from `SeedSequence(seed, spawn_key=(i,))` and
ties go to the lowest (iteration, plan) index, so the result does not depend on the number of
workers. Leg lengths are cached per process across iterations (`utility.LengthCache`).

When some plan is long enough for block grounding (`blocks.first_pass`), iteration i < the
number of state spaces with a plan grounds the i-th of them by representative-plan utility
instead of a drawn one, so a short budget grounds the most promising partitions first.

With a budget (and a `tolerance`, the default) the loop is the *bounded search* instead:
no drawing, the groundings `stopping.Stopping` schedules (each plan's upper bound from
`bounds`, best first; a plan is skipped once its bound no longer beats the best utility by
more than the tolerance, which every worker reads from one shared value), in jobs of a few
plans grounded in one lockstep batch (`samplers.ground_many`), until no plan is open
(converged), `patience` groundings bring no gain above 0.01, or the deadline; a grounding's
seed is that of its plan and restart, whatever the order. Without a tolerance, budget mode
is the loop above with early stopping on `budget.Convergence` (no rise of the best utility
by more than 0.01 over `patience` consecutive iterations). Either way no work starts that
would end after the deadline (`budget.Pace`; the first grounding always runs, so there is a
plan), and every search stops after `budget.MAX_ITERATIONS` iterations (groundings) at the
latest, whatever the budget. Without a deadline (iterations mode) an iteration grounds its
partition's plans in one lockstep batch too (the same groundings as one by one).

Budget mode (either rule) climbs every GROP* grounding to its local optimum over one-pixel
moves (`samplers.refine`); iterations mode grounds with the paper's GROP* alone, so the
evaluation's fixed-iteration results stay as they were.
"""

from __future__ import annotations

import logging
import math
import multiprocessing
import os
import signal
import threading
import time
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from s3o_compile.backends import PlanStatus, SymbolicPlan, get_backend
from s3o_compile.errors import InfeasibleError, InputError, SolverError
from s3o_compile.task import plan_cost
from s3o_ground.assemble import build_plan
from s3o_ground.blocks import first_pass, uses_blocks
from s3o_ground.bounds import BoundCache, sequence_bound
from s3o_ground.budget import CONVERGED_PATIENCE, MAX_ITERATIONS, Convergence, Pace
from s3o_ground.cmaes import preload as preload_cma
from s3o_ground.context import GroundingContext, Space
from s3o_ground.plan import GroundedPlan
from s3o_ground.samplers import Grounding, ground, ground_many, refine
from s3o_ground.sequence import TaskSequence, from_plan
from s3o_ground.stopping import DEFAULT_TOLERANCE, Item, Stopping
from s3o_ground.utility import LengthCache, Region, SequenceObjective

log = logging.getLogger(__name__)

DEFAULT_PLANS = 10  # task-level plans per partition
BUILTIN_BACKEND = "exhaustive"  # plan_tamp's default: the backend that needs no solver package
SYMBOLIC_SHARE = 0.5  # budget mode: at most this share of the time left goes to the solvers
MIN_TIMEOUT_S = 0.1  # a solver call's least timeout in budget mode


@dataclass(frozen=True)
class Method:
    name: str
    state_space: str  # the compiler mode the method plans on
    sampler: str  # "grop*" | "grop" | "petlon"

    @property
    def by_navigation(self) -> bool:
        return self.sampler == "petlon"


METHODS: dict[str, Method] = {
    m.name: m
    for m in (
        Method("s3o-grop*", "s3o", "grop*"),
        Method("s3o-grop", "s3o", "grop"),
        Method("v-grop*", "voronoi", "grop*"),
        Method("v-grop", "voronoi", "grop"),
        Method("v-petlon", "voronoi", "petlon"),
        Method("s3o-random", "random", "grop*"),
    )
}


def get_method(name: str) -> Method:
    if name not in METHODS:
        raise InputError(f"--method: unknown method {name!r} (one of {', '.join(METHODS)})")
    return METHODS[name]


@dataclass(frozen=True)
class Candidate:
    """The best grounding of one iteration (small and picklable)."""

    key: float
    utility: float
    iteration: int
    rank: int
    sequence: int
    pixels: tuple[int, ...]
    sequences: int
    samples: int
    restart: int = -1  # budget mode with a tolerance: the sequence's restart (its seed), else -1


# -- symbolic plans ---------------------------------------------------------------------
def task_sequences(
    ctx: GroundingContext,
    backend: str,
    n: int,
    timeout_s: float,
    deadline: float = math.inf,
    unproven: list[int] | None = None,
) -> dict[int, list[TaskSequence]]:
    """Up to n task-level sequences per kept partition, cheapest first, from any backend
    (`s3o_compile.backends.get_backend`; `exhaustive` is one of them). A partition proven to
    have no plan contributes none, and so does an empty plan (nothing to ground). A timeout
    contributes the best plan found so far, if the solver had one (its partition's rank is
    appended to `unproven`). A timeout without a plan skips its partition when another partition has a plan; any other
    outcome (error, an incomplete search that gave up), or no plan at all after timeouts,
    stops the run. With a finite `deadline` (budget mode) each partition's solver gets at
    most `SYMBOLIC_SHARE` of the time left, split evenly over the partitions still to solve
    once one partition has a plan (until then the whole share: there must be a plan), so no
    hard partition can use up the grounding's time."""
    solver = get_backend(backend)
    out: dict[int, list[TaskSequence]] = {}
    timeouts: list[str] = []
    for i, space in enumerate(ctx.spaces):
        limit = timeout_s
        if deadline < math.inf:
            left = deadline - time.monotonic()
            share = SYMBOLIC_SHARE * left / (len(ctx.spaces) - i if any(out.values()) else 1)
            limit = min(timeout_s, max(share, MIN_TIMEOUT_S))
        # the compiled partition folder itself (what `s3o solve` reads), not a re-emitted copy
        plans = solver.plans(space.folder if space.folder is not None else space.task, n, limit)
        seqs = []
        for plan in plans:
            if plan.ok or (plan.status is PlanStatus.TIMEOUT and plan.steps and _replays(space, plan)):
                if plan.steps:
                    seqs.append(from_plan(plan, space.task.start))
                if not plan.ok:
                    log.warning(
                        "k%d: %s timed out after %.1f s: best plan so far, not optimal", space.rank, backend, limit
                    )
                    if unproven is not None:
                        unproven.append(space.rank)
            elif plan.status is PlanStatus.TIMEOUT:
                log.warning(
                    "k%d: %s timed out after %.1f s without a plan: partition skipped", space.rank, backend, limit
                )
                timeouts.append(f"k{space.rank}: {plan.status} ({plan.log:.200})")
            elif plan.status is not PlanStatus.UNSOLVABLE:
                raise SolverError(f"--backend {backend}: k{space.rank}: {plan.status} ({plan.log:.200})")
        out[space.rank] = seqs
    if timeouts and not any(out.values()):
        raise SolverError(f"--backend {backend}: {timeouts[0]}")
    return out


def _replays(space: Space, plan: SymbolicPlan) -> bool:
    """Whether a timed-out plan's steps are a plan of the partition's task (a solver's
    best-so-far is used only then; a solved plan was replayed by its backend)."""
    try:
        plan_cost(space.task, plan.steps)
    except ValueError as exc:
        log.warning("k%d: %s: the timed-out plan does not replay (%s): not used", space.rank, plan.backend, exc)
        return False
    return True


# -- one iteration ----------------------------------------------------------------------
class Worker:
    """Per-process state: the context, the sequences and the caches that make repeats cheap."""

    def __init__(
        self, ctx: GroundingContext, method: Method, sequences: dict[int, list[TaskSequence]], seed: int
    ) -> None:
        self.ctx, self.method, self.sequences, self.seed = ctx, method, sequences, seed
        self.cache = LengthCache(ctx)
        self.regions: dict[tuple[object, ...], Region] = {}
        self.bound_cache = BoundCache()  # what the sequences' bounds share (bounds.sequence_bound)
        self.objectives: dict[tuple[int, int], SequenceObjective] = {}
        weights = np.array([s.partition.probability if method.state_space == "s3o" else 1.0 for s in ctx.spaces])
        self.probabilities = weights / weights.sum() if weights.sum() > 0 else np.full(len(weights), 1 / len(weights))
        self.pace = Pace()  # its deadline is set by plan_tamp in budget mode (inf: iterations mode)
        self.cut = False  # the last iteration stopped early for the deadline
        self.order: list[int] = []  # the first iterations' state spaces (blocks.first_pass)
        self.refine = False  # budget mode's GROP*: every grounding climbed to its local optimum (`samplers.refine`)

    def objective(self, space: Space, j: int) -> SequenceObjective:
        key = (space.rank, j)
        if key not in self.objectives:
            self.objectives[key] = SequenceObjective(
                self.ctx, space, self.sequences[space.rank][j], self.cache, self.regions
            )
        return self.objectives[key]

    def ground(self, i: int, space: Space, j: int, record: bool = False, restart: int = -1) -> Grounding:
        """Sequence j of `space` grounded with its generator (`rng`), refined in budget mode."""
        obj = self.objective(space, j)
        return self.refined(obj, ground(self.method.sampler, obj, self.rng(i, space, j, restart), record))

    def refined(self, obj: SequenceObjective, g: Grounding) -> Grounding:
        return refine(obj, g) if self.refine else g

    def bound(self, space: Space, j: int) -> float:
        """The upper bound of sequence j's key (`bounds.sequence_bound`)."""
        return sequence_bound(self.objective(space, j), not self.method.by_navigation, self.bound_cache)

    def rng(self, i: int, space: Space, j: int, restart: int = -1) -> np.random.Generator:
        """Iteration i's generator for sequence j, or (restart >= 0, the bounded search) that
        restart's of that sequence, whatever the order it runs in."""
        keys = (i, j) if restart < 0 else (restart, j, space.rank)
        return np.random.default_rng(np.random.SeedSequence(self.seed, spawn_key=keys))

    def items(self, n: int, items: list[Item], tolerance: float, first: bool) -> list[tuple[Item, Candidate | None]]:
        """The bounded search's unit of work: the groundings `items`, those whose bound no
        longer beats the best so far (`shared_best`, every worker's) by more than `tolerance`
        skipped (None), the others in one lockstep batch (`samplers.ground_many`); nothing when
        the batch would end after the deadline (`cut`; the search's `first` job always runs).
        Candidates are numbered n, n + 1, ..."""
        self.cut = not first and not self.pace.fits() or stopped()
        if self.cut:
            return []
        best = shared_best()
        run = [k for k, item in enumerate(items) if (first and k == 0) or item.bound > best + tolerance]
        spaces = [self.ctx.space(items[k].rank) for k in run]
        objs = [self.objective(sp, items[k].sequence) for sp, k in zip(spaces, run)]
        rngs = [self.rng(n + k, sp, items[k].sequence, items[k].restart) for sp, k in zip(spaces, run)]
        started = time.monotonic()
        groundings = [self.refined(o, g) for o, g in zip(objs, ground_many(self.method.sampler, objs, rngs))]
        if run:
            self.pace.add(time.monotonic() - started)
        out: dict[int, Candidate] = {}
        for k, obj, g in zip(run, objs, groundings):
            key, item = self.key(obj, g), items[k]
            raise_best(key)
            pixels = tuple(int(p) for p in g.pixels)
            out[k] = Candidate(key, g.utility, n + k, item.rank, item.sequence, pixels, 1, g.samples, item.restart)
        return [(item, out.get(k)) for k, item in enumerate(items)]

    def key(self, obj: SequenceObjective, g: Grounding) -> float:
        if self.method.by_navigation:
            return g.utility - obj.lam * float(g.feasibility.sum())  # minus the navigation cost
        return g.utility

    def iteration(self, i: int) -> Candidate | None:
        rng = np.random.default_rng(np.random.SeedSequence(self.seed, spawn_key=(i,)))
        drawn = int(rng.choice(len(self.ctx.spaces), p=self.probabilities))
        space = self.ctx.spaces[self.order[i] if i < len(self.order) else drawn]
        best, samples, count = None, 0, 0
        n = len(self.sequences[space.rank])
        if self.pace.deadline == math.inf and not stopped():  # no deadline: every sequence, in one lockstep batch
            objs = [self.objective(space, j) for j in range(n)]
            done = ground_many(self.method.sampler, objs, [self.rng(i, space, j) for j in range(n)])
            done = [self.refined(o, g) for o, g in zip(objs, done)]
            for j, (obj, g) in enumerate(zip(objs, done)):
                samples, count, key = samples + g.samples, count + 1, self.key(obj, g)
                if best is None or key > best[0]:
                    best = (key, g, j)
            n = 0
        for j in range(n):
            self.cut = (i > 0 or j > 0) and not self.pace.fits() or stopped()
            if self.cut:
                break  # this grounding would end after the deadline, or the search is over
            started = time.monotonic()
            g = self.ground(i, space, j)
            self.pace.add(time.monotonic() - started)
            samples, count = samples + g.samples, count + 1
            key = self.key(self.objective(space, j), g)
            if best is None or key > best[0]:
                best = (key, g, j)
        if best is None:
            return None
        key, g, j = best
        return Candidate(key, g.utility, i, space.rank, j, tuple(int(p) for p in g.pixels), count, samples)


_WORKER: Worker | None = None
# The bounded search's best key so far, shared by the parent and its workers (a fork-inherited
# multiprocessing.Value; a plain holder in-process), read before each grounding.
_BEST: ValueLike | None = None
# Set by the parent when the search is over (or interrupted): every worker checks it before each
# grounding and returns at once, so the pool is shut down by close and join, never by killing a
# worker (one killed while it holds the result queue's lock hangs the parent).
_STOP: EventLike | None = None
WATCH_PARENT_S = 0.2  # how often a worker checks that its parent is still alive


class ValueLike(Protocol):
    value: float


@dataclass
class _Holder:
    value: float = -math.inf


def shared_best() -> float:
    return -math.inf if _BEST is None else float(_BEST.value)


def raise_best(key: float) -> None:
    if _BEST is not None and key > _BEST.value:
        _BEST.value = key  # a race between two workers only delays a skip: every result reaches the parent


class EventLike(Protocol):
    def is_set(self) -> bool: ...

    def set(self) -> None: ...


def stopped() -> bool:
    """Whether the parent asked the workers to stop (always False outside a worker pool)."""
    return _STOP is not None and _STOP.is_set()


def _run(i: int) -> tuple[Candidate | None, bool]:
    """Iteration i in a worker process, and whether the deadline cut it short."""
    assert _WORKER is not None
    return _WORKER.iteration(i), _WORKER.cut


def _run_items(
    n: int, items: list[Item], tolerance: float, first: bool
) -> tuple[list[tuple[Item, Candidate | None]], bool]:
    """Groundings `items` in a worker process, and whether the deadline cut them short."""
    assert _WORKER is not None
    return _WORKER.items(n, items, tolerance, first), _WORKER.cut


def _start_worker(parent: int) -> None:
    """A forked worker leaves Ctrl-C to its parent (which stops the search and waits for it),
    restores the default SIGTERM (the parent's handler raises; the pool's own clean-up
    terminates only workers of a broken pool), and exits once its parent is gone (a SIGKILLed
    parent leaves no worker behind)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    threading.Thread(target=_watch_parent, args=(parent,), daemon=True).start()


def _watch_parent(parent: int) -> None:
    while os.getppid() == parent:
        time.sleep(WATCH_PARENT_S)
    os._exit(1)


OnResult = Callable[[int, "Candidate | None"], bool]


def _iterate(
    worker: Worker, iterations: int | None, deadline: float, workers: int, on_result: OnResult
) -> list[Candidate | None]:
    """Exactly `iterations` iterations, or (budget mode) until the deadline, `on_result`
    returning True (converged) or MAX_ITERATIONS. `on_result(i, candidate)` sees every
    finished iteration as it arrives."""
    global _WORKER, _STOP
    limit = iterations if iterations is not None else MAX_ITERATIONS
    if workers <= 1:
        out: list[Candidate | None] = []
        while len(out) < limit and (iterations is not None or not out or time.monotonic() < deadline):
            c = worker.iteration(len(out))
            if c is None and worker.cut:
                break  # cut before it grounded anything: not an iteration
            out.append(c)
            if on_result(len(out) - 1, c) or worker.cut:
                break
        return out
    context = multiprocessing.get_context("fork")
    _WORKER, _STOP = worker, context.Event()  # inherited by the forked workers
    try:
        with ProcessPoolExecutor(workers, context, initializer=_start_worker, initargs=(os.getpid(),)) as pool:
            try:
                if iterations is not None:
                    return _in_order(pool, iterations, workers, on_result)
                return _until_stopped(pool, limit, deadline, workers, on_result)
            finally:
                _STOP.set()  # the running groundings return at their next check; queued ones at once
                pool.shutdown(wait=True, cancel_futures=True)
    finally:
        _WORKER, _STOP = None, None


def _in_order(pool: ProcessPoolExecutor, iterations: int, workers: int, on_result: OnResult) -> list[Candidate | None]:
    """Iterations mode: all of them, at most 2 per worker queued, results in iteration order."""
    done: list[Candidate | None] = []
    futures: dict[int, Future[tuple[Candidate | None, bool]]] = {}
    for i in range(iterations):
        for k in range(len(done) + len(futures), min(i + 2 * workers, iterations)):
            futures[k] = pool.submit(_run, k)
        c, _ = futures.pop(i).result()
        done.append(c)
        on_result(i, c)
    return done


def _until_stopped(
    pool: ProcessPoolExecutor, limit: int, deadline: float, workers: int, on_result: OnResult
) -> list[Candidate | None]:
    """Budget mode: until the deadline, convergence or `limit` iterations; what still runs
    when the search stops is dropped (it ends inside its budget, or at its next stop check)."""
    results: dict[int, Candidate | None] = {}
    pending = {i: pool.submit(_run, i) for i in range(min(2 * workers, limit))}
    nxt, stop = len(pending), False
    while pending:
        timeout = None if not results else max(0.0, min(deadline - time.monotonic(), 1.0))
        wait(pending.values(), timeout=timeout, return_when=FIRST_COMPLETED)
        for i in [i for i, f in pending.items() if f.done()]:
            c, cut = pending.pop(i).result()
            stop = stop or cut  # the deadline is near for every worker: start nothing more
            if c is None and cut:
                continue  # cut before it grounded anything: not an iteration
            results[i] = c
            stop = on_result(i, c) or stop
            if not stop and nxt < limit and time.monotonic() < deadline:
                pending[nxt] = pool.submit(_run, nxt)
                nxt += 1
        if results and (stop or time.monotonic() >= deadline):
            break
    return [results[i] for i in sorted(results)]


MAX_BATCH = 10  # groundings per job of the bounded search (one lockstep batch)


def _batch(stopping: Stopping, workers: int, first: bool) -> list[Item]:
    """The next job: the search's first is its single most promising grounding (it sets the
    best that closes the others); later ones share the wanted groundings among the workers."""
    size = 1 if first else min(MAX_BATCH, max(1, -(-len(stopping.wanted()) // workers)))
    return stopping.take(min(size, MAX_ITERATIONS - stopping.handed))


def _bounded(
    worker: Worker, stopping: Stopping, deadline: float, workers: int, on_result: Callable[[Candidate], bool]
) -> list[Candidate]:
    """Budget mode with a tolerance: the groundings `stopping` schedules, until it is done
    (converged), the deadline, `on_result` returning True (patience) or MAX_ITERATIONS
    groundings. What still runs when the search stops is dropped, as in `_until_stopped`."""
    global _WORKER, _STOP, _BEST
    found: list[Candidate] = []
    count = 0  # groundings handed out: the candidates' numbers

    def accept(results: list[tuple[Item, Candidate | None]], items: list[Item]) -> bool:
        stopping.release(items[len(results) :])  # cut before they ran
        stop = False
        for item, c in results:
            stopping.record(item, None if c is None else c.key)
            if c is not None:
                found.append(c)
                stop = on_result(c) or stop
        return stop

    if workers <= 1:
        _BEST = _Holder()
        try:
            while items := _batch(stopping, 1, count == 0):
                results = worker.items(count, items, stopping.tolerance, count == 0)
                count += len(items)
                if accept(results, items) or worker.cut or time.monotonic() >= deadline:
                    break
        finally:
            _BEST = None
        return found
    context = multiprocessing.get_context("fork")
    _WORKER, _STOP = worker, context.Event()
    _BEST = context.Value("d", -math.inf, lock=False)
    try:
        with ProcessPoolExecutor(workers, context, initializer=_start_worker, initargs=(os.getpid(),)) as pool:
            try:
                pending: dict[Future[tuple[list[tuple[Item, Candidate | None]], bool]], list[Item]] = {}
                stop = False
                while True:
                    while not stop and len(pending) < workers:
                        if (
                            found
                            and time.monotonic() >= deadline
                            or not (items := _batch(stopping, workers, count == 0))
                        ):
                            break
                        pending[pool.submit(_run_items, count, items, stopping.tolerance, count == 0)] = items
                        count += len(items)
                    if not pending:
                        break
                    timeout = None if not found else max(0.0, min(deadline - time.monotonic(), 1.0))
                    done, _ = wait(pending, timeout=timeout, return_when=FIRST_COMPLETED)
                    for f in done:
                        items = pending.pop(f)
                        results, cut = f.result()
                        stop = accept(results, items) or cut or stop
                    if found and (stop or time.monotonic() >= deadline):
                        break
            finally:
                _STOP.set()
                pool.shutdown(wait=True, cancel_futures=True)
    finally:
        _WORKER, _STOP, _BEST = None, None, None
    return found


# -- the loop ---------------------------------------------------------------------------
def plan_tamp(
    ctx: GroundingContext,
    method: str | Method,
    backend: str = BUILTIN_BACKEND,
    n_plans: int = DEFAULT_PLANS,
    iterations: int | None = None,
    budget_s: float | None = None,
    seed: int = 0,
    workers: int | None = None,
    timeout_s: float = 60.0,
    record: bool = False,
    deadline: float | None = None,
    patience: int = CONVERGED_PATIENCE,
    on_progress: Callable[[int, float | None], None] | None = None,
    tolerance: float | None = DEFAULT_TOLERANCE,
) -> tuple[GroundedPlan, Grounding]:
    """Run the TAMP search; returns the plan and the winning grounding (with its CMA-ES
    history when `record`). With `iterations`, the result is reproducible (no `timing`).

    Budget mode ends at `deadline` (a `time.monotonic()` value; default: `budget_s` from
    now; commands pass `budget.command_deadline` so the budget covers their start-up), or
    once converged: with a `tolerance` (utility units), once no grounding can still add more
    than it (`stopping.Stopping`; the bounded search, which counts groundings as iterations),
    or `patience` iterations without improvement (0 = never; None tolerance: patience only,
    the search of before the bounds). The symbolic
    solvers share half the time left (`task_sequences`). `on_progress(iterations, best_key)` is called
    after every finished iteration."""
    method = get_method(method) if isinstance(method, str) else method
    if ctx.state_space != method.state_space:
        raise InputError(
            f"--method {method.name}: needs a folder compiled with --state-space {method.state_space}, "
            f"this one is {ctx.state_space!r}"
        )
    if iterations is not None and iterations < 1:
        raise InputError(f"--iterations: must be at least 1, got {iterations}")
    if n_plans < 1:
        raise InputError(f"--plans: must be at least 1, got {n_plans}")
    budget_s = ctx.scene.params.budget_s if budget_s is None else budget_s
    workers = (os.cpu_count() or 1) if workers is None else max(1, workers)
    t0 = time.monotonic()
    if iterations is None:
        deadline = t0 + budget_s if deadline is None else deadline
        timeout_s = min(timeout_s, max(deadline - t0, 0.1))
    else:
        deadline = math.inf
    unproven: list[int] = []
    sequences = task_sequences(ctx, backend, n_plans, timeout_s, deadline, unproven)
    t_symbolic = time.monotonic() - t0
    if not any(sequences.values()):
        raise InfeasibleError(f"{ctx.scene.name}: no task-level plan on any of the {len(ctx.spaces)} state spaces")
    if method.sampler == "grop*":
        preload_cma()  # once, before forking, and outside the first grounding's timed pace
    worker = Worker(ctx, method, sequences, seed)
    worker.pace.deadline = deadline
    worker.refine = iterations is None and method.sampler == "grop*"  # iterations mode: the paper's GROP*, unchanged
    if method.sampler == "grop*" and any(uses_blocks(len(q.visits)) for qs in sequences.values() for q in qs):
        # before forking: the workers inherit the order and the objectives
        worker.order = first_pass([[worker.objective(s, j) for j in range(len(sequences[s.rank]))] for s in ctx.spaces])
    convergence = Convergence(patience=patience if iterations is None else 0)

    def on_result(i: int, c: Candidate | None) -> bool:
        converged = convergence.update(None if c is None else c.key)
        if on_progress is not None:
            on_progress(len(convergence.history), None if convergence.best == -math.inf else convergence.best)
        return converged

    stopping = None
    if iterations is None and tolerance is not None:
        bounds = {(s.rank, j): worker.bound(s, j) for s in ctx.spaces for j in range(len(sequences[s.rank]))}
        stopping = Stopping(bounds, tolerance)
        found: list[Candidate | None] = list(_bounded(worker, stopping, deadline, workers, lambda c: on_result(0, c)))
    else:
        found = _iterate(worker, iterations, deadline, workers, on_result)
    done = [c for c in found if c is not None]
    if not done:
        raise InfeasibleError(f"{ctx.scene.name}: no iteration drew a state space with a task-level plan")
    best = min(done, key=lambda c: (-c.key, c.iteration, c.sequence))
    space = ctx.space(best.rank)
    obj = worker.objective(space, best.sequence)
    winning = worker.ground(best.iteration, space, best.sequence, record, best.restart) if record else None
    ev = obj.evaluate_pixels(np.array([best.pixels], dtype=np.int64))
    stats = {
        "iterations": len(found),
        "sequences": sum(c.sequences for c in done),
        "samples": sum(c.samples for c in done),
        "seed": seed,
        "plans_per_partition": {f"k{r}": len(s) for r, s in sorted(sequences.items())},
        "n_plans": n_plans,
        "best_iteration": best.iteration,
        "mode": "iterations" if iterations is not None else "budget",
    }
    if unproven:  # only then: plans of solvers that proved their plans stay as they were
        stats["symbolic_timeouts"] = [f"k{r}" for r in sorted(set(unproven))]
    if iterations is None:  # why the search ended (budget mode only: iterations-mode plans stay as they were)
        converged = convergence.converged or (stopping is not None and stopping.done)
        handed = len(found) if stopping is None else stopping.handed
        stats["stopped"] = "converged" if converged else "max_iterations" if handed >= MAX_ITERATIONS else "budget"
    if stopping is not None:
        stats["stopping"] = {
            "tolerance": stopping.tolerance,
            "rule": "tolerance" if stopping.done else "patience" if convergence.converged else "none",
            "gain_bound": round(stopping.gain, 6),
            "open": stopping.open,
            "grounded": len(stopping.results),
            "never_grounded": len(stopping.bounds) - len(stopping.results),
        }
    timing = (
        None
        if iterations is not None
        else {
            "symbolic_s": t_symbolic,
            "total_s": time.monotonic() - t0,
            "budget_s": budget_s,
            "workers": float(workers),
        }
    )
    plan = build_plan(
        ctx,
        method.name,
        backend,
        space,
        obj.sequence,
        ev.poses[0],
        ev.feasibility[0],
        float(ev.utility[0]),
        float(ev.length[0]),
        stats,
        timing,
    )
    grounding = winning or Grounding(
        ev.pixels[0], ev.poses[0], float(ev.utility[0]), ev.feasibility[0], float(ev.length[0]), 0
    )
    return plan, grounding

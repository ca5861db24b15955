"""Fast Downward's exit codes, named as its driver names them (`driver/returncodes.py` of the
driver shipped in up-fast-downward 1.0.0), and what each one lets a backend claim.

Only 10 and 11 prove that no plan exists; 12 (SEARCH_UNSOLVED_INCOMPLETE) is an incomplete
search (e.g. greedy search with pruning) that gave up, which proves nothing; 13 proves only
that no plan exists within the given cost bound. The input errors (31, 33, 36) are bad input
(a malformed PDDL file, an unknown search option or alias), not solver failures.
"""

from __future__ import annotations

import enum

from s3o_compile.backends import PlanStatus


class FDExitCode(enum.IntEnum):
    SUCCESS = 0
    SEARCH_PLAN_FOUND_AND_OUT_OF_MEMORY = 1
    SEARCH_PLAN_FOUND_AND_OUT_OF_TIME = 2
    SEARCH_PLAN_FOUND_AND_OUT_OF_MEMORY_AND_TIME = 3
    TRANSLATE_UNSOLVABLE = 10
    SEARCH_UNSOLVABLE = 11
    SEARCH_UNSOLVED_INCOMPLETE = 12
    SEARCH_UNSOLVABLE_WITHIN_BOUND = 13
    TRANSLATE_OUT_OF_MEMORY = 20
    TRANSLATE_OUT_OF_TIME = 21
    SEARCH_OUT_OF_MEMORY = 22
    SEARCH_OUT_OF_TIME = 23
    SEARCH_OUT_OF_MEMORY_AND_TIME = 24
    TRANSLATE_CRITICAL_ERROR = 30
    TRANSLATE_INPUT_ERROR = 31
    SEARCH_CRITICAL_ERROR = 32
    SEARCH_INPUT_ERROR = 33
    SEARCH_UNSUPPORTED = 34
    DRIVER_CRITICAL_ERROR = 35
    DRIVER_INPUT_ERROR = 36
    DRIVER_UNSUPPORTED = 37


INPUT_ERRORS = frozenset(
    {FDExitCode.TRANSLATE_INPUT_ERROR, FDExitCode.SEARCH_INPUT_ERROR, FDExitCode.DRIVER_INPUT_ERROR}
)

_NO_PLAN: dict[FDExitCode, PlanStatus] = {
    FDExitCode.TRANSLATE_UNSOLVABLE: PlanStatus.UNSOLVABLE,
    FDExitCode.SEARCH_UNSOLVABLE: PlanStatus.UNSOLVABLE,
    FDExitCode.SEARCH_UNSOLVED_INCOMPLETE: PlanStatus.INCOMPLETE,
    FDExitCode.SEARCH_UNSOLVABLE_WITHIN_BOUND: PlanStatus.NO_PLAN_WITHIN_BOUND,
    FDExitCode.TRANSLATE_OUT_OF_MEMORY: PlanStatus.OUT_OF_MEMORY,
    FDExitCode.SEARCH_OUT_OF_MEMORY: PlanStatus.OUT_OF_MEMORY,
    FDExitCode.TRANSLATE_OUT_OF_TIME: PlanStatus.TIMEOUT,
    FDExitCode.SEARCH_OUT_OF_TIME: PlanStatus.TIMEOUT,
    FDExitCode.SEARCH_OUT_OF_MEMORY_AND_TIME: PlanStatus.TIMEOUT,
}


def name(code: int | None) -> str:
    """The driver's name of an exit code (`killed` for None, `code N` for unknown ones)."""
    if code is None:
        return "killed"
    try:
        return FDExitCode(code).name
    except ValueError:
        return f"code {code}"


def status(code: int | None, plan_found: bool, optimal_config: bool, killed: bool) -> PlanStatus:
    """What a run of the driver established. `plan_found`: a plan file was written;
    `killed`: our deadline ended the run. A plan is optimal only when an optimal
    configuration finished normally (SUCCESS)."""
    if plan_found:
        if killed:
            return PlanStatus.TIMEOUT if optimal_config else PlanStatus.SOLVED
        if code == FDExitCode.SUCCESS and optimal_config:
            return PlanStatus.SOLVED_OPTIMAL
        return PlanStatus.SOLVED  # the plan itself is replayed against the task by the caller
    if killed:
        return PlanStatus.TIMEOUT
    try:
        return _NO_PLAN.get(FDExitCode(code), PlanStatus.ERROR) if code is not None else PlanStatus.ERROR
    except ValueError:
        return PlanStatus.ERROR

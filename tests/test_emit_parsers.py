"""The committed example domains are read by the AI-Planning `pddl` parser too.

That parser wants `:numeric-fluents` for cost functions, which Fast Downward rejects, so the
requirement is added in memory only (the files never carry it)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

pddl_parser = pytest.importorskip("pddl.parser.domain")
from pddl.parser.problem import ProblemParser  # noqa: E402 - only once importorskip found the package

DOMAINS = Path(__file__).resolve().parents[1] / "domains"
# collect-only partitions (tidy ones, with pick/place/unload: tests/test_tidy_cross_check.py)
FOLDERS = sorted(
    p.parent
    for p in DOMAINS.glob("*/k*/domain.pddl")
    if p.parts[-3] != "bench" and "tidy" not in json.loads((p.parent / "task.json").read_text())
)


def test_there_are_committed_partitions():
    assert len(FOLDERS) >= 5


@pytest.mark.parametrize("folder", FOLDERS, ids=[f"{f.parent.name}/{f.name}" for f in FOLDERS])
def test_ai_planning_parser_reads_every_partition(folder: Path):
    text = (folder / "domain.pddl").read_text()
    assert ":numeric-fluents" not in text
    domain = pddl_parser.DomainParser()(text.replace(":action-costs)", ":action-costs :numeric-fluents)"))
    problem = ProblemParser()((folder / "problem.pddl").read_text())
    assert {a.name for a in domain.actions} == {"goto", "pickup"}
    assert not any(t == "object" for t in domain.types)  # PDDL's root type is never redeclared
    task = json.loads((folder / "task.json").read_text())
    n = len(task["locations"])
    travel = [f for f in problem.init if "travel" in str(f)]
    assert len(travel) == n * n  # every pair, self pairs too (no :equality)
    assert len(problem.objects) == n + len(task["placement"])

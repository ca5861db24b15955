"""Merge a comparison's results into a suite's best known costs (`instances.json`).

The generator proves what it can within its proof budget and otherwise records a
machine-independent local-search bound. A longer comparison proves more and finds cheaper
plans; this writes them back, deterministically: per instance, a proven optimum (any run with
`optimal` 1) sets `proven_optimal` and its cost; otherwise the cheapest plan below the
recorded cost replaces it (`best_known_by` names the solver, `proven_optimal` stays false).
Ties go to the first solver name in sorted order, and the rows' order does not matter, so
the same results always write the same bytes. A contradiction (a proof above a known plan,
two different proven optima) is an error, never merged. Each `<family>/instances.json` is
rewritten and the top-level index rebuilt from them (`suite.merged_index`).

    s3o bench best-known SUITE RESULTS.csv [RESULTS.csv ...]
"""

from __future__ import annotations

import csv
import logging
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from s3o_compile.io.jsonread import read_json_file
from s3o_compile.io.output import write_text_atomic
from s3o_compile.scene import dump_json

log = logging.getLogger(__name__)


def merged_row(row: dict[str, Any], runs: Iterable[dict[str, Any]]) -> dict[str, Any]:
    """`row` of instances.json updated by the runs of its instance (cost "" = no plan)."""
    plans = sorted((int(r["cost"]), str(r["backend"]), int(r["optimal"])) for r in runs if r["cost"] not in ("", None))
    proofs = {c for c, _, opt in plans if opt}
    if len(proofs) > 1:
        raise ValueError(f"{row['instance']}: runs prove different optima {sorted(proofs)}")
    out = dict(row)
    if plans and plans[0][0] < row["best_known_cost"] and row["proven_optimal"]:
        raise ValueError(
            f"{row['instance']}: a plan of {plans[0][0]} below the proven optimum {row['best_known_cost']}"
        )
    if proofs:
        (cost,) = proofs
        if plans[0][0] < cost or (row["proven_optimal"] and cost != row["best_known_cost"]):
            raise ValueError(f"{row['instance']}: a proof of {cost} contradicts a plan of {plans[0][0]}")
        if not row["proven_optimal"]:
            by = min(b for c, b, opt in plans if opt)
            out.update(best_known_cost=cost, proven_optimal=True, best_known_by=by)
    elif plans and plans[0][0] < row["best_known_cost"]:
        out.update(best_known_cost=plans[0][0], best_known_by=plans[0][1])
    return out


def merge(suite: Path, results: Iterable[dict[str, Any]]) -> list[str]:
    """Write the merged best known costs into `suite`; the instances whose row changed."""
    from s3o_compile.bench.suite import merged_index

    by_instance: dict[str, list[dict[str, Any]]] = {}
    for r in results:
        by_instance.setdefault(str(r["instance"]), []).append(r)
    changed = []
    for fam_index in sorted(suite.glob("*/instances.json")):
        doc = read_json_file(fam_index)
        rows = [merged_row(r, by_instance.get(r["instance"], [])) for r in doc["instances"]]
        changed += [b["instance"] for a, b in zip(doc["instances"], rows) if a != b]
        if rows != doc["instances"]:
            write_text_atomic(fam_index, dump_json({**doc, "instances": rows}))
    write_text_atomic(suite / "instances.json", dump_json(merged_index(suite)))
    for inst in changed:
        log.info("%s: best known cost updated", inst)
    return changed


RESULT_COLUMNS = ("instance", "backend", "cost", "optimal")  # what merged_row reads


def read_results(paths: Iterable[str]) -> list[dict[str, Any]]:
    """The rows of `s3o bench run` result CSVs; a missing file or column is bad input."""
    from s3o_compile.errors import InputError

    rows: list[dict[str, Any]] = []
    for p in paths:
        if not Path(p).is_file():
            raise InputError(f"{p}: no such results file")
        with Path(p).open(encoding="utf-8", newline="") as fh:
            reader = csv.DictReader(fh)
            missing = [c for c in RESULT_COLUMNS if c not in (reader.fieldnames or [])]
            if missing:
                raise InputError(f"{p}: not a bench results CSV (no column {missing[0]!r})")
            rows += list(reader)
    return rows

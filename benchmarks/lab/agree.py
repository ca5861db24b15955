"""Do Lab's parsed runs agree with `s3o bench run`'s rows on the same (backend, instance)?

    python benchmarks/lab/agree.py LAB-EVAL/properties ROWS.csv|ROWS.jsonl [...]

Compares coverage, proven optimality, status and cost of every Lab run that has a bench row
(the acceptance test `tests/test_lab.py` does the same on 4 instances); prints the counts and
every disagreement, exit 1 if there is one. CPU times are printed side by side (median ratio),
not compared: they are two measurements of one run each.
"""

from __future__ import annotations

import csv
import json
import statistics
import sys
from pathlib import Path
from typing import Any

SOLVED = ("solved-optimal", "solved")


def read_rows(paths: list[Path]) -> dict[tuple[str, str], dict[str, Any]]:
    out = {}
    for p in paths:
        if p.suffix == ".csv":
            rows: list[dict[str, Any]] = list(csv.DictReader(p.open(encoding="utf-8")))
        else:
            rows = [json.loads(l) for l in p.read_text().splitlines() if l.strip()]
        out.update({(str(r["backend"]), str(r["instance"])): r for r in rows})
    return out


def compare(props: dict[str, dict[str, Any]], rows: dict[tuple[str, str], dict[str, Any]]) -> tuple[int, list[str]]:
    """(runs compared, disagreements as text)."""
    n, bad, ratios = 0, [], []
    for p in props.values():
        r = rows.get((p["backend"], p["instance"]))
        if r is None:
            continue
        n += 1
        mine = (
            int(r["status"] in SOLVED),
            int(r["optimal"]),
            str(r["status"]),
            str(r["cost"]) if r["status"] in SOLVED else "",
        )
        lab = (
            p.get("coverage"),
            p.get("proven_optimal"),
            p.get("status"),
            str(p.get("cost", "")) if p.get("coverage") else "",
        )
        if mine != lab:
            bad.append(f"{p['backend']} {p['instance']}: bench {mine} lab {lab}")
        if float(r["cpu_time_s"]) > 0.05 and p.get("cpu_time"):
            ratios.append(p["cpu_time"] / float(r["cpu_time_s"]))
    if ratios:
        print(f"solver CPU time Lab / bench run: median ratio {statistics.median(ratios):.2f} over {len(ratios)} runs")
    return n, bad


def main() -> int:
    props = json.loads(Path(sys.argv[1]).read_text())
    n, bad = compare(props, read_rows([Path(a) for a in sys.argv[2:]]))
    print(f"{n} runs compared (of {len(props)} Lab runs), {len(bad)} disagree")
    for line in bad:
        print("  " + line)
    return int(bool(bad))


if __name__ == "__main__":
    raise SystemExit(main())

"""How the files of this folder were made: the rows of the two runs (their results.partial.jsonl /
results.csv under /tmp on the machine of the run) merged, killed rows dropped, then the
runner's own report (`s3o_compile.bench.run.write_results`). Kept as the record, not a tool."""

import csv
import json
import sys
from pathlib import Path

sys.path.insert(0, "/work/main")
from s3o_compile.bench.run import write_results

rows = [json.loads(l) for l in open("/tmp/cmp2_interim/results.partial.jsonl") if l.startswith("{")]
rows = [r for r in rows if not r["backend"].startswith("up:")]  # killed during import (pre-fix workers)
for d in ("/tmp/cmp4", "/tmp/cmp3"):
    f = Path(d) / "results.csv"
    src = f if f.is_file() else Path(d) / "results.partial.jsonl"
    if src.suffix == ".csv":
        for r in csv.DictReader(open(src)):
            for k in ("cost", "optimal", "locations", "objects", "expanded", "valid"):
                if r[k] not in ("",):
                    r[k] = int(r[k])
            for k in ("wall_time_s", "cpu_time_s", "peak_memory_mb", "runner_peak_mb"):
                r[k] = float(r[k])
            rows.append(r)
    elif src.is_file():
        rows += [json.loads(l) for l in open(src) if l.startswith("{")]
rows = [r for r in rows if r["status"] != "killed"]  # killed before solving: spawn/imports starved
backends = [
    "clingo",
    "clingo:usc",
    "fd:seq-opt-lmcut",
    "fd:merge-and-shrink",
    "fd:blind",
    "fd:lama-first",
    "fd:seq-sat-lama-2011",
]
fam_order = ["synthetic", "restaurant", "tidy-place", "tidy-capacity", "tidy-both", "homes"]
rows.sort(key=lambda r: (fam_order.index(r["family"]), int(r["instance"].split("/p")[1]), backends.index(r["backend"])))
out = Path(sys.argv[1])
out.mkdir(parents=True, exist_ok=True)
meta = json.loads(Path("/work/main/domains/bench/instances.json").read_text())
write_results(meta, rows, backends, 10.0, out)
print(len(rows))

"""`s3o eval`: the paper's experiment (Section VI) as independent, resumable jobs.

`tasks` generates the restaurant tasks and their difficulty tiers, `jobs` plans one task
with one method and executes the plan several times, `engines` runs jobs on a local
process pool or a Dask scheduler, `store` keeps `results.csv` (append as jobs finish,
resume, sort at the end) and `report` turns it into report.md and figures.
"""

from __future__ import annotations

__all__ = ["tasks", "jobs", "engines", "store", "report", "runner"]

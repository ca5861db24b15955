"""The gallery site (issue 25): the whole `s3o gallery` command over the committed examples,
each page's size, and how fast a generated home's page opens in headless Chromium.

1. `s3o gallery domains/<5 examples> --out TMP` as one process (wall and CPU): once with a copy
   of the committed run records (`examples/gallery/runs/`, what `make gallery` passes) as
   `--cache`, once from scratch (empty cache: every partition solved with clingo and FD, every
   scene grounded and executed). Target: <= 20 s.
2. Every page's size (the examples' and the home's). Target: <= 2 MB.
3. A generated home (`s3o scene generate --kind home --objects N --seed 0`, `s3o-compile`),
   its page built with `--no-execute` (solving alone takes minutes at 60 objects; with
   `--home-execute` also built executed, and that page is the one loaded), then opened in
   headless Chromium through Playwright (system Chromium, as tests/test_gallery_site.py):
   time from navigation start to the load event and to the first frame after the shown
   partition's SVG layer has a non-empty box (two animation frames: drawn, not just parsed),
   median of `--loads`. Target: <= 2 s.

`python -m benchmarks gallery [--objects 60] [--loads 5] [--no-scratch] [--home-execute]`
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import sys
import tempfile
from pathlib import Path
from typing import Any

from benchmarks.harness import ROOT, Table, command, table, write

BUILD_TARGET_S = 20.0
PAGE_TARGET_BYTES = 2 * 1024 * 1024
LOAD_TARGET_S = 2.0
EXAMPLES = ("two-cups", "restaurant-0001", "tidy-home", "bus-tables", "unreachable")
RUNS = ROOT / "examples" / "gallery" / "runs"
BIN = Path(sys.executable).parent

# Before the page's own script: poll each animation frame until the shown layer has a box,
# then take the next frame's time (the frame that painted it).
DRAWN_PROBE = """(() => {
  function seen() {
    const g = document.querySelector('.layer:not(.hidden)');
    if (!g) return false;
    const r = g.getBoundingClientRect();
    return r.width > 0 && r.height > 0;
  }
  function poll() {
    if (seen()) requestAnimationFrame(() => { window.__s3oDrawn = performance.now(); });
    else requestAnimationFrame(poll);
  }
  requestAnimationFrame(poll);
})();"""


def gallery(folders: list[Path], out: Path, cache: Path | None, execute: bool = True) -> dict[str, Any]:
    argv = [str(BIN / "s3o"), "gallery", *map(str, folders), "--out", str(out)]
    argv += ["--cache", str(cache)] if cache else []
    argv += [] if execute else ["--no-execute"]
    wall, cpu, proc = command(argv)
    if proc.returncode:
        print(proc.stderr[-2000:], file=sys.stderr)
    pages = {p.name: p.stat().st_size for p in sorted(out.glob("*.html"))} if out.is_dir() else {}
    return {"wall_s": wall, "cpu_s": cpu, "exit": proc.returncode, "pages": pages}


def home(objects: int, tmp: Path) -> tuple[Path, dict[str, Any]]:
    scene, dom = tmp / "home.json", tmp / "dom"
    argv = ["scene", "generate", "--kind", "home", "--objects", str(objects), "--seed", "0", "--out", str(scene)]
    gen_s, _, gen = command([str(BIN / "s3o"), *argv])
    comp_s, comp_cpu, comp = command([str(BIN / "s3o-compile"), str(scene), "--out", str(dom)])
    if gen.returncode or comp.returncode:
        raise SystemExit(f"home: generate exit {gen.returncode}, compile exit {comp.returncode}: {comp.stderr[-500:]}")
    return dom, {"objects": objects, "generate_s": gen_s, "compile_s": comp_s, "compile_cpu_s": comp_cpu}


def loads(page: Path, n: int) -> list[dict[str, float]]:
    """`n` fresh loads of `page` in headless Chromium: load event and layer drawn, in s."""
    from playwright.sync_api import sync_playwright

    from s3o_exec.gallery.browser import find_browser

    exe = find_browser()
    if exe is None:
        raise SystemExit("no Chromium found (apt-get install chromium, or set S3O_CHROMIUM)")
    out = []
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=exe, args=["--no-sandbox"])
        for _ in range(n):
            ctx = browser.new_context(viewport={"width": 1280, "height": 900})
            tab = ctx.new_page()
            tab.add_init_script(DRAWN_PROBE)
            tab.goto(page.as_uri())
            tab.wait_for_load_state("load")
            tab.wait_for_function("window.__s3oDrawn !== undefined", timeout=60_000)
            t = tab.evaluate(
                """() => { const nav = performance.getEntriesByType('navigation')[0];
                  const fcp = performance.getEntriesByName('first-contentful-paint')[0];
                  return {load: nav.loadEventEnd, drawn: window.__s3oDrawn, fcp: fcp ? fcp.startTime : null}; }"""
            )
            out.append({k: (v / 1000 if v is not None else None) for k, v in t.items()})
            ctx.close()
        browser.close()
    return out


QUICK = {"objects": 10, "loads": 2, "no_scratch": True}


def options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--objects", type=int, default=60, help="objects of the generated home (default 60)")
    p.add_argument("--loads", type=int, default=5, help="browser loads of the home's page (default 5)")
    p.add_argument("--no-scratch", action="store_true", help="skip the build without run records")
    p.add_argument("--home-execute", action="store_true", help="also build the home's page with execution")


def run(args: argparse.Namespace) -> int:
    folders = [ROOT / "domains" / s for s in EXAMPLES]
    doc: dict[str, Any] = {
        "benchmark": "gallery",
        "targets": {"build_s": BUILD_TARGET_S, "page_bytes": PAGE_TARGET_BYTES, "load_s": LOAD_TARGET_S},
    }
    builds = Table("build", "pages", "largest KiB", "wall s", "cpu s", "exit")
    with tempfile.TemporaryDirectory() as name:
        tmp = Path(name)
        runs = []
        for kind in ("cached", "scratch"):
            if kind == "scratch" and args.no_scratch:
                continue
            cache = tmp / f"runs-{kind}"
            shutil.copytree(RUNS, cache) if kind == "cached" else cache.mkdir()
            r = {"build": kind, **gallery(folders, tmp / f"site-{kind}", cache)}
            runs.append(r)
            builds.add(
                kind,
                len(r["pages"]),
                round(max(r["pages"].values(), default=0) / 1024),
                r["wall_s"],
                r["cpu_s"],
                r["exit"],
            )
        dom, made = home(args.objects, tmp)
        kinds = ["no-execute"] + (["execute"] if args.home_execute else [])
        for kind in kinds:
            r = {
                "build": f"home-{args.objects} {kind}",
                **gallery([dom], tmp / f"home-{kind}", None, kind == "execute"),
            }
            runs.append(r)
            builds.add(
                r["build"],
                len(r["pages"]),
                round(max(r["pages"].values(), default=0) / 1024),
                r["wall_s"],
                r["cpu_s"],
                r["exit"],
            )
        page = next((tmp / f"home-{kinds[-1]}").glob("home-*.html"))
        timings = loads(page, args.loads)
    sizes = [(r["build"], name, size) for r in runs for name, size in r["pages"].items()]
    table(("build", "page", "KiB", "<= 2 MB"), ((b, n, round(s / 1024), s <= PAGE_TARGET_BYTES) for b, n, s in sizes))
    table(
        ("load", "load event s", "drawn s", "first paint s"),
        ((i + 1, t["load"], t["drawn"], t["fcp"]) for i, t in enumerate(timings)),
    )
    load_med = statistics.median(t["load"] for t in timings)
    drawn_med = statistics.median(t["drawn"] for t in timings)
    summary = {
        "build_cached_s": runs[0]["wall_s"],
        "build_scratch_s": next((r["wall_s"] for r in runs if r["build"] == "scratch"), None),
        "largest_page_bytes": max(s for _, _, s in sizes),
        "home_page": page.name,
        "home_page_built": kinds[-1],
        "home_page_bytes": max(r["pages"].get(page.name, 0) for r in runs),
        "home_load_median_s": load_med,
        "home_drawn_median_s": drawn_med,
    }
    examples = [r for r in runs if r["build"] in ("cached", "scratch")]
    summary["build_ok"] = all(r["wall_s"] <= BUILD_TARGET_S and r["exit"] == 0 for r in examples)
    summary["pages_ok"] = summary["largest_page_bytes"] <= PAGE_TARGET_BYTES
    summary["load_ok"] = max(load_med, drawn_med) <= LOAD_TARGET_S  # loaded and drawn
    print(
        f"build: {'ok' if summary['build_ok'] else 'TARGET MISSED'}; pages: "
        f"{'ok' if summary['pages_ok'] else 'TARGET MISSED'}; home page load: {'ok' if summary['load_ok'] else 'TARGET MISSED'}"
    )
    write(args.out, {**doc, "home": made, "builds": runs, "loads": timings, "summary": summary})
    return 0

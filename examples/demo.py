"""`make demo`: the whole pipeline on the example scenes, one printed command at a time.

Every step is an ordinary s3o command, so the output doubles as a tutorial: copy any line
printed after `$` into a shell (inside `.venv`) and it does the same thing.
"""

from __future__ import annotations

import shlex
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCENES = ROOT / "examples" / "scenes"
OUT = ROOT / "out" / "demo"
BIN = Path(sys.executable).parent


def run(*args: str, ok: tuple[int, ...] = (0,)) -> int:
    exe = BIN / args[0]
    print(f"$ {shlex.join(args)}", flush=True)
    code = subprocess.run([str(exe), *args[1:]], cwd=ROOT).returncode
    if code not in ok:
        sys.exit(f"demo: `{shlex.join(args)}` exited with {code}")
    return code


def rel(path: Path) -> str:
    return str(path.relative_to(ROOT))


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    scenes = sorted(SCENES.glob("*.json"))
    print("== 1. scenes: validate and draw what the ceiling camera and the robot's map show")
    for scene in scenes:
        run("s3o", "scene", "check", rel(scene))
        run("s3o", "scene", "render", rel(scene), "--out", rel(OUT / f"{scene.stem}.png"))
        run("s3o", "scene", "render", rel(scene), "--map", "--out", rel(OUT / f"{scene.stem}-map.png"))

    scene = SCENES / "restaurant-0001.json"
    domains = OUT / "domains"
    folder = domains / scene.stem
    print("== 2. compile the top-K optimised state spaces into PDDL + ASP")
    run("s3o-compile", rel(scene), "--out", rel(domains), "--force")
    print("== 3. solve the best state space with two backends and validate the plans")
    run("s3o", "solve", rel(folder / "k1"), "--backend", "clingo", "--validate", "--out", rel(OUT / "k1.clingo.plan"))
    run(
        "s3o",
        "solve",
        rel(folder / "k1"),
        "--backend",
        "fd:seq-opt-lmcut",
        "--validate",
        "--out",
        rel(OUT / "k1.fd.plan"),
    )
    print("== 4. ground the symbols to base poses with CMA-ES (GROP*), 20 reproducible iterations")
    run(
        "s3o-ground",
        rel(folder),
        "--method",
        "s3o-grop*",
        "--iterations",
        "20",
        "--seed",
        "0",
        "--out",
        rel(OUT / "plan.json"),
        "--trace-samples",
        rel(OUT / "cmaes-samples.png"),
    )
    print("== 5. execute the plan in DART among the unmapped chairs")
    run(
        "s3o-exec",
        rel(OUT / "plan.json"),
        "--scene",
        rel(scene),
        "--seed",
        "0",
        "--out",
        rel(OUT / "result.json"),
        "--trace",
        rel(OUT / "trace.png"),
    )
    print("== 5b. the same plan closed loop: re-ground the rest of the task after a failed goto or pick")
    run(
        "s3o-exec",
        rel(OUT / "plan.json"),
        "--scene",
        rel(scene),
        "--seed",
        "0",
        "--closed-loop",
        "--domains",
        rel(folder),
        "--out",
        rel(OUT / "result-closed-loop.json"),
    )
    print("== 6. all of it in one command: compile + ground + execute")
    run("s3o", "run", rel(scene), "--method", "s3o-grop*", "--iterations", "10", "--out", rel(OUT / "run"))
    print("== 7. tidy home (the paper's real-robot demo): picks and places merged, a collect/pick/place plan")
    tidy = SCENES / "tidy-home.json"
    run("s3o-compile", rel(tidy), "--out", rel(domains), "--force")
    run("s3o", "solve", rel(domains / tidy.stem / "k1"), "--backend", "clingo", "--validate")
    run(
        "s3o-ground",
        rel(domains / tidy.stem),
        "--method",
        "s3o-grop*",
        "--iterations",
        "10",
        "--seed",
        "0",
        "--out",
        rel(OUT / "tidy-plan.json"),
    )
    run(
        "s3o-exec",
        rel(OUT / "tidy-plan.json"),
        "--scene",
        rel(tidy),
        "--seed",
        "1",
        "--out",
        rel(OUT / "tidy-result.json"),
    )
    print(f"demo: everything is under {rel(OUT)}/ (overview: {rel(folder / 'overview.png')})")


if __name__ == "__main__":
    main()

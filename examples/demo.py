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


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    scenes = sorted(SCENES.glob("*.json"))
    for scene in scenes:
        run("s3o", "scene", "check", str(scene.relative_to(ROOT)))
        run("s3o", "scene", "render", str(scene.relative_to(ROOT)), "--out", str((OUT / f"{scene.stem}.png").relative_to(ROOT)))
        run("s3o", "scene", "render", str(scene.relative_to(ROOT)), "--map", "--out", str((OUT / f"{scene.stem}-map.png").relative_to(ROOT)))
    print(f"demo: wrote the images of {len(scenes)} scenes under {OUT.relative_to(ROOT)}/")


if __name__ == "__main__":
    main()

"""The example gallery: every example scene compiled, its overview image and a Markdown index.

`python examples/gallery.py` (or `make gallery`) rebuilds `examples/gallery/` (one
`<scene>.png` per example scene and `README.md` with each partition's locations, score and
probability) and `domains/<scene>/` (the compiled example scenes that are committed, so a
test can tell when they are stale). Both folders are replaced atomically.
"""

from __future__ import annotations

import argparse
import json
import shutil
import tempfile
from collections.abc import Sequence
from pathlib import Path

from s3o_compile.cli.common import setup_logging
from s3o_compile.compiler import compile_scene
from s3o_compile.io.output import atomic_folder
from s3o_compile.scene import load_scene

ROOT = Path(__file__).resolve().parents[1]


def index_markdown(compiled: list[Path]) -> str:
    """The gallery's README: one section per scene, one table row per kept partition."""
    lines = [
        "# Gallery: compiled example scenes",
        "",
        "Built by `make gallery` (`python examples/gallery.py`) from `examples/scenes/`;",
        "each image is the scene's `overview.png`: the overhead camera image with the feasibility",
        "heatmap, then each kept partition's locations in colour (crosses: representative poses).",
        "In tidy scenes a place target's site is `place:<object>` and the drop-off's `drop-off:<table>`;",
        "the images outline the drop-off table and draw an arrow from each placed object to its target.",
        "",
    ]
    for folder in compiled:
        m = json.loads((folder / "manifest.json").read_text())
        lines += [
            f"## {m['scene']}",
            "",
            f"State space `{m['state_space']}`, feasibility `{m['feasibility']}`, {m['candidates_total']} candidates "
            f"({m['search']} search)"
            + (f"; infeasible: {', '.join(m['infeasible_objects'])}" if m["infeasible_objects"] else "")
            + ".",
            "",
            f"![{m['scene']}]({m['scene']}.png)",
            "",
            "| rank | score | probability | locations |",
            "|---:|---:|---:|---|",
        ]
        for p in m["partitions"]:
            locs = "; ".join(f"{l['id']}: {', '.join(l['objects'])}" for l in p["locations"])
            lines.append(f"| {p['rank']} | {p['score']:.4f} | {p['probability']:.3f} | {locs} |")
        lines.append("")
    return "\n".join(lines)


def build(scenes: Sequence[Path], gallery: Path, domains: Path | None) -> list[Path]:
    """Compile `scenes`, write the gallery (and the compiled folders into `domains`)."""
    with tempfile.TemporaryDirectory() as tmp:
        compiled = [compile_scene(load_scene(s), Path(tmp), force=True) for s in sorted(scenes)]
        with atomic_folder(gallery, force=True, marker="README.md") as out:
            for folder in compiled:
                shutil.copyfile(folder / "overview.png", out / f"{folder.name}.png")
            (out / "README.md").write_text(index_markdown(compiled), encoding="utf-8")
        if domains is not None:
            for folder in compiled:
                with atomic_folder(domains / folder.name, force=True) as out:
                    shutil.copytree(folder, out, dirs_exist_ok=True)
        return [gallery / f"{f.name}.png" for f in compiled]


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="s3o gallery", description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", type=Path, default=ROOT / "examples" / "scenes")
    parser.add_argument("--out", type=Path, default=ROOT / "examples" / "gallery")
    parser.add_argument(
        "--domains", type=Path, default=ROOT / "domains", help="where the compiled scenes go ('' to skip)"
    )
    args = parser.parse_args(argv)
    setup_logging(0)
    scenes = sorted(args.scenes.glob("*.json"))
    build(scenes, args.out, args.domains if str(args.domains) else None)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

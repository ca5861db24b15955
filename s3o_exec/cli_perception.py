"""`s3o perception dataset|train|heatmap|evaluate|reproduce`: the learned feasibility model.

Lives in s3o_exec because the dataset and the evaluation need DART trials; torch is reached
only through `s3o_compile.learning.fcn`, imported inside the handlers.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

import numpy as np

from s3o_compile.cli import types as T
from s3o_compile.errors import InputError
from s3o_compile.io.output import write_text_atomic
from s3o_compile.learning.calibration import METHODS as CALIBRATIONS
from s3o_compile.scene import dump_json
from s3o_exec.perception_report import kind_table, print_report
from s3o_exec.perception_train import train_and_save

DATA_DEFAULTS = {"scenes": 1500, "trials": 1000, "epochs": 12}
EVAL_DEFAULTS = {"scenes": 20, "repeats": 100, "resolution": 0.1}


def register(subparsers: argparse._SubParsersAction) -> None:
    top = subparsers.add_parser(
        "perception", help="learned feasibility: DART-labelled data, FCN training, heatmaps, evaluation"
    )
    sub = top.add_subparsers(
        dest="perception_command", required=True, metavar="{dataset,train,heatmap,evaluate,reproduce}"
    )

    ds = sub.add_parser("dataset", help="crops of generated restaurants (or homes) labelled by DART pick trials")
    ds.add_argument("--scenes", type=T.count(1, 100_000), required=True, help="number of generated scenes")
    ds.add_argument("--trials-per-object", type=T.count(1, 100_000), required=True)
    ds.add_argument("--out", type=T.output_folder, required=True, help="folder to write (data.npz + card.json)")
    _dataset_options(ds)
    ds.add_argument("--force", action="store_true", help="replace an existing folder")
    ds.set_defaults(handler=cmd_dataset)

    tr = sub.add_parser(
        "train", help="train the FCN from scratch on dataset folders (joined, e.g. restaurants + homes)"
    )
    tr.add_argument("data", type=Path, nargs="+", help="dataset folder(s); each holds out its own last scenes")
    tr.add_argument(
        "--out", type=T.output_file, required=True, help="weight file to write (.pt); a .json log goes beside it"
    )
    _train_options(tr)
    tr.set_defaults(handler=cmd_train)

    hm = sub.add_parser("heatmap", help="draw a scene's feasibility heatmaps over its overhead image")
    hm.add_argument("scene", type=Path)
    hm.add_argument("--out", type=T.output_file, required=True, help="PNG file to write")
    hm.add_argument("--weights", type=Path, default=None, help="weight file (default: the shipped one)")
    hm.add_argument("--feasibility", default="learned", help="model name when no --weights is given (default learned)")
    hm.add_argument("--object", default=None, help="only this object's heatmap (default: the maximum over all)")
    hm.add_argument("--scale", type=T.count(1, 32), default=3, help="pixels per map pixel in the PNG (default 3)")
    hm.set_defaults(handler=cmd_heatmap)

    ev = sub.add_parser("evaluate", help="AUC / MAE / top-1 partition agreement against DART Monte-Carlo truth")
    ev.add_argument("weights", type=Path, nargs="?", default=None, help="weight file (default: the shipped one)")
    ev.add_argument(
        "--models",
        nargs="+",
        default=None,
        metavar="NAME",
        help="feasibility models to compare instead (e.g. learned-restaurant learned-home geometric)",
    )
    _eval_options(ev)
    ev.add_argument("--out", type=T.output_file, default=None, help="JSON report to write")
    ev.set_defaults(handler=cmd_evaluate)

    rp = sub.add_parser("reproduce", help="the shipped model in one command: dataset, training, evaluation")
    rp.add_argument("--work", type=T.output_folder, required=True, help="folder for the dataset, weights and reports")
    rp.add_argument("--scenes", type=T.count(1, 100_000), default=DATA_DEFAULTS["scenes"])
    rp.add_argument("--trials-per-object", type=T.count(1, 100_000), default=DATA_DEFAULTS["trials"])
    _dataset_options(rp)
    _train_options(rp)
    _eval_options(rp, prefix="eval-")
    rp.set_defaults(handler=cmd_reproduce)


def _scene_options(p: argparse.ArgumentParser, prefix: str = "") -> None:
    p.add_argument(
        f"--{prefix}kind",
        choices=("restaurant", "home"),
        default="restaurant",
        help="generated scenes: restaurant (default, what the shipped model was trained on) or home",
    )
    p.add_argument(f"--{prefix}objects", default=None, help="objects per scene, N or LO-HI (default 5-7; 10 for homes)")
    p.add_argument(f"--{prefix}rooms", default=None, help="homes only: rooms per home, N or LO-HI (default 2-3)")
    p.add_argument(
        f"--{prefix}robot",
        default=None,
        metavar="NAME|FILE",
        help="a URDF robot (shipped name or s3o-robot/1 file) in every scene; its own trials label the data "
        "(default: the built-in robot)",
    )


HOME_EVAL_DEFAULTS = {"objects": "10", "rooms": "2-3"}  # small homes: the truth costs DART trials per cell


def scene_spec(
    kind: str, objects: str | None, rooms: str | None, option: str = "--", robot: str | None = None
):  # -> SceneSpec
    """The generated scenes the options name (one-line errors naming the option)."""
    from dataclasses import replace

    from s3o_exec.robot_choice import check_robot

    check_robot(robot)
    return replace(_scene_spec(kind, objects, rooms, option), robot=robot)


def _scene_spec(kind: str, objects: str | None, rooms: str | None, option: str):  # -> SceneSpec
    from s3o_compile.cli.scene import parse_range
    from s3o_exec.perception_data import SceneSpec

    if kind == "home":
        from s3o_compile.scene.home_spec import MAX_OBJECTS, MAX_ROOMS, ROOMS

        n = parse_range(objects or HOME_EVAL_DEFAULTS["objects"], f"{option}objects")
        r = parse_range(rooms or HOME_EVAL_DEFAULTS["rooms"], f"{option}rooms")
        if not ROOMS[0] <= r[0] <= r[1] <= MAX_ROOMS:
            raise InputError(f"{option}rooms: need {ROOMS[0]} <= LO <= HI <= {MAX_ROOMS}, got {rooms!r}")
        if n[1] > MAX_OBJECTS:
            raise InputError(f"{option}objects: a home holds at most {MAX_OBJECTS} objects, got {objects!r}")
        return SceneSpec("home", n, r)
    from s3o_compile.scene.generator import MAX_OBJECTS as MAX_RESTAURANT

    if rooms is not None:
        raise InputError(f"{option}rooms: only for {option}kind home")
    n = parse_range(objects or "5-7", f"{option}objects")
    if n[1] > MAX_RESTAURANT:
        raise InputError(f"{option}objects: a restaurant holds at most {MAX_RESTAURANT} objects, got {objects!r}")
    return SceneSpec("restaurant", n)


def _dataset_options(p: argparse.ArgumentParser) -> None:
    _scene_options(p)
    p.add_argument("--first-seed", type=T.seed, default=0, help="generator seed of the first scene (default 0)")
    p.add_argument("--seed", type=T.seed, default=0, help="seed of base sampling and landing noise")
    p.add_argument("--pixels", type=T.count(8, 1024), default=64, help="crop size in pixels (default 64)")
    p.add_argument(
        "--size-m", type=T.metres(0.0, 100.0, allow_low=False), default=4.0, help="crop side in metres (default 4)"
    )
    p.add_argument(
        "--resolution", type=T.metres(0.005, 10.0), default=0.05, help="overhead image resolution (default 0.05 m)"
    )
    p.add_argument("--workers", type=T.count(1, 1024), default=2, help="processes (default 2)")
    _dask_option(p)


def _dask_option(p: argparse.ArgumentParser, prefix: str = "") -> None:
    p.add_argument(
        f"--{prefix}dask",
        metavar="ADDR",
        default=None,
        help="run the DART trials on the Dask scheduler at ADDR instead of local processes (the same bytes)",
    )


def _train_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--epochs", type=T.count(1, 100_000), default=DATA_DEFAULTS["epochs"])
    p.add_argument("--batch-size", type=T.count(1, 65_536), default=32)
    p.add_argument("--lr", type=T.positive_float(10.0), default=2e-3)
    p.add_argument("--train-seed", type=T.seed, default=0)
    p.add_argument(
        "--init",
        type=Path,
        default=None,
        help="start from these weights (.pt) instead of from scratch (fine-tuning, e.g. the shipped fcn.pt "
        "for a robot's own trials)",
    )
    p.add_argument(
        "--val-fraction",
        type=T.positive_float(0.9),
        default=0.1,
        help="share of scenes held out for the per-epoch metric",
    )
    p.add_argument(
        "--threads",
        type=T.count(1, 256),
        default=1,
        help="torch threads (default 1: fastest on a shared 2-core machine)",
    )
    p.add_argument(
        "--calibrate",
        choices=CALIBRATIONS,
        default=None,
        help="fit a monotone calibration of the network's probabilities to the validation scenes' trials "
        "and store it in the weights (applied by the learned model; default: none)",
    )


def _eval_options(p: argparse.ArgumentParser, prefix: str = "") -> None:
    if not prefix:  # `reproduce` evaluates on the scenes it trains on
        _scene_options(p)
        p.add_argument(
            "--no-top1", action="store_true", help="skip S3O's top-1 partition agreement (one optimise per scene)"
        )
    p.add_argument(
        f"--{prefix}scenes", type=T.count(1, 100_000), default=EVAL_DEFAULTS["scenes"], help="held-out generated scenes"
    )
    p.add_argument(
        f"--{prefix}first-seed", type=T.seed, default=None, help="seed of the first held-out scene (default 1000000)"
    )
    p.add_argument(
        f"--{prefix}repeats",
        type=T.count(1, 100_000),
        default=EVAL_DEFAULTS["repeats"],
        help="DART trials per evaluated cell",
    )
    p.add_argument(
        f"--{prefix}resolution",
        type=T.metres(0.005, 10.0),
        default=EVAL_DEFAULTS["resolution"],
        help="grid of the evaluated cells (m)",
    )
    p.add_argument(f"--{prefix}workers", type=T.count(1, 1024), default=2)
    _dask_option(p, prefix)
    p.add_argument(
        f"--{prefix}truth-cache", type=T.output_folder, default=None, help="folder caching the Monte-Carlo truth"
    )


def _positive(value: float, option: str) -> None:
    if not value > 0:
        raise InputError(f"{option}: must be > 0, got {value:g}")


# -- handlers ------------------------------------------------------------------------------


def cmd_dataset(args: argparse.Namespace) -> int:
    from s3o_compile.learning.dataset import save_dataset

    data = _make_dataset(args, args.scenes, args.trials_per_object)
    save_dataset(args.out, data, force=args.force)
    gen = data.generation
    print(
        f"wrote {args.out}: {len(data)} crops, {data.card['samples'] * args.trials_per_object} trials "
        f"in {gen['seconds']:.1f} s ({gen['trials_per_second']:.0f} trials/s)"
    )
    return 0


def _make_dataset(args: argparse.Namespace, scenes: int, trials: int):  # -> Dataset
    from tqdm import tqdm

    from s3o_exec.perception_data import build_dataset

    if scenes < 1 or trials < 1:
        raise InputError("--scenes and --trials-per-object: must be at least 1")
    _positive(args.size_m, "--size-m")
    _positive(args.resolution, "--resolution")
    if args.pixels < 16 or args.pixels % 16:
        raise InputError(f"--pixels: must be a positive multiple of 16, got {args.pixels}")
    spec = scene_spec(args.kind, args.objects, args.rooms, robot=args.robot)
    seeds = spec.seeds(args.first_seed, scenes)
    with tqdm(total=scenes, desc="scenes", unit="scene", file=sys.stderr, disable=None) as bar:
        return build_dataset(
            seeds,
            trials,
            args.seed,
            args.pixels,
            args.size_m,
            args.resolution,
            workers=args.workers,
            progress=bar.update,
            spec=spec,
            dask=args.dask,
        )


def cmd_train(args: argparse.Namespace) -> int:
    from s3o_compile.learning.dataset import load_dataset

    train_and_save([load_dataset(d) for d in args.data], args, args.out)
    return 0


def cmd_heatmap(args: argparse.Namespace) -> int:
    from s3o_compile.feasibility import check_heatmaps, get_feasibility
    from s3o_compile.feasibility.learned import LearnedFeasibility
    from s3o_compile.scene import load_scene
    from s3o_compile.world.maps import GridFrame
    from s3o_compile.world.overhead import render_overhead, write_png

    scene = load_scene(args.scene)
    model = LearnedFeasibility(args.weights) if args.weights is not None else get_feasibility(args.feasibility)
    frame = GridFrame.for_scene(scene)
    heat = check_heatmaps(model.heatmaps(scene, frame), scene, frame, model.name)
    if args.object is not None:
        ids = [o.id for o in scene.objects]
        if args.object not in ids:
            raise InputError(f"--object: {args.object!r} is not an object of {scene.name} ({', '.join(ids)})")
        heat = heat[ids.index(args.object)][None]
    if not 1 <= args.scale <= 16:
        raise InputError(f"--scale: must be 1..16, got {args.scale}")
    picture = overlay(render_overhead(scene, frame), heat.max(axis=0, initial=0.0))
    picture = np.repeat(np.repeat(picture, args.scale, axis=0), args.scale, axis=1)  # crisp map pixels
    write_png(args.out, picture)
    print(f"wrote {args.out} ({model.name}, {len(heat)} heatmap(s), max {float(heat.max(initial=0.0)):.2f})")
    return 0


def overlay(image: np.ndarray, heat: np.ndarray) -> np.ndarray:
    """The overhead image with a heatmap blended in (viridis, opacity grows with the value)."""
    from matplotlib import colormaps

    colour = (colormaps["viridis"](heat)[..., :3] * 255.0).astype(np.float32)
    alpha = np.clip(heat * 1.5, 0.0, 0.8)[..., None]
    return np.clip(image.astype(np.float32) * (1 - alpha) + colour * alpha, 0, 255).astype(np.uint8)


def cmd_evaluate(args: argparse.Namespace) -> int:
    if args.models is not None and args.weights is not None:
        raise InputError("--models: give either a weight file or --models, not both")
    report = _evaluate(
        args.models if args.models is not None else args.weights,
        args.scenes,
        args.first_seed,
        args.repeats,
        args.resolution,
        args.workers,
        args.truth_cache,
        spec=scene_spec(args.kind, args.objects, args.rooms, robot=args.robot),
        top1=not args.no_top1,
        dask=args.dask,
    )
    print_report(report)
    if args.out:
        write_text_atomic(args.out, dump_json(report))
    return 0


def _evaluate(
    weights: Path | list[str] | None,  # a weight file (`learned` vs geometric) or model names
    scenes: int,
    first_seed: int | None,
    repeats: int,
    resolution: float,
    workers: int,
    cache: Path | None,
    spec=None,  # SceneSpec | None: restaurants of 5-7 objects
    top1: bool = True,
    dask: str | None = None,
) -> dict:
    from s3o_compile.feasibility import get_feasibility
    from s3o_compile.feasibility.learned import LearnedFeasibility
    from s3o_exec.perception_data import EVAL_FIRST_SEED, evaluate_models

    if scenes < 1 or repeats < 1:
        raise InputError("--scenes and --repeats: must be at least 1")
    _positive(resolution, "--resolution")
    first = EVAL_FIRST_SEED if first_seed is None else first_seed
    models: dict[str, Any]
    if isinstance(weights, list):
        models = {name: get_feasibility(name) for name in dict.fromkeys(weights)}
    else:
        models = {"learned": LearnedFeasibility(weights), "geometric": get_feasibility("geometric")}
    report = evaluate_models(
        models,
        (spec or scene_spec("restaurant", None, None)).seeds(first, scenes),
        repeats,
        resolution,
        workers=workers,
        cache=cache,
        spec=spec,
        top1=top1,
        dask=dask,
    )
    files = {n: str(m.weights) for n, m in models.items() if isinstance(m, LearnedFeasibility)}
    report["weights"] = files["learned"] if "learned" in files and len(models) == 2 else files
    report["bar"] = {"auc_min": 0.95, "mae_max": 0.08}
    passed = {n: bool(m["auc"] >= 0.95 and m["mae"] <= 0.08) for n, m in report["models"].items()}
    report["meets_bar"] = passed["learned"] if isinstance(report["weights"], str) else passed
    return report


def cmd_reproduce(args: argparse.Namespace) -> int:
    from s3o_compile.learning.dataset import save_dataset

    work = args.work
    work.mkdir(parents=True, exist_ok=True)
    data = _make_dataset(args, args.scenes, args.trials_per_object)
    save_dataset(work / "data", data, force=True)
    log = train_and_save([data], args, work / "fcn.pt")
    report = _evaluate(
        work / "fcn.pt",
        args.eval_scenes,
        args.eval_first_seed,
        args.eval_repeats,
        args.eval_resolution,
        args.eval_workers,
        args.eval_truth_cache or work / "truth",
        spec=scene_spec(args.kind, args.objects, args.rooms, robot=args.robot),
        dask=args.eval_dask or args.dask,
    )
    report["train_seconds"] = log["train"]["seconds"]
    write_text_atomic(work / "evaluation.json", dump_json(report))
    print_report(report)
    return 0


def main(argv: list[str] | None = None) -> int:
    """`python -m s3o_exec.cli_perception ...`: the same commands without the umbrella."""
    from s3o_compile.cli.common import Parser, run_command, setup_logging

    parser = Parser(prog="s3o")
    parser.add_argument("-v", "--verbose", action="count", default=0)
    register(parser.add_subparsers(dest="command", required=True, parser_class=Parser))
    args = parser.parse_args(["perception", *(sys.argv[1:] if argv is None else argv)])
    setup_logging(args.verbose)
    return run_command(args.handler, args)


if __name__ == "__main__":
    sys.exit(main())

__all__ = ["register", "overlay", "kind_table", "scene_spec", "main"]

"""`s3o perception train`: hold out each dataset's last scenes, train the FCN (through
`s3o_compile.learning.fcn`, the one torch module) on the rest joined, write the weights and
a JSON log beside them (the model card's `fcn*.json`)."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from s3o_compile.errors import InputError
from s3o_compile.io.output import write_text_atomic
from s3o_compile.scene import dump_json


def _split(data, fraction: float):  # -> (train Dataset, validation Dataset, validation seeds)
    """Hold out the last `fraction` of a dataset's scenes (by generator seed)."""
    seeds = np.unique(data.scene_seed)
    n_val = int(round(fraction * len(seeds)))
    val_seeds = seeds[len(seeds) - n_val :] if n_val else seeds[:0]
    is_val = np.isin(data.scene_seed, val_seeds)
    return data.subset(np.flatnonzero(~is_val)), data.subset(np.flatnonzero(is_val)), val_seeds


def train_and_save(datasets: list, args: argparse.Namespace, out: Path) -> dict:
    from tqdm import tqdm

    from s3o_compile.learning.dataset import join
    from s3o_compile.learning.fcn import WIDTHS, parameter_count, save_weights, train

    if args.epochs < 1 or args.batch_size < 1:
        raise InputError("--epochs and --batch-size: must be at least 1")
    if not 0 <= args.val_fraction < 1:
        raise InputError(f"--val-fraction: must be in [0, 1), got {args.val_fraction:g}")
    if getattr(args, "calibrate", None) and args.val_fraction <= 0:
        raise InputError("--calibrate: needs validation scenes to fit on (--val-fraction > 0)")
    data = join(datasets)  # checks that the parts fit together
    # Each part holds out its own last scenes, so the validation set has every kind of scene.
    splits = [_split(d, args.val_fraction) for d in datasets]
    train_part, val_part = join([t for t, _, _ in splits]), join([v for _, v, _ in splits])
    held_out = [[int(s) for s in v[:1]] + [int(s) for s in v[-1:]] for _, _, v in splits]
    batches = -(-len(train_part) // args.batch_size)
    bar = tqdm(total=args.epochs * batches, desc="training", unit="batch", file=sys.stderr, disable=None)

    def on_batch(epoch: int, b: int, loss: float) -> None:
        bar.update(1)
        bar.set_postfix(epoch=epoch, bce=f"{loss:.4f}")

    def on_epoch(epoch: int, record: dict) -> None:
        val = f", val bce {record['val_bce']:.4f}, val AUC {record['val_auc']:.4f}" if "val_bce" in record else ""
        bar.write(f"epoch {epoch}/{args.epochs}: train bce {record['train_bce']:.4f}{val} ({record['seconds']:.0f} s)")

    start = time.perf_counter()
    model, history = train(
        train_part,
        val_part,
        epochs=args.epochs,
        batch_size=args.batch_size,
        lr=args.lr,
        seed=args.train_seed,
        threads=args.threads,
        on_batch=on_batch,
        on_epoch=on_epoch,
        init=getattr(args, "init", None),
    )
    bar.close()
    seconds = time.perf_counter() - start
    card = data.card
    meta = {
        "widths": list(WIDTHS),
        "channels": 5,
        "pixels": data.pixels,
        "size_m": data.size_m,
        "resolution": float(card.get("resolution", 0.05)),
        "robot": dict(card.get("robot", {})),
        "parameters": parameter_count(model),
    }
    if "trained_on" in card:
        meta["trained_on"] = card["trained_on"]
    if getattr(args, "calibrate", None):
        meta["calibration"] = _calibration(model, val_part, args.calibrate, held_out)
    save_weights(out, model, meta)
    log = {
        "meta": meta,
        "data": card,
        **({"generation": data.generation} if data.generation else {}),  # the dataset's timing
        "train": {
            "crops": len(train_part),
            "val_crops": len(val_part),
            "val_scene_seeds": held_out[0] if len(held_out) == 1 else held_out,  # [first, last] per part
            "epochs": args.epochs,
            "batch_size": args.batch_size,
            "lr": args.lr,
            "seed": args.train_seed,
            "threads": args.threads,
            **({"init": Path(args.init).name} if getattr(args, "init", None) else {}),
            "seconds": round(seconds, 1),
        },
        "history": [{k: round(v, 5) for k, v in h.items()} for h in history],
    }
    write_text_atomic(out.with_suffix(".json"), dump_json(log))
    print(f"wrote {out} ({out.stat().st_size / 1e6:.2f} MB, {meta['parameters']} parameters, {seconds:.0f} s)")
    return log


def _calibration(model, val, method: str, held_out: list) -> dict:
    """The network's calibration fitted to the held-out validation scenes' pick outcomes
    (`s3o_compile.learning.calibration`): data the weights were not fitted to."""
    from s3o_compile.learning.calibration import fit
    from s3o_compile.learning.dataset import model_inputs
    from s3o_compile.learning.fcn import predict

    if len(val) == 0:
        raise InputError("--calibrate: the validation scenes hold no crops")
    probs = predict(model, model_inputs(val.images, val.size_m))
    try:
        record = fit(method, probs, val.trials, val.successes)
    except ValueError as exc:
        raise InputError(f"--calibrate: {exc}") from exc
    record["fitted_on"]["val_scene_seeds"] = held_out[0] if len(held_out) == 1 else held_out
    return record


__all__ = ["train_and_save"]

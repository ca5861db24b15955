"""The text report of `s3o perception evaluate`: overall metrics, the per-kind Markdown table
(the model card's), the through-wall split and the quality bar."""

from __future__ import annotations


def print_report(report: dict) -> None:
    t = report["truth"]
    print(
        f"{report['scenes']['count']} held-out scenes, {report['scenes']['objects']} objects, {t['cells']} cells x "
        f"{t['n_repeats']} DART trials (grid {t['resolution']:g} m)"
    )
    print(f"{'model':<18} {'AUC':>7} {'MAE':>7} {'MAE act.':>9} {'top-1 agree':>12} {'s/scene':>8}")
    for name, m in report["models"].items():
        top = f"{m['top1_agreement']:12.2f}" if "top1_agreement" in m else f"{'-':>12}"
        print(f"{name:<18} {m['auc']:7.4f} {m['mae']:7.4f} {m['mae_active']:9.4f} {top} {m['seconds_per_scene']:8.3f}")
    print(kind_table(report))
    sides = {"through": "crosses a wall (mapped obstacle)", "clear": "crosses no wall"}
    for side, models in report.get("by_wall", {}).items():
        text = ", ".join(f"{n} MAE {m['mae']:.4f}" for n, m in models.items())
        count = next(iter(models.values()))["pixels"]
        print(f"pixels whose line to the object {sides[side]} ({count}): {text}")
    passed = report["meets_bar"] if isinstance(report["meets_bar"], dict) else {"learned": report["meets_bar"]}
    for name, ok in passed.items():
        print(f"{name} meets the bar (AUC >= 0.95, MAE <= 0.08): {'yes' if ok else 'no'}")


def kind_table(report: dict) -> str:
    """Per furniture kind: objects, heights, each model's AUC and MAE (+- bootstrap s.e.), and
    the learned model's paired MAE difference to the geometric one (Markdown)."""
    names = list(report["models"])
    heights = report.get("surfaces", {})
    head = ["kind", "height (m)", "objects", "pixels"]
    head += [f"{n} {metric}" for n in names for metric in ("AUC", "MAE")]
    paired = [n for n in names if n != "geometric" and "geometric" in names]
    head += [f"MAE {n} - geometric" for n in paired] + ["truth noise MAE"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for kind, e in report.get("by_kind", {}).items():
        h = heights.get(kind)
        cells = [kind, "" if h is None else (f"{h[0]:g}" if h[0] == h[1] else f"{h[0]:g}-{h[1]:g}")]
        cells += [str(e["objects"]), str(e["pixels"])]
        for n in names:
            m = e["models"][n]
            cells += [_pm(m["auc"], m["auc_se"]), _pm(m["mae"], m["mae_se"])]
        for n in paired:
            m = e["models"][n]
            cells.append(_pm(m["mae_minus_geometric"], m["mae_minus_geometric_se"], "+.4f"))
        cells.append(f"{e['truth_noise_mae']:.4f}")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _pm(value: float | None, se: float | None, fmt: str = ".4f") -> str:
    text = "n/a" if value is None else format(value, fmt)
    return text if se is None else f"{text} +- {se:.4f}"


__all__ = ["kind_table", "print_report"]

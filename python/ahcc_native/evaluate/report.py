"""``ahcc eval --report DIR``: a Markdown summary, confusion-matrix and PR-curve PNGs, annotated frames.

matplotlib is imported lazily with the Agg backend (no display needed); it is a tool dependency
(the Makefile installs it), not a runtime one of the detector.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence

import numpy as np

from .metrics import Record, match

__all__ = ["write_report", "ablation_table", "metrics_table", "plt"]


def plt() -> Any:
    """``matplotlib.pyplot`` on the Agg backend (a clear error when matplotlib is missing)."""
    try:
        import matplotlib
    except ImportError:
        raise ImportError("the report needs matplotlib: pip install matplotlib") from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as pyplot

    return pyplot


def _pct(v: Optional[float]) -> str:
    return "-" if v is None else f"{100 * v:.1f}"


def metrics_table(summary: Dict[str, Any]) -> List[str]:
    """Markdown lines: the image-level and object-level figures of one ``evaluate.summarise`` result."""
    lines = []
    im = summary.get("image")
    if im:
        lines += ["| image level | images | TP | FP | FN | TN | accuracy % | precision % | recall % | F1 % |",
                  "|---|---|---|---|---|---|---|---|---|---|",
                  f"| | {im['images']} | {im['tp']} | {im['fp']} | {im['fn']} | {im['tn']} | {_pct(im['accuracy'])} | "
                  f"{_pct(im['precision'])} | {_pct(im['recall'])} | {_pct(im['f1'])} |", ""]
    ob = summary.get("object")
    if ob:
        b = ob["best_f1"]
        lines += [f"| object level (IoU >= {ob['iou_threshold']}) | balls | detections | TP | FP | FN | precision % | recall % | "
                  "F1 % | FP / image | AP % |",
                  "|---|---|---|---|---|---|---|---|---|---|---|",
                  f"| all detections | {ob['balls']} | {ob['detections']} | {ob['tp']} | {ob['fp']} | {ob['fn']} | "
                  f"{_pct(ob['precision'])} | {_pct(ob['recall'])} | {_pct(ob['f1'])} | {ob['fp_per_image']:.2f} | {_pct(ob['ap'])} |",
                  f"| best-F1 threshold {b['threshold']:.2f} | {b['balls']} | {b['detections']} | {b['tp']} | {b['fp']} | {b['fn']} | "
                  f"{_pct(b['precision'])} | {_pct(b['recall'])} | {_pct(b['f1'])} | {b['fp_per_image']:.2f} | |", "",
                  f"Diagnostic (not the metric): with centre-in-box matching instead of IoU, precision "
                  f"{_pct(ob['centre_rule']['precision'])} %, recall {_pct(ob['centre_rule']['recall'])} %, "
                  f"F1 {_pct(ob['centre_rule']['f1'])} % (windows on the ball but of the wrong size count here).", ""]
    else:
        lines += ["Object level: not available (the set has no boxes).", ""]
    return lines


def ablation_table(rows: Sequence[Dict[str, Any]]) -> List[str]:
    """Markdown lines of the paper's Table 4: one row per stage set (image level; object F1 if any)."""
    out = ["| stages | accuracy % | recall % | precision % | F1 % | object F1 % | FP / image | ms / image |",
           "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        s = r["summary"]
        im, ob = s.get("image") or {}, s.get("object")
        out.append(f"| {' + '.join(r['stages'])} | {_pct(im.get('accuracy'))} | {_pct(im.get('recall'))} | "
                   f"{_pct(im.get('precision'))} | {_pct(im.get('f1'))} | {_pct(ob['f1']) if ob else '-'} | "
                   f"{format(ob['fp_per_image'], '.2f') if ob else '-'} | {s['ms_per_image']['mean']:.1f} |")
    return out + [""]


def _confusion_png(summary: Dict[str, Any], path: Path, title: str) -> None:
    im = summary["image"]
    p = plt()
    m = np.array([[im["tp"], im["fn"]], [im["fp"], im["tn"]]])
    fig, ax = p.subplots(figsize=(4, 3.6))
    ax.imshow(m, cmap="Blues")
    for (i, j), v in np.ndenumerate(m):
        ax.text(j, i, str(v), ha="center", va="center", color="black" if v < m.max() / 2 else "white", fontsize=14)
    ax.set_xticks([0, 1], ["predicted ball", "predicted none"])
    ax.set_yticks([0, 1], ["ball", "no ball"])
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(str(path), dpi=110)
    p.close(fig)


def _pr_png(om: Any, path: Path, title: str) -> None:
    thr, prec, rec = om.pr_curve()
    p = plt()
    fig, ax = p.subplots(figsize=(4.5, 3.8))
    if len(thr):
        ax.step(rec, prec, where="post")
        ax.plot(rec, prec, ".", ms=3)
    ax.set_xlabel("recall")
    ax.set_ylabel("precision")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1.02)
    ax.grid(alpha=0.3)
    ax.set_title(f"{title}\nAP {100 * om.average_precision():.1f} %", fontsize=9)
    fig.tight_layout()
    fig.savefig(str(path), dpi=110)
    p.close(fig)


def _annotate(rec: Record, path: Path) -> None:
    import cv2

    from ..data.datasets import read_image

    img = read_image(rec.path)
    for x, y, w, h in rec.gt.tolist():
        cv2.rectangle(img, (x, y), (x + w, y + h), (255, 128, 0), 2)
    tp, _ = match(rec.gt, rec.boxes, rec.scores) if len(rec.boxes) else (np.zeros(0, bool), None)
    for (x, y, w, h), s, t in zip(rec.boxes.tolist(), rec.scores.tolist(), tp.tolist()):
        col = (0, 200, 0) if (t or (rec.label and not len(rec.gt))) else (0, 0, 255)
        cv2.rectangle(img, (x, y), (x + w, y + h), col, 2)
        cv2.putText(img, f"{s:.1f}", (x, max(y - 4, 10)), cv2.FONT_HERSHEY_SIMPLEX, 0.45, col, 1)
    cv2.putText(img, Path(rec.path).name, (4, 16), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (0, 255, 255), 1)
    cv2.imwrite(str(path), img)


def _pick_frames(records: Sequence[Record], n: int) -> List[Record]:
    """Up to ``n`` frames: mistakes first (missed positives, then false alarms), then hits."""
    miss = [r for r in records if r.label and not len(r.boxes)]
    fa = [r for r in records if r.label is False and len(r.boxes)]
    hit = [r for r in records if r.label and len(r.boxes)]
    out: List[Record] = []
    k = max(n // 3, 1)
    for group in (miss, fa, hit):
        out += group[:k]
    rest = [r for r in records if r not in out]
    return (out + rest)[:n]


def write_report(out: Path, title: str, header: Dict[str, Any], summary: Dict[str, Any], records: Sequence[Record],
                 ablation: Optional[Sequence[Dict[str, Any]]] = None, n_frames: int = 6) -> Path:
    """Write ``out/report.md``, ``confusion.png``, ``pr_curve.png`` (box sets), ``frames/*.jpg`` and
    ``summary.json``; returns the Markdown file's path. ``header`` holds what the figures were measured
    on (dataset, split, model, machine, date), printed as a list at the top."""
    out = Path(out)
    (out / "frames").mkdir(parents=True, exist_ok=True)
    lines = [f"# {title}", ""] + [f"- {k}: {v}" for k, v in header.items()] + [""]
    lines += metrics_table(summary)
    lines += [f"Time per image (detector only, as run here): mean {summary['ms_per_image']['mean']:.1f} ms, "
              f"median {summary['ms_per_image']['median']:.1f} ms (latency is measured by `ahcc bench`).", ""]
    if summary.get("image"):
        _confusion_png(summary, out / "confusion.png", title)
        lines += ["![confusion matrix](confusion.png)", ""]
    om = summary.get("_object_metrics")
    if om is not None:
        _pr_png(om, out / "pr_curve.png", title)
        lines += ["![precision-recall curve](pr_curve.png)", ""]
    if ablation:
        lines += ["## Ablation (the paper's Table 4)", ""] + ablation_table(ablation)
    lines += ["## Frames", "", "Labelled balls blue; detections green (match) or red (false alarm).", ""]
    for k, r in enumerate(_pick_frames(records, n_frames)):
        name = f"{k:02d}_{Path(r.path).stem}.jpg"
        _annotate(r, out / "frames" / name)
        lines.append(f"![{Path(r.path).name}](frames/{name})")
    (out / "report.md").write_text("\n".join(lines) + "\n")
    clean = {k: v for k, v in summary.items() if not k.startswith("_")}
    doc = {"header": header, "summary": clean,
           "ablation": [{"stages": list(a["stages"]), **{k: v for k, v in a["summary"].items() if not k.startswith("_")}}
                        for a in (ablation or [])]}
    (out / "summary.json").write_text(json.dumps(doc, indent=1, default=str) + "\n")
    return out / "report.md"

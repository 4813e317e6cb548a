"""``ahcc bench``: the paper's latency protocol for HCC alone, AHCC and the cv2-composed baseline.

Protocol (DESIGN.md): 640x480 BGR frames, batch 1, single-threaded (``cv2.setNumThreads(1)``,
``num_threads=1``, ``OMP_NUM_THREADS=1``), 30 warm-up frames, then 1,000 frames x 3 trials; per frame
the detector call is timed with ``time.perf_counter``. Reported: mean +- std of the per-frame time over
all timed frames (and the std of the trial means), FPS = 1 / mean, and steady-state memory: the
process's resident set size (``/proc/self/statm``) averaged over the middle 500 frames of each trial
(frames ``n/4 .. n/4 + n/2`` for other ``n``), in MB (10^6 bytes) and in % of ``MemTotal``.

Each method runs in its own fresh Python process (``python -m ahcc_native.evaluate.bench --worker ...``) so
that its RSS is its own: the interpreter, NumPy, cv2 and the method's model, nothing of the others.

Methods:

``hcc``       the cascade alone over the whole frame: ``Detector(stages=("cascade",))`` (grey
              conversion, ``detect_multi_scale``, grouping), the paper's "HCC" row;
``ahcc``      ``Detector()``: hull + HSV + masked cascade + Hough, this package;
``cv2_ahcc``  ``baseline.cv2_ahcc`` with ``cv2.CascadeClassifier``: the issue's Algorithm 2, one
              ``detectMultiScale`` on the grey frame masked to the candidate regions (OpenCV 4.x
              only; skipped with the reason on OpenCV 5);
``cv2_crops`` the same with ``scan="crops"``: one ``detectMultiScale`` per candidate crop at that
              candidate's sizes, a stronger baseline than the paper's (opt-in: ``--methods``).

All use the same cascade and ball profile (``auto``: indoor/outdoor by the frame's median V,
chosen inside the timed call for both AHCC variants).

Frames: ``samples`` (default) are the bundled sample frames of the ball sets (soccer_posneg,
orange_ball, robocup_msl; portrait frames rotated), resized to 640x480 where needed and cycled; or a folder / labelled set whose images are used the same way
(at most 200 of them, name order).

``budget_s`` bounds each method's run (warm-up at most half of it, then the timed frames): a method
still running when its budget is spent stops after the current frame and its result says
``truncated`` with the warm-up and timed frames it did, so a slow method cannot stall the tool. Only
untruncated results follow the protocol; a truncated one is a lower bound on the work, reported as such.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Sequence

import numpy as np

__all__ = ["METHODS", "DEFAULT_METHODS", "load_frames", "machine", "measure", "run_bench", "main"]

METHODS = ("hcc", "ahcc", "cv2_ahcc", "cv2_crops")
DEFAULT_METHODS = ("hcc", "ahcc", "cv2_ahcc")
SIZE = (640, 480)


def load_frames(source: str = "samples", size: Sequence[int] = SIZE, limit: int = 200) -> List[np.ndarray]:
    """BGR uint8 frames of ``size`` (W, H) from the bundled samples, an image folder or a labelled set."""
    import cv2

    from ..data.datasets import IMAGE_SUFFIXES, load, read_image

    if source == "samples":
        from ..data import sample_frames

        paths = [f for f in sample_frames() if f.parent.name != "samples"]  # the ball sets' frames, not astronaut.jpg
    else:
        p = Path(source)
        if not p.exists():
            raise FileNotFoundError(f"--source {source} does not exist")
        try:
            paths = [it.path for it in load(p).items]
        except ValueError:
            paths = sorted(f for f in p.iterdir() if f.suffix.lower() in IMAGE_SUFFIXES) if p.is_dir() else []
        if not paths:
            raise ValueError(f"--source {source}: no images found")
    W, H = int(size[0]), int(size[1])
    out = []
    for f in sorted(paths, key=lambda q: q.name)[:limit]:
        img = read_image(f)
        if (img.shape[0] > img.shape[1]) != (H > W):
            img = cv2.rotate(img, cv2.ROTATE_90_CLOCKWISE)
        if img.shape[:2] != (H, W):
            img = cv2.resize(img, (W, H), interpolation=cv2.INTER_AREA)
        out.append(np.ascontiguousarray(img))
    return out


def machine() -> str:
    """CPU model, core count, Python and cv2 versions: the record of where a figure was measured."""
    import platform

    import cv2

    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:  # pragma: no cover - not Linux
        pass
    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}, cv2 {cv2.__version__}"


def _rss_bytes() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def _mem_total() -> int:
    with open("/proc/meminfo") as f:
        for line in f:
            if line.startswith("MemTotal:"):
                return int(line.split()[1]) * 1024
    return 0  # pragma: no cover


def _method(name: str, cascade: Optional[str]) -> Callable[[np.ndarray], Any]:
    """``cascade``: a model (a bundled name, a bundle folder or a cascade file; None: the default)."""
    from ..pipeline.bundle import resolve_model
    from ..pipeline.detector import Detector

    if name == "hcc":
        return Detector(model=cascade, stages=("cascade",), num_threads=1).detect
    if name == "ahcc":
        return Detector(model=cascade, num_threads=1).detect
    if name in ("cv2_ahcc", "cv2_crops"):
        from .baseline import cv2_ahcc, cv2_classifier
        from ..pipeline.color import auto_profile

        b = resolve_model(cascade)
        xml = str(b.cascade)
        if b.cascade_stages is not None:  # cv2 cannot cut a cascade: a cut copy
            import tempfile

            from ..engine.cascade_model import truncate_file

            xml = truncate_file(b.cascade, Path(tempfile.mkdtemp(prefix="ahcc_bench_")) / "cascade.xml", b.cascade_stages)
        clf = cv2_classifier(xml)
        scan = "masked" if name == "cv2_ahcc" else "crops"
        return lambda f: cv2_ahcc(f, clf, auto_profile(f), scan=scan)
    raise ValueError(f"method must be one of {', '.join(METHODS)}, got {name!r}")


def measure(fn: Callable[[np.ndarray], Any], frames: Sequence[np.ndarray], n_frames: int = 1000, trials: int = 3,
            warmup: int = 30, budget_s: Optional[float] = None) -> Dict[str, Any]:
    """The protocol on ``fn`` in this process (see the module docstring); frames are cycled."""
    if n_frames < 1 or trials < 1 or warmup < 0:
        raise ValueError(f"need frames >= 1, trials >= 1, warmup >= 0; got {n_frames}, {trials}, {warmup}")
    nf = len(frames)
    t_start = time.perf_counter()
    truncated = False
    done_warmup = 0
    for i in range(warmup):
        fn(frames[i % nf])
        done_warmup += 1
        if budget_s is not None and time.perf_counter() - t_start > budget_s / 2:
            truncated = True  # warm-up may use half the budget
            break
    times: List[List[float]] = []
    rss_mid: List[int] = []
    lo, hi = n_frames // 4, n_frames // 4 + max(n_frames // 2, 1)
    k = warmup
    for _ in range(trials):
        ts: List[float] = []
        for i in range(n_frames):
            f = frames[k % nf]
            k += 1
            t = time.perf_counter()
            fn(f)
            ts.append(time.perf_counter() - t)
            if lo <= i < hi:
                rss_mid.append(_rss_bytes())
            if budget_s is not None and time.perf_counter() - t_start > budget_s:
                truncated = True
                break
        times.append(ts)
        if truncated:
            break
    flat = np.asarray([t for ts in times for t in ts]) * 1000.0
    trial_means = [float(np.mean(ts)) * 1000.0 for ts in times if ts]
    if not rss_mid:
        rss_mid.append(_rss_bytes())
    rss = float(np.mean(rss_mid))
    mean = float(flat.mean())
    return {"frames_per_trial": n_frames, "trials": trials, "warmup": done_warmup, "timed_frames": int(flat.size),
            "truncated": truncated, "mean_ms": mean, "std_ms": float(flat.std(ddof=1)) if flat.size > 1 else 0.0,
            "median_ms": float(np.median(flat)), "trial_means_ms": trial_means,
            "trial_std_ms": float(np.std(trial_means, ddof=1)) if len(trial_means) > 1 else 0.0,
            "fps": 1000.0 / mean if mean > 0 else float("inf"), "rss_mb": rss / 1e6,
            "rss_percent": 100.0 * rss / _mem_total() if _mem_total() else float("nan"), "times_ms": flat.tolist()}


def _worker(args: argparse.Namespace) -> int:
    import cv2

    cv2.setNumThreads(1)
    frames = load_frames(args.source, (args.width, args.height))
    try:
        fn = _method(args.worker, args.model)
    except RuntimeError as e:  # the cv2 baseline on OpenCV 5
        res: Dict[str, Any] = {"skipped": str(e)}
    else:
        res = measure(fn, frames, args.frames, args.trials, args.warmup, args.budget_s)
    res.update(method=args.worker, n_source_frames=len(frames), size=[args.width, args.height])
    Path(args.json_out).write_text(json.dumps(res))
    return 0


def run_bench(methods: Sequence[str] = DEFAULT_METHODS, source: str = "samples", n_frames: int = 1000, trials: int = 3,
              warmup: int = 30, budget_s: Optional[float] = 300.0, model: Optional[str] = None,
              size: Sequence[int] = SIZE, out: Optional[Path] = None) -> Dict[str, Any]:
    """Each method in a fresh process; returns ``{"methods": {name: result}, ...}``; with ``out``
    writes ``bench.json`` and ``latency_hist.png`` there."""
    import tempfile

    for m in methods:
        if m not in METHODS:
            raise ValueError(f"methods: unknown method {m!r} (known: {', '.join(METHODS)})")
    load_frames(source, size)  # fail here, clearly, rather than in a worker
    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1")
    results: Dict[str, Any] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for m in methods:
            jf = Path(tmp) / f"{m}.json"
            cmd = [sys.executable, "-m", "ahcc_native.evaluate.bench", "--worker", m, "--source", str(source),
                   "--frames", str(n_frames), "--trials", str(trials), "--warmup", str(warmup),
                   "--width", str(size[0]), "--height", str(size[1]), "--json-out", str(jf)]
            if budget_s is not None:
                cmd += ["--budget-s", str(budget_s)]
            if model:
                cmd += ["--model", str(model)]
            p = subprocess.run(cmd, env=env, capture_output=True, text=True)
            if p.returncode != 0 or not jf.exists():
                raise RuntimeError(f"bench worker {m} failed (exit {p.returncode}): {p.stderr.strip()[-2000:]}")
            results[m] = json.loads(jf.read_text())
    doc: Dict[str, Any] = {"methods": results, "source": str(source), "size": list(size), "model": model or "default"}
    if "ahcc" in results and "cv2_ahcc" in results and "mean_ms" in results["cv2_ahcc"] and "mean_ms" in results["ahcc"]:
        doc["ahcc_over_cv2_ahcc"] = results["ahcc"]["mean_ms"] / results["cv2_ahcc"]["mean_ms"]
    if "ahcc" in results and "cv2_crops" in results and "mean_ms" in results["cv2_crops"] and "mean_ms" in results["ahcc"]:
        doc["ahcc_over_cv2_crops"] = results["ahcc"]["mean_ms"] / results["cv2_crops"]["mean_ms"]
    if out is not None:
        out = Path(out)
        out.mkdir(parents=True, exist_ok=True)
        (out / "bench.json").write_text(json.dumps(doc, indent=1) + "\n")
        _histogram(results, out / "latency_hist.png")
    return doc


def _histogram(results: Dict[str, Any], path: Path) -> None:
    from .report import plt

    p = plt()
    fig, ax = p.subplots(figsize=(6, 3.6))
    allt = [t for r in results.values() for t in r.get("times_ms", [])]
    if allt:
        lo, hi = max(min(allt), 1e-3), max(allt)
        bins = np.geomspace(lo, hi * 1.0001, 60) if hi > lo else 10
        for name, r in results.items():
            if r.get("times_ms"):
                ax.hist(r["times_ms"], bins=bins, alpha=0.55, label=f"{name} (mean {r['mean_ms']:.2f} ms)")
        ax.set_xscale("log")
    ax.set_xlabel("time per frame (ms, log scale)")
    ax.set_ylabel("frames")
    ax.legend(fontsize=8)
    ax.set_title("ahcc bench: per-frame latency, 640x480, single thread", fontsize=9)
    fig.tight_layout()
    fig.savefig(str(path), dpi=110)
    p.close(fig)


def format_table(doc: Dict[str, Any]) -> str:
    """The methods side by side (one line each)."""
    lines = [f"{'method':<10} {'frames':>7} {'mean +- std ms/frame':>22} {'median':>8} {'FPS':>8} {'RSS MB':>8} {'RAM %':>6}"]
    for name, r in doc["methods"].items():
        if "skipped" in r:
            lines.append(f"{name:<10} skipped: {r['skipped']}")
            continue
        tag = f" (TRUNCATED by the budget: {r['warmup']} warm-up frames)" if r["truncated"] else ""
        lines.append(f"{name:<10} {r['timed_frames']:>7} {r['mean_ms']:>12.2f} +- {r['std_ms']:<7.2f} {r['median_ms']:>8.2f} "
                     f"{r['fps']:>8.1f} {r['rss_mb']:>8.1f} {r['rss_percent']:>6.2f}{tag}")
    if "ahcc_over_cv2_ahcc" in doc:
        lines.append(f"AHCC / cv2-composed baseline (masked detectMultiScale) mean time: {doc['ahcc_over_cv2_ahcc']:.3f}")
    if "ahcc_over_cv2_crops" in doc:
        lines.append(f"AHCC / cv2 per-crop baseline mean time: {doc['ahcc_over_cv2_crops']:.3f}")
    return "\n".join(lines)


def main(argv: Optional[Sequence[str]] = None) -> int:
    """The worker entry point (``python -m ahcc_native.evaluate.bench --worker METHOD ...``)."""
    ap = argparse.ArgumentParser(prog="python -m ahcc_native.evaluate.bench")
    ap.add_argument("--worker", choices=METHODS, required=True)
    ap.add_argument("--source", default="samples")
    ap.add_argument("--frames", type=int, default=1000)
    ap.add_argument("--trials", type=int, default=3)
    ap.add_argument("--warmup", type=int, default=30)
    ap.add_argument("--budget-s", type=float)
    ap.add_argument("--model")
    ap.add_argument("--width", type=int, default=SIZE[0])
    ap.add_argument("--height", type=int, default=SIZE[1])
    ap.add_argument("--json-out", required=True)
    return _worker(ap.parse_args(argv))


if __name__ == "__main__":
    raise SystemExit(main())

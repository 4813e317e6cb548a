"""Run the fuzz targets for a bounded time or number of executions and record what they did.

    python fuzz/run.py --seconds 20                 # every target 20 s (make fuzz; CI)
    python fuzz/run.py --runs 1000000 vec datasets  # until 1,000,000 executions each (make fuzz-long)
    python fuzz/run.py --replay                     # every kept input once more (under the sanitizer build)

Each target runs as its own process (``fuzz_<name>.py``, atheris/libFuzzer) on a working corpus in
``out/fuzz/<name>/corpus`` seeded from ``fuzz/corpus/<name>``; a crashing input is written to
``out/fuzz/<name>/crash-*`` (copy it to ``fuzz/regressions/<name>/`` and fix the bug:
``tests/test_fuzz_regressions.py`` replays that folder). Fuzzing runs in the plain build: atheris's coverage
counters are libFuzzer's, and a preloaded gcc libasan takes those symbols over (atheris then warns
"Coverage symbols are being provided by a library other than libFuzzer" and fuzzes blind).
``--replay`` then runs every input the fuzzer kept (its corpus), the seeds and the regressions
through the targets' ``check`` in this process, with no libFuzzer: ``make fuzz`` does that under
``.venv-san`` with ASan/UBSan, so a memory error that did not crash the plain build is reported.

The summary (``out/fuzz/<name>.json``) holds the executions, seconds, exec/s, the RSS that libFuzzer
reported first and last (a leak shows as growth), the corpus size and the exit status. The exit
status is non-zero when any target crashed or reported an error.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

FUZZ = Path(__file__).resolve().parent
ROOT = FUZZ.parent
OUT = ROOT / "out" / "fuzz"
TARGETS = ("cascade_xml", "vec", "datasets", "image_api", "plan")
DONE = re.compile(r"Done (\d+) runs in (\d+) second")
STATUS = re.compile(r"#(\d+)\s+\w+.*?exec/s: (\d+) rss: (\d+)Mb")


def run_target(name: str, seconds: int, runs: int, max_len: int, seed: int = 0) -> dict:
    work = OUT / name
    corpus = work / "corpus"
    if corpus.exists():
        shutil.rmtree(corpus)
    corpus.mkdir(parents=True)
    for old in work.glob("*-*"):  # artifacts of an earlier run
        if old.is_file() and old.name.startswith(("crash-", "timeout-", "oom-", "leak-")):
            old.unlink()
    for f in (FUZZ / "corpus" / name).iterdir():
        shutil.copy(f, corpus / f.name)
    cmd = [sys.executable, str(FUZZ / f"fuzz_{name}.py"), str(corpus), f"-artifact_prefix={work}/",
           f"-max_len={max_len}", "-print_final_stats=1", "-rss_limit_mb=4096", "-timeout=60", f"-seed={seed}"]
    cmd.append(f"-runs={runs}" if runs else f"-max_total_time={seconds}")
    log = work / "log.txt"
    t0 = time.time()
    with open(log, "w") as f:
        rc = subprocess.call(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=ROOT)
    wall = time.time() - t0
    text = log.read_text(errors="replace")
    m = DONE.search(text)
    execs = int(m.group(1)) if m else 0
    st = STATUS.findall(text)
    crashes = sorted(p.name for p in work.iterdir() if p.name.startswith(("crash-", "timeout-", "oom-", "leak-")))
    sanitizer = bool(re.search(r"ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:", text))
    res = dict(target=name, exit_status=rc, executions=execs, seconds=round(wall, 1),
               exec_per_s=round(execs / wall, 1) if wall else 0.0,
               rss_mb_first=int(st[0][2]) if st else None, rss_mb_last=int(st[-1][2]) if st else None,
               corpus_files=len(list(corpus.iterdir())), crashes=crashes, sanitizer_report=sanitizer,
               sanitized="libasan" in os.environ.get("LD_PRELOAD", ""), max_len=max_len,
               command=" ".join(cmd[1:]), date=time.strftime("%Y-%m-%d %H:%M"))
    (OUT / f"{name}.json").write_text(json.dumps(res, indent=2))
    return res


def replay(names: list) -> int:
    """Run every kept input of each target through its ``check``; returns the number of failures."""
    import importlib.util
    import traceback

    bad = 0
    for name in names:
        spec = importlib.util.spec_from_file_location(f"fuzz_{name}", FUZZ / f"fuzz_{name}.py")
        assert spec is not None and spec.loader is not None
        mod = importlib.util.module_from_spec(spec)
        sys.modules[spec.name] = mod
        spec.loader.exec_module(mod)
        files = [f for d in (OUT / name / "corpus", FUZZ / "corpus" / name, FUZZ / "regressions" / name) if d.is_dir()
                 for f in sorted(d.iterdir())]
        t0, failed = time.time(), []
        for f in files:
            try:
                mod.check(f.read_bytes())
            except Exception:
                failed.append(f.name)
                traceback.print_exc()
        bad += len(failed)
        res = dict(target=name, inputs=len(files), failed=failed, seconds=round(time.time() - t0, 1),
                   sanitized="libasan" in os.environ.get("LD_PRELOAD", ""), date=time.strftime("%Y-%m-%d %H:%M"))
        OUT.mkdir(parents=True, exist_ok=True)
        (OUT / f"{name}.replay.json").write_text(json.dumps(res, indent=2))
        print(f"replay {name}: {len(files)} inputs, {len(failed)} failed"
              + (" (under ASan/UBSan)" if res["sanitized"] else "") + (f": {failed[:5]}" if failed else ""), flush=True)
    return bad


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("targets", nargs="*", help=f"some of {', '.join(TARGETS)} (default: all)")
    ap.add_argument("--seconds", type=int, default=20, help="time per target (ignored with --runs)")
    ap.add_argument("--runs", type=int, default=0, help="executions per target instead of a time")
    ap.add_argument("--max-len", type=int, default=8192, help="largest input libFuzzer makes (bytes)")
    ap.add_argument("--seed", type=int, default=0, help="libFuzzer's -seed (0: a new one each run)")
    ap.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1),
                    help="targets fuzzed at once, one process each (default: 2, or 1 on a one-core machine)")
    ap.add_argument("--replay", action="store_true", help="run the kept inputs through check() instead of fuzzing")
    a = ap.parse_args()
    unknown = [t for t in a.targets if t not in TARGETS]
    if unknown:
        ap.error(f"unknown target(s) {', '.join(unknown)}; known: {', '.join(TARGETS)}")
    if a.jobs < 1:
        ap.error(f"--jobs must be at least 1, got {a.jobs}")
    if a.replay:
        return 1 if replay(a.targets or list(TARGETS)) else 0
    OUT.mkdir(parents=True, exist_ok=True)
    bad = 0
    names = a.targets or list(TARGETS)
    # each target is its own single-threaded libFuzzer process: --jobs of them at once, one per core
    # (2026-12-21, two targets 15 s each: 82-91 % of the executions each ran alone, in half the time)
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        results = pool.map(lambda name: run_target(name, a.seconds, a.runs, a.max_len, a.seed), names)
        for name, r in zip(names, results):
            ok = r["exit_status"] == 0 and not r["crashes"] and not r["sanitizer_report"]
            bad += not ok
            print(f"fuzz {name}: {'ok' if ok else 'FAILED'}: {r['executions']} executions in {r['seconds']} s "
                  f"({r['exec_per_s']}/s), rss {r['rss_mb_first']} -> {r['rss_mb_last']} MB, corpus {r['corpus_files']}"
                  + (f", crashes {r['crashes']}" if r["crashes"] else "") + ("" if ok else f"; see {OUT / name / 'log.txt'}"),
                  flush=True)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

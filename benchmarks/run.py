"""Run benchmarks and keep what they print in ``benchmarks/results/<name>.json``, with the machine's state.

``python benchmarks/run.py [--name NAME] [BENCH.py ...] [-- ARGS]`` (default: every ``bench_*.py``)
runs each benchmark in a process of its own, reads the JSON object it prints, and writes it with
a ``machine`` entry: the date (UTC), the load average before and after, the core count, the
commit, the Python version and how long the benchmark took. ``bench_executive.py`` is written
as ``results/executive.json``. ``benchmarks/compare.py`` then sets each figure against the
committed results.

A benchmark that fails (or prints no JSON) is reported and leaves its results file as it was.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results"


def load_average() -> list[float]:
    """The 1-, 5- and 15-minute load averages (empty where there is no ``/proc/loadavg``)."""
    try:
        return [float(x) for x in Path("/proc/loadavg").read_text(encoding="utf-8").split()[:3]]
    except OSError:
        return []


def result_name(bench: Path) -> str:
    """``bench_executive.py`` -> ``executive``."""
    return bench.stem.removeprefix("bench_")


def _commit() -> str:
    try:
        out = subprocess.run(
            ["git", "-C", str(HERE), "rev-parse", "--short", "HEAD"],
            capture_output=True,
            text=True,
            check=False,
        )
    except OSError:
        return ""
    return out.stdout.strip()


def _json_of(text: str) -> Any:
    """The JSON object a benchmark printed (the whole output, else its last ``{`` … ``}`` block)."""
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        start = text.rfind("\n{")
        return json.loads(text[start + 1 :] if start >= 0 else text)


def run(bench: Path, args: list[str], name: str | None = None) -> Path | None:
    """Run one benchmark; return the results file written (``None`` when it failed)."""
    before = load_average()
    started = time.monotonic()
    date = dt.datetime.now(dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")
    done = subprocess.run([sys.executable, str(bench), *args], capture_output=True, text=True, check=False)
    took = time.monotonic() - started
    if done.returncode != 0:
        print(f"{bench.name}: failed (exit {done.returncode})\n{done.stderr[-2000:]}", file=sys.stderr)
        return None
    try:
        result = _json_of(done.stdout)
    except json.JSONDecodeError:
        print(f"{bench.name}: printed no JSON object", file=sys.stderr)
        return None
    result["machine"] = {
        "date": date,
        "load_before": before,
        "load_after": load_average(),
        "cores": os.cpu_count(),
        "commit": _commit(),
        "python": platform.python_version(),
        "seconds": round(took, 1),
    }
    RESULTS.mkdir(exist_ok=True)
    path = RESULTS / f"{name or result_name(bench)}.json"
    path.write_text(json.dumps(result, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")
    print(f"{bench.name}: {path.relative_to(HERE.parent)} ({took:.0f} s, load {before} -> {load_average()})")
    return path


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("benches", nargs="*", type=Path, help="benchmark scripts (default: every bench_*.py)")
    parser.add_argument("--name", default=None, help="results name for a single benchmark (default: its own)")
    argv = sys.argv[1:]
    extra = argv[argv.index("--") + 1 :] if "--" in argv else []  # after --: for every benchmark
    options = parser.parse_args(argv[: len(argv) - len(extra) - (1 if "--" in argv else 0)])
    benches = options.benches or sorted(HERE.glob("bench_*.py"))
    if options.name is not None and len(benches) != 1:
        parser.error("--name names the results of one benchmark")
    failed = [b for b in benches if run(b, extra, options.name) is None]
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

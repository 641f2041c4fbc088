"""Soak: the demo's fetch-and-place loop, over and over, for hours of sim time; memory and tick time per window.

One executive (headless, no recording) repeats: go to the kitchen, pick up the red cup, place it
on the table, pick it up again, put it back on the kitchen table, say hello, until ``--hours`` of
sim time have passed. Every ``--window`` sim minutes it notes the tick's median and p99 [µs],
the process's resident memory [MB], the number of objects the garbage collector tracks and the
commands the executive keeps. ``flat`` compares the last window with the first one after warm-up
(the first window loads caches and the planner's tables): memory growth [MB] and the ratio of
the median ticks.

Prints one JSON object.
"""

from __future__ import annotations

import argparse
import gc
import json
import statistics
import time
from pathlib import Path
from typing import Any

import numpy as np

from executive.runtime import Executive
from executive.speech import QuietSpeaker

LOOP = (
    "Go to the kitchen",
    "Pick up the red cup",
    "Place the cup on the table",
    "Pick up the red cup",
    "Put the red cup on the kitchen table",
    "Say hello to everyone",
)


def rss_mb() -> float:
    """Resident memory of this process [MB] (Linux; NaN elsewhere)."""
    try:
        for line in Path("/proc/self/status").read_text(encoding="utf-8").splitlines():
            if line.startswith("VmRSS:"):
                return round(int(line.split()[1]) / 1024, 1)
    except OSError:
        pass
    return float("nan")


def run(hours: float, window_min: float) -> dict[str, Any]:
    ex = Executive(speaker=QuietSpeaker())
    end = hours * 3600.0
    window = window_min * 60.0
    windows: list[dict[str, Any]] = []
    samples: list[float] = []
    outcomes: dict[str, int] = {}
    next_window = window
    cycles = 0
    wall0 = time.perf_counter()
    while ex.clock.now() < end:
        for text in LOOP:
            handle = ex.submit(text)
            while not handle.done:
                t0 = time.perf_counter_ns()
                ex.tick()
                samples.append((time.perf_counter_ns() - t0) / 1000)
                if ex.clock.now() >= next_window:
                    windows.append(
                        {
                            "sim_min": round(ex.clock.now() / 60.0, 1),
                            "tick_median_us": round(statistics.median(samples), 1),
                            "tick_p99_us": round(float(np.percentile(samples, 99)), 1),
                            "rss_mb": rss_mb(),
                            "gc_objects": len(gc.get_objects()),
                            "handles": len(ex.handles),
                        }
                    )
                    samples = []
                    next_window += window
            outcomes[handle.status] = outcomes.get(handle.status, 0) + 1
        cycles += 1
    wall = time.perf_counter() - wall0
    first = windows[1] if len(windows) > 2 else windows[0]
    last = windows[-1]
    return {
        "benchmark": "soak",
        "sim_hours": round(ex.clock.now() / 3600.0, 2),
        "wall_s": round(wall, 1),
        "realtime_factor": round(ex.clock.now() / wall, 1),
        "cycles": cycles,
        "ticks": ex.tick_count,
        "outcomes": outcomes,
        "limit_violations": len(getattr(ex.robot, "violations", [])),
        "windows": windows,
        "flat": {
            "from_sim_min": first["sim_min"],
            "rss_growth_mb": round(last["rss_mb"] - first["rss_mb"], 1),
            "gc_objects_growth": last["gc_objects"] - first["gc_objects"],
            "tick_median_last_vs_first": round(last["tick_median_us"] / first["tick_median_us"], 2),
        },
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hours", type=float, default=2.0, help="sim time to run [h] (default 2)")
    parser.add_argument("--window", type=float, default=10.0, help="sim minutes per window (default 10)")
    args = parser.parse_args()
    print(json.dumps(run(args.hours, args.window), indent=2))


if __name__ == "__main__":
    main()

"""Timing helper shared by the benchmark scripts."""

from __future__ import annotations

import time
from collections.abc import Callable


def best_of(fn: Callable[[], object], repeats: int,
            clock: Callable[[], float] = time.perf_counter) -> float:
    """Best time of ``repeats`` calls after one warm-up call, wall time by default
    (``clock=time.process_time``: CPU time of the process). [s]

    The machine is shared and noisy: the best run is the least disturbed one.
    """
    return best_of_interleaved({"fn": fn}, repeats, clock)["fn"]


def best_of_interleaved(fns: dict[str, Callable[[], object]], repeats: int,
                        clock: Callable[[], float] = time.perf_counter) -> dict[str, float]:
    """Best time of each function over ``repeats`` rounds that call every function once in
    turn (after one warm-up round): a disturbance of the shared machine then hits all of them
    alike, so their ratios are fair. [s]"""
    for fn in fns.values():
        fn()
    times: dict[str, list[float]] = {k: [] for k in fns}
    for _ in range(repeats):
        for k, fn in fns.items():
            t0 = clock()
            fn()
            times[k].append(clock() - t0)
    return {k: min(v) for k, v in times.items()}

"""Benchmark: one index motion of the paper example with clearance (numba vs solve_ivp).

For the classic and the combined slot of ``examples/paper_packinghouse.toml`` (default
contact: the paper's Adams IMPACT settings, friction on, default wheel inertia), after a
warm-up (numba compilation / cache load):

1. the numba solver at a few tolerances: milliseconds per index motion (median of repeated
   calls of :func:`genevakit.dynamics.simulate`, everything included: set-up, checks,
   result), and the accuracy reached: the largest relative change of the metrics (eps_a,
   eps_b, eps_c, eps_d, peak contact force) against a run at a 100x tighter tolerance;
2. the ``solve_ivp`` reference (pure-Python right-hand side, SciPy RK45) at tolerances chosen
   so that its accuracy against the same tight run is at least as good;
3. the speed ratio at equal accuracy.

Targets: <= 20 ms per index motion at 1 % accuracy, >= 10x faster than solve_ivp.

Then where the time of one index motion with metrics goes (the peer benchmark's case:
``examples/paper_standard.toml``, J = 1 kg m^2, ``mouth_corner = false``, tolerance 1e-4): a
new ``Geneva``, its ``simulate("classic")`` (the integration alone from the run's own
``wall_time_s``) and the Table 2 metrics, CPU time, best of interleaved rounds.
Run: ``.venv/bin/python benchmarks/bench_dynamics.py``.
"""

from __future__ import annotations

import os
import platform
import statistics
import sys
import time
from math import inf
from typing import Any

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, os.pardir, "examples", "paper_packinghouse.toml")
METRICS = ("eps_a_deg_s2", "eps_b_deg_s2", "eps_c_deg_s2", "eps_d_deg_s2",
           "peak_contact_force_N")


def accuracy(result: Any, reference: Any) -> float:
    """Largest relative difference of the benchmark metrics. [-]"""
    worst = 0.0
    for name in METRICS:
        a, b = getattr(result.metrics, name), getattr(reference.metrics, name)
        worst = max(worst, abs(a - b) / abs(b))
    return worst


def timed(fn: Any, repeat: int) -> tuple[float, Any]:
    """Median wall time [s] of ``repeat`` calls and the last result."""
    times = []
    out = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def machine() -> str:
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} logical CPUs, Python {platform.python_version()}"


def phases(rounds: int = 200) -> dict[str, float]:
    """CPU time [s] of each phase of one index motion with metrics (the module docstring's
    case), best of ``rounds`` interleaved rounds; "simulate" includes the integration."""
    import tomllib

    from genevakit import Geneva
    from genevakit.dynamics.metrics import compute_metrics

    from timing import best_of_interleaved

    with open(os.path.join(HERE, os.pardir, "examples", "paper_standard.toml"), "rb") as fh:
        keys = tomllib.load(fh)
    dyn = {"wheel_inertia_kg_m2": 1.0, "mouth_corner": False, "tolerance": 1e-4}
    res = Geneva(**keys, dynamics=dyn).simulate("classic")
    integration = [inf]

    def simulate() -> None:
        # a fresh Geneva's first run (its cache empty); the Geneva() itself is timed apart
        g = Geneva(**keys, dynamics=dyn)
        t0 = time.process_time()
        r = g.simulate("classic")
        times["simulate"].append(time.process_time() - t0)
        integration[0] = min(integration[0], r.stats["wall_time_s"])

    times: dict[str, list[float]] = {"simulate": []}
    best = best_of_interleaved({
        "Geneva()": lambda: Geneva(**keys, dynamics=dyn),
        "simulate": simulate,
        "metrics": lambda: compute_metrics(res, res.params.metric_window_deg,
                                           res.params.settle_fraction),
        "total": lambda: Geneva(**keys, dynamics=dyn).simulate("classic").metrics,
    }, rounds, time.process_time)
    best["simulate"] = min(times["simulate"])
    best["integration (wall)"] = integration[0]
    return best


def main() -> int:
    from genevakit import Geneva
    from genevakit.dynamics import simulate as _simulate
    from genevakit.dynamics.reference import simulate_reference as _reference

    g = Geneva.from_file(EXAMPLE)
    params = g.dynamics_parameters
    design = g.design

    def simulate(design: Any, program: Any, params: Any, **kw: Any) -> Any:
        return _simulate(design, program, params, wheel_inertia=g.wheel_inertia(program.kind),
                         **kw)

    def simulate_reference(design: Any, program: Any, params: Any, **kw: Any) -> Any:
        return _reference(design, program, params, wheel_inertia=g.wheel_inertia(program.kind),
                          **kw)
    print(f"machine: {machine()}")
    print(f"case: {os.path.relpath(EXAMPLE)} (solved combined law), contact "
          f"{params.contact_model}, K = {params.stiffness_N_per_m_n:.3g} N/m^"
          f"{params.force_exponent:g}, friction on")
    summary = []
    for kind in ("classic", "combined"):
        program = g.program(kind)
        simulate(design, program, params, warn=False)  # warm-up: numba cache load
        print(f"\n{kind}:")
        print(f"  {'solver':22s} {'tolerance':>9s} {'ms/motion':>10s} {'accuracy':>9s} "
              f"{'steps':>7s}")
        tight = {}
        fast: dict[float, tuple[float, float]] = {}
        for tol in (1e-5, 1e-6):
            p = params.replace(tolerance=tol)
            tight[tol] = simulate(design, program, p.replace(tolerance=tol / 100), warn=False)
            sec, res = timed(lambda p=p, g=program: simulate(design, g, p, warn=False), 30)
            acc = accuracy(res, tight[tol])
            fast[tol] = (sec, acc)
            print(f"  {'numba DOPRI5':22s} {tol:9.0e} {sec * 1e3:10.2f} {acc * 100:8.3f}% "
                  f"{res.stats['accepted_steps']:7d}")
        # the reference is judged against the same tight numba run (tolerance 1e-8)
        truth = tight[1e-6]
        slow: dict[float, tuple[float, float]] = {}
        for tol in (1e-5, 1e-6, 1e-7):
            p = params.replace(tolerance=tol)
            sec, res = timed(
                lambda p=p, g=program: simulate_reference(design, g, p, rtol=1e-12), 3)
            acc = accuracy(res, truth)
            slow[tol] = (sec, acc)
            print(f"  {'solve_ivp RK45 (Python)':22s} {tol:9.0e} {sec * 1e3:10.2f} "
                  f"{acc * 100:8.3f}% {res.stats['accepted_steps']:7d}")
        # cheapest run of each solver within 1 % (the accuracy target)
        best_fast = min((v for v in fast.values() if v[1] <= 0.01), default=(inf, inf))
        best_slow = min((v for v in slow.values() if v[1] <= 0.01), default=(inf, inf))
        ratio = best_slow[0] / best_fast[0]
        print(f"  at 1 % accuracy: numba {best_fast[0] * 1e3:.2f} ms ({best_fast[1] * 100:.2f} %)"
              f" vs solve_ivp {best_slow[0] * 1e3:.1f} ms ({best_slow[1] * 100:.2f} %): "
              f"{ratio:.0f}x faster")
        default = fast[params.tolerance] if params.tolerance in fast else best_fast
        summary.append((kind, best_fast[0], best_fast[1], ratio, default))
    print("\nsummary (target: <= 20 ms at 1 % accuracy, >= 10x faster than solve_ivp):")
    ok = True
    for kind, sec, acc, ratio, default in summary:
        passed = sec <= 0.020 and acc <= 0.01 and ratio >= 10
        ok &= passed
        print(f"  {kind:9s} {sec * 1e3:6.2f} ms/motion at {acc * 100:.2f} % accuracy, "
              f"{ratio:4.0f}x faster than solve_ivp; default tolerance "
              f"{params.tolerance:g}: {default[0] * 1e3:.2f} ms at {default[1] * 100:.2f} %  "
              f"{'ok' if passed else 'MISSED'}")
    print("\none index motion with metrics (paper_standard, classic, J = 1 kg m^2, no mouth "
          "corner, tolerance 1e-4), CPU time, best of 200 interleaved rounds:")
    for name, sec in phases().items():
        print(f"  {name:20s} {sec * 1e3:6.3f} ms")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

"""Live designer and report benchmarks.

(a) Server side: one ``/api/evaluate`` worth of work split by phase (synthesis, peaks and
checks of both slots; the figures and their decimation; the content keys; the wheel outline
for the animation; the valid ranges; the JSON encoding), a cached answer, and the CAD job's
phases (wheel and driver with the swept relief, the drawing checks, the rest).
(b) In the browser (headless Chromium, the real uvicorn server on 127.0.0.1), measured in the
page with ``performance.now()``:

- a parameter change to the redrawn page (the number box's change event to the next frame
  after the checks table, the animation and the changed Plotly figures were updated), median
  and 95th percentile of :data:`CHANGES` changes in each of four series: the number of slots,
  the clearance and the junction angle over new values (computed by the server), and a design
  seen before (the clearance values again);
- the first render: a fresh browser profile (nothing cached) opening the page until the
  badge, the checks, the animation and both figures are drawn (:data:`FIRST_RENDERS` times);
- "Build CAD": the click to the drawings and their checks shown, for a design the page has
  shown for :data:`DWELL_S` s (the page starts the CAD job by itself once a design has been
  shown for ``SPECULATE_MS`` of ``static/app.js``), and at once after the change (cold).

(c) Report generation: the whole ``genevakit report`` content (kinematics, dynamics of both
slots, CAD with its checks, drawings, HTML with plotly.js inlined), and without CAD.

Every part prints the CPU (``lscpu``) and the load (``uptime``) it ran under: the machine is
shared, so compare figures of one run. Run: ``make bench``,
``.venv/bin/python benchmarks/bench_web.py`` or ``... bench_web.py --browser-only``.
"""

from __future__ import annotations

import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from genevakit import Geneva
from genevakit.report import build, decimate, report_html
from genevakit.web import state, tasks

from timing import best_of

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "paper_packinghouse.toml"
sys.path.insert(0, str(ROOT / "tests"))  # the browser helpers of the tests

#: Changes per series of the browser benchmark (after one warm-up change each).
CHANGES = 20
#: Fresh-profile page loads of the first-render benchmark.
FIRST_RENDERS = 5
#: "Build CAD" clicks of each kind.
CAD_CLICKS = 3
#: How long a design is shown before "Build CAD" is clicked (a user reading the page). [s]
DWELL_S = 3.0


def machine() -> str:
    """The CPU model, its core count and the load average, for every figure printed."""
    cpu = "unknown CPU"
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=False).stdout
        info = dict(line.split(":", 1) for line in out.splitlines() if ":" in line)
        cpu = f"{info.get('Model name', cpu).strip()}, {info.get('CPU(s)', '?').strip()} CPUs"
    except OSError:
        pass
    load = " ".join(f"{x:.2f}" for x in os.getloadavg())
    return f"{cpu}; load average {load}"


def p95(values: list[float]) -> float:
    """The 95th percentile (linear interpolation between the order statistics)."""
    s = sorted(values)
    k = 0.95 * (len(s) - 1)
    lo = math.floor(k)
    hi = min(lo + 1, len(s) - 1)
    return s[lo] + (s[hi] - s[lo]) * (k - lo)


def stats(values: list[float]) -> str:
    """``median / p95 (min-max)`` of times in ms."""
    return (f"{statistics.median(values):6.0f} / {p95(values):6.0f}  "
            f"({min(values):.0f}-{max(values):.0f})")


# --------------------------------------------------------------------------- (a) server

def server_phases(repeats: int = 7) -> dict[str, float]:
    """Best time [s] of each phase of a new design's /api/evaluate answer (a new clearance
    each call: nothing cached), and of the worker's whole answer (the valid ranges apart:
    the server finds them while the worker computes) and its JSON."""
    base = Geneva.from_file(EXAMPLE)
    count = iter(range(1, 10**6))

    def fresh() -> tuple[Geneva, str]:
        data = state.apply_query(base.to_dict(),
                                 [("clearance_mm", f"{0.1 + 1e-5 * next(count)}")])
        return Geneva(**data), json.dumps(data, sort_keys=True)

    def phase(fn: Callable[[Geneva, str, dict[str, Any]], object]) -> float:
        best = math.inf
        for _ in range(repeats + 1):
            g, key = fresh()
            kin = build.kinematics(g, animation=False)
            kin["decimated"] = {n: decimate.figure(f) for n, f in kin["figures"].items()}
            t0 = time.perf_counter()
            fn(g, key, kin)
            best = min(best, time.perf_counter() - t0)
        return best

    def whole() -> float:
        best = math.inf
        for _ in range(repeats + 1):
            g, key = fresh()
            t0 = time.perf_counter()
            tasks.answer(g, key, ranges=False)
            best = min(best, time.perf_counter() - t0)
        return best

    def kinematics() -> float:
        best = math.inf
        for _ in range(repeats + 1):
            g, _key = fresh()
            t0 = time.perf_counter()
            build.kinematics(g, animation=False)
            best = min(best, time.perf_counter() - t0)
        return best

    g, key = fresh()
    payload = tasks.answer(g, key)
    return {
        "kinematics, checks, verdict, figures": kinematics(),
        "figure decimation": phase(lambda g, k, kin: {n: decimate.figure(f)
                                                      for n, f in kin["figures"].items()}),
        "figure content keys": phase(lambda g, k, kin: {n: tasks.content_key(f)
                                                        for n, f in kin["decimated"].items()}),
        "animation (wheel outline)": phase(lambda g, k, kin: tasks.animation(g, k)),
        "valid ranges (the server's, meanwhile)": phase(lambda g, k, kin: state.ranges(g)),
        "JSON encoding": best_of(lambda: json.dumps(payload), repeats),
        "the worker's whole answer": whole(),
        "json_kb": len(json.dumps(payload)) / 1e3,
    }


def cad_phases() -> dict[str, float]:
    """Time [s] of the CAD job's phases for a design not built before (after one build)."""
    from genevakit.cad.svg_export import model_svgs

    base = Geneva.from_file(EXAMPLE)
    build.cad_data(base)  # imports and first-call costs
    g = base.replace(clearance_mm=0.1234)
    out = {}
    t0 = time.perf_counter()
    model = g.cad("combined")
    out["wheel and driver (swept relief)"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    g.cad_checks("combined")
    out["drawing checks"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    model_svgs(model, **g.drawing_sheet("combined"))
    out["drawing sheets (SVG)"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    build.cad_data(g)  # the wheel, driver and checks cached: the rest of the job
    out["the rest of the job (sheets again, mass, ...)"] = time.perf_counter() - t0
    return out


# --------------------------------------------------------------------------- (b) browser

def _updates(page: Any) -> int:
    return int(page.evaluate("Number(document.body.dataset.updates || 0)"))


def _series(page: Any, key: str, values: list[str]) -> list[dict[str, float]]:
    """Type each value into the number box of ``key``; the page's own split of each update
    (``gk.parts``: total to the DOM updated, frame = to the next frame after it, fetch = until
    the answer is parsed, render, server, tables, animation, plots and figures drawn)."""
    box = page.locator(f"#in-{key.replace('.', '-')}")
    for v in values:
        n = _updates(page)
        box.fill(v)
        box.press("Enter")
        page.wait_for_function(f"Number(document.body.dataset.updates) > {n}")
        page.wait_for_function("gk.parts[gk.parts.length - 1].frame !== undefined")
        page.wait_for_timeout(50)
    return [dict(p) for p in page.evaluate("gk.parts")[-len(values):]]


def browser_updates(page: Any, changes: int = CHANGES) -> dict[str, list[dict[str, float]]]:
    """Four series of ``changes`` changes each (after one warm-up change): the slots, the
    clearance and the junction angle over values the server has not seen (the slots and
    the junction angle change both figures and the wheel, the clearance the slot figure and
    the wheel), and the clearance again over the same values (designs seen before)."""
    def box(key: str) -> str:
        return str(page.locator(f"#in-{key.replace('.', '-')}").input_value())

    start = {k: box(k) for k in ("slots", "clearance_mm", "junction_angle_deg")}
    _series(page, "clearance_mm", ["0.099"])  # warm-up
    out = {}
    slots = [str(z) for z in ([11, 12, 9, 13, 8, 14, 7, 15, 16, 17, 18, 19, 20, 21, 22, 23,
                               24, 6, 25, 26] * 2)[:changes]]
    out["slots"] = _series(page, "slots", slots)
    _series(page, "slots", [start["slots"]])  # back to the same text: the same query
    clearances = [f"{0.1 + 0.003 * (i + 1):.3f}" for i in range(changes)]
    out["clearance"] = _series(page, "clearance_mm", clearances)
    _series(page, "clearance_mm", [start["clearance_mm"]])
    angles = [f"{12.0 + 0.25 * (i + 1):.2f}" for i in range(changes)]
    out["junction angle"] = _series(page, "junction_angle_deg", angles)
    _series(page, "junction_angle_deg", [start["junction_angle_deg"]])
    out["a design seen before"] = _series(page, "clearance_mm", clearances)
    _series(page, "clearance_mm", [start["clearance_mm"]])
    return out


def first_renders(ctx_factory: Callable[[], Any], url: str,
                  n: int = FIRST_RENDERS) -> list[dict[str, float]]:
    """``n`` page loads, each in a fresh browser profile: navigation start to the first
    render done (``gk.firstRenderMs``), with the page's own split."""
    out = []
    for _ in range(n):
        with ctx_factory() as ctx:
            page = ctx.new_page()
            page.goto(url + "/")
            page.wait_for_function("gk.firstRender !== undefined", timeout=60000)
            out.append(dict(page.evaluate("gk.firstRender")))
            page.close()
    return out


def _cad_click(page: Any) -> float:
    """Click "Build CAD"; the time [ms] until the drawings are shown."""
    n = int(page.evaluate("Number(document.body.dataset.cad || 0)"))
    t0 = page.evaluate("performance.now()")
    page.click("#run-cad")
    page.wait_for_function(f"Number(document.body.dataset.cad || 0) > {n}", timeout=120000)
    return float(page.evaluate("gk.cadShownAt")) - t0


def build_cad(page: Any, clicks: int = CAD_CLICKS) -> dict[str, list[float]]:
    """"Build CAD" times [ms] of new designs (new clearances): clicked after the design was
    shown for :data:`DWELL_S` s, and clicked at once after the change (cold)."""
    out: dict[str, list[float]] = {"after the design was shown": [], "cold": []}
    box = page.locator("#in-clearance_mm")
    for i in range(clicks):
        for kind, dwell in (("after the design was shown", DWELL_S), ("cold", 0.0)):
            n = _updates(page)
            box.fill(f"{0.2 + 0.01 * i + (0.005 if dwell == 0.0 else 0.0):.3f}")
            box.press("Enter")
            page.wait_for_function(f"Number(document.body.dataset.updates) > {n}")
            page.wait_for_timeout(int(1e3 * dwell))
            out[kind].append(_cad_click(page))
    return out


def browser(changes: int = CHANGES) -> dict[str, Any]:
    """The browser benchmarks against one server of the built-in design (alpha0, beta0
    and b follow z, so a change of the slots changes every figure), its workers ready first."""
    from genevakit.web.app import create_app
    from webtools import browser_context, running_server

    def fresh() -> Any:
        return browser_context(Path(tempfile.mkdtemp(prefix="gk-bench-")))

    app = create_app()  # the paper's example with z-following defaults: `genevakit serve`
    with running_server(app) as url:
        pool = app.state.designer.pool
        end = time.monotonic() + 120.0
        while len(pool.pids()) < pool.budgets.workers and time.monotonic() < end:
            time.sleep(0.05)
        out: dict[str, Any] = {"first": first_renders(fresh, url)}
        with fresh() as ctx:
            page = ctx.new_page()
            page.goto(url + "/")
            page.wait_for_function("Number(document.body.dataset.updates || 0) >= 1",
                                   timeout=60000)
            out["updates"] = browser_updates(page, changes)
            out["cad"] = build_cad(page)
        return out


def print_browser(res: dict[str, Any]) -> None:
    """Print the browser figures."""
    print(f"  browser: change -> redrawn page, {CHANGES} changes each: median / p95 "
          "(min-max) [ms]; medians of the split: until the answer (server), render "
          "(tables, animation, plots; figures redrawn)")
    for name, parts in res["updates"].items():
        med = {k: statistics.median([p.get(k) or 0.0 for p in parts])
               for k in ("fetch", "server", "render", "tables", "anim", "plots", "drawn")}
        print(f"    {name:22s} {stats([p['frame'] for p in parts])}   "
              f"fetch {med['fetch']:.0f} ({med['server']:.0f}), render {med['render']:.0f} "
              f"({med['tables']:.0f}, {med['anim']:.0f}, {med['plots']:.0f}; "
              f"{med['drawn']:.1f})")
    first = res["first"]
    med = {k: statistics.median([f[k] for f in first]) for k in first[0]}
    print(f"  browser: first render, fresh profile, {len(first)} loads: "
          f"{stats([f['total'] for f in first])} ms; medians: answer shown "
          f"{med['answer']:.0f} ms, plotly.js ready {med['plotly']:.0f} ms")
    for kind, times in res["cad"].items():
        print(f"  browser: Build CAD, {kind:28s} {stats(times)} ms")


def main(argv: list[str] | None = None) -> None:
    """Run (a), (b) and (c); ``--browser-only`` runs (b) alone, ``--no-report`` leaves (c)
    out."""
    args = sys.argv[1:] if argv is None else argv
    try:
        import playwright  # noqa: F401
        import plotly  # noqa: F401
        import starlette  # noqa: F401
    except ModuleNotFoundError as exc:
        print(f"bench_web needs the test extras ({exc.name} is missing): "
              "pip install -e '.[test]' (or run `make test` once)")
        return
    print("live designer and report (paper example)")
    if "--browser-only" not in args:
        print(f"  [{machine()}]")
        tasks.warm_up()
        ph = server_phases()
        size_kb = ph.pop("json_kb")
        print(f"  server: a new design's /api/evaluate answer by phase, best of 7 "
              f"({size_kb:.0f} kB of JSON)")
        for name, t in ph.items():
            print(f"    {name:38s} {1e3 * t:8.1f} ms")
        from genevakit.web.app import DesignEntry, Designer

        designer = Designer(str(EXAMPLE))
        key = json.dumps(designer.base.to_dict(), sort_keys=True)
        entry = DesignEntry(designer.base)
        designer.answer(entry, key)
        t_cached = best_of(lambda: designer.answer(entry, key), 7)
        print(f"    a cached answer                        {1e6 * t_cached:8.1f} us")
        print("  server: the CAD job of a new design by phase")
        for name, t in cad_phases().items():
            print(f"    {name:38s} {1e3 * t:8.1f} ms")
    print(f"  [{machine()}]")
    print_browser(browser())
    print(f"  [{machine()}]")
    if "--browser-only" in args or "--no-report" in args:
        return
    base = Geneva.from_file(EXAMPLE)
    t_report = best_of(lambda: report_html(base.replace()), 2)
    t_report_nocad = best_of(lambda: report_html(base.replace(), cad=False), 3)
    size_mb = len(report_html(base).encode()) / 1e6
    print(f"  report: full (dynamics, CAD + checks), {size_mb:.1f} MB {t_report:8.2f} s")
    print(f"  report: without CAD                             {t_report_nocad:8.2f} s")
    print(f"  [{machine()}]")


if __name__ == "__main__":
    t0 = time.perf_counter()
    main()
    print(f"({time.perf_counter() - t0:.0f} s)")

"""Report benchmarks: how fast ``genevakit report``'s page opens in headless Chromium, and its
size, for the ways its figures can be drawn.

"Opens" is measured in the page, from navigation start (``performance.now()`` = 0) to the
first animation frame at which the load event has fired AND every figure of the page (not only
the visible ones) is drawn: its static SVG laid out, or its Plotly ``.main-svg`` made. The
browser is Debian's Chromium through Playwright, a fresh profile for each load (no code
cache), the file from disk, every request other than ``file:`` and ``data:`` counted (there
must be none). Variants of the same report (paper example, dynamics, sizing and CAD):

- ``static`` -- the default: figures as inline SVG (Matplotlib), no plotly.js;
- ``interactive`` -- ``--interactive``: the same plus plotly.js inlined as text, compiled only
  when a figure's button is clicked (the click to a drawn Plotly figure is timed too);
- ``plotly on load`` -- the report as it was before static figures: the full plotly.js
  compiled and every figure drawn by Plotly at load (the interactive file with its static
  drawings removed and its plotly.js made a script);
- ``plotly basic on load`` -- the same with plotly.js's basic bundle (scatter, bar, pie),
  where the live designer ships one (``genevakit/web/static/plotly-basic.min.js``).

Each variant is loaded ``REPEATS`` times, interleaved (a disturbance of the shared machine hits
all alike): best and median. Also the time to draw the three figures as SVG.

Run: ``make bench`` or ``.venv/bin/python benchmarks/bench_report.py``. Without Playwright (the
test extras) it says so and returns :data:`SKIPPED`.
"""

from __future__ import annotations

import re
import statistics
import sys
import tempfile
import time
from pathlib import Path

from genevakit import Geneva
from genevakit.report import build, report_html

from timing import best_of

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "paper_packinghouse.toml"
BASIC = ROOT / "src" / "genevakit" / "web" / "static" / "plotly-basic.min.js"
sys.path.insert(0, str(ROOT / "tests"))  # the browser helpers of the tests
REPEATS = 5
SKIPPED = 77  # benchmarks/run.py: not measured, an extra is missing

#: In the page: resolves with the time [ms since navigation start] of the first frame at which
#: the load event has fired and every .plot holds a drawn figure.
OPENED = """() => new Promise(resolve => {
  const drawn = p => p.querySelector('.main-svg') ||
    Array.from(p.querySelectorAll('.plot-static svg'))
      .some(s => s.getBoundingClientRect().width > 0);
  const frame = () => {
    const nav = performance.getEntriesByType('navigation')[0];
    const plots = Array.from(document.querySelectorAll('.plot'));
    if (nav && nav.loadEventEnd > 0 && plots.length && plots.every(drawn)) {
      resolve(performance.now());
    } else {
      requestAnimationFrame(frame);
    }
  };
  frame();
})"""


def plotly_on_load(interactive_html: str, bundle: str | None = None) -> str:
    """The interactive report as the report was before static figures: no static drawings
    (so every figure is drawn by Plotly at once) and plotly.js a script run at load."""
    text, n = re.subn(r'<div class="plot-static">.*?</svg>\s*</div>(<button[^>]*>[^<]*</button>)?',
                      "", interactive_html, flags=re.S)
    if n != interactive_html.count('<div class="plot-static">'):
        raise RuntimeError("not every static drawing was removed")
    text = text.replace('<script type="text/plain" id="gk-plotly">', '<script id="gk-plotly">')
    if bundle is not None:
        start = text.index('<script id="gk-plotly">') + len('<script id="gk-plotly">')
        text = text[:start] + bundle + text[text.index("</script>", start):]
    return text


def open_times(files: dict[str, Path], repeats: int) -> dict[str, list[float]]:
    """Each file loaded ``repeats`` times in turn, each in a fresh profile: opened [ms]."""
    from webtools import browser_context

    times: dict[str, list[float]] = {k: [] for k in files}
    stray: list[str] = []
    for _ in range(repeats):
        for name, path in files.items():
            with tempfile.TemporaryDirectory(prefix="gk-bench-report-") as profile, \
                    browser_context(Path(profile)) as ctx:
                page = ctx.new_page()
                page.on("request", lambda r: stray.append(r.url)
                        if not r.url.startswith(("file:", "data:")) else None)
                page.goto(path.as_uri(), wait_until="commit")
                times[name].append(float(page.evaluate(OPENED)))
    if stray:
        raise RuntimeError(f"the report made network requests: {stray[:3]}")
    return times


def click_to_plotly(path: Path, repeats: int) -> list[float]:
    """The interactive report: a figure's button clicked -> its Plotly figure drawn [ms]."""
    from webtools import browser_context

    out = []
    for _ in range(repeats):
        with tempfile.TemporaryDirectory(prefix="gk-bench-report-") as profile, \
                browser_context(Path(profile)) as ctx:
            page = ctx.new_page()
            page.goto(path.as_uri())
            out.append(float(page.evaluate("""() => new Promise(resolve => {
              const t0 = performance.now();
              document.querySelector('#fig-motion button.gk-live').click();
              const frame = () => document.querySelector('#fig-motion .main-svg')
                ? resolve(performance.now() - t0) : requestAnimationFrame(frame);
              frame();
            })""")))
    return out


def main() -> int:
    """Print the opening times and sizes; :data:`SKIPPED` without Playwright."""
    try:
        import playwright  # noqa: F401
    except ModuleNotFoundError as exc:
        print(f"bench_report needs the test extras ({exc.name} is missing): "
              "pip install -e '.[test]' (or run `make test` once)")
        return SKIPPED
    from genevakit.report.figure_svg import figure_svg

    g = Geneva.from_file(EXAMPLE)
    data = build.build_report(g)
    figs = [data.kin["figures"]["motion"], data.kin["figures"]["slot"],
            data.dynamics["figure"] if data.dynamics else None]
    t_svg = best_of(lambda: [figure_svg(f) for f in figs if f is not None], 3)
    with tempfile.TemporaryDirectory(prefix="gk-bench-report-") as tmp:
        _measure(g, Path(tmp), t_svg)
    return 0


def _measure(g: Geneva, out: Path, t_svg: float) -> None:
    """Write the variants into ``out``, load them and print the table."""
    static = report_html(g)
    interactive = report_html(g, interactive=True)
    variants = {"static (default)": static, "interactive (--interactive)": interactive,
                "plotly on load (before)": plotly_on_load(interactive)}
    if BASIC.is_file():
        variants["plotly basic on load"] = plotly_on_load(
            interactive, BASIC.read_text(encoding="utf-8"))
    files = {}
    for i, (name, text) in enumerate(variants.items()):
        files[name] = out / f"report-{i}.html"
        files[name].write_text(text, encoding="utf-8")
    times = open_times(files, REPEATS)
    clicks = click_to_plotly(files["interactive (--interactive)"], 3)
    print(f"report page in headless Chromium (paper example, {REPEATS} loads each, "
          "interleaved, fresh profile): opened = load event and every figure drawn")
    print(f"  {'variant':30s} {'size':>8s} {'best':>8s} {'median':>8s}")
    for name, path in files.items():
        t = times[name]
        print(f"  {name:30s} {path.stat().st_size / 1e6:6.2f} MB {min(t):6.0f} ms "
              f"{statistics.median(t):6.0f} ms")
    print(f"  interactive: click -> Plotly figure drawn (compiles plotly.js), median of 3  "
          f"{statistics.median(clicks):6.0f} ms")
    print(f"  the three figures as SVG (Matplotlib), best of 3        {1e3 * t_svg:8.0f} ms")
    print("  network requests: none")


if __name__ == "__main__":
    t0 = time.perf_counter()
    code = main()
    print(f"({time.perf_counter() - t0:.0f} s)")
    sys.exit(code)

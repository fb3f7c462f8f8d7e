"""The library leaves its user's environment alone: no Matplotlib backend is chosen or
switched by making and saving genevakit's figures (a notebook keeps its own)."""

from __future__ import annotations

import os
import subprocess
import sys

PROBE = """
import matplotlib
from genevakit import Geneva
from genevakit.dynamics import plots
from genevakit.io import save_figure
from genevakit.plotting import contour_figure, motion_figure
g = Geneva(slots=6, center_distance_mm=100.0, pin_radius_mm=5.0, clearance_mm=0.1,
           junction_angle_deg=10.0, crank_speed_rpm=30.0)
save_figure(motion_figure([g.program("classic"), g.program("combined")]), OUT + "/m.png")
save_figure(contour_figure(g.program()), OUT + "/c.png")
save_figure(plots.plot_acceleration(g.simulate(warn=False)), OUT + "/a.png")
save_figure(g.simulate(warn=False).plot(), OUT + "/r.png")
save_figure(g.program().plot(), OUT + "/p.png")
from genevakit.optimal.plots import comparison_figure
from genevakit.sizing.plots import torque_figure
save_figure(torque_figure(g.size()), OUT + "/t.png")
save_figure(comparison_figure(g.replace(synthesis={"objective": "peak_acceleration"}).optimal),
            OUT + "/o.png")
import sys
print(matplotlib.rcParams._get_backend_or_none(), "matplotlib.pyplot" in sys.modules)
"""


def test_figures_do_not_choose_a_backend(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    out = subprocess.run([sys.executable, "-c", f"OUT = {str(tmp_path)!r}\n" + PROBE],
                         env=env, capture_output=True, text=True, timeout=300, check=True)
    assert out.stdout.split() == ["None", "False"]
    assert all((tmp_path / n).stat().st_size > 1000 for n in ("m.png", "c.png", "a.png",
                                                                   "r.png", "p.png", "t.png",
                                                                   "o.png"))


def test_code_says_what_it_does_not_its_history():
    # history goes to the changelog and commit messages: no "issue 7" in code or comments
    import re
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    pattern = re.compile(r"\bissues? #?\d+\b|\blast stop\b", re.IGNORECASE)
    hits = [f"{path.relative_to(root)}:{n}: {line.strip()}"
            for folder in ("src", "tests", "benchmarks", "docs/examples")
            for path in sorted((root / folder).rglob("*.py"))
            for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
            if pattern.search(line) and path.name != "test_library_hygiene.py"]
    assert hits == []

"""The Exudyn peer model of the benchmark (benchmarks/bench_peer_exudyn.py) is the same model as
genevakit's: its torque, written in plain Python from the equations, against genevakit's compiled
right-hand side; a run of Exudyn's own DOPRI5 against genevakit's solver; and the benchmark runner
reports a missing ``peer`` extra as skipped, never as a measurement."""

from __future__ import annotations

import importlib.util
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from genevakit.dynamics import model as m

ROOT = Path(__file__).resolve().parents[1]
BENCH = ROOT / "benchmarks" / "bench_peer_exudyn.py"


def _load():
    spec = importlib.util.spec_from_file_location("bench_peer_exudyn", BENCH)
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


bench = _load()
G = bench.case()
PROB, DIAGNOSTICS = bench.genevakit_rhs(G)
TORQUE = bench.PinTorque(G)


def test_torque_equals_genevakits_over_random_states():
    # 20,000 states near the motion (about a quarter in contact); both evaluate the same
    # equations in double precision, so they agree to round-off: 1e-9 relative leaves room
    # for the penetration's cancellation (micrometres out of 0.1 m, ~1e-12 relative)
    out = bench.torque_agreement(G, 20_000)
    assert out["in_contact"] > 2_000
    assert out["max_rel_in_contact"] <= 1e-9
    assert out["max_abs_over_peak"] <= 1e-9
    assert out["zero_agree"] == 1.0


@settings(max_examples=300, deadline=None)
@given(frac=st.floats(0.0, 1.0), lateral=st.floats(-3.0, 3.0), rate=st.floats(-2.0, 2.0))
def test_torque_equals_genevakits_anywhere(frac, lateral, rate):
    # any crank angle of the index, the wheel up to three half-clearances off the program
    # (deep in either flank) at any speed within 2 m/s of penetration rate
    d = G.design
    t = frac * d.engagement_time_s
    nominal = G.program("classic").at_time(np.array([t]))
    rho = d.pin_distance(-d.alpha0 + d.omega1 * t)
    beta = float(nominal.beta[0]) + lateral * 0.5 * d.e / rho
    omega = float(nominal.omega2[0]) + rate / rho
    ours = PROB.total_inertia * DIAGNOSTICS(t, beta, omega)[m.D_EPS]
    theirs = TORQUE(t, beta, omega)
    # the force at the deepest states is ~1e4 N at a lever of 0.1 m: round-off near 1e-9 N m
    assert math.isclose(theirs, ours, rel_tol=1e-9, abs_tol=1e-6)


def test_exudyn_run_agrees_with_genevakit():
    # Exudyn's DOPRI5 at 1e-10 against genevakit at 1e-10: the benchmark measured eps_a and
    # eps_c of Exudyn at 1e-10 1.4e-5 / 1.1e-5 off a converged genevakit run (its metrics
    # come from the samples, refined by a parabola), so 1e-4 holds with a margin
    setup = bench.ExudynSetup(G)
    run = bench.run_exudyn(setup, 1e-10)
    assert run.t[0] == 0.0 and math.isclose(run.t[-1], G.design.engagement_time_s,
                                             rel_tol=1e-12)
    em = bench.exudyn_metrics(G, run)
    res = bench.case(1e-10).simulate("classic", warn=False)
    ours = res.metrics
    assert math.isclose(em.eps_a_deg_s2, ours.eps_a_deg_s2, rel_tol=1e-4)
    assert math.isclose(em.eps_c_deg_s2, ours.eps_c_deg_s2, rel_tol=1e-4)
    assert em.impact_count == ours.impact_count
    # the wheel's state as the pin reaches the mouth: two integrators at 1e-10 (error per
    # unit time ~1e-10 of the scales, over 0.8 s) agree to far better than 1e-8
    assert abs(run.beta[-1] - res.beta[-1]) < 1e-9
    assert abs(run.omega[-1] - res.omega2[-1]) < 1e-8


def test_missing_peer_extra_is_reported_as_skipped(tmp_path):
    # without exudyn the benchmark prints one line naming the extra; the runner reports it as
    # skipped (not measured) on the page and does not fail
    code = ("import sys; sys.modules['exudyn'] = None; sys.path.insert(0, 'benchmarks');"
            "import run; print(run.main(['--only', 'peer_exudyn', '--output', sys.argv[1]]))")
    out = subprocess.run([sys.executable, "-c", code, str(tmp_path / "page.md")], cwd=ROOT,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout.strip().splitlines()[-1]) == 0
    assert "pip install 'genevakit[peer]'" in out.stdout
    page = (tmp_path / "page.md").read_text()
    assert "1 skipped (not measured): bench_peer_exudyn.py" in page
    assert "**SKIPPED** (not measured)" in page
    assert "| contender |" not in page  # no table: nothing measured


def test_symbolic_torque_equals_genevakits():
    # the symbolic user function, evaluated by Exudyn's expression tree in C++, at 1,000
    # random states against genevakit's compiled right-hand side (same equations, double
    # precision: round-off only)
    setup = bench.ExudynSetup(G)
    _sc, mbs, _ss, _sensors, force = bench.build_exudyn(setup, 1e-6, symbolic=True)
    states = bench.random_states(G, 1_000, seed=3)
    ours = np.array([PROB.total_inertia * DIAGNOSTICS(*s)[m.D_EPS] for s in states])
    theirs = np.array([force.Evaluate(mbs, s[0], 0, [s[1]], [s[2]])[0] for s in states])
    assert np.count_nonzero(ours) > 100
    assert np.abs(theirs - ours).max() <= 1e-9 * np.abs(ours).max()

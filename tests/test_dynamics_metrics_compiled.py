"""The Table 2 metrics' compiled pass (genevakit.dynamics.metrics_pass) against the same
definitions computed step by step in Python (tests/metrics_reference.py).

The reference asks the dense output's kernels one question at a time (an extreme in a window,
a crossing in a step, the contact events) and decides the windows in Python over NumPy arrays;
the compiled pass decides them in one kernel. Both evaluate the same floating-point
operations in the same order (no fastmath: no reordering, no fused multiply-add), so every
metric is expected equal to the last bit; the stated tolerance, 1e-9 relative, is the
contract for the metrics at equal solver tolerance. Checked on every design of examples/, both
slots, at the default and a loose tolerance, on random designs of tests/strategies.py, and on
results without dense output (the solve_ivp reference: samples only).
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from genevakit import Geneva
from genevakit.dynamics import simulate
from genevakit.dynamics.metrics import DynamicsMetrics, compute_metrics
from genevakit.dynamics.reference import simulate_reference
from genevakit.errors import GenevaError
from metrics_reference import compute_metrics_reference

from strategies import designs

ROOT = Path(__file__).resolve().parent.parent
DESIGNS = sorted(p for p in (ROOT / "examples").glob("paper_*.toml"))
#: the contract: every metric unchanged to this relative difference at equal tolerance
RTOL = 1e-9


def _worst(got: DynamicsMetrics, want: DynamicsMetrics) -> float:
    """Largest relative difference over every scalar and every impact's numbers (NaN equal
    only to NaN; an integer or a count must be equal)."""
    worst = 0.0
    a, b = got.to_dict(), want.to_dict()
    assert a.keys() == b.keys()
    assert len(a["impacts"]) == len(b["impacts"])
    pairs = [(a[k], b[k]) for k in a if k != "impacts"]
    for ia, ib in zip(a["impacts"], b["impacts"], strict=True):
        pairs += [(ia[k], ib[k]) for k in ia]
    for x, y in pairs:
        if isinstance(y, int):
            assert x == y
            continue
        if math.isnan(y):
            assert math.isnan(x)
            continue
        assert not math.isnan(x)
        if x != y:
            worst = max(worst, abs(x - y) / max(abs(y), 1e-300))
    return worst


@pytest.mark.parametrize("tolerance", [None, 1e-4])
@pytest.mark.parametrize("kind", ["classic", "combined"])
@pytest.mark.parametrize("path", DESIGNS, ids=lambda p: p.stem)
def test_the_compiled_metrics_are_the_reference_on_the_examples(path, kind, tolerance):
    g = Geneva.from_file(path)
    res = g.simulate(kind, warn=False) if tolerance is None else \
        g.simulate(kind, warn=False, tolerance=tolerance)
    assert res.dense is not None
    for window, settle in ((5.0, 0.1), (15.0, 0.3), (1.0, 0.02)):
        got = compute_metrics(res, window, settle)
        want = compute_metrics_reference(res, window, settle)
        assert _worst(got, want) <= RTOL
    assert got.impact_count >= 1  # contacts happened: the windows were exercised


@settings(max_examples=12, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(designs(), st.sampled_from(["classic", "combined"]), st.sampled_from([1e-6, 1e-4]))
def test_the_compiled_metrics_are_the_reference_on_random_designs(design, kind, tolerance):
    design = design.replace(crank_speed_rpm=min(design.crank_speed_rpm, 120.0),
                            clearance_mm=max(design.clearance_mm, 1e-3))
    g = Geneva.from_design(design, dynamics={"tolerance": tolerance})
    try:
        res = g.simulate(kind, warn=False)
    except GenevaError:  # a slot that cannot be simulated has no metrics to compare
        assume(False)
        return
    assert _worst(compute_metrics(res), compute_metrics_reference(res)) <= RTOL


@pytest.mark.parametrize("kind", ["classic", "combined"])
def test_the_compiled_metrics_are_the_reference_without_dense_output(kind):
    # the solve_ivp model's result has samples only: parabolas through the extreme samples,
    # window edges at samples, the values at a window's edges interpolated
    g = Geneva.from_file(ROOT / "examples" / "paper_standard.toml")
    program = g.program(kind)
    res = simulate_reference(program.design, program, g.dynamics_parameters,
                             wheel_inertia=g.wheel_inertia(kind), rtol=1e-8)
    assert res.dense is None
    got, want = compute_metrics(res), compute_metrics_reference(res)
    assert got.impact_count >= 1
    assert _worst(got, want) <= RTOL
    # and the dense run of the same motion agrees with it to the solvers' accuracy
    dense = simulate(program.design, program, g.dynamics_parameters,
                     wheel_inertia=g.wheel_inertia(kind), warn=False).metrics
    assert got.eps_c_deg_s2 == pytest.approx(dense.eps_c_deg_s2, rel=0.05)

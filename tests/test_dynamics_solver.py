"""One index motion with clearance: physics checks of the numba solver.

Tolerances and why:
- e -> 0 with a 1000x stiffer contact: the static penetration is ~1.1 um, so the wheel lags
  its program by ~delta/rho ~ 5e-6 rad; we allow 2e-5 rad (0.0011 deg), and 1 % of the peak
  speed for omega2 (the classic wheel must jump to eq. (3)'s finite acceleration at entry
  and rings at the contact frequency).
- energy: with damping and friction off the only errors are the integrator's; the solver's
  tolerance 1e-6 keeps the drift below 1e-6 of the peak kinetic energy, we allow 1e-5.
- convergence: the issue's criterion, metrics within 1 % when the tolerance is 100x tighter.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from genevakit.design import GenevaDesign
from genevakit.dynamics import DynamicsParameters
from genevakit.dynamics import model as m
from genevakit.dynamics.parameters import ADAMS_STIFFNESS_N_PER_M_N
from genevakit.dynamics.problem import EXIT_OVERRUN_DEG
from genevakit.errors import ConvergenceError, ParameterError, SynthesisError
from genevakit.program import make_program
from genevakit.synthesis import PAPER_COEFFICIENTS, from_coefficients

from runs import simulate
from strategies import designs

STANDARD = GenevaDesign(10, 300.0, 12.0, 0.1, 12.0, 30.0)
PAPER = GenevaDesign(10, 300.0, 12.0, 0.1, 12.0, 30.0, crank_radius_mm=92.0,
                     alpha0_deg=72.0, beta0_deg=18.0)
KINDS = ("classic", "combined")
EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


@pytest.fixture(scope="module")
def runs():
    """Default-parameter runs of the standard design, shared by several tests."""
    return {k: simulate(STANDARD, k) for k in KINDS}


@pytest.mark.parametrize("design", [STANDARD, PAPER], ids=["standard", "paper_b92"])
@pytest.mark.parametrize("kind", KINDS)
def test_zero_clearance_follows_the_program(design, kind):
    stiff = DynamicsParameters(stiffness_N_per_m_n=1e3 * ADAMS_STIFFNESS_N_PER_M_N)
    res = simulate(design.replace(clearance_mm=0.0), kind, stiff)
    assert np.abs(res.tracking_error).max() < 2e-5
    peak = np.abs(res.omega2_nominal).max()
    assert np.abs(res.omega2 - res.omega2_nominal).max() < 0.01 * peak
    # classic wheel angle equals eq. (1) at entry and exit (b = 92: +-17.858 deg)
    beta_end = math.atan2(design.lam * math.sin(design.alpha0),
                          1 - design.lam * math.cos(design.alpha0))
    if kind == "classic":
        assert res.beta[0] == pytest.approx(-beta_end, abs=1e-12)
        assert res.beta[-1] == pytest.approx(beta_end, abs=3e-5)
    else:
        assert res.beta[-1] == pytest.approx(design.beta0, abs=3e-5)


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("model", ["impact", "hunt_crossley"])
def test_energy_is_conserved_without_damping_and_friction(kind, model):
    # impact with c_max = 0, Hunt-Crossley with c_r = 1 (chi = 0): both conservative
    params = DynamicsParameters(contact_model=model, max_damping_N_s_per_m=0.0,
                                restitution=1.0, friction=False)
    res = simulate(STANDARD, kind, params)
    assert res.metrics.impact_count >= 2  # the pin rattles: several impacts
    total = res.kinetic_energy + res.potential_energy - res.work_drive
    assert np.abs(total - total[0]).max() < 1e-5 * res.kinetic_energy.max()
    assert res.dissipated_energy[-1] == pytest.approx(0.0, abs=1e-12)


def test_energy_balance_with_dissipation(runs):
    for res in runs.values():
        assert res.dissipated_energy[-1] > 0.1  # J: friction on a sliding pin
        assert abs(res.metrics.energy_residual_J) < 1e-5 * res.dissipated_energy[-1]
        assert np.all(np.diff(res.work_friction) >= -1e-12)  # friction only dissipates


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("model", ["impact", "lankarani_nikravesh"])
def test_convergence_100x_tighter(kind, model, runs):
    params = DynamicsParameters(contact_model=model)
    base = runs[kind].metrics if model == "impact" else simulate(STANDARD, kind, params).metrics
    tight = simulate(STANDARD, kind, params.replace(tolerance=1e-8)).metrics
    for name in ("eps_a_deg_s2", "eps_b_deg_s2", "eps_c_deg_s2", "eps_d_deg_s2",
                 "peak_contact_force_N", "energy_dissipated_J", "peak_jerk_deg_s3",
                 "max_penetration_mm", "entry_impact_speed_m_s", "reversal_impact_speed_m_s"):
        a, b = getattr(base, name), getattr(tight, name)
        assert abs(a - b) <= 0.01 * abs(b), name


def test_static_penetration_under_constant_load():
    # a slow crank against a large constant resisting torque: quasi-static, friction off,
    # the contact force is T0 / x_Q (straight slot, normal along y) and the penetration
    # must equal (F/K)^(1/n)
    design = STANDARD.replace(crank_speed_rpm=1.0)
    t0 = 50.0
    params = DynamicsParameters(friction=False, resisting_torque_N_m=t0, max_step_deg=2.0)
    res = simulate(design, "classic", params)
    mid = (np.degrees(res.alpha) > -40) & (np.degrees(res.alpha) < -5)
    assert mid.sum() > 10
    force = t0 / res.contact_point[0][mid]  # inertia torque is < 1e-3 of T0 here
    k, n = params.stiffness_N_per_m_n, params.force_exponent
    assert res.normal_force[mid] == pytest.approx(force, rel=2e-3)
    assert res.penetration[mid] == pytest.approx((force / k) ** (1 / n), rel=1e-3)


def test_friction_opposes_slip_and_torque_is_force_times_lever(runs):
    for res in runs.values():
        on = res.flank != 0
        assert np.all(res.friction_force[on] * res.slip[on] <= 0.0)
        assert np.any(res.friction_force[on] != 0.0)
    res = runs["classic"]  # straight slot: n = (0, flank), t = (-flank, 0)
    on = (res.flank != 0) & (res.alpha <= STANDARD.alpha0)  # on the flank, not its corner
    qx, qy = res.contact_point[:, on]
    lever = res.flank[on] * (qx * res.normal_force[on] - qy * res.friction_force[on])
    assert res.torque[on] == pytest.approx(lever, rel=1e-12, abs=1e-12)
    # and the normal force's lever arm is the contact point's distance along the slot
    no_fric = simulate(STANDARD, "classic", DynamicsParameters(friction=False))
    on = (no_fric.flank != 0) & (no_fric.alpha <= STANDARD.alpha0)
    assert no_fric.torque[on] == pytest.approx(
        no_fric.flank[on] * no_fric.normal_force[on] * no_fric.contact_point[0, on], rel=1e-12)


def test_roller_pin_has_no_friction():
    res = simulate(STANDARD, "classic", DynamicsParameters(roller_pin=True))
    assert np.all(res.friction_force == 0.0)
    assert res.work_friction[-1] == 0.0


def test_events_and_metrics(runs):
    for res in runs.values():
        mt = res.metrics
        # the pin drifts across the gap first: first contact a few degrees after entry,
        # the reversal impact several degrees after alpha = 0 (docs/paper.md)
        assert -72.0 < mt.first_contact_deg < -60.0
        assert 0.0 < mt.flank_switch_deg < 20.0
        assert mt.impacts[0].flank == 1
        assert mt.eps_a_deg_s2 > 0 and mt.eps_c_deg_s2 < 0
        assert mt.entry_impact_speed_m_s > 0 and mt.reversal_impact_speed_m_s > 0
        assert mt.peak_contact_force_N > 0 and mt.peak_jerk_deg_s3 > 0
        d = mt.to_dict()
        assert set(res.metrics.table2()) == {"eps_a", "eps_b", "eps_c", "eps_d"}
        assert d["impacts"][0]["flank"] == 1
    # the combined contour enters later and softer than the straight slot
    c, n = runs["classic"].metrics, runs["combined"].metrics
    assert n.first_contact_deg > c.first_contact_deg
    assert abs(n.eps_a_deg_s2) < abs(c.eps_a_deg_s2)
    assert abs(n.exit_jump_deg_s2) < 0.2 * abs(c.exit_jump_deg_s2)


def _split_at_rebounds(res, segs):
    """The sample contact segments split where the dense penetration, sampled finely
    inside a step with both ends in contact, goes below zero (a bounce between steps)."""
    out = []
    for i, j in segs:
        ch = m.D_DPOS if res.flank[i] > 0 else m.D_DNEG
        first = i
        for k in range(i + 1, j + 1):
            ts = np.linspace(res.t[k - 1], res.t[k], 257)[1:-1]
            if np.any(res.dense.channel(ts, ch) < 0.0):
                out.append((first, k - 1))
                first = k
        out.append((first, j))
    return out


@pytest.mark.parametrize("tolerance", [1e-3, 1e-6])
def test_contact_onsets_and_ends_lie_where_the_penetration_crosses_zero(runs, tolerance):
    # every impact's onset: its flank's penetration is zero there (to the root search's
    # 1e-12 of the step) and rising, at the reported rate; every end: zero and falling
    from genevakit.dynamics.metrics import contact_segments

    for kind in KINDS:
        res = runs[kind] if tolerance == 1e-6 else simulate(
            STANDARD, kind, DynamicsParameters(tolerance=tolerance), warn=False)
        dense = res.dense
        assert dense is not None
        mt = res.metrics
        segs = _split_at_rebounds(res, contact_segments(res.flank))
        assert len(segs) == len(mt.impacts) >= 2
        for (i, j), imp in zip(segs, mt.impacts, strict=True):
            ch = m.D_DPOS if imp.flank > 0 else m.D_DNEG
            rate = m.D_RPOS if imp.flank > 0 else m.D_RNEG
            # zero to 1e-9 of the largest penetration (a root off by 1 % of the step would
            # leave ~1e-3 of it)
            zero = 1e-9 * mt.max_penetration_mm * 1e-3
            t0, t1 = imp.time_s, imp.time_s + imp.duration_s
            assert res.t[i - 1] <= t0 <= res.t[i]
            assert abs(dense.channel(np.array([t0]), ch)[0]) <= zero
            assert imp.impact_speed_m_s == pytest.approx(
                dense.channel(np.array([t0]), rate)[0], rel=1e-9)
            assert imp.impact_speed_m_s > 0.0
            if j + 1 < len(res.t):  # the contact ends within the next step
                assert res.t[j] <= t1 <= res.t[j + 1]
                assert abs(dense.channel(np.array([t1]), ch)[0]) <= zero
                assert dense.channel(np.array([t1]), rate)[0] < 0.0


def test_result_columns(runs):
    res = runs["combined"]
    cols = res.to_columns()
    for name in ("time_s", "crank_angle_deg", "wheel_angle_deg", "wheel_speed_rad_s",
                 "wheel_accel_deg_s2", "flank", "penetration_mm", "normal_force_N",
                 "friction_force_N", "slip_speed_m_s"):
        assert len(cols[name]) == len(res.t)
    assert cols["crank_angle_deg"][0] == pytest.approx(-72.0)
    assert 72.0 < cols["crank_angle_deg"][-1] <= 72.0 + EXIT_OVERRUN_DEG  # the corner roll-off
    off = simulate(STANDARD, "classic", DynamicsParameters(mouth_corner=False))
    assert off.to_columns()["crank_angle_deg"][-1] == pytest.approx(72.0)
    assert set(np.unique(cols["flank"])) <= {-1, 0, 1}
    assert res.to_dict()["setup"]["wheel_inertia_kg_m2"] == pytest.approx(res.inertia)


def test_not_converging_raises():
    with pytest.raises(ConvergenceError, match="max_steps"):
        simulate(STANDARD, "classic", DynamicsParameters(max_steps=50))


def test_invalid_contour_raises():
    law = from_coefficients(STANDARD, PAPER_COEFFICIENTS)
    with pytest.raises(SynthesisError, match="crosses the slot axis"):
        simulate(STANDARD, make_program(STANDARD, "combined", law))


def test_bad_arguments():
    with pytest.raises(ParameterError):
        simulate(STANDARD, "straight")
    with pytest.raises(ParameterError):
        simulate(STANDARD, "classic", chunks=0)


def test_progress_and_interrupt():
    seen = []
    simulate(STANDARD, "classic", progress=seen.append, chunks=4)
    assert seen == sorted(seen) and seen[-1] == pytest.approx(1.0) and len(seen) >= 4

    def stop(fraction):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        simulate(STANDARD, "classic", progress=stop)


@pytest.mark.parametrize("kind", ["classic", "combined"])
def test_pauses_do_not_change_the_result(kind, monkeypatch):
    # the kernel pauses for progress reports and every PAUSE_STEPS steps without cutting a
    # step there: watched or not, in 1 chunk or 37, paused every step or never, the run is
    # the same to the bit (a cut step would move every later step)
    from genevakit.dynamics import solver

    plain = simulate(STANDARD, kind)
    watched = simulate(STANDARD, kind, progress=lambda f: None, chunks=37)
    monkeypatch.setattr(solver, "PAUSE_STEPS", 1)
    stepwise = simulate(STANDARD, kind)
    for res in (watched, stepwise):
        assert np.array_equal(res.t, plain.t)
        assert np.array_equal(res.beta, plain.beta) and np.array_equal(res.eps2, plain.eps2)
    assert plain.t[-1] > STANDARD.engagement_time_s  # past the mouth, out of contact at last
    assert plain.flank[-1] == 0.0 and plain.flank[-2] != 0.0


def test_load_inertia_and_resisting_torques_slow_the_wheel(runs):
    heavy = simulate(STANDARD, "classic", DynamicsParameters(load_inertia_kg_m2=5.0,
                                                             viscous_torque_N_m_s=2.0))
    assert heavy.inertia == pytest.approx(runs["classic"].inertia + 5.0)
    assert heavy.metrics.peak_contact_force_N > runs["classic"].metrics.peak_contact_force_N
    assert heavy.work_resisting[-1] > 0.0


@settings(max_examples=8)
@given(designs(standard_only=True), st.sampled_from(KINDS))
def test_any_design_runs_and_stays_in_its_slot(design, kind):
    # property: for valid standard designs the run finishes, the energy balance closes, and
    # the wheel never strays from its program by more than the play allows: the pin centre
    # is at most e/2 + max penetration off its path, i.e. |dbeta| rho <= that (5 % slack
    # for the path's slope)
    design = design.replace(crank_speed_rpm=min(design.crank_speed_rpm, 120.0),
                            clearance_mm=max(design.clearance_mm, 1e-3))
    try:
        res = simulate(design, kind, warn=False)
    except SynthesisError:  # a combined law that crosses the axis is refused, not simulated
        assume(False)
        return
    mt = res.metrics
    assert abs(mt.energy_residual_J) <= 1e-3 * max(mt.energy_dissipated_J, 1e-9) + 1e-9
    play = 0.5 * design.e + mt.max_penetration_mm * 1e-3
    rho_min = design.a - design.b
    assert np.abs(res.tracking_error).max() * rho_min <= 1.05 * play + 1e-9


@pytest.mark.parametrize("kind", KINDS)
def test_jerk_is_the_derivative_of_eps2(kind):
    # trapezoid rule: the change of eps2 over each step equals the mean jerk of its ends times
    # the step, up to O(h^2 j'') relative; with the steps of tolerance 1e-9 (~0.3 ms, a tenth
    # of the contact rise time) that is within 1 % of the peak jerk
    res = simulate(STANDARD, kind, DynamicsParameters(tolerance=1e-9))
    quotient = np.diff(res.eps2) / np.diff(res.t)
    mean = 0.5 * (res.jerk[1:] + res.jerk[:-1])
    smooth = res.flank[1:] == res.flank[:-1]  # no contact change inside the step
    # nor the mouth, where the flank ends in its corner: the jerk (through the damping's
    # d delta''/dt) steps there, as the contact's curvature does
    mouth = np.abs(res.alpha - STANDARD.alpha0) < 1e-9
    smooth &= ~(mouth[1:] | mouth[:-1])
    peak = np.abs(res.jerk).max()
    assert np.abs(quotient - mean)[smooth].max() < 0.01 * peak


def test_metric_windows(runs):
    from genevakit.dynamics.metrics import compute_metrics

    for res in runs.values():
        mt = res.metrics
        # the impact windows span at least their width and end once the vibration settled
        assert mt.entry_settled_deg >= mt.first_contact_deg + mt.window_deg
        assert mt.reversal_settled_deg >= mt.flank_switch_deg + mt.window_deg
        assert mt.entry_settled_deg < 0.0 < mt.reversal_settled_deg < mt.last_contact_deg
        # the smooth peak is the program's peak plus a settled residual (< settle fraction)
        assert abs(mt.eps_d_deg_s2 - mt.nominal_peak_accel_deg_s2) < (
            mt.settle_fraction * mt.nominal_peak_accel_deg_s2 + 1.0)
        wide = compute_metrics(res, window_deg=15.0)
        assert wide.entry_settled_deg >= mt.entry_settled_deg
        with pytest.raises(ParameterError):
            compute_metrics(res, window_deg=0.0)
        with pytest.raises(ParameterError):
            compute_metrics(res, settle_fraction=2.0)


@given(st.lists(st.sampled_from([-1.0, 0.0, 1.0]), max_size=40))
def test_contact_segments_are_the_runs_of_one_flank(values):
    # every maximal run of equal non-zero flank values, by a plain walk over the samples
    from genevakit.dynamics.metrics import contact_segments

    flank = np.array(values)
    want, i = [], 0
    while i < len(values):
        j = i
        while j + 1 < len(values) and values[j + 1] == values[i]:
            j += 1
        if values[i] != 0.0:
            want.append((i, j))
        i = j + 1
    assert contact_segments(flank) == want


@pytest.mark.parametrize("kind", KINDS)
def test_jerk_against_a_central_difference_of_the_model(kind):
    # the solver's one-sided jerk against a central difference (tau = 1e-6 of the run, error
    # (tau / rise time)^2) of the right-hand side evaluated here, at every sample off the
    # contact changes and the mouth (where the flank ends in its corner, a kink): within
    # 1e-4 of the peak jerk (measured 3e-6)
    res = simulate(STANDARD, kind)
    prob = res.dense
    tau = 1e-6 * res.t[-1]
    peak = np.abs(res.jerk).max()
    inside = np.flatnonzero((res.flank[1:-1] == res.flank[:-2])
                            & (res.flank[1:-1] == res.flank[2:])
                            & (np.abs(res.alpha[1:-1] - STANDARD.alpha0) > 1e-9)) + 1
    assert inside.size > 300
    for i in inside:
        y = np.array([res.beta[i], res.omega2[i], 0.0, 0.0, 0.0, 0.0])
        flow = np.zeros(6)
        flow[0], flow[1] = res.omega2[i], res.eps2[i]
        eps = []
        for sgn in (1.0, -1.0):
            dy, diag = np.zeros(6), np.zeros(m.N_DIAG)
            m.rhs(res.t[i] + sgn * tau, y + sgn * tau * flow, res.dense.impact_speed[i],
                  prob.p, prob.law_table, dy, diag)
            eps.append(diag[m.D_EPS])
        central = (eps[0] - eps[1]) / (2 * tau)
        assert abs(res.jerk[i] - central) < 1e-4 * peak, (i, res.jerk[i], central)


def test_the_impact_count_converges_with_the_tolerance():
    # a 0.87 mm/s re-contact at -65.5 deg bounces inside one solver step at the default
    # tolerance: it is found there as at every tighter one, at the same speed
    from genevakit import Geneva

    g = Geneva.from_file(EXAMPLES / "paper_standard.toml").replace(
        **{"dynamics.wheel_inertia_kg_m2": 1.0, "dynamics.friction": False})
    runs = {tol: g.replace(**{"dynamics.tolerance": tol}).simulate(warn=False).metrics.impacts
            for tol in (1e-5, 1e-6, 1e-7, 1e-8, 1e-9)}
    best = runs[1e-9]
    assert len(best) == 4 and best[1].crank_angle_deg == pytest.approx(-65.5, abs=0.05)
    for tol in (1e-6, 1e-7, 1e-8):
        assert len(runs[tol]) == len(best)
        for imp, ref in zip(runs[tol], best, strict=True):
            assert imp.flank == ref.flank
            assert imp.crank_angle_deg == pytest.approx(ref.crank_angle_deg, abs=1e-3)
            assert imp.impact_speed_m_s == pytest.approx(ref.impact_speed_m_s, rel=1e-2)
    assert len(runs[1e-5]) == len(best)


def test_a_channel_series_is_the_channel_at_each_time(runs):
    # the vectorised kernel against one call per time, at the steps, inside them, at the ends
    res = runs["combined"]
    dense = res.dense
    assert dense is not None
    inside = 0.5 * (res.t[:-1] + res.t[1:])
    times = np.concatenate([res.t, inside, [res.t[0], res.t[-1]]])
    for channel in (m.D_DNEG, m.D_DPOS, m.D_EPS, m.D_FN):
        series = dense.channel(times, channel)
        one = np.array([dense.channel_at(float(x), channel) for x in times])
        assert np.array_equal(series, one, equal_nan=True)
    assert dense.channel(times[:980].reshape(2, -1), m.D_EPS).shape == (2, 490)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(-10.0, 10.0), min_size=4, max_size=4))
def test_hermite_minima_are_the_cubics_smallest_values(v):
    # the rebound screen's closed-form minimum against a dense sample of the same cubic
    from genevakit.dynamics.metrics_pass import hermite_minimum

    d0, d1, s0, s1 = v
    x = np.linspace(0.0, 1.0, 20001)
    c2 = 3.0 * (d1 - d0) - 2.0 * s0 - s1
    c3 = 2.0 * (d0 - d1) + s0 + s1
    sampled = float((d0 + x * (s0 + x * (c2 + x * c3))).min())
    got = hermite_minimum(d0, d1, s0, s1)
    scale = 1.0 + max(abs(a) for a in v)
    assert sampled - 1e-6 * scale <= got <= sampled + 1e-12 * scale

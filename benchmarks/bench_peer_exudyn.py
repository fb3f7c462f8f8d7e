"""Benchmark: genevakit against an Exudyn model of the same index motion, at equal accuracy
(the ``peer`` extra: ``pip install 'genevakit[peer]'``).

The case: the classic straight slot of ``examples/paper_standard.toml`` with J = 1 kg m^2 and
``mouth_corner = false``, the paper's contact (Adams IMPACT, K = 1e5 N/mm^2.2, n = 2.2,
C_max = 10 N s/mm, d_max = 0.1 mm) and friction (Adams stiction law, mu_s / mu_d = 0.3 / 0.1,
v_s = 0.1 m/s, v_d = 1 m/s), the :class:`~genevakit.dynamics.DynamicsParameters` defaults.

The Exudyn model (``exudyn`` 1.13): one ``NodeGenericODE2`` coordinate, the wheel angle, with
an ``ObjectGenericODE2`` of mass matrix [[J]] whose ``forceUserFunction`` (plain Python and
``math``, written here from the equations of :mod:`genevakit.dynamics.model`) returns the
torque of the pin on the wheel; the crank is prescribed (its angle is -alpha0 + omega1 t in
that function). Exudyn integrates it with its C++ DOPRI5 (adaptive, explicit; absolute and
relative tolerance both ``tol``, the largest step genevakit's 0.5 deg of crank), every step
recorded by a node sensor. The same torque as an Exudyn *symbolic* user function (an
expression tree Exudyn evaluates in C++, no Python call per evaluation) is timed beside it at
two tolerances. Exudyn's Table 2 metrics come from genevakit's definitions applied to
Exudyn's steps (:func:`genevakit.dynamics.metrics.compute_metrics` on a result built from the
states Exudyn computed; without a continuous extension the extremes are refined by the
parabola through the samples, as for the solve_ivp reference).

Printed: (a) the two torque functions over random states near the motion; (b) eps_a and eps_c
of both converged runs; the work-precision of both against one reference (genevakit at 1e-11),
timed round by round (every contender once per round, best and median of the rounds); and
the time ratios at <= 1 % and <= 0.1 % error on both eps_a and eps_c (the cheapest run of each
contender within the error; Exudyn's of either user function). What is timed:
genevakit: a new ``Geneva(**keys, dynamics={...})`` -> ``.simulate("classic")`` ->
``.metrics`` (eps_a, eps_c read); Exudyn: a new ``SystemContainer`` with the node, the object
and two sensors, ``Assemble``, ``SolveDynamic`` and the recorded steps as arrays (its metrics
are not timed: that favours Exudyn).

Run: ``.venv/bin/python benchmarks/bench_peer_exudyn.py`` (``--rounds N``, default 31).
Without exudyn it prints which extra to install and returns :data:`SKIPPED`.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import time
import tomllib
from collections.abc import Callable
from functools import partial
from typing import Any, cast

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, os.pardir, "examples", "paper_standard.toml")
#: the case's [dynamics] table
DYNAMICS = {"wheel_inertia_kg_m2": 1.0, "mouth_corner": False}
#: main()'s return when the peer extra is missing: benchmarks/run.py reports the module as
#: skipped (not measured), automake's "skipped" exit status
SKIPPED = 77
#: half decades for both, so that neither's cheapest run within an error is missed by far
GENEVAKIT_TOLERANCES = (1e-2, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 1e-6, 1e-7, 1e-8)
EXUDYN_TOLERANCES = (1e-4, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 3e-8, 1e-8, 1e-9)
#: the same model with the torque as a symbolic (C++) user function, at these tolerances
SYMBOLIC_TOLERANCES = (1e-6, 3e-7)
#: the reference run's tolerance (genevakit), checked against Exudyn at its tightest
REFERENCE_TOLERANCE = 1e-11
EXUDYN_TIGHTEST = 1e-12


def design_keys() -> dict[str, Any]:
    """The top-level keys of ``examples/paper_standard.toml`` (mm, deg, rpm)."""
    with open(EXAMPLE, "rb") as fh:
        return tomllib.load(fh)


def case(tolerance: float = 1e-6) -> Any:
    """The benchmark's :class:`genevakit.Geneva` at a solver tolerance."""
    from genevakit import Geneva

    return Geneva(**design_keys(), dynamics={**DYNAMICS, "tolerance": tolerance})


def genevakit_metrics(tolerance: float) -> tuple[float, float]:
    """What a user does: a new Geneva, one classic index motion, its Table 2 metrics; (eps_a,
    eps_c) [deg/s^2]."""
    m = case(tolerance).simulate("classic", warn=False).metrics
    return m.eps_a_deg_s2, m.eps_c_deg_s2


class PinTorque:
    """The torque of the pin on the wheel [N m] and the resisting torques, for Exudyn's user
    function: plain Python, written from the equations of :mod:`genevakit.dynamics.model` for
    the straight slot without the mouth corner (a pin beyond the mouth touches nothing).

    Parameters
    ----------
    g : genevakit.Geneva
        The case (its design and dynamics parameters).
    """

    def __init__(self, g: Any) -> None:
        d, prm = g.design, g.dynamics_parameters
        if prm.contact_model != "impact":
            raise ValueError(f"the Exudyn model has the IMPACT contact only, got "
                             f"{prm.contact_model!r}")
        self.a, self.b, self.r, self.e = d.a, d.b, d.r, d.e
        self.alpha0, self.w1 = d.alpha0, d.omega1
        self.rho_mouth = d.pin_distance(d.alpha0)  # the pin centre's distance at the mouth
        self.k, self.n = prm.stiffness_N_per_m_n, prm.force_exponent
        self.cmax, self.dmax = prm.max_damping_N_s_per_m, prm.damping_depth_m
        self.friction = prm.friction and not prm.roller_pin
        self.mus, self.mud = prm.mu_static, prm.mu_dynamic
        self.vs, self.vd = prm.stiction_velocity_m_s, prm.friction_velocity_m_s
        self.tres, self.cvisc = prm.total_resisting_torque_N_m, prm.viscous_torque_N_m_s
        self.wres = prm.resisting_speed_rad_s

    @staticmethod
    def step(x: float, x0: float, h0: float, x1: float, h1: float) -> float:
        """Adams STEP, the cubic blend from h0 (x <= x0) to h1 (x >= x1)."""
        if x <= x0:
            return h0
        if x >= x1:
            return h1
        s = (x - x0) / (x1 - x0)
        return h0 + (h1 - h0) * s * s * (3.0 - 2.0 * s)

    def mu(self, v: float) -> float:
        """The Adams friction coefficient at slip v [m/s], signed against the slip."""
        if abs(v) <= self.vs:
            return self.step(v, -self.vs, self.mus, self.vs, -self.mus)
        sign = 1.0 if v > 0.0 else -1.0
        if abs(v) < self.vd:
            return -sign * self.step(abs(v), self.vs, self.mus, self.vd, self.mud)
        return -sign * self.mud

    def __call__(self, t: float, beta: float, omega: float) -> float:
        """The torque on the wheel [N m] at time t [s] since pin entry, wheel angle beta [rad]
        and speed omega [rad/s]."""
        al = -self.alpha0 + self.w1 * t  # the prescribed crank
        sa, ca = math.sin(al), math.cos(al)
        pfx, pfy = self.a - self.b * ca, self.b * sa  # pin centre, fixed frame
        vfx, vfy = self.w1 * self.b * sa, self.w1 * self.b * ca
        cb, sb = math.cos(beta), math.sin(beta)
        px, py = pfx * cb + pfy * sb, -pfx * sb + pfy * cb  # wheel frame
        vpx, vpy = vfx * cb + vfy * sb, -vfx * sb + vfy * cb
        vx, vy = vpx + omega * py, vpy - omega * px  # relative to the wheel
        torque = 0.0
        if px <= self.rho_mouth * (1.0 + 1e-12):  # inside the slot
            # the flank y = +(r + e/2) (normal +y) or y = -(r + e/2) (normal -y), whichever
            # the pin penetrates more (the -y one on a tie)
            side = 1.0 if py > -py else -1.0
            delta = side * py - 0.5 * self.e
            if delta > 0.0:
                rate = side * vy  # V . n
                f = self.k * delta**self.n + self.step(delta, 0.0, 0.0, self.dmax,
                                                       self.cmax) * rate
                fn = f if f > 0.0 else 0.0  # Adams IMPACT
                lever = self.r - delta
                # n = (0, side), t = z x n = (-side, 0); the crank (and the pin) turn at -w1
                slip = -side * vx + (-self.w1 - omega) * lever
                ft = self.mu(slip) * fn if self.friction else 0.0
                fwx, fwy = ft * side, fn * side  # F_w = F_n n - F_t t
                qx, qy = px, py + lever * side  # the contact point
                torque = qx * fwy - qy * fwx
        return torque - self.tres * self.step(omega, -self.wres, -1.0, self.wres, 1.0) \
            - self.cvisc * omega


class ExudynRun:
    """One run of the Exudyn model: the steps' times [s], wheel angles [rad] and speeds
    [rad/s].

    Parameters
    ----------
    t, beta, omega : numpy.ndarray
        At every step Exudyn took (and the start).
    """

    def __init__(self, t: np.ndarray, beta: np.ndarray, omega: np.ndarray) -> None:
        self.t, self.beta, self.omega = t, beta, omega


class ExudynSetup:
    """What the Exudyn model takes from the case: the torque function, the release state, the
    run's end and the largest step (as genevakit's solver has them), computed once.

    Parameters
    ----------
    g : genevakit.Geneva
        The case.
    """

    def __init__(self, g: Any) -> None:
        from genevakit.dynamics.problem import Problem

        d, prm = g.design, g.dynamics_parameters
        prob = Problem(d, g.program("classic"), prm, prm.resolve_inertia(d, None))
        self.torque = PinTorque(g)
        self.inertia = prob.total_inertia  # [kg m^2]
        self.beta0, self.omega0 = prob.beta_release, prob.omega_release  # [rad], [rad/s]
        self.t_end, self.h_max, self.h_min = prob.t_end, prob.h_max, prob.h_min  # [s]


def symbolic_force(mbs: Any, tq: PinTorque) -> Any:
    """The pin torque as an Exudyn *symbolic* user function (an expression tree evaluated in
    C++, no Python call per evaluation) for ``ObjectGenericODE2``'s ``forceUserFunction``:
    :class:`PinTorque`'s equations with ``IfThenElse`` for its branches (evaluated lazily, as
    ``if``)."""
    import exudyn as exu

    es = exu.symbolic  # type: ignore[attr-defined]  # (not in its stubs)

    def real(x: Any) -> Any:
        return x if isinstance(x, es.Real) else es.Real(float(x))

    def if_else(c: Any, a: Any, b: Any) -> Any:
        return es.IfThenElse(real(c), real(a), real(b))

    def step(x: Any, x0: float, h0: float, x1: float, h1: float) -> Any:
        s = (x - x0) / (x1 - x0)
        return if_else(x <= x0, h0, if_else(x >= x1, h1,
                                              h0 + (h1 - h0) * s * s * (3.0 - 2.0 * s)))

    def mu(v: Any) -> Any:
        av = es.abs(v)
        slid = if_else(av < tq.vd, step(av, tq.vs, tq.mus, tq.vd, tq.mud), tq.mud)
        return if_else(av <= tq.vs, step(v, -tq.vs, tq.mus, tq.vs, -tq.mus),
                       if_else(v > 0.0, -slid, slid))

    t, q, q_t = es.Real("t", 0.0), es.Vector("q", [0.0]), es.Vector("q_t", [0.0])
    recording = es.GetRecording()
    es.SetRecording(True)
    al = -tq.alpha0 + tq.w1 * t
    sa, ca = es.sin(al), es.cos(al)
    pfx, pfy = tq.a - tq.b * ca, tq.b * sa
    vfx, vfy = tq.w1 * tq.b * sa, tq.w1 * tq.b * ca
    beta, omega = q[0], q_t[0]
    cb, sb = es.cos(beta), es.sin(beta)
    px, py = pfx * cb + pfy * sb, -pfx * sb + pfy * cb
    vpx, vpy = vfx * cb + vfy * sb, -vfx * sb + vfy * cb
    vx, vy = vpx + omega * py, vpy - omega * px
    side = if_else(py > -py, 1.0, -1.0)
    delta = side * py - 0.5 * tq.e
    fn = es.max(tq.k * es.pow(delta, tq.n)
                + step(delta, 0.0, 0.0, tq.dmax, tq.cmax) * (side * vy), real(0.0))
    lever = tq.r - delta
    ft = mu(-side * vx + (-tq.w1 - omega) * lever) * fn if tq.friction else 0.0
    torque = px * (fn * side) - (py + lever * side) * (ft * side)
    total = if_else(px <= tq.rho_mouth * (1.0 + 1e-12), if_else(delta > 0.0, torque, 0.0),
                    0.0) - tq.tres * step(omega, -tq.wres, -1.0, tq.wres, 1.0) \
        - tq.cvisc * omega
    es.SetRecording(recording)
    record = {"functionName": "forceUserFunction",
              "argList": [mbs, t, es.Real("itemNumber", 0), q, q_t],
              "argTypeList": ["MainSystem", "Real", "Index", "StdVector", "StdVector"],
              "returnValue": es.Vector([total]), "returnType": "StdVector"}
    fn_ = es.UserFunction()
    fn_.SetUserFunctionFromDict(mbs, record, "forceUserFunction", None, "ObjectGenericODE2")
    return fn_


def build_exudyn(setup: ExudynSetup, tolerance: float,
                 torque: Callable[[float, float, float], float] | None = None,
                 symbolic: bool = False) -> tuple[Any, Any, Any, list[Any], Any]:
    """The Exudyn model of the case, assembled, and its settings for DOPRI5 at ``tolerance``
    (absolute and relative) from pin entry to the mouth: (the system container, its system,
    the simulation settings, the two sensors, the user function). ``torque`` replaces
    ``setup.torque`` (e.g. to count its calls); ``symbolic``: the torque as a symbolic user
    function (:func:`symbolic_force`) instead of a Python one."""
    import exudyn as exu
    from exudyn.itemInterface import NodeGenericODE2, ObjectGenericODE2, SensorNode

    tq = setup.torque if torque is None else torque
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    node = mbs.AddNode(NodeGenericODE2(numberOfODE2Coordinates=1, referenceCoordinates=[0.0],
                                       initialCoordinates=[setup.beta0],
                                       initialCoordinates_t=[setup.omega0]))

    def python_force(mbs: Any, t: float, item: int, q: Any, q_t: Any) -> list[float]:
        return [tq(t, q[0], q_t[0])]  # M q'' = f

    force = symbolic_force(mbs, setup.torque) if symbolic else python_force
    mbs.AddObject(ObjectGenericODE2(nodeNumbers=[node], massMatrix=[[setup.inertia]],
                                    forceUserFunction=cast(Any, force)))
    kinds = (exu.OutputVariableType.Coordinates, exu.OutputVariableType.Coordinates_t)
    sensors = [mbs.AddSensor(SensorNode(nodeNumber=node, storeInternal=True, writeToFile=False,
                                        outputVariableType=k)) for k in kinds]
    mbs.Assemble()
    ss = exu.SimulationSettings()
    ti = ss.timeIntegration
    ti.solverType = exu.DynamicSolverType.DOPRI5
    ti.startTime, ti.endTime = 0.0, setup.t_end
    ti.numberOfSteps = math.ceil(setup.t_end / setup.h_max)  # the largest step
    ti.automaticStepSize = True
    ti.absoluteTolerance = ti.relativeTolerance = tolerance
    ti.minimumStepSize = setup.h_min
    ti.verboseMode = 0
    ss.solution.file.write = False
    ss.solution.sensors.writePeriod = 0.0  # every step
    ss.show.computationTime = False
    return sc, mbs, ss, sensors, force


def run_exudyn(setup: ExudynSetup, tolerance: float,
               torque: Callable[[float, float, float], float] | None = None,
               symbolic: bool = False) -> ExudynRun:
    """Build the Exudyn model (:func:`build_exudyn`), integrate it and read its steps."""
    _sc, mbs, ss, sensors, _force = build_exudyn(setup, tolerance, torque, symbolic)
    if not mbs.SolveDynamic(ss):
        raise RuntimeError(f"Exudyn's DOPRI5 failed at tolerance {tolerance:g}")
    q, v = (np.asarray(mbs.GetSensorStoredData(s)) for s in sensors)
    return ExudynRun(q[:, 0].copy(), q[:, 1].copy(), v[:, 1].copy())


def exudyn_cost(setup: ExudynSetup, tolerance: float, rounds: int) -> dict[str, float]:
    """Where an Exudyn run's time goes: building and assembling the model [s] (best of
    ``rounds``), the calls of the user function in one run, and the Python torque function
    alone per call [s] (best of ``rounds`` passes over the run's steps)."""
    calls = 0

    def counted(t: float, beta: float, omega: float) -> float:
        nonlocal calls
        calls += 1
        return setup.torque(t, beta, omega)

    run = run_exudyn(setup, tolerance, counted)
    build = min(timed_rounds({"build": partial(build_exudyn, setup, tolerance)},
                             rounds)["build"])
    states = list(zip(run.t.tolist(), run.beta.tolist(), run.omega.tolist(), strict=True))
    tq = setup.torque

    def all_states() -> None:
        for s in states:
            tq(*s)

    per_call = min(timed_rounds({"torque": all_states}, rounds)["torque"]) / len(states)
    return {"build_s": build, "calls": float(calls), "torque_per_call_s": per_call}


def genevakit_rhs(g: Any) -> tuple[Any, Callable[[float, float, float], np.ndarray]]:
    """genevakit's set-up of the case and its compiled right-hand side as a function of
    (t [s], beta [rad], omega [rad/s]) returning the diagnostics (``model.D_*``)."""
    from genevakit.dynamics import model as m
    from genevakit.dynamics.problem import Problem

    d, prm = g.design, g.dynamics_parameters
    prob = Problem(d, g.program("classic"), prm, prm.resolve_inertia(d, None))
    y = np.zeros(m.N_STATE)
    dy = np.zeros(m.N_STATE)

    def diagnostics(t: float, beta: float, omega: float) -> np.ndarray:
        diag = np.zeros(m.N_DIAG)
        y[m.Y_BETA], y[m.Y_OMEGA] = beta, omega
        m.rhs(t, y, 0.0, prob.p, prob.table, dy, diag)
        return diag

    return prob, diagnostics


def random_states(g: Any, count: int, seed: int = 1) -> np.ndarray:
    """(count, 3) random states (t [s], beta [rad], omega [rad/s]): the crank anywhere in the
    index, the wheel within the clearance plus 60 um of penetration of either flank of the
    program's angle, its speed within +-0.3 m/s of penetration rate of the program's."""
    d = g.design
    rng = np.random.default_rng(seed)
    t = rng.uniform(0.0, d.engagement_time_s, count)
    nominal = g.program("classic").at_time(t)
    rho = np.array([d.pin_distance(-d.alpha0 + d.omega1 * x) for x in t])
    lateral = rng.uniform(-1.0, 1.0, count) * (0.5 * d.e + 60e-6)
    rate = rng.uniform(-1.0, 1.0, count) * 0.3
    return np.column_stack([t, nominal.beta + lateral / rho, nominal.omega2 + rate / rho])


def torque_agreement(g: Any, count: int = 20_000) -> dict[str, float]:
    """The Exudyn user function's torque against genevakit's right-hand side (J eps2) at
    ``count`` random states: the largest relative difference where in contact, the largest
    difference relative to the largest torque, the states in contact."""
    from genevakit.dynamics import model as m

    prob, diagnostics = genevakit_rhs(g)
    tq = PinTorque(g)
    states = random_states(g, count)
    ours = np.array([prob.total_inertia * diagnostics(*s)[m.D_EPS] for s in states])
    theirs = np.array([tq(*s) for s in states])
    contact = ours != 0.0
    rel = np.abs(theirs - ours)[contact] / np.abs(ours[contact])
    return {"states": float(count), "in_contact": float(contact.sum()),
            "max_rel_in_contact": float(rel.max()) if rel.size else math.nan,
            "max_abs_over_peak": float(np.abs(theirs - ours).max() / np.abs(ours).max()),
            "zero_agree": float(np.all(theirs[~contact] == 0.0)),
            "peak_torque_N_m": float(np.abs(ours).max())}


def symbolic_agreement(g: Any, count: int = 2_000) -> float:
    """The symbolic user function (:func:`symbolic_force`, evaluated by Exudyn) against the
    Python one at ``count`` random states: the largest difference relative to the largest
    torque. [-]"""
    setup = ExudynSetup(g)
    _sc, mbs, _ss, _sensors, force = build_exudyn(setup, 1e-6, symbolic=True)
    states = random_states(g, count, seed=2)
    ours = np.array([setup.torque(*s) for s in states])
    theirs = np.array([force.Evaluate(mbs, s[0], 0, [s[1]], [s[2]])[0] for s in states])
    return float(np.abs(theirs - ours).max() / np.abs(ours).max())


def exudyn_metrics(g: Any, run: ExudynRun) -> Any:
    """genevakit's Table 2 metrics (:class:`~genevakit.dynamics.metrics.DynamicsMetrics`) of
    Exudyn's trajectory: the diagnostics of genevakit's right-hand side at Exudyn's steps,
    no continuous extension."""
    from genevakit.dynamics import model as m
    from genevakit.dynamics.result import DynamicsResult
    from genevakit.dynamics.solver import JERK_STEP, eom_jerk

    prob, diagnostics = genevakit_rhs(g)
    keep = np.concatenate([[True], np.diff(run.t) > 0.0])
    t = run.t[keep]
    y = np.zeros((t.size, m.N_STATE))
    y[:, m.Y_BETA], y[:, m.Y_OMEGA] = run.beta[keep], run.omega[keep]
    diag = np.array([diagnostics(*s) for s in zip(t, y[:, 0], y[:, 1], strict=True)])
    jerk = eom_jerk(t, y, diag, prob.p, prob.table, JERK_STEP * prob.t_end)
    res = DynamicsResult.from_arrays(prob, t, y, diag, {"accepted_steps": t.size - 1}, [],
                                     jerk)
    return res.metrics


def timed_rounds(fns: dict[str, Callable[[], object]], rounds: int) -> dict[str, list[float]]:
    """Wall times [s] of every function in each of ``rounds`` rounds (every function once per
    round, in turn, after a warm-up round)."""
    for fn in fns.values():
        fn()
    times: dict[str, list[float]] = {k: [] for k in fns}
    for _ in range(rounds):
        for k, fn in fns.items():
            t0 = time.perf_counter()
            fn()
            times[k].append(time.perf_counter() - t0)
    return times


def errors(values: tuple[float, float], ref: tuple[float, float]) -> tuple[float, float]:
    """Relative errors of (eps_a, eps_c) against the reference. [-]"""
    return abs(values[0] / ref[0] - 1.0), abs(values[1] / ref[1] - 1.0)


def main(argv: list[str] | None = None) -> int:
    """Print the comparison; :data:`SKIPPED` without exudyn."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=31, help="timing rounds (default 31)")
    args = parser.parse_args([] if argv is None else argv)
    from genevakit.extras import EXTRAS, missing

    if missing(EXTRAS["peer"]):
        print("skipped: this benchmark needs exudyn, which the 'peer' extra installs: "
              "pip install 'genevakit[peer]'")
        return SKIPPED
    from importlib.metadata import version

    load = " / ".join(f"{x:.2f}" for x in os.getloadavg())
    g = case()
    print(f"case: {os.path.relpath(EXAMPLE)}, classic slot, J = 1 kg m^2, mouth_corner = "
          f"false, contact {g.dynamics_parameters.contact_model}, friction on; "
          f"exudyn {version('exudyn')}")
    agree = torque_agreement(g)
    print(f"(a) torque, Exudyn's user function vs genevakit's right-hand side, "
          f"{agree['states']:.0f} random states ({agree['in_contact']:.0f} in contact, peak "
          f"{agree['peak_torque_N_m']:.3g} N m): largest relative difference in contact "
          f"{agree['max_rel_in_contact']:.1e}, largest difference / peak "
          f"{agree['max_abs_over_peak']:.1e}, zero together elsewhere: "
          f"{'yes' if agree['zero_agree'] else 'NO'}; the symbolic user function vs the "
          f"Python one, 2000 other states: largest difference / peak "
          f"{symbolic_agreement(g):.1e}")
    ref = genevakit_metrics(REFERENCE_TOLERANCE)
    setup = ExudynSetup(g)
    tight_run = run_exudyn(setup, EXUDYN_TIGHTEST)
    tm = exudyn_metrics(g, tight_run)
    tight = (tm.eps_a_deg_s2, tm.eps_c_deg_s2)
    ea, ec = errors(tight, ref)
    print(f"(b) converged runs: genevakit at {REFERENCE_TOLERANCE:g}: eps_a = {ref[0]:.6f}, "
          f"eps_c = {ref[1]:.6f} deg/s^2; Exudyn at {EXUDYN_TIGHTEST:g} "
          f"({tight_run.t.size - 1} steps): eps_a = {tight[0]:.6f}, eps_c = {tight[1]:.6f}; "
          f"relative differences {ea:.1e} / {ec:.1e}")
    rows: dict[str, tuple[str, float, tuple[float, float], int]] = {}
    fns: dict[str, Callable[[], object]] = {}
    for tol in GENEVAKIT_TOLERANCES:
        key = f"genevakit {tol:.0e}"
        steps = case(tol).simulate("classic", warn=False).stats["accepted_steps"]
        rows[key] = ("genevakit", tol, errors(genevakit_metrics(tol), ref), steps)
        fns[key] = partial(genevakit_metrics, tol)
    for tol in EXUDYN_TOLERANCES:
        key = f"Exudyn {tol:.0e}"
        run = run_exudyn(setup, tol)
        em = exudyn_metrics(g, run)
        rows[key] = ("Exudyn", tol, errors((em.eps_a_deg_s2, em.eps_c_deg_s2), ref),
                     run.t.size - 1)
        fns[key] = partial(run_exudyn, setup, tol)
    for tol in SYMBOLIC_TOLERANCES:
        key = f"Exudyn symbolic {tol:.0e}"
        run = run_exudyn(setup, tol, symbolic=True)
        em = exudyn_metrics(g, run)
        rows[key] = ("Exudyn, symbolic", tol,
                     errors((em.eps_a_deg_s2, em.eps_c_deg_s2), ref), run.t.size - 1)
        fns[key] = partial(run_exudyn, setup, tol, symbolic=True)
    times = timed_rounds(fns, args.rounds)
    print(f"\nwork-precision against genevakit at {REFERENCE_TOLERANCE:g}; {args.rounds} "
          f"rounds, every row once per round in turn (best / median of the rounds):\n")
    print("| contender | tolerance | steps | error eps_a | error eps_c | best [ms] | "
          "median [ms] |")
    print("|---|---|---|---|---|---|---|")
    for key, (who, tol, (e_a, e_c), steps) in rows.items():
        print(f"| {who} | {tol:.0e} | {steps} | {e_a * 100:.2g} % | {e_c * 100:.2g} % | "
              f"{min(times[key]) * 1e3:.2f} | {statistics.median(times[key]) * 1e3:.2f} |")
    print()
    for limit in (0.01, 0.001):
        best: dict[str, tuple[float, float, str]] = {}
        for who in ("genevakit", "Exudyn"):  # Exudyn: either user function
            ok = [(min(times[k]), statistics.median(times[k]),
                   f"{tol:.0e}{w.removeprefix(who)}")
                  for k, (w, tol, e, _) in rows.items()
                  if w.startswith(who) and max(e) <= limit]
            best[who] = min(ok) if ok else (math.inf, math.inf, "none")
        gk, ex = best["genevakit"], best["Exudyn"]
        print(f"at <= {limit * 100:g} % error on eps_a and eps_c (the cheapest such row): "
              f"genevakit at {gk[2]} {gk[0] * 1e3:.2f} ms, Exudyn at {ex[2]} "
              f"{ex[0] * 1e3:.2f} ms: "
              f"{ex[0] / gk[0]:.1f}x (best), {ex[1] / gk[1]:.1f}x (the same rows' medians)")
    tol = 1e-6
    cost = exudyn_cost(setup, tol, args.rounds)
    key = f"Exudyn {tol:.0e}"
    print(f"\nExudyn at {tol:g} ({min(times[key]) * 1e3:.2f} ms): building and assembling "
          f"the model {cost['build_s'] * 1e3:.2f} ms; {cost['calls']:.0f} calls of the Python "
          f"user function, the torque function alone {cost['torque_per_call_s'] * 1e6:.2f} us "
          f"a call ({cost['calls'] * cost['torque_per_call_s'] * 1e3:.2f} ms)")
    print(f"load average (1 / 5 / 15 min) at the start {load}, at the end "
          f"{' / '.join(f'{x:.2f}' for x in os.getloadavg())}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

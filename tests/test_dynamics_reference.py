"""The numba solver against the independent solve_ivp reference (pure-Python right-hand side).

Both integrate the same equations to tight tolerances (numba 1e-8, solve_ivp rtol 1e-10 with
the same absolute scales); their metrics must agree to 0.5 %: the remaining difference is
where each locates the contact onset (the numba solver within 1 % of the static penetration,
the reference by event location), which shifts the impact by microseconds.
"""

from __future__ import annotations

import numpy as np
import pytest

from genevakit.design import GenevaDesign
from genevakit.dynamics import DynamicsParameters, WheelInertia
from genevakit.dynamics.problem import Problem
from genevakit.dynamics.reference import ReferenceModel
from genevakit.program import make_program

from runs import simulate, simulate_reference

STANDARD = GenevaDesign(10, 300.0, 12.0, 0.1, 12.0, 30.0)
NAMES = ("eps_a_deg_s2", "eps_b_deg_s2", "eps_c_deg_s2", "eps_d_deg_s2",
         "peak_contact_force_N", "entry_impact_speed_m_s")


@pytest.mark.parametrize(("kind", "params"), [
    ("classic", DynamicsParameters(tolerance=1e-8)),
    ("combined", DynamicsParameters(tolerance=1e-8, contact_model="flores", restitution=0.5)),
])
def test_metrics_agree_with_reference(kind, params):
    fast = simulate(STANDARD, kind, params).metrics
    ref = simulate_reference(STANDARD, kind, params, rtol=1e-10).metrics
    for name in NAMES:
        a, b = getattr(fast, name), getattr(ref, name)
        assert a == pytest.approx(b, rel=5e-3), name
    assert fast.impact_count == ref.impact_count


def test_right_hand_sides_agree_pointwise():
    # the two implementations at the same states, in and out of contact, both flanks
    from genevakit.dynamics import model as m

    for kind in ("classic", "combined"):
        program = make_program(STANDARD, kind)
        prob = Problem(STANDARD, program, DynamicsParameters(), WheelInertia(0.78, "test"))
        ref = ReferenceModel(prob)
        rng = np.random.default_rng(1)
        for t in np.linspace(0.0, prob.t_end, 23):
            nominal = program.at_time(t)
            for offset in (-3e-4, -1e-4, 0.0, 1e-4, 3e-4):
                y = np.zeros(m.N_STATE)
                y[0] = float(nominal.beta) + offset
                y[1] = float(nominal.omega2) * (1 + 0.1 * rng.standard_normal())
                dy = np.zeros(m.N_STATE)
                diag = np.zeros(m.N_DIAG)
                m.rhs(t, y, 0.01, p=prob.p, table=prob.table, dy=dy, diag=diag)
                ref.v0 = 0.01
                dy_ref, diag_ref = ref.evaluate(t, y)
                # the kernel's foot point ends with a Taylor step below NEWTON_TOLERANCE: exact in
                # the penetration (stationary) and in the normal's direction
                assert dy == pytest.approx(dy_ref, rel=1e-8, abs=1e-9)
                assert diag[m.D_DELTA] == pytest.approx(diag_ref[m.D_DELTA], abs=1e-13)

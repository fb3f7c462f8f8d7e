r"""The nominal motion of a run: the motion program driven rigidly, without clearance (numba).

The dynamics scales its tolerances by this motion and checks its parameters against it
(:mod:`.problem`, :func:`.parameters.check_parameters`). At each crank angle of a grid over
the engagement the wheel follows its program, :math:`\omega_2 = \beta'\omega_1`,
:math:`\varepsilon_2 = \beta''\omega_1^2`, and the contact carries the load

.. math:: F = \frac{|(J + J_L)\,\varepsilon_2 + c_v\,\omega_2 + T_0\,\mathrm{sign}\,\omega_2|}
                   {|t \cdot C|}

with the pin centre C on its path and the path's unit tangent t: the lever
:math:`|t \cdot C| = \rho\cos(\text{pressure angle})` (the normal n is t turned by -90 deg,
the circumferential :math:`\rho e_\varphi` is C turned by +90 deg). Where the path's first
derivative vanishes (the slot bottom) t is the limit :math:`\mp C''/|C''|`, as
:attr:`genevakit.contour.PathGeometry.tangent`; where the lever is zero or undefined the point
does not count. One compiled pass (:func:`nominal_scan`) gives the largest load and where,
the peak wheel speed, the entry angle and the path's lateral offsets (for the entry-path side
test, :func:`genevakit.contour.entry_path_side_at`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .._kernels import A1, A2, B, F, I, njit  # the AOT module or numba's JIT: see _kernels
from ..classic import _derivative as classic_derivative
from ..design import GenevaDesign
from ..errors import ParameterError
from ..pin_path import curved_point3, law_derivative, path_point3_sc

#: Crank-angle samples of the nominal motion over the engagement (0.4 deg apart at the paper's
#: alpha0 = 72 deg).
NOMINAL_SAMPLES = 361


@njit(cache=True, export=(F, I))
def crank_grid(alpha0: float, n: int) -> np.ndarray:
    """``n`` crank angles evenly spread from -alpha0 to alpha0, ends included: np.linspace's
    values to the bit (i * step - alpha0, step = 2 alpha0 / (n - 1), the last one alpha0)
    without np.linspace's Python overhead (about 10 us, half the compiled scan's own time at
    NOMINAL_SAMPLES). [rad]"""
    out = np.empty(n)
    if n == 1:
        out[0] = -alpha0
        return out
    step = (alpha0 - (-alpha0)) / (n - 1)
    for i in range(n):
        out[i] = i * step + -alpha0
    out[n - 1] = alpha0
    return out


@njit(cache=True, export=(A1, F, F, F, F, F, B, A2, F, F, F, F, A1))
def nominal_scan(alpha: np.ndarray, lam: float, alpha0: float, alpha_p: float, a: float,
                 b: float, curved: bool, table: np.ndarray, omega1: float, inertia: float,
                 viscous: float, resisting: float,
                 path_y: np.ndarray) -> tuple[float, float, float, float]:
    """(largest load F [N], its crank angle [rad], largest |omega2| [rad/s], beta at alpha[0]
    [rad]) over the crank angles ``alpha`` (within the engagement); the path's y at each into
    ``path_y`` [m].

    ``curved``: the program has curved sections, the law table holding the motion beyond
    alpha_p (as :func:`genevakit.pin_path.program_derivative` and the path of
    :func:`genevakit.pin_path.path_point3_sc`, whose sine, cosine and law derivatives are
    shared here). The first of equal largest loads counts (numpy's argmax).
    """
    n = alpha.shape[0]
    best = -1.0
    where = alpha[0]
    w_peak = 0.0
    beta_first = 0.0
    w1sq = omega1 ** 2
    for i in range(n):
        al = alpha[i]
        sa = math.sin(al)
        ca = math.cos(al)
        if curved and abs(al) > alpha_p:
            # the law table on the entry section, its point mirror on the exit section
            q0, q1, q2, q3, _ = law_derivative(table, al if al < 0.0 else -al)
            if al > 0.0:
                q0 = -q0
                q2 = -q2
            d0, d1, d2 = q0, q1, q2
            x, y, x1, y1, x2, y2, _, _ = curved_point3(sa, ca, a, b, q0, q1, q2, q3)
        else:
            d0, d1, d2, _, _ = classic_derivative(al, lam)
            x, y, x1, y1, x2, y2, _, _ = path_point3_sc(al, sa, ca, a, b, alpha_p, curved,
                                                        table)
        if i == 0:
            beta_first = d0
        w2 = d1 * omega1
        e2 = d2 * w1sq
        w_peak = max(w_peak, abs(w2))
        sign = 1.0 if w2 > 0.0 else (-1.0 if w2 < 0.0 else 0.0)
        torque = inertia * e2 + viscous * w2 + resisting * sign
        path_y[i] = y
        n1 = math.hypot(x1, y1)
        lever = 0.0  # no tangent (C' and C'' vanish together): the point does not count
        if n1 > 1e-12 * math.hypot(x, y):
            lever = abs(x1 / n1 * x + y1 / n1 * y)
        else:  # the slot bottom: the entry-side limit -C''/|C''|, +C''/|C''| beyond
            n2 = math.hypot(x2, y2)
            if n2 > 0.0:
                side = -1.0 if al <= 0.0 else 1.0
                lever = abs(side * x2 / n2 * x + side * y2 / n2 * y)
        force = abs(torque) / lever if lever > 0.0 else 0.0
        if not math.isfinite(force):
            force = 0.0
        if force > best:
            best = force
            where = al
    return max(best, 0.0), where, w_peak, beta_first


@dataclass(frozen=True, repr=False)
class NominalMotion:
    """The nominal load and scales of a run (:func:`nominal_motion`). [SI]

    Parameters
    ----------
    force_N : float
        The largest contact load of the rigid motion [N].
    alpha_rad : float
        The crank angle where it occurs [rad].
    peak_omega2_rad_s : float
        The largest wheel speed of the program [rad/s].
    beta_entry_rad : float
        The program's wheel angle at pin entry, alpha = -alpha0 [rad].
    alpha : numpy.ndarray
        The crank angles of the scan [rad].
    path_y_m : numpy.ndarray
        The pin centre's offset from the slot axis there [m].
    """

    force_N: float  #: largest contact load of the rigid motion [N]
    alpha_rad: float  #: crank angle where it occurs [rad]
    peak_omega2_rad_s: float  #: largest wheel speed of the program [rad/s]
    beta_entry_rad: float  #: the program's wheel angle at pin entry, alpha = -alpha0 [rad]
    alpha: NDArray[np.float64]  #: the crank angles of the scan [rad]
    path_y_m: NDArray[np.float64]  #: the pin centre's offset from the slot axis there [m]

    def __repr__(self) -> str:
        return (f"NominalMotion(force_N={self.force_N:.6g}, alpha_deg="
                f"{math.degrees(self.alpha_rad):.4g}, peak_omega2_rad_s="
                f"{self.peak_omega2_rad_s:.6g})")


def nominal_motion(design: GenevaDesign, program: Any, total_inertia_kg_m2: float,
                   viscous_torque_N_m_s: float = 0.0, resisting_torque_N_m: float = 0.0,
                   n: int = NOMINAL_SAMPLES) -> NominalMotion:
    """The program's motion driven rigidly at ``n`` crank angles over the engagement, with the
    wheel and load inertia J + J_L [kg m^2], viscous [N m s] and resisting [N m] torques.

    Parameters
    ----------
    design : ~genevakit.design.GenevaDesign
        The design (of the program's law).
    program : ~genevakit.program.MotionProgram
        The motion program driven.
    total_inertia_kg_m2 : float
        Inertia of wheel and load, J + J_L [kg m^2].
    viscous_torque_N_m_s : float, optional
        The viscous torque coefficient c_v [N m s] (default 0).
    resisting_torque_N_m : float, optional
        The constant resisting torque T0 [N m] (default 0).
    n : int, optional
        Crank angles over the engagement (default :data:`NOMINAL_SAMPLES`).

    Returns
    -------
    NominalMotion
        The largest contact load, where it occurs, and the scales of the motion.

    Raises
    ------
    ~genevakit.errors.ParameterError
        If the program's law table does not hold its motion where its path is curved.
    """
    d = design
    alpha = crank_grid(float(d.alpha0), int(n))
    path_y = np.empty(n)
    if bool(program.uses_table) != bool(program.curved):
        raise ParameterError("program", program, "a motion program whose law table holds the "
                             "motion exactly where its path is curved")
    force, where, w_peak, beta0 = nominal_scan(
        alpha, float(d.lam), float(d.alpha0), float(d.alpha_p), float(d.a), float(d.b),
        bool(program.curved), program.path_table, float(d.omega1),
        float(total_inertia_kg_m2), float(viscous_torque_N_m_s), float(resisting_torque_N_m),
        path_y)
    return NominalMotion(force, where, w_peak, beta0, alpha, path_y)

r"""Anti-backlash brake: the constant resisting torque that keeps the pin on one flank.

Without a brake the pin drives the +y (driving) flank while the wheel accelerates
(:math:`\alpha < 0`) and must change to the -y (braking) flank after :math:`\alpha = 0`, when
the wheel decelerates: it crosses the clearance e in free flight and strikes, the reversal
impact (``eps_c`` of the Table 2 metrics, :mod:`.metrics`). A constant torque :math:`T_b`
opposing the wheel's rotation
(:attr:`~genevakit.dynamics.parameters.DynamicsParameters.brake_torque_N_m`) keeps the
contact force on the driving flank as long as the torque the wheel needs to follow its program
never falls below zero:

.. math:: (J + J_L)\,\ddot\beta + T_0 + c_v\,\dot\beta + T_b \ge 0
          \quad\Rightarrow\quad
          T_{b,\min} = \max_{\ddot\beta < 0}\bigl[(J + J_L)\,|\beta''|\,\omega_1^2
          - T_0 - c_v\,\beta'\omega_1\bigr]

(the equation of motion of :mod:`genevakit.dynamics.model` with the contact torque >= 0;
:math:`\beta' =
d\beta/d\alpha`, :math:`\ddot\beta = \beta''\omega_1^2` at constant crank speed; the load's
own resisting torque :math:`T_0` and viscous torque :math:`c_v\omega_2` already brake the
wheel). That is the *kinematic* minimum, from the motion program alone. What the
kinematics leaves out decides the real answer: the vibration left from the entry impact (the
contact force oscillates about its mean), the pin's friction on the flank, the wheel's
departure from its program (on a combined slot the +y flank flares at the exit, so a braked
wheel rides it and lags). The torques that keep the pin off its braking flank in a simulated
run with clearance are not all those above one threshold: they form a union of intervals
(:mod:`.brake_safe_set`), which is scanned, its edges refined. The *recommended* torque is the
smallest one with the margin (default 10 %) on both sides inside one safe interval, so that
the uncertainty of J, of the load and of the brake itself cannot push it into a band that
strikes.

Cost, by virtual work: the crank supplies :math:`T_b\,\beta'` more torque
(:math:`T_b\,\omega_2 = M\,\omega_1`) and :math:`T_b` times the wheel's rotation
(:math:`2\beta_0` per index) more energy, all of it turned into heat by the brake.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from scipy.integrate import trapezoid
from scipy.optimize import minimize_scalar

from ..errors import ParameterError
from ..units import MM_PER_M
from . import model as m
from .brake_safe_set import NEAR_GAP_FRACTION, SCAN_STEP, BrakePoint, BrakeSafeSet, scan_safe_set
from .contact import step

if TYPE_CHECKING:
    from ..program import MotionProgram
    from .parameters import DynamicsParameters, WheelInertia
    from .result import DynamicsResult

#: Default margin on both sides of the recommended torque (fraction). [-]
DEFAULT_MARGIN = 0.1
#: Largest margin on both sides of the recommended torque: the scan continues up to
#: (1 + margin)^2 times the lowest safe torque, within brake_safe_set.MAX_SCAN_TOP. [-]
MAX_MARGIN = 1.0
#: Offset on either side of the end of the last contact at which the acceleration is taken,
#: as a fraction of the engagement time (well inside the steps there, ~1e-4 deg of crank). [-]
RELEASE_OFFSET = 1e-6
#: A note when the wheel's top speed is below this many times the resisting torque's STEP
#: band (resisting_speed_rad_s): the brake then fades over a good part of the motion. [-]
SLOW_BAND_FACTOR = 20.0
#: Crank angles of the program grid on which the kinematic extreme is sought before the
#: bounded refinement (the deceleration peak is smooth: one grid interval brackets it).
GRID_POINTS = 4001


# --- kinematics ---------------------------------------------------------------------------
@dataclass(frozen=True)
class KinematicBrake:
    """The kinematic minimum brake torque of a motion program.

    Parameters
    ----------
    torque_N_m : float
        T_b,min of the module docstring [N m].
    crank_angle_deg : float
        The crank angle where it is needed [deg].
    peak_deceleration_rad_s2 : float
        The deceleration there, abs(beta'') omega1^2 [rad/s^2].
    max_speed_ratio : float
        The largest beta' = omega2 / omega1 over the engagement [-].
    """

    torque_N_m: float  #: T_b,min of the module docstring [N m]
    crank_angle_deg: float  #: where it is needed [deg]
    peak_deceleration_rad_s2: float  #: |beta''| omega1^2 there [rad/s^2]
    max_speed_ratio: float  #: max beta' = max omega2 / omega1 over the engagement [-]


def _resisting(params: DynamicsParameters, omega2: np.ndarray) -> np.ndarray:
    """The load's own resisting torque at wheel speeds omega2 [rad/s] (as model.rhs: T0
    smoothed by STEP around standstill, plus viscous). [N m]"""
    w = params.resisting_speed_rad_s
    om = np.asarray(omega2, dtype=float)
    out = params.viscous_torque_N_m_s * om
    if params.resisting_torque_N_m > 0.0:
        out = out + params.resisting_torque_N_m * np.array(
            [step(float(x), -w, -1.0, w, 1.0) for x in om.ravel()]).reshape(om.shape)
    return out


def kinematic_brake(program: MotionProgram, params: DynamicsParameters,
                    total_inertia_kg_m2: float) -> KinematicBrake:
    """Kinematic minimum brake torque (module docstring) of ``program`` with total inertia
    ``total_inertia_kg_m2`` [kg m^2] and the load's resisting torques of ``params``.

    The maximum over the deceleration (beta'' < 0) is found on a grid of the engagement and
    refined by a bounded scalar search in the grid intervals around the best point.

    Parameters
    ----------
    program : ~genevakit.program.MotionProgram
        The slot's motion program.
    params : ~genevakit.dynamics.DynamicsParameters
        The load's resisting torques (``resisting_torque_N_m``, ``viscous_torque_N_m_s``).
    total_inertia_kg_m2 : float
        Inertia of wheel and load, J + J_L [kg m^2].

    Returns
    -------
    KinematicBrake
        The minimum torque (0 when the load's own torques suffice) and where it is needed.
    """
    d = program.design
    w1 = d.omega1

    def need(alpha: np.ndarray) -> np.ndarray:
        der = program.derivatives(alpha)
        # the load's torque unsmoothed: the brake shares its STEP around standstill (model.rhs),
        # so within that band (|omega2| < resisting_speed_rad_s) no constant torque holds the
        # pin, and the band is left out for both alike
        value = total_inertia_kg_m2 * -der[2] * w1**2 - params.resisting_torque_N_m \
            - params.viscous_torque_N_m_s * der[1] * w1
        return np.where(der[2] < 0.0, value, -np.inf)

    grid = np.linspace(-d.alpha0, d.alpha0, GRID_POINTS)
    values = need(grid)
    j = int(np.argmax(values))
    lo, hi = grid[max(j - 1, 0)], grid[min(j + 1, grid.size - 1)]
    best_alpha, best = float(grid[j]), float(values[j])
    if hi > lo and math.isfinite(best):
        opt = minimize_scalar(lambda a: -float(need(np.array([a]))[0]), bounds=(lo, hi),
                              method="bounded", options={"xatol": 1e-10})
        if -opt.fun > best:
            best_alpha, best = float(opt.x), float(-opt.fun)
    if not math.isfinite(best):  # the program never decelerates
        best = 0.0
    eps = float(-program.derivatives(np.array([best_alpha]))[2, 0]) * w1**2
    return KinematicBrake(torque_N_m=max(best, 0.0), crank_angle_deg=math.degrees(best_alpha),
                          peak_deceleration_rad_s2=eps,
                          max_speed_ratio=float(np.max(program.derivatives(grid)[1])))


def kinetostatic_crank_torque(program: MotionProgram, params: DynamicsParameters,
                              total_inertia_kg_m2: float, brake_torque_N_m: float,
                              alpha: np.ndarray) -> np.ndarray:
    r"""Crank torque of a rigid, clearance-free drive by virtual work,
    :math:`M = \bigl[(J + J_L)\beta''\omega_1^2 + T_0 + c_v\beta'\omega_1 + T_b\bigr]\beta'`,
    at crank angles ``alpha`` [rad]. [N m]

    Parameters
    ----------
    program : ~genevakit.program.MotionProgram
        The slot's motion program.
    params : ~genevakit.dynamics.DynamicsParameters
        The load's resisting torques (``resisting_torque_N_m``, ``viscous_torque_N_m_s``).
    total_inertia_kg_m2 : float
        Inertia of wheel and load, J + J_L [kg m^2].
    brake_torque_N_m : float
        The brake torque T_b on the wheel [N m].
    alpha : numpy.ndarray
        Crank angles [rad].

    Returns
    -------
    numpy.ndarray
        The crank torque M at ``alpha`` [N m].
    """
    der = program.derivatives(np.asarray(alpha, dtype=float))
    w1 = program.design.omega1
    res = _resisting(params, der[1] * w1)
    return (total_inertia_kg_m2 * der[2] * w1**2 + res + brake_torque_N_m) * der[1]


# --- one simulated run --------------------------------------------------------------------
def braking_flank_penetration_m(res: DynamicsResult,
                                min_speed_rad_s: float | None = None) -> float:
    """Largest penetration of the pin into the braking (-y) flank over the run [m]
    (< 0: the smallest gap; > 0: a contact), while the wheel turns at least at
    ``min_speed_rad_s`` [rad/s] (default the parameters' ``resisting_speed_rad_s``; 0: the
    whole run).

    Below that speed the model fades every constant resisting torque, the brake's too, to
    zero (STEP around standstill, :mod:`genevakit.dynamics.model`), where a real brake would hold:
    no torque
    keeps the pin on its flank there (a slow crank, or the wheel coming to rest at the exit),
    so those instants are left out here and such contacts counted apart
    (:attr:`BrakeRun.slow_braking_contacts`).

    At every solver step from the dense output, and between steps in every step that ends
    within reach of the flank: within half the clearance, or within twice the distance the
    gap's rate at its ends would cover in the step. There the maximum is searched on the
    equation of motion (grid and parabolas, :meth:`.dense.DenseOutput.step_extreme`).
    A sampled contact on that flank counts as well.

    Parameters
    ----------
    res : ~genevakit.dynamics.result.DynamicsResult
        A simulated index motion (with dense output).
    min_speed_rad_s : float or None, optional
        The slowest wheel speed taken into account [rad/s]; None (default): the run's
        ``resisting_speed_rad_s``; 0: the whole run.

    Returns
    -------
    float
        The largest penetration [m] (< 0: the smallest gap).

    Raises
    ------
    ~genevakit.errors.ParameterError
        If ``res`` has no dense output.
    """
    dense = res.dense
    if dense is None:
        raise ParameterError("result", "a run without dense output",
                             "a run of genevakit.dynamics.simulate (it has dense output)")
    floor = res.params.resisting_speed_rad_s if min_speed_rad_s is None else min_speed_rad_s
    t = res.t
    moving = np.abs(res.omega2) >= floor
    gap = dense.channel(t, m.D_DNEG)
    rate = np.abs(dense.channel(t, m.D_RNEG))
    best = float(gap[moving].max()) if moving.any() else m.FAR
    touching = (res.flank < 0) & moving
    if np.any(touching):
        best = max(best, float(res.penetration[touching].max()))
    h = np.diff(t)
    reach = np.maximum(0.5 * res.design.e, 2.0 * h * np.maximum(rate[:-1], rate[1:]))
    ends = np.maximum(gap[:-1], gap[1:])
    inside = ends > 0.5 * m.FAR  # at least one end inside the slot
    near = inside & (ends + reach > 0.0) & (moving[:-1] | moving[1:])
    for k in np.flatnonzero(near) + 1:
        _, v = dense.step_extreme(int(k), m.D_DNEG, 1.0)
        best = max(best, v)
    return best


@dataclass(frozen=True, repr=False)
class BrakeRun:
    """Figures of one simulated index motion with a given brake torque (deg, deg/s^2, SI).

    Parameters
    ----------
    brake_torque_N_m : float
        The brake torque of the run [N m].
    eps_a_deg_s2 : float
        Table 2's entry spike [deg/s^2].
    eps_b_deg_s2 : float
        Table 2's exit value [deg/s^2].
    eps_c_deg_s2 : float
        Table 2's reversal spike [deg/s^2] (nan: no flank switch).
    eps_d_deg_s2 : float
        Table 2's smooth peak [deg/s^2] (nan: the run never settles onto its program).
    exit_jump_deg_s2 : float
        eps2 at the mouth, or at the last contact before it [deg/s^2].
    entry_impact_speed_m_s : float
        The entry impact's normal speed [m/s].
    reversal_impact_speed_m_s : float
        The reversal impact's normal speed [m/s] (nan: no flank switch).
    impact_count : int
        Contact onsets over the run.
    braking_flank_contacts : int
        Contact onsets on the -y flank, the wheel turning.
    slow_braking_contacts : int
        Those while the wheel is slower than ``resisting_speed_rad_s``.
    braking_flank_penetration_mm : float
        The largest penetration into the braking flank over the run [mm] (< 0: the
        smallest gap).
    input_energy_J : float
        Work of the crank through the pin over the index [J].
    brake_work_J : float
        Work of the brake (its part of the resisting work) [J].
    wheel_rotation_deg : float
        beta at the end less beta at the start [deg].
    peak_crank_torque_N_m : float
        The largest drive power / omega1, impacts included [N m].
    crank_torque_at_max_speed_N_m : float
        Drive power / omega1 at alpha = 0 (max beta') [N m].
    last_contact_deg : float
        The crank angle where the pin lets go of the wheel [deg].
    exit_wheel_angle_error_deg : float
        beta - beta_program when the pin lets go [deg].
    exit_wheel_speed_rad_s : float
        The wheel speed when the pin lets go [rad/s] (program: 0).
    mouth_accel_deg_s2 : float
        eps2 when the pin passes the mouth, alpha = +alpha0 [deg/s^2].
    mouth_wheel_speed_rad_s : float
        The wheel speed then [rad/s].
    accel_before_release_deg_s2 : float
        eps2 just before the last contact ends [deg/s^2].
    accel_after_release_deg_s2 : float
        eps2 just after, the resisting torques alone [deg/s^2].
    rest_wheel_angle_error_deg : float
        Where the brake stops the wheel after the pin left, off its program [deg].
    max_tracking_error_deg : float
        The largest abs(beta - beta_program) [deg].
    """

    brake_torque_N_m: float
    eps_a_deg_s2: float  #: entry spike
    eps_b_deg_s2: float  #: exit
    eps_c_deg_s2: float  #: reversal spike (nan: no flank switch)
    eps_d_deg_s2: float  #: smooth peak (nan: the run never settles onto its program)
    exit_jump_deg_s2: float  #: eps2 at the mouth, or at the last contact before it (metrics)
    entry_impact_speed_m_s: float
    reversal_impact_speed_m_s: float  #: nan: no flank switch
    impact_count: int
    braking_flank_contacts: int  #: contact onsets on the -y flank, the wheel turning
    slow_braking_contacts: int  #: those while the wheel is slower than resisting_speed_rad_s
    braking_flank_penetration_mm: float  #: largest over the run (< 0: smallest gap)
    input_energy_J: float  #: work of the crank through the pin over the index
    brake_work_J: float  #: work of the brake (the part of the resisting work that is its)
    wheel_rotation_deg: float  #: beta at the end less beta at the start
    peak_crank_torque_N_m: float  #: max drive power / omega1 (impacts included)
    crank_torque_at_max_speed_N_m: float  #: drive power / omega1 at alpha = 0 (max beta')
    last_contact_deg: float  #: crank angle where the pin lets go of the wheel
    exit_wheel_angle_error_deg: float  #: beta - beta_program when the pin lets go
    exit_wheel_speed_rad_s: float  #: wheel speed when the pin lets go (program: 0)
    mouth_accel_deg_s2: float  #: eps2 when the pin passes the mouth (alpha = +alpha0)
    mouth_wheel_speed_rad_s: float  #: wheel speed then
    accel_before_release_deg_s2: float  #: eps2 just before the last contact ends
    accel_after_release_deg_s2: float  #: eps2 just after: the resisting torques alone
    rest_wheel_angle_error_deg: float  #: where the brake stops the wheel after the pin left
    max_tracking_error_deg: float  #: largest |beta - beta_program|

    def __repr__(self) -> str:
        return (f"BrakeRun(T = {self.brake_torque_N_m:.4g} N m: eps_c "
                f"{self.eps_c_deg_s2:.4g} deg/s^2, {self.braking_flank_contacts} braking-flank "
                f"contacts, {self.input_energy_J:.4g} J per index)")

    def to_dict(self) -> dict[str, Any]:
        """Every field as a JSON-ready dict (units in the names).

        Returns
        -------
        dict of str to Any
            Field name to value.
        """
        return asdict(self)


def brake_run(res: DynamicsResult, program: MotionProgram) -> BrakeRun:
    """The figures of one simulated run of ``program`` (:class:`BrakeRun`).

    Parameters
    ----------
    res : ~genevakit.dynamics.result.DynamicsResult
        A simulated index motion (with dense output).
    program : ~genevakit.program.MotionProgram
        The motion program simulated (for the wheel's program angle).

    Returns
    -------
    BrakeRun
        The run's figures.

    Raises
    ------
    ~genevakit.errors.ParameterError
        If ``res`` has no dense output.
    """
    dense = res.dense
    if dense is None:
        raise ParameterError("result", "a run without dense output",
                             "a run of genevakit.dynamics.simulate (it has dense output)")
    mt = res.metrics
    prm = res.params
    d = res.design
    rot = float(res.beta[-1] - res.beta[0])
    # the brake's share of the resisting work: (T0 + T_b) int STEP(omega2) omega2 dt is the
    # constant part, c_v int omega2^2 dt the viscous one (trapezoid over the steps; 0 if c_v = 0)
    viscous = prm.viscous_torque_N_m_s * float(trapezoid(res.omega2**2, res.t)) \
        if prm.viscous_torque_N_m_s > 0.0 else 0.0
    total = prm.total_resisting_torque_N_m
    brake = prm.brake_torque_N_m / total * (float(res.work_resisting[-1]) - viscous) \
        if total > 0.0 else 0.0
    power = dense.channel(res.t, m.D_PDRIVE)  # crank torque = drive power / omega1
    peak = dense.window_extreme(dense.accel_screen(), power, res.eps2,
                                float(res.t[0]), float(res.t[-1]), m.D_PDRIVE, False)
    t_mid = d.alpha0 / d.omega1  # alpha = 0
    # release: where the last contact ends (the pin lets go of the wheel), the state and the
    # acceleration on both sides of it (dense output; a contact that lasts to the end of the
    # run: the resisting torques alone after it, as model.rhs without contact)
    t_rel = math.radians(mt.last_contact_deg + math.degrees(d.alpha0)) / d.omega1
    if not math.isfinite(t_rel):
        t_rel = float(res.t[-1])
    t_rel = min(t_rel, float(res.t[-1]))
    beta_rel, w_rel = dense.state_at(t_rel)
    dt = RELEASE_OFFSET * float(res.t[-1])
    free = -float(_resisting(prm.replace(resisting_torque_N_m=total), np.array(w_rel))) \
        / res.inertia
    before = dense.channel_at(t_rel - dt, m.D_EPS)
    after = dense.channel_at(t_rel + dt, m.D_EPS) if t_rel + dt < res.t[-1] else free
    beta_prog = float(program.at_time(np.array([t_rel])).beta[0])
    # after the pin has let go, the constant resisting torque stops the wheel within
    # omega^2 J / (2 T) (the viscous part neglected: an upper bound on the travel)
    rest = beta_rel - beta_prog
    if total > 0.0:
        rest += math.copysign(w_rel**2 * res.inertia / (2.0 * total), w_rel)
    else:
        rest = math.nan  # it coasts: only the locking disc stops it
    t_mouth = 2.0 * d.alpha0 / d.omega1  # alpha = +alpha0: the pin at the mouth
    # braking-flank onsets, and whether the wheel was then within the STEP band at standstill
    slow = [abs(dense.state_at(i.time_s)[1]) < prm.resisting_speed_rad_s
            for i in mt.impacts if i.flank < 0]
    _, w_mouth = dense.state_at(min(t_mouth, float(res.t[-1])))
    return BrakeRun(
        brake_torque_N_m=prm.brake_torque_N_m,
        eps_a_deg_s2=mt.eps_a_deg_s2, eps_b_deg_s2=mt.eps_b_deg_s2,
        eps_c_deg_s2=mt.eps_c_deg_s2, eps_d_deg_s2=mt.eps_d_deg_s2,
        exit_jump_deg_s2=mt.exit_jump_deg_s2,
        entry_impact_speed_m_s=mt.entry_impact_speed_m_s,
        reversal_impact_speed_m_s=mt.reversal_impact_speed_m_s,
        impact_count=mt.impact_count,
        braking_flank_contacts=sum(1 for s in slow if not s),
        slow_braking_contacts=sum(1 for s in slow if s),
        braking_flank_penetration_mm=braking_flank_penetration_m(res) * MM_PER_M,
        input_energy_J=float(res.work_drive[-1]),
        brake_work_J=brake,
        wheel_rotation_deg=math.degrees(rot),
        peak_crank_torque_N_m=peak / d.omega1,
        crank_torque_at_max_speed_N_m=dense.channel_at(t_mid, m.D_PDRIVE) / d.omega1,
        last_contact_deg=mt.last_contact_deg,
        exit_wheel_angle_error_deg=math.degrees(beta_rel - beta_prog),
        exit_wheel_speed_rad_s=w_rel,
        mouth_accel_deg_s2=math.degrees(dense.channel_at(min(t_mouth, float(res.t[-1])),
                                                         m.D_EPS)),
        mouth_wheel_speed_rad_s=w_mouth,
        accel_before_release_deg_s2=math.degrees(before),
        accel_after_release_deg_s2=math.degrees(after),
        rest_wheel_angle_error_deg=math.degrees(rest),
        max_tracking_error_deg=mt.max_tracking_error_deg,
    )


def has_braking_contact(res: DynamicsResult) -> bool:
    """True if the pin touches the braking (-y) flank anywhere in the run.

    Parameters
    ----------
    res : ~genevakit.dynamics.result.DynamicsResult
        A simulated index motion (with dense output).

    Returns
    -------
    bool
        Whether :func:`braking_flank_penetration_m` is positive.
    """
    return braking_flank_penetration_m(res) > 0.0


# --- the safe set -------------------------------------------------------------------------
def brake_point(res: DynamicsResult) -> BrakePoint:
    """What a run with a brake does (:class:`.brake_safe_set.BrakePoint`): the braking
    flank's penetration (searched between the steps), the driving-flank strikes after
    alpha = 0, and the fastest of these and the braking-flank strikes while the wheel turns.

    Parameters
    ----------
    res : ~genevakit.dynamics.result.DynamicsResult
        A simulated index motion (with dense output).

    Returns
    -------
    ~genevakit.dynamics.brake_safe_set.BrakePoint
        The run's brake torque and what it does to the braking flank.

    Raises
    ------
    ~genevakit.errors.ParameterError
        If ``res`` has no dense output.
    """
    dense = res.dense
    if dense is None:
        raise ParameterError("result", "a run without dense output",
                             "a run of genevakit.dynamics.simulate (it has dense output)")
    floor = res.params.resisting_speed_rad_s
    depth = braking_flank_penetration_m(res)
    braking = [i for i in res.metrics.impacts
               if i.flank < 0 and abs(dense.state_at(i.time_s)[1]) >= floor]
    # a driving-flank strike after alpha = 0, the wheel turning or braked to rest before the
    # pin caught up with it (a real brake holds it there too: no band to leave out)
    again = [i for i in res.metrics.impacts if i.flank > 0 and i.crank_angle_deg > 0.0]
    worst = max(braking + again, key=lambda i: i.impact_speed_m_s, default=None)
    return BrakePoint(res.params.brake_torque_N_m, depth * MM_PER_M,
                      worst.impact_speed_m_s if worst else math.nan,
                      worst.crank_angle_deg if worst else math.nan, len(again))


@dataclass(frozen=True, repr=False)
class AntiBacklash:
    """Anti-backlash torque of one slot kind: the kinematic minimum, the simulated safe set,
    the recommended torque, and the runs without and with it (SI, deg, deg/s^2).

    Parameters
    ----------
    kind : str
        The slot kind, ``"classic"`` or ``"combined"``.
    total_inertia_kg_m2 : float
        J + J_load of the runs [kg m^2].
    margin : float
        The margin wanted on both sides of the recommended torque [-].
    kinematic : KinematicBrake
        The kinematic minimum.
    recommended_torque_N_m : float
        The smallest safe torque with the margin on both sides [N m].
    safe_set : ~genevakit.dynamics.brake_safe_set.BrakeSafeSet
        The torques scanned, the safe and unsafe intervals.
    without : BrakeRun
        The run without brake (the design's own resisting torques only).
    braked : BrakeRun
        The confirmation run at the recommended torque.
    kinetostatic_extra_peak_crank_torque_N_m : float
        max M(T_b) - max M(0) of a rigid drive [N m].
    brake_crank_torque_N_m : float
        T_b max beta', the brake's crank torque at the top wheel speed [N m].
    notes : tuple of str, optional
        What the search found worth saying (default none).
    """

    kind: str
    total_inertia_kg_m2: float  #: J + J_load of the runs
    margin: float  #: wanted on both sides of the recommended torque [-]
    kinematic: KinematicBrake
    recommended_torque_N_m: float  #: the smallest safe torque with the margin both sides
    safe_set: BrakeSafeSet  #: the torques scanned, safe and unsafe intervals
    without: BrakeRun  #: the run without brake (the design's own resisting torques only)
    braked: BrakeRun  #: the confirmation run at the recommended torque
    kinetostatic_extra_peak_crank_torque_N_m: float  #: max M(T_b) - max M(0), rigid drive
    brake_crank_torque_N_m: float  #: T_b max beta': the brake's crank torque at max speed
    notes: tuple[str, ...] = field(default=())

    def _repr_html_(self) -> str:
        from ..notebook import result_html

        return result_html(self)

    @property
    def kinematic_torque_N_m(self) -> float:
        """The kinematic minimum brake torque T_b,min (:attr:`KinematicBrake.torque_N_m`). [N m]"""
        return self.kinematic.torque_N_m

    @property
    def lowest_safe_N_m(self) -> float:
        """The smallest torque simulated without a braking-flank contact. [N m]"""
        return self.safe_set.lowest_safe_N_m

    @property
    def safe_from_N_m(self) -> float:
        """From this torque to the end of the scan every torque is safe. [N m]"""
        return self.safe_set.safe_from_N_m

    @property
    def confirmed(self) -> bool:
        """True if the run at the recommended torque has no braking-flank contact."""
        return (self.braked.braking_flank_penetration_mm <= 0.0
                and self.braked.braking_flank_contacts == 0)

    @property
    def extra_input_energy_J(self) -> float:
        """Crank work per index the brake adds: braked run less the run without it. [J]"""
        return self.braked.input_energy_J - self.without.input_energy_J

    @property
    def extra_peak_crank_torque_N_m(self) -> float:
        """Peak crank torque the brake adds (impacts included): braked less without. [N m]"""
        return self.braked.peak_crank_torque_N_m - self.without.peak_crank_torque_N_m

    @property
    def extra_crank_torque_at_max_speed_N_m(self) -> float:
        """Crank torque at alpha = 0 (max wheel speed) the brake adds: braked less without. [N m]"""
        return self.braked.crank_torque_at_max_speed_N_m \
            - self.without.crank_torque_at_max_speed_N_m

    def __repr__(self) -> str:
        return (f"AntiBacklash({self.kind}: kinematic {self.kinematic_torque_N_m:.4g}, "
                f"recommended {self.recommended_torque_N_m:.4g}, safe from "
                f"{self.safe_from_N_m:.4g} N m, {len(self.safe_set.unsafe)} unsafe "
                f"interval(s); eps_c {self.without.eps_c_deg_s2:.4g} -> "
                f"{self.braked.eps_c_deg_s2:.4g} deg/s^2)")

    def to_dict(self) -> dict[str, Any]:
        """The figures, the safe set and both runs as a JSON-ready dict (units in the names).

        Returns
        -------
        dict of str to Any
            The torques [N m], the kinematic figures, ``safe_set``, ``without``, ``braked``
            and ``notes``.
        """
        return {
            "kind": self.kind, "total_inertia_kg_m2": self.total_inertia_kg_m2,
            "margin": self.margin,
            "kinematic_torque_N_m": self.kinematic_torque_N_m,
            "kinematic_crank_angle_deg": self.kinematic.crank_angle_deg,
            "peak_deceleration_rad_s2": self.kinematic.peak_deceleration_rad_s2,
            "max_speed_ratio": self.kinematic.max_speed_ratio,
            "recommended_torque_N_m": self.recommended_torque_N_m,
            "lowest_safe_N_m": self.lowest_safe_N_m, "safe_from_N_m": self.safe_from_N_m,
            "safe_set": self.safe_set.to_dict(),
            "confirmed": self.confirmed,
            "extra_input_energy_J": self.extra_input_energy_J,
            "extra_peak_crank_torque_N_m": self.extra_peak_crank_torque_N_m,
            "extra_crank_torque_at_max_speed_N_m": self.extra_crank_torque_at_max_speed_N_m,
            "kinetostatic_extra_peak_crank_torque_N_m":
                self.kinetostatic_extra_peak_crank_torque_N_m,
            "brake_crank_torque_N_m": self.brake_crank_torque_N_m,
            "without": self.without.to_dict(), "braked": self.braked.to_dict(),
            "notes": list(self.notes),
        }

    def to_frame(self) -> Any:
        """The two runs as a pandas DataFrame, one row each ("without", "braked").

        Returns
        -------
        pandas.DataFrame
            The fields of :class:`BrakeRun` as columns (units in the names).
        """
        import pandas as pd

        return pd.DataFrame([self.without.to_dict(), self.braked.to_dict()],
                            index=["without", "braked"])

    def summary(self) -> str:
        """A few lines for the terminal.

        Returns
        -------
        str
            The torques, the safe set, the runs' figures and the notes.
        """
        w, b = self.without, self.braked
        ok = "no braking-flank contact" if self.confirmed else \
            "STILL a braking-flank contact"
        lines = [
            f"anti-backlash brake, {self.kind} slot (J + J_load = "
            f"{self.total_inertia_kg_m2:.4g} kg m^2):",
            f"  kinematic minimum {self.kinematic_torque_N_m:.4g} N m (|eps2| "
            f"{math.degrees(self.kinematic.peak_deceleration_rad_s2):.1f} deg/s^2 at alpha = "
            f"{self.kinematic.crank_angle_deg:.2f} deg); recommended "
            f"{self.recommended_torque_N_m:.4g} N m (safe within "
            f"+-{100 * self.safe_set.achieved_margin:.3g} %); safe from "
            f"{self.safe_from_N_m:.4g} N m; {self.safe_set.runs} runs up to "
            f"{self.safe_set.scan_top_N_m:.4g} N m:",
            self.safe_set.format(),
            f"  at {b.brake_torque_N_m:.4g} N m: {ok} (closest gap "
            f"{-b.braking_flank_penetration_mm:.4g} mm); eps_c {w.eps_c_deg_s2:.1f} -> "
            f"{b.eps_c_deg_s2:.1f} deg/s^2, reversal impact "
            f"{1e3 * w.reversal_impact_speed_m_s:.3g} mm/s -> "
            f"{1e3 * b.reversal_impact_speed_m_s:.3g} mm/s",
            f"  eps_a {w.eps_a_deg_s2:.1f} -> {b.eps_a_deg_s2:.1f}, eps_b {w.eps_b_deg_s2:.1f}"
            f" -> {b.eps_b_deg_s2:.1f}, eps_d {w.eps_d_deg_s2:.1f} -> {b.eps_d_deg_s2:.1f}, "
            f"exit jump {w.exit_jump_deg_s2:.1f} -> {b.exit_jump_deg_s2:.1f} deg/s^2",
            f"  cost: input energy {w.input_energy_J:.4g} -> {b.input_energy_J:.4g} J per index"
            f" (brake work {b.brake_work_J:.4g} J = T x {b.wheel_rotation_deg:.4g} deg); peak "
            f"crank torque {w.peak_crank_torque_N_m:.4g} -> {b.peak_crank_torque_N_m:.4g} N m; "
            f"at alpha = 0 +{self.extra_crank_torque_at_max_speed_N_m:.4g} N m (T_b max beta' "
            f"= {self.brake_crank_torque_N_m:.4g}; rigid drive: peak "
            f"+{self.kinetostatic_extra_peak_crank_torque_N_m:.4g} N m)",
            f"  exit: at the mouth eps2 {w.mouth_accel_deg_s2:.1f} -> "
            f"{b.mouth_accel_deg_s2:.1f} deg/s^2, wheel speed "
            f"{math.degrees(w.mouth_wheel_speed_rad_s):.3g} -> "
            f"{math.degrees(b.mouth_wheel_speed_rad_s):.3g} deg/s; last contact ends at "
            f"{w.last_contact_deg:.2f} -> "
            f"{b.last_contact_deg:.2f} deg, eps2 there {w.accel_before_release_deg_s2:.1f} -> "
            f"{b.accel_before_release_deg_s2:.1f} deg/s^2, after {w.accel_after_release_deg_s2:.1f}"
            f" -> {b.accel_after_release_deg_s2:.1f}; wheel {w.exit_wheel_angle_error_deg:+.4f} ->"
            f" {b.exit_wheel_angle_error_deg:+.4f} deg off its program at "
            f"{math.degrees(w.exit_wheel_speed_rad_s):.3g} -> "
            f"{math.degrees(b.exit_wheel_speed_rad_s):.3g} deg/s (braked to "
            f"rest at {b.rest_wheel_angle_error_deg:+.4f} deg); largest lag "
            f"{w.max_tracking_error_deg:.3f} -> {b.max_tracking_error_deg:.3f} deg",
        ]
        lines += [f"  note: {n}" for n in self.notes]
        return "\n".join(lines)


def validate_margin(margin: Any, name: str = "margin",
                    what: str = "a fraction of the torque on both sides") -> float:
    """``margin`` as a float, or ParameterError (``name`` in its message) unless in [0, 1].

    Parameters
    ----------
    margin : Any
        The value to check: a finite number in [0, :data:`MAX_MARGIN`] (0.1 = 10 %).
    name : str, optional
        The parameter's name in the error message (default ``"margin"``).
    what : str, optional
        What the value is, in the error message.

    Returns
    -------
    float
        ``margin``.

    Raises
    ------
    ~genevakit.errors.ParameterError
        If ``margin`` is not such a number.
    """
    if isinstance(margin, bool) or not isinstance(margin, int | float) \
            or not math.isfinite(margin) or not 0.0 <= margin <= MAX_MARGIN:
        raise ParameterError(name, margin, f"{what} in [0, {MAX_MARGIN:g}] (0.1 = 10 %)")
    return float(margin)


def anti_backlash(program: MotionProgram, params: DynamicsParameters,
                  wheel_inertia: WheelInertia | float, margin: float = DEFAULT_MARGIN,
                  step: float = SCAN_STEP) -> AntiBacklash:
    """The anti-backlash torque of ``program``'s slot from its simulated safe set
    (:mod:`.brake_safe_set`; :meth:`genevakit.Geneva.anti_backlash` passes the design's).

    ``params``: the run's parameters (any brake torque is replaced); ``wheel_inertia``: the
    wheel's J without the load [kg m^2]. ``margin``: wanted on both sides of the recommended
    torque (default 0.1: a brake 10 % weaker or stronger than set still holds the pin; what it
    covers: module docstring). ``step``: the scan's grid step in kinematic minima.

    Parameters
    ----------
    program : ~genevakit.program.MotionProgram
        The slot's motion program.
    params : ~genevakit.dynamics.DynamicsParameters
        The runs' parameters (any brake torque is replaced).
    wheel_inertia : ~genevakit.dynamics.parameters.WheelInertia or float
        The wheel's J without the load [kg m^2].
    margin : float, optional
        The fraction wanted on both sides of the recommended torque, in [0, 1] (default
        :data:`DEFAULT_MARGIN`).
    step : float, optional
        The scan's grid step in kinematic minima, in [1e-4, 0.1] (default
        :data:`~genevakit.dynamics.brake_safe_set.SCAN_STEP`).

    Returns
    -------
    AntiBacklash
        The kinematic minimum, the safe set, the recommended torque and both runs.

    Raises
    ------
    ~genevakit.errors.ParameterError
        If ``margin`` or ``step`` is out of range.
    ~genevakit.errors.ConvergenceError
        If the scan needs more than :data:`~genevakit.dynamics.brake_safe_set.MAX_RUNS`
        runs, or a run fails.
    """
    from .solver import simulate

    margin = validate_margin(margin)
    params = params.replace(brake_torque_N_m=0.0)
    design = program.design
    inertia = params.resolve_inertia(design, wheel_inertia)
    total = inertia.value_kg_m2 + params.load_inertia_kg_m2
    runs: dict[float, DynamicsResult] = {}

    def run(torque: float) -> DynamicsResult:
        if torque not in runs:
            runs.clear()  # only the last is wanted again (the recommended one)
            runs[torque] = simulate(design, program,
                                    params.replace(brake_torque_N_m=float(torque)),
                                    wheel_inertia=inertia, warn=False)
        return runs[torque]

    kin = kinematic_brake(program, params, total)
    notes = []
    reference = kin.torque_N_m
    if not reference > 0.0:
        notes.append("the load's own resisting torque already exceeds the inertia torque of "
                     "the deceleration: no brake needed by the kinematics")
        reference = total * kin.peak_deceleration_rad_s2 or 1e-3 * total
    without = brake_run(run(0.0), program)
    safe_set = scan_safe_set(lambda t: brake_point(run(t)), reference, margin,
                             NEAR_GAP_FRACTION * design.clearance_mm, step)
    recommended = safe_set.recommended_torque_N_m
    if not math.isfinite(recommended):
        recommended = (1.0 + margin) * reference
        notes.append(f"no torque up to {safe_set.scan_top_N_m:.4g} N m keeps the pin off its "
                     f"braking flank: the braked run is at the kinematic minimum "
                     f"+{100 * margin:g} %")
    elif safe_set.achieved_margin < margin:
        notes.append(f"no safe band is {100 * margin:g} % wide on both sides up to "
                     f"{safe_set.scan_top_N_m:.4g} N m: the recommended torque is the middle of "
                     f"the widest, safe within +-{100 * safe_set.achieved_margin:.3g} %")
    strikes_above = [u for u in safe_set.unsafe if u.lo_N_m > safe_set.lowest_safe_N_m]
    if strikes_above:
        notes.append(f"more brake is not always safer: {len(strikes_above)} band(s) of torques "
                     f"above the lowest safe one ({safe_set.lowest_safe_N_m:.4g} N m) strike "
                     f"again (listed above)")
    braked = brake_run(run(recommended), program)
    grid = np.linspace(-design.alpha0, design.alpha0, GRID_POINTS)
    m0 = kinetostatic_crank_torque(program, params, total, 0.0, grid)
    m1 = kinetostatic_crank_torque(program, params, total, recommended, grid)
    if braked.braking_flank_penetration_mm > 0.0 or braked.braking_flank_contacts:
        notes.append(f"at the recommended torque the pin still touches the braking flank: "
                     f"choose a torque from {safe_set.safe_from_N_m:.4g} N m up")
    if braked.slow_braking_contacts:
        notes.append(f"{braked.slow_braking_contacts} braking-flank contact(s) while the wheel "
                     f"turned slower than resisting_speed_rad_s = "
                     f"{params.resisting_speed_rad_s:g} rad/s, where the model fades every "
                     f"constant torque, the brake's too, to zero (not counted)")
    top = kin.max_speed_ratio * design.omega1
    if top < SLOW_BAND_FACTOR * params.resisting_speed_rad_s:
        notes.append(f"the wheel's top speed {top:.3g} rad/s is only "
                     f"{top / params.resisting_speed_rad_s:.3g} x resisting_speed_rad_s: the "
                     f"model's brake fades over much of the motion; lower resisting_speed_rad_s")
    if design.e == 0.0:
        notes.append("no clearance (e = 0): the pin touches both flanks at once, there is no "
                     "backlash to take up")
    return AntiBacklash(
        kind=program.kind, total_inertia_kg_m2=total, margin=margin, kinematic=kin,
        recommended_torque_N_m=recommended, safe_set=safe_set, without=without, braked=braked,
        kinetostatic_extra_peak_crank_torque_N_m=float(m1.max() - m0.max()),
        brake_crank_torque_N_m=recommended * kin.max_speed_ratio, notes=tuple(notes))

r"""The paper's Table 2 metrics and other figures of merit of one index motion.

With clearance the wheel neither starts when the pin enters nor reverses its contact at
alpha = 0: the pin first crosses the gap in free flight and then strikes the flank
(docs/paper.md, "The contact model"). The windows are therefore anchored at contact *events* found
in the solution, not at nominal angles. An impact window (entry, reversal) opens at its
event and lasts

- at least ``window_deg`` of crank rotation (default 5 deg), extended by ``window_deg`` past
  every further contact onset inside it (a pin that rebounds and strikes again belongs to the
  same impact), then to the next node of the vibration (a sign change of
  eps2 - eps2_nominal, at most another ``window_deg`` on), so that no edge cuts through a
  vibration half-wave (the metric would then depend on where the edge falls between steps);
- and until the impact's vibration has settled: |eps2 - eps2_nominal| stays below
  ``settle_fraction`` (default 10 %) of the program's peak |eps2| for the rest of that
  phase. What follows is the *smooth part*.

The exit window covers the last ``window_deg`` of contact, extended back to the previous node
of the vibration (at most another ``window_deg``); if the vibration at its edge has settled
(below the settle threshold) it is extended by the full ``window_deg``, as when there is no
node: an edge at a node of a settled residual ringing would depend on the ringing's phase, which
takes a far tighter tolerance to resolve than the metric. Events:

- **first contact**: the onset of the first contact after pin entry (where the penetration
  rises through zero, between solver steps; every onset and end of contact is located so);
- **flank switch**: the onset of the first contact on the braking (-y) flank after the crank
  has passed alpha = 0, where the nominal acceleration changes sign (an earlier -y contact,
  e.g. a rebound right after entry, is not the reversal);
- **last contact**: the end of the last contact before the pin leaves (alpha = +alpha0).

Metrics (eps_a, eps_b, eps_c are the *signed* values of largest magnitude in their window;
Table 2 prints deg/s^2). The acceleration, the contact force and the penetration are derived
from the state and known only at the solver's steps; an impact pulse lasts only a few steps at
loose tolerances, and the largest *sample* misses the peak by an amount that depends on where
the steps fall (the error of eps_a would not be monotone in the tolerance). Extremes, window
edges (nodes, settling) and contact onsets/ends are therefore found *between* the steps, on
the equation of motion evaluated along the solver's continuous extension (:mod:`.dense`;
results without one, e.g. the solve_ivp reference, use the parabola through the extreme sample
and its neighbours and sample edges):

- ``eps_a``: entry, in the entry window (from the first contact);
- ``eps_c``: reversal, in the reversal window (from the flank switch);
- ``eps_b``: exit, in the exit window (up to the last contact);
- ``exit_jump``: eps2 as the pin passes the mouth (alpha = +alpha0; at the last instant of
  contact if that comes first), the acceleration the wheel loses when the pin leaves (the
  classic slot's flexible impact at exit; ~0 for a combined contour). With the mouth corner
  modelled (``mouth_corner``) it is lost over ``exit_rolloff_deg``, the crank rotation past
  the mouth during which the pin rolls over the corner; without, in one instant;
- ``eps_d``: peak (largest positive) acceleration of the smooth part, outside the three
  windows (the driving and braking phases once the impact vibration has settled);
- ``peak_jerk``: largest |d eps2/dt|, the jerk of the equation of motion along the solution
  (:func:`~genevakit.dynamics.solver.eom_jerk`), not a difference quotient of samples;
- ``peak_contact_force`` (refined between steps like the accelerations),
  ``max_penetration``; ``impacts``: every contact onset with its
  crank angle, flank and impact speed (the penetration rate where the penetration rises
  through zero);
- ``energy_dissipated``: damping + friction + resisting work over the motion;
- ``residual_speed``: wheel speed when the pin lets go (the program's is 0; the locking disc
  must absorb the rest);
- ``max_tracking_error``: largest |beta - beta_program| while the pin is in the slot (up to
  the mouth; past it the locking disc takes over).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
from numpy.typing import NDArray

from ..errors import ParameterError
from . import metrics_pass as mp
from . import model as m
from .series import contact_runs

if TYPE_CHECKING:
    from ..design import GenevaDesign
    from .dense import DenseOutput

DEFAULT_WINDOW_DEG = 5.0
DEFAULT_SETTLE_FRACTION = 0.1
#: A solver step in contact at both ends is searched for a rebound inside it when the cubic
#: of its penetration (ends and rates) dips below this fraction of the smaller end. [-]
REBOUND_SCREEN = mp.REBOUND_SCREEN

#: The paper's Table 2 (MSC Adams, deg/s^2): classic ("traditional") and new (combined). Its
#: wheel inertia and load are not given, so only the classic-vs-combined ratio compares.
PAPER_TABLE2 = {
    "classic": {"eps_a": -776.0, "eps_b": 202.0, "eps_c": 1440.0, "eps_d": 251.0},
    "combined": {"eps_a": -196.0, "eps_b": 159.0, "eps_c": 990.0, "eps_d": 238.0},
}


class IndexMotion(Protocol):
    """What the metrics read of one simulated index motion
    (:class:`~genevakit.dynamics.result.DynamicsResult` and the reference model's result):
    time series at the solver's steps, SI units.

    A protocol: not instantiated; any object with these read-only attributes conforms.

    Parameters
    ----------
    *args, **kwargs
        None taken: a protocol has no constructor of its own.
    """

    @property
    def design(self) -> GenevaDesign:
        """The design simulated (mm / deg / rpm)."""
        ...

    @property
    def t(self) -> NDArray[np.float64]:
        """Time since pin entry at the solver's steps. [s]"""
        ...

    @property
    def alpha(self) -> NDArray[np.float64]:
        """Crank angle. [rad]"""
        ...

    @property
    def omega2(self) -> NDArray[np.float64]:
        """Wheel speed. [rad/s]"""
        ...

    @property
    def eps2(self) -> NDArray[np.float64]:
        """Wheel acceleration from the equation of motion. [rad/s^2]"""
        ...

    @property
    def eps2_nominal(self) -> NDArray[np.float64]:
        """The motion program's wheel acceleration. [rad/s^2]"""
        ...

    @property
    def jerk(self) -> NDArray[np.float64]:
        """d eps2/dt of the equation of motion along the solution. [rad/s^3]"""
        ...

    @property
    def flank(self) -> NDArray[np.float64]:
        """Flank in contact: +1 driving, -1 braking, 0 none. [-]"""
        ...

    @property
    def penetration(self) -> NDArray[np.float64]:
        """Penetration of the flank in contact, or minus the smaller gap. [m]"""
        ...

    @property
    def penetration_rate(self) -> NDArray[np.float64]:
        """Rate of the penetration. [m/s]"""
        ...

    @property
    def normal_force(self) -> NDArray[np.float64]:
        """Normal contact force. [N]"""
        ...

    @property
    def dissipated_energy(self) -> NDArray[np.float64]:
        """Damping + friction + resisting work since pin entry. [J]"""
        ...

    @property
    def energy_residual(self) -> NDArray[np.float64]:
        """Energy-balance residual (the integration error). [J]"""
        ...

    @property
    def tracking_error(self) -> NDArray[np.float64]:
        """beta - beta_program: lag of the wheel behind its program. [rad]"""
        ...

    @property
    def dense(self) -> DenseOutput | None:
        """The solver's continuous extension between the steps (None: samples only)."""
        ...


@dataclass(frozen=True)
class Impact:
    """One contact onset.

    Parameters
    ----------
    time_s : float
        The onset time, since pin entry [s].
    crank_angle_deg : float
        The crank angle then [deg].
    flank : int
        The flank struck: +1 driving, -1 braking.
    impact_speed_m_s : float
        The penetration rate at the onset [m/s].
    duration_s : float
        The length of this contact [s].
    peak_force_N : float
        The largest normal force of this contact [N].
    """

    time_s: float
    crank_angle_deg: float
    flank: int  #: +1 driving, -1 braking
    impact_speed_m_s: float  #: penetration rate at onset
    duration_s: float  #: length of this contact
    peak_force_N: float


@dataclass(frozen=True, repr=False)
class DynamicsMetrics:
    """Table 2 metrics (deg/s^2 as the paper) and other figures; see the module docstring.

    Parameters
    ----------
    window_deg : float
        The impact window's least length [deg of crank].
    settle_fraction : float
        The settling threshold, as a fraction of the program's peak abs(eps2) [-].
    first_contact_deg : float
        The crank angle of the first contact [deg] (nan: none).
    flank_switch_deg : float
        The crank angle of the reversal impact [deg] (nan: none).
    last_contact_deg : float
        The crank angle at the end of the last contact [deg] (nan: none).
    entry_settled_deg : float
        The crank angle where the entry window ends [deg].
    reversal_settled_deg : float
        The crank angle where the reversal window ends [deg].
    eps_a_deg_s2 : float
        Table 2's eps_a, the entry spike [deg/s^2].
    eps_b_deg_s2 : float
        Table 2's eps_b, at the exit [deg/s^2].
    eps_c_deg_s2 : float
        Table 2's eps_c, the reversal spike [deg/s^2].
    eps_d_deg_s2 : float
        Table 2's eps_d, the smooth part's peak [deg/s^2].
    exit_jump_deg_s2 : float
        eps2 as the pin passes the mouth: what the wheel loses on exit [deg/s^2].
    nominal_peak_accel_deg_s2 : float
        The largest abs(eps2) of the motion program [deg/s^2].
    peak_jerk_deg_s3 : float
        The largest abs(d eps2/dt) [deg/s^3].
    peak_contact_force_N : float
        The largest normal contact force [N].
    max_penetration_mm : float
        The largest penetration [mm].
    entry_impact_speed_m_s : float
        The entry impact's speed [m/s].
    reversal_impact_speed_m_s : float
        The reversal impact's speed [m/s].
    max_impact_speed_m_s : float
        The fastest impact's speed [m/s].
    impact_count : int
        The number of contact onsets.
    energy_dissipated_J : float
        Damping + friction + resisting work over the motion [J].
    energy_residual_J : float
        The energy-balance residual (integration error) [J].
    residual_speed_rad_s : float
        The wheel speed when the pin lets go [rad/s].
    max_tracking_error_deg : float
        The largest abs(beta - beta_program) while the pin is in the slot [deg].
    exit_rolloff_deg : float, optional
        Crank rotation past the mouth while the pin rolls over the mouth corner [deg]
        (default 0).
    impacts : tuple of Impact, optional
        Every contact onset (default none).
    """

    window_deg: float
    settle_fraction: float
    first_contact_deg: float  #: crank angle of the first contact (nan: none)
    flank_switch_deg: float  #: crank angle of the reversal impact (nan: none)
    last_contact_deg: float  #: crank angle at the end of the last contact (nan: none)
    entry_settled_deg: float  #: crank angle where the entry window ends
    reversal_settled_deg: float  #: crank angle where the reversal window ends
    eps_a_deg_s2: float
    eps_b_deg_s2: float
    eps_c_deg_s2: float
    eps_d_deg_s2: float
    exit_jump_deg_s2: float  #: eps2 as the pin passes the mouth: what the wheel loses on exit
    nominal_peak_accel_deg_s2: float  #: max |eps2| of the motion program
    peak_jerk_deg_s3: float
    peak_contact_force_N: float
    max_penetration_mm: float
    entry_impact_speed_m_s: float
    reversal_impact_speed_m_s: float
    max_impact_speed_m_s: float
    impact_count: int
    energy_dissipated_J: float
    energy_residual_J: float  #: energy-balance residual (integration error)
    residual_speed_rad_s: float
    max_tracking_error_deg: float
    #: crank rotation past the mouth while the pin rolls over the mouth corner [deg]
    exit_rolloff_deg: float = 0.0
    impacts: tuple[Impact, ...] = ()

    def __repr__(self) -> str:
        t2 = ", ".join(f"{k} {v:.4g}" for k, v in self.table2().items())
        return f"DynamicsMetrics({t2} deg/s^2; {self.impact_count} impacts)"

    def table2(self) -> dict[str, float]:
        """The four Table 2 values, deg/s^2.

        Returns
        -------
        dict of str to float
            ``eps_a``, ``eps_b``, ``eps_c``, ``eps_d`` [deg/s^2].
        """
        return {"eps_a": self.eps_a_deg_s2, "eps_b": self.eps_b_deg_s2,
                "eps_c": self.eps_c_deg_s2, "eps_d": self.eps_d_deg_s2}

    def to_dict(self) -> dict[str, Any]:
        """Every field as a JSON-ready dict, the impacts as a list of dicts (units in the names).

        Returns
        -------
        dict of str to Any
            Field name to value.
        """
        d = asdict(self)
        d["impacts"] = [asdict(i) for i in self.impacts]
        return d

    def flat(self) -> dict[str, float]:
        """Every scalar metric with its unit in the name (no impact list): a study's row.

        Returns
        -------
        dict of str to float
            Field name to value, without ``impacts``.
        """
        d = asdict(self)
        del d["impacts"]
        return d

    def table_lines(self) -> list[str]:
        """Two summary lines: the Table 2 values (deg/s^2), the events (deg crank), impacts,
        the residual wheel speed (deg/s: angles in degrees throughout).

        Returns
        -------
        list of str
            The two lines.
        """
        return [
            f"eps_a {self.eps_a_deg_s2:10.1f}  eps_b {self.eps_b_deg_s2:10.1f}  "
            f"eps_c {self.eps_c_deg_s2:10.1f}  eps_d {self.eps_d_deg_s2:10.1f}  [deg/s²]",
            f"first contact {self.first_contact_deg:.2f} deg, flank switch "
            f"{self.flank_switch_deg:.2f} deg, last contact {self.last_contact_deg:.2f} deg; "
            f"settled at {self.entry_settled_deg:.1f} and {self.reversal_settled_deg:.1f} deg; "
            f"{self.impact_count} impacts, peak force {self.peak_contact_force_N:.4g} N, "
            f"residual speed {math.degrees(self.residual_speed_rad_s):.3g} deg/s",
        ]


def contact_segments(flank: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) indices of every run of consecutive samples in contact with one flank.

    Parameters
    ----------
    flank : numpy.ndarray
        The flank in contact at each sample: +1, -1 or 0 (none).

    Returns
    -------
    list of tuple of (int, int)
        The first and last sample index of each run, ascending.
    """
    runs = contact_runs(np.asarray(flank, dtype=float))
    return list(zip(runs[0].tolist(), runs[1].tolist(), strict=True))


def _series(x: NDArray[np.float64]) -> NDArray[np.float64]:
    """A series as the compiled pass takes it: float64, writeable (a view if it is)."""
    a = np.asarray(x, dtype=np.float64)
    return a if a.flags.writeable else a.copy()


#: Stand-ins for the dense output of a result without one (never read by the pass).
_NO_DENSE = (np.zeros((1, m.N_STATE)), np.zeros((1, 3, m.N_DYNAMIC)), np.zeros(1),
             np.zeros(m.N_PARAMS), np.zeros((1, 1)))


def compute_metrics(res: IndexMotion, window_deg: float = DEFAULT_WINDOW_DEG,
                    settle_fraction: float = DEFAULT_SETTLE_FRACTION) -> DynamicsMetrics:
    """Metrics of one result with event-anchored windows (see the module docstring), in one
    compiled pass (:func:`.metrics_pass.motion_metrics`).

    Parameters
    ----------
    res : IndexMotion
        A simulated index motion (:class:`~genevakit.dynamics.result.DynamicsResult` or
        the reference model's result).
    window_deg : float, optional
        The impact window's least length, in (0, 45] [deg of crank] (default 5).
    settle_fraction : float, optional
        The settling threshold, in (0, 1), as a fraction of the program's peak abs(eps2)
        (default 0.1).

    Returns
    -------
    DynamicsMetrics
        The Table 2 metrics and the other figures.

    Raises
    ------
    ~genevakit.errors.ParameterError
        If ``window_deg`` or ``settle_fraction`` is out of range.
    """
    if isinstance(window_deg, bool) or not isinstance(window_deg, int | float) or not (
            0.0 < window_deg <= 45.0):
        raise ParameterError("window_deg", window_deg, "a crank angle in (0, 45] deg")
    if isinstance(settle_fraction, bool) or not isinstance(settle_fraction, int | float) or not (
            0.0 < settle_fraction < 1.0):
        raise ParameterError("settle_fraction", settle_fraction, "a number in (0, 1)")
    design = res.design
    dense = res.dense
    if dense is None:
        y, c, v0, p, table = _NO_DENSE
    else:
        y, c, v0, p, table = (dense.y, dense.coefficients, dense.impact_speed, dense.p,
                              dense.law_table)
    w = math.radians(window_deg) / design.omega1  # the window in time
    out = mp.motion_metrics(
        np.ascontiguousarray(res.t, dtype=np.float64), _series(res.alpha),
        _series(res.omega2), _series(res.eps2), _series(res.eps2_nominal), _series(res.jerk),
        _series(res.flank), _series(res.penetration), _series(res.penetration_rate),
        _series(res.normal_force), _series(res.tracking_error), y, c, v0, p, table,
        dense is not None, w, float(settle_fraction), float(design.engagement_time_s),
        float(design.omega1), float(design.alpha0)).tolist()
    count = int(out[mp.O_IMPACT_COUNT])
    width = mp.IMPACT_WIDTH
    impacts = tuple(
        Impact(out[row], out[row + 1], int(out[row + 2]), out[row + 3], out[row + 4],
               out[row + 5])
        for row in range(mp.N_OUT, mp.N_OUT + width * count, width))
    return DynamicsMetrics(
        window_deg=float(window_deg),
        settle_fraction=float(settle_fraction),
        first_contact_deg=out[mp.O_FIRST_CONTACT],
        flank_switch_deg=out[mp.O_FLANK_SWITCH],
        last_contact_deg=out[mp.O_LAST_CONTACT],
        entry_settled_deg=out[mp.O_ENTRY_SETTLED],
        reversal_settled_deg=out[mp.O_REVERSAL_SETTLED],
        eps_a_deg_s2=out[mp.O_EPS_A],
        eps_b_deg_s2=out[mp.O_EPS_B],
        eps_c_deg_s2=out[mp.O_EPS_C],
        eps_d_deg_s2=out[mp.O_EPS_D],
        exit_jump_deg_s2=out[mp.O_EXIT_JUMP],
        nominal_peak_accel_deg_s2=out[mp.O_NOMINAL_PEAK],
        peak_jerk_deg_s3=out[mp.O_PEAK_JERK],
        peak_contact_force_N=out[mp.O_PEAK_FORCE],
        max_penetration_mm=out[mp.O_MAX_PENETRATION],
        entry_impact_speed_m_s=out[mp.O_ENTRY_SPEED],
        reversal_impact_speed_m_s=out[mp.O_REVERSAL_SPEED],
        max_impact_speed_m_s=out[mp.O_MAX_SPEED],
        impact_count=count,
        energy_dissipated_J=float(res.dissipated_energy[-1]),
        energy_residual_J=float(res.energy_residual[-1]),
        residual_speed_rad_s=out[mp.O_RESIDUAL_SPEED],
        max_tracking_error_deg=out[mp.O_MAX_TRACKING],
        exit_rolloff_deg=out[mp.O_EXIT_ROLLOFF],
        impacts=impacts,
    )

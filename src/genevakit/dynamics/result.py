"""The result of one simulated index motion: named time series, metrics, export columns."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ..design import GenevaDesign
from ..units import MM_PER_M
from . import model as m
from .metrics import DynamicsMetrics, compute_metrics
from .parameters import DynamicsParameters
from .problem import Problem, describe

if TYPE_CHECKING:
    from .dense import DenseOutput

Array = NDArray[np.float64]

#: CSV columns: name -> description (unit in the name).
COLUMNS: dict[str, str] = {
    "time_s": "time since pin entry",
    "crank_angle_deg": "crank angle alpha (-alpha0 at entry, 0 on the line of centres)",
    "wheel_angle_deg": "wheel angle beta (as eq. (1): classic value when e = 0)",
    "wheel_speed_rad_s": "wheel speed omega2",
    "wheel_accel_deg_s2": "wheel acceleration eps2 from the equation of motion",
    "flank": "flank in contact: +1 driving (+y), -1 braking (-y), 0 none",
    "penetration_mm": "penetration of the pin into that flank (< 0: the smaller gap)",
    "normal_force_N": "normal contact force",
    "friction_force_N": "friction force on the pin along t = z x n (opposes the slip)",
    "slip_speed_m_s": "slip speed of the pin surface over the flank along t",
    "penetration_rate_m_s": "rate of penetration (> 0 approaching)",
    "wheel_accel_rad_s2": "wheel acceleration in rad/s^2",
    "wheel_jerk_deg_s3": "wheel jerk d eps2/dt from the equation of motion",
    "contact_torque_N_m": "torque of the contact forces on the wheel",
    "nominal_wheel_angle_deg": "wheel angle of the motion program (no clearance)",
    "nominal_wheel_accel_deg_s2": "wheel acceleration of the motion program",
    "kinetic_energy_J": "(J + J_load) omega2^2 / 2",
    "contact_energy_J": "elastic contact energy K d^(n+1)/(n+1)",
    "drive_work_J": "work done by the crank through the pin",
    "dissipated_energy_J": "energy dissipated by damping, friction and resisting torques",
}


@dataclass(frozen=True, repr=False)
class DynamicsResult:
    """One index motion: time series at every accepted solver step (SI units, radians).

    Build it with :func:`genevakit.dynamics.simulate`. ``metrics`` gives the Table 2 metrics,
    ``to_columns()`` the CSV columns (units in the names), ``to_dict()`` a JSON summary.

    Parameters
    ----------
    design : ~genevakit.design.GenevaDesign
        The design simulated.
    kind : str
        The slot kind, ``"classic"`` or ``"combined"``.
    params : DynamicsParameters
        The run's parameters.
    setup : dict of str to Any
        The inertia used and its origin, the nominal force, the tolerances.
    t : numpy.ndarray
        Time since pin entry [s].
    alpha : numpy.ndarray
        Crank angle [rad].
    beta : numpy.ndarray
        Wheel angle [rad].
    omega2 : numpy.ndarray
        Wheel speed [rad/s].
    eps2 : numpy.ndarray
        Wheel acceleration from the equation of motion [rad/s^2].
    jerk : numpy.ndarray
        d eps2/dt of the equation of motion along the solution [rad/s^3].
    flank : numpy.ndarray
        The flank in contact: +1, -1 or 0.
    penetration : numpy.ndarray
        Penetration of the flank in contact, or minus the smaller gap [m].
    penetration_rate : numpy.ndarray
        Its rate [m/s].
    normal_force : numpy.ndarray
        Normal contact force [N].
    friction_force : numpy.ndarray
        Friction force on the pin along t [N].
    slip : numpy.ndarray
        Slip speed [m/s].
    torque : numpy.ndarray
        Contact torque on the wheel [N m].
    contact_point : numpy.ndarray
        (2, n) contact point in the wheel frame (0 without contact) [m].
    potential_energy : numpy.ndarray
        Elastic contact energy [J].
    work_drive : numpy.ndarray
        Work of the crank through the pin since entry [J].
    work_damping : numpy.ndarray
        Contact damping work [J].
    work_friction : numpy.ndarray
        Friction work [J].
    work_resisting : numpy.ndarray
        Work of the resisting torques [J].
    beta_nominal : numpy.ndarray
        The motion program's wheel angle [rad].
    eps2_nominal : numpy.ndarray
        The motion program's wheel acceleration [rad/s^2].
    omega2_nominal : numpy.ndarray
        The motion program's wheel speed [rad/s].
    stats : dict of str to Any, optional
        Solver statistics (steps, evaluations, wall time [s]; default empty).
    notes : tuple of str, optional
        Notes on the run (default none).
    warnings : tuple of str, optional
        The notes on doubtful parameters among ``notes`` (default none).
    dense : DenseOutput or None, optional
        The solver's continuous extension (default None: samples only).
    _cache : dict of str to Any, optional
        Internal cache (default empty); not compared.
    """

    design: GenevaDesign
    kind: str  #: "classic" or "combined"
    params: DynamicsParameters
    setup: dict[str, Any]  #: inertia used and its origin, nominal force, tolerances
    t: Array  #: time since pin entry [s]
    alpha: Array  #: crank angle [rad]
    beta: Array  #: wheel angle [rad]
    omega2: Array  #: wheel speed [rad/s]
    eps2: Array  #: wheel acceleration from the equation of motion [rad/s^2]
    jerk: Array  #: d eps2/dt of the equation of motion along the solution [rad/s^3]
    flank: Array  #: +1, -1 or 0
    penetration: Array  #: of the flank in contact, or minus the smaller gap [m]
    penetration_rate: Array  #: [m/s]
    normal_force: Array  #: [N]
    friction_force: Array  #: on the pin along t [N]
    slip: Array  #: [m/s]
    torque: Array  #: contact torque on the wheel [N m]
    contact_point: Array  #: (2, n) contact point in the wheel frame (0 without contact) [m]
    potential_energy: Array  #: [J]
    work_drive: Array  #: [J]
    work_damping: Array  #: [J]
    work_friction: Array  #: [J]
    work_resisting: Array  #: [J]
    beta_nominal: Array  #: the motion program's wheel angle [rad]
    eps2_nominal: Array  #: the motion program's wheel acceleration [rad/s^2]
    omega2_nominal: Array  #: the motion program's wheel speed [rad/s]
    stats: dict[str, Any] = field(default_factory=dict)
    notes: tuple[str, ...] = ()
    #: the notes on doubtful parameters among ``notes``, issued as GenevaWarning
    warnings: tuple[str, ...] = ()
    #: the solver's continuous extension between the steps (None: samples only)
    dense: DenseOutput | None = field(default=None, repr=False, compare=False)
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    @classmethod
    def from_arrays(cls, prob: Problem, t: Array, y: Array, d: Array, stats: dict[str, Any],
                    notes: list[str], jerk: Array, dense: DenseOutput | None = None,
                    warnings: tuple[str, ...] = ()) -> DynamicsResult:
        """The result from the solver's output: times, states, diagnostics, the jerk and the
        dense output between the steps.

        Parameters
        ----------
        prob : ~genevakit.dynamics.problem.Problem
            The run's set-up.
        t : numpy.ndarray
            Times of the accepted steps, since pin entry [s].
        y : numpy.ndarray
            States at the steps, (n, N_STATE).
        d : numpy.ndarray
            Diagnostics at the steps, (n, N_DIAG) (the ``D_*`` channels of
            :mod:`genevakit.dynamics.model`).
        stats : dict of str to Any
            Solver statistics.
        notes : list of str
            Notes on the run.
        jerk : numpy.ndarray
            d eps2/dt at the steps [rad/s^3].
        dense : DenseOutput or None, optional
            The continuous extension (default None: samples only).
        warnings : tuple of str, optional
            The notes on doubtful parameters (default none).

        Returns
        -------
        DynamicsResult
            The result, the motion program's values at the same times beside it.
        """
        nominal = prob.program.at_time(t)
        return cls(
            design=prob.design, kind=prob.program.kind, params=prob.params,
            setup=describe(prob), t=t, alpha=d[:, m.D_ALPHA], beta=y[:, m.Y_BETA],
            omega2=y[:, m.Y_OMEGA], eps2=d[:, m.D_EPS], jerk=jerk,
            flank=d[:, m.D_FLANK],
            penetration=d[:, m.D_DELTA], penetration_rate=d[:, m.D_DDOT],
            normal_force=d[:, m.D_FN], friction_force=d[:, m.D_FT], slip=d[:, m.D_SLIP],
            # the contact point's two channels are adjacent (model.D_QY = D_QX + 1)
            torque=d[:, m.D_TORQUE], contact_point=d[:, m.D_QX:m.D_QY + 1].T.copy(),
            potential_energy=d[:, m.D_U], work_drive=y[:, m.Y_WDRIVE],
            work_damping=y[:, m.Y_WDAMP], work_friction=y[:, m.Y_WFRIC],
            work_resisting=y[:, m.Y_WRES], beta_nominal=nominal.beta,
            eps2_nominal=nominal.eps2, omega2_nominal=nominal.omega2, stats=stats,
            notes=tuple(notes), warnings=warnings, dense=dense)

    def __repr__(self) -> str:
        return (f"DynamicsResult({self.kind}, {self.t.size} steps over "
                f"{self.t[-1] if self.t.size else 0.0:.4g} s, J = {self.inertia:.4g} kg m^2; "
                f".metrics, to_frame())")

    def _repr_html_(self) -> str:
        rows = "".join(f"<tr><th style='text-align:left'>{k}</th><td>{v:.5g}</td></tr>"
                       for k, v in self.metrics.table2().items())
        return (f"<table><caption>{self.kind} index motion, J = {self.inertia:.4g} kg m^2 "
                f"(Table 2, deg/s^2)</caption>{rows}</table>")

    def to_frame(self) -> Any:
        """:meth:`to_columns` as a pandas DataFrame, one row per solver step.

        Returns
        -------
        pandas.DataFrame
            The columns of :data:`COLUMNS` (units in the names), indexed by the time since
            pin entry (index "t_s"). [s]
        """
        import pandas as pd

        cols = self.to_columns()
        return pd.DataFrame(cols, index=pd.Index(cols["time_s"], name="t_s"))

    def plot(self, *, nominal: bool = True, name: str | None = None,
             law: str | None = None) -> Any:
        """The wheel's acceleration during the index motion against the crank angle.

        A Matplotlib Figure outside pyplot in the style of :mod:`genevakit.plot_style`: no
        backend is chosen (it shows in a notebook; :mod:`genevakit.dynamics.plots` has the
        figures with the contact events and forces).

        Parameters
        ----------
        nominal : bool, optional
            Also draw the motion program's acceleration, light and wide (default True).
        name : str or None, optional
            The design's name for the title. Default None.
        law : str or None, optional
            The combined slot's law, for the title and the colour. Default None.

        Returns
        -------
        matplotlib.figure.Figure
            eps2 [deg/s²] vs crank angle alpha [deg].
        """
        from .. import plot_style as ps

        fig = ps.new_figure(8.0, 4.2)
        ax = fig.subplots()
        alpha_deg = np.degrees(self.alpha)
        colour = ps.law_colour(ps.slot_law(self.kind, law))
        ax.plot(alpha_deg, np.degrees(self.eps2),
                label=f"{self.kind}, e = {self.design.clearance_mm:g} mm",
                **ps.model_style(colour, "dynamic"))
        if nominal:
            ax.plot(alpha_deg, np.degrees(self.eps2_nominal),
                    label="motion program (no clearance)",
                    **ps.model_style(colour, "kinetostatic"))
        ax.set_xlabel(ps.axis_label("crank angle alpha", "deg"))
        ax.set_ylabel(ps.axis_label("wheel acceleration eps2", "deg/s^2"))
        ps.style_axes(ax)
        ps.legend(ax)
        ax.set_title(ps.title(f"wheel acceleration, {self.kind} slot, J = "
                              f"{self.inertia:.4g} {ps.unit_text('kg m^2')}", name,
                              law if self.kind != "classic" else None))
        return fig

    # --- derived series -------------------------------------------------------------------
    @property
    def inertia(self) -> float:
        """Total inertia used, wheel + load. [kg m^2]"""
        return float(self.setup["total_inertia_kg_m2"])

    @property
    def kinetic_energy(self) -> Array:
        """(J + J_load) omega2^2 / 2. [J]"""
        return 0.5 * self.inertia * self.omega2**2

    @property
    def dissipated_energy(self) -> Array:
        """Damping + friction + resisting work. [J]"""
        return self.work_damping + self.work_friction + self.work_resisting

    @property
    def energy_residual(self) -> Array:
        """W_drive - (dE_kin + dU + W_dissipated): zero up to the integration error. [J]"""
        e = self.kinetic_energy + self.potential_energy + self.dissipated_energy
        return self.work_drive - (e - e[0])

    @property
    def tracking_error(self) -> Array:
        """beta - beta_nominal: lag of the wheel behind its motion program. [rad]"""
        return self.beta - self.beta_nominal

    @property
    def metrics(self) -> DynamicsMetrics:
        """The Table 2 metrics with the windows of the parameters (see :mod:`.metrics`)."""
        if "metrics" not in self._cache:
            self._cache["metrics"] = compute_metrics(self, self.params.metric_window_deg,
                                                     self.params.settle_fraction)
        return self._cache["metrics"]

    def to_columns(self) -> dict[str, Array]:
        """CSV columns (:data:`COLUMNS`), one row per accepted solver step.

        Returns
        -------
        dict of str to numpy.ndarray
            Column name (unit in the name) to values.
        """
        return {
            "time_s": self.t,
            "crank_angle_deg": np.degrees(self.alpha),
            "wheel_angle_deg": np.degrees(self.beta),
            "wheel_speed_rad_s": self.omega2,
            "wheel_accel_deg_s2": np.degrees(self.eps2),
            "flank": self.flank.astype(np.int64),
            "penetration_mm": self.penetration * MM_PER_M,
            "normal_force_N": self.normal_force,
            "friction_force_N": self.friction_force,
            "slip_speed_m_s": self.slip,
            "penetration_rate_m_s": self.penetration_rate,
            "wheel_accel_rad_s2": self.eps2,
            "wheel_jerk_deg_s3": np.degrees(self.jerk),
            "contact_torque_N_m": self.torque,
            "nominal_wheel_angle_deg": np.degrees(self.beta_nominal),
            "nominal_wheel_accel_deg_s2": np.degrees(self.eps2_nominal),
            "kinetic_energy_J": self.kinetic_energy,
            "contact_energy_J": self.potential_energy,
            "drive_work_J": self.work_drive,
            "dissipated_energy_J": self.dissipated_energy,
        }

    def to_dict(self) -> dict[str, Any]:
        """Summary for JSON: design, parameters, set-up, solver statistics, metrics, notes.

        Returns
        -------
        dict of str to Any
            ``kind``, ``design``, ``parameters``, ``setup``, ``solver``, ``metrics``,
            ``notes`` and ``columns`` (the CSV columns' descriptions).
        """
        return {
            "kind": self.kind,
            "design": self.design.to_dict(),
            "parameters": self.params.to_dict(),
            "setup": dict(self.setup),
            "solver": dict(self.stats),
            "metrics": self.metrics.to_dict(),
            "notes": list(self.notes),
            "columns": dict(COLUMNS),
        }

    def summary(self) -> str:
        """A few lines for the terminal.

        Returns
        -------
        str
            The inertia, the solver's steps and time, and the metrics' lines.
        """
        mt = self.metrics
        lines = [
            f"{self.kind}: J = {self.setup['wheel_inertia_kg_m2']:.4g} kg m^2 "
            f"({self.setup['wheel_inertia_origin']})",
            f"  {self.stats.get('accepted_steps', 0)} steps "
            f"({self.stats.get('rejected_steps', 0)} rejected), "
            f"{1e3 * self.stats.get('wall_time_s', math.nan):.1f} ms",
        ]
        lines += ["  " + line for line in mt.table_lines()]
        return "\n".join(lines)

"""Classic, septic and optimised side by side: what ``genevakit design`` adds when the
``[synthesis]`` table asks for an optimised law (``objective`` set).

:func:`compare_laws` takes the three motion programs and their slot checks from the pipeline
(:meth:`genevakit.Geneva.optimal`) and adds the exact peaks of all three laws and, for a
peak-acceleration objective, the LP certificate at the same jerk bound;
:meth:`OptimalReport.format` prints it, :meth:`OptimalReport.to_dict` goes into
``summary.json`` under ``"optimal"``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..checks import CheckReport
from ..design import GenevaDesign
from ..number_format import fmt_number, unit_text
from ..program import CombinedProgram, MotionProgram
from .bound import PeakAccelerationBound, classic_extremum, peak_acceleration_bound
from .junction import (
    JunctionResult,
    OptimalSynthesis,
    TradeoffCurve,
    classic_reference_values,
    objective_value,
    tradeoff_curve,
)
from .law import SplineLaw, from_polynomial
from .synthesis import OptimalOptions, law_peaks


@dataclass(frozen=True)
class LawColumn:
    """One column of the comparison: exact peaks and entry/exit values of a motion law.

    Parameters
    ----------
    label : str
        ``"classic"``, ``"septic"`` or ``"optimised"``.
    program : MotionProgram
        The law's motion program.
    peaks : dict of str to float
        ``peak_velocity`` [rad/rad], ``peak_accel`` [rad/rad^2], ``peak_jerk`` [rad/rad^3],
        ``rms_accel`` [rad/rad^2] over the engagement (:func:`.synthesis.law_peaks`).
    eps2_entry_rad_s2 : float
        Acceleration jump at entry (the dwell has 0). [rad/s^2]
    eps2_exit_rad_s2 : float
        Acceleration jump at exit. [rad/s^2]
    pressure_angle_deg : float
        The slot's largest pressure angle (its check's value). [deg]
    checks_passed : bool
        The slot passes its checks.
    """

    label: str
    program: MotionProgram
    peaks: dict[str, float]  #: peak_velocity/peak_accel/peak_jerk/rms_accel [rad/rad^k]
    eps2_entry_rad_s2: float  #: acceleration jump at entry (the dwell has 0) [rad/s^2]
    eps2_exit_rad_s2: float  #: acceleration jump at exit [rad/s^2]
    pressure_angle_deg: float
    checks_passed: bool

    @property
    def design(self) -> GenevaDesign:
        """The design of the column's program."""
        return self.program.design

    @property
    def omega1(self) -> float:
        """The design's crank speed. [rad/s]"""
        return self.design.omega1

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready column: the peaks at the design's crank speed (SI), pressure angle [deg],
        checks.

        Returns
        -------
        dict
            ``junction_angle_deg``, ``omega2_max_rad_s``, ``eps2_max_rad_s2``,
            ``jerk_max_rad_s3``, ``eps2_rms_rad_s2``, ``eps2_entry_rad_s2``,
            ``eps2_exit_rad_s2``, ``pressure_angle_deg``, ``checks_passed``.
        """
        w = self.omega1
        return {"junction_angle_deg": self.design.junction_angle_deg,
                "omega2_max_rad_s": self.peaks["peak_velocity"] * w,
                "eps2_max_rad_s2": self.peaks["peak_accel"] * w**2,
                "jerk_max_rad_s3": self.peaks["peak_jerk"] * w**3,
                "eps2_rms_rad_s2": self.peaks["rms_accel"] * w**2,
                "eps2_entry_rad_s2": self.eps2_entry_rad_s2,
                "eps2_exit_rad_s2": self.eps2_exit_rad_s2,
                "pressure_angle_deg": self.pressure_angle_deg,
                "checks_passed": self.checks_passed}


def _column(label: str, program: MotionProgram, checks: CheckReport) -> LawColumn:
    design = program.design
    ends = program.derivatives(np.array([-design.alpha0, design.alpha0]))[2] * design.omega1**2
    law = getattr(program, "law", None)
    if law is None:
        a0 = design.alpha0
        peaks = {"peak_velocity": classic_extremum(design, 1, -a0, a0),
                 "peak_accel": classic_extremum(design, 2, -a0, a0),
                 "peak_jerk": classic_extremum(design, 3, -a0, a0),
                 "rms_accel": classic_reference_values(design)["rms_accel"]}
    else:
        peaks = law_peaks(law if isinstance(law, SplineLaw) else from_polynomial(law), design)
    return LawColumn(label, program, peaks, float(ends[0]), float(ends[1]),
                     checks["pressure_angle"].value, checks.passed)


@dataclass(frozen=True)
class OptimalReport:
    """The optimised law beside the classic and the septic, with its certificate.

    Parameters
    ----------
    options : OptimalOptions
        What was optimised.
    law : SplineLaw
        The optimised law.
    design : GenevaDesign
        The optimised design (its junction angle may be optimised).
    columns : tuple of LawColumn
        Classic, septic, optimised.
    checks : CheckReport
        The slot checks of the optimised slot.
    objective : float
        Normalised objective of the optimised law (classic = 1). [-]
    septic_objective : float
        The same for the paper's septic. [-]
    bound : PeakAccelerationBound or None
        The LP certificate (a peak-acceleration objective), else None.
    junction : JunctionResult or None
        The junction-angle search, if it was searched.
    curve : TradeoffCurve or None
        The trade-off curve over the junction angle, if computed.
    """

    options: OptimalOptions
    law: SplineLaw
    design: GenevaDesign  #: the optimised design (its junction angle may be optimised)
    columns: tuple[LawColumn, LawColumn, LawColumn]  #: classic, septic, optimised
    checks: CheckReport  #: of the optimised slot
    objective: float  #: normalised objective of the optimised law (classic = 1) [-]
    septic_objective: float
    bound: PeakAccelerationBound | None
    junction: JunctionResult | None
    curve: TradeoffCurve | None

    @property
    def passed(self) -> bool:
        """True when the optimised slot passes its checks and the law its boundary conditions."""
        return self.checks.passed and self.law.satisfies_conditions

    @property
    def program(self) -> MotionProgram:
        """The optimised law's combined motion program."""
        return self.columns[2].program

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready report: options, law, objectives, comparison, checks, searches.

        Returns
        -------
        dict
            ``options``, ``law``, ``objective_normalised``, ``septic_objective_normalised``,
            ``comparison`` (per column label), ``checks``, ``bound``, ``junction_search``,
            ``tradeoff_curve`` (None where absent) and ``passed``.
        """
        out: dict[str, Any] = {
            "options": self.options.to_dict(),
            "law": self.law.to_dict(),
            "objective_normalised": self.objective,
            "septic_objective_normalised": self.septic_objective,
            "comparison": {c.label: c.to_dict() for c in self.columns},
            "checks": self.checks.to_dict(),
            "bound": None if self.bound is None else self.bound.to_dict(),
            "junction_search": None if self.junction is None else self.junction.to_dict(),
            "tradeoff_curve": None if self.curve is None else self.curve.to_dict(),
            "passed": self.passed,
        }
        return out

    def format(self) -> str:
        """The plain-text comparison (:func:`format_comparison`).

        Returns
        -------
        str
            The side-by-side table and the certificate.
        """
        return format_comparison(self)


def format_comparison(rep: OptimalReport) -> str:
    """The side-by-side table (SI units at the design's crank speed) and the certificate.

    Parameters
    ----------
    rep : OptimalReport
        The comparison.

    Returns
    -------
    str
        The law's description, the table of the three columns with the optimised/classic
        ratio, the objectives, the certificate if any, and the failed checks if any.
    """
    law, o = rep.law, rep.options
    shape = ("single polynomial (Bernstein basis in u)" if law.is_polynomial else
             f"spline of {law.n_pieces} pieces (C{law.degree - 1})")
    lines = [f"optimised law: {shape}, degree {law.degree}, objective {o.label}"
             + ("" if o.jerk_limit is None else f", |jerk| <= {o.jerk_limit:g}x classic peak")
             + f"; {law.info.get('solver', '')}, {law.info.get('exchanges', 0)} exchanges, "
             f"{law.info.get('free_coefficients', 0)} free coefficients"]
    if rep.junction is not None:
        lo, hi = rep.junction.bounds_deg
        lines.append(f"  junction angle optimised in [{lo:g}, {hi:g}] deg: alpha_p = "
                     f"{rep.design.junction_angle_deg:.3f} deg ({rep.junction.evaluations} "
                     "evaluations)")
    if law.is_polynomial:
        lines.append("  " + ", ".join(f"C{k} = {c:.6g}" for k, c in enumerate(law.coefficients)
                                      if k > law.entry_order or k == 0))
    lines.append(f"  boundary conditions: largest scaled residual {law.max_residual:.2e} "
                 + ("(all hold)" if law.satisfies_conditions else "VIOLATED"))
    lines.append("")
    lines.append(f"{'side by side':<30}" + "".join(f"{c.label:>14}" for c in rep.columns)
                 + f"{'opt/classic':>13}")
    # (label, field, unit shown, factor from the field's unit): rates in degrees as Table 2
    deg = math.degrees(1.0)
    rows = [("omega2 max", "omega2_max_rad_s", "deg/s", deg),
            ("eps2 max", "eps2_max_rad_s2", "deg/s^2", deg),
            ("jerk max", "jerk_max_rad_s3", "deg/s^3", deg),
            ("eps2 rms", "eps2_rms_rad_s2", "deg/s^2", deg),
            ("eps2 jump at entry", "eps2_entry_rad_s2", "deg/s^2", deg),
            ("eps2 jump at exit", "eps2_exit_rad_s2", "deg/s^2", deg),
            ("pressure angle", "pressure_angle_deg", "deg", 1.0),
            ("junction angle", "junction_angle_deg", "deg", 1.0)]
    dicts = [c.to_dict() for c in rep.columns]
    for label, key, unit, factor in rows:
        vals = [dd[key] for dd in dicts]
        ratio = f"{vals[2] / vals[0]:13.4f}" if vals[0] else f"{'-':>13}"
        lines.append(f"  {label + ' [' + unit_text(unit) + ']':<28}"
                     + "".join(f"{fmt_number(None if v is None else v * factor, digits=5):>14}"
                             for v in vals) + ratio)
    lines.append(f"  {'checks':<28}" + "".join(
        f"{'PASS' if c.checks_passed else 'FAIL':>14}" for c in rep.columns))
    lines.append(f"  objective {o.label} (classic = 1): septic {rep.septic_objective:.4f}, "
                 f"optimised {rep.objective:.4f}")
    if rep.bound is not None:
        b = rep.bound
        ach = rep.columns[2].peaks["peak_accel"]
        lines.append("  certificate: " + b.format())
        lines.append(f"  achieved {ach / b.classic_peak_accel:.4f}x classic = "
                     f"{100 * (ach / b.lower - 1):.2f} % above the bound")
    if not rep.checks.passed:
        lines.append("")
        lines.append(rep.checks.format().replace("(combined slot)", "(optimised slot)"))
    return "\n".join(lines)


def compare_laws(options: OptimalOptions, optimum: OptimalSynthesis,
                 programs: Mapping[str, MotionProgram], checks: Mapping[str, CheckReport], *,
                 curve: bool = True, certificate: bool = True) -> OptimalReport:
    """Classic, septic and optimised side by side: ``programs`` and ``checks`` hold the
    ``"classic"``, ``"septic"`` and ``"optimised"`` motion programs of one design and their
    slot checks (the pipeline's, :meth:`genevakit.Geneva.optimal`); ``curve``: the trade-off
    curve over the junction angle when it was searched; ``certificate``: the LP lower bound of
    a peak-acceleration objective at the same jerk bound.

    Parameters
    ----------
    options : OptimalOptions
        What was optimised.
    optimum : OptimalSynthesis
        The optimised law (and junction search) (:func:`.junction.synthesize_optimal`).
    programs : Mapping[str, MotionProgram]
        The ``"classic"``, ``"septic"`` and ``"optimised"`` motion programs; the septic's
        must be a :class:`~genevakit.program.CombinedProgram`.
    checks : Mapping[str, CheckReport]
        Their slot checks, by the same keys.
    curve : bool, optional
        Compute the trade-off curve when the junction angle was searched (default True).
    certificate : bool, optional
        Compute the LP lower bound for a peak-acceleration objective (default True).

    Returns
    -------
    OptimalReport
        The three columns, objectives, certificate and searches.

    Raises
    ------
    TypeError
        If the septic's program is not a combined motion program.
    """
    design = programs["septic"].design  # as given (the optimised one may move alpha_p)
    law, opt_design = optimum.law, optimum.design
    junction = optimum.junction
    tcurve = None
    if junction is not None and curve:
        tcurve = tradeoff_curve(design, options, lo_deg=junction.bounds_deg[0],
                                hi_deg=junction.bounds_deg[1])
    cols = (_column("classic", programs["classic"], checks["classic"]),
            _column("septic", programs["septic"], checks["septic"]),
            _column("optimised", programs["optimised"], checks["optimised"]))
    refs = classic_reference_values(design)
    bound = None
    if certificate and "peak_acceleration" in options.weights:
        jl = None if options.jerk_limit is None else options.jerk_limit * refs["peak_jerk"]
        bound = peak_acceleration_bound(opt_design, jl)
    septic = programs["septic"]
    if not isinstance(septic, CombinedProgram):
        raise TypeError(f"the septic's combined motion program, got {septic!r}")
    return OptimalReport(options, law, opt_design, cols, checks["optimised"],
                         objective_value(law, opt_design, options, refs),
                         objective_value(from_polynomial(septic.law), design, options, refs),
                         bound, junction, tcurve)

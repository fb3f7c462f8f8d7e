"""The design summary: everything ``genevakit design`` reports, as one named result.

The classic and the combined motion programs of a design (the combined one of the design's
law), the synthesis (solved, and given coefficients if any), the peaks of speed,
acceleration and jerk, the entry/exit accelerations, the checks of both slots and the
design's verdict (:meth:`genevakit.Geneva.summary` builds it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from .checks import CheckReport
from .design import GenevaDesign
from .design_file import SynthesisOptions
from .number_format import fmt_number, unit_text
from .peaks import MotionPeaks
from .program import ClassicProgram, CombinedProgram
from .synthesis import PolynomialLaw
from .verdict import Verdict

#: The peaks the design report prints: label, the MotionPeaks field [rad/s^k], the unit shown
#: (the value converted to degrees, as the motion CSV and Table 2 give it).
PEAK_ROWS = (("omega2 max", "omega2_max_rad_s", "deg/s"),
             ("eps2 max", "eps2_max_rad_s2", "deg/s^2"),
             ("jerk max", "jerk_max_rad_s3", "deg/s^3"),
             ("eps2 at entry", "eps2_entry_rad_s2", "deg/s^2"),
             ("eps2 at exit", "eps2_exit_rad_s2", "deg/s^2"),
             ("omega2 at entry", "omega2_entry_rad_s", "deg/s"))


@dataclass(frozen=True, repr=False)
class DesignSummary:
    """The whole design report of :meth:`genevakit.Geneva.summary`.

    Parameters
    ----------
    design : GenevaDesign
        The design (mm, deg, rpm as given in the design file).
    options : SynthesisOptions
        The [synthesis] options of the design file.
    law_name : str
        The combined slot's law: "solved", "given" or "optimal".
    law : PolynomialLaw
        The solved polynomial of the boundary conditions.
    given_law : PolynomialLaw or None
        The law of the file's [synthesis] coefficients, None if none are given.
    classic : ClassicProgram
        The classic (radial slot) motion program.
    combined : CombinedProgram
        The combined motion program of the design's law.
    peaks : tuple of MotionPeaks
        The peaks of the classic and the combined program, in that order (SI).
    checks : tuple of CheckReport
        The checks of the classic and the combined slot, in that order.
    verdict : Verdict
        The verdict of the combined slot.
    """

    design: GenevaDesign
    options: SynthesisOptions
    law_name: str  #: the combined slot's law: "solved", "given" or "optimal"
    law: PolynomialLaw  #: the solved polynomial of the boundary conditions
    given_law: PolynomialLaw | None
    classic: ClassicProgram
    combined: CombinedProgram  #: of the design's law
    peaks: tuple[MotionPeaks, MotionPeaks]  #: classic, combined
    checks: tuple[CheckReport, CheckReport]  #: classic, combined
    verdict: Verdict  #: of the combined slot

    def _repr_html_(self) -> str:
        from .notebook import result_html

        return result_html(self)

    def __repr__(self) -> str:
        return (f"DesignSummary(z = {self.design.slots}, combined "
                f"{'PASSES' if self.passed else 'FAILS'}; format() for the report)")

    @property
    def passed(self) -> bool:
        """The design's verdict (:attr:`verdict`): the combined slot passes its checks."""
        return self.verdict.passed

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready report: design, options, laws, peaks, checks and verdict of both slots.

        Returns
        -------
        dict
            Keys "design", "synthesis_options", "law", "synthesis", "given_coefficients"
            (None without given coefficients), "peaks" and "checks" (each keyed by slot
            kind), "verdict" and "passed".
        """
        return {
            "design": self.design.to_dict(),
            "synthesis_options": self.options.to_dict(),
            "law": self.law_name,
            "synthesis": self.law.to_dict(),
            "given_coefficients": None if self.given_law is None else self.given_law.to_dict(),
            "peaks": {p.kind: p.to_dict() for p in self.peaks},
            "checks": {c.kind: c.to_dict() for c in self.checks},
            "verdict": self.verdict.to_dict(),
            "passed": self.passed,
        }

    def format(self) -> str:
        """The plain-text design report (mm, deg, rpm, s; the peaks in deg/s, deg/s², deg/s³).

        Returns
        -------
        str
            The report, lines separated by newlines (no trailing newline).
        """
        d = self.design
        lines = [
            f"Geneva design: z = {d.slots}, a = {d.center_distance_mm:g} mm, "
            f"b = {d.crank_radius_mm:.4f} mm (a sin(pi/z) = {d.standard_crank_radius_mm:.4f} mm), "
            f"r = {d.pin_radius_mm:g} mm, e = {d.clearance_mm:g} mm",
            f"  alpha0 = {d.alpha0_deg:g} deg, beta0 = {d.beta0_deg:g} deg, "
            f"alpha_p = {d.junction_angle_deg:g} deg, n1 = {d.crank_speed_rpm:g} rpm, "
            f"lambda = {d.lam:.5f}",
            f"  index time {d.engagement_time_s:.4g} s of a {d.cycle_time_s:.4g} s cycle; "
            f"pin radius at entry {d.entry_radius_mm:.3f} mm, at bottom "
            f"{d.bottom_radius_mm:.3f} mm; wheel outer radius {d.outer_radius_mm:.3f} mm",
        ]
        if d.compensated:
            lines.append(
                f"  clearance-compensated entry: gap {d.entry_gap_mm:g} mm between pin and "
                f"driving flank at the mouth (e/2 = {0.5 * d.clearance_mm:g} mm), blended C4 "
                f"to e/2 at the junction (combined slot only; checks entry_gap, "
                f"contact_motion)")
        lines += [f"  note: {n}" for n in d.notes]
        lines.append("")
        lines.append(_format_law(self.law, "solved"))
        if self.given_law is not None:
            lines.append(_format_law(self.given_law, "given"))
        lines.append(f"combined slot: the {self.law_name} law"
                     + (" (the optimised law below)" if self.law_name == "optimal" else ""))
        lines.append("")
        lines.append(f"{'peaks':<28}{'classic':>12}{'combined':>12}{'ratio':>9}")
        for label, key, unit in PEAK_ROWS:
            c, m = getattr(self.peaks[0], key), getattr(self.peaks[1], key)
            ratio = "-" if c == 0 else (
                f"{m / c:.3f}" if abs(m / c) < 1e4 else f"{m / c:.2e}")  # fits its column
            c, m = (math.degrees(v) for v in (c, m))  # rad/s^k -> deg/s^k
            lines.append(f"  {label + ' [' + unit_text(unit) + ']':<26}{fmt_number(c):>12}"
                         f"{fmt_number(m):>12}{ratio:>9}")
        lines.append("")
        lines.append(self.checks[1].format())
        lines.append(self.checks[0].format())
        lines.append("")
        lines.append(self.verdict.headline())
        return "\n".join(lines)


def _format_law(law: PolynomialLaw, label: str) -> str:
    head = (f"{label} polynomial, degree {law.degree} (entry order {law.entry_order}, junction "
            f"order {law.junction_order}), alpha in rad")
    coeffs = "  " + ", ".join(f"C{k} = {c:.6g}" for k, c in enumerate(law.coefficients)
                              if k > law.entry_order or k == 0)
    res = "  residuals: " + ", ".join(
        f"{r.where[0]}{r.order} {r.residual:+.2e}" for r in law.residuals)
    miss_deg = np.degrees(law.residuals[law.entry_order + 1].residual)  # junction, order 0
    worst = max(law.residuals, key=lambda r: r.designer_residual)
    verdict = ("  all boundary conditions hold" if law.satisfies_conditions else
               f"  boundary conditions VIOLATED: largest residual {law.max_residual:.4g} "
               f"scaled by its terms, {worst.designer_residual:.4g} of the classic size "
               f"({worst.where} beta^({worst.order}) off by {worst.residual:+.4g} rad/rad^"
               f"{worst.order}; junction beta off by {miss_deg:+.4f} deg)")
    cond = "" if not np.isfinite(law.condition_number) else (
        f"; condition number of the scaled system {law.condition_number:.3g}")
    return "\n".join([head + cond + ":", coeffs, res, verdict])

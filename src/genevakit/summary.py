"""The design summary: everything ``genevakit design`` reports, as one named result.

Builds the classic and the combined motion programs of a design, the synthesis (solved, and
given coefficients if any), the peaks of speed, acceleration and jerk, the entry/exit
accelerations, and the checks of both slots.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .checks import CheckReport
from .design import GenevaDesign
from .design_file import SynthesisOptions
from .program import ClassicProgram, CombinedProgram, MotionProgram
from .synthesis import PolynomialLaw

#: Crank-angle samples over the engagement on which the peaks are bracketed (the junctions
#: and the ends included exactly), the local maxima of each quantity refined, and the points
#: of each of the two refinements of a bracket (its width shrinks by 32 each time: the
#: spacing ends at 1/1024 of the grid's, 1e-6 rad, where a smooth peak is off by ~1e-11 of
#: itself; the 20001 plain samples of before were off by ~5e-9).
PEAK_SAMPLES = 1441
#: ... and on each curved section of a combined program, however short (its law's
#: derivatives, large on a short section, have a few extrema there)
PEAK_SECTION_SAMPLES = 161
PEAK_CANDIDATES = 3
PEAK_REFINE_POINTS = 65


@dataclass(frozen=True)
class MotionPeaks:
    """Peak magnitudes over the engagement and entry/exit values of one motion program."""

    kind: str
    omega2_max_rad_s: float
    eps2_max_rad_s2: float
    jerk_max_rad_s3: float
    eps2_entry_rad_s2: float  #: just after entry (alpha = -alpha0)
    eps2_exit_rad_s2: float  #: just before exit (alpha = +alpha0)
    omega2_entry_rad_s: float

    def to_dict(self) -> dict[str, Any]:
        return dict(self.__dict__)


def motion_peaks(program: MotionProgram, n: int = PEAK_SAMPLES) -> MotionPeaks:
    """Peaks of |omega2|, |eps2| and |jerk| over the engagement, searched: n crank angles
    (the ends and the junctions among them) and PEAK_SECTION_SAMPLES on each curved section,
    then for each quantity its PEAK_CANDIDATES largest local maxima refined twice on
    PEAK_REFINE_POINTS points of their bracket (the neighbouring samples). The values are
    those of the program at points evaluated, so never above the true peak."""
    d = program.design
    grids = [np.linspace(-d.alpha0, d.alpha0, n), np.array([-d.alpha_p, d.alpha_p])]
    if program.curved:
        section = np.linspace(d.alpha_p, d.alpha0, PEAK_SECTION_SAMPLES)
        grids += [section, -section]
    al = np.unique(np.concatenate(grids))
    der = program.derivatives(al)
    orders = np.array([1, 2, 3])
    mag = np.abs(der[orders])
    best = mag.max(axis=1)
    # every quantity's largest local maxima (ends included) and their brackets
    padded = np.pad(mag, ((0, 0), (1, 1)), constant_values=-np.inf)
    local = (padded[:, 1:-1] >= padded[:, :-2]) & (padded[:, 1:-1] >= padded[:, 2:])
    ranked = np.argsort(np.where(local, -mag, np.inf), axis=1)[:, :PEAK_CANDIDATES]
    lo = al[np.maximum(ranked - 1, 0)]  # (quantity, candidate)
    hi = al[np.minimum(ranked + 1, al.size - 1)]
    u = np.linspace(0.0, 1.0, PEAK_REFINE_POINTS)
    for _ in range(2):  # all brackets of all quantities in one evaluation
        x = lo[..., None] + (hi - lo)[..., None] * u  # (quantity, candidate, point)
        v = np.abs(program.derivatives(x.ravel())[orders]).reshape(3, *x.shape)
        v = v[np.arange(3), np.arange(3)]  # each quantity on its own brackets
        best = np.maximum(best, v.max(axis=(1, 2)))
        centre = np.take_along_axis(x, v.argmax(axis=2)[..., None], axis=2)[..., 0]
        step = (hi - lo) / (PEAK_REFINE_POINTS - 1)
        lo, hi = np.maximum(centre - step, lo), np.minimum(centre + step, hi)
    w = d.omega1 ** orders * best
    return MotionPeaks(
        program.kind, float(w[0]), float(w[1]), float(w[2]),
        float(der[2, 0] * d.omega1**2), float(der[2, -1] * d.omega1**2),
        float(der[1, 0] * d.omega1),
    )


@dataclass(frozen=True, repr=False)
class DesignSummary:
    """The whole design report of :func:`summarize`."""

    design: GenevaDesign
    options: SynthesisOptions
    law: PolynomialLaw
    given_law: PolynomialLaw | None
    classic: ClassicProgram
    combined: CombinedProgram
    peaks: tuple[MotionPeaks, MotionPeaks]  #: classic, combined
    checks: tuple[CheckReport, CheckReport]  #: classic, combined

    def __repr__(self) -> str:
        return (f"DesignSummary(z = {self.design.slots}, combined "
                f"{'PASSES' if self.passed else 'FAILS'}; format() for the report)")

    @property
    def passed(self) -> bool:
        """The combined design passes all its checks and its synthesis is valid."""
        return self.checks[1].passed and self.law.satisfies_conditions

    def to_dict(self) -> dict[str, Any]:
        return {
            "design": self.design.to_dict(),
            "synthesis_options": self.options.to_dict(),
            "synthesis": self.law.to_dict(),
            "given_coefficients": None if self.given_law is None else self.given_law.to_dict(),
            "peaks": {p.kind: p.to_dict() for p in self.peaks},
            "checks": {c.kind: c.to_dict() for c in self.checks},
            "passed": self.passed,
        }

    def format(self) -> str:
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
        lines.append("")
        lines.append(f"{'peaks':<26}{'classic':>14}{'combined':>14}{'ratio':>9}")
        rows = [("omega2 max [rad/s]", "omega2_max_rad_s"),
                ("eps2 max [rad/s^2]", "eps2_max_rad_s2"),
                ("jerk max [rad/s^3]", "jerk_max_rad_s3"),
                ("eps2 at entry [rad/s^2]", "eps2_entry_rad_s2"),
                ("eps2 at exit [rad/s^2]", "eps2_exit_rad_s2"),
                ("omega2 at entry [rad/s]", "omega2_entry_rad_s")]
        for label, key in rows:
            c, m = getattr(self.peaks[0], key), getattr(self.peaks[1], key)
            ratio = f"{'-':>9}" if c == 0 else (
                f"{m / c:9.3f}" if abs(m / c) < 1e4 else f"{m / c:9.2e}")  # fits its column
            lines.append(f"  {label:<24}{c:14.6g}{m:14.6g}{ratio}")
        lines.append("")
        lines.append(self.checks[1].format())
        lines.append(self.checks[0].format())
        lines.append("")
        lines.append("design " + ("PASSES" if self.passed else "FAILS") + " its checks (combined)")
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


def summarize(design: GenevaDesign, options: SynthesisOptions | None = None) -> DesignSummary:
    """Synthesise and check a design (classic and combined): :meth:`genevakit.Geneva.summary`."""
    from .geneva import Geneva

    opts = SynthesisOptions() if options is None else options
    tables = {"synthesis": {k: v for k, v in opts.to_dict().items() if v is not None}}
    return Geneva.from_design(design, **tables).summary()

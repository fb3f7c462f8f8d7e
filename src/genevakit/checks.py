"""The designer's checks of a slot: each a value, a limit and a pass/fail.

- ``index_pitch``: the wheel turns exactly one slot pitch per index, 2 beta0 = 360/z (to
  round-off, :data:`PITCH_TOLERANCE` of the pitch); else after one index the next slot is not
  where the pin enters and the locking disc meets the wheel between its locking arcs. Value:
  |2 beta0 - 360/z|; both angles are in the details. [deg]
- ``entry_position``, ``entry_speed``, ``entry_acceleration``: at entry and exit the wheel angle
  equals the dwell angle -+beta0 and the wheel speed and acceleration vanish. A classic slot
  fails the last (the acceleration jumps: the paper's "flexible impact"), and the first two
  too when b differs from a sin(pi/z) (a position and a speed jump).
- ``entry_path_side``: the entry path stays on the driving (+y) side of the slot axis over the
  whole curved section, so the pin never cuts into the far flank (docs/paper.md, "One slot, two
  paths"). Value: the smallest lateral offset of the pin centre from the axis. [mm]
- ``far_flank_clearance``: the smallest gap between the pin and the far (-y) flank while it
  drives on the +y flank; at least e/2. [mm]
- ``own_flank_clearance``: the smallest gap between the pin, anywhere on its path, and the
  flank it drives on; e/2 where the flank is a clean offset, less where another part of the
  path comes nearer than its own foot point (a global undercut that the local curvature check
  cannot see, e.g. a very short curved section with a lateral jog). [mm]
- ``pressure_angle``: the largest angle between the contact normal and the wheel's
  circumferential direction at the pin centre, over the engagement. [deg]
- ``curvature``: the smallest radius of curvature of the theoretical contour on the flank side
  (concave towards the flank) against the offset r + e/2: a smaller radius makes a cusp and
  undercuts the flank. [mm]
- ``monotonic``: the smallest beta' over the engagement (except the entry/exit points, where it
  is held 0); the wheel must never turn back. [rad/rad]
- ``junction_continuity``: the largest jump of beta^(k), k <= junction order, at alpha = +-alpha_p,
  scaled like the boundary residuals; the absolute jumps of all orders up to 4 are in the
  details (those above the junction order without a limit).
- ``boundary_residuals``: the largest residual of the synthesis boundary conditions, scaled
  by max(1, |target|, size of the polynomial's terms).
- ``mouth_flare``: the largest lateral opening of a flank beyond the straight slot width [mm];
  it fails if the flank ever pinches the slot below its straight width 2r + e (the narrowest
  opening is in the details).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from . import classic
from .contour import SlotContours, entry_path_side, flank_path, slot_contours
from .distance import points_to_polyline
from .errors import ParameterError
from .number_format import check_limit, check_tolerance, check_zero, fmt_number, unit_text
from .program import CombinedProgram, MotionProgram
from .synthesis import DESIGNER_TOLERANCE, RESIDUAL_TOLERANCE, designer_scales
from .units import MM_PER_M

#: Default limit of the pressure angle. [deg] (a common cam-design limit for a driven follower)
PRESSURE_ANGLE_LIMIT_DEG = 30.0
#: Tolerance of the continuity and side checks, relative to the quantities involved. [-]
CONTINUITY_TOLERANCE = 1e-9
#: Contour samples, mouth to slot bottom, of the checks.
CHECK_SAMPLES = 1441
#: Largest |2 beta0 - 360/z| of ``index_pitch``, as a fraction of the pitch: round-off of a
#: typed angle, nothing a machine would notice. [-]
PITCH_TOLERANCE = 1e-9

#: Every slot check, in the order of a report, with its unit (flat records name their columns
#: from these: :func:`check_names`).
CHECK_UNITS: Mapping[str, str] = {
    "index_pitch": "deg",
    "entry_position": "deg", "entry_speed": "rad/rad", "entry_acceleration": "rad/rad^2",
    "entry_path_side": "mm", "far_flank_clearance": "mm", "own_flank_clearance": "mm",
    "entry_gap": "mm", "entry_gap_continuity": "scaled", "contact_motion": "ratio",
    "pressure_angle": "deg", "curvature": "mm", "monotonic": "rad/rad",
    "junction_continuity": "scaled", "boundary_residuals": "scaled", "mouth_flare": "mm",
}
#: Checks of the combined slot only: its law at the junction, and a compensated entry's.
COMBINED_CHECKS = ("junction_continuity", "boundary_residuals")
COMPENSATED_CHECKS = ("entry_gap", "entry_gap_continuity", "contact_motion")


def check_names(kind: str, compensated: bool = False) -> tuple[str, ...]:
    """The checks :func:`run_checks` reports for a slot of ``kind`` ("classic" or
    "combined"; ``compensated``: a clearance-compensated combined entry), in order.

    Parameters
    ----------
    kind : str
        The slot: "classic" or "combined".
    compensated : bool, optional
        Whether the combined slot's entry is clearance-compensated (adds
        :data:`COMPENSATED_CHECKS`; ignored for "classic"). Default False.

    Returns
    -------
    tuple of str
        The check names, in the order of :data:`CHECK_UNITS`.
    """
    skip = set() if kind == "combined" else set(COMBINED_CHECKS)
    if not (compensated and kind == "combined"):
        skip |= set(COMPENSATED_CHECKS)
    return tuple(name for name in CHECK_UNITS if name not in skip)


@dataclass(frozen=True)
class CheckResult:
    """One check: ``value`` compared against ``limit`` (``relation`` says how).

    Shared by the slot checks here and the drawing checks of :mod:`genevakit.cad.checks`;
    ``details`` holds supporting values (e.g. where the extreme occurs).

    Parameters
    ----------
    name : str
        The check's name (e.g. "pressure_angle").
    value : float
        The checked value, in ``unit``.
    unit : str
        The unit of ``value`` and ``limit`` (e.g. "mm", "deg", "rad/rad"; "scaled" or
        "ratio" for dimensionless ones).
    limit : float
        The limit, in ``unit``.
    relation : str
        ">=" (``value`` must be at least ``limit``) or "<=" (at most).
    passed : bool
        Whether the check passes.
    description : str, optional
        What the check means, one line. Default "".
    details : dict, optional
        Supporting values (e.g. where the extreme occurs), keys carrying their units.
        Default empty.
    decisive_margin : float or None, optional
        The margin when the pass is not decided by the value (e.g. ``mouth_flare``), in
        ``unit``. Default None: the margin is the value's distance from the limit.
    """

    name: str
    value: float
    unit: str
    limit: float
    relation: str  #: ">=" or "<="
    passed: bool
    description: str = ""
    details: dict[str, Any] = field(default_factory=dict)
    #: the margin when the pass is not decided by the value (e.g. ``mouth_flare``) [unit]
    decisive_margin: float | None = None

    @property
    def margin(self) -> float:
        """How far the check is inside its limit (negative: outside), in ``unit``: the value's
        distance from the limit, or what decides a check whose pass is not the value's."""
        if self.decisive_margin is not None:
            return self.decisive_margin
        return self.value - self.limit if self.relation == ">=" else self.limit - self.value

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready copy of the result (value, limit in ``unit``; ``details`` when set).

        Returns
        -------
        dict
            Keys "name", "value", "unit", "limit", "relation", "passed", "description",
            and "details" when set.
        """
        return {"name": self.name, "value": self.value, "unit": self.unit, "limit": self.limit,
                "relation": self.relation, "passed": self.passed,
                "description": self.description, **({"details": self.details}
                                                    if self.details else {})}


@dataclass(frozen=True, repr=False)
class CheckReport:
    """All checks of one slot design, or of one drawing (:func:`genevakit.cad.run_checks`).

    ``traces`` holds the sampled data behind the checks (e.g. the interference gaps over a
    crank revolution; not in the repr, summarised by ``to_dict`` where a trace has its own
    ``to_dict``); ``title`` names the report in ``format`` (default "<kind> slot").

    Parameters
    ----------
    kind : str
        The slot: "classic" or "combined".
    checks : tuple of CheckResult
        The checks, in report order.
    title : str, optional
        The report's name in :meth:`format`. Default "": "<kind> slot".
    traces : Mapping, optional
        Sampled data behind the checks, by name. Default empty.
    """

    kind: str  #: "classic" or "combined"
    checks: tuple[CheckResult, ...]
    title: str = ""
    traces: Mapping[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def _repr_html_(self) -> str:
        from .notebook import result_html

        return result_html(self)

    @property
    def passed(self) -> bool:
        """True when every check passes."""
        return all(c.passed for c in self.checks)

    def __repr__(self) -> str:
        failed = [c.name for c in self.checks if not c.passed]
        verdict = "all pass" if not failed else "FAIL: " + ", ".join(failed)
        return f"CheckReport({self.kind}, {len(self.checks)} checks, {verdict})"

    def to_frame(self) -> Any:
        """One row per check (name, value, unit, limit, relation, margin, passed).

        Returns
        -------
        pandas.DataFrame
            The columns of :meth:`CheckResult.to_dict` without "details", plus "margin"
            (in each row's unit).
        """
        import pandas as pd

        return pd.DataFrame([{**{k: v for k, v in c.to_dict().items() if k != "details"},
                              "margin": c.margin} for c in self.checks])

    @property
    def results(self) -> tuple[CheckResult, ...]:
        """The checks (the name the drawing checks used)."""
        return self.checks

    def __getitem__(self, name: str) -> CheckResult:
        for c in self.checks:
            if c.name == name:
                return c
        raise KeyError(name)

    def get(self, name: str) -> CheckResult:
        """The check called ``name`` (KeyError if there is none).

        Parameters
        ----------
        name : str
            The check's name.

        Returns
        -------
        CheckResult
            The first check of that name.

        Raises
        ------
        KeyError
            If the report has no check called ``name``.
        """
        return self[name]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready report: kind, passed, every check, the title if set, trace summaries.

        Returns
        -------
        dict
            Keys "kind", "passed" and "checks" (each as :meth:`CheckResult.to_dict`); "title"
            if set; "traces" (the ``to_dict()`` of each trace that has one) if any.
        """
        out: dict[str, Any] = {"kind": self.kind, "passed": self.passed,
                               "checks": [c.to_dict() for c in self.checks]}
        if self.title:
            out["title"] = self.title
        summaries = {k: v.to_dict() for k, v in self.traces.items() if hasattr(v, "to_dict")}
        if summaries:
            out["traces"] = summaries
        return out

    def format(self) -> str:
        """One line per check, the details of every failing check, and the verdict.

        Returns
        -------
        str
            The report, lines separated by newlines.
        """
        width = max([22, *(len(c.name) for c in self.checks)])
        lines = [f"checks ({self.title or self.kind + ' slot'})"]
        for c in self.checks:
            d = {"value": c.value, "limit": c.limit, "relation": c.relation}
            zero = max(check_tolerance(c.limit) or 0.0, check_zero(c.limit))  # the limit says it
            lines.append(f"  {'PASS' if c.passed else 'FAIL'}  {c.name:<{width}} "
                         f"{fmt_number(c.value, zero=zero):>10} {unit_text(c.unit):<9} "
                         f"(limit {check_limit(d)})  {c.description}")
            if c.details and not c.passed:
                lines.append("        at " + ", ".join(f"{k} = {_brief(v)}"
                                                      for k, v in c.details.items()))
        lines.append("  all checks passed" if self.passed else "  SOME CHECKS FAILED")
        return "\n".join(lines)

    table = format  #: the name the drawing checks used


def _brief(value: Any) -> str:
    return fmt_number(value) if isinstance(value, float) else str(value)


def check(name: str, value: float, unit: str, limit: float, relation: str,
          description: str = "", *, passed: bool | None = None, slack: float = 0.0,
          details: dict[str, Any] | None = None, margin: float | None = None) -> CheckResult:
    """Compare ``value`` with ``limit`` (``relation`` ">=" or "<=", allowing ``slack``);
    ``passed`` overrides the comparison, ``margin`` then says by how much. NaN never
    passes.

    Parameters
    ----------
    name : str
        The check's name.
    value : float
        The checked value, in ``unit``.
    unit : str
        The unit of ``value``, ``limit``, ``slack`` and ``margin``.
    limit : float
        The limit, in ``unit``.
    relation : str
        ">=" or "<=".
    description : str, optional
        What the check means, one line. Default "".
    passed : bool or None, optional
        Overrides the comparison. Default None: ``value`` compared with ``limit``.
    slack : float, optional
        How far beyond ``limit`` still passes, in ``unit``. Default 0.
    details : dict or None, optional
        Supporting values, copied. Default None: none.
    margin : float or None, optional
        The margin when ``passed`` decides, in ``unit``. Default None: the value's distance
        from the limit.

    Returns
    -------
    CheckResult
        The check.

    Raises
    ------
    ValueError
        If ``relation`` is neither ">=" nor "<=".
    """
    if relation not in (">=", "<="):
        raise ValueError(f"relation: got {relation!r}, expected '>=' or '<='")
    if passed is None:
        passed = value >= limit - slack if relation == ">=" else value <= limit + slack
    return CheckResult(name, float(value), unit, float(limit), relation, bool(passed),
                       description, dict(details or {}),
                       None if margin is None else float(margin))


def _check(name: str, value: float, limit: float, relation: str,
           description: str, passed: bool | None = None, margin: float | None = None,
           **details: Any) -> CheckResult:
    """A slot check, its unit from :data:`CHECK_UNITS`."""
    return check(name, value, CHECK_UNITS[name], limit, relation, description, passed=passed,
                 details=details, margin=margin)


def _pin_flank_gaps(path: np.ndarray, flank: np.ndarray,
                    r: float) -> tuple[NDArray[np.float64], float]:
    """Distance from the pin circle (centres ``path``) to a flank polyline at every sample,
    and the largest sagitta of the polyline's chords, which bounds its error. [m]

    Exact nearest-chord distances from every pin-centre sample to the densely sampled flank
    (:func:`genevakit.distance.points_to_polyline`); the flank samples are the design's exact
    contour points.
    """
    dist = points_to_polyline(np.ascontiguousarray(path), np.ascontiguousarray(flank))
    seg = np.diff(flank, axis=1)
    length = np.hypot(seg[0], seg[1])
    turn = np.abs(np.diff(np.unwrap(np.arctan2(seg[1], seg[0]))))
    # sagitta of a chord h on a circle of curvature kappa ~ turn / h: h^2 kappa / 8
    sag = float(np.max(length[1:] * turn / 8.0)) if turn.size else 0.0
    return dist - r, sag


def _gap_check(name: str, gaps: NDArray[np.float64], designed: NDArray[np.float64],
               allowance: float, description: str, **details: Any) -> CheckResult:
    """The gap at every sample against the designed gap there (e/2 on a plain slot): the
    value is the gap where it falls furthest below its design, the limit that design less
    the allowance. [mm]"""
    i = int(np.argmin(gaps - designed))
    return _check(name, gaps[i] * MM_PER_M, (designed[i] - allowance) * MM_PER_M, ">=",
                  description, **details)


def min_wheel_speed(program: MotionProgram) -> tuple[float, float]:
    """The true smallest beta' over the engagement and where: (beta' [rad/rad], alpha [rad]).

    Not sampled: on the straight middle (the whole engagement of a classic slot) the classic
    beta' = lam (cos alpha - lam) / (1 - 2 lam cos alpha + lam^2) falls monotonically with
    |alpha| (beta'' = -lam (1 - lam^2) sin alpha / (...)^2), so its minimum is at the section's
    end; on a curved section beta' = P'(u) / L of the law's polynomial P in u = (alpha +
    alpha0) / L, whose minimum over [0, 1] is at an end or at a real root of P'' (the exit
    section mirrors the entry: beta'(alpha) = P'(u(-alpha)) / L); a spline law piece by piece,
    in each piece's local variable (:meth:`genevakit.synthesis.CurvedLaw.pieces`).

    Parameters
    ----------
    program : MotionProgram
        The motion program (classic or combined).

    Returns
    -------
    tuple of float
        ``(beta'_min, alpha)``: the smallest d beta / d alpha [rad/rad] and the crank angle
        where it occurs [rad] (NaN speed if the law overflows there).
    """
    d = program.design
    from numpy.polynomial import polynomial as npoly

    straight_end = d.alpha_p if isinstance(program, CombinedProgram) and program.curved \
        else d.alpha0
    best = (float(classic.beta_derivatives(np.array([straight_end]), d.lam, 1)[1, 0]),
            straight_end)
    if isinstance(program, CombinedProgram) and program.curved:
        breaks, pieces = program.law.pieces()  # one piece for the septic, several for a spline
        for lo, hi, coeffs in zip(breaks[:-1], breaks[1:], pieces, strict=True):
            h = float(hi - lo)
            p1 = npoly.polyder(np.asarray(coeffs, dtype=float))
            p2 = npoly.polyder(p1)
            cand = [0.0, 1.0]
            if p2.size and np.any(p2 != 0.0):
                roots = npoly.polyroots(np.trim_zeros(p2, "b"))
                real = roots[np.abs(roots.imag) <= 1e-7 * np.maximum(1.0, np.abs(roots))].real
                cand += [float(t) for t in real if 0.0 <= t <= 1.0]
            t = np.array(cand)
            with np.errstate(over="ignore", invalid="ignore"):
                speed = npoly.polyval(t, p1) / h
            i = int(np.nanargmin(speed)) if np.isfinite(speed).any() else 0
            if not np.isfinite(speed[i]):
                return float("nan"), float(lo + t[i] * h)
            if speed[i] < best[0]:
                best = (float(speed[i]), float(lo + t[i] * h))
    return best


#: Largest peak acceleration of the contact motion of a compensated entry over the program's
#: (what the lag's change may add). [-]
CONTACT_PEAK_LIMIT = 1.01


def _compensation_checks(program: MotionProgram, sc: SlotContours, own: NDArray[np.float64],
                         tol: float) -> list[CheckResult]:
    """The checks of a clearance-compensated entry (:mod:`genevakit.entry_gap`)."""
    from .contact_motion import contact_motion
    from .pin_path import law_derivatives

    d = program.design
    out = [_check("entry_gap", abs(float(own[0]) - d.entry_gap) * MM_PER_M,
                  tol * MM_PER_M, "<=",
                  "gap between the pin and its flank at the mouth equals entry_gap_mm",
                  measured_mm=float(own[0]) * MM_PER_M, designed_mm=d.entry_gap_mm)]
    # C4 at the junction: the flank shift and its first four derivatives vanish there,
    # scaled by the shift's size e/2 - g0 over (alpha0 - alpha_p)^k
    span = d.alpha0 - d.alpha_p
    h = law_derivatives(program.shift_table, np.array([-d.alpha_p]))[:, 0]
    rel = np.abs(h) * span ** np.arange(5) / (0.5 * d.e - d.entry_gap)
    out.append(_check("entry_gap_continuity", float(rel.max()),
                      CONTINUITY_TOLERANCE, "<=",
                      "the compensated flank joins the straight one C4 at the junction",
                      jumps_mm_per_rad={f"d{k}": float(v) * MM_PER_M for k, v in enumerate(h)}))
    cm = contact_motion(program)
    peak = np.abs(program.sample(4001).derivatives[2]).max()
    out.append(_check("contact_motion", cm.peak_acceleration() / peak,
                      CONTACT_PEAK_LIMIT, "<=",
                      "peak acceleration of the wheel riding the compensated flank / the "
                      "program's", lag_at_mouth_deg=math.degrees(cm.lag_at_mouth),
                      lag_at_junction_deg=math.degrees(cm.lag_at_junction),
                      entry_speed_rad_rad=cm.entry_speed,
                      entry_acceleration_rad_rad2=cm.entry_acceleration))
    return out


def run_checks(program: MotionProgram, *, n: int = CHECK_SAMPLES,
               contours: SlotContours | None = None,
               pressure_angle_limit_deg: float = PRESSURE_ANGLE_LIMIT_DEG) -> CheckReport:
    """Run every check on the slot of ``program`` (classic or combined).

    ``contours``: the program's slot contours if already computed (else ``n`` samples).

    Parameters
    ----------
    program : MotionProgram
        The motion program whose slot is checked.
    n : int, optional
        Contour samples, mouth to slot bottom, when ``contours`` is None. Default
        :data:`CHECK_SAMPLES`.
    contours : SlotContours or None, optional
        The program's slot contours if already computed. Default None: computed here.
    pressure_angle_limit_deg : float, optional
        Limit of the pressure angle, in (0, 90). Default :data:`PRESSURE_ANGLE_LIMIT_DEG`.
        [deg]

    Returns
    -------
    CheckReport
        The slot's checks (:func:`check_names`), in report order.

    Raises
    ------
    ParameterError
        If ``pressure_angle_limit_deg`` is not in (0, 90).
    """
    if not 0.0 < pressure_angle_limit_deg < 90.0:
        raise ParameterError("pressure_angle_limit_deg", pressure_angle_limit_deg,
                             "an angle in (0, 90) deg")
    d = program.design
    sc = slot_contours(program, n) if contours is None else contours
    geo = sc.geometry
    curved = np.abs(sc.alpha) > d.alpha_p
    scale = d.a
    out: list[CheckResult] = []

    pitch = 360.0 / d.slots
    out.append(_check("index_pitch", abs(2.0 * d.beta0_deg - pitch), PITCH_TOLERANCE * pitch,
                      "<=", "the wheel turns one slot pitch 360/z per index (2 beta0)",
                      index_angle_deg=2.0 * d.beta0_deg, pitch_deg=pitch,
                      beta0_deg=d.beta0_deg, beta0_for_z_deg=0.5 * pitch))
    ends = program.derivatives(np.array([-d.alpha0, d.alpha0]))
    pos_err = float(np.degrees(np.max(np.abs(ends[0] - np.array([-d.beta0, d.beta0])))))
    out.append(_check("entry_position", pos_err, CONTINUITY_TOLERANCE, "<=",
                      "wheel angle at entry/exit equals the dwell angle -+beta0 (no jump)"))
    out.append(_check("entry_speed", float(np.max(np.abs(ends[1]))),
                      CONTINUITY_TOLERANCE, "<=",
                      "zero wheel speed at entry/exit (else a velocity jump: hard impact)"))
    out.append(_check("entry_acceleration", float(np.max(np.abs(ends[2]))),
                      CONTINUITY_TOLERANCE, "<=",
                      "zero wheel acceleration at entry/exit (else a soft impact)"))

    side = entry_path_side(program, geo)
    out.append(_check("entry_path_side", side.min_offset_m * MM_PER_M,
                      -side.tolerance_m * MM_PER_M, ">=",
                      "entry path on the driving side of the slot axis",
                      max_offset_mm=side.max_offset_m * MM_PER_M,
                      alpha_deg=float(np.degrees(side.alpha_rad))))
    tol = CONTINUITY_TOLERANCE * scale
    # the designed gap: e/2, or that of a clearance-compensated entry (entry_gap_mm at the
    # mouth, e/2 from the junction on)
    designed = sc.gap if sc.gap is not None else np.full(sc.alpha.size, 0.5 * d.e)
    far_note = "(>= e/2)" if not sc.compensated else "(>= the designed gap)"
    gaps, sag = _pin_flank_gaps(sc.entry_path, sc.flank_neg, d.r)
    out.append(_gap_check("far_flank_clearance", gaps, designed, tol + sag,
                          f"gap between the driving pin and the far flank {far_note}"))
    gaps, sag = _pin_flank_gaps(sc.entry_path, sc.flank_pos, d.r)
    out.append(_gap_check("own_flank_clearance", gaps, designed, tol + sag,
                          "the pin never cuts into its own flank elsewhere (global undercut)",
                          chord_sagitta_mm=sag * MM_PER_M))
    if sc.compensated:
        out.extend(_compensation_checks(program, sc, gaps, tol))

    pa = np.degrees(np.nanmax(geo.pressure_angle))  # over -alpha0..0, the exit mirrors it
    out.append(_check("pressure_angle", pa, pressure_angle_limit_deg, "<=",
                      "largest pressure angle on the wheel"))

    # the flank is the offset by r + e/2 of the pin path, or of the shifted path of a
    # compensated entry: that path's concave radius must exceed the offset
    k = (flank_path(program, sc.alpha) if sc.compensated else geo).curvature
    concave = curved & (k < 0.0)
    r_concave = float(np.min(-1.0 / k[concave])) if concave.any() else float("inf")
    with np.errstate(divide="ignore"):
        r_any = float(np.nanmin(np.abs(1.0 / k[curved]))) if curved.any() else float("inf")
    out.append(_check("curvature", r_concave * MM_PER_M, sc.offset * MM_PER_M, ">=",
                      "smallest concave radius of the pin path vs offset r + e/2 (undercut)",
                      smallest_radius_mm=r_any * MM_PER_M, pin_radius_mm=d.pin_radius_mm))

    bp_min, bp_at = min_wheel_speed(program)
    out.append(_check("monotonic", bp_min, -CONTINUITY_TOLERANCE, ">=",
                      "wheel never turns back (smallest beta', exact)",
                      alpha_deg=float(np.degrees(bp_at))))

    if isinstance(program, CombinedProgram):
        law = program.law
        q = law.junction_order
        left = law.derivatives(np.array([-d.alpha_p]))[:, 0]
        right = classic.beta_derivatives(np.array([-d.alpha_p]), d.lam)[:, 0]
        jumps = np.abs(left - right)
        # on the designer's scale: the classic value, at least the classic law's peak of that
        # derivative, at least 1 rad/rad^k (absolute for small quantities); never the size of
        # the polynomial's terms, which grows without bound as the curved section shrinks
        scales = np.maximum(designer_scales(d), np.abs(right))
        rel = jumps[: q + 1] / scales[: q + 1]
        out.append(_check("junction_continuity", float(rel.max()),
                          DESIGNER_TOLERANCE, "<=",
                          f"beta..beta^({q}) continuous at the junction (jump / classic size)",
                          jumps={f"d{i}": float(j) for i, j in enumerate(jumps)},
                          scales={f"d{i}": float(s) for i, s in enumerate(scales)}))
        out.append(_check("boundary_residuals", law.max_designer_residual,
                          DESIGNER_TOLERANCE, "<=", "synthesis boundary conditions hold",
                          passed=law.satisfies_conditions,
                          margin=min(DESIGNER_TOLERANCE - law.max_designer_residual,
                                     RESIDUAL_TOLERANCE - law.max_residual),
                          round_off_residual=law.max_residual,
                          round_off_tolerance=RESIDUAL_TOLERANCE))

    flare = (sc.flank_pos[1] - sc.offset) * MM_PER_M
    narrowest = float(flare.min())
    # a compensated entry narrows the mouth by design, down to r + entry gap
    allowed = (float(designed.min()) - 0.5 * d.e) * MM_PER_M
    slack = CONTINUITY_TOLERANCE * scale * MM_PER_M  # round-off of the narrowest opening
    details: dict[str, Any] = {"narrowest_mm": narrowest}
    if sc.compensated:
        details.update(narrowest_allowed_mm=allowed,
                       mouth_width_mm=2.0 * float(sc.flank_pos[1, 0]) * MM_PER_M)
    out.append(_check("mouth_flare", float(flare.max()), 0.0, ">=",
                      "largest opening of a flank beyond r + e/2; fails if the slot narrows"
                      + (" below r + entry gap" if sc.compensated else ""),
                      passed=narrowest >= allowed - slack,
                      margin=narrowest - (allowed - slack), **details))
    return CheckReport(program.kind, tuple(out))

"""Render a :class:`~genevakit.report.build.ReportData` as one self-contained HTML file.

The markup is Jinja2 templates (``genevakit/report/templates``, autoescaped); this module
turns the report's data into what they show: tables of :class:`Cell` rows with every number
through :mod:`genevakit.number_format`, and figures as static SVG (:mod:`.figure_svg`).
Styles, scripts and drawings are inlined: the file opens offline, can be mailed and prints
to A4 (``report.css``'s print rules; ``genevakit report --pdf``). With ``interactive=True``
plotly.js is inlined too (as text, compiled only when a figure's button asks for zoom and
hover); a figure the static renderer cannot draw (an extra section's) is drawn by Plotly at
once.
"""

from __future__ import annotations

import functools
import json
import math
from collections.abc import Iterable, Mapping, Sequence
from typing import Any, NamedTuple

from ..extras import require
from ..number_format import MISSING, check_limit, check_value, fmt_number
from ..synthesis import RESIDUAL_TOLERANCE
from . import assets
from .build import ReportData, ReportSection
from .figure_svg import figure_svg, supported

UNITS = (("_mm", "mm"), ("_deg", "deg"), ("_rpm", "rpm"), ("_s", "s"), ("_kg_m2", "kg m²"))

DERIVED = [("standard_crank_radius_mm", "a sin(π/z)"),
           ("crank_radius_deviation_mm", "b − a sin(π/z)"),
           ("lambda_", "λ = b/a"), ("index_angle_deg", "index angle 2β0"),
           ("engagement_time_s", "index time"), ("cycle_time_s", "cycle time"),
           ("entry_radius_mm", "pin radius at entry"), ("outer_radius_mm", "wheel outer radius"),
           ("bottom_radius_mm", "pin radius at the slot bottom (a − b)")]

PEAKS = [("omega2_max_rad_s", "largest speed ω2", "rad/s"),
         ("eps2_max_rad_s2", "largest acceleration ε2", "rad/s²"),
         ("jerk_max_rad_s3", "largest jerk", "rad/s³"),
         ("eps2_entry_rad_s2", "acceleration at entry", "rad/s²"),
         ("eps2_exit_rad_s2", "acceleration at exit", "rad/s²"),
         ("omega2_entry_rad_s", "speed at entry", "rad/s")]

#: A law's coefficients per table row (8 columns of 6-digit numbers fit A4's 186 mm).
COEFFICIENTS_PER_ROW = 8
#: The summary's sizing figures: key of the sizing's figures, label.
SUMMARY_SIZING = (("peak_crank_torque_N_m", "peak crank torque (kinetostatic)"),
                  ("peak_crank_torque_dynamic_N_m", "peak crank torque (dynamic)"),
                  ("peak_motor_torque_N_m", "peak motor torque (kinetostatic)"),
                  ("peak_motor_torque_dynamic_N_m", "peak motor torque (dynamic)"),
                  ("motor_speed_rpm", "motor speed"))
#: The sizing checks the summary shows (their names without ``_dynamic``).
SUMMARY_CHECKS = ("contact_pressure", "pin_bending", "pin_shear", "locking_arc_pressure")


class Cell(NamedTuple):
    """A table cell: its text (escaped by the template), CSS class, and a PASS/FAIL badge
    instead of the text when ``passed`` is not None.

    Parameters
    ----------
    text : str
        The cell's text.
    cls : str, optional
        Its CSS class ("num": a right-aligned number; "res pass" / "res fail").
    passed : bool or None, optional
        A badge's result (default None: no badge, the text).
    """

    text: str
    cls: str = ""
    passed: bool | None = None


class Row(NamedTuple):
    """A table row: its cells and CSS class ("pass" / "fail" / "").

    Parameters
    ----------
    cells : list of Cell
        The row's cells.
    cls : str, optional
        The row's CSS class (default "").
    """

    cells: list[Cell]
    cls: str = ""


class Table(NamedTuple):
    """A table for the templates' ``table`` macro.

    Parameters
    ----------
    headers : list of str
        The column headings.
    rows : list of Row
        The rows.
    cls : str, optional
        The table's CSS class (default "").
    """

    headers: list[str]
    rows: list[Row]
    cls: str = ""


class Figure(NamedTuple):
    """A figure of the report: its element id, its static SVG (trusted markup; None where
    only Plotly can draw it) and whether a button makes it interactive.

    Parameters
    ----------
    id : str
        The element id (the key of the figure's Plotly dict in the page's figure JSON).
    svg : Any
        The static drawing (``markupsafe.Markup``) or None.
    live : bool
        Whether a button turns it into a Plotly figure.
    """

    id: str
    svg: Any
    live: bool


def cell(v: Any) -> Cell:
    """A cell for any value: a number or None formatted
    (:func:`~genevakit.number_format.fmt_number`, 4 significant figures) and right-aligned, a
    bool as yes/no, a :class:`Cell` as it is, anything else as its text.

    Parameters
    ----------
    v : Any
        The value.

    Returns
    -------
    Cell
        The cell.
    """
    if isinstance(v, Cell):
        return v
    if v is None or isinstance(v, int | float) and not isinstance(v, bool):
        return Cell(fmt_number(v), "num")
    return Cell(str(v))


def num(text: str) -> Cell:
    """An already formatted number as a right-aligned cell.

    Parameters
    ----------
    text : str
        The number's text.

    Returns
    -------
    Cell
        The cell (class "num").
    """
    return Cell(text, "num")


def limit(check: Mapping[str, Any], unit: bool = False) -> Cell:
    """A check's limit as a cell kept on one line ("<= 1500 MPa").

    Parameters
    ----------
    check : Mapping
        The check (``limit``, ``relation``, ``unit``).
    unit : bool, optional
        Append the unit (default False).

    Returns
    -------
    Cell
        The cell (class "lim").
    """
    return Cell(check_limit(check, unit=unit), "lim")


def result(passed: bool) -> Cell:
    """A PASS/FAIL badge cell.

    Parameters
    ----------
    passed : bool
        Whether it passed.

    Returns
    -------
    Cell
        The badge cell (class "res pass" or "res fail").
    """
    return Cell("", "res pass" if passed else "res fail", bool(passed))


def table(headers: Sequence[str], rows: Iterable[Sequence[Any]],
          row_classes: Sequence[str] | None = None, cls: str = "") -> Table:
    """A table of values (each through :func:`cell`).

    Parameters
    ----------
    headers : sequence of str
        The column headings.
    rows : iterable of sequence
        The rows' values.
    row_classes : sequence of str or None, optional
        A CSS class per row (default None: none).
    cls : str, optional
        The table's CSS class (default "").

    Returns
    -------
    Table
        The table for the templates.
    """
    out = [Row([cell(c) for c in row], row_classes[i] if row_classes else "")
           for i, row in enumerate(rows)]
    return Table(list(headers), out, cls)


def unit_of(key: str) -> str:
    """The unit of a design key from its suffix (``_mm``: "mm", ``_kg_m2``: "kg m²"; else "").

    Parameters
    ----------
    key : str
        The design key, e.g. ``"center_distance_mm"``.

    Returns
    -------
    str
        The unit (one of :data:`UNITS`), or "" for a key without a unit suffix.
    """
    for suffix, unit in UNITS:
        if key.endswith(suffix):
            return unit
    return ""


def script_json(obj: Any) -> str:
    """JSON for a <script> element (no '</' that could end it).

    Parameters
    ----------
    obj : Any
        A JSON-able value (no NaN or inf).

    Returns
    -------
    str
        Compact JSON with every ``</`` escaped.

    Raises
    ------
    ValueError
        If ``obj`` holds NaN or inf.
    """
    return json.dumps(obj, allow_nan=False, separators=(",", ":")).replace("</", "<\\/")


@functools.cache
def environment() -> Any:
    """The Jinja2 environment of the report's templates (autoescaped, undefined names fail).

    Returns
    -------
    jinja2.Environment
        Loading ``genevakit/report/templates``.

    Raises
    ------
    MissingExtraError
        When Jinja2 (the ``web`` extra) is not installed.
    """
    require("web", "the HTML report", ("jinja2",))
    import jinja2

    return jinja2.Environment(loader=jinja2.PackageLoader("genevakit.report", "templates"),
                              autoescape=True, undefined=jinja2.StrictUndefined,
                              trim_blocks=True, keep_trailing_newline=True)


def _markup(text: str) -> Any:
    from markupsafe import Markup

    return Markup(text)  # noqa: S704 -- trusted: our own drawings, scripts and styles


def _svg_inline(svg: str) -> str:
    s = svg.strip()
    if s.startswith("<?xml"):
        s = s[s.index("?>") + 2:]
    return s


class _Figures:
    """The report's figures: static SVG where possible, their Plotly dicts where needed."""

    def __init__(self, interactive: bool) -> None:
        self.interactive = interactive
        self.specs: dict[str, Any] = {}
        self.needs_plotly = False

    def add(self, fid: str, spec: Mapping[str, Any]) -> Figure:
        static = supported(spec)
        if self.interactive or not static:
            self.specs[fid] = spec
            self.needs_plotly = True
        svg = _markup(figure_svg(spec)) if static else None
        return Figure(fid, svg, self.interactive and static)


def _checks_table(checks: Mapping[str, Any]) -> Table:
    """The slot checks, one row per check name: limit, then value and result for classic
    and combined."""
    by_kind = {k: {c["name"]: c for c in v["checks"]} for k, v in checks.items()}
    names: list[str] = []
    for kind in ("combined", "classic"):
        for n in by_kind.get(kind, {}):
            if n not in names:
                names.append(n)
    rows, classes = [], []
    for n in names:
        ref = by_kind.get("combined", {}).get(n) or by_kind["classic"][n]
        row: list[Any] = [n, ref["description"], ref["unit"], limit(ref)]
        ok = True
        for kind in ("classic", "combined"):
            c = by_kind.get(kind, {}).get(n)
            if c is None:
                row += [MISSING, Cell("n/a")]
            else:
                row += [num(check_value(c)), result(c["passed"])]
                ok = ok and c["passed"]
        rows.append(row)
        classes.append("pass" if ok else "fail")
    return table(["check", "what", "unit", "limit", "classic (comparison)", "",
                  "combined (this design)", ""], rows, classes, "checks")


def _cad_checks_table(report: Mapping[str, Any]) -> Table:
    rows = [[c["name"], num(check_value(c)), c["unit"], limit(c), result(c["passed"])]
            for c in report["checks"]]
    return table(["check", "value", "unit", "limit", "result"], rows,
                 ["pass" if c["passed"] else "fail" for c in report["checks"]], "checks")


def _residual_row(r: Mapping[str, Any]) -> list[Any]:
    """A boundary condition's row: its residual 0 within the synthesis' round-off tolerance."""
    scaled = r.get("scaled_residual")
    small = isinstance(scaled, int | float) and abs(scaled) <= RESIDUAL_TOLERANCE
    return [r["where"], r["order"], num(fmt_number(r["target"], digits=6)),
            num(fmt_number(r["value"], digits=6)),
            num("0" if small else fmt_number(r["residual"])),
            num(fmt_number(scaled, tol=RESIDUAL_TOLERANCE))]


def _laws(laws: Sequence[Mapping[str, Any]]) -> list[dict[str, Any]]:
    out = []
    for law in laws:
        coeffs = [(k, v) for k, v in law.get("coefficients", {}).items()
                  if int(k[1:]) > law["entry_order"] or k == "C0"]
        if law.get("chosen"):
            name = f"{law['label']} law (the design’s)"
        elif law["label"] == "given":
            name = ("given law: the printed coefficients, e.g. the paper’s (reference, not "
                    "this design)")
        else:
            name = f"{law['label']} law (reference, not this design)"
        cond = float(law.get("condition_number") or math.nan)
        out.append({
            "name": name, "passed": bool(law["satisfies_conditions"]),
            "shape": "polynomial" if coeffs else f"spline of {law.get('pieces')} pieces",
            "degree": law["degree"], "entry_order": law["entry_order"],
            "junction_order": law["junction_order"],
            # rows of at most COEFFICIENTS_PER_ROW: a long law still fits the A4 width
            "coefficients": [table([k for k, _ in part],
                                   [[num(fmt_number(v, digits=6)) for _, v in part]])
                             for part in (coeffs[i:i + COEFFICIENTS_PER_ROW]
                                          for i in range(0, len(coeffs), COEFFICIENTS_PER_ROW))],
            "residuals": table(["condition", "order", "target", "value", "residual", "scaled"],
                               [_residual_row(r) for r in law["residuals"]]),
            "condition": fmt_number(cond, digits=3) if math.isfinite(cond) else None})
    return out


def _input(v: Any) -> Any:
    """A value of the design file as given (6 significant figures)."""
    if isinstance(v, dict | list):
        return json.dumps(v)
    return num(fmt_number(v, digits=6)) if isinstance(v, float) else v


def _inputs(k: Mapping[str, Any]) -> dict[str, Any]:
    d = k["design"]
    given = [[key, _input(v), unit_of(key)]
             for key, v in k["inputs"].items() if not isinstance(v, dict)]
    given += [[key + " (default)", d[key], unit_of(key)]
              for key in ("crank_radius_mm", "alpha0_deg", "beta0_deg") if key not in k["inputs"]]
    return {"given": table(["key", "value", "unit"], given),
            "tables": [(name, table(["key", "value"], [[kk, _input(vv)] for kk, vv in
                                                       sec.items()]))
                       for name, sec in k["inputs"].items() if isinstance(sec, dict)],
            "derived": table(["quantity", "value", "unit"],
                             [[label, d[key], unit_of(key)] for key, label in DERIVED]),
            "notes": list(k["notes"])}


def _check_dicts(data: ReportData, source: str, kind: str) -> dict[str, Mapping[str, Any]]:
    """The checks behind a verdict's findings of ``source``, by name."""
    if source == "slot":
        return {c["name"]: c for c in data.kin["checks"].get(kind, {}).get("checks", [])}
    if source == "drawing" and data.cad and data.cad.get("checks"):
        return {c["name"]: c for c in data.cad["checks"]["checks"]}
    if source == "sizing" and data.sizing and "checks" in data.sizing:
        return {c["name"]: c for c in data.sizing["checks"]}
    return {}


def failure(f: Mapping[str, Any], check: Mapping[str, Any] | None) -> dict[str, Any]:
    """One failing finding for the summary's one-line list: what, its value, limit and unit.

    Parameters
    ----------
    f : Mapping
        The finding (``source``, ``name``, ``message``).
    check : Mapping or None
        The check behind it (``value``, ``limit``, ``relation``, ``unit``,
        ``description``), None where there is none (e.g. a dynamics trust rule).

    Returns
    -------
    dict
        ``name``, ``source``, ``message``, ``check`` (whether there is one), ``what``,
        ``value`` and ``limit`` (with their unit) for the template.
    """
    out = {"name": f["name"], "source": f["source"], "message": f["message"],
           "check": check is not None, "what": "", "value": "", "limit": ""}
    if check is not None:
        out.update(what=check.get("description") or "", value=check_value(check, unit=True),
                   limit=check_limit(check, unit=True))
    return out


def _pair(label: str, unit: str, combined: Any, classic: Any) -> list[Any]:
    return [label, unit, num(fmt_number(combined)), num(fmt_number(classic))]


def summary(data: ReportData) -> dict[str, Any]:
    """The report's first screen: the verdict, what failed and why, the numbers that decide.

    The verdict is the design's (:meth:`genevakit.Geneva.verdict` of what the report ran,
    the exit code of ``genevakit report``); the numbers: peak kinematic acceleration and
    jerk, Table 2 and the impact speeds (with the dynamics), crank and motor torque, Hertz
    pressure and pin stresses with their margins (with the sizing), the drawing checks
    (with the CAD).

    Parameters
    ----------
    data : ReportData
        The report's content.

    Returns
    -------
    dict
        ``passed``, ``headline``, ``failures`` (:func:`failure` each), ``motion`` and
        ``strength`` (a :class:`Table` or None) for the template's summary section.
    """
    k = data.kin
    verdict = data.verdict or k["verdict"]
    kind = verdict.get("kind", "combined")
    checks = {src: _check_dicts(data, src, kind) for src in ("slot", "drawing", "sizing")}
    pk = k["peaks"]
    motion = [_pair("largest kinematic acceleration |ε2|", "rad/s²",
                    pk["combined"]["eps2_max_rad_s2"], pk["classic"]["eps2_max_rad_s2"]),
              _pair("largest jerk", "rad/s³", pk["combined"]["jerk_max_rad_s3"],
                    pk["classic"]["jerk_max_rad_s3"]),
              _pair("largest wheel speed ω2", "rad/s", pk["combined"]["omega2_max_rad_s"],
                    pk["classic"]["omega2_max_rad_s"])]
    dyn = data.dynamics
    if dyn and "error" not in dyn:
        motion += [_pair(f"Table 2: {r['metric']}", "deg/s²", r["combined"], r["classic"])
                   for r in dyn["table2"]]
        motion += [_pair(r["metric"], r["unit"], r["combined"], r["classic"])
                   for r in dyn["metrics"] if "impact speed" in r["metric"]]
    strength: list[list[Any]] = []
    sz = data.sizing
    if sz and "error" not in sz:
        f = sz["figures"]
        for key, label in SUMMARY_SIZING:
            if key in f:
                unit = "rpm" if key.endswith("_rpm") else "N m"
                strength.append([label, num(fmt_number(f[key], unit)), "", "", Cell("")])
        for c in sz["checks"]:
            if c["name"].split("_dynamic")[0] in SUMMARY_CHECKS:
                strength.append([c["description"] or c["name"],
                                 num(check_value(c, unit=True)), limit(c, unit=True),
                                 num(fmt_number(c["margin"], c["unit"])), result(c["passed"])])
    elif sz:
        strength.append(["sizing", sz["error"], "", "", result(False)])
    cad = data.cad
    if cad and cad.get("checks"):
        cs = cad["checks"]["checks"]
        bad = [c["name"] for c in cs if not c["passed"]]
        strength.append([f"drawing checks ({cad['kind']})", f"{len(cs) - len(bad)} of "
                         f"{len(cs)} pass", "", ", ".join(bad), result(not bad)])
    elif cad and "error" in cad:
        strength.append(["drawing", cad["error"], "", "", result(False)])
    return {"passed": bool(verdict["passed"]), "headline": verdict["headline"],
            "failures": [failure(x, checks.get(x["source"], {}).get(x["name"]))
                         for x in verdict["failures"]],
            "motion": table(["quantity", "unit", "combined (this design)",
                             "classic (comparison)"], motion),
            "strength": table(["quantity", "value", "limit", "margin", "result"], strength,
                              cls="checks") if strength else None}


def sizing_section(sz: Mapping[str, Any]) -> dict[str, Any]:
    """The sizing section: figures grouped by concern (torque, motor, contact, pin,
    bearings, wear) for each slot kind, kinetostatic and dynamic, then the checks with
    their margins.

    Parameters
    ----------
    sz : Mapping
        The sizing part (:func:`genevakit.report.build.sizing_data`) or ``{"error": msg}``.

    Returns
    -------
    dict
        ``error`` (None or the message), ``passed``, ``kind``, ``figures`` and ``checks``
        (:class:`Table`), ``notes`` for the template's sizing section.
    """
    if "error" in sz:
        return {"error": sz["error"]}
    kinds = list(sz["kinds"])
    heads = ["concern", "quantity", "unit"] + [f"{kd}: {case}" for kd in kinds
                                               for case in ("kinetostatic", "dynamic")]
    rows, last = [], ""
    for r in sz["rows"]:
        row: list[Any] = [r["concern"] if r["concern"] != last else "", r["quantity"], r["unit"]]
        last = r["concern"]
        for kd in kinds:
            v = r["values"].get(kd, {})
            row += [num(fmt_number(v.get("kinetostatic"))), num(fmt_number(v.get("dynamic")))]
        rows.append(row)
    crow = [[c["name"], c["description"], num(check_value(c, unit=True)),
             limit(c, unit=True), num(fmt_number(c["margin"], c["unit"])),
             num(fmt_number(None if c["used"] is None else 100 * c["used"], "%", digits=3)),
             result(c["passed"])] for c in sz["checks"]]
    return {"error": None, "passed": bool(sz["passed"]), "kind": sz["kind"],
            "figures": table(heads, rows),
            "checks": table(["check", "what", "value", "limit", "margin", "used", "result"],
                            crow, ["pass" if c["passed"] else "fail" for c in sz["checks"]],
                            "checks"),
            "notes": list(sz.get("notes", []))}


def _dynamics(dyn: Mapping[str, Any] | None, figs: _Figures) -> dict[str, Any]:
    if dyn is None or "error" in dyn:
        return {"ran": False, "error": None if dyn is None else dyn["error"]}
    note = (f"contact model {dyn['contact_model']}; wheel inertia J = "
            f"{fmt_number(dyn['inertia_kg_m2'], digits=5)} kg m² ({dyn['inertia_origin']}). "
            "Our sign: positive = accelerating (the paper prints the opposite); the paper's "
            "wheel inertia is unknown, so compare classic with combined.")
    warn = [f"{kind}: {w}" for kind, ws in dyn["warnings"].items() for w in ws]
    warn += [f"{kind}: {n}" for kind, ns in dyn["notes"].items() for n in ns]
    return {"ran": True, "error": None, "note": note,
            "table2": table(["Table 2 [deg/s²]", "classic", "combined", "paper: classic",
                             "paper: new"],
                            [[r["metric"], r["classic"], r["combined"], r["paper_classic"],
                              r["paper_combined"]] for r in dyn["table2"]]),
            "metrics": table(["metric", "unit", "classic", "combined"],
                             [[r["metric"], r["unit"], r["classic"], r["combined"]]
                              for r in dyn["metrics"]]),
            "figure": figs.add("fig-dynamics", dyn["figure"]), "warnings": warn}


def _cad(cad: Mapping[str, Any] | None, kin_anim: Any) -> dict[str, Any]:
    anim = isinstance(kin_anim, dict) and "error" not in kin_anim
    if cad is None or "error" in cad:
        return {"built": False, "error": None if cad is None else cad["error"],
                "animation": anim}
    m = cad["mass"]
    return {"built": True, "error": None, "animation": anim, "kind": cad["kind"],
            "drawings": [(_markup(_svg_inline(cad["svgs"][n])),
                          f"{n} ({cad['kind']}), to scale, mm")
                         for n in ("wheel", "driver", "assembly")],
            "checks": _cad_checks_table(cad["checks"]) if cad.get("checks") else None,
            "mass": table(["wheel", "value", "unit"], [
                ["mass", m["mass_kg"], "kg"], ["polar moment J", m["polar_moment_kg_m2"],
                                               "kg m²"],
                ["area", m["area_mm2"], "mm²"], ["thickness", m["thickness_m"] * 1e3, "mm"],
                ["density", m["density_kg_m3"], "kg/m³"]])}


def _extra(sec: ReportSection, i: int, figs: _Figures) -> dict[str, Any]:
    tab = None
    if sec.table:
        cols = list(dict.fromkeys(k for row in sec.table for k in row))
        tab = table(cols, [[row.get(c) for c in cols] for row in sec.table])
    return {"id": f"extra-section-{i}", "title": sec.title, "html": _markup(sec.html),
            "table": tab, "note": sec.note,
            "figure": None if sec.figure is None else figs.add(f"extra-{i}", sec.figure)}


def render(data: ReportData, *, interactive: bool = False) -> str:
    """The whole report as one HTML string.

    Parameters
    ----------
    data : ReportData
        The report's content (:func:`genevakit.report.build.build_report`).
    interactive : bool, optional
        Inline plotly.js (about 4.6 MB) so that each figure can become a Plotly figure
        (zoom, hover) on a click (default False: static figures only, a small file).

    Returns
    -------
    str
        The self-contained HTML document (scripts, styles and drawings inlined).
    """
    k = data.kin
    figs = _Figures(interactive)
    motion: dict[str, Any] = {"peaks": table(
        ["quantity", "unit", "classic", "combined", "combined/classic"],
        [[label, unit, k["peaks"]["classic"][key], k["peaks"]["combined"][key],
          _ratio(k["peaks"]["classic"][key], k["peaks"]["combined"][key])]
         for key, label, unit in PEAKS]),
        "figure": figs.add("fig-motion", k["figures"]["motion"])}
    slot: dict[str, Any] = {"figure": figs.add("fig-slot", k["figures"]["slot"])}
    anim = (data.cad or {}).get("animation") or k.get("animation")
    if isinstance(anim, dict) and "error" in anim:
        anim = None
    context: dict[str, Any] = {
        "title": data.title, "source": data.source, "version": data.version,
        "generated": data.generated, "css": _markup(assets.static_text("report.css")),
        "summary": summary(data), "inputs": _inputs(k), "laws": _laws(k["laws"]),
        "checks": _checks_table(k["checks"]), "motion": motion, "slot": slot,
        "dynamics": _dynamics(data.dynamics, figs),
        "sizing": None if data.sizing is None else sizing_section(data.sizing),
        "cad": _cad(data.cad, k.get("animation")),
        "extras": [_extra(sec, i, figs) for i, sec in enumerate(data.extra)]}
    context.update({
        "figures_json": _markup(script_json(figs.specs)),
        "animation_json": _markup(script_json(anim)),
        "plotly_js": _markup(assets.plotly_js()) if figs.needs_plotly else "",
        # compiled on demand when every figure has its static drawing
        "plotly_lazy": figs.needs_plotly and all(
            f["figure"] is None or f["figure"].svg is not None
            for f in [motion, slot, context["dynamics"], *context["extras"]]
            if "figure" in f),
        "mechanism_js": _markup(assets.static_text("mechanism.js")),
        "report_js": _markup(assets.static_text("report.js"))})
    return str(environment().get_template("report.html.j2").render(context))


def _ratio(classic: Any, combined: Any) -> float | None:
    ok = isinstance(classic, float) and isinstance(combined, float) and classic
    return combined / classic if ok else None

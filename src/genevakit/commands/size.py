"""``genevakit size FILE [--out DIR]``: drive torque, contact stress, pin, bearings, wear.

Prints a table grouped by concern (the inputs, crank torque, motor, contact, pin, bearings,
wear): each figure with its unit for each slot kind, kinetostatic and dynamic, and under it the
checks of that concern with their value, limit, margin and the share of the limit used, in the
figures' units. ``--json`` prints the same content as JSON instead (the document of
``sizing.json``: every figure under its flat key, units in the names, and the checks with
their margins). With ``--requirements`` FILE is a requirements file instead
(:mod:`genevakit.requirements`): the command writes the design it derives as ``design.toml``
into DIR and sizes it. Exit code: the design's verdict with its sizing
(:meth:`genevakit.Geneva.verdict`): 0 it passes, 1 it fails; 2: bad input.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the arguments of ``genevakit size`` (FILE, ``--out``, ``--requirements``, ...).

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The parser of the ``size`` subcommand.
    """
    parser.add_argument("file", help="design file (TOML), or a requirements file with "
                                     "--requirements")
    parser.add_argument("--out", metavar="DIR", default=None,
                        help="write sizing.json and PNG plots into DIR")
    parser.add_argument("--requirements", action="store_true",
                        help="FILE holds requirements: derive a design (design.toml) first")
    parser.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    parser.add_argument("--json", action="store_true",
                        help="print the sizing as JSON (the content of sizing.json) instead of "
                             "the table")


def run(args: argparse.Namespace) -> int:
    """Run ``genevakit size``: size the design (or one derived from requirements) and print it.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments (see :func:`add_arguments`).

    Returns
    -------
    int
        The exit code: 0 if the design's verdict with its sizing passes, 1 if not.

    Raises
    ------
    ParameterError
        If ``--requirements`` is given without ``--out``.
    """
    from ..geneva import Geneva
    from ..io import design_stamp, output_dir_arg, output_set, write_text

    if args.out is None:
        if args.requirements:
            from ..errors import ParameterError

            raise ParameterError("--out", None, "a directory for design.toml")
        g = Geneva.from_file(args.file)
        return _show(g, args)
    output_dir_arg(args.out)
    with output_set(args.out, "size", **design_stamp(args.file)) as out:
        path = args.file
        if args.requirements:
            from ..requirements import design_from_requirements_file

            req = design_from_requirements_file(path)
            write_text(out / "design.toml", req.toml)
            if not args.json:
                print(req.format())
            path = str(out / "design.toml")
        g = Geneva.from_file(path)
        _write(g, out.path, args)
        code = _show(g, args)
    if not args.json:
        print(f"\nwrote {', '.join(p.name for p in out.written)} into {out.target}")
    return code


def _show(g: Any, args: argparse.Namespace) -> int:
    """Print the table and the verdict (or the JSON document); 0 if the verdict with the
    sizing passes, else 1."""
    verdict = g.verdict(sizing=True)
    if args.json:
        import json

        from ..io import to_jsonable

        print(json.dumps(to_jsonable(document(g)), indent=2, allow_nan=False))
    else:
        print(format_table(g))
        print(verdict.format())
    return 0 if verdict.passed else 1


#: Figures shown above the concerns: what the sizing used (concern, quantity, key, unit);
#: the keys are :func:`genevakit.sizing.result.kind_figures`'.
INPUT_ROWS: tuple[tuple[str, str, str, str], ...] = (
    ("inputs", "wheel inertia", "wheel_inertia_kg_m2", "kg m²"),
    ("inputs", "total inertia on the wheel", "total_inertia_kg_m2", "kg m²"),
    ("inputs", "wheel thickness", "wheel_thickness_mm", "mm"),
    ("inputs", "contact modulus", "contact_modulus_GPa", "GPa"),
    ("inputs", "flank length", "flank_length_mm", "mm"),
)
#: Each check's concern (by its name without ``_dynamic``); others go to "other checks".
CHECK_CONCERNS: dict[str, str] = {
    "motor_speed": "motor", "motor_peak_torque": "motor", "motor_rms_torque": "motor",
    "inertia_ratio": "motor", "contact_pressure": "contact (Hertz)",
    "locking_arc_pressure": "contact (Hertz)", "pin_bending": "pin", "pin_shear": "pin",
    "roller_life": "bearings", "wear": "wear",
}
#: A check shown in the unit of its concern's figures: check name -> (unit shown, its own
#: unit, factor from its own unit to the one shown).
CHECK_UNITS: dict[str, tuple[str, str, float]] = {"wear": ("µm", "mm", 1e3)}


def document(g: Any) -> dict[str, Any]:
    """The sizing as one JSON-able document (``sizing.json``, ``genevakit size --json``).

    Parameters
    ----------
    g : Geneva
        The design (:class:`genevakit.Geneva`); its sizing is computed once and cached.

    Returns
    -------
    dict of str to Any
        :meth:`genevakit.sizing.result.SizingResult.to_dict` (``kind``, ``passed``, the flat
        figures with units in the names, other kinds prefixed, ``notes``) with its
        ``checks`` carrying ``margin`` (the distance from the limit on the passing side, in
        the check's unit) and ``used`` (value / limit), and ``verdict`` (the design's verdict
        with its sizing).
    """
    from ..report.build import sizing_data

    doc = g.size().to_dict()
    doc["checks"] = sizing_data(g)["checks"]
    doc["verdict"] = g.verdict(sizing=True).to_dict()
    return doc


def format_table(g: Any) -> str:
    """The sizing as a table for the terminal, grouped by concern, numbers as the report's.

    Parameters
    ----------
    g : Geneva
        The design (:class:`genevakit.Geneva`); its sizing is computed once and cached.

    Returns
    -------
    str
        A title line, then for each concern (inputs, crank torque, motor, contact (Hertz),
        pin, bearings, wear) a heading, its figures (quantity, unit, each slot kind's
        kinetostatic and dynamic value; "—" where not computed) and its checks (PASS or FAIL,
        name, value, limit, margin and the share of the limit used, in the unit of the
        concern's figures), then the notes and the overall PASS or FAIL of the checks.
    """
    from ..number_format import fmt_number
    from ..report.build import sizing_data
    from ..sizing.result import kind_figures

    sz = sizing_data(g)
    kinds = list(sz["kinds"])
    res = g.size()
    figs = {k: kind_figures(ks) for k, ks in res.kinds.items()}
    rows: list[tuple[str, str, str, list[str]]] = []
    for concern, label, key, unit in INPUT_ROWS:
        if any(key in f for f in figs.values()):
            rows += [(concern, label, unit, [fmt_number(figs[k].get(key)) if case == "kin"
                                             else "" for k in kinds for case in ("kin", "dyn")])]
    for r in sz["rows"]:
        rows.append((r["concern"], r["quantity"], r["unit"],
                     [fmt_number(r["values"].get(k, {}).get(case)) for k in kinds
                      for case in ("kinetostatic", "dynamic")]))
    checks: dict[str, list[str]] = {}
    for c in sz["checks"]:
        base = c["name"].removesuffix("_dynamic")
        checks.setdefault(CHECK_CONCERNS.get(base, "other checks"), []).append(_check_line(c))
    concerns = list(dict.fromkeys([r[0] for r in rows] + list(checks)))
    width = max(len(r[1]) for r in rows) + 4
    d = g.design
    lines = [f"sizing: {d.slots} slots, a = {d.center_distance_mm:g} mm, r = "
             f"{d.pin_radius_mm:g} mm, n1 = {d.crank_speed_rpm:g} rpm",
             "  kinetostatic: the motion program's loads; dynamic: the simulated run with "
             "clearance, impacts included",
             f"{'':{width + 8}}" + "".join(f"{k:>28}" for k in kinds),
             f"{'concern / quantity':<{width}}{'unit':<8}"
             + "".join(f"{'kinetostatic':>14}{'dynamic':>14}" for _ in kinds)]
    for concern in concerns:
        lines.append(concern)
        for c, label, unit, vals in rows:
            if c == concern:
                lines.append((f"  {label:<{width - 2}}{unit:<8}"
                              + "".join(f"{v:>14}" for v in vals)).rstrip())
        lines += checks.get(concern, [])
    notes = sz.get("notes", [])
    lines += [f"note: {n}" for n in notes]
    lines.append(f"sizing checks ({sz['kind']} slot): " + ("PASS" if sz["passed"] else "FAIL"))
    return "\n".join(lines)


def _check_line(c: dict[str, Any]) -> str:
    """One check as a table line, in the unit of its concern's figures."""
    from ..number_format import check_value, fmt_number

    name = c["name"]
    unit, own, factor = CHECK_UNITS.get(name.removesuffix("_dynamic"), (c["unit"], "", 1.0))
    if own and c["unit"] == own:
        c = {**c, "value": c["value"] * factor, "limit": c["limit"] * factor,
             "margin": c["margin"] * factor, "unit": unit}
    used = None if c.get("used") is None else 100 * c["used"]
    return (f"  {'PASS' if c['passed'] else 'FAIL'}  {name:<26} "
            f"{check_value(c, unit=True):>14}  limit {c['relation']} "
            f"{fmt_number(c['limit'], c['unit'], zero=0.0):<12}  margin "
            f"{fmt_number(c['margin'], c['unit']):<12}  {fmt_number(used, '%', digits=3):>7} "
            f"used  {c['description']}")


def _write(g: Any, out: Path, args: argparse.Namespace) -> None:
    from ..io import save_figure, write_json

    write_json(out / "sizing.json", document(g))
    if not args.no_plots:
        from ..sizing.plots import bearing_figure, pressure_figure, torque_figure, wear_figure

        result = g.size()
        for name, fn in (("torque", torque_figure), ("pressure", pressure_figure),
                         ("wear", wear_figure), ("bearings", bearing_figure)):
            save_figure(fn(result, name=Path(args.file).stem), out / f"sizing_{name}.png", dpi=120)

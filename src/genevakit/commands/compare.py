"""``genevakit compare FILE``: classic vs combined slot with clearance, the paper's Table 2.

Prints eps_a, eps_b, eps_c, eps_d in deg/s^2 (as the paper) for both slots side by side, with
the paper's Adams values for orientation (its wheel inertia is unknown, so only the
classic-vs-combined comparison is meaningful), and writes a JSON summary and overlaid plots.
The combined slot follows the design's law; a third column shows the septic beside another
law (or the optimised law beside the septic, when the file has an objective). Exit code: the
design's verdict with its dynamics (:meth:`genevakit.Geneva.verdict`).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Any

from .simulate import (
    add_run_arguments,
    anti_backlash_margin,
    law_of,
    load_case,
    run_anti_backlash,
    run_one,
    verdict_exit,
)

KINDS = ("classic", "combined")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the arguments of ``genevakit compare`` (FILE, ``--out``, the run options) to ``parser``.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The parser of the ``compare`` subcommand.
    """
    parser.add_argument("file", help="design file (TOML)")
    parser.add_argument("--out", default="out/dynamics", help="output directory")
    add_run_arguments(parser)


def third_law(g: Any, law: str | None) -> str | None:
    """The law of the third column: the septic beside another law, the optimised law beside
    the septic when the file asks for one; None: two columns.

    Parameters
    ----------
    g : Geneva
        The design (:class:`genevakit.Geneva`) of the compared file.
    law : str or None
        The ``--law`` of the run (:func:`~genevakit.commands.simulate.law_of`); None for the
        design's own law.

    Returns
    -------
    str or None
        ``"solved"`` (the septic), ``"optimal"`` or None when only the two columns are shown.
    """
    shown = g.law_name if law is None else law
    if shown != "solved":
        return "solved"
    return "optimal" if g.optimal_synthesis is not None else None


def format_table(results: dict[str, Any]) -> str:
    """Table 2 side by side, deg/s^2, with the ratio combined / classic.

    Parameters
    ----------
    results : dict of str to DynamicsResult
        The simulation results by slot, with at least the keys ``"classic"`` and
        ``"combined"``.

    Returns
    -------
    str
        The table: eps_a .. eps_d in deg/s^2 with the ratio and the paper's values, then the
        other metrics, each with its unit.

    References
    ----------
    "The Design of New Geneva Mechanism Contours", Table 2.
    """
    from ..dynamics.metrics import PAPER_TABLE2

    c, n = results["classic"].metrics, results["combined"].metrics
    rows = [("eps_a (entry)", c.eps_a_deg_s2, n.eps_a_deg_s2, "eps_a"),
            ("eps_b (exit)", c.eps_b_deg_s2, n.eps_b_deg_s2, "eps_b"),
            ("eps_c (reversal)", c.eps_c_deg_s2, n.eps_c_deg_s2, "eps_c"),
            ("eps_d (peak, smooth part)", c.eps_d_deg_s2, n.eps_d_deg_s2, "eps_d")]
    lines = [f"{'Table 2 [deg/s²]':27s} {'classic':>10s} {'combined':>10s} {'ratio':>7s}"
             f"   {'paper: classic':>14s} {'new':>6s}"]
    for label, a, b, key in rows:
        ratio = abs(b) / abs(a) if a and math.isfinite(a) and math.isfinite(b) else math.nan
        lines.append(f"{label:27s} {a:10.1f} {b:10.1f} {ratio:7.2f}   "
                     f"{PAPER_TABLE2['classic'][key]:14.0f} {PAPER_TABLE2['combined'][key]:6.0f}")
    extra = [("exit jump: eps2 as the pin passes the mouth", c.exit_jump_deg_s2, n.exit_jump_deg_s2,
              "deg/s²"),
             ("nominal peak |eps2| (no clearance)", c.nominal_peak_accel_deg_s2,
              n.nominal_peak_accel_deg_s2, "deg/s²"),
             ("peak contact force", c.peak_contact_force_N, n.peak_contact_force_N, "N"),
             ("entry impact speed", c.entry_impact_speed_m_s * 1e3,
              n.entry_impact_speed_m_s * 1e3, "mm/s"),
             ("reversal impact speed", c.reversal_impact_speed_m_s * 1e3,
              n.reversal_impact_speed_m_s * 1e3, "mm/s"),
             ("first contact", c.first_contact_deg, n.first_contact_deg, "deg crank"),
             ("flank switch", c.flank_switch_deg, n.flank_switch_deg, "deg crank"),
             ("energy dissipated", c.energy_dissipated_J * 1e3, n.energy_dissipated_J * 1e3,
              "mJ"),
             ("residual wheel speed", math.degrees(c.residual_speed_rad_s),
              math.degrees(n.residual_speed_rad_s), "deg/s"),
             ("peak jerk", c.peak_jerk_deg_s3, n.peak_jerk_deg_s3, "deg/s³")]
    lines.append("")
    for label, a, b, unit in extra:
        lines.append(f"{label:44s} {a:12.4g} {b:12.4g}  {unit}")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    """Run ``genevakit compare``: the classic and the combined slot side by side (Table 2).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments (see :func:`add_arguments`).

    Returns
    -------
    int
        The exit code: 0 if the combined slot's verdict with its dynamics passes, 1 if not.

    References
    ----------
    "The Design of New Geneva Mechanism Contours", Table 2 (eps_a .. eps_d).
    """
    from ..dynamics import plots
    from ..dynamics.metrics import PAPER_TABLE2
    from ..io import design_stamp, output_dir_arg, output_set, save_figure, write_json

    output_dir_arg(args.out)
    margin = anti_backlash_margin(args)
    g = load_case(args)
    params = g.dynamics_parameters
    results = {}
    law = law_of(args)
    for kind in KINDS:
        res, msgs = run_one(g, kind, law)
        for msg in msgs:
            print(f"genevakit compare: warning ({kind}): {msg}", file=sys.stderr)
        results[kind] = res
    third = third_law(g, law)
    if third is not None:
        label = "septic" if third == "solved" else third
        res, msgs = run_one(g, "combined", third, label)
        for msg in msgs:
            print(f"genevakit compare: warning ({label}): {msg}", file=sys.stderr)
        results[label] = res
    from ..dynamics.trust import missing_events

    for kind, res in results.items():
        for note in (*res.notes, *missing_events(res)):
            print(f"note ({kind}): {note}")
    setup = results["combined"].setup
    print(f"design {args.file}: e = {g.design.clearance_mm:g} mm, "
          f"n1 = {g.design.crank_speed_rpm:g} rpm, contact model {params.contact_model}")
    print(f"wheel inertia J = {setup['wheel_inertia_kg_m2']:.5g} kg m², "
          f"{setup['wheel_inertia_origin']}")
    print(format_table(results))
    if len(results) > 2:
        print()
        print(format_table3(results, next(k for k in results if k not in KINDS)))
    data = {"design_file": str(args.file),
            "table2_deg_s2": {k: r.metrics.table2() for k, r in results.items()},
            "paper_table2_deg_s2": PAPER_TABLE2,
            "results": {k: r.to_dict() for k, r in results.items()}}
    stem = Path(args.file).stem
    with output_set(args.out, f"compare-{stem}", **design_stamp(args.file)) as out:
        write_json(out / f"{stem}_compare.json", data)
        if not args.no_plots:
            save_figure(plots.plot_comparison(results, name=stem, law=law or g.law_name),
                        out / f"{stem}_compare.png", dpi=120)
        if margin is not None:
            for kind in KINDS:
                run_anti_backlash(g, kind, law, margin, out / f"{stem}_{kind}")
    for f in out.written:
        print(f"wrote {f}")
    return verdict_exit(g, "combined", "compare", law)


def format_table3(results: dict[str, Any], third: str) -> str:
    """Table 2 (deg/s^2) with a third column (the septic, or the optimised law) and its
    ratio to classic.

    Parameters
    ----------
    results : dict of str to DynamicsResult
        The simulation results by column: ``"classic"``, ``"combined"`` and ``third``.
    third : str
        The key of the third column in ``results`` (``"septic"`` or ``"optimal"``).

    Returns
    -------
    str
        The table, one metric a line, each with its unit in the label.

    References
    ----------
    "The Design of New Geneva Mechanism Contours", Table 2.
    """
    import numpy as np

    cols = [results[k].metrics for k in ("classic", "combined", third)]
    # (label with the unit of the first table, metric, factor from the metric's unit to it)
    rows = [("eps_a (entry)", "eps_a_deg_s2", 1.0), ("eps_b (exit)", "eps_b_deg_s2", 1.0),
            ("eps_c (reversal)", "eps_c_deg_s2", 1.0),
            ("eps_d (peak, smooth part)", "eps_d_deg_s2", 1.0),
            ("exit jump [deg/s²]", "exit_jump_deg_s2", 1.0),
            ("nominal peak |eps2| [deg/s²]", "nominal_peak_accel_deg_s2", 1.0),
            ("peak contact force [N]", "peak_contact_force_N", 1.0),
            ("entry impact speed [mm/s]", "entry_impact_speed_m_s", 1e3),
            ("peak jerk [deg/s³]", "peak_jerk_deg_s3", 1.0)]
    lines = [f"{'Table 2 [deg/s²]':30s} {'classic':>11s} {'combined':>11s} {third:>11s} "
             f"{third[:3] + '/classic':>12s}"]
    for label, key, factor in rows:
        v = [factor * getattr(c, key) for c in cols]
        ratio = abs(v[2]) / abs(v[0]) if v[0] and np.isfinite(v[0]) else float("nan")
        lines.append(f"{label:30s} {v[0]:11.4g} {v[1]:11.4g} {v[2]:11.4g} {ratio:12.3f}")
    return "\n".join(lines)

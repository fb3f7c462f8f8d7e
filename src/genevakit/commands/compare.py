"""``genevakit compare FILE``: classic vs combined slot with clearance, the paper's Table 2.

Prints eps_a, eps_b, eps_c, eps_d in deg/s^2 (as the paper) for both slots side by side, with
the paper's Adams values for orientation (its wheel inertia is unknown, so only the
classic-vs-combined comparison is meaningful), and writes a JSON summary and overlaid plots.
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
    load_case,
    run_anti_backlash,
    run_one,
    undefined_metrics_exit,
)

#: The paper's Table 2 (MSC Adams, deg/s^2): classic ("traditional") and new (combined).
PAPER_TABLE2 = {
    "classic": {"eps_a": -776.0, "eps_b": 202.0, "eps_c": 1440.0, "eps_d": 251.0},
    "combined": {"eps_a": -196.0, "eps_b": 159.0, "eps_c": 990.0, "eps_d": 238.0},
}


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("file", help="design file (TOML)")
    parser.add_argument("--out", default="out/dynamics", help="output directory")
    add_run_arguments(parser)
    parser.add_argument("--optimized", action="store_true",
                        help="add a third column: the optimised contour of the file's "
                             "[synthesis] objective (genevakit.optimal)")


def run_optimal(g: Any) -> tuple[Any, list[str]]:
    """One index motion of the optimised contour of the Geneva's [synthesis] objective (its
    own design when the junction angle was optimised), with its drawn wheel's J."""
    import warnings

    from ..dynamics import simulate
    from ..dynamics.parameters import GenevaWarning
    from ..errors import SynthesisError
    from ..inertia import resolve_wheel_inertia
    from .progress import Progress

    opt = g.optimal
    if opt is None:
        raise SynthesisError("compare --optimized needs an optimised law: set [synthesis] "
                             "objective (and degree, ...) in the design file")
    program = opt.program
    params = g.dynamics_parameters
    inertia = resolve_wheel_inertia(opt.design, program, params, g.cad_parameters)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", GenevaWarning)
        res = simulate(opt.design, program, params, wheel_inertia=inertia,
                       progress=Progress("simulate optimised"))
    return res, [str(w.message) for w in caught if issubclass(w.category, GenevaWarning)]


def format_table(results: dict[str, Any]) -> str:
    """Table 2 side by side, deg/s^2, with the ratio combined / classic."""
    c, n = results["classic"].metrics, results["combined"].metrics
    rows = [("eps_a (entry)", c.eps_a_deg_s2, n.eps_a_deg_s2, "eps_a"),
            ("eps_b (exit)", c.eps_b_deg_s2, n.eps_b_deg_s2, "eps_b"),
            ("eps_c (reversal)", c.eps_c_deg_s2, n.eps_c_deg_s2, "eps_c"),
            ("eps_d (peak, smooth part)", c.eps_d_deg_s2, n.eps_d_deg_s2, "eps_d")]
    lines = [f"{'Table 2 [deg/s^2]':27s} {'classic':>10s} {'combined':>10s} {'ratio':>7s}"
             f"   {'paper: classic':>14s} {'new':>6s}"]
    for label, a, b, key in rows:
        ratio = abs(b) / abs(a) if a and math.isfinite(a) and math.isfinite(b) else math.nan
        lines.append(f"{label:27s} {a:10.1f} {b:10.1f} {ratio:7.2f}   "
                     f"{PAPER_TABLE2['classic'][key]:14.0f} {PAPER_TABLE2['combined'][key]:6.0f}")
    extra = [("exit jump: eps2 as the pin passes the mouth", c.exit_jump_deg_s2, n.exit_jump_deg_s2,
              "deg/s^2"),
             ("nominal peak |eps2| (no clearance)", c.nominal_peak_accel_deg_s2,
              n.nominal_peak_accel_deg_s2, "deg/s^2"),
             ("peak contact force", c.peak_contact_force_N, n.peak_contact_force_N, "N"),
             ("entry impact speed", c.entry_impact_speed_m_s * 1e3,
              n.entry_impact_speed_m_s * 1e3, "mm/s"),
             ("reversal impact speed", c.reversal_impact_speed_m_s * 1e3,
              n.reversal_impact_speed_m_s * 1e3, "mm/s"),
             ("first contact", c.first_contact_deg, n.first_contact_deg, "deg crank"),
             ("flank switch", c.flank_switch_deg, n.flank_switch_deg, "deg crank"),
             ("energy dissipated", c.energy_dissipated_J * 1e3, n.energy_dissipated_J * 1e3,
              "mJ"),
             ("residual wheel speed", c.residual_speed_rad_s, n.residual_speed_rad_s, "rad/s"),
             ("peak jerk", c.peak_jerk_deg_s3, n.peak_jerk_deg_s3, "deg/s^3")]
    lines.append("")
    for label, a, b, unit in extra:
        lines.append(f"{label:35s} {a:12.4g} {b:12.4g}  {unit}")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    from ..dynamics import plots
    from ..io import design_stamp, output_dir_arg, output_set, save_figure, write_json

    output_dir_arg(args.out)
    margin = anti_backlash_margin(args)
    g = load_case(args)
    params = g.dynamics_parameters
    results = {}
    for kind in ("classic", "combined"):
        res, msgs = run_one(g, kind, args.law)
        for msg in msgs:
            print(f"genevakit compare: warning ({kind}): {msg}", file=sys.stderr)
        results[kind] = res
    if args.optimized:  # issue 11: the optimised law (polynomial or spline) as a third column
        res, msgs = run_optimal(g)
        for msg in msgs:
            print(f"genevakit compare: warning (optimised): {msg}", file=sys.stderr)
        results["optimised"] = res
    for kind, res in results.items():
        for note in res.notes:
            print(f"note ({kind}): {note}")
    setup = results["combined"].setup
    print(f"design {args.file}: e = {g.design.clearance_mm:g} mm, "
          f"n1 = {g.design.crank_speed_rpm:g} rpm, contact model {params.contact_model}")
    print(f"wheel inertia J = {setup['wheel_inertia_kg_m2']:.5g} kg m^2, "
          f"{setup['wheel_inertia_origin']}")
    print(format_table(results))
    if "optimised" in results:
        from ..optimal.command import format_table3

        print()
        print(format_table3(results))
    data = {"design_file": str(args.file),
            "table2_deg_s2": {k: r.metrics.table2() for k, r in results.items()},
            "paper_table2_deg_s2": PAPER_TABLE2,
            "results": {k: r.to_dict() for k, r in results.items()}}
    stem = Path(args.file).stem
    with output_set(args.out, f"compare-{stem}", **design_stamp(args.file)) as out:
        write_json(out / f"{stem}_compare.json", data)
        if not args.no_plots:
            save_figure(plots.plot_comparison(results), out / f"{stem}_compare.png", dpi=120)
        if margin is not None:
            for kind in ("classic", "combined"):
                run_anti_backlash(g, kind, args.law, margin, out / f"{stem}_{kind}")
    for f in out.written:
        print(f"wrote {f}")
    return max(undefined_metrics_exit(r, "compare", k, design=g.design)
               for k, r in results.items())

"""``genevakit simulate FILE``: one index motion with clearance; CSV, metrics JSON, plots.

The ``[dynamics]`` table of the design file sets the parameters
(:class:`~genevakit.dynamics.parameters.DynamicsParameters`); ``--tolerance`` overrides the
solver tolerance. Progress is shown on stderr for runs longer than a second; Ctrl-C or
SIGTERM stops cleanly (the CLI prints "interrupted"; the output set is written whole or not at
all, :func:`genevakit.io.output_set`). Exit code 1 when a Table 2 metric is undefined.
"""

from __future__ import annotations

import argparse
import sys
import warnings
from pathlib import Path
from typing import Any

KINDS = ("combined", "classic")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("file", help="design file (TOML)")
    parser.add_argument("--design", choices=KINDS, default="combined",
                        help="slot to simulate: combined contour (default) or classic straight")
    parser.add_argument("--out", default="out/dynamics", help="output directory")
    add_run_arguments(parser)


def add_run_arguments(parser: argparse.ArgumentParser) -> None:
    """Options shared with ``compare``."""
    parser.add_argument("--tolerance", type=float, default=None,
                        help="solver tolerance (overrides [dynamics] tolerance)")
    parser.add_argument("--no-plots", action="store_true", help="skip the figures")
    parser.add_argument("--law", choices=("solved", "given"), default="solved",
                        help="combined contour from the solved synthesis (default) or from the "
                             "file's [synthesis] coefficients")
    parser.add_argument("--anti-backlash", nargs="?", const="0.1", default=None,
                        metavar="MARGIN",
                        help="also compute the anti-backlash brake torque (margin over the "
                             "kinematic minimum, default 0.1), run with it and report")


def anti_backlash_margin(args: argparse.Namespace) -> float | None:
    """The ``--anti-backlash`` margin (None: not asked for); ParameterError if not a number."""
    value = getattr(args, "anti_backlash", None)
    if value is None:
        return None
    from ..dynamics.anti_backlash import validate_margin
    from ..errors import ParameterError

    try:
        margin = float(value)
    except ValueError:
        raise ParameterError("--anti-backlash", value,
                             "a margin over the kinematic minimum, e.g. 0.1 for 10 %") from None
    return validate_margin(margin, "--anti-backlash")


def run_anti_backlash(g: Any, kind: str, law: str, margin: float, base: Any) -> Any:
    """Anti-backlash torque of ``kind`` (:mod:`genevakit.dynamics.anti_backlash`): prints its
    summary, writes ``{base}_anti_backlash.json`` and the braked run's CSV; returns it."""
    from ..dynamics.anti_backlash import anti_backlash
    from ..io import write_csv, write_json

    ab = anti_backlash(g, kind, margin, law if kind == "combined" else "solved")
    print(ab.summary())
    write_json(f"{base}_anti_backlash.json", ab.to_dict())
    braked = g.simulate(kind, law if kind == "combined" else "solved", warn=False,
                        brake_torque_N_m=ab.recommended_torque_N_m)
    write_csv(f"{base}_braked_dynamics.csv", braked.to_columns(), fmt="%.15g")
    return ab


def load_case(args: argparse.Namespace) -> Any:
    """The Geneva of the design file, with ``--tolerance`` applied.

    The combined contour follows the solved synthesis unless ``--law given``: the file's
    ``coefficients`` are meant to be checked (``genevakit design``), and the paper's printed
    ones do not make a valid slot.
    """
    from ..geneva import Geneva

    g = Geneva.from_file(args.file)
    if args.tolerance is not None:
        g = g.replace(**{"dynamics.tolerance": args.tolerance})
    if args.law == "given":
        g.program("combined", "given")  # fails early without coefficients
        law = g.given_law
        if law is not None and not law.satisfies_conditions:
            from ..errors import ParameterError

            worst = max(law.residuals, key=lambda r: r.designer_residual)
            raise ParameterError(
                "--law", "given",
                f"coefficients that satisfy their boundary conditions: the file's miss "
                f"{worst.where} beta^({worst.order}) by {worst.residual:+.4g} rad/rad^"
                f"{worst.order} (the slot would jump there, the pin strike a step); "
                f"'genevakit design' lists every residual, --law solved simulates the solved "
                f"law")
    return g


def check_simulatable(g: Any, kind: str, law: str = "solved") -> None:
    """Refuse a slot whose flank cuts into the pin's own path (the design checks
    far_flank_clearance / own_flank_clearance below zero): the run would start in deep
    penetration and end in a step-size failure that names the wrong cause."""
    from ..checks import run_checks
    from ..errors import DesignError

    rep = g.checks(kind) if law == "solved" else run_checks(g.program(kind, law))
    half_e = 0.5 * g.design.clearance_mm
    for name in ("far_flank_clearance", "own_flank_clearance"):
        c = rep[name]
        # the check's limit is e/2 less its round-off allowance: below limit - e/2 they overlap
        if not c.value >= c.limit - half_e:
            raise DesignError(
                "design", kind,
                f"a slot the pin fits in: its {kind} slot fails {name} (gap {c.value:.4g} mm: "
                f"the flank cuts {-c.value:.4g} mm into the pin's path, so a dynamics run "
                f"would start inside the flank); 'genevakit design' shows its checks")


def run_one(g: Any, kind: str, law: str) -> tuple[Any, list[str]]:
    """Simulate one slot kind; returns the result and the warnings raised."""
    from ..dynamics.parameters import GenevaWarning
    from .progress import Progress

    check_simulatable(g, kind, law if kind == "combined" else "solved")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", GenevaWarning)
        res = g.simulate(kind, law if kind == "combined" else "solved",
                         progress=Progress(f"simulate {kind}"))
    msgs = [str(w.message) for w in caught if issubclass(w.category, GenevaWarning)]
    return res, msgs


def run(args: argparse.Namespace) -> int:
    from ..dynamics import plots
    from ..io import design_stamp, output_dir_arg, output_set, save_figure, write_csv, write_json

    output_dir_arg(args.out)
    margin = anti_backlash_margin(args)
    g = load_case(args)
    params = g.dynamics_parameters
    res, msgs = run_one(g, args.design, args.law)
    for msg in msgs:
        print(f"genevakit simulate: warning: {msg}", file=sys.stderr)
    d = g.design
    print(f"design {args.file}: {args.design} slot, e = {d.clearance_mm:g} mm, "
          f"n1 = {d.crank_speed_rpm:g} rpm, contact model {params.contact_model}")
    print(f"wheel inertia J = {res.setup['wheel_inertia_kg_m2']:.5g} kg m^2, "
          f"{res.setup['wheel_inertia_origin']}; load inertia {params.load_inertia_kg_m2:g} "
          f"kg m^2")
    for note in res.notes:
        print(f"note: {note}")
    print(res.summary())
    stem = f"{Path(args.file).stem}_{args.design}"
    with output_set(args.out, f"simulate-{stem}", **design_stamp(args.file)) as out:
        base = out / stem
        write_csv(f"{base}_dynamics.csv", res.to_columns(), fmt="%.15g")
        write_json(f"{base}_metrics.json", res.to_dict())
        if not args.no_plots:
            save_figure(plots.plot_acceleration(res), f"{base}_accel.png", dpi=120)
            save_figure(plots.plot_contact_force(res), f"{base}_force.png", dpi=120)
        if margin is not None:
            run_anti_backlash(g, args.design, args.law, margin, base)
    for f in out.written:
        print(f"wrote {f}")
    return undefined_metrics_exit(res, "simulate", design=d)


#: Deepest penetration of the pin into a flank, as a fraction of the pin radius, for which a
#: run is taken for a valid index motion (the contact laws are for small deformations). [-]
MAX_PENETRATION_FRACTION = 0.1


def untrustworthy(res: Any, design: Any) -> list[str]:
    """Why a finished run is not a valid index motion ([] if it is): Table 2 metrics
    undefined (NaN: the run shows no event they are anchored at), or the pin sank deeper than
    r / 10 into a flank (the contact law is far outside its validity)."""
    import math

    import numpy as np

    why = []
    bad = [k for k, v in res.metrics.table2().items()
           if isinstance(v, float) and not math.isfinite(v)]
    if not math.isfinite(res.metrics.flank_switch_deg):
        bad.append("flank switch")
    if bad:
        why.append(f"{', '.join(bad)} undefined: the run shows no such event (no flank "
                   f"switch, contact lost, or a vibration that never settles into a smooth "
                   f"part); its Table 2 is incomplete")
    depth = float(np.nanmax(np.asarray(res.to_columns()["penetration_mm"]), initial=0.0))
    limit = MAX_PENETRATION_FRACTION * design.pin_radius_mm
    if not depth <= limit:
        why.append(f"the pin sank {depth:.4g} mm into a flank (more than r/10 = {limit:.4g} mm):"
                   f" the contact law is far outside its validity at this speed and inertia, "
                   f"its figures are meaningless")
    return why


def undefined_metrics_exit(res: Any, command: str, kind: str = "", *, design: Any) -> int:
    """1 (with a warning on stderr) if the run is not a valid index motion
    (:func:`untrustworthy`), else 0."""
    why = untrustworthy(res, design)
    label = f" ({kind})" if kind else ""
    for reason in why:
        print(f"genevakit {command}: warning{label}: {reason}", file=sys.stderr)
    return 1 if why else 0

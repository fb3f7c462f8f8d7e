"""``genevakit simulate FILE``: one index motion with clearance; CSV, metrics JSON, plots.

The ``[dynamics]`` table of the design file sets the parameters
(:class:`~genevakit.dynamics.parameters.DynamicsParameters`); ``--tolerance`` overrides the
solver tolerance. The combined slot follows the design's law (``--law`` another, for
comparison). Progress is shown on stderr for runs longer than a second; Ctrl-C or SIGTERM
stops cleanly (the CLI prints "interrupted"; the output set is written whole or not at all,
:func:`genevakit.io.output_set`). Exit code: the verdict of the simulated slot
(:meth:`genevakit.Geneva.verdict` with its dynamics): 0 it passes, 1 it fails.
"""

from __future__ import annotations

import argparse
import sys
import warnings
from pathlib import Path
from typing import Any

KINDS = ("combined", "classic")
#: ``--law`` choices: the design's own ([synthesis] law) or one by name.
LAW_CHOICES = ("design", "solved", "septic", "given", "optimal")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the arguments of ``genevakit simulate`` (FILE, ``--design``, ``--out``, the run options).

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The parser of the ``simulate`` subcommand.
    """
    parser.add_argument("file", help="design file (TOML)")
    parser.add_argument("--design", choices=KINDS, default="combined",
                        help="slot to simulate: combined contour (default) or classic straight")
    parser.add_argument("--out", default="out/dynamics", help="output directory")
    add_run_arguments(parser)


def add_run_arguments(parser: argparse.ArgumentParser) -> None:
    """Options shared with ``compare``.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The parser of the ``simulate`` or ``compare`` subcommand; gets ``--tolerance``,
        ``--no-plots``, ``--law`` and ``--anti-backlash``.
    """
    parser.add_argument("--tolerance", type=float, default=None,
                        help="solver tolerance (overrides [dynamics] tolerance)")
    parser.add_argument("--no-plots", action="store_true", help="skip the figures")
    parser.add_argument("--law", choices=LAW_CHOICES, default="design",
                        help="the combined slot's law: the design's own ([synthesis] law, "
                             "default), or solved (septic), given, optimal for comparison")
    parser.add_argument("--anti-backlash", nargs="?", const="0.1", default=None,
                        metavar="MARGIN",
                        help="also compute the anti-backlash brake torque (margin over the "
                             "kinematic minimum, default 0.1), run with it and report")


def law_of(args: argparse.Namespace) -> str | None:
    """The ``--law`` of a run: None for the design's own.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``law`` (one of :data:`LAW_CHOICES`).

    Returns
    -------
    str or None
        The law's name, or None when ``--law design``.
    """
    return None if args.law == "design" else str(args.law)


def anti_backlash_margin(args: argparse.Namespace) -> float | None:
    """The ``--anti-backlash`` margin (None: not asked for); ParameterError if not a number.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments; ``anti_backlash`` is the option's text, or None.

    Returns
    -------
    float or None
        The margin over the kinematic minimum torque, a fraction (0.1 for 10 %), or None.

    Raises
    ------
    ParameterError
        If the value is not a number or not a valid margin.
    """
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


def run_anti_backlash(g: Any, kind: str, law: str | None, margin: float, base: Any) -> Any:
    """Anti-backlash torque of ``kind`` (:meth:`genevakit.Geneva.anti_backlash`): prints its
    summary, writes ``{base}_anti_backlash.json`` and the braked run's CSV; returns it.

    Parameters
    ----------
    g : Geneva
        The design.
    kind : str
        The slot, ``"classic"`` or ``"combined"``.
    law : str or None
        The combined slot's law by name; None for the design's own.
    margin : float
        The margin over the kinematic minimum torque, a fraction (0.1 for 10 %).
    base : str or pathlib.Path
        The path prefix of the files written (directory and stem).

    Returns
    -------
    AntiBacklash
        The anti-backlash analysis (:class:`~genevakit.dynamics.anti_backlash.AntiBacklash`).
    """
    from ..io import write_csv, write_json
    from .columns import in_degrees

    ab = g.anti_backlash(kind, margin, law)
    print(ab.summary())
    write_json(f"{base}_anti_backlash.json", ab.to_dict())
    braked = g.simulate(kind, law, warn=False, brake_torque_N_m=ab.recommended_torque_N_m)
    write_csv(f"{base}_braked_dynamics.csv", in_degrees(braked.to_columns()), fmt="%.15g")
    return ab


def load_case(args: argparse.Namespace) -> Any:
    """The Geneva of the design file, with ``--tolerance`` applied; a ``--law`` the design
    cannot provide (no coefficients, no objective) fails here, before any work.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments: ``file``, ``tolerance`` and ``law``.

    Returns
    -------
    Geneva
        The design (:class:`genevakit.Geneva`).
    """
    from ..geneva import Geneva

    g = Geneva.from_file(args.file)
    if args.tolerance is not None:
        g = g.replace(**{"dynamics.tolerance": args.tolerance})
    law = law_of(args)
    if law is not None:
        g.program("combined", law)
    return g


def run_one(g: Any, kind: str, law: str | None, label: str = "") -> tuple[Any, list[str]]:
    """Simulate one slot kind with progress; returns the result and the warnings raised.

    Parameters
    ----------
    g : Geneva
        The design.
    kind : str
        The slot, ``"classic"`` or ``"combined"``.
    law : str or None
        The combined slot's law by name (None: the design's own); ignored for the classic slot.
    label : str, optional
        The progress label; default ``kind``.

    Returns
    -------
    result : DynamicsResult
        The simulation (:meth:`genevakit.Geneva.simulate`).
    warnings : list of str
        The messages of the :class:`~genevakit.errors.GenevaWarning` raised while simulating.
    """
    from ..errors import GenevaWarning
    from ..progress import Progress

    with warnings.catch_warnings(record=True) as caught, \
            Progress(f"simulate {label or kind}") as bar:  # its line ended if interrupted
        warnings.simplefilter("always", GenevaWarning)
        res = g.simulate(kind, law if kind == "combined" else None, progress=bar)
    msgs = [str(w.message) for w in caught if issubclass(w.category, GenevaWarning)]
    return res, msgs


def run(args: argparse.Namespace) -> int:
    """Run ``genevakit simulate``: one index motion with clearance, printed and written.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments (see :func:`add_arguments`).

    Returns
    -------
    int
        The exit code: 0 if the simulated slot's verdict with its dynamics passes, 1 if not.
    """
    from ..dynamics import plots
    from ..io import design_stamp, output_dir_arg, output_set, save_figure, write_csv, write_json
    from .columns import described_in_degrees, in_degrees

    output_dir_arg(args.out)
    margin = anti_backlash_margin(args)
    g = load_case(args)
    law = law_of(args) if args.design == "combined" else None
    params = g.dynamics_parameters
    res, msgs = run_one(g, args.design, law)
    for msg in msgs:
        print(f"genevakit simulate: warning: {msg}", file=sys.stderr)
    d = res.design
    print(f"design {args.file}: {args.design} slot"
          + (f" ({g.program('combined', law).law.source} law)" if args.design == "combined"
             else "")
          + f", e = {d.clearance_mm:g} mm, n1 = {d.crank_speed_rpm:g} rpm, contact model "
            f"{params.contact_model}"
          + (f"; a load of {params.load_inertia_kg_m2:g} kg m² on the wheel's J below"
             if params.load_inertia_kg_m2 else ""))  # the inertia once: the J line
    from ..dynamics.trust import missing_events

    for note in (*res.notes, *missing_events(res)):
        print(f"note: {note}")
    print(res.summary())
    stem = f"{Path(args.file).stem}_{args.design}"
    with output_set(args.out, f"simulate-{stem}", **design_stamp(args.file)) as out:
        base = out / stem
        write_csv(f"{base}_dynamics.csv", in_degrees(res.to_columns()), fmt="%.15g")
        data = res.to_dict()
        data["columns"] = described_in_degrees(data["columns"])  # those of the CSV beside it
        write_json(f"{base}_metrics.json", data)
        if not args.no_plots:
            tag: dict[str, Any] = {"name": Path(args.file).stem, "law": law or g.law_name}
            save_figure(plots.plot_acceleration(res, **tag), f"{base}_accel.png", dpi=120)
            save_figure(plots.plot_contact_force(res, **tag), f"{base}_force.png", dpi=120)
        if margin is not None:
            run_anti_backlash(g, args.design, law, margin, base)
    for f in out.written:
        print(f"wrote {f}")
    return verdict_exit(g, args.design, "simulate", law)


def verdict_exit(g: Any, kind: str, command: str, law: str | None = None) -> int:
    """The exit code of a dynamics command: 0 if the slot's verdict with its dynamics passes
    (:meth:`genevakit.Geneva.verdict`), else 1 with the verdict on stderr.

    Parameters
    ----------
    g : Geneva
        The design.
    kind : str
        The slot, ``"classic"`` or ``"combined"``.
    command : str
        The command's name, for the message on stderr.
    law : str or None, optional
        The combined slot's law by name; default None, the design's own.

    Returns
    -------
    int
        0 if the verdict passes, else 1.
    """
    verdict = g.verdict(kind, law, dynamics=True)
    if verdict.passed:
        return 0
    print(f"genevakit {command}: {verdict.format()}", file=sys.stderr)
    return 1

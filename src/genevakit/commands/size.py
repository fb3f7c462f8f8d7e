"""``genevakit size FILE [--out DIR]``: drive torque, contact stress, pin, bearings, wear.

With ``--requirements`` FILE is a requirements file instead (:mod:`genevakit.requirements`): the
command writes the design it derives as ``design.toml`` into DIR and
sizes it. Exit code: the design's verdict with its sizing (:meth:`genevakit.Geneva.verdict`):
0 it passes, 1 it fails; 2: bad input.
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
        print(g.size().format())
        return _verdict(g)
    output_dir_arg(args.out)
    with output_set(args.out, "size", **design_stamp(args.file)) as out:
        path = args.file
        if args.requirements:
            from ..requirements import design_from_requirements_file

            req = design_from_requirements_file(path)
            write_text(out / "design.toml", req.toml)
            print(req.format())
            path = str(out / "design.toml")
        g = Geneva.from_file(path)
        result = g.size()
        print(result.format())
        _write(result, out.path, args)
    print(f"\nwrote {', '.join(p.name for p in out.written)} into {out.target}")
    return _verdict(g)


def _verdict(g: Any) -> int:
    """0 if the design's verdict with its sizing passes, else 1 (the verdict printed)."""
    verdict = g.verdict(sizing=True)
    print(verdict.format())
    return 0 if verdict.passed else 1


def _write(result: Any, out: Path, args: argparse.Namespace) -> None:
    from ..io import save_figure, write_json

    write_json(out / "sizing.json", result.to_dict())
    if not args.no_plots:
        from ..sizing.plots import bearing_figure, pressure_figure, torque_figure, wear_figure

        for name, fn in (("torque", torque_figure), ("pressure", pressure_figure),
                         ("wear", wear_figure), ("bearings", bearing_figure)):
            save_figure(fn(result, name=Path(args.file).stem), out / f"sizing_{name}.png", dpi=120)

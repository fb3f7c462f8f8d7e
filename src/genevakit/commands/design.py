"""``genevakit design FILE [--out DIR]``: synthesis, checks, contour files and plots.

The combined slot's contours, motion and checks are those of the design's law ([synthesis]
``law``); with an objective, the optimised law is shown beside the classic and the septic.
Exit code: the design's verdict (:meth:`genevakit.Geneva.verdict`): 0 it passes, 1 it fails.
"""

from __future__ import annotations

import argparse
from typing import Any

#: Bounds of --samples: contour points from mouth to slot bottom (1e5 takes a few seconds).
MIN_SAMPLES, MAX_SAMPLES = 16, 100_000
#: Seconds of writing before the progress bar shows (on a terminal): the files alone take a
#: fraction of a second, the plots a few seconds. [s]
PROGRESS_DELAY_S = 1.0


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the arguments of ``genevakit design`` (FILE, ``--out``, ``--samples``, ``--no-plots``).

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The parser of the ``design`` subcommand.
    """
    parser.add_argument("file", help="design file (TOML, mm / deg / rpm)")
    parser.add_argument("--out", metavar="DIR", default=None,
                        help="write summary.json, contours CSV and PNG plots into DIR")
    parser.add_argument("--samples", type=int, default=None, metavar="N",
                        help=f"contour points from mouth to slot bottom ({MIN_SAMPLES}.."
                             f"{MAX_SAMPLES}; default: the checks' contours)")
    parser.add_argument("--no-plots", action="store_true", help="skip the PNG plots")


def run(args: argparse.Namespace) -> int:
    """Run ``genevakit design``: print the design's summary and write its files into ``--out``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments (see :func:`add_arguments`).

    Returns
    -------
    int
        The exit code: 0 if the design's verdict passes, 1 if not.

    Raises
    ------
    ParameterError
        If ``--samples`` is outside [``MIN_SAMPLES``, ``MAX_SAMPLES``].
    """
    from ..checks import CHECK_SAMPLES
    from ..errors import ParameterError
    from ..geneva import CONTOUR_SAMPLES, Geneva
    from ..io import design_stamp, output_dir_arg, output_set

    if args.samples is None:
        args.samples = CONTOUR_SAMPLES
    if not MIN_SAMPLES <= args.samples <= MAX_SAMPLES:
        raise ParameterError("--samples", args.samples,
                             f"an integer in [{MIN_SAMPLES}, {MAX_SAMPLES}] (contour points of "
                             f"the files; the checks use {CHECK_SAMPLES} and refine themselves)")
    if args.out is not None:
        output_dir_arg(args.out)
    g = Geneva.from_file(args.file)
    summary = g.summary()
    print(summary.format())
    optimal = g.optimal  # with a [synthesis] objective: the optimised law side by side
    if optimal is not None:
        print()
        print(optimal.format())
    if args.out is not None:
        with output_set(args.out, "design", **design_stamp(args.file)) as out:
            _write(g, summary, optimal, out, args)
        print(f"\nwrote {', '.join(p.name for p in out.written)} into {out.target}")
    return 0 if summary.verdict.passed else 1


def _write(g: Any, summary: Any, optimal: Any, out: Any, args: argparse.Namespace) -> None:
    from ..progress import Progress

    phases = ["summary.json", "contour CSV", "motion.csv"]
    if not args.no_plots:
        phases += ["motion.png", "contour PNG"] + ([] if optimal is None else ["optimal PNG"])
    with Progress("genevakit design", phases=phases, delay=PROGRESS_DELAY_S) as bar:
        _write_files(g, summary, optimal, out, args, bar)


def _write_files(g: Any, summary: Any, optimal: Any, out: Any, args: argparse.Namespace,
                 bar: Any) -> None:
    from ..geneva import KINDS
    from ..io import save_figure, write_csv, write_json
    from .columns import in_degrees

    bar.phase("summary.json")
    data = summary.to_dict()
    if optimal is not None:
        data["optimal"] = optimal.to_dict()
    write_json(out / "summary.json", data)
    bar.phase("contour CSV")
    for kind in KINDS:
        write_csv(out / f"contour_{kind}.csv", g.contours(kind, args.samples).to_columns_mm())
    bar.phase("motion.csv")
    state = {p.kind: p.sample(2001) for p in (summary.classic, summary.combined)}
    cols = {"crank_angle_deg": state["classic"].to_dict()["crank_angle_deg"],
            "time_s": state["classic"].time}
    for kind, st in state.items():
        for key, val in st.to_dict().items():
            if key not in ("crank_angle_deg", "time_s"):
                cols[f"{kind}_{key}"] = val
    write_csv(out / "motion.csv", in_degrees(cols))  # deg, deg/s, deg/s², deg/s³
    if not args.no_plots:
        from ..plotting import contour_figure, motion_figure

        bar.phase("motion.png")
        save_figure(motion_figure([summary.classic, summary.combined], name=g.path.stem,
                                  law=g.law_name), out / "motion.png", dpi=120)
        bar.phase("contour PNG")
        for kind in KINDS:
            save_figure(contour_figure(g.program(kind), contours=g.contours(kind, args.samples),
                                       name=g.path.stem, law=g.law_name),
                        out / f"contour_{kind}.png", dpi=120)
        if optimal is not None:
            from .optimal_output import save_optimal_figures

            bar.phase("optimal PNG")
            save_optimal_figures(optimal, out, g.path.stem)

"""``genevakit engagement FILE``: the impact-free engagement study of a design.

Entry and reversal spikes against the clearance for the classic, the combined and the
clearance-compensated slot, each without and with the anti-backlash brake, at J = 1 kg m^2
and the drawn wheel's J, and the entry spike against the wheel's position at release within
its locking play (:mod:`genevakit.engagement`). Writes CSV tables, a Markdown summary, a JSON
file and a plot, as one output set; progress on stderr, Ctrl-C stops cleanly.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from ..engagement import CLEARANCES_MM


def _clearances(text: str) -> list[float]:
    try:
        return [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected comma-separated clearances in mm, e.g. 0.01,0.05,0.1; got {text!r}"
        ) from None


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the arguments of ``genevakit engagement`` (FILE, ``--clearances`` in mm, ``--margin``).

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The parser of the ``engagement`` subcommand.
    """
    parser.add_argument("file", help="design file (TOML)")
    parser.add_argument("--out", default="out/engagement", help="output directory")
    parser.add_argument("--clearances", type=_clearances,
                        default=list(CLEARANCES_MM),
                        help="clearances of the sweep in mm, comma-separated (default "
                             + ",".join(f"{e:g}" for e in CLEARANCES_MM) + ")")
    parser.add_argument("--margin", type=float, default=0.1,
                        help="anti-backlash brake margin over its kinematic minimum "
                             "(default 0.1 = 10 %%)")
    parser.add_argument("--no-plots", action="store_true", help="skip the figure")


def run(args: argparse.Namespace) -> int:
    """Run ``genevakit engagement``: the engagement study of a design, printed and written.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments (see :func:`add_arguments`); clearances in mm.

    Returns
    -------
    int
        The exit code: 0 once the study is written.
    """
    from ..engagement import engagement_study, plot_study
    from ..geneva import Geneva
    from ..io import (
        design_stamp,
        output_dir_arg,
        output_set,
        save_figure,
        write_csv,
        write_json,
        write_text,
    )
    from ..progress import Progress

    output_dir_arg(args.out)
    g = Geneva.from_file(args.file)
    with Progress("engagement study") as bar:  # its line ended if interrupted
        study = engagement_study(g, args.clearances, margin=args.margin, progress=bar)
    text = study.markdown()
    print(text)
    stem = Path(args.file).stem
    with output_set(args.out, f"engagement-{stem}", **design_stamp(args.file)) as out:
        write_csv(out / f"{stem}_engagement_clearance.csv",
                  {k: study.clearance[k].to_numpy() for k in study.clearance.columns})
        write_csv(out / f"{stem}_engagement_play.csv",
                  {k: study.play[k].to_numpy() for k in study.play.columns})
        write_text(out / f"{stem}_engagement.md", text + "\n")
        write_json(out / f"{stem}_engagement.json", study.to_dict())
        if not args.no_plots:
            save_figure(plot_study(study, name=stem, law=g.law_name),
                        out / f"{stem}_engagement.png", dpi=120)
    for f in out.written:
        print(f"wrote {f}")
    return 0

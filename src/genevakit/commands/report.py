"""``genevakit report FILE --out report.html [--pdf [PDF]]``: one self-contained HTML report,
and with ``--pdf`` the same printed to an A4 PDF by headless Chromium (beside the HTML as
``report.pdf`` unless a path is given).

Its header is the design's verdict over what it shows (slot checks, the dynamics, the
drawings); the exit code is that verdict: 0 it passes, 1 it fails (the report is written
either way).
"""

from __future__ import annotations

import argparse
import time


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the arguments of ``genevakit report`` (FILE, ``--out``, ``--pdf``,
    ``--interactive``, ``--no-dynamics``, ``--no-cad``, ``--no-sizing``).

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The parser of the ``report`` subcommand.
    """
    parser.add_argument("file", help="design file (TOML)")
    parser.add_argument("--out", metavar="HTML", default="report.html",
                        help="output file (default: report.html), written atomically")
    parser.add_argument("--pdf", metavar="PDF", nargs="?", const="",
                        help="also print the report to an A4 PDF with headless Chromium "
                             "(default path: the HTML's with .pdf), written atomically")
    parser.add_argument("--interactive", action="store_true",
                        help="inline plotly.js (+4.6 MB) so that a click makes each figure "
                             "zoomable (default: static figures, the page opens at once)")
    parser.add_argument("--no-dynamics", action="store_true", help="skip the dynamics")
    parser.add_argument("--no-cad", action="store_true",
                        help="skip wheel and driver drawings and their checks")
    parser.add_argument("--no-sizing", action="store_true",
                        help="skip the sizing (torque, motor, Hertz, pin, bearings, wear)")


def run(args: argparse.Namespace) -> int:
    """Run ``genevakit report``: write the design's HTML report and print its verdict.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments (see :func:`add_arguments`).

    Returns
    -------
    int
        The exit code: 0 if the verdict over what the report shows passes, 1 if not.
    """
    from pathlib import Path

    from ..geneva import Geneva
    from ..io import output_file_arg
    from ..progress import Progress
    from ..report import write_report
    from ..report.pdf import find_chromium, write_pdf

    output_file_arg(args.out, args.file)
    pdf = None if args.pdf is None else Path(args.pdf or Path(args.out).with_suffix(".pdf"))
    if pdf is not None:
        output_file_arg(str(pdf), args.file, args.out, option="--pdf")
    chromium = find_chromium() if pdf is not None else None  # before any work
    g = Geneva.from_file(args.file)
    start = time.perf_counter()
    with Progress("report") as bar:  # on a terminal only; its line ended if interrupted
        path = write_report(g, args.out, source=str(args.file), dynamics=not args.no_dynamics,
                            cad=not args.no_cad, sizing=not args.no_sizing, progress=bar,
                            interactive=args.interactive)
    size = path.stat().st_size / 1e6
    print(f"wrote {path} ({size:.1f} MB, {time.perf_counter() - start:.1f} s)")
    if pdf is not None:
        t0 = time.perf_counter()
        write_pdf(path, pdf, chromium)
        print(f"wrote {pdf} ({pdf.stat().st_size / 1e6:.1f} MB, {time.perf_counter() - t0:.1f} s)")
    verdict = g.verdict(dynamics=not args.no_dynamics, drawing=not args.no_cad)
    print(verdict.format())
    return 0 if verdict.passed else 1

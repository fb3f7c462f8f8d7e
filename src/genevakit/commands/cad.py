"""``genevakit cad FILE``: wheel and driver outlines, checks, DXF / SVG / GIF (/ STEP) export.

Writes into ``--out`` (default ``out/cad``): ``wheel.dxf``, ``driver.dxf``, ``assembly.dxf``,
``wheel.svg``, ``driver.svg``, ``assembly.svg``, ``index.gif`` (unless ``--no-animation``),
``checks.json`` (checks, mass properties, resolved parameters, the verdict) and, with
``--step``, ``wheel.step`` / ``driver.step`` (needs the optional CAD kernel), with ``--stl``,
``wheel.stl`` / ``driver.stl`` / ``assembly.stl`` (meshes in mm). The combined
slot is drawn with the design's law. Prints the checks table. Exit code: the verdict of the
drawn slot with its drawing checks (:meth:`genevakit.Geneva.verdict`): 0 it passes, 1 it
fails; bad input raises a GenevaError (exit 2).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Any


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the arguments of ``genevakit cad`` (FILE, ``--out``, ``--design``, ...) to ``parser``.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The parser of the ``cad`` subcommand.
    """
    parser.add_argument("file", metavar="FILE", help="design file (TOML); [cad] table optional")
    parser.add_argument("--out", metavar="DIR", default="out/cad",
                        help="output directory (default: out/cad)")
    parser.add_argument("--design", choices=("classic", "combined"), default="combined",
                        help="slot contour (default: combined)")
    parser.add_argument("--no-animation", action="store_true", help="skip the GIF")
    parser.add_argument("--frames", type=int, default=40, help="GIF frames (default: 40)")
    parser.add_argument("--step", action="store_true",
                        help="also write STEP solids (needs the 'step' extra: cadquery-ocp)")
    parser.add_argument("--stl", action="store_true",
                        help="also write STL meshes (wheel.stl, driver.stl, assembly.stl; mm)")
    parser.add_argument("--clearance-search", action="store_true",
                        help="also find the largest running clearance whose locking play keeps "
                             "the entering pin within its gaps (rebuilds the drawing: seconds)")
    parser.add_argument("--assembly-angle-deg", type=float, default=None, metavar="DEG",
                        help="crank angle of the assembly drawings (default: -alpha0, pin "
                             "entering)")


def run(args: argparse.Namespace) -> int:
    """Run ``genevakit cad``: draw, check and export the wheel and driver of a design file.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments (see :func:`add_arguments`); angles in deg.

    Returns
    -------
    int
        The exit code: 0 if the drawn slot's verdict with its drawing checks passes, 1 if not.

    Raises
    ------
    ParameterError
        If ``--frames`` is not in [2, 500] or ``--assembly-angle-deg`` is not finite.
    """
    from ..errors import ParameterError
    from ..geneva import Geneva
    from ..io import design_stamp, output_dir_arg, output_set
    from ..progress import Progress
    from ..validation import number

    if args.frames < 2 or args.frames > 500:
        raise ParameterError("--frames", args.frames, "an integer in [2, 500]")
    if args.assembly_angle_deg is not None:
        number("--assembly-angle-deg", args.assembly_angle_deg)  # finite
    output_dir_arg(args.out)
    g = Geneva.from_file(args.file)
    if args.step:  # fail before the long work if the kernel is missing
        from ..cad.step_export import require_kernel
        require_kernel()
    alpha = None if args.assembly_angle_deg is None else math.radians(args.assembly_angle_deg)
    names = phases(args)
    with Progress("genevakit cad", phases=names) as bar:  # on a terminal only
        bar.phase(names[0])  # the outlines
        model = g.cad(args.design)
        bar.phase(names[1])  # their checks over a crank revolution
        report = g.cad_checks(args.design)
        bar.phase(names[2])  # the locking play (and the clearance search)
        margins = g.mouth_margins(args.design, search=args.clearance_search)
        with output_set(args.out, "cad", **design_stamp(args.file)) as out:
            _write(g, model, report, out.path, args, alpha, bar)
    verdict = g.verdict(args.design, drawing=True)
    print(report.format())
    print(margins.format())
    if not verdict.passed:
        for note in g.design.notes:  # the design's own explanation, e.g. a rounded b
            print(f"  note: {note}")
    resolved = model.resolved
    mass = g.mass_properties(args.design)
    print(f"wheel: mass {mass.mass_kg:.4g} kg, J {mass.polar_moment_kg_m2:.5g} kg m² "
          f"(thickness {resolved.thickness_mm:g} mm, density {resolved.density_kg_m3:g} "
          f"kg/m³)")
    print(f"wrote {len(out.written)} files to {out.target}: "
          f"{', '.join(p.name for p in out.written)}")
    print(verdict.format())
    return 0 if verdict.passed else 1


def phases(args: argparse.Namespace) -> list[str]:
    """The phases of a ``genevakit cad`` run, in order, as its progress bar names them.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments (``clearance_search``, ``no_animation``, ``step``, ``stl``).

    Returns
    -------
    list of str
        ``outline``, ``checks``, ``locking play``, ``DXF``, ``SVG``, then ``GIF``, ``STEP``,
        ``STL`` as asked for, and ``checks.json``.
    """
    return ["outline", "checks",
            "locking play" + (" + clearance search" if args.clearance_search else ""),
            "DXF", "SVG", *(() if args.no_animation else ("GIF",)),
            *(("STEP",) if args.step else ()), *(("STL",) if args.stl else ()), "checks.json"]


def _write(g: Any, model: Any, report: Any, out: Path, args: argparse.Namespace,
           alpha: float | None, bar: Any) -> None:
    from ..cad import dxf_export, svg_export
    from ..io import write_json

    sheet = g.drawing_sheet(args.design)
    bar.phase("DXF")
    written = [dxf_export.write_wheel_dxf(model, out / "wheel.dxf", **sheet),
               dxf_export.write_driver_dxf(model, out / "driver.dxf", **sheet),
               dxf_export.write_assembly_dxf(model, out / "assembly.dxf", alpha, **sheet)]
    bar.phase("SVG")
    written += svg_export.write_svgs(model, out, alpha, **sheet)
    if not args.no_animation:
        from ..cad.animation import write_index_gif
        bar.phase("GIF")
        written.append(write_index_gif(model, out / "index.gif", frames=args.frames))
    if args.step:
        from ..cad.step_export import write_step
        bar.phase("STEP")
        written += write_step(model, out)
    if args.stl:
        from ..cad.stl_export import write_stls
        bar.phase("STL")
        written += write_stls(model, out, alpha)
    bar.phase("checks.json")
    mass = g.mass_properties(args.design)
    summary: dict[str, Any] = {
        "design_file": str(Path(args.file)),
        "design": g.design.to_dict(),
        "model": model.to_dict(),
        "wheel_mass_properties": mass.to_dict(),
        "checks": report.to_dict(),
        "verdict": g.verdict(args.design, drawing=True).to_dict(),
        "locking_play": g.mouth_margins(args.design, search=args.clearance_search).to_dict(),
        "files": [p.name for p in written],
    }
    write_json(out / "checks.json", summary)

"""STEP solids of the wheel and the driver through the OpenCASCADE kernel (optional).

Needs the ``step`` extra (``pip install genevakit[step]``, i.e. ``cadquery-ocp``, the
OpenCASCADE bindings: a wheel of about 100 MB, about 1 GB installed with its VTK dependency).
Without it, :func:`require_kernel` raises :class:`KernelMissingError` with that advice, and
nothing else in genevakit needs the kernel.

The outlines are built from the same primitives as the DXF: lines as line edges, arcs as
circular edges, sampled curves as chains of line edges (the same chords, chord error below the
tolerance), extruded along +z: the wheel and the locking disc by the thickness, the crank plate
(half the thickness) below them, the pin as a cylinder through the wheel's plane. Units: mm.
"""

from __future__ import annotations

import contextlib
import math
import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from ..errors import MissingExtraError, OutputError
from ..io import atomic_path
from .geometry import Arc, Line, Part, Polyline, Profile
from .model import CadModel

EXTRA = "step"
PACKAGE = "cadquery-ocp"


class KernelMissingError(MissingExtraError):
    """The optional CAD kernel for STEP export is not installed."""


def kernel_available() -> bool:
    """True when the OpenCASCADE bindings (package cadquery-ocp, module OCP) import.

    Returns
    -------
    bool
        Whether ``OCP.STEPControl`` imports.
    """
    try:
        import OCP.STEPControl  # noqa: F401
    except ImportError:
        return False
    return True


def require_kernel() -> None:
    """Make sure the STEP kernel is installed.

    Raises
    ------
    KernelMissingError
        If the OpenCASCADE bindings (:func:`kernel_available`) do not import; the message says
        what to install.
    """
    if not kernel_available():
        raise KernelMissingError(
            f"STEP export needs the OpenCASCADE kernel: pip install 'genevakit[{EXTRA}]' "
            f"(package {PACKAGE})")


@contextlib.contextmanager
def _quiet() -> Iterator[None]:
    """Silence OpenCASCADE's transfer statistics, printed to the C-level stdout."""
    try:
        fd = os.dup(1)
    except OSError:
        yield
        return
    try:
        with open(os.devnull, "wb") as null:
            os.dup2(null.fileno(), 1)
            try:
                yield
            finally:
                os.dup2(fd, 1)
    finally:
        os.close(fd)


def _wire(profile: Profile, z: float, tol: float) -> Any:
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge, BRepBuilderAPI_MakeWire
    from OCP.GC import GC_MakeArcOfCircle
    from OCP.gp import gp_Pnt

    def pnt(p: tuple[float, float]) -> Any:
        return gp_Pnt(float(p[0]), float(p[1]), z)

    wire = BRepBuilderAPI_MakeWire()
    for it in profile.items:
        if isinstance(it, Line):
            wire.Add(BRepBuilderAPI_MakeEdge(pnt(it.start), pnt(it.end)).Edge())
        elif isinstance(it, Arc):
            pieces = max(1, math.ceil(abs(it.sweep) / math.pi))  # full circles in halves
            for k in range(pieces):
                t0 = it.start_angle + it.sweep * k / pieces
                t1 = it.start_angle + it.sweep * (k + 1) / pieces
                arc = GC_MakeArcOfCircle(pnt(it.at(t0)), pnt(it.at(0.5 * (t0 + t1))),
                                         pnt(it.at(t1))).Value()
                wire.Add(BRepBuilderAPI_MakeEdge(arc).Edge())
        elif isinstance(it, Polyline):
            v = it.vertices
            for p, q in zip(v[:-1], v[1:], strict=True):
                if math.dist(p, q) > 1e-9:
                    wire.Add(BRepBuilderAPI_MakeEdge(pnt(p), pnt(q)).Edge())
    if not wire.IsDone():
        raise OutputError(f"STEP export: cannot close the outline wire ({len(profile.items)} "
                          f"primitives)")
    return wire.Wire()


def _solid(part: Part, z0: float, height: float) -> Any:
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeFace
    from OCP.BRepPrimAPI import BRepPrimAPI_MakePrism
    from OCP.gp import gp_Vec

    tol = part.tolerance
    face = BRepBuilderAPI_MakeFace(_wire(part.outer, z0, tol), True)
    for hole in part.holes:
        face.Add(_wire(hole, z0, tol))
    if not face.IsDone():
        raise OutputError(f"STEP export: cannot make a face of {part.name}")
    return BRepPrimAPI_MakePrism(face.Face(), gp_Vec(0.0, 0.0, height)).Shape()


def _write(shapes: list[Any], path: Path) -> Path:
    from OCP.IFSelect import IFSelect_ReturnStatus
    from OCP.Interface import Interface_Static
    from OCP.STEPControl import STEPControl_AsIs, STEPControl_Writer

    with _quiet():
        writer = STEPControl_Writer()
        Interface_Static.SetCVal_s("write.step.unit", "MM")
        for s in shapes:
            writer.Transfer(s, STEPControl_AsIs)
        with atomic_path(path) as tmp:
            status = writer.Write(str(tmp))
            if status != IFSelect_ReturnStatus.IFSelect_RetDone:
                raise OutputError(f"STEP export failed for {str(path)!r}: {status}")
    return path


def write_step(model: CadModel, out_dir: str | os.PathLike[str]) -> list[Path]:
    """wheel.step (the wheel, z in [0, t]) and driver.step (locking disc z in [0, t], crank
    plate z in [-t/2, 0], pin z in [0, t]).

    Parameters
    ----------
    model : CadModel
        The model (t: its resolved thickness, mm).
    out_dir : str or os.PathLike
        The output folder (created if missing).

    Returns
    -------
    list of pathlib.Path
        wheel.step and driver.step.

    Raises
    ------
    KernelMissingError
        If the OpenCASCADE kernel is not installed.
    OutputError
        If an outline cannot be made a solid or a file cannot be written.
    """
    require_kernel()
    heights = model.heights()
    d = Path(out_dir)
    wheel = _write([_solid(model.wheel.part, *heights["wheel"])], d / "wheel.step")
    driver = _write([_solid(p, *heights[name]) for name, p in model.driver_parts().items()],
                    d / "driver.step")
    return [wheel, driver]


def step_volumes(path: str | os.PathLike[str]) -> list[float]:
    """Volumes of the solids in a STEP file (reading it back). [mm^3]

    Parameters
    ----------
    path : str or os.PathLike
        The STEP file.

    Returns
    -------
    list of float
        The volume of each solid, in file order. [mm^3]

    Raises
    ------
    KernelMissingError
        If the OpenCASCADE kernel is not installed.
    """
    require_kernel()
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps
    from OCP.STEPControl import STEPControl_Reader
    from OCP.TopAbs import TopAbs_SOLID
    from OCP.TopExp import TopExp_Explorer

    with _quiet():
        reader = STEPControl_Reader()
        reader.ReadFile(str(path))
        reader.TransferRoots()
        shape = reader.OneShape()
    out = []
    exp = TopExp_Explorer(shape, TopAbs_SOLID)
    while exp.More():
        props = GProp_GProps()
        BRepGProp.VolumeProperties_s(exp.Current(), props)
        out.append(props.Mass())
        exp.Next()
    return out

"""STL meshes of the wheel, the driver and the assembly at their thickness, through trimesh.

Each part's outline (outer profile and holes: bore, pin hole, ...) is sampled at the part's
chord tolerance (:meth:`~genevakit.cad.geometry.Part.polygon`, the same chords as the DXF and
the mass properties of the drawn part), triangulated by earcut (mapbox-earcut) and extruded
along +z (``trimesh.creation.extrude_polygon``) to the heights the STEP export gives
(:mod:`~genevakit.cad.step_export`): the wheel and the locking disc z in [0, t], the crank
plate z in [-t/2, 0], the pin z in [0, t] (through the wheel's plane), t the resolved
thickness. Every body is a closed, consistently oriented shell whose volume is its polygon's
area times its height (to rounding).

Files (binary STL, units mm, little-endian float32 coordinates):

* ``wheel.stl`` - the wheel, one body;
* ``driver.stl`` - three bodies, one after the other: the locking disc, the crank plate and
  the pin, as the STEP export has them (separate solids: the pin is a pressed-in part, the disc
  and the plate touch at z = 0 and share the bore's edge there, so a reader that merges the
  file into one shell sees them touching, not fused);
* ``assembly.stl`` - wheel, locking disc, crank plate and pin placed as in ``assembly.dxf``
  (crank angle -alpha0 by default, the pin entering), each body separate; none overlaps
  another (they touch at most at z = 0).

STL has no bodies: a file is a list of triangles. :func:`bodies` gives the meshes in the
order they are written, so ``len(mesh.faces)`` of each tells where it starts in the file.
3MF is not written (trimesh's 3MF export needs networkx and lxml, not dependencies here).
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import OutputError, ParameterError
from ..io import atomic_path
from .geometry import Part
from .model import CadModel

if TYPE_CHECKING:
    import trimesh

#: the files :func:`write_stls` writes (their stems), in order; also the sets of :func:`bodies`
FILES = ("wheel", "driver", "assembly")


def part_mesh(part: Part, z0: float, height: float) -> trimesh.Trimesh:
    """A part's outline extruded from z0 to z0 + height: a closed triangle mesh. [mm]

    Parameters
    ----------
    part : Part
        The part; its outline and holes are sampled at its chord tolerance. [mm]
    z0 : float
        Height of the bottom face. [mm]
    height : float
        Extrusion height, > 0. [mm]

    Returns
    -------
    trimesh.Trimesh
        The prism, outward normals; volume = polygon area x height. [mm, mm^3]

    Raises
    ------
    ParameterError
        If ``height`` is not a positive finite number.
    OutputError
        If the extruded mesh is not a closed shell (an outline earcut cannot triangulate).
    """
    import trimesh

    if not (math.isfinite(height) and height > 0.0):
        raise ParameterError("height", height, "a positive extrusion height in mm")
    mesh = trimesh.creation.extrude_polygon(part.polygon(), height, engine="earcut")
    if z0 != 0.0:
        mesh.apply_translation((0.0, 0.0, z0))
    if not mesh.is_watertight or not mesh.is_winding_consistent:
        raise OutputError(f"STL export: the extruded {part.name} is not a closed shell")
    mesh.metadata["name"] = part.name
    return mesh


def bodies(model: CadModel, which: str, alpha: float | None = None
           ) -> dict[str, trimesh.Trimesh]:
    """The bodies of one STL file, in file order: their name and mesh. [mm]

    Parameters
    ----------
    model : CadModel
        The model (t: its resolved thickness). [mm]
    which : str
        ``"wheel"`` (the wheel, z in [0, t]), ``"driver"`` (locking disc z in [0, t], crank
        plate z in [-t/2, 0], pin z in [0, t], driver frame) or ``"assembly"`` (all four
        placed at crank angle ``alpha``, world frame: wheel axis at the origin, crank axis at
        (a, 0)).
    alpha : float or None, optional
        Crank angle of the assembly (default None: -alpha0, the pin entering, as
        ``assembly.dxf``); unused for the wheel and the driver. [rad]

    Returns
    -------
    dict of str to trimesh.Trimesh
        ``wheel``; or ``locking_disc``, ``crank``, ``pin``; or all four. [mm]

    Raises
    ------
    ParameterError
        If ``which`` is not one of ``FILES``.
    """
    heights = model.heights()
    if which == "wheel":
        parts = {"wheel": model.wheel.part}
    elif which == "driver":
        parts = model.driver_parts()
    elif which == "assembly":
        parts = model.placed(-model.design.alpha0 if alpha is None else alpha)
    else:
        raise ParameterError("which", which, f"one of {', '.join(FILES)}")
    return {name: part_mesh(p, *heights[name]) for name, p in parts.items()}


def write_stl(meshes: dict[str, trimesh.Trimesh], path: str | os.PathLike[str]) -> Path:
    """Write meshes one after the other into one binary STL file, atomically. [mm]

    Parameters
    ----------
    meshes : dict of str to trimesh.Trimesh
        The bodies, in file order (:func:`bodies`). [mm]
    path : str or os.PathLike
        The STL file (its folder is created if missing).

    Returns
    -------
    pathlib.Path
        ``path``.

    Raises
    ------
    OutputError
        If the file cannot be written.
    """
    import trimesh

    mesh = trimesh.util.concatenate(list(meshes.values()))
    data = trimesh.exchange.stl.export_stl(mesh)
    target = Path(path)
    with atomic_path(target) as tmp:
        tmp.write_bytes(data)
    return target


def write_stls(model: CadModel, out_dir: str | os.PathLike[str],
               alpha: float | None = None) -> list[Path]:
    """wheel.stl, driver.stl and assembly.stl of a model (see the module's notes). [mm]

    Parameters
    ----------
    model : CadModel
        The model.
    out_dir : str or os.PathLike
        The output folder (created if missing).
    alpha : float or None, optional
        Crank angle of the assembly (default None: -alpha0, as ``assembly.dxf``). [rad]

    Returns
    -------
    list of pathlib.Path
        wheel.stl, driver.stl, assembly.stl.

    Raises
    ------
    OutputError
        If a body is not a closed shell or a file cannot be written.
    """
    d = Path(out_dir)
    return [write_stl(bodies(model, which, alpha), d / f"{which}.stl") for which in FILES]

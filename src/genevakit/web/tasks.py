"""The heavy work of the live designer, as plain functions of a :class:`~genevakit.Geneva`.

Each task is what one request or job of ``genevakit serve`` computes: the ``/api/evaluate``
answer, the dynamics and CAD sections, the report, the three DXF files. The server runs them
in its worker processes (:mod:`.worker`, :mod:`.pool`), never in its own process, so a
design that is too expensive costs a worker its time and memory budget and nothing else;
:class:`genevakit.web.app.Designer` runs :func:`answer` in-process for the library's own use.
Results are plain picklable data (dicts, str, bytes): they travel back to the server, which
keeps them in its caches.
"""

from __future__ import annotations

import hashlib
import json
import tempfile
import time
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from ..errors import GenevaError, ParameterError
from ..geneva import Geneva
from ..report import build, decimate
from . import state

Progress = Callable[[float, str], None]

#: Design keys that do not change the drawn wheel (the crank speed, the dynamics table).
NON_GEOMETRY = ("crank_speed_rpm", "dynamics")
#: The three drawings of a design, each a DXF file.
DXF_NAMES = ("wheel", "driver", "assembly")


def geometry_key(design_key: str) -> str:
    """A short key of everything in a design key (JSON of the design mapping) that the
    wheel drawing may depend on: all of it but :data:`NON_GEOMETRY`.

    Parameters
    ----------
    design_key : str
        The design's cache key: its design-file mapping as JSON.

    Returns
    -------
    str
        16 hexadecimal digits of the SHA-256 of the rest of the mapping.
    """
    data = {k: v for k, v in json.loads(design_key).items() if k not in NON_GEOMETRY}
    text = json.dumps(data, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def content_key(obj: Any) -> str:
    """A short key of a JSON-able object's content (sha256 of its JSON).

    Parameters
    ----------
    obj : Any
        A JSON-able object, e.g. a figure.

    Returns
    -------
    str
        16 hexadecimal digits of the SHA-256 of its JSON.
    """
    return hashlib.sha256(json.dumps(obj).encode()).hexdigest()[:16]


def animation(g: Geneva, key: str) -> dict[str, Any]:
    """The animation data, named by the geometry it draws (:func:`geometry_key`).

    Parameters
    ----------
    g : Geneva
        The design.
    key : str
        The design's cache key: its design-file mapping as sorted JSON.

    Returns
    -------
    dict
        :func:`genevakit.report.build.animation_data` (parts as SVG paths in mm, the wheel
        angle table) with its ``geometry`` key; ``{"error": message}`` if the wheel cannot be
        drawn.
    """
    try:
        out = build.animation_data(g)
    except GenevaError as exc:  # e.g. slots that merge in the drawn wheel
        return {"error": str(exc)}
    out["geometry"] = geometry_key(key)
    return out


def answer(g: Geneva, key: str, ranges: bool = True) -> dict[str, Any]:
    """The ``/api/evaluate`` answer of a design (``key``: its JSON, see
    :meth:`genevakit.web.app.Designer.design`): kinematics, decimated figures with their
    content keys, the animation and the valid ranges of the controls.

    Parameters
    ----------
    g : Geneva
        The design.
    key : str
        The design's cache key: its design-file mapping as sorted JSON.
    ranges : bool, optional
        Include the valid ranges (default True). The server's evaluate task leaves them out:
        the server finds them itself (validation only) while the worker computes the rest.

    Returns
    -------
    dict
        ``kin`` (:func:`genevakit.report.build.kinematics` with ``figures``,
        ``figure_keys`` and ``animation``), ``ranges`` (:func:`genevakit.web.state.ranges`;
        if asked for) and ``compute_ms``, the time this took [ms].
    """
    t0 = time.perf_counter()
    kin = build.kinematics(g, animation=False)
    kin["figures"] = {k: decimate.figure(f) for k, f in kin["figures"].items()}
    kin["figure_keys"] = {k: content_key(f) for k, f in kin["figures"].items()}
    kin["animation"] = animation(g, key)
    out: dict[str, Any] = {"kin": kin}
    if ranges:
        out["ranges"] = state.ranges(g)
    out["compute_ms"] = round(1e3 * (time.perf_counter() - t0), 1)
    return out


def dxf_files(g: Geneva) -> dict[str, bytes]:
    """The combined slot's wheel, driver and assembly drawings as DXF files (name: bytes).

    Parameters
    ----------
    g : Geneva
        The design.

    Returns
    -------
    dict of str to bytes
        ``wheel.dxf``, ``driver.dxf`` and ``assembly.dxf`` -> the file's content.
    """
    from ..cad import dxf_export

    model = g.cad("combined")
    sheet = g.drawing_sheet("combined")
    with tempfile.TemporaryDirectory(prefix="genevakit-dxf-") as tmp:
        out = Path(tmp)
        files = [dxf_export.write_wheel_dxf(model, out / "wheel.dxf", **sheet),
                 dxf_export.write_driver_dxf(model, out / "driver.dxf", **sheet),
                 dxf_export.write_assembly_dxf(model, out / "assembly.dxf", **sheet)]
        return {p.name: p.read_bytes() for p in files}


def report(g: Geneva, source: str, progress: Progress | None = None) -> str:
    """The design's report as HTML (what ``g`` has computed is not computed again).

    Parameters
    ----------
    g : Geneva
        The design.
    source : str
        Where the design comes from, shown in the report.
    progress : callable, optional
        Called as ``progress(fraction, message)`` while the report is made (default None).

    Returns
    -------
    str
        The report's HTML.
    """
    from ..report import report_html

    return report_html(g, source=source, progress=progress)


def run(name: str, g: Geneva, key: str, args: Mapping[str, Any], progress: Progress) -> Any:
    """Task ``name`` (one of :data:`TASKS`) of design ``g`` (``key``: its JSON).

    Parameters
    ----------
    name : str
        The task: ``"evaluate"`` (the answer without the ranges), ``"dynamics"``,
        ``"cad"``, ``"report"`` or ``"dxf"``.
    g : Geneva
        The design.
    key : str
        The design's cache key: its design-file mapping as sorted JSON.
    args : mapping
        The task's further arguments (the report's ``source``).
    progress : callable
        Called as ``progress(fraction, message)`` by the dynamics, CAD and report tasks.

    Returns
    -------
    Any
        The task's result: a dict (evaluate, dynamics, cad), the HTML (report) or the DXF
        files (dxf), plain picklable data.

    Raises
    ------
    ParameterError
        If ``name`` is not a task.
    """
    if name == "evaluate":
        return answer(g, key, ranges=False)
    if name == "dynamics":
        return build.dynamics_data(g, progress)
    if name == "cad":
        return build.cad_data(g, progress)
    if name == "report":
        return report(g, str(args.get("source", "")), progress)
    if name == "dxf":
        return dxf_files(g)
    raise ParameterError("task", name, f"one of {', '.join(TASKS)}")


#: The tasks :func:`run` knows.
TASKS = ("evaluate", "dynamics", "cad", "report", "dxf")


def warm_up() -> None:
    """Compute one answer of the paper's example, so that a fresh worker has its modules
    imported and its compiled kernels loaded before its first request (about 0.4 s once,
    instead of in the first answer)."""
    g = Geneva(**state.DEFAULT_DESIGN)
    answer(g, json.dumps(g.to_dict(), sort_keys=True), ranges=False)
    from ..cad import dxf_export  # noqa: F401  (the drawings' modules, for the CAD tasks)

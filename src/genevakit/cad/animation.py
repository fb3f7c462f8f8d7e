"""GIF animation of one index motion: wheel, locking disc, crank and pin moving.

Frames run from a little before pin entry to a little after exit. The contact point between
pin and slot is marked, with the side in contact: the +y (driving) flank while the wheel
accelerates (alpha < 0), the -y (braking) flank while it decelerates; during the dwell the
locking disc holds the wheel. Matplotlib draws, Pillow writes the GIF (atomically).
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

import numpy as np
import shapely
from numpy.typing import NDArray
from shapely.geometry import LineString

from ..io import atomic_path
from ..pin_path import pin_in_wheel_frame
from .geometry import Part
from .model import CadModel, wheel_angle

#: Outlines are drawn with this chord tolerance (display only). [mm]
DISPLAY_TOL = 0.05


def _path(part: Part) -> Any:
    from matplotlib.path import Path as MplPath

    poly = part.polygon(DISPLAY_TOL)
    verts: list[NDArray[np.float64]] = []
    codes: list[int] = []
    for ring in [poly.exterior, *poly.interiors]:
        c = np.asarray(ring.coords)
        verts.append(c)
        codes += [int(MplPath.MOVETO)] + [int(MplPath.LINETO)] * (len(c) - 2) \
            + [int(MplPath.CLOSEPOLY)]
    return MplPath(np.concatenate(verts), codes)


def contact_point(model: CadModel, alpha: float) -> tuple[NDArray[np.float64], str] | None:
    """World position of the pin-slot contact point at crank angle alpha and the side in
    contact, or None during the dwell. [mm]

    Parameters
    ----------
    model : CadModel
        The model.
    alpha : float
        Crank angle, in (-pi, pi]. [rad]

    Returns
    -------
    tuple of (numpy.ndarray, str) or None
        The point (x, y) in the world frame [mm] (the nearest point of the flank to the pin
        centre, on the slot drawn at the display tolerance) and a label of the flank in
        contact; None if abs(alpha) > alpha0.
    """
    d = model.design
    if abs(alpha) > d.alpha0:
        return None
    beta = wheel_angle(model, alpha)
    c, s = math.cos(beta), math.sin(beta)
    pin_w = pin_in_wheel_frame(d.center_distance_mm, float(d.crank_radius_mm), alpha, beta)
    half = model.wheel.slot_half_points(DISPLAY_TOL)
    side = 1.0 if alpha <= 0.0 else -1.0
    flank = LineString(half * np.array([1.0, side]))
    q = np.asarray(shapely.shortest_line(shapely.Point(pin_w), flank).coords)[1]
    world = np.array([c * q[0] - s * q[1], s * q[0] + c * q[1]])
    label = ("driving flank (+y): wheel accelerates" if side > 0
             else "braking flank (-y): wheel decelerates")
    return world, label


def write_index_gif(model: CadModel, path: str | os.PathLike[str], frames: int = 40,
                    dpi: int = 120, margin_deg: float = 8.0) -> Path:
    """Write the animation of one index motion to ``path`` (GIF).

    Parameters
    ----------
    model : CadModel
        The model.
    path : str or os.PathLike
        The GIF file to write.
    frames : int, optional
        Number of frames, evenly spaced in crank angle (default 40, shown at 10 per second).
    dpi : int, optional
        Resolution of the frames (default 120).
    margin_deg : float, optional
        Crank angle shown before entry and after exit (default 8). [deg]

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    from matplotlib.animation import FuncAnimation, PillowWriter
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.patches import Circle, PathPatch
    from matplotlib.transforms import Affine2D

    from .. import plot_style as ps

    d = model.design
    a = d.center_distance_mm
    a0 = d.alpha0 + math.radians(margin_deg)
    alphas = np.linspace(-a0, a0, frames)
    fig = Figure(figsize=(5.0, 4.2))  # no pyplot: no global state, any backend
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    rw = model.wheel.outer_radius_mm
    rl = model.driver.locking_disc_radius_mm
    b = model.driver.crank_radius_mm
    ax.set_xlim(a - 1.35 * b - 0.4 * rl, a + 1.2 * rl)
    span = 1.25 * b + 0.1 * rl
    ax.set_ylim(-span, span)
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    wheel = PathPatch(_path(model.wheel.part), facecolor="#9ec5fe", edgecolor="#0b3d91", lw=0.6)
    crank = PathPatch(_path(model.driver.crank), facecolor="none", edgecolor="#1b6e1b",
                      lw=0.5, ls="--")
    disc = PathPatch(_path(model.driver.disc), facecolor="#a7e3a1", edgecolor="#1b6e1b", lw=0.6,
                     alpha=0.9)
    pin = Circle((b, 0.0), d.pin_radius_mm, facecolor="#f4a3a3", edgecolor="#9b1c1c", lw=0.6)
    for patch in (wheel, crank, disc, pin):
        ax.add_patch(patch)
    ax.plot([0.0, a], [0.0, 0.0], color="0.6", lw=0.4, ls="-.")
    mark, = ax.plot([], [], "o", color="#d00000", ms=4, zorder=5)
    ps.style_axes(ax, grid=False)
    text = ax.text(0.02, 0.02, "", transform=ax.transAxes, fontsize=ps.SMALL_PT, va="bottom")
    title = ax.set_title("", fontsize=ps.TEXT_PT)
    del rw

    def draw(i: int) -> Any:
        al = float(alphas[i])
        be = wheel_angle(model, al)
        wheel.set_transform(Affine2D().rotate(be) + ax.transData)
        drv = Affine2D().rotate(math.pi - al).translate(a, 0.0) + ax.transData
        for p in (crank, disc, pin):
            p.set_transform(drv)
        cp = contact_point(model, al)
        if cp is None:
            mark.set_data([], [])
            text.set_text("dwell: the locking disc holds the wheel")
        else:
            mark.set_data([cp[0][0]], [cp[0][1]])
            text.set_text(f"contact: {cp[1]}")
        title.set_text(f"{model.kind} contour   crank {math.degrees(al):+7.2f} deg   "
                       f"wheel {math.degrees(be):+7.2f} deg")
        return wheel, crank, disc, pin, mark, text, title

    anim = FuncAnimation(fig, draw, frames=frames, blit=False)
    with atomic_path(path) as tmp:
        anim.save(str(tmp), writer=PillowWriter(fps=10), dpi=dpi)
    return Path(path)

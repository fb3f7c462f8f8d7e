r"""Exact pin-flank penetration on the design's slot (pure, numba-compiled).

Wheel frame (as :mod:`genevakit.contour`): origin at the wheel centre, x along the engaged
slot's axis towards the mouth, y towards the side the wheel turns to while indexing. The
design's pin-centre path on entry, :math:`-\alpha_0 \le \alpha \le 0`, is (eq. 15)

.. math:: C(\alpha) = \rho(\alpha)\,(\cos\psi, \sin\psi), \quad
          \rho = \sqrt{a^2 + b^2 - 2ab\cos\alpha}, \quad \psi = \varphi(\alpha) - \beta(\alpha)

with the classic angle :math:`\varphi` of eq. (1) and the program's wheel angle
:math:`\beta` (the polynomial of eq. 12 on the curved section, :math:`\psi = 0` on the straight
section :math:`|\alpha| \le \alpha_p` and on a classic slot). The +y flank is the offset of
this path by :math:`r + e/2` along its unit normal :math:`n` (pointing to +y); the -y flank is
its mirror image. For a pin centre P, the foot point :math:`\alpha^*` solves
:math:`(P - C(\alpha^*))\cdot C'(\alpha^*) = 0` (Newton with the analytic derivatives) and the
penetration of the pin circle into the +y flank is exactly

.. math:: \delta = (P - C(\alpha^*))\cdot n(\alpha^*) - e/2,

because the flank is a parallel curve of the path (valid within the curvature radius of the
path, which is metres here against a clearance of 0.1 mm). The -y flank uses the mirrored
point (px, -py). Beyond the slot bottom the straight flank is continued; beyond the mouth
(foot point before alpha = -alpha0) there is no flank: the pin is outside the slot (the mouth
corner is not modelled).
"""

from __future__ import annotations

import math

import numpy as np

from .._kernels import njit  # the AOT module or numba's JIT: see _kernels
from ..pin_path import path_point
from ..program import MotionProgram

#: Newton iterations of the foot-point solve (converges in 2-3 from the radial guess).
NEWTON_ITERATIONS = 8
#: Newton stops when the crank-angle update is below this and keeps the point it evaluated
#: last. The distance to a parallel curve is stationary at the foot point, so a foot-point
#: error eps costs only ~ |C'|^2 kappa eps^2 / 2 < 1e-15 m of penetration. [rad]
NEWTON_TOLERANCE = 1e-7

#: Relative tolerance of the mouth test: a foot point on the mouth itself (to round-off) is
#: still on the flank.
MOUTH_TOLERANCE = 1e-12

#: status of a flank query
INSIDE = 0
OUTSIDE = 1  #: pin centre beyond the mouth: no flank


@njit(cache=True)
def flank_offset(px: float, py: float, a: float, b: float, alpha0: float, alpha_p: float,
                 rho_p: float, rho_e: float, curved: bool,
                 table: np.ndarray) -> tuple[float, float, float, int]:
    """Signed distance s of P from the entry path along its normal, and the normal.

    Returns (s, nx, ny, status): s > 0 on the +y side; the +y-flank penetration is s - e/2.
    status OUTSIDE when the foot point lies beyond the mouth (no flank there). ``table``: the
    curved section's law (:mod:`genevakit.pin_path`).
    """
    if not curved or px <= rho_p:
        # straight section psi = 0, continued beyond the bottom: C = (x, 0), n = (0, 1)
        if px > rho_e * (1.0 + MOUTH_TOLERANCE):
            return 0.0, 0.0, 1.0, OUTSIDE
        return py, 0.0, 1.0, INSIDE
    # radial first guess: rho(alpha) = |P|, alpha in [-alpha0, -alpha_p]
    rp = math.sqrt(px * px + py * py)
    cg = (a * a + b * b - rp * rp) / (2.0 * a * b)
    cg = min(1.0, max(-1.0, cg))
    al = -math.acos(cg)
    lo = -alpha0 - 0.5 * (alpha0 - alpha_p)
    if al < lo:
        al = lo
    if al > -alpha_p:
        al = -alpha_p
    x = y = x1 = y1 = 0.0
    foot = al
    # one path_point call site (the kernel is inlined wherever it is called: a second site
    # would double the compile time of every caller); the extra pass evaluates the point of
    # the last update when Newton has not stopped by itself
    for it in range(NEWTON_ITERATIONS + 1):
        x, y, x1, y1, x2, y2 = path_point(al, a, b, alpha_p, curved, table)
        if it == NEWTON_ITERATIONS:
            break
        dx = px - x
        dy = py - y
        f = dx * x1 + dy * y1
        fp = -(x1 * x1 + y1 * y1) + dx * x2 + dy * y2
        step = f / fp
        foot = al - step
        if abs(step) < NEWTON_TOLERANCE:
            break  # keep the point just evaluated (see NEWTON_TOLERANCE)
        al = foot
    # where the foot point lies: from the Newton estimate, accurate to ~step^2
    if foot < -alpha0 * (1.0 + MOUTH_TOLERANCE):
        return 0.0, 0.0, 1.0, OUTSIDE
    if foot > -alpha_p:  # numerically on the straight side of the junction
        return py, 0.0, 1.0, INSIDE
    norm = math.sqrt(x1 * x1 + y1 * y1)
    nx = y1 / norm
    ny = -x1 / norm
    return (px - x) * nx + (py - y) * ny, nx, ny, INSIDE


def penetration(px: float, py: float, program: MotionProgram) -> tuple[float, float]:
    """Plain-Python helper: (delta_pos, delta_neg) [m] of both flanks of the program's slot for
    a wheel-frame pin centre (px, py) [m]. -inf outside."""
    d = program.design
    rho_p = math.sqrt(d.a**2 + d.b**2 - 2 * d.a * d.b * math.cos(d.alpha_p))
    rho_e = math.sqrt(d.a**2 + d.b**2 - 2 * d.a * d.b * math.cos(d.alpha0))
    out = []
    for y in (py, -py):
        s, _, _, status = flank_offset(px, y, d.a, d.b, d.alpha0, d.alpha_p, rho_p, rho_e,
                                       program.curved, program.path_table)
        out.append(-math.inf if status == OUTSIDE else s - 0.5 * d.e)
    return out[0], out[1]

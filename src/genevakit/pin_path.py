r"""The pin-centre path in the wheel frame and its derivatives: one compiled kernel.

Every consumer of the slot geometry -- the motion program's derivatives, the contours and
checks (vectorised through :func:`path_points` and :func:`law_derivatives`) and the dynamics'
foot-point solve (:func:`path_point`, called per step from :mod:`genevakit.flank`) --
evaluates the path here, so the formula exists once.

**The law table.** The curved (entry) section's wheel angle is a piecewise polynomial in a
local scaled variable: row i of the table is ``[alpha_i, alpha_{i+1}, c_0, ..., c_K]`` and on
that piece

.. math:: \beta(\alpha) = \sum_k c_k t^k, \qquad t = \frac{\alpha - \alpha_i}
          {\alpha_{i+1} - \alpha_i} \in [0, 1],

so that :math:`d^k\beta/d\alpha^k = h^{-k}\, d^k P/dt^k` with :math:`h = \alpha_{i+1} -
\alpha_i`. The paper's septic (eq. 12) is one piece from -alpha0 to -alpha_p with the scaled
coefficients :math:`D_k = C_k L^k` of :mod:`genevakit.synthesis`; a spline has several rows.
A row with fewer coefficients is padded with zeros.

**The path** (eq. 15, wheel frame of :mod:`genevakit.contour`): the pin centre at polar
radius :math:`\rho(\alpha)` and polar angle :math:`\psi = \varphi - \beta` from the slot axis,
with the classic angle :math:`\varphi` of eq. (1), computed as the pin's fixed-frame position
rotated by :math:`-\beta` (no inverse tangent in the hot loop). On the straight section
(:math:`|\alpha| \le \alpha_p`) and on a classic slot :math:`\psi = 0`; on the exit section
the path is the mirror of the entry path, :math:`\psi(\alpha) = -\psi(-\alpha)` (the motion
is odd in alpha).

**The flank's generating path** (:mod:`genevakit.entry_gap`): the driving flank is the
parallel at distance r + e/2 of the pin path shifted along its unit normal n by
:math:`h(\alpha) \le 0` on the curved entry section, :math:`\tilde C = C + h\,n` (h = 0, i.e.
the pin path itself, for an uncompensated slot). :func:`shifted_point` gives it with its
derivatives; h is a law table like beta's (one piece, from -alpha0 to -alpha_p).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ._kernels import A1, A2, B, F, njit  # the AOT module or numba's JIT: see _kernels
from .classic import _derivative as classic_derivative

#: Highest derivative of beta that :func:`law_derivatives` provides.
MAX_ORDER = 4


def law_table(breaks: NDArray[np.float64], coeffs: NDArray[np.float64]) -> NDArray[np.float64]:
    """Pack ``breaks`` (n + 1 crank angles, ascending) [rad] and local coefficients, shape
    (n, K + 1), into the kernel's table, shape (n, K + 3).

    Parameters
    ----------
    breaks : ndarray, shape (n + 1,)
        The pieces' end crank angles, strictly ascending. [rad]
    coeffs : ndarray, shape (n, K + 1)
        Row i: the coefficients c_0..c_K of piece i in its scaled variable t in [0, 1]
        (a 1-D array is one piece), in the unit of the law (rad for beta, m for a shift).

    Returns
    -------
    ndarray, shape (n, K + 3)
        Row i: ``[alpha_i, alpha_{i+1}, c_0, ..., c_K]``, C-contiguous.

    Raises
    ------
    ValueError
        If ``breaks`` is not 1-D, has not n + 1 values, or is not strictly ascending.
    """
    b = np.asarray(breaks, dtype=float)
    c = np.atleast_2d(np.asarray(coeffs, dtype=float))
    if b.ndim != 1 or b.size != c.shape[0] + 1 or not (np.diff(b) > 0.0).all():
        raise ValueError(f"breaks: expected {c.shape[0] + 1} ascending values, got {b!r}")
    if c.ndim != 2:
        raise ValueError(f"coeffs: expected a 1-D or 2-D array, got the shape {c.shape}")
    table = np.empty((c.shape[0], c.shape[1] + 2))
    table[:, 0], table[:, 1], table[:, 2:] = b[:-1], b[1:], c
    return table


#: The table of a slot without a curved section (classic or alpha_p = alpha0): never read.
EMPTY_TABLE = np.zeros((1, 3))


@njit(cache=True)
def _piece(table: np.ndarray, alpha: float) -> int:
    """Index of the row whose interval holds alpha (the first/last row beyond the ends)."""
    n = table.shape[0]
    for i in range(n - 1):
        if alpha < table[i, 1]:
            return i
    return n - 1


@njit(cache=True, export=(A2, F))
def law_derivative(table: np.ndarray,
                   alpha: float) -> tuple[float, float, float, float, float]:
    """beta and its first four alpha-derivatives at one crank angle. [rad/rad^k]

    Horner's scheme carrying the derivatives (each pass multiplies by t and adds the next
    coefficient; d_j accumulates P^(j)/j!), then the chain rule of the scaled variable.
    """
    i = _piece(table, alpha)
    lo = table[i, 0]
    h = table[i, 1] - lo
    t = (alpha - lo) / h
    d0 = d1 = d2 = d3 = d4 = 0.0
    for k in range(table.shape[1] - 1, 1, -1):
        d4 = d4 * t + d3
        d3 = d3 * t + d2
        d2 = d2 * t + d1
        d1 = d1 * t + d0
        d0 = d0 * t + table[i, k]
    return d0, d1 / h, 2.0 * d2 / (h * h), 6.0 * d3 / h**3, 24.0 * d4 / h**4


@njit(cache=True, export=(A2, A1))
def law_derivatives(table: np.ndarray, alpha: np.ndarray) -> np.ndarray:
    """beta^(k), k = 0..4, at crank angles alpha (1-D) [rad]; shape (5, n)."""
    n = alpha.shape[0]
    res = np.empty((MAX_ORDER + 1, n))
    for i in range(n):
        res[0, i], res[1, i], res[2, i], res[3, i], res[4, i] = law_derivative(table, alpha[i])
    return res


@njit(cache=True, export=(F, F, F, F, B, A2))
def program_derivative(alpha: float, lam: float, alpha0: float, alpha_p: float, curved: bool,
                       table: np.ndarray) -> tuple[float, float, float, float, float]:
    """The motion program's beta^(k), k = 0..4, at one crank angle. [rad/rad^k]

    The classic law (:mod:`genevakit.classic`) on the straight section |alpha| <= alpha_p
    (everywhere when not ``curved``), the law table on the entry section, its point mirror
    beta(alpha) = -P(-alpha) on the exit section (d^k beta = (-1)^(k+1) P^(k)(-alpha)); beyond
    the engagement (|alpha| > alpha0) the wheel rests at its end angle (derivatives 0).
    """
    al = alpha
    rest = abs(al) > alpha0
    if rest:  # held at the end angle, beta(+-alpha0)
        al = alpha0 if al > 0.0 else -alpha0
    if curved and al < -alpha_p:
        d0, d1, d2, d3, d4 = law_derivative(table, al)
    elif curved and al > alpha_p:
        d0, d1, d2, d3, d4 = law_derivative(table, -al)
        d0, d2, d4 = -d0, -d2, -d4
    else:
        d0, d1, d2, d3, d4 = classic_derivative(al, lam)
    if rest:
        d1 = d2 = d3 = d4 = 0.0
    return d0, d1, d2, d3, d4


@njit(cache=True, export=(A1, F, F, F, B, A2))
def program_derivatives(alpha: np.ndarray, lam: float, alpha0: float, alpha_p: float,
                        curved: bool, table: np.ndarray) -> np.ndarray:
    """:func:`program_derivative` at crank angles alpha (1-D); shape (5, n). [rad/rad^k]"""
    n = alpha.shape[0]
    out = np.empty((MAX_ORDER + 1, n))
    for i in range(n):
        out[0, i], out[1, i], out[2, i], out[3, i], out[4, i] = program_derivative(
            alpha[i], lam, alpha0, alpha_p, curved, table)
    return out


@njit(cache=True, export=(F, F, F, F, B, A2))
def path_point(alpha: float, a: float, b: float, alpha_p: float, curved: bool,
               table: np.ndarray) -> tuple[float, float, float, float, float, float]:
    r"""Pin centre C, C', C'' in the wheel frame at crank angle alpha: (x, y, x', y', x'', y'').

    [m, m/rad, m/rad^2]; ``curved``: the slot has a curved section (|alpha| > alpha_p uses the
    law table), else psi = 0. The first six values of :func:`path_point3`.
    """
    x, y, x1, y1, x2, y2, _, _ = path_point3(alpha, a, b, alpha_p, curved, table)
    return x, y, x1, y1, x2, y2


@njit(cache=True, export=(F, F, F, F, B, A2))
def path_point3(alpha: float, a: float, b: float, alpha_p: float, curved: bool,
                table: np.ndarray) -> tuple[float, float, float, float, float, float, float,
                                            float]:
    r"""Pin centre C and its first three alpha-derivatives in the wheel frame at crank angle
    alpha: (x, y, x', y', x'', y'', x''', y'''). [m, m/rad, m/rad^2, m/rad^3]

    :func:`path_point3_sc` with the sine and cosine of alpha computed here.
    """
    return path_point3_sc(alpha, math.sin(alpha), math.cos(alpha), a, b, alpha_p, curved,
                          table)


@njit(cache=True, export=(F, F, F, F, F, F, B, A2))
def path_point3_sc(alpha: float, s: float, c: float, a: float, b: float, alpha_p: float,
                   curved: bool, table: np.ndarray) -> tuple[float, float, float, float, float,
                                                             float, float, float]:
    r""":func:`path_point3` given s = sin(alpha) and c = cos(alpha) (the dynamics knows them
    for the crank angle at which it starts the foot-point solve).

    On the curved section eq. (15) is evaluated as the kinematic inversion it describes: the
    pin's fixed-frame position :math:`P = (a - b\cos\alpha, b\sin\alpha)` rotated by
    :math:`-\beta`, :math:`C = R(-\beta) P`, whose polar angle is :math:`\varphi - \beta`
    with the :math:`\varphi` of eq. (1). With :math:`K v = (v_y, -v_x)`,
    :math:`(R(-\beta) v)' = R(-\beta)(v' + \beta' K v)`, so the k-th derivative of C is
    :math:`R(-\beta) U_k`:

    .. math:: U_1 = P' + \beta' K P, \quad
              U_2 = P'' + 2\beta' K P' + \beta'' K P - \beta'^2 P, \quad
              U_3 = U_2' + \beta' K U_2,

    :math:`U_2' = P^{(3)} + 2\beta' K P'' + 3\beta'' K P' + \beta^{(3)} K P -
    2\beta'\beta'' P - \beta'^2 P'`, with :math:`P^{(3)} = -P'`. On the straight section
    :math:`C = (\rho, 0)` with :math:`\rho\rho'' = ab\cos\alpha - \rho'^2` and
    :math:`\rho\rho^{(3)} = -ab\sin\alpha - 3\rho'\rho''`.
    """
    if not (curved and abs(alpha) > alpha_p):
        r0 = math.sqrt(a * a + b * b - 2.0 * a * b * c)  # (15), psi = 0
        r1 = a * b * s / r0
        r2 = (a * b * c - r1 * r1) / r0
        r3 = (-a * b * s - 3.0 * r1 * r2) / r0
        return r0, 0.0, r1, 0.0, r2, 0.0, r3, 0.0
    if alpha < 0.0:
        q0, q1, q2, q3, _ = law_derivative(table, alpha)
    else:  # exit: beta(alpha) = -P(-alpha) (the motion is odd in alpha)
        q0, q1, q2, q3, _ = law_derivative(table, -alpha)
        q0 = -q0
        q2 = -q2
    return curved_point3(s, c, a, b, q0, q1, q2, q3)


@njit(cache=True, export=(F, F, F, F, F, F, F, F))
def curved_point3(s: float, c: float, a: float, b: float, q0: float, q1: float, q2: float,
                  q3: float) -> tuple[float, float, float, float, float, float, float, float]:
    """:func:`path_point3_sc` on the curved section given the wheel angle and its first three
    alpha-derivatives q0..q3 there (beta = q0): C = R(-beta) P and its derivatives."""
    px = a - b * c
    py = b * s
    p1x = b * s
    p1y = b * c
    p2x = b * c
    p2y = -b * s
    u1x = p1x + q1 * py
    u1y = p1y - q1 * px
    u2x = p2x + 2.0 * q1 * p1y + q2 * py - q1 * q1 * px
    u2y = p2y - 2.0 * q1 * p1x - q2 * px - q1 * q1 * py
    # U2' (P''' = -P'), then U3 = U2' + q1 K U2
    v3x = -p1x + 2.0 * q1 * p2y + 3.0 * q2 * p1y + q3 * py - 2.0 * q1 * q2 * px - q1 * q1 * p1x
    v3y = -p1y - 2.0 * q1 * p2x - 3.0 * q2 * p1x - q3 * px - 2.0 * q1 * q2 * py - q1 * q1 * p1y
    u3x = v3x + q1 * u2y
    u3y = v3y - q1 * u2x
    cb = math.cos(q0)
    sb = math.sin(q0)
    return (cb * px + sb * py, -sb * px + cb * py, cb * u1x + sb * u1y, -sb * u1x + cb * u1y,
            cb * u2x + sb * u2y, -sb * u2x + cb * u2y, cb * u3x + sb * u3y,
            -sb * u3x + cb * u3y)


@njit(cache=True, export=(F, F, F, F, F, F, F, F, F, F, F, F))
def shifted_point(x: float, y: float, x1: float, y1: float, x2: float, y2: float, x3: float,
                  y3: float, h: float, h1: float, h2: float,
                  h3: float) -> tuple[float, float, float, float, float, float, float, float]:
    r"""A path point and its first three alpha-derivatives moved by h along the unit normal.

    With :math:`L = |C'|`, the unit tangent :math:`T = C'/L` and the normal
    :math:`n = (T_y, -T_x)` (+y on the entry path), from :math:`C' = L T`:
    :math:`L' = T\cdot C''`, :math:`T' = (C'' - L' T)/L`,
    :math:`L'' = T'\cdot C'' + T\cdot C^{(3)}`,
    :math:`T'' = (C^{(3)} - L'' T - 2 L' T')/L`, and n', n'' likewise turned:

    .. math:: \tilde C = C + h n, \quad \tilde C' = C' + h' n + h n', \quad
              \tilde C'' = C'' + h'' n + 2 h' n' + h n'', \\
              \tilde C^{(3)} \approx C^{(3)} + h^{(3)} n + 3 h'' n' + 3 h' n''

    The third derivative omits :math:`h n^{(3)}` (|h| <= e/2); the others are exact. With
    h identically zero the path comes back unchanged, to the bit.
    """
    ln = math.sqrt(x1 * x1 + y1 * y1)
    tx = x1 / ln
    ty = y1 / ln
    l1 = tx * x2 + ty * y2
    dtx = (x2 - l1 * tx) / ln
    dty = (y2 - l1 * ty) / ln
    l2 = dtx * x2 + dty * y2 + tx * x3 + ty * y3
    ddtx = (x3 - l2 * tx - 2.0 * l1 * dtx) / ln
    ddty = (y3 - l2 * ty - 2.0 * l1 * dty) / ln
    return (x + h * ty, y - h * tx,
            x1 + h1 * ty + h * dty, y1 - h1 * tx - h * dtx,
            x2 + h2 * ty + 2.0 * h1 * dty + h * ddty, y2 - h2 * tx - 2.0 * h1 * dtx - h * ddtx,
            x3 + h3 * ty + 3.0 * h2 * dty + 3.0 * h1 * ddty,
            y3 - h3 * tx - 3.0 * h2 * dtx - 3.0 * h1 * ddtx)


@njit(cache=True, export=(A1, F, F, F, B, A2, A2))
def flank_path_points(alpha: np.ndarray, a: float, b: float, alpha_p: float, curved: bool,
                      table: np.ndarray, shift: np.ndarray) -> np.ndarray:
    """The flank's generating path (the pin path shifted by the law table ``shift`` on the
    curved entry section, alpha < -alpha_p) at crank angles alpha <= 0: shape (3, 2, n) as
    :func:`path_points`. [m, m/rad, m/rad^2]"""
    n = alpha.shape[0]
    out = np.empty((3, 2, n))
    for i in range(n):
        al = alpha[i]
        x, y, x1, y1, x2, y2, x3, y3 = path_point3(al, a, b, alpha_p, curved, table)
        if curved and al < -alpha_p:
            h, h1, h2, h3, _ = law_derivative(shift, al)
            x, y, x1, y1, x2, y2, _, _ = shifted_point(x, y, x1, y1, x2, y2, x3, y3, h, h1,
                                                       h2, h3)
        _store(out, i, x, y, x1, y1, x2, y2)
    return out


@njit(cache=True, export=(F, F, F, F, B, A2, B, A2, F))
def flank_point_xy(al: float, a: float, b: float, alpha_p: float, curved: bool,
                   table: np.ndarray, shifted: bool, shift: np.ndarray,
                   distance: float) -> tuple[float, float]:
    """One point of :func:`flank_points_xy`, at crank angle al <= 0. [m]"""
    x, y, x1, y1, x2, y2, x3, y3 = path_point3(al, a, b, alpha_p, curved, table)
    if shifted and curved and al < -alpha_p:
        h, h1, h2, h3, _ = law_derivative(shift, al)
        x, y, x1, y1, _, _, _, _ = shifted_point(x, y, x1, y1, x2, y2, x3, y3, h, h1, h2, h3)
    n1 = math.hypot(x1, y1)
    if n1 <= 1e-12 * math.hypot(x, y):  # flat: the tangent's limit
        side = -1.0 if al <= 0.0 else 1.0
        n2 = math.hypot(x2, y2)
        tx = side * x2 / n2
        ty = side * y2 / n2
    else:
        tx = x1 / n1
        ty = y1 / n1
    return x + distance * ty, y - distance * tx


@njit(cache=True, export=(A1, F, F, F, B, A2, B, A2, F))
def flank_points_xy(alpha: np.ndarray, a: float, b: float, alpha_p: float, curved: bool,
                    table: np.ndarray, shifted: bool, shift: np.ndarray,
                    distance: float) -> np.ndarray:
    """Points at ``distance`` along the unit normal of the flank's generating path (the pin
    path, shifted by ``shift`` on the curved entry section when ``shifted``) at crank angles
    alpha <= 0: the +y flank for distance r + e/2; shape (2, n). [m]

    The normal is the unit tangent C'/|C'| turned by -90 deg; where C' vanishes (the slot
    bottom, alpha = 0) the tangent's limit -C''/|C''| (+C''/|C''| for alpha > 0), as
    :attr:`genevakit.contour.PathGeometry.tangent`.
    """
    n = alpha.shape[0]
    out = np.empty((2, n))
    for i in range(n):
        out[0, i], out[1, i] = flank_point_xy(alpha[i], a, b, alpha_p, curved, table, shifted,
                                              shift, distance)
    return out


#: Golden-section iterations of :func:`nearest_flank_distance` (the bracket, two sample
#: intervals, shrinks by 0.618^60 ~ 3e-13).
NEAREST_ITERATIONS = 60
#: The golden ratio's conjugate (sqrt(5) - 1) / 2, the golden section's shrink factor.
GOLDEN = 0.6180339887498949


@njit(cache=True)
def _golden_shrink(lo: float, hi: float, x1: float, x2: float, f1: float,
                  f2: float) -> tuple[float, float, float, float, float, float, bool]:
    """One step of a golden-section search for a minimum: the bracket [lo, hi] with its
    inner points x1 < x2 (values f1, f2) shrunk towards the smaller value. Returns
    (lo, hi, x1, x2, f1, f2, left): the new inner point is x1 if ``left`` else x2, its value
    still to be evaluated (the caller's function: one call site in its loop)."""
    if f1 <= f2:
        hi = x2
        x2 = x1
        f2 = f1
        x1 = hi - GOLDEN * (hi - lo)
        return lo, hi, x1, x2, f1, f2, True
    lo = x1
    x1 = x2
    f1 = f2
    x2 = lo + GOLDEN * (hi - lo)
    return lo, hi, x1, x2, f1, f2, False


@njit(cache=True, export=(A1, A2, F, F, F, F, F, B, A2, B, A2, F))
def nearest_flank_distance(s: np.ndarray, xy: np.ndarray, qx: float, qy: float, a: float,
                           b: float, alpha_p: float, curved: bool, table: np.ndarray,
                           shifted: bool, shift: np.ndarray, distance: float) -> float:
    """Smallest distance from the point Q to the flank of :func:`flank_points_xy` at crank
    angles alpha = -s, s over [s[0], s[-1]], given the flank's points ``xy`` (2, n) at the
    increasing parameters ``s``. [m]

    The nearest of the given points, then golden-section search on the two intervals
    around it (the distance is smooth and, this close to its minimum, unimodal; the search
    ends at 3e-13 of the bracket, where the distance is stationary to its square); the
    result is the smallest of every point evaluated, both ends included (a minimum at an end
    may be flat to third order). Exact for a point that is not nearer the flank than the
    points' spacing resolves; else an upper bound.
    """
    n = s.shape[0]
    best = np.inf
    kb = 0
    for i in range(n):
        dist = math.hypot(xy[0, i] - qx, xy[1, i] - qy)
        if dist < best:
            best = dist
            kb = i
    lo = s[max(kb - 1, 0)]
    hi = s[min(kb + 1, n - 1)]
    x1 = hi - GOLDEN * (hi - lo)
    x2 = lo + GOLDEN * (hi - lo)
    f1 = f2 = 0.0
    new_x1 = True
    # the two golden points, then the golden iterations: one loop with one flank_point_xy
    # call site (inlined wherever it is called)
    for it in range(2 + NEAREST_ITERATIONS):
        if it == 0:
            sv = x1
        elif it == 1:
            sv = x2
        else:
            lo, hi, x1, x2, f1, f2, new_x1 = _golden_shrink(lo, hi, x1, x2, f1, f2)
            sv = x1 if new_x1 else x2
        fx, fy = flank_point_xy(-sv, a, b, alpha_p, curved, table, shifted, shift, distance)
        dist = math.hypot(fx - qx, fy - qy)
        best = min(best, dist)
        if it == 0 or (it > 1 and new_x1):
            f1 = dist
        else:
            f2 = dist
    return best


@njit(cache=True)
def _store(out: np.ndarray, i: int, x: float, y: float, x1: float, y1: float, x2: float,
           y2: float) -> None:
    """Point i of a (3, 2, n) path array: the point and its first two derivatives."""
    out[0, 0, i] = x
    out[0, 1, i] = y
    out[1, 0, i] = x1
    out[1, 1, i] = y1
    out[2, 0, i] = x2
    out[2, 1, i] = y2


@njit(cache=True, export=(A1, F, F, F, B, A2))
def path_points(alpha: np.ndarray, a: float, b: float, alpha_p: float, curved: bool,
                table: np.ndarray) -> np.ndarray:
    """:func:`path_point` at crank angles alpha (1-D): shape (3, 2, n), row k the k-th
    alpha-derivative of (x, y). [m, m/rad, m/rad^2]"""
    n = alpha.shape[0]
    out = np.empty((3, 2, n))
    for i in range(n):
        x, y, x1, y1, x2, y2 = path_point(alpha[i], a, b, alpha_p, curved, table)
        _store(out, i, x, y, x1, y1, x2, y2)
    return out


@njit(cache=True, export=(F, F, F, F, F, A2))
def lateral_minimum(lo: float, hi: float, a: float, b: float, alpha_p: float,
                    table: np.ndarray) -> tuple[float, float]:
    """Smallest y of the curved path on [lo, hi] (a bracket of one sampled minimum): golden-
    section search to 1e-13 rad. Returns (alpha [rad], y [m])."""
    # always True, but a typed bool: a literal True would compile a second path_point
    curved = table.shape[0] > 0
    c = hi - GOLDEN * (hi - lo)
    d = lo + GOLDEN * (hi - lo)
    fc = path_point(c, a, b, alpha_p, curved, table)[1]
    fd = path_point(d, a, b, alpha_p, curved, table)[1]
    while hi - lo > 1e-13:
        lo, hi, c, d, fc, fd, left = _golden_shrink(lo, hi, c, d, fc, fd)
        if left:
            fc = path_point(c, a, b, alpha_p, curved, table)[1]
        else:
            fd = path_point(d, a, b, alpha_p, curved, table)[1]
    if fc <= fd:
        return c, fc
    return d, fd


@njit(cache=True, export=(A1, A1, F, F, F, A2))
def entry_side_extremes(alpha: np.ndarray, y: np.ndarray, a: float, b: float,
                        alpha_p: float, table: np.ndarray) -> tuple[float, float, float, int]:
    """(smallest y [m], its crank angle [rad], largest y [m], number of samples) of the pin
    path sampled at increasing crank angles ``alpha`` with lateral offsets ``y``, over the
    curved entry section alpha < -alpha_p only: every local minimum of those samples (ends
    included, ties count) refined by :func:`lateral_minimum` between its neighbours -- the
    last one's bracket out to the junction alpha = -alpha_p, where the section ends -- the
    smallest sample where no refinement is lower. (nan, -alpha_p, nan, 0) without samples.
    """
    n = alpha.shape[0]
    idx = np.empty(n, dtype=np.int64)
    m = 0
    for i in range(n):
        if alpha[i] < -alpha_p:
            idx[m] = i
            m += 1
    if m == 0:
        return np.nan, -alpha_p, np.nan, 0
    best_y = y[idx[0]]
    best_a = alpha[idx[0]]
    top = best_y
    for j in range(m):
        v = y[idx[j]]
        top = max(top, v)
        if v < best_y:  # the first smallest sample (numpy's argmin)
            best_y = v
            best_a = alpha[idx[j]]
    for j in range(m):
        v = y[idx[j]]
        left = y[idx[j - 1]] if j > 0 else np.inf
        right = y[idx[j + 1]] if j + 1 < m else np.inf
        if not (v <= left and v <= right):
            continue
        lo = alpha[idx[max(j - 1, 0)]]
        # the last sample's bracket reaches the junction, where the section ends between it
        # and the first straight sample
        hi = alpha[idx[j + 1]] if j + 1 < m else -alpha_p
        if hi <= lo:
            continue
        a_min, y_min = lateral_minimum(lo, hi, a, b, alpha_p, table)
        if y_min < best_y:
            best_a, best_y = a_min, y_min
    return best_y, best_a, top, m


def pin_in_wheel_frame(a: float, b: float, alpha: Any, beta: Any) -> NDArray[np.float64]:
    """The pin centre in the wheel frame at crank angles ``alpha`` and wheel angles ``beta``
    [rad]: R(-beta) (a - b cos alpha, b sin alpha), shape (2, ...), in the unit of the centre
    distance ``a`` and crank radius ``b`` (the kinematic inversion of eq. 15 for any wheel
    angle, e.g. a simulated one).

    Parameters
    ----------
    a : float
        Centre distance (any length unit, e.g. m).
    b : float
        Crank radius, in the unit of ``a``.
    alpha : array_like
        Crank angles. [rad]
    beta : array_like
        Wheel angles, broadcastable against ``alpha``. [rad]

    Returns
    -------
    ndarray, shape ``(2, ...)``
        The x and y of the pin centre in the wheel frame, in the unit of ``a``.
    """
    al = np.asarray(alpha, dtype=float)
    x = a - b * np.cos(al)
    y = b * np.sin(al)
    c, s = np.cos(beta), np.sin(beta)
    return np.array([c * x + s * y, -s * x + c * y])

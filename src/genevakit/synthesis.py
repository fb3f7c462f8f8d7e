r"""Combined-contour synthesis: the polynomial law of the curved slot section (eq. 4-14).

On the entry section, :math:`-\alpha_0 \le \alpha \le -\alpha_p`, the wheel angle is a polynomial
in :math:`(\alpha + \alpha_0)` (eq. 12)

.. math:: \beta = -\beta_0 + \sum_{k=m+1}^{N} C_k (\alpha + \alpha_0)^k

whose first ``m`` derivatives vanish at entry (eq. 4-6, the paper: m = 2) and whose value and
first ``q`` derivatives equal the classic law at the junction :math:`\alpha = -\alpha_p`
(eq. 7-11, the paper: q = 4), so N = m + q + 1 (the paper: 7, "septic").

The paper's linear system (14) is garbled and is not homogeneous, as its text claims; here it is
derived afresh and solved in the scaled variable :math:`u = (\alpha + \alpha_0)/L`,
:math:`L = \alpha_0 - \alpha_p`, in which it is well conditioned. With
:math:`\beta = -\beta_0 + \sum_k D_k u^k` the raw coefficients are :math:`C_k = D_k / L^k`.
Every boundary condition is then re-evaluated from the coefficients and reported as a residual,
independently of the solve; the same report is produced for coefficients a user types in
(e.g. the paper's printed C3..C7, which do not satisfy its own conditions).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass
from math import factorial
from typing import Any, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import classic
from .design import GenevaDesign
from .errors import ParameterError, SynthesisError
from .pin_path import MAX_ORDER, law_derivatives, law_table

#: Largest scaled residual |value - target| / max(1, |target|, |terms|) of a boundary
#: condition for a valid synthesis (see :attr:`BoundaryResidual.scaled_residual`).
RESIDUAL_TOLERANCE = 1e-10

#: Largest mismatch of a boundary condition as a fraction of the classic law's peak of that
#: derivative (at least 1 rad/rad^k), see :attr:`BoundaryResidual.designer_residual`. [-]
DESIGNER_TOLERANCE = 1e-6

#: Largest term |C_k| L^k of given coefficients over the curved section. [rad] Far above a
#: motion law's own terms (an optimised degree-20 law in monomials reaches ~1e7 with
#: cancelling signs, its residuals still judged by the term sizes), far below overflow.
MAX_TERM_RAD = 1e9

#: The paper's printed design coefficients C3..C7 (section 2.5), raw, alpha in radians.
PAPER_COEFFICIENTS: Mapping[int, float] = {3: 0.7828, 4: -1.2012, 5: 0.9932, 6: -0.4397, 7: 0.0784}


@dataclass(frozen=True)
class BoundaryResidual:
    """One boundary condition: where, which derivative, target, achieved, residual.

    Parameters
    ----------
    where : str
        "entry" (alpha = -alpha0) or "junction" (alpha = -alpha_p).
    order : int
        Derivative order k of beta with respect to alpha.
    target : float
        Required value. [rad/rad^k]
    value : float
        Value of the polynomial. [rad/rad^k]
    magnitude : float, optional
        Sum of the |terms| that make up ``value``. Default 0. [rad/rad^k]
    scale : float, optional
        The designer's scale of this derivative (:func:`designer_scales`, at least
        |target|). Default 1. [rad/rad^k]
    """

    where: str  #: "entry" or "junction"
    order: int  #: derivative order k of beta w.r.t. alpha
    target: float  #: required value [rad / rad^k]
    value: float  #: value of the polynomial [rad / rad^k]
    magnitude: float = 0.0  #: sum of |terms| that make up ``value`` [rad / rad^k]
    scale: float = 1.0  #: the designer's scale of this derivative, :func:`designer_scales`

    @property
    def designer_residual(self) -> float:
        """|residual| / scale: the mismatch as a fraction of the classic law's own size of
        this derivative (its peak over the engagement, at least 1 rad/rad^k, so that small
        quantities are judged absolutely). [-]

        Unlike :attr:`scaled_residual` it does not grow lenient with the size of the
        polynomial's terms: a curved section 1e-7 deg long matches the classic law only in
        name (its beta'''' misses by 1e7), and this says so.
        """
        return abs(self.residual) / self.scale

    @property
    def residual(self) -> float:
        """value - target. [rad / rad^k]"""
        return self.value - self.target

    @property
    def scaled_residual(self) -> float:
        """|residual| / max(1, |target|, magnitude). [-]

        Absolute for small quantities, relative to the size of the polynomial's terms for
        large ones: beta^(3) reaches ~1e3 near alpha = 0 on a 3-slot wheel, where beta^(4) is
        0 and a residual of 1e-10 is round-off of terms of 1e3.
        """
        return abs(self.residual) / max(1.0, abs(self.target), self.magnitude)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready condition: where, order, target, value, residual [rad/rad^k], scaled.

        Returns
        -------
        dict
            Keys "where", "order", "target", "value", "residual", "magnitude"
            [rad/rad^k] and "scaled_residual" [-].
        """
        return {"where": self.where, "order": self.order, "target": self.target,
                "value": self.value, "residual": self.residual,
                "magnitude": self.magnitude, "scaled_residual": self.scaled_residual}


class CurvedLaw(Protocol):
    """What a combined slot's curved-section law provides: the solved or given polynomial
    (:class:`PolynomialLaw`) and the optimised law (:class:`genevakit.optimal.SplineLaw`).

    Parameters
    ----------
    *args, **kwargs
        None: a protocol describes the interface and is not instantiated (calling it raises
        ``TypeError``); make a law with :func:`synthesize`, :func:`from_coefficients` or
        :mod:`genevakit.optimal`.
    """

    @property
    def design(self) -> GenevaDesign:
        """The design the law was made for."""
        ...
    @property
    def entry_order(self) -> int:
        """m: the derivatives of beta held zero at entry (the paper: 2)."""
        ...
    @property
    def junction_order(self) -> int:
        """q: the derivatives of beta matched to the classic law at the junction (the
        paper: 4).
        """
        ...
    @property
    def source(self) -> str:
        """Where the law comes from: "solved", "given" or "optimised (<objective>)"."""
        ...
    @property
    def degree(self) -> int:
        """Polynomial degree N (of one span, for a spline)."""
        ...
    @property
    def coefficients(self) -> tuple[float, ...]:
        """Raw monomial coefficients C_0..C_N of eq. (12), alpha in rad (a single
        polynomial only). [rad/rad^k]
        """
        ...
    @property
    def residuals(self) -> tuple[BoundaryResidual, ...]:
        """Every boundary condition re-evaluated from the coefficients."""
        ...
    @property
    def max_residual(self) -> float:
        """Largest :attr:`BoundaryResidual.scaled_residual`. [-]"""
        ...
    @property
    def max_designer_residual(self) -> float:
        """Largest :attr:`BoundaryResidual.designer_residual`. [-]"""
        ...
    @property
    def satisfies_conditions(self) -> bool:
        """True when every boundary condition holds within the tolerances."""
        ...

    def pieces(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The law as a piecewise polynomial for the path kernel.

        Returns
        -------
        breaks : numpy.ndarray
            Piece ends from -alpha0 to -alpha_p, shape (n + 1,). [rad]
        coeffs : numpy.ndarray
            Shape (n, K + 1): on piece i, beta = sum_k coeffs[i, k] t^k with t in [0, 1] the
            piece's local variable. [rad]
        """
        ...
    def derivatives(self, alpha: ArrayLike, order: int = 4) -> NDArray[np.float64]:
        """beta and its alpha-derivatives on the entry section.

        Parameters
        ----------
        alpha : array_like
            Crank angles in [-alpha0, -alpha_p]. [rad]
        order : int, optional
            Highest derivative.

        Returns
        -------
        numpy.ndarray
            Shape (order + 1,) + alpha.shape; row k is d^k beta / d alpha^k. [rad/rad^k]
        """
        ...
    def to_dict(self) -> dict[str, Any]:
        """JSON-ready law: source, orders, degree, coefficients and residuals."""
        ...


@dataclass(frozen=True, repr=False)
class PolynomialLaw:
    """The entry-section law beta(alpha) = -beta0 + sum_k C_k (alpha + alpha0)^k.

    ``coefficients`` holds C_0..C_N (raw, alpha in radians; C_0 = -beta0). ``source`` is
    "solved" or "given". :attr:`residuals` re-evaluate every boundary condition requested
    (on first access).

    Parameters
    ----------
    design : GenevaDesign
        The design the law was made for.
    entry_order : int
        m: the derivatives of beta held zero at entry (the paper: 2).
    junction_order : int
        q: the derivatives of beta matched to the classic law at the junction (the paper: 4).
    coefficients : tuple of float
        Raw monomial coefficients C_0..C_N in (alpha + alpha0), alpha in rad; C_0 = -beta0.
        [rad/rad^k]
    source : str
        "solved" or "given".
    condition_number : float, optional
        Condition number of the scaled boundary system solved. Default NaN (given
        coefficients, nothing solved).
    """

    design: GenevaDesign
    entry_order: int
    junction_order: int
    coefficients: tuple[float, ...]
    source: str
    condition_number: float = float("nan")

    @functools.cached_property
    def residuals(self) -> tuple[BoundaryResidual, ...]:
        """Every boundary condition, re-evaluated from the raw coefficients C_k
        (independent of the path kernel)."""
        return _residuals(np.asarray(self.coefficients), self.design, self.entry_order,
                          self.junction_order)

    @property
    def degree(self) -> int:
        """Polynomial degree N (the paper: 7). [-]"""
        return len(self.coefficients) - 1

    def __repr__(self) -> str:
        return (f"PolynomialLaw({self.source}, degree {self.degree}, orders "
                f"{self.entry_order}/{self.junction_order}, max scaled residual "
                f"{self.max_residual:.2g})")

    @property
    def max_residual(self) -> float:
        """Largest :attr:`BoundaryResidual.scaled_residual` of the conditions. [-]"""
        return max(r.scaled_residual for r in self.residuals)

    @property
    def max_designer_residual(self) -> float:
        """Largest :attr:`BoundaryResidual.designer_residual` of the conditions. [-]"""
        return max(r.designer_residual for r in self.residuals)

    @property
    def satisfies_conditions(self) -> bool:
        """Every condition holds to round-off of its terms (:data:`RESIDUAL_TOLERANCE`) and
        on the designer's scale (:data:`DESIGNER_TOLERANCE`)."""
        return (self.max_residual <= RESIDUAL_TOLERANCE
                and self.max_designer_residual <= DESIGNER_TOLERANCE)

    @property
    def length(self) -> float:
        """L = alpha0 - alpha_p, the crank angle of the curved section. [rad]"""
        return self.design.alpha0 - self.design.alpha_p

    @property
    def scaled_coefficients(self) -> NDArray[np.float64]:
        """D_k = C_k L^k: beta = sum_k D_k u^k with u = (alpha + alpha0) / L. [rad]"""
        return np.asarray(self.coefficients) * self.length ** np.arange(len(self.coefficients))

    def pieces(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The law as a piecewise polynomial in the local scaled variable (one piece here).

        ``(breaks, coeffs)``: breaks [-alpha0, -alpha_p] [rad]; coeffs shape (1, N + 1), the
        :attr:`scaled_coefficients` D_k (t = u on the single piece).

        Returns
        -------
        breaks : numpy.ndarray
            ``[-alpha0, -alpha_p]``, shape (2,). [rad]
        coeffs : numpy.ndarray
            Shape (1, N + 1): the scaled coefficients D_k. [rad]
        """
        d = self.design
        return np.array([-d.alpha0, -d.alpha_p]), self.scaled_coefficients[None, :]

    @functools.cached_property
    def table(self) -> NDArray[np.float64]:
        """The law in the path kernel's table form (:func:`genevakit.pin_path.law_table`)."""
        return law_table(*self.pieces())

    def derivatives(self, alpha: ArrayLike, order: int = 4) -> NDArray[np.float64]:
        """beta and its alpha-derivatives on the entry section, shape (order + 1, ...).

        Evaluated by the compiled path kernel in the scaled variable u (d^k beta/d alpha^k =
        L^-k d^k P/du^k), which keeps the round-off small when the curved section is short.

        Parameters
        ----------
        alpha : array_like
            Crank angles in [-alpha0, -alpha_p] (the polynomial is continued beyond). [rad]
        order : int, optional
            Highest derivative, 0..4. Default 4.

        Returns
        -------
        numpy.ndarray
            Shape ``(order + 1, *alpha.shape)``; row k is d^k beta / d alpha^k. [rad/rad^k]

        Raises
        ------
        ParameterError
            If ``order`` is not in 0..4.
        """
        if not 0 <= order <= MAX_ORDER:
            raise ParameterError("order", order, f"an integer 0..{MAX_ORDER}")
        al = np.asarray(alpha, dtype=float)
        flat = law_derivatives(self.table, np.ascontiguousarray(al.reshape(-1)))
        return flat[: order + 1].reshape((order + 1, *al.shape))

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready law: source, orders, degree, raw C_k (alpha in rad), residuals.

        Returns
        -------
        dict
            Keys "source", "entry_order", "junction_order", "degree", "coefficients"
            ({"C0": ..., ...} [rad/rad^k]), "condition_number", "max_residual",
            "max_designer_residual", "satisfies_conditions" and "residuals" (each as
            :meth:`BoundaryResidual.to_dict`).
        """
        return {
            "source": self.source,
            "entry_order": self.entry_order,
            "junction_order": self.junction_order,
            "degree": self.degree,
            "coefficients": {f"C{k}": c for k, c in enumerate(self.coefficients)},
            "condition_number": self.condition_number,
            "max_residual": self.max_residual,
            "max_designer_residual": self.max_designer_residual,
            "satisfies_conditions": self.satisfies_conditions,
            "residuals": [r.to_dict() for r in self.residuals],
        }


#: Most derivatives of beta held zero at entry.
MAX_ENTRY_ORDER = 8


def _check_orders(entry_order: int, junction_order: int) -> None:
    if isinstance(entry_order, bool) or not isinstance(entry_order, int) or not (
        1 <= entry_order <= MAX_ENTRY_ORDER
    ):
        raise ParameterError("entry_order", entry_order,
                             f"an integer 1..{MAX_ENTRY_ORDER} (the paper: 2)")
    if isinstance(junction_order, bool) or not isinstance(junction_order, int) or not (
        0 <= junction_order <= classic.MAX_ORDER
    ):
        raise ParameterError(
            "junction_order", junction_order,
            f"an integer 0..{classic.MAX_ORDER} (the paper: 4; higher classic derivatives are "
            "not available in closed form)")


def boundary_targets(design: GenevaDesign, entry_order: int, junction_order: int) -> list[tuple]:
    """(where, order, alpha, target) of every boundary condition, eq. 4-11.

    Parameters
    ----------
    design : GenevaDesign
        The design (alpha0, alpha_p, beta0 and lambda).
    entry_order : int
        m: the derivatives of beta held zero at entry.
    junction_order : int
        q: the derivatives of beta matched to the classic law at the junction, 0..4.

    Returns
    -------
    list of tuple
        ``(where, order, alpha, target)``: "entry" for orders 0..m, then "junction" for
        orders 0..q; alpha [rad], target [rad/rad^k] (-beta0, zeros, the classic law's
        derivatives at -alpha_p).

    References
    ----------
    "The Design of New Geneva Mechanism Contours", eq. (4)-(11).
    """
    entry = [("entry", 0, -design.alpha0, -design.beta0)]  # (4)
    entry += [("entry", k, -design.alpha0, 0.0) for k in range(1, entry_order + 1)]  # (5), (6)
    cl = classic.beta_derivatives(-design.alpha_p, design.lam, junction_order)  # (7)-(11)
    junction = [("junction", k, -design.alpha_p, float(cl[k])) for k in range(junction_order + 1)]
    return entry + junction


def _scaled_derivatives(d: NDArray[np.float64], length: float, x: NDArray[np.float64],
                        order: int) -> NDArray[np.float64]:
    """d^k/d alpha^k of sum_j d_j (x/L)^j, k = 0..order, at x = alpha + alpha0.

    Written out (sum over j >= k of d_j j!/(j-k)! u^(j-k) / L^k) rather than through the path
    kernel, so that the residuals are an evaluation independent of it.
    """
    u = np.asarray(x / length, dtype=float)
    falling, exponents = _falling_factorials(d.size, order)
    table = u[..., None] ** np.arange(d.size)  # u^e, each power once for every k
    out = np.empty((order + 1, *u.shape))
    for k in range(order + 1):
        powers = np.ascontiguousarray(table[..., exponents[k]])  # the sum order of before
        out[k] = (powers * (d * falling[k])).sum(axis=-1) / length**k
    return out


@functools.lru_cache(maxsize=32)
def _falling_factorials(size: int, order: int) -> tuple[NDArray[np.float64],
                                                        NDArray[np.int64]]:
    """Row k: j!/(j-k)! for j >= k, else 0, and the exponents max(j - k, 0), j < size,
    k = 0..order (read-only: the same for every design)."""
    j = np.arange(size)
    falling = np.array([[factorial(i) / factorial(i - k) if i >= k else 0.0 for i in j]
                        for k in range(order + 1)])
    exponents = np.array([np.maximum(j - k, 0) for k in range(order + 1)])
    falling.setflags(write=False)
    exponents.setflags(write=False)
    return falling, exponents


def designer_scales(design: GenevaDesign, n: int = 2001) -> NDArray[np.float64]:
    """max(1, peak |d^k beta/d alpha^k| of the classic law over the engagement), k = 0..4:
    the size a designer reads each derivative against. [rad / rad^k]

    Parameters
    ----------
    design : GenevaDesign
        The design (alpha0 and lambda).
    n : int, optional
        Crank angles sampled over the engagement. Default 2001.

    Returns
    -------
    ndarray, shape (5,)
        The scale of beta^(k), k = 0..4. [rad/rad^k]
    """
    return _designer_scales(design.alpha0, design.lam, n).copy()


@functools.lru_cache(maxsize=8)
def _designer_scales(alpha0: float, lam: float, n: int) -> NDArray[np.float64]:
    """:func:`designer_scales` by the values it depends on (a design's laws share it)."""
    alpha = np.linspace(-alpha0, alpha0, n)
    peaks = np.abs(classic.beta_derivatives(alpha, lam)).max(axis=1)
    return np.maximum(1.0, peaks)


def _residuals(law_coeffs: NDArray[np.float64], design: GenevaDesign, entry_order: int,
               junction_order: int) -> tuple[BoundaryResidual, ...]:
    """Re-evaluate every boundary condition from the raw coefficients C_k."""
    length = design.alpha0 - design.alpha_p
    scaled = law_coeffs * length ** np.arange(len(law_coeffs))
    targets = boundary_targets(design, entry_order, junction_order)
    top = max(k for _, k, _, _ in targets)
    x = np.array([alpha + design.alpha0 for _, _, alpha, _ in targets])
    val = _scaled_derivatives(scaled, length, x, top)
    mag = _scaled_derivatives(np.abs(scaled), length, np.abs(x), top)
    scales = designer_scales(design)
    return tuple(BoundaryResidual(where, k, target, float(val[k, i]), float(mag[k, i]),
                                  float(max(scales[min(k, 4)], abs(target))))
                 for i, (where, k, _, target) in enumerate(targets))


@functools.lru_cache(maxsize=32)
def _boundary_system(m: int, q: int) -> tuple[NDArray[np.float64], NDArray[np.float64], float]:
    """The boundary conditions' matrix of :func:`synthesize` for the orders (m, q),
    row-equilibrated, its row scales and its condition number: the design enters through the
    right-hand side only, so these are the same for every design (read-only arrays).

    Row j: d^j/du^j sum_k D_k u^k at u = 1 (== L^j beta^(j)(-alpha_p), + beta0 for j = 0),
    k = m + 1 .. m + q + 1.
    """
    powers = range(m + 1, m + q + 2)
    mat = np.array([[factorial(k) / factorial(k - j) if k >= j else 0.0 for k in powers]
                    for j in range(q + 1)])
    scale = np.abs(mat).max(axis=1)  # row equilibration: cond ~ 6e3 for the paper's case
    mat /= scale[:, None]
    mat.setflags(write=False)
    scale.setflags(write=False)
    return mat, scale, float(np.linalg.cond(mat))


def synthesize(design: GenevaDesign, entry_order: int = 2,
               junction_order: int = 4) -> PolynomialLaw:
    """Solve the curved-section polynomial of a combined contour.

    Parameters
    ----------
    design : GenevaDesign
        The design (alpha0, alpha_p, beta0 and lambda).
    entry_order : int, optional
        Number m of derivatives of beta held zero at entry (2: zero speed and acceleration, the
        paper; 3 adds zero jerk), 1..8. Default 2.
    junction_order : int, optional
        Highest derivative q matched to the classic law at alpha = -alpha_p (the paper: 4),
        0..4. Default 4.

    Returns
    -------
    PolynomialLaw
        Degree m + q + 1, with the residual of every boundary condition.
    """
    _check_orders(entry_order, junction_order)
    m, q = entry_order, junction_order
    n_unknown = q + 1
    length = design.alpha0 - design.alpha_p  # L
    powers = np.arange(m + 1, m + q + 2)  # k of the unknown D_k
    cl = classic.beta_derivatives(-design.alpha_p, design.lam, q)
    mat, scale, cond = _boundary_system(m, q)
    rhs = np.empty(n_unknown)
    for j in range(n_unknown):
        rhs[j] = length**j * cl[j] + (design.beta0 if j == 0 else 0.0)
    rhs /= scale
    try:
        d = np.linalg.solve(mat, rhs)
    except np.linalg.LinAlgError as exc:  # pragma: no cover - the matrix is never singular
        raise SynthesisError(f"boundary-condition system is singular: {exc}") from exc
    coeffs = np.zeros(m + q + 2)
    coeffs[0] = -design.beta0
    coeffs[m + 1:] = d / length**powers
    return PolynomialLaw(design, m, q, tuple(float(c) for c in coeffs), "solved", cond)


def from_coefficients(design: GenevaDesign, coefficients: Mapping[int, float] | Any,
                      entry_order: int = 2, junction_order: int = 4) -> PolynomialLaw:
    """A law from given raw coefficients {k: C_k} (alpha in rad), with its residuals.

    C_0 defaults to -beta0 and absent coefficients to zero, so the paper's printed
    ``{3: 0.7828, ..., 7: 0.0784}`` can be given as is.

    Parameters
    ----------
    design : GenevaDesign
        The design the law is for.
    coefficients : Mapping of int to float
        Raw coefficients {k: C_k} of (alpha + alpha0)^k, k in 0..20, alpha in rad; each
        term |C_k| (alpha0 - alpha_p)^k at most :data:`MAX_TERM_RAD`. [rad/rad^k]
    entry_order : int, optional
        m: the entry conditions whose residuals are reported, 1..8. Default 2.
    junction_order : int, optional
        q: the junction conditions whose residuals are reported, 0..4. Default 4.

    Returns
    -------
    PolynomialLaw
        The law, source "given", with the residual of every boundary condition.

    Raises
    ------
    ParameterError
        If the orders or the coefficients are invalid.
    """
    _check_orders(entry_order, junction_order)
    if not isinstance(coefficients, Mapping) or not coefficients:
        raise ParameterError("coefficients", coefficients, "a non-empty mapping {k: C_k}")
    cmax = 0
    length = design.alpha0 - design.alpha_p
    for k, v in coefficients.items():
        if isinstance(k, bool) or not isinstance(k, int) or not 0 <= k <= 20:
            raise ParameterError("coefficients", k, "integer powers k in 0..20")
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
            raise ParameterError(f"coefficients[C{k}]", v, "a finite number")
        # the term's size over the curved section, C_k L^k [rad]: beyond MAX_TERM_RAD the
        # polynomial is no motion law (and its evaluation overflows)
        term = abs(float(v)) * length**k
        if not term <= MAX_TERM_RAD:
            raise ParameterError(
                f"coefficients[C{k}]", v,
                f"|C{k}| (alpha0 - alpha_p)^{k} <= {MAX_TERM_RAD:g} rad, i.e. |C{k}| <= "
                f"{MAX_TERM_RAD / length**k:.4g} (got a term of {term:.3g} rad over the "
                f"curved section)")
        cmax = max(cmax, k)
    coeffs = np.zeros(cmax + 1)
    coeffs[0] = -design.beta0
    for k, v in coefficients.items():
        coeffs[k] = float(v)
    return PolynomialLaw(design, entry_order, junction_order, tuple(float(c) for c in coeffs),
                         "given")

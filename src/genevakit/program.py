"""Motion programs: the wheel's motion over one engagement, classic or combined.

A motion program maps the crank angle alpha [rad] to the wheel angle beta [rad] and its
alpha-derivatives, and, at the design's constant crank speed omega1, to the wheel speed,
acceleration and jerk versus time. :class:`ClassicProgram` (straight radial slot) and
:class:`CombinedProgram` (curved entry/exit sections joined to the straight middle) share one
interface, so contours, plots and dynamics consume either.

Outside the engagement, |alpha| > alpha0, the wheel dwells: beta is held at its end value and
all its derivatives are zero (the locking disc holds it).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .design import GenevaDesign
from .entry_gap import shift_table
from .errors import ParameterError
from .pin_path import EMPTY_TABLE, law_table, program_derivatives
from .synthesis import CurvedLaw, synthesize

ORDER = 4  #: derivatives of beta provided (beta, beta', ..., beta'''')


@dataclass(frozen=True, repr=False)
class MotionState:
    """The wheel's motion at a set of crank angles (arrays of one shape).

    ``derivatives[k]`` is d^k beta / d alpha^k [rad / rad^k]; time quantities assume the
    design's constant crank speed omega1.

    Parameters
    ----------
    alpha : ndarray
        Crank angles. [rad]
    time : ndarray
        Time since pin entry (alpha = -alpha0), shape of ``alpha``. [s]
    derivatives : ndarray, shape ``(5, *alpha.shape)``
        Row k: d^k beta / d alpha^k. [rad/rad^k]
    omega1 : float
        Crank speed. [rad/s]
    """

    alpha: NDArray[np.float64]  #: crank angle [rad]
    time: NDArray[np.float64]  #: time since pin entry (alpha = -alpha0) [s]
    derivatives: NDArray[np.float64]  #: shape (5, ...) d^k beta/d alpha^k [rad/rad^k]
    omega1: float  #: crank speed [rad/s]

    @property
    def beta(self) -> NDArray[np.float64]:
        """Wheel angle. [rad]"""
        return self.derivatives[0]

    @property
    def omega2(self) -> NDArray[np.float64]:
        """Wheel angular speed beta' omega1. [rad/s]"""
        return self.derivatives[1] * self.omega1

    @property
    def eps2(self) -> NDArray[np.float64]:
        """Wheel angular acceleration beta'' omega1^2. [rad/s^2]"""
        return self.derivatives[2] * self.omega1**2

    @property
    def jerk(self) -> NDArray[np.float64]:
        """Wheel angular jerk beta''' omega1^3. [rad/s^3]"""
        return self.derivatives[3] * self.omega1**3

    def __repr__(self) -> str:
        al = np.degrees(self.alpha)
        return (f"MotionState({al.size} crank angles, {al.min():.4g}..{al.max():.4g} deg; "
                f"to_frame() for the table)") if al.size else "MotionState(empty)"

    def _repr_html_(self) -> str:
        from .notebook import result_html

        return result_html(self)

    def to_frame(self) -> Any:
        """The columns of :meth:`to_dict` as a pandas DataFrame (units in the names).

        Returns
        -------
        pandas.DataFrame
            One row per crank angle (the arrays flattened), the columns of :meth:`to_dict`,
            indexed by the crank angle (index "alpha_deg"). [deg]
        """
        import pandas as pd

        cols = {k: np.ravel(v) for k, v in self.to_dict().items()}
        return pd.DataFrame(cols, index=pd.Index(cols["crank_angle_deg"], name="alpha_deg"))

    def to_dict(self) -> dict[str, Any]:
        """Columns in degrees and seconds (for CSV / JSON).

        Returns
        -------
        dict of str to ndarray
            "time_s" [s], "crank_angle_deg" and "wheel_angle_deg" [deg],
            "wheel_speed_rad_s" [rad/s], "wheel_accel_rad_s2" [rad/s^2] and
            "wheel_jerk_rad_s3" [rad/s^3], each of the shape of :attr:`alpha`.
        """
        return {
            "time_s": self.time,
            "crank_angle_deg": np.degrees(self.alpha),
            "wheel_angle_deg": np.degrees(self.beta),
            "wheel_speed_rad_s": self.omega2,
            "wheel_accel_rad_s2": self.eps2,
            "wheel_jerk_rad_s3": self.jerk,
        }


class MotionProgram:
    """Base class of the two slots' programs (the classic law, or a law table on the curved
    sections).

    Parameters
    ----------
    design : GenevaDesign
        The design whose motion this is.
    """

    kind: str = "abstract"

    def __init__(self, design: GenevaDesign) -> None:
        self.design = design

    def _repr_html_(self) -> str:
        import html

        from .notebook import HTML_ROWS, result_html

        return (f"<p>{html.escape(repr(self))}</p>"
                + result_html(self.sample(HTML_ROWS + 1)).split("</p>", 1)[1])

    @property
    def curved(self) -> bool:
        """True when the slot has a curved section (psi != 0 for |alpha| > alpha_p)."""
        return False

    @property
    def path_table(self) -> NDArray[np.float64]:
        """The curved section's law in the path kernel's form (:mod:`genevakit.pin_path`)."""
        return EMPTY_TABLE

    @property
    def compensated(self) -> bool:
        """True when the slot's entry is clearance-compensated (:mod:`genevakit.entry_gap`)."""
        return False

    @property
    def shift_table(self) -> NDArray[np.float64]:
        """The flank shift h of a compensated entry as a law table (:mod:`genevakit.entry_gap`);
        the empty table when not compensated."""
        return EMPTY_TABLE

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.kind}, z = {self.design.slots})"

    def derivatives(self, alpha: ArrayLike) -> NDArray[np.float64]:
        """beta and its first four alpha-derivatives, shape ``(5, *alpha.shape)``; beyond the
        engagement the wheel rests at its end angle. [rad/rad^k]

        One compiled pass (:func:`genevakit.pin_path.program_derivatives`) over the classic
        law and the curved section's law table, the table the dynamics' path uses.

        Parameters
        ----------
        alpha : array_like
            Crank angles. [rad]

        Returns
        -------
        ndarray, shape ``(5, *alpha.shape)``
            Row k: d^k beta / d alpha^k. [rad/rad^k]
        """
        al = np.asarray(alpha, dtype=float)
        d = self.design
        flat = program_derivatives(np.ascontiguousarray(al.reshape(-1)), float(d.lam),
                                   float(d.alpha0), float(d.alpha_p), self.uses_table,
                                   self.path_table)
        return flat.reshape((ORDER + 1, *al.shape))

    @property
    def uses_table(self) -> bool:
        """Whether beyond |alpha| = alpha_p the law table holds the motion."""
        return False

    def at_crank_angle(self, alpha: ArrayLike) -> MotionState:
        """The motion at crank angles alpha. [rad]

        Parameters
        ----------
        alpha : array_like
            Crank angles. [rad]

        Returns
        -------
        MotionState
            The motion at ``alpha``, with the time since pin entry at the design's crank
            speed.
        """
        al = np.asarray(alpha, dtype=float)
        d = self.design
        return MotionState(al, (al + d.alpha0) / d.omega1, self.derivatives(al), d.omega1)

    def at_time(self, t: ArrayLike) -> MotionState:
        """The motion at times t since pin entry. [s]

        Parameters
        ----------
        t : array_like
            Times since pin entry (alpha = -alpha0). [s]

        Returns
        -------
        MotionState
            The motion at the crank angles alpha = -alpha0 + omega1 t.
        """
        tt = np.asarray(t, dtype=float)
        d = self.design
        al = -d.alpha0 + d.omega1 * tt
        return MotionState(al, tt, self.derivatives(al), d.omega1)

    def sample(self, n: int = 2001) -> MotionState:
        """The motion at n crank angles evenly spread over the engagement.

        Parameters
        ----------
        n : int, optional
            Number of crank angles from -alpha0 to alpha0, ends included. Default 2001.

        Returns
        -------
        MotionState
            The motion at those crank angles.
        """
        return self.at_crank_angle(np.linspace(-self.design.alpha0, self.design.alpha0, n))

    def plot(self, n: int = 2001, *, name: str | None = None, law: str | None = None) -> Any:
        """The wheel's acceleration over the engagement against the crank angle.

        A Matplotlib Figure outside pyplot in the style of :mod:`genevakit.plot_style`: no
        backend is chosen (it shows in a notebook; :func:`genevakit.plotting.motion_figure`
        draws all four derivatives).

        Parameters
        ----------
        n : int, optional
            Number of crank angles from -alpha0 to alpha0, ends included. Default 2001.
        name : str or None, optional
            The design's name for the title. Default None.
        law : str or None, optional
            The combined slot's law, for the title and the colour. Default None.

        Returns
        -------
        matplotlib.figure.Figure
            eps2 [deg/s²] vs crank angle alpha [deg], the junctions +-alpha_p dotted.
        """
        from . import plot_style as ps

        st = self.sample(n)
        fig = ps.new_figure(8.0, 4.2)
        ax = fig.subplots()
        colour = ps.law_colour(ps.slot_law(self.kind, law))
        ax.plot(np.degrees(st.alpha), np.degrees(st.eps2), color=colour, lw=1.4,
                label=self.kind)
        if self.curved:
            for sign in (-1, 1):
                ax.axvline(sign * self.design.junction_angle_deg, color=ps.REFERENCE_COLOUR,
                           lw=0.8, ls=":", label="junctions +-alpha_p" if sign > 0 else None)
        ax.set_xlabel(ps.axis_label("crank angle alpha", "deg"))
        ax.set_ylabel(ps.axis_label("wheel acceleration eps2", "deg/s^2"))
        ps.style_axes(ax)
        ps.legend(ax)
        ax.set_title(ps.title(f"{self.kind} motion program, z = {self.design.slots}, n1 = "
                              f"{self.design.crank_speed_rpm:g} rpm", name,
                              law if self.kind != "classic" else None))
        return fig


class ClassicProgram(MotionProgram):
    """Straight radial slot: eq. (1)-(3), (7)-(11) over the whole engagement.

    Parameters
    ----------
    design : GenevaDesign
        The design whose motion this is.
    """

    kind = "classic"


class CombinedProgram(MotionProgram):
    """Combined contour: polynomial entry, classic middle (|alpha| <= alpha_p), mirrored exit.

    The exit section is the point mirror of the entry section (beta odd in alpha):
    beta(alpha) = -P(-alpha), so d^k beta/d alpha^k (alpha) = (-1)^(k+1) P^(k)(-alpha).

    Parameters
    ----------
    design : GenevaDesign
        The design whose motion this is.
    law : CurvedLaw or None, optional
        The entry section's law. Default None: the paper's septic solved for ``design``
        (:func:`genevakit.synthesis.synthesize`).
    """

    kind = "combined"

    def __init__(self, design: GenevaDesign, law: CurvedLaw | None = None) -> None:
        super().__init__(design)
        self.law: CurvedLaw = synthesize(design) if law is None else law
        self._table: NDArray[np.float64] | None = None
        self._shift: NDArray[np.float64] | None = None

    @property
    def curved(self) -> bool:
        """True when alpha_p < alpha0: the slot has curved entry and exit sections."""
        return self.design.alpha_p < self.design.alpha0

    @property
    def path_table(self) -> NDArray[np.float64]:
        """The law's pieces as the path kernel's table (:func:`~genevakit.pin_path.law_table`),
        made once.
        """
        # any law with pieces() (the septic, an optimised polynomial or spline) drives the
        # compiled path kernel
        if self._table is None:
            self._table = law_table(*self.law.pieces())
        return self._table

    @property
    def compensated(self) -> bool:
        """True when the slot is curved and the design asks for a clearance-compensated entry."""
        return self.curved and self.design.compensated

    @property
    def shift_table(self) -> NDArray[np.float64]:
        """The flank shift h as a law table, made once; the empty table when not compensated."""
        # computed once, as the law's table (every flank evaluation passes it to the kernel)
        if self._shift is None:
            self._shift = shift_table(self.design) if self.compensated else EMPTY_TABLE
        return self._shift

    @property
    def uses_table(self) -> bool:
        """True when the slot is curved: beyond |alpha| = alpha_p the law table holds the motion."""
        return self.curved


def make_program(design: GenevaDesign, kind: str = "combined",
                 law: CurvedLaw | None = None) -> MotionProgram:
    """The motion program of ``kind`` ("classic" or "combined") for a design.

    Parameters
    ----------
    design : GenevaDesign
        The design.
    kind : str, optional
        "classic" or "combined". Default "combined".
    law : CurvedLaw or None, optional
        The combined program's entry law (ignored for "classic"). Default None: the solved
        septic.

    Returns
    -------
    MotionProgram
        A :class:`ClassicProgram` or a :class:`CombinedProgram`.

    Raises
    ------
    ParameterError
        If ``kind`` is neither "classic" nor "combined".
    """
    if kind == "classic":
        return ClassicProgram(design)
    if kind == "combined":
        return CombinedProgram(design, law)
    raise ParameterError("kind", kind, "one of 'classic', 'combined'")

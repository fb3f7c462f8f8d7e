"""The analysis pipeline: one Geneva mechanism and everything genevakit computes for it.

:class:`Geneva` is built from the keys of a design file (``Geneva(slots=10, ...,
synthesis={...}, dynamics={...}, cad={...})`` or :meth:`Geneva.from_file`) and computes
lazily and once: the synthesis of the curved section's law, the motion programs, the slot
contours and checks, the wheel's mass properties and inertia, the drawings, the dynamics, the
sizing and the verdict. Every command, the report, the live designer and the studies go
through it (the idea of pvlib's ``ModelChain``: one chain, run once, into named results).

**The law.** The combined slot follows one law, chosen in the design file's ``[synthesis]``
table (``law``): the solved polynomial of the boundary conditions (``"solved"``, the paper's
septic; the default), the file's ``coefficients`` (``"given"``) or the optimised law of
``objective`` (``"optimal"``, the default when an objective is set; with
``junction_angle = "optimal"`` it chooses the junction angle too, and :attr:`Geneva.design`
carries it). Every result of the combined slot is of that law; the others stay available by
name for comparison (``law="solved"`` or ``"septic"``, ``"given"``, ``"optimal"``).

**The cache.** Results are kept per Geneva in a bounded least-recently-used cache
(:data:`CACHE_SIZE` entries, of which at most :data:`RUN_CACHE_SIZE` simulated index motions
with their dense output); :meth:`Geneva.clear_cache` empties it. A cached result is the same
object on every call; warnings a run raised are raised again on every call that asks for
them.

Units: the keys are those of a design file (mm, deg, rpm, and SI with the unit in the name
in the tables); results are SI inside with the unit in every name.
"""

from __future__ import annotations

import dataclasses
import html
import math
import os
import warnings
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .checks import CHECK_SAMPLES, CheckReport, run_checks
from .contact_motion import ContactMotion, contact_motion
from .contour import SlotContours, slot_contours
from .design import GenevaDesign
from .design_file import (
    LAW_ALIASES,
    LAWS,
    SECTIONS,
    DesignFile,
    SynthesisOptions,
    apply_changes,
    design_toml,
    law_name,
    load_design_file,
    parse_design,
)
from .errors import ConvergenceError, DesignError, GenevaError, GenevaWarning, ParameterError
from .lru import LRU
from .peaks import MotionPeaks, motion_peaks
from .program import ClassicProgram, CombinedProgram, MotionProgram
from .summary import DesignSummary
from .synthesis import CurvedLaw, PolynomialLaw, from_coefficients, synthesize
from .units import M_PER_MM, MM_PER_M
from .verdict import Verdict, judge

if TYPE_CHECKING:
    import pandas as pd

    from .cad.massprops import MassProperties
    from .cad.model import CadModel
    from .cad.parameters import CadParameters
    from .cad.sheet import SheetLabels
    from .cad.wheel import WheelGeometry
    from .dynamics.anti_backlash import AntiBacklash
    from .dynamics.parameters import DynamicsParameters, WheelInertia
    from .dynamics.result import DynamicsResult
    from .locking_play import ClearanceLimit, LockingPlay, MouthMargins
    from .optimal.junction import OptimalSynthesis
    from .optimal.report import OptimalReport
    from .sizing.analysis import SizingInputs
    from .sizing.inverse import PinSizing
    from .sizing.result import SizingResult

KINDS = ("classic", "combined")
#: Contour samples from the mouth to the slot bottom of the pipeline's contours: those of the
#: checks, so that the checks, the contour files, the report and the live designer share one.
CONTOUR_SAMPLES = CHECK_SAMPLES
#: Flank samples of the sizing's contact-point table (its curvature is read at the contact).
SIZING_FLANK_SAMPLES = 4001
#: Entries of a Geneva's result cache, and of simulated index motions among them.
CACHE_SIZE = 128
RUN_CACHE_SIZE = 8


def _kind(kind: str) -> str:
    if kind not in KINDS:
        raise ParameterError("kind", kind, "one of 'classic', 'combined' (or a law's name "
                                           "for the combined slot of that law: 'solved', "
                                           "'septic', 'given', 'optimal')")
    return kind


class Geneva:
    """A Geneva mechanism with its synthesis, checks, drawings, dynamics and sizing, computed
    lazily and cached (see the module).

    Parameters
    ----------
    slots : int
        Number of slots z of the wheel (>= 3). Required.
    center_distance_mm : float
        Centre distance a between crank and wheel axes. Required. [mm]
    pin_radius_mm : float
        Pin radius r. Required. [mm]
    clearance_mm : float
        Clearance e: slot width minus pin diameter in the straight part (>= 0). Required. [mm]
    junction_angle_deg : float
        Junction angle alpha_p of the combined contour (straight for |alpha| <= alpha_p).
        Required. [deg]
    crank_speed_rpm : float
        Constant crank speed n1 (> 0). Required. [rpm]
    crank_radius_mm : float or None, optional
        Crank radius b (< a). Default None: a sin(pi/z). [mm]
    alpha0_deg : float or None, optional
        Half engagement angle of the crank. Default None: 90 - 180/z. [deg]
    beta0_deg : float or None, optional
        Half index angle of the wheel. Default None: 180/z. [deg]
    entry_gap_mm : float or None, optional
        Clearance-compensated entry gap of the combined slot, 0 <= gap <= e/2. Default None:
        e/2 (plain offset of the pin path). [mm]
    synthesis : Mapping or None, optional
        The ``[synthesis]`` table (law, orders, coefficients, optimisation). Default None:
        the solved law.
    dynamics : Mapping or None, optional
        The ``[dynamics]`` table (inertias [kg m^2], stiffness, tolerances). Default None.
    cad : Mapping or None, optional
        The ``[cad]`` table (thicknesses [mm], bore [mm], ...). Default None.
    materials : Mapping or None, optional
        The ``[materials]`` table (pin and wheel materials). Default None.
    drive : Mapping or None, optional
        The ``[drive]`` table (motor, gear ratio). Default None.
    sizing : Mapping or None, optional
        The ``[sizing]`` table (safety factors, life). Default None.
    **unknown : object
        No other key is known: any raises :class:`~genevakit.errors.DesignError` ("a known
        key"), as a design file's would.

    Notes
    -----
    The keys are those of a design file (see :mod:`genevakit.design_file`); ``None`` means
    "not given". Validated at once; a bad value raises
    :class:`~genevakit.errors.DesignError` / :class:`~genevakit.errors.ParameterError`; a
    missing required key raises :class:`~genevakit.errors.DesignError`.

    What it gives, by task (each result has a one-line repr, an HTML table, and
    ``to_frame()`` / ``.plot()`` where it is a series):

    - motion: :meth:`program`, :attr:`law`, :meth:`peaks`;
    - the slot: :meth:`contours`, :meth:`checks`, :meth:`mouth_margins`;
    - drawings: :meth:`cad`, :meth:`cad_checks`, :meth:`drawing_sheet`,
      :meth:`mass_properties`, :meth:`max_running_clearance`;
    - dynamics: :meth:`simulate`, :meth:`metrics`, :meth:`anti_backlash`,
      :meth:`wheel_inertia`;
    - sizing: :meth:`size`; the design's standing: :meth:`verdict`;
    - variants: :meth:`replace`, :meth:`from_file`, :meth:`to_toml`.

    Slots and laws: a method's ``kind`` is ``"combined"`` (the default) or ``"classic"``
    (the straight radial slot); a law's name in its place (``"solved"`` or its alias
    ``"septic"``, ``"given"``, ``"optimal"``) means the combined slot of that law. ``law``
    names the combined slot's law the same way; None is the design's own
    (:attr:`law_name`). The classic slot has no law.

    Examples
    --------
    >>> g = Geneva(slots=10, center_distance_mm=300, pin_radius_mm=12, clearance_mm=0.1,
    ...            junction_angle_deg=12, crank_speed_rpm=30)
    >>> g.verdict().passed
    True
    """

    def __init__(self, *, slots: int | None = None, center_distance_mm: float | None = None,
                 pin_radius_mm: float | None = None, clearance_mm: float | None = None,
                 junction_angle_deg: float | None = None,
                 crank_speed_rpm: float | None = None,
                 crank_radius_mm: float | None = None, alpha0_deg: float | None = None,
                 beta0_deg: float | None = None, entry_gap_mm: float | None = None,
                 synthesis: Mapping[str, object] | None = None,
                 dynamics: Mapping[str, object] | None = None,
                 cad: Mapping[str, object] | None = None,
                 materials: Mapping[str, object] | None = None,
                 drive: Mapping[str, object] | None = None,
                 sizing: Mapping[str, object] | None = None,
                 **unknown: object) -> None:
        given = {"slots": slots, "center_distance_mm": center_distance_mm,
                 "pin_radius_mm": pin_radius_mm, "clearance_mm": clearance_mm,
                 "junction_angle_deg": junction_angle_deg, "crank_speed_rpm": crank_speed_rpm,
                 "crank_radius_mm": crank_radius_mm, "alpha0_deg": alpha0_deg,
                 "beta0_deg": beta0_deg, "entry_gap_mm": entry_gap_mm,
                 "synthesis": synthesis, "dynamics": dynamics, "cad": cad,
                 "materials": materials, "drive": drive, "sizing": sizing}
        keys: dict[str, object] = {k: v for k, v in given.items() if v is not None}
        self._setup(parse_design({**keys, **unknown}))

    def _setup(self, parsed: DesignFile) -> None:
        from .cad.parameters import CadParameters
        from .dynamics.parameters import DynamicsParameters

        self._file = parsed
        self._data = apply_changes(parsed.data, {})
        self._dynamics = DynamicsParameters.from_mapping(parsed.section("dynamics"))
        self._cad = CadParameters.from_section(parsed.section("cad"))
        self._cache: LRU[Any] = LRU(CACHE_SIZE)
        self._runs: LRU[tuple[DynamicsResult, tuple[str, ...]]] = LRU(RUN_CACHE_SIZE)

    # --- construction ---------------------------------------------------------------------
    @classmethod
    def from_file(cls, path: str | os.PathLike[str]) -> Geneva:
        """Read a design file (TOML).

        Parameters
        ----------
        path : str or os.PathLike
            The design file.

        Returns
        -------
        Geneva
            The Geneva of that file (its :attr:`path` set).

        Raises
        ------
        ~genevakit.errors.DesignFileError
            If the file cannot be read or is not UTF-8 TOML.
        ~genevakit.errors.DesignError, ~genevakit.errors.ParameterError
            If a key or value is invalid.
        """
        g = cls.__new__(cls)
        g._setup(load_design_file(path))
        return g

    @classmethod
    def from_design(cls, design: GenevaDesign, **tables: Mapping[str, object]) -> Geneva:
        """From a :class:`~genevakit.design.GenevaDesign` (its given fields) and tables.

        Parameters
        ----------
        design : ~genevakit.design.GenevaDesign
            The design; the fields it was given (not those it defaulted) become the
            top-level keys (mm, deg, rpm).
        **tables : Mapping of str to object
            Design-file tables by name (``synthesis``, ``dynamics``, ``cad``, ...).

        Returns
        -------
        Geneva
            The new Geneva.
        """
        keys: dict[str, Any] = {k: v for k, v in design.input_dict().items()
                                if k not in design.defaulted_fields}
        return cls(**keys, **dict[str, Any](tables))

    def replace(self, **changes: object) -> Geneva:
        """A new Geneva with some keys changed (:func:`genevakit.design_file.apply_changes`):
        top-level keys, dotted keys such as ``**{"dynamics.wheel_inertia_kg_m2": 1.5}`` or a
        mapping for a table (merged); None restores a default.

        Parameters
        ----------
        **changes : object
            Design-file keys and their new values, in the units of the design file (mm, deg,
            rpm; SI with the unit in the name inside the tables); None removes a key.

        Returns
        -------
        Geneva
            A new, validated Geneva with empty caches; this one is unchanged.

        Raises
        ------
        ~genevakit.errors.DesignError
            If a key is not a design-file key or a value is invalid.
        """
        return Geneva(**apply_changes(self._data, changes))

    def to_dict(self) -> dict[str, object]:
        """The design-file mapping (what :meth:`to_toml` writes).

        Returns
        -------
        dict of str to object
            A copy of the design file's keys (mm, deg, rpm at the top level) and tables.
        """
        return apply_changes(self._data, {})

    def to_toml(self) -> str:
        """The design file as TOML text; ``Geneva(**tomllib.loads(text))`` equals this one.

        Returns
        -------
        str
            The TOML text of :meth:`to_dict`.
        """
        return design_toml(self.to_dict())

    def write_toml(self, path: str | os.PathLike[str]) -> Path:
        """Write :meth:`to_toml` atomically.

        Parameters
        ----------
        path : str or os.PathLike
            The file to write (replaced if it exists).

        Returns
        -------
        pathlib.Path
            The path written.
        """
        from .io import write_text

        return write_text(path, self.to_toml())

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Geneva) and self.to_dict() == other.to_dict()

    __hash__ = None  # type: ignore[assignment]  # mutable caches; compare by content

    # --- inputs ---------------------------------------------------------------------------
    @property
    def design(self) -> GenevaDesign:
        """The validated design (mm / deg / rpm fields, SI properties); with
        ``junction_angle = "optimal"`` of the optimal law, its junction angle is the
        optimised one (:attr:`file_design` has the file's)."""
        opts = self._file.synthesis
        if self.law_name == "optimal" and opts.junction_angle == "optimal":
            return self.law.design
        return self._file.design

    @property
    def file_design(self) -> GenevaDesign:
        """The design as the file gives it (its junction angle even where it is optimised)."""
        return self._file.design

    @property
    def path(self) -> Path | None:
        """The design file it was read from, if any."""
        return self._file.path

    @property
    def synthesis_options(self) -> SynthesisOptions:
        """The [synthesis] options (:class:`~genevakit.design_file.SynthesisOptions`)."""
        return self._file.synthesis

    @property
    def dynamics_parameters(self) -> DynamicsParameters:
        """The [dynamics] table as :class:`~genevakit.dynamics.DynamicsParameters`."""
        return self._dynamics

    @property
    def cad_parameters(self) -> CadParameters:
        """The [cad] table as :class:`~genevakit.cad.CadParameters`."""
        return self._cad

    def section(self, name: str) -> Mapping[str, object]:
        """A raw table of the design file ({} when absent).

        Parameters
        ----------
        name : str
            The table's name, e.g. ``"dynamics"``, ``"cad"``, ``"materials"``.

        Returns
        -------
        Mapping of str to object
            The table's keys as the file gives them (its units in the key names).
        """
        return self._file.section(name)

    # --- cache ----------------------------------------------------------------------------
    def _cached(self, key: tuple[Any, ...], make: Callable[[], Any]) -> Any:
        return self._cache.get_or_make(key, make)

    def clear_cache(self) -> None:
        """Forget every computed result (they are computed again when asked for)."""
        self._cache.clear()
        self._runs.clear()

    # --- the law --------------------------------------------------------------------------
    @property
    def law_name(self) -> str:
        """The combined slot's law: "solved", "given" or "optimal" ([synthesis] ``law``)."""
        return self.synthesis_options.law

    @staticmethod
    def _slot(kind: str, law: str | None) -> tuple[str, str | None]:
        """(kind, law) of a request: a law's name in place of the kind means the combined
        slot of that law (``g.contours("optimal")``)."""
        if kind not in KINDS and law is None and isinstance(kind, str) and (
                kind in LAWS or kind in LAW_ALIASES):
            return "combined", kind
        return _kind(kind), law

    def _law_key(self, kind: str, law: str | None) -> str:
        """The canonical law of a request ("" for the classic slot, which has none)."""
        if _kind(kind) == "classic":
            return ""
        return self.law_name if law is None else law_name(law, "law", ParameterError)

    @property
    def law(self) -> CurvedLaw:
        """The combined slot's law (:attr:`law_name`)."""
        return self._law(self.law_name)

    @property
    def solved_law(self) -> PolynomialLaw:
        """The solved polynomial of the boundary conditions (the [synthesis] orders; the
        paper's septic at orders 2 and 4)."""
        opts = self.synthesis_options
        return self._cached(("law", "solved"), lambda: synthesize(
            self._file.design, opts.entry_order, opts.junction_order))

    @property
    def given_law(self) -> PolynomialLaw | None:
        """The law of the file's [synthesis] coefficients, with its residuals (None: none)."""
        opts = self.synthesis_options
        if opts.coefficients is None:
            return None
        coefficients = opts.coefficients
        return self._cached(("law", "given"), lambda: from_coefficients(
            self._file.design, coefficients, opts.entry_order, opts.junction_order))

    @property
    def optimal_synthesis(self) -> OptimalSynthesis | None:
        """The optimised law of the [synthesis] ``objective`` (and the junction-angle search
        when ``junction_angle = "optimal"``); None without an objective."""
        opts = self.synthesis_options
        if opts.optimal is None:
            return None
        from .optimal.junction import synthesize_optimal

        return self._cached(("law", "optimal"), lambda: synthesize_optimal(
            self._file.design, opts.optimal, junction_angle=opts.junction_angle,
            junction_range_deg=opts.junction_range_deg))

    def _law(self, name: str) -> CurvedLaw:
        if name == "solved":
            return self.solved_law
        if name == "given":
            given = self.given_law
            if given is None:
                raise ParameterError("law", "given", "a design with [synthesis] coefficients")
            return given
        found = self.optimal_synthesis
        if found is None:
            raise ParameterError("law", "optimal", "a design with a [synthesis] objective")
        return found.law

    @property
    def optimal(self) -> OptimalReport | None:
        """The optimised law beside the classic and the septic, with its certificate
        (:class:`genevakit.optimal.report.OptimalReport`; None without an objective)."""
        found = self.optimal_synthesis
        if found is None:
            return None
        from .optimal.report import compare_laws

        def make() -> OptimalReport:
            labels = {"classic": ("classic", None), "septic": ("combined", "solved"),
                      "optimised": ("combined", "optimal")}
            return compare_laws(self.synthesis_options.optimal, found,
                                {k: self.program(*v) for k, v in labels.items()},
                                {k: self.checks(*v) for k, v in labels.items()})

        return self._cached(("optimal report",), make)

    # --- kinematics -----------------------------------------------------------------------
    def program(self, kind: str = "combined", law: str | None = None) -> MotionProgram:
        """The motion program of ``kind`` ("classic" or "combined"; the combined one of the
        design's law, or of ``law`` by name). Its ``design`` is that of its law.

        Parameters
        ----------
        kind : str, optional
            ``"combined"`` (default), ``"classic"`` or a law's name (the class's Notes).
        law : str or None, optional
            The combined slot's law; None (default): the design's (the class's Notes).

        Returns
        -------
        ~genevakit.program.MotionProgram
            :class:`~genevakit.program.ClassicProgram` or
            :class:`~genevakit.program.CombinedProgram`.

        Raises
        ------
        ~genevakit.errors.ParameterError
            If ``kind`` is not a slot kind or law name, or ``law`` is not a law of the
            design (``"given"`` without coefficients, ``"optimal"`` without an objective).
        """
        kind, law = self._slot(kind, law)
        key = self._law_key(kind, law)
        if not key:
            return self._cached(("program", ""), lambda: ClassicProgram(self._file.design))

        def make() -> MotionProgram:
            chosen = self._law(key)
            return CombinedProgram(chosen.design, chosen)

        return self._cached(("program", key), make)

    def contours(self, kind: str = "combined", n: int = CONTOUR_SAMPLES,
                 law: str | None = None) -> SlotContours:
        """Theoretical and practical slot contours (about ``n`` samples mouth to bottom).

        Parameters
        ----------
        kind : str, optional
            ``"combined"`` (default), ``"classic"`` or a law's name (the class's Notes).
        n : int, optional
            About how many contour samples from the mouth to the slot bottom (default
            :data:`CONTOUR_SAMPLES`, those of the checks).
        law : str or None, optional
            The combined slot's law; None (default): the design's (the class's Notes).

        Returns
        -------
        ~genevakit.contour.SlotContours
            The slot's contours (SI: m).
        """
        kind, law = self._slot(kind, law)
        key = self._law_key(kind, law)
        return self._cached(("contours", key, n),
                            lambda: slot_contours(self.program(kind, law), n))

    def checks(self, kind: str = "combined", law: str | None = None) -> CheckReport:
        """The slot checks (:func:`genevakit.checks.run_checks`).

        Parameters
        ----------
        kind : str, optional
            ``"combined"`` (default), ``"classic"`` or a law's name (the class's Notes).
        law : str or None, optional
            The combined slot's law; None (default): the design's (the class's Notes).

        Returns
        -------
        ~genevakit.checks.CheckReport
            Every slot check with its value, limit (each in its own unit), margin and pass.
        """
        kind, law = self._slot(kind, law)
        key = self._law_key(kind, law)
        return self._cached(("checks", key), lambda: run_checks(
            self.program(kind, law), contours=self.contours(kind, CHECK_SAMPLES, law)))

    def contact_motion(self, kind: str = "combined", law: str | None = None) -> ContactMotion:
        """The wheel's motion while the pin rides its driving flank (rigid, with clearance):
        the lag behind the program (:mod:`genevakit.contact_motion`).

        Parameters
        ----------
        kind : str, optional
            ``"combined"`` (default), ``"classic"`` or a law's name (the class's Notes).
        law : str or None, optional
            The combined slot's law; None (default): the design's (the class's Notes).

        Returns
        -------
        ~genevakit.contact_motion.ContactMotion
            The wheel's contact motion and its lag behind the program.
        """
        kind, law = self._slot(kind, law)
        key = self._law_key(kind, law)
        return self._cached(("contact_motion", key),
                            lambda: contact_motion(self.program(kind, law)))

    def peaks(self, kind: str = "combined", law: str | None = None) -> MotionPeaks:
        """Peak speed, acceleration and jerk of the motion program, and entry/exit values.

        Parameters
        ----------
        kind : str, optional
            ``"combined"`` (default), ``"classic"`` or a law's name (the class's Notes).
        law : str or None, optional
            The combined slot's law; None (default): the design's (the class's Notes).

        Returns
        -------
        ~genevakit.peaks.MotionPeaks
            The program's peaks and its entry and exit values.
        """
        kind, law = self._slot(kind, law)
        key = self._law_key(kind, law)
        return self._cached(("peaks", key), lambda: motion_peaks(self.program(kind, law)))

    def summary(self) -> DesignSummary:
        """Everything ``genevakit design`` reports (classic and combined).

        Returns
        -------
        ~genevakit.summary.DesignSummary
            The design, its laws, both programs with their peaks and checks, and the verdict.
        """
        def make() -> DesignSummary:
            classic, combined = self.program("classic"), self.program("combined")
            assert isinstance(classic, ClassicProgram) and isinstance(combined, CombinedProgram)
            return DesignSummary(
                self.design, self.synthesis_options, self.law_name, self.solved_law,
                self.given_law, classic, combined, (self.peaks("classic"),
                                                    self.peaks("combined")),
                (self.checks("classic"), self.checks("combined")), self.verdict())

        return self._cached(("summary",), make)

    # --- the wheel as a body --------------------------------------------------------------
    def mass_properties(self, kind: str = "combined",
                        law: str | None = None) -> MassProperties:
        """Mass properties of the wheel outline (the [cad] thickness and density). [SI]

        Of the exact outline (:func:`genevakit.cad.wheel.wheel_integrals`: one pitch, its
        curved flanks integrated exactly), whether or not the drawing exists, so that J does
        not depend on the order of the calls; the drawn part's chords cut off ~1e-7 of it.

        Parameters
        ----------
        kind : str, optional
            ``"combined"`` (default), ``"classic"`` or a law's name (the class's Notes).
        law : str or None, optional
            The combined slot's law; None (default): the design's (the class's Notes).

        Returns
        -------
        ~genevakit.cad.massprops.MassProperties
            The wheel's mass properties (SI: kg, m, kg m^2).
        """
        from .cad.massprops import wheel_mass_properties

        kind, law = self._slot(kind, law)
        key = self._law_key(kind, law)
        program = self.program(kind, law)
        return self._cached(("mass", key), lambda: wheel_mass_properties(
            program.design, self.cad_parameters, program=program))

    def wheel_inertia(self, kind: str = "combined", params: DynamicsParameters | None = None,
                      law: str | None = None) -> WheelInertia:
        """The wheel's J (without the load) for the dynamics, resolved once, and its origin
        (:meth:`~genevakit.dynamics.DynamicsParameters.resolve_inertia`: given, disc, or the
        drawn outline with the disc as fallback).

        Parameters
        ----------
        kind : str, optional
            ``"combined"`` (default), ``"classic"`` or a law's name (the class's Notes).
        params : ~genevakit.dynamics.DynamicsParameters or None, optional
            The dynamics parameters whose wheel-inertia keys are resolved; None (default): the
            design's [dynamics] table (:attr:`dynamics_parameters`).
        law : str or None, optional
            The combined slot's law; None (default): the design's (the class's Notes).

        Returns
        -------
        ~genevakit.dynamics.parameters.WheelInertia
            The wheel's J [kg m^2] and where it came from.
        """
        from .inertia import resolve_wheel_inertia

        kind, law = self._slot(kind, law)
        prm = self.dynamics_parameters if params is None else params
        key = self._law_key(kind, law)
        program = self.program(kind, law)
        return self._cached(("inertia", key, prm.inertia_key), lambda: resolve_wheel_inertia(
            program.design, program, prm, self.cad_parameters,
            lambda: self.mass_properties(kind, law)))

    def wheel(self, kind: str = "combined", law: str | None = None) -> WheelGeometry:
        """The wheel drawing alone (:class:`genevakit.cad.wheel.WheelGeometry`).

        Parameters
        ----------
        kind : str, optional
            ``"combined"`` (default), ``"classic"`` or a law's name (the class's Notes).
        law : str or None, optional
            The combined slot's law; None (default): the design's (the class's Notes).

        Returns
        -------
        ~genevakit.cad.wheel.WheelGeometry
            The drawn wheel (the drawing's of :meth:`cad` when that exists).
        """
        from .cad.wheel import build_wheel

        kind, law = self._slot(kind, law)
        key = self._law_key(kind, law)

        def make() -> WheelGeometry:
            model = self._cache.get(("cad", key))
            if model is not None:
                return model.wheel
            program = self.program(kind, law)
            return build_wheel(program.design, program,
                               self.cad_parameters.resolve(program.design))

        return self._cached(("wheel", key), make)

    def locking_play(self, kind: str = "combined", law: str | None = None) -> LockingPlay:
        """The wheel's play in its lock, behind and ahead, over the dwell and at entry, from
        the drawn wheel and locking disc (:func:`genevakit.locking_play.drawn_locking_play`).

        Parameters
        ----------
        kind : str, optional
            ``"combined"`` (default), ``"classic"`` or a law's name (the class's Notes).
        law : str or None, optional
            The combined slot's law; None (default): the design's (the class's Notes).

        Returns
        -------
        ~genevakit.locking_play.LockingPlay
            The wheel's play in its lock (angles in rad, the running clearance in mm).
        """
        from .locking_play import drawn_locking_play

        kind, law = self._slot(kind, law)

        def make() -> LockingPlay:
            model = self.cad(kind, law)
            return drawn_locking_play(model.wheel, model.driver.disc, model.design)

        return self._cached(("locking_play", self._law_key(kind, law)), make)

    def mouth_margins(self, kind: str = "combined", law: str | None = None, *,
                      search: bool = False,
                      clearance_floor: float | None = None) -> MouthMargins:
        """The play at entry against the pin's gaps at the mouth (to the driving and the far
        flank, from the slot contours): :class:`genevakit.locking_play.MouthMargins`; with
        ``search`` also the largest running clearance within both
        (:meth:`max_running_clearance`, which rebuilds the drawing).

        Parameters
        ----------
        kind : str, optional
            ``"combined"`` (default), ``"classic"`` or a law's name (the class's Notes).
        law : str or None, optional
            The combined slot's law; None (default): the design's (the class's Notes).
        search : bool, optional
            Also search the largest running clearance (default False: ``clearance_limit`` is
            None).
        clearance_floor : float or None, optional
            With ``search``: the lowest running clearance searched, as a fraction in (0, 1) of
            the drawn one; None (default): :data:`genevakit.locking_play.CLEARANCE_FLOOR`.

        Returns
        -------
        ~genevakit.locking_play.MouthMargins
            The play at entry and the gaps at the mouth [mm].
        """
        from .locking_play import MouthMargins

        kind, law = self._slot(kind, law)

        def make() -> MouthMargins:
            sc = self.contours(kind, law=law)
            r = self.design.r
            pin = sc.entry_path[:, 0]
            # (to the nanometre: a compensated mouth's zero gap is zero, not -5e-14 mm)
            drive = round((math.dist(sc.flank_pos[:, 0], pin) - r) * MM_PER_M, 6)
            far = round((math.dist(sc.flank_neg[:, 0], pin) - r) * MM_PER_M, 6)
            return MouthMargins(self.locking_play(kind, law), drive, far)

        margins = self._cached(("mouth_margins", self._law_key(kind, law)), make)
        if not search:
            return margins
        return dataclasses.replace(margins, clearance_limit=self.max_running_clearance(
            kind, law, clearance_floor=clearance_floor))

    def max_running_clearance(self, kind: str = "combined", law: str | None = None, *,
                              clearance_floor: float | None = None) -> ClearanceLimit:
        """The largest ``[cad] running_clearance_mm`` whose play at entry keeps the pin
        within both gaps at the mouth: a root search on drawings rebuilt at other running
        clearances (seconds each), down to ``clearance_floor`` times the drawn one (default
        :data:`genevakit.locking_play.CLEARANCE_FLOOR`):
        :func:`genevakit.locking_play.max_running_clearance`.

        Parameters
        ----------
        kind : str, optional
            ``"combined"`` (default), ``"classic"`` or a law's name (the class's Notes).
        law : str or None, optional
            The combined slot's law; None (default): the design's (the class's Notes).
        clearance_floor : float or None, optional
            The lowest running clearance searched, as a fraction in (0, 1) of the drawn one;
            None (default): :data:`genevakit.locking_play.CLEARANCE_FLOOR`.

        Returns
        -------
        ~genevakit.locking_play.ClearanceLimit
            The largest running clearance found [mm] and how it was bounded.

        Raises
        ------
        ~genevakit.errors.ParameterError
            If ``clearance_floor`` is not a fraction in (0, 1).
        """
        from .locking_play import CLEARANCE_FLOOR, entry_locking_play, max_running_clearance

        kind, law = self._slot(kind, law)
        floor = CLEARANCE_FLOOR if clearance_floor is None else clearance_floor
        if isinstance(floor, bool) or not (isinstance(floor, int | float) and 0.0 < floor < 1.0):
            raise ParameterError("clearance_floor", clearance_floor,
                                 "a fraction of the drawn running clearance in (0, 1)")

        def make() -> ClearanceLimit:
            margins = self.mouth_margins(kind, law)
            play = margins.play
            model = self.cad(kind, law)

            def lateral_at(c: float) -> tuple[float, float]:
                m = self.replace(**{"cad.running_clearance_mm": c}).cad(kind, law)
                behind, ahead = entry_locking_play(m.wheel, m.driver.disc, m.design)
                return m.design.entry_radius_mm * behind, m.design.entry_radius_mm * ahead

            # the largest running clearance [cad] accepts: a tenth of the crank radius, at
            # most the relief clearance given, within the slot for a given disc radius
            prm = self.cad_parameters
            upper = 0.1 * float(model.design.crank_radius_mm)
            if prm.relief_clearance_mm is not None:
                upper = min(upper, prm.relief_clearance_mm)
            if prm.locking_disc_radius_mm is not None:
                upper = min(upper, model.wheel.max_lock_radius_mm - prm.locking_disc_radius_mm)
            c0 = play.running_clearance_mm
            return max_running_clearance(
                lateral_at, margins.driving_gap_mm, margins.far_gap_mm, c0,
                (play.behind.lateral_at_mouth_mm, play.ahead.lateral_at_mouth_mm),
                upper_mm=max(upper, c0), floor_mm=floor * c0)

        return self._cached(("max_running_clearance", self._law_key(kind, law), floor), make)

    # --- drawings -------------------------------------------------------------------------
    def cad(self, kind: str = "combined", law: str | None = None) -> CadModel:
        """The wheel and driver drawings (:func:`genevakit.cad.build_model`).

        Parameters
        ----------
        kind : str, optional
            ``"combined"`` (default), ``"classic"`` or a law's name (the class's Notes).
        law : str or None, optional
            The combined slot's law; None (default): the design's (the class's Notes).

        Returns
        -------
        ~genevakit.cad.model.CadModel
            The drawn wheel and driver (mm).
        """
        from .cad.model import build_model

        kind, law = self._slot(kind, law)
        key = self._law_key(kind, law)
        program = self.program(kind, law)
        return self._cached(("cad", key), lambda: build_model(
            program.design, kind, self.cad_parameters, program))

    def drawing_sheet(self, kind: str = "combined", law: str | None = None) -> SheetLabels:
        """What the title blocks of this design's drawings say about it: its name and material.

        Parameters
        ----------
        kind : str, optional
            The slot, as for :meth:`cad` (default ``"combined"``).
        law : str or None, optional
            The combined slot's law by name; None (default) is the design's law.

        Returns
        -------
        ~genevakit.cad.sheet.SheetLabels
            ``design``: the design file's stem, or ``"unnamed"`` for a design made from keys;
            ``material``: :func:`genevakit.cad.sheet.material_label` of the ``[materials]``
            table and the drawn model's density. Keyword arguments of the DXF and SVG writers.
        """
        from .cad.sheet import material_label

        return {"design": self.path.stem if self.path is not None else "unnamed",
                "material": material_label(self.section("materials") or None,
                                           self.cad(kind, law))}

    def cad_checks(self, kind: str = "combined", law: str | None = None) -> CheckReport:
        """The drawing checks (:func:`genevakit.cad.run_checks`).

        Parameters
        ----------
        kind : str, optional
            ``"combined"`` (default), ``"classic"`` or a law's name (the class's Notes).
        law : str or None, optional
            The combined slot's law; None (default): the design's (the class's Notes).

        Returns
        -------
        ~genevakit.checks.CheckReport
            Every drawing check with its value, limit, margin and pass.
        """
        from .cad.checks import run_checks as run_cad_checks

        kind, law = self._slot(kind, law)
        key = self._law_key(kind, law)
        return self._cached(("cad_checks", key),
                            lambda: run_cad_checks(self.cad(kind, law)))

    # --- dynamics -------------------------------------------------------------------------
    def simulate(self, kind: str = "combined", law: str | None = None, *,
                 progress: Callable[[float], None] | None = None, warn: bool = True,
                 **overrides: object) -> DynamicsResult:
        """One index motion with clearance (:func:`genevakit.dynamics.simulate`), cached.

        ``overrides``: fields of :class:`~genevakit.dynamics.DynamicsParameters` for this run
        (e.g. ``tolerance=1e-8``); the wheel's J is resolved once per run and used by the
        set-up (nominal force, onset tolerance, warnings) and the equation of motion alike.
        ``warn``: raise the run's :class:`~genevakit.errors.GenevaWarning` (doubtful
        parameters), on every call, cached or not. A slot whose flank cuts into the pin's
        path raises :class:`~genevakit.errors.DesignError` when the solver cannot finish the
        run (:meth:`check_simulatable` says why).

        Parameters
        ----------
        kind : str, optional
            ``"combined"`` (default), ``"classic"`` or a law's name (the class's Notes).
        law : str or None, optional
            The combined slot's law; None (default): the design's (the class's Notes).
        progress : callable or None, optional
            Called with the fraction of the index motion's time done, in (0, 1], as the
            solver goes (default None: not reported). Not called for a cached run.
        warn : bool, optional
            Raise the run's warnings (default True).
        **overrides : object
            Fields of :class:`~genevakit.dynamics.DynamicsParameters` for this run, in its units
            (SI with the unit in the name).

        Returns
        -------
        ~genevakit.dynamics.result.DynamicsResult
            The simulated index motion (SI), the same object on every call with the same
            parameters.

        Raises
        ------
        ~genevakit.errors.DesignError
            If the slot cannot be simulated (:meth:`check_simulatable`).
        ~genevakit.errors.ConvergenceError
            If the solver fails for another reason.
        """
        from .dynamics.solver import simulate

        kind, law = self._slot(kind, law)
        params = self.dynamics_parameters.replace(**overrides) if overrides \
            else self.dynamics_parameters
        key = self._law_key(kind, law)
        cached = self._runs.get((key, params))
        if cached is None:
            if key == "given":  # coefficients typed in: they may miss their conditions
                self._require_conditions(self._law("given"))
            program = self.program(kind, law)
            inertia = self.wheel_inertia(kind, params, law)
            try:
                res = simulate(program.design, program, params, wheel_inertia=inertia,
                               progress=progress, warn=False)
            except ConvergenceError:
                self.check_simulatable(kind, law)  # the clearer reason, where there is one
                raise
            cached = self._runs.put((key, params), (res, res.warnings))
        res, messages = cached
        if warn:
            for message in messages:
                warnings.warn(message, GenevaWarning, stacklevel=2)
        return res

    def check_simulatable(self, kind: str = "combined", law: str | None = None) -> None:
        """Raise :class:`~genevakit.errors.GenevaError` if the slot cannot be simulated: its
        law misses its boundary conditions (the slot jumps there: the pin would strike a
        step), or its flank cuts into the pin's own path (the slot checks far_flank_clearance
        / own_flank_clearance more than e/2 below their limit: a run would start inside the
        flank and end in a step-size failure that names the wrong cause).

        Parameters
        ----------
        kind : str, optional
            ``"combined"`` (default), ``"classic"`` or a law's name (the class's Notes).
        law : str or None, optional
            The combined slot's law; None (default): the design's (the class's Notes).

        Raises
        ------
        ~genevakit.errors.ParameterError
            If the law misses its boundary conditions.
        ~genevakit.errors.DesignError
            If the flank cuts into the pin's path.
        """
        kind, law = self._slot(kind, law)
        key = self._law_key(kind, law)
        if key:
            self._require_conditions(self._law(key))
        rep = self.checks(kind, law)
        half_e = 0.5 * self.program(kind, law).design.clearance_mm
        for name in ("far_flank_clearance", "own_flank_clearance"):
            c = rep[name]
            # the check's limit is e/2 less its round-off allowance: below limit - e/2 the
            # pin and the flank overlap
            if not c.value >= c.limit - half_e:
                raise DesignError(
                    "design", kind,
                    f"a slot the pin fits in: its {kind} slot fails {name} (gap {c.value:.4g} "
                    f"mm: the flank cuts {-c.value:.4g} mm into the pin's path, so a dynamics "
                    f"run would start inside the flank); 'genevakit design' shows its checks")

    @staticmethod
    def _require_conditions(law: CurvedLaw) -> None:
        if law.satisfies_conditions:
            return
        worst = max(law.residuals, key=lambda r: r.designer_residual)
        raise ParameterError(
            "law", law.source,
            f"coefficients that satisfy their boundary conditions: they miss {worst.where} "
            f"beta^({worst.order}) by {worst.residual:+.4g} rad/rad^{worst.order} (the slot "
            f"would jump there, the pin strike a step); 'genevakit design' lists every "
            f"residual, the solved law (--law solved) meets them")

    def anti_backlash(self, kind: str = "combined", margin: float = 0.1,
                      law: str | None = None) -> AntiBacklash:
        """The anti-backlash brake of the ``kind`` slot: the kinematic minimum, the safe set
        of torques found by simulation and the torque recommended inside it with ``margin``
        on both sides (:func:`genevakit.dynamics.anti_backlash.anti_backlash`).

        Parameters
        ----------
        kind : str, optional
            ``"combined"`` (default), ``"classic"`` or a law's name (the class's Notes).
        margin : float, optional
            The fraction of the torque kept clear on both sides of the recommended torque,
            in [0, 1] (default 0.1, i.e. 10 %).
        law : str or None, optional
            The combined slot's law; None (default): the design's (the class's Notes).

        Returns
        -------
        ~genevakit.dynamics.anti_backlash.AntiBacklash
            The brake's torques [N m], the safe set and the runs with and without it.
        """
        from .dynamics.anti_backlash import anti_backlash, validate_margin

        kind, law = self._slot(kind, law)
        key = self._law_key(kind, law)
        margin = validate_margin(margin)
        params = self.dynamics_parameters.replace(brake_torque_N_m=0.0)
        return self._cached(("anti_backlash", key, margin), lambda: anti_backlash(
            self.program(kind, law), params, self.wheel_inertia(kind, params, law), margin))

    def metrics(self, kind: str = "combined", *, dynamics: bool = True,
                law: str | None = None) -> pd.Series:
        """One flat record of ``kind`` (:mod:`genevakit.record`): kinematic peaks, every
        check's value, margin and pass, the verdict (``passed``) and, with ``dynamics``, the
        Table 2 metrics of one index motion; units in the names.

        Parameters
        ----------
        kind : str, optional
            ``"combined"`` (default), ``"classic"`` or a law's name (the class's Notes).
        dynamics : bool, optional
            Simulate one index motion and include its metrics (default True).
        law : str or None, optional
            The combined slot's law; None (default): the design's (the class's Notes).

        Returns
        -------
        pandas.Series
            The record (:data:`genevakit.record.Record`) indexed by key, with ``kind`` first
            and named by the kind (object dtype: floats, ints, bools and str);
            ``.to_dict()`` gives the plain record.
        """
        import pandas as pd

        from .record import record

        kind, law = self._slot(kind, law)
        res = self.simulate(kind, law, warn=False) if dynamics else None
        rec = {"kind": kind, **record(kind, self.peaks(kind, law), self.checks(kind, law), res,
                                      self.verdict(kind, law, dynamics=dynamics).passed)}
        return pd.Series(rec, name=kind, dtype=object)

    # --- sizing ---------------------------------------------------------------------------
    def size(self, kinds: tuple[str, ...] = ("combined", "classic")) -> SizingResult:
        """Drive torque, contact stress, pin, bearings and wear of each slot kind, the first
        the primary (:class:`genevakit.sizing.result.SizingResult`).

        Parameters
        ----------
        kinds : tuple of str, optional
            The slot kinds to size, ``"combined"`` and/or ``"classic"`` (default both, the
            combined slot first).

        Returns
        -------
        ~genevakit.sizing.result.SizingResult
            The sizing of each kind, in the order of ``kinds``.

        Raises
        ------
        ~genevakit.errors.ParameterError
            If ``kinds`` is empty or names another kind.
        """
        if not kinds or any(k not in KINDS for k in kinds):
            raise ParameterError("kinds", kinds, "a tuple of 'combined' and/or 'classic'")
        return self._cached(("size", tuple(kinds)), lambda: self._size(tuple(kinds)))

    def sizing_inputs(self, kind: str = "combined", law: str | None = None) -> SizingInputs:
        """What the sizing of one slot kind is computed from
        (:class:`genevakit.sizing.analysis.SizingInputs`): the program, the dynamics
        parameters, the wheel's J and thickness, the flank, the [materials], [sizing] and
        [drive] tables and the drawn locking arc.

        Parameters
        ----------
        kind : str, optional
            ``"combined"`` (default), ``"classic"`` or a law's name (the class's Notes).
        law : str or None, optional
            The combined slot's law; None (default): the design's (the class's Notes).

        Returns
        -------
        ~genevakit.sizing.analysis.SizingInputs
            The inputs of the sizing (SI).
        """
        from .sizing.analysis import LockingGeometry, SizingInputs
        from .sizing.flank import contour_flank_table
        from .sizing.parameters import DriveParameters, MaterialParameters, SizingOptions

        kind, law = self._slot(kind, law)
        def make() -> SizingInputs:
            program = self.program(kind, law)
            options = SizingOptions.from_mapping(self.section("sizing"))
            lock = None
            if options.holding_torque_N_m > 0.0:
                try:
                    w = self.wheel(kind, law)
                    lock = LockingGeometry(w.lock_radius_mm * M_PER_MM,
                                           w.locking_disc_radius_mm * M_PER_MM,
                                           w.outer_radius_mm * M_PER_MM)
                except GenevaError:
                    lock = None  # the sizing notes that the locking arc could not be drawn
            return SizingInputs(
                program.design, program, self.dynamics_parameters,
                self.wheel_inertia(kind, law=law).value_kg_m2,
                self.cad_parameters.resolve(program.design).thickness_mm * M_PER_MM,
                contour_flank_table(self.contours(kind, SIZING_FLANK_SAMPLES, law)),
                MaterialParameters.from_mapping(self.section("materials")), options,
                DriveParameters.from_mapping(self.section("drive")), lock)

        return self._cached(("sizing inputs", self._law_key(kind, law)), make)

    def smallest_pin_radius(self, kind: str = "combined",
                            dynamic: bool | None = None) -> PinSizing:
        """The smallest pin radius whose stresses meet the [materials] allowables, and the
        wheel-thickness bounds at it (:func:`genevakit.sizing.inverse.smallest_pin_radius`):
        each trial radius is this design with that pin (a Geneva of its own), J held at this
        design's. ``dynamic``: under the dynamic loads too (default: [sizing] ``dynamic``).

        Parameters
        ----------
        kind : str, optional
            The slot: ``"combined"`` (default, of the design's law) or ``"classic"``.
        dynamic : bool or None, optional
            Size under the loads of a simulated index motion too; None (default): the
            [sizing] table's ``dynamic``.

        Returns
        -------
        ~genevakit.sizing.inverse.PinSizing
            The smallest pin radius [mm], the governing check and the wheel-thickness bounds
            [mm] at it.
        """
        import dataclasses

        from .sizing.flank import contour_flank_table
        from .sizing.inverse import smallest_pin_radius

        _kind(kind)

        inputs = self.sizing_inputs(kind)
        dyn = inputs.options.dynamic if dynamic is None else bool(dynamic)
        held = {"dynamics.wheel_inertia_kg_m2": inputs.wheel_inertia_kg_m2}

        def trial(radius_mm: float, with_run: bool) -> tuple[Any, Any]:
            g = self.replace(pin_radius_mm=radius_mm, **held)
            program = g.program(kind)
            sized = dataclasses.replace(
                inputs, design=program.design, program=program,
                flank=contour_flank_table(g.contours(kind, SIZING_FLANK_SAMPLES)))
            return sized, (g.simulate(kind, warn=False) if with_run else None)

        return self._cached(("smallest pin", self._law_key(kind, None), dyn),
                            lambda: smallest_pin_radius(inputs, trial, dyn))

    def _size(self, kinds: tuple[str, ...]) -> SizingResult:
        from .sizing.analysis import size_kind
        from .sizing.result import SizingResult

        out = {}
        for kind in kinds:
            inputs = self.sizing_inputs(kind)
            res = self.simulate(kind, warn=False) if inputs.options.dynamic else None
            out[kind] = size_kind(inputs, res)
        return SizingResult(self.design, out)

    # --- the verdict ----------------------------------------------------------------------
    def verdict(self, kind: str = "combined", law: str | None = None, *, drawing: bool = False,
                dynamics: bool = False, sizing: bool = False) -> Verdict:
        """Pass or fail of the ``kind`` slot (:mod:`genevakit.verdict`; the combined one of the
        design's law, or of ``law``): its slot checks and, as asked, its drawing checks, the
        trust rules of its simulated index motion and its sizing checks.

        Parameters
        ----------
        kind : str, optional
            ``"combined"`` (default), ``"classic"`` or a law's name (the class's Notes).
        law : str or None, optional
            The combined slot's law; None (default): the design's (the class's Notes).
        drawing : bool, optional
            Include the drawing checks (default False).
        dynamics : bool, optional
            Include the trust rules of a simulated index motion (default False).
        sizing : bool, optional
            Include the sizing checks (default False; only of the design's own law).

        Returns
        -------
        ~genevakit.verdict.Verdict
            Pass or fail, with the checks that fail.

        Raises
        ------
        ~genevakit.errors.ParameterError
            If ``sizing`` is asked for with a law other than the design's.
        """
        from .dynamics.trust import trust_problems

        kind, law = self._slot(kind, law)
        key = self._law_key(kind, law)
        if sizing and key not in ("", self.law_name):
            raise ParameterError("law", law, "the design's own law for a verdict with sizing")

        def drawn() -> CheckReport | str:
            try:
                return self.cad_checks(kind, law)
            except GenevaError as exc:
                return str(exc)

        def run() -> tuple[str, ...]:
            try:
                return trust_problems(self.simulate(kind, law, warn=False))
            except GenevaError as exc:
                return (f"the index motion could not be simulated: {exc}",)

        def make() -> Verdict:
            return judge(kind, key, self.checks(kind, law),
                         drawing=drawn() if drawing else None,
                         dynamics=run() if dynamics else None,
                         sizing=self.size().kinds[kind].checks if sizing else None)

        return self._cached(("verdict", key, drawing, dynamics, sizing), make)

    # --- display --------------------------------------------------------------------------
    def __repr__(self) -> str:
        d = self._file.design
        return (f"Geneva(z = {d.slots}, a = {d.center_distance_mm:g} mm, "
                f"b = {d.crank_radius_mm:.4g} mm, r = {d.pin_radius_mm:g} mm, "
                f"e = {d.clearance_mm:g} mm, alpha_p = {d.junction_angle_deg:g} deg, "
                f"n1 = {d.crank_speed_rpm:g} rpm, {self.law_name} law)")

    def _repr_html_(self) -> str:
        d = self._file.design
        rows = [("slots z", f"{d.slots}"), ("centre distance a", f"{d.center_distance_mm:g} mm"),
                ("crank radius b", f"{d.crank_radius_mm:.4f} mm"),
                ("pin radius r", f"{d.pin_radius_mm:g} mm"),
                ("clearance e", f"{d.clearance_mm:g} mm"),
                ("junction angle alpha_p", f"{d.junction_angle_deg:g} deg"),
                ("alpha0 / beta0", f"{d.alpha0_deg:g} / {d.beta0_deg:g} deg"),
                ("crank speed n1", f"{d.crank_speed_rpm:g} rpm"),
                ("index time", f"{d.engagement_time_s:.4g} s of {d.cycle_time_s:.4g} s"),
                ("combined slot's law", self.law_name)]
        for kind in KINDS:
            rep = self._cache.get(("checks", self._law_key(kind, None)))
            if rep is not None:
                rows.append((f"{kind} checks", "pass" if rep.passed else
                             "FAIL: " + ", ".join(c.name for c in rep.checks if not c.passed)))
        body = "".join(f"<tr><th style='text-align:left'>{html.escape(k)}</th>"
                       f"<td>{html.escape(v)}</td></tr>" for k, v in rows)
        return f"<table><caption>Geneva mechanism</caption>{body}</table>"


def load(path: str | os.PathLike[str]) -> Geneva:
    """:meth:`Geneva.from_file`.

    Parameters
    ----------
    path : str or os.PathLike
        The design file (TOML).

    Returns
    -------
    Geneva
        The Geneva of that file.
    """
    return Geneva.from_file(path)


__all__ = ["CACHE_SIZE", "CONTOUR_SAMPLES", "KINDS", "RUN_CACHE_SIZE", "Geneva", "GenevaError",
           "load", "SECTIONS"]

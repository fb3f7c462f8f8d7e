"""The analysis pipeline: one Geneva mechanism and everything genevakit computes for it.

:class:`Geneva` is built from the keys of a design file (``Geneva(slots=10, ...,
synthesis={...}, dynamics={...}, cad={...})`` or :meth:`Geneva.from_file`) and computes
lazily and once: the synthesis (:attr:`Geneva.law`), the motion programs, the slot contours,
the checks, the wheel's mass properties and inertia, the dynamics and the drawings. Every CLI
command goes through it, so nothing is computed twice along one command; a study makes one
per design with :meth:`Geneva.replace`. (The idea of pvlib's ``ModelChain`` and
python-control's response objects: one chain, run once, into named results.)

Units: the keys are those of a design file (mm, deg, rpm, and SI with the unit in the name
in the tables); results are SI inside with the unit in every name.
"""

from __future__ import annotations

import html
import math
import os
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any, cast

from .checks import CHECK_SAMPLES, CheckReport, run_checks
from .contour import SlotContours, slot_contours
from .design import GenevaDesign
from .design_file import SECTIONS, DesignFile, design_toml, load_design_file, parse_design
from .errors import DesignError, GenevaError, ParameterError
from .program import ClassicProgram, CombinedProgram, MotionProgram, make_program
from .synthesis import PolynomialLaw, from_coefficients, synthesize
from .units import MM_PER_M

if TYPE_CHECKING:
    from .cad.massprops import MassProperties
    from .cad.model import CadModel
    from .cad.parameters import CadParameters
    from .dynamics.parameters import DynamicsParameters, WheelInertia
    from .dynamics.result import DynamicsResult
    from .summary import DesignSummary, MotionPeaks

KINDS = ("classic", "combined")
LAWS = ("solved", "given")

#: Dynamics fields that change the wheel's J (a run with them overridden resolves J afresh).
_INERTIA_FIELDS = frozenset({"wheel_inertia_kg_m2", "wheel_inertia_model", "wheel_thickness_mm",
                             "wheel_density_kg_m3"})


def _kind(kind: str) -> str:
    if kind not in KINDS:
        raise ParameterError("kind", kind, "one of 'classic', 'combined'")
    return kind


def _apply_changes(data: dict[str, Any], changes: Mapping[str, Any]) -> dict[str, Any]:
    """``data`` (a design-file mapping) with ``changes`` applied: top-level keys, dotted keys
    ``"table.key"`` and nested mappings for a table (merged). None removes a key (its default
    applies again)."""
    out = {k: (dict(v) if isinstance(v, Mapping) else v) for k, v in data.items()}
    for key, value in changes.items():
        if not isinstance(key, str) or not key:
            raise DesignError(str(key), value, "a design-file key (e.g. clearance_mm or "
                                               "dynamics.wheel_inertia_kg_m2)")
        head, _, tail = key.partition(".")
        if tail:
            if head not in SECTIONS:
                raise DesignError(key, value, "a dotted key of a table (one of "
                                  + ", ".join(SECTIONS) + ")")
            table = out.setdefault(head, {})
            if not isinstance(table, dict):
                raise DesignError(head, table, "a table")
            if value is None:
                table.pop(tail, None)
            else:
                table[tail] = value
        elif head in SECTIONS and isinstance(value, Mapping):
            table = out.setdefault(head, {})
            table.update(value)
            for k in [k for k, v in table.items() if v is None]:
                del table[k]
        elif value is None:
            out.pop(head, None)
        else:
            out[head] = value
    return {k: v for k, v in out.items() if not (isinstance(v, dict) and not v)}


class Geneva:
    """A Geneva mechanism with its synthesis, checks, dynamics and drawings, computed lazily.

    Parameters
    ----------
    **keys
        The keys of a design file (see :mod:`genevakit.design_file`): ``slots``,
        ``center_distance_mm`` [mm], ``pin_radius_mm`` [mm], ``clearance_mm`` [mm],
        ``junction_angle_deg`` [deg], ``crank_speed_rpm`` [rpm], optionally
        ``crank_radius_mm`` [mm], ``alpha0_deg``, ``beta0_deg`` [deg], and the tables
        ``synthesis``, ``dynamics``, ``cad`` as mappings. Validated at once; a bad value raises
        :class:`~genevakit.errors.DesignError` / :class:`~genevakit.errors.ParameterError`.

    Examples
    --------
    >>> g = Geneva(slots=10, center_distance_mm=300, pin_radius_mm=12, clearance_mm=0.1,
    ...            junction_angle_deg=12, crank_speed_rpm=30)
    >>> g.checks("combined").passed
    True
    """

    def __init__(self, **keys: Any) -> None:
        self._setup(parse_design(keys))

    def _setup(self, parsed: DesignFile) -> None:
        from .cad.parameters import CadParameters
        from .dynamics.parameters import DynamicsParameters

        self._file = parsed
        self._data = _apply_changes(dict(parsed.data), {})
        self._dynamics = DynamicsParameters.from_mapping(parsed.section("dynamics"))
        self._cad = CadParameters.from_section(parsed.section("cad"))
        self._cache: dict[tuple[Any, ...], Any] = {}

    # --- construction ---------------------------------------------------------------------
    @classmethod
    def from_file(cls, path: str | os.PathLike[str]) -> Geneva:
        """Read a design file (TOML)."""
        g = cls.__new__(cls)
        g._setup(load_design_file(path))
        return g

    @classmethod
    def from_design(cls, design: GenevaDesign, **tables: Any) -> Geneva:
        """From a :class:`~genevakit.design.GenevaDesign` (its given fields) and tables."""
        keys = {k: v for k, v in design.input_dict().items()
                if k not in design.defaulted_fields}
        return cls(**keys, **tables)

    def replace(self, **changes: Any) -> Geneva:
        """A new Geneva with some keys changed: top-level keys, dotted keys such as
        ``**{"dynamics.wheel_inertia_kg_m2": 1.5}`` or a mapping for a table (merged); None
        restores a default."""
        return Geneva(**_apply_changes(self._data, changes))

    def to_dict(self) -> dict[str, Any]:
        """The design-file mapping (what :meth:`to_toml` writes)."""
        return _apply_changes(self._data, {})

    def to_toml(self) -> str:
        """The design file as TOML text; ``Geneva(**tomllib.loads(text))`` equals this one."""
        return design_toml(self.to_dict())

    def write_toml(self, path: str | os.PathLike[str]) -> Path:
        """Write :meth:`to_toml` atomically."""
        from .io import write_text

        return write_text(path, self.to_toml())

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Geneva) and self.to_dict() == other.to_dict()

    __hash__ = None  # type: ignore[assignment]  # mutable caches; compare by content

    # --- inputs ---------------------------------------------------------------------------
    @property
    def design(self) -> GenevaDesign:
        """The validated design. (mm / deg / rpm fields, SI properties)"""
        return self._file.design

    @property
    def path(self) -> Path | None:
        """The design file it was read from, if any."""
        return self._file.path

    @property
    def synthesis_options(self) -> Any:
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

    def section(self, name: str) -> Mapping[str, Any]:
        """A raw table of the design file ({} when absent)."""
        return self._file.section(name)

    # --- cache ----------------------------------------------------------------------------
    def _cached(self, key: tuple[Any, ...], make: Callable[[], Any]) -> Any:
        if key not in self._cache:
            self._cache[key] = make()
        return self._cache[key]

    # --- kinematics -----------------------------------------------------------------------
    @property
    def law(self) -> PolynomialLaw:
        """The solved combined-contour law (the [synthesis] orders)."""
        opts = self.synthesis_options
        return self._cached(("law",), lambda: synthesize(self.design, opts.entry_order,
                                                         opts.junction_order))

    @property
    def given_law(self) -> PolynomialLaw | None:
        """The law of the file's [synthesis] coefficients, with its residuals (None: none)."""
        opts = self.synthesis_options
        if opts.coefficients is None:
            return None
        return self._cached(("given_law",), lambda: from_coefficients(
            self.design, opts.coefficients, opts.entry_order, opts.junction_order))

    @property
    def optimal(self) -> Any:
        """The optimised law of the [synthesis] ``objective`` beside classic and septic, with
        its certificate (:class:`genevakit.optimal.report.OptimalReport`; None without an
        objective)."""
        if self.synthesis_options.optimal is None:
            return None
        from .optimal.report import optimal_report

        return self._cached(("optimal",), lambda: optimal_report(self.design,
                                                                 self.synthesis_options))

    def _law(self, law: str) -> PolynomialLaw:
        if law not in LAWS:
            raise ParameterError("law", law, "one of 'solved', 'given'")
        if law == "solved":
            return self.law
        given = self.given_law
        if given is None:
            raise ParameterError("law", "given", "a design with [synthesis] coefficients")
        return given

    def program(self, kind: str = "combined", law: str = "solved") -> MotionProgram:
        """The motion program of ``kind`` ("classic" or "combined"; ``law`` "solved" or
        "given" for the combined one)."""
        _kind(kind)
        if kind == "classic":
            return self._cached(("program", "classic"), lambda: make_program(self.design,
                                                                             "classic"))
        return self._cached(("program", "combined", law),
                            lambda: make_program(self.design, "combined", self._law(law)))

    def contours(self, kind: str = "combined", n: int = 721) -> SlotContours:
        """Theoretical and practical slot contours (about ``n`` samples mouth to bottom)."""
        return self._cached(("contours", kind, n), lambda: slot_contours(self.program(kind), n))

    def checks(self, kind: str = "combined") -> CheckReport:
        """The slot checks (:func:`genevakit.checks.run_checks`)."""
        return self._cached(("checks", kind), lambda: run_checks(
            self.program(kind), contours=self.contours(kind, CHECK_SAMPLES)))

    def contact_motion(self, kind: str = "combined") -> Any:
        """The wheel's motion while the pin rides its driving flank (rigid, with clearance):
        the lag behind the program (:mod:`genevakit.contact_motion`)."""
        return self._cached(("contact_motion", kind),
                            lambda: self.program(kind).contact_motion())

    def anti_backlash(self, kind: str = "combined", margin: float = 0.1) -> Any:
        """The anti-backlash brake torque of the ``kind`` slot, confirmed by simulation
        (:func:`genevakit.dynamics.anti_backlash.anti_backlash`)."""
        from .dynamics.anti_backlash import anti_backlash

        return self._cached(("anti_backlash", kind, float(margin)),
                            lambda: anti_backlash(self, kind, margin))

    def locking_play(self, kind: str = "combined") -> Any:
        """The wheel's angular play in its lock, from the drawn wheel's running clearance
        (:mod:`genevakit.locking_play`)."""
        from .locking_play import locking_play

        wheel = self.wheel(kind)
        return locking_play(self.design, wheel.lock_radius_mm - wheel.locking_disc_radius_mm)

    def mouth_margins(self, kind: str = "combined") -> Any:
        """The locking play against the pin's gaps at the mouth on entry (to the driving and
        the far flank, from the slot contours): :class:`genevakit.locking_play.MouthMargins`."""
        from .locking_play import MouthMargins

        sc = self.contours(kind)
        r = self.design.r
        pin = sc.entry_path[:, 0]
        # (to the nanometre: a compensated mouth's zero gap is zero, not -5e-14 mm)
        drive = round((math.dist(sc.flank_pos[:, 0], pin) - r) * MM_PER_M, 6)
        far = round((math.dist(sc.flank_neg[:, 0], pin) - r) * MM_PER_M, 6)
        return MouthMargins(self.locking_play(kind), drive, far)

    def peaks(self, kind: str = "combined") -> MotionPeaks:
        """Peak speed, acceleration and jerk of the motion program, and entry/exit values."""
        from .summary import motion_peaks

        return self._cached(("peaks", kind), lambda: motion_peaks(self.program(kind)))

    def summary(self) -> DesignSummary:
        """Everything ``genevakit design`` reports (classic and combined)."""
        from .summary import DesignSummary

        return self._cached(("summary",), lambda: DesignSummary(
            self.design, self.synthesis_options, self.law, self.given_law,
            cast(ClassicProgram, self.program("classic")),
            cast(CombinedProgram, self.program("combined")),
            (self.peaks("classic"), self.peaks("combined")),
            (self.checks("classic"), self.checks("combined"))))

    # --- the wheel as a body --------------------------------------------------------------
    def mass_properties(self, kind: str = "combined") -> MassProperties:
        """Mass properties of the wheel outline (the [cad] thickness and density). [SI]

        Of the exact outline (:func:`genevakit.cad.wheel.wheel_integrals`: one pitch, its
        curved flanks integrated exactly), whether or not the drawing exists, so that J does
        not depend on the order of the calls; the drawn part's chords cut off ~1e-7 of it.
        """
        from .cad.massprops import wheel_mass_properties

        def make() -> MassProperties:
            return wheel_mass_properties(self.design, self.cad_parameters,
                                         program=self.program(kind))

        return self._cached(("mass", _kind(kind)), make)

    def wheel_inertia(self, kind: str = "combined",
                      params: DynamicsParameters | None = None) -> WheelInertia:
        """The wheel's J (without the load) for the dynamics, resolved once, and its origin
        (:func:`genevakit.inertia.resolve_wheel_inertia`: given, disc, or the drawn outline
        with the disc as fallback)."""
        from .inertia import resolve_wheel_inertia

        prm = self.dynamics_parameters if params is None else params

        def make() -> WheelInertia:
            return resolve_wheel_inertia(self.design, self.program(kind), prm,
                                         self.cad_parameters, lambda: self.mass_properties(kind))

        key = tuple(getattr(prm, f) for f in sorted(_INERTIA_FIELDS))
        return self._cached(("inertia", _kind(kind), key), make)

    def wheel(self, kind: str = "combined") -> Any:
        """The wheel drawing alone (:class:`genevakit.cad.wheel.WheelGeometry`)."""
        from .cad.wheel import build_wheel

        def make() -> Any:
            model = self._cache.get(("cad", kind))
            if model is not None:
                return model.wheel
            return build_wheel(self.design, self.program(kind),
                               self.cad_parameters.resolve(self.design))

        return self._cached(("wheel", _kind(kind)), make)

    def size(self, kinds: tuple[str, ...] = ("combined", "classic")) -> Any:
        """Drive torque, contact stress, pin, bearings and wear
        (:class:`genevakit.sizing.result.SizingResult`)."""
        from .sizing.adapter import size_geneva

        return self._cached(("size", tuple(kinds)), lambda: size_geneva(self, tuple(kinds)))

    # --- dynamics -------------------------------------------------------------------------
    def simulate(self, kind: str = "combined", law: str = "solved", *,
                 progress: Callable[[float], None] | None = None, warn: bool = True,
                 **overrides: Any) -> DynamicsResult:
        """One index motion with clearance (:func:`genevakit.dynamics.simulate`), cached.

        ``overrides``: fields of :class:`~genevakit.dynamics.DynamicsParameters` for this run
        (e.g. ``tolerance=1e-8``); the wheel's J is resolved once per run and used by the
        set-up (nominal force, onset tolerance, warnings) and the equation of motion alike.
        """
        from .dynamics.solver import simulate

        params = self.dynamics_parameters.replace(**overrides) if overrides \
            else self.dynamics_parameters
        _kind(kind)

        def make() -> DynamicsResult:
            return simulate(self.design, self.program(kind, law), params,
                            wheel_inertia=self.wheel_inertia(kind, params),
                            progress=progress, warn=warn)

        return self._cached(("simulate", kind, law, params), make)

    def metrics(self, kind: str = "combined", *, dynamics: bool = True) -> dict[str, Any]:
        """One flat record of ``kind``: kinematic peaks, every check's value and margin and,
        with ``dynamics``, the Table 2 metrics of one index motion; units in the names."""
        out: dict[str, Any] = {"kind": kind}
        for key, value in self.peaks(kind).to_dict().items():
            if key != "kind":
                out[f"kinematic_{key}"] = value
        for c in self.checks(kind).checks:
            out[f"check_{c.name}_{_unit_name(c.unit)}"] = c.value
            out[f"check_{c.name}_margin_{_unit_name(c.unit)}"] = c.margin
            out[f"check_{c.name}_passed"] = c.passed
        out["checks_passed"] = self.checks(kind).passed
        if dynamics:
            res = self.simulate(kind)
            out["wheel_inertia_kg_m2"] = res.setup["wheel_inertia_kg_m2"]
            out.update(res.metrics.flat())
        return out

    # --- drawings -------------------------------------------------------------------------
    def cad(self, kind: str = "combined") -> CadModel:
        """The wheel and driver drawings (:func:`genevakit.cad.build_model`)."""
        from .cad.model import build_model

        return self._cached(("cad", _kind(kind)), lambda: build_model(
            self.design, kind, self.cad_parameters, self.program(kind)))

    def cad_checks(self, kind: str = "combined") -> Any:
        """The drawing checks (:func:`genevakit.cad.run_checks`)."""
        from .cad.checks import run_checks as run_cad_checks

        return self._cached(("cad_checks", _kind(kind)), lambda: run_cad_checks(self.cad(kind)))

    # --- display --------------------------------------------------------------------------
    def __repr__(self) -> str:
        d = self.design
        return (f"Geneva(z = {d.slots}, a = {d.center_distance_mm:g} mm, "
                f"b = {d.crank_radius_mm:.4g} mm, r = {d.pin_radius_mm:g} mm, "
                f"e = {d.clearance_mm:g} mm, alpha_p = {d.junction_angle_deg:g} deg, "
                f"n1 = {d.crank_speed_rpm:g} rpm)")

    def _repr_html_(self) -> str:
        d = self.design
        rows = [("slots z", f"{d.slots}"), ("centre distance a", f"{d.center_distance_mm:g} mm"),
                ("crank radius b", f"{d.crank_radius_mm:.4f} mm"),
                ("pin radius r", f"{d.pin_radius_mm:g} mm"),
                ("clearance e", f"{d.clearance_mm:g} mm"),
                ("junction angle alpha_p", f"{d.junction_angle_deg:g} deg"),
                ("alpha0 / beta0", f"{d.alpha0_deg:g} / {d.beta0_deg:g} deg"),
                ("crank speed n1", f"{d.crank_speed_rpm:g} rpm"),
                ("index time", f"{d.engagement_time_s:.4g} s of {d.cycle_time_s:.4g} s")]
        for kind in KINDS:
            rep = self._cache.get(("checks", kind))
            if rep is not None:
                rows.append((f"{kind} checks", "pass" if rep.passed else
                             "FAIL: " + ", ".join(c.name for c in rep.checks if not c.passed)))
        body = "".join(f"<tr><th style='text-align:left'>{html.escape(k)}</th>"
                       f"<td>{html.escape(v)}</td></tr>" for k, v in rows)
        return f"<table><caption>Geneva mechanism</caption>{body}</table>"


def _unit_name(unit: str) -> str:
    """A check's unit as part of a column name: mm, deg, rad_rad, scaled, ..."""
    name = unit.replace("/", "_").replace("^", "").replace(" ", "_")
    return name or "1"


def load(path: str | os.PathLike[str]) -> Geneva:
    """:meth:`Geneva.from_file`."""
    return Geneva.from_file(path)


__all__ = ["KINDS", "LAWS", "Geneva", "GenevaError", "load"]

"""Design files (TOML): the public key names and their validation.

A design file holds the design at the top level (mm, deg, rpm) and optional sections::

    slots = 10
    center_distance_mm = 300.0
    pin_radius_mm = 12.0
    clearance_mm = 0.1
    junction_angle_deg = 12.0
    crank_speed_rpm = 30.0
    crank_radius_mm = 92.0        # optional, default a sin(pi/z)
    alpha0_deg = 72.0             # optional, default 90 - 180/z
    beta0_deg = 18.0              # optional, default 180/z
    entry_gap_mm = 0.0            # optional, default e/2: clearance-compensated entry

    [synthesis]                   # optional
    entry_order = 2               # derivatives of beta held zero at entry
    junction_order = 4            # derivatives matched to the classic law at the junction
    coefficients = {C3 = 0.7828}  # optional: given raw coefficients to check, alpha in rad
    law = "solved"                # the combined slot's law: "solved" (the polynomial of the
                                  # conditions, the paper's septic), "given" (the
                                  # coefficients) or "optimal" (the default with objective)

    [dynamics]                    # optional, read by genevakit.dynamics
    [cad]                         # optional, read by genevakit.cad
    [materials], [drive], [sizing]  # optional, read by genevakit.sizing

Unknown keys and sections are errors, so a typo never silently falls back to a default.
"""

from __future__ import annotations

import os
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .design import GenevaDesign
from .errors import DesignError, DesignFileError, ParameterError
from .notebook import compact_repr
from .validation import known_keys

REQUIRED_KEYS = ("slots", "center_distance_mm", "pin_radius_mm", "clearance_mm",
                 "junction_angle_deg", "crank_speed_rpm")
OPTIONAL_KEYS = ("crank_radius_mm", "alpha0_deg", "beta0_deg", "entry_gap_mm")
DESIGN_KEYS = REQUIRED_KEYS + OPTIONAL_KEYS
SECTIONS = ("synthesis", "dynamics", "cad", "materials", "drive", "sizing")
SYNTHESIS_KEYS = ("entry_order", "junction_order", "coefficients", "law",
                  # optimised law (genevakit.optimal): only with ``objective``
                  "objective", "degree", "pieces", "jerk_limit", "junction_angle",
                  "junction_range_deg")
OPTIMAL_KEYS = ("degree", "pieces", "jerk_limit", "junction_angle", "junction_range_deg")
#: The laws a combined slot can follow, and the other names they go by.
LAWS = ("solved", "given", "optimal")
LAW_ALIASES = {"septic": "solved"}


def law_name(name: Any, field: str = "synthesis.law",
             error: type[DesignError] | type[ParameterError] = DesignError) -> str:
    """A law's canonical name (:data:`LAWS`; "septic" is "solved"); ``error(field, ...)`` if
    it names none.

    Parameters
    ----------
    name : Any
        The law's name as given ("solved", "septic", "given" or "optimal").
    field : str, optional
        The field named in the error. Default "synthesis.law".
    error : type, optional
        The exception class raised, :class:`~genevakit.errors.DesignError` (the default) or
        :class:`~genevakit.errors.ParameterError`.

    Returns
    -------
    str
        The canonical name, one of :data:`LAWS`.

    Raises
    ------
    DesignError or ParameterError
        ``error(field, name, allowed)`` if ``name`` names no law.
    """
    canonical = LAW_ALIASES.get(name, name) if isinstance(name, str) else name
    if canonical not in LAWS:
        raise error(field, name, "one of 'solved' (the polynomial of the boundary conditions; "
                                 "alias 'septic'), 'given' (the coefficients), 'optimal' (the "
                                 "law of the objective)")
    return str(canonical)


@dataclass(frozen=True)
class SynthesisOptions:
    """Options of the combined-contour synthesis (see :func:`genevakit.synthesis.synthesize`).

    Parameters
    ----------
    entry_order : int, optional
        Derivatives of beta held zero at entry. Default 2 (the paper).
    junction_order : int, optional
        Derivatives of beta matched to the classic law at the junction. Default 4 (the paper).
    coefficients : Mapping of int to float or None, optional
        Given raw coefficients {k: C_k} to check, alpha in rad [rad/rad^k]. Default None:
        none given.
    optimal : OptimalOptions or None, optional
        The optimised law's options (:class:`genevakit.optimal.OptimalOptions`). Default
        None: not asked for.
    junction_angle : str or None, optional
        "optimal": with the optimised law, search the junction angle in
        ``junction_range_deg``. Default None: the design's ``junction_angle_deg``.
    junction_range_deg : tuple of float or None, optional
        ``(lo, hi)`` of that search [deg]. Default None: 0..alpha0/2.
    law : str, optional
        The combined slot's law (:data:`LAWS`). Default "solved" ("optimal" when the file
        gives an objective).
    """

    __repr__ = compact_repr  # only the fields set (a one-line notebook repr)

    entry_order: int = 2
    junction_order: int = 4
    coefficients: Mapping[int, float] | None = None  #: given raw C_k to check, alpha in rad
    #: optimised law (see :class:`genevakit.optimal.OptimalOptions`); None: not asked for
    optimal: Any = None
    #: "optimal": search the junction angle in ``junction_range_deg`` (default 0..alpha0/2)
    junction_angle: str | None = None
    junction_range_deg: tuple[float, float] | None = None
    #: the combined slot's law (:data:`LAWS`): "solved" by default, "optimal" with an objective
    law: str = "solved"

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready options: law, orders, given C_k (alpha in rad), optimal settings.

        Returns
        -------
        dict
            Keys "law", "entry_order", "junction_order", "coefficients" ({"C3": ...} or
            None); with an optimised law also "optimal", "junction_angle" and
            "junction_range_deg" ([lo, hi] in deg, or None).
        """
        out: dict[str, Any] = {"law": self.law, "entry_order": self.entry_order,
                               "junction_order": self.junction_order,
                               "coefficients": None if self.coefficients is None
                               else {f"C{k}": v for k, v in self.coefficients.items()}}
        if self.optimal is not None:
            out["optimal"] = self.optimal.to_dict()
            out["junction_angle"] = self.junction_angle
            out["junction_range_deg"] = (None if self.junction_range_deg is None
                                         else list(self.junction_range_deg))
        return out


@dataclass(frozen=True)
class DesignFile:
    """A parsed design file: the design, synthesis options and the raw other sections.

    Parameters
    ----------
    design : GenevaDesign
        The validated design (the top-level keys, mm / deg / rpm).
    synthesis : SynthesisOptions, optional
        The [synthesis] options. Default: all defaults.
    sections : Mapping of str to Mapping, optional
        The other tables as read ([dynamics], [cad], [materials], [drive], [sizing]), by
        name. Default empty.
    path : pathlib.Path or None, optional
        The file it was read from. Default None (not read from a file).
    data : Mapping, optional
        The whole mapping as read. Default empty.
    """

    design: GenevaDesign
    synthesis: SynthesisOptions = SynthesisOptions()
    sections: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)
    path: Path | None = None
    data: Mapping[str, Any] = field(default_factory=dict, repr=False)  #: the mapping as read

    def section(self, name: str) -> Mapping[str, Any]:
        """A raw optional section ({} when absent).

        Parameters
        ----------
        name : str
            The table's name, e.g. "dynamics" or "cad".

        Returns
        -------
        Mapping
            The table's keys and values as read; {} when the file has no such table.
        """
        return self.sections.get(name, {})


def _int_option(name: str, value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise DesignError(name, value, "an integer")
    return value


def _parse_synthesis(raw: Any) -> SynthesisOptions:
    if not isinstance(raw, Mapping):
        raise DesignError("synthesis", raw, "a table")
    known_keys("synthesis", raw, SYNTHESIS_KEYS, error=DesignError)
    coeffs = None
    if "coefficients" in raw:
        c = raw["coefficients"]
        if not isinstance(c, Mapping) or not c:
            raise DesignError("synthesis.coefficients", c, "a table like {C3 = 0.78, C4 = ...}")
        coeffs = {}
        for k, v in c.items():
            if not (isinstance(k, str) and k[:1] in "Cc" and k[1:].isdigit()):
                raise DesignError(f"synthesis.coefficients.{k}", v, "keys C0, C1, ..., C20")
            if isinstance(v, bool) or not isinstance(v, int | float):
                raise DesignError(f"synthesis.coefficients.{k}", v, "a number")
            power = int(k[1:])
            if power in coeffs:  # C3 and c3, or C03 and C3: one would be dropped silently
                first = next(key for key in c if int(key[1:]) == power)
                raise DesignError(f"synthesis.coefficients.{k}", v,
                                  f"each power once (C{power} is already given as {first!r})")
            coeffs[power] = float(v)
    entry_order = _int_option("synthesis.entry_order", raw.get("entry_order", 2))
    junction_order = _int_option("synthesis.junction_order", raw.get("junction_order", 4))
    optimal, junction, jrange = _parse_optimal(raw, entry_order, junction_order)
    law = law_name(raw["law"]) if "law" in raw else ("optimal" if optimal is not None
                                                     else "solved")
    if law == "given" and coeffs is None:
        raise DesignError("synthesis.law", raw["law"],
                          "\"given\" with synthesis.coefficients (none are given)")
    if law == "optimal" and optimal is None:
        raise DesignError("synthesis.law", raw["law"],
                          "\"optimal\" with synthesis.objective (none is given)")
    return SynthesisOptions(entry_order=entry_order, junction_order=junction_order,
                            coefficients=coeffs, optimal=optimal, junction_angle=junction,
                            junction_range_deg=jrange, law=law)


def _parse_optimal(raw: Mapping[str, Any], entry_order: int,
                   junction_order: int) -> tuple[Any, str | None, tuple[float, float] | None]:
    """The optimised-law keys of [synthesis]; all but ``objective`` need ``objective``."""
    if "objective" not in raw:
        extra = [k for k in OPTIMAL_KEYS if k in raw]
        if extra:
            raise DesignError(f"synthesis.{extra[0]}", raw[extra[0]],
                              "an optimised law: set synthesis.objective too (e.g. "
                              "objective = \"peak_acceleration\")")
        return None, None, None
    from .optimal.synthesis import OptimalOptions

    obj = raw["objective"]
    if not isinstance(obj, str | Mapping):
        raise DesignError("synthesis.objective", obj,
                          "a name or a table {peak_acceleration = 1.0, peak_jerk = 0.1}")
    jl = raw.get("jerk_limit")
    if jl is not None and (isinstance(jl, bool) or not isinstance(jl, int | float)):
        raise DesignError("synthesis.jerk_limit", jl,
                          "a number (multiple of the classic peak jerk)")
    try:
        opts = OptimalOptions(
            degree=_int_option("synthesis.degree", raw.get("degree", 15)),
            pieces=_int_option("synthesis.pieces", raw.get("pieces", 1)),
            objective=dict(obj) if isinstance(obj, Mapping) else obj,
            jerk_limit=None if jl is None else float(jl),
            entry_order=entry_order, junction_order=junction_order)
    except ParameterError as exc:
        raise DesignError(f"synthesis.{exc.field}", exc.value, exc.allowed) from exc
    junction = raw.get("junction_angle")
    if junction is not None and junction != "optimal":
        raise DesignError("synthesis.junction_angle", junction,
                          "\"optimal\" (or leave it out: junction_angle_deg is used)")
    jrange = raw.get("junction_range_deg")
    if jrange is not None:
        if junction is None:
            raise DesignError("synthesis.junction_range_deg", jrange,
                              "junction_angle = \"optimal\" as well")
        if (not isinstance(jrange, list) or len(jrange) != 2 or any(
                isinstance(v, bool) or not isinstance(v, int | float) for v in jrange)
                or not 0 <= jrange[0] < jrange[1]):
            raise DesignError("synthesis.junction_range_deg", jrange,
                              "[lo, hi] in deg with 0 <= lo < hi < alpha0")
        jrange = (float(jrange[0]), float(jrange[1]))
    return opts, junction, jrange


def parse_design(data: Mapping[str, Any], path: Path | None = None) -> DesignFile:
    """Validate a parsed TOML mapping and build the :class:`DesignFile`.

    Parameters
    ----------
    data : Mapping
        The design file's mapping (top-level design keys in mm / deg / rpm, and tables).
    path : pathlib.Path or None, optional
        The file it was read from, kept in the result. Default None.

    Returns
    -------
    DesignFile
        The validated design, its synthesis options and the other tables.

    Raises
    ------
    DesignError
        If a key or table is unknown, a required key is missing, or a value is invalid.
    ParameterError
        If the [materials], [drive] or [sizing] table is invalid.
    """
    allowed = set(REQUIRED_KEYS) | set(OPTIONAL_KEYS) | set(SECTIONS)
    unknown = sorted(set(data) - allowed)
    if unknown:
        raise DesignError(unknown[0], data[unknown[0]],
                          "a known key (one of " + ", ".join(REQUIRED_KEYS + OPTIONAL_KEYS)
                          + "; sections " + ", ".join(SECTIONS) + ")")
    missing = [k for k in REQUIRED_KEYS if k not in data]
    if missing:
        raise DesignError(missing[0], None, "a value (required key is missing)")
    kwargs = {k: data[k] for k in REQUIRED_KEYS + OPTIONAL_KEYS if k in data}
    for k in kwargs:
        if isinstance(kwargs[k], Mapping):
            raise DesignError(k, kwargs[k], "a number, not a table")
    design = GenevaDesign(**kwargs)
    synthesis = _parse_synthesis(data.get("synthesis", {}))
    sections = {}
    for name in SECTIONS[1:]:
        if name in data:
            if not isinstance(data[name], Mapping):
                raise DesignError(name, data[name], "a table")
            sections[name] = dict(data[name])
    _check_sizing_sections(sections)
    return DesignFile(design, synthesis, sections, path, dict(data))


def _check_sizing_sections(sections: Mapping[str, Mapping[str, Any]]) -> None:
    """Validate the [materials], [drive] and [sizing] tables (unknown keys are errors)."""
    if not {"materials", "drive", "sizing"} & set(sections):
        return
    from .sizing.parameters import DriveParameters, MaterialParameters, SizingOptions

    MaterialParameters.from_mapping(sections.get("materials"))
    DriveParameters.from_mapping(sections.get("drive"))
    SizingOptions.from_mapping(sections.get("sizing"))


def apply_changes(data: Mapping[str, Any], changes: Mapping[str, Any]) -> dict[str, Any]:
    """A copy of the design-file mapping ``data`` with ``changes`` applied: top-level keys,
    dotted keys ``"table.key"`` (the first dot separates the table, one of :data:`SECTIONS`)
    and mappings for a table (merged into it). None removes a key, so that its default
    applies again; an emptied table is left out. NumPy scalars become Python numbers. The one
    rule of every caller (:meth:`genevakit.Geneva.replace`, studies, the live designer).

    Parameters
    ----------
    data : Mapping
        The design-file mapping (not modified).
    changes : Mapping
        Key to new value: a top-level key (e.g. ``"clearance_mm"``), a dotted key
        (e.g. ``"dynamics.wheel_inertia_kg_m2"``) or a table's name with a mapping; each in
        the design file's units (mm, deg, rpm; the unit is in the key's name).

    Returns
    -------
    dict
        The changed copy (its tables copied too).

    Raises
    ------
    DesignError
        If a key is empty or not a string, a dotted key's table is not one of
        :data:`SECTIONS`, or a table to change is not a table.
    """
    out = {k: (dict(v) if isinstance(v, Mapping) else v) for k, v in data.items()}
    for key, raw in changes.items():
        value = raw.item() if hasattr(raw, "item") and hasattr(raw, "dtype") else raw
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
            if not isinstance(table, dict):
                raise DesignError(head, table, "a table")
            table.update(value)
            for k in [k for k, v in table.items() if v is None]:
                del table[k]
        elif value is None:
            out.pop(head, None)
        else:
            out[head] = value
    return {k: v for k, v in out.items() if not (isinstance(v, dict) and not v)}


def design_toml(data: Mapping[str, Any]) -> str:
    """A design-file mapping as TOML text (tomli-w): the design keys in their documented
    order, then one table per section; None (a default) is left out.

    Parameters
    ----------
    data : Mapping
        The design-file mapping (design keys in mm / deg / rpm, and tables).

    Returns
    -------
    str
        The TOML text.
    """
    import tomli_w

    def clean(v: Any) -> Any:
        if isinstance(v, Mapping):
            return {str(k): clean(x) for k, x in v.items() if x is not None}
        if isinstance(v, tuple):
            return [clean(x) for x in v]
        return v

    top = {k: data[k] for k in DESIGN_KEYS if data.get(k) is not None}
    top.update({k: v for k, v in data.items()
                if k not in DESIGN_KEYS and not isinstance(v, Mapping) and v is not None})
    top.update({k: v for k, v in data.items() if isinstance(v, Mapping) and v})
    return tomli_w.dumps(clean(top))


def read_toml(path: str | os.PathLike[str], what: str = "design file") -> dict[str, Any]:
    """The mapping of a TOML file; :class:`~genevakit.errors.DesignFileError` naming ``what``
    it is if it cannot be read or is not UTF-8 TOML. The one reader of genevakit's files.

    Parameters
    ----------
    path : str or os.PathLike
        The file to read.
    what : str, optional
        What the file is, for the error message. Default "design file".

    Returns
    -------
    dict
        The parsed TOML mapping (not validated).

    Raises
    ------
    DesignFileError
        If the file cannot be read, is not UTF-8 or is not valid TOML.
    """
    p = Path(path)
    try:
        raw = p.read_bytes()
    except OSError as exc:
        raise DesignFileError(f"cannot read {what} {str(p)!r}: {exc.strerror}") from exc
    try:
        return tomllib.loads(raw.decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise DesignFileError(f"{what} {str(p)!r} is not UTF-8 text: {exc.reason}") from exc
    except tomllib.TOMLDecodeError as exc:
        raise DesignFileError(f"{what} {str(p)!r} is not valid TOML: {exc}") from exc


def load_design_file(path: str | os.PathLike[str]) -> DesignFile:
    """Read and validate a TOML design file.

    Parameters
    ----------
    path : str or os.PathLike
        The design file.

    Returns
    -------
    DesignFile
        The validated design file (:func:`parse_design`).

    Raises
    ------
    DesignFileError
        If the file cannot be read or is not UTF-8 TOML.
    DesignError, ParameterError
        If its content is invalid (:func:`parse_design`).
    """
    return parse_design(read_toml(path), Path(path))


def load_design(path: str | os.PathLike[str]) -> GenevaDesign:
    """Read a design file and return only its :class:`GenevaDesign`.

    Parameters
    ----------
    path : str or os.PathLike
        The design file.

    Returns
    -------
    GenevaDesign
        Its validated design (the whole file is validated, :func:`load_design_file`).
    """
    return load_design_file(path).design

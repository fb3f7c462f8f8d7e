"""The open CAD parameters: what the paper leaves to the designer.

The paper fixes the slot (centre distance, crank radius, pin radius, clearance, contour) but not
the rest of a part the shop can cut: the locking disc and its running clearance, the relief that
lets the wheel turn, the slot bottom, the bores, the thickness and the material. A
:class:`CadParameters` holds these, validated on construction. Every field whose default
depends on the design is ``None`` by default and resolved by :meth:`CadParameters.resolve`
against a :class:`~genevakit.design.GenevaDesign`; the resolved values are what the drawings,
checks and mass properties use, and :meth:`ResolvedParameters.to_dict` reports them.

Defaults (w = r + e/2 is the slot half-width, all lengths in mm):

================================  ==========================================================
locking_disc_radius_mm            largest radius that leaves a horn wall of 2 * min_wall_mm
                                  between the slot and the locking arc (minus running
                                  clearance)
running_clearance_mm              e clamped to [0.02, 0.1]: locking arc radius minus disc
                                  radius
relief_clearance_mm               5 * running clearance: least gap between the relief and
                                  the wheel during the index (within relief - running
                                  clearance of the locking rim: half the running clearance,
                                  so that the locking surface is not shaved)
min_wall_mm                       0.25 r: limit of the wall-thickness checks
slot_bottom_extension_mm          0.1 r: slot depth beyond the pin's deepest point
slot_bottom_radius_mm             w: full round bottom (a smaller value gives a flat bottom
                                  with two corner radii)
outer_radius_mm                   radius of the mouth corner (flank at alpha = -alpha0)
bore_diameter_mm                  half the innermost slot radius, rounded down
driver_bore_diameter_mm           2 (d - 2 min_wall), d = distance from the driver axis to
                                  the relief, rounded down; 0 means no bore
crank_arm_width_mm                3 r: width of the crank arm / boss around the pin
crank_hub_radius_mm               the locking disc radius
thickness_mm                      20 (the dynamics' default wheel thickness)
density_kg_m3                     7850 (steel)
chord_tolerance_mm                0.001: largest chord error of any polyline
interference_resolution_mm        0.01: smallest overlap the interference check must catch
min_feature_mm                    1: cutter diameter: no slit or whisker of the outlines may
                                  be narrower (the relief is drawn with its whiskers removed)
================================  ==========================================================

In a design file (every key optional, unknown keys are errors)::

    [cad]
    locking_disc_radius_mm = 72.0
    thickness_mm = 20.0
    bore_diameter_mm = 60.0
    density_kg_m3 = 7850.0
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from typing import Any

from ..design import GenevaDesign
from ..errors import ParameterError
from ..material import PLATE_THICKNESS_MM, STEEL_DENSITY_KG_M3
from ..notebook import compact_repr
from ..validation import default_instance, field_names
from ..validation import number as _number

#: Finest chord tolerance and interference resolution accepted. [mm]
MIN_CHORD_TOLERANCE_MM = 1e-4
MIN_INTERFERENCE_RESOLUTION_MM = 1e-3
#: Coarsest chord tolerance and interference resolution accepted. [mm]
MAX_CHORD_TOLERANCE_MM, MAX_INTERFERENCE_RESOLUTION_MM = 0.05, 1.0
#: Range of the cutter diameter (smallest feature of the outlines). [mm]
MIN_FEATURE_MM, MAX_FEATURE_MM = 0.05, 50.0


@dataclass(frozen=True)
class CadParameters:
    """Open parameters of the wheel and driver drawings (mm, kg/m^3); ``None`` = default.

    See the module docstring for the defaults. All lengths are in millimetres. [mm]

    Parameters
    ----------
    locking_disc_radius_mm : float or None, optional
        Radius of the driver's locking disc, > 0 (default None: the largest that leaves a
        horn wall of 2 ``min_wall_mm``, set by :func:`genevakit.cad.wheel.build_wheel`). [mm]
    running_clearance_mm : float or None, optional
        Locking arc radius minus disc radius, > 0 (default None: e clamped to [0.02, 0.1]).
        [mm]
    relief_clearance_mm : float or None, optional
        Least gap between the relief and the wheel during the index, >= the running
        clearance (default None: 5 running clearances). [mm]
    min_wall_mm : float or None, optional
        Limit of the wall-thickness checks, > 0 (default None: 0.25 r). [mm]
    slot_bottom_extension_mm : float or None, optional
        Slot depth beyond the pin's deepest point, >= 0 (default None: 0.1 r). [mm]
    slot_bottom_radius_mm : float or None, optional
        Radius of the slot bottom, in (0, w] (default None: w = r + e/2, a full round
        bottom; smaller: a flat bottom with two corner radii). [mm]
    outer_radius_mm : float or None, optional
        Rim radius of the wheel, > 0 and <= a (default None: the radius of the mouth corner).
        [mm]
    bore_diameter_mm : float or None, optional
        Wheel bore diameter, >= 0 (default None: half the innermost slot radius, rounded
        down). [mm]
    driver_bore_diameter_mm : float or None, optional
        Driver bore diameter, >= 0, 0: no bore (default None: 2 (d - 2 ``min_wall_mm``), d the
        distance from the driver axis to the relief, rounded down). [mm]
    crank_arm_width_mm : float or None, optional
        Width of the crank arm / boss around the pin, > 2 r (default None: 3 r). [mm]
    crank_hub_radius_mm : float or None, optional
        Radius of the crank hub, > 0 (default None: the locking disc radius). [mm]
    thickness_mm : float or None, optional
        Plate thickness of both parts, > 0 (default None: 20 mm). [mm]
    density_kg_m3 : float, optional
        Material density, > 0 (default 7850, steel). [kg/m^3]
    chord_tolerance_mm : float, optional
        Largest chord error of any polyline, in [1e-4, 0.05] (default 0.001). [mm]
    interference_resolution_mm : float, optional
        Smallest overlap the interference check must catch, in [1e-3, 1] and above twice the
        chord tolerance (default 0.01). [mm]
    min_feature_mm : float, optional
        Cutter diameter: no slit or whisker of the outlines may be narrower, in [0.05, 50]
        (default 1). [mm]

    Raises
    ------
    ParameterError
        If a value is not a number or outside its range.
    """

    __repr__ = compact_repr  # only the fields set (a one-line notebook repr)

    locking_disc_radius_mm: float | None = None
    running_clearance_mm: float | None = None
    relief_clearance_mm: float | None = None
    min_wall_mm: float | None = None
    slot_bottom_extension_mm: float | None = None
    slot_bottom_radius_mm: float | None = None
    outer_radius_mm: float | None = None
    bore_diameter_mm: float | None = None
    driver_bore_diameter_mm: float | None = None
    crank_arm_width_mm: float | None = None
    crank_hub_radius_mm: float | None = None
    thickness_mm: float | None = None
    density_kg_m3: float = STEEL_DENSITY_KG_M3
    chord_tolerance_mm: float = 0.001
    interference_resolution_mm: float = 0.01
    min_feature_mm: float = 1.0

    def __post_init__(self) -> None:
        positive = ("locking_disc_radius_mm", "running_clearance_mm", "relief_clearance_mm",
                    "min_wall_mm", "slot_bottom_radius_mm", "outer_radius_mm",
                    "crank_arm_width_mm", "crank_hub_radius_mm", "thickness_mm")
        nonneg = ("slot_bottom_extension_mm", "bore_diameter_mm", "driver_bore_diameter_mm")
        for name in positive:
            object.__setattr__(self, name, _number(name, getattr(self, name), positive=True,
                                                   optional=True))
        for name in nonneg:
            object.__setattr__(self, name, _number(name, getattr(self, name), nonneg=True,
                                                   optional=True))
        dens = _number("density_kg_m3", self.density_kg_m3, positive=True)
        tol = _number("chord_tolerance_mm", self.chord_tolerance_mm, positive=True)
        res = _number("interference_resolution_mm", self.interference_resolution_mm,
                      positive=True)
        feat = _number("min_feature_mm", self.min_feature_mm, positive=True)
        assert dens is not None and tol is not None and res is not None and feat is not None
        # a cutter below 0.05 mm is a laser or a wire, not an end mill; above 50 mm no Geneva
        # part of sensible size could be cut
        if not MIN_FEATURE_MM <= feat <= MAX_FEATURE_MM:
            raise ParameterError("min_feature_mm", self.min_feature_mm,
                                 f"a cutter diameter in [{MIN_FEATURE_MM:g}, "
                                 f"{MAX_FEATURE_MM:g}] mm")
        # 0.05 mm is already far coarser than any shop tolerance; finer than 1e-4 mm (0.1 um,
        # below a ground surface's roughness) makes polylines of millions of vertices and
        # checks of minutes for nothing.
        if not MIN_CHORD_TOLERANCE_MM <= tol <= MAX_CHORD_TOLERANCE_MM:
            raise ParameterError("chord_tolerance_mm", self.chord_tolerance_mm,
                                 f"a value in [{MIN_CHORD_TOLERANCE_MM:g}, "
                                 f"{MAX_CHORD_TOLERANCE_MM:g}] mm")
        if not MIN_INTERFERENCE_RESOLUTION_MM <= res <= MAX_INTERFERENCE_RESOLUTION_MM:
            raise ParameterError("interference_resolution_mm", self.interference_resolution_mm,
                                 f"a value in [{MIN_INTERFERENCE_RESOLUTION_MM:g}, "
                                 f"{MAX_INTERFERENCE_RESOLUTION_MM:g}] mm (1 um "
                                 f"takes ~10 s for the paper's wheel)")
        if res <= 2.0 * tol:
            raise ParameterError(
                "interference_resolution_mm", self.interference_resolution_mm,
                f"a value above twice chord_tolerance_mm = {tol:g} mm (the outlines' own "
                f"error must not hide an overlap)")
        object.__setattr__(self, "density_kg_m3", dens)
        object.__setattr__(self, "chord_tolerance_mm", tol)
        object.__setattr__(self, "interference_resolution_mm", res)
        object.__setattr__(self, "min_feature_mm", feat)

    @classmethod
    def from_section(cls, section: Mapping[str, Any] | None) -> CadParameters:
        """Parse the ``[cad]`` table of a design file (keys = field names, units in names).

        Parameters
        ----------
        section : Mapping[str, Any] or None
            The ``[cad]`` table (None or empty: every default).

        Returns
        -------
        CadParameters
            The validated parameters.

        Raises
        ------
        ParameterError
            If ``section`` is not a table, has an unknown key, or a value is invalid (the
            field named ``cad.<key>``).
        """
        if section is None:
            return default_instance(cls)
        if not isinstance(section, Mapping):
            raise ParameterError("cad", section, "a table")
        if not section:
            return default_instance(cls)
        names = field_names(cls)
        for key in section:
            if key not in names:
                raise ParameterError(f"cad.{key}", section[key],
                                     f"a known key (one of {', '.join(names)})")
        try:
            return cls(**dict(section))
        except ParameterError as exc:
            raise ParameterError(f"cad.{exc.field}", exc.value, exc.allowed) from None

    def to_dict(self) -> dict[str, Any]:
        """The parameters as a dict keyed by the ``[cad]`` names (mm, kg/m^3; None: defaulted).

        Returns
        -------
        dict
            Field name to value, as given (None where defaulted).
        """
        return asdict(self)

    def resolve(self, design: GenevaDesign) -> ResolvedParameters:
        """The parameters with every design-dependent default filled in that can be filled
        before the geometry exists (see :func:`genevakit.cad.wheel.build_wheel` for the
        locking disc radius, :func:`genevakit.cad.driver.build_driver` for the driver bore).

        Parameters
        ----------
        design : GenevaDesign
            The design (pin radius r, clearance e, crank radius, centre distance).

        Returns
        -------
        ResolvedParameters
            The parameters with their design-dependent defaults.

        Raises
        ------
        ParameterError
            If a value does not fit the design: a slot bottom radius above w, a crank arm no
            wider than the pin, a relief clearance below the running clearance, a rim radius
            above a, or a running clearance above a tenth of the crank radius.
        """
        r = design.pin_radius_mm
        e = design.clearance_mm
        w = r + 0.5 * e
        run = self.running_clearance_mm if self.running_clearance_mm is not None \
            else min(max(e, 0.02), 0.1)
        relief = self.relief_clearance_mm if self.relief_clearance_mm is not None else 5.0 * run
        min_wall = self.min_wall_mm if self.min_wall_mm is not None else 0.25 * r
        ext = self.slot_bottom_extension_mm if self.slot_bottom_extension_mm is not None \
            else 0.1 * r
        rb = self.slot_bottom_radius_mm if self.slot_bottom_radius_mm is not None else w
        if rb > w * (1.0 + 1e-12):
            raise ParameterError("slot_bottom_radius_mm", self.slot_bottom_radius_mm,
                                 f"a radius <= the slot half-width r + e/2 = {w:g} mm")
        rb = min(rb, w)
        arm = self.crank_arm_width_mm if self.crank_arm_width_mm is not None else 3.0 * r
        if arm <= 2.0 * r:
            raise ParameterError("crank_arm_width_mm", self.crank_arm_width_mm,
                                 f"a width above the pin diameter 2 r = {2 * r:g} mm")
        thick = self.thickness_mm if self.thickness_mm is not None else PLATE_THICKNESS_MM
        if relief < run:
            raise ParameterError(_defaulted("relief_clearance_mm", self.relief_clearance_mm),
                                 relief, f"a value >= running_clearance_mm = {run:g} mm")
        outer = self.outer_radius_mm
        if outer is not None and not outer <= design.center_distance_mm:
            raise ParameterError(
                "outer_radius_mm", outer,
                f"a rim radius <= the centre distance a = {design.center_distance_mm:g} mm "
                f"(the crank axis must not lie inside the wheel; the mouth corner is at "
                f"{design.outer_radius_mm:.4g} mm)")
        if run > 0.1 * design.crank_radius_mm:
            raise ParameterError(
                _defaulted("running_clearance_mm", self.running_clearance_mm), run,
                f"a value below a tenth of the crank radius b = {design.crank_radius_mm:.4g} "
                f"mm (set [cad] running_clearance_mm for so small a crank)")
        return ResolvedParameters(
            locking_disc_radius_mm=self.locking_disc_radius_mm,
            running_clearance_mm=run, relief_clearance_mm=relief, min_wall_mm=min_wall,
            slot_bottom_extension_mm=ext, slot_bottom_radius_mm=rb,
            outer_radius_mm=self.outer_radius_mm, bore_diameter_mm=self.bore_diameter_mm,
            driver_bore_diameter_mm=self.driver_bore_diameter_mm, crank_arm_width_mm=arm,
            crank_hub_radius_mm=self.crank_hub_radius_mm, thickness_mm=thick,
            density_kg_m3=self.density_kg_m3, chord_tolerance_mm=self.chord_tolerance_mm,
            interference_resolution_mm=self.interference_resolution_mm,
            min_feature_mm=self.min_feature_mm)


@dataclass(frozen=True)
class ResolvedParameters:
    """:class:`CadParameters` with the design-dependent defaults filled in. [mm, kg/m^3]

    ``locking_disc_radius_mm``, ``outer_radius_mm``, ``bore_diameter_mm``,
    ``driver_bore_diameter_mm`` and ``crank_hub_radius_mm`` stay ``None`` here when defaulted:
    they depend on the geometry and are filled in by the part builders, which report the value
    they used on the part.

    Parameters
    ----------
    locking_disc_radius_mm : float or None
        Radius of the locking disc; None: set by the wheel builder. [mm]
    running_clearance_mm : float
        Locking arc radius minus disc radius. [mm]
    relief_clearance_mm : float
        Least gap between the relief and the wheel during the index. [mm]
    min_wall_mm : float
        Limit of the wall-thickness checks. [mm]
    slot_bottom_extension_mm : float
        Slot depth beyond the pin's deepest point. [mm]
    slot_bottom_radius_mm : float
        Radius of the slot bottom. [mm]
    outer_radius_mm : float or None
        Rim radius of the wheel; None: the mouth corner's. [mm]
    bore_diameter_mm : float or None
        Wheel bore diameter; None: set by the wheel builder. [mm]
    driver_bore_diameter_mm : float or None
        Driver bore diameter; None: set by the driver builder. [mm]
    crank_arm_width_mm : float
        Width of the crank arm / boss around the pin. [mm]
    crank_hub_radius_mm : float or None
        Radius of the crank hub; None: the locking disc radius. [mm]
    thickness_mm : float
        Plate thickness of both parts. [mm]
    density_kg_m3 : float
        Material density. [kg/m^3]
    chord_tolerance_mm : float
        Largest chord error of any polyline. [mm]
    interference_resolution_mm : float
        Smallest overlap the interference check must catch. [mm]
    min_feature_mm : float
        Cutter diameter: smallest slit or whisker width. [mm]
    """

    locking_disc_radius_mm: float | None
    running_clearance_mm: float
    relief_clearance_mm: float
    min_wall_mm: float
    slot_bottom_extension_mm: float
    slot_bottom_radius_mm: float
    outer_radius_mm: float | None
    bore_diameter_mm: float | None
    driver_bore_diameter_mm: float | None
    crank_arm_width_mm: float
    crank_hub_radius_mm: float | None
    thickness_mm: float
    density_kg_m3: float
    chord_tolerance_mm: float
    interference_resolution_mm: float
    min_feature_mm: float  #: cutter diameter: smallest slit or whisker width

    def to_dict(self) -> dict[str, Any]:
        """The resolved parameters as a dict keyed by the ``[cad]`` names (mm, kg/m^3).

        Returns
        -------
        dict
            Field name to value (None: filled in by the part builders).
        """
        return asdict(self)


def _defaulted(name: str, given: float | None) -> str:
    """The key's name for a message, saying when its value is a default the user never set."""
    return name if given is not None else f"{name} (default, not set in [cad])"


def round_down_mm(value: float) -> float:
    """A size rounded down to a drawing-friendly value: whole mm from 10 mm, else 0.1 mm.

    Parameters
    ----------
    value : float
        The size. [mm]

    Returns
    -------
    float
        ``value`` rounded down to a whole mm if >= 10 mm, else to 0.1 mm. [mm]
    """
    if value >= 10.0:
        return float(math.floor(value))
    return math.floor(value * 10.0) / 10.0

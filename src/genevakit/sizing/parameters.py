r"""Inputs of the sizing: the ``[materials]``, ``[drive]`` and ``[sizing]`` tables.

Every field carries its unit in its name; every material default carries its source:

=================================  ==========  ==============================================
field                              default     source
=================================  ==========  ==============================================
pin / wheel_youngs_modulus_GPa     207         steel, the paper (section 3): E = 207 GPa
pin / wheel_poisson_ratio          0.29        steel, the paper (section 3): mu = 0.29
allowable_contact_pressure_MPa     1500        ISO 6336-5:2016, case-hardened wrought steel,
                                               quality MQ: contact fatigue limit
                                               sigma_Hlim = 1500 N/mm^2 (the same Hertz peak
                                               pressure, of a gear flank)
allowable_bending_stress_MPa       500         ISO 6336-5:2016, case-hardened wrought steel,
                                               quality MQ: bending fatigue limit
                                               sigma_Flim = 500 N/mm^2
wear_coefficient                   1.3e-4      Archard (1953), J. Appl. Phys. 24, 981,
                                               Table I: hardened tool steel, dry (a
                                               lubricated contact wears orders of magnitude
                                               less: give a measured k)
wheel_hardness_HV                  697         60 HRC (a case-hardened flank) = 697 HV,
                                               ASTM E140 / ISO 18265 conversion table
=================================  ==========  ==============================================

The hardness enters Archard's law in pascals, H = HV * 9.80665 MPa (HV is kgf/mm^2).

The ``[drive]`` table (optional: without it no motor check is made) describes motor and
gearbox: ``gear_ratio`` (motor speed / crank speed), ``efficiency`` of the gearbox,
``motor_inertia_kg_m2``, ``rated_torque_N_m`` and ``peak_torque_N_m`` of the motor,
``rated_speed_rpm`` (the speed up to which those torques are available) and
``max_inertia_ratio`` (reflected load inertia / motor inertia; 10 is a common servo rule of
thumb, not a standard: set your vendor's value).

The ``[sizing]`` table holds the load case and options: ``holding_torque_N_m`` (a torque on
the wheel in dwell, taken by the locking arc), ``pin_axial_gap_mm`` (crank plate to wheel
face: the pin is a cantilever from the crank plate, loaded at the middle of the wheel
thickness of ``[cad]``), ``roller_load_rating_N`` and ``roller_bearing`` ("ball" or
"roller": the life exponent of ISO 281) of the bearing of a roller pin, ``life_cycles`` (the
index cycles for the wear and bearing reports, at most 1e11), ``allowable_wear_mm`` (the
deepest flank wear over those cycles; default half the clearance, at least 0.01 mm: a flank
worn that deep doubles the clearance), ``crank_angle_step_deg`` (kinetostatic sampling),
``dynamic`` (also run the dynamics with clearance).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import asdict, dataclass, fields
from typing import Any

from ..errors import ParameterError
from ..notebook import compact_repr
from ..validation import choice, known_keys, number

#: Pascals per Vickers hardness unit (HV is kgf/mm^2 = 9.80665 MPa).
PA_PER_HV = 9.80665e6
#: Most index cycles of a life (ten indexes a second for three centuries). [-]
MAX_LIFE_CYCLES = 1e11
#: Finest kinetostatic crank-angle step. [deg]
MIN_CRANK_ANGLE_STEP_DEG = 1e-3
#: Coarsest kinetostatic crank-angle step. [deg]
MAX_CRANK_ANGLE_STEP_DEG = 2.0
#: Smallest default wear allowance (a slot without clearance may still wear this deep). [mm]
MIN_WEAR_ALLOWANCE_MM = 0.01


def _from_mapping(cls: Any, section: str, raw: Mapping[str, Any] | None) -> Any:
    if raw is None:
        return cls()
    if not isinstance(raw, Mapping):
        raise ParameterError(section, raw, "a table")
    known_keys(section, raw, [f.name for f in fields(cls)])
    try:
        return cls(**dict(raw))
    except ParameterError as exc:
        raise ParameterError(f"{section}.{exc.field}", exc.value, exc.allowed) from None


@dataclass(frozen=True)
class MaterialParameters:
    """Elastic constants, allowable stresses and wear data of pin and wheel (see module).

    Parameters
    ----------
    pin_youngs_modulus_GPa : float, optional
        Young's modulus of the pin [GPa] (default 207).
    pin_poisson_ratio : float, optional
        Poisson's ratio of the pin, in (-1, 0.5) (default 0.29).
    wheel_youngs_modulus_GPa : float, optional
        Young's modulus of the wheel [GPa] (default 207).
    wheel_poisson_ratio : float, optional
        Poisson's ratio of the wheel, in (-1, 0.5) (default 0.29).
    allowable_contact_pressure_MPa : float, optional
        Allowable Hertz peak pressure [MPa] (default 1500).
    allowable_bending_stress_MPa : float, optional
        Allowable pin bending stress [MPa] (default 500).
    wear_coefficient : float, optional
        Archard's dimensionless wear coefficient k [-] (default 1.3e-4).
    wheel_hardness_HV : float, optional
        Vickers hardness of the wheel's flanks [HV] (default 697).

    Raises
    ------
    ~genevakit.errors.ParameterError
        If a value is out of range.
    """

    __repr__ = compact_repr  # only the fields set (a one-line notebook repr)

    pin_youngs_modulus_GPa: float = 207.0
    pin_poisson_ratio: float = 0.29
    wheel_youngs_modulus_GPa: float = 207.0
    wheel_poisson_ratio: float = 0.29
    allowable_contact_pressure_MPa: float = 1500.0
    allowable_bending_stress_MPa: float = 500.0
    wear_coefficient: float = 1.3e-4
    wheel_hardness_HV: float = 697.0

    def __post_init__(self) -> None:
        for name in ("pin_youngs_modulus_GPa", "wheel_youngs_modulus_GPa",
                     "allowable_contact_pressure_MPa", "allowable_bending_stress_MPa",
                     "wheel_hardness_HV"):
            object.__setattr__(self, name, number(name, getattr(self, name), positive=True))
        for name in ("pin_poisson_ratio", "wheel_poisson_ratio"):
            v = number(name, getattr(self, name))
            if not -1.0 < v < 0.5:
                raise ParameterError(name, getattr(self, name), "a number in (-1, 0.5)")
            object.__setattr__(self, name, v)
        object.__setattr__(self, "wear_coefficient",
                           number("wear_coefficient", self.wear_coefficient, nonneg=True))

    @property
    def hardness_Pa(self) -> float:
        """Wheel flank hardness for Archard's law, HV * 9.80665 MPa. [Pa]"""
        return self.wheel_hardness_HV * PA_PER_HV

    @classmethod
    def from_mapping(cls, raw: Mapping[str, Any] | None) -> MaterialParameters:
        """From the ``[materials]`` table (keys = field names; unknown keys are errors).

        Parameters
        ----------
        raw : Mapping of str to Any or None
            The table (None: the defaults).

        Returns
        -------
        MaterialParameters
            The validated parameters.

        Raises
        ------
        ~genevakit.errors.ParameterError
            If a key is unknown or a value is invalid (the key named ``table.key``).
        """
        return _from_mapping(cls, "materials", raw)

    def to_dict(self) -> dict[str, Any]:
        """Every field as a JSON-ready dict (the ``[materials]`` keys, units in the names).

        Returns
        -------
        dict of str to Any
            Field name to value.
        """
        return asdict(self)


@dataclass(frozen=True)
class DriveParameters:
    """Motor and gearbox between the motor and the crank (see module).

    Parameters
    ----------
    gear_ratio : float, optional
        Motor speed / crank speed, i [-] (default 1).
    efficiency : float, optional
        Gearbox efficiency eta, in (0, 1] (default 1).
    motor_inertia_kg_m2 : float or None, optional
        The motor's rotor inertia [kg m^2] (default None: no inertia-ratio check).
    rated_torque_N_m : float or None, optional
        The motor's rated torque [N m] (default None: not checked).
    peak_torque_N_m : float or None, optional
        The motor's peak torque, at least the rated one [N m] (default None: not checked).
    rated_speed_rpm : float or None, optional
        The speed up to which those torques are available [rpm] (default None: not
        checked).
    max_inertia_ratio : float, optional
        Largest reflected load inertia / motor inertia [-] (default 10).

    Raises
    ------
    ~genevakit.errors.ParameterError
        If a value is out of range.
    """

    __repr__ = compact_repr  # only the fields set (a one-line notebook repr)

    gear_ratio: float = 1.0
    efficiency: float = 1.0
    motor_inertia_kg_m2: float | None = None
    rated_torque_N_m: float | None = None
    peak_torque_N_m: float | None = None
    rated_speed_rpm: float | None = None
    max_inertia_ratio: float = 10.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "gear_ratio", number("gear_ratio", self.gear_ratio,
                                                      positive=True))
        eta = number("efficiency", self.efficiency, positive=True)
        if eta > 1.0:
            raise ParameterError("efficiency", self.efficiency, "a number in (0, 1]")
        object.__setattr__(self, "efficiency", eta)
        for name in ("motor_inertia_kg_m2", "rated_torque_N_m", "peak_torque_N_m",
                     "rated_speed_rpm"):
            object.__setattr__(self, name, number(name, getattr(self, name), positive=True,
                                                  optional=True))
        object.__setattr__(self, "max_inertia_ratio",
                           number("max_inertia_ratio", self.max_inertia_ratio, positive=True))
        if (self.peak_torque_N_m is not None and self.rated_torque_N_m is not None
                and self.peak_torque_N_m < self.rated_torque_N_m):
            raise ParameterError("peak_torque_N_m", self.peak_torque_N_m,
                                 f"a torque >= rated_torque_N_m = {self.rated_torque_N_m:g}")

    @classmethod
    def from_mapping(cls, raw: Mapping[str, Any] | None) -> DriveParameters | None:
        """From the ``[drive]`` table; None when the table is absent.

        Parameters
        ----------
        raw : Mapping of str to Any or None
            The table (None: absent).

        Returns
        -------
        DriveParameters or None
            The validated parameters, or None without a table.

        Raises
        ------
        ~genevakit.errors.ParameterError
            If a key is unknown or a value is invalid (the key named ``table.key``).
        """
        if raw is None:
            return None
        return _from_mapping(cls, "drive", raw)

    def to_dict(self) -> dict[str, Any]:
        """Every field as a JSON-ready dict (the ``[drive]`` keys, units in the names).

        Returns
        -------
        dict of str to Any
            Field name to value.
        """
        return asdict(self)


@dataclass(frozen=True)
class SizingOptions:
    """Load case and options of the sizing (see module).

    Parameters
    ----------
    holding_torque_N_m : float, optional
        A torque on the wheel in dwell, taken by the locking arc [N m] (default 0: none).
    pin_axial_gap_mm : float, optional
        Crank plate to wheel face, the pin's unloaded length [mm] (default 1).
    roller_load_rating_N : float or None, optional
        Basic dynamic load rating C of a roller pin's bearing [N] (default None: no life
        computed).
    roller_bearing : str, optional
        ``"roller"`` (default) or ``"ball"``: the ISO 281 life exponent.
    life_cycles : float, optional
        Index cycles of the life for the wear and bearing checks, at most
        :data:`MAX_LIFE_CYCLES` (default 1e6).
    crank_angle_step_deg : float, optional
        Kinetostatic crank-angle step, in [1e-3, 2] [deg] (default 0.1).
    dynamic : bool, optional
        Also size under the dynamics with clearance (default True).
    allowable_wear_mm : float or None, optional
        Deepest flank wear after ``life_cycles`` [mm] (default None: see
        :meth:`wear_allowance_mm`).

    Raises
    ------
    ~genevakit.errors.ParameterError
        If a value is out of range.
    """

    __repr__ = compact_repr  # only the fields set (a one-line notebook repr)

    holding_torque_N_m: float = 0.0
    pin_axial_gap_mm: float = 1.0
    roller_load_rating_N: float | None = None
    roller_bearing: str = "roller"
    life_cycles: float = 1e6
    crank_angle_step_deg: float = 0.1
    dynamic: bool = True
    #: deepest flank wear after ``life_cycles`` (None: half the clearance, at least
    #: :data:`MIN_WEAR_ALLOWANCE_MM`: a flank worn that deep doubles the clearance) [mm]
    allowable_wear_mm: float | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "holding_torque_N_m",
                           number("holding_torque_N_m", self.holding_torque_N_m, nonneg=True))
        object.__setattr__(self, "pin_axial_gap_mm",
                           number("pin_axial_gap_mm", self.pin_axial_gap_mm, nonneg=True))
        object.__setattr__(self, "roller_load_rating_N",
                           number("roller_load_rating_N", self.roller_load_rating_N,
                                  positive=True, optional=True))
        choice("roller_bearing", self.roller_bearing, ("ball", "roller"))
        life = number("life_cycles", self.life_cycles, positive=True)
        if life > MAX_LIFE_CYCLES:
            raise ParameterError("life_cycles", self.life_cycles,
                                 f"index cycles <= {MAX_LIFE_CYCLES:g} (ten indexes a second "
                                 f"for three centuries)")
        object.__setattr__(self, "life_cycles", life)
        step = number("crank_angle_step_deg", self.crank_angle_step_deg, positive=True)
        if not MIN_CRANK_ANGLE_STEP_DEG <= step <= MAX_CRANK_ANGLE_STEP_DEG:
            raise ParameterError("crank_angle_step_deg", self.crank_angle_step_deg,
                                 f"a step in [{MIN_CRANK_ANGLE_STEP_DEG:g}, "
                                 f"{MAX_CRANK_ANGLE_STEP_DEG:g}] deg (finer only "
                                 f"multiplies the samples: 1e-3 deg is 1.4e5 of them)")
        object.__setattr__(self, "crank_angle_step_deg", step)
        if not isinstance(self.dynamic, bool):
            raise ParameterError("dynamic", self.dynamic, "true or false")
        object.__setattr__(self, "allowable_wear_mm",
                           number("allowable_wear_mm", self.allowable_wear_mm, positive=True,
                                  optional=True))

    def wear_allowance_mm(self, clearance_mm: float) -> float:
        """The deepest flank wear allowed over the life for a slot of clearance e [mm]:
        ``allowable_wear_mm``, or e/2 (at least :data:`MIN_WEAR_ALLOWANCE_MM`). [mm]

        Parameters
        ----------
        clearance_mm : float
            The slot clearance e [mm].

        Returns
        -------
        float
            The wear allowance [mm].
        """
        if self.allowable_wear_mm is not None:
            return float(self.allowable_wear_mm)
        return max(0.5 * clearance_mm, MIN_WEAR_ALLOWANCE_MM)

    @classmethod
    def from_mapping(cls, raw: Mapping[str, Any] | None) -> SizingOptions:
        """From the ``[sizing]`` table (keys = field names; unknown keys are errors).

        Parameters
        ----------
        raw : Mapping of str to Any or None
            The table (None: the defaults).

        Returns
        -------
        SizingOptions
            The validated options.

        Raises
        ------
        ~genevakit.errors.ParameterError
            If a key is unknown or a value is invalid (the key named ``table.key``).
        """
        return _from_mapping(cls, "sizing", raw)

    def to_dict(self) -> dict[str, Any]:
        """Every field as a JSON-ready dict (the ``[sizing]`` keys, units in the names).

        Returns
        -------
        dict of str to Any
            Field name to value.
        """
        return asdict(self)

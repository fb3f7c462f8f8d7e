r"""Parameters of the clearance dynamics: contact, friction, wheel and solver.

Every quantity is in SI units and its unit is part of its name. The defaults are the paper's
MSC Adams settings (section 3), which are exactly Adams View's defaults in millimetre units
(docs/paper.md, "The contact model"):

=========================  =====================  ============================================
parameter                  default                paper / Adams
=========================  =====================  ============================================
stiffness_N_per_m_n        3.98e11 N/m^2.2        1e5 N/mm^2.2 (Adams default), see below
force_exponent             2.2                    e = 2.2
max_damping_N_s_per_m      1e4                    C_max = 1e4 N s/m (10 N s/mm)
damping_depth_m            1e-4                   sigma_max = 1e-4 m (0.1 mm)
mu_static / mu_dynamic     0.3 / 0.1              0.3 / 0.1
stiction_velocity_m_s      0.1                    0.1 m/s
friction_velocity_m_s      1.0                    "step number 1000" = 1000 mm/s
=========================  =====================  ============================================

The paper prints the stiffness as "K = 1e8 N/m". That is a units error: with a force exponent
the stiffness has units N/m^n, and Adams' default 1e5 N/mm^2.2 is
1e5 * 1000^2.2 N/m^2.2 = 3.98e11 N/m^2.2. Read as 1e8 N/m^2.2 it is 3981 times too soft and
lets the pin sink more than 1 mm into the flank at the nominal load, ten times the clearance
(:func:`check_parameters` warns about such a set).

The paper gives no wheel inertia. The dynamics takes J from its caller
(:func:`~genevakit.dynamics.simulate`'s ``wheel_inertia``): :class:`genevakit.Geneva` passes
the inertia of the drawn wheel outline (:mod:`genevakit.cad`, the default
``wheel_inertia_model = "outline"``). Without one, ``wheel_inertia_kg_m2`` or the solid-disc
model (:func:`disc_inertia`: a disc of the wheel's outer radius,
:math:`J = \tfrac12 \rho \pi R^4 t`, slots not subtracted) give it. The value used and its
origin are reported with every result.

TOML: the optional ``[dynamics]`` table of a design file takes the field names of
:class:`DynamicsParameters` as keys (flat), e.g.::

    [dynamics]
    contact_model = "impact"
    stiffness_N_per_m_n = 3.98e11
    wheel_inertia_kg_m2 = 1.5
    tolerance = 1e-4

Unknown keys are errors.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Mapping
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from ..design import GenevaDesign
from ..errors import GenevaWarning, ParameterError
from ..material import PLATE_THICKNESS_MM, STEEL_DENSITY_KG_M3
from ..notebook import compact_repr
from ..units import M_PER_MM, MM_PER_M
from ..validation import choice, default_instance, field_names
from ..validation import number as _number
from .nominal import NOMINAL_SAMPLES, nominal_motion

#: Contact models: name -> (kernel id, description).
CONTACT_MODELS: Mapping[str, tuple[int, str]] = {
    "impact": (0, "Adams IMPACT: F = max(0, K d^n + STEP(d, 0, 0, dmax, cmax) d')"),
    "hunt_crossley": (1, "Hunt-Crossley 1975: F = K d^n (1 + 3(1 - cr)/2 d'/v0)"),
    "lankarani_nikravesh": (2, "Lankarani-Nikravesh 1990: F = K d^n (1 + 3(1 - cr^2)/4 d'/v0)"),
    "flores": (3, "Flores et al. 2011: F = K d^n (1 + 8(1 - cr)/(5 cr) d'/v0)"),
}

#: Adams' default stiffness 1e5 N/mm^2.2 in SI: 1e5 * 1000**2.2 N/m^2.2.
ADAMS_STIFFNESS_N_PER_M_N = 1e5 * 1000.0**2.2
#: The paper's printed value "K = 1e8 N/m" (a units error, see the module docstring).
PAPER_PRINTED_STIFFNESS = 1e8

# Plausibility limits (docs/guide/refusals.md).
#: Most solver steps of one run (about 1 s per million on this machine's kernel).
MAX_STEPS = 10_000_000
#: Finest and coarsest cap on the step. [deg of crank rotation]
MIN_STEP_DEG, MAX_STEP_DEG = 1e-3, 10.0
#: Range of the solver's local error tolerance. [-]
MIN_TOLERANCE, MAX_TOLERANCE = 1e-13, 1e-1
#: Widest impact window of the Table 2 metrics. [deg of crank rotation]
MAX_METRIC_WINDOW_DEG = 45.0
#: Largest force exponent n of the contact law. [-]
MAX_FORCE_EXPONENT = 3.0
#: Largest wheel offset at release: a locking play is hundredths of a degree. [deg]
MAX_RELEASE_ANGLE_DEG = 1.0
#: Largest wheel speed at release. [rad/s]
MAX_RELEASE_SPEED_RAD_S = 10.0
#: The stiffness test: under this force the pin must sink at least MIN_REFERENCE_DEPTH_M
#: (a steel line contact 20 mm long sinks ~0.5 um under 1 kN). [N], [m]
STIFFNESS_REFERENCE_FORCE_N = 1e3
MIN_REFERENCE_DEPTH_M = 1e-9


@dataclass(frozen=True)
class WheelInertia:
    """The wheel's moment of inertia about its axis and where it comes from.

    Parameters
    ----------
    value_kg_m2 : float
        J, without the load, > 0 [kg m^2].
    origin : str
        Where it comes from, a sentence for the reports.
    """

    value_kg_m2: float  #: J, without the load [kg m^2]
    origin: str  #: a sentence for the reports

    def __repr__(self) -> str:
        origin = self.origin if len(self.origin) <= 200 else self.origin[:199] + "..."
        return f"WheelInertia(J = {self.value_kg_m2:.5g} kg m^2; {origin})"

    def _repr_html_(self) -> str:
        from ..notebook import result_html

        return result_html(self)

    def __post_init__(self) -> None:
        _number("wheel_inertia_kg_m2", self.value_kg_m2, positive=True)


def disc_inertia(design: GenevaDesign, thickness_mm: float = PLATE_THICKNESS_MM,
                 density_kg_m3: float = STEEL_DENSITY_KG_M3) -> WheelInertia:
    """A solid disc of the wheel's outer radius R: J = rho pi R^4 t / 2 (slots not subtracted).

    ``thickness_mm`` [mm], ``density_kg_m3`` [kg/m^3].

    Parameters
    ----------
    design : ~genevakit.design.GenevaDesign
        The design (of the program's law).
    thickness_mm : float, optional
        The disc's thickness t [mm] (default
        :data:`~genevakit.material.PLATE_THICKNESS_MM`, 20 mm).
    density_kg_m3 : float, optional
        The density rho [kg/m^3] (default
        :data:`~genevakit.material.STEEL_DENSITY_KG_M3`, 7850).

    Returns
    -------
    WheelInertia
        J [kg m^2] and its origin.
    """
    radius = design.outer_radius_mm * M_PER_MM
    j = 0.5 * density_kg_m3 * math.pi * radius**4 * thickness_mm * M_PER_MM
    return WheelInertia(j, f"solid disc of the outer radius {design.outer_radius_mm:.2f} mm, "
                           f"{thickness_mm:g} mm thick, density {density_kg_m3:g} kg/m^3 "
                           f"(slots not subtracted)")


@dataclass(frozen=True)
class DynamicsParameters:
    """Contact, friction, wheel and solver parameters of one simulation (SI units).

    Parameters
    ----------
    contact_model : str
        One of "impact" (Adams IMPACT, default), "hunt_crossley", "lankarani_nikravesh",
        "flores" (see :mod:`genevakit.dynamics.contact`).
    stiffness_N_per_m_n : float
        Contact stiffness K. [N/m^n]
    force_exponent : float
        Force exponent n (>= 1). [-]
    max_damping_N_s_per_m : float
        IMPACT: full damping coefficient c_max, reached at ``damping_depth_m``. [N s/m]
    damping_depth_m : float
        IMPACT: penetration d_max at which the damping reaches c_max. [m]
    restitution : float
        Coefficient of restitution c_r in (0, 1] of the continuous models. [-]
    min_impact_speed_m_s : float
        Floor on the impact speed v0 of the continuous models: a grazing contact (v0 -> 0)
        would otherwise get an unbounded damping factor chi/v0. [m/s]
    friction : bool
        Coulomb friction on (True) or off.
    mu_static, mu_dynamic : float
        Static and dynamic friction coefficients, mu_dynamic <= mu_static. [-]
    stiction_velocity_m_s : float
        Adams stiction transition velocity v_s (> 0). [m/s]
    friction_velocity_m_s : float
        Adams friction transition velocity v_d (> v_s). [m/s]
    roller_pin : bool
        The pin is a roller free to spin: no sliding friction.
    wheel_inertia_kg_m2 : float or None
        Moment of inertia J of the wheel about its axis; None: from ``wheel_inertia_model``.
        [kg m^2]
    wheel_inertia_model : str
        Where J comes from when ``wheel_inertia_kg_m2`` is None: "outline" (default) -- the
        wheel's outline as drawn by :mod:`genevakit.cad` (slots, locking arcs, bore; thickness
        and density of the design file's [cad] table, default 20 mm steel), resolved by
        :class:`genevakit.Geneva`, which falls back to the disc (with a note) if the outline
        cannot be built; or "disc" (:func:`disc_inertia`).
    wheel_thickness_mm, wheel_density_kg_m3 : float or None
        Of the disc model; None: those of the drawing ([cad] ``thickness_mm``,
        ``density_kg_m3``; defaults :mod:`genevakit.material`). [mm], [kg/m^3]
    load_inertia_kg_m2 : float
        Inertia of the driven load, added to J (>= 0). [kg m^2]
    resisting_torque_N_m : float
        Constant torque opposing the wheel's rotation (>= 0), smoothed over
        ``resisting_speed_rad_s`` around standstill. [N m]
    viscous_torque_N_m_s : float
        Viscous resisting torque per wheel speed (>= 0). [N m s/rad]
    resisting_speed_rad_s : float
        Speed over which the constant resisting torque builds up (> 0). [rad/s]
    brake_torque_N_m : float
        Anti-backlash brake: a constant torque opposing the wheel's rotation (>= 0), added to
        ``resisting_torque_N_m`` (same smoothing), that keeps the pin on its driving flank
        through the reversal (:mod:`genevakit.dynamics.anti_backlash`). [N m]
    release_angle_deg : float
        Wheel angle at release (pin entry) relative to the hold angle, positive ahead in the
        indexing direction: where the locking play left the wheel (|value| <= 1 deg). [deg]
    release_speed_rad_s : float
        Wheel speed at release (default 0: at rest in the lock). [rad/s]
    mouth_corner : bool
        Model the contact of the pin with the flank's corner at the slot mouth (default): the
        pin rolls over it as it leaves; off, the flank simply ends and the exit force drops
        to zero in one instant.
    tolerance : float
        Dimensionless local error tolerance of the adaptive solver, relative to the clearance
        (wheel angle) and the peak nominal wheel speed. Against a converged run the Table 2
        metrics and impact speeds are within about 0.002 % at 1e-6, 0.02 % at 1e-5 and
        0.15 % at 1e-4 (paper example, J = 1 kg m^2, 120 rpm; the work-precision table of
        docs/guide/dynamics.md, "Accuracy"); above 1e-4 the step is limited by
        ``max_step_deg``, not by the tolerance (0.5 % combined, 1.8 % on the classic entry
        spike).
    max_steps : int
        Accepted + rejected steps allowed before the run is declared not converging.
    max_step_deg : float
        Largest step, in degrees of crank rotation, so that no contact is stepped over. [deg]
    metric_window_deg : float
        Minimum width of the impact windows of the Table 2 metrics (:mod:`.metrics`). [deg]
    settle_fraction : float
        An impact window lasts until the vibration stays below this fraction of the program's
        peak acceleration (:mod:`.metrics`). [-]
    """

    __repr__ = compact_repr  # only the fields set (a one-line notebook repr)

    contact_model: str = "impact"
    stiffness_N_per_m_n: float = ADAMS_STIFFNESS_N_PER_M_N
    force_exponent: float = 2.2
    max_damping_N_s_per_m: float = 1e4
    damping_depth_m: float = 1e-4
    restitution: float = 0.8
    min_impact_speed_m_s: float = 1e-3
    friction: bool = True
    mu_static: float = 0.3
    mu_dynamic: float = 0.1
    stiction_velocity_m_s: float = 0.1
    friction_velocity_m_s: float = 1.0
    roller_pin: bool = False
    wheel_inertia_kg_m2: float | None = None
    wheel_inertia_model: str = "outline"
    wheel_thickness_mm: float | None = None
    wheel_density_kg_m3: float | None = None
    load_inertia_kg_m2: float = 0.0
    resisting_torque_N_m: float = 0.0
    viscous_torque_N_m_s: float = 0.0
    resisting_speed_rad_s: float = 1e-3
    brake_torque_N_m: float = 0.0
    release_angle_deg: float = 0.0
    release_speed_rad_s: float = 0.0
    mouth_corner: bool = True
    tolerance: float = 1e-6
    max_steps: int = 200_000
    max_step_deg: float = 0.5
    metric_window_deg: float = 5.0
    settle_fraction: float = 0.1

    def __post_init__(self) -> None:
        choice("wheel_inertia_model", self.wheel_inertia_model, ("outline", "disc"))
        if self.contact_model not in CONTACT_MODELS:
            raise ParameterError("contact_model", self.contact_model,
                                 "one of " + ", ".join(repr(m) for m in CONTACT_MODELS))
        stiff = _number("stiffness_N_per_m_n", self.stiffness_N_per_m_n, positive=True)
        n_exp = _number("force_exponent", self.force_exponent, minimum=1.0)
        if n_exp > MAX_FORCE_EXPONENT:
            raise ParameterError("force_exponent", self.force_exponent,
                                 f"a number in [1, {MAX_FORCE_EXPONENT:g}] (Hertz: 1 to 1.5; "
                                 f"Adams: 2.2)")
        depth = (STIFFNESS_REFERENCE_FORCE_N / stiff) ** (1.0 / n_exp)
        if depth < MIN_REFERENCE_DEPTH_M:
            raise ParameterError(
                "stiffness_N_per_m_n", self.stiffness_N_per_m_n,
                f"a stiffness under which the pin sinks at least {MIN_REFERENCE_DEPTH_M:g} m "
                f"under {STIFFNESS_REFERENCE_FORCE_N:g} N (K <= "
                f"{STIFFNESS_REFERENCE_FORCE_N / MIN_REFERENCE_DEPTH_M ** n_exp:.3g} "
                f"N/m^{n_exp:g}; got a penetration of {depth:.3g} m: stiffer than any steel "
                f"contact, the solver would resolve nothing but the contact's vibration)")
        _number("max_damping_N_s_per_m", self.max_damping_N_s_per_m, nonneg=True)
        _number("damping_depth_m", self.damping_depth_m, positive=True)
        cr = _number("restitution", self.restitution)
        if not 0.0 < cr <= 1.0:
            raise ParameterError("restitution", self.restitution, "a number in (0, 1]")
        _number("min_impact_speed_m_s", self.min_impact_speed_m_s, positive=True)
        for flag in ("friction", "roller_pin", "mouth_corner"):
            if not isinstance(getattr(self, flag), bool):
                raise ParameterError(flag, getattr(self, flag), "true or false")
        mus = _number("mu_static", self.mu_static, nonneg=True)
        mud = _number("mu_dynamic", self.mu_dynamic, nonneg=True)
        if mud > mus:
            raise ParameterError("mu_dynamic", self.mu_dynamic,
                                 f"a value <= mu_static = {mus:g}")
        vs = _number("stiction_velocity_m_s", self.stiction_velocity_m_s, positive=True)
        vd = _number("friction_velocity_m_s", self.friction_velocity_m_s, positive=True)
        if vd <= vs:
            raise ParameterError("friction_velocity_m_s", self.friction_velocity_m_s,
                                 f"a value > stiction_velocity_m_s = {vs:g}")
        if self.wheel_inertia_kg_m2 is not None:
            _number("wheel_inertia_kg_m2", self.wheel_inertia_kg_m2, positive=True)
        for name in ("wheel_thickness_mm", "wheel_density_kg_m3"):
            if getattr(self, name) is not None:
                _number(name, getattr(self, name), positive=True)
        _number("load_inertia_kg_m2", self.load_inertia_kg_m2, nonneg=True)
        _number("resisting_torque_N_m", self.resisting_torque_N_m, nonneg=True)
        _number("viscous_torque_N_m_s", self.viscous_torque_N_m_s, nonneg=True)
        _number("resisting_speed_rad_s", self.resisting_speed_rad_s, positive=True)
        _number("brake_torque_N_m", self.brake_torque_N_m, nonneg=True)
        for name, limit, what in (
                ("release_angle_deg", MAX_RELEASE_ANGLE_DEG,
                 "an angle in [-{0:g}, {0:g}] deg (a locking play; a larger offset is a "
                 "wrongly assembled wheel)"),
                ("release_speed_rad_s", MAX_RELEASE_SPEED_RAD_S,
                 "a speed in [-{0:g}, {0:g}] rad/s (a wheel rattling in its lock)")):
            if abs(_number(name, getattr(self, name))) > limit:
                raise ParameterError(name, getattr(self, name), what.format(limit))
        tol = _number("tolerance", self.tolerance, positive=True)
        if not MIN_TOLERANCE <= tol <= MAX_TOLERANCE:
            raise ParameterError("tolerance", self.tolerance,
                                 f"a number in [{MIN_TOLERANCE:g}, {MAX_TOLERANCE:g}]")
        ms = self.max_steps
        if isinstance(ms, bool) or not isinstance(ms, int | np.integer) or not (
                1 <= ms <= MAX_STEPS):
            raise ParameterError("max_steps", ms, f"an integer in [1, {MAX_STEPS:.0e}] (each "
                                                  f"million steps takes about a second)")
        step = _number("max_step_deg", self.max_step_deg, positive=True)
        if not MIN_STEP_DEG <= step <= MAX_STEP_DEG:
            raise ParameterError("max_step_deg", self.max_step_deg,
                                 f"a number in [{MIN_STEP_DEG:g}, {MAX_STEP_DEG:g}] deg (a finer "
                                 f"cap makes "
                                 f"more than {2 * 90 / MIN_STEP_DEG:.0e} steps per index)")
        win = _number("metric_window_deg", self.metric_window_deg, positive=True)
        if win > MAX_METRIC_WINDOW_DEG:
            raise ParameterError("metric_window_deg", self.metric_window_deg,
                                 f"a crank angle in (0, {MAX_METRIC_WINDOW_DEG:g}] deg")
        settle = _number("settle_fraction", self.settle_fraction, positive=True)
        if settle >= 1.0:
            raise ParameterError("settle_fraction", self.settle_fraction, "a number in (0, 1)")

    # --- derived --------------------------------------------------------------------------
    @property
    def model_id(self) -> int:
        """Kernel id of :attr:`contact_model` in :data:`CONTACT_MODELS` (0: impact .. 3: flores)."""
        return CONTACT_MODELS[self.contact_model][0]

    @property
    def chi(self) -> float:
        """Damping factor chi of the continuous models (0 for IMPACT). [-]"""
        from .contact import chi_factor

        return chi_factor(self.contact_model, self.restitution)

    #: The fields that decide the wheel's J (:meth:`resolve_inertia`; a cache of J keys on
    #: them, :attr:`inertia_key`).
    INERTIA_FIELDS = ("wheel_inertia_kg_m2", "wheel_inertia_model", "wheel_thickness_mm",
                      "wheel_density_kg_m3")

    @property
    def inertia_key(self) -> tuple[Any, ...]:
        """The values of :data:`INERTIA_FIELDS`: two parameter sets with the same key give the
        same J for the same wheel."""
        return tuple(getattr(self, f) for f in self.INERTIA_FIELDS)

    def resolve_inertia(self, design: GenevaDesign,
                        wheel_inertia: WheelInertia | float | None = None, *,
                        outline: Callable[[], WheelInertia] | None = None,
                        plate: tuple[float, float] | None = None) -> WheelInertia:
        """The wheel's J of a run (without the load) and where it comes from: the one rule.

        1. ``wheel_inertia_kg_m2`` if set;
        2. the caller's ``wheel_inertia`` (a :class:`WheelInertia` already resolved, e.g. by
           :meth:`genevakit.Geneva.wheel_inertia`, or a value [kg m^2]);
        3. the solid disc (:func:`disc_inertia`) if ``wheel_inertia_model = "disc"``, of
           :meth:`disc_plate` with ``plate`` = (thickness [mm], density [kg/m^3]) of the
           drawing (default: the standard plate);
        4. else (``"outline"``) ``outline()``, the drawn wheel's J; if it fails for any
           reason, the disc, with the reason in its origin. Without ``outline`` it raises: the
           dynamics does not draw wheels.

        Parameters
        ----------
        design : ~genevakit.design.GenevaDesign
            The design (its outer radius for the disc).
        wheel_inertia : WheelInertia or float or None, optional
            The caller's J, resolved or a value [kg m^2] (default None).
        outline : callable or None, optional
            Returns the drawn wheel's :class:`WheelInertia` (default None: none).
        plate : tuple of float or None, optional
            (thickness [mm], density [kg/m^3]) of the drawing for the disc (default None:
            the standard plate).

        Returns
        -------
        WheelInertia
            J without the load [kg m^2] and where it comes from.

        Raises
        ------
        ~genevakit.errors.ParameterError
            If the outline is needed and ``outline`` is None, or ``wheel_inertia`` is not a
            positive number.
        """
        if self.wheel_inertia_kg_m2 is not None:
            return WheelInertia(float(self.wheel_inertia_kg_m2), "given (wheel_inertia_kg_m2)")
        if isinstance(wheel_inertia, WheelInertia):
            return wheel_inertia
        if wheel_inertia is not None:
            return WheelInertia(_number("wheel_inertia", wheel_inertia, positive=True),
                                "given by the caller")
        disc_plate = self.disc_plate() if plate is None else self.disc_plate(*plate)
        if self.wheel_inertia_model == "disc":
            return disc_inertia(design, *disc_plate)
        if outline is None:
            raise ParameterError(
                "wheel_inertia", None,
                "the wheel's inertia: wheel_inertia_model = 'outline' needs the drawn wheel -- "
                "run through genevakit.Geneva(...).simulate(), pass wheel_inertia=, or set "
                "wheel_inertia_kg_m2 or wheel_inertia_model = 'disc'")
        try:
            return outline()
        except Exception as exc:  # noqa: BLE001 - any failure of the drawing: the disc, said so
            disc = disc_inertia(design, *disc_plate)
            return WheelInertia(disc.value_kg_m2, f"{disc.origin}; the wheel's outline could "
                                f"not be built ({type(exc).__name__}: {exc})")

    def disc_plate(self, thickness_mm: float = PLATE_THICKNESS_MM,
                   density_kg_m3: float = STEEL_DENSITY_KG_M3) -> tuple[float, float]:
        """(thickness [mm], density [kg/m^3]) of the disc model: this table's values where
        set, else the given ones (the drawing's).

        Parameters
        ----------
        thickness_mm : float, optional
            The drawing's thickness [mm] (default
            :data:`~genevakit.material.PLATE_THICKNESS_MM`).
        density_kg_m3 : float, optional
            The drawing's density [kg/m^3] (default
            :data:`~genevakit.material.STEEL_DENSITY_KG_M3`).

        Returns
        -------
        tuple of float
            (thickness [mm], density [kg/m^3]): ``wheel_thickness_mm`` and
            ``wheel_density_kg_m3`` where set.
        """
        return (thickness_mm if self.wheel_thickness_mm is None else self.wheel_thickness_mm,
                density_kg_m3 if self.wheel_density_kg_m3 is None else self.wheel_density_kg_m3)

    @property
    def total_resisting_torque_N_m(self) -> float:
        """The constant torque opposing the wheel: resisting (load) + anti-backlash brake.
        [N m]"""
        return self.resisting_torque_N_m + self.brake_torque_N_m

    @property
    def release_angle_rad(self) -> float:
        """:attr:`release_angle_deg` in radians. [rad]"""
        return math.radians(self.release_angle_deg)

    def static_penetration_m(self, force_N: float) -> float:
        """Penetration under a constant normal force F: (F / K)^(1/n). [m]

        Parameters
        ----------
        force_N : float
            The normal force F [N] (negative taken as 0).

        Returns
        -------
        float
            The static penetration [m].
        """
        return float((max(force_N, 0.0) / self.stiffness_N_per_m_n) ** (1.0 / self.force_exponent))

    def replace(self, **changes: Any) -> DynamicsParameters:
        """A copy with some fields changed (validated again).

        Parameters
        ----------
        **changes : Any
            Field names and their new values, in the fields' units (in the names).

        Returns
        -------
        DynamicsParameters
            The new parameters; this one is unchanged.

        Raises
        ------
        ~genevakit.errors.ParameterError
            If a name is not a field, or a value is invalid.
        """
        names = set(field_names(type(self)))
        unknown = sorted(set(changes) - names)
        if unknown:
            raise ParameterError(unknown[0], changes[unknown[0]],
                                 "a field of DynamicsParameters (one of " + ", ".join(sorted(names))
                                 + ")")
        d = asdict(self)
        d.update(changes)
        return DynamicsParameters(**d)

    def to_dict(self) -> dict[str, Any]:
        """Every field as a JSON-ready dict (keys = the ``[dynamics]`` keys, units in the names).

        Returns
        -------
        dict of str to Any
            Field name to value.
        """
        return asdict(self)

    @classmethod
    def from_mapping(cls, raw: Mapping[str, Any]) -> DynamicsParameters:
        """Parameters from the ``[dynamics]`` table of a design file (keys = field names).

        Parameters
        ----------
        raw : Mapping of str to Any
            The table (empty: the defaults).

        Returns
        -------
        DynamicsParameters
            The validated parameters.

        Raises
        ------
        ~genevakit.errors.ParameterError
            If a key is unknown or a value is invalid (the key named ``table.key``).
        """
        if not isinstance(raw, Mapping):
            raise ParameterError("dynamics", raw, "a table")
        if not raw:  # the defaults, validated once (frozen: one instance serves every design)
            return default_instance(cls)
        names = field_names(cls)
        unknown = sorted(set(raw) - set(names))
        if unknown:
            raise ParameterError(f"dynamics.{unknown[0]}", raw[unknown[0]],
                                 "a known key (one of " + ", ".join(names) + ")")
        try:
            return cls(**dict(raw))
        except ParameterError as exc:
            raise ParameterError(f"dynamics.{exc.field}", exc.value, exc.allowed) from None


def nominal_contact_force(design: GenevaDesign, program: Any, params: DynamicsParameters,
                          total_inertia_kg_m2: float,
                          n: int = NOMINAL_SAMPLES) -> tuple[float, float]:
    """Largest normal force needed to drive the design's own motion, and where. [N], [rad]

    F = |(J + J_load) eps2 + c_v omega2 + T0 sign(omega2)| / (rho cos(pressure angle)) along
    the motion program at n crank angles (no clearance, no friction,
    :func:`genevakit.dynamics.nominal.nominal_motion`): the load the contact carries in
    steady running. ``total_inertia_kg_m2``: J + J_load of the run.

    Parameters
    ----------
    design : ~genevakit.design.GenevaDesign
        The design (of the program's law).
    program : ~genevakit.program.MotionProgram
        The motion program driven.
    params : DynamicsParameters
        The viscous torque and the constant resisting torques (load and brake).
    total_inertia_kg_m2 : float
        J + J_load of the run [kg m^2].
    n : int, optional
        Crank angles over the engagement (default
        :data:`~genevakit.dynamics.nominal.NOMINAL_SAMPLES`).

    Returns
    -------
    tuple of float
        The largest normal force [N] and its crank angle [rad].
    """
    nominal = nominal_motion(design, program, total_inertia_kg_m2,
                             params.viscous_torque_N_m_s, params.total_resisting_torque_N_m, n)
    return nominal.force_N, nominal.alpha_rad


def check_parameters(design: GenevaDesign, program: Any, params: DynamicsParameters,
                     nominal: tuple[float, float], *, warn: bool = True) -> list[str]:
    """Physical plausibility notes; each is also issued as a :class:`GenevaWarning`.

    Warns when the static penetration (F/K)^(1/n) at the nominal contact force exceeds the
    clearance e: the contact is then so soft that the pin sinks deeper than the play it is
    meant to model (the paper's printed K = 1e8 N/m does this). ``nominal``: the
    (force, crank angle) of :func:`nominal_contact_force` for the run's inertia.

    Parameters
    ----------
    design : ~genevakit.design.GenevaDesign
        The design (its clearance e).
    program : ~genevakit.program.MotionProgram
        The motion program of the run.
    params : DynamicsParameters
        The run's parameters (stiffness and force exponent).
    nominal : tuple of float
        The nominal contact force [N] and its crank angle [rad].
    warn : bool, optional
        Issue each note as a :class:`~genevakit.errors.GenevaWarning` (default True).

    Returns
    -------
    list of str
        The notes (empty: nothing doubtful).
    """
    notes: list[str] = []
    force, alpha = nominal
    depth = params.static_penetration_m(force)
    if design.e > 0.0 and depth > design.e:  # e = 0: nothing to compare with
        notes.append(
            f"static penetration {depth * MM_PER_M:.3g} mm at the nominal contact force "
            f"{force:.3g} N (alpha = {math.degrees(alpha):.1f} deg) exceeds the clearance "
            f"e = {design.clearance_mm:g} mm: the contact stiffness "
            f"{params.stiffness_N_per_m_n:.3g} N/m^{params.force_exponent:g} is too soft for "
            f"this clearance (the paper's printed 'K = 1e8 N/m' is a units error for "
            f"1e5 N/mm^2.2 = {ADAMS_STIFFNESS_N_PER_M_N:.3g} N/m^2.2)")
    if warn:
        for note in notes:
            warnings.warn(note, GenevaWarning, stacklevel=2)
    return notes

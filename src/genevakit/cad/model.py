"""A design turned into parts: the wheel and the driver for one motion program."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from ..design import GenevaDesign
from ..program import MotionProgram, make_program
from .driver import DriverGeometry, build_driver
from .geometry import Part
from .parameters import CadParameters, ResolvedParameters
from .wheel import WheelGeometry, build_wheel


@dataclass(frozen=True, repr=False)
class CadModel:
    """Wheel and driver of a design, with the parameters they were built from. [mm]

    Parameters
    ----------
    design : GenevaDesign
        The design.
    program : MotionProgram
        The motion program the wheel's slots are cut for (classic or combined).
    params : CadParameters
        The CAD parameters as given.
    resolved : ResolvedParameters
        The same with the design-dependent defaults filled in.
    wheel : WheelGeometry
        The drawn wheel, wheel frame. [mm]
    driver : DriverGeometry
        The drawn driver (locking disc, crank, pin), driver frame. [mm]
    """

    design: GenevaDesign
    program: MotionProgram
    params: CadParameters
    resolved: ResolvedParameters
    wheel: WheelGeometry
    driver: DriverGeometry

    def _repr_html_(self) -> str:
        from ..notebook import result_html

        return result_html(self)

    def __repr__(self) -> str:
        return (f"CadModel({self.kind}, wheel of {self.design.slots} slots, outer radius "
                f"{self.wheel.outer_radius_mm:.4g} mm)")

    @property
    def kind(self) -> str:
        """Motion program: "classic" or "combined"."""
        return self.program.kind

    def heights(self) -> dict[str, tuple[float, float]]:
        """Where each part's solid lies along the axes: (z0, height) from its plane. [mm]

        The wheel, the locking disc and the pin stand on the plane z = 0 through the
        thickness t; the crank plate carries the disc and the pin from below (half the
        thickness, z in [-t/2, 0]). The STL and STEP exports both extrude by these.

        Returns
        -------
        dict of str to tuple of float
            ``wheel``, ``locking_disc``, ``crank``, ``pin``: (z0, height). [mm]
        """
        t = self.resolved.thickness_mm
        return {"wheel": (0.0, t), "locking_disc": (0.0, t), "crank": (-0.5 * t, 0.5 * t),
                "pin": (0.0, t)}

    def driver_parts(self) -> dict[str, Part]:
        """The driver's parts in its own frame, in file order. [mm]

        Returns
        -------
        dict of str to Part
            ``locking_disc``, ``crank``, ``pin`` (crank axis at the origin). [mm]
        """
        dr = self.driver
        return {"locking_disc": dr.disc, "crank": dr.crank, "pin": dr.pin}

    def placed(self, alpha: float, beta: float | None = None) -> dict[str, Part]:
        """All parts in the world frame at crank angle alpha [rad] (wheel angle from the
        motion, or ``beta`` [rad] if given): keys wheel, locking_disc, crank, pin.

        Parameters
        ----------
        alpha : float
            Crank angle. [rad]
        beta : float or None, optional
            Wheel angle (default None: :func:`wheel_angle` at ``alpha``). [rad]

        Returns
        -------
        dict of str to Part
            ``wheel``, ``locking_disc``, ``crank``, ``pin`` in the world frame (the wheel
            axis at the origin, the crank axis at (a, 0)). [mm]
        """
        if beta is None:
            beta = wheel_angle(self, alpha)
        rot, off = math.pi - alpha, (self.design.center_distance_mm, 0.0)
        return {
            "wheel": self.wheel.part.transformed(beta),
            "locking_disc": self.driver.disc.transformed(rot, off),
            "crank": self.driver.crank.transformed(rot, off),
            "pin": self.driver.pin.transformed(rot, off),
        }

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready summary: program kind, resolved parameters, wheel and driver values.

        Returns
        -------
        dict
            ``kind``, ``parameters`` (:meth:`ResolvedParameters.to_dict`), ``wheel`` and
            ``driver`` (their ``to_dict``).
        """
        return {
            "kind": self.kind,
            "parameters": self.resolved.to_dict(),
            "wheel": self.wheel.to_dict(),
            "driver": self.driver.to_dict(),
        }


def wheel_angle(model: CadModel, alpha: float) -> float:
    """Wheel angle at crank angle alpha over a whole revolution: the motion program during the
    engagement, the locked position -beta0 / +beta0 (held by the locking disc) outside. [rad]

    Parameters
    ----------
    model : CadModel
        The model (its design and motion program).
    alpha : float
        Crank angle, any value (taken modulo 2 pi). [rad]

    Returns
    -------
    float
        The wheel angle beta. [rad]
    """
    d = model.design
    al = math.remainder(alpha, 2.0 * math.pi)
    if al < -d.alpha0:
        return -d.beta0
    if al > d.alpha0:
        return d.beta0
    return float(model.program.derivatives(al)[0])


def build_model(design: GenevaDesign, kind: str = "combined",
                params: CadParameters | None = None,
                program: MotionProgram | None = None) -> CadModel:
    """Build wheel and driver for a design ("classic" or "combined" slot contour).

    Parameters
    ----------
    design : GenevaDesign
        The design.
    kind : str, optional
        ``"classic"`` or ``"combined"`` (the default): the motion program the slot is cut
        for, unless ``program`` is given.
    params : CadParameters or None, optional
        The CAD parameters (default None: :class:`CadParameters` defaults).
    program : MotionProgram or None, optional
        The motion program to use (default None: made from ``design`` and ``kind``).

    Returns
    -------
    CadModel
        The wheel and driver with the parameters they were built from.
    """
    prog = make_program(design, kind) if program is None else program
    prm = CadParameters() if params is None else params
    res = prm.resolve(design)
    wheel = build_wheel(design, prog, res)
    driver = build_driver(design, prog, res, wheel)
    return CadModel(design, prog, prm, res, wheel, driver)

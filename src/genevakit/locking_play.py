r"""The locking play: how far the wheel can turn in its lock during the dwell.

During the dwell the wheel is held by the driver's convex locking disc (radius R) sitting in
the wheel's concave locking arc (radius R + c, c the running clearance), centred on the crank
axis at distance a from the wheel axis. Turning the wheel by theta moves the arc's centre
on a circle of radius a by the chord :math:`2a\sin(\theta/2)`; the disc stays inside the arc
while that chord is at most c, so the wheel can stand anywhere within

.. math:: |\theta| \le \theta_p = 2 \arcsin\frac{c}{2a}

of its hold angle when the pin enters. At the mouth (radius rho_e) that moves the pin
sideways in the slot by about :math:`\rho_e \theta_p`: towards the driving flank (the wheel
turned back, theta < 0) or away from it (theta > 0). A clearance-compensated entry
(:mod:`genevakit.entry_gap`) with an entry gap below that offset meets its flank with
interference in the worst case; the dynamics takes the release angle as
``[dynamics] release_angle_deg`` to measure that sensitivity.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from .design import GenevaDesign
from .errors import ParameterError


@dataclass(frozen=True)
class LockingPlay:
    """The wheel's angular play in its lock and what it does at the slot mouth."""

    angle_rad: float  #: theta_p: the wheel stands within +-theta_p of its hold angle [rad]
    running_clearance_mm: float  #: c: locking arc radius minus locking disc radius [mm]
    lateral_at_mouth_mm: float  #: rho_e theta_p: the pin's sideways offset at entry [mm]
    center_distance_mm: float  #: a [mm]
    entry_radius_mm: float  #: rho_e, the pin's distance from the wheel axis at entry [mm]

    def running_clearance_for(self, lateral_mm: float) -> float:
        """The running clearance whose play moves the pin ``lateral_mm`` at the mouth. [mm]"""
        theta = max(lateral_mm, 0.0) / self.entry_radius_mm
        return 2.0 * self.center_distance_mm * math.sin(0.5 * theta)

    @property
    def angle_deg(self) -> float:
        """theta_p in degrees. [deg]"""
        return math.degrees(self.angle_rad)

    def to_dict(self) -> dict[str, Any]:
        return {"angle_deg": self.angle_deg, "running_clearance_mm": self.running_clearance_mm,
                "lateral_at_mouth_mm": self.lateral_at_mouth_mm}


def locking_play(design: GenevaDesign, running_clearance_mm: float) -> LockingPlay:
    """The play of a wheel whose locking arc is ``running_clearance_mm`` larger in radius than
    the locking disc (see the module)."""
    c = float(running_clearance_mm)
    a = design.center_distance_mm
    if not (math.isfinite(c) and 0.0 <= c < 2.0 * a):
        raise ParameterError("running_clearance_mm", running_clearance_mm,
                             f"a clearance in [0, 2a = {2 * a:g}) mm")
    theta = 2.0 * math.asin(c / (2.0 * a))
    return LockingPlay(theta, c, design.entry_radius_mm * theta, a, design.entry_radius_mm)


@dataclass(frozen=True)
class MouthMargins:
    """The locking play against the gaps the pin has at the mouth when it enters. [mm]"""

    play: LockingPlay
    driving_gap_mm: float  #: to the driving flank (the wheel turned back closes it)
    far_gap_mm: float  #: to the far flank (the wheel turned ahead closes it)

    @property
    def ok(self) -> bool:
        """The pin cannot meet a flank with interference anywhere within the play."""
        return self.play.lateral_at_mouth_mm <= min(self.driving_gap_mm, self.far_gap_mm)

    @property
    def max_running_clearance_mm(self) -> float:
        """The largest running clearance whose play stays within both gaps. [mm]"""
        return self.play.running_clearance_for(min(self.driving_gap_mm, self.far_gap_mm))

    def format(self) -> str:
        p = self.play
        head = (f"locking play: +-{p.angle_deg:.4g} deg (running clearance "
                f"{p.running_clearance_mm:g} mm) moves the pin {p.lateral_at_mouth_mm:.4g} mm "
                f"sideways at the mouth, where it has {self.driving_gap_mm:.4g} mm to its "
                f"driving flank and {self.far_gap_mm:.4g} mm to the far one")
        if self.ok:
            return head + ": within both"
        return (head + ": released off its hold angle by the play the pin can meet a flank "
                f"with interference (README, 'Impact-free engagement'); a running clearance "
                f"<= {self.max_running_clearance_mm:.3g} mm keeps it within")

    def to_dict(self) -> dict[str, Any]:
        return {**self.play.to_dict(), "driving_gap_mm": self.driving_gap_mm,
                "far_gap_mm": self.far_gap_mm, "within": self.ok,
                "max_running_clearance_mm": self.max_running_clearance_mm}

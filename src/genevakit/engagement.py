"""The impact-free engagement study: entry and reversal spikes against clearance and play.

For one design file it runs the index motion of

- three slots: ``classic``, ``combined`` (the plain offset, entry gap e/2) and
  ``compensated`` (the combined slot with ``entry_gap_mm = 0``, :mod:`genevakit.entry_gap`);
- each without and with the anti-backlash brake (:mod:`genevakit.dynamics.anti_backlash`,
  the recommended torque: the kinematic minimum plus its margin);
- over a range of clearances e (default 0.01 .. 0.2 mm);
- at J = 1 kg m^2 and at the drawn wheel's J (of that clearance's wheel);

and, at the design's own clearance, the entry spike against the wheel's position at release
within the locking play at entry (:mod:`genevakit.locking_play`: from the drawn outlines,
behind and ahead, which differ: the relief beside the entering horn lets the wheel turn
further ahead) for entry gaps 0, e/4 and e/2, each direction swept to its own play (or to the
release angle that moves the pin by e/2 at the mouth, if larger). Everything else comes from
the design file (contact, friction, speed). :func:`engagement_study` returns the two tables as
pandas DataFrames; ``genevakit engagement FILE`` writes them (CSV, Markdown, a plot).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from .errors import ParameterError
from .geneva import Geneva

#: Clearances of the default sweep. [mm]
CLEARANCES_MM = (0.01, 0.02, 0.05, 0.1, 0.2)
#: The slots of the sweep: name -> (motion program kind, entry gap as a fraction of e/2).
SLOTS = {"classic": ("classic", 1.0), "combined": ("combined", 1.0),
         "compensated": ("combined", 0.0)}
#: Entry gaps of the play sweep, as fractions of e/2.
PLAY_GAPS = (0.0, 0.5, 1.0)
#: Release positions of the play sweep, as multiples of the larger of the drawn play at entry
#: in that direction (negative: behind, positive: ahead) and the release angle that moves the
#: pin by e/2 at the mouth.
PLAY_STEPS = (-1.0, -0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 1.0)
#: The wheel inertias of the study: a fixed 1 kg m^2 and the drawn wheel's.
INERTIAS = ("1 kg m^2", "drawn")


@dataclass(frozen=True, repr=False)
class EngagementStudy:
    """The study's tables (pandas DataFrames, units in the column names).

    Parameters
    ----------
    clearance : pandas.DataFrame
        One row per (J, slot, brake, clearance): the run's keys and its Table 2 spikes
        [deg/s^2], impact speeds [mm/s], forces [N] and energy [J].
    play : pandas.DataFrame
        One row per (J, entry gap, release angle) at the design's clearance.
    play_behind_deg : float
        The drawn wheel's play at entry, turned back. [deg]
    play_ahead_deg : float
        The drawn wheel's play at entry, turned ahead. [deg]
    design_clearance_mm : float
        The design's own clearance e, of the play sweep. [mm]
    """

    clearance: Any  #: one row per (J, slot, brake, clearance)
    play: Any  #: one row per (J, entry gap, release angle)
    play_behind_deg: float  #: the drawn wheel's play at entry, turned back [deg]
    play_ahead_deg: float  #: the drawn wheel's play at entry, turned ahead [deg]
    design_clearance_mm: float

    def __repr__(self) -> str:
        return (f"EngagementStudy({len(self.clearance)} clearance runs, {len(self.play)} play "
                f"runs; drawn play at entry -{self.play_behind_deg:.4g} / "
                f"+{self.play_ahead_deg:.4g} deg)")

    def markdown(self) -> str:
        """The engagement tables: eps_a and eps_c per slot and clearance, and eps_a vs play.

        Returns
        -------
        str
            Markdown text: per J a clearance table and a play table [deg/s^2], with the
            worst case over the drawn play.
        """
        lines: list[str] = []
        df = self.clearance
        for j in INERTIAS:
            lines += [f"Entry spike eps_a / reversal spike eps_c [deg/s^2], J = {j}"
                      + (" (the drawn wheel of each clearance)" if j == "drawn" else "") + ":",
                      ""]
            es = sorted(df["clearance_mm"].unique())
            lines.append("| slot | brake | " + " | ".join(f"e = {e:g} mm" for e in es) + " |")
            lines.append("|---|---|" + "---|" * len(es))
            for slot in SLOTS:
                for brake in (False, True):
                    sel = df[(df.inertia == j) & (df.slot == slot) & (df.brake == brake)]
                    cells = []
                    for e in es:
                        row = sel[sel.clearance_mm == e]
                        if row.empty:
                            cells.append("")
                            continue
                        c = row.eps_c_deg_s2.iloc[0]
                        rev = f"{c:.0f}" if math.isfinite(c) else \
                            f"({-row.decel_peak_deg_s2.iloc[0]:.0f})"
                        cells.append(f"{row.eps_a_deg_s2.iloc[0]:.0f} / {rev}")
                    label = "anti-backlash" if brake else "none"
                    lines.append(f"| {slot} | {label} | " + " | ".join(cells) + " |")
            lines.append("")
        lines += ["(In brackets: no flank switch, so no reversal impact; the largest "
                  "deceleration after alpha = 0 instead.)", ""]
        pl = self.play
        for j in INERTIAS:
            lines += [f"Entry spike eps_a [deg/s^2] vs the wheel's position at release "
                      f"(e = {self.design_clearance_mm:g} mm, J = {j}; the drawn play at "
                      f"entry is -{self.play_behind_deg:.4f} / +{self.play_ahead_deg:.4f} "
                      f"deg; negative: turned back, the pin pressed towards its flank):", ""]
            sel = pl[pl.inertia == j]
            angles = sorted(sel["release_angle_deg"].unique())
            offsets = [sel[sel.release_angle_deg == a].pin_offset_at_mouth_mm.iloc[0]
                       for a in angles]
            lines.append("| entry gap | " + " | ".join(f"{a:+.4f} deg ({o:+.3f} mm)"
                                                      for a, o in zip(angles, offsets,
                                                                      strict=True)) + " |")
            lines.append("|---|" + "---|" * len(angles))
            for g0 in sorted(sel["entry_gap_mm"].unique()):
                row = sel[sel.entry_gap_mm == g0].sort_values("release_angle_deg")
                lines.append(f"| {g0:g} mm | " + " | ".join(f"{v:.0f}" for v in
                                                           row.eps_a_deg_s2) + " |")
            lines.append("")
            inside = sel[sel.release_angle_deg.between(-self.play_behind_deg * (1 + 1e-9),
                                                       self.play_ahead_deg * (1 + 1e-9))]
            worst = ", ".join(
                f"{g0:g} mm: {inside[inside.entry_gap_mm == g0].eps_a_deg_s2.abs().max():.0f}"
                for g0 in sorted(sel["entry_gap_mm"].unique()))
            lines += [f"Worst case |eps_a| over the drawn play (J = {j}), per entry gap: "
                      f"{worst} deg/s^2.", ""]
        return "\n".join(lines)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready study: both tables as records, the drawn play [deg], clearance [mm].

        Returns
        -------
        dict
            Keys "clearance" and "play" (lists of row dicts), "play_behind_deg",
            "play_ahead_deg" [deg] and "design_clearance_mm" [mm].
        """
        return {"clearance": self.clearance.to_dict(orient="records"),
                "play": self.play.to_dict(orient="records"),
                "play_behind_deg": self.play_behind_deg,
                "play_ahead_deg": self.play_ahead_deg,
                "design_clearance_mm": self.design_clearance_mm}


def _record(res: Any, **keys: Any) -> dict[str, Any]:
    mt = res.metrics
    after = (res.alpha > 0.0) & (res.alpha <= res.design.alpha0)
    return {**keys, "eps_a_deg_s2": mt.eps_a_deg_s2, "eps_c_deg_s2": mt.eps_c_deg_s2,
            "decel_peak_deg_s2": float(np.degrees(np.abs(res.eps2[after]).max()))
            if after.any() else math.nan,
            "eps_b_deg_s2": mt.eps_b_deg_s2, "eps_d_deg_s2": mt.eps_d_deg_s2,
            "entry_impact_speed_mm_s": mt.entry_impact_speed_m_s * 1e3,
            "reversal_impact_speed_mm_s": mt.reversal_impact_speed_m_s * 1e3,
            "first_contact_deg": mt.first_contact_deg,
            "flank_switch_deg": mt.flank_switch_deg,
            "nominal_peak_accel_deg_s2": mt.nominal_peak_accel_deg_s2,
            "peak_contact_force_N": mt.peak_contact_force_N,
            "input_energy_J": float(res.work_drive[-1]),
            "wheel_inertia_kg_m2": res.setup["wheel_inertia_kg_m2"]}


def _inertia(g: Geneva, kind: str, which: str) -> dict[str, Any]:
    """The run's J: 1 kg m^2, or the drawn wheel's (its outline's, whatever J the file's
    [dynamics] table gives)."""
    if which == "drawn":
        return {"wheel_inertia_kg_m2": g.mass_properties(kind).polar_moment_kg_m2}
    return {"wheel_inertia_kg_m2": 1.0}


def _brake(g: Geneva, kind: str, inertia: dict[str, Any], margin: float) -> float:
    from .dynamics.anti_backlash import kinematic_brake

    params = g.dynamics_parameters.replace(**inertia)
    total = inertia["wheel_inertia_kg_m2"] + params.load_inertia_kg_m2
    return (1.0 + margin) * kinematic_brake(g.program(kind), params, total).torque_N_m


def engagement_study(geneva: Geneva, clearances_mm: Sequence[float] = CLEARANCES_MM, *,
                     margin: float = 0.1,
                     progress: Callable[[float], None] | None = None) -> EngagementStudy:
    """Run the study for ``geneva`` (see the module). ``margin``: of the anti-backlash brake
    over its kinematic minimum.

    Parameters
    ----------
    geneva : Geneva
        The design file's mechanism (its contact, friction, speed and other settings are
        used as they are).
    clearances_mm : sequence of float, optional
        The clearances e of the sweep, each > 0. Default :data:`CLEARANCES_MM`. [mm]
    margin : float, optional
        The anti-backlash brake's torque over its kinematic minimum, as a fraction in
        [0, 1] (0.1 = 10 %). Default 0.1.
    progress : callable or None, optional
        Called with the fraction of the runs done, in (0, 1], after each run. Default None.

    Returns
    -------
    EngagementStudy
        The clearance and play tables and the drawn play at entry.

    Raises
    ------
    ParameterError
        If a clearance is not > 0, ``margin`` is invalid, or the locking disc does not bound
        the play at entry.
    """
    import pandas as pd

    from .dynamics.anti_backlash import validate_margin

    margin = validate_margin(margin, what="a fraction over the kinematic minimum")
    es = [float(e) for e in clearances_mm]
    if not es or any(not (math.isfinite(e) and e > 0.0) for e in es):
        raise ParameterError("clearances_mm", clearances_mm, "clearances > 0 mm")
    base = geneva.replace(**{"dynamics.brake_torque_N_m": 0.0,
                             "dynamics.release_angle_deg": 0.0})
    total = len(es) * len(SLOTS) * 2 * len(INERTIAS) + len(PLAY_GAPS) * len(PLAY_STEPS) \
        * len(INERTIAS)
    done = 0

    def tick() -> None:
        nonlocal done
        done += 1
        if progress is not None:
            progress(done / total)

    rows: list[dict[str, Any]] = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # plausibility notes are in each result
        for e in es:
            ge = base.replace(clearance_mm=e)
            for slot, (kind, frac) in SLOTS.items():
                g = ge.replace(entry_gap_mm=frac * 0.5 * e)
                for which in INERTIAS:
                    inertia = _inertia(g, kind, which)
                    for brake in (False, True):
                        torque = _brake(g, kind, inertia, margin) if brake else 0.0
                        res = g.simulate(kind, brake_torque_N_m=torque, **inertia)
                        rows.append(_record(res, inertia=which, slot=slot, brake=brake,
                                            clearance_mm=e, brake_torque_N_m=torque))
                        tick()
        # the play sweep at the design's clearance
        e = base.design.clearance_mm
        play = base.locking_play("combined")
        rho_e = base.design.entry_radius_mm
        half = 0.5 * e / rho_e  # the release angle that moves the pin by e/2 at the mouth
        reach = {-1.0: max(play.behind.entry_rad, half), 1.0: max(play.ahead.entry_rad, half)}
        for name, value in zip(("behind", "ahead"), reach.values(), strict=True):
            if not math.isfinite(value):
                raise ParameterError(f"locking play {name} at entry [deg]", math.inf,
                                     "a play the locking disc bounds (Geneva.locking_play(): "
                                     "the relief leaves the wheel free that way)")
        prow: list[dict[str, Any]] = []
        for frac in PLAY_GAPS:
            g = base.replace(entry_gap_mm=frac * 0.5 * e)
            for which in INERTIAS:
                inertia = _inertia(g, "combined", which)
                for step in PLAY_STEPS:
                    theta = step * reach[-1.0 if step < 0.0 else 1.0]
                    res = g.simulate("combined", release_angle_deg=math.degrees(theta),
                                     **inertia)
                    prow.append(_record(res, inertia=which, entry_gap_mm=frac * 0.5 * e,
                                        release_angle_deg=math.degrees(theta),
                                        pin_offset_at_mouth_mm=rho_e * theta))
                    tick()
    return EngagementStudy(pd.DataFrame(rows), pd.DataFrame(prow),
                           math.degrees(play.behind.entry_rad),
                           math.degrees(play.ahead.entry_rad), e)


def plot_study(study: EngagementStudy, *, name: str | None = None,
               law: str | None = None) -> Any:
    """eps_a and eps_c vs clearance (per slot, brake dashed), and eps_a vs release angle.

    In the style of :mod:`genevakit.plot_style`: one hue per slot (classic, combined,
    compensated), the run with the anti-backlash brake dashed with squares; the entry gaps of
    the locking-play panel in greys with their own markers; one legend below.

    Parameters
    ----------
    study : EngagementStudy
        The study to plot (:func:`engagement_study`).
    name : str or None, optional
        The design's name for the title (e.g. its file's stem). Default None.
    law : str or None, optional
        The combined slot's law, for the title. Default None.

    Returns
    -------
    matplotlib.figure.Figure
        Two rows (J = 1 kg m², the drawn J) of three axes: |eps_a| and |eps_c| [deg/s²] vs
        clearance [mm], and |eps_a| vs the pin offset at the mouth [mm] (the release angle
        times rho_e).
    """
    from . import plot_style as ps

    fig = ps.new_figure(13.0, 9.0)
    axes = fig.subplots(2, 3)
    df = study.clearance
    slots = ("classic", "combined", "compensated")
    for row, j in enumerate(INERTIAS):
        sel = df[df.inertia == j]
        j_text = ps.unit_text(j)
        panels = (("eps_a_deg_s2", "eps_a_deg_s2", "entry spike |eps_a|", "|eps_a|"),
                  ("eps_c_deg_s2", "decel_peak_deg_s2",
                   "reversal |eps_c| (brake: peak decel.)", "|eps_c|"))
        for col, (metric, braked_metric, what, symbol) in enumerate(panels):
            ax = axes[row, col]
            for slot in slots:
                colour = ps.law_colour(slot)
                for brake, style, marker in ((False, "-", "o"), (True, "--", "s")):
                    s = sel[(sel.slot == slot) & (sel.brake == brake)].sort_values(
                        "clearance_mm")
                    ax.plot(s.clearance_mm, np.abs(s[braked_metric if brake else metric]),
                            style, color=colour, marker=marker, ms=3.5, lw=1.2,
                            label=f"{slot}{' + brake' if brake else ''}")
            ax.set_xscale("log")
            ax.set_xlabel(ps.axis_label("clearance e", "mm"))
            ax.set_ylabel(ps.axis_label(symbol, "deg/s^2"))
            ax.set_title(f"{what}, J = {j_text}")
            ps.style_axes(ax)
        ax = axes[row, 2]
        pl = study.play[study.play.inertia == j]
        for k, g0 in enumerate(sorted(pl.entry_gap_mm.unique())):
            s = pl[pl.entry_gap_mm == g0].sort_values("release_angle_deg")
            ax.plot(s.pin_offset_at_mouth_mm, np.abs(s.eps_a_deg_s2), lw=1.2,
                    color=("0.1", "0.4", "0.65", "0.8")[k % 4],
                    marker=("o", "^", "D", "v")[k % 4], ms=3.5,
                    label=f"locking play, entry gap {g0:g} mm")
        mm_per_rad = (float(pl.pin_offset_at_mouth_mm.abs().max())
                      / max(math.radians(float(pl.release_angle_deg.abs().max())), 1e-300))
        for x in (-math.radians(study.play_behind_deg) * mm_per_rad,
                  math.radians(study.play_ahead_deg) * mm_per_rad):
            ax.axvline(x, color=ps.REFERENCE_COLOUR, lw=0.8, ls=":")
        ax.set_xlabel(ps.axis_label("pin offset at the mouth, rho_e x release angle", "mm"))
        ax.set_ylabel(ps.axis_label("|eps_a|", "deg/s^2"))
        ax.set_yscale("log")
        ax.set_title(f"entry spike vs locking play (e = {study.design_clearance_mm:g} mm), "
                     f"J = {j_text}")
        ps.style_axes(ax)
    ps.legend(fig, where="below", ncols=5)
    ps.suptitle(fig, ps.title("impact-free engagement: spikes vs clearance, brake and "
                              "locking play", name, law))
    return fig

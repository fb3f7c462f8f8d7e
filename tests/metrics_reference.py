"""The Table 2 metrics computed in Python, step by step: the reference of the compiled pass.

:func:`compute_metrics_reference` is the window logic of :mod:`genevakit.dynamics.metrics`
written as plain Python over NumPy arrays, calling the dense output's kernels one question at
a time (the extreme in a window, a crossing in a step, the contact events). The library runs
the same definitions in one compiled pass (:func:`genevakit.dynamics.metrics_pass.
motion_metrics`); tests/test_dynamics_metrics_compiled.py checks that the two agree. Kept here,
in the tests, as the readable statement of the algorithm; no library code imports it.
"""

from __future__ import annotations

import math

import numpy as np

from genevakit.dynamics import model as m
from genevakit.dynamics.dense import screen_grid
from genevakit.dynamics.metrics import (
    DEFAULT_SETTLE_FRACTION,
    DEFAULT_WINDOW_DEG,
    DynamicsMetrics,
    Impact,
    IndexMotion,
)
from genevakit.dynamics.series import contact_runs, last_exceedance, sign_change
from genevakit.errors import ParameterError
from genevakit.units import MM_PER_M

REBOUND_SCREEN = 0.5


def _refine(t: np.ndarray, v: np.ndarray, i: int) -> float:
    """Value at the vertex of the parabola through samples i-1, i, i+1 (if it lies between
    them): the extreme of a smooth signal between solver steps, not just the best sample."""
    if i <= 0 or i >= len(v) - 1:
        return float(v[i])
    t0, t1, t2 = t[i - 1] - t[i], 0.0, t[i + 1] - t[i]
    v0, v1, v2 = v[i - 1], v[i], v[i + 1]
    den = (t0 - t1) * (t0 - t2) * (t1 - t2)
    if den == 0.0:
        return float(v1)
    ca = (t2 * (v1 - v0) + t1 * (v0 - v2) + t0 * (v2 - v1)) / den
    cb = (t2 * t2 * (v0 - v1) + t1 * t1 * (v2 - v0) + t0 * t0 * (v1 - v2)) / den
    if ca == 0.0:
        return float(v1)
    tv = -cb / (2.0 * ca)
    if not t0 <= tv <= t2:
        return float(v1)
    vv = v1 + cb * tv + ca * tv * tv
    # keep only a genuine refinement of the sampled extreme (same side, not an overshoot of
    # more than the neighbouring step's change)
    if abs(vv) < abs(v1) or abs(vv - v1) > max(abs(v1 - v0), abs(v1 - v2)):
        return float(v1)
    return float(vv)


def _signed_extreme(t: np.ndarray, values: np.ndarray, mask: np.ndarray,
                    mode: str = "abs") -> float:
    """Signed value of largest magnitude ("abs") or the maximum ("max") under ``mask``,
    refined between samples by a parabola (results without dense output)."""
    if not mask.any():
        return math.nan
    idx = np.flatnonzero(mask)
    v = values[idx]
    j = int(np.argmax(np.abs(v))) if mode == "abs" else int(np.argmax(v))
    return _refine(t, values, int(idx[j]))


class _Extremes:
    """Extremes and level crossings of derived quantities between solver steps (:mod:`.dense`).

    With dense output, the extreme of a channel over a time window is searched on the equation
    of motion along the solver's continuous extension (:func:`.dense.window_extreme`): in the
    step next to the largest sample and in every step whose acceleration screen comes near it
    (an impact pulse the samples straddle), up to the window's exact edges (an extreme at an
    edge, e.g. of a decaying acceleration, then does not depend on where the steps fall).
    Window edges found from the vibration (its nodes, its settling) and contact onsets and ends
    are located between the samples the same way. Without dense output (the solve_ivp
    reference) the parabola through the samples is used, edges are samples and the values at
    the window's edges are interpolated linearly.
    """

    def __init__(self, res: IndexMotion) -> None:
        self.res = res
        self.t = res.t
        self.dense = res.dense
        self.screen = None if self.dense is None else self.dense.accel_screen()
        self._grid: tuple[np.ndarray, np.ndarray, int] | None = None

    def extreme(self, values: np.ndarray, t0: float, t1: float, channel: int,
                mode: str = "abs", closed: bool = True) -> float:
        """Signed extreme ("abs") or maximum ("max") over t0 <= t <= t1 (t0 < t < t1 if not
        ``closed``) of ``values``, the diagnostic ``channel`` (model.D_*) at the samples, in
        its model units."""
        t = self.t
        if not (math.isfinite(t0) and math.isfinite(t1)) or t1 < t0:
            return math.nan
        if self.dense is None or self.screen is None:
            mask = ((t >= t0) & (t <= t1)) if closed else ((t > t0) & (t < t1))
            if not mask.any():
                return math.nan
            # samples (parabola-refined) and the values at the edges, linear between samples
            v = _signed_extreme(t, values, mask, mode)
            edges = [float(x) for x in np.interp((t0, t1), t, values)] if closed else []
            cands = [x for x in [v, *edges] if not math.isnan(x)]
            if not cands:
                return math.nan
            return max(cands) if mode == "max" else max(cands, key=abs)
        return self.dense.window_extreme(self.screen, values, self.res.eps2, t0, t1, channel,
                                         mode == "abs", closed)

    def grid(self) -> tuple[np.ndarray, np.ndarray]:
        """(times, vibration dev = eps2 - eps2_nominal) on which window edges are sought: the
        samples, or with dense output SCREEN_POINTS per step of the acceleration screen (a
        vibration peak or node between two samples is not missed)."""
        res = self.res
        if self.screen is None:
            return self.t, res.eps2 - res.eps2_nominal
        if self._grid is None:
            # the screen's points (ends of a step once) and dev there, the nominal
            # acceleration linear between the samples
            tg, dev = screen_grid(self.t, self.screen, np.ascontiguousarray(res.eps2_nominal))
            self._grid = (tg, dev, self.screen.shape[1] - 1)
        tg, dev, _ = self._grid
        return tg, dev

    def refine(self, j: int, level: float, absolute: bool, default: float) -> float:
        """Time between grid points j and j + 1 at which dev (|dev| if ``absolute``) crosses
        ``level``, on the equation of motion; ``default`` without dense output."""
        if self.dense is None or self.screen is None or self._grid is None:
            return default
        tg, dev, q = self._grid
        k, i = divmod(j, q)
        k = min(k + 1, len(self.t) - 1)
        # the nominal at both grid points, linear in step k (as :func:`.dense.screen_grid`)
        nom = self.res.eps2_nominal
        n0, n1 = float(nom[k - 1]), float(nom[k])
        ref = (n0 + (i / q) * (n1 - n0), n0 + ((i + 1) / q) * (n1 - n0) if i + 1 < q else n1)
        return self.dense.crossing(k, m.D_EPS, i / q, (i + 1) / q, level, ref, absolute)

    def events(self, segs: list[tuple[int, int]]) -> tuple[list[tuple[float, float]],
                                                           list[float]]:
        """The onset (time, penetration rate) and the end time of every contact (first,
        last sample) of ``segs``: where the penetration into its flank rises through zero in
        the step that ends at its first sample, and falls to zero in the step after its last
        (:func:`.dense.contact_events`; the samples themselves without dense output). A
        contact until the motion's end ends there."""
        res, t = self.res, self.t
        n = len(t)
        if self.dense is None or not segs:
            return ([(float(t[i]), float(res.penetration_rate[i])) for i, _ in segs],
                    [float(t[min(j + 1, n - 1)]) for _, j in segs])
        first, last = np.array(segs, dtype=float).T
        ev = self.dense.contact_events(res.flank, res.penetration_rate, first, last)
        return list(zip(ev[0].tolist(), ev[1].tolist(), strict=True)), ev[2].tolist()

    def rebounds(self, segs: list[tuple[int, int]], starts: list[tuple[float, float]],
                 ends: list[float]) -> tuple[list[tuple[int, int]], list[tuple[float, float]],
                                             list[float]]:
        """The contacts with every rebound inside a solver step split off: where the pin
        leaves its flank and strikes it again between two steps that are both in contact
        (a short bounce at a coarse tolerance), the contact ends at the penetration's
        downward zero and a new one starts at its upward zero, with its impact speed there.

        Screened by the penetration's cubic through both ends and their rates (a step whose
        penetration turns from falling to rising and dips below REBOUND_SCREEN of its ends
        there), then decided on the equation of motion (:meth:`.dense.DenseOutput.
        step_extreme`, :meth:`~.dense.DenseOutput.crossing`). Without dense output, as
        given."""
        res, t, dense = self.res, self.t, self.dense
        if dense is None or not segs:
            return segs, starts, ends
        # the screen, over every step at once: step k runs from sample k-1 to k
        d, r = res.penetration, res.penetration_rate
        h = np.diff(t)
        turning = (r[:-1] < 0.0) & (r[1:] > 0.0) & (h > 0.0)
        low = _hermite_minima(d[:-1], d[1:], r[:-1] * h, r[1:] * h)
        suspect = set((np.flatnonzero(turning & (low <= REBOUND_SCREEN
                                                 * np.minimum(d[:-1], d[1:]))) + 1).tolist())
        out_segs: list[tuple[int, int]] = []
        out_starts: list[tuple[float, float]] = []
        out_ends: list[float] = []
        for (i, j), start, end in zip(segs, starts, ends, strict=True):
            pos = res.flank[i] > 0
            depth, rate = m.D_DPOS if pos else m.D_DNEG, m.D_RPOS if pos else m.D_RNEG
            first, onset = i, start
            for k in sorted(x for x in suspect if i < x <= j):
                t_min, low_k = dense.step_extreme(k, depth, -1.0)  # the least penetration
                if low_k >= 0.0:  # in contact throughout
                    continue
                th = (t_min - t[k - 1]) / h[k - 1]
                t_off = dense.crossing(k, depth, 0.0, th)
                t_on = dense.crossing(k, depth, th, 1.0)
                out_segs.append((first, k - 1))
                out_starts.append(onset)
                out_ends.append(t_off)
                first, onset = k, (t_on, dense.channel_at(t_on, rate))
            out_segs.append((first, j))
            out_starts.append(onset)
            out_ends.append(end)
        return out_segs, out_starts, out_ends


def _hermite_minima(d0: np.ndarray, d1: np.ndarray, s0: np.ndarray,
                    s1: np.ndarray) -> np.ndarray:
    """Smallest value over [0, 1] of each cubic with values d0, d1 and slopes s0, s1 at the
    ends: p(x) = d0 + s0 x + c2 x^2 + c3 x^3, its extremes at the roots of
    p'(x) = s0 + 2 c2 x + 3 c3 x^2 inside (0, 1)."""
    c2 = 3.0 * (d1 - d0) - 2.0 * s0 - s1
    c3 = 2.0 * (d0 - d1) + s0 + s1
    best = np.minimum(d0, d1)
    disc = c2 * c2 - 3.0 * c3 * s0
    root = np.sqrt(np.maximum(disc, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        quadratic = np.abs(c3) > 1e-12 * (np.abs(c2) + np.abs(s0) + 1e-300)
        candidates = (np.where(quadratic, (-c2 + root) / (3.0 * c3), -s0 / (2.0 * c2)),
                      np.where(quadratic, (-c2 - root) / (3.0 * c3), np.nan))
    for x in candidates:
        ok = (disc >= 0.0) & (x > 0.0) & (x < 1.0)
        px = d0 + x * (s0 + x * (c2 + x * c3))
        best = np.where(ok, np.minimum(best, px), best)
    return best


def _settled(t: np.ndarray, dev: np.ndarray, thr: float, start: float, stop: float,
             ext: _Extremes | None = None) -> float:
    """First time after ``start`` from which |dev| stays below ``thr`` until ``stop``."""
    if not (math.isfinite(start) and math.isfinite(stop)):
        return start
    k = last_exceedance(t, dev, thr, start, stop)  # among the points start <= t < stop
    if k < 0:
        return start
    end = float(t[min(k + 1, len(t) - 1)])
    if ext is None or k + 1 >= len(t):
        return end
    return ext.refine(k, thr, True, end)


def _cluster_end(onsets: list[float], start: float, w: float) -> float:
    """End of an impact window opened at ``start``: w later, extended by w past every contact
    onset inside it (a pin that rebounds and strikes again belongs to the same impact)."""
    if not math.isfinite(start):
        return start
    end = start + w
    for t0 in onsets:
        if start < t0 <= end:
            end = t0 + w
    return end


def _node_after(t: np.ndarray, dev: np.ndarray, edge: float, reach: float,
                ext: _Extremes | None = None) -> float:
    """First time in [edge, edge + reach] at which the vibration dev = eps2 - eps2_nominal
    changes sign (edge + reach if none: the signal is smooth there)."""
    if not math.isfinite(edge):
        return edge
    # the first j >= max(k, 1) with t[j - 1] <= edge + reach at which the sign changes
    j = sign_change(t, dev, edge, edge + reach, False)
    if j == 0:
        return edge + reach
    if ext is None:
        return float(t[j - 1])
    return min(max(ext.refine(j - 1, 0.0, False, float(t[j - 1])), edge), edge + reach)


def _node_before(t: np.ndarray, dev: np.ndarray, edge: float, reach: float,
                 ext: _Extremes | None = None, thr: float = 0.0) -> float:
    """Last time in [edge - reach, edge] at which dev changes sign (edge - reach if none, or
    if the vibration at the edge is below ``thr``: settled, no half-wave to cut)."""
    if not math.isfinite(edge):
        return edge
    if abs(float(np.interp(edge, t, dev))) < thr:
        return edge - reach
    # the last j <= min(k, n - 1), j >= 1 with t[j] >= edge - reach at which the sign changes
    j = sign_change(t, dev, edge - reach, edge, True)
    if j == 0:
        return edge - reach
    if ext is None:
        return float(t[j])
    return max(min(ext.refine(j - 1, 0.0, False, float(t[j])), edge), edge - reach)


def contact_segments(flank: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) indices of every run of consecutive samples in contact with one flank.

    Parameters
    ----------
    flank : numpy.ndarray
        The flank in contact at each sample: +1, -1 or 0 (none).

    Returns
    -------
    list of tuple of (int, int)
        The first and last sample index of each run, ascending.
    """
    runs = contact_runs(np.asarray(flank, dtype=float))
    return list(zip(runs[0].tolist(), runs[1].tolist(), strict=True))


def compute_metrics_reference(res: IndexMotion, window_deg: float = DEFAULT_WINDOW_DEG,
                    settle_fraction: float = DEFAULT_SETTLE_FRACTION) -> DynamicsMetrics:
    """Metrics of one result with event-anchored windows (see the module docstring).

    Parameters
    ----------
    res : IndexMotion
        A simulated index motion (:class:`~genevakit.dynamics.result.DynamicsResult` or
        the reference model's result).
    window_deg : float, optional
        The impact window's least length, in (0, 45] [deg of crank] (default 5).
    settle_fraction : float, optional
        The settling threshold, in (0, 1), as a fraction of the program's peak abs(eps2)
        (default 0.1).

    Returns
    -------
    DynamicsMetrics
        The Table 2 metrics and the other figures.

    Raises
    ------
    ~genevakit.errors.ParameterError
        If ``window_deg`` or ``settle_fraction`` is out of range.
    """
    if isinstance(window_deg, bool) or not isinstance(window_deg, int | float) or not (
            0.0 < window_deg <= 45.0):
        raise ParameterError("window_deg", window_deg, "a crank angle in (0, 45] deg")
    if isinstance(settle_fraction, bool) or not isinstance(settle_fraction, int | float) or not (
            0.0 < settle_fraction < 1.0):
        raise ParameterError("settle_fraction", settle_fraction, "a number in (0, 1)")
    t, alpha = res.t, res.alpha
    eps = np.degrees(res.eps2)
    w = math.radians(window_deg) / res.design.omega1  # window in time
    segs = contact_segments(res.flank)
    ext = _Extremes(res)
    n = len(t)
    nan = math.nan
    # each contact's onset (where the penetration rises through zero, with the rate there)
    # and end (where it falls to zero in the step after its last sample; the motion's end
    # when the contact lasts until the pin leaves)
    starts, ends = ext.events(segs)
    segs, starts, ends = ext.rebounds(segs, starts, ends)
    w1, a0 = res.design.omega1, res.design.alpha0
    impacts = tuple(
        Impact(t0, math.degrees(-a0 + w1 * t0), int(res.flank[i]), v0, end - t0,
               ext.extreme(res.normal_force, t0, end, m.D_FN, "max"))
        for (i, _), (t0, v0), end in zip(segs, starts, ends, strict=True))
    t_first = starts[0][0] if segs else nan
    switch = next(((i, j) for i, j in segs if res.flank[i] < 0 and alpha[i] >= 0.0), None)
    t_switch = starts[segs.index(switch)][0] if switch else nan
    t_last = ends[-1] if segs else nan
    tg, dev = ext.grid()  # the samples, or a finer grid of the dense output
    onsets = [t0 for t0, _ in starts]
    # an impact window lasts until its vibration has settled
    thr = settle_fraction * float(np.abs(res.eps2_nominal).max())
    # the exit window ends where the pin passes the mouth (or lets go before): the corner
    # roll-off past the mouth does not move it
    t_mouth = res.design.engagement_time_s
    start_b = _node_before(tg, dev, min(t_last, t_mouth) - w, w, ext, thr)
    # the entry phase ends where the driving contact lets go before the reversal (the gap
    # crossing that follows belongs to the reversal)
    stop_a = start_b
    if switch is not None:
        before = [end for (i, _), end in zip(segs, ends, strict=True) if i < switch[0]]
        stop_a = before[-1] if before else t_switch
    settle_a = _settled(tg, dev, thr, t_first, stop_a, ext)
    settle_c = _settled(tg, dev, thr, t_switch, start_b, ext)
    end_a = _node_after(tg, dev, max(_cluster_end(onsets, t_first, w), settle_a), w, ext)
    end_c = _node_after(tg, dev, max(_cluster_end(onsets, t_switch, w), settle_c), w, ext)
    # the smooth part: between the entry and the exit window, outside the reversal window;
    # a phase whose vibration lasts until it ends (never below the threshold) has none
    calm_a, calm_c = settle_a < stop_a, settle_c < start_b
    if not segs:
        smooth = [(nan, nan)]
    elif switch is None:
        smooth = [(end_a, start_b) if calm_a else (nan, nan)]
    else:
        smooth = [(end_a, min(t_switch, start_b)) if calm_a else (nan, nan),
                  (max(end_a, end_c), start_b) if calm_c else (nan, nan)]
    eps_d = max((ext.extreme(res.eps2, lo, hi, m.D_EPS, "max", closed=False)
                 for lo, hi in smooth), key=lambda v: -math.inf if math.isnan(v) else v)
    jerk = np.abs(np.degrees(res.jerk))

    def deg(x: float) -> float:
        return math.degrees(-res.design.alpha0 + res.design.omega1 * x) if math.isfinite(x) \
            else nan

    speeds = [imp.impact_speed_m_s for imp in impacts]
    # the pin passes the mouth at a step (the solver ends a chunk there); it lets go at the
    # end of the last contact
    k_mouth = min(int(np.searchsorted(t, res.design.engagement_time_s * (1.0 - 1e-12))), n - 1)
    k_exit = segs[-1][1] if segs else n - 1
    if segs and k_mouth <= k_exit and res.flank[k_mouth] != 0:
        k_exit = k_mouth
    k_free = min(int(np.searchsorted(t, t_last)), n - 1) if segs else n - 1
    return DynamicsMetrics(
        window_deg=float(window_deg),
        settle_fraction=float(settle_fraction),
        first_contact_deg=deg(t_first),
        flank_switch_deg=deg(t_switch),
        last_contact_deg=deg(t_last),
        entry_settled_deg=deg(end_a),
        reversal_settled_deg=deg(end_c),
        eps_a_deg_s2=math.degrees(ext.extreme(res.eps2, t_first, end_a, m.D_EPS)),
        eps_b_deg_s2=math.degrees(ext.extreme(res.eps2, start_b, t_last, m.D_EPS)),
        eps_c_deg_s2=math.degrees(ext.extreme(res.eps2, t_switch, end_c, m.D_EPS)),
        eps_d_deg_s2=math.degrees(eps_d),
        exit_jump_deg_s2=float(eps[k_exit]) if segs else nan,
        nominal_peak_accel_deg_s2=float(np.degrees(np.abs(res.eps2_nominal).max())),
        peak_jerk_deg_s3=_refine(t, jerk, int(np.argmax(jerk))),
        peak_contact_force_N=max((imp.peak_force_N for imp in impacts), default=0.0),
        max_penetration_mm=max(ext.extreme(res.penetration, t[0], t[-1], m.D_DELTA,
                                           "max"), 0.0) * MM_PER_M,
        entry_impact_speed_m_s=impacts[0].impact_speed_m_s if impacts else nan,
        reversal_impact_speed_m_s=impacts[segs.index(switch)].impact_speed_m_s if switch
        else nan,
        max_impact_speed_m_s=max(speeds) if speeds else nan,
        impact_count=len(impacts),
        energy_dissipated_J=float(res.dissipated_energy[-1]),
        energy_residual_J=float(res.energy_residual[-1]),
        residual_speed_rad_s=float(res.omega2[k_free]),
        max_tracking_error_deg=float(np.degrees(np.abs(
            res.tracking_error[t <= t_mouth * (1.0 + 1e-12)]).max())),
        exit_rolloff_deg=max(deg(t_last) - math.degrees(a0), 0.0) if segs else 0.0,
        impacts=impacts,
    )

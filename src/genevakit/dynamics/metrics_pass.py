"""The Table 2 metrics of one index motion in one compiled pass (numba).

:func:`motion_metrics` runs the whole window logic of :mod:`.metrics` -- the contacts and
their onsets and ends between the steps, the rebounds inside a step, the event-anchored
windows (their settling, their nodes), the extremes in them on the equation of motion along
the dense output, the jerk's peak, the exit values -- over the series of one result, and
returns its numbers in one array; :func:`.metrics.compute_metrics` checks the options and
names them (:class:`~.metrics.DynamicsMetrics`). The definitions (what each window is and
why) are in :mod:`.metrics`' docstring; this module only computes them.

Results without dense output (``dense`` False: the solve_ivp reference, a peer model's
steps) take the samples: the parabola through the extreme sample and its neighbours, window
edges at samples, the values at a window's edges interpolated linearly.

Comparisons follow Python's ``min`` / ``max`` (the first argument unless the second is
strictly smaller / larger, so a NaN first stays) and NumPy's reductions (a NaN wins), so
that a missing event (NaN) propagates as the metrics define it.
"""

from __future__ import annotations

import math

import numpy as np

from .._kernels import A1, A2, A3, S1, B, F, I, njit  # the AOT module or numba's JIT: see _kernels
from . import model as m
from .dense import (
    SCREEN_POINTS,
    accel_screen,
    channel_at,
    channel_crossing,
    contact_events,
    screen_grid,
    step_extreme,
    window_extreme,
)
from .series import contact_runs, last_exceedance, search_sorted, sign_change

#: A solver step in contact at both ends is searched for a rebound inside it when the cubic
#: of its penetration (ends and rates) dips below this fraction of the smaller end. [-]
REBOUND_SCREEN = 0.5
#: Millimetres per metre (:data:`genevakit.units.MM_PER_M`; the kernels import no units).
_MM_PER_M = 1e3
#: math.degrees' factor (the same double: 180 / pi).
_DEG = 180.0 / math.pi

# The scalar outputs of :func:`motion_metrics`, in this order (then the impacts, IMPACT_WIDTH
# numbers each): crank angles [deg], accelerations [deg/s^2], jerk [deg/s^3], force [N],
# penetration [mm], speeds [m/s], the impact count, the residual wheel speed [rad/s], the
# tracking error [deg] and the exit roll-off [deg].
(O_FIRST_CONTACT, O_FLANK_SWITCH, O_LAST_CONTACT, O_ENTRY_SETTLED, O_REVERSAL_SETTLED,
 O_EPS_A, O_EPS_B, O_EPS_C, O_EPS_D, O_EXIT_JUMP, O_NOMINAL_PEAK, O_PEAK_JERK, O_PEAK_FORCE,
 O_MAX_PENETRATION, O_ENTRY_SPEED, O_REVERSAL_SPEED, O_MAX_SPEED, O_IMPACT_COUNT,
 O_RESIDUAL_SPEED, O_MAX_TRACKING, O_EXIT_ROLLOFF) = range(21)
#: Number of scalar outputs.
N_OUT = 21
#: Numbers per impact after the scalars: onset time [s], crank angle [deg], flank (+1 / -1),
#: impact speed [m/s], duration [s], peak normal force [N].
IMPACT_WIDTH = 6


@njit(cache=True)
def _pmin(a: float, b: float) -> float:
    """Python's min(a, b): a unless b < a."""
    return b if b < a else a


@njit(cache=True)
def _pmax(a: float, b: float) -> float:
    """Python's max(a, b): a unless b > a."""
    return b if b > a else a


@njit(cache=True)
def _npmin(a: float, b: float) -> float:
    """np.minimum(a, b): NaN if either is."""
    if math.isnan(a) or math.isnan(b):
        return math.nan
    return b if b < a else a


@njit(cache=True, export=(F, F, F, F))
def hermite_minimum(d0: float, d1: float, s0: float, s1: float) -> float:
    """Smallest value over [0, 1] of the cubic with values d0, d1 and slopes s0, s1 at the
    ends: p(x) = d0 + s0 x + c2 x^2 + c3 x^3, its extremes at the roots of
    p'(x) = s0 + 2 c2 x + 3 c3 x^2 inside (0, 1) (NaN if an end is NaN)."""
    c2 = 3.0 * (d1 - d0) - 2.0 * s0 - s1
    c3 = 2.0 * (d0 - d1) + s0 + s1
    best = _npmin(d0, d1)
    disc = c2 * c2 - 3.0 * c3 * s0
    if not disc >= 0.0:
        return best
    root = math.sqrt(disc)
    quadratic = abs(c3) > 1e-12 * (abs(c2) + abs(s0) + 1e-300)
    for which in range(2):
        if quadratic:
            x = ((-c2 + root) if which == 0 else (-c2 - root)) / (3.0 * c3)
        elif which == 0 and c2 != 0.0:
            x = -s0 / (2.0 * c2)
        else:
            continue
        if x > 0.0 and x < 1.0:
            best = _npmin(best, d0 + x * (s0 + x * (c2 + x * c3)))
    return best


@njit(cache=True)
def _interp(x: float, t: np.ndarray, v: np.ndarray) -> float:
    """np.interp(x, t, v) for one finite x and ascending t."""
    n = t.shape[0]
    if x > t[n - 1]:
        return v[n - 1]
    if x < t[0]:
        return v[0]
    j = search_sorted(t, x, True) - 1
    if j >= n - 1 or t[j] == x:
        return v[j]
    slope = (v[j + 1] - v[j]) / (t[j + 1] - t[j])
    r = slope * (x - t[j]) + v[j]
    if math.isnan(r):
        r = slope * (x - t[j + 1]) + v[j + 1]
        if math.isnan(r) and v[j] == v[j + 1]:
            r = v[j]
    return r


@njit(cache=True, export=(A1, S1, I))
def parabola_peak(t: np.ndarray, v: np.ndarray, i: int) -> float:
    """Value at the vertex of the parabola through samples i-1, i, i+1 (if it lies between
    them, on the side of v[i] and within the neighbouring steps' change of it): the extreme
    of a smooth signal between samples, not just the best sample; v[i] otherwise."""
    if i <= 0 or i >= v.shape[0] - 1:
        return v[i]
    t0, t1, t2 = t[i - 1] - t[i], 0.0, t[i + 1] - t[i]
    v0, v1, v2 = v[i - 1], v[i], v[i + 1]
    den = (t0 - t1) * (t0 - t2) * (t1 - t2)
    if den == 0.0:
        return v1
    ca = (t2 * (v1 - v0) + t1 * (v0 - v2) + t0 * (v2 - v1)) / den
    cb = (t2 * t2 * (v0 - v1) + t1 * t1 * (v2 - v0) + t0 * t0 * (v1 - v2)) / den
    if ca == 0.0:
        return v1
    tv = -cb / (2.0 * ca)
    if not t0 <= tv <= t2:
        return v1
    vv = v1 + cb * tv + ca * tv * tv
    # keep only a genuine refinement of the sampled extreme (same side, not an overshoot of
    # more than the neighbouring step's change)
    if abs(vv) < abs(v1) or abs(vv - v1) > _pmax(abs(v1 - v0), abs(v1 - v2)):
        return v1
    return vv


@njit(cache=True)
def _argmax(v: np.ndarray, lo: int, hi: int, absolute: bool) -> int:
    """np.argmax of v[lo:hi] (|v| if ``absolute``), as an index of v: the first largest,
    the first NaN if any; -1 for an empty span."""
    best = -1
    bx = 0.0
    for i in range(lo, hi):
        x = abs(v[i]) if absolute else v[i]
        if best < 0 or (not math.isnan(bx) and (math.isnan(x) or x > bx)):
            best = i
            bx = x
    return best


@njit(cache=True)
def _extreme(t: np.ndarray, y: np.ndarray, c: np.ndarray, v0: np.ndarray, p: np.ndarray,
             table: np.ndarray, dense: bool, screen: np.ndarray, values: np.ndarray,
             eps: np.ndarray, t0: float, t1: float, channel: int, signed: bool,
             closed: bool) -> float:
    """Signed extreme (``signed``) or maximum over t0 <= t <= t1 (t0 < t < t1 if not
    ``closed``) of ``values``, the diagnostic ``channel`` at the samples: on the dense output
    (:func:`.dense.window_extreme`), or without it the parabola-refined extreme sample and
    the values at the window's edges (linear between samples). NaN for an empty window."""
    if not (math.isfinite(t0) and math.isfinite(t1)) or t1 < t0:
        return math.nan
    if dense:
        return window_extreme(t, y, c, v0, p, table, screen, values, eps, t0, t1, channel,
                              signed, closed)
    n = t.shape[0]
    best = -1
    bx = 0.0
    for i in range(n):
        inside = (t0 <= t[i] <= t1) if closed else (t0 < t[i] < t1)
        if inside:
            x = abs(values[i]) if signed else values[i]
            if best < 0 or (not math.isnan(bx) and (math.isnan(x) or x > bx)):
                best = i
                bx = x
    if best < 0:
        return math.nan
    value = parabola_peak(t, values, best)
    out = math.nan
    for which in range(3 if closed else 1):
        x = value if which == 0 else _interp(t0 if which == 1 else t1, t, values)
        if math.isnan(x):
            continue
        if math.isnan(out) or ((abs(x) > abs(out)) if signed else (x > out)):
            out = x
    return out


@njit(cache=True)
def _channel_at_time(t: np.ndarray, y: np.ndarray, c: np.ndarray, v0: np.ndarray,
                     p: np.ndarray, table: np.ndarray, time: float, channel: int) -> float:
    """Diagnostic ``channel`` at one time within the motion (DenseOutput.channel_at)."""
    n = t.shape[0]
    k = min(max(search_sorted(t, time, True), 1), n - 1)
    h = t[k] - t[k - 1]
    theta = min(1.0, max(0.0, (time - t[k - 1]) / h)) if h > 0.0 else 0.0
    return channel_at(t, y, c, v0, p, table, k, theta, channel)


@njit(cache=True)
def _refine(t: np.ndarray, y: np.ndarray, c: np.ndarray, v0: np.ndarray, p: np.ndarray,
            table: np.ndarray, dense: bool, nominal: np.ndarray, q: int, j: int,
            level: float, absolute: bool, default: float) -> float:
    """Time between points j and j + 1 of the screen's grid (q intervals per step) at which
    dev = eps2 - nominal (|dev| if ``absolute``) crosses ``level``, on the equation of
    motion (the nominal linear in the step, as :func:`.dense.screen_grid`); ``default``
    without dense output."""
    if not dense:
        return default
    n = t.shape[0]
    k = j // q
    i = j - k * q
    k = min(k + 1, n - 1)
    n0 = nominal[k - 1]
    n1 = nominal[k]
    ref_lo = n0 + (i / q) * (n1 - n0)
    ref_hi = n0 + ((i + 1) / q) * (n1 - n0) if i + 1 < q else n1
    return channel_crossing(t, y, c, v0, p, table, k, m.D_EPS, i / q, (i + 1) / q, ref_lo,
                            ref_hi, level, absolute)


@njit(cache=True, export=(A1, S1, S1, S1, S1, S1, S1, S1, S1, S1, S1, A2, A3, A1, A1, A2, B,
                          F, F, F, F, F))
def motion_metrics(t: np.ndarray, alpha: np.ndarray, omega2: np.ndarray, eps2: np.ndarray,
                   nominal: np.ndarray, jerk: np.ndarray, flank: np.ndarray,
                   depth: np.ndarray, rate: np.ndarray, force: np.ndarray,
                   tracking: np.ndarray, y: np.ndarray, c: np.ndarray, v0: np.ndarray,
                   p: np.ndarray, table: np.ndarray, dense: bool, w: float,
                   settle_fraction: float, t_mouth: float, omega1: float,
                   alpha0: float) -> np.ndarray:
    """The metrics of one index motion (:mod:`.metrics`), in one pass.

    The series at the solver's steps: times t [s], crank angle alpha [rad], wheel speed
    omega2 [rad/s], acceleration eps2 and the program's [rad/s^2], jerk [rad/s^3], flank
    (+1 / -1 / 0), penetration [m] and its rate [m/s], normal force [N], tracking error
    [rad]; the dense output (states y, coefficients c, impact speeds v0, parameters p, law
    table; used if ``dense``); the impact window w [s], the settling fraction [-], the time
    the pin passes the mouth [s], the crank speed [rad/s] and alpha0 [rad].

    Returns the :data:`N_OUT` scalars (the ``O_*`` indices) followed by IMPACT_WIDTH numbers
    per contact onset.
    """
    n = t.shape[0]
    nan = math.nan
    # the acceleration screen and its grid, on which window edges are sought
    if dense:
        screen = accel_screen(t, y, c, SCREEN_POINTS)
        grid = screen_grid(t, screen, nominal)
        tg = grid[0]
        dev = grid[1]
    else:
        screen = np.zeros((0, SCREEN_POINTS))
        tg = t.copy()
        dev = np.empty(n)
        for i in range(n):
            dev[i] = eps2[i] - nominal[i]
    q = SCREEN_POINTS - 1

    # the contacts: onsets (time, rate) and ends between the steps
    runs = contact_runs(flank)
    nr = runs.shape[1]
    on_t = np.empty(nr)
    on_v = np.empty(nr)
    off_t = np.empty(nr)
    if dense and nr > 0:
        ev = contact_events(t, y, c, v0, p, table, flank, rate, runs[0].astype(np.float64),
                            runs[1].astype(np.float64))
        for j in range(nr):
            on_t[j] = ev[0, j]
            on_v[j] = ev[1, j]
            off_t[j] = ev[2, j]
    else:
        for j in range(nr):
            on_t[j] = t[runs[0, j]]
            on_v[j] = rate[runs[0, j]]
            off_t[j] = t[min(runs[1, j] + 1, n - 1)]
    # the rebounds inside a step split off: screened by the cubic of the penetration
    suspect = np.zeros(n, dtype=np.bool_)
    nsus = 0
    if dense and nr > 0:
        for k in range(1, n):
            h = t[k] - t[k - 1]
            if rate[k - 1] < 0.0 and rate[k] > 0.0 and h > 0.0:
                low = hermite_minimum(depth[k - 1], depth[k], rate[k - 1] * h, rate[k] * h)
                if low <= REBOUND_SCREEN * _npmin(depth[k - 1], depth[k]):
                    suspect[k] = True
                    nsus += 1
    cap = nr + nsus
    s_first = np.empty(cap, dtype=np.int64)
    s_last = np.empty(cap, dtype=np.int64)
    s_on = np.empty(cap)
    s_rate = np.empty(cap)
    s_off = np.empty(cap)
    ns = 0
    for j in range(nr):
        i0 = runs[0, j]
        pos = flank[i0] > 0
        ch_depth = m.D_DPOS if pos else m.D_DNEG
        ch_rate = m.D_RPOS if pos else m.D_RNEG
        first = i0
        onset = on_t[j]
        onset_rate = on_v[j]
        for k in range(i0 + 1, runs[1, j] + 1):
            if not suspect[k]:
                continue
            t_min, low_k = step_extreme(t, y, c, v0, p, table, k, ch_depth, -1.0, 0.0, 1.0)
            if low_k >= 0.0:  # in contact throughout
                continue
            th = (t_min - t[k - 1]) / (t[k] - t[k - 1])
            s_first[ns] = first
            s_last[ns] = k - 1
            s_on[ns] = onset
            s_rate[ns] = onset_rate
            s_off[ns] = channel_crossing(t, y, c, v0, p, table, k, ch_depth, 0.0, th, 0.0,
                                         0.0, 0.0, False)
            ns += 1
            first = k
            onset = channel_crossing(t, y, c, v0, p, table, k, ch_depth, th, 1.0, 0.0, 0.0,
                                     0.0, False)
            onset_rate = _channel_at_time(t, y, c, v0, p, table, onset, ch_rate)
        s_first[ns] = first
        s_last[ns] = runs[1, j]
        s_on[ns] = onset
        s_rate[ns] = onset_rate
        s_off[ns] = off_t[j]
        ns += 1

    out = np.full(N_OUT + IMPACT_WIDTH * ns, nan)
    peak_force = 0.0
    max_speed = nan
    for s in range(ns):
        row = N_OUT + IMPACT_WIDTH * s
        out[row] = s_on[s]
        out[row + 1] = (-alpha0 + omega1 * s_on[s]) * _DEG
        out[row + 2] = flank[s_first[s]]
        out[row + 3] = s_rate[s]
        out[row + 4] = s_off[s] - s_on[s]
        fk = _extreme(t, y, c, v0, p, table, dense, screen, force, eps2, s_on[s], s_off[s],
                      m.D_FN, False, True)
        out[row + 5] = fk
        peak_force = fk if s == 0 else _pmax(peak_force, fk)
        max_speed = s_rate[s] if s == 0 else _pmax(max_speed, s_rate[s])

    # the events
    t_first = s_on[0] if ns else nan
    sw = -1
    for s in range(ns):
        if flank[s_first[s]] < 0 and alpha[s_first[s]] >= 0.0:
            sw = s
            break
    t_switch = s_on[sw] if sw >= 0 else nan
    t_last = s_off[ns - 1] if ns else nan
    # an impact window lasts until its vibration has settled
    peak_nominal = nan if n == 0 else abs(nominal[_argmax(nominal, 0, n, True)])
    thr = settle_fraction * peak_nominal
    # the exit window ends where the pin passes the mouth (or lets go before), from the node
    # before (or the full window if the vibration has settled there)
    edge = _pmin(t_last, t_mouth) - w
    start_b = edge
    if math.isfinite(edge):
        if abs(_interp(edge, tg, dev)) < thr:
            start_b = edge - w
        else:
            j = sign_change(tg, dev, edge - w, edge, True)
            if j == 0:
                start_b = edge - w
            else:
                r = _refine(t, y, c, v0, p, table, dense, nominal, q, j - 1, 0.0, False,
                            tg[j])
                start_b = _pmax(_pmin(r, edge), edge - w)
    # the entry phase ends where the driving contact lets go before the reversal
    stop_a = start_b
    if sw >= 0:
        stop_a = s_off[sw - 1] if sw > 0 else t_switch
    settle = np.empty(2)
    ends = np.empty(2)
    for which in range(2):
        start = t_first if which == 0 else t_switch
        stop = stop_a if which == 0 else start_b
        # settled: the first time after start from which |dev| stays below thr until stop
        st = start
        if math.isfinite(start) and math.isfinite(stop):
            k = last_exceedance(tg, dev, thr, start, stop)
            if k >= 0:
                st = tg[min(k + 1, tg.shape[0] - 1)]
                if k + 1 < tg.shape[0]:
                    st = _refine(t, y, c, v0, p, table, dense, nominal, q, k, thr, True, st)
        settle[which] = st
        # the window: w past its event and past every further onset inside it ...
        cluster = start
        if math.isfinite(start):
            cluster = start + w
            for s in range(ns):
                if start < s_on[s] <= cluster:
                    cluster = s_on[s] + w
        # ... and its settling, then on to the next node of the vibration
        e = _pmax(cluster, st)
        if math.isfinite(e):
            j = sign_change(tg, dev, e, e + w, False)
            if j == 0:
                e = e + w
            else:
                r = _refine(t, y, c, v0, p, table, dense, nominal, q, j - 1, 0.0, False,
                            tg[j - 1])
                e = _pmin(_pmax(r, e), e + w)
        ends[which] = e
    end_a, end_c = ends[0], ends[1]
    # the smooth part: between the entry and the exit window, outside the reversal window;
    # a phase whose vibration lasts until it ends (never below the threshold) has none
    calm_a = settle[0] < stop_a
    calm_c = settle[1] < start_b
    eps_d = nan
    for part in range(2 if (ns and sw >= 0) else 1):
        lo = hi = nan
        if ns and part == 0 and calm_a:
            lo, hi = end_a, (start_b if sw < 0 else _pmin(t_switch, start_b))
        elif ns and part == 1 and calm_c:
            lo, hi = _pmax(end_a, end_c), start_b
        v = _extreme(t, y, c, v0, p, table, dense, screen, eps2, eps2, lo, hi, m.D_EPS,
                     False, False)
        # the larger, a NaN counting as -inf (the first on a tie)
        if part == 0 or (-math.inf if math.isnan(v) else v) > (
                -math.inf if math.isnan(eps_d) else eps_d):
            eps_d = v

    def deg(x: float) -> float:
        return (-alpha0 + omega1 * x) * _DEG if math.isfinite(x) else nan

    out[O_FIRST_CONTACT] = deg(t_first)
    out[O_FLANK_SWITCH] = deg(t_switch)
    out[O_LAST_CONTACT] = deg(t_last)
    out[O_ENTRY_SETTLED] = deg(end_a)
    out[O_REVERSAL_SETTLED] = deg(end_c)
    for o, lo, hi in ((O_EPS_A, t_first, end_a), (O_EPS_B, start_b, t_last),
                      (O_EPS_C, t_switch, end_c)):
        out[o] = _DEG * _extreme(t, y, c, v0, p, table, dense, screen, eps2, eps2, lo, hi,
                                 m.D_EPS, True, True)
    out[O_EPS_D] = _DEG * eps_d
    # the pin passes the mouth at a step (the solver ends a chunk there); it lets go at the
    # end of the last contact
    k_mouth = min(search_sorted(t, t_mouth * (1.0 - 1e-12), False), n - 1)
    if ns:
        k_exit = s_last[ns - 1]
        if k_mouth <= k_exit and flank[k_mouth] != 0:
            k_exit = k_mouth
        out[O_EXIT_JUMP] = eps2[k_exit] * _DEG
    out[O_NOMINAL_PEAK] = peak_nominal * _DEG
    jd = np.empty(n)
    for i in range(n):
        jd[i] = abs(jerk[i] * _DEG)
    out[O_PEAK_JERK] = parabola_peak(t, jd, _argmax(jd, 0, n, False))
    out[O_PEAK_FORCE] = peak_force
    out[O_MAX_PENETRATION] = _pmax(_extreme(t, y, c, v0, p, table, dense, screen, depth, eps2,
                                            t[0], t[n - 1], m.D_DELTA, False, True),
                                   0.0) * _MM_PER_M
    if ns:
        out[O_ENTRY_SPEED] = s_rate[0]
        out[O_MAX_SPEED] = max_speed
    if sw >= 0:
        out[O_REVERSAL_SPEED] = s_rate[sw]
    out[O_IMPACT_COUNT] = ns
    k_free = min(search_sorted(t, t_last, False), n - 1) if ns else n - 1
    out[O_RESIDUAL_SPEED] = omega2[k_free]
    # the largest lag while the pin is in the slot (up to the mouth), NaN-propagating
    limit = t_mouth * (1.0 + 1e-12)
    track = -math.inf
    for i in range(n):
        if t[i] <= limit:
            x = abs(tracking[i])
            if math.isnan(x):
                track = x
                break
            if x > track:
                track = x
    out[O_MAX_TRACKING] = track * _DEG
    out[O_EXIT_ROLLOFF] = _pmax(deg(t_last) - alpha0 * _DEG, 0.0) if ns else 0.0
    return out

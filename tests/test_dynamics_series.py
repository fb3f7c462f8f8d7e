"""The metrics' series events (dynamics/series.py) against numpy's formulation of each."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from genevakit.dynamics.series import contact_runs, last_exceedance, sign_change

values = st.lists(st.sampled_from([-2.0, -1.0, -0.5, 0.0, 0.0, 0.5, 1.0, 3.0, np.nan]),
                  min_size=1, max_size=40)


def _times(n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.cumsum(rng.uniform(0.0, 1.0, n))  # increasing, with repeats possible near 0


@settings(deadline=None, max_examples=200)
@given(st.lists(st.sampled_from([-1.0, 0.0, 1.0]), max_size=40))
def test_contact_runs_are_numpys_runs(flank):
    f = np.array(flank, dtype=float)
    got = contact_runs(f)
    if f.size == 0:
        assert got.shape == (2, 0)
        return
    first = np.flatnonzero(np.diff(f) != 0) + 1
    starts = np.concatenate(([0], first))
    ends = np.concatenate((first - 1, [f.size - 1]))
    on = f[starts] != 0
    assert got[0].tolist() == starts[on].tolist() and got[1].tolist() == ends[on].tolist()
    # a strided view (the result's diagnostics column) gives the same
    wide = np.zeros((f.size, 3))
    wide[:, 1] = f
    assert np.array_equal(contact_runs(wide[:, 1]), got)


@settings(deadline=None, max_examples=200)
@given(values, st.integers(0, 10**6), st.floats(0.0, 2.5), st.floats(-1.0, 45.0),
       st.floats(0.0, 45.0))
def test_last_exceedance_is_the_last_of_numpys_indices(v, seed, level, start, span):
    v = np.array(v)
    t = _times(v.size, seed)
    stop = start + span
    i0, i1 = int(np.searchsorted(t, start)), int(np.searchsorted(t, stop))
    idx = np.flatnonzero(np.abs(v[i0:i1]) >= level)
    want = i0 + int(idx[-1]) if idx.size else -1
    assert last_exceedance(t, v, level, start, stop) == want


@settings(deadline=None, max_examples=300)
@given(values, st.integers(0, 10**6), st.floats(-1.0, 45.0), st.floats(0.0, 45.0))
def test_sign_changes_are_numpys_first_and_last(v, seed, lo, span):
    v = np.array(v)
    t = _times(v.size, seed)
    n, hi = v.size, lo + span
    # first: samples j0 - 1 .. j1 with j0 = max(searchsorted(lo), 1),
    # j1 = min(searchsorted(hi, right), n - 1)
    j0 = max(int(np.searchsorted(t, lo)), 1)
    j1 = min(int(np.searchsorted(t, hi, side="right")), n - 1)
    sign = np.sign(v[j0 - 1:j1 + 1])
    change = np.flatnonzero(sign[1:] != sign[:-1])
    assert sign_change(t, v, lo, hi, False) == (j0 + int(change[0]) if change.size else 0)
    # last: j1 = min(searchsorted(hi, right) - 1, n - 1)
    j1 = min(int(np.searchsorted(t, hi, side="right")) - 1, n - 1)
    want = 0
    if j1 >= j0:
        sign = np.sign(v[j0 - 1:j1 + 1])
        change = np.flatnonzero(sign[1:] != sign[:-1])
        want = j0 + int(change[-1]) if change.size else 0
    assert sign_change(t, v, lo, hi, True) == want


@settings(deadline=None, max_examples=200)
@given(st.lists(st.floats(-5.0, 5.0), max_size=30), st.floats(-6.0, 6.0), st.booleans())
def test_search_sorted_is_numpys(values, x, right):
    from genevakit.dynamics.series import search_sorted

    t = np.sort(np.array(values, dtype=float))
    side = "right" if right else "left"
    assert search_sorted(t, x, right) == int(np.searchsorted(t, x, side=side))
    if t.size:  # at a sample itself, where the two sides differ
        assert search_sorted(t, float(t[0]), right) == int(np.searchsorted(t, t[0], side=side))

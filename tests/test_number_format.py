"""The report's numbers: units, significant figures, no round-off noise."""

from __future__ import annotations

import math
import re
from html.parser import HTMLParser
from pathlib import Path

import pytest

from genevakit.number_format import (
    MISSING,
    check_limit,
    check_tolerance,
    check_value,
    fmt_number,
    short,
)

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


@pytest.mark.parametrize(("v", "kw", "text"), [
    (-0.0, {}, "0"),
    (0.0, {"unit": "mm"}, "0 mm"),
    (1.96173e-13, {"tol": 1e-9}, "0 (tol 1e-9)"),
    (-8.67362e-14, {}, "0"),                       # below ZERO: round-off
    (-8.67362e-14, {"unit": "rad/s²"}, "0 rad/s²"),
    (3.14159265, {}, "3.142"),
    (-0.314159, {"unit": "rad"}, "-0.3142 rad"),
    (12345.678, {"unit": "N"}, "12346 N"),         # more figures than digits: to the unit
    (1234.5, {}, "1234"),                          # round half to even of .0f
    (2.5e10, {}, "2.5e10"),
    (1.23456e-7, {"unit": "kg m²"}, "1.235e-7 kg m²"),
    (0.00012345, {}, "0.0001234"),
    (5.0e-5, {}, "5e-5"),
    (2e-6, {"tol": 1e-6}, "2e-6"),                 # outside the tolerance: the value
    (100.0, {"unit": "mm"}, "100 mm"),
    (0.1 + 0.2, {}, "0.3"),
    (3.14159265, {"digits": 6}, "3.14159"),
    (7, {"unit": "rpm"}, "7 rpm"),
    (True, {}, "yes"),
    (None, {}, MISSING),
    (math.nan, {"unit": "mm"}, MISSING),
    (math.inf, {}, "∞"),
    (-math.inf, {"unit": "h"}, "−∞ h"),
    ("inf", {}, "∞"),
    ("nan", {}, MISSING),
    ("classic", {}, "classic"),
])
def test_fmt_number(v, kw, text):
    assert fmt_number(v, **kw) == text


def test_short_never_minus_zero():
    for x in (-0.0, -1e-300, -0.4, -4e-5):
        assert short(x) != "-0"
    assert short(-0.4) == "-0.4"


def test_check_value_tolerance_and_round_off():
    closed = {"value": 1.27106e-13, "limit": 1e-6, "unit": "mm", "relation": "<="}
    assert check_tolerance(1e-6) == 1e-6
    assert check_value(closed) == "0 (tol 1e-6)"
    assert check_value(closed, unit=True) == "0 (tol 1e-6) mm"
    side = {"value": -2.77556e-14, "limit": 0.0, "unit": "mm", "relation": ">="}
    assert check_value(side) == "0"                # below 1e-9 of a limit of (at least) 1
    clearance = {"value": 0.0312, "limit": 0.05, "unit": "mm", "relation": ">="}
    assert check_tolerance(0.05) is None           # a real limit, not a tolerance of zero
    assert check_value(clearance) == "0.0312"
    assert check_limit(clearance, unit=True) == ">= 0.05 mm"
    big = {"value": 3e-7, "limit": 1200.0, "unit": "MPa", "relation": "<="}
    assert check_value(big) == "0"                 # 3e-7 < 1e-9 * 1200
    failing = {"value": 3e-6, "limit": 1e-6, "unit": "mm", "relation": "<="}
    assert check_value(failing) == "3e-6"


class _Cells(HTMLParser):
    """The text of every table cell, outside scripts and styles."""

    def __init__(self) -> None:
        super().__init__()
        self.cells: list[str] = []
        self._depth = 0
        self._skip = 0
        self._buf = ""

    def handle_starttag(self, tag, attrs):
        if tag in ("script", "style"):
            self._skip += 1
        elif tag in ("td", "th"):
            self._depth += 1
            self._buf = ""

    def handle_endtag(self, tag):
        if tag in ("script", "style"):
            self._skip -= 1
        elif tag in ("td", "th") and self._depth:
            self._depth -= 1
            self.cells.append(self._buf.strip())

    def handle_data(self, data):
        if self._depth and not self._skip:
            self._buf += data


@pytest.fixture(scope="module")
def paper_cells() -> list[str]:
    from genevakit import Geneva
    from genevakit.report import report_html

    text = report_html(Geneva.from_file(EXAMPLES / "paper_standard.toml"))
    p = _Cells()
    p.feed(text)
    return p.cells


def test_paper_report_has_no_noise(paper_cells):
    assert len(paper_cells) > 100
    joined = "<".join(paper_cells) + "<"
    for noise in ("-0<", "e-13", "e-14"):
        assert noise not in joined, [c for c in paper_cells if noise.rstrip("<") in c][:5]
    assert not [c for c in paper_cells if re.fullmatch(r"-0(\.0*)?( .*)?", c)]

"""The compiled path kernel against independent evaluations.

- the piecewise law against SymPy's derivatives of the same polynomials (exact rationals,
  so the tolerance is round-off: 1e-12 relative);
- the path against eq. (15) written out in NumPy from the raw monomials C_k of eq. (12)
  (the paper's form, not the kernel's scaled one), and its derivatives against central
  differences (step 1e-5 rad: truncation ~1e-10 of the curvature terms, we allow 1e-7
  relative);
- the exit path is the mirror image of the entry path.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from genevakit import classic
from genevakit.design import GenevaDesign
from genevakit.pin_path import law_derivative, law_derivatives, law_table, path_points
from genevakit.program import make_program

STANDARD = GenevaDesign(10, 300.0, 12.0, 0.1, 12.0, 30.0)
PAPER = GenevaDesign(10, 300.0, 12.0, 0.1, 12.0, 30.0, crank_radius_mm=92.0,
                     alpha0_deg=72.0, beta0_deg=18.0)


def test_piecewise_law_matches_sympy():
    breaks = [-1.3, -0.9, -0.4, -0.25]
    coeffs = [[0.1, -0.3, 0.25, 0.0, 1.5, -0.7], [0.2, 0.1, -2.0, 0.5, 0.0, 0.0],
              [-0.5, 3.0, 0.0, 0.0, -1.0, 0.25]]
    table = law_table(np.array(breaks), np.array(coeffs))
    x = sp.Symbol("x")
    for i, row in enumerate(coeffs):
        lo, hi = sp.Rational(str(breaks[i])), sp.Rational(str(breaks[i + 1]))
        t = (x - lo) / (hi - lo)
        poly = sum(sp.Rational(str(c)) * t**k for k, c in enumerate(row))
        # interior points, and the outer ends; at an inner break the right-hand piece holds
        ends = ((0.0,) if i == 0 else ()) + ((1.0,) if i == len(coeffs) - 1 else ())
        for frac in (0.01, 0.37, 0.99, *ends):
            xv = lo + sp.Rational(str(frac)) * (hi - lo)
            got = law_derivative(table, float(xv))
            want = [float(sp.diff(poly, x, k).subs(x, xv)) for k in range(5)]
            assert got == pytest.approx(want, rel=1e-12, abs=1e-12)
    assert law_derivative(table, -0.9)[0] == pytest.approx(0.2)  # piece 1 at t = 0
    grid = np.linspace(-1.3, -0.25, 17)
    many = law_derivatives(table, grid)
    assert many.shape == (5, 17)
    assert many[:, 5] == pytest.approx(law_derivative(table, grid[5]), rel=1e-15)


def _reference_path(design, program, alpha):
    """eq. (15) from the raw monomials (psi = phi - beta), entry side and classic middle."""
    rho = classic.pin_radius_derivatives(alpha, design.a, design.b, 0)[0]
    phi = classic.beta_derivatives(alpha, design.lam, 0)[0]
    beta = program.derivatives(alpha)[0]
    if program.kind == "combined":
        curved = alpha < -design.alpha_p
        c = np.asarray(program.law.coefficients)
        beta = np.where(curved, np.polyval(c[::-1], alpha + design.alpha0), beta)
    psi = phi - beta
    return np.array([rho * np.cos(psi), rho * np.sin(psi)])


@pytest.mark.parametrize("design", [STANDARD, PAPER], ids=["standard", "paper_b92"])
@pytest.mark.parametrize("kind", ["classic", "combined"])
def test_path_matches_eq15_and_its_derivatives(design, kind):
    program = make_program(design, kind)
    alpha = np.linspace(-design.alpha0, -1e-3, 97)
    xy = path_points(alpha, design.a, design.b, design.alpha_p, program.curved,
                     program.path_table)
    assert xy[0] == pytest.approx(_reference_path(design, program, alpha), abs=1e-12)
    h = 1e-5
    inner = alpha[1:-1]
    plus = path_points(inner + h, design.a, design.b, design.alpha_p, program.curved,
                       program.path_table)[0]
    minus = path_points(inner - h, design.a, design.b, design.alpha_p, program.curved,
                        program.path_table)[0]
    mid = xy[:, :, 1:-1]
    away = np.abs(np.abs(inner) - design.alpha_p) > 2 * h  # not across the junction
    d1 = (plus - minus) / (2 * h)
    d2 = (plus - 2 * mid[0] + minus) / h**2
    scale = design.a
    assert np.abs(d1 - mid[1])[:, away].max() < 1e-7 * scale
    assert np.abs(d2 - mid[2])[:, away].max() < 1e-4 * scale


def test_exit_path_is_the_mirror_of_the_entry_path():
    program = make_program(STANDARD, "combined")
    d = STANDARD
    alpha = np.linspace(0.01, d.alpha0, 50)
    ent = path_points(-alpha, d.a, d.b, d.alpha_p, True, program.path_table)
    ext = path_points(alpha, d.a, d.b, d.alpha_p, True, program.path_table)
    mirror = np.array([1.0, -1.0])[:, None]
    assert ext[0] == pytest.approx(ent[0] * mirror, abs=1e-15)
    assert ext[1] == pytest.approx(-ent[1] * mirror, abs=1e-15)  # d/d alpha flips
    assert ext[2] == pytest.approx(ent[2] * mirror, abs=1e-15)


def test_table_validation():
    with pytest.raises(ValueError, match="ascending"):
        law_table(np.array([0.0, -1.0]), np.array([[1.0, 2.0]]))
    with pytest.raises(ValueError, match="expected 3"):
        law_table(np.array([0.0, 1.0]), np.array([[1.0], [2.0]]))


@pytest.mark.parametrize("design", [STANDARD, PAPER], ids=["standard", "paper_b92"])
@pytest.mark.parametrize("kind", ["classic", "combined"])
def test_third_derivative_is_the_derivative_of_the_second(design, kind):
    # path_point3's C''' (the foot-point solve's Taylor finish) against central differences
    # of its own C'' (step 1e-5 rad: truncation ~1e-10 C'''''), entry and exit, curved and
    # straight sections
    from genevakit.pin_path import path_point, path_point3

    program = make_program(design, kind)
    h = 1e-5
    args = (design.a, design.b, design.alpha_p, program.curved, program.path_table)
    alphas = [x for x in np.linspace(-design.alpha0 + 2 * h, design.alpha0 - 2 * h, 61)
              if abs(abs(x) - design.alpha_p) > 2 * h and abs(x) > 2 * h]
    for al in alphas:
        got = path_point3(al, *args)
        assert got[:6] == path_point(al, *args)
        plus, minus = path_point3(al + h, *args), path_point3(al - h, *args)
        for k in (0, 1):
            d3 = (plus[4 + k] - minus[4 + k]) / (2 * h)
            assert abs(got[6 + k] - d3) < 1e-8 * design.a, (al, k)


@pytest.mark.parametrize("h_scale", [0.0, 1.0])
def test_shifted_point_derivatives(h_scale):
    # the shifted path C + h n against central differences of itself: its C' and C'' exact,
    # its C''' exactly that minus the term it omits, h n''' (n''' of the unit normal by a
    # difference here); with h = 0 the path itself, to the bit
    from genevakit.pin_path import path_point3, shifted_point

    d = STANDARD
    program = make_program(d, "combined")
    args = (d.a, d.b, d.alpha_p, True, program.path_table)

    def shifted(al: float):
        u = al + d.alpha0
        hh = h_scale * 5e-5 * np.array([np.sin(3 * u), 3 * np.cos(3 * u), -9 * np.sin(3 * u),
                                        -27 * np.cos(3 * u)])
        return shifted_point(*path_point3(al, *args), *hh)

    def hh0(al: float) -> float:
        return h_scale * 5e-5 * np.sin(3 * (al + d.alpha0))

    def normal(al: float) -> np.ndarray:
        x1, y1 = path_point3(al, *args)[2:4]
        return np.array([y1, -x1]) / np.hypot(x1, y1)

    def normal3(al: float, s: float = 1e-3) -> np.ndarray:
        return (normal(al + 2 * s) - 2 * normal(al + s) + 2 * normal(al - s)
                - normal(al - 2 * s)) / (2 * s**3)

    step = 1e-5
    shift_part: list[float] = []
    for al in np.linspace(-d.alpha0 + 0.01, -d.alpha_p - 0.01, 25):
        got = shifted(al)
        if h_scale == 0.0:
            assert got == path_point3(al, *args)
            continue
        plus, minus = shifted(al + step), shifted(al - step)
        plain = path_point3(al, *args)
        for k in range(3):  # C', C'', C''' from the differences of C, C', C''
            for xy in (0, 1):
                diff = (plus[2 * k + xy] - minus[2 * k + xy]) / (2 * step)
                err = abs(got[2 * k + 2 + xy] - diff)
                if k < 2:
                    assert err < 1e-9 * d.a, (al, k, xy)
                else:
                    omitted = hh0(al) * normal3(al)[xy]
                    assert abs(got[6 + xy] + omitted - diff) < 1e-7 * d.a, (al, xy)
                    shift_part.append(abs(got[6 + xy] - plain[6 + xy]))
    assert h_scale == 0.0 or max(shift_part) > 1e-3  # not vacuous: the shift's terms count

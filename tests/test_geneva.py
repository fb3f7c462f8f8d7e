"""The Geneva pipeline object: construction, round trips, lazy-once computation, J resolved
once for the whole run."""

from __future__ import annotations

import inspect
import tomllib
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from genevakit import Geneva
from genevakit.cli import main
from genevakit.design_file import load_design_file
from genevakit.dynamics.parameters import DynamicsParameters, nominal_contact_force
from genevakit.errors import DesignError, ParameterError
from genevakit.synthesis import synthesize

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "examples" / "paper_packinghouse.toml"
BASE = dict(slots=10, center_distance_mm=300.0, pin_radius_mm=12.0, clearance_mm=0.1,
            junction_angle_deg=12.0, crank_speed_rpm=30.0)


def test_keys_and_file_give_the_same_mechanism():
    data = tomllib.loads(PAPER.read_text())
    g_file = Geneva.from_file(PAPER)
    g_keys = Geneva(**data)
    assert g_file == g_keys
    assert g_file.design == load_design_file(PAPER).design
    assert g_file.path == PAPER and g_keys.path is None


def test_toml_round_trip(tmp_path):
    g = Geneva(**BASE, synthesis={"entry_order": 3, "coefficients": {"C4": 0.5}},
               dynamics={"wheel_inertia_kg_m2": 1.25, "contact_model": "flores"},
               cad={"thickness_mm": 30.0})
    text = g.to_toml()
    assert Geneva(**tomllib.loads(text)) == g
    path = g.write_toml(tmp_path / "d.toml")
    back = Geneva.from_file(path)
    assert back == g
    assert back.dynamics_parameters.wheel_inertia_kg_m2 == 1.25
    assert back.synthesis_options.coefficients == {4: 0.5}
    assert back.cad_parameters.thickness_mm == 30.0


def test_replace_with_dotted_and_nested_keys():
    g = Geneva(**BASE, dynamics={"tolerance": 1e-5})
    h = g.replace(clearance_mm=0.05, **{"dynamics.wheel_inertia_kg_m2": 2.0},
                  cad={"thickness_mm": 25.0})
    assert h.design.clearance_mm == 0.05 and g.design.clearance_mm == 0.1
    assert h.dynamics_parameters.wheel_inertia_kg_m2 == 2.0
    assert h.dynamics_parameters.tolerance == 1e-5  # nested tables merge
    assert h.cad_parameters.thickness_mm == 25.0
    # a default follows the change (b = a sin(pi/z) for the new a), None restores one
    assert h.replace(center_distance_mm=200.0).design.crank_radius_mm == pytest.approx(
        200.0 * np.sin(np.pi / 10))
    assert h.replace(**{"dynamics.wheel_inertia_kg_m2": None}).dynamics_parameters \
        .wheel_inertia_kg_m2 is None
    with pytest.raises(DesignError, match="dotted key"):
        g.replace(**{"nosuch.key": 1})
    with pytest.raises(ParameterError, match="dynamics.wheel_inertia_kg"):
        g.replace(**{"dynamics.wheel_inertia_kg": 1.0})
    with pytest.raises(DesignError, match="clearance_mm"):
        g.replace(clearance_mm=-1.0)


def test_computes_lazily_and_once(monkeypatch):
    import genevakit.geneva as gmod

    calls = {"synthesize": 0, "slot_contours": 0}

    def counting(name, fn):
        def wrapper(*args, **kwargs):
            calls[name] += 1
            return fn(*args, **kwargs)
        return wrapper

    monkeypatch.setattr(gmod, "synthesize", counting("synthesize", gmod.synthesize))
    monkeypatch.setattr(gmod, "slot_contours", counting("slot_contours", gmod.slot_contours))
    g = Geneva(**BASE)
    assert calls == {"synthesize": 0, "slot_contours": 0}  # nothing until asked
    for _ in range(2):
        g.summary()
        g.checks("combined")
        g.contours("combined", 1441)
        g.program("combined").derivatives([0.0])
    assert calls == {"synthesize": 1, "slot_contours": 2}  # one per slot kind


def test_the_design_command_computes_each_thing_once(monkeypatch, tmp_path, capsys):
    import genevakit.geneva as gmod

    seen: list[tuple[str, int]] = []
    original = gmod.slot_contours

    def spy(program, n):
        seen.append((program.kind, n))
        return original(program, n)

    monkeypatch.setattr(gmod, "slot_contours", spy)
    assert main(["design", str(PAPER), "--out", str(tmp_path)]) == 0
    # one resolution: the files are the checks' contours, each slot's computed once
    assert sorted(seen) == [("classic", gmod.CONTOUR_SAMPLES), ("combined", gmod.CONTOUR_SAMPLES)]


def test_user_synthesis_reaches_every_consumer():
    g = Geneva(**BASE, synthesis={"entry_order": 3})
    law = g.law
    assert law.entry_order == 3 and law.degree == 8
    assert g.program("combined").law is law
    assert g.cad("combined").program is g.program("combined")
    res = g.simulate("combined")
    assert res.metrics.nominal_peak_accel_deg_s2 == pytest.approx(
        np.degrees(g.peaks("combined").eps2_max_rad_s2), rel=1e-3)


def test_one_inertia_for_the_whole_run():
    # with [cad] thickness_mm = 40, the run's J, onset tolerance, static depth and
    # stiffness warning all come from the 40 mm wheel (none from the default 20 mm one)
    g = Geneva(**BASE, cad={"thickness_mm": 40.0})
    thin = Geneva(**BASE)
    j = g.wheel_inertia("combined").value_kg_m2
    assert j == pytest.approx(2.0 * thin.wheel_inertia("combined").value_kg_m2, rel=1e-12)
    assert j == g.mass_properties("combined").polar_moment_kg_m2
    res = g.simulate("combined")
    assert res.setup["wheel_inertia_kg_m2"] == j
    force, _ = nominal_contact_force(g.design, g.program("combined"), g.dynamics_parameters, j)
    assert res.setup["nominal_contact_force_N"] == pytest.approx(force, rel=1e-12)
    depth = g.dynamics_parameters.static_penetration_m(force)
    assert res.setup["static_penetration_mm"] == pytest.approx(depth * 1e3, rel=1e-12)
    # and the disc model takes the drawing's thickness too
    disc = g.replace(**{"dynamics.wheel_inertia_model": "disc"}).wheel_inertia()
    assert "40 mm thick" in disc.origin


def test_disc_fallback_for_any_failure_of_the_outline(monkeypatch):
    import genevakit.cad.massprops as mp

    def broken(*args, **kwargs):
        raise ZeroDivisionError("a bug in the drawing")

    monkeypatch.setattr(mp, "wheel_mass_properties", broken)
    g = Geneva(**BASE)
    inertia = g.wheel_inertia("combined")
    disc = DynamicsParameters(wheel_inertia_model="disc").resolve_inertia(g.design)
    assert inertia.value_kg_m2 == disc.value_kg_m2
    assert "could not be built" in inertia.origin and "a bug in the drawing" in inertia.origin
    assert g.simulate("classic").setup["wheel_inertia_origin"].startswith("solid disc")


def test_simulate_overrides_and_law_choice():
    g = Geneva.from_file(PAPER)
    base = g.simulate("classic")
    assert g.simulate("classic") is base  # cached
    loose = g.simulate("classic", tolerance=1e-4)
    assert loose is not base and loose.params.tolerance == 1e-4
    with pytest.raises(ParameterError, match="kind"):
        g.simulate("straight")
    with pytest.raises(ParameterError, match="coefficients"):
        Geneva(**BASE).program("combined", "given")
    assert g.program("combined", "given").law.source == "given"


def test_metrics_are_one_flat_record():
    rec = Geneva(**BASE).metrics("combined")
    assert isinstance(rec, pd.Series) and rec.name == "combined" and rec.index[0] == "kind"
    assert all(isinstance(v, int | float | bool | str) for v in rec.to_dict().values())
    assert rec["pressure_angle_deg"] == pytest.approx(rec["pressure_angle_margin_deg"] * -1
                                                      + 30.0)
    for key in ("eps_a_deg_s2", "eps_c_deg_s2", "wheel_inertia_kg_m2", "eps2_max_rad_s2",
                "checks_passed", "passed"):
        assert key in rec


def test_short_reprs():
    g = Geneva(**BASE)
    assert len(repr(g)) < 200 and "z = 10" in repr(g)
    g.checks("combined")
    html = g._repr_html_()
    assert "<table" in html and "combined checks" in html
    assert synthesize(g.design).degree == 7


def test_results_as_frames_and_short_reprs():
    g = Geneva(**BASE)
    st = g.program().sample(11)
    frame = st.to_frame()
    assert list(frame.columns) == list(st.to_dict()) and len(frame) == 11
    assert np.allclose(frame["wheel_accel_rad_s2"], st.eps2)
    assert frame.index.name == "alpha_deg" and np.allclose(frame.index, np.degrees(st.alpha))
    sc = g.contours("combined", 101)
    assert np.allclose(sc.to_frame()["flank_pos_y_mm"], sc.flank_pos[1] * 1e3)
    rep = g.checks("combined").to_frame()
    decided = {"mouth_flare", "boundary_residuals"}  # the pass is not the value's
    for _, row in rep.iterrows():
        assert (row["margin"] >= 0) == row["passed"]
        if row["name"] not in decided:
            expected = row["value"] - row["limit"] if row["relation"] == ">=" \
                else row["limit"] - row["value"]
            assert row["margin"] == pytest.approx(expected)
    res = g.simulate("classic")
    df = res.to_frame()
    assert len(df) == res.t.size and np.allclose(df["normal_force_N"], res.normal_force)
    assert df.index.name == "t_s" and np.array_equal(df.index, res.t)
    for obj in (res, res.metrics, st, sc, g.law, g.checks("combined"), g.cad("classic")):
        assert len(repr(obj)) < 300, type(obj).__name__


def test_signature_lists_every_design_key():
    """Completion: every top-level key and table is a keyword-only parameter; an unknown key
    and a missing required key still raise the design file's errors."""
    from genevakit.design_file import DESIGN_KEYS, SECTIONS
    params = inspect.signature(Geneva).parameters
    for name in DESIGN_KEYS + SECTIONS:
        assert params[name].kind is inspect.Parameter.KEYWORD_ONLY, name
        assert params[name].default is None, name
    with pytest.raises(DesignError, match="a known key"):
        Geneva(**BASE, dynamcs={"tolerance": 1e-5})
    with pytest.raises(DesignError, match="required key is missing"):
        Geneva(**{k: v for k, v in BASE.items() if k != "slots"})
    assert Geneva(**BASE, crank_radius_mm=None) == Geneva(**BASE)


#: Geneva methods that return plain data or take required arguments, not a result object
_NOT_RESULTS = {"from_file", "from_design", "replace", "to_dict", "to_toml", "write_toml",
                "section", "clear_cache", "check_simulatable", "drawing_sheet", "metrics"}
_RESULT_METHODS = sorted(n for n, m in vars(Geneva).items()
                         if not n.startswith("_") and n not in _NOT_RESULTS
                         and inspect.isfunction(m))


@pytest.fixture(scope="module")
def paper() -> Geneva:
    return Geneva.from_file(Path(__file__).parents[1] / "examples" / "paper_standard.toml")


@pytest.mark.parametrize("method", _RESULT_METHODS)
def test_every_result_renders_in_a_notebook(paper, method):
    """Each public method's result: a one-line repr of at most 300 characters and a small
    HTML table (found by introspection, so a new method is covered)."""
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        x = getattr(paper, method)()
    r = repr(x)
    assert len(r) <= 300 and "\n" not in r, (method, len(r))
    html = x._repr_html_()
    assert isinstance(html, str) and "<table" in html, method


def test_series_results_plot_against_the_crank_angle():
    from matplotlib.figure import Figure

    g = Geneva(**BASE)
    for fig in (g.simulate("classic").plot(), g.program("combined").plot(),
                g.program("classic").plot(n=101)):
        assert isinstance(fig, Figure)
        ax = fig.axes[0]
        assert "crank angle" in ax.get_xlabel() and "[deg/s²]" in ax.get_ylabel()


_PROPERTIES = sorted(n for n, m in vars(Geneva).items() if isinstance(m, property))


@pytest.mark.parametrize("name", _PROPERTIES)
def test_every_property_has_a_one_line_repr(paper, name):
    """The parameter objects a notebook user inspects (``g.dynamics_parameters``, ...) read as
    one line of at most 300 characters (found by introspection)."""
    r = repr(getattr(paper, name))
    assert len(r) <= 300 and "\n" not in r, (name, len(r))


def test_parameter_reprs_show_what_was_set_and_round_trip():
    """The short repr names only the fields that differ from the defaults, and evaluates back
    to an equal object (so nothing set is hidden)."""
    from genevakit.cad.parameters import CadParameters
    from genevakit.design_file import SynthesisOptions
    from genevakit.dynamics.parameters import DynamicsParameters
    from genevakit.sizing.parameters import MaterialParameters, SizingOptions

    cases = [CadParameters(), CadParameters(thickness_mm=12.5, outer_radius_mm=250.0),
             DynamicsParameters(wheel_inertia_kg_m2=2.0, contact_model="flores"),
             SynthesisOptions(junction_order=3), MaterialParameters(), SizingOptions()]
    names = {"CadParameters": CadParameters, "SynthesisOptions": SynthesisOptions,
             "DynamicsParameters": DynamicsParameters, "MaterialParameters": MaterialParameters,
             "SizingOptions": SizingOptions}
    for obj in cases:
        r = repr(obj)
        assert eval(r, {}, names) == obj, r
    assert repr(CadParameters()) == "CadParameters()"
    assert repr(DynamicsParameters(wheel_inertia_kg_m2=2.0)) \
        == "DynamicsParameters(wheel_inertia_kg_m2=2)"

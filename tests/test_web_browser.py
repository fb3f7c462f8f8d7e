"""The live designer and the report in a real browser (headless Chromium via Playwright).

Expected values are closed forms of the design, not the app's own numbers: the flank of the
straight slot lies at r + e/2 from the axis, the far-flank gap there is e/2, the wheel ends an
index at beta0 = 180/z, and the wheel's rim in the DXF has the outer radius
sqrt(rho_e^2 + (r + e/2)^2). The bad-value message must be the CLI's, read from the CLI.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from genevakit import Geneva
from genevakit.cli import main
from webtools import browser_context, running_server, screenshot

EXAMPLE = Path(__file__).resolve().parent.parent / "examples" / "paper_packinghouse.toml"


#: The app behind the ``server`` fixture (its worker pool's counts).
APPS: list[Any] = []


@pytest.fixture(scope="module")
def server() -> Iterator[str]:
    from genevakit.web.app import create_app

    app = create_app(str(EXAMPLE))
    APPS.append(app)
    with running_server(app) as url:
        yield url


@pytest.fixture(scope="module")
def browser(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Any]:
    with browser_context(tmp_path_factory.mktemp("chromium-profile")) as ctx:
        yield ctx


@pytest.fixture
def page(browser: Any, server: str) -> Iterator[Any]:
    pg = browser.new_page()
    errors: list[str] = []
    foreign: list[str] = []
    pg.on("pageerror", lambda e: errors.append(str(e)))
    pg.on("request", lambda r: None if r.url.startswith((server, "data:", "blob:"))
          else foreign.append(r.url))
    yield pg
    pg.close()
    assert not errors, f"JavaScript errors in the page: {errors}"
    assert not foreign, f"the page asked the network for {foreign}"  # works offline


def _open(page: Any, url: str) -> None:
    page.goto(url)
    page.wait_for_function("Number(document.body.dataset.updates || 0) >= 1", timeout=30000)


def _set(page: Any, key: str, value: str) -> int:
    """Type a value into a control's number box; returns the update count before."""
    n = int(page.evaluate("Number(document.body.dataset.updates || 0)"))
    box = page.locator(f"#in-{key.replace('.', '-')}")
    box.fill(value)
    box.press("Enter")
    return n


def _wait_update(page: Any, before: int) -> None:
    page.wait_for_function(f"Number(document.body.dataset.updates || 0) > {before}",
                           timeout=30000)


def _check_value(page: Any, name: str, kind: str = "combined") -> float:
    col = 5 if kind == "combined" else 3  # check, unit, limit, classic, res, combined, res
    text = page.locator(f'#checks-table tr[data-check="{name}"] td').nth(col).inner_text()
    return float(text)


def test_change_updates_plots_checks_and_url(page: Any, server: str) -> None:
    _open(page, server + "/")
    flank_y = "document.getElementById('fig-slot').data[0].y"
    y0 = page.evaluate(flank_y + ".slice(-1)[0]")
    assert y0 == pytest.approx(12.0 + 0.05, abs=1e-6)  # r + e/2 at the slot bottom
    assert _check_value(page, "far_flank_clearance") == pytest.approx(0.05, rel=1e-4)
    # the animation runs: the crank angle in the readout moves
    readout = page.locator(".gk-mech-readout")
    first = readout.inner_text()
    page.wait_for_timeout(400)
    assert readout.inner_text() != first
    assert page.locator("#anim svg path").count() >= 2

    before = _set(page, "clearance_mm", "0.3")
    _wait_update(page, before)
    assert page.evaluate(flank_y + ".slice(-1)[0]") == pytest.approx(12.15, abs=1e-6)
    assert _check_value(page, "far_flank_clearance") == pytest.approx(0.15, rel=1e-4)
    assert "clearance_mm=0.3" in page.url

    # the example file gives alpha0 and beta0 (as the paper prints them): cleared, they
    # follow z; then the slider: 12 slots, and the combined wheel ends its index at
    # beta0 = 180/z = 15 deg
    for key in ("alpha0_deg", "beta0_deg"):
        before = _set(page, key, "")
        _wait_update(page, before)
    before = int(page.evaluate("Number(document.body.dataset.updates)"))
    page.locator("#ctl-slots input[type=range]").fill("12")
    _wait_update(page, before)
    assert "slots=12" in page.url
    beta_end = page.evaluate("document.getElementById('fig-motion').data"
                             ".filter(t => t.name == 'combined' && t.yaxis == 'y')[0].y"
                             ".slice(-1)[0]")
    assert beta_end == pytest.approx(15.0, abs=1e-6)
    # (b = 92 mm stays from the file: far above a sin(pi/12), the pin now cuts the far flank)
    far = _check_value(page, "far_flank_clearance")
    assert far < 0.0

    # the link reproduces the design
    url = page.url
    other = page.context.new_page()
    try:
        _open(other, url)
        assert other.locator("#in-clearance_mm").input_value() == "0.3"
        assert other.locator("#in-slots").input_value() == "12"
        assert _check_value(other, "far_flank_clearance") == far
        # the drawn wheel of this design cannot be built: the page says why
        assert "flanks cross" in other.locator("#anim-error").inner_text()
    finally:
        other.close()


def test_section_keys_survive_in_the_url(page: Any, server: str) -> None:
    """A [dynamics] key in the link stays in the URL and reaches the server."""
    _open(page, server + "/?dynamics.contact_model=hunt_crossley&clearance_mm=0.2")
    assert "dynamics.contact_model=hunt_crossley" in page.url
    assert page.locator("#in-clearance_mm").input_value() == "0.2"
    # every table of the design is validated at once (as `genevakit design` does): the
    # message shows as soon as the page evaluates the link
    page.goto(server + "/?dynamics.contact_model=nonsense")
    page.wait_for_function("document.getElementById('error').innerText.includes('nonsense')",
                           timeout=60000)
    assert "contact_model: got 'nonsense'" in page.locator("#error").inner_text()


def test_parts_kept_by_the_page_are_never_stale(page: Any, server: str) -> None:
    """The server leaves out what the page has (the wheel drawing of the same geometry, an
    unchanged figure); what changes is redrawn: omega2 scales with the crank speed, the flank
    lies at r + e/2."""
    _open(page, server + "/")
    wheel_d = "document.querySelector('#anim svg path:nth-of-type(1)').getAttribute('d')"
    omega_max = ("Math.max(...document.getElementById('fig-motion').data"
                 ".filter(t => t.name == 'combined' && t.yaxis == 'y2')[0].y)")
    flank_end = "document.getElementById('fig-slot').data[0].y.slice(-1)[0]"
    path0, w0 = page.evaluate(wheel_d), page.evaluate(omega_max)
    assert len(path0) > 1000 and page.evaluate(flank_end) == pytest.approx(12.05, abs=1e-6)
    with page.expect_response(lambda r: "/api/evaluate" in r.url) as resp:
        before = _set(page, "crank_speed_rpm", "60")
    _wait_update(page, before)
    ans = resp.value.json()["kin"]
    assert "wheel_path" not in ans["animation"] and set(ans["figures"]) == {"motion"}
    assert page.evaluate(wheel_d) == path0
    assert page.evaluate(omega_max) == pytest.approx(2.0 * w0, rel=1e-5)
    assert page.evaluate(flank_end) == pytest.approx(12.05, abs=1e-6)
    with page.expect_response(lambda r: "/api/evaluate" in r.url) as resp:
        before = _set(page, "clearance_mm", "0.3")
    _wait_update(page, before)
    ans = resp.value.json()["kin"]
    assert "wheel_path" in ans["animation"] and set(ans["figures"]) == {"slot"}
    assert page.evaluate(wheel_d) != path0
    assert page.evaluate(flank_end) == pytest.approx(12.15, abs=1e-6)
    assert page.evaluate(omega_max) == pytest.approx(2.0 * w0, rel=1e-5)
    # back to the first design (cached on the server): the page shows it again
    for key, value in (("crank_speed_rpm", "30"), ("clearance_mm", "0.1")):
        before = _set(page, key, value)
        _wait_update(page, before)
    assert page.evaluate(wheel_d) == path0
    assert page.evaluate(omega_max) == pytest.approx(w0, rel=1e-9)
    assert page.evaluate(flank_end) == pytest.approx(12.05, abs=1e-6)


def test_bad_value_shows_the_cli_message(page: Any, server: str, tmp_path: Path,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text(EXAMPLE.read_text().replace("pin_radius_mm = 12.0", "pin_radius_mm = 80"))
    assert main(["design", str(bad)]) == 2
    err = capsys.readouterr().err.strip()
    cli_message = err.split(": error: ", 1)[1]

    _open(page, server + "/")
    n_err = int(page.evaluate("Number(document.body.dataset.errors || 0)"))
    _set(page, "pin_radius_mm", "80")
    page.wait_for_function(f"Number(document.body.dataset.errors || 0) > {n_err}")
    box = page.locator("#error")
    assert box.is_visible()
    assert box.inner_text().strip() == cli_message
    assert "Traceback" not in page.content()
    assert "pin_radius_mm=80" in page.url
    screenshot(page, "designer_bad_value.png", tmp_path)

    before = _set(page, "pin_radius_mm", "12")  # back to a valid value: the message goes
    _wait_update(page, before)
    assert not box.is_visible()


def _badge(page: Any) -> tuple[str, str]:
    """(PASS or FAIL, the verdict's headline) of the page's badge."""
    el = page.locator("#verdict")
    return el.inner_text(), str(el.get_attribute("data-headline"))


def test_the_badge_is_the_design_s_verdict(page: Any, server: str) -> None:
    """The file gives alpha0 = 72 and beta0 = 18: on 8 slots they turn the wheel 36 deg on a
    45 deg pitch, and the badge fails with the reason (the defaults would follow z, these do
    not: the file gives them)."""
    _open(page, server + "/")
    assert _badge(page) == ("PASS", "design PASSES (combined slot, solved law; slot checks)")
    before = _set(page, "slots", "8")
    _wait_update(page, before)
    text, headline = _badge(page)
    assert text == "FAIL" and "index_pitch" in headline
    assert "FAIL" in page.locator('#checks-table tr[data-check="index_pitch"]').inner_text()


def test_dynamics_cad_and_report_buttons(page: Any, server: str, tmp_path: Path) -> None:
    _open(page, server + "/")
    page.click("#run-dynamics")
    page.wait_for_function("document.body.dataset.dynamics == '1'", timeout=90000)
    assert page.locator("#table2-table tbody tr").count() == 4
    assert page.locator("#fig-dynamics svg.main-svg").count() >= 1
    assert _badge(page) == ("PASS", "design PASSES (combined slot, solved law; slot checks, "
                                    "dynamics)")
    page.click("#run-cad")
    page.wait_for_function("document.body.dataset.cad == '1'", timeout=90000)
    assert page.locator("#cad figure svg").count() == 3
    assert page.locator("#cad-checks tr.pass").count() >= 5
    # the badge now judges the drawing too
    assert _badge(page) == ("PASS", "design PASSES (combined slot, solved law; slot checks, "
                                    "drawing checks)")
    page.wait_for_timeout(300)
    screenshot(page, "designer.png", tmp_path, full_page=True)
    _audit_dxf_download(page, tmp_path)
    with page.expect_download(timeout=120000) as info:
        page.click("#run-report")
    path = tmp_path / "from_app.html"
    info.value.save_as(str(path))
    text = path.read_text(encoding="utf-8")
    assert text.startswith("<!DOCTYPE html>") and "Table 2" in text


def _audit_dxf_download(page: Any, tmp_path: Path) -> None:
    """Download the wheel's DXF: audit clean, the rim through the mouth corners, and the
    same entities as the drawing the CAD package writes for the design file."""
    import ezdxf
    from ezdxf import bbox

    from genevakit.cad import build_model
    from genevakit.cad.dxf_export import entity_counts, write_wheel_dxf
    from genevakit.design_file import load_design

    with page.expect_download(timeout=60000) as info:
        page.click("#dl-wheel")
    path = tmp_path / "wheel.dxf"
    info.value.save_as(str(path))
    doc = ezdxf.readfile(path)
    auditor = doc.audit()
    assert not auditor.has_errors, [str(e) for e in auditor.errors]
    wheel = [e for e in doc.modelspace() if e.dxf.layer == "WHEEL"]
    assert wheel
    ext = bbox.extents(wheel)
    d = load_design(EXAMPLE)
    a, b = d.center_distance_mm, 92.0
    rho_e = math.sqrt(a * a + b * b - 2 * a * b * math.cos(math.radians(72.0)))  # pin at entry
    w = d.pin_radius_mm + 0.5 * d.clearance_mm
    half = max(abs(ext.extmin.x), abs(ext.extmax.x), abs(ext.extmin.y), abs(ext.extmax.y))
    assert rho_e - w < half < rho_e + w  # the rim runs through the mouth corners
    ref = write_wheel_dxf(build_model(d), tmp_path / "reference_wheel.dxf")
    assert entity_counts(path) == entity_counts(ref)


def test_hints_are_the_validation_s_ends(page: Any, server: str) -> None:
    """The slots' and the clearance's hints as the page shows them: the validation accepts
    each end and refuses one step beyond (the slots merge at 55 on the example, the
    clearance may not pass r/2); an end found by bisection (the centre distance, bound by the
    slots merging) is shown rounded inwards, to a value the validation accepts."""
    from genevakit.errors import DesignError

    _open(page, server + "/")
    centre = page.locator("#ctl-center_distance_mm .hint").inner_text()
    m = re.fullmatch(r"valid: \[([\d.]+), ([\d.]+)\] mm", centre)
    assert m, centre
    Geneva.from_file(EXAMPLE).replace(center_distance_mm=float(m.group(1)))  # accepted
    slots = page.locator("#ctl-slots .hint").inner_text()
    clearance = page.locator("#ctl-clearance_mm .hint").inner_text()
    m = re.fullmatch(r"valid: \[(\d+), (\d+)\]", slots)
    assert m, slots
    assert clearance == "valid: [0, 6] mm"
    base = Geneva.from_file(EXAMPLE)
    lo, hi = int(m.group(1)), int(m.group(2))
    for ok in ({"slots": lo}, {"slots": hi}, {"clearance_mm": 0.0}, {"clearance_mm": 6.0}):
        base.replace(**ok)  # accepted
    for bad in ({"slots": lo - 1}, {"slots": hi + 1}, {"clearance_mm": -1e-9},
                {"clearance_mm": 6.0 + 1e-9}):
        with pytest.raises(DesignError):
            base.replace(**bad)


def test_a_design_seen_before_is_shown_without_asking(page: Any, server: str) -> None:
    """Back to a design the page has shown: no request, and what it shows is that design's
    (the flank at r + e/2, the far-flank gap e/2)."""
    _open(page, server + "/")
    before = _set(page, "clearance_mm", "0.3")
    _wait_update(page, before)
    asked: list[str] = []
    page.on("request", lambda r: asked.append(r.url) if "/api/evaluate" in r.url else None)
    before = _set(page, "clearance_mm", "0.1")
    _wait_update(page, before)
    assert asked == []
    flank_end = "document.getElementById('fig-slot').data[0].y.slice(-1)[0]"
    assert page.evaluate(flank_end) == pytest.approx(12.05, abs=1e-6)
    assert _check_value(page, "far_flank_clearance") == pytest.approx(0.05, rel=1e-4)


def test_build_cad_finds_the_work_done_ahead(page: Any, server: str) -> None:
    """A design shown for a moment has its CAD built in the background; the click then
    shows it without building it again, with its drawing checks and the verdict that
    includes them."""
    _open(page, server + "/?clearance_mm=0.21")
    page.wait_for_function("Object.keys(gk.ahead).length >= 1", timeout=120000)
    stats = APPS[0].state.designer.pool.stats
    built = stats["started:cad"]
    n = int(page.evaluate("Number(document.body.dataset.cad || 0)"))
    page.click("#run-cad")
    page.wait_for_function(f"Number(document.body.dataset.cad || 0) > {n}", timeout=30000)
    assert stats["started:cad"] == built  # nothing built again
    assert page.locator("#cad figure svg").count() == 3
    assert page.locator("#cad-checks tr").count() >= 5
    assert page.locator("#cad-section").get_attribute("data-query") == page.evaluate(
        "location.search.slice(1)")
    assert _badge(page) == ("PASS", "design PASSES (combined slot, solved law; slot checks, "
                                    "drawing checks)")


"""The live designer's JSON API and state handling, in-process (Starlette's test client).

The error messages are checked against the CLI's (a design file with the same value, run
through ``genevakit design``), the valid ranges against the core's validation at their ends,
and the downloaded design file against a design built directly.
"""

from __future__ import annotations

import io
import math
import re
import time
import tomllib
import warnings
import zipfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from hypothesis import given

from genevakit import Geneva
from genevakit.cli import main
from genevakit.design import GenevaDesign
from genevakit.design_file import parse_design
from genevakit.web import state
from genevakit.web.app import create_app
from webtools import local_client

from strategies import designs

with warnings.catch_warnings():  # newer Starlette asks for "httpx2"; httpx works the same
    warnings.filterwarnings("ignore", message=".*httpx2")
    from starlette.testclient import TestClient

EXAMPLE = Path(__file__).resolve().parent.parent / "examples" / "paper_packinghouse.toml"


@pytest.fixture(scope="module")
def client() -> Iterator[TestClient]:
    with local_client(create_app(str(EXAMPLE)), raise_server_exceptions=False) as c:
        yield c


def _cli_message(tmp_path: Path, data: dict[str, Any],
                 capsys: pytest.CaptureFixture[str]) -> str:
    f = tmp_path / "case.toml"
    f.write_text(state.toml_text(data))
    assert main(["design", str(f)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    return err[0].split(": error: ", 1)[1]


@pytest.mark.parametrize("key, value", [
    ("center_distance_mm", "-5"), ("slots", "2.5"), ("slots", "2"), ("clearance_mm", "abc"),
    ("junction_angle_deg", "80"), ("pin_radius_mm", "80"), ("crank_radius_mm", "400"),
    ("synthesis.entry_order", "9"), ("synthesis.junction_order", "x"), ("foo_mm", "1"),
    ("alpha0_deg", "90"),
])
def test_bad_value_same_message_as_cli(client: TestClient, tmp_path: Path,
                                       capsys: pytest.CaptureFixture[str], key: str,
                                       value: str) -> None:
    r = client.get("/api/evaluate", params={key: value})
    assert r.status_code == 400
    base = Geneva.from_file(EXAMPLE).to_dict()
    expected = _cli_message(tmp_path, state.apply_query(base, [(key, value)]), capsys)
    assert r.json() == {"error": expected}


def test_evaluate(client: TestClient) -> None:
    r = client.get("/api/evaluate", params={"clearance_mm": "0.2", "crank_radius_mm": ""})
    assert r.status_code == 200
    j = r.json()
    d = j["kin"]["design"]
    assert d["crank_radius_mm"] == pytest.approx(300 * math.sin(math.pi / 10))  # the default
    assert j["kin"]["passed"] is True
    names = {c["name"] for c in j["kin"]["checks"]["combined"]["checks"]}
    assert {"pressure_angle", "far_flank_clearance", "mouth_flare"} <= names
    assert set(j["kin"]["figures"]) == {"motion", "slot"}
    assert j["kin"]["animation"]["wheel_path"].startswith("M ")


#: Designs (queries on top of the paper's example) whose ranges are probed: the example; the
#: crank radius and the angles following a and z (the centre distance and the slots then bind
#: through another key's limit); few slots with a fast crank (the pin's speed binds); a wide
#: clearance and a large junction angle.
RANGE_DESIGNS = [
    {},
    {"crank_radius_mm": "", "alpha0_deg": "", "beta0_deg": ""},
    {"slots": "4", "crank_radius_mm": "", "alpha0_deg": "", "beta0_deg": "",
     "crank_speed_rpm": "900"},
    {"clearance_mm": "2.5", "junction_angle_deg": "40", "pin_radius_mm": "6"},
]


def _probe_ends(client: TestClient, base: dict[str, str], key: str,
                r: dict[str, Any]) -> None:
    """Just inside each finite end of a reported range the design is accepted (at the end
    itself when it is included), just outside it is refused with a message naming an input."""
    integer = key in ("slots", "synthesis.entry_order", "synthesis.junction_order")
    for end, sign in (("min", -1), ("max", 1)):
        v = r[end]
        if v is None:
            continue
        inc = r[f"{end}_inclusive"]
        if integer:
            inside, outside = (v, v + sign) if inc else (v - sign, v)
        else:
            eps = 1e-7 * max(1.0, abs(v))
            inside = v if inc else v - sign * eps
            outside = v + sign * eps
        ok = client.get("/api/evaluate", params={**base, key: repr(inside)})
        assert ok.status_code == 200, (base, key, end, inside, ok.json())
        bad = client.get("/api/evaluate", params={**base, key: repr(outside)})
        assert bad.status_code == 400, (base, key, end, outside)
        assert ":" in bad.json()["error"]


@pytest.mark.parametrize("base", RANGE_DESIGNS)
def test_valid_ranges_agree_with_the_core(client: TestClient, base: dict[str, str]) -> None:
    """Each hint's ends are what the validation accepts: probed at both ends of every
    control's range, for designs where different limits bind."""
    ranges = client.get("/api/evaluate", params=base).json()["ranges"]
    assert set(ranges) == {c.key for c in state.CONTROLS}
    for key, r in ranges.items():
        _probe_ends(client, base, key, r)


def test_valid_ranges_are_the_described_limits(client: TestClient) -> None:
    """Where a key's own limit binds, its hint is that limit as genevakit.design_keys
    describes it (the validation's named constants), not a second copy: the slots of the
    paper's example end at 3 below and MAX_SLOTS cannot be reached (the slots merge first,
    which the validation says), the clearance at r/2, the orders at their constants."""
    from genevakit.classic import MAX_ORDER
    from genevakit.design import MAX_CLEARANCE_FRACTION, MAX_SLOTS, MIN_CRANK_SPEED_RPM
    from genevakit.synthesis import MAX_ENTRY_ORDER

    r = client.get("/api/evaluate").json()["ranges"]
    assert r["slots"]["min"] == 3 and r["slots"]["max"] < MAX_SLOTS
    assert r["clearance_mm"]["max"] == MAX_CLEARANCE_FRACTION * 12.0
    assert r["crank_speed_rpm"]["min"] == MIN_CRANK_SPEED_RPM
    assert r["junction_angle_deg"] == {"min": 0.0, "max": 72.0, "min_inclusive": True,
                                       "max_inclusive": False}
    assert (r["synthesis.entry_order"]["max"], r["synthesis.junction_order"]["max"]) == (
        MAX_ENTRY_ORDER, MAX_ORDER)
    # the slots' hint ends where the validation starts refusing z + 1: the slots merge
    bad = client.get("/api/evaluate", params={"slots": str(r["slots"]["max"] + 1)})
    assert bad.status_code == 400
    assert "neighbouring slots do not merge" in bad.json()["error"]


#: A bug planted in the worker processes of a server (they run this at their start): the
#: kinematics of a design with a clearance of 0.0999 mm raise with a secret in the message.
PLANTED_BUG = """
import genevakit.report.build as build

_kinematics = build.kinematics


def kinematics(g, *args, **kwargs):
    if g.design.clearance_mm == 0.0999:
        raise RuntimeError("secret detail")
    return _kinematics(g, *args, **kwargs)


build.kinematics = kinematics
"""


def test_internal_error_is_one_line(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                    capfd: pytest.CaptureFixture[str]) -> None:
    """A bug in a task (in its worker process) answers 500 with one line; its traceback,
    with the secret, goes to the server's log (the worker's stderr) only."""
    (tmp_path / "sitecustomize.py").write_text(PLANTED_BUG)
    monkeypatch.setenv("PYTHONPATH", str(tmp_path))
    with local_client(create_app(str(EXAMPLE)), raise_server_exceptions=False) as c:
        r = c.get("/api/evaluate", params={"clearance_mm": "0.0999"})
        assert r.status_code == 500
        assert r.json() == {"error": "internal error (RuntimeError); see the server log"}
        assert c.get("/api/evaluate").status_code == 200  # the server goes on
    assert "secret detail" in capfd.readouterr().err


def test_design_toml_download(client: TestClient) -> None:
    # the example file gives b, alpha0 and beta0: cleared, they follow z again
    r = client.get("/api/download/design.toml",
                   params={"clearance_mm": "0.2", "crank_radius_mm": "", "slots": "12",
                           "alpha0_deg": "", "beta0_deg": ""})
    assert r.status_code == 200
    assert r.headers["content-disposition"] == 'attachment; filename="design.toml"'
    df = parse_design(tomllib.loads(r.text))
    assert df.design == GenevaDesign(12, 300.0, 12.0, 0.2, 12.0, 30.0)
    assert df.synthesis.coefficients is not None  # the file's [synthesis] table is kept


@given(designs())
def test_toml_round_trip(d: GenevaDesign) -> None:
    df = parse_design({k: v for k, v in d.input_dict().items()})
    data = Geneva(**df.data).to_dict()
    back = parse_design(tomllib.loads(state.toml_text(data)))
    assert back.design == df.design
    assert state.apply_query({}, state.to_query(
        {k: v for k, v in data.items() if k != "synthesis"})) == {
        k: v for k, v in data.items() if k != "synthesis"}


def test_jobs_dynamics(client: TestClient) -> None:
    r = client.post("/api/jobs/dynamics", params={"clearance_mm": "0.1"})
    assert r.status_code == 200
    jid = r.json()["id"]
    end = time.monotonic() + 120
    while True:
        j = client.get(f"/api/jobs/{jid}").json()
        if j["status"] != "running" or time.monotonic() > end:
            break
        time.sleep(0.1)
    assert j["status"] == "done", j
    assert [row["metric"][:3] for row in j["result"]["table2"]] == ["ε_a", "ε_b", "ε_c", "ε_d"]
    again = client.post("/api/jobs/dynamics", params={"clearance_mm": "0.1"}).json()
    assert again["id"] == jid  # the same design reuses the result
    assert client.post("/api/jobs/nope").status_code == 400
    assert client.post("/api/jobs/cad", params={"slots": "1"}).status_code == 400
    assert client.get("/api/jobs/unknown").status_code == 404


def _wait_job(client: TestClient, jid: str) -> dict[str, Any]:
    end = time.monotonic() + 120
    while True:
        j = client.get(f"/api/jobs/{jid}").json()
        if j["status"] != "running" or time.monotonic() > end:
            return dict(j)
        time.sleep(0.1)


def test_speculative_cad_job(client: TestClient) -> None:
    """A CAD job started ahead of a click is the job the click then gets (one computation);
    no other speculation starts while a job runs; a click on another design cancels it; what
    the click gets is the whole CAD result, checks and verdict included."""
    spec = {"X-Geneva-Speculative": "1"}
    a, b = {"clearance_mm": "0.17"}, {"clearance_mm": "0.18"}
    first = client.post("/api/jobs/cad", params=a, headers=spec)
    assert first.status_code == 200
    declined = client.post("/api/jobs/cad", params={"clearance_mm": "0.19"}, headers=spec)
    assert declined.status_code == 202 and "declined" in declined.json()
    again = client.post("/api/jobs/cad", params=a).json()
    assert again["id"] == first.json()["id"]  # the click finds the job under way
    assert _wait_job(client, again["id"])["status"] == "done"
    second = client.post("/api/jobs/cad", params=b, headers=spec).json()
    click = client.post("/api/jobs/dynamics", params=a).json()  # asked for: the CAD gives way
    assert client.get(f"/api/jobs/{second['id']}").json()["status"] == "cancelled"
    assert _wait_job(client, click["id"])["status"] == "done"
    click = client.post("/api/jobs/cad", params=b).json()  # a new job for b now
    assert click["id"] != second["id"]
    done = _wait_job(client, click["id"])
    assert done["status"] == "done", done
    result = done["result"]
    assert result["kind"] == "combined" and set(result["svgs"]) == {"wheel", "driver",
                                                                      "assembly"}
    assert result["checks"]["checks"] and result["verdict"]["headline"]
    # once asked for, a later speculation of another design does not cancel it
    other = client.post("/api/jobs/cad", params=a, headers=spec).json()
    assert client.get(f"/api/jobs/{click['id']}").json()["status"] == "done"
    client.delete(f"/api/jobs/{other['id']}")


def test_no_speculation_with_one_worker() -> None:
    """With one worker (``--workers 1``) the page's answers keep it: nothing is built ahead
    of a click, and the click itself still builds."""
    from genevakit.web.pool import Budgets

    app = create_app(str(EXAMPLE), budgets=Budgets(workers=1))
    with local_client(app, raise_server_exceptions=False) as c:
        r = c.post("/api/jobs/cad", params={"clearance_mm": "0.17"},
                   headers={"X-Geneva-Speculative": "1"})
        assert r.status_code == 202 and r.json() == {"declined": "one worker only"}
        assert app.state.designer.pool.stats["started:cad"] == 0
        click = c.post("/api/jobs/cad", params={"clearance_mm": "0.17"}).json()
        assert _wait_job(c, click["id"])["status"] == "done"


def test_server_timing_splits_the_answer(client: TestClient) -> None:
    """The Server-Timing header adds up to the server's time: a new design's time is the
    worker's (its computation inside), a cached one's nothing of the worker."""
    params = {"clearance_mm": "0.1234"}
    new = client.get("/api/evaluate", params=params)
    parts = dict(p.split(";dur=") for p in new.headers["server-timing"].split(", "))
    dur = {k: float(v) for k, v in parts.items()}
    assert set(dur) == {"design", "worker", "compute", "trim"}
    assert 0 < dur["compute"] <= dur["worker"] <= new.json()["server_ms"]
    again = client.get("/api/evaluate", params=params)
    assert again.json()["cached"] is True
    assert "worker;dur=0.0" in again.headers["server-timing"]


def test_page_bundle_is_the_plotly_package_s_release() -> None:
    """The page's plotly.js basic bundle is the release the Plotly package ships (the
    figures are made for that release's schema)."""
    from importlib import resources

    from genevakit.report import assets
    from genevakit.web.app import PLOTLY_BUNDLE

    head = (resources.files("genevakit.web") / "static" / PLOTLY_BUNDLE).read_text()[:200]
    full = assets.plotly_js()[:200]
    version = re.compile(r"plotly\.js(?: \(basic - minified\))? v(\d+\.\d+\.\d+)")
    mb, mf = version.search(head), version.search(full)
    assert mb and mf and "basic" in head
    assert mb.group(1) == mf.group(1)


def test_dxf_zip(client: TestClient) -> None:
    import ezdxf

    r = client.get("/api/download/dxf.zip")
    assert r.status_code == 200
    with zipfile.ZipFile(io.BytesIO(r.content)) as zf:
        assert sorted(zf.namelist()) == ["assembly.dxf", "driver.dxf", "wheel.dxf"]
        for n in zf.namelist():
            doc = ezdxf.read(io.StringIO(zf.read(n).decode("utf-8")))
            assert not doc.audit().has_errors
    assert client.get("/api/download/gear.dxf").status_code == 400


EXTERNAL = re.compile(r"(https?:)?//(?!www\.w3\.org/2000/svg)[a-z0-9.-]+\.[a-z]{2,}", re.I)


def test_page_needs_no_network(client: TestClient) -> None:
    page = client.get("/")
    assert page.status_code == 200
    for name in ("app.js", "mechanism.js", "report.css", "app.css"):
        r = client.get(f"/static/{name}")
        assert r.status_code == 200
        assert not EXTERNAL.search(r.text), name
    assert not EXTERNAL.search(page.text)
    js = client.get("/static/plotly-basic.min.js")
    assert js.headers["content-type"].startswith("application/javascript")
    assert len(js.text) > 1_000_000
    assert client.get("/static/plotly.min.js").status_code == 404  # the page loads the above
    assert client.get("/static/../pyproject.toml").status_code == 404


def test_serve_cli_bad_input(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["serve", str(tmp_path / "missing.toml")]) == 2
    assert "cannot read design file" in capsys.readouterr().err
    assert main(["serve", "--port", "70000"]) == 2
    assert "--port: got 70000" in capsys.readouterr().err

"""Design studies: spec, records, Dask execution (local and a real cluster), store/resume,
Monte Carlo statistics and the optimiser.

Studies are kept small (a few to a few dozen evaluations; the dynamics only where it is what
is tested) so the whole file runs in well under a minute and a half.
"""

from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
import time
import tomllib
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from conftest import EXAMPLES
from genevakit.checks import run_checks
from genevakit.cli import main
from genevakit.design_file import load_design_file
from genevakit.errors import DesignError, OutputError
from genevakit.program import ClassicProgram, CombinedProgram
from genevakit.study import evaluate as ev
from genevakit.study import parse_study, run_study
from genevakit.study.montecarlo import draw_samples, wilson_interval
from genevakit.study.sweep import grid_points
from studytools import interrupt_after

PAPER = Path(EXAMPLES, "paper_packinghouse.toml").resolve()
BIN = Path(sys.executable).parent
STANDARD = {"slots": 10, "center_distance_mm": 300.0, "pin_radius_mm": 12.0,
            "clearance_mm": 0.1, "junction_angle_deg": 12.0, "crank_speed_rpm": 30.0}


def study(kind: str, **st: Any) -> dict[str, Any]:
    return {"design": str(PAPER), "study": {"kind": kind, **st}}


def assert_identical(a: Any, b: Any) -> None:
    """Same columns, dtypes and values bit for bit (NaN == NaN, -0.0 != 0.0)."""
    assert list(a.columns) == list(b.columns)
    assert len(a) == len(b)
    for c in a.columns:
        x, y = a[c].to_numpy(), b[c].to_numpy()
        assert x.dtype == y.dtype, c
        if x.dtype.kind == "f":
            assert np.array_equal(x.view(np.uint64), y.view(np.uint64)), c
        else:
            assert (x == y).all(), c


# --------------------------------------------------------------------------- spec

SMALL_SWEEP = study("sweep", compute=["kinematics", "checks", "dynamics"],
                    grid={"clearance_mm": [0.05, 0.1],
                          "junction_angle_deg": {"linspace": [8.0, 16.0, 3]}})


def test_grid_axes_and_order() -> None:
    spec = parse_study(study("sweep", grid={
        "clearance_mm": {"logspace": [-2, -1, 3]}, "junction_angle_deg": [6.0, 12.0],
        "synthesis.entry_order": [2, 3]}))
    assert spec.grid[0][1] == pytest.approx((0.01, 10**-1.5, 0.1), rel=1e-15)
    pts = grid_points(spec)
    assert len(pts) == 12
    # the last axis varies fastest, as itertools.product
    assert [p["synthesis.entry_order"] for p in pts[:4]] == [2, 3, 2, 3]
    assert [p["junction_angle_deg"] for p in pts[:4]] == [6.0, 6.0, 12.0, 12.0]
    assert pts[-1] == {"clearance_mm": pytest.approx(0.1), "junction_angle_deg": 12.0,
                       "synthesis.entry_order": 3}


@pytest.mark.parametrize(("data", "match"), [
    (study("scan", grid={"clearance_mm": [0.1]}), "study.kind: got 'scan'"),
    (study("sweep", grid={"clearence_mm": [0.1]}),
     r"study.grid: got 'clearence_mm'.*did you mean clearance_mm"),
    (study("sweep", grid={"clearance_mm": {"linspace": [0, 1]}}), r"linspace = \[start"),
    (study("sweep", grid={"clearance_mm": []}), "non-empty list"),
    (study("sweep", grid={"synthesis.entry_order": [2.5]}), "integers"),
    (study("sweep", grid={"clearance_mm": [0.1]}, limits=["eps_a_deg_s2 = 600"]),
     "NAME OP NUMBER"),
    (study("sweep", grid={"clearance_mm": [0.1]}, limits=["eps_q_deg_s2 <= 600"]),
     "study.limits: got 'eps_q_deg_s2', expected a metric column"),
    (study("sweep", grid={"clearance_mm": [0.1]}, compute=["kinematics"],
           limits=["eps_a_deg_s2 <= 600"]), "compute = kinematics"),
    (study("sweep", grid={"clearance_mm": [0.1]}, samples=10), "study.samples"),
    (study("montecarlo", tolerances={"clearance_mm": {"normal": -1}}, samples=5),
     "number >= 0"),
    (study("montecarlo", tolerances={"clearance_mm": {"range": [0.2, 0.1]}}, samples=5),
     "low < high"),
    (study("montecarlo", tolerances={"clearance_mm": {"triangle": 1}}, samples=5),
     "normal = sigma"),
    (study("montecarlo", tolerances={"clearance_mm": {"normal": 0.01}}), "study.samples"),
    (study("sweep", grid={"dynamics.stifness_N_per_m_n": [1e11]}),
     "did you mean dynamics.stiffness_N_per_m_n"),
    (study("optimize", bounds={"junction_angle_deg": [4, 20]}, objective="eps_a_deg_s2"),
     "add the slot prefix"),
    (study("optimize", bounds={"junction_angle_deg": [20, 4]},
           objective="combined_eps_a_deg_s2"), "low < high"),
    ({"design": "no_such_design.toml", "study": {"kind": "sweep"}}, "cannot read"),
    ({"design": {**STANDARD, "slots": 2}, "study": {"kind": "sweep"}}, "slots: got 2"),
])
def test_spec_errors(data: dict[str, Any], match: str) -> None:
    with pytest.raises(ValueError, match=match):
        parse_study(data)


def test_limits_expand_over_slots_and_abs() -> None:
    spec = parse_study(study("sweep", grid={"clearance_mm": [0.1]},
                             limits=["abs(eps_c_deg_s2) < 900", "combined_eps_a_deg_s2<=1e3"]))
    cols = [(lim.column, lim.relation, lim.value, lim.absolute) for lim in spec.limits]
    assert cols == [("classic_eps_c_deg_s2", "<", 900.0, True),
                    ("combined_eps_c_deg_s2", "<", 900.0, True),
                    ("combined_eps_a_deg_s2", "<=", 1000.0, False)]
    lim = spec.limits[0]
    assert lim.holds(np.array([-899.0, 900.0, np.nan])).tolist() == [True, False, False]


# --------------------------------------------------------------------------- records

def test_check_names_are_what_run_checks_reports(standard_design: Any) -> None:
    """check_names lists exactly the checks run_checks reports, in order, for both slots,
    plain and with a compensated entry; the records have a column for each."""
    from genevakit.checks import check_names

    compensated = standard_design.replace(entry_gap_mm=0.0)
    for design in (standard_design, compensated):
        for prog in (ClassicProgram(design), CombinedProgram(design)):
            report = run_checks(prog)
            assert tuple(c.name for c in report.checks) == check_names(
                prog.kind, compensated=design.compensated)
            names = [n for n, _ in ev.check_columns(prog.kind)]
            assert set(check_names(prog.kind, compensated=True)) == set(names)


def test_record_margins_and_bad_designs() -> None:
    base = tomllib.loads(PAPER.read_text())
    good = ev.evaluate(base, {"clearance_mm": 0.1}, compute=["kinematics", "checks"])
    bad = ev.evaluate(base, {"clearance_mm": -0.1}, compute=["kinematics", "checks"])
    half = ev.evaluate(base, {"synthesis.entry_order": 9}, compute=["kinematics", "checks"])
    assert list(good) == list(bad) == [k.replace("synthesis.entry_order", "clearance_mm")
                                       for k in half]
    assert good["status"] == "ok" and good["error"] == ""
    # the paper's b = 92 mm: the classic slot fails entry_position, the combined passes all
    assert good["combined_checks_passed"] and not good["classic_checks_passed"]
    assert "entry_position" in good["classic_failed_checks"].split(",")
    from genevakit.record import check_columns

    for k in ev.KINDS:
        for name, _, margin_column in check_columns(k):
            margin = good[f"{k}_{margin_column}"]
            if math.isnan(margin):  # a check this design does not have (compensated entry)
                assert good[f"{k}_{name}_passed"]
                continue
            assert (margin >= 0) == good[f"{k}_{name}_passed"] or abs(margin) < 1e-9, name
    # margin = gap - limit, the limit e/2 less the flank polyline's chord sagitta (~1e-5 mm)
    assert good["combined_far_flank_clearance_margin_mm"] == pytest.approx(
        good["combined_far_flank_clearance_mm"] - 0.05, abs=1e-4)
    assert bad["status"] == "error" and "clearance_mm: got -0.1" in bad["error"]
    assert math.isnan(bad["combined_eps2_max_rad_s2"]) and not bad["passed"]
    assert half["classic_status"] == "ok" and half["combined_status"] == "error"
    assert half["error"].startswith("combined: entry_order")
    assert half["classic_eps2_max_rad_s2"] == good["classic_eps2_max_rad_s2"]


def test_dotted_keys_reach_their_tables(tmp_path: Path) -> None:
    """A sweep over a [dynamics] key and an integer [synthesis] key, three axes (plots)."""
    res = run_study(study("sweep", kinds=["combined"], compute=["kinematics", "dynamics"],
                          grid={"dynamics.wheel_inertia_kg_m2": {"logspace": [-1, 0, 2]},
                                "synthesis.entry_order": [2, 3], "clearance_mm": [0.1]}),
                    tmp_path / "s")
    df = res.to_frame()
    np.testing.assert_array_equal(df["combined_wheel_inertia_kg_m2"],
                                  df["dynamics.wheel_inertia_kg_m2"])
    assert df["synthesis.entry_order"].dtype == np.int64
    # a zero-jerk entry (entry order 3) has a higher kinematic peak than order 2
    o2, o3 = (df[df["synthesis.entry_order"] == k]["combined_eps2_max_rad_s2"] for k in (2, 3))
    assert (o3.to_numpy() > o2.to_numpy()).all()
    assert (tmp_path / "s" / "sweep_lines.png").exists()


def test_record_equals_the_compare_command() -> None:
    """The study's dynamics columns are those of `genevakit compare` for the same design."""
    from genevakit import Geneva
    from genevakit.commands.simulate import run_one

    res, _ = run_one(Geneva.from_file(PAPER), "combined", "solved")
    row = ev.evaluate(tomllib.loads(PAPER.read_text()), {}, ["combined"], ["dynamics"])
    for name, value in res.metrics.table2().items():
        assert row[f"combined_{name}_deg_s2"] == value
    assert row["combined_wheel_inertia_kg_m2"] == res.setup["wheel_inertia_kg_m2"]
    assert row["combined_impact_count"] == len(res.metrics.impacts)


def test_progress_bar_rate_and_eta() -> None:
    import io

    from genevakit.progress import Progress

    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    buf = Terminal()
    bar = Progress("t", 10, unit="eval", done=4, stream=buf, delay=0)
    bar._bar.start_t -= 2.0  # as if 2 s ago: 3 computed in 2 s -> 1.5 eval/s, 3 left -> 2 s
    bar.update(3)
    assert bar.rate() == pytest.approx(1.5, rel=0.01) and bar.done == 7
    bar.close()
    line = buf.getvalue().split("\r")[-1]
    assert line.startswith("t:  70%|") and "7/10" in line and line.endswith("\n")
    assert "1.50eval/s" in line and "<00:02," in line  # the time left: 3 / 1.5 eval/s
    quiet = io.StringIO()  # not a terminal: nothing, the count kept
    bar = Progress("t", 10, unit="eval", stream=quiet, delay=0)
    bar.update(10)
    bar.close()
    assert quiet.getvalue() == "" and bar.done == 10


def test_cli_progress_counts_on_a_terminal_only(tmp_path: Path,
                                                monkeypatch: pytest.MonkeyPatch,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    import io

    from genevakit import progress

    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    f = tmp_path / "s.toml"
    f.write_text(f'design = "{PAPER.as_posix()}"\n[study]\nkind = "sweep"\n'
                 'kinds = ["combined"]\ncompute = ["kinematics"]\nchunk_size = 2\n'
                 '[study.grid]\njunction_angle_deg = { linspace = [8.0, 16.0, 6] }\n')
    assert main(["study", str(f), "--out", str(tmp_path / "a"), "--no-plots"]) == 0
    assert capsys.readouterr().err == ""  # not a terminal: no bar
    term = Terminal()
    monkeypatch.setattr(progress, "DELAY_S", 0.0)  # shown from the first evaluation
    monkeypatch.setattr(sys, "stderr", term)
    assert main(["study", str(f), "--out", str(tmp_path / "b"), "--no-plots"]) == 0
    last = [x for x in term.getvalue().replace("\n", "\r").split("\r") if x.strip()][-1]
    assert last.startswith("study (sweep): 100%|") and "6/6" in last and "eval/s]" in last
    assert term.getvalue().endswith("\n")


# --------------------------------------------------------------------------- execution

@pytest.fixture(scope="module")
def serial_sweep() -> Any:
    return run_study(SMALL_SWEEP)


def test_sweep_ratios_and_table(serial_sweep: Any) -> None:
    df = serial_sweep.to_frame()
    assert df["index"].tolist() == list(range(6))
    assert (df["status"] == "ok").all()
    t = serial_sweep.analysis.table
    np.testing.assert_array_equal(
        t["ratio_eps_a"], np.abs(df["combined_eps_a_deg_s2"]) / np.abs(df["classic_eps_a_deg_s2"]))
    # the design chart (docs/guide/studies.md): the combined contour lowers the entry spike,
    # more at small e
    assert (t["ratio_eps_a"] < 1).all()
    at = t[t["junction_angle_deg"] == 12.0]
    assert at["ratio_eps_a"].iloc[0] < at["ratio_eps_a"].iloc[1]  # e = 0.05 below e = 0.1


def test_local_cluster_equals_serial(serial_sweep: Any) -> None:
    local = run_study(SMALL_SWEEP, workers=2, chunk_size=1)
    assert local.stats["mode"] == "local" and local.stats["workers"] == 2
    assert_identical(serial_sweep.to_frame(), local.to_frame())


def _wait(pred: Any, timeout: float, what: str) -> None:
    end = time.monotonic() + timeout
    while not pred():
        if time.monotonic() > end:
            raise TimeoutError(f"timed out after {timeout} s waiting for {what}")
        time.sleep(0.1)


@pytest.fixture
def dask_cluster(tmp_path: Path) -> Any:
    """A real `dask scheduler` and two `dask worker` processes on 127.0.0.1."""
    sched_file = tmp_path / "scheduler.json"
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    procs: list[subprocess.Popen[bytes]] = []
    logs = []

    def start(*args: str, name: str) -> subprocess.Popen[bytes]:
        log = open(tmp_path / f"{name}.log", "wb")  # noqa: SIM115 - closed below
        logs.append(log)
        p = subprocess.Popen([str(BIN / "dask"), *args], stdout=log, stderr=subprocess.STDOUT,
                             env=env, cwd=tmp_path)
        procs.append(p)
        return p

    try:
        start("scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
              "--scheduler-file", str(sched_file), name="scheduler")
        _wait(sched_file.exists, 60, "the scheduler file")
        import json

        _wait(lambda: "address" in json.loads(sched_file.read_text() or "{}"), 10,
              "the scheduler address")
        address = json.loads(sched_file.read_text())["address"]
        workers = [start("worker", address, "--nthreads", "1", "--no-nanny", "--no-dashboard",
                         "--host", "127.0.0.1", "--name", f"w{i}", name=f"worker{i}")
                   for i in range(2)]
        from distributed import Client

        with Client(address, timeout=30) as c:
            c.wait_for_workers(2, timeout=60)
        yield address, workers
    finally:
        for p in reversed(procs):
            if p.poll() is None:
                p.terminate()
        for p in procs:
            try:
                p.wait(timeout=15)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait(timeout=5)
        for log in logs:
            log.close()


def test_real_cluster_equals_serial_even_when_a_worker_dies(serial_sweep: Any,
                                                            dask_cluster: Any) -> None:
    address, workers = dask_cluster
    killed: list[int] = []

    def kill_one(rows: list[dict[str, Any]]) -> None:
        if not killed:  # after the first chunk: a worker dies, its queued chunks move on
            workers[0].kill()
            killed.append(workers[0].pid)

    res = run_study(SMALL_SWEEP, scheduler=address, chunk_size=1, on_chunk=kill_one)
    assert res.stats["mode"] == "cluster" and killed
    assert workers[0].wait(timeout=10) != 0
    assert_identical(serial_sweep.to_frame(), res.to_frame())
    clean = run_study(SMALL_SWEEP, scheduler=address, chunk_size=2)
    assert_identical(serial_sweep.to_frame(), clean.to_frame())


# --------------------------------------------------------------------------- store, resume

RESUME_SWEEP = study("sweep", compute=["kinematics", "checks"], chunk_size=2,
                     grid={"junction_angle_deg": [6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0]})


def test_interrupted_study_resumes_with_only_the_rest(tmp_path: Path) -> None:
    full = run_study(RESUME_SWEEP, tmp_path / "full", csv=True)
    out = tmp_path / "cut"
    interrupt_after(RESUME_SWEEP, out, 2)
    assert len(list((out / "chunks").glob("rows-*.parquet"))) == 2
    assert not (out / "results.parquet").exists()
    with pytest.raises(OutputError, match="--resume"):
        run_study(RESUME_SWEEP, out)
    other = study("sweep", compute=["kinematics"], grid={"junction_angle_deg": [6.0]})
    with pytest.raises(OutputError, match="fingerprint"):
        run_study(other, out, resume=True)
    res = run_study(RESUME_SWEEP, out, resume=True)
    assert (res.stats["computed"], res.stats["reused"]) == (4, 4)
    assert_identical(full.to_frame(), res.to_frame())
    import pandas as pd

    assert_identical(full.to_frame(), pd.read_parquet(out / "results.parquet"))
    csv = pd.read_csv(tmp_path / "full" / "results.csv", keep_default_na=False,
                      na_values=["nan", "NaN"])
    np.testing.assert_array_equal(csv["combined_eps2_max_rad_s2"],
                                  full.to_frame()["combined_eps2_max_rad_s2"])


def test_sigterm_keeps_finished_chunks(tmp_path: Path) -> None:
    study_file = tmp_path / "s.toml"
    study_file.write_text(
        f'design = "{PAPER.as_posix()}"\n[study]\nkind = "sweep"\nkinds = ["combined"]\n'
        'chunk_size = 1\n[study.grid]\njunction_angle_deg = { linspace = [4.0, 20.0, 40] }\n')
    out = tmp_path / "out"
    p = subprocess.Popen([str(BIN / "genevakit"), "study", str(study_file), "--out", str(out),
                          "--no-plots"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        _wait(lambda: len(list((out / "chunks").glob("rows-*.parquet"))) >= 3
              or p.poll() is not None, 60, "three finished chunks")
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=30)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 130, err.decode()
    assert b"stopped; finished chunks are kept" in err
    done = len(list((out / "chunks").glob("rows-*.parquet")))
    assert 3 <= done < 40
    assert not list((out / "chunks").glob(".*tmp*"))  # no half-written chunk
    assert main(["study", str(study_file), "--out", str(out), "--resume", "--no-plots",
                 "--no-progress"]) == 0
    import pandas as pd

    df = pd.read_parquet(out / "results.parquet")
    assert df["index"].tolist() == list(range(40)) and (df["status"] == "ok").all()


def test_cli_errors_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text('design = "x.toml"\n[study]\nkind = "sweep"\n')
    assert main(["study", str(bad), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "cannot read the study's design file" in err
    assert main(["study", str(bad), "--out", str(tmp_path / "o"), "--workers", "0"]) == 2


# --------------------------------------------------------------------------- Monte Carlo

MC = study("montecarlo", kinds=["combined"], compute=["kinematics", "checks"], samples=48,
           seed=7, limits=["eps2_max_rad_s2 <= 5.06"],
           tolerances={"crank_speed_rpm": {"range": [29.0, 31.0]},
                       "clearance_mm": {"uniform": 0.02},
                       "pin_radius_mm": {"normal": 0.01}})


def test_monte_carlo_samples_statistics_and_yield(tmp_path: Path) -> None:
    spec = parse_study(MC)
    s = draw_samples(spec)
    assert s == draw_samples(spec)  # fixed seed
    x = np.array([[p[k] for k in spec.keys] for p in s])
    assert ((x[:, 0] >= 29.0) & (x[:, 0] < 31.0)).all()
    assert (np.abs(x[:, 1] - 0.1) <= 0.02).all()
    # 48 normal samples: the mean within 4 sigma/sqrt(n) of 12 mm
    assert abs(x[:, 2].mean() - 12.0) < 4 * 0.01 / math.sqrt(48)
    res = run_study(MC, tmp_path / "mc")
    df = res.to_frame()
    a = res.analysis
    ok = df["status"] == "ok"
    for m in ("combined_eps2_max_rad_s2", "combined_far_flank_clearance_margin_mm"):
        np.testing.assert_array_equal(
            a.percentiles.loc[m, ["p1", "p5", "p50", "p95", "p99"]].to_numpy(float),
            np.percentile(df.loc[ok, m], [1, 5, 50, 95, 99]))
    passed = (ok & df["combined_checks_passed"] & (df["combined_eps2_max_rad_s2"] <= 5.06))
    assert a.yield_fraction == passed.mean()
    assert 0.0 < a.yield_fraction < 1.0
    # the kinematic eps2 = beta'' omega1^2 grows monotonically with the speed only
    assert a.spearman.loc["combined_eps2_max_rad_s2", "crank_speed_rpm"] == pytest.approx(1.0)
    eps30 = df["combined_eps2_max_rad_s2"] / (df["crank_speed_rpm"] / 30.0) ** 2
    slope = 2 * eps30.mean() / 30.0  # d(eps)/dn at n = 30 rpm
    assert a.slopes.loc["combined_eps2_max_rad_s2", "crank_speed_rpm"] == pytest.approx(
        slope, rel=2e-3)
    assert (tmp_path / "mc" / "mc_histograms.png").stat().st_size > 1000


def test_wilson_interval_textbook() -> None:
    # Wilson (1927) / Agresti & Coull (1998): 0.5 of 100 -> [0.4038, 0.5962]; 0 of 10 ->
    # [0, 0.2775]
    assert wilson_interval(50, 100) == pytest.approx((0.40383, 0.59617), abs=1e-5)
    assert wilson_interval(0, 10) == pytest.approx((0.0, 0.27753), abs=1e-5)


# --------------------------------------------------------------------------- optimize

def test_optimize_finds_the_closed_form_speed_limit(tmp_path: Path) -> None:
    """Largest crank speed with the classic peak acceleration <= L. The classic law's peak
    |beta''| is at cos(alpha) = -(1 + lam^2)/(4 lam) + sqrt(((1 + lam^2)/(4 lam))^2 + 2)
    (textbook closed form), so n* = 30/pi sqrt(L / |beta''|max) rpm."""
    limit = 3.0  # rad/s^2
    spec = {"design": STANDARD, "study": {
        "kind": "optimize", "kinds": ["classic"], "compute": ["kinematics"],
        "objective": "crank_speed_rpm", "sense": "maximize", "seed": 3, "popsize": 8,
        "maxiter": 60, "tol": 1e-7, "limits": [f"classic_eps2_max_rad_s2 <= {limit}"],
        "bounds": {"crank_speed_rpm": [5.0, 60.0]}}}
    lam = math.sin(math.pi / 10)
    q = (1 + lam**2) / (4 * lam)
    al = math.acos(-q + math.sqrt(q * q + 2))
    bpp = lam * (1 - lam**2) * math.sin(al) / (1 - 2 * lam * math.cos(al) + lam**2) ** 2
    n_star = 30.0 / math.pi * math.sqrt(limit / bpp)
    res = run_study(spec, tmp_path / "opt")
    a = res.analysis
    assert a.feasible
    assert a.best_value == pytest.approx(n_star, rel=2e-4)
    assert a.best_value <= n_star * (1 + 1e-6)  # feasible side of the limit
    h = a.history
    assert (np.diff(h["best_value"][h["feasible"]]) >= 0).all()  # best never gets worse
    back = load_design_file(tmp_path / "opt" / "best_design.toml")
    assert back.design.crank_speed_rpm == a.best_changes["crank_speed_rpm"]
    row = ev.evaluate(tomllib.loads((tmp_path / "opt" / "best_design.toml").read_text()), {},
                      ["classic"], ["kinematics"])
    assert row["classic_eps2_max_rad_s2"] <= limit
    # resuming a finished optimisation replays the seeded search from the stored rows
    again = run_study(spec, tmp_path / "opt", resume=True, plots=False)
    assert again.stats["computed"] == 0 and again.stats["reused"] == len(res.frame)
    assert again.analysis.best_changes == a.best_changes


def test_optimize_integer_key_and_infeasible() -> None:
    """No design meets an impossible limit: the least infeasible is reported as such."""
    spec = {"design": STANDARD, "study": {
        "kind": "optimize", "kinds": ["combined"], "compute": ["kinematics"],
        "objective": "combined_eps2_max_rad_s2", "seed": 1, "popsize": 4, "maxiter": 3,
        "limits": ["combined_eps2_max_rad_s2 <= 0.001"],
        "bounds": {"synthesis.entry_order": [2, 3], "junction_angle_deg": [6.0, 14.0]}}}
    res = run_study(spec)
    df = res.to_frame()
    assert set(df["synthesis.entry_order"]) <= {2, 3}
    assert not res.analysis.feasible
    with pytest.raises(DesignError, match="integers"):
        parse_study({"design": STANDARD, "study": {
            "kind": "optimize", "objective": "combined_eps2_max_rad_s2",
            "bounds": {"slots": [3.5, 8.0]}}})

"""Optional parts: a command whose extra is missing says which to install, in one line, exit
code 2, before any work; the extras table agrees with pyproject.toml."""

from __future__ import annotations

import json
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from genevakit.errors import GenevaError, MissingExtraError
from genevakit.extras import BENCHMARK_EXTRAS, DISTRIBUTIONS, EXTRAS, missing, require

ROOT = Path(__file__).resolve().parents[1]
DESIGN = ROOT / "examples" / "paper_standard.toml"
STUDY = ROOT / "examples" / "study_sweep.toml"

# Runs the CLI with some packages made unimportable (as if not installed) and reports the
# exit code and whether any of the pipeline was imported (a sign that work had started).
RUNNER = """
import json, sys
blocked = json.loads(sys.argv[1])
for name in blocked:
    sys.modules[name] = None  # import raises ImportError, find_spec finds nothing
from genevakit.cli import main
code = main(json.loads(sys.argv[2]))
print(json.dumps({"code": code,
                  "worked": any(sys.modules.get(m) is not None for m in
                                ("genevakit.geneva", "genevakit.study.store", "uvicorn"))}))
"""


def run_blocked(blocked: list[str], argv: list[str]) -> tuple[dict, str]:
    out = subprocess.run([sys.executable, "-c", RUNNER, json.dumps(blocked), json.dumps(argv)],
                         capture_output=True, text=True, timeout=120, cwd=ROOT)
    return json.loads(out.stdout.strip().splitlines()[-1]), out.stderr


@pytest.mark.parametrize(("blocked", "argv", "extra"), [
    (["plotly"], ["report", str(DESIGN), "--out", "{out}/r.html"], "web"),
    (["uvicorn"], ["serve", str(DESIGN), "--port", "0"], "web"),
    (["starlette"], ["serve", str(DESIGN), "--port", "0"], "web"),
    (["pyarrow"], ["study", str(STUDY), "--out", "{out}/s"], "study"),
    (["distributed"], ["study", str(STUDY), "--out", "{out}/s", "--workers", "2"], "study"),
    (["OCP"], ["cad", str(DESIGN), "--out", "{out}/c", "--step"], "step"),
])
def test_missing_extra_is_one_line_exit_2_before_any_work(tmp_path, blocked, argv, extra):
    argv = [a.format(out=tmp_path) for a in argv]
    result, stderr = run_blocked(blocked, argv)
    assert result["code"] == 2
    lines = stderr.strip().splitlines()
    assert len(lines) == 1, stderr
    assert f"pip install 'genevakit[{extra}]'" in lines[0]
    assert DISTRIBUTIONS.get(blocked[0], blocked[0]) in lines[0]
    assert "Traceback" not in stderr
    assert list(tmp_path.iterdir()) == []  # nothing written
    if extra != "step":  # cad loads the design before it looks at --step
        assert not result["worked"]


def test_serial_study_does_not_need_dask(tmp_path):
    # without Dask a one-worker study still runs (Dask is needed only for workers > 1)
    result, stderr = run_blocked(["distributed"], ["study", str(STUDY), "--out",
                                                   str(tmp_path / "s"), "--no-plots",
                                                   "--no-progress"])
    assert result["code"] == 0, stderr
    assert (tmp_path / "s" / "results.parquet").is_file()


def test_missing_and_require():
    assert missing(["numpy", "genevakit_no_such_package_xyz", "scipy"]) == [
        "genevakit_no_such_package_xyz"]
    assert missing(["no_such_parent_xyz.child"]) == ["no_such_parent_xyz.child"]
    require("web", "x", ("numpy",))  # present: no error
    with pytest.raises(MissingExtraError, match=r"x needs cadquery-ocp, which the 'step' extra "
                                                r"installs: pip install 'genevakit\[step\]'"):
        _require_with("step", "x", {"OCP"})
    assert issubclass(MissingExtraError, GenevaError)
    with pytest.raises(KeyError):
        require("nope", "x")


def _require_with(extra: str, purpose: str, absent: set[str]) -> None:
    blocked = {name: sys.modules.get(name) for name in absent}
    try:
        for name in absent:
            sys.modules[name] = None  # type: ignore[assignment]
        require(extra, purpose)
    finally:
        for name, module in blocked.items():
            if module is None:
                del sys.modules[name]
            else:
                sys.modules[name] = module


def _import_name(requirement: str) -> str:
    name = re.split(r"[<>=!\[;]", requirement, maxsplit=1)[0].strip().lower()
    reverse = {re.split(r"[\[]", v)[0].lower(): k for k, v in DISTRIBUTIONS.items()}
    return reverse.get(name, name).lower()


def test_extras_table_matches_pyproject():
    extras = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"][
        "optional-dependencies"]
    for extra, modules in EXTRAS.items():
        declared = {_import_name(r) for r in extras[extra]}
        assert declared == {m.lower() for m in modules}, (extra, declared, modules)
    # `all` brings every extra a user can run (not the benchmarks'); `test` every extra the
    # tests exercise, the benchmarks' included
    all_extras = set(re.search(r"\[(.*)\]", extras["all"][0]).group(1).split(","))
    assert all_extras == set(EXTRAS) - set(BENCHMARK_EXTRAS)
    test_extras = set(re.search(r"\[(.*)\]", extras["test"][0]).group(1).split(","))
    assert set(BENCHMARK_EXTRAS) <= test_extras

"""Run every benchmark module (benchmarks/bench_*.py) in turn, print its figures and write them
to the documentation's benchmarks page.

``make bench`` runs this. Besides printing, it writes ``docs/_generated/benchmarks.md``
(included by ``docs/benchmarks.md``): the machine (CPU model and core count from ``lscpu``),
Python, the date, the load average, genevakit's version, kernel back end and git commit, and
each module's printed output as it printed it, with its wall time. The page is written
atomically (a temporary file, then ``os.replace``) and only after every module has run, so an
interrupted run leaves the previous page in place. A module that raises (or whose ``main``
returns a non-zero exit code) is reported with its traceback on the page and in the exit code
of this script; the other modules still run. A module whose ``main`` returns
:data:`SKIPPED` (77, automake's "skipped" status: an optional extra it needs is missing, the
``peer`` extra of ``bench_peer_exudyn.py``) is reported as skipped, not measured, on the page
and in the summary line, with the one line it printed; it does not fail the run.

Options: ``--only NAME`` (repeatable: ``--only core --only dynamics``) runs a subset,
``--skip NAME`` leaves modules out (both are reported on the page), ``--output PATH`` writes
elsewhere, ``--no-write`` only prints.
"""

from __future__ import annotations

import argparse
import contextlib
import datetime
import importlib.util
import io
import os
import platform
import subprocess
import sys
import tempfile
import time
import traceback
from pathlib import Path
from typing import TextIO

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
OUTPUT = ROOT / "docs" / "_generated" / "benchmarks.md"
#: a module's ``main()`` return code for "not measured" (an optional extra is missing)
SKIPPED = 77


class Tee(io.TextIOBase):
    """A text stream that writes to the terminal and keeps a copy."""

    def __init__(self, stream: TextIO) -> None:
        self.stream = stream
        self.buffer_ = io.StringIO()

    def write(self, s: str) -> int:
        """Write ``s`` to both."""
        self.stream.write(s)
        self.stream.flush()
        return self.buffer_.write(s)

    def flush(self) -> None:
        """Flush the terminal's stream."""
        self.stream.flush()

    def getvalue(self) -> str:
        """What was written."""
        return self.buffer_.getvalue()


def lscpu() -> dict[str, str]:
    """``lscpu``'s fields (empty if it is not there)."""
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, timeout=10,
                             env={**os.environ, "LC_ALL": "C"}).stdout
    except (OSError, subprocess.SubprocessError):
        return {}
    fields = {}
    for line in out.splitlines():
        key, sep, value = line.partition(":")
        if sep:
            fields[key.strip()] = value.strip()
    return fields


def machine() -> str:
    """The CPU model and its cores, e.g. "Intel(R) Xeon(R) ..., 2 CPUs (1 core per socket ...)"."""
    info = lscpu()
    model = info.get("Model name")
    if not model:  # no lscpu: /proc/cpuinfo
        try:
            for line in Path("/proc/cpuinfo").read_text().splitlines():
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
        except OSError:
            pass
    cpus = info.get("CPU(s)") or str(os.cpu_count())
    detail = ", ".join(f"{v} {k.lower()}" for k, v in (
        ("Thread(s) per core", info.get("Thread(s) per core")),
        ("Core(s) per socket", info.get("Core(s) per socket")),
        ("Socket(s)", info.get("Socket(s)"))) if v)
    return f"{model or 'unknown CPU'}, {cpus} CPUs" + (f" ({detail})" if detail else "")


def git(*args: str) -> str:
    """A git command's output in the repository ('' if git fails)."""
    try:
        return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True,
                              timeout=30).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def software() -> dict[str, str]:
    """Versions: Python, genevakit (with its kernel back end), NumPy, SciPy, numba."""
    import genevakit
    from genevakit import _kernels

    out = {"Python": f"{platform.python_version()} ({platform.python_implementation()})",
           "genevakit": f"{genevakit.__version__}, kernels: {_kernels.BACKEND} "
                        f"({_kernels.REASON})"}
    from importlib.metadata import PackageNotFoundError, version

    for name in ("numpy", "scipy", "numba"):
        try:
            out[name] = version(name)
        except PackageNotFoundError:
            out[name] = "not installed"
    return out


def commit() -> str:
    """The commit benchmarked, and whether the working tree differed from it."""
    head = git("rev-parse", "--short=12", "HEAD") or "unknown"
    subject = git("log", "-1", "--format=%s", "HEAD")
    dirty = git("status", "--porcelain", "--untracked-files=no", "--", "src", "benchmarks")
    note = " (with uncommitted changes in src/ or benchmarks/)" if dirty else ""
    return f"`{head}`{note}" + (f": {subject[:100]}" if subject else "")


def load_average() -> str:
    """The 1, 5 and 15 minute load averages."""
    try:
        return " / ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:
        return "unknown"


def modules(only: list[str], skip: list[str]) -> tuple[list[Path], list[str]]:
    """The bench modules to run, and the names left out."""
    paths = sorted(HERE.glob("bench_*.py"))

    def name(p: Path) -> str:
        return p.stem.removeprefix("bench_")

    unknown = [n for n in only + skip if n.removeprefix("bench_") not in map(name, paths)]
    if unknown:
        raise SystemExit(f"run.py: no benchmark {', '.join(unknown)} "
                         f"(there are: {', '.join(map(name, paths))})")
    wanted = {n.removeprefix("bench_") for n in only}
    unwanted = {n.removeprefix("bench_") for n in skip}
    run = [p for p in paths if (not wanted or name(p) in wanted) and name(p) not in unwanted]
    left = [p.name for p in paths if p not in run]
    return run, left


def summary_line(path: Path) -> str:
    """The first paragraph of a module's docstring, its reStructuredText roles and literals
    as Markdown code."""
    import ast
    import re

    doc = ast.get_docstring(ast.parse(path.read_text())) or ""
    first = " ".join(doc.strip().split("\n\n")[0].split())
    first = re.sub(r":[a-z:]+:`~?([^`]+)`", r"`\1`", first)
    return re.sub(r"``([^`]+)``", r"`\1`", first)


def run_module(path: Path) -> tuple[str, float, str | None, bool]:
    """Run one bench module's ``main()``: (its printed output, wall time [s], the failure or
    None, whether it skipped itself: returned :data:`SKIPPED`)."""
    tee = Tee(sys.stdout)
    failure = None
    skipped = False
    t0 = time.perf_counter()
    with contextlib.redirect_stdout(tee):
        try:
            spec = importlib.util.spec_from_file_location(path.stem, path)
            assert spec and spec.loader
            module = importlib.util.module_from_spec(spec)
            sys.modules[path.stem] = module
            spec.loader.exec_module(module)
            code = module.main()
            if code == SKIPPED:
                skipped = True
            elif code not in (None, 0):
                failure = f"main() returned exit code {code}"
        except SystemExit as exc:
            if exc.code not in (None, 0):
                failure = f"exited with code {exc.code}"
        except BaseException as exc:  # noqa: BLE001 - reported, then the next module runs
            if isinstance(exc, KeyboardInterrupt):
                raise
            failure = traceback.format_exc()
    wall = time.perf_counter() - t0
    if failure:
        print(f"!! {path.name} FAILED: {failure}", file=sys.stderr)
    elif skipped:
        print(f"!! {path.name} SKIPPED: not measured", file=sys.stderr)
    return tee.getvalue(), wall, failure, skipped


def blocks(output: str) -> list[str]:
    """A module's output as Markdown: the Markdown tables it printed (a ``|`` header line, then
    a ``|---`` line) as tables, everything else verbatim in code blocks."""
    lines = output.rstrip().splitlines()
    out: list[str] = []
    text: list[str] = []
    i = 0
    while i < len(lines):
        if (lines[i].lstrip().startswith("|") and i + 1 < len(lines)
                and lines[i + 1].lstrip().startswith("|-")):
            if any(t.strip() for t in text):
                out.append(fence("\n".join(text).strip("\n")))
            text = []
            j = i
            while j < len(lines) and lines[j].lstrip().startswith("|"):
                j += 1
            out.append("\n".join(line.strip() for line in lines[i:j]))
            i = j
        else:
            text.append(lines[i])
            i += 1
    if any(t.strip() for t in text):
        out.append(fence("\n".join(text).strip("\n")))
    return out


def fence(text: str) -> str:
    """``text`` in a code block that its own backticks cannot close."""
    ticks = "```"
    while ticks in text:
        ticks += "`"
    return f"{ticks}text\n{text.rstrip()}\n{ticks}"


def page(header: dict[str, str], results: list[tuple[Path, str, float, str | None, bool]],
         left_out: list[str]) -> str:
    """The generated Markdown (included by docs/benchmarks.md, below its own title)."""
    lines = ["<!-- generated by benchmarks/run.py (make bench): do not edit by hand -->", "",
             "## The run", ""]
    lines += [f"- **{k}**: {v}" for k, v in header.items()]
    failed = [p.name for p, _, _, f, _ in results if f]
    skipped = [p.name for p, _, _, f, s in results if s and not f]
    lines += ["", f"{len(results)} benchmark modules run"
              + (f", {len(failed)} failed: {', '.join(failed)}" if failed else ", none failed")
              + (f", {len(skipped)} skipped (not measured): {', '.join(skipped)}" if skipped
                 else "")
              + (f"; not run: {', '.join(left_out)}" if left_out else "") + "."]
    for path, output, wall, failure, skip in results:
        lines += ["", f"## {path.name}", ""]
        if summary := summary_line(path):
            lines += [summary, ""]
        lines += [f"Wall time of the module: {wall:.1f} s"
                  + (" -- **FAILED**" if failure else "")
                  + (" -- **SKIPPED** (not measured)" if skip and not failure else "") + ".", ""]
        parts = blocks(output)
        lines += ["\n\n".join(parts) if parts else "(no output)"]
        if failure:
            lines += ["", "**The module failed:**", "", fence(failure)]
    return "\n".join(lines) + "\n"


def write_atomic(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file in the same folder."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def main(argv: list[str] | None = None) -> int:
    """Run the benchmarks; 1 if any failed."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", action="append", default=[], metavar="NAME",
                        help="run only this module (core, dynamics, ...; repeatable)")
    parser.add_argument("--skip", action="append", default=[], metavar="NAME",
                        help="leave this module out (repeatable)")
    parser.add_argument("--output", type=Path, default=OUTPUT,
                        help=f"the generated page (default {OUTPUT.relative_to(ROOT)})")
    parser.add_argument("--no-write", action="store_true", help="print only")
    args = parser.parse_args(argv)
    paths, left_out = modules(args.only, args.skip)

    started = datetime.datetime.now(datetime.UTC)
    header = {"Machine": machine(), **software(), "Commit": commit(),
              "Date": started.strftime("%Y-%m-%d %H:%M UTC"),
              "Load average at the start (1 / 5 / 15 min)": load_average()}
    for k, v in header.items():
        print(f"{k}: {v}")
    results = []
    for path in paths:
        print(f"\n== {path.name}", flush=True)
        output, wall, failure, skip = run_module(path)
        results.append((path, output, wall, failure, skip))
    total = (datetime.datetime.now(datetime.UTC) - started).total_seconds()
    header["Load average at the end"] = load_average()
    header["Wall time of the whole run"] = f"{total:.0f} s"
    failed = [p.name for p, _, _, f, _ in results if f]
    skipped = [p.name for p, _, _, f, s in results if s and not f]
    print(f"\n{len(results)} modules in {total:.0f} s"
          + (f"; FAILED: {', '.join(failed)}" if failed else "; none failed")
          + (f"; SKIPPED (not measured): {', '.join(skipped)}" if skipped else ""))
    if not args.no_write:
        write_atomic(args.output, page(header, results, left_out))
        print(f"wrote {args.output}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

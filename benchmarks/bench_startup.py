"""Start-up cost of ``genevakit simulate``: both kernel back ends, cold and warm cache, per phase.

Every measurement runs in a fresh Python process (subprocess), so imports and the kernels'
loading are paid as a user pays them. The two back ends (:mod:`genevakit._kernels`):

- ``aot``: the ahead-of-time compiled module (``python -m genevakit._aot_build``, run by
  ``make``) -- what an install from ``make demo`` / ``make test`` runs;
- ``jit``: numba's JIT with its on-disk cache (``GENEVAKIT_KERNELS=jit``; the code path of every
  run before the AOT module existed).

"cold" points NUMBA_CACHE_DIR at an empty folder (a fresh install: the JIT compiles every
kernel), "warm" at a folder the previous run filled. Measured:

- ``cli``: the whole command ``genevakit simulate examples/paper_packinghouse.toml --no-plots``
  (wall and CPU of the child, best of ``REPEATS`` for warm);
- ``phases``: the same steps timed one by one inside the child (imports, the first kernel
  call, synthesis, the wheel's J, the simulation with its metrics, the metrics summary,
  writing the files);
- ``build``: what the AOT module costs once, at install (compiling every entry point).

Run: ``python benchmarks/bench_startup.py`` (or through benchmarks/run.py).
"""

from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DESIGN = ROOT / "examples" / "paper_packinghouse.toml"
REPEATS = 3

_PHASES = r"""
import json, sys, time
T = []
def mark(name, t0, c0):
    T.append((name, time.perf_counter() - t0, time.process_time() - c0))
    return time.perf_counter(), time.process_time()
t0, c0 = time.perf_counter(), time.process_time()
import numpy as np
from genevakit.commands import simulate as cmd
from genevakit.geneva import Geneva
from genevakit.dynamics import solver
t0, c0 = mark("imports", t0, c0)
from genevakit.pin_path import law_derivatives, law_table
law_derivatives(law_table(np.array([0.0, 1.0]), np.array([[0.0, 1.0]])), np.zeros(1))
t0, c0 = mark("first kernel call", t0, c0)
g = Geneva.from_file(sys.argv[1])
g.program("combined")
t0, c0 = mark("synthesis", t0, c0)
params = g.dynamics_parameters
g.wheel_inertia("combined", params)
t0, c0 = mark("wheel J", t0, c0)
res = g.simulate("combined")
t0, c0 = mark("simulate + metrics", t0, c0)
text = res.summary()
d = res.to_dict()
t0, c0 = mark("summary", t0, c0)
from genevakit.io import write_csv, write_json
out = sys.argv[2]
write_csv(out + "/x_dynamics.csv", res.to_columns(), fmt="%.15g")
write_json(out + "/x_metrics.json", d)
t0, c0 = mark("writing files", t0, c0)
print(json.dumps(T))
"""


def _run(cmd: list[str], cache: str, backend: str = "aot") -> tuple[float, float, str]:
    """(wall [s], CPU of the child [s], stdout) of one subprocess with NUMBA_CACHE_DIR and the
    kernel back end ``backend``."""
    env = dict(os.environ, NUMBA_CACHE_DIR=cache, MPLBACKEND="Agg", GENEVAKIT_KERNELS=backend)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{cmd[:2]} failed:\n{proc.stderr}")
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, proc.stdout


def cli(cache: str, out: str, backend: str) -> tuple[float, float]:
    exe = str(Path(sys.executable).with_name("genevakit"))
    wall, cpu, _ = _run([exe, "simulate", str(DESIGN), "--no-plots", "--out", out], cache,
                        backend)
    return wall, cpu


def phases(cache: str, out: str, backend: str) -> list[tuple[str, float, float]]:
    _, _, stdout = _run([sys.executable, "-c", _PHASES, str(DESIGN), out], cache, backend)
    return [tuple(x) for x in json.loads(stdout.strip().splitlines()[-1])]


_BUILD = """
import sys
from pathlib import Path
from genevakit._aot_build import build
build(Path(sys.argv[1]))
"""


def build(cache: str, folder: str) -> tuple[float, float]:
    """(wall, CPU incl. the C compiler) of building the AOT module into ``folder``."""
    wall, cpu, _ = _run([sys.executable, "-c", _BUILD, folder], cache, "jit")
    return wall, cpu


def _print_phases(label: str, rows: list[tuple[str, float, float]]) -> None:
    print(f"  {label} phases (wall / CPU s):")
    for name, wall, cpu in rows:
        print(f"    {name:20s} {wall:7.3f} / {cpu:7.3f}")
    print(f"    {'sum':20s} {sum(r[1] for r in rows):7.3f} / {sum(r[2] for r in rows):7.3f}")


def main() -> None:
    from genevakit import _kernels

    print(f"load average {os.getloadavg()[0]:.2f}; AOT module: {_kernels.BACKEND} "
          f"({_kernels.REASON})")
    if _kernels.BACKEND != "aot":
        raise SystemExit("build the AOT module first: python -m genevakit._aot_build")
    with tempfile.TemporaryDirectory() as tmp:
        out = str(Path(tmp) / "out")
        os.makedirs(out)
        for backend in ("jit", "aot"):
            cache = str(Path(tmp) / f"{backend}-cli")
            cold = cli(cache, out, backend)
            warm = min(cli(cache, out, backend) for _ in range(REPEATS))
            print(f"  {backend} cli cold: {cold[0]:.2f} s wall, {cold[1]:.2f} s CPU")
            print(f"  {backend} cli warm: {warm[0]:.2f} s wall, {warm[1]:.2f} s CPU "
                  f"(best of {REPEATS})")
            cache = str(Path(tmp) / f"{backend}-phases")
            _print_phases(f"{backend} cold", phases(cache, out, backend))
            rows = [phases(cache, out, backend) for _ in range(REPEATS)]
            _print_phases(f"{backend} warm", min(rows, key=lambda r: sum(x[1] for x in r)))
        os.makedirs(Path(tmp) / "aot")
        wall, cpu = build(str(Path(tmp) / "build-cache"), str(Path(tmp) / "aot"))
        print(f"  AOT build (once, at install): {wall:.1f} s wall, {cpu:.1f} s CPU")


if __name__ == "__main__":
    main()

"""Build the ahead-of-time kernel module ``genevakit._aot_kernels`` (see :mod:`._kernels`).

``python -m genevakit._aot_build`` compiles the entry points of
:data:`genevakit._kernels.EXPORTS` -- the kernel modules' own functions, with everything they
call -- with ``numba.pycc`` into an extension module beside the package sources, for this
machine's CPU (the same code numba's JIT generates here, so both back ends give the same
numbers). The module stores :func:`genevakit._kernels.source_hash` of the sources it was
built from and :func:`genevakit._kernels.cpu_id` of the CPU it was built for. Nothing is
done when the module present is in use already (built from the current sources, here;
``--force`` rebuilds). ``make test``, ``make demo`` and ``make bench`` run this after the
install.
"""

from __future__ import annotations

import os
import sys

# the kernels must be numba dispatchers here, whatever module is already built
os.environ["GENEVAKIT_KERNELS"] = "jit"

import argparse  # noqa: E402
import importlib  # noqa: E402
import importlib.util  # noqa: E402
import subprocess  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

from genevakit import _kernels  # noqa: E402

_kernels.BUILDING_AOT = True  # before the kernel modules are imported

MODULE = "_aot_kernels"


def current() -> bool:
    """Whether the built module (if any) is from the current sources (fresh process: an
    imported extension module cannot be reloaded)."""
    probe = ("from genevakit import _kernels as k; print(k.BACKEND == 'aot')")
    env = {k: v for k, v in os.environ.items() if k != "GENEVAKIT_KERNELS"}
    out = subprocess.run([sys.executable, "-c", probe], env=env, capture_output=True,
                         text=True)
    return out.returncode == 0 and out.stdout.strip() == "True"


def build(output_dir: Path = _kernels._PACKAGE) -> Path:
    """Compile the module into ``output_dir``; returns its path."""
    if _kernels.BACKEND != "jit":  # pragma: no cover - the environment is set above
        raise RuntimeError("the build needs the JIT back end (GENEVAKIT_KERNELS=jit)")
    from llvmlite import binding
    from numba.core import codegen, types
    from numba.pycc import CC

    # this CPU and its features, as numba's JIT targets them (pycc would take the CPU model's
    # default features, which a virtual machine may not all offer)
    host_features = codegen.JITCPUCodegen._customize_tm_features
    codegen.AOTCPUCodegen._customize_tm_features = host_features  # type: ignore[method-assign,assignment]
    cc = CC(MODULE)
    cc.output_dir = str(output_dir)
    cc.target_cpu = binding.get_host_cpu_name()
    cc.verbose = False
    for module, kernels in _kernels.EXPORTS.items():
        mod = importlib.import_module(module)
        for name, spec in kernels.items():
            args = tuple(types.float64 if s == _kernels.F else
                         types.int64 if s == _kernels.I else
                         types.boolean if s == _kernels.B else _array(s) for s in spec)
            dispatcher = getattr(mod, name)
            n = dispatcher.py_func.__code__.co_argcount
            if n != len(spec):
                raise SystemExit(f"genevakit._kernels.EXPORTS[{module!r}][{name!r}] declares "
                                 f"{len(spec)} argument types, the kernel takes {n}: update "
                                 "the declaration")
            # the return type as numba's JIT infers it (pycc's own inference is stricter)
            sig = dispatcher.get_call_template(args, {})[0].cases[0]
            cc.export(_kernels.export_symbol(module, name), sig)(dispatcher.py_func)
    digest = _kernels.source_hash()
    cpu = _kernels.cpu_id()

    def source_hash() -> str:
        return digest

    def cpu_id() -> str:
        return cpu

    cc.export("source_hash", ())(source_hash)
    cc.export("cpu_id", ())(cpu_id)
    cc.compile()
    return output_dir / Path(cc.output_file).name


def _array(spec: str) -> object:
    from numba.core import types

    ndim = spec.count(":") - spec.count("::1")
    return types.Array(types.float64, ndim, "C" if spec.endswith("::1]") else "A")


def pycc_available() -> bool:
    """Whether the installed numba still has ``numba.pycc`` (deprecated by numba)."""
    return importlib.util.find_spec("numba.pycc") is not None


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m genevakit._aot_build",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--force", action="store_true", help="rebuild even if current")
    args = parser.parse_args(argv)
    if not args.force and current():
        print(f"genevakit.{MODULE} is current")
        return 0
    if not pycc_available():
        import numba

        print(f"numba {numba.__version__} has no numba.pycc: no AOT module, the kernels run on "
              "numba's JIT (see the README's Start-up)")
        return 0
    t0 = time.perf_counter()
    c0 = time.process_time()
    path = build()
    print(f"built {path} in {time.perf_counter() - t0:.1f} s "
          f"({time.process_time() - c0:.1f} s CPU, plus the C compiler's)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

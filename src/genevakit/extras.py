"""The optional parts of genevakit and the packages each needs (the extras of its install).

=========  ==================================  ==============================================
extra      packages (import names)             what needs them
=========  ==================================  ==============================================
``web``    plotly, starlette, uvicorn,         ``genevakit report``, ``genevakit serve``
           jinja2 (the report's templates)
``study``  pyarrow, distributed (Dask)         ``genevakit study`` (Dask for ``--workers`` > 1
                                               and ``--scheduler``)
``step``   OCP (cadquery-ocp)                  ``genevakit cad --step``
``all``    every package above but ``peer``'s
``peer``   exudyn                              ``benchmarks/bench_peer_exudyn.py`` (the same
                                               index motion in Exudyn); in ``test``, not
                                               ``all``
=========  ==================================  ==============================================

:func:`require` checks that packages can be found without importing them (a few
microseconds each), so a command says what is missing before it does any work.
"""

from __future__ import annotations

import importlib.util
from collections.abc import Iterable

from .errors import MissingExtraError

#: extra -> the import names of the packages it installs
EXTRAS: dict[str, tuple[str, ...]] = {
    "web": ("plotly", "starlette", "uvicorn", "jinja2"),
    "study": ("pyarrow", "distributed"),
    "step": ("OCP",),
    "peer": ("exudyn",),
}

#: the extras for the benchmarks, not parts of genevakit a user runs: left out of ``all``
BENCHMARK_EXTRAS = ("peer",)

#: import name -> the name of the distribution on PyPI, where the two differ
DISTRIBUTIONS = {"distributed": "dask[distributed]", "OCP": "cadquery-ocp"}


def missing(modules: Iterable[str]) -> list[str]:
    """The modules of ``modules`` that cannot be imported (not installed).

    Parameters
    ----------
    modules : iterable of str
        Top-level import names, e.g. ``("plotly", "pyarrow")``.

    Returns
    -------
    list of str
        The names that no installed package provides, in the given order.
    """
    absent = []
    for name in modules:
        try:
            found = importlib.util.find_spec(name) is not None
        except (ImportError, ValueError):  # a parent package is missing or a stub
            found = False
        if not found:
            absent.append(name)
    return absent


def require(extra: str, purpose: str, modules: Iterable[str] | None = None) -> None:
    """Raise :class:`~genevakit.errors.MissingExtraError` if a package of ``extra`` is
    missing.

    Parameters
    ----------
    extra : str
        The extra that installs the packages, a key of :data:`EXTRAS`.
    purpose : str
        What needs them, for the message (e.g. ``"genevakit report"``).
    modules : iterable of str, optional
        The import names needed; default every package of the extra.

    Raises
    ------
    MissingExtraError
        Naming the missing packages and the install command, e.g. ``genevakit report needs
        plotly, which the 'web' extra installs: pip install 'genevakit[web]'``.
    """
    if extra not in EXTRAS:
        raise KeyError(f"unknown extra {extra!r}; one of {', '.join(EXTRAS)}")
    absent = missing(EXTRAS[extra] if modules is None else modules)
    if absent:
        names = ", ".join(DISTRIBUTIONS.get(m, m) for m in absent)
        raise MissingExtraError(f"{purpose} needs {names}, which the {extra!r} extra installs: "
                                f"pip install 'genevakit[{extra}]'")

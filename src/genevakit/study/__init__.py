"""Design studies: sweeps, tolerance Monte Carlo and optimisation, on Dask.

- :mod:`.spec` -- the study file (TOML): base design, kind, grid / tolerances / bounds, limits
- :mod:`.evaluate` -- one design in, one flat record out (the adapter to the rest of
  genevakit)
- :mod:`.executor` -- plain loop, local Dask cluster or a running one; chunks of evaluations
- :mod:`.store` -- rows on disk as chunks finish (Parquet), resume
- :mod:`.sweep`, :mod:`.montecarlo`, :mod:`.optimize` -- the three kinds and their analysis
- :mod:`.runner` -- :func:`run_study` and :class:`StudyResult`
- :mod:`.plots` -- the figures of each kind (progress: :mod:`genevakit.progress`)

::

    from genevakit.study import run_study
    result = run_study("examples/study_sweep.toml", out="out/sweep", workers=2)
    df = result.to_frame()          # one row per evaluation (pandas)
"""

from .runner import StudyResult, run_study
from .spec import StudySpec, load_study, parse_study

__all__ = ["StudyResult", "StudySpec", "load_study", "parse_study", "run_study"]

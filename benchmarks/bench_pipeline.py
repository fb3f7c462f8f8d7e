"""Pipeline benchmarks: one new design end to end through :class:`genevakit.Geneva`.

"New" means a fresh Geneva each time (its caches empty): synthesis, motion program, the
wheel's J (default: the drawn outline's) and one index motion with its Table 2 metrics --
what one evaluation of a design study costs. Also: combined vs classic index motion, default
vs given J, the ``design`` command's work (synthesis, contours, all checks) and the drawing
checks. Best of repeats after a warm-up (shared machine: compare ratios within one run).

Run: ``make bench`` or ``.venv/bin/python benchmarks/bench_pipeline.py``.
"""

from __future__ import annotations

import tomllib
from pathlib import Path

from genevakit import Geneva

from timing import best_of, best_of_interleaved

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "paper_packinghouse.toml"


def main() -> None:
    keys = tomllib.loads(EXAMPLE.read_text())
    keys["synthesis"].pop("coefficients")
    given = dict(keys, dynamics={"wheel_inertia_kg_m2": 0.78})
    # a design study's choice: tolerance 1e-5, within 0.02 % on Table 2 (docs/guide/performance.md,
    # work-precision)
    study = dict(keys, dynamics={"tolerance": 1e-5})

    def one(kind: str, k: dict) -> None:
        g = Geneva(**k)
        _ = g.simulate(kind).metrics

    def design_work() -> None:
        g = Geneva(**keys)
        for kind in ("classic", "combined"):
            g.contours(kind)
            g.checks(kind)
        g.summary()

    # the runs whose ratios are targets in turn, round after round (fair ratios on a shared
    # machine), best of the rounds
    best = best_of_interleaved({
        "new": lambda: one("combined", keys), "comb": lambda: one("combined", given),
        "clas": lambda: one("classic", given), "clas_j": lambda: one("classic", keys),
        "j": lambda: Geneva(**keys).wheel_inertia("combined"),
        "prog": lambda: Geneva(**keys).program("combined"),
        "study": lambda: one("combined", study)}, 300)
    t_new, t_comb, t_clas, t_clas_j, t_j, t_prog, t_study = (
        best[k] for k in ("new", "comb", "clas", "clas_j", "j", "prog", "study"))
    t_design = best_of(design_work, 15)
    print("pipeline benchmarks (paper example, b = 92 mm; best of 300 interleaved rounds)")
    print(f"  new design end to end, combined, default J  {t_new * 1e3:8.2f} ms "
          f"({1 / t_new:.0f} per second)")
    print(f"  the same with J given                       {t_comb * 1e3:8.2f} ms "
          f"(default J / given J = {t_new / t_comb:.2f})")
    print(f"  classic, J given                            {t_clas * 1e3:8.2f} ms "
          f"(combined / classic = {t_comb / t_clas:.2f})")
    print(f"  classic, default J                          {t_clas_j * 1e3:8.2f} ms")
    print(f"  new design end to end at tolerance 1e-5     {t_study * 1e3:8.2f} ms "
          f"({1 / t_study:.0f} per second)")
    print(f"  Geneva() and the combined program           {t_prog * 1e3:8.2f} ms "
          f"(synthesis included)")
    print(f"  the wheel's J from its outline alone        {(t_j - t_prog) * 1e3:8.2f} ms "
          f"(a new Geneva's J {t_j * 1e3:.2f} ms, less the line above)")
    print(f"  design command work (both slots)            {t_design * 1e3:8.2f} ms")


if __name__ == "__main__":
    main()

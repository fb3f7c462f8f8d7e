"""Figures of the studies (Matplotlib figures; the caller saves them).

- sweep: metrics vs the first axis, classic dashed and combined solid, one line per value of
  the second axis; for two axes, heat maps of the combined / classic entry-spike ratio and of
  the combined entry spike;
- Monte Carlo: histograms with the limits and the yield, the rank-correlation sensitivities;
- optimize: convergence and the best design's motion.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from .. import plot_style as ps
from .spec import StudySpec
from .sweep import ratio_columns

if TYPE_CHECKING:
    import pandas as pd

    from .montecarlo import MonteCarloAnalysis
    from .optimize import OptimizeAnalysis

_LINE_METRICS = ("eps_a_deg_s2", "eps_c_deg_s2", "peak_abs_accel_deg_s2",
                 "entry_impact_speed_m_s", "eps2_max_rad_s2", "jerk_max_rad_s3")

#: Most cells of a heat map that carry their value (more would not fit at 8 pt).
MAX_CELL_NUMBERS = 120


def _name(spec: StudySpec) -> str | None:
    """The study's design name for the titles: its base design file's stem."""
    return spec.base_path.stem if spec.base_path is not None else None


def _figure(n: int, ncols: int = 3, size: tuple[float, float] = (4.2, 3.0)) -> tuple[Any, Any]:
    ncols = max(1, min(ncols, n))
    nrows = -(-n // ncols)
    fig = ps.new_figure(size[0] * ncols, size[1] * nrows)
    axes = fig.subplots(nrows, ncols, squeeze=False).ravel()
    for ax in axes[n:]:
        ax.set_visible(False)
    return fig, axes


def sweep_lines(spec: StudySpec, df: pd.DataFrame) -> Any:
    """Metrics vs the first axis; one colour per combination of the other axes.

    Parameters
    ----------
    spec : StudySpec
        The sweep study: its grid keys (the first is the x axis) and kinds.
    df : pandas.DataFrame
        The sweep's table, one row an evaluation.

    Returns
    -------
    matplotlib.figure.Figure
        One panel a metric, each in its own units, the classic slot dashed with squares,
        the combined solid with circles; the legend below the panels.
    """
    keys = spec.keys
    x_key, others = keys[0], list(keys[1:])
    metrics = [m for m in _LINE_METRICS if any(f"{k}_{m}" in df for k in spec.kinds)]
    ratios = ratio_columns(df)
    extra = ["ratio_eps_a"] if "ratio_eps_a" in ratios else []
    fig, axes = _figure(max(len(metrics) + len(extra), 1))
    if others:
        labels = df[others].astype(str).agg(", ".join, axis=1).to_numpy()
        groups = list(dict.fromkeys(labels))
    else:
        labels = np.full(len(df), "")
        groups = [""]
    group_name = ", ".join(ps.quantity_label(k) for k in others)
    x_all = df[x_key].to_numpy()
    for ax, m in zip(axes, metrics + extra, strict=False):
        for gi, g in enumerate(groups):
            sel = labels == g
            order = np.argsort(x_all[sel], kind="stable")
            x = x_all[sel][order]
            c = f"C{gi % 10}"
            if m in ratios:
                ax.plot(x, ratios[m][sel][order], "-o", ms=3, color=c)
                ax.set_ylabel(ps.axis_label("|combined| / |classic| eps_a", "-"))
                continue
            for kind, style in (("combined", "-o"), ("classic", "--s")):
                col = f"{kind}_{m}"
                if col in df:
                    ax.plot(x, df[col].to_numpy()[sel][order], style, ms=3, color=c)
            ax.set_ylabel(ps.quantity_label(m))
        ax.set_xlabel(ps.quantity_label(x_key))
        ps.style_axes(ax)
    if len(metrics) + len(extra):
        from matplotlib.lines import Line2D

        handles = [Line2D([], [], color="0.2", ls="-", marker="o", ms=3),
                   Line2D([], [], color="0.2", ls="--", marker="s", ms=3)]
        texts = ["combined slot", "classic slot"]
        if others:
            handles += [Line2D([], [], color=f"C{gi % 10}", lw=2.0) for gi in range(len(groups))]
            texts += [f"{group_name} = {g}" for g in groups]
        ps.legend(fig, where="below", ncols=min(5, len(texts)), handles=handles, labels=texts)
    ps.suptitle(fig, ps.title(f"sweep: combined solid, classic dashed ({len(df)} points)",
                              _name(spec)))
    return fig


def _cell_text(v: float) -> str:
    return f"{v:.0f}" if abs(v) >= 100 else f"{v:.3g}" if abs(v) >= 10 else f"{v:.2f}"


def sweep_heatmaps(spec: StudySpec, df: pd.DataFrame) -> Any:
    """Heat maps over a two-axis sweep: the eps_a ratio, each slot's eps_a, the impact-speed ratio.

    Up to four maps (then eps2_max per slot [rad/s²]); the second axis across, the first up.
    The axes are labelled with the keys' words and units; each cell carries its value at
    8 pt, in black or white by the cell's colour, up to :data:`MAX_CELL_NUMBERS` cells (the
    colour bar alone beyond).

    Parameters
    ----------
    spec : StudySpec
        The sweep study (two grid axes).
    df : pandas.DataFrame
        Its table, one row per grid point.

    Returns
    -------
    matplotlib.figure.Figure
        The figure (eps_a in deg/s², ratios ``|combined| / |classic|``).
    """
    kx, ky = spec.keys[1], spec.keys[0]
    maps: list[tuple[str, str, np.ndarray]] = []
    ratios = ratio_columns(df)
    if "ratio_eps_a" in ratios:
        maps.append(("entry spike |eps_a|, combined / classic", "-", ratios["ratio_eps_a"]))
    for kind in ("combined", "classic"):
        if f"{kind}_eps_a_deg_s2" in df:
            maps.append((f"{kind} slot: entry spike eps_a", "deg/s^2",
                         df[f"{kind}_eps_a_deg_s2"].to_numpy(float)))
    if "ratio_entry_impact_speed" in ratios:
        maps.append(("entry impact speed, combined / classic", "-",
                     ratios["ratio_entry_impact_speed"]))
    for kind in spec.kinds:
        if len(maps) < 4 and f"{kind}_eps2_max_rad_s2" in df:
            maps.append((f"{kind} slot: eps2_max", "rad/s^2",
                         df[f"{kind}_eps2_max_rad_s2"].to_numpy(float)))
    maps = maps[:4]
    xs = np.array(sorted(df[kx].unique()), dtype=float)
    ys = np.array(sorted(df[ky].unique()), dtype=float)
    # wide enough for the cell numbers: about 0.45 in a column, 5 in a map at least
    width = max(5.0, 1.8 + 0.45 * len(xs))
    fig, axes = _figure(max(len(maps), 1), ncols=2, size=(width, max(3.8, 1.6 + 0.3 * len(ys))))
    xi = np.searchsorted(xs, df[kx].to_numpy(float))
    yi = np.searchsorted(ys, df[ky].to_numpy(float))
    for ax, (what, unit, values) in zip(axes, maps, strict=False):
        z = np.full((len(ys), len(xs)), np.nan)
        z[yi, xi] = values
        im = ax.imshow(z, origin="lower", aspect="auto", cmap="viridis",
                       extent=(-0.5, len(xs) - 0.5, -0.5, len(ys) - 0.5))
        ps.annotate_cells(ax, im, z, _cell_text, max_cells=MAX_CELL_NUMBERS)
        ax.set_xticks(range(len(xs)), [f"{v:g}" for v in xs])
        ax.set_yticks(range(len(ys)), [f"{v:g}" for v in ys])
        ax.set_xlabel(ps.quantity_label(kx))
        ax.set_ylabel(ps.quantity_label(ky))
        ax.set_title(what)
        ps.style_axes(ax, grid=False)
        bar = fig.colorbar(im, ax=ax, shrink=0.9)
        bar.set_label(ps.axis_label(what.split(": ")[-1], unit), fontsize=ps.TEXT_PT)
        bar.ax.tick_params(labelsize=ps.TEXT_PT)
    ps.suptitle(fig, ps.title(f"sweep over {ps.quantity_label(ky)} and "
                              f"{ps.quantity_label(kx)}", _name(spec)))
    return fig


def mc_histograms(spec: StudySpec, df: pd.DataFrame, analysis: MonteCarloAnalysis) -> Any:
    """Histograms of the limited and headline metrics of a Monte Carlo study, at most six.

    Parameters
    ----------
    spec : StudySpec
        The Monte Carlo study; its limits are drawn as vertical lines with their pass fraction.
    df : pandas.DataFrame
        Its table, one row per sample.
    analysis : MonteCarloAnalysis
        Its analysis (the metrics, the yield in the title).

    Returns
    -------
    matplotlib.figure.Figure
        The figure, each metric in its own units.
    """
    ok = (df["status"] == "ok").to_numpy()
    cols = [lim.column for lim in spec.limits]
    cols += [m for m in analysis.percentiles.index
             if m not in cols and any(m.endswith(s) for s in (
                 "eps_a_deg_s2", "far_flank_clearance_mm", "peak_abs_accel_deg_s2",
                 "entry_impact_speed_m_s", "eps_c_deg_s2"))]
    cols = [c for c in cols if c in df][:6]
    fig, axes = _figure(max(len(cols), 1), size=(4.4, 3.2))
    for ax, c in zip(axes, cols, strict=False):
        x = df.loc[ok, c].to_numpy(float)
        x = x[np.isfinite(x)]
        ax.hist(x, bins=min(50, max(10, x.size // 20)), color="C0", alpha=0.8)
        for lim in spec.limits:
            if lim.column == c:
                for v in ((lim.value, -lim.value) if lim.absolute else (lim.value,)):
                    ax.axvline(v, color="C3", lw=1.5)
                frac = float(lim.holds(df[c].to_numpy(float)).mean())
                ax.set_title(f"{lim.text}: {100 * frac:.1f} % pass")
        if c.endswith("_clearance_mm") and not any(lim.column == c for lim in spec.limits):
            ax.set_title(f"gap >= 0 (no interference): {100 * float((x >= 0).mean()):.1f} %")
        ax.set_xlabel(ps.quantity_label(c))
        ax.set_ylabel(ps.axis_label("samples", "-"))
        ps.style_axes(ax)
        ax.title.set_fontsize(ps.SMALL_PT)
    lo, hi = analysis.yield_interval
    ps.suptitle(fig, ps.title(f"Monte Carlo, {analysis.samples} samples: yield "
                              f"{100 * analysis.yield_fraction:.1f} % (95 % "
                              f"{100 * lo:.1f}..{100 * hi:.1f})", _name(spec)))
    return fig


def mc_sensitivity(spec: StudySpec, analysis: MonteCarloAnalysis) -> Any:
    """Spearman rank correlation of the headline metrics with each tolerance, as a colour map.

    Parameters
    ----------
    spec : StudySpec
        The Monte Carlo study.
    analysis : MonteCarloAnalysis
        Its analysis (:attr:`~.montecarlo.MonteCarloAnalysis.spearman`).

    Returns
    -------
    matplotlib.figure.Figure
        The figure (correlations in [-1, 1]), each cell's value in black or white by its
        colour.
    """
    rho = analysis.spearman
    rows = [m for m in rho.index if np.isfinite(rho.loc[m].to_numpy(float)).any()
            and any(m.endswith(s) for s in (
                "eps_a_deg_s2", "eps_b_deg_s2", "eps_c_deg_s2", "eps_d_deg_s2",
                "peak_abs_accel_deg_s2", "entry_impact_speed_m_s", "eps2_max_rad_s2",
                "far_flank_clearance_mm", "own_flank_clearance_mm",
                "pressure_angle_deg", "peak_contact_force_N"))]
    fig = ps.new_figure(3.5 + 1.5 * len(rho.columns), 1.8 + 0.34 * max(len(rows), 1))
    ax = fig.subplots()
    z = rho.loc[rows].to_numpy(float) if rows else np.zeros((1, len(rho.columns)))
    im = ax.imshow(z, cmap="coolwarm", vmin=-1, vmax=1, aspect="auto")
    ps.annotate_cells(ax, im, z, lambda v: f"{v:+.2f}", max_cells=10_000)
    ax.set_xticks(range(len(rho.columns)), [ps.quantity_label(c) for c in rho.columns],
                  rotation=20, ha="right")
    ax.set_yticks(range(len(rows)), [ps.quantity_label(r) for r in rows])
    ax.set_title("Spearman rank correlation: metric vs tolerance")
    ps.style_axes(ax, grid=False)
    ax.tick_params(labelsize=ps.SMALL_PT)
    bar = fig.colorbar(im, ax=ax)
    bar.set_label(ps.axis_label("rank correlation", "-"), fontsize=ps.TEXT_PT)
    bar.ax.tick_params(labelsize=ps.TEXT_PT)
    ps.suptitle(fig, ps.title("tolerance sensitivity", _name(spec)))
    return fig


def opt_convergence(spec: StudySpec, analysis: OptimizeAnalysis) -> Any:
    """Best feasible objective and the best design's keys against the evaluations so far.

    Parameters
    ----------
    spec : StudySpec
        The optimisation study (its bounds set the keys' axes).
    analysis : OptimizeAnalysis
        Its analysis (the convergence history).

    Returns
    -------
    matplotlib.figure.Figure
        The figure, in the objective's and the keys' units.
    """
    fig, axes = _figure(1 + len(spec.bounds), ncols=2, size=(4.6, 3.2))
    h = analysis.history
    feas = h["feasible"].to_numpy(bool)
    axes[0].plot(h["evaluations"], np.where(feas, h["best_value"], np.nan), "-o", ms=3)
    axes[0].set_xlabel(ps.axis_label("evaluations", "-"))
    axes[0].set_ylabel(f"best feasible {ps.quantity_label(analysis.objective)}")
    ps.style_axes(axes[0])
    for ax, b in zip(axes[1:], spec.bounds, strict=False):
        ax.plot(h["evaluations"], h[b.key], "-o", ms=3, color="C1")
        ax.set_ylim(b.low, b.high)
        ax.set_xlabel(ps.axis_label("evaluations", "-"))
        ax.set_ylabel(f"best {ps.quantity_label(b.key)}")
        ps.style_axes(ax)
    ps.suptitle(fig, ps.title(f"differential evolution: {analysis.sense} "
                              f"{analysis.objective}", _name(spec)))
    return fig


def opt_motion(spec: StudySpec, analysis: OptimizeAnalysis,
               motions: dict[str, dict[str, np.ndarray]]) -> Any:
    """Wheel acceleration of the best design against the crank angle, nominal and simulated.

    Parameters
    ----------
    spec : StudySpec
        The optimisation study.
    analysis : OptimizeAnalysis
        Its analysis (the best changes, in the title).
    motions : dict
        Per slot kind, :func:`.evaluate.motion` of the best design (deg, deg/s^2).

    Returns
    -------
    matplotlib.figure.Figure
        The figure (crank angle in deg, eps2 in deg/s²): per slot one hue, the motion
        program light and wide, the simulated motion with clearance dark and thin.
    """
    fig, axes = _figure(1, ncols=1, size=(8.0, 4.0))
    ax = axes[0]
    for kind, colour in zip(motions, ps.series_colours(list(motions)), strict=True):
        m = motions[kind]
        ax.plot(m["crank_angle_deg"], m["eps2_deg_s2"], label=f"{kind}, motion program",
                **ps.model_style(colour, "kinetostatic"))
        if "sim_eps2_deg_s2" in m:
            ax.plot(m["sim_crank_angle_deg"], m["sim_eps2_deg_s2"],
                    label=f"{kind}, with clearance", **ps.model_style(colour, "dynamic"))
    ch = ", ".join(f"{k} = {v:.4g}" if isinstance(v, float) else f"{k} = {v}"
                   for k, v in analysis.best_changes.items())
    ax.set_title(f"best design: {ch}")
    ax.set_xlabel(ps.axis_label("crank angle alpha", "deg"))
    ax.set_ylabel(ps.axis_label("wheel acceleration eps2", "deg/s^2"))
    ps.style_axes(ax)
    ps.legend(ax)
    ps.suptitle(fig, ps.title("optimised design: wheel acceleration", _name(spec)))
    return fig


def write_figures(spec: StudySpec, df: pd.DataFrame, analysis: Any, out: Path) -> list[Path]:
    """Save the figures of a finished study (its kind's) into ``out``; returns the files.

    Parameters
    ----------
    spec : StudySpec
        The study; its ``kind`` ("sweep", "montecarlo", "optimize") chooses the figures.
    df : pandas.DataFrame
        The study's table, one row an evaluation.
    analysis : SweepAnalysis or MonteCarloAnalysis or OptimizeAnalysis
        The analysis of the study's kind.
    out : pathlib.Path
        The directory the PNG files are written into.

    Returns
    -------
    list of pathlib.Path
        The files written.
    """
    from ..io import save_figure

    if spec.kind == "sweep":
        files = [save_figure(sweep_lines(spec, df), out / "sweep_lines.png", dpi=ps.DPI)]
        if len(spec.grid) == 2:
            files.append(save_figure(sweep_heatmaps(spec, df), out / "sweep_heatmap.png",
                                     dpi=ps.DPI))
        return files
    if spec.kind == "montecarlo":
        return [save_figure(mc_histograms(spec, df, analysis), out / "mc_histograms.png",
                            dpi=ps.DPI),
                save_figure(mc_sensitivity(spec, analysis), out / "mc_sensitivity.png",
                            dpi=ps.DPI)]
    from . import evaluate as ev

    files = [save_figure(opt_convergence(spec, analysis), out / "opt_convergence.png",
                         dpi=ps.DPI)]
    if analysis.best_design:
        motions = {k: ev.motion(spec.base, analysis.best_changes, k,
                                dynamics="dynamics" in spec.compute) for k in spec.kinds}
        files.append(save_figure(opt_motion(spec, analysis, motions),
                                 out / "opt_best_motion.png", dpi=ps.DPI))
    return files

"""
Dynamics with clearance: Table 2
================================

With a clearance e between the pin and the slot the wheel is not driven from the first
instant: the pin crosses the gap in free flight and strikes the flank, at entry, at the
reversal (where the load changes flank, alpha = 0) and again at exit. The paper's Table 2
measures four accelerations of the wheel during one index motion [deg/s^2]:

- eps_a, the peak at entry (the entry impact),
- eps_b, the peak at exit,
- eps_c, the peak at the reversal (the flank switch),
- eps_d, the largest value on the smooth part between the impacts,

for the classic (radial) slot and the new (combined) contour, from MSC Adams. genevakit
simulates the same index motion (impact contact, Coulomb friction, the exact slot contour,
Dormand-Prince with dense output) and computes the same metrics
(:mod:`genevakit.dynamics.metrics`).
"""

# %%
# The paper's design, as printed
# ------------------------------
# ``examples/paper_packinghouse.toml``: z = 10, a = 300 mm, r = 12 mm, e = 0.1 mm, 30 rpm, and
# the paper's rounded crank radius b = 92 mm. The paper gives no wheel inertia; genevakit takes
# that of the drawn wheel (20 mm steel).

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from genevakit import Geneva
from genevakit.dynamics.metrics import PAPER_TABLE2
from genevakit.dynamics.plots import plot_comparison


def repository_file(name: str) -> Path:
    """A design file of the repository's examples/ folder."""
    for folder in (Path.cwd(), *Path.cwd().parents):
        if (folder / "examples" / name).is_file():
            return folder / "examples" / name
    raise FileNotFoundError(name)


g = Geneva.from_file(repository_file("paper_packinghouse.toml"))
runs = {kind: g.simulate(kind) for kind in ("classic", "combined")}
for run in runs.values():
    print(run)
print(g.wheel_inertia().origin)

# %%
# Table 2, ours beside the paper's. Our sign convention: positive accelerates the wheel; the
# paper prints the opposite sign.

KEYS = ("eps_a", "eps_b", "eps_c", "eps_d")
ours = {kind: {k: getattr(run.metrics, f"{k}_deg_s2") for k in KEYS}
        for kind, run in runs.items()}
print(f"{'[deg/s^2]':8s} {'classic':>9s} {'combined':>9s} {'ratio':>6s}   "
      f"{'paper: classic':>14s} {'new':>6s} {'ratio':>6s}")
for k in KEYS:
    c, n = ours["classic"][k], ours["combined"][k]
    pc, pn = PAPER_TABLE2["classic"][k], PAPER_TABLE2["combined"][k]
    print(f"{k:8s} {c:9.1f} {n:9.1f} {abs(n / c):6.2f}   {pc:14.0f} {pn:6.0f} {abs(pn / pc):6.2f}")

# %%
# Every metric is defined and of the size the motion program predicts (its peak is
# 4.5-5 rad/s^2 = 260-290 deg/s^2 without clearance; the impacts are a few times that).

for kind in ("classic", "combined"):
    values = np.array(list(ours[kind].values()))
    assert np.all(np.isfinite(values)), (kind, values)
    assert np.all(np.abs(values) > 100.0) and np.all(np.abs(values) < 5000.0), (kind, values)
    assert runs[kind].metrics.impact_count >= 2
# the combined contour lowers the entry spike, as the paper says -- though by less
assert abs(ours["combined"]["eps_a"]) < 0.9 * abs(ours["classic"]["eps_a"])
# the reversal happens in the straight part of the slot, the same for both contours
assert abs(ours["combined"]["eps_c"] / ours["classic"]["eps_c"] - 1.0) < 0.05

# %%
# What this says about the paper's claims: the combined contour lowers the entry spike, by
# about a quarter at e = 0.1 mm rather than the paper's three quarters; the reversal spike is
# the same for both contours (the middle of the slot is the same straight section), and the
# smooth peak eps_d is higher with the combined contour, as its kinematics predict. The
# absolute values depend on the wheel's inertia, which the paper does not give: only the
# ratios compare.
#
# The wheel's acceleration and the contact force over the index motion, the paper's Fig. 3/4
# (the library's figure, :func:`genevakit.dynamics.plots.plot_comparison`, against the crank
# angle; light and wide: the motion programs without clearance):

fig = plt.figure(plot_comparison(runs))

# %%
# Where the windows lie: the events the metrics are anchored at, in degrees of crank.

for kind, run in runs.items():
    m = run.metrics
    print(f"{kind:9s} first contact {m.first_contact_deg:7.2f} deg, flank switch "
          f"{m.flank_switch_deg:6.2f} deg, last contact {m.last_contact_deg:6.2f} deg; "
          f"entry impact {1e3 * m.entry_impact_speed_m_s:6.2f} mm/s, reversal "
          f"{1e3 * m.reversal_impact_speed_m_s:6.2f} mm/s; {m.impact_count} impacts")

# %%
# The clearance
# -------------
# The advantage of the combined contour grows as the clearance shrinks: with less gap to cross
# the pin strikes more slowly, and the combined slot's zero entry acceleration matters more.
# ``replace`` makes a new design with one key changed (each run takes a few milliseconds).

clearances = [0.2, 0.1, 0.05, 0.02]  # at 0.01 mm the default contact stiffness is too soft
ratios = {"eps_a": [], "entry impact speed": []}
for e in clearances:
    ge = g.replace(clearance_mm=e)
    c, n = ge.simulate("classic").metrics, ge.simulate("combined").metrics
    ratios["eps_a"].append(abs(n.eps_a_deg_s2 / c.eps_a_deg_s2))
    ratios["entry impact speed"].append(n.entry_impact_speed_m_s / c.entry_impact_speed_m_s)
    print(f"e = {e:5.2f} mm: eps_a classic {c.eps_a_deg_s2:7.1f}, combined {n.eps_a_deg_s2:7.1f}"
          f" deg/s^2; entry impact speed ratio {ratios['entry impact speed'][-1]:.2f}")

fig, ax = plt.subplots(figsize=(7, 4), layout="constrained")
for label, values in ratios.items():
    ax.plot(clearances, values, marker="o", label=label)
ax.axhline(abs(PAPER_TABLE2["combined"]["eps_a"] / PAPER_TABLE2["classic"]["eps_a"]),
           color="gray", ls=":", label="paper's eps_a ratio (e = 0.1 mm)")
ax.set_xscale("log")
ax.set_xlabel("clearance e [mm]")
ax.set_ylabel("combined / classic")
ax.set_ylim(0, 1.1)
ax.legend(fontsize="small")
ax.set_title("Entry: combined contour against the classic slot")

assert ratios["entry impact speed"][-1] < ratios["entry impact speed"][0]

# %%
# The accuracy of a run
# ---------------------
# The solver's relative tolerance (``[dynamics] tolerance``, default 1e-6) against a run at
# 1e-9: the metrics agree within a fraction of a per mille.

tight = g.simulate("combined", tolerance=1e-9).metrics
for k in KEYS:
    default, ref = ours["combined"][k], getattr(tight, f"{k}_deg_s2")
    print(f"{k}: {default:9.3f} at 1e-6, {ref:9.3f} at 1e-9, "
          f"relative difference {abs(default / ref - 1):.1e}")
    assert abs(default / ref - 1) < 1e-3

"""Which files of the package hold compiled kernels (read by the AOT build's source hash and
by the JIT's disk-cache locators; no numba import)."""

#: The modules that hold numba kernels (relative to the package).
KERNEL_MODULES = ("classic.py", "pin_path.py", "distance.py", "flank.py", "topology.py",
                  "dynamics/contact.py", "dynamics/friction.py", "dynamics/model.py",
                  "dynamics/nominal.py", "dynamics/solver.py", "dynamics/dense.py",
                  "dynamics/series.py", "dynamics/metrics_pass.py")

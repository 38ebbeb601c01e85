#!/usr/bin/python3
"""Draw the Lees-Edwards shear cell's run (examples/shear/cell.yaml): the mean velocity profile
over the second half of the run against the imposed u = rate (y - middle), and the effective
friction mu = -(sxy + kxy) / (syy + kyy) with the pressure over time (energy.csv).
Usage: plot.py [RUN_DIR (default out/shear)] [PNG (default docs/img/shear_cell.png)]"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

run = sys.argv[1] if len(sys.argv) > 1 else "out/shear"
png = sys.argv[2] if len(sys.argv) > 2 else "docs/img/shear_cell.png"
rate, lo, hi = 20.0, 0.0, 0.021  # as in cell.yaml
e = np.genfromtxt(f"{run}/energy.csv", delimiter=",", names=True)
tr = np.genfromtxt(f"{run}/trajectory.csv", delimiter=",", names=True)
late = tr[tr["t"] >= 0.5 * tr["t"].max()]
bins = np.linspace(lo, hi, 11)
mid = 0.5 * (bins[1:] + bins[:-1])
which = np.digitize(late["y"], bins) - 1
u = np.array([late["vx"][which == b].mean() for b in range(len(mid))])
slope = np.polyfit(late["y"], late["vx"], 1)[0]
pressure = (e["syy"] + e["kyy"])
mu = -(e["sxy"] + e["kxy"]) / pressure
steady = e["t"] >= 0.5 * e["t"].max()
fig, ax = plt.subplots(1, 2, figsize=(10, 4))
ax[0].plot(u, mid * 1e3, "o", label=f"measured (slope {slope:.2f}/s)")
ax[0].plot(rate * (mid - 0.5 * (lo + hi)), mid * 1e3, "-", label=f"imposed ({rate:g}/s)")
ax[0].set_xlabel("mean $v_x$ (m/s)")
ax[0].set_ylabel("y (mm)")
ax[0].legend()
ax[0].set_title("velocity profile, second half of the run")
ax[1].plot(e["t"], mu, label=r"$\mu = -\sigma_{xy}/\sigma_{yy}$")
ax[1].axhline(mu[steady].mean(), color="gray", ls="--", label=f"mean {mu[steady].mean():.3f}")
ax[1].set_xlabel("t (s)")
ax[1].set_ylabel("effective friction")
ax2 = ax[1].twinx()
ax2.plot(e["t"], pressure, color="C1", alpha=0.6)
ax2.set_ylabel("pressure $\\sigma_{yy}$ (Pa)", color="C1")
ax[1].legend(loc="upper right")
ax[1].set_title("stress ratio (contact + kinetic)")
fig.tight_layout()
fig.savefig(png, dpi=110)
print(f"profile slope {slope:.3f}/s (imposed {rate}); mu {mu[steady].mean():.3f} +- {mu[steady].std():.3f}; "
      f"pressure {pressure[steady].mean():.3g} Pa; kinetic share of sxy "
      f"{np.mean(e['kxy'][steady]) / np.mean((e['sxy'] + e['kxy'])[steady]):.2f}; wrote {png}")

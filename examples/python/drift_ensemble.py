#!/usr/bin/python3
"""A vehicle crossing a vortex field, in an ensemble of current members.

Every member is the layered vortex field with forecast noise under its own
seed; a kinematic vehicle holds 1 m/s through the water towards a goal 2 km
east, while passive drifters released beside it go where the water takes
them. The run is on a Dask LocalCluster (or on the scheduler named by
--scheduler), and the figure shows the tracks and the spread against time.

    PYTHONPATH=build/python examples/python/drift_ensemble.py --out drift.png
"""

import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from dask.distributed import Client, LocalCluster  # noqa: E402

import undertow.ensemble as ue  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--members", type=int, default=32, help="ensemble members (default 32)")
    ap.add_argument("--hours", type=float, default=1.0, help="length of the run (default 1 h)")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")
    ap.add_argument("--scheduler", help="address of a running dask scheduler, instead of a LocalCluster")
    ap.add_argument("--out", default="drift_ensemble.png", help="figure (PNG)")
    ap.add_argument("--json", action="store_true", help="print the statistics as JSON")
    a = ap.parse_args()
    if a.members < 2 or not 0 < a.hours <= 48:
        ap.error("--members must be >= 2 and --hours in (0, 48]")

    config = {"noise": {"enabled": True, "growth_per_step": 0.05}}
    goal = [2000.0, 0.0, -10.0]
    vehicle = {"speed": 1.0, "goal": goal}
    dt = 30.0
    steps = int(round(a.hours * 3600 / dt))
    if a.scheduler:
        client = Client(a.scheduler)
    else:
        client = Client(LocalCluster(n_workers=a.workers, threads_per_worker=1, dashboard_address=None))
    with client:
        auv = ue.drift(client, "vortex", config, [[0.0, 0.0, -10.0]], members=a.members, dt=dt, steps=steps,
                       vehicle=vehicle)
        drifters = ue.drift(client, "vortex", config, [[0.0, 0.0, -10.0]], members=a.members, dt=dt, steps=steps)
    auv_stats = ue.statistics(auv, goal=goal, radius=50.0)
    drift_stats = ue.statistics(drifters)

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 5))
    for m in range(a.members):
        ax.plot(*auv.position.values[m, :, 0, :2].T, color="tab:blue", lw=0.6, alpha=0.6)
        ax.plot(*drifters.position.values[m, :, 0, :2].T, color="tab:orange", lw=0.6, alpha=0.6)
    ax.plot(*goal[:2], "k*", ms=12)
    ax.plot([], [], color="tab:blue", label="vehicle, 1 m/s towards the goal")
    ax.plot([], [], color="tab:orange", label="passive drifter")
    ax.plot([], [], "k*", label="goal")
    ax.set(xlabel="east (m)", ylabel="north (m)", title=f"{a.members} members of the vortex field, 10 m deep",
           aspect="equal")
    ax.legend(loc="best", fontsize=8)
    minutes = auv.time.values / 60
    bx.plot(minutes, auv_stats.spread.values[:, 0], color="tab:blue", label="vehicle")
    bx.plot(minutes, drift_stats.spread.values[:, 0], color="tab:orange", label="drifter")
    bx.set(xlabel="time (min)", ylabel="spread: RMS distance from the ensemble mean (m)",
           title=f"P(vehicle within 50 m of the goal) = {float(auv_stats.arrival_probability[0]):.2f}")
    bx.legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    summary = {"members": a.members, "hours": a.hours, "figure": a.out,
               "vehicle_arrival_probability": float(auv_stats.arrival_probability[0]),
               "final_spread_m": {"vehicle": float(auv_stats.spread.values[-1, 0]),
                                  "drifter": float(drift_stats.spread.values[-1, 0])}}
    print(json.dumps(summary, indent=2) if a.json else
          f"wrote {a.out}: vehicle arrival probability {summary['vehicle_arrival_probability']:.2f}, "
          f"final spread {summary['final_spread_m']['vehicle']:.0f} m (vehicle), "
          f"{summary['final_spread_m']['drifter']:.0f} m (drifter)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

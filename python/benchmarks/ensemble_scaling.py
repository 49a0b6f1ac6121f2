#!/usr/bin/python3
"""Scaling of a drift ensemble on Dask: the same ensemble on 1 and 2 worker
processes of a LocalCluster (best of --repeats each, measured in this run),
against the machine's own ceiling for two processes (the same members run by
two plain processes, no Dask, against one), the 1-worker run again with the
client, scheduler and worker confined to one core (strong scaling: the cores
doubled), and the scheduler's overhead per
task (no-op tasks on one worker).

    PYTHONPATH=build/python python/benchmarks/ensemble_scaling.py [--json]
"""

import argparse
import json
import multiprocessing
import os
import sys
import time

import dask
import numpy as np
from dask.distributed import Client, LocalCluster

import undertow.ensemble as ue


def _noop(x):
    return x


def timed_drift(workers, members, steps, repeats, cores=None):
    """Best time of the ensemble on `workers` worker processes; with cores,
    the client, scheduler and workers are confined to that many cores."""
    everything = os.sched_getaffinity(0)
    if cores:
        os.sched_setaffinity(0, sorted(everything)[:cores])  # inherited by the worker processes
    try:
        return _timed_drift(workers, members, steps, repeats)
    finally:
        os.sched_setaffinity(0, everything)


def _timed_drift(workers, members, steps, repeats):
    starts = np.array(STARTS)
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        ue.drift(client, "vortex", {}, starts, members=workers, steps=5, members_per_task=1)  # warm the workers
        best, result = float("inf"), None
        for r in range(repeats):
            # New seeds in every repeat: each run makes its models, as a real
            # ensemble does (a worker keeps its 16 latest models, which would
            # favour the run with more workers).
            configs = ue.member_configs({"noise": {"enabled": True}}, members, first_seed=1 + 1000 * r)
            begin = time.perf_counter()
            result = ue.drift(client, "vortex", None, starts, configs=configs, steps=steps, members_per_task=2)
            best = min(best, time.perf_counter() - begin)
        tasks = len(range(0, members, 2))
        return best, tasks, result


STARTS = [[0.0, 0.0, -5.0], [100.0, 0.0, -5.0], [0.0, 100.0, -30.0], [-100.0, -100.0, -60.0]]


def _plain(args):
    configs, steps = args
    begin = time.perf_counter()
    ue.run_members("vortex", configs, STARTS, 0.0, 60.0, steps)
    return time.perf_counter() - begin


def two_process_ceiling(members, steps, repeats):
    """Speed-up of two plain processes over one on the same members: what
    this machine gives two busy processes, the most Dask could reach."""
    best1, best2 = float("inf"), float("inf")
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        pool.map(_plain, [(ue.member_configs({}, 1), 5)] * 2)
        for r in range(repeats):
            configs = ue.member_configs({"noise": {"enabled": True}}, members, first_seed=1 + 1000 * r)
            begin = time.perf_counter()
            pool.map(_plain, [(configs, steps)], chunksize=1)
            best1 = min(best1, time.perf_counter() - begin)
            begin = time.perf_counter()
            pool.map(_plain, [(configs[: members // 2], steps), (configs[members // 2 :], steps)], chunksize=1)
            best2 = min(best2, time.perf_counter() - begin)
    return best1 / best2


def scheduler_overhead(tasks):
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        client.gather(client.map(_noop, range(100), pure=False))
        begin = time.perf_counter()
        client.gather(client.map(_noop, range(tasks), pure=False))
        return (time.perf_counter() - begin) / tasks


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--members", type=int, default=32)
    ap.add_argument("--steps", type=int, default=400)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--json", action="store_true", help="print JSON")
    a = ap.parse_args()
    # The workers' statistical profiler samples every task's Python stack each
    # 10 ms; on two cores it takes time from the work (docs/ensembles.md).
    dask.config.set({"distributed.worker.profile.enabled": False})
    one, tasks, r1 = timed_drift(1, a.members, a.steps, a.repeats)
    one_core, _, _ = timed_drift(1, a.members, a.steps, a.repeats, cores=1)
    two, _, r2 = timed_drift(2, a.members, a.steps, a.repeats)
    ceiling = two_process_ceiling(a.members, a.steps, a.repeats)
    overhead = scheduler_overhead(2000)
    out = {
        "members": a.members, "steps": a.steps, "tasks": tasks,
        "seconds_1_worker": one, "seconds_2_workers": two, "speedup_2_workers": one / two,
        "seconds_1_worker_on_1_core": one_core, "speedup_2_cores_over_1": one_core / two,
        "speedup_2_plain_processes": ceiling, "efficiency_vs_plain_processes": one / two / ceiling,
        "seconds_per_task_1_worker": one / tasks, "scheduler_overhead_s_per_task": overhead,
        "same_bits": bool(np.array_equal(r1.position.values, r2.position.values)),
    }
    if a.json:
        print(json.dumps(out, indent=2))
    else:
        print(f"{a.members} members x {a.steps} steps in {tasks} tasks: 1 worker {one:.2f} s, 2 workers {two:.2f} s, "
              f"speed-up {one / two:.2f} (two plain processes: {ceiling:.2f}); 1 worker with everything on one core "
              f"{one_core:.2f} s, 2 workers on 2 cores {one_core / two:.2f} x that; a task takes {one / tasks * 1e3:.0f} ms, the scheduler adds "
              f"{overhead * 1e3:.2f} ms per task; same bits: {out['same_bits']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Ensembles on Dask: drifters or vehicles through many members of a current
field, and wave-load databases over a grid of conditions.

One engine for any size: the functions take a dask.distributed Client (one
process, a LocalCluster, or a scheduler and workers on other machines) and
send each task plain data: the plugin's name, the member configurations as
JSON text, the start points. Each worker process keeps one loaded plugin per
name and its most recent models, so a plugin is loaded once per worker. A
member's randomness comes from its configuration (its seeds), never from the
worker, so the result is the same bits for any worker count, chunking or
order of completion, and a task rerun after a worker dies gives the same
answer (docs/ensembles.md).
"""

import collections
import copy
import json
import math
import sys
import threading
import time

import numpy as np
import xarray as xr

from .errors import UndertowError
from .model import MODES, TERMS, Plugin

# ---- what each worker process holds ------------------------------------

_WORKER_LOCK = threading.Lock()
_PLUGINS = {}
_MODELS = collections.OrderedDict()
_MODELS_KEPT = 16


def worker_model(plugin, config):
    """The worker's model for (plugin, config), made once and kept (the 16
    most recently used)."""
    key = (plugin, config)
    with _WORKER_LOCK:
        if key in _MODELS:
            _MODELS.move_to_end(key)
            return _MODELS[key]
        if plugin not in _PLUGINS:
            _PLUGINS[plugin] = Plugin(plugin)
        model = _PLUGINS[plugin].model(config)
        _MODELS[key] = model
        while len(_MODELS) > _MODELS_KEPT:
            _MODELS.popitem(last=False)[1].close()
        return model


# ---- members ------------------------------------------------------------


def member_configs(config, members, perturb=("seed",), first_seed=None):
    """JSON texts of `members` configurations that differ by the integer keys
    at the dotted paths in `perturb` ("seed", "sources.0.config.seed",
    "sources.2.seed"): member i sets each to first_seed + i (first_seed: the
    base configuration's value, else 1, the plugins' default)."""
    base = json.loads(config) if isinstance(config, str) else copy.deepcopy(config)
    out = []
    for i in range(int(members)):
        c = copy.deepcopy(base)
        for path in perturb:
            keys = path.split(".")
            node = c
            for k in keys[:-1]:
                node = node[int(k)] if isinstance(node, list) else node.setdefault(k, {})
            start = first_seed if first_seed is not None else int(node.get(keys[-1], 1))
            node[keys[-1]] = start + i
        out.append(json.dumps(c, sort_keys=True))
    return out


def _velocity(model, t, p, vehicle):
    u = model.current(t, p)
    if vehicle is not None:
        # A kinematic vehicle: it holds its speed through the water towards the goal.
        to_goal = np.asarray(vehicle["goal"], dtype=np.float64) - p
        distance = np.linalg.norm(to_goal, axis=1, keepdims=True)
        u = u + float(vehicle["speed"]) * np.divide(to_goal, distance, out=np.zeros_like(to_goal), where=distance > 0)
    return u


def _track(model, starts, t0, dt, steps, vehicle):
    """Classical Runge-Kutta 4 over all drifters of one member at once."""
    p = np.array(starts, dtype=np.float64)
    out = np.empty((steps + 1,) + p.shape)
    out[0] = p
    for k in range(steps):
        t = t0 + k * dt
        k1 = _velocity(model, t, p, vehicle)
        k2 = _velocity(model, t + 0.5 * dt, p + 0.5 * dt * k1, vehicle)
        k3 = _velocity(model, t + 0.5 * dt, p + 0.5 * dt * k2, vehicle)
        k4 = _velocity(model, t + dt, p + dt * k3, vehicle)
        p = p + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        p[:, 2] = np.minimum(p[:, 2], 0.0)  # drifters stay in the water
        out[k + 1] = p
    return out


def run_members(plugin, configs, starts, t0, dt, steps, vehicle=None):
    """One task: the tracks of a few members, (members, steps+1, drifters, 3),
    and for each member "" or why it failed. Runs on a worker."""
    starts = np.asarray(starts, dtype=np.float64).reshape(-1, 3)
    tracks = np.full((len(configs), steps + 1) + starts.shape, np.nan)
    errors = []
    for i, config in enumerate(configs):
        try:
            tracks[i] = _track(worker_model(plugin, config), starts, t0, dt, steps, vehicle)
            errors.append("")
        except (UndertowError, ValueError) as e:
            errors.append(str(e))
    return tracks, errors


def _members_per_task(plugin, configs, starts, t0, dt, steps, vehicle, task_seconds):
    """Members per task so that one task takes about task_seconds, from a
    short run of the first member here (the scheduler's overhead is about a
    millisecond per task; a task should take well over 100 ms)."""
    probe = min(steps, 10)
    begin = time.perf_counter()
    run_members(plugin, configs[:1], starts, t0, dt, probe, vehicle)
    per_member = (time.perf_counter() - begin) * steps / max(probe, 1)
    return max(1, min(len(configs), math.ceil(task_seconds / max(per_member, 1e-6))))


def _run_tasks(client, function, chunks, progress, what, **kwargs):
    """function(chunk, **kwargs) for every chunk, in order: on the Dask client,
    or here when client is None (the same bits: each task is the same call).
    progress: a line on stderr per tenth done (in a notebook, distributed's
    progress bar)."""
    total = len(chunks)
    tenth = max(1, math.ceil(total / 10))

    def said(done):
        if progress and (done % tenth == 0 or done == total):
            print(f"undertow.ensemble.{what}: {done}/{total} tasks done", file=sys.stderr, flush=True)

    if client is None:
        results = []
        for i, chunk in enumerate(chunks):
            results.append(function(*chunk, **kwargs))
            said(i + 1)
        return results
    futures = client.map(function, *zip(*chunks), **kwargs, pure=True)
    if progress:
        if "ipykernel" in sys.modules:
            from distributed import progress as bar

            bar(futures)
        else:
            from distributed import as_completed

            for done, _ in enumerate(as_completed(futures), start=1):
                said(done)
    return client.gather(futures)


def drift(client, plugin, config, starts, *, members=None, configs=None, perturb=("seed",), t0=0.0,
          dt=60.0, steps=100, vehicle=None, members_per_task=None, task_seconds=0.5, progress=True):
    """Tracks of drifters (vehicle=None) or of a kinematic vehicle
    (vehicle={"speed": m/s, "goal": (x, y, z)}) through every member.

    Members: `members` copies of `config` differing by the keys in `perturb`
    (member_configs), or an explicit list `configs` (e.g. perturbed data
    sources). starts: (drifters, 3) world ENU m. client: a dask.distributed
    Client, or None to run here in this process (the same bits). progress:
    a line per tenth of the tasks on stderr (a bar in a notebook); False for
    none. Returns a Dataset with `position` (member, time, drifter, axis),
    `member_ok` and `member_error`: a member that fails is kept, marked and
    NaN, never dropped."""
    if configs is None:
        if members is None:
            raise ValueError("drift: give members (a count) or configs (a list)")
        if isinstance(members, bool) or not isinstance(members, (int, np.integer)) or members < 1:
            raise ValueError(f"drift: members must be a whole number of at least 1, got {members!r}")
        configs = member_configs(config, members, perturb)
    configs = [c if isinstance(c, str) else json.dumps(c, sort_keys=True) for c in configs]
    if not configs:
        raise ValueError("drift: configs is empty: an ensemble needs at least one member")
    # A plugin that cannot be opened fails every member alike: fail the call
    # once, here, with the loader's words.
    Plugin(plugin).close()
    starts = np.asarray(starts, dtype=np.float64).reshape(-1, 3)
    steps = int(steps)
    if members_per_task is None:
        members_per_task = _members_per_task(plugin, configs, starts, t0, dt, steps, vehicle, task_seconds)
    chunks = [configs[i : i + members_per_task] for i in range(0, len(configs), members_per_task)]
    results = _run_tasks(client, run_members, [(plugin, c) for c in chunks], progress, "drift",
                         starts=starts.tolist(), t0=t0, dt=dt, steps=steps, vehicle=vehicle)
    tracks = np.concatenate([r[0] for r in results], axis=0)
    errors = [e for r in results for e in r[1]]
    times = t0 + dt * np.arange(steps + 1)
    return xr.Dataset(
        {
            "position": (("member", "time", "drifter", "axis"), tracks, {"units": "m", "frame": "world ENU"}),
            "member_ok": ("member", np.array([e == "" for e in errors])),
            "member_error": ("member", np.array(errors, dtype=object)),
            "member_config": ("member", np.array(configs, dtype=object)),
        },
        coords={"member": np.arange(len(configs)), "time": ("time", times, {"units": "s since the model epoch"}),
                "drifter": np.arange(starts.shape[0]), "axis": ["x", "y", "z"]},
        attrs={"plugin": plugin, "integrator": "classical Runge-Kutta 4", "dt_s": float(dt),
               "vehicle": json.dumps(vehicle) if vehicle else "none (passive drifters)",
               "members_per_task": int(members_per_task)},
    )


def statistics(tracks, goal=None, radius=None):
    """Spread against time: the RMS horizontal distance of the members from
    their mean, per drifter (m), over the members that ran; with a goal and
    radius, the probability that a member's track comes within radius of
    the goal (m, world ENU)."""
    ok = tracks["member_ok"].values
    p = tracks["position"].values[ok]
    mean = p.mean(axis=0)
    spread = np.sqrt(((p[..., :2] - mean[..., :2]) ** 2).sum(axis=-1).mean(axis=0))
    out = xr.Dataset({"spread": (("time", "drifter"), spread, {"units": "m"}),
                      "members_used": ((), int(ok.sum()))},
                     coords={"time": tracks["time"], "drifter": tracks["drifter"]})
    if goal is not None:
        distance = np.linalg.norm(p - np.asarray(goal, dtype=np.float64), axis=-1).min(axis=1)
        out["arrival_probability"] = ("drifter", (distance <= radius).mean(axis=0),
                                      {"long_name": f"fraction of members within {radius} m of the goal"})
    return out


def run_transfer_chunk(plugin, config, omegas, headings, speeds, submergences, radiation):
    """One task of a wave-load database: every condition for a few omegas."""
    return worker_model(plugin, config).transfer_table(omegas, headings, speeds=speeds, submergences=submergences,
                                                       radiation=radiation)


def wave_database(client, plugin, config, omegas, headings, *, speeds=(0.0,), submergences=(5.0,),
                  radiation=False, omegas_per_task=4, progress=True):
    """transfer_table over a grid of conditions (omegas rad/s, headings rad),
    split by omega over the workers (client None: here) and joined into one
    Dataset (see datasets.transfer_table)."""
    config = config if isinstance(config, str) else json.dumps(config, sort_keys=True)
    omegas = np.atleast_1d(np.asarray(omegas, dtype=np.float64))
    chunks = [omegas[i : i + omegas_per_task].tolist() for i in range(0, omegas.size, omegas_per_task)]
    results = _run_tasks(client, run_transfer_chunk, [(plugin, config, c) for c in chunks], progress,
                         "wave_database", headings=np.atleast_1d(headings).tolist(),
                         speeds=np.atleast_1d(speeds).tolist(), submergences=np.atleast_1d(submergences).tolist(),
                         radiation=radiation)
    return xr.concat(results, dim="omega")


def plot(result, goal=None, radius=None, path=None, title=None):
    """The tracks of every member (east against north) and their spread
    against time, for a drift result; with goal (and radius), the goal and
    the fraction of members that reach it. Returns the matplotlib Figure; with
    path, also writes it (PNG). Drifter 0 of each member is drawn."""
    import matplotlib

    if path is not None and matplotlib.get_backend().lower() not in ("agg", "module://matplotlib_inline.backend_inline"):
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    stats = statistics(result, goal=goal, radius=radius)
    position = result.position.values
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 5))
    ok = result.member_ok.values
    for m in np.flatnonzero(ok):
        ax.plot(position[m, :, 0, 0], position[m, :, 0, 1], color="tab:blue", lw=0.6, alpha=0.6)
    ax.plot([], [], color="tab:blue", label=f"{int(ok.sum())} members")
    if goal is not None:
        ax.plot(goal[0], goal[1], "k*", ms=12, label="goal")
    ax.set(xlabel="east (m)", ylabel="north (m)", aspect="equal",
           title=title or f"{position.shape[0]} members, plugin {result.attrs.get('plugin', '?')}")
    ax.legend(loc="best", fontsize=8)
    minutes = result.time.values / 60
    bx.plot(minutes, stats.spread.values[:, 0], color="tab:blue")
    heading = "spread of drifter 0"
    if goal is not None and radius is not None:
        heading = f"P(within {radius:g} m of the goal) = {float(stats.arrival_probability[0]):.2f}"
    bx.set(xlabel="time (min since t0)", ylabel="spread: RMS distance from the ensemble mean (m)", title=heading)
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=110)
    return fig


__all__ = ["drift", "statistics", "plot", "member_configs", "run_members", "wave_database", "worker_model", "TERMS",
           "MODES"]

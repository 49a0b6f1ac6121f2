"""Ensembles on Dask: the same bits as a serial run for any worker count and
chunking, a failed member kept and marked, a worker killed in the middle of a
run with nothing lost (a real scheduler and two worker processes)."""

import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from dask.distributed import Client, LocalCluster

import undertow
import undertow.ensemble as ue

STARTS = np.array([[0.0, 0.0, -5.0], [120.0, -40.0, -5.0], [-60.0, 200.0, -25.0]])
CONFIG = {"noise": {"enabled": True}}


def serial(configs, steps, vehicle=None):
    tracks, errors = ue.run_members("vortex", configs, STARTS, 0.0, 60.0, steps, vehicle)
    return tracks, errors


@pytest.fixture(scope="module")
def two_workers():
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            yield client


def test_same_bits_as_serial_for_any_worker_count_and_chunking(two_workers):
    configs = ue.member_configs(CONFIG, 7)
    expected, _ = serial(configs, 40)
    for chunk in (1, 3, 7):
        ds = ue.drift(two_workers, "vortex", CONFIG, STARTS, members=7, dt=60.0, steps=40, members_per_task=chunk)
        np.testing.assert_array_equal(ds.position.values, expected)
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None) as one, Client(one) as c:
        ds = ue.drift(c, "vortex", CONFIG, STARTS, members=7, dt=60.0, steps=40, members_per_task=2)
        np.testing.assert_array_equal(ds.position.values, expected)
    assert ds.member_ok.all()
    # Members differ: their seeds do.
    assert not np.array_equal(expected[0], expected[1])


def test_a_member_that_fails_is_kept_marked_and_named(two_workers):
    configs = ['{"seed": 3}', '{"seed": -2}', '{"seed": 4}']
    ds = ue.drift(two_workers, "vortex", None, STARTS, configs=configs, steps=5, members_per_task=1)
    assert ds.sizes["member"] == 3
    assert list(ds.member_ok.values) == [True, False, True]
    assert "'seed'" in ds.member_error.values[1]
    assert np.isnan(ds.position.values[1]).all() and np.isfinite(ds.position.values[[0, 2]]).all()
    stats = ue.statistics(ds)
    assert int(stats.members_used) == 2


def test_vehicle_arrival_probability_and_spread(two_workers):
    vehicle = {"speed": 1.5, "goal": [1500.0, 0.0, -5.0]}
    ds = ue.drift(two_workers, "vortex", CONFIG, STARTS[:1], members=6, dt=30.0, steps=60, vehicle=vehicle)
    stats = ue.statistics(ds, goal=vehicle["goal"], radius=100.0)
    spread = stats.spread.values[:, 0]
    assert spread[0] == 0.0 and spread[-1] > 0.0
    # 1.5 m/s for 30 min covers 2700 m, against currents of a few tenths of a
    # m/s: every member reaches the goal.
    assert float(stats.arrival_probability[0]) == 1.0
    passive = ue.drift(two_workers, "vortex", CONFIG, STARTS[:1], members=6, dt=30.0, steps=60)
    assert float(ue.statistics(passive, goal=vehicle["goal"], radius=100.0).arrival_probability[0]) == 0.0


def test_wave_database_is_the_serial_table(two_workers):
    omegas, headings = np.linspace(0.4, 2.4, 9), [0.0, np.pi]
    db = ue.wave_database(two_workers, "waves", "{}", omegas, headings, speeds=[0.0, 2.0], omegas_per_task=2)
    with undertow.open("waves", "{}") as model:
        table = model.transfer_table(omegas, headings, speeds=[0.0, 2.0])
    np.testing.assert_array_equal(db.transfer.values, table.transfer.values)
    np.testing.assert_array_equal(db.omega.values, omegas)


def _start(args, **kw):
    return subprocess.Popen([sys.executable, "-m"] + args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, **kw)


def test_a_worker_killed_mid_run_loses_nothing(tmp_path):
    scheduler_file = str(tmp_path / "scheduler.json")
    procs = [_start(["distributed.cli.dask_scheduler", "--scheduler-file", scheduler_file, "--port", "0",
                     "--no-dashboard", "--host", "127.0.0.1"])]
    try:
        for _ in range(2):
            procs.append(_start(["distributed.cli.dask_worker", "--scheduler-file", scheduler_file, "--nthreads", "1",
                                 "--no-nanny", "--no-dashboard", "--host", "127.0.0.1"]))
        for _ in range(600):
            if os.path.exists(scheduler_file):
                break
            time.sleep(0.1)
        with Client(scheduler_file=scheduler_file, timeout=60) as client:
            client.wait_for_workers(2, timeout=60)
            configs = ue.member_configs(CONFIG, 12)
            expected, _ = serial(configs, 300)
            pids = client.run(os.getpid)
            futures = client.map(ue.run_members, ["vortex"] * 12, [[c] for c in configs], starts=STARTS.tolist(),
                                 t0=0.0, dt=60.0, steps=300, pure=True)
            while sum(f.done() for f in futures) < 2:
                time.sleep(0.02)
            address, victim = sorted(pids.items())[0]
            in_flight = client.processing()[address]
            os.kill(victim, signal.SIGKILL)
            assert in_flight and sum(f.done() for f in futures) < 12  # it died holding work
            results = client.gather(futures)
            assert len(client.scheduler_info()["workers"]) == 1  # the victim is gone, its tasks ran again
        got = np.concatenate([r[0] for r in results])
        np.testing.assert_array_equal(got, expected)
        assert sum(f.done() for f in futures) == 12
    finally:
        for p in procs:
            p.kill()
            p.wait()


def test_a_call_that_cannot_run_is_refused_once_with_its_reason():
    # Issue 25, item 13: members=0 gave numpy's error, and a missing plugin
    # failed every member one by one instead of the call. No client is
    # needed: the call is refused before any task is made.
    with pytest.raises(ValueError, match="members must be a whole number of at least 1, got 0"):
        ue.drift(None, "vortex", CONFIG, STARTS, members=0)
    with pytest.raises(ValueError, match="configs is empty"):
        ue.drift(None, "vortex", CONFIG, STARTS, configs=[])
    with pytest.raises(undertow.UndertowError, match="no plugin named \"not_a_plugin\""):
        ue.drift(None, "not_a_plugin", CONFIG, STARTS, members=3)


def test_no_client_runs_here_with_the_same_bits_and_says_how_far_it_is(capsys, tmp_path):
    # Issue 29: drift(None, ...) failed on None.map; no progress while a long
    # run worked; no helper to draw the result.
    configs = ue.member_configs(CONFIG, 5)
    expected, _ = serial(configs, 20)
    ds = ue.drift(None, "vortex", CONFIG, STARTS, members=5, dt=60.0, steps=20, members_per_task=1)
    np.testing.assert_array_equal(ds.position.values, expected)
    lines = [x for x in capsys.readouterr().err.splitlines() if x.startswith("undertow.ensemble.drift")]
    assert lines[-1] == "undertow.ensemble.drift: 5/5 tasks done", lines
    ue.drift(None, "vortex", CONFIG, STARTS, members=2, steps=5, progress=False)
    assert "tasks done" not in capsys.readouterr().err
    fig = ue.plot(ds, goal=(500.0, 0.0, -5.0), radius=100.0, path=tmp_path / "drift.png")
    assert (tmp_path / "drift.png").stat().st_size > 10000
    assert fig.axes[1].get_xlabel() == "time (min since t0)"

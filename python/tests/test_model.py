"""The Python model against the C side: the `undertow` CLI's answers for the
same configuration and points, the statuses as exceptions and warnings, the
log callback, closing and threads."""

import json
import logging
import math
import os
import subprocess
import threading
import warnings

import numpy as np
import pytest

import undertow

POINTS = np.array([[0.0, 0.0, -5.0], [10.0, 20.0, -30.0], [-250.0, 400.0, -120.0], [900.0, -30.0, -1.0]])


def cli_current(config, t, points):
    exe = os.environ.get("UNDERTOW_CLI")
    if not exe:
        pytest.fail("UNDERTOW_CLI names the undertow program (ctest sets it)")
    args = [exe, "eval", "vortex", "--config-json", json.dumps(config), "--t", repr(t), "--json"]
    for p in points:
        args += ["--at", ",".join(repr(float(c)) for c in p)]
    out = json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)
    return np.array([p["uvw_m_s"] for p in out["points"]])


def test_current_matches_the_c_cli_bit_for_bit():
    config = {"seed": 7, "noise": {"enabled": True}}
    with undertow.open("vortex", config) as model:
        for t in (0.0, 1234.5, 86400.0):
            # The CLI prints 17 significant digits: a double's exact value.
            np.testing.assert_array_equal(model.current(t, POINTS), cli_current(config, t, POINTS))


def test_layouts_that_need_a_copy_give_the_same_answer():
    with undertow.open("vortex", {"seed": 2}) as model:
        expected = model.current(10.0, POINTS)
        fortran = np.asfortranarray(POINTS)
        strided = np.zeros((4, 6))
        strided[:, ::2] = POINTS
        np.testing.assert_array_equal(model.current(10.0, fortran), expected)
        np.testing.assert_array_equal(model.current(10.0, strided[:, ::2]), expected)
        np.testing.assert_array_equal(model.current(10.0, POINTS.astype(np.float32).astype(np.float64)), expected)
        assert model.current(10.0, np.empty((0, 3))).shape == (0, 3)
        with pytest.raises(ValueError, match=r"shape \(n, 3\)"):
            model.current(0.0, np.zeros((4, 2)))


def test_gradient_is_the_derivative_of_the_current():
    with undertow.open("vortex", {"seed": 4}) as model:
        g = model.gradient(0.0, POINTS)
        h = 0.01
        for axis, column in ((0, 0), (1, 1)):
            step = np.zeros(3)
            step[axis] = h
            d = (model.current(0.0, POINTS + step) - model.current(0.0, POINTS - step)) / (2 * h)
            np.testing.assert_allclose(g[:, :, column], d[:, :2], rtol=1e-4, atol=1e-9)


def test_an_error_raises_with_the_plugins_message():
    with undertow.open("vortex", "{}") as model:
        with pytest.raises(undertow.UndertowError, match="time t is not finite") as e:
            model.current(float("nan"), POINTS)
        assert e.value.status == 3
        assert model.current(0.0, POINTS).shape == (4, 3)  # still usable
    with pytest.raises(undertow.UndertowError, match="'seed'"):
        undertow.open("vortex", {"seed": -1})
    with pytest.raises(undertow.UndertowError, match="not_a_plugin"):
        undertow.open("not_a_plugin")
    with pytest.raises(undertow.UndertowError, match="JSON|parse"):
        undertow.open("vortex", "{broken")


def test_discarded_points_are_named():
    bad = POINTS.copy()
    bad[1, 0] = np.nan
    bad[3, 2] = np.inf
    with undertow.open("vortex", "{}") as model:
        with pytest.warns(undertow.DiscardWarning) as record:
            uvw = model.current(0.0, bad)
        assert list(record[0].message.points) == [1, 3]
        assert "2 of 4 points" in str(record[0].message)
        assert np.isnan(uvw[[1, 3]]).all() and np.isfinite(uvw[[0, 2]]).all()


def test_the_plugin_log_goes_to_python_logging(caplog):
    with caplog.at_level(logging.INFO, logger="undertow.plugin"):
        undertow.open("vortex", {"seed": 11}).close()
    assert any("seed 11" in r.getMessage() for r in caplog.records)


def test_a_closed_model_refuses_calls_and_closing_twice_is_harmless():
    model = undertow.open("uniform", {"velocity": [0.5, -0.25, 0.0]})
    np.testing.assert_array_equal(model.current(0.0, POINTS[:1]), [[0.5, -0.25, 0.0]])
    model.close()
    model.close()
    assert model.closed
    with pytest.raises(ValueError, match="closed"):
        model.current(0.0, POINTS)


def test_one_model_serves_many_threads_with_the_same_bits():
    rng = np.random.default_rng(5)
    points = rng.uniform([-500, -500, -200], [500, 500, 0], size=(20000, 3))
    with undertow.open("vortex", {"seed": 9}) as model:
        serial = [model.current(float(t), points) for t in range(8)]
        results = [None] * 8

        def work(i):
            results[i] = model.current(float(i), points)

        threads = [threading.Thread(target=work, args=(i,)) for i in range(8)]
        for th in threads:
            th.start()
        for th in threads:
            th.join()
    for a, b in zip(serial, results):
        np.testing.assert_array_equal(a, b)


def test_wave_calls_return_what_the_abi_documents():
    with undertow.open("waves", "{}") as model:
        assert {"waves", "wave_transfer", "wave_kinematics"} <= model.capabilities
        x = model.wave_transfer(1.0, np.pi, speed=1.0, submergence=5.0)
        assert x.shape == (4, 6) and x.dtype == np.complex128
        # The total is the sum of the terms (env.h: ENV_WAVE_TERM_TOTAL).
        np.testing.assert_allclose(x[3], x[:3].sum(axis=0), rtol=1e-12, atol=1e-9)
        a, b = model.radiation(1.0, np.pi, 0.0, 5.0)
        assert a.shape == b.shape == (6, 6) and a[2, 2] > 0 and b[2, 2] >= 0
        a_inf, k = model.impulse_response(5.0, 0.05, 200)
        assert a_inf.shape == (6, 6) and k.shape == (200, 6, 6)
        w = model.wave_wrench(0.0, position=(0.0, 0.0, -5.0), linear_velocity=(1.0, 0.0, 0.0))
        assert w.shape == (6,) and np.isfinite(w).all()
        vel, acc = model.kinematics(0.0, POINTS)
        assert vel.shape == acc.shape == (4, 3)
        with pytest.raises(undertow.UndertowError, match="omega"):
            model.wave_transfer(1e9, 0.0)
        with pytest.raises(ValueError, match="unknown body state"):
            model.wave_wrench(0.0, heading=1.0)
    with undertow.open("vortex", "{}") as currents_only:
        with pytest.raises(undertow.UndertowError):
            currents_only.wave_transfer(1.0, 0.0)


def test_mean_wave_load_is_the_small_sphere_limit():
    # 2 pi rho g a^3 k^2 e^(-2kf) for a sphere deep down (docs/waves.md).
    a, f, k = 0.1, 1.0, 1.0
    with undertow.open("waves", '{"mesh": "builtin:sphere"}') as model:
        m = model.mean_wave_load(math.sqrt(9.81 * k), 0.3, submergence=f)
        assert m.shape == (6,)
        limit = 2 * math.pi * 1025 * 9.81 * a**3 * k**2 * math.exp(-2 * k * f)
        assert abs(m[2] / limit - 1) < 0.02
        with pytest.warns(undertow.UndertowWarning, match="zero speed"):
            model.mean_wave_load(math.sqrt(9.81 * k), 0.3, speed=1.0, submergence=f)


def test_no_warning_on_a_clean_call():
    with undertow.open("vortex", "{}") as model, warnings.catch_warnings():
        warnings.simplefilter("error")
        model.current(0.0, POINTS)


def test_a_time_given_as_an_array_is_refused_in_our_words():
    # Issue 25, item 13: numpy's "only length-1 arrays can be converted".
    with undertow.open("uniform", {"velocity": [0.5, 0.0, 0.0]}) as m:
        with pytest.raises(TypeError, match="t is one time in seconds"):
            m.current(np.array([0.0, 1.0]), np.zeros((2, 3)))
        np.testing.assert_array_equal(m.current(np.float64(3.0), np.zeros((1, 3))), [[0.5, 0.0, 0.0]])


def test_a_heading_in_degrees_is_questioned():
    # Issue 29: degrees given to wave_transfer were accepted silently and the
    # plot looked plausible.
    with undertow.open("waves", {"strips": 12, "corrections": "none"}) as m:
        with pytest.warns(undertow.UndertowWarning, match="did you pass degrees"):
            m.wave_transfer(1.0, 90.0)
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            m.wave_transfer(1.0, np.pi / 2)

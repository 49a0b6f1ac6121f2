"""The radiation memory as a state-space model, from Python: the same loads
as numpy's own convolution of the plugin's kernel."""

import numpy as np
import pytest

import undertow


@pytest.fixture(scope="module")
def waves():
    with undertow.open("waves", {}) as m:
        yield m


def test_the_state_space_memory_is_numpys_convolution_of_the_kernel(waves):
    dt, n, steps = 0.02, 1000, 1500
    r = undertow.RadiationStateSpace(waves, 2.0, dt)
    assert r.fit_error <= 0.02 and r.state_size > 6
    _, kernel = waves.impulse_response(2.0, dt, n)
    t = dt * np.arange(steps)
    v = np.zeros((steps, 6))
    v[:, 2] = 0.3 * np.sin(2.5 * t) * (1 - np.exp(-t))  # heave
    v[:, 4] = 0.1 * np.sin(1.7 * t + 1) * (1 - np.exp(-t))  # pitch
    state = r.new_state(1)
    got = np.array([r.step(v[k], state)[0] for k in range(steps)])
    w = np.full(n, dt)
    w[0] = w[-1] = dt / 2
    ref = np.zeros((steps, 6))
    for k in range(steps):
        j = np.arange(min(k + 1, n))
        ref[k] = -np.einsum("j,jrc,jc->r", w[j], kernel[j], v[k - j])
    for mode in (2, 4):
        err = np.sqrt(np.mean((got[:, mode] - ref[:, mode]) ** 2) / np.mean(ref[:, mode] ** 2))
        assert err < r.fit_error, (mode, err, r.fit_error)


def test_a_state_of_the_wrong_shape_is_refused_in_our_words(waves):
    r = undertow.RadiationStateSpace(waves, 2.0, 0.05)
    with pytest.raises(ValueError, match="state is a C-contiguous float array"):
        r.step(np.zeros((2, 6)), r.new_state(1))
    with pytest.raises(undertow.UndertowError, match="non-finite"):
        r.step(np.array([np.nan, 0, 0, 0, 0, 0]), r.new_state(1))

"""The radiation memory of a waves model as a state-space model
(include/undertow/radiation.h): a host stepping vehicles in time keeps a
state per vehicle instead of each vehicle's velocity history."""

import warnings

import numpy as np

from ._abi import ffi, lib
from .errors import UndertowError, UndertowWarning

_WARNING, _ERROR = 1, 3


def _message(model=None):
    m = lib.undertow_radiation_last_error(model if model is not None else ffi.NULL)
    return ffi.string(m).decode("utf-8", "replace") if m != ffi.NULL else ""


class RadiationStateSpace:
    """Fits the memory of `model` (an open waves Model) at `submergence` m for
    steps of `dt` s to a relative error of `tolerance`.

    step(velocity, state) takes the body velocities of n vehicles at the end of
    the step, (n, 6) in m/s and rad/s (body FLU), and their states (n,
    state_size), updated in place; it returns the memory loads (n, 6), N and
    N m. A new vehicle at rest has a state of zeros (new_state(n))."""

    def __init__(self, model, submergence, dt, tolerance=0.02):
        if getattr(model, "_closed", True):
            raise ValueError("RadiationStateSpace: give an open waves Model")
        out = ffi.new("undertow_radiation **")
        status = lib.undertow_radiation_fit(model._env, float(submergence), float(dt), float(tolerance), out)
        if status == _WARNING:
            warnings.warn(UndertowWarning(f"RadiationStateSpace: {_message()}"), stacklevel=2)
        if out[0] == ffi.NULL:
            raise UndertowError(_ERROR, _message(), "RadiationStateSpace")
        self._model = ffi.gc(out[0], lib.undertow_radiation_destroy)
        report = ffi.new("undertow_radiation_report *", {"struct_size": ffi.sizeof("undertow_radiation_report")})
        lib.undertow_radiation_get_report(self._model, report)
        self.terms = int(report.terms)
        self.state_size = int(report.state_size)
        self.dt = float(report.dt)
        self.kernel_length = float(report.kernel_length)
        self.fit_error = float(report.fit_error)

    def new_state(self, n=1):
        return np.zeros((int(n), self.state_size))

    def step(self, velocity, state):
        v = np.ascontiguousarray(velocity, dtype=float)
        if v.ndim == 1:
            v = v.reshape(1, 6)
        if v.ndim != 2 or v.shape[1] != 6:
            raise ValueError("step: velocity is (n, 6), m/s and rad/s, body FLU")
        if state.shape != (v.shape[0], self.state_size) or not state.flags["C_CONTIGUOUS"] or state.dtype != float:
            raise ValueError(f"step: state is a C-contiguous float array of shape ({v.shape[0]}, {self.state_size})")
        force = np.empty((v.shape[0], 6))
        status = lib.undertow_radiation_step(
            self._model,
            v.shape[0],
            ffi.cast("double *", ffi.from_buffer(v)),
            ffi.cast("double *", ffi.from_buffer(state)),
            ffi.cast("double *", ffi.from_buffer(force)),
        )
        if status >= _ERROR:
            raise UndertowError(status, _message(self._model), "step")
        return force

    def kernel(self, t):
        """The fitted kernel at t s, (6, 6)."""
        k = np.empty((6, 6))
        if lib.undertow_radiation_kernel(self._model, float(t), ffi.cast("double *", ffi.from_buffer(k))) >= _ERROR:
            raise UndertowError(_ERROR, _message(self._model), "kernel")
        return k

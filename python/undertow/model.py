"""One plugin plus one model, over libundertow's loader (loader.h).

Arrays go to C without copies when they are C-contiguous float64; results
are written by C straight into new numpy arrays. Every call releases the
GIL (cffi does), so one model serves several Python threads, as in C.
"""

import json
import math
import logging
import threading
import warnings
import weakref

import numpy as np

from ._abi import CONSTANTS, ffi, lib
from .errors import DiscardWarning, FatalError, UndertowError, UndertowWarning

OK, WARNING, DISCARD, ERROR, FATAL = (
    CONSTANTS[k] for k in ("ENV_OK", "ENV_WARNING", "ENV_DISCARD", "ENV_ERROR", "ENV_FATAL")
)
TERMS = ("froude_krylov", "diffraction", "fins", "total")  # ENV_WAVE_TERM_* order
MODES = ("surge", "sway", "heave", "roll", "pitch", "yaw")  # body FLU, about the origin
CAPABILITIES = {
    "currents": CONSTANTS["ENV_CAP_CURRENTS"],
    "waves": CONSTANTS["ENV_CAP_WAVES"],
    "current_gradient": CONSTANTS["ENV_CAP_CURRENT_GRADIENT"],
    "wave_kinematics": CONSTANTS["ENV_CAP_WAVE_KINEMATICS"],
    "wave_transfer": CONSTANTS["ENV_CAP_WAVE_TRANSFER"],
    "wave_mean_load": CONSTANTS["ENV_CAP_WAVE_MEAN_LOAD"],
}

_plugin_log = logging.getLogger("undertow.plugin")
_LOG_LEVELS = {OK: logging.INFO, WARNING: logging.WARNING, DISCARD: logging.WARNING}


@ffi.callback("env_log_fn")
def _log_to_python(user, level, message):
    # May run on any thread that calls into the model; it must never raise into C.
    try:
        logger = ffi.from_handle(user) if user != ffi.NULL else _plugin_log
        logger.log(_LOG_LEVELS.get(level, logging.ERROR), ffi.string(message).decode("utf-8", "replace"))
    except Exception:  # pragma: no cover - logging itself failed
        pass


def _text(cstr):
    return ffi.string(cstr).decode("utf-8", "replace") if cstr != ffi.NULL else ""


def _destroy(env, _keep_alive):
    lib.undertow_env_destroy(env)


def _time(what, t):
    """One time, s since the model's epoch: a scalar, not an array."""
    a = np.asarray(t)
    if a.ndim != 0 and a.size != 1:
        raise TypeError(f"{what}: t is one time in seconds (a number), got an array of shape {a.shape}; "
                        "call once per time")
    try:
        return float(a.reshape(()))
    except (TypeError, ValueError):
        raise TypeError(f"{what}: t is one time in seconds (a number), got {t!r}") from None


def _points(xyz, name="xyz"):
    a = np.ascontiguousarray(xyz, dtype=np.float64)  # no copy when it already is
    if a.ndim == 1 and a.shape[0] == 3:
        a = a.reshape(1, 3)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"{name} must have shape (n, 3), not {np.shape(xyz)}")
    return a


def _buffer(a):
    return ffi.from_buffer("double[]", a, require_writable=bool(a.flags.writeable)) if a.size else ffi.NULL


class Plugin:
    """A loaded plugin library, to make many models without loading it again
    (undertow_plugin_open). Models made from it keep the library loaded."""

    def __init__(self, name_or_path):
        out = ffi.new("undertow_plugin **")
        status = lib.undertow_plugin_open(str(name_or_path).encode(), out)
        if status >= ERROR or out[0] == ffi.NULL:
            raise UndertowError(status, _text(lib.undertow_last_error(ffi.NULL)), f"open {name_or_path}")
        self._plugin = out[0]
        self.name = str(name_or_path)
        self._finalizer = weakref.finalize(self, lib.undertow_plugin_close, self._plugin)

    def model(self, config="{}", *, logger=None):
        return Model(self, config, logger=logger)

    def close(self):
        self._finalizer()


class Model:
    """A model made by a plugin from a configuration.

    name_or_path: a plugin name ("vortex", "currents", "waves", "uniform"), a
    path to libundertow_<name>.so, or an open Plugin. config: a JSON string, a dict, or an SDF
    <plugin> element. Frames and units are those of env.h: world ENU in m,
    body FLU, t in s since the model's epoch.
    """

    def __init__(self, name_or_path, config="{}", *, logger=None):
        self.config = config if isinstance(config, str) else json.dumps(config)
        self._logger = logger or _plugin_log
        self._handle = ffi.new_handle(self._logger)
        host = ffi.new(
            "env_host_callbacks *",
            {"struct_size": ffi.sizeof("env_host_callbacks"), "user": self._handle, "log": _log_to_python},
        )
        out = ffi.new("undertow_env **")
        if isinstance(name_or_path, Plugin):
            status = lib.undertow_env_create(name_or_path._plugin, self.config.encode(), host, out)
            name_or_path = name_or_path.name
        else:
            status = lib.undertow_env_open(str(name_or_path).encode(), self.config.encode(), host, out)
        if status >= ERROR or out[0] == ffi.NULL:
            raise UndertowError(status, _text(lib.undertow_last_error(ffi.NULL)), f"open {name_or_path}")
        self._env = out[0]
        plugin = lib.undertow_env_plugin(self._env)
        info = lib.undertow_plugin_get_info(plugin)
        self.plugin_id = _text(info.plugin_id)
        self.plugin_version = _text(info.plugin_version)
        self.plugin_path = _text(lib.undertow_plugin_path(plugin))
        self.interface_version = (info.version >> 16, info.version & 0xFFFF)
        self.capabilities = {k for k, bit in CAPABILITIES.items() if info.capabilities & bit}
        if status == WARNING:
            warnings.warn(UndertowWarning(_text(lib.undertow_last_error(ffi.NULL))), stacklevel=2)
        # Calls and close exclude each other, so that closing never frees a
        # model another thread is inside.
        self._calls = 0
        self._closed = False
        self._fatal = ""
        self._state = threading.Condition()
        self._finalizer = weakref.finalize(self, _destroy, self._env, self._handle)

    # -- lifetime ------------------------------------------------------
    def close(self):
        with self._state:
            self._closed = True
            while self._calls:
                self._state.wait()
        self._finalizer()

    @property
    def closed(self):
        return self._closed

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __repr__(self):
        state = "closed" if self._closed else ", ".join(sorted(self.capabilities))
        return f"<undertow.Model {self.plugin_id} {self.plugin_version} ({state})>"

    def _call(self, what, function, *args):
        with self._state:
            if self._closed:
                raise ValueError(f"{what}: the model is closed")
            if self._fatal:
                raise FatalError(FATAL, self._fatal, what)
            self._calls += 1
        try:
            status = function(self._env, *args)
            message = _text(lib.undertow_last_error(self._env)) if status != OK else ""
        finally:
            with self._state:
                self._calls -= 1
                self._state.notify_all()
        if status == FATAL:
            self._fatal = message
            raise FatalError(status, message, what)
        if status >= ERROR:
            raise UndertowError(status, message, what)
        return status, message

    def _call_warned(self, what, function, *args):
        """A call with one result: WARNING and DISCARD become a warning at
        the caller of the public method."""
        status, message = self._call(what, function, *args)
        if status in (WARNING, DISCARD):
            warnings.warn(UndertowWarning(f"{what}: {message}"), stacklevel=3)

    def _point_call(self, what, function, t, xyz, widths):
        t = _time(what, t)
        a = _points(xyz)
        outs = [np.empty((a.shape[0], w)) for w in widths]
        status, message = self._call(what, function, t, a.shape[0], _buffer(a), *map(_buffer, outs))
        if status == DISCARD:
            bad = np.flatnonzero(np.isnan(outs[0]).any(axis=1))
            shown = ", ".join(map(str, bad[:10])) + (", ..." if bad.size > 10 else "")
            warnings.warn(
                DiscardWarning(f"{what}: {bad.size} of {a.shape[0]} points are NaN ({shown}): {message}", bad),
                stacklevel=3,
            )
        elif status == WARNING:
            warnings.warn(UndertowWarning(f"{what}: {message}"), stacklevel=3)
        return outs

    # -- currents ------------------------------------------------------
    def current(self, t, xyz):
        """Velocity (n, 3), m/s world ENU, at points xyz (n, 3), m world ENU."""
        return self._point_call("current", lib.undertow_env_current_eval, t, xyz, (3,))[0]

    def gradient(self, t, xyz):
        """Horizontal gradient (n, 2, 2), 1/s: [[du/dx, du/dy], [dv/dx, dv/dy]]."""
        return self._point_call("gradient", lib.undertow_env_current_gradient, t, xyz, (4,))[0].reshape(-1, 2, 2)

    # -- waves ---------------------------------------------------------
    def kinematics(self, t, xyz):
        """Incident orbital velocity and acceleration (n, 3) each, world ENU."""
        vel, acc = self._point_call("kinematics", lib.undertow_env_wave_kinematics, t, xyz, (3, 3))
        return vel, acc

    def wave_wrench(self, t, state=None, **fields):
        """Wave load (6,) in body FLU: Fx Fy Fz (N), Mx My Mz (N m) about the
        body origin. state: a dict (or keywords) with position (world ENU, m),
        orientation (w, x, y, z, body FLU to world ENU), linear_velocity (body
        FLU, m/s), angular_velocity (body FLU, rad/s)."""
        given = dict(state or {}, **fields)
        unknown = set(given) - {"position", "orientation", "linear_velocity", "angular_velocity"}
        if unknown:
            raise ValueError(f"wave_wrench: unknown body state fields {sorted(unknown)}")
        body = ffi.new("env_body_state *")
        body.struct_size = ffi.sizeof("env_body_state")
        defaults = {"position": (0, 0, 0), "orientation": (1, 0, 0, 0), "linear_velocity": (0, 0, 0), "angular_velocity": (0, 0, 0)}
        for key, default in defaults.items():
            value = np.asarray(given.get(key, default), dtype=np.float64).ravel()
            if value.size != len(default):
                raise ValueError(f"wave_wrench: {key} needs {len(default)} numbers, got {value.size}")
            getattr(body, key)[0 : len(default)] = value.tolist()
        wrench = np.empty(6)
        self._call_warned("wave_wrench", lib.undertow_env_wave_eval, _time("wave_wrench", t), body, _buffer(wrench))
        return wrench

    @staticmethod
    def _condition(omega, heading, speed, submergence):
        if abs(float(heading)) > 2 * math.pi:
            # Headings are radians in the ABI and here; degrees given here
            # are accepted by the plugin and give a plausible, wrong answer.
            warnings.warn(
                UndertowWarning(f"heading {float(heading):g} rad is more than a turn: did you pass degrees? "
                                f"(headings are radians; {float(heading):g} deg is {math.radians(float(heading)):.4g} rad)"),
                stacklevel=4,
            )
        c = ffi.new("env_wave_condition *")
        c.struct_size = ffi.sizeof("env_wave_condition")
        c.omega, c.heading, c.speed, c.submergence = float(omega), float(heading), float(speed), float(submergence)
        return c

    def wave_transfer(self, omega, heading, speed=0.0, submergence=5.0):
        """Transfer functions (4, 6), complex, per metre of wave amplitude:
        rows TERMS, columns MODES (N/m, then N m/m). omega rad/s absolute,
        heading rad (0 following seas, pi head seas), speed m/s, submergence m."""
        out = np.empty(len(TERMS) * len(MODES) * 2)
        self._call_warned(
            "wave_transfer", lib.undertow_env_wave_transfer, self._condition(omega, heading, speed, submergence), _buffer(out)
        )
        return out.view(np.complex128).reshape(len(TERMS), len(MODES))

    def radiation(self, omega, heading=0.0, speed=0.0, submergence=5.0):
        """Added mass A and damping B (6, 6) each at the encounter frequency."""
        added_mass, damping = np.empty((6, 6)), np.empty((6, 6))
        self._call_warned(
            "radiation",
            lib.undertow_env_wave_radiation,
            self._condition(omega, heading, speed, submergence),
            _buffer(added_mass),
            _buffer(damping),
        )
        return added_mass, damping

    def mean_wave_load(self, omega, heading, speed=0.0, submergence=5.0):
        """The mean second-order load (6,) on the body in a regular wave, held
        or, with the model's "body": {"motion": "free", ...}, free at the wave
        frequency, per square metre of amplitude: N/m^2 (surge, sway, heave), then
        N m/m^2 (roll, pitch, yaw), body FLU about its origin. At zero speed: a
        nonzero speed is not in it, and warns."""
        out = np.empty(6)
        self._call_warned(
            "mean_wave_load", lib.undertow_env_wave_mean_load, self._condition(omega, heading, speed, submergence), _buffer(out)
        )
        return out

    def impulse_response(self, submergence, dt, n):
        """Cummins form at zero speed: A_inf (6, 6) and the kernel K (n, 6, 6)
        at t = i dt."""
        n = int(n)
        if n < 0:
            raise ValueError("impulse_response: n must be >= 0")
        added_mass_inf, kernel = np.empty((6, 6)), np.empty((n, 6, 6))
        self._call_warned(
            "impulse_response",
            lib.undertow_env_wave_impulse_response,
            float(submergence),
            float(dt),
            n,
            _buffer(added_mass_inf),
            _buffer(kernel),
        )
        return added_mass_inf, kernel

    # -- xarray --------------------------------------------------------
    def field(self, t, x, y, z, **kwargs):
        """The current on a grid as a CF xarray.Dataset; see datasets.field."""
        from .datasets import field

        return field(self, t, x, y, z, **kwargs)

    def transfer_table(self, omegas, headings, **kwargs):
        """Transfer functions over a grid of conditions; see datasets.transfer_table."""
        from .datasets import transfer_table

        return transfer_table(self, omegas, headings, **kwargs)


def open(name_or_path, config="{}", *, logger=None):  # noqa: A001 - the package's verb
    """Open a plugin and make one model: undertow.open("vortex", {"seed": 3})."""
    return Model(name_or_path, config, logger=logger)

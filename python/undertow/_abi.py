"""The C boundary: cffi in ABI mode over libundertow.so.

The declarations are read from the installed env.h and loader.h at import,
so there is one copy of the boundary (the C headers). The constants
(ENV_OK, ENV_CAP_*, ...) are read from the same headers' #defines.
"""

import os
import re

import cffi

try:  # written by CMake into the build tree's copy of this package
    from . import _location
except ImportError:  # pragma: no cover - a source checkout without a build
    _location = None


def _find(env_var, *candidates):
    for candidate in (os.environ.get(env_var),) + candidates:
        if candidate and os.path.exists(candidate):
            return candidate
    raise ImportError(
        f"undertow: cannot find {os.path.basename(candidates[-1])}; build the project "
        f"(cmake --build build), install it (cmake --install build), or set {env_var}"
    )


def _installed_library():
    """libundertow.so where the system's loader finds it (cmake --install)."""
    import ctypes.util

    name = ctypes.util.find_library("undertow")
    if not name:
        return None
    for folder in ("/usr/local/lib", "/usr/lib", "/usr/lib/x86_64-linux-gnu"):
        if os.path.exists(os.path.join(folder, name)):
            return os.path.join(folder, name)
    return None


_HERE = os.path.dirname(__file__)
_SOURCE_ROOT = os.path.normpath(os.path.join(_HERE, "..", ".."))
INCLUDE_DIR = _find(
    "UNDERTOW_INCLUDE_DIR",
    getattr(_location, "INCLUDE_DIR", None),
    os.path.join(_HERE, "include"),  # copied in by pip install
    os.path.join(_SOURCE_ROOT, "include"),
)
LIBRARY = _find(
    "UNDERTOW_LIBRARY",
    getattr(_location, "LIBRARY", None),
    _installed_library(),
    os.path.join(_SOURCE_ROOT, "build", "lib", "libundertow.so"),
)

_INTEGER_DEFINE = re.compile(r"^#define\s+(ENV_\w+)\s+(0x[0-9A-Fa-f]+|\d+)u?\b", re.M)


def _strip_to_declarations(text):
    """What cffi's cdef can parse: the header without comments, preprocessor
    lines (and the C++ and Windows branches they guard) or inline bodies."""
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    text = re.sub(r"\\\n", " ", text)
    text = re.sub(r"#if(def)?\s+(__cplusplus|defined\(_WIN32\)).*?#endif", " ", text, flags=re.S)
    text = re.sub(r"^\s*#.*$", " ", text, flags=re.M)
    text = text.replace("ENV_EXPORT", "")
    # static inline helpers (env_status_string) carry bodies cdef cannot take.
    out, i = [], 0
    for m in re.finditer(r"static\s+inline[^{;]*\{", text):
        if m.start() < i:
            continue
        out.append(text[i : m.start()])
        depth, j = 1, m.end()
        while depth:
            depth += {"{": 1, "}": -1}.get(text[j], 0)
            j += 1
        i = j
    out.append(text[i:])
    return "".join(out)


def _read(name):
    with open(os.path.join(INCLUDE_DIR, "undertow", name), encoding="utf-8") as f:
        return f.read()


_env_h, _loader_h, _radiation_h = _read("env.h"), _read("loader.h"), _read("radiation.h")

ffi = cffi.FFI()
ffi.cdef(_strip_to_declarations(_env_h))
ffi.cdef(_strip_to_declarations(_loader_h))
ffi.cdef(_strip_to_declarations(_radiation_h))
lib = ffi.dlopen(LIBRARY)

_joined = re.sub(r"\\\n", " ", re.sub(r"/\*.*?\*/", " ", _env_h, flags=re.S))
CONSTANTS = {name: int(value, 0) for name, value in _INTEGER_DEFINE.findall(_joined)}

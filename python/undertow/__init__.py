"""Undertow from Python: the C ABI (libundertow.so) through cffi.

    import undertow
    with undertow.open("vortex", {"seed": 3}) as model:
        uvw = model.current(0.0, xyz)          # (n, 3) m/s, world ENU

Frames and units are those of env.h (docs/abi.md). Ensembles on Dask are in
undertow.ensemble."""

from .errors import DiscardWarning, FatalError, UndertowError, UndertowWarning
from .model import CAPABILITIES, MODES, TERMS, Model, Plugin, open
from .radiation import RadiationStateSpace

__all__ = [
    "open",
    "Model",
    "Plugin",
    "RadiationStateSpace",
    "UndertowError",
    "FatalError",
    "UndertowWarning",
    "DiscardWarning",
    "TERMS",
    "MODES",
    "CAPABILITIES",
]

"""xarray views of a model: a current field as a CF dataset, and transfer
functions over a grid of wave conditions."""

import datetime as _dt
import math

import numpy as np
import xarray as xr

from .model import MODES, TERMS


def local_tangent_plane(lat0_deg, lon0_deg):
    """Metres per degree north and east at (lat0, lon0) on WGS 84: the map the
    currents plugin uses between longitude/latitude and world ENU
    (plugins/currents/include/undertow/currents/geodesy.hpp), so that a file
    written here lands on the same points when it is read back."""
    a, e2 = 6378137.0, 6.69437999014e-3
    phi = math.radians(lat0_deg)
    w = math.sqrt(1.0 - e2 * math.sin(phi) ** 2)
    meridional = a * (1.0 - e2) / w**3
    prime_vertical = a / w
    return meridional * math.pi / 180.0, prime_vertical * math.cos(phi) * math.pi / 180.0


def _epoch(epoch):
    text = epoch.replace("Z", "+00:00")
    moment = _dt.datetime.fromisoformat(text)
    if moment.tzinfo is None:
        raise ValueError(f"epoch {epoch!r} needs a time zone (write Z for UTC)")
    return moment.astimezone(_dt.timezone.utc).replace(tzinfo=None)


def field(model, t, x, y, z, *, origin=(0.0, 0.0), epoch="1970-01-01T00:00:00Z"):
    """The current at every (t, z, y, x) of a grid, as a CF-1.8 Dataset.

    t: times in s since the model's epoch; x, y: metres east and north of
    origin (lat_deg, lon_deg); z: metres up (water is z < 0); epoch: the
    model's epoch (ISO 8601), which labels the time axis. The dataset's
    dimensions are time, depth (positive down), lat and lon, as the
    currents plugin's grid source reads them; x and y ride along in metres.
    `to_netcdf` writes a file that source reads back."""
    t, x, y, z = (np.atleast_1d(np.asarray(a, dtype=np.float64)) for a in (t, x, y, z))
    for name, axis in (("x", x), ("y", y), ("z", z)):
        if axis.ndim != 1 or axis.size == 0 or not np.all(np.diff(axis) != 0):
            raise ValueError(f"field: {name} must be a non-empty 1-D axis without repeats")
    zz, yy, xx = np.meshgrid(z, y, x, indexing="ij")
    points = np.stack([xx.ravel(), yy.ravel(), zz.ravel()], axis=1)
    uvw = np.empty((t.size,) + zz.shape + (3,))
    for i, ti in enumerate(t):
        uvw[i] = model.current(ti, points).reshape(zz.shape + (3,))
    north, east = local_tangent_plane(*origin)
    base = np.datetime64(_epoch(epoch), "ns")
    times = base + np.round(t * 1e9).astype("timedelta64[ns]")
    dims = ("time", "depth", "lat", "lon")
    velocity = {
        "u": ("eastward_sea_water_velocity", "eastward current"),
        "v": ("northward_sea_water_velocity", "northward current"),
        "w": ("upward_sea_water_velocity", "upward current"),
    }
    data = {
        name: (dims, uvw[..., k], {"standard_name": std, "long_name": long, "units": "m s-1"})
        for k, (name, (std, long)) in enumerate(velocity.items())
    }
    ds = xr.Dataset(
        data,
        coords={
            "time": ("time", times, {"standard_name": "time", "axis": "T"}),
            "depth": ("depth", -z, {"standard_name": "depth", "units": "m", "positive": "down", "axis": "Z"}),
            "lat": ("lat", origin[0] + y / north, {"standard_name": "latitude", "units": "degrees_north"}),
            "lon": ("lon", origin[1] + x / east, {"standard_name": "longitude", "units": "degrees_east"}),
            "x": ("lon", x, {"long_name": "metres east of the origin (world ENU)", "units": "m"}),
            "y": ("lat", y, {"long_name": "metres north of the origin (world ENU)", "units": "m"}),
        },
        attrs={
            "Conventions": "CF-1.8",
            "title": f"current from {model.plugin_id} {model.plugin_version}",
            # The plugin's name, not the machine's path of its library.
            "source": f"{model.plugin_id} {model.plugin_version} (undertow)",
            "undertow_config": model.config,
            "origin_lat_deg": float(origin[0]),
            "origin_lon_deg": float(origin[1]),
        },
    )
    ds["time"].encoding.update({"units": f"seconds since {_epoch(epoch).isoformat(sep=' ')}", "dtype": "float64"})
    return ds


def transfer_table(model, omegas, headings, *, speeds=(0.0,), submergences=(5.0,), radiation=False):
    """env_wave_transfer over every (omega rad/s, heading rad, speed m/s,
    submergence m) as a
    Dataset: `transfer` (complex, per metre of wave amplitude) by term and
    mode; with radiation=True also `added_mass` and `damping` (6 x 6) at each
    condition's encounter frequency. Complex values do not go into classic
    NetCDF: split them with .real and .imag before `to_netcdf`."""
    axes = {name: np.atleast_1d(np.asarray(v, dtype=np.float64)) for name, v in
            (("omega", omegas), ("heading", headings), ("speed", speeds), ("submergence", submergences))}
    shape = tuple(a.size for a in axes.values())
    transfer = np.empty(shape + (len(TERMS), len(MODES)), dtype=np.complex128)
    added = np.empty(shape + (6, 6)) if radiation else None
    damping = np.empty(shape + (6, 6)) if radiation else None
    for index in np.ndindex(*shape):
        condition = [axes[name][i] for name, i in zip(axes, index)]
        transfer[index] = model.wave_transfer(*condition)
        if radiation:
            added[index], damping[index] = model.radiation(*condition)
    dims = tuple(axes)
    coords = {
        "omega": ("omega", axes["omega"], {"long_name": "absolute wave frequency", "units": "rad s-1"}),
        "heading": ("heading", axes["heading"], {"long_name": "wave heading from body +x (pi: head seas)", "units": "rad"}),
        "speed": ("speed", axes["speed"], {"long_name": "forward speed", "units": "m s-1"}),
        "submergence": ("submergence", axes["submergence"], {"long_name": "depth of the body origin", "units": "m"}),
        "term": ("term", list(TERMS)),
        "mode": ("mode", list(MODES)),
    }
    mode_units = "N m-1 (surge, sway, heave); N m m-1 (roll, pitch, yaw)"
    data = {"transfer": (dims + ("term", "mode"), transfer, {"long_name": "load per metre of wave amplitude, phase lead over the crest at the body origin", "units": mode_units})}
    if radiation:
        coords["mode_j"] = ("mode_j", list(MODES))
        data["added_mass"] = (dims + ("mode", "mode_j"), added, {"units": "kg, kg m, kg m2 by mode pair"})
        data["damping"] = (dims + ("mode", "mode_j"), damping, {"units": "kg s-1, kg m s-1, kg m2 s-1 by mode pair"})
    return xr.Dataset(data, coords=coords, attrs={"title": f"wave loads from {model.plugin_id} {model.plugin_version}", "undertow_config": model.config, "frame": "body FLU, moments about the body origin"})

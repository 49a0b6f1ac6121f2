"""xarray out: a vortex field written as a CF NetCDF file by xarray and read
back by the currents plugin's grid source (the C NetCDF reader, which no
Python wrote), and transfer tables against the single calls."""

import json

import numpy as np
import pytest
import xarray as xr

import undertow


def test_a_field_written_as_cf_netcdf_is_read_back_by_the_currents_plugin(tmp_path):
    x = np.linspace(-400.0, 400.0, 17)
    y = np.linspace(-300.0, 300.0, 13)
    z = np.array([-2.0, -15.0, -40.0])
    t = np.array([0.0, 1800.0, 3600.0])
    origin, epoch = (36.8, -121.9), "2026-03-01T00:00:00Z"
    with undertow.open("vortex", {"seed": 5}) as vortex:
        ds = vortex.field(t, x, y, z, origin=origin, epoch=epoch)
    assert ds.u.attrs["standard_name"] == "eastward_sea_water_velocity"
    assert ds.u.dims == ("time", "depth", "lat", "lon")
    path = tmp_path / "vortex_field.nc"
    ds.to_netcdf(path)

    config = {
        "epoch": epoch,
        "origin": {"lat_deg": origin[0], "lon_deg": origin[1]},
        "sources": [{"type": "grid", "file": str(path), "time_interpolation": "linear"}],
    }
    zz, yy, xx = np.meshgrid(z, y, x, indexing="ij")
    nodes = np.stack([xx.ravel(), yy.ravel(), zz.ravel()], axis=1)
    with undertow.open("currents", config) as grid:
        # The grid source keeps its values in single precision and
        # interpolates in double: the answer is the file's values rounded to
        # float32, at the nodes (weights 0 and 1 up to the rounding of metres
        # -> degrees -> metres, a few 1e-12 m/s here, far below a float32
        # ulp of 7e-9 m/s) and halfway between two times.
        stored = np.stack([ds.u.values, ds.v.values], axis=-1).astype(np.float32).astype(np.float64)
        for i, ti in enumerate(t):
            got = grid.current(ti, nodes).reshape(zz.shape + (3,))
            np.testing.assert_allclose(got[..., :2], stored[i], rtol=0, atol=1e-10)
        mid = grid.current(900.0, nodes).reshape(zz.shape + (3,))[..., :2]
        np.testing.assert_allclose(mid, 0.5 * (stored[0] + stored[1]), rtol=0, atol=1e-10)
    back = xr.open_dataset(path)
    assert "/" not in back.attrs["source"], back.attrs["source"]  # no machine path in a file
    assert str(back.time.values[1]).startswith("2026-03-01T00:30")
    assert json.loads(back.attrs["undertow_config"]) == {"seed": 5}


def test_every_node_of_a_written_field_is_read_back_edges_included(tmp_path):
    # Issue 29: metres -> degrees -> metres lands an edge node within rounding
    # outside the grid, and the currents plugin gave NaN there (37 of 40 such
    # random grids lost a node).
    for trial in range(20):
        rng = np.random.default_rng(trial)
        x, y = np.sort(rng.uniform(-5000, 5000, 5)), np.sort(rng.uniform(-5000, 5000, 4))
        z, t = np.array([-3.0, -20.0]), np.array([0.0, 600.0])
        origin = (float(rng.uniform(-60, 60)), float(rng.uniform(-170, 170)))
        with undertow.open("vortex", {"seed": 5}) as vortex:
            ds = vortex.field(t, x, y, z, origin=origin, epoch="2026-03-01T00:00:00Z")
        path = tmp_path / f"field_{trial}.nc"
        ds.to_netcdf(path)
        config = {"epoch": "2026-03-01T00:00:00Z", "origin": {"lat_deg": origin[0], "lon_deg": origin[1]},
                  "sources": [{"type": "grid", "file": str(path)}]}
        zz, yy, xx = np.meshgrid(z, y, x, indexing="ij")
        nodes = np.stack([xx.ravel(), yy.ravel(), zz.ravel()], axis=1)
        with undertow.open("currents", config) as grid:
            got = grid.current(0.0, nodes)
        assert not np.isnan(got).any(), f"trial {trial}: {np.isnan(got[:, 0]).sum()} nodes lost"


def test_field_refuses_bad_axes():
    with undertow.open("uniform", "{}") as model:
        with pytest.raises(ValueError, match="x must be"):
            model.field(0.0, [0.0, 0.0], [0.0], [-1.0])
        with pytest.raises(ValueError, match="time zone"):
            model.field(0.0, [0.0], [0.0], [-1.0], epoch="2026-01-01T00:00:00")


def test_transfer_table_holds_the_single_calls():
    omegas, headings = [0.6, 1.2, 2.0], [0.0, np.pi / 2, np.pi]
    with undertow.open("waves", "{}") as model:
        table = model.transfer_table(omegas, headings, speeds=[0.0, 1.5], submergences=[3.0, 8.0], radiation=True)
        assert table.transfer.dims == ("omega", "heading", "speed", "submergence", "term", "mode")
        assert list(table.term.values) == list(undertow.TERMS)
        one = table.transfer.sel(omega=1.2, heading=np.pi, speed=1.5, submergence=8.0).values
        np.testing.assert_array_equal(one, model.wave_transfer(1.2, np.pi, 1.5, 8.0))
        a, b = model.radiation(2.0, 0.0, 0.0, 3.0)
        np.testing.assert_array_equal(table.added_mass.sel(omega=2.0, heading=0.0, speed=0.0, submergence=3.0), a)
        np.testing.assert_array_equal(table.damping.sel(omega=2.0, heading=0.0, speed=0.0, submergence=3.0), b)

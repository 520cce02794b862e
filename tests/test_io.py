"""Dataset conventions: units everywhere, atomic writes, identical bytes for identical inputs."""

import numpy as np
import pytest
import xarray as xr

from xr3model import CraftParams
from xr3model.study import io


def small():
    return xr.Dataset({"draft_in": ("speed_kts", np.array([8.4, 8.5]))}, coords={"speed_kts": [10.0, 20.0]})


def test_annotate_sets_units_and_refuses_unknown_names():
    ds = io.annotate(small())
    assert ds.draft_in.attrs["units"] == "in" and ds.speed_kts.attrs["units"] == "kt"
    with pytest.raises(KeyError, match="mystery"):
        io.annotate(small().assign(mystery=("speed_kts", [1.0, 2.0])))


def test_write_is_atomic(tmp_path, monkeypatch):
    target = tmp_path / "out.nc"

    def broken(self, path, **kw):
        open(path, "wb").write(b"half a file")
        raise OSError("disk full")

    monkeypatch.setattr(xr.Dataset, "to_netcdf", broken)
    with pytest.raises(OSError, match="disk full"):
        io.write_netcdf(io.annotate(small()), target)
    assert list(tmp_path.iterdir()) == []                         # nothing half-written is left


def test_same_inputs_same_bytes(tmp_path):
    ds = io.provenance(io.annotate(small()), CraftParams(speed_kts=30.0), "demo", dt_s=0.05)
    a, b = io.write_netcdf(ds, tmp_path / "a.nc"), io.write_netcdf(ds, tmp_path / "b.nc")
    assert a.read_bytes() == b.read_bytes()
    back = xr.open_dataset(a)
    assert back.attrs["param_speed_kts"] == 30.0 and back.attrs["param_speed_kts_units"] == "kt"
    assert back.attrs["command"] == "xr3 studies run demo -p speed_kts 30.0 -p dt_s 0.05"
    assert len(back.attrs["environment_lock_sha256"]) == 64


def test_cf_attributes_are_machine_readable_by_cf_xarray():
    """CF: a time axis, standard names where CF has one, units on every number and none on a label."""
    import cf_xarray  # noqa: F401  (registers the .cf accessor)
    from xr3model.study import registry
    tv = registry.run("time_validation", {"t_end_s": 0.3, "dt_s": 0.1})
    assert tv.cf["time"].name == "time_s" and tv.cf.axes["T"] == ["time_s"]
    assert tv.cf["platform_pitch"].name == "theta_deg" and tv.cf["platform_pitch_rate"].name == "omega_deg_s"
    cross = registry.run("bode_cross", {"n_frequencies": 20})
    assert cross.cf["platform_speed_wrt_sea_water"].name == "speed_kts"
    assert "units" not in cross.hull_wavenumber.attrs
    for ds in (tv, cross):
        for name in list(ds.data_vars) + list(ds.coords):
            if ds[name].dtype.kind in "fciu":
                assert ds[name].attrs["units"], name


def test_complex_variables_round_trip_with_infinite_and_nan_parts(tmp_path):
    """Complex values are stored as real and imaginary parts and joined on reading, each part kept as it
    was (an infinite imaginary part must not turn the real part into NaN, as real + 1j·inf would)."""
    g = np.array([[1 - 2j, complex(3.0, np.inf)], [complex(np.nan, 1.0), complex(-np.inf, 0.0)]])
    ds = io.annotate(xr.Dataset({"gap_loop": (("speed_kts", "nyquist_omega"), g)},
                                coords={"speed_kts": [10.0, 20.0], "nyquist_omega": [1.0, 2.0]}))
    back = io.open_dataset(io.write_netcdf(ds, tmp_path / "c.nc")).gap_loop
    assert back.dtype == complex and back.dims == ("speed_kts", "nyquist_omega")
    np.testing.assert_array_equal(back.values.real, g.real)
    np.testing.assert_array_equal(back.values.imag, g.imag)
    assert back.attrs["units"] == "1" and "complex_part" not in back.attrs

"""CraftParams: thesis defaults and rejection of bad values, each error naming the parameter."""

import math

import numpy as np
import pytest

from xr3model import CraftParams
from xr3model.sea import waves
from xr3model.params import describe, field_names


def test_defaults_are_the_thesis_operating_point(params):
    # ch. IV.B: 6500 lb at 20 kts; table: A1=.390, C_la=1.5, Ws0=.27, Mf0=-1875
    assert (params.weight_lbf, params.speed_kts) == (6500.0, 20.0)
    assert (params.al_ft2, params.cla, params.ws0_ft, params.mf0_ft_lbf) == (0.390, 1.5, 0.27, -1875.0)
    assert params.speed_ft_s == pytest.approx(33.6)          # listings: V=1.68*V
    assert params.mass_slug == pytest.approx(6500 / 32.0)


def test_every_field_documents_unit_range_and_source():
    for name in field_names():
        d = describe(name)
        assert d["unit"] is not None and d["doc"] and d["source"], name
        assert d["lo"] <= d["default"] <= d["hi"], name


@pytest.mark.parametrize("name, value, words", [
    ("weight_lbf", -5.0, "out of range"),
    ("weight_lbf", 0.0, "out of range"),
    ("speed_kts", -1.0, "out of range"),
    ("speed_kts", math.nan, "not finite"),
    ("iyy_slug_ft2", math.inf, "not finite"),
    ("xcg_ft", 10.0, "off the hull"),
    ("xcp_ft", -10.5, "off the hull"),
    ("weight_lbf", "heavy", "real number"),
    ("speed_kts", True, "real number"),
    ("n_fans", 5.5, "integer"),
])
def test_bad_values_raise_naming_the_parameter(name, value, words):
    with pytest.raises(ValueError) as err:
        CraftParams(**{name: value})
    message = str(err.value)
    assert message.startswith(f"{name}=") and words in message


def test_hull_bound_follows_length():
    assert CraftParams(length_ft=30.0, xcg_ft=12.0).xcg_ft == 12.0
    with pytest.raises(ValueError, match=r"xcp_ft=9\.0 is off the hull.*length_ft/2"):
        CraftParams(length_ft=18.0, xcp_ft=9.0)


def test_replace_rejects_unknown_name_and_validates():
    p = CraftParams()
    with pytest.raises(ValueError, match="unknown parameter 'weight'.*weight_lbf"):
        p.replace(weight=6000)
    with pytest.raises(ValueError, match="weight_lbf"):
        p.replace(weight_lbf=-1)
    assert p.replace(speed_kts=np.float64(30)).speed_kts == 30


def test_from_mapping_takes_only_craft_fields():
    p = CraftParams.from_mapping({"speed_kts": 10.0, "results_dir": "x", "wstep_lbf": 100.0})
    assert p == CraftParams(speed_kts=10.0)


def test_speed_is_converted_as_the_listings_do_not_by_the_exact_knot():
    """The listings convert V=1.68*V; the international knot (1852 m/h, 0.3048 m/ft) is 1.687810 ft/s, so
    the listing's speeds are 0.463 % low.  The thesis's own pair of numbers tells the two apart: ch. V.E.1.a,
    "A very sharp null occurs at 8.36 rad/sec ... at an incident wave frequency of 3.15 rad/sec" at 10 kts,
    ahead seas, through (V-8) with G = 32.0."""
    exact_fps_per_knot = 1852.0 / 0.3048 / 3600.0
    for v in (10.0, 20.0, 35.0):
        ratio = CraftParams(speed_kts=v).speed_ft_s / (v * exact_fps_per_knot)
        assert ratio - 1 == pytest.approx(-0.00463, abs=1e-5)            # 1.68 / 1.687810 - 1
    p = CraftParams(speed_kts=10.0)
    ours = float(waves.encounter_frequency(p, 3.15, 10.0, 180.0))
    exact = 3.15 + 3.15**2 * 10.0 * exact_fps_per_knot / p.g_ft_s2          # (V-8) with the exact knot: 8.3835
    assert abs(ours - 8.36) <= 0.005                                      # printed to 0.01
    assert abs(exact - 8.36) > 0.005                                      # the exact knot would have printed 8.38

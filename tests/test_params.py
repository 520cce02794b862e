"""CraftParams: thesis defaults and rejection of bad values, each error naming the parameter."""

import math

import numpy as np
import pytest

from xr3model import CraftParams
from xr3model.params import FPS_PER_KNOT, describe, field_names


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
    assert FPS_PER_KNOT == 1.68

import pytest

from xr3model import CraftParams, linearize, trim


@pytest.fixture(scope="session")
def params():
    return CraftParams()


@pytest.fixture(scope="session")
def op(params):
    return trim(params)


@pytest.fixture(scope="session")
def model(op):
    return linearize(op)

import pytest

import reebcat
from helpers import CATALOG


@pytest.fixture(scope="session")
def catalog():
    """The published catalogue (binary form: the same entries as the JSON, faster to load)."""
    return reebcat.Catalog.load(CATALOG)

from pathlib import Path

import pytest

FIXTURES = Path(__file__).parent / "fixtures"
SRTM = FIXTURES / "srtm_tamalpais.tif"
GLOBE = FIXTURES / "globe_karakoram.npz"


@pytest.fixture
def srtm_path() -> Path:
    return SRTM


@pytest.fixture
def globe_path() -> Path:
    return GLOBE


@pytest.fixture(autouse=True)
def _private_cache(tmp_path_factory, monkeypatch):
    """Every test gets the same session-wide cache folder, never the user's."""
    monkeypatch.setenv("TERRASKETCH_CACHE", str(tmp_path_factory.getbasetemp() / "cache"))

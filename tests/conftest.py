import contextlib
import os
from pathlib import Path

import pytest

# The README's test command runs the tests on every core (pytest-xdist, one worker per core).
# Each worker then gets its share of the cores for torch (and the commands tests start),
# instead of every worker's threads fighting over all of them: set before torch is imported.
if os.environ.get("PYTEST_XDIST_WORKER_COUNT"):
    _share = max(1, (os.cpu_count() or 1) // int(os.environ["PYTEST_XDIST_WORKER_COUNT"]))
    os.environ.setdefault("OMP_NUM_THREADS", str(_share))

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


def _srtm_dataset(tmp_path_factory, name: str, **params):
    from terrasketch.data.build import BuildParams, build_dataset
    out = tmp_path_factory.mktemp(name) / "ds"
    build_dataset(out, [str(SRTM)], BuildParams(min_relief=50, **params), workers=1, progress=False)
    return out


@pytest.fixture(scope="session")
def tiny_dataset(tmp_path_factory):
    """A real 64 px dataset from the SRTM fixture (seconds to build)."""
    return _srtm_dataset(tmp_path_factory, "tiny-ds", size=64, stride=32, block_patches=2, buffer=16,
                         val_fraction=0.2, test_fraction=0.2)


@pytest.fixture(scope="session")
def dataset_128(tmp_path_factory):
    """A real 128 px dataset (the shipped model's size) from the SRTM fixture: a few patches."""
    return _srtm_dataset(tmp_path_factory, "ds128", size=128, stride=128, block_patches=1, buffer=0,
                         val_fraction=0.25, test_fraction=0.25)


@pytest.fixture(scope="session")
def shipped_pipeline():
    from terrasketch import TerrainPipeline
    return TerrainPipeline.from_pretrained()


@pytest.fixture(scope="session")
def tiny_spatial(tmp_path_factory, tiny_dataset):
    """The default kind trained for a few steps on real 64 px patches (once per session):
    (run folder, its pipeline)."""
    from terrasketch import TerrainPipeline
    from terrasketch.train import load_config, run
    cfg = load_config("tiny-spatial")
    cfg.dataset = str(tiny_dataset)
    out = tmp_path_factory.mktemp("tiny-spatial") / "run"
    run(cfg, out, progress=False)
    return out, TerrainPipeline.from_pretrained(out / "model")


@pytest.fixture(scope="session")
def paper_pipeline():
    """The paper's two-stage model as shipped beside the default (`weights/cpu-128`): a real
    trained patch model, for tiling and the paper's code paths."""
    from terrasketch import TerrainPipeline
    from terrasketch.pipeline import shipped_model_dir
    return TerrainPipeline.from_pretrained(shipped_model_dir("cpu-128"))


@contextlib.contextmanager
def serving(app):
    """``app`` on a real uvicorn server on a free loopback port, in a thread: yields the port."""
    import socket
    import threading
    import time

    import uvicorn
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    srv = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning"))
    t = threading.Thread(target=srv.run, daemon=True)
    t.start()
    deadline = time.time() + 30
    while not srv.started:
        assert time.time() < deadline, "the server did not start"
        time.sleep(0.05)
    try:
        yield port
    finally:
        srv.should_exit = True
        t.join(10)


def pytest_collection_modifyitems(config, items):
    """On several workers the long tests start first, so that none is left running alone at
    the end (collection order otherwise puts training and the browser last)."""
    if os.environ.get("PYTEST_XDIST_WORKER_COUNT"):
        items.sort(key=lambda item: item.get_closest_marker("slow") is None)

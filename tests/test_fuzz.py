"""Property and fuzz tests (hypothesis): the map decoder and the upload endpoints meet any
input with either a valid result or a one-line user error, never a crash."""

import base64
import io
import json

import numpy as np
import pytest
from fastapi.testclient import TestClient
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from PIL import Image

from terrasketch.app.server import Samples, create_app
from terrasketch.errors import TerrasketchError
from terrasketch.sketch.drawing import load_map, resize_map
from terrasketch.sketch.encoding import band_levels, decode_bands

FUZZ = settings(max_examples=60, deadline=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
LEVELS = set(band_levels(4).tolist())


def _png(arr) -> bytes:
    buf = io.BytesIO()
    Image.fromarray(arr).save(buf, format="PNG")
    return buf.getvalue()


REAL_PNG = _png(Samples().maps[0])


def _check_map(m: np.ndarray, size: int) -> None:
    assert m.shape == (size, size, 3) and m.dtype == np.uint8
    assert set(np.unique(m[..., 1]).tolist()) <= LEVELS | {0}
    assert set(np.unique(m[..., 0]).tolist()) <= {0, 255}
    assert set(np.unique(m[..., 2]).tolist()) <= {0, 255}


@FUZZ
@given(arrays(np.uint8, st.tuples(st.integers(8, 48), st.integers(8, 48), st.sampled_from([3, 4]))),
       st.sampled_from([16, 64, 128]))
def test_any_rgb_array_decodes_to_a_valid_map_or_is_refused_as_no_map(arr, size):
    try:
        topo = load_map(arr)
    except TerrasketchError as e:          # noise is mostly half red or blue: said so
        assert "does not look like a topographic map" in str(e)
        return
    _check_map(resize_map(topo, size), size)


@FUZZ
@given(arrays(np.uint8, st.tuples(st.integers(8, 48), st.integers(8, 48), st.just(3)),
              elements=st.sampled_from([0, 63, 127, 191, 255])), st.sampled_from([16, 64, 128]))
def test_any_array_in_the_map_colours_is_a_map(arr, size):
    arr[..., 0] = np.where(arr[..., 0] > 127, 255, 0)           # strokes are on or off,
    arr[..., 2] = np.where((arr[..., 2] > 127) & (arr[..., 0] == 0), 255, 0)   # and apart
    _check_map(resize_map(load_map(arr), size), size)


@FUZZ
@given(arrays(np.uint8, st.tuples(st.integers(1, 40), st.integers(1, 40))))
def test_decode_bands_is_total(green):
    idx = decode_bands(green, 4)
    assert idx.shape == green.shape and idx.min() >= -1 and idx.max() <= 3
    painted = green >= 63 // 2
    assert (idx[painted] >= 0).all() and (idx[~painted] == -1).all()


@FUZZ
@given(arrays(np.uint8, st.tuples(st.integers(1, 12), st.integers(1, 12), st.integers(1, 5))) |
       arrays(np.uint16, st.tuples(st.integers(1, 12), st.integers(1, 12))) |
       arrays(np.float32, st.tuples(st.integers(1, 12), st.integers(1, 12), st.just(3))))
def test_wrong_arrays_are_user_errors(arr):
    ok = arr.dtype == np.uint8 and arr.ndim == 3 and arr.shape[2] in (3, 4) and min(arr.shape[:2]) >= 8
    if ok:
        try:
            load_map(arr)
        except TerrasketchError as e:
            assert "does not look like a topographic map" in str(e)
    else:
        with pytest.raises(TerrasketchError):
            load_map(arr)


def _mutate(data: bytes, edits) -> bytes:
    b = bytearray(data)
    for pos, val in edits:
        b[pos % len(b)] = val
    return bytes(b)


@pytest.fixture(scope="module")
def client(shipped_pipeline):
    return TestClient(create_app(shipped_pipeline))   # a server error would raise here


def _answer_ok(r) -> None:
    assert r.status_code == 200 or 400 <= r.status_code < 500, r.status_code
    if r.status_code != 200:
        msg = r.json()["detail"]
        assert isinstance(msg, str) and msg and "\n" not in msg


@FUZZ
@given(st.binary(max_size=2048) | st.lists(st.tuples(st.integers(0, 10**6), st.integers(0, 255)),
                                           min_size=1, max_size=20).map(lambda e: _mutate(REAL_PNG, e)))
def test_map_upload_endpoint_never_crashes(client, body):
    r = client.post("/api/map", content=body)
    _answer_ok(r)
    if r.status_code == 200:
        m = np.asarray(Image.open(io.BytesIO(base64.b64decode(r.json()["map"].split(",")[1]))).convert("RGB"))
        _check_map(m, 128)


@FUZZ
@given(st.fixed_dictionaries({}, optional={
    "map": st.one_of(st.text(max_size=30), st.just("data:image/png;base64," + base64.b64encode(REAL_PNG).decode()),
                     st.integers(), st.none()),
    "seed": st.one_of(st.integers(-5, 2**64), st.floats(allow_nan=True), st.text(max_size=5), st.none()),
    "temperature": st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-3, 10)),
    "g": st.one_of(st.floats(-1, 2), st.none()),
    "map_b": st.one_of(st.text(max_size=10), st.none()),
}))
def test_generate_endpoint_never_crashes(client, body):
    # sent as Python writes JSON, NaN and Infinity tokens included: the server must refuse them
    _answer_ok(client.post("/api/generate", content=json.dumps(body),
                           headers={"Content-Type": "application/json"}))


@FUZZ
@given(st.lists(st.tuples(st.integers(0, 10**6), st.integers(0, 255)), min_size=1, max_size=12),
       st.sampled_from(["dem.tif", "dem.npz", "dem.png", "dem.hgt"]))
def test_dem_upload_endpoint_never_crashes(client, srtm_path, edits, name):
    r = client.post(f"/api/map/from-dem?filename={name}", content=_mutate(srtm_path.read_bytes(), edits))
    _answer_ok(r)


POSTS = ["/api/generate", "/api/variants", "/api/export", "/api/animation"]


@pytest.mark.parametrize("path", POSTS)
@pytest.mark.parametrize("body", [b"", b"not json", b"[]", b"{}", b'{"map": 5}', b'{"map": "AAAA", "n": "six"}',
                                  b'{"map": "data:text/plain,hello"}', b"\xff\xfe garbage"])
def test_every_json_endpoint_refuses_garbage(client, path, body):
    r = client.post(path, content=body, headers={"Content-Type": "application/json"})
    assert 400 <= r.status_code < 500
    _answer_ok(r)


def test_samples_endpoint_checks_its_seed(client):
    for q in ("-1", "abc", str(2**64)):
        r = client.get(f"/api/samples/random?seed={q}")
        assert r.status_code == 422
        _answer_ok(r)

"""The app's HTTP API on the shipped model, through FastAPI's test client (real pipeline,
real uploads, real exporters)."""

import base64
import io
import json
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fastapi.testclient import TestClient
from PIL import Image

from terrasketch.app.schemas import GenerateAnswer, VariantsAnswer
from terrasketch.app.server import Samples, create_app
from terrasketch.geo import read_dem, read_dem_bytes
from terrasketch.shipped import SHIPPED
from tests.conftest import serving


@pytest.fixture(scope="module")
def client(shipped_pipeline):
    return TestClient(create_app(shipped_pipeline))


@pytest.fixture(scope="module")
def real_maps():
    return Samples().maps


def png_bytes(arr) -> bytes:
    buf = io.BytesIO()
    Image.fromarray(arr).save(buf, format="PNG")
    return buf.getvalue()


def data_url(arr) -> str:
    return "data:image/png;base64," + base64.b64encode(png_bytes(arr)).decode()


def heights(r: dict) -> np.ndarray:
    return np.frombuffer(base64.b64decode(r["data"]), "<f4").reshape(r["height"], r["width"])


def held_after(held: np.ndarray, a: dict) -> np.ndarray:
    """The terrain a client holds after the answer ``a`` to a request with its ``held`` as base:
    the whole answer, or its box pasted into a copy of ``held``."""
    if a["box"] is None:
        return heights(a)
    t, b, left, right = a["box"]
    out = held.copy()
    out[t:b, left:right] = np.frombuffer(base64.b64decode(a["data"]), "<f4").reshape(b - t, right - left)
    return out


def detail(resp) -> str:
    msg = resp.json()["detail"]
    assert isinstance(msg, str) and "\n" not in msg and "Traceback" not in msg
    return msg


def test_info_and_page(client):
    info = client.get("/api/info").json()
    assert info["model"] == SHIPPED and info["size"] == 128 and info["band_levels"] == [63, 127, 191, 255]
    assert info["latent"] and info["samples"] == len(Samples())
    assert info["one_pass"]                               # large canvases: one pass, no tiles
    page = client.get("/")
    assert page.status_code == 200 and '<canvas id="map"' in page.text
    assert client.get("/static/vendor/three.bundle.js").status_code == 200
    assert "/api/generate" in client.get("/openapi.json").json()["paths"]


def test_info_says_a_patch_model_tiles(paper_pipeline):
    with TestClient(create_app(paper_pipeline)) as c:
        assert c.get("/api/info").json()["one_pass"] is False


def test_generate_is_the_pipeline(client, shipped_pipeline, real_maps):
    m = real_maps[0]
    r = client.post("/api/generate", json={"map": data_url(m)})
    assert r.status_code == 200
    h = heights(r.json())
    assert h.shape == (128, 128) and 0 <= h.min() and h.max() <= 1
    # the answer is written by hand (no JSON encoder over the base64): it is still the schema's
    assert r.headers["content-type"] == "application/json"
    assert GenerateAnswer.model_validate(r.json()).width == 128
    assert np.array_equal(h, shipped_pipeline.generate(m).height)
    s = heights(client.post("/api/generate", json={"map": data_url(m), "seed": 7, "temperature": 0.5}).json())
    assert np.array_equal(s, shipped_pipeline.generate(m, seed=7, temperature=0.5).height)
    assert not np.array_equal(s, h)
    # made for the pixel size asked for: a smoother terrain on fine pixels
    f = heights(client.post("/api/generate", json={"map": data_url(m), "pixel_size": 30}).json())
    assert np.array_equal(f, shipped_pipeline.generate(m, pixel_size=30).height) and not np.array_equal(f, h)


def test_an_answer_against_a_base_carries_only_what_changed(client, shipped_pipeline, real_maps):
    """With the token of the terrain a client holds as ``base``, a stroke's answer is the box
    that differs, and pasted into the base it is the whole terrain to 1e-6, after one edit
    and after several; the same map again is an empty box; an unknown base, another size or
    no base gets a whole answer."""
    m = np.asarray(Image.fromarray(real_maps[4]).resize((512, 512), Image.NEAREST))
    first = client.post("/api/generate", json={"map": data_url(m)}).json()
    assert first["box"] is None and len(first["token"]) == 16
    edited = m.copy()
    edited[300:306, 200:330, 0] = 255                      # a ridge ...
    edited[300:306, 200:330, 2] = 0
    r = client.post("/api/generate", json={"map": data_url(edited), "base": first["token"]})
    assert GenerateAnswer.model_validate(r.json()).box is not None
    a = r.json()
    t, b, left, right = a["box"]
    assert 0 < (b - t) * (right - left) < 0.6 * 512 * 512 and t <= 300 and b >= 306   # ... changes around it only
    part = np.frombuffer(base64.b64decode(a["data"]), "<f4").reshape(b - t, right - left)
    pasted = heights(first).copy()
    pasted[t:b, left:right] = part
    # the same terrain as a whole answer (the server's edit cache holds it) to 1e-6, in the box
    # bit for bit; and the edit cache's terrain is a full regeneration's to float rounding
    whole = heights(client.post("/api/generate", json={"map": data_url(edited)}).json())
    np.testing.assert_allclose(pasted, whole, atol=1e-6, rtol=0)
    np.testing.assert_array_equal(pasted[t:b, left:right], whole[t:b, left:right])
    np.testing.assert_allclose(pasted, shipped_pipeline.generate(edited).height, atol=1e-5)
    token, held, boxes = a["token"], pasted, 0
    for k in range(4):                                     # edits in a row: the page never drifts
        edited[100 + 40 * k:104 + 40 * k, 60:200, 2] = 255
        a = client.post("/api/generate", json={"map": data_url(edited), "base": token}).json()
        held = held_after(held, a)
        token, boxes = a["token"], boxes + (a["box"] is not None)
        np.testing.assert_allclose(held, shipped_pipeline.generate(edited, edits=None).height, atol=2e-5, rtol=0)
        np.testing.assert_allclose(held, heights(client.post("/api/generate", json={"map": data_url(edited)}).json()),
                                   atol=1e-6, rtol=0)
    assert boxes >= 3
    same = client.post("/api/generate", json={"map": data_url(edited), "base": token}).json()
    assert same["box"] == [0, 0, 0, 0] and same["data"] == ""
    for body in ({"map": data_url(edited), "base": "0123abcd"}, {"map": data_url(edited)},
                 {"map": data_url(real_maps[4]), "base": a["token"]}):
        full = client.post("/api/generate", json=body).json()
        assert full["box"] is None and heights(full).shape == (full["height"], full["width"])
    assert client.post("/api/generate", json={"map": data_url(m), "base": "not hex!"}).status_code == 422


def test_a_binary_answer_is_the_json_answer_as_raw_floats(client, real_maps):
    """Asked with ``Accept: application/octet-stream`` (the page's form), /api/generate answers
    the same terrain as raw float32 with the other fields in a header: whole, and as a box
    against a base; a sample of it too; errors stay JSON."""
    raw = {"Accept": "application/octet-stream"}

    def binary(body):
        r = client.post("/api/generate", json=body, headers=raw)
        assert r.status_code == 200 and r.headers["content-type"] == "application/octet-stream"
        head = json.loads(r.headers["x-terrasketch-heights"])
        return head, np.frombuffer(r.content, "<f4")
    m = np.asarray(Image.fromarray(real_maps[2]).resize((512, 512), Image.NEAREST))
    head, h = binary({"map": data_url(m)})
    as_json = client.post("/api/generate", json={"map": data_url(m)}).json()
    assert (head["width"], head["height"], head["box"]) == (512, 512, None) and len(head["token"]) == 16
    np.testing.assert_array_equal(h.reshape(512, 512), heights(as_json))
    edited = m.copy()
    edited[300:306, 200:330, 0] = 255                      # a ridge
    edited[300:306, 200:330, 2] = 0
    head2, part = binary({"map": data_url(edited), "base": head["token"]})
    t, b, left, right = head2["box"]
    held = h.reshape(512, 512).copy()
    held[t:b, left:right] = part.reshape(b - t, right - left)
    np.testing.assert_allclose(held, heights(client.post("/api/generate", json={"map": data_url(edited)}).json()),
                               atol=1e-6, rtol=0)
    head3, s = binary({"map": data_url(m), "seed": 3, "temperature": 0.8})
    np.testing.assert_array_equal(
        s.reshape(512, 512),
        heights(client.post("/api/generate", json={"map": data_url(m), "seed": 3, "temperature": 0.8}).json()))
    bad = client.post("/api/generate", json={"map": "data:image/png;base64,AAAA"}, headers=raw)
    assert bad.status_code in (400, 415, 422) and detail(bad)


def test_a_map_can_be_sent_as_the_box_an_edit_changed(client, real_maps):
    """With ``map_box``, ``map`` is only that box of the map, pasted into the map of the
    terrain ``base`` names: the terrain is the whole edited map's, edit after edit, samples
    too. Without a base, against a forgotten one, outside the map or of the wrong size, it
    is refused in one line (409 for a forgotten base: the page then sends the whole map)."""
    m = np.asarray(Image.fromarray(real_maps[6]).resize((384, 384), Image.NEAREST))
    first = client.post("/api/generate", json={"map": data_url(m)}).json()
    token, held = first["token"], heights(first)
    edited = m.copy()
    for rows, cols, ch in ((slice(200, 204), slice(60, 190), 0), (slice(40, 120), slice(250, 330), 1),
                           (slice(300, 303), slice(100, 300), 2)):
        edited = edited.copy()
        edited[rows, cols, ch] = 255 if ch != 1 else 191
        t, b, left, right = rows.start - 3, rows.stop + 3, cols.start, cols.stop    # a box is 8 px or more
        body = {"map": data_url(np.ascontiguousarray(edited[t:b, left:right])), "map_box": [t, b, left, right],
                "base": token}
        r = client.post("/api/generate", json=body)
        assert r.status_code == 200, r.text
        a = r.json()
        held = held_after(held, a)
        want = heights(client.post("/api/generate", json={"map": data_url(edited)}).json())
        np.testing.assert_allclose(held, want, atol=1e-6, rtol=0)
        token = a["token"]                      # the next edit patches this one's map
    sampled = {"map": data_url(np.ascontiguousarray(edited[0:16, 0:16])), "map_box": [0, 16, 0, 16], "base": token,
               "seed": 4}
    np.testing.assert_array_equal(heights(client.post("/api/generate", json=sampled).json()),
                                  heights(client.post("/api/generate", json={"map": data_url(edited), "seed": 4}).json()))
    part = data_url(np.ascontiguousarray(edited[0:16, 0:16]))
    for body, status, words in (({"map": part, "map_box": [0, 16, 0, 16]}, 422, "needs base"),
                                ({"map": part, "map_box": [0, 16, 0, 16], "base": "0123abcd"}, 409, "whole map"),
                                ({"map": part, "map_box": [380, 396, 0, 16], "base": token}, 422, "not inside"),
                                ({"map": part, "map_box": [0, 20, 0, 16], "base": token}, 422, "16x16 px"),
                                ({"map": part, "map_box": [0, 16, 0], "base": token}, 422, "map_box")):
        r = client.post("/api/generate", json=body)
        assert r.status_code == status and words in detail(r), (body["map_box"], detail(r))


def test_variants_adopt_exactly(client, real_maps):
    m = data_url(real_maps[1])
    answer = client.post("/api/variants", json={"map": m, "n": 4, "seed": 10, "temperature": 1.0}).json()
    assert len(VariantsAnswer.model_validate(answer).variants) == 4
    v = answer["variants"]
    assert [x["seed"] for x in v] == [10, 11, 12, 13]
    adopted = heights(client.post("/api/generate", json={"map": m, "seed": 12}).json())
    assert np.array_equal(heights(v[2]), adopted)
    assert not np.array_equal(heights(v[0]), heights(v[1]))
    fine = client.post("/api/variants", json={"map": m, "n": 2, "seed": 10, "pixel_size": 40}).json()["variants"]
    adopted = heights(client.post("/api/generate", json={"map": m, "seed": 11, "pixel_size": 40}).json())
    assert np.array_equal(heights(fine[1]), adopted) and not np.array_equal(heights(fine[0]), heights(v[0]))


def test_interpolation_endpoints(client, shipped_pipeline, real_maps, tmp_path):
    a, b = data_url(real_maps[2]), data_url(real_maps[3])
    h1 = heights(client.post("/api/generate", json={"map": a, "map_b": b, "g": 1.0}).json())
    h0 = heights(client.post("/api/generate", json={"map": a, "map_b": b, "g": 0.0}).json())
    hm = heights(client.post("/api/generate", json={"map": a, "map_b": b, "g": 0.5}).json())
    np.testing.assert_allclose(h1, shipped_pipeline.generate(real_maps[2]).height, atol=1e-5)
    np.testing.assert_allclose(h0, shipped_pipeline.generate(real_maps[3]).height, atol=1e-5)
    assert 0 < np.abs(hm - h1).mean() and 0 < np.abs(hm - h0).mean()
    assert client.post("/api/generate", json={"map": a, "g": 0.5}).status_code == 422
    # each slot at its own pixel size: the endpoints are those slots' own terrains
    both = {"map": a, "map_b": b, "pixel_size": 30, "pixel_size_b": 900}
    h1 = heights(client.post("/api/generate", json={**both, "g": 1.0}).json())
    h0 = heights(client.post("/api/generate", json={**both, "g": 0.0}).json())
    np.testing.assert_allclose(h1, shipped_pipeline.generate(real_maps[2], pixel_size=30).height, atol=1e-5)
    np.testing.assert_allclose(h0, shipped_pipeline.generate(real_maps[3], pixel_size=900).height, atol=1e-5)
    assert client.post("/api/generate", json={**both, "g": 0.5, "pixel_size_b": 0}).status_code == 422
    # an export of a blend lies on the grid of the pixel size it was made for
    r = client.post("/api/export", json={**both, "g": 0.5, "format": "geotiff", "max_elevation": 1000})
    path = tmp_path / "blend.tif"
    path.write_bytes(r.content)
    assert read_dem(path).pixel_size == pytest.approx(((30 * 900) ** 0.5,) * 2)

    gif = client.post("/api/animation", json={"map": a, "map_b": b, "frames": 5, "format": "gif"})
    assert gif.headers["content-type"] == "image/gif"
    im = Image.open(io.BytesIO(gif.content))
    assert im.n_frames == 5 and im.size == (256, 256)
    z = client.post("/api/animation", json={"map": a, "map_b": b, "frames": 4, "format": "zip"})
    names = zipfile.ZipFile(io.BytesIO(z.content)).namelist()
    assert len(names) == 4 and names[0].startswith("frame-000-g1.000") and names[-1].endswith("g0.000.png")
    # by default the weights are spaced for even change, the pipeline's even_gammas; or evenly
    g_even = [float(n.split("-g")[1][:-4]) for n in names]
    np.testing.assert_allclose(g_even, shipped_pipeline.even_gammas(real_maps[2], real_maps[3], 4), atol=5e-4)
    z = client.post("/api/animation", json={"map": a, "map_b": b, "frames": 4, "format": "zip", "spacing": "uniform"})
    assert [n.split("-g")[1][:-4] for n in zipfile.ZipFile(io.BytesIO(z.content)).namelist()] == \
        ["1.000", "0.667", "0.333", "0.000"]
    z = client.post("/api/animation", json={**both, "frames": 4, "format": "zip"})
    g_own = [float(n.split("-g")[1][:-4]) for n in zipfile.ZipFile(io.BytesIO(z.content)).namelist()]
    np.testing.assert_allclose(g_own, shipped_pipeline.even_gammas(real_maps[2], real_maps[3], 4, pixel_size=30,
                                                                   pixel_size_b=900), atol=5e-4)


def test_export_geotiff_in_metres(client, shipped_pipeline, real_maps, tmp_path):
    m = real_maps[4]
    r = client.post("/api/export", json={"map": data_url(m), "format": "geotiff", "min_elevation": 200,
                                         "max_elevation": 2200, "pixel_size": 30, "name": "peak"})
    assert r.status_code == 200
    assert r.headers["content-disposition"] == 'attachment; filename="peak.tif"'
    path = tmp_path / "peak.tif"
    path.write_bytes(r.content)
    dem = read_dem(path)
    assert dem.elevation.dtype == np.float32 and dem.shape == (128, 128)
    expected = shipped_pipeline.generate(m, pixel_size=30).metres(200, 2200)   # made for its 30 m pixels
    np.testing.assert_allclose(dem.elevation, expected, atol=1e-3)
    assert dem.pixel_size == (30.0, 30.0)


@pytest.mark.parametrize("fmt,suffix", [("png16", ".png"), ("r16", ".r16"), ("glb", ".glb"), ("obj", ".obj"),
                                        ("stl", ".stl")])
def test_export_other_formats(client, real_maps, fmt, suffix, tmp_path):
    r = client.post("/api/export", json={"map": data_url(real_maps[5]), "format": fmt,
                                         "min_elevation": 0, "max_elevation": 1000, "pixel_size": 10})
    assert r.status_code == 200 and r.headers["content-disposition"].endswith(f'terrain{suffix}"')
    path = tmp_path / f"terrain{suffix}"
    path.write_bytes(r.content)
    if fmt in ("png16", "r16"):
        side = json.loads(base64.b64decode(r.headers["x-terrasketch-sidecar"]))
        path.with_suffix(".json").write_text(json.dumps(side))
        dem = read_dem(path)
        assert dem.shape == (128, 128)
        assert 0 <= np.nanmin(dem.elevation) and np.nanmax(dem.elevation) <= 1000 + 1e-3
    else:
        import trimesh
        mesh = trimesh.load(path, force="mesh")
        if fmt != "stl":   # STL stores triangles, not shared vertices
            assert len(mesh.vertices) == 128 * 128
        assert mesh.bounds[1][0] == pytest.approx(127 * 10)   # x spans the ground in metres
        assert len(mesh.faces) == 2 * 127 * 127


def test_export_options_unity_and_decimation(client, real_maps, tmp_path):
    m = data_url(real_maps[5])
    r = client.post("/api/export", json={"map": m, "format": "r16", "unity": True})
    assert r.status_code == 200 and len(r.content) == 2 * 129 * 129   # 128 -> Unity's 129
    g = client.post("/api/export", json={"map": m, "format": "glb", "max_triangles": 10000})
    (tmp_path / "d.glb").write_bytes(g.content)
    import trimesh
    assert 0 < len(trimesh.load(tmp_path / "d.glb", force="mesh").faces) <= 10000
    e = client.post("/api/export", json={"map": m, "format": "obj", "max_error": 2.0,
                                         "max_triangles": 10})   # max_error wins
    (tmp_path / "e.obj").write_bytes(e.content)
    assert 10 < len(trimesh.load(tmp_path / "e.obj", force="mesh").faces) < 2 * 127 * 127
    assert client.post("/api/export", json={"map": m, "format": "obj", "max_error": -1}).status_code == 422
    bad = client.post("/api/export", json={"map": m, "format": "obj", "unity": True})
    assert bad.status_code == 422 and "unity" in detail(bad)


def test_samples_are_held_out_and_reproducible(client):
    a = client.get("/api/samples/random?seed=3").json()
    assert a == client.get("/api/samples/random?seed=3").json()
    assert a["meta"]["source"] in ("globe", "srtm-sf")
    assert a["meta"]["elevation_max_m"] > a["meta"]["elevation_min_m"]
    assert a["map"].startswith("data:image/png;base64,")


def test_upload_map_and_pair_layout(client, real_maps):
    r = client.post("/api/map", content=png_bytes(real_maps[6]))
    assert r.status_code == 200
    got = np.asarray(Image.open(io.BytesIO(base64.b64decode(r.json()["map"].split(",")[1]))).convert("RGB"))
    assert got.shape == (128, 128, 3)
    assert (got[..., 1] == real_maps[6][..., 1]).mean() > 0.99   # the bands survive
    pair = np.concatenate([np.kron(real_maps[6], np.ones((2, 2, 1), np.uint8)),
                           np.full((256, 256, 3), 90, np.uint8)], axis=1)   # 256 x 512 sketch|DEM
    r2 = client.post("/api/map", content=png_bytes(pair))
    got2 = np.asarray(Image.open(io.BytesIO(base64.b64decode(r2.json()["map"].split(",")[1]))).convert("RGB"))
    assert (got2[..., 1] == real_maps[6][..., 1]).mean() > 0.97


def test_large_maps_are_tiled_through_the_api(client, shipped_pipeline, srtm_path):
    r = client.post("/api/map/from-dem?filename=t.tif&size=384", content=srtm_path.read_bytes())
    assert r.json()["meta"]["size"] == 384
    m = r.json()["map"]
    h = heights(client.post("/api/generate", json={"map": m}).json())
    assert h.shape == (384, 384)
    arr = np.asarray(Image.open(io.BytesIO(base64.b64decode(m.split(",")[1]))).convert("RGB"))
    assert np.array_equal(h, shipped_pipeline.generate(arr).height)
    wide = arr[:160]   # non-square maps generate at their own shape
    hw = heights(client.post("/api/generate", json={"map": data_url(wide)}).json())
    assert hw.shape == (160, 384) and np.array_equal(hw, shipped_pipeline.generate(wide).height)
    up = client.post("/api/map?size=256", content=png_bytes(Samples().maps[0]))
    assert Image.open(io.BytesIO(base64.b64decode(up.json()["map"].split(",")[1]))).size == (256, 256)
    assert client.post("/api/map?size=9000", content=png_bytes(Samples().maps[0])).status_code == 422


def test_map_from_uploaded_dem(client, srtm_path):
    r = client.post("/api/map/from-dem?filename=tamalpais.tif", content=srtm_path.read_bytes())
    assert r.status_code == 200
    meta = r.json()["meta"]
    dem = read_dem_bytes(srtm_path.read_bytes(), "t.tif")
    assert meta["elevation_min_m"] >= float(np.nanmin(dem.elevation)) - 1
    assert meta["elevation_max_m"] <= float(np.nanmax(dem.elevation)) + 1
    assert meta["pixel_size_m"][0] > dem.pixel_size[0]   # 384 px resampled to 128


@pytest.mark.parametrize("path,body,status,words", [
    ("/api/map", b"just some text, not an image", 415, "not a PNG"),
    ("/api/map", b"", 400, "empty"),
    ("/api/map", b"\x89PNG\r\n\x1a\n" + b"\x00" * 40, 422, "not a readable PNG"),
    ("/api/map/from-dem?filename=notes.tif", b"hello", 400, "GDAL"),
    ("/api/map/from-dem?filename=a.npz", b"PK\x03\x04 broken", 400, "npz"),
])
def test_bad_uploads_get_one_line(client, path, body, status, words):
    r = client.post(path, content=body)
    assert r.status_code == status
    assert words in detail(r)


def test_bombs_and_empty_rasters(client, tmp_path):
    import struct
    import zlib

    import rasterio
    from affine import Affine

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    bomb = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 60000, 60000, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(b"\0" * 1000)) + chunk(b"IEND", b""))
    r = client.post("/api/map", content=bomb)   # a 1 kB file claiming 3.6 gigapixels
    assert r.status_code == 413 and "claims more pixels" in detail(r)
    nan = tmp_path / "nan.tif"
    with rasterio.open(nan, "w", driver="GTiff", width=32, height=32, count=1, dtype="float32",
                       transform=Affine(30, 0, 0, 0, -30, 0), crs="EPSG:32610") as d:
        d.write(np.full((32, 32), np.nan, np.float32), 1)
    r = client.post("/api/map/from-dem?filename=nan.tif", content=nan.read_bytes())
    assert r.status_code == 400 and "no valid elevations" in detail(r)
    big = tmp_path / "big.tif"
    with rasterio.open(big, "w", driver="GTiff", width=5000, height=8, count=1, dtype="uint8",
                       compress="deflate") as d:
        d.write(np.zeros((8, 5000), np.uint8), 1)
    r = client.post("/api/map/from-dem?filename=big.tif", content=big.read_bytes())
    assert r.status_code == 400 and "4096" in detail(r)


def test_upload_limits(client):
    big = client.post("/api/map", content=b"\x89PNG\r\n\x1a\n" + bytes(10 * 2**20 + 1))
    assert big.status_code == 413 and "limit is 10 MB" in detail(big)
    wide = png_bytes(np.zeros((8, 5000, 3), np.uint8))   # small file, too many pixels a side
    r = client.post("/api/map", content=wide)
    assert r.status_code == 413 and "4096" in detail(r)
    odd = client.post("/api/map", content=png_bytes(np.zeros((64, 100, 3), np.uint8)))
    assert odd.status_code == 422 and "square" in detail(odd)
    gray16 = png_bytes(np.zeros((64, 64), np.uint16))
    assert client.post("/api/map", content=gray16).status_code == 422


@pytest.mark.parametrize("body,words", [
    ({}, "map"),
    ({"map": "data:image/png;base64,@@@"}, "base64"),
    ({"map": "AAAA", "temperature": -1}, "temperature"),
    ({"map": "AAAA", "seed": -3}, "seed"),
])
def test_bad_json_gets_one_line(client, body, words):
    r = client.post("/api/generate", json=body)
    assert r.status_code == 422 and words in detail(r)


def test_bad_units_and_formats(client, real_maps):
    m = data_url(real_maps[0])
    r = client.post("/api/export", json={"map": m, "min_elevation": 500, "max_elevation": 100})
    assert r.status_code == 400 and "maximum elevation" in detail(r)
    assert client.post("/api/export", json={"map": m, "format": "exe"}).status_code == 422
    assert client.post("/api/export", json={"map": m, "name": "../../etc/passwd"}).status_code == 422


def test_serve_command_starts_and_refuses_a_taken_port(capsys):
    import socket
    import subprocess
    import sys
    import time
    import urllib.request

    from terrasketch.cli import main

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        assert main(["serve", "--port", str(port)]) == 2   # taken: one line, no traceback
        err = capsys.readouterr().err.strip()
        assert err.startswith("terrasketch: error: cannot listen on 127.0.0.1:") and "\n" not in err
    proc = subprocess.Popen([sys.executable, "-m", "terrasketch", "serve", "--port", str(port)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        deadline = time.time() + 60
        while True:
            assert proc.poll() is None, proc.stderr.read().decode()
            try:
                info = json.load(urllib.request.urlopen(f"http://127.0.0.1:{port}/api/info", timeout=1))
                break
            except OSError:
                assert time.time() < deadline, "serve did not come up"
                time.sleep(0.2)
        assert info["model"] == SHIPPED
    finally:
        proc.terminate()
        proc.wait(10)
    assert f"serving model {SHIPPED} at http://127.0.0.1:".encode() in proc.stdout.read()


@pytest.fixture
def live_server(shipped_pipeline):
    """The app on a real uvicorn server on a free loopback port (fresh counters per test)."""
    with serving(create_app(shipped_pipeline)) as port:
        yield port


def _post(port, path, body: bytes) -> dict:
    import urllib.request
    req = urllib.request.Request(f"http://127.0.0.1:{port}{path}", body, {"Content-Type": "application/json"})
    return json.load(urllib.request.urlopen(req, timeout=120))


def _stats(port) -> dict:
    import urllib.request
    return json.load(urllib.request.urlopen(f"http://127.0.0.1:{port}/api/stats"))


def _abandon(port, path, body: bytes, after_s: float):
    """Send a request on a raw socket and close it after ``after_s`` (a client that left)."""
    import socket
    import time
    c = socket.create_connection(("127.0.0.1", port))
    c.sendall(f"POST {path} HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
              f"Content-Length: {len(body)}\r\n\r\n".encode() + body)
    time.sleep(after_s)
    c.close()


@pytest.mark.slow
def test_a_request_whose_client_left_is_dropped_before_the_model(live_server, real_maps):
    """Latest wins on the server: model calls queue one at a time, and a queued request
    whose client has disconnected (the page aborts superseded terrain requests) is skipped."""
    import threading
    import time

    from terrasketch.sketch.drawing import resize_map
    port = live_server
    big = json.dumps({"map": data_url(resize_map(real_maps[1], 1024, 4))}).encode()
    first = []
    a = threading.Thread(target=lambda: first.append(_post(port, "/api/generate", big)))
    a.start()                                               # a slow 1024 px terrain takes the model
    time.sleep(0.3)
    _abandon(port, "/api/generate", big, 0.2)               # a request that is then abandoned
    latest = _post(port, "/api/generate", big)              # the newest request is answered
    a.join()
    assert first and heights(latest).shape == (1024, 1024)
    assert _stats(port) == {"model_calls": 2, "dropped": 1, "cancelled": 0, "batched": 0}

    # an animation whose client leaves while it renders stops between frames
    m512 = data_url(resize_map(real_maps[1], 512, 4))
    _abandon(port, "/api/animation", json.dumps({"map": m512, "map_b": m512, "frames": 40}).encode(), 0.8)
    deadline = time.time() + 60
    while _stats(port)["cancelled"] == 0:
        assert time.time() < deadline, "the abandoned animation was rendered to the end"
        time.sleep(0.1)


def test_concurrent_terrain_requests_share_model_calls(live_server, shipped_pipeline, real_maps):
    import threading
    import time

    from terrasketch.sketch.drawing import resize_map
    port = live_server
    big = json.dumps({"map": data_url(resize_map(real_maps[1], 1024, 4))}).encode()
    busy = threading.Thread(target=_post, args=(port, "/api/generate", big))
    busy.start()                                            # the model is busy ...
    time.sleep(0.3)
    asks = [(real_maps[k], None if k % 2 else k) for k in range(8)]   # ... while 8 clients ask
    answers = [None] * 8

    def ask(k):
        m, seed = asks[k]
        answers[k] = _post(port, "/api/generate", json.dumps({"map": data_url(m), "seed": seed}).encode())
    clients = [threading.Thread(target=ask, args=(k,)) for k in range(8)]
    for c in clients:
        c.start()
    for c in clients + [busy]:
        c.join()
    stats = _stats(port)
    assert stats["model_calls"] < 1 + 8 and stats["batched"] >= 2, stats
    for (m, seed), got in zip(asks, answers):              # each its own terrain, as if alone
        np.testing.assert_allclose(heights(got), shipped_pipeline.generate(m, seed=seed).height, atol=1e-5)


def test_the_gallery_names_real_patches_by_place(client):
    listed = client.get("/api/samples").json()["samples"]
    assert len(listed) == len(Samples()) and all(s["place"].startswith("near ") for s in listed)
    one = client.get(f"/api/samples/{listed[3]['index']}").json()
    assert one["meta"]["place"] == listed[3]["place"]
    assert client.get("/api/samples/random?seed=1").status_code == 200   # not taken for an index
    r = client.get(f"/api/samples/{len(listed)}")
    assert r.status_code == 404 and "sample patches" in detail(r)


def test_openapi_documents_every_answer(client):
    """Typed answers: every endpoint's 200 response has a schema (JSON) or its file types."""
    spec = client.get("/openapi.json").json()
    assert {"/api/generate", "/api/variants", "/api/export", "/api/animation", "/api/map", "/api/map/from-dem",
            "/api/samples", "/api/samples/random", "/api/samples/{index}", "/api/info", "/api/stats"} <= set(spec["paths"])
    for path, ops in spec["paths"].items():
        for method, op in ops.items():
            content = op["responses"]["200"]["content"]
            if "application/json" in content:
                assert "$ref" in json.dumps(content["application/json"]["schema"]), (method, path)
            else:
                assert content, (method, path)
    assert "width" in spec["components"]["schemas"]["GenerateAnswer"]["properties"]


def test_a_dem_uploads_georef_places_its_export(client, srtm_path, tmp_path):
    import rasterio
    r = client.post("/api/map/from-dem?filename=srtm_tamalpais.tif", content=srtm_path.read_bytes())
    assert r.status_code == 200
    meta = r.json()["meta"]
    assert meta["georef"]["crs"].startswith("GEOGCS") and len(meta["georef"]["transform"]) == 6
    x = client.post("/api/export", json={"map": r.json()["map"], "format": "geotiff", "georef": meta["georef"],
                                         "min_elevation": 0, "max_elevation": 700, "pixel_size": 5})
    assert x.status_code == 200      # the georef sets the pixel size; the field is ignored
    (tmp_path / "t.tif").write_bytes(x.content)
    with rasterio.open(srtm_path) as src, rasterio.open(tmp_path / "t.tif") as out:
        assert out.crs == src.crs and np.allclose(tuple(out.bounds), tuple(src.bounds), atol=1e-9)
        z = out.read(1)
    # the terrain is made for the DEM's own ground pixels (the page shows the same one)
    px = float(np.mean(meta["pixel_size_m"]))
    m = np.asarray(Image.open(io.BytesIO(base64.b64decode(r.json()["map"].split(",", 1)[1]))).convert("RGB"))
    want = client.post("/api/generate", json={"map": r.json()["map"], "pixel_size": px}).json()
    assert np.abs((z - 0) / 700 - heights(want)).max() < 1e-4 and m.shape[:2] == z.shape
    bad = client.post("/api/export", json={"map": r.json()["map"], "format": "geotiff",
                                           "georef": {"crs": "not a crs", "transform": [1, 0, 0, 0, -1, 0]}})
    assert bad.status_code == 400 and "not a georeference" in detail(bad)


def test_a_photo_is_neither_a_map_nor_a_dem(client):
    import matplotlib
    photo = Image.open(Path(matplotlib.get_data_path()) / "sample_data" / "grace_hopper.jpg").convert("RGB")
    buf = io.BytesIO()
    photo.resize((640, 480)).save(buf, format="PNG")
    r = client.post("/api/generate", json={"map": "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode()})
    assert r.status_code in (400, 422) and "does not look like a topographic map" in detail(r)
    buf = io.BytesIO()
    photo.save(buf, format="JPEG")
    r = client.post("/api/map/from-dem?filename=photo.jpg", content=buf.getvalue())
    assert r.status_code == 400 and "not elevation data" in detail(r)

"""Exporters on real SRTM terrain, read back by independent readers (rasterio, Pillow,
numpy, trimesh, pygltflib) and by ``read_dem``."""

import json
from pathlib import Path

import numpy as np
import pygltflib
import pytest
import trimesh
from PIL import Image

from terrasketch import export
from terrasketch.cli import main
from terrasketch.errors import TerrasketchError
from terrasketch.geo import Dem, read_dem

UP = {"obj": 1, "glb": 1, "stl": 2}


@pytest.fixture(scope="module")
def srtm():
    return read_dem(Path(__file__).parent / "fixtures" / "srtm_tamalpais.tif")


@pytest.fixture(scope="module")
def coast(srtm):
    """80 x 100 px of the SRTM crop across the coast: sea (nodata) in its lower left."""
    dem = srtm.window(250, 0, 80, 100)
    assert 0.1 < (~dem.valid).mean() < 0.6
    return dem


def _expected_triangles(valid: np.ndarray, step: int) -> int:
    """Independent count: per grid quad, triangle (a, b, c) and (c, b, d) with a = top left."""
    rows = sorted(set(range(0, valid.shape[0], step)) | {valid.shape[0] - 1})
    cols = sorted(set(range(0, valid.shape[1], step)) | {valid.shape[1] - 1})
    v = valid[np.ix_(rows, cols)]
    n = 0
    for i in range(len(rows) - 1):
        for j in range(len(cols) - 1):
            a, b, c, d = v[i, j], v[i + 1, j], v[i, j + 1], v[i + 1, j + 1]
            n += int(a and b and c) + int(c and b and d)
    return n


def _grid_of(mesh, fmt: str, dem: Dem, vertical_scale=1.0):
    """Rows, columns and heights of a mesh's vertices, in the format's own axes."""
    px, py = dem.pixel_size
    v = np.asarray(mesh.vertices, np.float64)
    if fmt == "stl":
        col, row, height = v[:, 0] / px, (dem.shape[0] - 1) - v[:, 1] / py, v[:, 2]
    else:
        col, row, height = v[:, 0] / px, v[:, 2] / py, v[:, 1]
    r, c = np.rint(row).astype(int), np.rint(col).astype(int)
    assert np.allclose(row, r, atol=1e-3) and np.allclose(col, c, atol=1e-3)
    return r, c, height / vertical_scale


def test_format_for():
    assert export.format_for("a/b.TIF") == "geotiff"
    assert export.format_for("x.raw") == "r16" and export.format_for("x.png") == "png16"
    assert export.format_for("heights.dat", "r16") == "r16"
    with pytest.raises(TerrasketchError, match=r"unknown export format \.xyz.*geotiff.*stl"):
        export.format_for("x.xyz")
    with pytest.raises(TerrasketchError, match="unknown export format 'fbx'"):
        export.format_for("x.obj", "fbx")
    with pytest.raises(TerrasketchError, match=r"ends in \.tif \(geotiff\), not png16"):
        export.format_for("x.tif", "png16")
    with pytest.raises(TerrasketchError, match="sidecar"):
        export.format_for("x.json", "r16")


def test_option_problems_reported_at_once(srtm):
    with pytest.raises(TerrasketchError) as e:
        export.encode(srtm, "png16", mesh_step=0, vertical_scale=-1, size="12x", colour=1)
    msg = str(e.value)
    for fragment in ("unknown export option(s) colour", "mesh step applies to obj, glb, stl",
                     "mesh step must be a whole number >= 1", "vertical scale must be a positive",
                     "size '12x'"):
        assert fragment in msg
    with pytest.raises(TerrasketchError, match="unity applies to png16, r16 only"):
        export.encode(srtm, "obj", unity=True)
    with pytest.raises(TerrasketchError, match="either unity or size"):
        export.encode(srtm, "r16", unity=True, size=65)


def test_geotiff_round_trip_is_exact(srtm, tmp_path):
    [path] = export.export_dem(srtm, tmp_path / "t.tif")
    back = read_dem(path)
    assert np.array_equal(back.valid, srtm.valid)
    assert np.array_equal(back.elevation[back.valid], srtm.elevation[srtm.valid])
    assert back.crs == srtm.crs and back.transform == srtm.transform
    assert back.pixel_size == pytest.approx(srtm.pixel_size)
    (tmp_path / "mem.tif").write_bytes(export.encode(srtm, "geotiff")[".tif"])  # in memory
    mem = read_dem(tmp_path / "mem.tif")
    assert np.array_equal(mem.valid, srtm.valid) and mem.crs == srtm.crs


def test_geotiff_keeps_the_pixel_size_without_crs(srtm, tmp_path):
    generated = Dem.from_array(srtm.elevation, srtm.valid, pixel_size=(12.5, 20.0))
    assert generated.crs is None
    export.export_dem(generated, tmp_path / "g.tiff")
    back = read_dem(tmp_path / "g.tiff")
    assert back.crs is None and back.pixel_size == (12.5, 20.0)
    assert np.array_equal(back.elevation[back.valid], generated.elevation[generated.valid])
    assert read_dem(tmp_path / "g.tiff", pixel_size=3.0).pixel_size == (3.0, 3.0)  # explicit wins


@pytest.mark.parametrize("fmt,suffix", [("png16", ".png"), ("r16", ".r16"), ("r16", ".raw")])
def test_heightmap_round_trip_within_quantisation(srtm, tmp_path, fmt, suffix):
    out = tmp_path / f"h{suffix}"
    paths = export.export_dem(srtm, out)
    assert paths == [out, out.with_name(out.name + ".json")]
    meta = json.loads(paths[1].read_text())
    lo, hi = srtm.elevation_range()
    assert meta["format"] == fmt and (meta["width"], meta["height"]) == (384, 384)
    assert (meta["min_elevation_m"], meta["max_elevation_m"]) == (lo, hi)
    assert meta["pixel_size_m"] == pytest.approx(list(srtm.pixel_size))
    assert meta["nodata_cells"] == int((~srtm.valid).sum()) > 0
    if fmt == "r16":
        assert meta["byte_order"] == "little" and out.stat().st_size == 2 * 384 * 384
        raw = np.fromfile(out, "<u2").reshape(384, 384)
    else:
        with Image.open(out) as im:
            assert im.mode == "I;16"
            assert json.loads(im.text["terrasketch:max_elevation_m"]) == hi
            raw = np.asarray(im)
    assert meta["nodata_value"] == 0    # holes are 0, heights 1..65535
    assert raw.max() == 65535 and (raw[~srtm.valid] == 0).all() and raw[srtm.valid].min() == 1
    back = read_dem(out)
    assert np.array_equal(back.valid, srtm.valid)   # the mask survives the round trip
    step = (hi - lo) / 65534
    err = np.abs(back.elevation - srtm.elevation)[srtm.valid]
    assert err.max() <= step / 2 + 1e-4
    assert back.pixel_size == pytest.approx(srtm.pixel_size)
    # north row first: the file's first row is the DEM's first (northernmost) row
    assert np.abs(back.elevation[0] - srtm.elevation[0])[srtm.valid[0]].max() <= step


def test_png16_without_sidecar_uses_its_text_chunks(srtm, tmp_path):
    export.export_dem(srtm, tmp_path / "h.png")
    (tmp_path / "h.png.json").unlink()
    back = read_dem(tmp_path / "h.png")
    lo, hi = srtm.elevation_range()
    assert np.abs(back.elevation - srtm.elevation)[srtm.valid].max() <= (hi - lo) / 65535
    assert back.pixel_size == pytest.approx(srtm.pixel_size)


def test_raw_without_sidecar(tmp_path):
    q = np.arange(33 * 33, dtype="<u2").reshape(33, 33) * 50
    q.tofile(tmp_path / "square.r16")
    dem = read_dem(tmp_path / "square.r16")  # square: side from the byte count, relative heights
    assert dem.shape == (33, 33)
    assert np.allclose(dem.elevation, q / 65535)
    assert np.allclose(read_dem(tmp_path / "square.r16", height_scale=1000).elevation, q / 65535 * 1000)
    np.zeros((20, 30), "<u2").tofile(tmp_path / "oblong.raw")
    with pytest.raises(TerrasketchError, match=r"not a square.*sidecar oblong\.raw\.json"):
        read_dem(tmp_path / "oblong.raw")


def test_flat_terrain_quantises_without_dividing_by_zero(tmp_path):
    flat = Dem.from_array(np.full((40, 50), 321.5, np.float32), pixel_size=10.0)
    for name in ("f.png", "f.r16"):
        export.export_dem(flat, tmp_path / name)
        back = read_dem(tmp_path / name)
        assert back.shape == (40, 50) and np.all(back.elevation == np.float32(321.5))


def test_unity_sizes(srtm, tmp_path):
    assert export.unity_size((384, 384)) == 257  # |384 - 257| < |513 - 384|
    assert export.unity_size((100, 40)) == 129
    assert export.unity_size((49, 10)) == 65  # a tie goes to the larger
    assert export.unity_size((5, 5)) == 33 and export.unity_size((9000, 10)) == 4097
    src = srtm.window(0, 0, 300, 200)
    px, py = src.pixel_size
    assert abs(px / py - 1) > 0.2            # SRTM at 37 N: cells ~25 m E-W, ~31 m N-S
    export.export_dem(src, tmp_path / "u.r16", unity=True)
    meta = json.loads((tmp_path / "u.r16.json").read_text())
    # cropped to the centred window that is square on the ground: all 200 columns, fewer rows
    crop = meta["unity_crop"]
    assert crop["cols"] == [0, 200] and crop["of"] == [300, 200]
    rows = crop["rows"][1] - crop["rows"][0]
    assert (rows - 1) * py == pytest.approx(199 * px, abs=py)
    assert crop["rows"][0] == (300 - rows) // 2
    n = export.unity_size((rows, 200))
    assert (meta["width"], meta["height"]) == (n, n)
    back = read_dem(tmp_path / "u.r16")
    assert back.shape == (n, n)
    # the cells are square on the ground, and the sidecar gives Unity's terrain size
    assert back.pixel_size[0] == pytest.approx(back.pixel_size[1], rel=0.01)
    assert meta["terrain_size_m"] == pytest.approx([199 * px, 199 * px], rel=0.01)
    # corners stay in place: the resampled corners are the kept window's corners
    kept = src.window(crop["rows"][0], 0, rows, 200)
    step = (meta["max_elevation_m"] - meta["min_elevation_m"]) / 65535
    for (r, c), (r0, c0) in [((0, 0), (0, 0)), ((n - 1, n - 1), (rows - 1, 199)), ((0, n - 1), (0, 199))]:
        assert abs(back.elevation[r, c] - kept.elevation[r0, c0]) <= step
    # a square raster of square cells is not cropped
    flat = Dem.from_array(np.zeros((40, 40), np.float32), pixel_size=5.0)
    assert export.unity_square(flat)[1]["unity_crop"] == {"rows": [0, 40], "cols": [0, 40], "of": [40, 40]}


def test_size_option_resamples(srtm, tmp_path):
    files = export.encode(srtm, "png16", size="100x150")
    meta = json.loads(files[".json"])
    assert (meta["height"], meta["width"]) == (100, 150)
    export.export_dem(srtm, tmp_path / "s.tif", size=96)
    small = read_dem(tmp_path / "s.tif")
    assert small.shape == (96, 96) and small.pixel_size[0] == pytest.approx(srtm.pixel_size[0] * 383 / 95, rel=1e-3)
    assert export.resample(srtm, 384, 384) is srtm


def test_obj_text_parses_back():
    """The vectorised OBJ number formatting, read back by Python's own parser."""
    rng = np.random.default_rng(0)
    table = np.concatenate([rng.normal(0, 1, (500, 3)) * 10.0 ** rng.integers(-4, 7, (500, 1)),
                            [[0.0, -0.0004, 0.0005], [-1e6, 4.2e9, -0.5]]])
    for decimals in (3, 6):
        lines = b"".join(export._text_rows(b"v ", table, decimals)).decode().splitlines()
        values = np.array([[float(t) for t in line.split()[1:]] for line in lines])
        assert all(line.startswith("v ") for line in lines)
        assert (np.abs(values - table) <= 0.5 * 10.0 ** -decimals + 1e-12 * np.abs(table)).all()
    faces = np.array([[0, 8, 9], [9, 99, 100], [998, 999, 1000]], np.uint32)
    text = b"".join(export._face_rows(faces, 1001)).decode().splitlines()
    assert [line.split() for line in text] == [
        ["f", *(f"{i + 1}/{i + 1}/{i + 1}" for i in face)] for face in faces.tolist()]


@pytest.mark.parametrize("fmt", ["obj", "glb", "stl"])
@pytest.mark.parametrize("step", [1, 3])
def test_mesh_round_trip_with_trimesh(coast, tmp_path, fmt, step):
    vs = 2.0
    [path] = export.export_dem(coast, tmp_path / f"m.{fmt}", mesh_step=step, vertical_scale=vs)
    mesh = trimesh.load(path, force="mesh")
    assert len(mesh.faces) == _expected_triangles(coast.valid, step) > 0
    r, c, height = _grid_of(mesh, fmt, coast, vs)
    assert coast.valid[r, c].all()  # no vertex in the sea
    assert np.abs(height - coast.elevation[r, c]).max() <= 1e-3
    kept_rows = set(range(0, 80, step)) | {79}
    kept_cols = set(range(0, 100, step)) | {99}
    assert set(r.tolist()) <= kept_rows and set(c.tolist()) <= kept_cols
    assert 99 in c  # the last column is always kept (the last rows here are sea)
    tri = mesh.triangles
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])  # from the winding itself
    assert (normals[:, UP[fmt]] > 0).all()
    if fmt != "stl":
        assert (np.asarray(mesh.vertex_normals)[:, 1] > 0).all()


def test_nodata_hole_has_no_faces(srtm, tmp_path):
    elev = srtm.elevation[:64, :64].copy()
    elev[20:30, 10:40] = np.nan
    dem = Dem.from_array(elev, pixel_size=(30.0, 30.0))
    for fmt in ("obj", "glb", "stl"):
        export.export_dem(dem, tmp_path / f"h.{fmt}")
        mesh = trimesh.load(tmp_path / f"h.{fmt}", force="mesh")
        r, c, _ = _grid_of(mesh, fmt, dem)
        centre_r, centre_c = r[mesh.faces].mean(1), c[mesh.faces].mean(1)
        assert dem.valid[r, c].all()
        # grid nodes 20..29 x 10..39 are nodata: no triangle reaches into the hole's interior
        inside = (centre_r > 19.5) & (centre_r < 29.5) & (centre_c > 9.5) & (centre_c < 39.5)
        assert not inside.any()
        assert len(mesh.faces) == _expected_triangles(dem.valid, 1)


def test_glb_structure(coast):
    glb = export.encode(coast, "glb", mesh_step=2)[".glb"]
    g = pygltflib.GLTF2.load_from_bytes(glb)
    assert len(g.meshes) == 1 and len(g.nodes) == 1 and g.scenes[g.scene].nodes == [0]
    prim = g.meshes[0].primitives[0]
    assert prim.attributes.POSITION is not None and prim.attributes.NORMAL is not None
    assert prim.attributes.TEXCOORD_0 is not None
    idx = g.accessors[prim.indices]
    assert idx.componentType == pygltflib.UNSIGNED_INT and idx.count % 3 == 0
    pos = g.accessors[prim.attributes.POSITION]
    blob = g.binary_blob()
    view = g.bufferViews[pos.bufferView]
    xyz = np.frombuffer(blob, "<f4", pos.count * 3, view.byteOffset).reshape(-1, 3)
    assert pos.min == xyz.min(0).tolist() and pos.max == xyz.max(0).tolist()
    assert all(a.min is not None and a.max is not None for a in g.accessors)
    assert pos.max[0] == pytest.approx(99 * coast.pixel_size[0], rel=1e-6)


def test_max_triangles_picks_the_smallest_step(coast):
    limit = 2000
    files = export.encode(coast, "stl", max_triangles=limit)
    n = int(np.frombuffer(files[".stl"], "<u4", 1, 80)[0])
    assert n <= limit
    steps = [s for s in range(1, 20) if export.triangle_count(coast, s) <= limit]
    assert n == export.triangle_count(coast, steps[0])
    assert export.triangle_count(coast, steps[0] - 1) > limit
    # a strip of land two rows high: only step 1 has triangles (8), so nothing fits 2
    strip = Dem.from_array(np.where(np.arange(5)[:, None] < 2, 1.0, np.nan) * np.ones((5, 5)))
    with pytest.raises(TerrasketchError, match="no mesh step fits max triangles 2: the smallest mesh has 8"):
        export.encode(strip, "obj", max_triangles=2)


def test_mesh_without_pixel_size_uses_unit_pixels(tmp_path):
    dem = Dem.from_array(np.arange(12, dtype=np.float32).reshape(3, 4))
    mesh = trimesh.load(export.export_dem(dem, tmp_path / "u.obj")[0], force="mesh")
    assert np.allclose(mesh.bounds, [[0, 0, 0], [3, 11, 2]])
    assert len(mesh.faces) == 12
    coarse = trimesh.load(export.export_dem(dem, tmp_path / "c.obj", mesh_step=2)[0], force="mesh")
    assert np.allclose(coarse.bounds, mesh.bounds)  # rows 0, 2 and columns 0, 2, 3: the last kept
    assert len(coarse.vertices) == 6 and len(coarse.faces) == 4


def test_cli_export(srtm_path, tmp_path, capsys):
    assert main(["export", str(srtm_path), "-o", str(tmp_path / "t.glb"), "--mesh-step", "4"]) == 0
    assert "wrote" in capsys.readouterr().out
    assert trimesh.load(tmp_path / "t.glb", force="mesh").faces.shape[1] == 3
    assert main(["export", str(srtm_path), "-o", str(tmp_path / "u.png"), "--unity"]) == 0
    assert read_dem(tmp_path / "u.png").shape == (257, 257)
    assert main(["export", str(srtm_path), "-o", str(tmp_path / "heights.bin"), "--format", "r16",
                 "--size", "64x96"]) == 0
    assert json.loads((tmp_path / "heights.bin.json").read_text())["width"] == 96
    assert sorted(p.name for p in tmp_path.iterdir()) == ["heights.bin", "heights.bin.json", "t.glb",
                                                          "u.png", "u.png.json"]


@pytest.mark.parametrize("args,fragment", [
    (["-o", "{tmp}/out.xyz"], "unknown export format .xyz"),
    (["-o", "{tmp}/out.obj", "--mesh-step", "0"], "mesh step must be a whole number >= 1"),
    (["-o", "{tmp}/out.stl", "--unity", "--size", "1x5"], "unity applies to png16, r16 only"),
    (["-o", "{tmp}/out.tif", "--format", "glb"], "ends in .tif (geotiff), not glb"),
])
def test_cli_export_bad_options(srtm_path, tmp_path, capsys, args, fragment):
    args = [a.format(tmp=tmp_path) for a in args]
    assert main(["export", str(srtm_path), *args]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("terrasketch: error:") and fragment in err[0]
    assert list(tmp_path.iterdir()) == []  # nothing written, no .part files


def test_cli_export_not_a_dem(tmp_path, capsys):
    (tmp_path / "notes.tif").write_text("not elevation data")
    assert main(["export", str(tmp_path / "notes.tif"), "-o", str(tmp_path / "x.obj")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "not a raster" in err[0]
    assert [p.name for p in tmp_path.iterdir()] == ["notes.tif"]


def test_failed_write_leaves_no_files(srtm, tmp_path, monkeypatch):
    """A failure while writing the pair leaves neither file nor a temporary one."""
    from terrasketch import atomic
    real = atomic.Path.write_bytes
    calls = []

    def failing(self, data):
        calls.append(self)
        if len(calls) == 2:
            raise OSError("disk full")
        return real(self, data)

    monkeypatch.setattr(atomic.Path, "write_bytes", failing)
    with pytest.raises(OSError, match="disk full"):
        export.export_dem(srtm, tmp_path / "h.png")
    assert list(tmp_path.iterdir()) == []


def test_two_heightmaps_of_one_stem_keep_their_own_sidecars(srtm_path, tmp_path):
    """``-o h.r16 --unity`` then ``-o h.png``: both read back right (they shared h.json)."""
    assert main(["export", str(srtm_path), "-o", str(tmp_path / "h.r16"), "--unity"]) == 0
    assert main(["export", str(srtm_path), "-o", str(tmp_path / "h.png")]) == 0
    assert read_dem(tmp_path / "h.r16").shape == (257, 257)
    assert read_dem(tmp_path / "h.png").shape == (384, 384)


def test_an_older_exports_stem_sidecar_is_still_read(srtm, tmp_path):
    export.export_dem(srtm, tmp_path / "old.r16")
    (tmp_path / "old.r16.json").rename(tmp_path / "old.json")    # how exports were named before
    back = read_dem(tmp_path / "old.r16")
    assert back.shape == (384, 384) and np.array_equal(back.valid, srtm.valid)
    # but a png16 sidecar of that stem is not taken for a raw file's
    export.export_dem(srtm, tmp_path / "other.png")
    (tmp_path / "other.png.json").rename(tmp_path / "other.json")
    (tmp_path / "old.r16").rename(tmp_path / "other.r16")
    plain = read_dem(tmp_path / "other.r16")   # square, so read without one: relative heights
    assert plain.valid.all() and np.nanmax(plain.elevation) <= 1.0


def _mesh_heights_at_cells(mesh, shape, px, py):
    """The mesh's height at every grid cell centre, by linear interpolation over its own
    triangles (matplotlib's triangulation, independent of the exporter)."""
    import matplotlib.tri as mtri
    v = np.asarray(mesh.vertices)
    tri = mtri.Triangulation(v[:, 0], v[:, 2], np.asarray(mesh.faces))
    rows, cols = np.mgrid[0:shape[0], 0:shape[1]]
    return np.asarray(mtri.LinearTriInterpolator(tri, v[:, 1])(cols * px, rows * py))


def test_max_error_mesh_keeps_its_error_bound_with_far_fewer_triangles(globe_path, tmp_path):
    dem = read_dem(globe_path)                     # real Karakoram relief, 256 x 256, no holes
    dem = Dem.from_array(dem.elevation, pixel_size=(800.0, 900.0))
    assert dem.valid.all()
    full = 2 * 255 * 255
    for max_error in (50.0, 200.0):               # 1 km cells of the Karakoram: rough ground
        path = export.export_dem(dem, tmp_path / f"e{max_error:g}.obj", max_error=max_error)[0]
        mesh = trimesh.load(path, force="mesh", process=False)
        assert len(mesh.faces) < (0.8 if max_error == 50 else 0.4) * full
        got = _mesh_heights_at_cells(mesh, dem.shape, 800.0, 900.0)
        assert np.isfinite(got).all()              # the mesh covers every cell
        assert np.abs(got - dem.elevation).max() <= max_error * (1 + 1e-3)
        normals = np.asarray(mesh.face_normals)
        assert (normals[:, 1] > 0).all()           # every triangle faces up
        assert np.allclose(mesh.bounds[:, 0], [0, 255 * 800.0]) and np.allclose(mesh.bounds[:, 2], [0, 255 * 900.0])
    coarse = trimesh.load(tmp_path / "e200.obj", force="mesh", process=False)
    fine = trimesh.load(tmp_path / "e50.obj", force="mesh", process=False)
    assert len(coarse.faces) < len(fine.faces)
    for fmt in ("glb", "stl"):                    # the other mesh formats take it too
        mesh = trimesh.load(export.export_dem(dem, tmp_path / f"e.{fmt}", max_error=200.0)[0], force="mesh")
        assert len(mesh.faces) == len(coarse.faces)


def test_max_error_refuses_what_it_cannot_do(srtm, tmp_path):
    with pytest.raises(TerrasketchError, match="nodata cells; the max-error mesher"):
        export.encode(srtm, "obj", max_error=1.0)
    with pytest.raises(TerrasketchError, match="max error must be a positive"):
        export.encode(srtm, "obj", max_error=0)
    with pytest.raises(TerrasketchError, match="give max error alone"):
        export.encode(srtm, "obj", max_error=1.0, mesh_step=2)
    with pytest.raises(TerrasketchError, match="max error applies to obj, glb, stl only"):
        export.encode(srtm, "png16", max_error=1.0)
    assert not list(tmp_path.iterdir())

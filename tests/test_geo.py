import math

import numpy as np
import pytest
import rasterio
import rasterio.shutil
from affine import Affine
from PIL import Image

from terrasketch.errors import TerrasketchError
from terrasketch.geo import Dem, ground_pixel_size, read_dem, write_geotiff
from terrasketch.geo.dem import metres_per_degree
from terrasketch.geo.windows import centre_square, resize_dem


def test_geotiff_fixture_reads_as_float32_metres_with_mask(srtm_path):
    dem = read_dem(srtm_path)
    assert dem.elevation.dtype == np.float32 and dem.shape == (384, 384)
    with rasterio.open(srtm_path) as src:
        raw = src.read(1)
    assert np.array_equal(dem.valid, raw != -32767)
    assert 0.05 < 1 - dem.valid.mean() < 0.2  # the sea is masked, not a magic number
    assert np.isnan(dem.elevation[~dem.valid]).all()
    assert np.array_equal(dem.elevation[dem.valid], raw[raw != -32767].astype(np.float32))
    lo, hi = dem.elevation_range()
    assert lo < 5 and 700 < hi < 800  # Mt Tamalpais, 784 m
    assert dem.crs.to_epsg() == 4326
    dx, dy = dem.pixel_size
    lat = 37.9
    assert dy == pytest.approx(30.8, abs=0.2)
    assert dx == pytest.approx(30.8 * math.cos(math.radians(lat)), rel=0.01)


def test_globe_pixels_are_not_square():
    tr = Affine(1 / 120, 0, 0, 0, -1 / 120, 50)
    dx_eq, dy_eq = ground_pixel_size(tr, rasterio.crs.CRS.from_epsg(4326), (12000, 1))  # centre 0 N
    dx_45, dy_45 = ground_pixel_size(tr, rasterio.crs.CRS.from_epsg(4326), (1200, 1))  # centre 45 N
    assert dx_eq == pytest.approx(927.6, abs=1) and dy_eq == pytest.approx(921.5, abs=1)
    assert dx_45 / dy_45 == pytest.approx(math.cos(math.radians(45)), rel=0.01)
    assert metres_per_degree(60)[0] == pytest.approx(55800, rel=0.01)


def test_geotiff_round_trip_keeps_float32_and_mask(srtm_path, tmp_path):
    dem = read_dem(srtm_path)
    out = write_geotiff(tmp_path / "out.tif", dem)
    back = read_dem(out)
    assert np.array_equal(back.valid, dem.valid)
    assert np.array_equal(back.elevation[back.valid], dem.elevation[dem.valid])
    assert back.transform.almost_equals(dem.transform) and back.crs == dem.crs
    assert list(tmp_path.iterdir()) == [out]  # no temporary left behind


def test_netcdf_reads_through_gdal(srtm_path, tmp_path):
    dem = read_dem(srtm_path)
    part = dem.window(0, 200, 64, 64)
    tif = write_geotiff(tmp_path / "x.tif", Dem.from_array(np.nan_to_num(part.elevation),
                                                         transform=part.transform, crs=part.crs))
    nc = tmp_path / "x.nc"
    rasterio.shutil.copy(tif, nc, driver="netCDF")  # GDAL's CreateCopy
    back = read_dem(nc)
    assert back.shape == (64, 64)
    assert np.allclose(back.elevation, np.nan_to_num(dem.elevation[:64, 200:264]))


def test_npz_key_and_only_array(globe_path, tmp_path):
    dem = read_dem(globe_path)  # the only 2-D array
    assert dem.shape == (256, 256) and dem.pixel_size is None
    assert dem.elevation_range() == (2154.0, 8311.0)
    tr = Affine(1 / 120, 0, 75.41666, 0, -1 / 120, 36.66666)
    geo = read_dem(globe_path, key="elevation", transform=tr, crs="EPSG:4326")
    assert geo.pixel_size[0] < geo.pixel_size[1]
    two = tmp_path / "two.npz"
    np.savez(two, a=np.zeros((4, 4)), b=np.ones((4, 4)), dx=np.float64(1))
    with pytest.raises(TerrasketchError, match="--key"):
        read_dem(two)
    assert read_dem(two, key="b").elevation.mean() == 1
    with pytest.raises(TerrasketchError, match="no array 'c'"):
        read_dem(two, key="c")


def test_png_heightmap_16bit(tmp_path):
    raw = (np.arange(64 * 64, dtype=np.uint32).reshape(64, 64) * 16).astype(np.uint16)
    path = tmp_path / "h.png"
    Image.fromarray(raw).save(path)
    dem = read_dem(path, height_scale=1000.0)
    assert dem.elevation.dtype == np.float32
    assert np.allclose(dem.elevation, raw / 65535 * 1000, atol=1e-3)
    assert np.allclose(read_dem(path).elevation, raw / 65535, atol=1e-6)


@pytest.mark.parametrize("make, message", [
    (lambda p: p.write_text("hello, not a raster"), "not a raster"),
    (lambda p: Image.fromarray(np.zeros((8, 8, 3), np.uint8)).save(p.with_suffix(".png")), "not a 16-bit"),
    (lambda p: np.savez(p.with_suffix(".npz"), e=np.full((8, 8), np.nan)), "no valid elevations"),
])
def test_bad_files_give_clear_errors(tmp_path, make, message):
    p = tmp_path / "bad.tif"
    make(p)
    target = next(tmp_path.iterdir())
    with pytest.raises(TerrasketchError, match=message):
        read_dem(target)


def test_all_nodata_geotiff(tmp_path):
    p = tmp_path / "nodata.tif"
    with rasterio.open(p, "w", driver="GTiff", width=16, height=16, count=1, dtype="int16",
                       nodata=-32768) as dst:
        dst.write(np.full((16, 16), -32768, np.int16), 1)
    with pytest.raises(TerrasketchError, match="no valid elevations"):
        read_dem(p)


def test_missing_file():
    with pytest.raises(TerrasketchError, match="no such file"):
        read_dem("/nonexistent/dem.tif")


def test_resize_keeps_mask_and_scales_pixel_size(srtm_path):
    dem = centre_square(read_dem(srtm_path))
    small = resize_dem(dem, 96, 96)
    assert small.shape == (96, 96)
    assert small.pixel_size[1] == pytest.approx(dem.pixel_size[1] * 4)
    assert not small.valid.all() and small.valid.mean() <= dem.valid.mean()
    assert np.nanmax(small.elevation) <= np.nanmax(dem.elevation) + 1e-3


def test_window_transform_follows(srtm_path):
    dem = read_dem(srtm_path)
    w = dem.window(100, 50, 64, 64)
    assert w.transform @ (0, 0) == pytest.approx(dem.transform @ (50, 100))
    assert np.array_equal(w.valid, dem.valid[100:164, 50:114])
    with pytest.raises(ValueError):
        dem.window(350, 0, 64, 64)


def test_dem_from_array_masks_nonfinite():
    d = Dem.from_array(np.array([[1, np.inf], [np.nan, 4]]), pixel_size=30)
    assert d.valid.tolist() == [[True, False], [False, True]] and d.pixel_size == (30.0, 30.0)


def _reprojected(src_path, dst_path, crs):
    """The real SRTM fixture warped into another CRS (bilinear), as a GeoTIFF."""
    from rasterio.warp import Resampling, calculate_default_transform, reproject
    with rasterio.open(src_path) as src:
        tr, w, h = calculate_default_transform(src.crs, crs, src.width, src.height, *src.bounds)
        profile = src.profile | {"crs": crs, "transform": tr, "width": w, "height": h,
                                 "dtype": "float32", "nodata": float("nan")}
        with rasterio.open(dst_path, "w", **profile) as dst:
            reproject(rasterio.band(src, 1), rasterio.band(dst, 1), resampling=Resampling.bilinear,
                      dst_nodata=float("nan"))
    return tr


def test_web_mercator_pixels_are_measured_on_the_ground(srtm_path, tmp_path):
    source = read_dem(srtm_path)
    tr = _reprojected(srtm_path, tmp_path / "merc.tif", "EPSG:3857")
    dem = read_dem(tmp_path / "merc.tif")
    lat = math.degrees(2 * math.atan(math.exp((tr * (0, dem.shape[0] / 2))[1] / 6378137)) - math.pi / 2)
    projected = tr.a
    # Mercator stretches by 1/cos(lat): the ground pixel is the projected one times cos(lat)
    assert dem.pixel_size[0] == pytest.approx(projected * math.cos(math.radians(lat)), rel=0.01)
    assert dem.pixel_size[0] < 0.85 * projected
    # the same ground, measured both ways: the warped raster spans what the source spans
    src_w = source.pixel_size[0] * source.shape[1]
    assert dem.pixel_size[0] * dem.shape[1] == pytest.approx(src_w, rel=0.02)
    src_h = source.pixel_size[1] * source.shape[0]
    assert dem.pixel_size[1] * dem.shape[0] == pytest.approx(src_h, rel=0.02)
    # and a mesh of it is as wide as the ground (it was 1.24x too wide at the projected size)
    import trimesh

    from terrasketch.export import export_dem
    export_dem(dem, tmp_path / "merc.obj")
    mesh = trimesh.load(tmp_path / "merc.obj", force="mesh")
    assert mesh.extents[0] == pytest.approx(dem.pixel_size[0] * (dem.shape[1] - 1), rel=0.01)


def test_a_true_scale_projection_keeps_its_pixel_size(srtm_path, tmp_path):
    tr = _reprojected(srtm_path, tmp_path / "utm.tif", "EPSG:32610")   # UTM 10N: scale ~0.9996-1.0004
    dem = read_dem(tmp_path / "utm.tif")
    assert dem.pixel_size[0] == pytest.approx(tr.a, rel=0.002)
    assert dem.pixel_size[1] == pytest.approx(-tr.e, rel=0.002)


def test_srtm_hgt_tile_reads_georeferenced_with_voids_masked(srtm_path, tmp_path):
    """A real-format SRTM ``.hgt`` (3601 x 3601 big-endian int16, placed by its file name)
    built from the packaged tile N37W123: the fixture's window at its place, voids elsewhere."""
    with rasterio.open(srtm_path) as src:
        crop = src.read(1)
        nodata = src.nodata
    tile = np.full((3601, 3601), -32768, np.int16)          # SRTM's void value
    tile[110:494, 1263:1647] = np.where(crop == nodata, -32768, crop)
    tile.astype(">i2").tofile(tmp_path / "N37W123.hgt")
    dem = read_dem(tmp_path / "N37W123.hgt")
    assert dem.shape == (3601, 3601) and dem.elevation.dtype == np.float32
    assert dem.crs.to_epsg() == 4326
    # pixel-is-point: the first sample's centre is the tile's corner, 38 N 123 W
    assert dem.transform.c == pytest.approx(-123 - 0.5 / 3600) and dem.transform.f == pytest.approx(38 + 0.5 / 3600)
    assert dem.valid.sum() == (crop != nodata).sum()         # voids are the mask, not -32768 m
    window = dem.window(110, 1263, 384, 384)
    fixture = read_dem(srtm_path)
    assert np.array_equal(window.valid, fixture.valid)
    assert np.array_equal(window.elevation[window.valid], fixture.elevation[fixture.valid])
    assert window.transform.almost_equals(fixture.transform, precision=1e-9)
    assert window.pixel_size == pytest.approx(fixture.pixel_size)


def test_georef_over_a_dem_follows_how_maps_are_made_from_it(srtm_path):
    from terrasketch.geo import Georef
    from terrasketch.geo.windows import centre_square, georef_over, resize_dem
    dem = read_dem(srtm_path).window(0, 0, 384, 300)          # not square
    # a square map of it is its centred square, as `extract --size` and the app make it
    g = georef_over(dem, (128, 128))
    made = resize_dem(centre_square(dem), 128, 128)
    assert g.crs == dem.crs and g.transform.almost_equals(made.transform, precision=1e-12)
    # a map of the DEM's own aspect spans all of it
    whole = georef_over(dem, (192, 150))
    assert whole.transform.almost_equals(resize_dem(dem, 192, 150).transform, precision=1e-12)
    with pytest.raises(TerrasketchError, match="does not fit"):
        georef_over(dem, (100, 200))
    with pytest.raises(TerrasketchError, match="no CRS"):
        georef_over(Dem.from_array(dem.elevation, pixel_size=30.0), (128, 128))
    assert Georef.from_json(g.to_json()) == g
    with pytest.raises(TerrasketchError, match="not a georeference"):
        Georef.from_json({"crs": "EPSG:4326", "transform": [0, 0, 0, 0, 0, 0]})

"""The app in a real browser: Debian's chromium driven by Playwright against a real uvicorn
server on the shipped model.  Screenshots of every step go to ``test-artifacts/``
(``TERRASKETCH_ARTIFACTS`` overrides), for people to look at."""

import base64
import io
import json
import os
import shutil
import time
from pathlib import Path

import numpy as np
import pytest
import rasterio
from PIL import Image

from terrasketch.app.server import create_app
from terrasketch.geo import read_dem
from tests.conftest import serving

CHROMIUM = "/usr/bin/chromium"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--no-first-run"]
ARTIFACTS = Path(os.environ.get("TERRASKETCH_ARTIFACTS", Path(__file__).parents[1] / "test-artifacts"))


@pytest.fixture(scope="module")
def server(shipped_pipeline):
    with serving(create_app(shipped_pipeline)) as port:
        yield f"http://127.0.0.1:{port}/"


@pytest.fixture(scope="module")
def browser():
    if not shutil.which(CHROMIUM):
        pytest.fail(f"{CHROMIUM} is missing: install Debian's chromium (apt-get install chromium), "
                    "as the README's test command does")
    from playwright.sync_api import sync_playwright
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        yield b
        b.close()


@pytest.fixture
def page(browser, server, request):
    ctx = browser.new_context(viewport={"width": 1280, "height": 800}, accept_downloads=True)
    pg = ctx.new_page()
    errors = []
    pg.on("pageerror", lambda e: errors.append(str(e)))
    pg.goto(server)
    wait_generation(pg, 1)
    yield pg
    ctx.close()
    assert not errors, f"JavaScript errors: {errors}"


def shot(page, name):
    ARTIFACTS.mkdir(exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / f"{name}.png"))


def generation(page) -> int:
    return page.evaluate("window.terrasketch.generation")


def wait_generation(page, n, timeout=20000):
    page.wait_for_function(f"window.terrasketch && window.terrasketch.generation >= {n}", timeout=timeout)


# the page's terrain as base64 of its float32 bytes: exact, and ~20x quicker out of the page
# than a JSON array of numbers (2.3 s against 0.1 s at 512 px)
_HEIGHTS = """(() => { const t = window.terrasketch.terrain, h = t.heights;
  const b = new Uint8Array(h.buffer, h.byteOffset, h.byteLength); let s = "";
  for (let i = 0; i < b.length; i += 0x8000) s += String.fromCharCode.apply(null, b.subarray(i, i + 0x8000));
  return {d: btoa(s), w: t.w, n: t.h, type: h.constructor.name}; })()"""


def terrain(page) -> np.ndarray:
    t = page.evaluate(_HEIGHTS)
    assert t["type"] == "Float32Array", t["type"]
    return np.frombuffer(base64.b64decode(t["d"]), "<f4").reshape(t["n"], t["w"]).copy()


def _png(url) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(base64.b64decode(url.split(",")[1]))).convert("RGB"))


def map_pixels(page) -> np.ndarray:
    """The map as the page sends it to the server (the encoding: R ridges, G band, B valleys)."""
    return _png(page.evaluate("window.terrasketch.mapDataURL()"))


def shown_pixels(page) -> np.ndarray:
    """The map canvas as the user sees it (display colours)."""
    return _png(page.evaluate("document.getElementById('map').toDataURL()"))


def draw(page, points, size=128):
    """A mouse stroke through ``points`` given in map pixels (0..size)."""
    box = page.locator("#map").bounding_box()
    scale = box["width"] / size
    xy = [(box["x"] + x * scale, box["y"] + y * scale) for x, y in points]
    page.mouse.move(*xy[0])
    page.mouse.down()
    for (x0, y0), (x1, y1) in zip(xy, xy[1:]):
        for t in np.linspace(0, 1, 8)[1:]:
            page.mouse.move(x0 + (x1 - x0) * t, y0 + (y1 - y0) * t)
    page.mouse.up()


def stroke_and_wait(page, points):
    n = generation(page)
    draw(page, points)
    wait_generation(page, n + 1)
    page.wait_for_function("!document.getElementById('statusline').textContent.includes('…')")


@pytest.mark.slow
def test_draw_view_undo_interpolate_export(page, tmp_path):
    shot(page, "01-opened")
    n = generation(page)
    page.click("#clear")   # from a blank map: every stroke below is ours
    wait_generation(page, n + 1)
    assert map_pixels(page)[..., [0, 2]].max() == 0 and (map_pixels(page)[..., 1] == 63).all()
    start = terrain(page)
    assert start.shape == (128, 128) and 0 <= start.min() and start.max() <= 1

    # a broad band-4 (highest) stroke: the map's G channel is 255 there and the terrain rises
    page.keyboard.press("4")
    stroke_and_wait(page, [(20, 100), (60, 100), (100, 100)])
    m = map_pixels(page)
    assert (m[96:105, 30:90, 1] == 255).all()
    raised = terrain(page)
    assert raised[92:108, 30:90].mean() > start[92:108, 30:90].mean() + 0.02
    shot(page, "02-band-drawn")

    # a ridge across the canvas: red strokes on the map, a new terrain
    page.keyboard.press("r")
    stroke_and_wait(page, [(10, 30), (64, 40), (118, 30)])
    assert map_pixels(page)[28:42, 20:110, 0].max() == 255
    ridged = terrain(page)
    assert np.abs(ridged - raised).max() > 0
    shot(page, "03-ridge-drawn")

    # the 3D view rendered a real picture (WebGL, not a blank canvas)
    url = page.evaluate("document.querySelector('#view3d canvas').toDataURL()")
    gl = np.asarray(Image.open(io.BytesIO(base64.b64decode(url.split(",")[1]))).convert("RGB"), np.float32)
    assert gl.shape[0] > 200 and gl.shape[1] > 400
    assert gl.std() > 15, "the 3D view looks blank"
    assert (np.abs(gl - np.array([13, 16, 20])).sum(-1) > 30).mean() > 0.2, "no terrain in the 3D view"

    # undo (Ctrl+Z) removes the ridge and brings back exactly the band-stroke terrain; redo restores
    n = generation(page)
    page.keyboard.press("Control+z")
    wait_generation(page, n + 1)
    assert map_pixels(page)[28:42, 20:110, 0].max() == 0
    np.testing.assert_array_equal(terrain(page), raised)
    n = generation(page)
    page.keyboard.press("Control+Shift+z")
    wait_generation(page, n + 1)
    np.testing.assert_array_equal(terrain(page), ridged)
    shot(page, "04-undo-redo")

    # interpolation: A = this map, B = a real patch; g follows live
    a_terrain = terrain(page)
    page.click("#a-from-canvas")
    n = generation(page)
    page.click("#random-real")
    wait_generation(page, n + 1)
    b_map_terrain = terrain(page)
    page.click("#b-from-canvas")   # both slots full: the blend shows, at g = 1 (A)
    page.wait_for_function("document.getElementById('statusline').textContent.includes('g = 1.00')")
    # each slot keeps the pixel size it was taken at (A the drawing's, B the real patch's), so
    # each end is exactly its slot's own terrain, and the pixel-size field shows the blend's
    px_a, px_b = page.evaluate("[window.terrasketch.slotPixels.a, window.terrasketch.slotPixels.b]")
    assert px_b == float(page.evaluate("window.terrasketch.canvasPixel"))
    np.testing.assert_allclose(terrain(page), a_terrain, atol=1e-5)
    assert float(page.input_value("#pixel-size")) == pytest.approx(px_a, rel=1e-3)
    page.locator("#gamma").fill("0")
    page.wait_for_function("document.getElementById('statusline').textContent.includes('g = 0.00')")
    np.testing.assert_allclose(terrain(page), b_map_terrain, atol=1e-5)
    assert float(page.input_value("#pixel-size")) == pytest.approx(px_b, rel=1e-3)
    page.locator("#gamma").fill("0.5")
    page.wait_for_function("document.getElementById('statusline').textContent.includes('g = 0.50')")
    mid = terrain(page)
    assert np.abs(mid - a_terrain).mean() > 0.005 and np.abs(mid - b_map_terrain).mean() > 0.005
    assert float(page.input_value("#pixel-size")) == pytest.approx((px_a * px_b) ** 0.5, rel=1e-3)
    shot(page, "05-interpolated")
    # a project saved while blending keeps the canvas's own pixel size, and each slot's
    with page.expect_download() as dl:
        page.click("#save-project")
    saved = json.loads(open(dl.value.path()).read())
    assert saved["units"]["pixel_size"] == px_b and saved["slot_pixel_sizes"] == {"a": px_a, "b": px_b}

    # the animation downloads as a GIF of 24 frames
    with page.expect_download() as dl:
        page.click("#anim-gif")
    gif = tmp_path / "anim.gif"
    dl.value.save_as(gif)
    assert Image.open(gif).n_frames == 24

    # export the shown terrain as GeoTIFF in metres and read it back
    page.fill("#min-elev", "100")
    page.fill("#max-elev", "2100")
    page.fill("#pixel-size", "25")
    n, before = generation(page), terrain(page)
    page.locator("#pixel-size").dispatch_event("change")
    wait_generation(page, n + 1)    # the terrain is made again for 25 m pixels: smoothed
    assert "made for 25 m pixels" in page.text_content("#statusline")
    assert np.abs(terrain(page) - before).mean() > 1e-4
    page.select_option("#format", "geotiff")
    with page.expect_download() as dl:
        page.click("#download")
    assert dl.value.suggested_filename == "terrain.tif"
    tif = tmp_path / "terrain.tif"
    dl.value.save_as(tif)
    dem = read_dem(tif)
    assert dem.shape == (128, 128) and dem.pixel_size == (25.0, 25.0)
    np.testing.assert_allclose(dem.elevation, 100 + terrain(page).astype(np.float64) * 2000, atol=0.01)
    # and as a mesh within 1 m of it: fewer triangles than the grid, no cell further off
    page.select_option("#format", "obj")
    page.select_option("#mesh-detail", "e1")
    with page.expect_download() as dl:
        page.click("#download")
    dl.value.save_as(tmp_path / "terrain.obj")
    import matplotlib.tri as mtri
    import trimesh
    mesh = trimesh.load(tmp_path / "terrain.obj", force="mesh", process=False)
    assert len(mesh.faces) < 2 * 127 * 127
    v = np.asarray(mesh.vertices)
    rows, cols = np.mgrid[0:128, 0:128]
    surface = mtri.LinearTriInterpolator(mtri.Triangulation(v[:, 0], v[:, 2], np.asarray(mesh.faces)), v[:, 1])
    assert np.abs(np.asarray(surface(cols * 25.0, rows * 25.0)) - dem.elevation).max() <= 1.0 + 1e-3
    page.select_option("#format", "geotiff")
    page.select_option("#mesh-detail", "")
    shot(page, "06-exported")


def test_variants_and_adoption(page):
    page.click("#hints-ok")                               # the README's screenshot: no first-run hints
    n_before = generation(page)
    page.click("#show-variants")
    page.wait_for_function("document.querySelectorAll('#variant-thumbs canvas').length === 6")
    thumb = page.locator("#variant-thumbs canvas").nth(2)
    seed = int(thumb.get_attribute("data-seed"))
    thumb.click()
    wait_generation(page, n_before + 1)
    assert page.is_checked("#sample") and int(page.input_value("#seed")) == seed
    page.wait_for_function(f"document.getElementById('statusline').textContent.includes('seed {seed}')")
    page.evaluate("window.scrollTo(0, 0)")
    shot(page, "07-variants")


def test_load_map_file_and_pair(page, tmp_path):
    from terrasketch.app.server import Samples
    m = Samples().maps[3]
    Image.fromarray(np.concatenate([m, np.full_like(m, 80)], axis=1)).save(tmp_path / "pair.png")
    n = generation(page)
    page.set_input_files("#load-map", str(tmp_path / "pair.png"))   # sketch | DEM, 128 x 256
    wait_generation(page, n + 1)
    got = map_pixels(page)
    assert (got[..., 1] == m[..., 1]).mean() > 0.99   # the sketch half, bands intact
    assert not page.evaluate("document.getElementById('statusline').classList.contains('error')")
    assert terrain(page).shape == (128, 128)


def test_load_map_and_errors_show_in_status_line(page, tmp_path, srtm_path):
    bad = tmp_path / "notes.png"
    bad.write_text("not an image")
    page.set_input_files("#load-map", str(bad))
    page.wait_for_function("document.getElementById('statusline').classList.contains('error')")
    assert "not a PNG" in page.text_content("#statusline")
    shot(page, "08-error")

    n = generation(page)
    page.set_input_files("#load-dem", str(srtm_path))
    wait_generation(page, n + 1)
    assert "srtm_tamalpais.tif" in page.text_content("#real-info")
    assert float(page.input_value("#max-elev")) > float(page.input_value("#min-elev"))
    assert map_pixels(page)[..., 1].max() == 255
    shot(page, "09-from-dem")


def test_a_large_canvas_is_one_seamless_terrain(page):
    page.select_option("#canvas-size", "512")
    page.wait_for_function("window.terrasketch.terrain && window.terrasketch.terrain.w === 512", timeout=30000)
    assert page.evaluate("document.getElementById('map').width") == 512
    page.keyboard.press("4")
    n = generation(page)
    box = page.locator("#map").bounding_box()
    page.mouse.move(box["x"] + 60, box["y"] + 400)
    page.mouse.down()
    page.mouse.move(box["x"] + 450, box["y"] + 420, steps=20)
    page.mouse.up()
    wait_generation(page, n + 1, timeout=30000)
    h = terrain(page)
    assert h.shape == (512, 512)
    from terrasketch.mosaic import seam_ratio
    assert seam_ratio(h, 128, 64) < 1.3
    shot(page, "10-large-canvas")


def test_a_stroke_brings_back_only_what_it_changed_and_the_page_shows_the_whole_terrain(page):
    """On a large canvas a ridge's map goes to the server as the box the stroke changed, and
    its answer is the box of heights it changed; the page pastes it into the terrain it
    holds and redraws the hillshade there only. The page's terrain is then the server's whole
    answer for the map to 1e-6, and its hillshade a full redraw's; so after an undo, whose
    map also goes as a box."""
    page.select_option("#canvas-size", "512")
    page.wait_for_function("window.terrasketch.terrain && window.terrasketch.terrain.w === 512", timeout=30000)
    page.wait_for_function("!document.getElementById('statusline').textContent.includes('…')", timeout=30000)
    boxes, maps = page.evaluate("[window.terrasketch.boxAnswers, window.terrasketch.boxMaps]")

    def whole_terrain():
        whole = page.evaluate("""fetch('/api/generate', {method: 'POST', headers: {'Content-Type': 'application/json'},
                                  body: JSON.stringify({map: window.terrasketch.mapDataURL()})}).then((r) => r.json())""")
        assert whole["box"] is None
        return np.frombuffer(base64.b64decode(whole["data"]), "<f4").reshape(512, 512)
    page.keyboard.press("r")
    n = generation(page)
    draw(page, [(200, 260), (330, 300)], size=512)
    wait_generation(page, n + 1, timeout=30000)
    assert page.evaluate("[window.terrasketch.boxAnswers, window.terrasketch.boxMaps]") == [boxes + 1, maps + 1]
    np.testing.assert_allclose(terrain(page), whole_terrain(), atol=1e-6, rtol=0)
    before_undo = terrain(page)
    page.click("#undo")
    wait_generation(page, n + 2, timeout=30000)
    assert page.evaluate("window.terrasketch.boxMaps") == maps + 2
    undone = terrain(page)
    np.testing.assert_allclose(undone, whole_terrain(), atol=1e-6, rtol=0)
    assert np.abs(undone - before_undo).max() > 1e-3          # the ridge is gone again
    page.click("#redo")
    wait_generation(page, n + 3, timeout=30000)
    np.testing.assert_allclose(terrain(page), before_undo, atol=1e-6, rtol=0)
    shade = _png(page.evaluate("document.getElementById('shade').toDataURL()"))
    page.evaluate("document.getElementById('exaggeration').dispatchEvent(new Event('input'))")   # a full redraw
    np.testing.assert_array_equal(shade, _png(page.evaluate("document.getElementById('shade').toDataURL()")))
    shot(page, "10b-box-answer")


def test_eraser_brush_size_and_save_map(page, tmp_path):
    n = generation(page)
    page.click("#clear")
    wait_generation(page, n + 1)
    page.keyboard.press("v")                        # valley pen
    assert "active" in page.get_attribute("[data-tool=valley]", "class")
    stroke_and_wait(page, [(20, 64), (108, 64)])
    assert map_pixels(page)[62:67, 30:100, 2].max() == 255
    page.keyboard.press("e")                        # eraser, made broad with ]
    for _ in range(10):
        page.keyboard.press("]")
    assert int(page.input_value("#brush-size")) == 16
    stroke_and_wait(page, [(10, 64), (118, 64)])
    assert map_pixels(page)[..., 2].max() == 0      # the valley is gone, the bands stay
    assert (map_pixels(page)[..., 1] == 63).all()
    with page.expect_download() as dl:
        page.click("#save-map")
    assert dl.value.suggested_filename == "map.png"
    dl.value.save_as(tmp_path / "map.png")
    saved = np.asarray(Image.open(tmp_path / "map.png").convert("RGB"))
    np.testing.assert_array_equal(saved, map_pixels(page))


# ---------------------------------------------------------------------- behaviour artists rely on

def _active(page, selector) -> bool:
    return "active" in (page.get_attribute(selector, "class") or "")


def test_shortcut_keys_in_a_focused_dropdown_are_shortcuts(page):
    """A focused dropdown used to take the key: "2" made the canvas 256 px (wiping the undo
    history), "R" picked RAW, "1" picked 12 variants."""
    stroke_and_wait(page, [(20, 20), (60, 60)])          # something to undo
    for sel, key, tool in (("#canvas-size", "2", "[data-tool=band][data-band='1']"),
                           ("#format", "r", "[data-tool=ridge]"),
                           ("#variant-count", "1", "[data-tool=band][data-band='0']")):
        before = page.input_value(sel)
        page.focus(sel)
        page.keyboard.press(key)
        assert page.input_value(sel) == before, f"{sel} took the key {key!r}"
        assert _active(page, tool), f"{key!r} in {sel} did not pick its tool"
    assert page.evaluate("document.getElementById('map').width") == 128
    assert page.is_enabled("#undo")
    page.focus("#format")                                 # the dropdown's own keys still work
    page.keyboard.press("ArrowDown")
    assert page.input_value("#format") == "png16"


def test_shortcuts_wait_while_the_help_is_open(page):
    caption, n = page.text_content("#real-info"), generation(page)
    page.keyboard.press("?")
    assert page.evaluate("document.getElementById('help').open")
    page.keyboard.press("t")                              # would load a random patch behind it
    page.keyboard.press("r")
    page.wait_for_timeout(400)
    assert generation(page) == n and page.text_content("#real-info") == caption
    assert not _active(page, "[data-tool=ridge]")
    page.keyboard.press("Escape")
    assert not page.evaluate("document.getElementById('help').open")
    page.keyboard.press("r")
    assert _active(page, "[data-tool=ridge]")


def test_variant_thumbnails_belong_to_the_map_they_were_made_for(page):
    thumbs = "document.querySelectorAll('#variant-thumbs canvas').length"
    page.click("#show-variants")
    page.wait_for_function(f"{thumbs} === 6")
    stroke_and_wait(page, [(30, 30), (90, 90)])
    assert page.evaluate(thumbs) == 0, "a stroke left the old map's variants on show"
    page.click("#show-variants")
    page.wait_for_function(f"{thumbs} === 6")
    n = generation(page)
    page.click("#random-real")
    wait_generation(page, n + 1)
    assert page.evaluate(thumbs) == 0, "a new patch left the old map's variants on show"


def _units(page):
    return tuple(page.input_value(s) for s in ("#min-elev", "#max-elev", "#pixel-size", "#exaggeration"))


def test_undo_brings_back_the_units_and_caption_of_the_map(page):
    before, caption = _units(page), page.text_content("#real-info")
    for _ in range(6):                                    # a patch other than the opening one
        n = generation(page)
        page.click("#random-real")
        wait_generation(page, n + 1)
        if page.text_content("#real-info") != caption:
            break
    after, new_caption = _units(page), page.text_content("#real-info")
    assert new_caption != caption and after != before
    n = generation(page)
    page.click("#undo")
    wait_generation(page, n + 1)
    assert _units(page) == before and page.text_content("#real-info") == caption
    n = generation(page)
    page.click("#redo")
    wait_generation(page, n + 1)
    assert _units(page) == after and page.text_content("#real-info") == new_caption


def test_clear_drops_the_caption_of_the_patch_and_undo_brings_it_back(page):
    caption, units = page.text_content("#real-info"), _units(page)
    assert caption.startswith("held-out test patch")
    n = generation(page)
    page.click("#clear")
    wait_generation(page, n + 1)
    assert page.text_content("#real-info") == "" and _units(page) == units
    assert not map_pixels(page)[..., [0, 2]].any()
    n = generation(page)
    page.click("#undo")
    wait_generation(page, n + 1)
    assert page.text_content("#real-info") == caption


def test_undo_stops_at_the_opening_map_and_the_buttons_say_so(page):
    assert page.is_disabled("#undo") and page.is_disabled("#redo")
    opening = map_pixels(page)
    stroke_and_wait(page, [(20, 64), (108, 64)])
    assert page.is_enabled("#undo") and page.is_disabled("#redo")
    n = generation(page)
    page.click("#undo")
    wait_generation(page, n + 1)
    np.testing.assert_array_equal(map_pixels(page), opening)   # the patch, not a blank map
    assert page.is_disabled("#undo") and page.is_enabled("#redo")
    page.keyboard.press("Control+z")                      # nothing left to undo: nothing happens
    page.wait_for_timeout(300)
    np.testing.assert_array_equal(map_pixels(page), opening)


def test_a_canvas_size_change_empties_the_interpolation_slots(page):
    page.click("#a-from-canvas")
    page.click("#b-from-canvas")
    assert page.is_enabled("#gamma")
    page.select_option("#canvas-size", "256")
    page.wait_for_function("window.terrasketch.terrain && window.terrasketch.terrain.w === 256", timeout=30000)
    # the shipped model makes a large canvas in one pass: the size says so, not "tiles"
    assert page.text_content("#canvas-size option[value='256']") == "256 px (one pass)"
    assert page.evaluate("window.terrasketch.slots") == {"a": None, "b": None}
    assert page.is_disabled("#gamma") and page.is_disabled("#anim-gif")
    page.click("#a-from-canvas")                          # a 256 px slot A, B still to fill
    assert page.is_disabled("#gamma")


@pytest.mark.parametrize("size", ["128", "256"])
def test_an_uploaded_dem_exports_in_the_range_its_fields_show(page, tmp_path, srtm_path, size):
    if size != "128":
        page.select_option("#canvas-size", size)
        page.wait_for_function(f"window.terrasketch.terrain && window.terrasketch.terrain.w === {size}",
                               timeout=30000)
    n = generation(page)
    page.set_input_files("#load-dem", str(srtm_path))
    wait_generation(page, n + 1)
    lo, hi = float(page.input_value("#min-elev")), float(page.input_value("#max-elev"))
    real = read_dem(srtm_path).elevation
    assert abs(lo - np.nanmin(real)) < 0.05 * (hi - lo) and abs(hi - np.nanmax(real)) < 0.05 * (hi - lo)
    page.select_option("#format", "geotiff")
    with page.expect_download() as dl:
        page.click("#download")
    dl.value.save_as(tmp_path / "t.tif")
    dem = read_dem(tmp_path / "t.tif")
    assert dem.shape == (int(size), int(size))
    assert abs(float(dem.elevation.min()) - lo) < 0.01 and abs(float(dem.elevation.max()) - hi) < 0.01
    # and where the DEM lies: its CRS, the same ground (the fixture is square), even after a stroke
    with rasterio.open(srtm_path) as src, rasterio.open(tmp_path / "t.tif") as out:
        assert out.crs == src.crs
        assert np.allclose(tuple(out.bounds), tuple(src.bounds), atol=1e-9)
    box = page.locator("#map").bounding_box()
    n = generation(page)
    page.keyboard.press("r")
    page.mouse.move(box["x"] + 40, box["y"] + 40)
    page.mouse.down()
    page.mouse.move(box["x"] + 200, box["y"] + 220, steps=8)
    page.mouse.up()
    wait_generation(page, n + 1)
    with page.expect_download() as dl:
        page.click("#download")
    dl.value.save_as(tmp_path / "t2.tif")
    with rasterio.open(tmp_path / "t2.tif") as out:
        assert out.crs is not None
    # a hand-set pixel size is a local grid again
    page.fill("#pixel-size", "10")
    n = generation(page)
    page.locator("#pixel-size").dispatch_event("change")
    wait_generation(page, n + 1)
    assert "no longer placed" in page.text_content("#statusline")
    with page.expect_download() as dl:
        page.click("#download")
    dl.value.save_as(tmp_path / "t3.tif")
    assert read_dem(tmp_path / "t3.tif").crs is None


def test_strokes_show_red_and_blue_on_every_band_with_even_edges(page):
    n = generation(page)
    page.click("#clear")
    wait_generation(page, n + 1)
    page.keyboard.press("4")                              # the highest band under everything
    for _ in range(20):
        page.keyboard.press("]")
    stroke_and_wait(page, [(0, 30), (128, 30)])
    stroke_and_wait(page, [(0, 70), (128, 70)])
    page.keyboard.press("r")                              # a 2 px ridge at a fractional height
    stroke_and_wait(page, [(5, 30.5), (123, 30.5)])
    page.keyboard.press("v")
    stroke_and_wait(page, [(5, 60.25), (123, 80.75)])     # a slanted 2 px valley
    enc, shown = map_pixels(page), shown_pixels(page)
    ridge, valley = enc[..., 0] == 255, enc[..., 2] == 255
    assert (enc[ridge, 1] == 255).all()                   # the encoding is untouched: R + band G
    assert (shown[ridge] == [255, 48, 48]).all(), "a ridge on a high band shows orange/yellow"
    assert (shown[valley] == [48, 112, 255]).all()
    rows = ridge[:, 15:113].sum(0)
    assert (rows == 2).all(), f"the 2 px ridge is {sorted(set(rows.tolist()))} px thick by turns"
    cols = np.arange(15, 113)
    top = np.array([np.flatnonzero(valley[:, c]).min() for c in cols])
    bottom = np.array([np.flatnonzero(valley[:, c]).max() for c in cols])
    assert (np.diff(top) >= 0).all() and (np.diff(bottom) >= 0).all(), "notched valley edges"
    assert set((bottom - top + 1).tolist()) <= {2, 3}
    shot(page, "11-stroke-colours")


def test_the_default_exaggeration_keeps_real_proportions(page, srtm_path):
    def check():
        lo, hi, px, ex = (float(v) for v in _units(page))
        relief, extent = hi - lo, px * page.evaluate("document.getElementById('map').width")
        assert 1 <= ex <= 10, f"default exaggeration {ex}x"
        assert ex == 1 or ex * relief / extent <= 1 / 12 + 0.5 * relief / extent   # within a slider step
        return ex
    check()                                               # the opening real patch
    n = generation(page)
    page.set_input_files("#load-dem", str(srtm_path))     # 30 m SRTM hills: near true scale
    wait_generation(page, n + 1)
    assert check() <= 2
    # one range for the slider, the page's automatic choice and the server's hillshades
    from terrasketch.limits import MAX_EXAGGERATION, MIN_EXAGGERATION
    assert page.evaluate("window.terrasketch.info.exaggeration_range") == [MIN_EXAGGERATION, MAX_EXAGGERATION]
    slider = page.locator("#exaggeration")
    assert (float(slider.get_attribute("min")), float(slider.get_attribute("max"))) == (MIN_EXAGGERATION,
                                                                                      MAX_EXAGGERATION)


@pytest.mark.parametrize("width,height", [(900, 800), (1920, 1080)])
def test_the_layout_fits_the_window(browser, server, width, height):
    ctx = browser.new_context(viewport={"width": width, "height": height})
    pg = ctx.new_page()
    pg.goto(server)
    wait_generation(pg, 1)
    try:
        assert pg.evaluate("document.documentElement.scrollWidth") <= width, "the page scrolls sideways"
        for sel in ("#tools", "#map", "#variants", "#view3d", "#export", "#interp"):
            box = pg.locator(sel).bounding_box()
            assert box and box["width"] > 100 and box["x"] >= 0 and box["x"] + box["width"] <= width + 1, sel
        if width >= 1920:
            assert pg.locator("#map").bounding_box()["width"] >= 700, "the canvas stays small on a large screen"
            right = max(pg.locator(s).bounding_box()["x"] + pg.locator(s).bounding_box()["width"]
                        for s in ("#view3d", "#interp"))
            assert right >= width - 60, "the right of the screen is left empty"
        shot(pg, f"12-layout-{width}")
    finally:
        ctx.close()


@pytest.mark.slow
def test_a_stroke_drawn_while_a_terrain_generates_supersedes_it(page):
    page.select_option("#canvas-size", "1024")
    page.wait_for_function("window.terrasketch.terrain && window.terrasketch.terrain.w === 1024", timeout=60000)
    page.wait_for_function("!document.getElementById('statusline').textContent.includes('…')", timeout=60000)
    n, superseded = generation(page), page.evaluate("window.terrasketch.superseded")
    page.keyboard.press("4")
    draw(page, [(100, 500), (900, 520)], size=1024)        # its terrain takes about a second ...
    draw(page, [(100, 200), (900, 220)], size=1024)        # ... and this stroke replaces it
    wait_generation(page, n + 1, timeout=60000)
    page.wait_for_timeout(2500)
    assert generation(page) == n + 1, "the superseded terrain was shown too"
    assert page.evaluate("window.terrasketch.superseded") == superseded + 1


def _stats(page) -> dict:
    return page.evaluate("fetch('/api/stats').then((r) => r.json())")


@pytest.mark.slow
def test_long_work_shows_progress_and_cancels(page):
    page.select_option("#canvas-size", "512")
    page.wait_for_function("window.terrasketch.terrain && window.terrasketch.terrain.w === 512", timeout=60000)
    # variants arrive one by one under a progress bar; Cancel keeps those made so far
    thumbs = "document.querySelectorAll('#variant-thumbs canvas').length"
    page.select_option("#variant-count", "12")
    page.click("#show-variants")
    # the bar is revealed 250 ms in (quick work does not flicker): a fast machine may show
    # the first thumbnail before it
    page.wait_for_function(f"{thumbs} >= 1 && !document.getElementById('progress').hidden", timeout=30000)
    assert page.is_visible("#progress") and page.is_visible("#cancel")
    assert 0 < float(page.evaluate("document.getElementById('progress').value")) < 1
    page.click("#cancel")
    page.wait_for_function("document.getElementById('statusline').textContent.includes('cancelled')")
    made = page.evaluate(thumbs)
    page.wait_for_timeout(1500)
    assert 1 <= page.evaluate(thumbs) == made < 12 and page.is_hidden("#progress")
    # a cancelled animation (Esc) is dropped from the server's queue, or stopped between
    # frames if it had begun; nothing downloads
    # (the blend that filling both slots starts is let finish first: its status line would
    # replace the one checked here)
    n = generation(page)
    page.click("#a-from-canvas")
    page.click("#b-from-canvas")
    wait_generation(page, n + 1, timeout=60000)
    cancelled = page.evaluate("window.terrasketch.cancelled")
    downloads = []
    page.on("download", lambda d: downloads.append(d))
    gone = lambda: _stats(page)["cancelled"] + _stats(page)["dropped"]   # noqa: E731
    before = gone()
    page.click("#anim-gif")
    page.wait_for_selector("#cancel", state="visible", timeout=10000)
    page.keyboard.press("Escape")
    page.wait_for_function(f"window.terrasketch.cancelled === {cancelled + 1}")
    assert "cancelled" in page.text_content("#statusline")
    deadline = time.time() + 30
    while gone() == before:
        assert time.time() < deadline, "the server went on rendering the cancelled animation"
        time.sleep(0.2)
    assert not downloads


# ---------------------------------------------------------------------- what artists look for first

def _clear(page):
    n = generation(page)
    page.click("#clear")
    wait_generation(page, n + 1)


def test_fill_bands_with_the_bucket(page):
    _clear(page)
    page.keyboard.press("4")
    stroke_and_wait(page, [(0, 64), (128, 64)])           # a band-4 belt splits band 1 in two
    page.keyboard.press("3")
    page.keyboard.press("f")
    assert page.is_checked("#fill-mode")
    n = generation(page)
    box = page.locator("#map").bounding_box()
    page.mouse.click(box["x"] + 10, box["y"] + 10)          # the top half of band 1 -> band 3
    wait_generation(page, n + 1)
    g = map_pixels(page)[..., 1]
    assert (g[:40] == 191).all() and (g[90:] == 63).all() and (g[60:68] == 255).all()
    n = generation(page)
    page.keyboard.press("Control+z")
    wait_generation(page, n + 1)
    assert (map_pixels(page)[:40, :, 1] == 63).all()
    page.keyboard.press("f")
    assert not page.is_checked("#fill-mode")


def _pen_stroke(page, y, pressure):
    """A pen stroke across the map at row ``y`` with this pressure (synthetic pointer events)."""
    page.evaluate("""([y, pressure]) => {
        const c = document.getElementById('map'), r = c.getBoundingClientRect(), k = r.width / c.width;
        const ev = (type, x) => c.dispatchEvent(new PointerEvent(type, {clientX: r.left + x * k,
            clientY: r.top + y * k, pointerType: 'pen', pressure, pointerId: 7, button: 0, buttons: 1, bubbles: true}));
        ev('pointerdown', 20);
        for (let x = 24; x <= 108; x += 4) ev('pointermove', x);
        ev('pointerup', 108);
    }""", [y, pressure])


def test_pen_pressure_sets_the_width_and_the_outline_shows_the_brush(page):
    _clear(page)
    page.keyboard.press("r")
    for _ in range(10):
        page.keyboard.press("]")                            # a 12 px ridge pen
    n = generation(page)
    _pen_stroke(page, 30, 0.1)
    _pen_stroke(page, 90, 1.0)
    wait_generation(page, n + 1)
    ridge = map_pixels(page)[..., 0] == 255
    light, firm = ridge[:60, 64].sum(), ridge[60:, 64].sum()
    assert 1 <= light <= 5 and firm == 12, (light, firm)
    box = page.locator("#map").bounding_box()
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    outline = page.locator("#brush-outline")
    assert outline.is_visible()
    assert abs(outline.bounding_box()["width"] - 12 * box["width"] / 128) < 3


@pytest.mark.slow
def test_smoothing_steadies_a_shaky_stroke(page):
    _clear(page)
    page.keyboard.press("r")
    shaky = [(10 + 4 * i, 64 + (6 if i % 2 else -6)) for i in range(28)]
    rows = []
    for smooth in ("0", "0.8"):
        page.locator("#smoothing").fill(smooth)
        stroke_and_wait(page, shaky)
        ridge = map_pixels(page)[..., 0] == 255
        rows.append(ridge[:, 30:90].any(1).sum())
        n = generation(page)
        page.keyboard.press("Control+z")
        wait_generation(page, n + 1)
    assert rows[1] < 0.6 * rows[0], rows


def test_a_project_file_brings_back_the_whole_session(page, tmp_path):
    page.keyboard.press("4")
    stroke_and_wait(page, [(20, 20), (100, 90)])
    page.click("#a-from-canvas")
    saved_px = float(page.input_value("#pixel-size"))
    page.fill("#pixel-size", str(round(saved_px * 2)))
    page.locator("#pixel-size").dispatch_event("change")
    page.fill("#min-elev", "120")
    page.fill("#max-elev", "1850")
    page.locator("#max-elev").dispatch_event("change")
    page.check("#sample")
    page.fill("#seed", "5")
    page.locator("#seed").dispatch_event("change")
    saved = map_pixels(page), _units(page)
    with page.expect_download() as dl:
        page.click("#save-project")
    project = tmp_path / dl.value.suggested_filename
    dl.value.save_as(project)
    assert project.name.endswith(".terrasketch.json")
    _clear(page)                                          # change everything
    n = generation(page)
    page.click("#random-real")
    wait_generation(page, n + 1)
    page.uncheck("#sample")
    n = generation(page)
    page.set_input_files("#load-project", str(project))
    wait_generation(page, n + 1)
    np.testing.assert_array_equal(map_pixels(page), saved[0])
    assert _units(page) == saved[1]
    assert page.is_checked("#sample") and page.input_value("#seed") == "5"
    assert page.evaluate("window.terrasketch.slots.a") is not None
    # slot A keeps the pixel size it was taken at, though the page's changed since
    assert page.evaluate("window.terrasketch.slotPixels.a") == pytest.approx(saved_px)
    bad = tmp_path / "notes.json"
    bad.write_text('{"hello": 1}')
    page.set_input_files("#load-project", str(bad))
    page.wait_for_function("document.getElementById('statusline').classList.contains('error')")
    assert "not a terrasketch project" in page.text_content("#statusline")


def test_first_run_hints_show_once(browser, server):
    ctx = browser.new_context(viewport={"width": 1280, "height": 800})
    pg = ctx.new_page()
    try:
        pg.goto(server)
        wait_generation(pg, 1)
        assert pg.is_visible("#hints") and "ridges" in pg.text_content("#hints")
        shot(pg, "13-first-run")
        pg.click("#hints-ok")
        assert pg.is_hidden("#hints")
        pg.reload()
        wait_generation(pg, 1)
        assert pg.is_hidden("#hints")
    finally:
        ctx.close()


def test_the_gallery_opens_real_terrain_by_place(page):
    options = page.locator("#gallery option")
    assert options.count() == 1 + 32 and "near " in options.nth(5).text_content()
    n = generation(page)
    page.select_option("#gallery", index=5)
    wait_generation(page, n + 1)
    place = options.nth(5).text_content().split(":")[0]
    assert place in page.text_content("#real-info")


def test_api_docs_render_offline(browser, server):
    """/docs is Swagger UI from local files: with every other host blocked, the operations
    of /openapi.json still show."""
    ctx = browser.new_context()
    outside = []

    def only_local(route):
        if route.request.url.startswith(server):
            route.continue_()
        else:
            outside.append(route.request.url)
            route.abort()
    ctx.route("**/*", only_local)
    pg = ctx.new_page()
    pg.goto(server + "docs")
    pg.wait_for_selector(".opblock-summary-path", timeout=20000)
    paths = pg.eval_on_selector_all(".opblock-summary-path", "els => els.map((e) => e.textContent)")
    assert "/api/generate" in paths and "/api/export" in paths
    assert outside == []
    ctx.close()


def test_the_3d_view_draws_only_while_it_moves(page):
    """An idle page asks for no animation frames (it costs no CPU); a drag on the 3D view
    draws while the camera moves, and the frames stop once its glide has settled."""
    count = ("() => { window.__frames = 0; const ask = window.requestAnimationFrame.bind(window);"
             "window.requestAnimationFrame = (f) => { window.__frames++; return ask(f); }; }")
    page.wait_for_timeout(200)
    page.evaluate(count)
    page.wait_for_timeout(500)
    assert page.evaluate("window.__frames") == 0
    drawn = page.evaluate("window.terrasketch.view.frames")
    box = page.locator("#view3d canvas").bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    for k in range(1, 5):
        page.mouse.move(x + 30 * k, y + 8 * k)
    page.mouse.up()
    assert page.evaluate("window.terrasketch.view.frames") > drawn
    page.wait_for_function("!window.terrasketch.view.looping", timeout=10000)   # the glide died out
    asked = page.evaluate("window.__frames")
    assert asked > 4 and page.evaluate("window.terrasketch.view.frames") > drawn + 4
    page.wait_for_timeout(300)
    assert page.evaluate("window.__frames") == asked

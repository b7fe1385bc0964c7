"""Bad input everywhere: every command answers with one line, exit status 2, no traceback,
and leaves no output file (nor a temporary one); an interrupted command leaves the old
output intact."""

import json
import queue
import re
import shutil
import signal
import socket
import struct
import subprocess
import sys
import threading
import time
import zlib
from pathlib import Path

import numpy as np
import pytest
import rasterio
from affine import Affine
from PIL import Image

from terrasketch.app.server import Samples
from terrasketch.cli import main
from terrasketch.pipeline import shipped_model_dir


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def _tif(path, arr, nodata=None):
    with rasterio.open(path, "w", driver="GTiff", width=arr.shape[1], height=arr.shape[0], count=1,
                       dtype=arr.dtype, transform=Affine(30, 0, 0, 0, -30, 0), crs="EPSG:32610",
                       nodata=nodata) as d:
        d.write(arr, 1)


@pytest.fixture(scope="module")
def bad(tmp_path_factory, srtm_path_module):
    d = tmp_path_factory.mktemp("bad")
    good = Samples().maps[0]
    Image.fromarray(good).save(d / "good.png")
    (d / "text.png").write_text("hello, not an image")
    png = (d / "good.png").read_bytes()
    (d / "truncated.png").write_bytes(png[: len(png) // 2])
    Image.fromarray(np.zeros((1, 1, 3), np.uint8)).save(d / "onepixel.png")
    Image.fromarray(np.zeros((64, 64), np.uint8)).save(d / "gray.png")
    Image.fromarray(np.zeros((64, 64, 2), np.uint8)[..., 0]).convert("LA").save(d / "graya.png")
    ihdr = struct.pack(">IIBBBBB", 60000, 60000, 8, 2, 0, 0, 0)   # claims 3.6 gigapixels
    (d / "bomb.png").write_bytes(b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", ihdr)
                                 + _chunk(b"IDAT", zlib.compress(b"\0" * 1000)) + _chunk(b"IEND", b""))
    _tif(d / "nan.tif", np.full((64, 64), np.nan, np.float32))
    _tif(d / "inf.tif", np.full((64, 64), np.inf, np.float32))
    _tif(d / "nodata.tif", np.full((64, 64), -9999, np.float32), nodata=-9999)
    _tif(d / "onepixel.tif", np.ones((1, 1), np.float32))
    (d / "text.tif").write_text("not a raster")
    tif = srtm_path_module.read_bytes()
    (d / "truncated.tif").write_bytes(tif[: len(tif) // 3])
    np.savez(d / "cube.npz", a=np.zeros((4, 4, 4)))
    Image.fromarray(good).save(d / "rgb-as-dem.png")
    # a real photograph (shipped with matplotlib), at 640x480 as a phone would give it
    import matplotlib
    photo = Image.open(Path(matplotlib.get_data_path()) / "sample_data" / "grace_hopper.jpg").convert("RGB")
    photo.resize((640, 480)).save(d / "photo.jpg", quality=90)
    photo.save(d / "photo.tif")             # a colour TIFF is no DEM either
    (d / "sidecar.png").write_bytes((d / "good.png").read_bytes())
    # models: empty, broken JSON, truncated weights, config that does not match the weights
    models = d / "models"
    (models / "empty").mkdir(parents=True)
    (models / "garbage").mkdir()
    (models / "garbage" / "pipeline.json").write_text("{nope")
    for name in ("corrupt", "mismatch"):
        shutil.copytree(shipped_model_dir(), models / name)
    w = models / "corrupt" / "generator" / "model.safetensors"
    w.write_bytes(w.read_bytes()[:1000])
    cfg = models / "mismatch" / "vae" / "config.json"
    c = json.loads(cfg.read_text())
    c["config"]["width"] *= 2   # the weights no longer fit the network the config builds
    cfg.write_text(json.dumps(c))
    return d


@pytest.fixture(scope="module")
def srtm_path_module():
    return Path(__file__).parent / "fixtures" / "srtm_tamalpais.tif"


def _fails_cleanly(capsys, argv, out: Path, words: str = ""):
    before = set(out.parent.iterdir()) if out.parent.exists() else set()
    assert main([str(a) for a in argv]) == 2
    raw = capsys.readouterr().err
    # progress bars (tqdm, cleared on a terminal) may precede the message: one line remains
    lines = [ln for ln in re.split(r"[\r\n]", raw) if ln.strip() and not re.search(r"\d+%\|", ln)]
    assert len(lines) == 1 and "Traceback" not in raw, raw
    err = lines[0]
    assert err.startswith("terrasketch: error: "), err
    assert words.lower() in err.lower(), err
    assert not out.exists(), f"{out} was left behind"
    after = set(out.parent.iterdir()) if out.parent.exists() else set()
    assert after <= before, f"left behind: {after - before}"


MAPS = [("text.png", "not a readable image"), ("truncated.png", "truncated"),
        ("onepixel.png", "8..4096"), ("gray.png", "RGB"), ("graya.png", "RGB"),
        ("bomb.png", "pixels"), ("photo.jpg", "does not look like a topographic map")]
DEMS = [("text.tif", "GDAL"), ("truncated.tif", "GDAL"), ("nan.tif", "no valid"),
        ("inf.tif", "no valid"), ("nodata.tif", "no valid"), ("cube.npz", "2-D"),
        ("rgb-as-dem.png", "16-bit"), ("photo.jpg", "8-bit JPEG image, not elevation data"),
        ("photo.tif", "8-bit colour image, not elevation data")]


@pytest.mark.parametrize("name,words", MAPS)
def test_maps_are_checked_by_every_map_command(bad, tmp_path, capsys, name, words):
    m = bad / name
    _fails_cleanly(capsys, ["generate", m, "-o", tmp_path / "t.tif"], tmp_path / "t.tif", words)
    _fails_cleanly(capsys, ["variants", m, "-n", 2, "-o", tmp_path / "v"], tmp_path / "v", words)
    _fails_cleanly(capsys, ["interpolate", bad / "good.png", m, "-o", tmp_path / "i"], tmp_path / "i", words)


@pytest.mark.parametrize("name,words", DEMS + [("onepixel.tif", "at least 8")])
def test_dems_are_checked_by_extract(bad, tmp_path, capsys, name, words):
    _fails_cleanly(capsys, ["extract", bad / name, "-o", tmp_path / "m.png"], tmp_path / "m.png", words)


@pytest.mark.parametrize("name,words", DEMS)
def test_dems_are_checked_by_export(bad, tmp_path, capsys, name, words):
    for suffix in (".tif", ".obj", ".png"):
        out = tmp_path / f"e{suffix}"
        _fails_cleanly(capsys, ["export", bad / name, "-o", out], out, words)


@pytest.mark.parametrize("args,words", [
    (["-o", "x.exe"], "format"), (["-o", "x.obj", "--mesh-step", "0"], "mesh"),
    (["-o", "x.glb", "--vertical-scale", "-1"], "vertical"), (["-o", "x.stl", "--max-triangles", "0"], "triangles"),
    (["-o", "x.tif", "--unity"], "unity"), (["-o", "x.png", "--size", "0x9"], "size"),
])
def test_export_options_are_checked(srtm_path_module, tmp_path, capsys, args, words):
    args = [a if not a.startswith("x.") else str(tmp_path / a) for a in args]
    _fails_cleanly(capsys, ["export", srtm_path_module, *args], Path(args[1]), words)


@pytest.mark.parametrize("model,words", [("empty", "no pipeline.json"), ("garbage", "not valid JSON"),
                                         ("corrupt", "checksum"), ("mismatch", "do not match"),
                                         ("missing", "no such model folder; the models that ship with "
                                                     "terrasketch are cpu-128, spatial-128, spatial-128-teacher")])
def test_bad_model_folders(bad, tmp_path, capsys, model, words):
    m = bad / "models" / model
    _fails_cleanly(capsys, ["generate", bad / "good.png", "-o", tmp_path / "t.tif", "--model", m],
                   tmp_path / "t.tif", words)
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    _fails_cleanly(capsys, ["serve", "--model", m, "--port", port], tmp_path / "nothing", words)
    _fails_cleanly(capsys, ["evaluate", "--model", m, "-o", tmp_path / "ev"], tmp_path / "ev", words)


def test_data_build_of_a_folder_without_usable_dems(bad, tmp_path, capsys):
    src = tmp_path / "dems"
    src.mkdir()
    for name in ("text.tif", "truncated.tif", "nan.tif"):
        shutil.copy(bad / name, src / name)
    _fails_cleanly(capsys, ["data", "build", src, "-o", tmp_path / "ds"], tmp_path / "ds")


def test_data_build_of_a_folder_too_small_to_hold_out_by_place(tmp_path, capsys):
    """Two real DEMs that give 8 patches in two blocks: refused with what to do, nothing
    written (it used to build 8 train, 0 val, 0 test, and the later commands failed)."""
    src = tmp_path / "dems"
    src.mkdir()
    fixtures = Path(__file__).parent / "fixtures"
    for name in ("srtm_tamalpais.tif", "globe_karakoram.npz"):
        shutil.copy(fixtures / name, src / name)
    _fails_cleanly(capsys, ["data", "build", src, "-o", tmp_path / "ds"], tmp_path / "ds",
                   "cannot be split into train, val and test by place")


def test_a_bad_map_leaves_the_old_output_untouched(bad, tmp_path, capsys):
    out = tmp_path / "t.tif"
    assert main(["generate", str(bad / "good.png"), "-o", str(out)]) == 0
    old = out.read_bytes()
    assert main(["generate", str(bad / "bomb.png"), "-o", str(out)]) == 2
    assert out.read_bytes() == old


def _interrupt(cmd, started: str, after: float = 1.0) -> tuple[int, str]:
    """Run the CLI, and send it Ctrl-C ``after`` seconds after it prints ``started`` on
    stderr (so the interrupt lands in the work, not in start-up, however slow the machine)."""
    # Ctrl-C reaches the command as it does from a terminal, even where this test runs as a
    # background job (whose children start with SIGINT ignored, which Python then keeps)
    proc = subprocess.Popen([sys.executable, "-m", "terrasketch", *cmd], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    lines: queue.Queue = queue.Queue()
    threading.Thread(target=lambda: [lines.put(x) for x in proc.stderr], daemon=True).start()
    seen = []
    while not any(started in x for x in seen):
        seen.append(lines.get(timeout=120))
    time.sleep(after)
    proc.send_signal(signal.SIGINT)
    proc.wait(timeout=60)
    time.sleep(0.2)   # the reader thread drains what is left
    while not lines.empty():
        seen.append(lines.get())
    return proc.returncode, "".join(seen)


@pytest.mark.slow
def test_ctrl_c_leaves_the_old_file_intact(bad, tmp_path, srtm_path_module):
    big = tmp_path / "big.png"
    Image.fromarray(np.tile(Samples().maps[0], (32, 32, 1))).save(big)   # 4096 px: ~40 s in one pass
    out = tmp_path / "terrain.tif"
    assert main(["generate", str(bad / "good.png"), "-o", str(out)]) == 0
    old = out.read_bytes()
    rc, err = _interrupt(["generate", str(big), "-o", str(out)], "4096 x 4096 px in one pass")
    assert rc == 130 and "interrupted" in err and "Traceback" not in err, err
    assert out.read_bytes() == old
    assert sorted(p.name for p in tmp_path.iterdir()) == ["big.png", "terrain.png", "terrain.tif"]


@pytest.mark.parametrize("argv,words", [
    (["data", "import-pairs", "{bad}/pairs", "-o", "{tmp}/out"], "not a readable image"),
    (["data", "import-pairs", "{bad}/squares", "-o", "{tmp}/out"], "twice as wide"),
    (["data", "sheet", "{bad}/squares", "-o", "{tmp}/out"], "not a terrasketch dataset"),
    (["train", "{bad}/text.png", "-o", "{tmp}/out"], "not valid JSON"),
    (["evaluate", "--dataset", "{bad}/squares", "-o", "{tmp}/out"], "not a terrasketch dataset"),
])
def test_dataset_commands(bad, tmp_path, capsys, argv, words):
    (bad / "pairs").mkdir(exist_ok=True)
    shutil.copy(bad / "text.png", bad / "pairs" / "a.png")
    (bad / "squares").mkdir(exist_ok=True)
    shutil.copy(bad / "good.png", bad / "squares" / "a.png")
    argv = [a.format(bad=bad, tmp=tmp_path) for a in argv]
    _fails_cleanly(capsys, argv, tmp_path / "out", words)


def test_a_jpeg_of_a_map_still_makes_its_terrain(bad, tmp_path):
    from terrasketch import TerrainPipeline
    Image.open(bad / "good.png").save(tmp_path / "map.jpg", quality=85)
    pipe = TerrainPipeline.from_pretrained()
    png = pipe.generate(bad / "good.png").height
    jpg = pipe.generate(tmp_path / "map.jpg").height
    # the same terrain: over the app's first 12 real maps, JPEG (quality 85) against PNG
    # correlates 0.966-0.995 (mean 0.985) with the shipped model, 0.961-0.998 (mean 0.991)
    # with the previous one, whose stage 1 let less of the input through; this map: 0.990
    assert np.corrcoef(png.ravel(), jpg.ravel())[0, 1] > 0.98


def test_maps_of_any_band_count_are_maps(srtm_path_module, tmp_path):
    """The photo check looks at the strokes only: bands of 2..16 levels are all maps (a
    16-band map's green levels sit far from the 4-band ones)."""
    from terrasketch.sketch.drawing import load_map
    for k in (2, 8, 16):
        out = tmp_path / f"m{k}.png"
        assert main(["extract", str(srtm_path_module), "-o", str(out), "--bands", str(k), "--size", "128"]) == 0
        assert load_map(out).shape == (128, 128, 3)
        flat = np.asarray(Image.open(out)).copy()
        flat[..., 1] = np.uint8(round(255 * 1.5 / 16))   # every pixel at an off-4-band level
        assert load_map(flat).shape == (128, 128, 3)

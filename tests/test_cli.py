"""The command line as a user runs it: its own ``main`` with real arguments and real files,
in this process (a new interpreter costs ~3 s of imports per call); ``data`` commands, which
start worker processes, and one test of the installed entry point run as real subprocesses."""

import argparse
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import rasterio
from PIL import Image

from terrasketch.cli import _parser

from ._cli import run


def test_the_installed_command_runs_as_a_program(tmp_path):
    r = run("extract", tmp_path / "missing.tif", "-o", tmp_path / "m.png", program=True)
    _assert_clean_failure(r, tmp_path, "missing.tif")


def test_extract_writes_map_and_preview(srtm_path, tmp_path):
    r = run("extract", srtm_path, "-o", tmp_path / "map.png", "--size", 128,
            "--preview", tmp_path / "preview.png")
    assert r.returncode == 0, r.stderr
    m = np.asarray(Image.open(tmp_path / "map.png"))
    assert m.shape == (128, 128, 3)
    assert set(np.unique(m[..., 1]).tolist()) <= {0, 63, 127, 191, 255}
    assert set(np.unique(m[..., 0]).tolist()) == {0, 255}
    assert Image.open(tmp_path / "preview.png").size[0] > 256
    assert sorted(p.name for p in tmp_path.iterdir()) == ["map.png", "preview.png"]


def test_extract_bands_and_crop(srtm_path, tmp_path):
    r = run("extract", srtm_path, "-o", tmp_path / "m.png", "--bands", 2, "--crop", "0,64,256")
    assert r.returncode == 0, r.stderr
    m = np.asarray(Image.open(tmp_path / "m.png"))
    assert m.shape == (256, 256, 3) and set(np.unique(m[..., 1]).tolist()) <= {0, 127, 255}


def _assert_clean_failure(r, tmp_path, *fragments, keep=()):
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("terrasketch: error:"), r.stderr
    assert "Traceback" not in r.stderr
    for f in fragments:
        assert f in lines[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(keep)  # no partial output


def test_not_a_raster(tmp_path):
    (tmp_path / "notes.tif").write_text("not elevation data")
    r = run("extract", tmp_path / "notes.tif", "-o", tmp_path / "m.png")
    _assert_clean_failure(r, tmp_path, "not a raster", keep=["notes.tif"])


def test_all_nan_raster(tmp_path):
    p = tmp_path / "nan.tif"
    with rasterio.open(p, "w", driver="GTiff", width=32, height=32, count=1, dtype="float32") as d:
        d.write(np.full((32, 32), np.nan, np.float32), 1)
    r = run("extract", p, "-o", tmp_path / "m.png")
    _assert_clean_failure(r, tmp_path, "no valid elevations", keep=["nan.tif"])


def test_patch_smaller_than_model_size(globe_path, tmp_path):
    r = run("extract", globe_path, "-o", tmp_path / "m.png", "--size", 512)
    _assert_clean_failure(r, tmp_path, "smaller than --size 512")


def test_png_that_is_not_a_heightmap(tmp_path):
    Image.fromarray(np.zeros((16, 16, 3), np.uint8)).save(tmp_path / "photo.png")
    r = run("extract", tmp_path / "photo.png", "-o", tmp_path / "m.png")
    _assert_clean_failure(r, tmp_path, "not a 16-bit grayscale heightmap", keep=["photo.png"])


def test_all_option_problems_reported_at_once(srtm_path, tmp_path):
    r = run("extract", srtm_path, "-o", tmp_path / "m.jpg", "--bands", 40, "--size", 2)
    _assert_clean_failure(r, tmp_path, "m.jpg must end in .png", "--size", "--bands")


def test_unknown_packaged_name(tmp_path):
    r = run("data", "fetch", "atlantis")
    _assert_clean_failure(r, tmp_path, "no packaged DEM named 'atlantis'")


def test_old_output_survives_a_failed_run(srtm_path, tmp_path):
    out = tmp_path / "m.png"
    out.write_bytes(b"previous result")
    (tmp_path / "bad.tif").write_text("junk")
    r = run("extract", tmp_path / "bad.tif", "-o", out)
    assert r.returncode == 2 and out.read_bytes() == b"previous result"


def test_data_build_and_sheet_from_cli(srtm_path, tmp_path):
    r = run("data", "build", srtm_path, "-o", tmp_path / "ds", "--size", 64, "--stride", 64,
            "--block", 2, "--buffer", 16, "--min-relief", 50, "--val", 0.2, "--test", 0.2)
    assert r.returncode == 0, r.stderr
    assert "train" in r.stdout and (tmp_path / "ds" / "manifest.json").exists()
    r = run("data", "sheet", tmp_path / "ds", "-o", tmp_path / "sheet.png", "-n", 4)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "sheet.png").exists()


def _commands(parser, path=()):
    """(argv prefix, parser) of every command and subcommand."""
    yield path, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield from _commands(sub, (*path, name))


def test_every_command_and_option_explains_itself(capsys):
    missing = []
    for path, p in _commands(_parser()):
        if path and not p.description:
            missing.append(f"{' '.join(path)}: no description")
        for action in p._actions:
            if action.help is None and not isinstance(action, argparse._SubParsersAction):
                missing.append(f"{' '.join(path)} {'/'.join(action.option_strings) or action.dest}: no help")
        with pytest.raises(SystemExit) as e:
            _parser().parse_args([*path, "--help"])
        assert e.value.code == 0
        assert capsys.readouterr().out.startswith("usage: terrasketch")
    assert not missing, missing


def test_help_does_not_load_the_heavy_libraries():
    code = ("import sys; from terrasketch.cli import _parser; _parser().format_help(); "
            "print(sorted(m for m in ('torch', 'pyflwdir', 'numba', 'fastapi') if m in sys.modules))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "[]"


def test_tile_bar_counts_tiles_and_time_not_a_rate(capsys):
    from terrasketch.cli import _tile_bar
    progress = _tile_bar("big.png")
    for done in range(5):
        progress(done, 4)
    err = capsys.readouterr().err
    assert "big.png: tiles 0/4" in err and "elapsed" in err and "left" in err
    assert "/s" not in err


def test_terrain_from_an_extracted_map_lands_where_the_dem_was(srtm_path, tmp_path, shipped_pipeline):
    r = run("extract", srtm_path, "-o", tmp_path / "m.png", "--size", 128)
    assert r.returncode == 0, r.stderr
    r = run("generate", tmp_path / "m.png", "-o", tmp_path / "t.tif")
    assert r.returncode == 0, r.stderr
    with rasterio.open(srtm_path) as src, rasterio.open(tmp_path / "t.tif") as out:
        assert out.crs == src.crs and out.shape == (128, 128)
        assert np.allclose(tuple(out.bounds), tuple(src.bounds), atol=1e-9)
    # a map with no place of its own (a drawing) is placed with --like
    Image.open(tmp_path / "m.png").convert("RGB").save(tmp_path / "drawn.png")   # drops the chunk
    r = run("generate", tmp_path / "drawn.png", "-o", tmp_path / "d.tif")
    assert r.returncode == 0, r.stderr
    with rasterio.open(tmp_path / "d.tif") as out:
        assert out.crs is None
    r = run("generate", tmp_path / "drawn.png", "-o", tmp_path / "l.tif", "--like", srtm_path)
    assert r.returncode == 0, r.stderr
    with rasterio.open(srtm_path) as src, rasterio.open(tmp_path / "l.tif") as out:
        assert out.crs == src.crs and np.allclose(tuple(out.bounds), tuple(src.bounds), atol=1e-9)
    # each is made for its ground pixels: the place's (the map spans the DEM: 83 m, smoothed), or the typical size
    from terrasketch.geo import read_dem
    from terrasketch.geo.dem import Georef
    pipe = shipped_pipeline
    drawn = np.asarray(Image.open(tmp_path / "drawn.png"))
    with rasterio.open(tmp_path / "t.tif") as out:
        px = Georef(out.crs, out.transform).pixel_metres(out.shape)
    assert 50 < px < 100 and pipe.smoothing(px) > 0
    for name, want in (("t", pipe.generate(drawn, pixel_size=px)), ("l", pipe.generate(drawn, pixel_size=px)),
                       ("d", pipe.generate(drawn))):
        z = read_dem(tmp_path / f"{name}.tif").elevation
        h = (z - z.min()) / (z.max() - z.min())
        assert np.abs(h - want.height).max() < 1e-4, name
    # --pixel-size asks for a local grid; with --like it is a contradiction
    r = run("generate", tmp_path / "m.png", "-o", tmp_path / "p.tif", "--pixel-size", 30)
    with rasterio.open(tmp_path / "p.tif") as out:
        assert out.crs is None and out.res == (30.0, 30.0)
    r = run("generate", tmp_path / "m.png", "-o", tmp_path / "x.tif", "--like", srtm_path, "--pixel-size", 3)
    _assert_clean_failure(r, tmp_path, "--like or --pixel-size", keep=("m.png", "t.tif", "t.png", "drawn.png",
                                                                      "d.tif", "d.png", "l.tif", "l.png",
                                                                      "p.tif", "p.png"))


_FAULTS = """
import ctypes, resource, sys, threading
if sys.argv[1] == "cli":
    from terrasketch.cli import main
    assert main(["data", "list"]) == 0
libc = ctypes.CDLL(None)
libc.malloc.restype, libc.malloc.argtypes = ctypes.c_void_p, [ctypes.c_size_t]
libc.free.argtypes, libc.memset.argtypes = [ctypes.c_void_p], [ctypes.c_void_p, ctypes.c_int, ctypes.c_size_t]
faults = []
def cycle():   # as the app's model calls: large arrays made, written and freed in a worker thread
    for _ in range(4):
        f0 = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
        p = libc.malloc(64 << 20)               # 64 MB: a layer of a 1024 px map, twice over
        libc.memset(p, 1, 64 << 20)
        libc.free(p)
        faults.append(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - f0)
t = threading.Thread(target=cycle)
t.start(); t.join()
print(max(faults[1:]))
"""


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="glibc's malloc")
def test_the_command_makes_large_arrays_in_reused_memory():
    """After the command starts, a large array made again reuses the memory the last one
    freed (no page faults: the kernel zeroes no fresh pages); a plain process faults in
    every page of it again (16384 of 4 KB), as does the command with TERRASKETCH_SYSTEM_MALLOC=1."""
    runs = {"plain": ("plain", {}), "cli": ("cli", {}), "opted out": ("cli", {"TERRASKETCH_SYSTEM_MALLOC": "1"})}
    procs = {k: subprocess.Popen([sys.executable, "-c", _FAULTS, mode], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                 text=True, env={**os.environ, **env}) for k, (mode, env) in runs.items()}
    faults = {}
    for k, p in procs.items():   # side by side: each is mostly imports
        out, err = p.communicate(timeout=120)
        assert p.returncode == 0, err
        faults[k] = int(out.split()[-1])
    assert faults["cli"] < 100, faults
    thp = Path("/sys/kernel/mm/transparent_hugepage/enabled")
    if not (thp.exists() and "[always]" in thp.read_text()):   # else the kernel faults in 2 MB pages
        assert faults["plain"] > 16000 and faults["opted out"] > 16000, faults

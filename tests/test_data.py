import json

import numpy as np
import pytest
import torch
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image

from terrasketch.data.build import SPLITS, BuildParams, build_dataset, split_blocks
from terrasketch.data.dataset import PairDataset, dihedral
from terrasketch.data.pairs import export_pairs, group_key, import_pairs
from terrasketch.data.store import DatasetStore
from terrasketch.errors import TerrasketchError
from terrasketch.geo.windows import block_windows
from terrasketch.sketch.pairs import read_pair, write_pair

SMALL = BuildParams(size=64, stride=32, block_patches=2, buffer=16, min_relief=50,
                    val_fraction=0.2, test_fraction=0.2, shard_size=16)


@settings(max_examples=60, deadline=None)
@given(h=st.integers(64, 700), w=st.integers(64, 700), size=st.sampled_from([16, 32, 64]),
       stride=st.integers(4, 64), block_patches=st.integers(1, 5), buffer=st.integers(0, 24),
       seed=st.integers(0, 10_000), keep=st.floats(0.2, 1.0))
def test_split_is_disjoint_in_space(h, w, size, stride, block_patches, buffer, seed, keep):
    block = block_patches * size + 2 * (buffer // 2)
    windows = block_windows((h, w), size, stride, block, buffer)
    rng = np.random.default_rng(seed)
    windows = [x for x in windows if rng.random() < keep]  # some rejected by the filters
    counts = {}
    for x in windows:
        counts[x.block] = counts.get(x.block, 0) + 1
    split = split_blocks(counts, 0.15, 0.15, seed)
    by_split = {s: [x for x in windows if split[x.block] == s] for s in SPLITS}
    for x in windows:
        assert x.row + size <= h and x.col + size <= w
    for a, b in (("train", "val"), ("train", "test"), ("val", "test")):
        assert not _any_overlap(by_split[a], by_split[b], buffer - 1)


def _any_overlap(a: list, b: list, gap: int) -> bool:
    """Whether any window of ``a`` overlaps any of ``b`` (:func:`_overlap_matrix`)."""
    return bool(a and b and _overlap_matrix(a, b, gap).any())


def _overlap_matrix(a: list, b: list, gap: int) -> np.ndarray:
    """``PatchWindow.overlaps`` of every pair, as arrays in chunks (the large examples above
    have tens of millions of pairs; :func:`test_overlap_matrix_is_overlaps` checks it)."""
    A = np.array([(x.row, x.col, x.size) for x in a])
    B = np.array([(x.row, x.col, x.size) for x in b])
    hits = []
    for i in range(0, len(A), 1024):
        r, c, n = (A[i:i + 1024, k, None] for k in range(3))
        apart = ((r + n + gap <= B[:, 0]) | (B[:, 0] + B[:, 2] + gap <= r)
                 | (c + n + gap <= B[:, 1]) | (B[:, 1] + B[:, 2] + gap <= c))
        hits.append(~apart)
    return np.concatenate(hits)


def test_overlap_matrix_is_overlaps():
    from terrasketch.geo.windows import PatchWindow
    rng = np.random.default_rng(0)
    wins = [PatchWindow(int(r), int(c), int(n), (0, 0)) for r, c, n in rng.integers([0, 0, 8], [200, 200, 64], (80, 3))]
    for gap in (0, 7, 23):
        m = _overlap_matrix(wins[:40], wins[40:], gap)
        assert 0 < m.sum() < m.size   # both kinds of pair occur
        assert all(m[i, j] == wins[i].overlaps(wins[40 + j], gap=gap) for i in range(40) for j in range(40))


def test_split_shares_follow_targets():
    counts = {(i, 0): 10 for i in range(100)}
    split = split_blocks(counts, 0.1, 0.2, 0)
    got = {s: sum(v == s for v in split.values()) for s in SPLITS}
    assert got == {"train": 70, "val": 10, "test": 20}


@pytest.fixture(scope="module")
def small_dataset(tmp_path_factory):
    from tests.conftest import SRTM
    out = tmp_path_factory.mktemp("ds") / "small"
    manifest = build_dataset(out, [str(SRTM)], SMALL, workers=2, progress=False)
    return out, manifest


def test_build_writes_shards_manifest_and_sheet(small_dataset):
    out, m = small_dataset
    assert all(m["counts"][s] > 0 for s in SPLITS)
    assert len(m["patches"]) == sum(m["counts"].values())
    store = DatasetStore(out)
    for rec in m["patches"][:20]:
        mp, elev = store.pair(rec)
        assert mp.shape == (64, 64, 3) and mp.dtype == np.uint8
        assert elev.dtype == np.float32 and np.isfinite(elev).all()
        assert rec["elevation_max"] - rec["elevation_min"] >= 50
        assert rec["elevation_min"] == pytest.approx(float(elev.min()))
        assert len(rec["sha256"]) == 64 and rec["crs"] == "EPSG:4326"
        assert rec["pixel_size_m"][1] == pytest.approx(30.8, abs=0.2)
    assert m["sources"][0]["sha256"] and m["params"]["size"] == 64
    assert (out / "contact_sheet.png").exists()
    assert Image.open(out / "contact_sheet.png").size[0] > 200


def test_build_is_deterministic_and_rerun_skips_finished_work(small_dataset, tmp_path):
    from tests.conftest import SRTM
    out, m = small_dataset
    stamps = {p.name: p.stat().st_mtime_ns for p in out.glob("*.npy")}
    again = build_dataset(out, [str(SRTM)], SMALL, workers=1, progress=False)
    assert {p.name: p.stat().st_mtime_ns for p in out.glob("*.npy")} == stamps
    assert again["patches"] == m["patches"]
    other = build_dataset(tmp_path / "other", [str(SRTM)], SMALL, workers=1, progress=False)
    assert [r["sha256"] for r in other["patches"]] == [r["sha256"] for r in m["patches"]]
    a = np.load(out / "train-00000.map.npy")
    b = np.load(tmp_path / "other" / "train-00000.map.npy")
    assert np.array_equal(a, b)  # one worker or two, the same maps


def test_rebuild_with_other_params_is_refused(small_dataset):
    from tests.conftest import SRTM
    out, _ = small_dataset
    with pytest.raises(TerrasketchError, match="other parameters"):
        build_dataset(out, [str(SRTM)], BuildParams(size=64, stride=48, block_patches=2, buffer=16),
                      progress=False)


def test_patch_smaller_than_model_size_is_an_error(tmp_path):
    from tests.conftest import GLOBE
    with pytest.raises(TerrasketchError, match="smaller than the 512 px patch"):
        build_dataset(tmp_path / "x", [str(GLOBE)], BuildParams(size=512), progress=False)


def test_dataset_tensors_and_paired_augmentation(small_dataset):
    out, _ = small_dataset
    val = PairDataset(out, "val")
    m, d = val[0]
    assert m.shape == (3, 64, 64) and d.shape == (1, 64, 64)
    assert m.dtype == d.dtype == torch.float32
    assert float(d.min()) == 0.0 and float(d.max()) == 1.0
    assert torch.equal(val[0][0], m)  # no augmentation outside training
    train = PairDataset(out, "train", seed=1)
    plain = PairDataset(out, "train", augment=False)
    seen = set()
    for _ in range(40):
        am, ad = train[3]
        pm, pd = plain[3]
        k = next(k for k in range(8) if torch.equal(dihedral(pm, k), am))
        assert torch.equal(dihedral(pd, k), ad)  # map and DEM got the same transform
        seen.add(k)
    assert len(seen) >= 6


def test_dihedral_group_is_eight_distinct_transforms():
    x = torch.arange(9.0).reshape(1, 3, 3)
    outs = {tuple(dihedral(x, k).flatten().tolist()) for k in range(8)}
    assert len(outs) == 8


def test_pair_round_trip(small_dataset, tmp_path):
    out, m = small_dataset
    n = export_pairs(out, tmp_path / "pairs", split="test", progress=False)
    assert n == m["counts"]["test"]
    files = sorted((tmp_path / "pairs").glob("*.png"))
    im = Image.open(files[0])
    assert im.size == (128, 64) and im.mode == "RGB"
    sketch, dem = read_pair(files[0])
    store = DatasetStore(out)
    rec = store.records("test")[0]
    mp, elev = store.pair(rec)
    assert np.array_equal(sketch, mp)
    norm = (elev - elev.min()) / (elev.max() - elev.min())
    assert np.abs(dem - norm).max() <= 0.5 / 255 + 1e-6
    imported = import_pairs(tmp_path / "pairs", tmp_path / "imported", progress=False)
    assert sum(imported["counts"].values()) == n
    back = DatasetStore(tmp_path / "imported")
    got = {r["source"]: back.pair(r) for r in imported["patches"]}
    s2, d2 = got[files[0].name]
    assert np.array_equal(s2, sketch) and np.allclose(d2, dem)


def test_pairs_with_strokes_painted_over_the_bands_read_back_in_the_encoding(small_dataset, tmp_path):
    from terrasketch.sketch import BAND, RIDGE, VALLEY, decode_bands
    out, _ = small_dataset
    store = DatasetStore(out)
    mp, elev = store.pair(store.records("test")[0])
    strokes = (mp[..., RIDGE] > 0) | (mp[..., VALLEY] > 0)
    assert strokes.any()
    painted = mp.copy()
    painted[strokes, BAND] = 0    # pure red / blue over the green
    write_pair(tmp_path / "p.png", painted, elev)
    sketch, _ = read_pair(tmp_path / "p.png")
    got, want = decode_bands(sketch[..., BAND]), decode_bands(mp[..., BAND])
    assert (got >= 0).all() and np.array_equal(got[~strokes], want[~strokes])
    assert (got[strokes] == want[strokes]).mean() >= 0.8


def test_import_keeps_augmented_copies_together(tmp_path):
    rng = np.random.default_rng(0)
    src = tmp_path / "pairs"
    for i in range(12):
        sketch = rng.integers(0, 255, (32, 32, 3), dtype=np.uint8)
        for suffix in ("", "_rot90", "_rot180", "_flip"):
            write_pair(src / f"patch{i:02d}{suffix}.png", sketch, rng.random((32, 32)))
    m = import_pairs(src, tmp_path / "ds", val=0.25, test=0.25, progress=False)
    split_of = {}
    for r in m["patches"]:
        split_of.setdefault(r["group"], set()).add(r["split"])
    assert len(split_of) == 12 and all(len(s) == 1 for s in split_of.values())
    assert group_key("tile_7_rot270_flip") == "tile_7"


def test_import_rejects_non_pairs(tmp_path):
    (tmp_path / "in").mkdir()
    Image.fromarray(np.zeros((64, 64, 3), np.uint8)).save(tmp_path / "in" / "square.png")
    with pytest.raises(TerrasketchError, match="twice as wide"):
        import_pairs(tmp_path / "in", tmp_path / "out", progress=False)
    assert not (tmp_path / "out" / "manifest.json").exists()


def test_a_small_dem_gets_smaller_split_blocks_and_every_split(srtm_path, tmp_path, capsys):
    """One 384 px SRTM window at 64 px: blocks of 6 patches leave val or test empty, so
    smaller blocks are used, recorded in the manifest; every command on the splits works."""
    from terrasketch.cli import main
    assert main(["data", "build", str(srtm_path), "-o", str(tmp_path / "ds"), "--size", "64"]) == 0
    assert "used blocks of" in capsys.readouterr().out
    manifest = json.loads((tmp_path / "ds" / "manifest.json").read_text())
    assert all(manifest["counts"][s] > 0 for s in ("train", "val", "test"))
    assert manifest["params"]["block_patches"] < 6
    blocks = {s: {tuple(p["block"]) for p in manifest["patches"] if p["split"] == s} for s in ("train", "val", "test")}
    assert not (blocks["train"] & blocks["val"]) and not (blocks["train"] & blocks["test"])
    assert main(["data", "sheet", str(tmp_path / "ds"), "--split", "test", "-o", str(tmp_path / "s.png")]) == 0
    assert main(["data", "export-pairs", str(tmp_path / "ds"), "--split", "test", "-o", str(tmp_path / "p")]) == 0
    assert len(list((tmp_path / "p").glob("*.png"))) == manifest["counts"]["test"]


def test_export_pairs_of_an_empty_split_is_an_error(srtm_path, tmp_path, capsys):
    from terrasketch.cli import main
    assert main(["data", "build", str(srtm_path), "-o", str(tmp_path / "ds"), "--size", "64",
                 "--val", "0", "--test", "0"]) == 0
    assert main(["data", "export-pairs", str(tmp_path / "ds"), "--split", "test", "-o", str(tmp_path / "p")]) == 2
    assert "has no test patches to export" in capsys.readouterr().err
    assert not (tmp_path / "p").exists()

"""Evaluation end to end: the comparison on the tiny config, and one model's evaluation."""

import json
import subprocess
import sys

import numpy as np
import pytest
import torch
from safetensors.torch import load_file

from terrasketch.evaluate.compare import CLAIMS, ROWS, compare, row_config
from terrasketch.train import load_config, run


def _tiny(name, dataset, folder):
    cfg = load_config(name).to_dict()
    cfg["dataset"] = str(dataset)
    cfg["vae"]["max_steps_per_epoch"] = cfg["gan"]["max_steps_per_epoch"] = 2
    path = folder / f"{name}.json"
    path.write_text(json.dumps(cfg))
    return path


@pytest.fixture(scope="module")
def tiny_cfg(tiny_dataset, tmp_path_factory):
    folder = tmp_path_factory.mktemp("cfg")
    return _tiny("tiny", tiny_dataset, folder), _tiny("tiny-spatial", tiny_dataset, folder)


@pytest.mark.slow
def test_comparison_runs_end_to_end_on_tiny(tiny_cfg, tmp_path):
    paper, own = map(str, tiny_cfg)
    table = compare(tmp_path / "cmp", paper, budget=1.0, progress=False, default_base=own)
    assert [r["row"] for r in table["rows"]] == [r[0] for r in ROWS]
    by = {r["row"]: r for r in table["rows"]}
    assert by["contour"]["train_seconds"] == 0 and "s1_band_accuracy" not in by["contour"]
    assert by["spatial"]["epochs"] == {"vae": 2, "gan": 2} and by["spatial"]["train_seconds"] > 0
    assert 0 < by["spatial"]["train_seconds_undisturbed"] <= by["spatial"]["train_seconds"]
    for name in ("vae_cgan", "spatial"):
        assert 0 <= by[name]["s1_band_accuracy"]["mean"] <= 1
    for name in ("contour", "tsynthnet", "spatial"):
        assert 0 <= by[name]["ridge_share_all"]["mean"] <= 1
    for r in table["rows"]:
        for m in ("mse_255", "rmse_m", "sketch_f1", "band_agreement"):
            s = r[m]
            assert s["n"] == table["test_patches"] and s["ci_low"] <= s["mean"] <= s["ci_high"]
    for f in ("table.json", "table.md", "bars.png", "samples.png", "vae_cgan/patches.csv"):
        assert (tmp_path / "cmp" / f).exists()
    assert by["tsynthnet"]["mse_255"]["mean"] != by["vae_cgan"]["mse_255"]["mean"]
    claims = {(c["a"], c["b"]): c for c in table["claims"]}
    assert len(claims) == len(CLAIMS)
    c = claims[("vae_cgan", "tsynthnet")]["mse_255"]
    assert c["mean"] == pytest.approx(by["vae_cgan"]["mse_255"]["mean"] - by["tsynthnet"]["mse_255"]["mean"])
    assert c["verdict"] == ("holds" if c["ci_high"] < 0 else "reversed" if c["ci_low"] > 0 else "unresolved")
    md = (tmp_path / "cmp" / "table.md").read_text()
    assert sum(line.startswith("| ") for line in md.splitlines()) == 3 * (len(ROWS) + 1) + len(CLAIMS) + 1
    assert "ridge obedience, all" in md and "A beats B" in md

    # run again: finished rows are read back, neither trained nor scored again
    before = {n: (tmp_path / "cmp" / n / "summary.json").stat().st_mtime_ns for n in by}
    again = compare(tmp_path / "cmp", paper, budget=1.0, progress=False, default_base=own)
    assert again == table
    assert all((tmp_path / "cmp" / n / "summary.json").stat().st_mtime_ns == t for n, t in before.items())

    # a row seeded from the shared stage 1 ends exactly where training it alone ends
    cfg = row_config(load_config(paper), next(r[2] for r in ROWS if r[0] == "l1_only"),
                     1.0, "l1_only")
    run(cfg, tmp_path / "alone", progress=False)
    a = load_file(tmp_path / "alone" / "model" / "generator" / "model.safetensors")
    b = load_file(tmp_path / "cmp" / "runs" / "l1_only" / "model" / "generator" / "model.safetensors")
    assert all(torch.equal(a[k], b[k]) for k in a)


@pytest.mark.slow
def test_evaluate_command_on_the_shipped_model(dataset_128, tmp_path, shipped_pipeline):
    r = subprocess.run([sys.executable, "-m", "terrasketch", "evaluate", "-o", tmp_path / "ev",
                        "--dataset", dataset_128, "--split", "train", "--no-studies", "--typical-pixel-size"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    s = json.loads((tmp_path / "ev" / "summary.json").read_text())
    assert s["patches"] >= 2 and s["kind"] == shipped_pipeline.kind
    assert 0 <= s["metrics"]["band_agreement"]["mean"] <= 1
    assert s["metrics"]["rmse_m"]["mean"] > 0
    assert "rmse_m" in r.stdout and (tmp_path / "ev" / "patches.csv").exists()
    assert s["pixel_sizes"] == "the model's typical"
    # by default each patch's terrain is made for its own (SRTM) pixels: smoothed
    from terrasketch.data.store import DatasetStore
    from terrasketch.evaluate.run import evaluate_model, patch_pixel_size, read_rows
    recs = DatasetStore(dataset_128).records("train")
    assert all(shipped_pipeline.smoothing(patch_pixel_size(r)) > 0 for r in recs)
    own = evaluate_model(shipped_pipeline, dataset_128, "train", limit=2, progress=False)
    typical = evaluate_model(shipped_pipeline, dataset_128, "train", limit=2, progress=False, pixel_sizes=False)
    written = read_rows(tmp_path / "ev" / "patches.csv")[:2]
    assert [r["rmse_255"] for r in typical] == pytest.approx([r["rmse_255"] for r in written])
    assert np.mean([r["roughness"] for r in own]) < 0.9 * np.mean([r["roughness"] for r in typical])


def test_variant_and_interpolation_studies(dataset_128, shipped_pipeline):
    from terrasketch.evaluate.run import interpolation_study, variant_study
    rows = variant_study(shipped_pipeline, dataset_128, "train", temperatures=(0.0, 1.0), n=3, maps=2)
    assert rows[0]["diversity_rmse01"]["mean"] < 1e-4  # temperature 0: every variant is mu
    assert rows[1]["diversity_rmse01"]["mean"] > rows[0]["diversity_rmse01"]["mean"]
    interp = interpolation_study(shipped_pipeline, dataset_128, "train", pairs=2, steps=5)
    assert interp["endpoint_max_abs_error"] < 1e-4
    assert interp["max_over_mean_step"]["mean"] >= 1.0
    assert interp["max_over_mean_step_even"]["mean"] >= 1.0

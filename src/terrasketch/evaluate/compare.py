"""The paper's comparison, reproduced: train every row on the same split and budget, evaluate.

Rows (``ROWS``): TSynthNet, Only VAE, the method (VAE + cGAN), alpha = 1, cGAN gradients into
the VAE decoder, two VAEs, and the L1-only generator the authors' code really trained.
Every row starts from the same base config (``cpu-128`` unless told), with both stages'
epochs scaled by ``budget``; seeds are fixed.  Rows whose stage 1 is identical (same VAE
config, same seed, same data) share one stage-1 training: the row's checkpoint is seeded with
it and stage 2 goes on from there, which gives the same weights as training the row from
scratch (initialisation and data order depend only on the seed and the epoch).

Writes, under ``out``: ``runs/<row>/`` (each row's training run), ``<row>/patches.csv`` and
``summary.json``, ``table.json`` / ``table.md`` (means with 95 % bootstrap intervals, wall
time per row), ``bars.png`` and ``samples.png`` (map | truth | each row, hillshaded).
"""

from __future__ import annotations

import copy
import json
import shutil
import time
from pathlib import Path

import numpy as np

from terrasketch.atomic import write_bytes, write_json
from terrasketch.data.store import DatasetStore
from terrasketch.evaluate.metrics import summarise_table
from terrasketch.evaluate.run import evaluate_model, write_rows
from terrasketch.kinds import get_kind
from terrasketch.render import grid, hillshade, save_png
from terrasketch.train.checkpoint import load_state
from terrasketch.train.config import TrainConfig, config_from_dict, load_config
from terrasketch.train.loop import resolve_dataset, run, seed_first_stage

#: The rows, as data: (name, label, overrides of the base config). ``kind`` picks the model
#: family; the rest overrides config sections.
ROWS = [
    ("tsynthnet", "TSynthNet (pix2pix straight from the map)", {"kind": "tsynthnet"}),
    ("only_vae", "Only VAE (the VAE decodes the DEM)", {"kind": "only_vae"}),
    ("vae_cgan", "VAE + cGAN (the method)", {}),
    ("alpha_1", "VAE + cGAN, alpha = 1", {"vae": {"alpha": 1.0}}),
    ("decoder_ft", "VAE + cGAN, cGAN gradients train the VAE decoder", {"gan": {"train_decoder": True}}),
    ("two_vaes", "Two VAEs (second decoder emits DEMs)", {"kind": "two_vaes"}),
    ("l1_only", "VAE + cGAN, L1-only generator (the authors' code)", {"gan": {"adv_weight": 0.0}}),
]
TABLE_METRICS = ("rmse_255", "mse_255", "mse_paper", "rmse_m", "mae_m", "slope_err_deg", "ssim", "sketch_f1",
                 "band_agreement", "ridge_share_one_band", "valley_share_one_band", "roughness",
                 "s1_band_accuracy", "s1_ridge_f1", "s1_valley_f1")


def row_config(base: TrainConfig, overrides: dict, budget: float, name: str) -> TrainConfig:
    """A row's config: the base with each stage's epochs scaled by ``budget``, then the overrides."""
    raw = copy.deepcopy(base.to_dict())
    for stage in ("vae", "gan"):
        raw[stage]["epochs"] = max(1, round(raw[stage]["epochs"] * budget)) if raw[stage]["epochs"] else 0
    for key, val in overrides.items():
        if isinstance(val, dict):
            raw[key].update(val)
        else:
            raw[key] = val
    raw["name"] = name
    return config_from_dict(raw, f"row {name}")


def _stage1_key(cfg: TrainConfig) -> str | None:
    if "vae" not in get_kind(cfg.kind).stages or cfg.vae.epochs == 0:
        return None
    d = cfg.to_dict()
    # the stage-1 network must be the same too (Only VAE's decodes DEMs, not maps)
    net = getattr(get_kind(cfg.kind), "vae_out_channels", cfg.kind)
    return json.dumps([d["vae"], d["seed"], d["image_size"], d["dataset"], d["bf16"], net], sort_keys=True)


def _seed_from_stage1(row_dir: Path, shared: Path, cfg: TrainConfig) -> None:
    """Start ``row_dir`` at the end of an identical stage 1 (see the module docstring)."""
    state = load_state(shared)
    seed_first_stage(row_dir, cfg, state["models"]["vae"], state["history"]["vae"],
                     state["optimisers"]["vae"], state["schedulers"]["vae"])


def compare(out: str | Path, base: str = "cpu-128", budget: float = 1.0, rows: list[str] | None = None,
            dataset: str | None = None, progress: bool = True, limit: int | None = None) -> dict:
    """The paper's comparison: every row trained on one split at ``budget`` of its config (rows
    with an identical stage 1 share it), evaluated on the test split, tabled (``table.json``,
    ``table.md``) and charted in ``out``."""
    from terrasketch.pipeline import TerrainPipeline
    out = Path(out)
    base_cfg = load_config(base)
    if dataset:
        base_cfg.dataset = dataset
    data_root = resolve_dataset(base_cfg.dataset, base_cfg.image_size)
    chosen = [r for r in ROWS if rows is None or r[0] in rows]
    stage1_done: dict[str, Path] = {}
    results = {}
    for name, label, overrides in chosen:
        cfg = row_config(base_cfg, overrides, budget, name)
        run_dir = out / "runs" / name
        t0 = time.perf_counter()
        key = _stage1_key(cfg)
        resume = (run_dir / "checkpoint.pt").exists()
        if not resume and key in stage1_done:
            _seed_from_stage1(run_dir, stage1_done[key], cfg)
            resume = True
        if resume and load_state(run_dir)["config"] != cfg.to_dict():
            raise RuntimeError(f"{run_dir} holds another config; remove it to retrain")
        if progress:
            print(f"== {name}: {label} (vae {cfg.vae.epochs} epochs, stage 2 {cfg.gan.epochs} epochs)", flush=True)
        if key is not None and key not in stage1_done:
            run(cfg, run_dir, resume=resume, progress=progress, stop_after=("vae", cfg.vae.epochs))
            shared = out / "runs" / f"_stage1_{len(stage1_done)}"
            if not (shared / "checkpoint.pt").exists():
                shared.mkdir(parents=True, exist_ok=True)
                shutil.copy(run_dir / "checkpoint.pt", shared / "checkpoint.pt")
            stage1_done[key] = shared
            resume = True
        history = run(cfg, run_dir, resume=resume, progress=progress)
        train_s = sum(r["seconds"] for h in history.values() for r in h)
        pipe = TerrainPipeline.from_pretrained(run_dir / "model")
        rows_ = evaluate_model(pipe, data_root, "test", limit=limit, progress=progress)
        write_rows(out / name / "patches.csv", rows_)
        summary = {"row": name, "label": label, "config": cfg.to_dict(), "patches": len(rows_),
                   "train_seconds": round(train_s, 1), "wall_seconds_this_call": round(time.perf_counter() - t0, 1),
                   "metrics": summarise_table(rows_)}
        write_json(out / name / "summary.json", summary)
        results[name] = summary
    table = {"base_config": base, "budget": budget, "dataset": str(base_cfg.dataset),
             "test_patches": next(iter(results.values()))["patches"] if results else 0,
             "rows": [{"row": n, "label": results[n]["label"], "train_seconds": results[n]["train_seconds"],
                       **{m: results[n]["metrics"][m] for m in TABLE_METRICS if m in results[n]["metrics"]}}
                      for n in results]}
    write_json(out / "table.json", table)
    write_bytes(out / "table.md", markdown_table(table).encode())
    bar_chart(table, out / "bars.png")
    sample_grid(out, [n for n in results], data_root, out / "samples.png")
    return table


def markdown_table(table: dict) -> str:
    """The comparison table as Markdown, each score with its 95 % interval."""
    head = ("| row | MSE 0..255 | paper protocol | RMSE m | MAE m | slope err deg | SSIM | sketch F1 "
            "| band agreement | train time |\n|---|---|---|---|---|---|---|---|---|---|\n")
    def fmt(s):
        return f"{s['mean']:.2f} [{s['ci_low']:.2f}, {s['ci_high']:.2f}]"
    def fmt3(s):
        return f"{s['mean']:.3f} [{s['ci_low']:.3f}, {s['ci_high']:.3f}]"
    lines = []
    for r in table["rows"]:
        lines.append(f"| {r['label']} | {fmt(r['mse_255'])} | {fmt(r['mse_paper'])} | {fmt(r['rmse_m'])} | "
                     f"{fmt(r['mae_m'])} | {fmt(r['slope_err_deg'])} | {fmt3(r['ssim'])} | "
                     f"{fmt3(r['sketch_f1'])} | {fmt3(r['band_agreement'])} | {r['train_seconds'] / 60:.1f} min |")
    return head + "\n".join(lines) + "\n"


def bar_chart(table: dict, path: Path) -> None:
    """A PNG bar chart of the rows' MSE, RMSE and sketch F1 with their intervals."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = table["rows"]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
    for ax, (metric, title) in zip(axes, (("mse_255", "MSE (0..255, lower is better)"),
                                          ("rmse_m", "RMSE, metres (lower is better)"),
                                          ("sketch_f1", "sketch F1 (higher is better)"))):
        means = [r[metric]["mean"] for r in rows]
        err = np.array([[r[metric]["mean"] - r[metric]["ci_low"], r[metric]["ci_high"] - r[metric]["mean"]]
                        for r in rows]).T
        colours = ["#c44" if r["row"] == "vae_cgan" else "#678" for r in rows]
        ax.barh(range(len(rows)), means, xerr=err, color=colours, capsize=3)
        ax.set_yticks(range(len(rows)), [r["row"] for r in rows])
        ax.invert_yaxis()
        ax.set_title(title, fontsize=10)
    fig.suptitle(f"{table['test_patches']} held-out test patches; 95 % bootstrap intervals", fontsize=10)
    fig.tight_layout()
    from terrasketch.atomic import atomic_path
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)


def sample_grid(out: Path, names: list[str], data_root: Path, path: Path, n: int = 4) -> None:
    """A PNG of ``n`` test maps, the real terrain and each row's terrain of them."""
    from terrasketch.pipeline import TerrainPipeline
    store = DatasetStore(data_root)
    recs = store.records("test")
    pick = np.random.default_rng(0).choice(len(recs), size=min(n, len(recs)), replace=False)
    pairs = [store.pair(recs[i]) for i in sorted(pick)]
    pipes = [TerrainPipeline.from_pretrained(out / "runs" / name / "model") for name in names]
    preds = [p.heights([m for m, _ in pairs]) for p in pipes]
    cells, labels = [], []
    for i, (topo, true_m) in enumerate(pairs):
        cells += [topo, hillshade(true_m)] + [hillshade(pr[i]) for pr in preds]
        labels += ["map", "truth"] + names
    save_png(path, grid(cells, 2 + len(names), labels))

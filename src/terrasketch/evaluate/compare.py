"""The paper's comparison, reproduced: train every row on the same split and budget, evaluate.

Rows (``ROWS``): two classical floors with no training (band-midpoint blur, contour
interpolation), TSynthNet, Only VAE, the method (VAE + cGAN), alpha = 1, cGAN gradients into
the VAE decoder, two VAEs, the L1-only generator the authors' code really trained, and the
default model (``spatial-128``). Every paper row starts from the same base config
(``cpu-128`` unless told), the default model's row from its own config; both stages' epochs
are scaled by ``budget``; seeds are fixed.  Rows whose stage 1 is identical (same VAE
config, same seed, same data) share one stage-1 training: the row's checkpoint is seeded with
it and stage 2 goes on from there, which gives the same weights as training the row from
scratch (initialisation and data order depend only on the seed and the epoch).

Writes, under ``out``: ``runs/<row>/`` (each row's training run), ``<row>/patches.csv`` and
``summary.json``, ``table.json`` / ``table.md`` (means with 95 % bootstrap intervals, wall
time per row), ``bars.png`` and ``samples.png`` (map | truth | each row, hillshaded).

The table is rewritten after every row, so a long comparison can be read while it runs; a
row whose ``summary.json`` holds the same config is not trained or scored again, and a row
stopped mid-training resumes from its checkpoint (run the same command again).
"""

from __future__ import annotations

import copy
import functools
import hashlib
import json
import shutil
from pathlib import Path

import numpy as np

from terrasketch.atomic import write_bytes, write_json
from terrasketch.data.store import DatasetStore
from terrasketch.errors import TerrasketchError
from terrasketch.evaluate.metrics import summarise, summarise_table
from terrasketch.evaluate.run import evaluate_model, read_rows, write_rows
from terrasketch.kinds import BUILTIN as CLASSICAL
from terrasketch.kinds import get_kind
from terrasketch.pipeline import TerrainPipeline
from terrasketch.render import grid, hillshade, save_png
from terrasketch.train.checkpoint import load_state
from terrasketch.train.config import TrainConfig, config_from_dict, load_config
from terrasketch.train.loop import resolve_dataset, run, seed_first_stage

#: The rows, as data: (name, label, overrides of the base config), in the order they are
#: trained (the most telling first: a comparison cut short still answers the main claims).
#: ``kind`` picks the model family; ``base`` another base config (``DEFAULT_BASE``: the
#: default model's); the rest overrides config sections. Classical kinds train nothing.
DEFAULT_BASE = "default-model"
ROWS = [
    ("band_blur", "Band midpoints, blurred (no training)", {"kind": "band_blur"}),
    ("contour", "Contour interpolation (no training)", {"kind": "contour"}),
    ("tsynthnet", "TSynthNet (pix2pix straight from the map)", {"kind": "tsynthnet"}),
    ("vae_cgan", "VAE + cGAN (the method)", {}),
    ("spatial", "The default model (spatial latent + band-placing cGAN)", {"base": DEFAULT_BASE}),
    ("only_vae", "Only VAE (the VAE decodes the DEM)", {"kind": "only_vae"}),
    ("alpha_1", "VAE + cGAN, alpha = 1", {"vae": {"alpha": 1.0}}),
    ("decoder_ft", "VAE + cGAN, cGAN gradients train the VAE decoder", {"gan": {"train_decoder": True}}),
    ("l1_only", "VAE + cGAN, L1-only generator (the authors' code)", {"gan": {"adv_weight": 0.0}}),
    ("two_vaes", "Two VAEs (second decoder emits DEMs)", {"kind": "two_vaes"}),
]
TABLE_METRICS = ("rmse_255", "mse_255", "mse_paper", "rmse_m", "mae_m", "slope_err_deg", "ssim", "sketch_f1",
                 "band_agreement", "ridge_share_one_band", "valley_share_one_band", "ridge_share_all",
                 "valley_share_all", "roughness", "s1_band_accuracy", "s1_ridge_f1", "s1_valley_f1")


#: The claims the table tests, as (row A, row B, the claim that A beats B): the paper's
#: (the method against TSynthNet and each ablation) and the default model's.
CLAIMS = (
    ("vae_cgan", "tsynthnet", "the method beats TSynthNet (the paper: MSE 28.40 against 30.157)"),
    ("vae_cgan", "only_vae", "a cGAN stage beats the VAE decoding DEMs itself"),
    ("vae_cgan", "alpha_1", "the modified, channel-weighted loss (alpha 5) beats alpha = 1"),
    ("vae_cgan", "decoder_ft", "a frozen VAE decoder beats one the cGAN trains"),
    ("vae_cgan", "two_vaes", "one VAE + cGAN beats two VAEs"),
    ("vae_cgan", "l1_only", "the adversarial term beats the L1-only generator of the authors' code"),
    ("spatial", "contour", "the default model beats contour interpolation"),
    ("spatial", "tsynthnet", "the default model beats TSynthNet at the same budget"),
    ("spatial", "vae_cgan", "the default model beats the paper's method at the same budget"),
)
#: The claims' metrics: (metric, True where lower is better).
CLAIM_METRICS = (("mse_255", True), ("rmse_255", True), ("sketch_f1", False), ("band_agreement", False))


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
            dataset: str | None = None, progress: bool = True, limit: int | None = None,
            default_base: str = "spatial-128") -> dict:
    """The paper's comparison: every row trained on one split at ``budget`` of its config (rows
    with an identical stage 1 share it), evaluated on the test split, tabled (``table.json``,
    ``table.md``) and charted in ``out``. ``default_base`` is the default model row's config."""
    out = Path(out)
    base_cfg = load_config(base)
    own_cfg = load_config(default_base)
    for cfg in (base_cfg, own_cfg):
        if dataset:
            cfg.dataset = dataset
    if own_cfg.image_size != base_cfg.image_size:
        raise TerrasketchError(f"{default_base} works at {own_cfg.image_size} px and {base} at "
                               f"{base_cfg.image_size} px; the rows must share one test split")
    data_root = resolve_dataset(base_cfg.dataset, base_cfg.image_size)
    chosen = [r for r in ROWS if rows is None or r[0] in rows]
    stage1_done: dict[str, Path] = {}
    results = {}
    for name, label, overrides in chosen:
        if overrides.get("kind") in CLASSICAL:
            kind = overrides["kind"]
            results[name] = _score_row(out, name, label, {"kind": kind}, 0.0, data_root, limit, progress,
                                       functools.partial(TerrainPipeline.classical, kind, base_cfg.image_size))
        else:
            row_base = own_cfg if overrides.get("base") == DEFAULT_BASE else base_cfg
            cfg = row_config(row_base, {k: v for k, v in overrides.items() if k != "base"}, budget, name)
            results[name] = _train_row(out, name, label, cfg, stage1_done, data_root, limit, progress)
        # the tables as each row finishes (a long run can be read part-way); the pictures once,
        # at the end (each redraw loads every row's model)
        _write_table(out, results, base, budget, base_cfg.dataset, data_root, pictures=False)
    return _write_table(out, results, base, budget, base_cfg.dataset, data_root)


def _done(out: Path, name: str, config: dict, limit: int | None) -> dict | None:
    """A row's earlier summary when it holds the same config and patch limit, else None."""
    f = out / name / "summary.json"
    if not f.exists():
        return None
    s = json.loads(f.read_text())
    return s if s.get("config") == config and s.get("limit") == limit else None


def _score_row(out: Path, name: str, label: str, config: dict, train_s: float, data_root: Path,
               limit: int | None, progress: bool, model) -> dict:
    """Evaluate one row's model (``model()`` loads its pipeline) on the test split."""
    if (s := _done(out, name, config, limit)) is not None:
        return s
    if progress:
        print(f"== {name}: scoring on the test split", flush=True)
    rows_ = evaluate_model(model(), data_root, "test", limit=limit, progress=progress)
    write_rows(out / name / "patches.csv", rows_)
    summary = {"row": name, "label": label, "config": config, "limit": limit, "patches": len(rows_),
               "train_seconds": round(train_s, 1), "metrics": summarise_table(rows_)}
    write_json(out / name / "summary.json", summary)
    return summary


def _train_row(out: Path, name: str, label: str, cfg: TrainConfig, stage1_done: dict, data_root: Path,
               limit: int | None, progress: bool) -> dict:
    """Train one row (resuming, or seeded from an identical stage 1) and score it."""
    run_dir = out / "runs" / name
    key = _stage1_key(cfg)
    if (s := _done(out, name, cfg.to_dict(), limit)) is not None:
        if key is not None and key not in stage1_done and (out / "runs" / s.get("stage1", "")).is_dir():
            stage1_done[key] = out / "runs" / s["stage1"]
        if "train_seconds_undisturbed" not in s and (run_dir / "checkpoint.pt").exists():
            s["train_seconds_undisturbed"] = _undisturbed(load_state(run_dir)["history"])
            write_json(out / name / "summary.json", s)
        return s
    resume = (run_dir / "checkpoint.pt").exists()
    if not resume and key in stage1_done:
        _seed_from_stage1(run_dir, stage1_done[key], cfg)
        resume = True
    if resume and load_state(run_dir)["config"] != cfg.to_dict():
        raise TerrasketchError(f"{run_dir} holds another config; remove it to retrain")
    if progress:
        stages = ", ".join(f"{st} {cfg.section(st).epochs} epochs" for st in get_kind(cfg.kind).stages)
        print(f"== {name}: {label} ({stages})", flush=True)
    if key is not None and key not in stage1_done:
        run(cfg, run_dir, resume=resume, progress=progress, stop_after=("vae", cfg.vae.epochs))
        shared = out / "runs" / f"_stage1_{hashlib.sha1(key.encode()).hexdigest()[:10]}"
        if not (shared / "checkpoint.pt").exists():
            shared.mkdir(parents=True, exist_ok=True)
            shutil.copy(run_dir / "checkpoint.pt", shared / "checkpoint.pt")
        stage1_done[key] = shared
        resume = True
    history = run(cfg, run_dir, resume=resume, progress=progress)
    train_s = sum(r["seconds"] for h in history.values() for r in h)
    s = _score_row(out, name, label, cfg.to_dict(), train_s, data_root, limit, progress,
                   lambda: TerrainPipeline.from_pretrained(run_dir / "model"))
    s["train_seconds_undisturbed"] = _undisturbed(history)
    if key is not None:
        s["stage1"] = stage1_done[key].name
    write_json(out / name / "summary.json", s)
    return s


def paired_differences(out: Path, names) -> list[dict]:
    """Each claim whose two rows are done: per metric, the mean over test patches of
    (A - B) with a 95 % bootstrap interval of that mean (the rows score the same patches, so
    the pairing removes the patches' own spread), and a verdict: ``holds`` (the interval
    lies on A's better side), ``reversed`` (on B's) or ``unresolved`` (it contains 0)."""
    found = []
    for a, b, claim in CLAIMS:
        if a not in names or b not in names:
            continue
        ra, rb = read_rows(out / a / "patches.csv"), read_rows(out / b / "patches.csv")
        if [(r["shard"], r["index"]) for r in ra] != [(r["shard"], r["index"]) for r in rb]:
            raise TerrasketchError(f"{a} and {b} were scored on different patches; run both again")
        per = {}
        for metric, lower in CLAIM_METRICS:
            s = summarise([x[metric] - y[metric] for x, y in zip(ra, rb)])
            better = (s["ci_high"] < 0) if lower else (s["ci_low"] > 0)
            worse = (s["ci_low"] > 0) if lower else (s["ci_high"] < 0)
            per[metric] = dict(s, verdict="holds" if better else "reversed" if worse else "unresolved")
        found.append({"a": a, "b": b, "claim": claim, **per})
    return found


def _undisturbed(history: dict) -> float:
    """What training cost undisturbed: every epoch of a stage does the same work, so its
    fastest epoch times its epochs (on a shared machine the sum of epoch times also counts
    whatever else ran beside it)."""
    return round(sum(min(r["seconds"] for r in h) * len(h) for h in history.values() if h), 1)


def _table(results: dict, base: str, budget: float, dataset) -> dict:
    return {"base_config": base, "budget": budget, "dataset": str(dataset),
            "test_patches": next(iter(results.values()))["patches"] if results else 0,
            "rows": [{"row": n, "label": r["label"], "train_seconds": r["train_seconds"],
                      "train_seconds_undisturbed": r.get("train_seconds_undisturbed", r["train_seconds"]),
                      "epochs": {st: r["config"][st]["epochs"] for st in get_kind(r["config"]["kind"]).stages},
                      **{m: r["metrics"][m] for m in TABLE_METRICS if m in r["metrics"]}}
                     for n, r in results.items()]}


def _write_table(out: Path, results: dict, base: str, budget: float, dataset, data_root: Path,
                 pictures: bool = True) -> dict:
    """``table.json`` and ``table.md`` for the rows done so far, and with ``pictures``
    ``bars.png`` and ``samples.png``; returns the table."""
    table = _table(results, base, budget, dataset)
    table["claims"] = paired_differences(out, results)
    write_json(out / "table.json", table)
    write_bytes(out / "table.md", markdown_table(table).encode())
    if not pictures:
        return table
    bar_chart(table, out / "bars.png")
    size = DatasetStore(data_root).size
    models = [(n, TerrainPipeline.classical(r["config"]["kind"], size) if r["config"]["kind"] in CLASSICAL
               else TerrainPipeline.from_pretrained(out / "runs" / n / "model")) for n, r in results.items()]
    sample_grid(models, data_root, out / "samples.png")
    return table


#: The Markdown tables' columns: (metric, heading, decimals); a row without a metric (a
#: classical row has no stage 1) leaves its cell blank.
MD_TABLES = (
    (("rmse_255", "RMSE 0..255", 2), ("rmse_m", "RMSE m", 1), ("slope_err_deg", "slope err deg", 2),
     ("ssim", "SSIM", 3), ("sketch_f1", "sketch F1", 3), ("band_agreement", "band agreement", 3)),
    (("ridge_share_one_band", "ridge obedience, one-band", 3), ("valley_share_one_band", "valley obedience, one-band", 3),
     ("ridge_share_all", "ridge obedience, all", 3), ("valley_share_all", "valley obedience, all", 3),
     ("roughness", "roughness", 4)),
    (("s1_band_accuracy", "stage 1: pixels in their band", 3), ("s1_ridge_f1", "stage 1 ridge F1", 3),
     ("s1_valley_f1", "stage 1 valley F1", 3), ("mse_255", "MSE 0..255", 1),
     ("mse_paper", "MSE, paper protocol", 1), ("mae_m", "MAE m", 1)),
)


def markdown_table(table: dict) -> str:
    """The comparison as Markdown tables, each score with its 95 % interval; the first
    carries each row's epochs and training time."""
    def cell(r, metric, dec):
        s = r.get(metric)
        return "" if s is None else f"{s['mean']:.{dec}f} [{s['ci_low']:.{dec}f}, {s['ci_high']:.{dec}f}]"

    out = []
    for i, cols in enumerate(MD_TABLES):
        extra = ("epochs", "train time (fastest epoch x epochs)") if i == 0 else ()
        heads = ["row"] + [h for _, h, _ in cols] + list(extra)
        lines = ["| " + " | ".join(heads) + " |", "|" + "---|" * len(heads)]
        for r in table["rows"]:
            cells = [r["label"]] + [cell(r, m, d) for m, _, d in cols]
            if i == 0:
                ep = r.get("epochs", {})
                cells += [", ".join(f"{st} {n}" for st, n in ep.items()) or "none",
                          f"{r['train_seconds'] / 60:.1f} min ({r['train_seconds_undisturbed'] / 60:.1f} min)"]
            lines.append("| " + " | ".join(cells) + " |")
        out.append("\n".join(lines))
    if table.get("claims"):
        heads = ["claim (A beats B)", "A", "B"] + [f"{m} A - B" for m, _ in CLAIM_METRICS]
        lines = ["| " + " | ".join(heads) + " |", "|" + "---|" * len(heads)]
        for c in table["claims"]:
            lines.append("| " + " | ".join([c["claim"], c["a"], c["b"]] + [
                f"{cell(c, m, 3 if m in ('sketch_f1', 'band_agreement') else 2)} {c[m]['verdict']}"
                for m, _ in CLAIM_METRICS]) + " |")
        out.append("\n".join(lines))
    return "\n\n".join(out) + "\n"


def bar_chart(table: dict, path: Path) -> None:
    """A PNG bar chart of the rows' RMSE (0..255 and metres) and sketch F1 with their intervals."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = table["rows"]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
    for ax, (metric, title) in zip(axes, (("rmse_255", "RMSE (0..255, lower is better)"),
                                          ("rmse_m", "RMSE, metres (lower is better)"),
                                          ("sketch_f1", "sketch F1 (higher is better)"))):
        means = [r[metric]["mean"] for r in rows]
        err = np.array([[r[metric]["mean"] - r[metric]["ci_low"], r[metric]["ci_high"] - r[metric]["mean"]]
                        for r in rows]).T
        colours = [{"vae_cgan": "#c44", "spatial": "#2a7"}.get(r["row"], "#678") for r in rows]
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


def sample_grid(models: list, data_root: Path, path: Path, n: int = 4) -> None:
    """A PNG of ``n`` test maps, the real terrain and each row's terrain of them (``models``:
    (row name, pipeline) pairs)."""
    store = DatasetStore(data_root)
    recs = store.records("test")
    pick = np.random.default_rng(0).choice(len(recs), size=min(n, len(recs)), replace=False)
    pairs = [store.pair(recs[i]) for i in sorted(pick)]
    names = [name for name, _ in models]
    pipes = [pipe for _, pipe in models]
    preds = [p.heights([m for m, _ in pairs]) for p in pipes]
    cells, labels = [], []
    for i, (topo, true_m) in enumerate(pairs):
        cells += [topo, hillshade(true_m)] + [hillshade(pr[i]) for pr in preds]
        labels += ["map", "truth"] + names
    save_png(path, grid(cells, 2 + len(names), labels))

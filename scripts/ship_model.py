"""Copy a finished training run's model folder into the package and write its model card.

    python scripts/ship_model.py runs/spatial-128 [--name spatial-128] [--results results/rows/spatial]
                                 [--generator-from FOLDER] [--far-end map|region] [--far-reach PX] [--far-step Q]
                                 [--ground-reach PX]
                                 [--carve-smooth SIGMA] [--carve-depth D] [--ridge-carve-depth D]
                                 [--lock-smooth SIGMA] [--lock-hold PX] [--detail A] [--detail-slope S]
                                 [--texture-pixel-sizes NONE_AT FULL_AT [--texture-smooth SIGMA]] [--wall-smooth SIGMA]

``--generator-from`` ships the run's stage 1 with the stage 2 of another model folder (its
``generator/``, ``gan_log.csv`` and exported epoch), for a stage 1 retrained under a generator
that was kept; the card says where each part came from. ``--far-end`` sets the rule by which
the generator's guide reaches the top and bottom bands' edges (``contour.contour_fraction``)
when it is not the one the generator was trained with, ``--far-reach`` the least distance over
which a region of those bands does, ``--far-step`` the power its far end is rounded up to
(``contour.far_distance``), and ``--ground-reach`` how far from the
band edges the ground between the strokes takes over in that guide (``contour.ground_fraction``;
0: not at all); ``--carve-smooth`` and ``--lock-smooth`` how the stroke distances of its carving and
of its lock weight are smoothed, ``--carve-depth`` how far the carving pulls a stroke
(``--ridge-carve-depth`` a ridge, when that differs), and
``--lock-hold`` how far from a stroke that weight stays 1
(``contour.carve_strokes``); ``--detail`` and ``--detail-slope`` the texture the generator adds
at inference (``BandGeneratorConfig.detail``); ``--texture-pixel-sizes`` how that texture follows
the ground pixel size; ``--wall-smooth`` the slope made where the map skips a band
(``kinds.spatial.soften_walls``). The card says which were set.

The card's figures are read from the run (its config, logs and dataset manifest) and, when
given, from the evaluation of the shipped model (``terrasketch evaluate``'s summary.json);
never typed.
"""

from __future__ import annotations

import argparse
import csv
import json
import shutil
import tempfile
from pathlib import Path

from terrasketch.data.store import DatasetStore
from terrasketch.kinds import get_kind
from terrasketch.models.band_generator import TextureByPixelSize
from terrasketch.shipped import SHIPPED, model_folder
from terrasketch.sketch.contour import CARVE_DEPTH, FAR_ENDS, GROUND_CAP

PKG = Path(__file__).resolve().parents[1] / "src" / "terrasketch" / "weights"
#: the generator config's keys that make its guide (``kinds.spatial.GuideRule.of``)
GUIDE_KEYS = ("carve_width", "carve_smooth", "carve_depth", "ridge_carve_depth", "lock_smooth", "lock_hold",
              "far_end", "far_reach", "far_step", "ground_reach", "ground_cap")

#: Metrics of the evaluation summary shown on the card, with their labels.
CARD_METRICS = [("rmse_255", "RMSE, 0..255 scale"), ("rmse_m", "RMSE, metres"),
                ("slope_err_deg", "slope error, degrees"), ("sketch_f1", "sketch F1"),
                ("band_agreement", "band agreement"), ("ridge_share_one_band", "ridge obedience"),
                ("valley_share_one_band", "valley obedience"), ("roughness", "roughness"),
                ("s1_band_accuracy", "stage 1: pixels decoded to their band"),
                ("s1_ridge_f1", "stage 1: ridge F1 (2 px)"), ("s1_valley_f1", "stage 1: valley F1 (2 px)")]


#: what a distilled stage 2 (``gan.teacher``) reads of its section: the rest is the teacher's
#: (its guide rule and inputs) or unused (no discriminator, no DEM encoder)
DISTIL_KEYS = ("teacher", "width", "levels", "upsample", "lr", "beta1", "beta2", "lr_decay", "batch_size",
               "epochs", "l1_weight", "stroke_weight", "z_factor", "ema", "ema_warmup", "augment")


def _section(cfg: dict, stage: str) -> str:
    keys = DISTIL_KEYS if cfg[stage].get("teacher") else cfg[stage]
    return ", ".join(f"{k} {cfg[stage][k]}" for k in keys
                     if k in cfg[stage] and k != "max_steps_per_epoch" and cfg[stage][k] != "")


def _results(path: Path | None) -> str:
    if path is None or not (path / "summary.json").exists():
        return "Not evaluated yet: `terrasketch evaluate -o results/rows/spatial`."
    s = json.loads((path / "summary.json").read_text())
    rows = "\n".join(f"| {label} | {s['metrics'][k]['mean']:.4g} [{s['metrics'][k]['ci_low']:.4g}, "
                     f"{s['metrics'][k]['ci_high']:.4g}] |" for k, label in CARD_METRICS if k in s["metrics"])
    return (f"`terrasketch evaluate` on the {s['patches']} held-out {s['split']} patches (means, 95 % "
            f"bootstrap intervals; definitions in `terrasketch/evaluate/metrics.py`; the whole "
            f"reading is in `docs/results.md`):\n\n| metric | value |\n|---|---|\n{rows}")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("run", type=Path)
    ap.add_argument("--name", default="spatial-128")
    ap.add_argument("--results", type=Path, help="an evaluation folder of the shipped model")
    ap.add_argument("--generator-from", type=Path,
                    help="a model folder whose stage 2 (generator/, gan_log.csv) is shipped with this run's stage 1")
    ap.add_argument("--far-end", choices=FAR_ENDS,
                    help="the guide's far-end rule at inference, when not the one stage 2 was trained with")
    ap.add_argument("--far-reach", type=float, metavar="PX",
                    help="under the region rule, the least distance (px per 128 px of the map's side) over which a "
                         "region of the top or bottom band reaches its edge at inference (0: every region all the way)")
    ap.add_argument("--far-step", type=float, metavar="Q",
                    help="round each far end of the guide's top and bottom band regions up to a power of Q at "
                         "inference (1: none), so that a live edit moving a region's farthest pixel stays local")
    ap.add_argument("--ground-reach", type=float, metavar="PX",
                    help="the guide's ground reach at inference (px; 0: off), when not the one stage 2 was trained with")
    ap.add_argument("--carve-smooth", type=float, metavar="SIGMA",
                    help="the smoothing of the guide's stroke distances at inference (px; 0: off), when not the trained one")
    ap.add_argument("--carve-depth", type=float, metavar="D",
                    help="how far the guide's carving pulls a stroke at inference (0..1, nearer 1 shallower), "
                         "when not the trained one")
    ap.add_argument("--ridge-carve-depth", type=float, metavar="D",
                    help="the ridges' own carving depth at inference (default: --carve-depth's), when not the trained one")
    ap.add_argument("--lock-smooth", type=float, metavar="SIGMA",
                    help="the smoothing of the distances the guide's lock weight is made of at inference "
                         "(px; 0: the carving's), when not the trained one")
    ap.add_argument("--lock-hold", type=float, metavar="PX",
                    help="how far from a stroke the guide's lock weight stays 1 at inference, when not the trained one")
    ap.add_argument("--detail", type=float, metavar="A",
                    help="the texture added at inference, in logit units per unit noise (0: none)")
    ap.add_argument("--detail-slope", type=float, metavar="S",
                    help="the local slope (height 0..1 per pixel) at which that texture has its full amplitude")
    ap.add_argument("--texture-pixel-sizes", type=float, nargs=2, metavar=("NONE_AT", "FULL_AT"),
                    help="the texture (the generator's noise and --detail) fades with the ground pixel size: none at "
                         "NONE_AT metres and finer, as trained at FULL_AT and coarser (pipeline.json's "
                         "texture_by_pixel_size; default: always as trained)")
    ap.add_argument("--texture-smooth", type=float, default=0.0, metavar="SIGMA",
                    help="with --texture-pixel-sizes: keep the noise as trained and smooth the finished terrain "
                         "instead, by a Gaussian of up to SIGMA px at NONE_AT and finer (default 0: fade the noise)")
    ap.add_argument("--wall-smooth", type=float, default=0.0, metavar="SIGMA",
                    help="where the map skips a band between neighbouring pixels, let each side reach half-way into "
                         "the skipped bands and smooth the heights there by a Gaussian of SIGMA px (pipeline.json's "
                         "walls; default 0: every pixel kept in its band)")
    a = ap.parse_args()
    if a.wall_smooth < 0:
        ap.error("--wall-smooth must be 0 or more")
    if a.texture_smooth and not a.texture_pixel_sizes:
        ap.error("--texture-smooth needs --texture-pixel-sizes")
    cfg = json.loads((a.run / "config.json").read_text())
    kind = get_kind(cfg["kind"])
    last, last_part = kind.stages[-1], kind.parts[-1]   # the stage --generator-from replaces
    other = a.generator_from
    if other is not None:   # copied out first: it may be the folder about to be replaced
        scratch = Path(tempfile.mkdtemp())
        shutil.copytree(other, scratch / "model")
        other = scratch / "model"
    info = json.loads((a.run / "model" / "pipeline.json").read_text())
    log_dir = {s: a.run for s in kind.stages}
    if other is not None:
        log_dir[last] = other
        gen_info = json.loads((other / "pipeline.json").read_text())
        info["epochs"][last] = gen_info["epochs"][last]
        info["selected"] = gen_info.get("selected", {})
    logs = {s: list(csv.DictReader(open(log_dir[s] / f"{s}_log.csv"))) for s in kind.stages}
    from terrasketch.train.loop import resolve_dataset
    store = DatasetStore(resolve_dataset(cfg["dataset"], cfg["image_size"]))
    m = store.manifest
    dest = PKG / a.name
    if dest.exists():
        shutil.rmtree(dest)
    shutil.copytree(a.run / "model", dest)
    if other is not None:
        shutil.rmtree(dest / last_part)
        shutil.copytree(other / last_part, dest / last_part)
    info.pop("texture_by_pixel_size", None)   # as asked here, not as an earlier ship left it
    if a.texture_pixel_sizes:
        none_at, full_at = a.texture_pixel_sizes
        TextureByPixelSize(none_at, full_at, a.texture_smooth)   # checked: a one-line error for impossible values
        info["texture_by_pixel_size"] = {"none_at_m": none_at, "full_at_m": full_at}
        if a.texture_smooth:
            info["texture_by_pixel_size"]["smooth_px"] = a.texture_smooth
    info.pop("walls", None)
    if a.wall_smooth:
        info["walls"] = {"smooth_px": a.wall_smooth}
    (dest / "pipeline.json").write_text(json.dumps(info, indent=1) + "\n")
    # the guide's and the texture's settings set at ship time: {key: (value asked, the default, option)}
    asked = {"far_end": (a.far_end, "region", "--far-end"), "far_reach": (a.far_reach, 0.0, "--far-reach"),
             "far_step": (a.far_step, 1.0, "--far-step"),
             "ground_reach": (a.ground_reach, 0.0, "--ground-reach"),
             "carve_smooth": (a.carve_smooth, 0.0, "--carve-smooth"),
             "carve_depth": (a.carve_depth, CARVE_DEPTH, "--carve-depth"),
             "ridge_carve_depth": (a.ridge_carve_depth, None, "--ridge-carve-depth"),
             "lock_smooth": (a.lock_smooth, 0.0, "--lock-smooth"), "lock_hold": (a.lock_hold, 0.0, "--lock-hold"),
             "detail": (a.detail, 0.0, "--detail"), "detail_slope": (a.detail_slope, 0.01, "--detail-slope")}
    changed = {}
    teacher = cfg.get(last, {}).get("teacher") if other is None else None
    # a distilled stage 2 was trained with its teacher's guide rule, which its run's folder holds
    as_trained = (json.loads((a.run / "model" / last_part / "config.json").read_text())["config"] if teacher
                  else cfg.get(last, {}))
    if any(value is not None for value, _, _ in asked.values()):
        g = json.loads((dest / last_part / "config.json").read_text())
        for key, (value, default, option) in asked.items():
            if value is not None:
                # the run's recipe, not the folder's config: that may carry an earlier ship's setting
                trained = as_trained.get(key, default)
                g["config"][key] = value
                if key == "ground_reach":   # the cap it reads travels with it (the folder describes itself)
                    g["config"].setdefault("ground_cap", GROUND_CAP)
                if trained != value:
                    changed[key] = (trained, value, option)
        (dest / last_part / "config.json").write_text(json.dumps(g, indent=1) + "\n")
    # record the dataset by its name, never by this machine's path to it
    for meta in dest.rglob("*.json"):
        text = meta.read_text().replace(json.dumps(str(store.root))[1:-1], cfg["dataset"])
        meta.write_text(text)
    size_mb = sum(f.stat().st_size for f in dest.rglob("*") if f.is_file()) / 1e6
    hours = {s: sum(float(r["seconds"]) for r in rows) / 3600 for s, rows in logs.items()}
    sources = "\n".join(f"| `{s['name']}` | {s.get('package', s.get('file'))} | `{s['sha256'][:16]}...` | "
                        f"{s.get('resolution', '')} | {s.get('min_relief')} m |" for s in m["sources"])
    parts = "\n".join(f"- `{p}/`: `{json.loads((dest / p / 'config.json').read_text())['class']}`, "
                      f"{json.loads((dest / p / 'config.json').read_text())['num_parameters']:,} parameters"
                      for p in kind.parts)
    selected = {s: v["epoch"] for s, v in info.get("selected", {}).items()}
    exported = {s: rows[selected.get(s, len(rows)) - 1] for s, rows in logs.items()}
    losses = "\n".join(f"| {s} | {k} | {float(v):.4g} |" for s, row in exported.items() for k, v in row.items()
                       if k not in ("epoch", "seconds", "lr", "seeded_from") and v not in ("", None))

    def stage_line(s):
        pick = (f"; exported: epoch {selected[s]}, the best by {info['selected'][s]['by']}"
                if s in selected else "")
        seeded = logs[s][0].get("seeded_from")
        from_ = f"; taken from `{seeded}` (`terrasketch train --stage1-from`)" if seeded else ""
        if s == last and other is not None:
            where = ("the model shipped here before" if a.generator_from.resolve() == dest.resolve()
                     else f"`{a.generator_from}`")
            from_ += (f"; kept from {where} (`--generator-from`): trained on the decodes of that "
                      "model's stage 1, not of this one; its log rows are that run's")
        if s == last and teacher:
            from_ += (f"; distilled from the generator of `{teacher}` (`gan.teacher`): trained to give its "
                      "heights from the same inputs, with its guide rule ("
                      + ", ".join(f"{k} {as_trained[k]}" for k in GUIDE_KEYS if k in as_trained) + ")")
        if s == last:
            for key, (trained, value, option) in changed.items():
                from_ += (f"; its `{key}` is `{value}` at inference, where it was trained with "
                          f"`{trained}` (`{option}`; measured in `docs/results.md`)")
        return f"- **{s}**: {len(logs[s])} epochs, {hours[s]:.2f} h{pick}{from_} ({_section(cfg, s)})"
    stages = "\n".join(stage_line(s) for s in kind.stages)
    val_note = (f"the first {cfg['val_batches']} batches of 16 val patches" if cfg["val_batches"] * 16 < m["counts"]["val"]
                else f"all {m['counts']['val']} val patches")
    if other is not None or any(rows and rows[0].get("seeded_from") for rows in logs.values()):
        val_note += "; a stage taken from another run: as that run logged it"
    keep_step = "  --generator-from PREVIOUS_MODEL" if other is not None else ""
    for value, _, option in asked.values():
        if value is not None:
            keep_step += f" {option} {value:g}" if isinstance(value, float) else f" {option} {value}"
    if a.texture_pixel_sizes:
        keep_step += " --texture-pixel-sizes {:g} {:g}".format(*a.texture_pixel_sizes)
    if a.texture_smooth:
        keep_step += f" --texture-smooth {a.texture_smooth:g}"
    if a.wall_smooth:
        keep_step += f" --wall-smooth {a.wall_smooth:g}"
    if other is not None:
        keep_step += f"   # stage 2 kept: see the {last} line above"
    texture_line = ""
    if a.texture_pixel_sizes and a.texture_smooth:
        texture_line = ("\nAt inference the texture (the generator's noise and its `detail`) follows the ground pixel "
                        "size the terrain is made for (`TerrainPipeline.generate(..., pixel_size=)`, the app's units, "
                        "`--pixel-size`). The noise stays as trained; the finished terrain is smoothed instead, each "
                        "pixel held in its band: by a Gaussian of sigma {2:g} px at {0:g} m and finer, not at all at "
                        "{1:g} m and coarser, sigma falling linearly in log size between (`texture_by_pixel_size` in "
                        "`pipeline.json`; measured in `docs/results.md`).\n").format(*a.texture_pixel_sizes,
                                                                                     a.texture_smooth)
    elif a.texture_pixel_sizes:
        texture_line = ("\nAt inference the texture (the generator's noise and its `detail`) follows the ground pixel "
                        "size the terrain is made for (`TerrainPipeline.generate(..., pixel_size=)`, the app's units, "
                        "`--pixel-size`): none at {:g} m and finer, as trained at {:g} m and coarser, linear in log "
                        "size between (`texture_by_pixel_size` in `pipeline.json`; measured in "
                        "`docs/results.md`).\n").format(*a.texture_pixel_sizes)
    if a.wall_smooth:
        texture_line += ("\nWhere the map skips a band between neighbouring pixels (band 1 drawn beside band 3: a "
                         "cliff), the pixels either side may reach half-way into the skipped bands and take the "
                         f"heights smoothed by a Gaussian of sigma {a.wall_smooth:g} px, the terrain's lowest and highest "
                         "pixels kept: the cliff's face is spread over the pixels either side of the edge instead of "
                         "one pixel edge (the outline's pixel staircase stays: it is in the map) (`walls` in "
                         "`pipeline.json`, `kinds.spatial.soften_walls`; measured in `docs/results.md`).\n")
    seeded = logs[kind.stages[0]][0].get("seeded_from") if logs[kind.stages[0]] else None
    seed_step = f" --stage1-from {seeded}" if seeded else ""
    teacher_hours = ""
    if teacher:
        t_log = model_folder(teacher) / f"{last}_log.csv"
        if t_log.exists():
            t_h = sum(float(r["seconds"]) for r in csv.DictReader(open(t_log))) / 3600
            teacher_hours = (f"; stage 2's teacher, `{teacher}`, took {t_h:.2f} h more for its own stage 2 "
                             "(its model card says how it was made)")
    card = f"""# Model card: `{a.name}`

{"The model `TerrainPipeline.from_pretrained()` loads" if a.name == SHIPPED else
 f"A model shipped beside the default (`src/terrasketch/weights/{a.name}`)"}: kind `{kind.name}`, {kind.label}.
Trained at {cfg['image_size']} px; it runs on maps of any size at their own scale.
Folder size {size_mb:.1f} MB.

{parts}

How it works: `src/terrasketch/kinds/{kind.name}.py` (module docstring).

## Data
The default dataset (`terrasketch data build`): {m['params']['size']} px patches, stride
{m['params']['stride']}, split by spatial blocks of {m['params']['block_patches']} patches with a
{m['params']['buffer']} px buffer: **{m['counts']['train']} train, {m['counts']['val']} val,
{m['counts']['test']} test** patches. Rejected: nodata/sea, more than
{m['params']['max_flat_fraction']:.0%} of pixels at the patch minimum, relief under the threshold below.
Training maps are redrawn the way people draw on the fly (`terrasketch/data/augment.py`).

| source | package | sha256 | resolution | min relief |
|---|---|---|---|---|
{sources}

## Training
Config `{cfg['name']}` (`src/terrasketch/configs/{cfg['name']}.json`), seed {cfg['seed']}:

{stages}
{texture_line}
Total {sum(hours.values()):.2f} h on a 2-core CPU (sum of epoch times, validation included){teacher_hours}.

## The exported epochs (per pixel; `val_` on {val_note})
| stage | quantity | value |
|---|---|---|
{losses}

Every epoch's losses are in `{'`, `'.join(f'{s}_log.csv' for s in kind.stages)}` beside this card.

## Held-out results
{_results(a.results)}

## Reproduce
```bash
terrasketch data build
terrasketch train {cfg['name']}{seed_step} -o runs/{cfg['name']}          # --resume after an interruption
python scripts/ship_model.py runs/{cfg['name']} --name {a.name}{keep_step}
terrasketch evaluate --model src/terrasketch/weights/{a.name} -o {a.results or 'results/rows/' + a.name} --handdrawn
```

## Known limits
- Trained mostly on ~1 km GLOBE terrain (plus ~30 m SRTM of one tile): the learned shapes are
  those of large mountain ranges. Heights come out normalised 0..1 and are scaled to metres by
  the user's elevation range (default relief {info['dem']['typical_relief_m']:.0f} m, pixel
  {info['dem']['typical_pixel_size_m']:.0f} m: the training data's medians).
- A CPU budget: the paper's model is 256 px at full width (`paper-256`, for a GPU).
- Which of the project's targets this model meets, checked figure by figure against the held-out
  results: `docs/results.md`.
"""
    (dest / "MODEL_CARD.md").write_text(card)
    for s in kind.stages:
        shutil.copy(log_dir[s] / f"{s}_log.csv", dest / f"{s}_log.csv")
    if other is not None:
        shutil.rmtree(scratch)
    print(f"shipped {a.run / 'model'} -> {dest} ({size_mb:.1f} MB)")


if __name__ == "__main__":
    main()

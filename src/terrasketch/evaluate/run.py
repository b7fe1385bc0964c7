"""Evaluating one model on a dataset split: per-patch metrics, summaries, and the latent studies.

``evaluate_model`` generates every patch of the split from its map (z = mu) and scores it
against the true DEM with :func:`terrasketch.evaluate.metrics.patch_metrics`; for models
that reconstruct the map (stage 1), the reconstruction is scored against the input too
(:func:`terrasketch.evaluate.metrics.reconstruction_scores`, prefixed ``s1_``).
``variant_study`` measures diversity (mean pairwise RMSE among n variants, in 0..1 heights)
against fidelity (their sketch F1 and band agreement) for a few temperatures;
``interpolation_study`` measures how evenly the terrain changes along g, how well the
endpoints match ``generate``, and how many decoded strokes survive half-way.
"""

from __future__ import annotations

import csv
import io
import itertools
from pathlib import Path

import numpy as np
from tqdm import tqdm

from terrasketch.atomic import write_bytes, write_json
from terrasketch.data.store import DatasetStore
from terrasketch.errors import TerrasketchError
from terrasketch.evaluate.metrics import (
    band_agreement,
    minmax01,
    patch_metrics,
    reconstruction_scores,
    roughness,
    sketch_fidelity,
    stroke_obedience,
    summarise,
    summarise_table,
)
from terrasketch.pipeline import evenness
from terrasketch.sketch.encoding import RIDGE, VALLEY


def patch_pixel_size(rec: dict, given: bool = True) -> float | None:
    """The ground metres per pixel a patch's terrain is made for: the mean of its sides, as a
    user gives the app one number (None when the record has none, or not ``given``: the
    model's typical size, the map alone)."""
    px = rec.get("pixel_size_m")
    return float(np.mean(px)) if given and px else None


def evaluate_model(pipe, dataset: str | Path, split: str = "test", sources: list[str] | None = None,
                   limit: int | None = None, batch: int = 32, progress: bool = True,
                   pixel_sizes: bool = True) -> list[dict]:
    """One row of metrics per patch (plus its source, window and elevation range). Each
    terrain is made for its patch's ground pixel size (``pixel_sizes=False``: for the model's
    typical one)."""
    store = DatasetStore(dataset)
    if store.size != pipe.size:
        raise TerrasketchError(f"{dataset} holds {store.size} px patches; the model works at {pipe.size} px")
    recs = [r for r in store.records(split) if sources is None or r["source"] in sources]
    if limit:
        recs = recs[:limit]
    if not recs:
        raise TerrasketchError(f"{dataset} has no {split} patches" + (f" from {', '.join(sources)}" if sources else ""))
    bands = int(store.manifest["params"].get("bands", 4))
    rows = []
    with tqdm(total=len(recs), desc=f"evaluating {split}", unit="patch", disable=not progress) as bar:
        for k in range(0, len(recs), batch):
            chunk = recs[k:k + batch]
            pairs = [store.pair(r) for r in chunk]
            heights, recons = pipe.heights([m for m, _ in pairs], reconstructions=True,
                                           pixel_sizes=[patch_pixel_size(r, pixel_sizes) for r in chunk])
            for rec, (topo, true_m), pred, recon in zip(chunk, pairs, heights, recons):
                px = tuple(rec["pixel_size_m"]) if rec.get("pixel_size_m") else (1.0, 1.0)
                row = dict(source=rec["source"], shard=rec["shard"], index=rec["index"],
                           window=" ".join(map(str, rec["window"])),
                           elevation_min=rec["elevation_min"], elevation_max=rec["elevation_max"])
                row.update(patch_metrics(pred, true_m, topo, px, bands=bands))
                # the real terrain under the same rules: what obedience and roughness should be
                row.update({f"real_{k}": v for k, v in stroke_obedience(true_m, topo, bands).items()
                            if "_share_" in k})
                row["real_roughness"] = roughness(true_m)
                if recon is not None:
                    row.update({f"s1_{k}": v for k, v in reconstruction_scores(recon, topo, bands).items()})
                rows.append(row)
                bar.update(1)
    return rows


def variant_study(pipe, dataset, split: str = "test", temperatures=(0.5, 1.0, 1.5),
                  n: int = 6, maps: int = 48, seed: int = 0, pixel_sizes: bool = True) -> list[dict]:
    """Per temperature: diversity (mean pairwise RMSE of the ``n`` variants of a map, 0..1
    heights) and each variant's sketch F1 and band agreement, over ``maps`` maps of the split
    drawn at random (48; with 12, as before, the intervals spanned the targets)."""
    store = DatasetStore(dataset)
    recs = store.records(split)
    pick = np.random.default_rng(seed).choice(len(recs), size=min(maps, len(recs)), replace=False)
    out = []
    for t in temperatures:
        div, f1, band = [], [], []
        for j, i in enumerate(sorted(pick)):
            topo, _ = store.pair(recs[i])
            vs = pipe.variants(topo, n, temperature=t, seed=seed + 100 * j,
                               pixel_size=patch_pixel_size(recs[i], pixel_sizes))
            hs = [minmax01(v.height) for v in vs]
            div.append(np.mean([np.sqrt(np.mean((a - b) ** 2)) for a, b in itertools.combinations(hs, 2)]))
            f1.append(np.mean([sketch_fidelity(h, topo)["f1"] for h in hs]))
            band.append(np.mean([band_agreement(h, topo) for h in hs]))
        out.append(dict(temperature=t, variants=n, diversity_rmse01=summarise(div), sketch_f1=summarise(f1),
                        band_agreement=summarise(band)))
    return out


def _strokes(result) -> int:
    rec = result.reconstruction
    return int(((rec[..., RIDGE] > 127) | (rec[..., VALLEY] > 127)).sum()) if rec is not None else -1


def interpolation_study(pipe, dataset, split: str = "test", pairs: int = 8, steps: int = 11,
                        seed: int = 0, pixel_sizes: bool = True) -> dict:
    """Per pair: the RMSE (0..1 heights) between consecutive frames along g; evenness is the
    largest step over the mean step (1 = perfectly even), at uniform g
    (``max_over_mean_step``) and at the weights the app and the CLI use, spaced for even
    change (``max_over_mean_step_even``, :meth:`~terrasketch.TerrainPipeline.even_gammas`);
    the endpoint error is the largest difference between the g=1 / g=0 frames and
    ``generate`` of A / B; the stroke ratio is the decoded stroke pixels (> 0.5) half-way over
    the endpoints' mean (models that decode a map only)."""
    store = DatasetStore(dataset)
    recs = store.records(split)
    rng = np.random.default_rng(seed)
    gammas = np.linspace(1.0, 0.0, steps)
    ratios, even, endpoint, strokes = [], [], [], []
    for _ in range(pairs):
        i, j = rng.choice(len(recs), size=2, replace=False)
        a, _ = store.pair(recs[i])
        b, _ = store.pair(recs[j])
        px = patch_pixel_size(recs[i], pixel_sizes)   # A's: the frames are at A's size
        res = pipe.interpolate(a, b, list(gammas) + [0.5], pixel_size=px)
        frames = [f.height for f in res[:-1]]
        ratios.append(evenness(frames))
        even.append(evenness([f.height for f in pipe.interpolate(a, b, pipe.even_gammas(a, b, steps, pixel_size=px),
                                                                 pixel_size=px)]))
        ea = np.abs(frames[0] - pipe.generate(a, pixel_size=px).height).max()
        eb = np.abs(frames[-1] - pipe.generate(b, pixel_size=px).height).max()
        endpoint.append(max(ea, eb))
        ends = (_strokes(res[0]) + _strokes(res[-2])) / 2
        if ends > 0:
            strokes.append(_strokes(res[-1]) / ends)
    out = dict(steps=steps, pairs=pairs, max_over_mean_step=summarise(ratios),
               max_over_mean_step_even=summarise(even), endpoint_max_abs_error=float(max(endpoint)))
    if strokes:
        out["midway_stroke_ratio"] = summarise(strokes)
    return out


def write_rows(path: Path, rows: list[dict]) -> None:
    """Dict rows as a CSV file, atomically (the columns are the first row's keys)."""
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
    write_bytes(path, buf.getvalue().encode())


def read_rows(path: Path) -> list[dict]:
    """The rows of a CSV written by :func:`write_rows`, numbers as floats (empty cells: NaN)."""
    def value(v: str):
        try:
            return float(v) if v != "" else float("nan")
        except ValueError:
            return v
    with open(path, newline="") as f:
        return [{k: value(v) for k, v in r.items()} for r in csv.DictReader(f)]


def stage1_summary(rows: list[dict], bands: int) -> dict | None:
    """Stage-1 reconstruction pooled over patches: pixel accuracy overall and per band."""
    if not rows or "s1_band_0_pixels" not in rows[0]:
        return None
    pixels = [sum(r[f"s1_band_{k}_pixels"] for r in rows) for k in range(bands)]
    correct = [sum(r[f"s1_band_{k}_correct"] for r in rows) for k in range(bands)]
    return {"band_accuracy": sum(correct) / max(sum(pixels), 1),
            "per_band_accuracy": [c / p if p else None for c, p in zip(correct, pixels)],
            "band_pixels": pixels}


def evaluate_to(out: str | Path, pipe, dataset, split: str = "test", studies: bool = True,
                progress: bool = True, limit: int | None = None, handdrawn: bool = False,
                pixel_sizes: bool = True) -> dict:
    """``patches.csv`` and ``summary.json`` (+ the latent studies, + the hand-drawn
    protocol's ``handdrawn.json`` and ``handdrawn.png``) in ``out``; each terrain made for its
    patch's ground pixel size (``pixel_sizes=False``: the model's typical one)."""
    out = Path(out)
    rows = evaluate_model(pipe, dataset, split, limit=limit, progress=progress, pixel_sizes=pixel_sizes)
    write_rows(out / "patches.csv", rows)
    summary = {"model": pipe.folder.name if pipe.folder else pipe.kind, "kind": pipe.kind, "split": split,
               "patches": len(rows), "pixel_sizes": "each patch's" if pixel_sizes else "the model's typical",
               "metrics": summarise_table(rows)}
    s1 = stage1_summary(rows, pipe.bands)
    if s1:
        summary["stage1"] = s1
    by_source = {}
    for src in sorted({r["source"] for r in rows}):
        by_source[src] = summarise_table([r for r in rows if r["source"] == src])
    summary["by_source"] = by_source
    if studies and pipe.latent:  # a latent space to sample and walk
        summary["variants"] = variant_study(pipe, dataset, split, pixel_sizes=pixel_sizes)
        summary["interpolation"] = interpolation_study(pipe, dataset, split, pixel_sizes=pixel_sizes)
    if handdrawn:
        from terrasketch.evaluate.handdrawn import evaluate_handdrawn, protocol_picture
        hd = evaluate_handdrawn(pipe, dataset, split, limit=limit, progress=progress, pixel_sizes=pixel_sizes)
        write_json(out / "handdrawn.json", hd)
        protocol_picture(pipe, dataset, out / "handdrawn.png", split)
        summary["handdrawn"] = {c: {k: v["mean"] for k, v in t.items()} for c, t in hd["cases"].items()}
        summary["single_strokes"] = hd["single_strokes"]
    write_json(out / "summary.json", summary)
    return summary

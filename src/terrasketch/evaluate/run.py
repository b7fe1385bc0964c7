"""Evaluating one model on a dataset split: per-patch metrics, summaries, and the latent studies.

``evaluate_model`` generates every patch of the split from its map (z = mu) and scores it
against the true DEM with :func:`terrasketch.evaluate.metrics.patch_metrics`.
``variant_study`` measures diversity (mean pairwise RMSE among n variants, in 0..1 heights)
against fidelity (their sketch F1) for a few temperatures; ``interpolation_study`` measures
how evenly the terrain changes along g and how well the endpoints match decode(mu).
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
from terrasketch.evaluate.metrics import (minmax01, patch_metrics, sketch_fidelity, summarise,
                                          summarise_table)


def evaluate_model(pipe, dataset: str | Path, split: str = "test", sources: list[str] | None = None,
                   limit: int | None = None, batch: int = 32, progress: bool = True) -> list[dict]:
    """One row of metrics per patch (plus its source, window and elevation range)."""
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
            heights = pipe.heights([m for m, _ in pairs])
            for rec, (topo, true_m), pred in zip(chunk, pairs, heights):
                px = tuple(rec["pixel_size_m"]) if rec.get("pixel_size_m") else (1.0, 1.0)
                row = dict(source=rec["source"], shard=rec["shard"], index=rec["index"],
                           window=" ".join(map(str, rec["window"])),
                           elevation_min=rec["elevation_min"], elevation_max=rec["elevation_max"])
                row.update(patch_metrics(pred, true_m, topo, px, bands=bands))
                rows.append(row)
                bar.update(1)
    return rows


def variant_study(pipe, dataset, split: str = "test", temperatures=(0.0, 0.5, 1.0, 1.5, 2.0),
                  n: int = 4, maps: int = 12, seed: int = 0) -> list[dict]:
    store = DatasetStore(dataset)
    recs = store.records(split)
    pick = np.random.default_rng(seed).choice(len(recs), size=min(maps, len(recs)), replace=False)
    out = []
    for t in temperatures:
        div, f1 = [], []
        for j, i in enumerate(sorted(pick)):
            topo, _ = store.pair(recs[i])
            vs = pipe.variants(topo, n, temperature=t, seed=seed + j)
            hs = [minmax01(v.height) for v in vs]
            div.append(np.mean([np.sqrt(np.mean((a - b) ** 2)) for a, b in itertools.combinations(hs, 2)]))
            f1.append(np.mean([sketch_fidelity(h, topo)["f1"] for h in hs]))
        out.append(dict(temperature=t, diversity_rmse01=summarise(div), sketch_f1=summarise(f1)))
    return out


def interpolation_study(pipe, dataset, split: str = "test", pairs: int = 8, steps: int = 11,
                        seed: int = 0) -> dict:
    """Per pair: the RMSE (0..1 heights) between consecutive frames along g; evenness is the
    largest step over the mean step (1 = perfectly even), and the endpoint error is the
    largest difference between the g=1 / g=0 frames and decode(mu) of A / B."""
    store = DatasetStore(dataset)
    recs = store.records(split)
    rng = np.random.default_rng(seed)
    gammas = np.linspace(1.0, 0.0, steps)
    ratios, endpoint = [], []
    for _ in range(pairs):
        i, j = rng.choice(len(recs), size=2, replace=False)
        a, _ = store.pair(recs[i])
        b, _ = store.pair(recs[j])
        frames = [f.height for f in pipe.interpolate(a, b, gammas)]
        stepsz = [np.sqrt(np.mean((x - y) ** 2)) for x, y in zip(frames, frames[1:])]
        ratios.append(max(stepsz) / max(np.mean(stepsz), 1e-12))
        ea = np.abs(frames[0] - pipe.generate(a).height).max()
        eb = np.abs(frames[-1] - pipe.generate(b).height).max()
        endpoint.append(max(ea, eb))
    return dict(steps=steps, pairs=pairs, max_over_mean_step=summarise(ratios),
                endpoint_max_abs_error=float(max(endpoint)))


def write_rows(path: Path, rows: list[dict]) -> None:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
    write_bytes(path, buf.getvalue().encode())


def evaluate_to(out: str | Path, pipe, dataset, split: str = "test", studies: bool = True,
                progress: bool = True, limit: int | None = None) -> dict:
    """``patches.csv`` and ``summary.json`` (+ the latent studies) in ``out``."""
    out = Path(out)
    rows = evaluate_model(pipe, dataset, split, limit=limit, progress=progress)
    write_rows(out / "patches.csv", rows)
    summary = {"model": pipe.folder.name if pipe.folder else None, "kind": pipe.kind, "split": split, "patches": len(rows),
               "metrics": summarise_table(rows)}
    by_source = {}
    for src in sorted({r["source"] for r in rows}):
        by_source[src] = summarise_table([r for r in rows if r["source"] == src])
    summary["by_source"] = by_source
    if studies and pipe.latent:  # a latent space to sample and walk
        summary["variants"] = variant_study(pipe, dataset, split)
        summary["interpolation"] = interpolation_study(pipe, dataset, split)
    write_json(out / "summary.json", summary)
    return summary

"""Copy a finished training run's model folder into the package and write its model card.

    python scripts/ship_model.py runs/cpu-128 [--name cpu-128]

The card's figures are read from the run (its config, logs and dataset manifest), never typed.
"""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

from terrasketch.data.store import DatasetStore

PKG = Path(__file__).resolve().parents[1] / "src" / "terrasketch" / "weights"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("run", type=Path)
    ap.add_argument("--name", default="cpu-128")
    a = ap.parse_args()
    cfg = json.loads((a.run / "config.json").read_text())
    info = json.loads((a.run / "model" / "pipeline.json").read_text())
    import csv
    logs = {s: list(csv.DictReader(open(a.run / f"{s}_log.csv"))) for s in ("vae", "gan")}
    from terrasketch.train.loop import resolve_dataset
    store = DatasetStore(resolve_dataset(cfg["dataset"], cfg["image_size"]))
    m = store.manifest
    dest = PKG / a.name
    if dest.exists():
        shutil.rmtree(dest)
    shutil.copytree(a.run / "model", dest)
    # record the dataset by its name, never by this machine's path to it
    for meta in dest.rglob("*.json"):
        text = meta.read_text().replace(json.dumps(str(store.root))[1:-1], cfg["dataset"])
        meta.write_text(text)
    size_mb = sum(f.stat().st_size for f in dest.rglob("*") if f.is_file()) / 1e6
    hours = sum(float(r["seconds"]) for rows in logs.values() for r in rows) / 3600
    v, g = logs["vae"][-1], logs["gan"][-1]
    f = lambda x: f"{float(x):.4f}"
    sources = "\n".join(f"| `{s['name']}` | {s.get('package', s.get('file'))} | `{s['sha256'][:16]}...` | "
                        f"{s.get('resolution', '')} | {s.get('min_relief')} m |" for s in m["sources"])
    card = f"""# Model card: `{a.name}`

The model `TerrainPipeline.from_pretrained()` loads. Stage 1 `TopoVAE` (width {cfg['vae']['width']},
latent {cfg['vae']['latent_dim']}), stage 2 pix2pix `UNetGenerator` (width {cfg['gan']['width']}) trained
against a `PatchDiscriminator` (width {cfg['gan']['d_width']}, not shipped), at {cfg['image_size']} px.
Folder size {size_mb:.1f} MB.

## Data
The default dataset (`terrasketch data build`): {m['params']['size']} px patches, stride
{m['params']['stride']}, split by spatial blocks of {m['params']['block_patches']} patches with a
{m['params']['buffer']} px buffer: **{m['counts']['train']} train, {m['counts']['val']} val,
{m['counts']['test']} test** patches. Rejected: nodata/sea, more than
{m['params']['max_flat_fraction']:.0%} of pixels at the patch minimum, relief under the threshold below.

| source | package | sha256 | resolution | min relief |
|---|---|---|---|---|
{sources}

## Training
Config `{cfg['name']}` (`src/terrasketch/configs/{cfg['name']}.json`): VAE {len(logs['vae'])} epochs
(Adam lr {cfg['vae']['lr']}, x{cfg['vae']['lr_decay']} per epoch, batch {cfg['vae']['batch_size']},
alpha {cfg['vae']['alpha']}, gamma {cfg['vae']['gamma']}); cGAN {len(logs['gan'])} epochs on the frozen
VAE's decode(mu) (Adam lr {cfg['gan']['lr']}, betas ({cfg['gan']['beta1']}, {cfg['gan']['beta2']}),
batch {cfg['gan']['batch_size']}, lambda_L1 {cfg['gan']['l1_weight']}, adversarial weight
{cfg['gan']['adv_weight']}, the adversarial term training the generator). Seed {cfg['seed']}.
Wall time {hours:.2f} h on a 2-core CPU (sum of epoch times, validation included; the machine
was shared with other work part of the time).

## Final losses (per pixel, last epoch)
| | train | val |
|---|---|---|
| VAE total | {f(v['total'])} | {f(v['val_total'])} |
| VAE BCE bands (G) | {f(v['bce_g'])} | {f(v['val_bce_g'])} |
| VAE BCE ridges (R) | {f(v['bce_r'])} | {f(v['val_bce_r'])} |
| VAE BCE valleys (B) | {f(v['bce_b'])} | {f(v['val_bce_b'])} |
| VAE KL | {f(v['kl'])} | {f(v['val_kl'])} |
| generator L1 (on -1..1) | {f(g['g_l1'])} | |
| generator adversarial BCE | {f(g['g_adv'])} | |
| discriminator BCE | {f(g['d_loss'])} | |
| DEM L1, 0..1 heights | | {f(g['val_l1'])} |
| DEM RMSE, 0..1 heights | | {f(g['val_rmse'])} |

Validation uses z = mu and the generator in eval mode, on the first {cfg['val_batches']} batches of 16
val patches. Every epoch's losses are in the run's `vae_log.csv` / `gan_log.csv`, copied beside this card.

## Reproduce
```bash
terrasketch data build
terrasketch train cpu-128 -o runs/cpu-128
python scripts/ship_model.py runs/cpu-128
```

## Known limits
- Trained mostly on ~1 km GLOBE terrain (plus ~30 m SRTM of one tile): the learned shapes are
  those of large mountain ranges; heights come out normalised 0..1 and are scaled to metres by
  the user's elevation range (default relief {info['dem']['typical_relief_m']:.0f} m, pixel
  {info['dem']['typical_pixel_size_m']:.0f} m: the training data's medians).
- Quarter width and 128 px, a CPU budget: the paper's model is 256 px at full width (`paper-256`).
"""
    (dest / "MODEL_CARD.md").write_text(card)
    for s in ("vae", "gan"):
        shutil.copy(a.run / f"{s}_log.csv", dest / f"{s}_log.csv")
    print(f"shipped {a.run / 'model'} -> {dest} ({size_mb:.1f} MB)")


if __name__ == "__main__":
    main()

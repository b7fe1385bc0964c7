"""How strong the default model's texture should be at each ground pixel size: roughness,
RMSE and sketch F1 of real held-out maps made at several texture strengths, by source
(docs/results.md, twenty-fifth session).

    python scripts/pixel_texture_probe.py [--model FOLDER] [--strengths 1 0.5 0.25 0] [--every 3]
                                    [--extra NAME=DATASET ...] [--picture PNG] [--drawn PNG]
                                    [--smooths 0 0.5 0.55 0.6]

Sets: the validation split's GLOBE patches (every ``--every``-th) and its SRTM patches, and
any ``--extra`` dataset's training split (e.g. the Jacksboro DEM, a source the model never
saw: ``terrasketch data build jacksboro -o jb --stride 32 --val 0 --test 0``, then
``--extra jacksboro=jb``). A strength s is asked for as the pixel size at which the model's
rule (``texture_by_pixel_size``) gives it, so every terrain is made by the public
``TerrainPipeline.heights``. The test split is not read: the rule is chosen here. (A rule
that smooths, ``smooth_px`` > 0, as the shipped one since the twenty-sixth session, keeps the
noise and smooths by ``smooth_px * (1 - s)`` px at strength s.)
``--picture``: zoomed hillshades (the same vertical scale across a row) of two validation
SRTM maps and two GLOBE maps made at each strength, beside their real terrain. ``--drawn``:
three drawn maps, made at the typical pixel size and at 30 m (and, for a rule that smooths,
at 30 m with the noise faded instead), hillshaded: what the texture hides.
"""

from __future__ import annotations

import argparse

import numpy as np

from terrasketch.data.store import DatasetStore
from terrasketch.evaluate.metrics import minmax01, roughness, sketch_fidelity
from terrasketch.pipeline import TerrainPipeline
from terrasketch.render import grid, hillshade, save_png
from terrasketch.train.loop import resolve_dataset


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", default=None, help="model folder (default: the shipped model)")
    ap.add_argument("--strengths", type=float, nargs="+", default=[1.0, 0.5, 0.25, 0.0])
    ap.add_argument("--every", type=int, default=3, help="every n-th validation GLOBE patch")
    ap.add_argument("--extra", nargs="*", default=[], metavar="NAME=DATASET")
    ap.add_argument("--picture", default=None, metavar="PNG")
    ap.add_argument("--drawn", default=None, metavar="PNG")
    ap.add_argument("--smooths", type=float, nargs="*", default=[], metavar="SIGMA",
                    help="also score each set, every patch made for its own pixel size, under the model's rule "
                         "with these smooth_px (0: the noise faded instead of the terrain smoothed)")
    a = ap.parse_args()
    pipe = TerrainPipeline.from_pretrained(a.model)
    rule = pipe.runtime.texture_rule
    if rule is None:
        raise SystemExit("this model's folder has no texture_by_pixel_size rule to probe")
    store = DatasetStore(resolve_dataset("default", pipe.size))
    val = store.records("val")
    sets = {"GLOBE val": (store, [r for r in val if r["source"] == "globe"][::a.every]),
            "SRTM val": (store, [r for r in val if r["source"] != "globe"])}
    for spec in a.extra:
        name, _, path = spec.partition("=")
        extra = DatasetStore(path)
        sets[name] = (extra, extra.records("train"))
    print("| set (patches, median pixel m) | strength | roughness (real) | ratio | RMSE 0..255 | sketch F1 |")
    print("|---|---|---|---|---|---|")
    for name, (st, recs) in sets.items():
        pairs = [st.pair(r) for r in recs]
        px = np.median([np.mean(r["pixel_size_m"]) for r in recs])
        real = np.mean([roughness(t) for _, t in pairs])
        for s in a.strengths:
            # the pixel size at which the rule gives strength s (log-linear between its ends)
            size = rule.none_at_m * (rule.full_at_m / rule.none_at_m) ** s
            assert abs(rule.strength(size) - s) < 1e-9
            hs = pipe.heights([m for m, _ in pairs], pixel_sizes=[size] * len(pairs))
            rough = np.mean([roughness(h) for h in hs])
            rmse = np.mean([255 * np.sqrt(np.mean((h - minmax01(t)) ** 2)) for h, (_, t) in zip(hs, pairs)])
            f1 = np.mean([sketch_fidelity(h, m)["f1"] for h, (m, _) in zip(hs, pairs)])
            print(f"| {name} ({len(recs)}, {px:.0f}) | {s:g} | {rough:.4f} ({real:.4f}) | {rough / real:.2f} | "
                  f"{rmse:.2f} | {f1:.3f} |", flush=True)
    if a.smooths:
        smooth_table(pipe, rule, sets, a.smooths)
    if a.drawn:
        drawn_picture(pipe, a.drawn)
    if a.picture:
        picture(pipe, rule, [sets["SRTM val"][1][i] for i in (5, 30)] + [sets["GLOBE val"][1][i] for i in (3, 20)],
                store, a.strengths, a.picture)


def smooth_table(pipe, rule, sets, sigmas) -> None:
    """Every metric ``evaluate`` reports that the rule moves, per set and smoothing sigma, each
    patch made for its own pixel size (as ``terrasketch evaluate`` makes it)."""
    import dataclasses

    from terrasketch.evaluate.metrics import patch_metrics
    keys = ("rmse_255", "sketch_f1", "band_agreement", "slope_err_deg", "roughness")
    print("\n| set (patches, median pixel m) | smooth_px | RMSE 0..255 | sketch F1 | band agreement | "
          "slope error, degrees | roughness (real) |")
    print("|---|---|---|---|---|---|---|")
    try:
        for name, (st, recs) in sets.items():
            pairs = [st.pair(r) for r in recs]
            own = [float(np.mean(r["pixel_size_m"])) for r in recs]
            real = np.mean([roughness(t) for _, t in pairs])
            for sigma in sigmas:
                pipe.runtime.texture_rule = dataclasses.replace(rule, smooth_px=sigma)
                hs = pipe.heights([m for m, _ in pairs], pixel_sizes=own)
                rows = [patch_metrics(h, t, m, tuple(r["pixel_size_m"])) for h, (m, t), r in zip(hs, pairs, recs)]
                v = {k: np.mean([row[k] for row in rows]) for k in keys}
                print(f"| {name} ({len(recs)}, {np.median(own):.0f}) | {sigma:g} | {v['rmse_255']:.3f} | "
                      f"{v['sketch_f1']:.3f} | {v['band_agreement']:.3f} | {v['slope_err_deg']:.3f} | "
                      f"{v['roughness']:.4f} ({real:.4f}) |", flush=True)
    finally:
        pipe.runtime.texture_rule = rule


def drawn_picture(pipe, path) -> None:
    """Three drawn maps (nested bands; a hill with a ridge across it; a valley on a plain),
    256 px, at the typical pixel size and at 30 m, their middle 128 px hillshaded and enlarged
    2x. For a rule that smooths, a third column: the same at 30 m with the noise faded
    instead (the rule without its smoothing)."""
    import dataclasses

    from PIL import Image

    from terrasketch.sketch.encoding import encode_map
    n = 256
    yy, xx = np.mgrid[:n, :n]
    angle, radius = np.arctan2(yy - n / 2, xx - n / 2), np.hypot(yy - n / 2, xx - n / 2)
    wobble = 1 + 0.08 * np.sin(3 * angle + 1) + 0.05 * np.sin(5 * angle)
    none = np.zeros((n, n), bool)
    island = np.zeros((n, n), np.int8)
    for k, r in ((1, 110), (2, 70), (3, 30)):
        island[radius <= r * wobble] = k
    hill = np.where(radius <= 60 * wobble, 1, 0).astype(np.int8)
    ridge = (np.abs(yy - n // 2) <= 1) & (np.abs(xx - n // 2) <= 88)
    valley = np.abs(yy - (n / 2 + 40 * np.sin(xx / 40))) <= 1
    valley[:, :30] = valley[:, -30:] = False
    rule = pipe.runtime.texture_rule
    ways = [("typical pixels", None, rule), ("30 m pixels", 30.0, rule)]
    if rule is not None and rule.smooth_px:
        ways.append(("30 m, noise faded instead", 30.0, dataclasses.replace(rule, smooth_px=0.0)))
    cells, labels = [], []
    try:
        for name, m in (("nested bands", encode_map(island, none, none)),
                        ("a hill, a ridge", encode_map(hill, ridge, none)),
                        ("a valley on a plain", encode_map(np.zeros((n, n), np.int8), none, valley))):
            for label, px, way in ways:
                pipe.runtime.texture_rule = way
                h = pipe.generate(m, pixel_size=px).height[64:192, 64:192]
                cells.append(np.asarray(Image.fromarray(hillshade(h)).resize((256, 256), Image.NEAREST)))
                labels.append(f"{name}, {label}")
    finally:
        pipe.runtime.texture_rule = rule
    save_png(path, grid(cells, len(ways), labels))
    print(f"wrote {path}")


def picture(pipe, rule, recs, store, strengths, path) -> None:
    """Per map: its real terrain, then the model's at each strength, hillshaded at the real
    terrain's relief and pixel size, the middle 64 px enlarged 3x."""
    from PIL import Image
    cells, labels = [], []
    for r in recs:
        topo, true_m = store.pair(r)
        px = float(np.mean(r["pixel_size_m"]))
        relief = float(true_m.max() - true_m.min())

        def shade(h01, relief=relief, px=px):
            im = hillshade(h01[32:96, 32:96] * relief, pixel_size=(px, px), vert_exag=2.0)
            return np.asarray(Image.fromarray(im).resize((192, 192), Image.NEAREST))
        cells.append(shade(minmax01(true_m)))
        labels.append(f"real, {r['source']} {px:.0f} m")
        for s in strengths:
            size = rule.none_at_m * (rule.full_at_m / rule.none_at_m) ** s
            cells.append(shade(pipe.heights([topo], pixel_sizes=[size])[0]))
            labels.append(f"texture {s:g} (as at {size:.0f} m)")
    save_png(path, grid(cells, 1 + len(strengths), labels))
    print(f"wrote {path}")


if __name__ == "__main__":
    main()

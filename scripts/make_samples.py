"""Write the app's "start from real terrain" set: held-out *test* patches of a dataset.

    python scripts/make_samples.py [DATASET] [-n 32]

Writes ``src/terrasketch/app/samples.npz``: ``maps`` (N x S x S x 3 uint8, the patches'
topographic maps) and ``meta`` (a JSON string: per patch its source, window, elevation range
and ground pixel size in metres, its centre (lon, lat) and ``place``, the nearest town of
over 1000 people by the offline GeoNames table of ``reverse_geocoder``, for the app's
gallery), drawn from the test split only, so the app never offers terrain the shipped
model was trained on.  Patches are taken from every source in proportion, in a fixed
random order (seeded). Needs ``pip install -e '.[samples]'``.
"""

from __future__ import annotations

import argparse
import io
import json
from pathlib import Path

import numpy as np

from terrasketch.atomic import write_bytes
from terrasketch.data.catalog import cache_dir
from terrasketch.data.store import DatasetStore

OUT = Path(__file__).resolve().parents[1] / "src" / "terrasketch" / "app" / "samples.npz"


def place(centre) -> str | None:
    """"near <town>, <region>, <country code>" for a (lon, lat) centre, or None."""
    if centre is None:
        return None
    try:
        import reverse_geocoder
    except ImportError:
        raise SystemExit("naming the patches needs reverse_geocoder: pip install -e '.[samples]'") from None
    hit = reverse_geocoder.search([(centre[1], centre[0])], mode=1, verbose=False)[0]
    return f"near {hit['name']}, {hit['admin1']}, {hit['cc']}" if hit["admin1"] else f"near {hit['name']}, {hit['cc']}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dataset", nargs="?", default=str(cache_dir() / "datasets" / "default"))
    ap.add_argument("-n", type=int, default=32)
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    store = DatasetStore(a.dataset)
    records = store.records("test")
    rng = np.random.default_rng(a.seed)
    order = rng.permutation(len(records))
    by_source: dict[str, list[dict]] = {}
    for i in order:
        by_source.setdefault(records[i]["source"], []).append(records[i])
    picked = []
    for _src, recs in sorted(by_source.items()):
        k = max(1, round(a.n * len(recs) / len(records)))
        picked += recs[:k]
    picked = picked[: a.n]
    maps = np.stack([store.pair(r)[0] for r in picked])
    meta = [{"source": r["source"], "window": r["window"], "elevation_min_m": r["elevation_min"],
             "elevation_max_m": r["elevation_max"], "pixel_size_m": r["pixel_size_m"],
             "centre": r.get("centre"), "place": place(r.get("centre"))} for r in picked]
    buf = io.BytesIO()
    np.savez_compressed(buf, maps=maps, meta=np.array(json.dumps(meta)))
    write_bytes(OUT, buf.getvalue())
    counts = ", ".join(f"{s}: {sum(m['source'] == s for m in meta)}" for s in sorted(by_source))
    print(f"wrote {OUT}: {len(picked)} test patches ({counts}), {OUT.stat().st_size / 1e3:.0f} kB")


if __name__ == "__main__":
    main()

"""Export speed of every format on a 2048 x 2048 real-terrain DEM.

    python bench/export_speed.py [--side 2048] [--repeats 3]

The DEM is the SRTM test fixture (Mount Tamalpais, 384 px, 10 % sea as nodata) resampled
bilinearly to ``--side`` px, with its ground pixel size scaled to match. For each format it
prints the median over ``--repeats`` runs of :func:`terrasketch.export.encode` (bytes in
memory, what the app serves) and of :func:`terrasketch.export.export_dem` (encode plus the
atomic write, what ``terrasketch export`` does), the output size, and for meshes the
triangle count.

Then meshes bounded by a height error (``max_error``, the hmm mesher through pydelatin) on
real windows without holes (the mesher needs none): SRTM 1" (``srtm-sf``, the largest
hole-free square, 1024 px) and GLOBE 30" (2048 px of the Himalaya), at 1, 5 and 25 m:
the share of the full grid's triangles and the median time of a glb encode.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

from terrasketch import export
from terrasketch.geo import read_dem

FIXTURE = Path(__file__).resolve().parent.parent / "tests" / "fixtures" / "srtm_tamalpais.tif"


def _median_time(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--side", type=int, default=2048)
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    dem = export.resample(read_dem(FIXTURE), a.side, a.side)
    print(f"DEM {a.side}x{a.side} px from {FIXTURE.name}, {100 * (~dem.valid).mean():.1f} % nodata; "
          f"median of {a.repeats}")
    print(f"{'format':8s} {'encode s':>9s} {'export s':>9s} {'MB':>8s} {'triangles':>10s}")
    with tempfile.TemporaryDirectory() as tmp:
        for fmt, suffixes in export.FORMATS.items():
            files = export.encode(dem, fmt)
            size = sum(len(b) for b in files.values()) / 1e6
            out = Path(tmp) / f"terrain{suffixes[0]}"
            t_encode = _median_time(lambda f=fmt: export.encode(dem, f), a.repeats)
            t_export = _median_time(lambda o=out: export.export_dem(dem, o), a.repeats)
            tris = f"{export.triangle_count(dem):,}" if fmt in export.MESHES else ""
            print(f"{fmt:8s} {t_encode:9.2f} {t_export:9.2f} {size:8.1f} {tris:>10s}")
            del files
    print("\nmax-error meshes (glb encode) on real hole-free windows")
    print(f"{'window':24s} {'max err m':>9s} {'triangles':>10s} {'of grid':>8s} {'encode s':>9s}")
    from terrasketch.data.catalog import resolve_dem
    for name, (row, col, side) in (("srtm-sf", (2144, 2400, 1024)), ("globe", (800, 8000, 2048))):
        win = resolve_dem(name).window(row, col, side, side)
        assert win.valid.all()
        for err in (1.0, 5.0, 25.0):
            tris = len(export.tin_mesh(win, err, vertex_attributes=False).faces)
            t = _median_time(lambda w=win, e=err: export.encode(w, "glb", max_error=e), a.repeats)
            print(f"{name + f' {side} px':24s} {err:9.0f} {tris:10,d} {tris / (2 * (side - 1) ** 2):8.1%} {t:9.2f}")


if __name__ == "__main__":
    main()

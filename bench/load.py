"""Loopback load on ``terrasketch serve``: concurrent clients, a fixed number of requests.

    python bench/load.py [--clients 8] [--requests 400] [--rounds 3] [--live-only]

Starts the server (shipped model) on a free port, warms it up, then runs rounds of
``--requests`` requests spread over ``--clients`` concurrent keep-alive clients. The requests
are a mix of what the page sends: live terrain (z = mu), seeded samples, interpolation
blends, 4 variants, GeoTIFF exports, all with real held-out maps. Per round it prints
throughput, p50/p99 latency, the error count (anything but HTTP 200; must be 0) and the
server's resident memory (VmRSS) after the round, which must stay steady from round to round.
``--live-only`` sends only live-terrain requests (z = mu and seeded samples, 128 px), the
traffic the server batches: the case of many people drawing at once.

Every z = mu request sends a map no request sent before (its real map with one more random
ridge or valley stroke, as people drawing do), so the server's memory of recent terrains
(the edit cache) cannot answer from a repeat; ``--repeat-maps`` sends the same maps again
and again instead (how this bench ran before the cache existed).
"""

from __future__ import annotations

import argparse
import http.client
import json
import threading
import time
import urllib.request

import numpy as np
from _server import serving, with_stroke


def rss_mb(pid: int) -> float:
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return float("nan")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--clients", type=int, default=8)
    ap.add_argument("--requests", type=int, default=400)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--live-only", action="store_true", help="only live terrain requests (z = mu, samples)")
    ap.add_argument("--repeat-maps", action="store_true", help="resend the same maps (no fresh stroke per request)")
    a = ap.parse_args()
    with serving() as (url, proc):
        base = url.rstrip("/")
        port = int(base.rsplit(":", 1)[1])
        maps = [json.load(urllib.request.urlopen(f"{base}/api/samples/random?seed={i}"))["map"] for i in range(8)]
        mix = []
        for i, m in enumerate(maps):
            other = maps[(i + 1) % len(maps)]
            mix += [("/api/generate", {"map": m})] * 4
            mix += [("/api/generate", {"map": m, "seed": i, "temperature": 0.8})] * 2
            if a.live_only:
                continue
            mix += [("/api/generate", {"map": m, "map_b": other, "g": 0.3})]
            mix += [("/api/variants", {"map": m, "n": 4, "seed": i})]
            mix += [("/api/export", {"map": m, "format": "geotiff", "max_elevation": 3000, "pixel_size": 30})]
        bodies = [(path, json.dumps(b).encode()) for path, b in mix]
        kinds = {"/api/generate": 0, "/api/variants": 0, "/api/export": 0}
        for p, _ in bodies:
            kinds[p] += 1
        print(f"server pid {proc.pid}; {a.clients} clients; mix per {len(bodies)}: "
              + ", ".join(f"{k} {v}" for k, v in kinds.items()))

        def client(jobs, out):
            conn = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
            for path, body in jobs:
                t0 = time.perf_counter()
                try:
                    conn.request("POST", path, body, {"Content-Type": "application/json"})
                    r = conn.getresponse()
                    r.read()
                    ok = r.status == 200
                except (OSError, http.client.HTTPException):
                    ok = False
                    conn.close()
                    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
                out.append(((time.perf_counter() - t0) * 1e3, ok))
            conn.close()

        rng = np.random.default_rng(0)

        def fresh(path, body):
            """``body`` with one more random stroke on its map, when it asks for z = mu."""
            if a.repeat_maps or path != "/api/generate" or "seed" in body or "map_b" in body:
                return path, json.dumps(body).encode()
            return path, json.dumps(dict(body, map=with_stroke(body["map"], rng))).encode()

        def round_(n):
            jobs = [fresh(*mix[i % len(mix)]) for i in range(n)]   # made before the clock starts
            per = [jobs[c::a.clients] for c in range(a.clients)]
            outs = [[] for _ in range(a.clients)]
            threads = [threading.Thread(target=client, args=(per[c], outs[c])) for c in range(a.clients)]
            t0 = time.perf_counter()
            for t in threads:
                t.start()
            for t in threads:
                t.join()
            wall = time.perf_counter() - t0
            res = [x for o in outs for x in o]
            lat = np.array([x[0] for x in res])
            return wall, lat, sum(not x[1] for x in res)

        round_(len(bodies))   # warm-up: every request kind once per client
        print(f"server RSS after warm-up: {rss_mb(proc.pid):.0f} MB")
        print(f"{'round':>5} {'requests':>8} {'req/s':>7} {'p50 ms':>7} {'p99 ms':>7} {'errors':>6} {'RSS MB':>7}")
        for k in range(1, a.rounds + 1):
            wall, lat, errors = round_(a.requests)
            print(f"{k:>5} {len(lat):>8} {len(lat) / wall:>7.1f} {np.percentile(lat, 50):>7.1f} "
                  f"{np.percentile(lat, 99):>7.1f} {errors:>6} {rss_mb(proc.pid):>7.0f}")


if __name__ == "__main__":
    main()

"""Round trip of the app at the model's size: a stroke on the canvas -> the new terrain drawn.

    python bench/app_roundtrip.py [--strokes 40] [--requests 50]

Starts ``terrasketch serve`` (the shipped model) on a free loopback port, then measures:

* HTTP: POST /api/generate with a real held-out map, from Python (server + transport);
* browser: Debian's chromium (headless, Playwright) draws strokes on the canvas with the
  mouse; the page records, per stroke, the round trip of its request (map encoded as PNG,
  sent, heights decoded, 2D hillshade and 3D mesh updated) and the time from the end of the
  stroke to the terrain on screen (this adds the 40 ms debounce).

Prints medians and 90th percentiles.  The target is a round trip of at most 150 ms.
"""

from __future__ import annotations

import argparse
import json
import time
import urllib.request

import numpy as np

from _server import serving

ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--no-first-run"]


def stats(xs) -> str:
    xs = np.asarray(xs)
    return f"median {np.median(xs):6.1f} ms   p90 {np.percentile(xs, 90):6.1f} ms   (n={len(xs)})"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--strokes", type=int, default=40)
    ap.add_argument("--requests", type=int, default=50)
    a = ap.parse_args()
    with serving() as (url, _):
        sample = json.load(urllib.request.urlopen(url + "api/samples/random?seed=0"))
        body = json.dumps({"map": sample["map"]}).encode()
        times, server = [], []
        for i in range(a.requests + 5):
            req = urllib.request.Request(url + "api/generate", body, {"Content-Type": "application/json"})
            t0 = time.perf_counter()
            r = json.load(urllib.request.urlopen(req))
            dt = (time.perf_counter() - t0) * 1e3
            if i >= 5:  # warm-up
                times.append(dt)
                server.append(r["ms"])
        print(f"HTTP /api/generate, 128 px, Python client:   {stats(times)}")
        print(f"  of which the model (server-side):          {stats(server)}")

        from playwright.sync_api import sync_playwright
        with sync_playwright() as p:
            b = p.chromium.launch(executable_path="/usr/bin/chromium", args=ARGS)
            page = b.new_page(viewport={"width": 1280, "height": 800})
            page.goto(url)
            page.wait_for_function("window.terrasketch && window.terrasketch.generation >= 1", timeout=30000)
            page.evaluate("window.terrasketch.timings.length = 0")
            box = page.locator("#map").bounding_box()
            rng = np.random.default_rng(0)
            for k in range(a.strokes):
                page.keyboard.press(["1", "2", "3", "4", "r", "v"][k % 6])
                n = page.evaluate("window.terrasketch.generation")
                x0, y0, x1, y1 = rng.uniform(0.1, 0.9, 4) * box["width"]
                page.mouse.move(box["x"] + x0, box["y"] + y0)
                page.mouse.down()
                for t in np.linspace(0, 1, 10)[1:]:
                    page.mouse.move(box["x"] + x0 + (x1 - x0) * t, box["y"] + y0 + (y1 - y0) * t)
                page.mouse.up()
                page.wait_for_function(f"window.terrasketch.generation > {n}", timeout=30000)
                time.sleep(0.05)
            rt = page.evaluate("window.terrasketch.timings")
            e2t = page.evaluate("window.terrasketch.editToTerrain")
            b.close()
        print(f"browser: request round trip (encode, send, draw 2D+3D): {stats(rt)}")
        print(f"browser: end of stroke -> terrain drawn (incl. 40 ms debounce): {stats(e2t)}")


if __name__ == "__main__":
    main()

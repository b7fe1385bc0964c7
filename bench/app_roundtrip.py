"""Round trip of the app: a stroke on the canvas -> the new terrain drawn, at several canvas sizes.

    python bench/app_roundtrip.py [--sizes 128 1024 2048] [--strokes 30] [--requests 50] [--model FOLDER]

Starts ``terrasketch serve`` (the shipped model) on a free loopback port, then measures:

* HTTP: POST /api/generate with a real held-out map at 128 px and one fresh random stroke per
  request, from Python (server + transport);
* browser, per canvas size: Debian's chromium (headless, Playwright, 1280x800) draws
  ``--strokes`` strokes with the mouse (on canvases over 256 px a third of them, at least 12:
  each takes seconds there); the page records the time from pointerup to the new terrain drawn (2D
  hillshade and 3D mesh updated), the request's round trip, and the time each pointer move
  takes to paint and redraw the canvas (the pen's lag); the round trip split into the map's
  encoding (the box of it the stroke changed, where that is under half the canvas), the
  wait for the server (and of it, the server's model call), decoding the heights (raw
  float32 now: nothing left to decode but a box's paste) and drawing them (2D and 3D).

Prints medians and 90th percentiles. Targets (issue 11): pointerup -> terrain <= 60 ms at
128 px, <= 400 ms at 1024 px, <= 1.5 s at 2048 px; a pointer move <= 4 ms at 2048 px.
"""

from __future__ import annotations

import argparse
import json
import time
import urllib.request

import numpy as np
from _server import serving, with_stroke

ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--no-first-run"]


def stats(xs) -> str:
    xs = np.asarray(xs)
    return f"median {np.median(xs):7.1f} ms   p90 {np.percentile(xs, 90):7.1f} ms   (n={len(xs)})"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[128, 1024, 2048])
    ap.add_argument("--strokes", type=int, default=30)
    ap.add_argument("--requests", type=int, default=50)
    ap.add_argument("--model", default=None, help="model folder to serve (default: the shipped model)")
    a = ap.parse_args()
    with serving(model=a.model) as (url, _):
        sample = json.load(urllib.request.urlopen(url + "api/samples/random?seed=0"))
        rng = np.random.default_rng(0)
        # each request a map not sent before (one more random stroke): the server's edit
        # cache would answer an exact repeat without running the model
        bodies = [json.dumps({"map": with_stroke(sample["map"], rng)}).encode() for _ in range(a.requests + 5)]
        times, server = [], []
        for i, body in enumerate(bodies):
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
            for size in a.sizes:
                if size != 128:
                    page.select_option("#canvas-size", str(size))
                    page.wait_for_function(f"window.terrasketch.terrain && window.terrasketch.terrain.w === {size}",
                                           timeout=120000)
                page.wait_for_timeout(500)
                page.evaluate("const s = window.terrasketch; s.timings.length = 0; s.editToTerrain.length = 0;"
                              "s.moveMs.length = 0; for (const k in s.steps) s.steps[k].length = 0")
                box = page.locator("#map").bounding_box()
                rng = np.random.default_rng(0)
                strokes = a.strokes if size <= 256 else max(12, a.strokes // 3)
                boxes, maps = page.evaluate("[window.terrasketch.boxAnswers || 0, window.terrasketch.boxMaps || 0]")
                for k in range(strokes):
                    page.keyboard.press(["1", "2", "3", "4", "r", "v"][k % 6])
                    n = page.evaluate("window.terrasketch.generation")
                    x0, y0, x1, y1 = rng.uniform(0.1, 0.9, 4) * box["width"]
                    page.mouse.move(box["x"] + x0, box["y"] + y0)
                    page.mouse.down()
                    for t in np.linspace(0, 1, 20)[1:]:
                        page.mouse.move(box["x"] + x0 + (x1 - x0) * t, box["y"] + y0 + (y1 - y0) * t)
                    page.mouse.up()
                    page.wait_for_function(f"window.terrasketch.generation > {n}", timeout=120000)
                    time.sleep(0.05)
                rt = page.evaluate("window.terrasketch.timings")
                e2t = page.evaluate("window.terrasketch.editToTerrain")
                moves = page.evaluate("window.terrasketch.moveMs")
                print(f"browser {size:4d} px: pointerup -> terrain drawn:   {stats(e2t)}")
                if len(e2t) == strokes:   # one terrain per stroke: split by tool
                    tools = [["1", "2", "3", "4", "r", "v"][k % 6] for k in range(strokes)]
                    band = [t for t, tool in zip(e2t, tools) if tool in "1234"]
                    lines = [t for t, tool in zip(e2t, tools) if tool in "rv"]
                    boxed = page.evaluate("window.terrasketch.boxAnswers || 0") - boxes
                    sent = page.evaluate("window.terrasketch.boxMaps || 0") - maps
                    print(f"               band strokes {np.median(band):.1f} ms, ridges and valleys "
                          f"{np.median(lines):.1f} ms (medians); {sent} of {strokes} maps sent as a box, "
                          f"{boxed} answers a box")
                print(f"               request round trip:         {stats(rt)}")
                steps = page.evaluate("window.terrasketch.steps")
                print(f"               pointer move (paint+redraw): {stats(moves)}")
                print("               round trip, medians: " + ", ".join(
                    f"{k} {np.median(v):.1f} ms" for k, v in steps.items()))
            b.close()

if __name__ == "__main__":
    main()

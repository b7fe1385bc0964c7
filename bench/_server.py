"""Shared by the benches that need a running app: ``terrasketch serve`` on a free loopback
port, in its own process, stopped afterwards."""

from __future__ import annotations

import contextlib
import socket
import subprocess
import sys
import time
import urllib.request
from typing import Iterator


@contextlib.contextmanager
def serving(timeout: float = 60, model: str | None = None) -> Iterator[tuple[str, subprocess.Popen]]:
    """Yield (base URL ending in '/', the server process) once /api/info answers; ``model``: a
    model folder to serve (default: the shipped model)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    proc = subprocess.Popen([sys.executable, "-m", "terrasketch", "serve", "--port", str(port),
                             *(["--model", model] if model else [])],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    url = f"http://127.0.0.1:{port}/"
    try:
        t0 = time.time()
        while True:
            if proc.poll() is not None:
                sys.exit(f"the server exited: {proc.stderr.read().decode()}")
            try:
                urllib.request.urlopen(url + "api/info", timeout=1)
                break
            except OSError:
                if time.time() - t0 > timeout:
                    sys.exit("the server did not come up")
                time.sleep(0.2)
        yield url, proc
    finally:
        proc.terminate()
        proc.wait(10)


def with_stroke(data_url: str, rng) -> str:
    """A map (PNG data URL) with one random straight ridge or valley, 2 px wide, added."""
    import base64
    import io

    from PIL import Image, ImageDraw
    im = Image.open(io.BytesIO(base64.b64decode(data_url.split(",", 1)[1]))).convert("RGB")
    r, g, b = im.split()
    w, h = im.size
    pts = [tuple(int(v) for v in rng.integers(0, min(w, h), 2)) for _ in range(2)]
    ImageDraw.Draw(r if rng.random() < 0.5 else b).line(pts, fill=255, width=2)
    buf = io.BytesIO()
    Image.merge("RGB", (r, g, b)).save(buf, format="PNG")
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode()

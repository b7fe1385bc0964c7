"""How the app's requests reach the model: one call at a time, batched, and dropped or
stopped when their client has left (:class:`ModelGate`); and the body-size limit that runs
before any request is read (:class:`BodyLimit`)."""

from __future__ import annotations

import asyncio
import threading
import time

from fastapi import Request
from fastapi.responses import JSONResponse
from starlette.concurrency import run_in_threadpool

from terrasketch.app.uploads import MAX_BYTES


class BodyLimit:
    """Refuses POSTs without a Content-Length or over the upload limit before reading them.
    Plain ASGI (not Starlette's BaseHTTPMiddleware, whose wrapped ``receive`` hides a client's
    disconnect from the endpoint, which :class:`ModelGate` relies on)."""

    def __init__(self, app):
        self.app = app

    async def __call__(self, scope, receive, send):
        if scope["type"] == "http" and scope["method"] == "POST":
            length = dict(scope["headers"]).get(b"content-length")
            problem = None
            if length is None:
                problem = ("send a Content-Length header", 411)
            elif not length.isdigit() or int(length) > MAX_BYTES * 4 // 3 + 65536:
                problem = (f"the request is over {MAX_BYTES // 2**20} MB; the limit is "
                           f"{MAX_BYTES // 2**20} MB", 413)
            if problem:
                await JSONResponse({"detail": problem[0]}, status_code=problem[1])(scope, receive, send)
                return
        await self.app(scope, receive, send)


class ClientGone(Exception):
    """The client closed its request before the model got to it."""


class ModelGate:
    """One model call at a time, in a worker thread, in arrival order. When a request's
    turn comes and its client has disconnected, the call is skipped (``dropped``): a page
    that aborted a superseded request leaves no stale work on the server.

    Terrain requests (``run_batched``) wait together: when the model frees up, every waiting
    one of the first one's map shape goes in one batch (``batch_fn``, at most
    ``max_batch``), so concurrent clients share model calls instead of queueing one by one.
    """

    def __init__(self, batch_fn=None, max_batch: int = 16):
        self.lock = asyncio.Lock()
        self.batch_fn = batch_fn
        self.max_batch = max_batch
        self.waiting: list[tuple[Request, tuple, object, asyncio.Future]] = []
        self.calls = 0
        self.dropped = 0
        self.cancelled = 0   # calls stopped part-way because their client left
        self.batched = 0     # terrain requests answered from batches of two or more

    async def run(self, request: Request, fn, *args, cancellable: bool = False):
        """``fn(*args)`` in a worker thread when the request's turn comes. ``cancellable``:
        ``fn`` also gets ``stop``, a :class:`threading.Event` set if the client disconnects
        while it runs; ``fn`` checks it between steps and raises :class:`ClientGone`."""
        # asked once on arrival too: besides catching a client already gone, it lets the
        # server read the connection again (it stops reading after a large body), so a
        # disconnect while waiting is seen by the time the request's turn comes
        if await request.is_disconnected():
            self.dropped += 1
            raise ClientGone
        async with self.lock:
            if await request.is_disconnected():
                self.dropped += 1
                raise ClientGone
            self.calls += 1
            if not cancellable:
                return await run_in_threadpool(fn, *args)
            stop = threading.Event()
            watcher = asyncio.create_task(_watch(request, stop))
            try:
                return await run_in_threadpool(fn, *args, stop)
            finally:
                watcher.cancel()

    async def run_batched(self, request: Request, item, key) -> object:
        """``(batch_fn([item, ...])[i], ms)`` for this request's ``item``, batched with the
        waiting items of the same ``key`` (the map's shape); ``ms``: the model call's time."""
        if await request.is_disconnected():
            self.dropped += 1
            raise ClientGone
        fut = asyncio.get_running_loop().create_future()
        self.waiting.append((request, item, key, fut))
        async with self.lock:
            if not fut.done():           # not answered by an earlier batch: this one leads
                await self._run_batch(key)
        return await fut

    async def _run_batch(self, key) -> None:
        mine = [w for w in self.waiting if w[2] == key][:self.max_batch]
        self.waiting = [w for w in self.waiting if not any(w is m for m in mine)]
        live = []
        for w in mine:
            if await w[0].is_disconnected():
                self.dropped += 1
                w[3].set_exception(ClientGone())
            else:
                live.append(w)
        if not live:
            return
        self.calls += 1
        try:
            results = await self._timed([w[1] for w in live])
        except Exception as e:           # noqa: BLE001 - handed to the requests
            if len(live) == 1:
                live[0][3].set_exception(e)
                return
            for w in live:               # one request's problem stays its own: one by one
                try:
                    w[3].set_result((await self._timed([w[1]]))[0])
                except Exception as e1:  # noqa: BLE001
                    w[3].set_exception(e1)
            return
        if len(live) > 1:
            self.batched += len(live)
        for w, r in zip(live, results):
            w[3].set_result(r)

    async def _timed(self, items) -> list[tuple[object, float]]:
        """``batch_fn(items)`` in a worker thread, each result with the call's time in ms."""
        t0 = time.perf_counter()
        results = await run_in_threadpool(self.batch_fn, items)
        ms = (time.perf_counter() - t0) * 1e3
        return [(r, ms) for r in results]


async def _watch(request: Request, stop: threading.Event, every_s: float = 0.1) -> None:
    while not stop.is_set():
        if await request.is_disconnected():
            stop.set()
            return
        await asyncio.sleep(every_s)

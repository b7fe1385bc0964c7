"""Large arrays made in fresh memory cost page faults: reuse the memory the last ones freed.

Each map's pass allocates and frees arrays of tens to hundreds of MB (a 2048 px map's
full-resolution layers are 128 MB each). glibc's malloc hands blocks that large to the
kernel (``mmap``) and gives them back on ``free``, so the next pass touches fresh pages
again: the kernel faults in and zeroes every 4 KB page, about a million of them for one
pass over a 2048 px map. :func:`keep_freed_memory` asks malloc to keep freed memory in the
process's heap for reuse instead (all threads in one heap: the model runs in the app's
worker threads, whose own heaps would hand large blocks to the kernel regardless). The price
is that the process keeps the memory of its largest map until it exits.

``terrasketch`` (the command, and so the app) calls it at start, before numpy and torch start
their threads (a thread that has its own heap by then keeps it). Library users may call it
themselves, as early. It does nothing off glibc (macOS, Windows, musl), or with the
environment variable ``TERRASKETCH_SYSTEM_MALLOC`` set to 1 (to give memory back to the
system between maps), and then returns False.
"""

from __future__ import annotations

import ctypes
import os

# mallopt's parameters (glibc's malloc.h)
M_TRIM_THRESHOLD = -1
M_MMAP_THRESHOLD = -3
M_ARENA_MAX = -8

#: blocks up to this size come from the heap, not straight from the kernel
MMAP_THRESHOLD = 1 << 30
#: the heap's free top is given back to the kernel only past this (in effect: never)
TRIM_THRESHOLD = (1 << 31) - 1


def keep_freed_memory() -> bool:
    """Set glibc's malloc to serve large blocks from one heap and to keep what is freed;
    True when it applied."""
    if os.environ.get("TERRASKETCH_SYSTEM_MALLOC") == "1":
        return False
    try:
        libc = ctypes.CDLL(None)
    except OSError:
        return False
    if not hasattr(libc, "gnu_get_libc_version") or not hasattr(libc, "mallopt"):   # not glibc
        return False
    mallopt = libc.mallopt
    mallopt.argtypes = [ctypes.c_int, ctypes.c_int]
    return all([mallopt(M_ARENA_MAX, 1), mallopt(M_MMAP_THRESHOLD, MMAP_THRESHOLD),
                mallopt(M_TRIM_THRESHOLD, TRIM_THRESHOLD)])

"""Training state, saved atomically at every epoch end and loaded with ``weights_only=True``.

The state is plain: state dicts of the (unwrapped) modules, optimisers and schedulers, the
stage and epoch reached, the loss history and the config as a dict.  RNG state is not
needed: every epoch reseeds from ``(seed, stage, epoch)``, so a resumed run draws the same
batches, flips and noise as an uninterrupted one.
"""

from __future__ import annotations

from pathlib import Path

import torch

from terrasketch.atomic import atomic_path
from terrasketch.errors import TerrasketchError

FILE = "checkpoint.pt"


def save_state(run_dir: Path, state: dict) -> None:
    """Write a run's training state to its checkpoint file, atomically."""
    with atomic_path(run_dir / FILE) as tmp:
        torch.save(state, tmp)


def load_state(run_dir: Path) -> dict:
    """A run's training state (tensors and plain values only), or a one-line error when it is
    missing or unreadable."""
    path = run_dir / FILE
    if not path.exists():
        raise TerrasketchError(f"{run_dir} has no {FILE} to resume from; start without --resume")
    try:
        return torch.load(path, map_location="cpu", weights_only=True)
    except Exception as e:  # a corrupted file: say so, do not guess
        raise TerrasketchError(f"{path} cannot be read ({type(e).__name__}); "
                               "delete it to start over") from None

"""Training: configs, per-epoch functions for both stages, checkpoints and resuming."""

from terrasketch.train.config import TrainConfig, load_config
from terrasketch.train.loop import run

__all__ = ["TrainConfig", "load_config", "run"]

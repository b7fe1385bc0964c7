"""Helpers shared by the model config dataclasses: the error type, width scaling, checks.

Private to :mod:`terrasketch.models`; the configs themselves live beside their models.
"""

from __future__ import annotations

from terrasketch.errors import TerrasketchError

#: No layer is made narrower than this, whatever the width multiplier.
MIN_CHANNELS = 4


class ConfigError(TerrasketchError, ValueError):
    """An impossible model configuration (a user-fixable problem, and a ``ValueError``)."""


def scaled(channels: int, width: float, minimum: int = MIN_CHANNELS) -> int:
    """``channels * width`` rounded to the nearest integer, at least ``minimum``."""
    return max(minimum, int(round(channels * width)))


def require(condition: bool, message: str) -> None:
    """Raise :class:`ConfigError` with ``message`` unless ``condition`` holds."""
    if not condition:
        raise ConfigError(message)


def halvings(size: int) -> int:
    """How many times ``size`` can be halved exactly (8 for 256, 5 for 96)."""
    n = 0
    while size > 1 and size % 2 == 0:
        size //= 2
        n += 1
    return n

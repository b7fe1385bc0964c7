"""Model kinds: one class per model family, found by name (see :mod:`terrasketch.kinds.base`).

| kind | what |
|---|---|
| ``spatial`` | the default: spatial-latent VAE + band-placing cGAN (:mod:`.spatial`) |
| ``vae_cgan``, ``tsynthnet``, ``only_vae``, ``two_vaes`` | the paper's method and rows (:mod:`.paper`) |
| ``contour``, ``band_blur``, ``contour_strokes`` | classical surfaces, no training (:mod:`.classical`) |
"""

from __future__ import annotations

from terrasketch.errors import TerrasketchError
from terrasketch.kinds.base import Kind, Runtime, StageConfig, TrainConfig
from terrasketch.kinds.classical import BandBlur, Contour, ContourStrokes
from terrasketch.kinds.paper import VAECGAN, OnlyVAE, TSynthNet, TwoVAEs
from terrasketch.kinds.spatial import SpatialKind

KINDS: dict[str, type[Kind]] = {k.name: k for k in (SpatialKind, VAECGAN, TSynthNet, OnlyVAE, TwoVAEs,
                                                   Contour, BandBlur, ContourStrokes)}
#: Kinds that need no weights: ``from_pretrained(name)`` builds them.
BUILTIN = ("contour", "band_blur", "contour_strokes")


def get_kind(name: str) -> type[Kind]:
    """The kind class registered under ``name``."""
    try:
        return KINDS[name]
    except KeyError:
        raise TerrasketchError(f"unknown model kind {name!r} (known: {', '.join(KINDS)})") from None


__all__ = ["BUILTIN", "KINDS", "Kind", "Runtime", "StageConfig", "TrainConfig", "get_kind"]

"""Zero-training kinds: classical surfaces from the map's bands, scored like any model.

* ``contour``: contour interpolation (:func:`terrasketch.sketch.contour.contour_surface`);
* ``band_blur``: band midpoints, blurred (:func:`terrasketch.sketch.contour.band_blur_surface`);
* ``contour_strokes``: contour interpolation with the strokes burnt in
  (:func:`terrasketch.sketch.contour.carved_surface`), the default model's starting surface.

The first two ignore ridges and valleys. They are the floors a learned model must beat;
load one with ``TerrainPipeline.from_pretrained("contour")`` or ``terrasketch evaluate
--model contour``.
"""

from __future__ import annotations

import numpy as np
import torch

from terrasketch.kinds.base import Kind, Runtime
from terrasketch.sketch.contour import band_blur_surface, carved_surface, contour_surface
from terrasketch.sketch.drawing import canonical_map, stroke_width
from terrasketch.sketch.encoding import BAND, RIDGE, VALLEY, decode_bands


class SurfaceRuntime(Runtime):
    fully_convolutional = True
    surface = staticmethod(contour_surface)

    def prepare(self, topo: np.ndarray) -> np.ndarray:
        return canonical_map(topo, self.size, self.bands)

    def heights(self, maps):
        return torch.from_numpy(np.stack([self.surface(decode_bands(m[..., BAND], self.bands), self.bands)
                                          for m in maps]))


class BlurRuntime(SurfaceRuntime):
    surface = staticmethod(band_blur_surface)


class CarvedRuntime(SurfaceRuntime):
    def heights(self, maps):
        w = stroke_width(self.size)
        return torch.from_numpy(np.stack([
            carved_surface(decode_bands(m[..., BAND], self.bands), m[..., RIDGE] > 0, m[..., VALLEY] > 0,
                           self.bands, w) for m in maps]))


class Contour(Kind):
    name = "contour"
    label = "Contour interpolation (no training; strokes ignored)"
    runtime_class = SurfaceRuntime


class BandBlur(Kind):
    name = "band_blur"
    label = "Band midpoints, blurred (no training; strokes ignored)"
    runtime_class = BlurRuntime


class ContourStrokes(Kind):
    name = "contour_strokes"
    label = "Contour interpolation with strokes burnt in (no training)"
    runtime_class = CarvedRuntime


def builtin_info(kind: str, size: int = 128, bands: int = 4) -> dict:
    """``pipeline.json``-like facts for a kind that has no folder."""
    from terrasketch.sketch.encoding import CHANNELS, band_levels
    return {"format": 1, "class": "TerrainPipeline", "kind": kind, "stages": [], "complete": True,
            "sketch": {"channels": list(CHANNELS), "bands": bands, "band_levels": band_levels(bands).tolist(),
                       "stroke_values": [0, 255], "image_size": size},
            "dem": {"typical_relief_m": None, "typical_pixel_size_m": None}}

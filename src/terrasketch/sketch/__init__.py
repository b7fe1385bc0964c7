"""DEM -> topographic map ("sketch"): level-set bands, ridge and valley lines, encoding."""

from __future__ import annotations

import numpy as np

from terrasketch.errors import TerrasketchError
from terrasketch.geo import Dem
from terrasketch.sketch.encoding import (
    BAND,
    CHANNELS,
    DEFAULT_BANDS,
    RIDGE,
    VALLEY,
    band_index,
    band_levels,
    decode_bands,
    encode_map,
)
from terrasketch.sketch.lines import LineParams, ridge_valley_lines

#: Smallest DEM a map is made of, pixels a side.
MIN_SIDE = 8


def extract_map(dem: Dem, bands: int = DEFAULT_BANDS, params: LineParams = LineParams()) -> np.ndarray:
    """The HxWx3 uint8 topographic map of a DEM (see :mod:`terrasketch.sketch.encoding`)."""
    if min(dem.shape) < MIN_SIDE:
        raise TerrasketchError(f"{dem.name or 'the DEM'} is {dem.shape[1]}x{dem.shape[0]} px; a map needs "
                               f"at least {MIN_SIDE}x{MIN_SIDE}")
    ridges, valleys = ridge_valley_lines(dem, params)
    return encode_map(band_index(dem.elevation, dem.valid, bands), ridges, valleys, bands)


__all__ = ["extract_map", "ridge_valley_lines", "LineParams", "encode_map", "decode_bands",
           "band_index", "band_levels", "CHANNELS", "RIDGE", "BAND", "VALLEY", "DEFAULT_BANDS"]

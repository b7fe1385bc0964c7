"""DEM -> topographic map ("sketch"): level-set bands, ridge and valley lines, encoding."""

from __future__ import annotations

import numpy as np

from terrasketch.geo import Dem
from terrasketch.sketch.encoding import (BAND, CHANNELS, DEFAULT_BANDS, RIDGE, VALLEY,
                                         band_index, band_levels, decode_bands, encode_map)
from terrasketch.sketch.lines import LineParams, ridge_valley_lines


def extract_map(dem: Dem, bands: int = DEFAULT_BANDS, params: LineParams = LineParams()) -> np.ndarray:
    """The HxWx3 uint8 topographic map of a DEM (see :mod:`terrasketch.sketch.encoding`)."""
    ridges, valleys = ridge_valley_lines(dem, params)
    return encode_map(band_index(dem.elevation, dem.valid, bands), ridges, valleys, bands)


__all__ = ["extract_map", "ridge_valley_lines", "LineParams", "encode_map", "decode_bands",
           "band_index", "band_levels", "CHANNELS", "RIDGE", "BAND", "VALLEY", "DEFAULT_BANDS"]

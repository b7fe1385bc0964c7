"""Shared by the guide probes' pictures: a model's terrain of a map under other guide rules."""

from __future__ import annotations

import numpy as np

from terrasketch.kinds.spatial import GuideRule
from terrasketch.pipeline import TerrainPipeline
from terrasketch.render import hillshade


def shaded_under(pipe: TerrainPipeline, topo: np.ndarray, rules: dict[str, GuideRule]) -> tuple[list, list]:
    """Hillshades of ``pipe``'s terrain of ``topo`` under each rule, and their labels (the
    rule that is the model's own marked so); the model's own rule is put back after."""
    own = pipe.runtime.guide
    cells, labels = [], []
    try:
        for label, rule in rules.items():
            pipe.runtime.guide = rule
            cells.append(hillshade(pipe.generate(topo).height))
            labels.append(label + (" (its own)" if rule == own else ""))
    finally:
        pipe.runtime.guide = own
    return cells, labels

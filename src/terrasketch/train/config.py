"""Training configuration: one JSON file per model (``terrasketch train CONFIG``).

``CONFIG`` is a path or the name of a shipped config (``tiny``, ``tiny-spatial``, ``cpu-128``,
``spatial-128``, ``paper-256``, ``spatial-256``). The top level names the model ``kind``
(:mod:`terrasketch.kinds`); the ``vae`` and ``gan`` sections are that kind's stage configs.
Unknown keys are errors, so a typo never silently trains the default.
"""

from __future__ import annotations

import json
from dataclasses import fields
from importlib import resources
from pathlib import Path

from terrasketch.configs import shipped_configs
from terrasketch.errors import TerrasketchError
from terrasketch.kinds import get_kind
from terrasketch.kinds.base import TrainConfig, parse_section

__all__ = ["TrainConfig", "config_from_dict", "load_config", "shipped_configs"]


def config_from_dict(raw: dict, origin: str = "config") -> TrainConfig:
    """A checked :class:`TrainConfig` from its JSON form; every problem is reported at once."""
    if not isinstance(raw, dict):
        raise TerrasketchError(f"{origin}: a config must be a JSON object")
    top = dict(raw)
    kind = get_kind(top.get("kind", TrainConfig.kind))
    if not kind.stages:
        raise TerrasketchError(f"{origin}: the {kind.name} kind needs no training")
    known = {f.name for f in fields(TrainConfig)}
    unknown = sorted(set(top) - known)
    if unknown:
        raise TerrasketchError(f"{origin}: unknown top-level key(s): {', '.join(unknown)} "
                               f"(known: {', '.join(sorted(known))})")
    sections = {s: parse_section(cls, top.pop(s, None) or {}, f"'{s}'", origin)
                for s, cls in kind.stage_configs.items()}
    cfg = TrainConfig(**top, **sections)
    problems = []
    if cfg.image_size not in (64, 128, 256):
        problems.append(f"image_size must be 64, 128 or 256 (got {cfg.image_size})")
    for stage in kind.stages:
        s = cfg.section(stage)
        if s.batch_size < 2:
            problems.append(f"{stage}.batch_size must be at least 2 (BatchNorm)")
        if s.epochs < 0:
            problems.append(f"{stage}.epochs must be >= 0")
    problems += kind.check(cfg)
    if problems:
        raise TerrasketchError(f"{origin}: " + "; ".join(problems))
    return cfg


def load_config(spec: str) -> TrainConfig:
    """A config by path, or by the name of a shipped one."""
    path = Path(spec)
    if not path.exists():
        if spec in shipped_configs():
            text = resources.files("terrasketch.configs").joinpath(f"{spec}.json").read_text()
            return config_from_dict(json.loads(text), spec)
        raise TerrasketchError(f"{spec}: no such config file or shipped config "
                               f"({', '.join(shipped_configs())})")
    try:
        raw = json.loads(path.read_text())
    except json.JSONDecodeError as e:
        raise TerrasketchError(f"{path} is not valid JSON ({e})") from None
    return config_from_dict(raw, str(path))

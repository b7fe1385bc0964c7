"""Self-describing model folders: ``save_model`` / ``load_model`` / ``read_model_info``.

A network's folder holds two files:

* ``config.json``: ``format`` and ``format_version``, the model's ``class`` name, its config
  dataclass as a dict (``config``), caller-supplied ``extra`` facts (sketch format,
  normalisation constants, training provenance...), the parameter count and the SHA-256 of
  the weights file;
* ``model.safetensors``: the unwrapped module's ``state_dict`` (no DDP ``module.`` or
  ``torch.compile`` ``_orig_mod.`` prefixes).

Loading needs nothing but the folder: the class comes from a registry of known classes and
is rebuilt from the stored config. Each file is written atomically (weights first, then the
config, which carries the weights' checksum, so a save torn between the two is detected on
load rather than silently mixing two models). Training resume state is not stored here.

A *model* folder (what ``TerrainPipeline.from_pretrained`` loads) holds one such folder per
part and ``pipeline.json`` (:func:`write_pipeline_info` / :func:`read_pipeline_info`, one
schema for the writer and the reader): the model ``kind``, the parts present, whether
training finished, and the facts the pipeline needs (map format, heights, training data).
"""

from __future__ import annotations

import dataclasses
import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import torch
from safetensors import SafetensorError
from safetensors.torch import load_file, save_file
from torch import nn

from terrasketch.atomic import atomic_path, sha256_file, write_json
from terrasketch.errors import TerrasketchError
from terrasketch.models.band_generator import BandGenerator, DemEncoder
from terrasketch.models.pix2pix import PatchDiscriminator, UNetGenerator
from terrasketch.models.spatial_vae import SpatialVAE
from terrasketch.models.vae import TopoVAE

FORMAT = "terrasketch-model"
FORMAT_VERSION = 1
CONFIG_FILE = "config.json"
WEIGHTS_FILE = "model.safetensors"

#: Classes a model folder may name, by their ``class`` entry.
REGISTRY: dict[str, type[nn.Module]] = {cls.__name__: cls
                                        for cls in (TopoVAE, UNetGenerator, PatchDiscriminator,
                                                    SpatialVAE, BandGenerator, DemEncoder)}


@dataclass
class ModelInfo:
    """What ``config.json`` says about a model folder."""
    class_name: str
    config: dict[str, Any]
    extra: dict[str, Any] = field(default_factory=dict)
    format_version: int = FORMAT_VERSION
    num_parameters: int | None = None
    weights_sha256: str | None = None


def unwrap(module: nn.Module) -> nn.Module:
    """The plain module inside DDP / DataParallel (``.module``) and ``torch.compile``
    (``._orig_mod``)."""
    while True:
        if isinstance(module, (nn.parallel.DistributedDataParallel, nn.DataParallel)):
            module = module.module
        elif hasattr(module, "_orig_mod") and isinstance(module._orig_mod, nn.Module):
            module = module._orig_mod
        else:
            return module


def _clean_key(key: str) -> str:
    """Drop ``_orig_mod`` segments left by submodules compiled with ``torch.compile``
    (the outer DDP/compile wrappers are removed by :func:`unwrap` before this)."""
    return ".".join(part for part in key.split(".") if part != "_orig_mod")


def save_model(module: nn.Module, folder: str | os.PathLike, extra: dict | None = None) -> Path:
    """Write ``module`` (any registered class, possibly DDP/compile-wrapped) to ``folder``.

    ``extra`` must be JSON-serialisable; it is stored verbatim under ``extra``. Returns the folder.
    """
    model = unwrap(module)
    name = type(model).__name__
    if REGISTRY.get(name) is not type(model):
        raise TerrasketchError(f"cannot save a {name}: only {', '.join(REGISTRY)} can be saved")
    extra = dict(extra or {})
    try:
        json.dumps(extra)
    except (TypeError, ValueError) as e:
        raise TypeError(f"extra must be JSON-serialisable: {e}") from None

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    tensors = {_clean_key(k): v.detach().to("cpu").contiguous()
               for k, v in model.state_dict().items()}
    weights = folder / WEIGHTS_FILE
    with atomic_path(weights) as tmp:
        save_file(tensors, str(tmp), metadata={"format": FORMAT, "class": name})
    write_json(folder / CONFIG_FILE, {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "class": name,
        "config": dataclasses.asdict(model.config),
        "extra": extra,
        "num_parameters": sum(p.numel() for p in model.parameters()),
        "weights_sha256": sha256_file(weights),
    })
    return folder


def read_model_info(folder: str | os.PathLike) -> ModelInfo:
    """Parse and check ``config.json`` of a model folder, without loading weights."""
    folder = Path(folder)
    if not folder.is_dir():
        raise TerrasketchError(f"model folder {folder} does not exist")
    path = folder / CONFIG_FILE
    if not path.is_file():
        raise TerrasketchError(f"{folder} is not a model folder: it has no {CONFIG_FILE}")
    try:
        doc = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise TerrasketchError(f"cannot read {path}: {e}") from None
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise TerrasketchError(f"{path} is not a terrasketch model config (format {FORMAT!r})")
    version = doc.get("format_version")
    if not isinstance(version, int) or version > FORMAT_VERSION:
        raise TerrasketchError(f"{path} has format version {version!r}; this terrasketch reads "
                               f"up to {FORMAT_VERSION} (upgrade terrasketch)")
    name, config = doc.get("class"), doc.get("config")
    if name not in REGISTRY:
        raise TerrasketchError(f"{path} names an unknown model class {name!r} "
                               f"(known: {', '.join(REGISTRY)})")
    if not isinstance(config, dict):
        raise TerrasketchError(f"{path} has no 'config' object")
    extra = doc.get("extra") or {}
    return ModelInfo(name, config, extra, version, doc.get("num_parameters"),
                     doc.get("weights_sha256"))


def build_model(class_name: str, config: dict[str, Any]) -> nn.Module:
    """A freshly initialised registered model from a class name and a config dict."""
    cls = REGISTRY.get(class_name)
    if cls is None:
        raise TerrasketchError(f"unknown model class {class_name!r} (known: {', '.join(REGISTRY)})")
    config_cls = cls.config_class
    known = {f.name for f in dataclasses.fields(config_cls)}
    unknown = sorted(set(config) - known)
    if unknown:
        raise TerrasketchError(f"{class_name} config has unknown fields {unknown} "
                               f"(saved by a newer terrasketch?)")
    try:
        return cls(config_cls(**config))
    except (TypeError, ValueError) as e:
        raise TerrasketchError(f"invalid {class_name} config: {e}") from None


def load_model(folder: str | os.PathLike, device: str | torch.device = "cpu") -> nn.Module:
    """The model saved in ``folder``, rebuilt from its ``config.json``, in eval mode."""
    folder = Path(folder)
    info = read_model_info(folder)
    weights = folder / WEIGHTS_FILE
    if not weights.is_file():
        raise TerrasketchError(f"model folder {folder} has no {WEIGHTS_FILE}")
    if info.weights_sha256 is not None and sha256_file(weights) != info.weights_sha256:
        raise TerrasketchError(f"{weights} is not the file {CONFIG_FILE} was written with "
                               f"(checksum differs): weights do not match config")
    model = build_model(info.class_name, info.config)
    try:
        state = load_file(str(weights))
    except (SafetensorError, OSError) as e:
        raise TerrasketchError(f"cannot read {weights}: {e}") from None
    try:
        model.load_state_dict(state, strict=True)
    except RuntimeError as e:
        problems = [line.strip() for line in str(e).strip().splitlines()[1:] if line.strip()]
        first = problems[0] if problems else str(e).strip().splitlines()[0]
        more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
        raise TerrasketchError(f"{weights}: the weights do not match {CONFIG_FILE} "
                               f"({info.class_name}): {first}{more}") from None
    return model.to(device).eval()


PIPELINE_FILE = "pipeline.json"
PIPELINE_FORMAT = 2


def write_pipeline_info(folder: str | os.PathLike, kind: str, stages: list[str], complete: bool,
                        **facts: Any) -> Path:
    """Write ``pipeline.json`` of a model folder (atomically): ``kind``, the ``stages``
    (parts) present, ``complete``, and the given facts (``sketch``, ``dem``, ...)."""
    path = Path(folder) / PIPELINE_FILE
    write_json(path, {"format": PIPELINE_FORMAT, "class": "TerrainPipeline", "kind": kind,
                      "stages": list(stages), "complete": bool(complete), **facts})
    return path


def read_pipeline_info(folder: str | os.PathLike) -> dict:
    """``pipeline.json`` of a model folder, checked: a one-line error for anything unusable.
    Folders of format 1 (no ``kind`` recorded before the default model) read as ``vae_cgan``."""
    folder = Path(folder)
    path = folder / PIPELINE_FILE
    if not path.exists():
        raise TerrasketchError(f"{folder} is not a terrasketch model folder (no {PIPELINE_FILE})")
    try:
        info = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise TerrasketchError(f"{path} is not valid JSON ({e})") from None
    if not isinstance(info, dict) or not isinstance(info.get("sketch"), dict):
        raise TerrasketchError(f"{path} is not a terrasketch pipeline description")
    if not isinstance(info.get("format"), int) or info["format"] > PIPELINE_FORMAT:
        raise TerrasketchError(f"{path} has format {info.get('format')!r}; this terrasketch reads up "
                               f"to {PIPELINE_FORMAT} (upgrade terrasketch)")
    info.setdefault("kind", "vae_cgan")
    return info

"""Training configuration: one JSON file per model (``terrasketch train CONFIG``).

``CONFIG`` is a path or the name of a shipped config (``tiny``, ``cpu-128``, ``paper-256``).
Unknown keys are errors, so a typo never silently trains the default.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field, fields
from importlib import resources
from pathlib import Path

from terrasketch.errors import TerrasketchError


@dataclass
class VAEStage:
    width: float = 0.25
    latent_dim: int = 128
    alpha: float = 5.0
    gamma: float = 0.65
    lr: float = 1e-3
    lr_decay: float = 0.95  # ExponentialLR gamma, per epoch (the paper's)
    batch_size: int = 64
    epochs: int = 100
    max_steps_per_epoch: int | None = None
    #: "map": reconstruct the topographic map (the method); "dem": decode the DEM directly
    #: from the map's latent (the paper's "Only VAE" ablation; no stage 2)
    target: str = "map"


@dataclass
class GANStage:
    width: float = 0.25
    d_width: float = 0.25
    lr: float = 2e-4
    beta1: float = 0.5
    beta2: float = 0.999
    lr_decay: float = 1.0  # the paper names no schedule for stage 2
    batch_size: int = 32
    epochs: int = 100
    l1_weight: float = 100.0
    adv_weight: float = 1.0
    max_steps_per_epoch: int | None = None
    #: "pix2pix": a U-Net generator + PatchGAN; "dem_decoder": a second VAE decoder emitting
    #: DEMs from the frozen stage-1 encoder (the paper's "two VAEs" ablation)
    kind: str = "pix2pix"
    #: the generator's input: "vae" = the frozen VAE's decode(mu) (the method), "map" = the raw
    #: map (TSynthNet, no VAE)
    input: str = "vae"
    #: let the cGAN's gradients train the VAE decoder too (encoder frozen; an ablation)
    train_decoder: bool = False


@dataclass
class TrainConfig:
    name: str = "run"
    note: str = ""
    dataset: str = "default"
    image_size: int = 128
    seed: int = 0
    bf16: bool = False
    val_batches: int = 4
    vae: VAEStage = field(default_factory=VAEStage)
    gan: GANStage = field(default_factory=GANStage)

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, raw: dict, origin: str = "config") -> "TrainConfig":
        def build(kind, data, where):
            if not isinstance(data, dict):
                raise TerrasketchError(f"{origin}: {where} must be an object")
            names = {f.name for f in fields(kind)}
            unknown = sorted(set(data) - names)
            if unknown:
                raise TerrasketchError(f"{origin}: unknown {where} key(s): {', '.join(unknown)} "
                                       f"(known: {', '.join(sorted(names))})")
            return data
        top = dict(build(cls, raw, "top-level"))
        vae = VAEStage(**build(VAEStage, top.pop("vae", {}), "'vae'"))
        gan = GANStage(**build(GANStage, top.pop("gan", {}), "'gan'"))
        cfg = cls(**top, vae=vae, gan=gan)
        problems = []
        if cfg.image_size not in (64, 128, 256):
            problems.append(f"image_size must be 64, 128 or 256 (got {cfg.image_size})")
        for stage, s in (("vae", cfg.vae), ("gan", cfg.gan)):
            if s.batch_size < 2:
                problems.append(f"{stage}.batch_size must be at least 2 (BatchNorm)")
            if s.epochs < 0:
                problems.append(f"{stage}.epochs must be >= 0")
        if cfg.vae.target not in ("map", "dem"):
            problems.append("vae.target must be 'map' or 'dem'")
        if cfg.gan.kind not in ("pix2pix", "dem_decoder"):
            problems.append("gan.kind must be 'pix2pix' or 'dem_decoder'")
        if cfg.gan.input not in ("vae", "map"):
            problems.append("gan.input must be 'vae' or 'map'")
        if cfg.vae.target == "dem" and cfg.gan.epochs:
            problems.append("a VAE that decodes DEMs (vae.target 'dem') has no stage 2: set gan.epochs 0")
        if cfg.gan.input == "map" and cfg.vae.epochs:
            problems.append("a generator fed the raw map (gan.input 'map') needs no VAE: set vae.epochs 0")
        if problems:
            raise TerrasketchError(f"{origin}: " + "; ".join(problems))
        return cfg

    @property
    def kind(self) -> str:
        """Which row of the paper's comparison this config trains."""
        if self.vae.target == "dem":
            return "only_vae"
        if self.gan.input == "map":
            return "tsynthnet"
        if self.gan.kind == "dem_decoder":
            return "two_vaes"
        return "vae_cgan"

    @property
    def parts(self) -> list[str]:
        """The networks the exported model folder holds."""
        return {"only_vae": ["vae"], "tsynthnet": ["generator"], "two_vaes": ["vae", "dem_decoder"],
                "vae_cgan": ["vae", "generator"]}[self.kind]


def shipped_configs() -> list[str]:
    return sorted(p.name[:-5] for p in resources.files("terrasketch.configs").iterdir()
                  if p.name.endswith(".json"))


def load_config(spec: str) -> TrainConfig:
    path = Path(spec)
    if not path.exists():
        if spec in shipped_configs():
            text = resources.files("terrasketch.configs").joinpath(f"{spec}.json").read_text()
            return TrainConfig.from_dict(json.loads(text), spec)
        raise TerrasketchError(f"{spec}: no such config file or shipped config "
                               f"({', '.join(shipped_configs())})")
    try:
        raw = json.loads(path.read_text())
    except json.JSONDecodeError as e:
        raise TerrasketchError(f"{path} is not valid JSON ({e})") from None
    return TrainConfig.from_dict(raw, str(path))

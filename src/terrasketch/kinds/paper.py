"""The paper's model and its comparison rows (Naik et al. 2022), as kinds.

* ``vae_cgan``: the method. Stage 1 trains :class:`~terrasketch.models.TopoVAE` on maps
  (BCE(G) + alpha*(BCE(R)+BCE(B)) + gamma*KL); stage 2 trains pix2pix on the frozen VAE's
  ``decode(mu)`` (adversarial + L1, :func:`~terrasketch.models.gan_step`).
  ``gan.train_decoder`` lets the cGAN's gradients train the VAE decoder (an ablation).
* ``tsynthnet``: pix2pix straight from the map (no VAE stage).
* ``only_vae``: the VAE decodes the DEM directly from the map's latent (no stage 2).
* ``two_vaes``: a second VAE borrows the stage-1 encoder, frozen, and its decoder learns DEMs.

All of them work on one patch of ``image_size`` pixels (a vector latent), so the pipeline
resizes maps to the patch and tiles larger ones.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
import torch

from terrasketch.kinds.base import Kind, Runtime, StageConfig, TrainConfig, autocast, mean_rows
from terrasketch.models import (
    PatchConfig,
    PatchDiscriminator,
    TopoVAE,
    UNetConfig,
    UNetGenerator,
    VAEConfig,
    dem_to_signed,
    gan_step,
    signed_to_dem,
    vae_dem_loss,
    vae_loss,
)
from terrasketch.models.io import unwrap
from terrasketch.sketch.drawing import resize_map


@dataclass
class VAEStage(StageConfig):
    width: float = 0.25
    latent_dim: int = 128
    alpha: float = 5.0
    gamma: float = 0.65
    lr: float = 1e-3
    lr_decay: float = 0.95  # the paper's
    batch_size: int = 64
    epochs: int = 100


@dataclass
class GANStage(StageConfig):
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
    #: let the cGAN's gradients train the VAE decoder too (encoder frozen; an ablation)
    train_decoder: bool = False


def decoder_parameters(vae: TopoVAE) -> list:
    """The parameters of a VAE's decoder side (the ones the modified loss trains)."""
    return [*vae.from_latent.parameters(), *vae.decoder.parameters(), *vae.head.parameters()]


class PaperKind(Kind):
    """Shared by the paper's rows: the same three networks are always built, in the same
    order, so every row starts from the same random initialisation."""

    stages = ("vae", "gan")
    stage_configs = {"vae": VAEStage, "gan": GANStage}
    parts = ("vae", "generator")
    vae_out_channels = 3

    # ------------------------------------------------------------------ building
    def build(self) -> dict:
        c = self.cfg
        nets = {"vae": TopoVAE(VAEConfig(image_size=c.image_size, width=c.vae.width,
                                         latent_dim=c.vae.latent_dim,
                                         out_channels=self.vae_out_channels)),
                "g": UNetGenerator(UNetConfig(image_size=c.image_size, width=c.gan.width)),
                "d": PatchDiscriminator(PatchConfig(image_size=c.image_size, width=c.gan.d_width))}
        return nets

    def optimisers(self, nets: dict):
        c = self.cfg
        betas = (c.gan.beta1, c.gan.beta2)
        g_params = list(nets["g"].parameters())
        if c.gan.train_decoder:
            g_params += decoder_parameters(nets["vae"])
        opts = {"vae": torch.optim.Adam(nets["vae"].parameters(), lr=c.vae.lr),
                "g": torch.optim.Adam(g_params, lr=c.gan.lr, betas=betas),
                "d": torch.optim.Adam(nets["d"].parameters(), lr=c.gan.lr, betas=betas)}
        if "dd" in nets:
            opts["dd"] = torch.optim.Adam(decoder_parameters(nets["dd"]), lr=c.vae.lr)
        decay = {"vae": c.vae.lr_decay, "dd": c.vae.lr_decay}
        scheds = {k: torch.optim.lr_scheduler.ExponentialLR(o, decay.get(k, c.gan.lr_decay))
                  for k, o in opts.items()}
        return opts, scheds

    def step_schedulers(self, stage: str, scheds: dict) -> None:
        for k in (("vae",) if stage == "vae" else ("g", "d")):
            scheds[k].step()

    def lr(self, stage: str, opts: dict) -> float:
        return opts["vae" if stage == "vae" else "g"].param_groups[0]["lr"]

    def export_parts(self, nets: dict, trained: Sequence[str]) -> dict:
        out = {}
        if "vae" in trained:
            out["vae"] = nets["vae"]
        if "gan" in trained:
            out["generator"] = nets["g"]
        return out

    # ------------------------------------------------------------------ training
    def _vae_losses(self, logits, maps, dems, mu, logvar) -> dict:
        c = self.cfg.vae
        return vae_loss(logits.float(), maps, mu.float(), logvar.float(), c.alpha, c.gamma,
                        reduction="mean")

    def _batches(self, loader, max_steps):
        for step, (maps, dems) in enumerate(loader):
            if max_steps is not None and step >= max_steps:
                break
            yield maps.to(self.device), dems.to(self.device)

    def train_vae_epoch(self, vae, loader, opt, bar=None) -> dict:
        """One epoch of the VAE on maps (channel-weighted BCE + KL); mean losses."""
        vae.train()
        rows = []
        for maps, dems in self._batches(loader, self.cfg.vae.max_steps_per_epoch):
            with autocast(self.cfg, self.device):
                logits, mu, logvar = vae(maps, return_logits=True)
            losses = self._vae_losses(logits, maps, dems, mu, logvar)
            opt.zero_grad(set_to_none=True)
            losses["total"].backward()
            opt.step()
            rows.append({k: v.item() for k, v in losses.items()})
            if bar is not None:
                bar.update(1)
                bar.set_postfix(loss=f"{rows[-1]['total']:.4f}", kl=f"{rows[-1]['kl']:.4f}")
        return mean_rows(rows)

    def condition(self, vae, maps: torch.Tensor) -> torch.Tensor:
        """What the generator sees: the VAE's decode(mu) (frozen unless the decoder trains)."""
        with torch.no_grad():
            mu, _ = unwrap(vae).encode(maps)
        if self.cfg.gan.train_decoder:
            return unwrap(vae).decode(mu)
        with torch.no_grad():
            return unwrap(vae).decode(mu)

    def train_gan_epoch(self, vae, g, d, loader, opt_g, opt_d, bar=None) -> dict:
        """One epoch of pix2pix on the frozen VAE's reconstructions (D, then G with D frozen); mean
        losses."""
        vae.eval()
        g.train()
        d.train()
        rows = []
        for maps, dems in self._batches(loader, self.cfg.gan.max_steps_per_epoch):
            cond = self.condition(vae, maps)
            with autocast(self.cfg, self.device):
                losses = gan_step(g, d, opt_g, opt_d, cond, dem_to_signed(dems),
                                  l1_weight=self.cfg.gan.l1_weight, adv_weight=self.cfg.gan.adv_weight)
            rows.append(losses)
            if bar is not None:
                bar.update(1)
                bar.set_postfix(l1=f"{losses['g_l1']:.4f}", adv=f"{losses['g_adv']:.3f}",
                                d=f"{losses['d_loss']:.3f}")
        return mean_rows(rows)

    def train_epoch(self, stage: str, nets: dict, loader, opts: dict, bar=None) -> dict:
        if stage == "vae":
            return self.train_vae_epoch(nets["vae"], loader, opts["vae"], bar)
        return self.train_gan_epoch(nets["vae"], nets["g"], nets["d"], loader, opts["g"], opts["d"], bar)

    @torch.no_grad()
    def predict(self, nets: dict, maps: torch.Tensor) -> torch.Tensor:
        """DEMs in 0..1 (``B x 1 x S x S``) from maps at z = mu."""
        vae = unwrap(nets["vae"])
        mu, _ = vae.encode(maps)
        return signed_to_dem(unwrap(nets["g"])(vae.decode(mu))).clamp(0, 1)

    @torch.no_grad()
    def validate(self, stage: str, nets: dict, loader) -> tuple[dict, tuple | None]:
        """Validation losses (z = mu; networks in eval mode) and one batch of pictures."""
        for m in nets.values():
            m.eval()
        vae = unwrap(nets["vae"])
        with_dem = stage == "gan" or self.dem_after_vae(stage)
        rows, first = [], None
        for i, (maps, dems) in enumerate(loader):
            if i >= self.cfg.val_batches:
                break
            maps, dems = maps.to(self.device), dems.to(self.device)
            losses, recon = {}, None
            if "vae" in self.stages:
                mu, logvar = vae.encode(maps)
                logits = vae.decode_logits(mu)
                losses = {f"val_{k}": float(v) for k, v in
                          self._vae_losses(logits, maps, dems, mu, logvar).items()}
                recon = torch.sigmoid(logits) if self.vae_out_channels == 3 else None
            gen = None
            if with_dem:
                gen = self.predict(nets, maps)
                err = gen - dems
                losses["val_l1"] = float(err.abs().mean())
                losses["val_rmse"] = float(err.pow(2).mean().sqrt())
            rows.append(losses)
            if first is None:
                first = tuple(t.cpu() if t is not None else None for t in (maps, recon, gen, dems))
        return mean_rows(rows), first

    def dem_after_vae(self, stage: str) -> bool:
        """Whether the VAE stage alone already gives DEMs (the "Only VAE" row)."""
        return False


class VAECGAN(PaperKind):
    name = "vae_cgan"
    label = "VAE + cGAN (the method)"


class TSynthNet(PaperKind):
    name = "tsynthnet"
    label = "TSynthNet (pix2pix straight from the map)"
    stages = ("gan",)
    parts = ("generator",)

    @classmethod
    def check(cls, cfg: TrainConfig) -> list[str]:
        return ["tsynthnet has no VAE to train the decoder of: set gan.train_decoder false"] \
            if cfg.gan.train_decoder else []

    def condition(self, vae, maps):
        return maps

    @torch.no_grad()
    def predict(self, nets, maps):
        return signed_to_dem(unwrap(nets["g"])(maps)).clamp(0, 1)

    def export_parts(self, nets, trained):
        return {"generator": nets["g"]} if "gan" in trained else {}


class OnlyVAE(PaperKind):
    name = "only_vae"
    label = "Only VAE (the VAE decodes the DEM)"
    stages = ("vae",)
    parts = ("vae",)
    vae_out_channels = 1

    def _vae_losses(self, logits, maps, dems, mu, logvar):
        return vae_dem_loss(logits.float(), dems, mu.float(), logvar.float(), self.cfg.vae.gamma,
                            reduction="mean")

    @torch.no_grad()
    def predict(self, nets, maps):
        vae = unwrap(nets["vae"])
        return vae.decode(vae.encode(maps)[0])

    def dem_after_vae(self, stage):
        return True

    def export_parts(self, nets, trained):
        return {"vae": nets["vae"]} if "vae" in trained else {}


class TwoVAEs(PaperKind):
    name = "two_vaes"
    label = "Two VAEs (second decoder emits DEMs)"
    parts = ("vae", "dem_decoder")

    def build(self):
        nets = super().build()
        c = self.cfg
        nets["dd"] = TopoVAE(VAEConfig(image_size=c.image_size, width=c.vae.width,
                                       latent_dim=c.vae.latent_dim, out_channels=1))
        return nets

    @staticmethod
    def freeze_encoder(dd: TopoVAE, vae: TopoVAE) -> None:
        """The second VAE borrows the stage-1 encoder, frozen."""
        for name in ("encoder", "to_mu", "to_logvar"):
            getattr(dd, name).load_state_dict(getattr(vae, name).state_dict())
            for p in getattr(dd, name).parameters():
                p.requires_grad_(False)

    def train_epoch(self, stage, nets, loader, opts, bar=None):
        if stage == "vae":
            return super().train_epoch(stage, nets, loader, opts, bar)
        dd = nets["dd"]
        self.freeze_encoder(unwrap(dd), unwrap(nets["vae"]))   # idempotent: the encoder is frozen
        dd.train()
        for name in ("encoder", "to_mu", "to_logvar"):
            getattr(unwrap(dd), name).eval()  # frozen: no BatchNorm statistics updates either
        rows = []
        for maps, dems in self._batches(loader, self.cfg.gan.max_steps_per_epoch):
            with autocast(self.cfg, self.device):
                logits, mu, logvar = dd(maps, return_logits=True)
            losses = vae_dem_loss(logits.float(), dems, mu.float(), logvar.float(), self.cfg.vae.gamma,
                                  reduction="mean")
            opts["dd"].zero_grad(set_to_none=True)
            losses["bce"].backward()  # the KL term is constant: the encoder is frozen
            opts["dd"].step()
            rows.append({"dd_" + k: v.item() for k, v in losses.items()})
            if bar is not None:
                bar.update(1)
                bar.set_postfix(bce=f"{rows[-1]['dd_bce']:.4f}")
        return mean_rows(rows)

    def step_schedulers(self, stage, scheds):
        scheds["vae" if stage == "vae" else "dd"].step()

    def lr(self, stage, opts):
        return opts["vae" if stage == "vae" else "dd"].param_groups[0]["lr"]

    @torch.no_grad()
    def predict(self, nets, maps):
        mu, _ = unwrap(nets["vae"]).encode(maps)
        return unwrap(nets["dd"]).decode(mu)

    def export_parts(self, nets, trained):
        out = {"vae": nets["vae"]} if "vae" in trained else {}
        if "gan" in trained:
            out["dem_decoder"] = nets["dd"]
        return out


# ---------------------------------------------------------------------- inference

class PatchRuntime(Runtime):
    """The paper's models at inference: one patch, a vector latent."""

    latent = True

    @property
    def vae(self):
        """The VAE part, or None for kinds without one (TSynthNet)."""
        return self.parts.get("vae")

    def prepare(self, topo: np.ndarray) -> np.ndarray:
        return resize_map(topo, self.size, self.bands)

    @torch.inference_mode()
    def encode(self, maps):
        mu, logvar = self.vae.encode(self.tensor(maps))
        return mu, torch.exp(0.5 * logvar)

    @torch.inference_mode()
    def decode(self, z):
        recon = self.vae.decode(z)
        h = signed_to_dem(self.parts["generator"](recon)).clamp(0, 1)[:, 0]
        return h, _to_uint8(recon)


def _to_uint8(recon: torch.Tensor) -> np.ndarray:
    return (recon.permute(0, 2, 3, 1).cpu().numpy() * 255).round().astype(np.uint8)


class MapGeneratorRuntime(PatchRuntime):
    latent = False

    @torch.inference_mode()
    def heights(self, maps):
        return signed_to_dem(self.parts["generator"](self.tensor(maps))).clamp(0, 1)[:, 0]

    def encode(self, maps):
        return Runtime.encode(self, maps)

    def decode(self, z):
        return Runtime.decode(self, z)


class OnlyVAERuntime(PatchRuntime):
    @torch.inference_mode()
    def decode(self, z):
        return self.vae.decode(z)[:, 0], None


class TwoVAEsRuntime(PatchRuntime):
    @torch.inference_mode()
    def decode(self, z):
        return self.parts["dem_decoder"].decode(z)[:, 0], _to_uint8(self.vae.decode(z))


VAECGAN.runtime_class = PatchRuntime
TSynthNet.runtime_class = MapGeneratorRuntime
OnlyVAE.runtime_class = OnlyVAERuntime
TwoVAEs.runtime_class = TwoVAEsRuntime

"""Models: the stage-1 VAE over topographic maps, the stage-2 pix2pix networks, their losses,
the GAN training step, and self-describing model folders.

* :mod:`~terrasketch.models.vae`: ``VAEConfig``, ``TopoVAE``;
* :mod:`~terrasketch.models.pix2pix`: ``UNetConfig``, ``UNetGenerator``, ``PatchConfig``,
  ``PatchDiscriminator``, the 0..1 <-> -1..1 DEM mapping;
* :mod:`~terrasketch.models.losses`: ``vae_loss`` (the paper's channel-weighted loss),
  ``vae_dem_loss`` ("Only VAE"), the adversarial and L1 terms;
* :mod:`~terrasketch.models.gan_step`: ``gan_step`` (D update, then G with D frozen);
* :mod:`~terrasketch.models.io`: ``save_model``, ``load_model``, ``read_model_info``.
"""

from terrasketch.models._config import ConfigError
from terrasketch.models.gan_step import gan_step
from terrasketch.models.io import ModelInfo, build_model, load_model, read_model_info, save_model
from terrasketch.models.losses import adversarial_loss, kl_per_image, l1_loss, vae_dem_loss, vae_loss
from terrasketch.models.pix2pix import (
                                        PatchConfig,
                                        PatchDiscriminator,
                                        UNetConfig,
                                        UNetGenerator,
                                        dem_to_signed,
                                        signed_to_dem,
)
from terrasketch.models.vae import TopoVAE, VAEConfig

__all__ = [
    "ConfigError", "ModelInfo", "PatchConfig", "PatchDiscriminator", "TopoVAE", "UNetConfig",
    "UNetGenerator", "VAEConfig", "adversarial_loss", "build_model", "dem_to_signed", "gan_step",
    "kl_per_image", "l1_loss", "load_model", "read_model_info", "save_model", "signed_to_dem",
    "vae_dem_loss", "vae_loss",
]

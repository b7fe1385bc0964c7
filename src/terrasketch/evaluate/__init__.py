"""Evaluation: per-patch metrics of generated DEMs against the true ones, and summaries.

:mod:`terrasketch.evaluate.metrics` holds the definitions (true MSE on 0..255, the authors'
uint8 "paper protocol" MSE for comparison only, RMSE/MAE in metres, slope error, SSIM,
sketch fidelity of ridges/valleys and bands) and the bootstrap summaries.
"""

from terrasketch.evaluate.metrics import (
                                          OPENCV_GAUSS5,
                                          band_agreement,
                                          default_tolerance_px,
                                          gaussian_blur5_u8,
                                          mae,
                                          mae_m,
                                          minmax01,
                                          mse_255,
                                          mse_paper_protocol,
                                          patch_metrics,
                                          pred_in_metres,
                                          rmse,
                                          rmse_m,
                                          sketch_fidelity,
                                          slope_deg,
                                          slope_error_deg,
                                          ssim,
                                          stroke_scores,
                                          summarise,
                                          summarise_table,
                                          to_metres,
)

__all__ = ["OPENCV_GAUSS5", "band_agreement", "default_tolerance_px", "gaussian_blur5_u8", "mae",
           "mae_m", "minmax01", "mse_255", "mse_paper_protocol", "patch_metrics",
           "pred_in_metres", "rmse", "rmse_m", "sketch_fidelity", "slope_deg", "slope_error_deg",
           "ssim", "stroke_scores", "summarise", "summarise_table", "to_metres"]

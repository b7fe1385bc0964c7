"""Datasets from real DEMs: the packaged-source catalogue, building, pairs and the torch Dataset.

``terrasketch.data.dataset`` (torch) is imported on its own so the rest needs no torch.
"""

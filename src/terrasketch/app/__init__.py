"""The browser app: ``server.py`` (FastAPI endpoints over the pipeline), ``uploads.py``
(checking uploads in memory) and the page in ``static/``; ``terrasketch serve`` runs it."""

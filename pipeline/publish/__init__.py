"""The `publish` stage: a Hugging Face dataset repository built from a run's records (`build`;
the manifest's format is pipeline/manifest.py)."""

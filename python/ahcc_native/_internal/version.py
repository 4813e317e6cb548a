"""The package version (one place: ``ahcc_native.__version__`` and the bundles ``ahcc fit`` writes)."""

__version__ = "0.1.0"

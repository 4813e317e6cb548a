"""Helpers every layer shares and no user imports: argument checks, memory layout, errors, the progress bar.
Private: the public names (``CascadeError``) are re-exported by ``ahcc_native``."""

"""The cascade engine: OpenCV cascade files (``cascade_model``), the native classifier (``cascade``) and
its kernels with validated arguments (``kernels``: integral images, exact resize, grey, grouping)."""

"""The AHCC pipeline: colour profiles and masks, the field hull, candidate bands, Hough circles, the
``Detector`` (``detector``), model bundles (``bundle``) and the bundled models (``registry``)."""

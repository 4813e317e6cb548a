"""Training: positives and ``.vec`` files (``samples``), the boosted cascade trainer (``cascade``) and the
whole recipe from labelled frames to a model bundle (``fit``, which scores operating points with ``evaluate``)."""

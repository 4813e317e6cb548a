"""Measuring: detection metrics and the eval runner (``metrics``), colour calibration (``calibrate``),
the latency protocol (``bench``), reports (``report``) and the cv2-composed baseline (``baseline``)."""

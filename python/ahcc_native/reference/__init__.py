"""NumPy reference implementations: the executable specification of every native kernel.

Each function reproduces OpenCV 4.x bit for bit (see ``tests/test_reference.py``) and states
its rounding and border rules in its docstring. They favour clarity over speed.
"""

from .cascade import CascadeClassifier
from .field_mask import field_hull, field_mask
from .group_rectangles import group_rectangles
from .hough import hough_circles
from .hsv_mask import hsv_mask
from .integral import integral
from .median_value import median_value
from .morphology import morph_binary
from .pipeline import Detector, analysis_image
from .resize import bgr_to_gray, resize_linear_exact
from .run_labels import run_labels

__all__ = ["CascadeClassifier", "integral", "resize_linear_exact", "bgr_to_gray", "group_rectangles", "hsv_mask",
           "hough_circles", "field_hull", "field_mask", "Detector", "analysis_image", "morph_binary", "run_labels",
           "median_value"]

"""Type stubs of the compiled module (private: use the ahcc_native package).

One submodule per layer, as in ``cpp/src/<layer>/``: ``engine`` (cascade evaluation, integral images,
exact resize, grouping), ``pipeline`` (colour, field, morphology, Hough, candidates, ``detect_balls``),
``train`` (feature pools, boosting, mining) and ``stream`` (the C++ ROS node's plan detector and
tracker, bound for the tests). The SIMD level, which all of them follow, is here.
"""

from . import engine as engine
from . import pipeline as pipeline
from . import train as train
from . import stream as stream

def simd_level() -> str: ...
def best_simd_level() -> str: ...
def set_simd_level(name: str) -> str: ...

"""The paper's method, one module per step (sections 2-3.4), and :class:`MotionModel`, which
runs them all:

* steps 1-2, :mod:`.shapes`: shape vectors and alignment;
* step 3, :mod:`.pdm`: the linear Point Distribution Model;
* step 4, :mod:`.clustering`: k-means cost curve and the natural number of clusters;
* steps 1-4 together, :mod:`.space`: the shape space (:class:`ShapeSpace`), fitted once for
  every k;
* step 5, :mod:`.csspdm`: fuzzy k-means and one PCA patch per cluster;
* steps 6-7, :mod:`.markov`: the transition matrix and the highest-probability cycle;
  :mod:`.periods`: the data's period and the model's;
* steps 5-7 together, :mod:`.at_k`: the model at k (:class:`ModelAtK`), what
  :meth:`ShapeSpace.at` returns, frozen;
* step 8, :mod:`.playback`: key frames, interpolation, projection, synthesis;
* :mod:`.model`: :class:`MotionModel`, the space and its model at k as one estimator;
  :mod:`.report`: a model's warnings and summary.

This layer imports only :mod:`paper_lib.data` and the package's helpers, never the
analyses or the presentation.
"""

from .at_k import ModelAtK
from .model import MotionModel
from .space import ShapeSpace

__all__ = ["MotionModel", "ModelAtK", "ShapeSpace"]

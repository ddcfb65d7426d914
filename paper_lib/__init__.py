"""paper_lib: a reproducible replication of R. Bowden (2000), *Learning Statistical Models of
Human Motion* (IEEE Workshop on Human Modeling, Analysis and Synthesis).

The modules follow the paper's steps: :mod:`bvh` and :mod:`data` (the training data),
:mod:`shapes` (shape vectors and alignment), :mod:`pdm` (the linear PDM), :mod:`clustering`
(k-means cost curve, natural number of clusters), :mod:`csspdm` (fuzzy k-means and local
PCA patches), :mod:`markov` (transition matrix, highest-probability path), :mod:`periods`,
:mod:`playback` (key frames, interpolation, projection) and :mod:`model` (all of it).
"""

from .bvh import Motion, Skeleton, forward_kinematics, read_bvh
from .data import fetch_trial, load_trial, registry
from .errors import PaperLibError

__all__ = ["Motion", "Skeleton", "forward_kinematics", "read_bvh", "fetch_trial", "load_trial",
           "registry", "PaperLibError"]

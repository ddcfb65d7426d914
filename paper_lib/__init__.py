"""paper_lib: a reproducible replication of R. Bowden (2000), *Learning Statistical Models of
Human Motion* (IEEE Workshop on Human Modeling, Analysis and Synthesis).

Layers, each importing only those before it:

* :mod:`paper_lib.data`: BVH files and the checksummed registry of CMU trials;
* :mod:`paper_lib.method`: the paper's steps, one module each, and :class:`MotionModel`;
* :mod:`paper_lib.analysis`: the claims, the replication's data sets, and the studies beyond
  the paper (synthesis, sensitivity, generalisation, a peer model);
* :mod:`paper_lib.present`: figures, renders and tables;

beside :mod:`paper_lib.paper` (the paper's own numbers), :mod:`paper_lib.errors` and the
command line (``python -m paper_lib``).
"""

from .data import Motion, fetch_trial, load_trial, read_bvh, registry
from .errors import PaperLibError
from .method import MotionModel

__all__ = ["MotionModel", "Motion", "read_bvh", "load_trial", "fetch_trial", "registry", "PaperLibError"]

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

__all__ = ["MotionModel", "ShapeSpace", "ModelAtK", "Motion", "read_bvh", "load_trial", "fetch_trial", "registry",
           "PaperLibError"]
_HOME = {"MotionModel": "method", "ShapeSpace": "method", "ModelAtK": "method", "Motion": "data", "read_bvh": "data", "load_trial": "data", "fetch_trial": "data",
         "registry": "data", "PaperLibError": "errors"}


def __getattr__(name):
    """The public names, imported on first use: ``import paper_lib`` alone loads neither numpy
    nor scikit-learn (the command line's ``--help`` and the test plugin stay light)."""
    if name not in _HOME:
        raise AttributeError(f"module 'paper_lib' has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(f".{_HOME[name]}", __name__), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(list(globals()) + __all__)

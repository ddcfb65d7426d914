"""The whole method in one scikit-learn-style estimator (sections 2-3.4), for users.

``MotionModel(**params).fit(motions)`` fits the shape space of steps 1-4
(:class:`~paper_lib.method.space.ShapeSpace`) and asks it for the model at k (steps 5-7:
:meth:`ShapeSpace.at <paper_lib.method.space.ShapeSpace.at>`, a frozen
:class:`~paper_lib.method.at_k.ModelAtK`), and reads as that model: ``MotionModel().fit(walk).cycle_``
is the cycle of the walk's model at its natural k. Its parameters are the shape space's and those
of ``at``, written there once; ``n_clusters`` is ``at``'s k.
"""

from __future__ import annotations

import inspect

from ..errors import ParameterError
from .at_k import check_at
from .space import ShapeSpace


def _parameters() -> dict:
    """{name: default}: the shape space's parameters, then ``n_clusters`` and ``at``'s own."""
    space = inspect.signature(ShapeSpace.__init__).parameters
    at = inspect.signature(ShapeSpace.at).parameters
    out = {name: p.default for name, p in space.items() if name != "self"}
    out["n_clusters"] = at["k"].default
    return out | {name: p.default for name, p in at.items() if p.kind is p.KEYWORD_ONLY}


#: MotionModel's parameters and their defaults, read from where they are written.
PARAMETERS = _parameters()
SPACE_PARAMETERS = tuple(name for name in inspect.signature(ShapeSpace.__init__).parameters if name != "self")


def split(params: dict) -> tuple[dict, int | None, dict]:
    """MotionModel parameters (any subset) as (the shape space's, ``n_clusters``, ``at``'s)."""
    unknown = sorted(set(params) - set(PARAMETERS))
    if unknown:
        raise ParameterError(f"no parameter {', '.join(map(repr, unknown))}; the parameters are {', '.join(PARAMETERS)}")
    space = {name: v for name, v in params.items() if name in SPACE_PARAMETERS}
    at = {name: v for name, v in params.items() if name not in SPACE_PARAMETERS and name != "n_clusters"}
    return space, params.get("n_clusters"), at


class MotionModel:
    """Learnt statistical model of a (cyclic) human motion: a shape space and its model at k.

    Parameters
    ----------
    alignment, variance_kept, size, k_max, rule, tol, bound, n_init, random_state, fps, progress
        Steps 1-4: see :class:`~paper_lib.method.space.ShapeSpace`.
    n_clusters : int or None, default None
        Clusters of the CSSPDM; None uses the natural k of the cost curve.
    order, fuzziness, patch_variance_kept
        Steps 5-7: see :meth:`ShapeSpace.at <paper_lib.method.space.ShapeSpace.at>`.

    Attributes
    ----------
    space_ : ShapeSpace
        The fitted shape space of steps 1-4, shared by the model at every k
        (``model.space_.at(k)``).
    model_ : ModelAtK
        The model at ``n_clusters`` (or the natural k). Every attribute and method of it (and,
        through it, of the space: ``reduced_``, ``cost_curve_``, ...) is read on the estimator
        too: ``cycle_``, ``transitions_``, ``key_frames()``, ``synthesize()``, ``summary()``, ...
    """

    def __init__(self, **params):
        split(params)  # every name is a parameter
        for name, default in PARAMETERS.items():
            setattr(self, name, params.get(name, default))

    __init__.__signature__ = inspect.Signature(
        [inspect.Parameter("self", inspect.Parameter.POSITIONAL_OR_KEYWORD)]
        + [inspect.Parameter(name, inspect.Parameter.KEYWORD_ONLY, default=d) for name, d in PARAMETERS.items()])

    def get_params(self) -> dict:
        """The constructor's parameters, as scikit-learn's estimators give them."""
        return {name: getattr(self, name) for name in PARAMETERS}

    def fit(self, motions) -> "MotionModel":
        """Steps 1-4 (a new shape space), then steps 5-7 on it at ``n_clusters``."""
        space, k, at = split(self.get_params())
        if k is not None:  # a bad k fails before anything is fitted
            check_at(k, **at)
        self.space_ = ShapeSpace(**space).fit(motions)
        self.model_ = self.space_.at(k, **at)
        return self

    def __getattr__(self, name):
        if name.startswith("__") or name in ("space_", "model_"):
            raise AttributeError(name)
        if "model_" not in self.__dict__:
            raise AttributeError(f"MotionModel has no {name!r} before fit (call fit first)")
        return getattr(self.__dict__["model_"], name)

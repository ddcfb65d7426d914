"""Reproducing the committed outputs: the notebook runner behind ``make figures``
(:mod:`.notebooks`), the tolerance regenerated outputs and figures are compared with
(:mod:`.tolerance`, the same rule for ``make test`` and ``make figures``), and the README's and
the docs pages' copies of notebook outputs (:mod:`.blocks`)."""

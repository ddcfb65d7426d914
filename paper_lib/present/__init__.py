"""Presentation: matplotlib figures and the deterministic figure writer (:mod:`.figures`),
off-screen pyvista renders (:mod:`.render`) and Markdown tables (:mod:`.tables`). The top
layer: it may import the method and the analyses, and nothing imports it but the command line
and the notebooks."""

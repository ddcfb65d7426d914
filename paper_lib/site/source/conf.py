# Sphinx configuration of the replication's website (paper_lib/site/__init__.py stages it).
# Everything is read offline: no theme, script or font comes from the network.

project = "paper_lib: Bowden (2000) replicated"
author = "the paper_lib developers"
copyright = "2026, the paper_lib developers; data: CMU Graphics Lab Motion Capture Database"
extensions = ["myst_nb", "sphinx.ext.autodoc", "sphinx.ext.autosummary", "numpydoc", "sphinxarg.ext"]
exclude_patterns = ["README.md", "_generated", "_extra", "notebooks/README.md", "notebooks/_download"]
html_extra_path = ["_extra"]
html_theme = "furo"
html_title = "Bowden (2000), replicated"
html_static_path = ["_static"]
# Notebook outputs stay inside their box: printed lines wrap, wide tables scroll in their block.
html_css_files = ["paper_lib.css"]
# A link to a figure opens it rather than downloading it.
html_js_files = ["paper_lib.js"]
html_favicon = "_static/favicon.svg"  # or the browser asks the server for /favicon.ico
html_show_sourcelink = False

# The notebooks are shown as committed: their outputs are the results.
nb_execution_mode = "off"
# No widget manager from a CDN: the explorer's widgets show their static text, and the site says
# where the live explorer is.
nb_ipywidgets_js = {}
nb_merge_streams = True
# Markdown outputs (the notebooks' tables) are parsed as MyST, which has tables; CommonMark, the
# default, has none and leaves them as raw pipe text.
nb_render_markdown_format = "myst"
myst_heading_anchors = 3
myst_enable_extensions = ["colon_fence"]
suppress_warnings = ["myst.header"]

autodoc_member_order = "bysource"
autodoc_typehints = "none"
autodoc_default_options = {"members": True, "undoc-members": False}
numpydoc_show_class_members = False
numpydoc_validation_checks = set()
html_copy_source = False

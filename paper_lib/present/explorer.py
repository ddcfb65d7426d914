"""An explorer for teaching: change the trial, the variance kept, the alignment, the natural-k
rule's tolerance and k, and watch the cost curve, the patches, the transition matrix, the key
frames and the periods follow (notebook 13).

Steps 1-4 (shape vectors, linear PDM, cost curve: the :class:`~paper_lib.method.space.ShapeSpace`)
are fitted once per trial, variance kept and alignment and cached; the tolerance only re-reads
the cost curve; a change of k asks the space for the model at k, which refits steps 5-7 alone
(:meth:`ShapeSpace.at <paper_lib.method.space.ShapeSpace.at>`), so the panels redraw in well
under a second. :meth:`Explorer.figure` and :meth:`Explorer.summary`
draw without widgets (for nbval and the committed outputs); :meth:`Explorer.widget` adds the
ipywidgets controls when run live, and a 3D panel (:meth:`Explorer.scene_html`, switched on by
its button): the trajectory you can turn, a standalone vtk.js page in an iframe that needs no
network. It shows only where the widgets run (JupyterLab, Notebook, VS Code with a kernel); on
a static page (the website, GitHub) the panels are the saved pictures, and the site has its own
3D page.
"""

from __future__ import annotations

from functools import lru_cache
from html import escape

import matplotlib.pyplot as plt
import numpy as np

from ..analysis.sensitivity import TOLERANCES
from ..data import load_trial, registry
from ..errors import ParameterError
from ..method.clustering import natural_k
from ..method.shapes import ALIGNMENTS
from ..method.space import ShapeSpace
from . import render
from .figures import plot_cost_curve, plot_patches, plot_transitions, stick_figures, styled

VARIANCES = (0.8, 0.9, 0.95, 0.99)
SUMMARY_CLASS = "paper-lib-explorer-summary"  # the browser test reads this text
PANEL_CLASS = "paper-lib-explorer-3d"  # and looks for the 3D panel's canvas here


@lru_cache(maxsize=32)
def _space(trial: str, variance_kept: float, alignment: str) -> ShapeSpace:
    return ShapeSpace(variance_kept=variance_kept, alignment=alignment).fit(load_trial(trial))


class Explorer:
    """The model of one registered trial under the settings a student changes.

    Parameters: ``trial`` (a registered trial id), ``variance_kept``, ``alignment``, ``tol`` (the
    natural-k rule's tolerance) and ``k`` (None: the natural k at that tolerance).
    """

    def __init__(self, trial="16_32", variance_kept=0.95, alignment="root-horizontal", tol=0.01, k=None):
        self.trial = trial
        self.variance_kept = variance_kept
        self.alignment = alignment
        self.tol = tol
        self.k = k

    def _check(self):
        if self.trial not in registry():
            raise ParameterError(f"trial must be one of {', '.join(sorted(registry()))}; got {self.trial!r}")
        if self.alignment not in ALIGNMENTS:
            raise ParameterError(f"alignment must be one of {', '.join(ALIGNMENTS)}; got {self.alignment!r}")

    @property
    def space(self) -> ShapeSpace:
        """Steps 1-4 of the trial under the settings (fitted once, then cached)."""
        self._check()
        return _space(self.trial, float(self.variance_kept), self.alignment)

    @property
    def natural_k(self) -> int:
        c = self.space.cost_curve_
        return natural_k(c.ks, c.costs, c.rule, self.tol)

    @property
    def model(self):
        """The model at k (or at the natural k of the tolerance)."""
        return self.space.at(self.natural_k if self.k is None else int(self.k))

    def summary(self) -> str:
        """One line: k, the cycle and the model's period against the data's."""
        m = self.model
        error = m.period_error()
        period = (f"model period {m.cycle_period_frames_:.1f} frames against the data's {m.data_period_frames_} "
                  f"({error:+.1%})" if error is not None else "no period to compare")
        return (f"{self.trial}: {m.n_modes_} modes, natural k {self.natural_k} (tol {self.tol:g}), "
                f"k = {m.n_clusters_}: cycle of {len(m.cycle_)} clusters {list(m.cycle_)}; {period}")

    @styled
    def figure(self):
        """Cost curve (k marked), patches over the reduced data, the transition matrix ordered
        along the cycle, and the key frames as stick figures."""
        m = self.model
        fig = plt.figure(figsize=(11, 7.2))
        grid = fig.add_gridspec(2, 3, height_ratios=(1, 0.8))
        plot_cost_curve(m.cost_curve_, fig.add_subplot(grid[0, 0]),
                        [(self.natural_k, f"natural k = {self.natural_k}", {"color": "C3", "lw": 1}),
                         (m.n_clusters_, f"k = {m.n_clusters_}", {"color": "C0", "lw": 1.5, "ls": "--"})],
                        xlabel="k", title="cost curve")
        ax = plot_patches(m, fig.add_subplot(grid[0, 1]))
        keys = m.key_frames()
        if len(keys):
            loop = np.vstack([keys, keys[:1]])
            ax.plot(loop[:, 0], loop[:, 1], "r-", lw=1.5)
        ax.set(xlabel="b1", ylabel="b2", title="patches (±3√λ) and the cycle (red)")
        ax.set_aspect("equal", "datalim")
        plot_transitions(m.transitions_, fig.add_subplot(grid[0, 2]), m.cycle_order(), title="p_ij, ordered along the cycle")
        ax = fig.add_subplot(grid[1, :])
        if len(keys):
            stick_figures(ax, m.poses(keys), m.body_, labels=[f"C{s}: {d:.0f} fr"
                                                              for s, d in zip(m.cycle_, m.cycle_dwell_times())])
        ax.set_title("key frames: cluster means round the cycle, frames per visit")
        fig.tight_layout()
        return fig

    def scene_html(self) -> str:
        """The trajectory through modes 1-3 with the cycle's key frames (Figure 8) as a page you
        can turn (:func:`~paper_lib.present.render.scene_html`)."""
        m = self.model
        return render.scene_html(render.trajectory_scene(m.reduced_[:, :3], m.key_frames()[:, :3], size=(700, 480)))

    def widget(self):
        """ipywidgets controls and the panels, redrawn on every change (needs a live kernel)."""
        import ipywidgets as w
        from IPython.display import display

        controls = {
            "trial": w.Dropdown(options=sorted(registry()), value=self.trial, description="trial"),
            "variance_kept": w.SelectionSlider(options=VARIANCES, value=self.variance_kept, description="variance"),
            "alignment": w.Dropdown(options=ALIGNMENTS, value=self.alignment, description="alignment"),
            "tol": w.SelectionSlider(options=TOLERANCES, value=self.tol, description="tolerance"),
            "k": w.IntSlider(value=self.model.n_clusters_, min=2, max=40, description="k", continuous_update=False),
        }
        natural = w.Button(description="k = natural k")
        show_3d = w.ToggleButton(value=False, description="3D panel", tooltip="the trajectory in 3D (a second per redraw)")
        summary = w.HTML(self.summary())
        summary.add_class(SUMMARY_CLASS)
        out = w.Output()
        panel = w.HTML()
        panel.add_class(PANEL_CLASS)

        def draw_3d(*_):
            panel.value = (f'<iframe srcdoc="{escape(self.scene_html(), quote=True)}" width="100%" height="490" '
                           'style="border: 0"></iframe>' if show_3d.value else "")

        def redraw(*_):
            for name, control in controls.items():
                setattr(self, name, control.value)
            summary.value = self.summary()
            with out:
                out.clear_output(wait=True)
                display(self.figure())
                plt.close("all")
            draw_3d()

        def to_natural(_):
            self.k = None
            controls["k"].value = self.natural_k

        for control in controls.values():
            control.observe(redraw, names="value")
        natural.on_click(to_natural)
        show_3d.observe(draw_3d, names="value")
        redraw()
        return w.VBox([w.HBox([controls["trial"], controls["alignment"], controls["variance_kept"]]),
                       w.HBox([controls["tol"], controls["k"], natural, show_3d]), summary, out, panel])

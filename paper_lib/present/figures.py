"""The paper's figures, one function each, named by the figure it draws, the panels they are
made of, and a deterministic figure writer.

The ``plot_*`` functions draw one panel on a matplotlib Axes (a new one when ``ax`` is None)
from values (a cost curve, a transition matrix and an order, a model's patches), so that the
figures and the explorer (:mod:`.explorer`) draw the same panel the same way. Each ``figNN_*``
function takes fitted models and returns a matplotlib Figure drawn in the project's style
(:data:`STYLE`, applied to that figure only: importing this module changes no global setting);
``publish`` writes it to ``figures/`` (or ``$PAPER_LIB_FIGURES_DIR``) as PNG and SVG with no
timestamps or software strings, so the files are byte-identical from run to run.
"""

from __future__ import annotations

import functools

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Polygon

from .. import paper
from ..repro.tolerance import figure_files, figures_dir
from .render import SIDE_COLOURS, render_strip, render_trajectory, side_of

#: The figures' matplotlib settings (the SVG hash salt keeps element ids the same run to run).
STYLE = {"svg.hashsalt": "paper_lib", "figure.dpi": 100, "savefig.dpi": 100, "font.size": 9, "axes.titlesize": 10}
FORMATS = {"png": {"Software": None}, "svg": {"Date": None, "Creator": None}}


def styled(draw):
    """A figure function drawn under :data:`STYLE`."""
    @functools.wraps(draw)
    def wrapper(*args, **kwargs):
        with plt.rc_context(STYLE):
            return draw(*args, **kwargs)

    return wrapper


def publish(fig, name: str):
    """Write ``name``.png and ``name``.svg and return fig: kept or replaced together by the
    figure rule of :mod:`.reference` (under the test suite, checked against the committed
    figures; under ``make figures``, the committed files stay unless the figure changed)."""
    out = figures_dir()
    out.mkdir(parents=True, exist_ok=True)
    with figure_files(*(out / f"{name}.{fmt}" for fmt in FORMATS)) as tmps, plt.rc_context(STYLE):
        for tmp, (fmt, metadata) in zip(tmps, FORMATS.items()):
            fig.savefig(tmp, format=fmt, metadata=metadata)
    plt.close(fig)
    return fig


def _image_axes(ax, image, title=None):
    ax.imshow(image, interpolation="nearest")
    ax.set_axis_off()
    if title:
        ax.set_title(title, loc="left")


def _strip_labels(ax, labels):
    n = len(labels)
    for i, text in enumerate(labels):
        ax.text((i + 0.5) / n, -0.02, text, transform=ax.transAxes, ha="center", va="top", fontsize=8)


def _strip_figure(rows):
    """rows: (title, image, labels) per row, stacked."""
    widths = max(img.shape[1] for _, img, _ in rows)
    height = sum(img.shape[0] + 60 for _, img, _ in rows)
    fig, axes = plt.subplots(len(rows), 1, figsize=(widths / 100, height / 100), squeeze=False)
    for ax, (title, image, labels) in zip(axes[:, 0], rows):
        _image_axes(ax, image, title)
        _strip_labels(ax, labels)
    fig.subplots_adjust(left=0.01, right=0.99, top=0.95, bottom=0.04, hspace=0.35)
    return fig


def stick_figures(ax, poses, body, labels=(), spacing=None):
    """Poses (n, J, 3) as 2D stick figures seen from the subject's left (forward to the right,
    up), side by side: a fast drawing for notebooks that redraw often."""
    poses = np.asarray(poses, dtype=float)
    placed = poses - poses[:, :1] * np.array([1.0, 0.0, 1.0])
    width = np.ptp(placed[..., 2]) if len(placed) else 1.0
    spacing = spacing or 1.3 * max(width, 0.35 * np.ptp(placed[..., 1]))
    for i, pose in enumerate(placed):
        for j, p in enumerate(body.parents):
            if p >= 0:
                ax.plot(pose[[p, j], 2] + i * spacing, pose[[p, j], 1], color=SIDE_COLOURS[side_of(body.names[j])], lw=1.6)
        if i < len(labels):
            ax.text(i * spacing, placed[..., 1].min() - 0.08 * np.ptp(placed[..., 1]), labels[i], ha="center",
                    va="top", fontsize=7)
    ax.set_aspect("equal")
    ax.set_axis_off()


# --- Figures 2, 3: the training motions ---------------------------------------------------

@styled
def fig02_training_strip(motion, n_poses=8, title="", frames=None):
    """Figures 2 and 3: poses sampled evenly through a trial, or at the given ``frames``."""
    idx = np.linspace(0, motion.n_frames - 1, n_poses).round().astype(int) if frames is None else np.asarray(frames)
    image = render_strip(motion.positions[idx], motion.body)
    return _strip_figure([(title, image, [f"{i * motion.frame_time:.2f} s" for i in idx])])


# --- Figures 4, 5: the linear PDM ---------------------------------------------------------

@styled
def fig04_spectrum(models: dict, n_show=15):
    """Figure 4 (lost): eigenvalue spectrum and cumulative variance of the linear PDMs."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.4))
    for (label, m), marker in zip(models.items(), "osd^"):
        frac = m.spectrum_ / m.spectrum_.sum()
        modes = np.arange(1, n_show + 1)
        a.semilogy(modes, frac[:n_show], marker=marker, ms=4, label=label)
        b.plot(modes, np.cumsum(frac)[:n_show], marker=marker, ms=4,
               label=f"{label}: t = {m.n_modes_}")
    a.set(xlabel="mode j", ylabel="lambda_j / sum lambda", title="(a) eigenvalue spectrum")
    kept = next(iter(models.values())).variance_kept
    b.axhline(kept, color="k", lw=0.8, ls="--")
    b.text(n_show, kept, f"variance kept {kept:.0%}", ha="right", va="bottom", fontsize=8)
    b.set(xlabel="modes kept t", ylabel="cumulative variance", title="(b) variance kept", ylim=(0, 1.02))
    a.legend(fontsize=8)
    b.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    return fig


#: Figure 5's shapes along a mode, in units of the mode's sqrt(lambda).
MODE_STEPS = (-3, -1.5, 0, 1.5, 3)


def along_mode(eigenvalues, j: int, steps=MODE_STEPS) -> np.ndarray:
    """The coefficients b (len(steps), t) of the shapes along mode ``j`` of a PDM with these
    ``eigenvalues``: each step x sqrt(lambda_j) on mode j, every other mode at 0 (the mean)."""
    B = np.zeros((len(steps), len(eigenvalues)))
    B[:, j] = np.asarray(steps, dtype=float) * np.sqrt(eigenvalues[j])
    return B


@styled
def fig05_modes(model, n_modes=3, steps=MODE_STEPS, title=""):
    """Figure 5 (lost): the main linear modes, each from -3 to +3 sqrt(lambda_j)."""
    rows = []
    for j in range(min(n_modes, model.n_modes_)):
        B = along_mode(model.spectrum_[:model.n_modes_], j, steps)
        image = render_strip(model.poses(B), model.body_)
        share = model.spectrum_[j] / model.spectrum_.sum()
        rows.append((f"{title} mode {j + 1} ({share:.0%} of the variance)", image,
                     [f"{s:+g} sqrt(lambda)" if s else "mean" for s in steps]))
    return _strip_figure(rows)


def _axes(ax):
    return plt.subplots()[1] if ax is None else ax


def plot_cost_curve(curve, ax=None, marks=(), **labels):
    """The cost curve: cost(k) / cost(1) against k, on a log scale, with a vertical line at each
    of ``marks``, (k, legend label, line properties) (Figure 6, the explorer); ``labels`` (title,
    xlabel, ...) set on the axes."""
    ax = _axes(ax)
    ax.plot(curve.ks, curve.costs / curve.costs[0], "k.-", ms=3)
    for k, label, line in marks:
        ax.axvline(k, label=label, **line)
    ax.set(yscale="log", ylabel="cost(k) / cost(1)", **labels)
    if marks:
        ax.legend(fontsize=8)
    return ax


def plot_transitions(P, ax=None, order=None, **labels):
    """A transition matrix as a grey-scale image (dark = probable), its states in ``order``
    (None: by id) (Figure 9, the explorer); ``labels`` (title, ...) set on the axes."""
    ax = _axes(ax)
    order = np.arange(len(P)) if order is None else np.asarray(order)
    ax.imshow(np.asarray(P)[np.ix_(order, order)], cmap="gray_r", vmin=0, vmax=1, interpolation="nearest")
    ax.set(xlabel="C_j at t", ylabel="C_i at t-1", **labels)
    return ax


# --- Figure 6: cost curves ----------------------------------------------------------------

#: How Figure 6 marks the natural k (our rule) and the paper's.
NATURAL_LINE, PAPER_LINE = {"color": "C3", "lw": 1.2}, {"color": "C0", "lw": 1.2, "ls": "--"}


@styled
def fig06_cost_curves(models: dict, paper_k: dict):
    """Figure 6: k-means cost against k, natural k (our rule) and the paper's k marked."""
    fig, axes = plt.subplots(2, len(models), figsize=(4 * len(models), 5.6), squeeze=False, sharex=True)
    for col, (label, m) in enumerate(models.items()):
        c = m.cost_curve_
        ax, gx = axes[0, col], axes[1, col]
        marks = [(c.natural_k, f"natural k (rule) = {c.natural_k}", NATURAL_LINE)]
        if label in paper_k:
            marks.append((paper_k[label], f"paper's k = {paper_k[label]}", PAPER_LINE))
        plot_cost_curve(c, ax, marks, title=f"{label}: cost")
        gx.bar(c.ks[:-1], c.gains / c.costs[0], width=0.8, color="0.6")
        gx.axhline(c.tol, color="C3", lw=1, ls=":", label=f"tol = {c.tol:.0%} of cost(1)")
        gx.axvline(c.natural_k, color="C3", lw=1.2)
        gx.set(yscale="log", xlabel="k", ylabel="gain(k) / cost(1)", title="what cluster k+1 buys")
        gx.legend(fontsize=8)
    fig.tight_layout()
    return fig


# --- Figure 7 and Figure 1: the CSSPDM ----------------------------------------------------

def plot_patches(model, ax=None):
    """A fitted model's patches over its reduced data (:func:`draw_patches`; Figure 7, the explorer)."""
    return draw_patches(model.reduced_, model.patches_, ax)


def draw_patches(B, patches, ax=None):
    """The reduced data B (modes 1, 2) as grey dots and each patch's +-bound sqrt(lambda) box as
    a rectangle along its first two local modes."""
    ax = _axes(ax)
    ax.plot(B[:, 0], B[:, 1], ".", ms=2, color="0.55")
    for k, patch in enumerate(patches):
        if len(patch.bounds):
            ax.add_patch(Polygon(patch.corners(), closed=True, fill=False, lw=0.9, color=f"C{k % 10}"))
    return ax


def draw_cycle(B, keys, ax=None):
    """The reduced data B (modes 1, 2) as a grey line and a cycle's key frames ``keys`` (in
    cycle order) joined in turn and back to the first, in red (step 7 of the method)."""
    ax = _axes(ax)
    ax.plot(B[:, 0], B[:, 1], "-", lw=0.6, color="0.6")
    loop = np.vstack([keys, keys[:1]])
    ax.plot(loop[:, 0], loop[:, 1], "o-", color="#c0392b", lw=1.5, ms=5)
    ax.set(xlabel="b1", ylabel="b2")
    return ax


@styled
def fig07_constraints(models: dict):
    """Figure 7: reduced data (modes 1, 2) with every cluster's bounds as a rectangle."""
    fig, axes = plt.subplots(1, len(models), figsize=(4.6 * len(models), 4.2), squeeze=False)
    for ax, (label, m) in zip(axes[0], models.items()):
        plot_patches(m, ax)
        ax.set(title=f"{label}: {m.n_clusters_} clusters", xlabel="b1", ylabel="b2")
        ax.set_aspect("equal", "datalim")
    fig.tight_layout()
    return fig


@styled
def fig01_csspdm(model, n_patches=7, title=""):
    """Figure 1: the learnt CSSPDM: patch means with +-3 sqrt(lambda_1) along the first local
    mode ghosted behind them, for patches taken in order round the cycle."""
    cycle = list(model.cycle_) or list(range(model.n_clusters_))
    chosen = [cycle[i] for i in np.linspace(0, len(cycle) - 1, min(n_patches, len(cycle))).round().astype(int)]
    B, slots, alpha = [], [], []
    for slot, s in enumerate(chosen):
        p = model.patches_[s]
        for sign, a in ((-1, 0.3), (1, 0.3), (0, 1.0)):
            B.append(p.mean + (sign * p.bounds[0] * p.modes[0] if len(p.bounds) else 0))
            slots.append(slot)
            alpha.append(a)
    image = render_strip(model.poses(np.array(B)), model.body_, slots=slots, alpha=alpha)
    return _strip_figure([(title, image, [f"patch {s}" for s in chosen])])


# --- Figure 8: trajectory through reduced shape space -------------------------------------

@styled
def fig08_trajectory(model, title=""):
    """Figure 8: the trajectory through the first three modes, with the cycle's key frames."""
    image = render_trajectory(model.reduced_[:, :3], model.key_frames()[:, :3])
    fig, ax = plt.subplots(figsize=(image.shape[1] / 100, image.shape[0] / 100 + 0.4))
    _image_axes(ax, image, title)
    ax.text(0.01, 0.01, "axes b1, b2, b3 (box = data extent); colour: time, dark to light; red: key frames",
            transform=ax.transAxes, fontsize=8)
    fig.tight_layout()
    return fig


# --- Figure 9: transition matrices ----------------------------------------------------------

#: Figure 9's ordered matrices label at most this many of their states (every n-th beyond it),
#: so that the ids of k = 30 do not overlap.
MAX_STATE_LABELS = 12


@styled
def fig09_transitions(models: dict):
    """Figure 9: transition matrices as grey-scale images (dark = probable), in the
    k-means numbering as in the paper, and with states ordered along the cycle (the cycle's
    states boxed in red, at most :data:`MAX_STATE_LABELS` of their ids labelled); one colour bar
    of p_ij for all."""
    fig, axes = plt.subplots(2, len(models), figsize=(3.6 * len(models) + 0.8, 7), squeeze=False,
                             layout="constrained")
    for col, (label, m) in enumerate(models.items()):
        order = m.cycle_order()
        for row, (states, what) in enumerate(((None, "cluster ids"), (order, "ordered along the cycle"))):
            ax = plot_transitions(m.transitions_, axes[row, col], states, title=f"{label}\n{what}")
            if row == 1:
                ticks = np.arange(0, len(order), -(-len(order) // MAX_STATE_LABELS))
                ax.set_xticks(ticks, np.asarray(order)[ticks], fontsize=7, rotation=90)
                ax.set_yticks(ticks, np.asarray(order)[ticks], fontsize=7)
                n = len(set(m.cycle_))
                ax.plot([-0.5, n - 0.5, n - 0.5, -0.5, -0.5], [-0.5, -0.5, n - 0.5, n - 0.5, -0.5], color="C3", lw=1)
    fig.colorbar(axes[0, 0].images[0], ax=axes, shrink=0.5, label="p_ij: probability of C_j after C_i")
    return fig


# --- Figures 10, 11: key frames of the extracted trajectory -------------------------------

@styled
def fig10_key_frames(model, title=""):
    """Figures 10 and 11: the patch means along the highest-probability cycle."""
    image = render_strip(model.poses(model.key_frames()), model.body_)
    dwell = model.cycle_dwell_times()
    return _strip_figure([(title, image, [f"C{s}: {d:.0f} fr" for s, d in zip(model.cycle_, dwell)])])


# --- Figure 12: the walk's path over its reduced data -------------------------------------

@styled
def fig12_path(model, startup_states=(), title=""):
    """Figure 12: reduced data with the highest-probability path in red: the cycle, and the
    paths from the start-up states onto it (dashed)."""
    fig, ax = plt.subplots(figsize=(5.6, 4.8))
    B = model.reduced_
    ax.plot(B[:, 0], B[:, 1], "-", lw=0.6, color="0.7", label="training frames")
    means = model.patch_means_
    ax.plot(means[:, 0], means[:, 1], "o", ms=4, color="0.25", label="cluster means")
    cyc = list(model.cycle_) + list(model.cycle_[:1])
    ax.plot(means[cyc, 0], means[cyc, 1], "-", color="red", lw=2, label="highest-probability cycle")
    for i, s in enumerate(startup_states):
        p = model.path_from(int(s))
        path = list(p.transient) + list(p.cycle[:1])
        ax.plot(means[path, 0], means[path, 1], "--", color="red", lw=1.2,
                label="from start-up states" if i == 0 else None)
    for k, (x, y) in enumerate(means[:, :2]):
        ax.annotate(str(k), (x, y), textcoords="offset points", xytext=(3, 3), fontsize=7)
    ax.set(xlabel="b1", ylabel="b2", title=title)
    ax.set_aspect("equal", "datalim")
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    return fig


# --- beyond the paper: synthesis and sensitivity ------------------------------------------

@styled
def fig13_side_by_side(rows, body, title=""):
    """Strips of poses, one row per (label, poses (n, J, 3)), e.g. original over synthesised."""
    return _strip_figure([(f"{title}{label}", render_strip(P, body), [""] * len(P)) for label, P in rows])


@styled
def fig16_travelling(poses, body, title=""):
    """Poses (n, J, 3) where they are along the ground: a synthesised walk that walks."""
    return _strip_figure([(title, render_strip(poses, body, travel=True, width_per_slot=110), [""] * 1)])


@styled
def fig15_period_error_vs_k(sweeps: dict, natural_k: dict, paper_k: dict, tolerance: float):
    """Period error and cycle length against k (label -> :class:`~paper_lib.analysis.claims.KSweep`),
    with each label's natural k (and twice it), the paper's k where it has one, and the
    band within ``tolerance`` (a fraction) of the data's period."""
    fig, (a, b) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for i, (label, s) in enumerate(sweeps.items()):
        a.plot(s.ks, 100 * s.period_error, "o-", ms=3, color=f"C{i}", label=label)
        b.plot(s.ks, s.cycle_length, "o-", ms=3, color=f"C{i}")
        for ax in (a, b):
            ax.axvline(natural_k[label], color=f"C{i}", lw=0.8, ls=":")
            ax.axvline(2 * natural_k[label], color=f"C{i}", lw=0.8, ls="-.")
        if label in paper_k:
            a.axvline(paper_k[label], color=f"C{i}", lw=1.0, ls="--")
    a.axhspan(-100 * tolerance, 100 * tolerance, color="0.9", zorder=0)
    a.set(ylabel="model period - data period (%)",
          title="period error against k (dotted: natural k, dash-dot: 2x natural k, dashed: paper's k)")
    a.legend(fontsize=8)
    b.set(xlabel="k (clusters)", ylabel="states on the cycle")
    fig.tight_layout()
    return fig


@styled
def fig14_parameter_sweeps(sweeps: dict):
    """Natural k and period error for each parameter sweep; sweeps: label -> {parameter: outcomes}."""
    params = list(next(iter(sweeps.values())))
    fig, axes = plt.subplots(2, len(params), figsize=(3.2 * len(params), 5.4), squeeze=False)
    for i, (label, by_param) in enumerate(sweeps.items()):
        for j, p in enumerate(params):
            rows = by_param[p]
            x = np.arange(len(rows))
            names = [str(r.value) for r in rows]
            axes[0, j].plot(x, [r.natural_k for r in rows], "o-", color=f"C{i}", label=label)
            axes[1, j].plot(x, [np.nan if r.period_error is None else 100 * r.period_error for r in rows], "o-",
                            color=f"C{i}")
            for ax in axes[:, j]:
                ax.set_xticks(x, names, rotation=30, fontsize=7)
            axes[0, j].set_title(p)
    axes[0, 0].set_ylabel("natural k")
    axes[1, 0].set_ylabel("period error (%)")
    axes[0, 0].legend(fontsize=8)
    fig.tight_layout()
    return fig


VERDICT_COLOURS = {"holds": "#4daf4a", "partly": "#ffd92f", "does not hold": "#e41a1c", "unstable": "#984ea3",
                   "not testable": "#dddddd"}
VERDICT_MARKS = {"holds": "✓", "partly": "~", "does not hold": "✗", "unstable": "?", "not testable": ""}


@styled
def fig19_verdict_matrix(matrix, version: str, claim_ids, headline: dict, sets=None, k_names=("paper_k", "natural_k")):
    """Model sets x claims of one protocol version, one panel per k name, each cell coloured by
    its verdict over the seeds and marked * where a perturbation of the robustness check changes
    it; ``headline`` (claim -> k name) outlines the cells of the k each claim is headlined at;
    ``sets`` default to the version's own."""
    sets = list(sets or matrix.headline_sets(version))
    titles = {"paper_k": "at the paper's k (" + ", ".join(f"{kind} {k}" for kind, k in paper.CLUSTERS.items()) + ")",
              "natural_k": "at our natural k"}
    fig, axes = plt.subplots(1, len(k_names), figsize=(0.42 * len(claim_ids) * len(k_names) + 2.4,
                                                        0.45 * len(sets) + 1.8), squeeze=False)
    for ax, name in zip(axes[0], k_names):
        for i, t in enumerate(sets):
            for j, c in enumerate(claim_ids):
                v = matrix.verdict(t, c, name, version)
                bold = headline[c] == name
                ax.add_patch(plt.Rectangle((j, i), 1, 1, facecolor=VERDICT_COLOURS[v], edgecolor="black" if bold else "white",
                                           lw=1.6 if bold else 1.0))
                fragile = v != "not testable" and matrix.fragile(t, c, name, version)
                ax.text(j + 0.5, i + 0.5, VERDICT_MARKS[v] + ("*" if fragile else ""), ha="center", va="center",
                        fontsize=10)
        ax.set(xlim=(0, len(claim_ids)), ylim=(len(sets), 0), title=titles.get(name, name))
        ax.set_xticks(np.arange(len(claim_ids)) + 0.5, claim_ids)
        ax.set_yticks(np.arange(len(sets)) + 0.5, [f"{t} {matrix.kinds[t]}" for t in sets])
        ax.tick_params(length=0)
        for side in ax.spines.values():
            side.set_visible(False)
    handles = [plt.Rectangle((0, 0), 1, 1, facecolor=c) for c in VERDICT_COLOURS.values()]
    fig.legend(handles, [f"{v} {VERDICT_MARKS[v]}" for v in VERDICT_COLOURS], loc="lower center",
               ncol=len(VERDICT_COLOURS), fontsize=8, frameon=False)
    checked = version in matrix.perturbed
    fig.suptitle(f"protocol {version}: claims by model over {len(matrix.seeds)} k-means seeds (black outline: the k the "
                 f"paper states the claim at" + ("; *: a perturbation changes that model's verdict" if checked else "") + ")",
                 fontsize=9)
    fig.tight_layout(rect=(0, 0.07, 1, 0.95))
    return fig


@styled
def fig17_elbow_strength(elbows: dict, paper_k: dict, threshold: float):
    """Claim 1a's measure: elbow strength E(k) of each trial's cost curve (label -> (ks, E)),
    the elbow threshold, and the paper's k of each kind (kind -> k)."""
    fig, ax = plt.subplots(figsize=(7, 3.6))
    for i, (label, (ks, e)) in enumerate(elbows.items()):
        ax.plot(ks, e, "o-", ms=3, lw=1, color=f"C{i}", label=label)
    ax.axhline(threshold, color="black", lw=1, ls="--")
    ax.axhline(1.0, color="0.6", lw=0.8)
    for kind, k in paper_k.items():
        ax.axvline(k, color="0.4", lw=0.8, ls=":")
        ax.text(k, ax.get_ylim()[1], f" paper's {kind}", rotation=90, va="top", fontsize=7)
    ax.set(xlabel="k (clusters)", ylabel="slope before k / slope after k",
           title=f"elbow strength of the cost curves (1: a power law, no elbow; dashed: an elbow, {threshold:g})")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    return fig


@styled
def fig18_period_curves(sweeps: dict, natural_k: dict, paper_k: dict, tolerance: float):
    """Claim 4's curve: model/data period ratio against k for each trial (label -> KSweep), its
    natural k (label -> k, dotted) and the paper's k (label -> k, dashed), the tolerance band."""
    fig, ax = plt.subplots(figsize=(7, 4))
    for i, (label, s) in enumerate(sweeps.items()):
        ax.plot(s.ks, 100 * s.period_error, "o-", ms=2.5, lw=1, color=f"C{i}", label=label)
        ax.axvline(natural_k[label], color=f"C{i}", lw=0.8, ls=":")
    for k in sorted(set(paper_k.values())):
        ax.axvline(k, color="0.3", lw=1.0, ls="--")
    ax.axhspan(-100 * tolerance, 100 * tolerance, color="0.9", zorder=0)
    ax.set(xlabel="k (clusters)", ylabel="model period - data period (%)", ylim=(-100, 100),
           title="period error against k (dotted: natural k, dashed: the paper's k, grey: within "
                 f"{tolerance:.0%})")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    return fig

"""Off-screen 3D renders of bodies and trajectories with pyvista (Figs. 1-3, 5, 8, 10, 11).

Every render uses one fixed camera: a parallel projection from the subject's left (-X,
looking along +X, Y up), so the CMU subjects walk and run to the right, along +Z. Bones
are tubes and joints spheres; the left side is blue, the right side orange, the spine
grey, over a light ground plane at the height of the lowest foot.

pyvista is imported on first use with EGL off-screen rendering
(``VTK_DEFAULT_OPENGL_WINDOW=vtkEGLRenderWindow``), which needs Debian's ``libegl1`` and
``libgl1-mesa-dri`` on a machine with no screen.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..errors import ParameterError
from .._atomic import atomic_path
from ..repro.tolerance import figure_files

SIDE_COLOURS = {"left": "#3b6fb6", "right": "#e08a2c", "centre": "#8c8c8c"}
JOINT_COLOUR = "#4d4d4d"
GROUND_COLOUR = "#dcdcdc"


def _pyvista():
    os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    import pyvista as pv

    pv.OFF_SCREEN = True
    return pv


def side_of(name: str) -> str:
    """'left', 'right' or 'centre' from a CMU joint name (LeftUpLeg, RHipJoint, Spine...)."""
    if name.startswith(("Left", "L")) and not name.startswith("Lower"):
        return "left"
    if name.startswith(("Right", "R")):
        return "right"
    return "centre"


def _body(pv, pose, body, bone_radius, joint_radius):
    """Tubes per side and one sphere glyph mesh for the joints of one pose."""
    meshes = {}
    for side in SIDE_COLOURS:
        bones = [(p, j) for j, p in enumerate(body.parents)
                 if p >= 0 and side_of(body.names[j]) == side and np.linalg.norm(pose[j] - pose[p]) > 1e-6]
        if bones:
            lines = np.hstack([[2, 2 * i, 2 * i + 1] for i in range(len(bones))])
            pts = np.array([pose[k] for b in bones for k in b])
            meshes[side] = pv.PolyData(pts, lines=lines).tube(radius=bone_radius, n_sides=16)
    joints = pv.PolyData(np.asarray(pose, dtype=float)).glyph(
        geom=pv.Sphere(radius=joint_radius, theta_resolution=12, phi_resolution=12), scale=False, orient=False)
    return meshes, joints


def _scene(pv, n_slots, floor, top, spacing, height, width_per_slot):
    """A plotter with the ground plane and the fixed side camera for ``n_slots`` places."""
    plotter = pv.Plotter(off_screen=True, window_size=(int(width_per_slot * n_slots), int(height)))
    plotter.set_background("white")
    mid_z = (n_slots - 1) * spacing / 2
    plotter.add_mesh(pv.Plane(center=(0, floor, mid_z), direction=(0, 1, 0), i_size=(n_slots + 2) * spacing,
                              j_size=2 * spacing), color=GROUND_COLOUR, lighting=False)
    mid_y = (floor + top) / 2
    # A little from above, so the ground plane shows as a band under the feet.
    plotter.camera_position = [(-200.0, mid_y + 35.0, mid_z), (0.0, mid_y, mid_z), (0.0, 1.0, 0.0)]
    plotter.enable_parallel_projection()
    aspect = width_per_slot * n_slots / height
    plotter.camera.parallel_scale = max((top - floor) / 2 + 1.5, (n_slots * spacing / 2) / aspect)
    return plotter


def _add_body(plotter, meshes, joints, opacity=1.0):
    actors = {side: plotter.add_mesh(mesh, color=SIDE_COLOURS[side], opacity=opacity, smooth_shading=True)
              for side, mesh in meshes.items()}
    actors["joints"] = plotter.add_mesh(joints, color=JOINT_COLOUR, opacity=opacity, smooth_shading=True)
    return actors


def _root_centred(poses):
    placed = np.array(poses, dtype=float)
    placed[..., [0, 2]] -= placed[:, :1, [0, 2]]
    return placed


def strip_scene(poses, body, *, slots=None, alpha=None, spacing=16.0, height=360,
                width_per_slot=150, bone_radius=0.4, joint_radius=0.6, travel=False):
    """The scene of :func:`render_strip` (a pyvista plotter), for a screenshot or a 3D export."""
    pv = _pyvista()
    alpha = np.ones(len(poses)) if alpha is None else np.asarray(alpha, dtype=float)
    if travel:
        placed = np.array(poses, dtype=float)
        placed[..., [0, 2]] -= placed[:1, :1, [0, 2]]
        n_slots = int(np.ceil(placed[:, 0, 2].max() / spacing)) + 1
    else:
        slots = np.arange(len(poses)) if slots is None else np.asarray(slots, dtype=int)
        placed = _root_centred(poses)
        placed[..., 2] += slots[:, None] * spacing
        n_slots = int(slots.max()) + 1
    plotter = _scene(pv, n_slots, placed[..., 1].min() - joint_radius, placed[..., 1].max() + 2,
                     spacing, height, width_per_slot)
    for i in np.argsort(-alpha, kind="stable"):  # opaque bodies first, ghosts over them
        _add_body(plotter, *_body(pv, placed[i], body, bone_radius, joint_radius), float(alpha[i]))
    return plotter


def _screenshot(plotter) -> np.ndarray:
    image = plotter.screenshot(return_img=True)
    plotter.close()
    return image


def render_strip(poses, body, **options) -> np.ndarray:
    """Render poses (n, J, 3) of a :class:`~paper_lib.data.bvh.Body` side by side along +Z,
    each centred on its root: an RGB image.

    ``slots`` (one integer per pose, default 0..n-1) puts several poses in one place, and
    ``alpha`` (one opacity per pose) ghosts some of them: e.g. a patch mean with its
    +-3 sqrt(lambda_1) extremes behind it. With ``travel`` the poses stay where they are
    along the ground (relative to the first one's root), as a walk that walks: the strip is
    as wide as the distance covered, ``spacing`` units per ``width_per_slot`` pixels. The
    other options (``height``, ``bone_radius``, ``joint_radius``) are :func:`strip_scene`'s.
    """
    return _screenshot(strip_scene(poses, body, **options))


ANIMATIONS = (".gif", ".mp4")


def render_animation(path, sequences, body, fps: float, *, height=360, width_per_body=300,
                     spacing=16.0, bone_radius=0.4, joint_radius=0.6, progress=False):
    """Write an animated GIF, or an H.264 MP4 (imageio's ffmpeg plugin), of one or more pose
    sequences played side by side with the strip's camera: e.g. the original beside the
    synthesis. Each body is shown on the spot (root-centred, the camera following it), which
    keeps it large in the frame; a strip with ``travel`` shows the ground covered.

    One plotter (ground, camera, lights) is reused; each frame's bodies replace the last.
    The file is written to a temporary name, then renamed; the same poses give the same bytes.
    """
    import imageio.v3 as iio
    from tqdm import tqdm

    pv = _pyvista()
    path = Path(path)
    if path.suffix.lower() not in ANIMATIONS:
        raise ParameterError(f"{path}: animations are written as {' or '.join(ANIMATIONS)}")
    sequences = [_root_centred(s) for s in (sequences if isinstance(sequences, (list, tuple)) else [sequences])]
    n = min(len(s) for s in sequences)
    low = min(s[..., 1].min() for s in sequences)
    high = max(s[..., 1].max() for s in sequences)
    plotter = _scene(pv, len(sequences), low - joint_radius, high + 2, spacing, height, width_per_body)
    frames, actors = [], []
    for t in tqdm(range(n), desc=f"rendering {path.name}", disable=not progress, unit="frame"):
        for actor in actors:
            plotter.remove_actor(actor, render=False)
        actors = []
        for slot, seq in enumerate(sequences):
            pose = seq[t].copy()
            pose[:, 2] += slot * spacing
            actors += _add_body(plotter, *_body(pv, pose, body, bone_radius, joint_radius)).values()
        frames.append(plotter.screenshot(return_img=True))
    plotter.close()
    with figure_files(path) as (tmp,):
        if path.suffix.lower() == ".gif":
            iio.imwrite(tmp, np.stack(frames), extension=".gif", duration=1000.0 / fps, loop=0)
        else:  # one encoder thread and no metadata: the same bytes every time
            iio.imwrite(tmp, np.stack(frames), plugin="FFMPEG", fps=fps, codec="libx264", pixelformat="yuv420p",
                        macro_block_size=2, ffmpeg_params=["-threads", "1", "-fflags", "+bitexact", "-map_metadata", "-1"])
    return path


def trajectory_scene(points, key_points=None, *, size=(900, 700), radius=None, axis_names=None):
    """A 3D trajectory (n, 3) as a tube coloured from dark (start) to light (end), with
    optional key points as red spheres, in its bounding box: a pyvista plotter. ``axis_names``
    (three strings) labels the box's axes with 3D text, which a vtk.js export keeps (its 2D
    text and cube axes it drops)."""
    pv = _pyvista()
    points = np.asarray(points, dtype=float)
    extent = np.ptp(points, axis=0).max()
    radius = radius or extent / 150
    line = pv.lines_from_points(points)
    line["time"] = np.arange(len(points))
    plotter = pv.Plotter(off_screen=True, window_size=size)
    plotter.set_background("white")
    plotter.add_mesh(line.tube(radius=radius, n_sides=12), scalars="time", cmap="viridis",
                     show_scalar_bar=False, smooth_shading=True)
    if key_points is not None:
        keys = pv.PolyData(np.asarray(key_points, dtype=float)).glyph(
            geom=pv.Sphere(radius=radius * 3), scale=False, orient=False)
        plotter.add_mesh(keys, color="#c0392b", smooth_shading=True)
    low, high = points.min(axis=0), points.max(axis=0)
    box = pv.Box(bounds=np.ravel(np.c_[low, high]))
    plotter.add_mesh(box.extract_all_edges(), color="#b0b0b0", line_width=1)
    if axis_names is not None:
        _label_axes(plotter, pv, low, high, axis_names, extent)
    centre = points.mean(axis=0)
    plotter.camera_position = [tuple(centre + VIEW * extent), tuple(centre), (0, 0, 1)]
    return plotter


#: Where trajectory_scene's camera looks from, relative to the data's centre (in extents).
VIEW = np.array([1.6, 1.1, 1.9])


def _label_axes(plotter, pv, low, high, names, extent):
    """Each name as 3D text beyond the far end of its axis's edge of the box from ``low``,
    upright and turned to face the camera's first position (:data:`VIEW`)."""
    height = extent / 18
    turn = 90.0 + float(np.degrees(np.arctan2(VIEW[1], VIEW[0])))  # the text's face from -y to the camera
    for axis, name in enumerate(names):
        at = low.copy()
        at[axis] = high[axis] + height
        text = pv.Text3D(name, depth=height / 20, height=height)
        text.points -= text.points.mean(axis=0)
        text = text.rotate_x(90.0, inplace=False).rotate_z(turn, inplace=False)
        plotter.add_mesh(text.translate(at, inplace=False), color="#333333")


def render_trajectory(points, key_points=None, **options) -> np.ndarray:
    """:func:`trajectory_scene` as an RGB image array."""
    return _screenshot(trajectory_scene(points, key_points, **options))


def patches_scene(model, dims=(0, 1, 2), *, size=(900, 700), axis_names=None):
    """A model's patches in three modes of the reduced space (Figure 7 in 3D): each patch the
    ellipsoid of +-``model.bound`` standard deviations of its own covariance projected onto
    ``dims``, over the training trajectory as a thin line; ``axis_names`` as in
    :func:`trajectory_scene`."""
    pv = _pyvista()
    dims = list(dims)
    bound = model.bound
    path = np.asarray(model.reduced_, dtype=float)[:, dims]
    plotter = trajectory_scene(path, size=size, radius=np.ptp(path, axis=0).max() / 400, axis_names=axis_names)
    colours = _colours(len(model.patches_))
    for patch, colour in zip(model.patches_, colours):
        cov = (patch.modes.T * patch.eigenvalues) @ patch.modes
        values, vectors = np.linalg.eigh(cov[np.ix_(dims, dims)])
        radii = bound * np.sqrt(np.clip(values, 0.0, None))
        sphere = pv.Sphere(radius=1.0, theta_resolution=24, phi_resolution=16)
        sphere.points = (sphere.points * np.maximum(radii, 1e-9 * radii.max())) @ vectors.T + patch.mean[dims]
        plotter.add_mesh(sphere, color=colour, opacity=0.35, smooth_shading=True)
    return plotter


def _colours(n: int) -> list:
    """``n`` distinct colours (matplotlib's tab20, repeated)."""
    from matplotlib import colormaps

    cmap = colormaps["tab20"]
    return [cmap(i % 20)[:3] for i in range(n)]


#: The one line of vtk.js's standalone page that asks the internet for its favicons.
_FAVICONS = "[16,32,96,160,196].forEach("


def scene_html(plotter) -> str:
    """A plotter as a standalone HTML page you can turn (vtk.js, through trame-pyvista), which
    loads nothing: the favicons vtk.js would fetch from the network are left out, and an empty
    icon keeps the browser from asking the server for ``/favicon.ico``."""
    from ..errors import PaperLibError

    html = plotter.trame.export_html(None).getvalue()
    plotter.close()
    if html.count(_FAVICONS) != 1 or html.count("<head>") != 1:
        raise PaperLibError(f"the vtk.js page no longer has one <head> and the favicon line {_FAVICONS!r} this "
                            "export removes (a new trame-vtk?): it would ask the network for them")
    return html.replace(_FAVICONS, "[].forEach(").replace("<head>", '<head><link rel="icon" href="data:,">')


def export_scene(plotter, path) -> Path:
    """Write :func:`scene_html` of a plotter to ``path`` (whole or not at all)."""
    path = Path(path)
    html = scene_html(plotter)
    with atomic_path(path) as tmp:
        tmp.write_text(html)
    return path

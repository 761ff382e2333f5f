"""Pictures of worlds and fleets (matplotlib, headless).

Colours: static map geometry grey, unmapped objects brown, rooms dashed; each robot has
its own colour (:func:`robot_colors`, in fleet order), used for its footprint, heading,
trail, scan points, goal, estimate and ellipse; other movers (people, carts) are coloured
by type. A goal is a star (:data:`GOAL_MARKER`) in every picture and animation.
"""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle as CirclePatch  # noqa: E402
from matplotlib.patches import Polygon as PolygonPatch  # noqa: E402

from fleetsim.core.scan import HitKind  # noqa: E402
from fleetsim.worlds import WorldSpec  # noqa: E402

if TYPE_CHECKING:
    from fleetsim.sim.world import World

TYPE_COLORS = {"person": "tab:purple", "cart": "tab:orange"}
ROBOT_PALETTE = ("tab:blue", "tab:red", "tab:green", "tab:orange", "tab:purple", "tab:brown",
                 "tab:pink", "tab:olive", "tab:cyan", "navy", "darkgoldenrod", "teal")
GOAL_MARKER = "*"
LABEL_PT = 9                 # robot labels, legends: ~10 px at the animations' 80 dpi
ELLIPSE_SIGMA = 2.0          # covariance ellipses are drawn at 2 sigma ...
ELLIPSE_SCALE = 3.0          # ... magnified this much in animations (map-localized robots' are mm-small)
KIND_COLORS = {HitKind.MAP: "0.45", HitKind.UNMAPPED: "saddlebrown", HitKind.ROBOT: "0.3"}


def _axes(spec: WorldSpec, scale: float = 0.35, view: tuple[float, float, float, float] | None = None):
    """A figure of ``scale`` inches per metre showing ``view`` (xmin, ymin, xmax, ymax; the
    whole world by default)."""
    xmin, ymin, xmax, ymax = view if view is not None else spec.bounds()
    w, h = xmax - xmin, ymax - ymin
    fig, ax = plt.subplots(figsize=(max(4.0, w * scale), max(3.0, h * scale)), dpi=110)
    pad = 0.5 if view is None else 0.0
    ax.set_xlim(xmin - pad, xmax + pad)
    ax.set_ylim(ymin - pad, ymax + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m, map)")
    ax.set_ylabel("y (m, map)")
    return fig, ax


def draw_world(ax, spec: WorldSpec, rooms: bool = True) -> None:
    for pts, _, _ in spec.polygons():
        ax.add_patch(PolygonPatch(pts, closed=True, fc="0.55", ec="0.3", lw=0.4))
    for c, r, _, _ in spec.circles():
        ax.add_patch(CirclePatch(c, r, fc="0.55", ec="0.3", lw=0.4))
    if rooms:
        for room in spec.rooms:
            poly = room.polygon()
            ax.add_patch(PolygonPatch(poly, closed=True, fill=False, ec="tab:cyan", ls="--", lw=0.8))
            ax.text(*poly.mean(axis=0), f"{room.name}\n({room.theme})", ha="center", va="center",
                    fontsize=7, color="tab:cyan", alpha=0.8)


def world_png(spec: WorldSpec, path: str | Path) -> Path:
    """Write a picture of a world description (geometry, rooms, spawns)."""
    fig, ax = _axes(spec)
    draw_world(ax, spec)
    for s in spec.spawns:
        ax.plot(*s.pose[:2], "k^", ms=4)
    ax.set_title(f"{spec.name}: {spec.segment_count()} segments, {len(spec.circles())} circles")
    return _save(fig, path)


def robot_colors(world: "World") -> dict[str, str]:
    """One colour per robot, in fleet order (:data:`ROBOT_PALETTE`, cycled)."""
    return {r.name: ROBOT_PALETTE[i % len(ROBOT_PALETTE)] for i, r in enumerate(world.robots)}


def mover_colors(world: "World") -> dict[str, str]:
    """Every mover's colour: the robots' own (:func:`robot_colors`), other movers' by type."""
    colors = {m.name: TYPE_COLORS.get(m.type.name, "k") for m in world.movers}
    colors.update(robot_colors(world))
    return colors


def draw_fleet(ax, world: "World", trails: dict[str, np.ndarray] | None = None, scans: bool = True,
               goals: dict | None = None) -> None:
    """Footprints, headings, labels, trails and fused scans of every mover, and the goals
    (``goals`` {name: xy}; by default each navigator's current goal) as stars."""
    _draw_static_extras(ax, world)
    colors = mover_colors(world)
    if goals is None:
        goals = {m.name: m.navigator.goal for m in world.movers
                 if m.navigator is not None and m.navigator.goal is not None}
    for m in world.movers:
        color = colors[m.name]
        pose = m.pose
        if trails and m.name in trails and len(trails[m.name]) > 1:
            ax.plot(*trails[m.name][:, :2].T, "-", color=color, lw=0.8, alpha=0.6)
        _footprint(ax, m.type.footprint, pose, color)
        ax.annotate(m.name, pose[:2], fontsize=LABEL_PT, color=color, fontweight="bold",
                    xytext=(5, 5), textcoords="offset points", annotation_clip=True)
        if m.name in goals:
            ax.plot(*goals[m.name], GOAL_MARKER, color=color, ms=9, mec="k", mew=0.5)
    if scans:
        for name, obs in world.observations.items():
            r = world.robot(name)
            xy, _ = obs.fused.points()
            c, s = np.cos(r.pose[2]), np.sin(r.pose[2])
            wxy = xy @ np.array([[c, s], [-s, c]]) + r.pose[:2]
            ax.plot(wxy[:, 0], wxy[:, 1], ".", ms=1.0, color=colors[name], alpha=0.7)


def _draw_static_extras(ax, world: "World") -> None:
    """Unmapped objects and parked robots, which are not in the world description."""
    idx = world.static_index
    extra = {o.id for o in world.objects if o.kind != HitKind.MAP}
    for k, (x1, y1, x2, y2) in enumerate(idx.segs):
        if idx.seg_obj[k] in extra:
            kind = world.objects[idx.seg_obj[k]].kind
            ax.plot([x1, x2], [y1, y2], "-", color=KIND_COLORS[kind], lw=1.5)
    for k, (cx, cy, r) in enumerate(idx.circles):
        if idx.circ_obj[k] in extra:
            kind = world.objects[idx.circ_obj[k]].kind
            ax.add_patch(CirclePatch((cx, cy), r, fc=KIND_COLORS[kind], ec="k", lw=0.4))


def _footprint(ax, fp, pose, color, filled: bool = True) -> None:
    """The footprint at ``pose``, filled (the true pose) or as a dashed outline (an estimate)."""
    c, s = np.cos(pose[2]), np.sin(pose[2])
    style = dict(fc=color, ec="k", lw=0.5, alpha=0.8) if filled else dict(fill=False, ec=color, lw=1.2, ls="--")
    if fp.is_circle:
        ax.add_patch(CirclePatch(pose[:2], fp.radius, **style))
        size = fp.radius
    else:
        pts = fp.vertices() @ np.array([[c, s], [-s, c]]) + pose[:2]
        ax.add_patch(PolygonPatch(pts, closed=True, **style))
        size = fp.bounding_radius()
    ax.plot([pose[0], pose[0] + size * c], [pose[1], pose[1] + size * s], "-", color="k" if filled else color,
            lw=0.8)


def fleet_png(world: "World", path: str | Path, trails=None, title: str = "") -> Path:
    fig, ax = _axes(world.spec)
    draw_world(ax, world.spec, rooms=False)
    draw_fleet(ax, world, trails)
    ax.set_title(title or f"{world.spec.name}, t = {world.time:.1f} s")
    return _save(fig, path)


def _save(fig, path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def _ellipse(ax, mean, cov, color, n_std: float = ELLIPSE_SIGMA, scale: float = 1.0) -> None:
    """The ``n_std``-sigma position ellipse of a (3, 3) pose covariance, magnified ``scale`` times."""
    from matplotlib.patches import Ellipse
    c2 = np.asarray(cov)[:2, :2]
    if not np.any(c2):
        return
    vals, vecs = np.linalg.eigh(c2)
    angle = np.degrees(np.arctan2(vecs[1, 1], vecs[0, 1]))
    w, h = 2 * n_std * scale * np.sqrt(np.maximum(vals[::-1], 0))
    ax.add_patch(Ellipse(mean[:2], w, h, angle=angle, fill=False, ec=color, lw=1.5, ls="-"))


class _Canvas:
    """A figure drawn once per world, view and legend — map, axes, legend — that frames are
    blitted onto: each frame restores the saved background, draws its own artists and
    removes them again (a warehouse has thousands of polygons; laying out and drawing
    them per frame took over a second)."""

    def __init__(self, spec: WorldSpec, dpi: int, scale: float, view, legend: tuple[tuple[str, str], ...],
                 extras: tuple[tuple[str, str, str, str], ...] = ()):
        from matplotlib.lines import Line2D
        fig, ax = _axes(spec, scale, view)
        fig.set_dpi(dpi)
        draw_world(ax, spec, rooms=False)
        handles = [Line2D([], [], color=color, marker="s", ls="", ms=8, label=text) for text, color in legend]
        handles += [Line2D([], [], color="k", marker="s", ls="", ms=8, mfc="0.6", label="true pose"),
                    Line2D([], [], color="k", ls="--", lw=1.2, label="estimate"),
                    Line2D([], [], color="k", lw=1.5, label=f"{ELLIPSE_SIGMA:g}σ ellipse, drawn ×{ELLIPSE_SCALE:g}"),
                    Line2D([], [], color="k", marker=GOAL_MARKER, ls="", ms=9, label="goal")]
        handles += [Line2D([], [], color=color, marker=marker, ls=ls, ms=6, label=text)
                    for text, color, marker, ls in extras]
        ax.legend(handles=handles, fontsize=LABEL_PT - 1, loc="upper left", bbox_to_anchor=(1.01, 1.0),
                  borderaxespad=0.0, frameon=False)
        ax.set_title("t = 0000.0 s", fontsize=LABEL_PT + 1)
        fig.tight_layout()
        ax.title.set_text("")                 # placed by the draw, filled in per frame
        fig.canvas.draw()
        self.fig, self.ax = fig, ax
        self.background = fig.canvas.copy_from_bbox(fig.bbox)

    def frame(self, draw) -> np.ndarray:
        """``draw(ax)`` adds this frame's artists; returns the RGB frame (H, W, 3) uint8."""
        ax, canvas = self.ax, self.fig.canvas
        before = set(ax.get_children())
        draw(ax)
        new = [a for a in ax.get_children() if a not in before]
        canvas.restore_region(self.background)
        for a in sorted(new, key=lambda a: a.get_zorder()):
            ax.draw_artist(a)
        ax.draw_artist(ax.title)
        frame = np.asarray(canvas.buffer_rgba())[..., :3].copy()
        for a in new:
            a.remove()
        return frame


_CANVASES: dict[tuple, _Canvas] = {}


def _canvas(spec: WorldSpec, dpi: int, scale: float, view, legend, extras=()) -> _Canvas:
    key = (id(spec), dpi, scale, view, legend, extras)
    if key not in _CANVASES:
        for old in _CANVASES.values():
            plt.close(old.fig)
        _CANVASES.clear()
        _CANVASES[key] = _Canvas(spec, dpi, scale, view, legend, extras)
    return _CANVASES[key]


def fleet_frame(world: "World", goals: dict | None = None, trails=None, dpi: int = 80,
                overlay=None, legend: dict[str, str] | None = None,
                view: tuple[float, float, float, float] | None = None,
                overlay_legend: tuple[tuple[str, str, str, str], ...] = ()) -> np.ndarray:
    """An RGB frame (H, W, 3) uint8: map, true footprints (filled), headings, fused scans,
    goals, and each robot's estimate (dashed footprint) with its 2-sigma covariance ellipse
    drawn :data:`ELLIPSE_SCALE` times magnified (the legend says so); ``overlay(ax)`` draws
    extras (e.g. detections) in ``map`` coordinates last. ``legend`` {robot: text} labels
    the robots' entries (default: their class). ``view`` (xmin, ymin, xmax, ymax) shows
    that part of the world at twice the scale of the whole; ``overlay_legend`` adds legend
    entries for what ``overlay`` draws: (text, colour, marker, line style)."""
    colors = robot_colors(world)
    entries = tuple((f"{r.name}: {(legend or {}).get(r.name, r.type.name)}", colors[r.name]) for r in world.robots)
    canvas = _canvas(world.spec, dpi, 0.25 if view is None else 0.5, view, entries, tuple(overlay_legend))

    def draw(ax):
        draw_fleet(ax, world, trails, goals=goals)
        for name, obs in world.observations.items():
            if obs.estimate is not None:
                _footprint(ax, world.robot(name).type.footprint, obs.estimate.pose, colors[name], filled=False)
                _ellipse(ax, obs.estimate.pose, obs.estimate.covariance, colors[name], scale=ELLIPSE_SCALE)
        if overlay is not None:
            overlay(ax)
        ax.title.set_text(f"{world.spec.name}  t = {world.time:.1f} s")

    return canvas.frame(draw)


class HumanViewer:
    """Shows frames in a window when an interactive matplotlib backend is available; on a
    headless machine it warns once and shows nothing."""

    def __init__(self, title: str):
        self.title = title
        self._window = None
        self._warned = False

    def show(self, frame: np.ndarray) -> None:
        try:
            import tkinter  # noqa: F401
            from PIL import Image, ImageTk  # noqa: F401
        except ImportError:
            self._warn("no Tk available")
            return
        try:
            self._show_tk(frame)
        except Exception as err:  # noqa: BLE001 - any display failure means "headless"
            self._warn(str(err))

    def _show_tk(self, frame: np.ndarray) -> None:
        import tkinter as tk
        from PIL import Image, ImageTk
        if self._window is None:
            self._window = tk.Tk()
            self._window.title(self.title)
            self._label = tk.Label(self._window)
            self._label.pack()
        image = ImageTk.PhotoImage(Image.fromarray(frame))
        self._label.configure(image=image)
        self._label.image = image
        self._window.update()

    def _warn(self, why: str) -> None:
        if not self._warned:
            import warnings
            warnings.warn(f"render_mode='human': cannot open a window ({why}); use rgb_array", RuntimeWarning)
            self._warned = True

    def close(self) -> None:
        if self._window is not None:
            self._window.destroy()
            self._window = None


def write_gif(frames: list[np.ndarray], path: str | Path, fps: float) -> Path:
    """Frames -> animated GIF (Pillow)."""
    from PIL import Image
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    images = [Image.fromarray(f) for f in frames]
    images[0].save(path, save_all=True, append_images=images[1:], duration=int(1000 / fps), loop=0)
    return path

"""Pictures of worlds and fleets (matplotlib, headless).

Colours: static map geometry grey, unmapped objects brown, rooms dashed; each robot
type has its own colour, used for its footprint, heading, trail and scan points.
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

from fleetsim.localization import HitKind  # noqa: E402
from fleetsim.worlds import WorldSpec  # noqa: E402

if TYPE_CHECKING:
    from fleetsim.sim.world import World

TYPE_COLORS = {"cob": "tab:blue", "raw": "tab:red", "agv": "tab:green",
               "person": "tab:purple", "cart": "tab:orange"}
KIND_COLORS = {HitKind.MAP: "0.45", HitKind.UNMAPPED: "saddlebrown", HitKind.ROBOT: "0.3"}


def _axes(spec: WorldSpec, scale: float = 0.35):
    xmin, ymin, xmax, ymax = spec.bounds()
    w, h = xmax - xmin, ymax - ymin
    fig, ax = plt.subplots(figsize=(max(4.0, w * scale), max(3.0, h * scale)), dpi=110)
    ax.set_xlim(xmin - 0.5, xmax + 0.5)
    ax.set_ylim(ymin - 0.5, ymax + 0.5)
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


def draw_fleet(ax, world: "World", trails: dict[str, np.ndarray] | None = None, scans: bool = True) -> None:
    """Footprints, headings, goals, optional trails and fused scans of every mover."""
    _draw_static_extras(ax, world)
    for m in world.movers:
        color = TYPE_COLORS.get(m.type.name, "k")
        pose = m.pose
        if trails and m.name in trails and len(trails[m.name]) > 1:
            ax.plot(*trails[m.name][:, :2].T, "-", color=color, lw=0.6, alpha=0.6)
        _footprint(ax, m.type.footprint, pose, color)
        ax.annotate(m.name, pose[:2], fontsize=6, xytext=(3, 3), textcoords="offset points")
        if m.navigator is not None and m.navigator.goal is not None:
            ax.plot(*m.navigator.goal, "x", color=color, ms=5)
    if scans:
        for name, obs in world.observations.items():
            r = world.robot(name)
            xy, _ = obs.fused.points()
            c, s = np.cos(r.pose[2]), np.sin(r.pose[2])
            wxy = xy @ np.array([[c, s], [-s, c]]) + r.pose[:2]
            ax.plot(wxy[:, 0], wxy[:, 1], ".", ms=1.0, color=TYPE_COLORS.get(r.type.name, "k"), alpha=0.7)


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


def _footprint(ax, fp, pose, color) -> None:
    c, s = np.cos(pose[2]), np.sin(pose[2])
    if fp.is_circle:
        ax.add_patch(CirclePatch(pose[:2], fp.radius, fc=color, ec="k", lw=0.5, alpha=0.8))
        size = fp.radius
    else:
        pts = fp.vertices() @ np.array([[c, s], [-s, c]]) + pose[:2]
        ax.add_patch(PolygonPatch(pts, closed=True, fc=color, ec="k", lw=0.5, alpha=0.8))
        size = fp.bounding_radius()
    ax.plot([pose[0], pose[0] + size * c], [pose[1], pose[1] + size * s], "k-", lw=0.8)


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


def _ellipse(ax, mean, cov, color, n_std: float = 2.0) -> None:
    """The n-sigma position ellipse of a (3, 3) pose covariance."""
    from matplotlib.patches import Ellipse
    c2 = np.asarray(cov)[:2, :2]
    if not np.any(c2):
        return
    vals, vecs = np.linalg.eigh(c2)
    angle = np.degrees(np.arctan2(vecs[1, 1], vecs[0, 1]))
    w, h = 2 * n_std * np.sqrt(np.maximum(vals[::-1], 0))
    ax.add_patch(Ellipse(mean[:2], w, h, angle=angle, fill=False, ec=color, lw=1.0, ls="-"))


_BACKGROUNDS: dict[int, tuple] = {}


def _background(spec: WorldSpec, dpi: int) -> np.ndarray:
    """The static map drawn once per world (a warehouse has thousands of polygons)."""
    key = (id(spec), dpi)
    if key not in _BACKGROUNDS:
        fig, ax = _axes(spec, scale=0.25)
        fig.set_dpi(dpi)
        ax.set_axis_off()
        fig.subplots_adjust(0, 0, 1, 1)
        draw_world(ax, spec, rooms=False)
        fig.canvas.draw()
        _BACKGROUNDS.clear()
        _BACKGROUNDS[key] = (spec, np.asarray(fig.canvas.buffer_rgba())[..., :3].copy())
        plt.close(fig)
    return _BACKGROUNDS[key][1]


def fleet_frame(world: "World", goals: dict | None = None, trails=None, dpi: int = 80,
                overlay=None) -> np.ndarray:
    """An RGB frame (H, W, 3) uint8: map, footprints, headings, fused scans, goals, each
    robot's estimate with its 2-sigma covariance ellipse; ``overlay(ax)`` draws extras
    (e.g. detections) in ``map`` coordinates last."""
    bg = _background(world.spec, dpi)
    fig, ax = _axes(world.spec, scale=0.25)
    fig.set_dpi(dpi)
    ax.imshow(bg, extent=(*ax.get_xlim(), *ax.get_ylim()), zorder=0, interpolation="nearest")
    draw_fleet(ax, world, trails)
    for name, obs in world.observations.items():
        color = TYPE_COLORS.get(world.robot(name).type.name, "k")
        if obs.estimate is not None:
            ax.plot(*obs.estimate.pose[:2], "+", color=color, ms=6)
            _ellipse(ax, obs.estimate.pose, obs.estimate.covariance, color)
        if goals and name in goals:
            ax.plot(*goals[name], "*", color=color, ms=8, mec="k", mew=0.5)
    if overlay is not None:
        overlay(ax)
    ax.set_title(f"{world.spec.name}  t = {world.time:.1f} s", fontsize=8)
    fig.tight_layout()
    fig.canvas.draw()
    frame = np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()
    plt.close(fig)
    return frame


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

"""Animations of runs: GIF (Pillow, always available) or MP4.

MP4 is H.264 in yuv420p (plays in browsers and every player) written through
``imageio-ffmpeg``, the ffmpeg wrapper of the Python imaging and RL tool chain (imageio,
moviepy, Gymnasium's video recorder); its wheels bundle a static ffmpeg binary, so no
system ffmpeg is needed. It is the optional extra ``video`` (``pip install fleetsim[video]``)
and is imported only when an MP4 is written.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from fleetsim.core.errors import UsageError

FORMATS = ("gif", "mp4")


def require_video():
    """The ``imageio_ffmpeg`` module, or an ImportError that names the extra to install."""
    try:
        import imageio_ffmpeg
    except ImportError:
        raise ImportError("MP4 export needs the optional dependency 'imageio-ffmpeg' (it bundles ffmpeg): "
                          "pip install fleetsim[video]") from None
    return imageio_ffmpeg


def write_animation(frames: list[np.ndarray], path: str | Path, fps: float) -> Path:
    """RGB frames (H, W, 3) uint8 -> an animation whose format is the file suffix
    (``.gif`` or ``.mp4``)."""
    path = Path(path)
    fmt = path.suffix.lower().lstrip(".")
    if fmt not in FORMATS:
        raise UsageError(f"animation {str(path)!r}: the suffix must be one of {', '.join('.' + f for f in FORMATS)}")
    if not frames:
        raise UsageError(f"animation {str(path)!r}: no frames to write")
    if not fps > 0:
        raise UsageError(f"animation {str(path)!r}: fps must be > 0, got {fps!r}")
    if fmt == "gif":
        from fleetsim.render.pictures import write_gif
        return write_gif(frames, path, fps)
    return write_mp4(frames, path, fps)


def write_mp4(frames: list[np.ndarray], path: str | Path, fps: float, quality: float = 8.0) -> Path:
    """RGB frames (H, W, 3) uint8, all of one size -> H.264 MP4 at ``fps``.

    Frames are padded to even width and height with their edge pixels (yuv420p needs
    even sizes; padding keeps every pixel where it was, where ffmpeg would rescale).
    ``quality`` is imageio-ffmpeg's 0-10 scale (10 best)."""
    ffmpeg = require_video()
    path = Path(path)
    shape = frames[0].shape
    for i, f in enumerate(frames):
        if f.shape != shape or f.ndim != 3 or f.shape[2] != 3 or f.dtype != np.uint8:
            raise ValueError(f"animation {str(path)!r}: frame {i} is {f.dtype} {f.shape}; every frame must be "
                             f"uint8 (H, W, 3) of the first frame's shape {shape}")
    h, w = shape[0] + shape[0] % 2, shape[1] + shape[1] % 2
    path.parent.mkdir(parents=True, exist_ok=True)
    writer = ffmpeg.write_frames(str(path), (w, h), fps=float(fps), codec="libx264", pix_fmt_out="yuv420p",
                                 quality=quality, macro_block_size=1, ffmpeg_log_level="error")
    writer.send(None)                         # start ffmpeg
    try:
        for f in frames:
            writer.send(np.ascontiguousarray(np.pad(f, ((0, h - shape[0]), (0, w - shape[1]), (0, 0)), mode="edge")))
    finally:
        writer.close()
    return path

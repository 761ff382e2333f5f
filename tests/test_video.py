"""Run animations: MP4 through the optional extra 'video' (imageio-ffmpeg), GIF through Pillow."""
import sys

import numpy as np
import pytest
from PIL import Image

from fleetsim.cli import main
from fleetsim.render.video import require_video, write_animation


def _frames(n=6, h=37, w=51):
    """Frames with a bright square moving right on a dark gradient (odd size on purpose)."""
    out = []
    for k in range(n):
        f = np.zeros((h, w, 3), np.uint8)
        f[..., 2] = np.linspace(0, 120, w, dtype=np.uint8)
        f[10:22, 4 + 6 * k:16 + 6 * k] = (250, 240, 30)
        out.append(f)
    return out


def test_mp4_holds_every_frame_padded_to_even_size(tmp_path):
    ffmpeg = pytest.importorskip("imageio_ffmpeg")
    frames = _frames()
    path = write_animation(frames, tmp_path / "a.mp4", fps=5.0)
    assert path.read_bytes()[4:8] == b"ftyp"
    reader = ffmpeg.read_frames(str(path))
    meta = next(reader)
    assert tuple(meta["size"]) == (52, 38) and meta["fps"] == pytest.approx(5.0)
    back = [np.frombuffer(b, np.uint8).reshape(38, 52, 3) for b in reader]
    assert len(back) == len(frames)
    for k, (f, g) in enumerate(zip(frames, back)):
        # Lossy H.264: close on average, and the square is where it was drawn.
        assert np.mean(np.abs(g[:37, :51].astype(int) - f)) < 6, k
        assert g[16, 10 + 6 * k, 0] > 180 and g[30, 10 + 6 * k, 0] < 60


def test_run_writes_an_mp4(tmp_path, capsys):
    ffmpeg = pytest.importorskip("imageio_ffmpeg")
    out = tmp_path / "run"
    assert main(["run", "--world", "lab", "--fleet", "cob", "--obstacles", "", "--seconds", "0.8",
                 "--out", str(out), "--no-progress", "--format", "mp4", "--gif-every", "2"]) == 0
    assert "run.mp4" in capsys.readouterr().out and not (out / "run.gif").exists()
    reader = ffmpeg.read_frames(str(out / "run.mp4"))
    next(reader)
    assert sum(1 for _ in reader) == 5                 # steps 0, 2, 4, 6, 8 of 10


def test_missing_extra_names_it(tmp_path, monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", None)      # import now fails
    with pytest.raises(ImportError, match=r"fleetsim\[video\]"):
        require_video()
    assert main(["run", "--world", "lab", "--fleet", "cob", "--obstacles", "", "--seconds", "0.4",
                 "--out", str(tmp_path / "r"), "--no-progress", "--format", "mp4"]) == 2
    assert "fleetsim[video]" in capsys.readouterr().err
    assert not (tmp_path / "r").exists()               # refused before simulating


def test_gif_and_bad_requests(tmp_path):
    path = write_animation(_frames(3), tmp_path / "a.gif", fps=4.0)
    with Image.open(path) as im:
        assert im.n_frames == 3 and im.size == (51, 37)
    with pytest.raises(ValueError, match="suffix"):
        write_animation(_frames(2), tmp_path / "a.avi", fps=4.0)
    with pytest.raises(ValueError, match="no frames"):
        write_animation([], tmp_path / "b.gif", fps=4.0)
    with pytest.raises(ValueError, match="fps"):
        write_animation(_frames(2), tmp_path / "c.gif", fps=0)
    pytest.importorskip("imageio_ffmpeg")
    with pytest.raises(ValueError, match="frame 1"):
        write_animation([_frames(1)[0], np.zeros((10, 10, 3), np.uint8)], tmp_path / "d.mp4", fps=4.0)

"""The thesis' reference figures for its simulated evaluations: one home for every study and
the results page that sets our figures beside them.

:data:`THESIS_FIGURES` maps ``(model, room, localization)`` to the precision (%), recall
(%) and, for the classifiers, mean position error (m) the thesis reports, with the table
that states them. ``room`` is ``MR`` (machine room), ``WH`` (warehouse) or a machine-room
dataset variant (``MR+STC-OBJ``, ``MR+DYN-OBJ``, ``MR+STC-ROB``, §6.4); for DYN-STACK it is
the ``known room`` it was trained in or an ``unknown room``. ``localization`` is the pose
source of training and evaluation: ``grt`` (true poses), ``ekf`` (EKF estimates; DIF is
not trained), ``grt-on-ekf`` (trained on true poses, evaluated on EKF ones), or ``static``
(the ego stood still, DYN-STACK's 270° scans).

The GRT rows of MR and WH are repeated in Table 6.3; Table 6.9's MR GRT row repeats Table
6.8's figures in the thesis text and is quoted as printed. Tables of other kinds (the real
rooms, architecture variants) stay with the one study that reads them.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class ThesisFigure:
    """One row of the thesis: precision %, recall %, position error m (None where not
    stated) and the table it is taken from."""

    precision_pct: float
    recall_pct: float
    pos_error_m: float | None
    source: str

    @property
    def values(self) -> tuple[float, float, float | None]:
        """``(precision %, recall %, position error m)``."""
        return self.precision_pct, self.recall_pct, self.pos_error_m


def _rows(source: str, rows: dict) -> dict:
    return {key: ThesisFigure(*values, source) for key, values in rows.items()}


THESIS_FIGURES: dict[tuple[str, str, str], ThesisFigure] = {
    **_rows("Table 6.6", {
        ("dyn-lstm", "MR", "grt"): (95.09, 89.33, None), ("dyn-lstm", "MR", "grt-on-ekf"): (71.09, 87.09, None),
        ("dyn-lstm", "MR", "ekf"): (92.61, 75.05, None), ("dyn-lstm", "WH", "grt"): (88.84, 91.28, None),
        ("dyn-lstm", "WH", "grt-on-ekf"): (81.46, 91.36, None), ("dyn-lstm", "WH", "ekf"): (90.69, 82.54, None)}),
    **_rows("Table 6.7", {
        ("dyn-map", "MR", "grt"): (98.73, 94.50, None), ("dyn-map", "MR", "grt-on-ekf"): (96.06, 96.58, None),
        ("dyn-map", "MR", "ekf"): (98.25, 98.30, None), ("dif", "MR", "ekf"): (15.60, 99.96, None),
        ("dyn-map", "WH", "grt"): (90.03, 97.72, None), ("dyn-map", "WH", "grt-on-ekf"): (76.78, 96.18, None),
        ("dyn-map", "WH", "ekf"): (78.89, 96.35, None), ("dif", "WH", "ekf"): (11.24, 99.13, None)}),
    **_rows("Table 6.8", {
        ("cls", "MR", "grt"): (93.63, 81.86, 0.093), ("cls", "MR", "grt-on-ekf"): (92.43, 85.12, 0.099),
        ("cls", "MR", "ekf"): (92.16, 81.87, 0.092), ("cls", "WH", "grt"): (84.33, 80.16, 0.088),
        ("cls", "WH", "grt-on-ekf"): (81.90, 82.50, 0.083), ("cls", "WH", "ekf"): (91.07, 86.68, 0.105)}),
    **_rows("Table 6.9", {
        ("cls-ray", "MR", "grt"): (93.63, 81.86, 0.093), ("cls-ray", "MR", "grt-on-ekf"): (87.59, 66.20, 0.094),
        ("cls-ray", "MR", "ekf"): (87.35, 65.01, 0.083), ("cls-ray", "WH", "grt"): (75.86, 42.91, 0.066),
        ("cls-ray", "WH", "grt-on-ekf"): (81.60, 46.77, 0.080), ("cls-ray", "WH", "ekf"): (88.15, 48.04, 0.109)}),
    **_rows("Table 6.3", {
        ("dyn-lstm", "MR+STC-OBJ", "grt"): (88.94, 89.49, None), ("dyn-map", "MR+STC-OBJ", "grt"): (37.76, 97.95, None),
        ("dyn-stack", "known room", "static"): (93.16, 93.67, None),
        ("dyn-stack", "unknown room", "static"): (39.38, 82.05, None)}),
    **_rows("Table 6.4", {
        ("dyn-lstm", "MR+DYN-OBJ", "grt"): (95.56, 86.63, None), ("dyn-lstm", "MR+STC-ROB", "grt"): (95.21, 89.12, None),
        ("dyn-map", "MR+DYN-OBJ", "grt"): (97.75, 96.80, None), ("dyn-map", "MR+STC-ROB", "grt"): (50.20, 98.43, None)}),
}


# §6.1: the online classifier's rate on the thesis' 2-core notebook CPU, Hz (its one speed figure).
THESIS_ONLINE_HZ = (3.0, 5.0)
THESIS_ONLINE = f"{THESIS_ONLINE_HZ[0]:g}–{THESIS_ONLINE_HZ[1]:g} Hz"


def thesis_figures(model: str, room: str, localization: str) -> tuple[float, float, float | None]:
    """``(precision %, recall %, position error m)`` of the thesis' row (KeyError naming the
    known rows where there is none)."""
    try:
        return THESIS_FIGURES[(model, room, localization)].values
    except KeyError:
        raise KeyError(f"the thesis has no figures for {(model, room, localization)!r}; it has "
                       f"{', '.join(map(str, THESIS_FIGURES))}") from None

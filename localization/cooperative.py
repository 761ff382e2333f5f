"""Cooperative localization: fuse robot-to-robot detections into the detected robot's EKF.

An observer ``o`` that detects a robot reports a :class:`~fleetsim.core.messages.RelativeDetection`:
the position ``z`` of the detected robot's centre in the observer's base frame with its
covariance ``R``. The measurement model of a fleet member ``t`` as the detected robot is

    z = h(x_t, x_o) = R(θ_o)^T (p_t - p_o) + v,   v ~ N(0, R)

(position only: a detection's ``heading``, where its detector gives one, is not used). Its
Jacobians are
``H_t = ∂h/∂x_t = [R(θ_o)^T, 0]`` and ``H_o = ∂h/∂x_o = [-R(θ_o)^T, ∂R(θ_o)^T/∂θ_o (p_t - p_o)]``,
and the innovation covariance, with both robots' estimates uncertain, is

    S = H_t P_t H_t^T + H_o P_o H_o^T + R.

**Association** (:meth:`CooperativeLocalizer.step`). Every hypothesis is checked first and
rejected, with a counted reason (:data:`REJECT_REASONS`), when it is malformed (wrong shape,
NaN/inf, covariance not symmetric positive definite, confidence outside [0, 1]:
:meth:`RelativeDetection.problem`), stale (stamp more than ``max_age_s`` from now), from an
observer that is not a filtered fleet member, of a class no fleet member has, or a
self-detection (closer than ``self_radius_m`` to the observer's centre: nothing else fits
there). The candidates are the other fleet members of the detected class; each gets the
Mahalanobis distance ``d² = ν^T S^-1 ν`` of its innovation ``ν = z - h(x_t, x_o)``.
Candidates with ``d²`` above the χ²(2) quantile ``gate_prob`` (0.99: 9.21) are gated out.
If more than one candidate is inside the gate, the best must be ``ambiguity_ratio`` (10)
times as likely as the runner-up under its Gaussian likelihood
``N(ν; 0, S) ∝ exp(-d²/2) / sqrt(det S)``; otherwise the hypothesis is ambiguous (for equal
``S`` this is ``Δd² >= 2 ln 10 ≈ 4.6``). With ``reciprocity`` (off by default; the fleet
runner turns it on for the learned detector), a hypothesis of ``t`` by ``o`` must also agree
with ``t``'s own view: if ``t`` reported hypotheses of ``o``'s class in the same step, one of
them must place ``o`` where ``o`` placed ``t`` — ``R(θ_o) z_ot = -R(θ_t) z_to`` within the
χ² gate of both detections' and both headings' covariances (:func:`reciprocal_d2`; the
positions drop out, so the test holds however lost both robots are) — else it is rejected
as ``unreciprocated``; a ``t`` that reported none of ``o``'s class is not tested. The gate
alone cannot refuse a false hypothesis near a lost robot (its wide ``S`` spans metres);
its partner's own detection can. One observer's several hypotheses that pick the
same target in one step keep only the closest (by ``d²``); the others are duplicates.
All decisions of a step use the estimates as they were before any fusion of that step; a
robot detected by several observers is updated once per observer, in detection order, each
update starting from the previous one's result (the observers' estimates stay the
pre-step ones).

**Fusion rules** (``CoopConfig.fusion``):

* ``"none"`` — the baseline: nothing is associated or fused.
* ``"ekf"`` — the naive EKF update (:func:`naive_update`): the observer's estimate is
  taken as independent of the target's, its uncertainty enters as extra measurement noise
  ``R_eff = H_o P_o H_o^T + R``, and the target is updated with
  ``K = P_t H_t^T S^-1``, ``x_t += K ν``, ``P_t = (I - K H_t) P_t (I - K H_t)^T + K R_eff K^T``
  (Joseph form). It double-counts once the estimates have exchanged information.
* ``"ci"`` — covariance intersection (:func:`ci_update`, Julier & Uhlmann 1997), which is
  consistent for *any* correlation between the two estimates. The detection becomes a
  pseudo-measurement of the target's position in ``map``, ``p_m = p_o + R(θ_o) z`` with
  ``R_m = J_o P_o J_o^T + R(θ_o) R R(θ_o)^T`` (``J_o = ∂p_m/∂x_o``). CI fuses it with the
  target's position marginal ``(p_t, P_pp)``:
  ``P⁺^-1 = ω P_pp^-1 + (1 - ω) R_m^-1``, ``p⁺ = P⁺ (ω P_pp^-1 p_t + (1 - ω) R_m^-1 p_m)``,
  with ``ω ∈ [0, 1]`` minimising ``det P⁺`` (closed form: ``det P⁺^-1`` is a quadratic in
  ``ω``). The heading, which the detection does not observe, is carried through its prior
  correlation with the position: ``G = P_θp P_pp^-1``, ``θ⁺ = θ + G (p⁺ - p_t)``,
  ``P⁺_θp = G P⁺``, ``P⁺_θθ = P_θθ - G P_pp G^T + G P⁺ G^T`` (the prior's conditional of the
  heading given the position is kept). Full-state CI would instead scale the heading's
  information by ``ω`` at every fusion, letting it decay without bound under a stream of
  position-only fixes. CI is conservative by design: its NEES is judged against the upper
  end of the χ² band only. Its weakness, measured in the corridor: a robot seen over and
  over by the same observer stops learning — once its covariance has come down to the
  pseudo-measurement's, ``ω`` sits at 0 (take the newest fix) or 1 (ignore it), so repeated
  fixes never average their noise down, and a fix kept at ``ω = 1`` freezes the estimate
  (its NEES stays inside the band: the frozen fix is one honest measurement). Split CI
  (independent detection noise accumulated as in a Kalman filter) was tried and dropped: it
  inherits the observer's own overconfidence, and in the corridor one observer 7 cm off with
  a 1 mm standard deviation (seed 2) pushed the Monte-Carlo NEES to ~60.
"""
from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field
from typing import Mapping, Protocol, Sequence

import numba as nb
import numpy as np
from scipy.stats import chi2

from fleetsim.core.errors import UnknownName
from fleetsim.core.messages import RelativeDetection
from fleetsim.core.pose import wrap_angle

FUSION_RULES = ("none", "ekf", "ci")
REJECT_REASONS = ("malformed", "stale", "unknown_observer", "unknown_class", "self", "no_candidate",
                  "gated", "ambiguous", "unreciprocated", "duplicate")


@dataclass(frozen=True)
class CoopConfig:
    """Settings of the cooperative layer (see the module docstring)."""

    fusion: str = "ci"                 # "none", "ekf" (naive) or "ci" (covariance intersection)
    gate_prob: float = 0.99            # χ²(2) gate of an association
    ambiguity_ratio: float = 10.0      # the best candidate must be this many times as likely as the runner-up
    self_radius_m: float = 0.5         # a hypothesis closer than this to the observer is the observer itself
    max_age_s: float = 0.5             # hypotheses older (or newer) than this relative to now are stale
    reciprocity: bool = False          # a target that saw its observer's class must have seen the observer

    def __post_init__(self):
        if self.fusion not in FUSION_RULES:
            raise UnknownName(f"CoopConfig: unknown fusion {self.fusion!r}; rules: {', '.join(FUSION_RULES)}")
        if not 0 < self.gate_prob < 1:
            raise ValueError(f"CoopConfig: gate_prob must be in (0, 1), got {self.gate_prob!r}")
        if not self.ambiguity_ratio >= 1:
            raise ValueError(f"CoopConfig: ambiguity_ratio must be >= 1, got {self.ambiguity_ratio!r}")
        for name in ("self_radius_m", "max_age_s"):
            if not getattr(self, name) >= 0:
                raise ValueError(f"CoopConfig: {name} must be >= 0, got {getattr(self, name)!r}")

    @property
    def gate(self) -> float:
        return float(chi2.ppf(self.gate_prob, 2))


class Filtered(Protocol):
    """What the layer needs of a robot's filter: a filterpy-style ``kf`` with ``x`` (3,)
    and ``P`` (3, 3) (e.g. :class:`fleetsim.localization.ekf.PoseEKF`)."""

    kf: object


@dataclass(frozen=True)
class Association:
    """An accepted hypothesis: ``index`` into the step's detections, the fleet member it
    was fused into, its ``d²`` and, for CI, the weight ``omega`` of the target's prior."""

    index: int
    observer: str
    target: str
    d2: float
    omega: float = float("nan")


@dataclass
class CoopReport:
    """One step: accepted associations and rejected hypotheses ``(index, reason)``."""

    accepted: list[Association] = field(default_factory=list)
    rejected: list[tuple[int, str]] = field(default_factory=list)

    def counts(self) -> Counter:
        return Counter(reason for _, reason in self.rejected)


# --------------------------------------------------------------------- the model --
def _rot(yaw: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s], [s, c]])


def relative_measurement(x_t: np.ndarray, x_o: np.ndarray):
    """``h(x_t, x_o) = R(θ_o)^T (p_t - p_o)`` (2,) with ``H_t`` (2, 3) and ``H_o`` (2, 3)."""
    Rt = _rot(x_o[2]).T
    d = x_t[:2] - x_o[:2]
    dRt = np.array([[-math.sin(x_o[2]), math.cos(x_o[2])], [-math.cos(x_o[2]), -math.sin(x_o[2])]])
    H_t = np.zeros((2, 3))
    H_t[:, :2] = Rt
    H_o = np.zeros((2, 3))
    H_o[:, :2] = -Rt
    H_o[:, 2] = dRt @ d
    return Rt @ d, H_t, H_o


def innovation(x_t, P_t, x_o, P_o, z, R):
    """Innovation ``ν`` (2,), its covariance ``S`` (2, 2) and the Jacobians ``H_t``, ``H_o``."""
    h, H_t, H_o = relative_measurement(x_t, x_o)
    S = H_t @ P_t @ H_t.T + H_o @ P_o @ H_o.T + R
    return z - h, 0.5 * (S + S.T), H_t, H_o


def reciprocal_d2(z_ot, R_ot, x_o, P_o, z_to, R_to, x_t, P_t) -> float:
    """``d²`` of two robots' detections of each other: ``o`` sees ``t`` at ``z_ot`` (its
    frame), ``t`` sees ``o`` at ``z_to``; in ``map`` ``R(θ_o) z_ot = -R(θ_t) z_to`` up to the
    detections' noise and the two headings' (positions drop out: the test holds however
    lost both robots are)."""
    Ro, Rt = _rot(x_o[2]), _rot(x_t[2])
    a, b = Ro @ z_ot, Rt @ z_to
    ja, jb = np.array([-a[1], a[0]]), np.array([-b[1], b[0]])      # ∂(R(θ) z)/∂θ
    C = Ro @ R_ot @ Ro.T + Rt @ R_to @ Rt.T + P_o[2, 2] * np.outer(ja, ja) + P_t[2, 2] * np.outer(jb, jb)
    return mahalanobis2(a + b, 0.5 * (C + C.T))


def mahalanobis2(nu: np.ndarray, S: np.ndarray) -> float:
    return float(nu @ np.linalg.solve(S, nu))


TEAMMATE_GATE_PROB = 0.999     # χ²(2) gate of "this feature may lie on a fleet member": 13.8
_TEAMMATE_GATE = float(chi2.ppf(TEAMMATE_GATE_PROB, 2))


def on_teammates(xy: np.ndarray, cov: np.ndarray, x_o: np.ndarray, P_o: np.ndarray, poses: np.ndarray,
                 covariances: np.ndarray, radii: np.ndarray, gate_prob: float = TEAMMATE_GATE_PROB,
                 cull: bool = True) -> np.ndarray:
    """Which of an observer's landmark features (``xy`` (m, 2), ``cov`` (m, 2, 2), base
    frame) a fleet member may explain: (m,) bool.

    A round robot looks like a column and a rectangular one like a machine corner
    (:mod:`fleetsim.localization.scan_landmarks`), so a drifting robot that sees a fleet member can match
    it to a landmark and lock onto a wrong pose. Fleet members share their estimates
    (``poses`` (n, 3), ``covariances`` (n, 3, 3) in ``map``; ``radii`` (n,) their footprints'
    bounding radii); a feature lies on one when it is within the footprint's radius of the
    member's predicted centre up to the uncertainty: the innovation against that centre
    (the model of :func:`relative_measurement`, with both robots' covariances and the
    feature's) shortened by the radius passes the χ²(2) gate ``gate_prob``. So a
    well-localised fleet member masks little more than its footprint, a lost observer masks
    wide. The gate is wider than the association gate on purpose: dropping a true landmark
    costs one update, keeping a robot can cost the run. (An isotropic ``radius²`` term
    instead masked ~1.1 m around every member: in the machine room a robot starting next
    to its teammate lost 8 of 11 features, kept a wrong one and ended 1.2 m off, seed 13.)

    A member too far from every feature to pass the gate is skipped before its innovation
    covariance is formed (``cull``; ``False`` is the reference the tests compare with): the
    gate's quadratic form is at least ``|n|² / tr(S + C)``, and ``tr(S)`` is at most
    ``tr(P_member) + (2 + d²) tr(P_observer)`` for a member at distance ``d``, so a member
    whose nearest feature lies beyond that bound (with 1% to spare) masks none; a member
    farther from the observer than its farthest feature plus that bound is skipped before the
    features are looked at. The result is the same, and a far member costs a few operations.
    """
    xy = np.asarray(xy, float).reshape(-1, 2)
    poses = np.asarray(poses, float).reshape(-1, 3)
    if not len(xy) or not len(poses):
        return np.zeros(len(xy), bool)
    P_pp = np.ascontiguousarray(np.asarray(covariances, float).reshape(-1, 3, 3)[:, :2, :2])
    radius = np.asarray(radii, float).reshape(-1)
    gate = _TEAMMATE_GATE if gate_prob == TEAMMATE_GATE_PROB else float(chi2.ppf(gate_prob, 2))
    return _on_teammates(xy, np.asarray(cov, float).reshape(-1, 2, 2), np.asarray(x_o, float),
                         np.asarray(P_o, float), poses, P_pp, radius, gate, cull)


@nb.njit(cache=True)
def _on_teammates(xy, cov, x_o, P_o, poses, P_pp, radius, gate, cull):
    """The gate test of :func:`on_teammates`, written out for 2x2 blocks."""
    c, s = math.cos(x_o[2]), math.sin(x_o[2])
    out = np.zeros(xy.shape[0], np.bool_)
    tr_o = P_o[0, 0] + P_o[1, 1] + P_o[2, 2]
    tr_c = 0.0
    far = 0.0                  # the farthest feature from the observer
    for i in range(xy.shape[0]):
        tr_c = max(tr_c, cov[i, 0, 0] + cov[i, 1, 1])
        far = max(far, math.hypot(xy[i, 0], xy[i, 1]))
    Rt = np.array([[c, s], [-s, c]])
    for j in range(poses.shape[0]):
        dx, dy = poses[j, 0] - x_o[0], poses[j, 1] - x_o[1]
        hx, hy = c * dx + s * dy, -s * dx + c * dy            # R(θ_o)^T d
        if cull:       # every feature beyond the gate's bound: this member masks none
            tr_a = P_pp[j, 0, 0] + P_pp[j, 1, 1] + (2.0 + dx * dx + dy * dy) * tr_o + tr_c
            bound = 1.01 * gate * tr_a
            beyond = math.hypot(dx, dy) - far - radius[j]      # at most the nearest feature's distance
            if beyond > 0.0 and beyond * beyond > bound:
                continue
            near = np.inf
            for i in range(xy.shape[0]):
                near = min(near, math.hypot(xy[i, 0] - hx, xy[i, 1] - hy))
            beyond = near - radius[j]
            if beyond > 0.0 and beyond * beyond > bound:
                continue
        # S = Rt P_t Rt^T + H_o P_o H_o^T, with H_o = [-Rt, (-s dx + c dy, -c dx - s dy)]
        H = np.array([[-c, -s, -s * dx + c * dy], [s, -c, -c * dx - s * dy]])
        S = Rt @ P_pp[j] @ Rt.T + H @ P_o @ H.T
        for i in range(xy.shape[0]):
            if out[i]:
                continue
            a = S[0, 0] + cov[i, 0, 0]
            b = 0.5 * (S[0, 1] + S[1, 0] + cov[i, 0, 1] + cov[i, 1, 0])
            e = S[1, 1] + cov[i, 1, 1]
            nx, ny = xy[i, 0] - hx, xy[i, 1] - hy
            dist = math.sqrt(nx * nx + ny * ny)
            if dist <= radius[j]:
                out[i] = True
                continue
            f = (dist - radius[j]) / dist                      # the innovation beyond the footprint
            nx, ny = f * nx, f * ny
            out[i] = (e * nx * nx - 2.0 * b * nx * ny + a * ny * ny) <= gate * (a * e - b * b)
    return out


def naive_update(x_t, P_t, x_o, P_o, z, R):
    """The naive EKF update of the target (see the module docstring): returns ``(x, P)``."""
    nu, S, H_t, H_o = innovation(x_t, P_t, x_o, P_o, z, R)
    R_eff = H_o @ P_o @ H_o.T + R
    K = P_t @ H_t.T @ np.linalg.inv(S)
    x = x_t + K @ nu
    x[2] = float(wrap_angle(x[2]))
    IKH = np.eye(3) - K @ H_t
    P = IKH @ P_t @ IKH.T + K @ R_eff @ K.T
    return x, 0.5 * (P + P.T)


def pseudo_measurement(x_o, P_o, z, R, at=None):
    """The target's position in ``map`` implied by the observer: ``p_m`` (2,), ``R_m`` (2, 2).

    ``J_o`` is evaluated at ``at`` (the target's predicted position in ``map``) when given,
    else at the detection. The fusion rules pass the prediction: linearised at the noisy
    detection, ``R_m`` shrinks for detections that happen to fall nearer the observer, CI
    then prefers exactly those, and a robot waiting in view drifted 0.2 m toward its
    observer (corridor, 20 seeds)."""
    Ro = _rot(x_o[2])
    J_o = np.zeros((2, 3))
    J_o[:, :2] = np.eye(2)
    lever = Ro @ z if at is None else np.asarray(at, float)[:2] - x_o[:2]
    J_o[:, 2] = np.array([[0.0, -1.0], [1.0, 0.0]]) @ lever
    R_m = J_o @ P_o @ J_o.T + Ro @ R @ Ro.T
    return x_o[:2] + Ro @ z, 0.5 * (R_m + R_m.T)


def ci_omega(A: np.ndarray, B: np.ndarray) -> float:
    """The ``ω ∈ [0, 1]`` maximising ``det(ω A + (1 - ω) B)`` for 2×2 information matrices
    (= minimising the fused covariance's determinant). ``det(B + ω (A - B))`` is the
    quadratic ``det B + ω tr(adj(B) (A - B)) + ω² det(A - B)``."""
    D = A - B
    adj_B = np.array([[B[1, 1], -B[0, 1]], [-B[1, 0], B[0, 0]]])
    c0, c1, c2 = np.linalg.det(B), float(np.trace(adj_B @ D)), np.linalg.det(D)
    candidates = [0.0, 1.0]
    if c2 < 0:
        w = -c1 / (2 * c2)
        if 0 < w < 1:
            candidates.append(w)
    return max(candidates, key=lambda w: c0 + c1 * w + c2 * w * w)


def ci_update(x_t, P_t, p_m, R_m):
    """Covariance intersection of the target's position with the pseudo-measurement
    ``(p_m, R_m)``, heading carried through its prior correlation (module docstring).
    Returns ``(x, P, ω)``."""
    P_pp = P_t[:2, :2]
    A, B = np.linalg.inv(P_pp), np.linalg.inv(R_m)
    w = ci_omega(A, B)
    P_new = np.linalg.inv(w * A + (1 - w) * B)
    p_new = P_new @ (w * A @ x_t[:2] + (1 - w) * B @ p_m)
    G = P_t[2, :2] @ A                       # (2,) regression of the heading on the position
    x = np.array([p_new[0], p_new[1], float(wrap_angle(x_t[2] + G @ (p_new - x_t[:2])))])
    P = np.empty((3, 3))
    P[:2, :2] = P_new
    P[2, :2] = P[:2, 2] = G @ P_new
    P[2, 2] = P_t[2, 2] - G @ P_pp @ G + G @ P_new @ G
    return x, 0.5 * (P + P.T), w


# ---------------------------------------------------------------------- the layer --
class CooperativeLocalizer:
    """Associates relative detections with fleet members and fuses them (module docstring).

    Parameters
    ----------
    classes : fleet member name -> robot class (e.g. ``{"raw_0": "raw", "cob_1": "cob"}``).
    config : gate, ambiguity test and fusion rule.

    ``totals`` counts over all steps since construction: ``accepted`` plus one key per
    rejection reason.
    """

    def __init__(self, classes: Mapping[str, str], config: CoopConfig = CoopConfig()):
        self.classes = dict(classes)
        self.config = config
        self._gate = config.gate
        self._log_ratio = math.log(config.ambiguity_ratio)
        self.totals: Counter = Counter()

    def step(self, filters: Mapping[str, Filtered], detections: Sequence[RelativeDetection],
             now: float) -> CoopReport:
        """Associate ``detections`` (any observers) at time ``now`` (s) and, unless the rule
        is ``"none"``, fuse the accepted ones into the targets' filters in place."""
        report = CoopReport()
        if self.config.fusion == "none":
            return report
        snapshot = {n: (np.array(f.kf.x, float).copy(), np.array(f.kf.P, float).copy()) for n, f in filters.items()}
        chosen: dict[tuple[str, str], tuple[float, int]] = {}
        for i, det in enumerate(detections):
            outcome = self._associate(det, snapshot, now)
            if not isinstance(outcome, str) and self.config.reciprocity \
                    and not self._reciprocated(det, outcome[0], detections, snapshot):
                outcome = "unreciprocated"
            if isinstance(outcome, str):
                report.rejected.append((i, outcome))
                continue
            target, d2 = outcome
            key = (det.observer, target)
            if key in chosen:
                j = i if d2 >= chosen[key][0] else chosen[key][1]
                report.rejected.append((j, "duplicate"))
                if j == i:
                    continue
            chosen[key] = (d2, i)
        for (observer, target), (d2, i) in sorted(chosen.items(), key=lambda kv: kv[1][1]):
            report.accepted.append(self._fuse(filters[target], snapshot[observer], detections[i], i,
                                              observer, target, d2))
        report.rejected.sort()
        self.totals["accepted"] += len(report.accepted)
        self.totals.update(report.counts())
        return report

    def _associate(self, det: RelativeDetection, snapshot, now: float):
        """The target and ``d²`` of an acceptable hypothesis, or the reason to reject it."""
        if det.problem() is not None:
            return "malformed"
        if not abs(det.stamp - now) <= self.config.max_age_s:
            return "stale"
        if det.observer not in snapshot or det.observer not in self.classes:
            return "unknown_observer"
        if det.cls not in self.classes.values():
            return "unknown_class"
        if float(np.hypot(*det.xy)) < self.config.self_radius_m:
            return "self"
        x_o, P_o = snapshot[det.observer]
        scored = []
        for name, cls in self.classes.items():
            if cls != det.cls or name == det.observer or name not in snapshot:
                continue
            x_t, P_t = snapshot[name]
            nu, S, _, _ = innovation(x_t, P_t, x_o, P_o, det.xy, det.covariance)
            d2 = mahalanobis2(nu, S)
            scored.append((d2, -0.5 * d2 - 0.5 * math.log(np.linalg.det(S)), name))
        if not scored:
            return "no_candidate"
        inside = sorted((s for s in scored if s[0] <= self._gate), key=lambda s: -s[1])
        if not inside:
            return "gated"
        if len(inside) > 1 and inside[0][1] - inside[1][1] < self._log_ratio:
            return "ambiguous"
        return inside[0][2], inside[0][0]

    def _reciprocated(self, det: RelativeDetection, target: str, detections, snapshot) -> bool:
        """Whether ``target``'s own detections of this step are consistent with ``det``: it
        reported none of the observer's class (no test), or one of them passes the gate of
        :func:`reciprocal_d2`."""
        x_o, P_o = snapshot[det.observer]
        x_t, P_t = snapshot[target]
        back = [d for d in detections if d.observer == target and d.cls == self.classes[det.observer]
                and d.problem() is None]
        return not back or any(reciprocal_d2(det.xy, det.covariance, x_o, P_o, d.xy, d.covariance, x_t, P_t)
                               <= self._gate for d in back)

    def _fuse(self, f: Filtered, observer_state, det: RelativeDetection, index: int,
              observer: str, target: str, d2: float) -> Association:
        x_o, P_o = observer_state
        x_t, P_t = np.array(f.kf.x, float), np.array(f.kf.P, float)
        omega = float("nan")
        if self.config.fusion == "ekf":
            x, P = naive_update(x_t, P_t, x_o, P_o, det.xy, det.covariance)
        else:
            p_m, R_m = pseudo_measurement(x_o, P_o, det.xy, det.covariance, at=x_t)
            x, P, omega = ci_update(x_t, P_t, p_m, R_m)
        f.kf.x = x
        f.kf.P = P
        return Association(index, observer, target, d2, omega)

"""Geometric fits of the pole and corner extractor (:mod:`fleetsim.localization.scan_landmarks`).

numba helpers called by the kernel in :mod:`fleetsim.localization.scan_landmarks`. The fits work on
returns ``lo..hi`` of one cluster in the sensor frame (``px``, ``py``) and read the
thresholds from the flat parameter array ``p`` of ``FeatureConfig._params`` (indices
``_P_*`` below):

* circle fit (:func:`_circle`, with the 3x3 solve :func:`_solve3`) and the competing
  one- or two-face outline (:func:`_polyline_rss`, :func:`_line_rss`);
* the support rule for posts and small boxes (:func:`_support_centre`);
* split-and-merge into segments (:func:`_split`, :func:`_farthest`) and the
  total-least-squares line of a face (:func:`_tls`);
* noise and covariance helpers: pooled residual variance (:func:`_noise_var`),
  chi-square quantile (:func:`_chi2_quantile`), eigenvalue floor (:func:`_floored`) and
  the move of a feature to ``base_link`` (:func:`_emit`).

Pole centres:

* the **circle fit** when it passes a chi-square test against the configured range
  noise and its radius is in range: geometric least squares (Kasa start, Gauss-Newton)
  plus one pseudo-observation from the silhouette, ``R = |c| sin(width / 2)`` (the
  end beams lie within one increment of the tangents), which pins the radius that a
  short noisy arc leaves free;
* else, for clusters no wider than ``pole_max_extent_m``, the **support rule**: the
  nearest face of a circle or a square lies half the visible width in front of the
  centre (a shape with 90-degree symmetry has equal support and half-width in
  perpendicular directions). In bearings, with the silhouette ``width`` and the
  front depth ``f`` along the mid bearing, ``centre = f / (1 - sin(width / 2))``
  there (exact for circles, second order in width/range for squares).

Covariances propagate each fit's uncertainty. The point noise perpendicular to a surface
is the range noise times the cosine of the incidence; its variance is estimated from the
residuals, pooled with that prior as ``noise_prior_weight`` pseudo-residuals (so a
5-point fit cannot claim millimetres). The support rule adds the quantization of the
silhouette and front by the beam spacing, and ``box_model_std_m`` for boxes that are not
square. No covariance has an eigenvalue below ``cov_floor_m2``.
"""
from __future__ import annotations

import math

import numba as nb
import numpy as np

# Compiled kernels: numpy's error model (no ZeroDivisionError checks on every division;
# every division here is guarded or harmless), cached on disk. The corner path is inlined
# into the kernel (its call overhead per cluster cost ~15%); inlining everything would
# double the first-run compile time for a few percent more.
_jit = nb.njit(cache=True, error_model="numpy")
_jit_inline = nb.njit(cache=True, error_model="numpy", inline="always")

# Indices into the parameter array, in the order of ``FeatureConfig._params``.
(_P_SIGMA, _P_PRIOR_W, _P_JUMP_MIN, _P_LAMBDA, _P_GAP, _P_POLE_MIN_PTS, _P_POLE_EXTENT, _P_OCCL,
 _P_CIRC_MIN_PTS, _P_R_MIN, _P_R_MAX, _P_RMS_MAX, _P_BOX_STD, _P_SPLIT, _P_SEG_LEN, _P_SEG_PTS,
 _P_COS_MIN, _P_COS_MAX, _P_FLOOR, _P_CHI2_Z) = range(20)


@_jit
def _noise_var(rss, dof, prior_var, p):
    """Residual variance pooled with ``noise_prior_weight`` pseudo-residuals of ``prior_var``."""
    w = p[_P_PRIOR_W]
    return (rss + w * prior_var) / max(dof + w, 1e-9)


@_jit
def _chi2_quantile(dof, z):
    """Wilson-Hilferty approximation of the chi-square quantile at normal score ``z``."""
    k = max(dof, 1.0)
    return k * (1.0 - 2.0 / (9.0 * k) + z * math.sqrt(2.0 / (9.0 * k))) ** 3


@_jit
def _circle(px, py, lo, hi, width_rad, inc, p, fx, fc):
    """Circle fit of returns lo..hi, whose silhouette spans ``width_rad`` of bearing.

    Geometric residuals |p_i - c| - R plus the silhouette row R - |c| sin(width / 2),
    weighted by their variances (see the module docstring). On acceptance writes the
    centre to ``fx`` and its covariance to ``fc`` and returns the residual sum of squares
    of the returns; -1 if rejected."""
    n = hi - lo + 1
    mx = 0.0
    my = 0.0
    for i in range(lo, hi + 1):
        mx += px[i]
        my += py[i]
    mx /= n
    my /= n
    suu = suv = svv = suuu = svvv = suvv = svuu = 0.0
    for i in range(lo, hi + 1):
        u, v = px[i] - mx, py[i] - my
        suu += u * u
        suv += u * v
        svv += v * v
        suuu += u * u * u
        svvv += v * v * v
        suvv += u * v * v
        svuu += v * u * u
    det = suu * svv - suv * suv
    if det <= 1e-12 * (suu + svv) ** 2:
        return -1.0                        # collinear: no circle
    bu = 0.5 * (suuu + suvv)
    bv = 0.5 * (svvv + svuu)
    uc = (svv * bu - suv * bv) / det
    vc = (suu * bv - suv * bu) / det
    cx, cy = mx + uc, my + vc
    rad = math.sqrt(uc * uc + vc * vc + (suu + svv) / n)
    if not (0.5 * p[_P_R_MIN] <= rad <= 2.0 * p[_P_R_MAX]) or cx * mx + cy * my <= mx * mx + my * my:
        return -1.0                         # no plausible column (or its centre not behind the arc)
    sigma2 = p[_P_SIGMA] ** 2
    var_p = sigma2 * (2.0 / 3.0)            # mean cos^2 of the incidence over a visible half circle
    sh, ch = math.sin(0.5 * width_rad), math.cos(0.5 * width_rad)
    # a.. is the information matrix in units of the point variance; the silhouette row
    # enters with weight k = var_p / var_w.
    a11 = a12 = a13 = a22 = a23 = a33 = 0.0
    w1 = w2 = 0.0
    k = 0.0
    for _ in range(8):
        a11 = a12 = a13 = a22 = a23 = a33 = 0.0
        g1 = g2 = g3 = 0.0
        for i in range(lo, hi + 1):
            dx, dy = px[i] - cx, py[i] - cy
            d = math.sqrt(dx * dx + dy * dy)
            if d < 1e-12:
                return -1.0
            j1, j2 = -dx / d, -dy / d       # d(residual)/d(cx, cy); d/dR = -1
            res = d - rad
            a11 += j1 * j1
            a12 += j1 * j2
            a13 -= j1
            a22 += j2 * j2
            a23 -= j2
            a33 += 1.0
            g1 += j1 * res
            g2 += j2 * res
            g3 -= res
        dc = math.hypot(cx, cy)
        var_w = (0.5 * dc * ch) ** 2 * inc * inc / 6.0   # each tangent uniform within one increment
        k = var_p / var_w
        w1, w2 = -cx / dc * sh, -cy / dc * sh            # silhouette row (w1, w2, 1)
        rw = rad - dc * sh
        a11 += k * w1 * w1
        a12 += k * w1 * w2
        a13 += k * w1
        a22 += k * w2 * w2
        a23 += k * w2
        a33 += k
        ok, d1, d2, d3 = _solve3(a11, a12, a13, a22, a23, a33,
                                 -(g1 + k * w1 * rw), -(g2 + k * w2 * rw), -(g3 + k * rw))
        if not ok:
            return -1.0
        cx += d1
        cy += d2
        rad += d3
        if abs(d1) + abs(d2) + abs(d3) < 1e-6:
            break
    if not (p[_P_R_MIN] <= rad <= p[_P_R_MAX]):
        return -1.0
    rss = 0.0
    r_pts = 0.0
    cos2 = 0.0
    for i in range(lo, hi + 1):
        dx, dy = px[i] - cx, py[i] - cy
        d = math.hypot(dx, dy)
        rp = math.hypot(px[i], py[i])
        rss += (d - rad) ** 2
        r_pts += rp
        cos2 += ((dx * px[i] + dy * py[i]) / (d * rp)) ** 2
    dc = math.hypot(cx, cy)
    if dc <= r_pts / n:                     # the arc must bulge toward the sensor
        return -1.0
    prior = sigma2 * max(cos2 / n, 0.05)
    if math.sqrt(rss / n) > p[_P_RMS_MAX] or rss / prior > _chi2_quantile(n - 2.0, p[_P_CHI2_Z]):
        return -1.0                        # residuals too large for a circle: a box
    var_pt = _noise_var(rss, n - 3.0, prior, p)
    dk = var_pt / var_w - k                 # re-weight the silhouette row to the pooled noise
    a11 += dk * w1 * w1
    a12 += dk * w1 * w2
    a13 += dk * w1
    a22 += dk * w2 * w2
    a23 += dk * w2
    a33 += dk
    # Centre block of the inverse: Schur complement of the radius row.
    b11 = a11 - a13 * a13 / a33
    b12 = a12 - a13 * a23 / a33
    b22 = a22 - a23 * a23 / a33
    det = b11 * b22 - b12 * b12
    if det <= 0.0:
        return -1.0
    fx[0], fx[1] = cx, cy
    fc[0, 0] = var_pt * b22 / det
    fc[0, 1] = fc[1, 0] = -var_pt * b12 / det
    fc[1, 1] = var_pt * b11 / det
    return rss


@_jit
def _solve3(a11, a12, a13, a22, a23, a33, b1, b2, b3):
    """Symmetric 3x3 solve by Cramer's rule."""
    c11 = a22 * a33 - a23 * a23
    c12 = a13 * a23 - a12 * a33
    c13 = a12 * a23 - a13 * a22
    det = a11 * c11 + a12 * c12 + a13 * c13
    if abs(det) < 1e-300:
        return False, 0.0, 0.0, 0.0
    c22 = a11 * a33 - a13 * a13
    c23 = a12 * a13 - a11 * a23
    c33 = a11 * a22 - a12 * a12
    return (True, (c11 * b1 + c12 * b2 + c13 * b3) / det, (c12 * b1 + c22 * b2 + c23 * b3) / det,
            (c13 * b1 + c23 * b2 + c33 * b3) / det)


@_jit
def _line_rss(n, sx, sy, sxx, sxy, syy):
    """Residual sum of squares of the total-least-squares line through n points, from sums."""
    cxx = sxx - sx * sx / n
    cyy = syy - sy * sy / n
    cxy = sxy - sx * sy / n
    return max(0.5 * (cxx + cyy) - math.sqrt(0.25 * (cxx - cyy) ** 2 + cxy * cxy), 0.0)


@_jit
def _polyline_rss(px, py, lo, hi):
    """Smallest residual sum of squares of returns lo..hi as one straight face or two
    faces meeting at a return (the outline a square post or small box shows)."""
    n = hi - lo + 1
    acc = np.zeros((n + 1, 5))                # prefix sums of x, y, xx, xy, yy
    for i in range(n):
        x, y = px[lo + i], py[lo + i]
        acc[i + 1, 0] = acc[i, 0] + x
        acc[i + 1, 1] = acc[i, 1] + y
        acc[i + 1, 2] = acc[i, 2] + x * x
        acc[i + 1, 3] = acc[i, 3] + x * y
        acc[i + 1, 4] = acc[i, 4] + y * y
    best = _line_rss(n, acc[n, 0], acc[n, 1], acc[n, 2], acc[n, 3], acc[n, 4])
    for k in range(2, n - 2):                 # faces 0..k and k..n-1, each >= 3 returns
        a = _line_rss(k + 1, acc[k + 1, 0], acc[k + 1, 1], acc[k + 1, 2], acc[k + 1, 3], acc[k + 1, 4])
        b = _line_rss(n - k, acc[n, 0] - acc[k, 0], acc[n, 1] - acc[k, 1], acc[n, 2] - acc[k, 2],
                      acc[n, 3] - acc[k, 3], acc[n, 4] - acc[k, 4])
        best = min(best, a + b)
    return best


@_jit
def _support_centre(px, py, lo, hi, th_first, th_last, inc, p, fx, fc):
    """Centre of a post or small box from its silhouette (bearings of the end beams
    ``th_first``, ``th_last``) and its front depth: see the module docstring."""
    half = 0.5 * (th_last - th_first + inc)   # the tangents lie within one increment outside
    th = 0.5 * (th_first + th_last)
    ux, uy = math.cos(th), math.sin(th)
    dmin = np.inf
    for i in range(lo, hi + 1):
        dmin = min(dmin, px[i] * ux + py[i] * uy)
    sigma = p[_P_SIGMA]
    front = 0.0
    n_front = 0
    for i in range(lo, hi + 1):               # the returns on the front face
        dep = px[i] * ux + py[i] * uy
        if dep <= dmin + 2.0 * sigma:
            front += dep
            n_front += 1
    front /= n_front
    sh = math.sin(half)
    depth = front / (1.0 - sh)
    fx[0] = depth * ux
    fx[1] = depth * uy
    spacing = front * inc                     # beam spacing at the object
    q = spacing * spacing / 12.0              # variance of a position uniform within one spacing
    box = p[_P_BOX_STD] ** 2
    var_u = sigma * sigma / n_front + 0.5 * q + q + box   # front noise, half width, front between beams
    var_v = 0.5 * q + 0.25 * box                           # mid bearing: two ends, each within a spacing
    vx, vy = -uy, ux
    fc[0, 0] = var_u * ux * ux + var_v * vx * vx
    fc[0, 1] = fc[1, 0] = var_u * ux * uy + var_v * vx * vy
    fc[1, 1] = var_u * uy * uy + var_v * vy * vy


@_jit_inline
def _split(px, py, lo, hi, thr, min_len, min_pts, work, stack):
    """Iterative end-point fit, then merge: breakpoints (indices into returns) in ``work``,
    ascending, first = lo, last = hi; returns their count. ``stack`` (64, 2) is scratch.

    A segment too short (chord < ``min_len``) or too sparse (< ``min_pts`` returns) to
    hold a face is not split further: its pieces could not be faces either, and its end
    points, shared with its neighbours, stay the same."""
    # Depth first with the left half on top, so final segments come out left to right.
    work[0] = lo
    nb_ = 1
    stack[0, 0], stack[0, 1] = lo, hi
    top = 1
    min_len2 = min_len * min_len
    while top > 0:
        top -= 1
        a, b = stack[top, 0], stack[top, 1]
        ex, ey = px[b] - px[a], py[b] - py[a]
        if b - a < min_pts or ex * ex + ey * ey < min_len2 or top + 2 > len(stack):
            work[nb_] = b
            nb_ += 1
            continue
        k, dmax = _farthest(px, py, a, b)
        if dmax > thr:
            stack[top, 0], stack[top, 1] = k, b
            stack[top + 1, 0], stack[top + 1, 1] = a, k
            top += 2
        else:
            work[nb_] = b
            nb_ += 1
    # Merge: drop a breakpoint whose two segments together stay within the threshold
    # (tested only where the chords are within ~30 degrees of collinear).
    i = 1
    while i < nb_ - 1:
        a, j, b = work[i - 1], work[i], work[i + 1]
        ux, uy = px[j] - px[a], py[j] - py[a]
        vx, vy = px[b] - px[j], py[b] - py[j]
        dot = ux * vx + uy * vy
        merge = False
        if dot > 0.0 and dot * dot > 0.75 * (ux * ux + uy * uy) * (vx * vx + vy * vy):
            k, dmax = _farthest(px, py, a, b)
            merge = dmax <= thr
        if merge:
            for j in range(i, nb_ - 1):
                work[j] = work[j + 1]
            nb_ -= 1
        else:
            i += 1
    return nb_


@_jit_inline
def _farthest(px, py, a, b):
    """Return strictly between a and b farthest from the chord a-b, and its distance."""
    ex, ey = px[b] - px[a], py[b] - py[a]
    L = math.hypot(ex, ey)
    if L < 1e-12:
        ex, ey, L = 1.0, 0.0, 1.0
    best, kbest = -1.0, a
    for k in range(a + 1, b):
        d = abs((px[k] - px[a]) * ey - (py[k] - py[a]) * ex)
        if d > best:
            best, kbest = d, k
    return kbest, best / L


@_jit_inline
def _tls(px, py, a, b):
    """Total-least-squares line of returns a..b: (centroid x, y, direction x, y, residual
    sum of squares, sum of squared along-line offsets, length, count, squared cosine of
    the incidence at the centroid)."""
    n = b - a + 1
    ox, oy = px[a], py[a]                     # sums about the first return, for precision
    sx = sy = sxx = sxy = syy = 0.0
    for i in range(a, b + 1):
        u, v = px[i] - ox, py[i] - oy
        sx += u
        sy += v
        sxx += u * u
        sxy += u * v
        syy += v * v
    mu, mv = sx / n, sy / n
    cxx = sxx - sx * mu
    cxy = sxy - sx * mv
    cyy = syy - sy * mv
    th = 0.5 * math.atan2(2.0 * cxy, cxx - cyy)
    dx, dy = math.cos(th), math.sin(th)
    half = 0.5 * (cxx + cyy)
    root = math.sqrt(0.25 * (cxx - cyy) ** 2 + cxy * cxy)
    mx, my = ox + mu, oy + mv
    length = abs((px[b] - px[a]) * dx + (py[b] - py[a]) * dy)
    cos2 = (mx * dy - my * dx) ** 2 / (mx * mx + my * my)
    return mx, my, dx, dy, max(half - root, 0.0), half + root, length, n, cos2


@_jit_inline
def _emit(kind, xy, cov, scan, beams, m, k, fx, fc, s, b0, b1, mount, p):
    """Write feature m, moved from the sensor frame to base_link by ``mount`` (x, y, yaw)."""
    c, sn = math.cos(mount[4]), math.sin(mount[4])
    kind[m] = k
    xy[m, 0] = mount[2] + c * fx[0] - sn * fx[1]
    xy[m, 1] = mount[3] + sn * fx[0] + c * fx[1]
    a, b, d = _floored(fc[0, 0], fc[0, 1], fc[1, 1], p[_P_FLOOR])
    # R C R^T for the rotation R = [[c, -s], [s, c]].
    cov[m, 0, 0] = c * c * a - 2 * c * sn * b + sn * sn * d
    cov[m, 0, 1] = cov[m, 1, 0] = c * sn * (a - d) + (c * c - sn * sn) * b
    cov[m, 1, 1] = sn * sn * a + 2 * c * sn * b + c * c * d
    scan[m] = s
    beams[m, 0] = b0
    beams[m, 1] = b1


@_jit
def _floored(a, b, d, floor):
    """The symmetric 2x2 matrix [[a, b], [b, d]] with its eigenvalues raised to >= ``floor``."""
    half, diff = 0.5 * (a + d), 0.5 * (a - d)
    root = math.sqrt(diff * diff + b * b)
    lo, hi = half - root, half + root
    if hi <= floor:
        return floor, 0.0, floor
    if lo >= floor:
        return a, b, d
    # Raise the small eigenvalue along its eigenvector v: C + (floor - lo) v v^T.
    if abs(b) > 1e-30:
        vx, vy = b, lo - a
    elif a <= d:
        vx, vy = 1.0, 0.0
    else:
        vx, vy = 0.0, 1.0
    k = (floor - lo) / (vx * vx + vy * vy)
    return a + k * vx * vx, b + k * vx * vy, d + k * vy * vy

"""The EKF's compiled arithmetic (:class:`fleetsim.localization.ekf.PoseEKF`, backend
``"compiled"``): odometry prediction, the stacked range-bearing update, the measurement model
and its Jacobians, and the features' range-bearing covariances — the same products in the
same order as filterpy's path."""
from __future__ import annotations

import numba as nb
import numpy as np
from llvmlite import ir
from numba.core import types
from numba.extending import intrinsic


@nb.njit(cache=True)
def _motion_jacobian_and_noise(yaw, u, variances, extra_q):
    """F = ∂f/∂x and Q = G (Σ_u + extra) G^T of the odometry composition f(x, u)."""
    c, s = np.cos(yaw), np.sin(yaw)
    F = np.eye(3)
    F[0, 2] = -s * u[0] - c * u[1]
    F[1, 2] = c * u[0] - s * u[1]
    G = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    Q = G @ (np.diag(variances) + extra_q) @ G.T
    return F, Q


@nb.njit(cache=True)
def _predict(x, P, u, alphas, extra_q, moved):
    """The compiled predict: the pose composed with ``u`` (heading wrapped), ``F P F^T + Q``
    as :meth:`PoseEKF.predict`'s filterpy path computes them, and ``moved`` (distance,
    turn since the last map update) advanced in place."""
    a1, a2, a3, a4 = alphas[0], alphas[1], alphas[2], alphas[3]
    dx, dy, dyaw = u[0], u[1], u[2]
    variances = np.array([a3 * dx * dx + a4 * dyaw * dyaw, a3 * dy * dy + a4 * dyaw * dyaw,
                          a1 * dyaw * dyaw + a2 * (dx * dx + dy * dy)])
    F, Q = _motion_jacobian_and_noise(x[2], u, variances, extra_q)
    xn = _compose(x, u)
    xn[2] = (xn[2] + np.pi) % (2 * np.pi) - np.pi
    moved[0] += np.hypot(dx, dy)
    moved[1] += abs(dyaw)
    return xn, F @ P @ F.T + Q


@nb.njit(cache=True)
def _update(x, P, z, R, lm):
    """The compiled stacked update (filterpy's ``update`` with the Joseph form, the heading
    wrapped, ``P`` symmetrised): returns ``(x, P, y, S^-1)``, the residual and inverse
    innovation covariance."""
    H = _stacked_jacobian(x, lm)
    PHT = P @ H.T
    S = H @ PHT + R
    SI = np.linalg.inv(S)
    K = PHT @ SI
    y = _residual(z, _stacked_hx(x, lm))
    xn = x + K @ y
    xn[2] = (xn[2] + np.pi) % (2 * np.pi) - np.pi
    I_KH = np.eye(3) - K @ H
    Pn = I_KH @ P @ I_KH.T + K @ R @ K.T
    return xn, 0.5 * (Pn + Pn.T), y, SI


@nb.njit(cache=True)
def _compose(x, u):
    c, s = np.cos(x[2]), np.sin(x[2])
    return np.array([x[0] + c * u[0] - s * u[1], x[1] + s * u[0] + c * u[1], x[2] + u[2]])


@intrinsic
def _fma(typingctx, a, b, c):
    """a * b + c with a single rounding (LLVM's fma)."""
    def codegen(context, builder, signature, args):
        return builder.call(builder.module.declare_intrinsic("llvm.fma", [ir.DoubleType()] * 3), args)
    return types.float64(types.float64, types.float64, types.float64), codegen


@nb.njit(cache=True, inline="always")
def _dot2(a0, a1, b0, b1):
    """a0 * b0 + a1 * b1 rounded as a BLAS kernel does it: the second product fused."""
    return _fma(a1, b1, a0 * b0)


@nb.njit(cache=True)
def _range_bearing(xy, cov):
    """Base-frame positions (m, 2) with covariances (m, 2, 2) -> (range, bearing) (m, 2)
    and their covariances R = J cov J^T (m, 2, 2) through the polar Jacobian J.

    The 2 x 2 products are written out (a BLAS call per product cost ~1 us) with the
    rounding of the BLAS kernel they replace, so the results are unchanged."""
    m = xy.shape[0]
    z = np.empty((m, 2))
    R = np.empty((m, 2, 2))
    for i in range(m):
        x, y = xy[i, 0], xy[i, 1]
        q = x * x + y * y
        r = np.sqrt(q)
        z[i, 0], z[i, 1] = r, np.arctan2(y, x)
        j00, j01, j10, j11 = x / r, y / r, -y / q, x / q
        c = cov[i]
        a00, a01 = _dot2(j00, j01, c[0, 0], c[1, 0]), _dot2(j00, j01, c[0, 1], c[1, 1])
        a10, a11 = _dot2(j10, j11, c[0, 0], c[1, 0]), _dot2(j10, j11, c[0, 1], c[1, 1])
        R[i, 0, 0], R[i, 0, 1] = _dot2(a00, a01, j00, j01), _dot2(a00, a01, j10, j11)
        R[i, 1, 0], R[i, 1, 1] = _dot2(a10, a11, j00, j01), _dot2(a10, a11, j10, j11)
    return z, R


@nb.njit(cache=True)
def _block_diag(blocks):
    n = blocks.shape[0]
    out = np.zeros((2 * n, 2 * n))
    for k in range(n):
        out[2 * k:2 * k + 2, 2 * k:2 * k + 2] = blocks[k]
    return out


@nb.njit(cache=True)
def _jacobians(x, lm):
    """(L, 2, 3) Jacobians of (range, bearing) to each landmark w.r.t. the pose."""
    H = np.zeros((lm.shape[0], 2, 3))
    for k in range(lm.shape[0]):
        dx, dy = lm[k, 0] - x[0], lm[k, 1] - x[1]
        q = dx * dx + dy * dy
        r = np.sqrt(q)
        H[k, 0, 0], H[k, 0, 1] = -dx / r, -dy / r
        H[k, 1, 0], H[k, 1, 1], H[k, 1, 2] = dy / q, -dx / q, -1.0
    return H


@nb.njit(cache=True)
def _stacked_hx(x, lm):
    """Predicted (range, bearing) to each landmark, stacked (2L,)."""
    out = np.empty(2 * lm.shape[0])
    for k in range(lm.shape[0]):
        dx, dy = lm[k, 0] - x[0], lm[k, 1] - x[1]
        out[2 * k] = np.sqrt(dx * dx + dy * dy)
        out[2 * k + 1] = (np.arctan2(dy, dx) - x[2] + np.pi) % (2 * np.pi) - np.pi
    return out


@nb.njit(cache=True)
def _stacked_jacobian(x, lm):
    return _jacobians(x, lm).reshape(-1, 3)


@nb.njit(cache=True)
def _residual(z, hx):
    """z - h(x) with every bearing wrapped to [-pi, pi)."""
    y = z - hx
    for k in range(1, y.shape[0], 2):
        y[k] = (y[k] + np.pi) % (2 * np.pi) - np.pi
    return y

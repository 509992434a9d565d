"""Numerics of the bridge identifiability experiment (drivers/bridge_identifiability.py).

Pure functions, no solver runs:
  * the paper's objective, Eq. 1: f_v = ln(sum_i |d_ex,i - d_i| + 1e-16);
  * an objective landscape over (E, rho) from a few solver runs per E value, using that the
    static response is linear in the loads (self-weight is proportional to rho; a fixed top load
    is not): d(E, rho) = rho a(E) + b(E), from runs at two densities;
  * the valley floor of an L1 objective along rho at fixed E (a weighted median: exact);
  * precisions of parameter combinations (ln(rho/E), ln(E rho)) from a covariance matrix.
"""
from __future__ import annotations

import math

import numpy as np

EPS = 1e-16  # paper, below Eq. 1


def objective_eq1(d_ex: list[float], d: list[float]) -> float:
    """Paper Eq. 1 with the natural log (errata E11): ln(sum |d_ex - d| + 1e-16)."""
    return math.log(sum(abs(a - b) for a, b in zip(d_ex, d)) + EPS)


def objective_eq1_grid(d_ex: list[float], columns: list, rhos: list[float]) -> list[list[float]]:
    """objective_eq1 at d = rho a + b for every (a, b) in columns and rho in rhos (numpy)."""
    dx = np.asarray(d_ex)
    out = []
    for a, b in columns:
        d = np.outer(rhos, a) + np.asarray(b)[None, :]
        out.append(np.log(np.abs(d - dx[None, :]).sum(axis=1) + EPS).tolist())
    return out


def l1(d_ex: list[float], d: list[float]) -> float:
    return sum(abs(a - b) for a, b in zip(d_ex, d))


def rms(d: list[float]) -> float:
    return math.sqrt(sum(x * x for x in d) / len(d))


def linear_in_rho(d_lo: list[float], d_hi: list[float], rho_lo: float, rho_hi: float):
    """(a, b) with d(rho) = rho a + b through the runs at rho_lo and rho_hi."""
    a = [(h - l) / (rho_hi - rho_lo) for l, h in zip(d_lo, d_hi)]
    b = [l - rho_lo * ai for l, ai in zip(d_lo, a)]
    return a, b


def interpolate_columns(es: list[float], cols: list[list[float]], E: float) -> list[float]:
    """Cubic Lagrange interpolation in ln E through the 4 grid columns around E, applied to
    E c(E) (c ~ 1/E for a stone-only compliance, so E c varies slowly: by the joints' share
    only). cols[j] is a list of values at es[j]."""
    n = len(es)
    j = max(1, min(n - 3, next((k for k in range(n - 1) if E <= es[k + 1]), n - 2) - 1))
    idx = [k for k in range(j - 1, j + 3) if 0 <= k < n]
    t = [math.log(es[k]) for k in idx]
    x = math.log(E)
    w = []
    for a in range(len(idx)):
        p = 1.0
        for b in range(len(idx)):
            if a != b:
                p *= (x - t[b]) / (t[a] - t[b])
        w.append(p)
    m = len(cols[0])
    return [sum(w[a] * es[idx[a]] * cols[idx[a]][i] for a in range(len(idx))) / E for i in range(m)]


def at_rho(a: list[float], b: list[float], rho: float) -> list[float]:
    return [rho * ai + bi for ai, bi in zip(a, b)]


def l1_valley_floor(d_ex: list[float], a: list[float], b: list[float], lo: float, hi: float):
    """min over rho in [lo, hi] of sum_i |d_ex,i - (rho a_i + b_i)|, and the minimiser.

    The sum is convex and piecewise linear in rho with kinks at rho_i = (d_ex,i - b_i) / a_i;
    its minimiser is the median of the rho_i weighted by |a_i| (data with a_i = 0 do not
    depend on rho). Returns (misfit, rho_min)."""
    pts = sorted(((dx - bi) / ai, abs(ai)) for dx, ai, bi in zip(d_ex, a, b) if ai != 0.0)
    total = sum(w for _, w in pts)
    acc, rho_min = 0.0, pts[-1][0]
    for r, w in pts:
        acc += w
        if acc >= 0.5 * total:
            rho_min = r
            break
    rho_min = min(max(rho_min, lo), hi)
    return l1(d_ex, at_rho(a, b, rho_min)), rho_min


def l2_valley_floor(d_ex: list[float], a: list[float], b: list[float], lo: float, hi: float):
    """min over rho in [lo, hi] of sum_i (rho a_i + b_i - d_ex,i)^2 (least squares in one
    unknown: rho = sum a (d_ex - b) / sum a^2, clipped to the bounds). Returns (sum, rho_min)."""
    rho = sum(ai * (dx - bi) for dx, ai, bi in zip(d_ex, a, b)) / sum(ai * ai for ai in a)
    rho = min(max(rho, lo), hi)
    return sum((rho * ai + bi - dx) ** 2 for dx, ai, bi in zip(d_ex, a, b)), rho


def profile_interval(xs: list[float], ys: list[float], level: float):
    """Around the middle of xs (the truth), the interval where ys <= level, its ends
    interpolated linearly in ln x between grid values (the bounds when ys stays below)."""
    j0 = len(xs) // 2
    ends = []
    for step in (-1, 1):
        j, end = j0, xs[-1] if step > 0 else xs[0]
        while 0 <= j + step < len(xs):
            if ys[j + step] > level:
                s = (level - ys[j]) / (ys[j + step] - ys[j])
                end = math.exp(math.log(xs[j]) + s * (math.log(xs[j + step]) - math.log(xs[j])))
                break
            j += step
        ends.append(end)
    return ends[0], ends[1]


def uniform_rms_noise_l1(d_ex: list[float], fraction: float = 0.05) -> float:
    """Expected L1 norm of the authors' noise (errata E10): e_i uniform on +-fraction/2 rms(d),
    so E|e_i| = fraction rms(d) / 4, summed over the data."""
    return len(d_ex) * fraction * rms(d_ex) / 4.0


def uniform_rms_noise_std(d_ex: list[float], fraction: float = 0.05) -> float:
    """Standard deviation of one datum of that noise: fraction rms(d) / sqrt(12)."""
    return fraction * rms(d_ex) / math.sqrt(12.0)


def log_combination_std(cov: list[list[float]], x: list[float], weights: list[float]) -> float:
    """Standard deviation of sum_k w_k ln(x_k) (linearised: the gradient is w_k / x_k), e.g.
    w = (-1, 0, 1) for ln(rho / E) with x = (E, nu, rho)."""
    g = [w / xi for w, xi in zip(weights, x)]
    var = sum(g[k] * cov[k][l] * g[l] for k in range(len(g)) for l in range(len(g)))
    return math.sqrt(max(var, 0.0))


def correlation(a: list[float], b: list[float]) -> float:
    """Pearson correlation of two equally long lists (the shape agreement of two profiles)."""
    n = len(a)
    ma, mb = sum(a) / n, sum(b) / n
    sab = sum((x - ma) * (y - mb) for x, y in zip(a, b))
    saa = sum((x - ma) ** 2 for x in a)
    sbb = sum((y - mb) ** 2 for y in b)
    return sab / math.sqrt(saa * sbb) if saa > 0 and sbb > 0 else float("nan")


def geometric(lo: float, hi: float, n: int) -> list[float]:
    """n values from lo to hi with a constant ratio (n odd puts sqrt(lo hi) in the middle)."""
    if n == 1:
        return [math.sqrt(lo * hi)]
    return [lo * (hi / lo) ** (k / (n - 1)) for k in range(n)]

#!/usr/bin/python3
"""Bridge identifiability figures (experiment bridge_identifiability; not figures of the paper).

    /usr/bin/python3 reproduce/plots/bridge_identifiability.py --results {results} \
        --output-dir {output_dir}

Writes
  bridge_identifiability_landscape.{png,pdf}: the paper's objective (Eq. 1, natural log) over
      (E, rho) with nu = 0.15 for noise-free data, one panel per reading (static in both modes,
      the transient snapshot in full mode); the valley floor, the line rho / E = true ratio,
      Ceres' 95 % ellipse for the authors' noise level, the true values and the paper's
      Table 3 optimum;
  bridge_identifiability_valley.{png,pdf}: along the valley, the noise-free L1 misfit in units
      of the L1 norm of the authors' noise (left), sqrt(Delta chi^2) of the least-squares
      profile over rho (middle: 1 = one standard deviation of E with nu fixed), and for the
      snapshot readings the misfit over rho at E = 32 GPa (right: the further basins).
"""
from __future__ import annotations

import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

import plot_style as ps  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

TITLES = {"paper_static": "a) paper supports, gravity, static",
          "paper_topload_static": "b) paper supports + top load, static",
          "authors_static": "c) authors' rollers + top load, static",
          "paper_snapshot": "d) paper supports, snapshot t = 0.0825 s",
          "authors_snapshot": "e) authors' rollers + top load, snapshot"}
TRUE_E, TRUE_RHO = 32.0, 2500.0            # GPa, kg/m3 (Table 3, real)
PAPER_E, PAPER_RHO = 31.25, 2437.0         # Table 3, optimum
CHI2_95_2DOF = 5.991                       # chi^2 quantile, 2 degrees of freedom, 95 %


def ellipse(cov, n=200):
    """Points of the 95 % ellipse of a 2 x 2 covariance of (E [Pa], rho) around the truth."""
    c = np.array(cov, dtype=float)
    w, v = np.linalg.eigh(c)
    t = np.linspace(0, 2 * math.pi, n)
    pts = (v @ np.diag(np.sqrt(np.maximum(w, 0) * CHI2_95_2DOF)) @ np.vstack([np.cos(t), np.sin(t)]))
    return TRUE_E + pts[0] * 1e-9, TRUE_RHO + pts[1]


def landscape(series: dict, out: str) -> None:
    keys = [k for k in TITLES if f"landscape_{k}" in series]
    ncols = 2
    nrows = math.ceil(len(keys) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(7.2, 3.2 * nrows), squeeze=False)
    levels = np.linspace(-14, -6, 17)
    for ax, k in zip(axes.flat, keys):
        s = series[f"landscape_{k}"]
        E = np.array(s["x"])
        rho = np.array(s["rho"])
        fv = np.array(s["fv"], dtype=float).T  # rows: rho, columns: E; None (diverged) -> nan
        fv = np.ma.masked_invalid(np.clip(fv, levels[0], levels[-1]))
        cs = ax.contourf(E, rho, fv, levels=levels, cmap="viridis")
        ax.contour(E, rho, fv, levels=levels[::2], colors="white", linewidths=0.3)
        ax.plot(E, TRUE_RHO * E / TRUE_E, color="white", linestyle="--", linewidth=0.9, label="_nolegend_")
        if s.get("grid") == "columns":  # a 7 x 7 grid cannot resolve the snapshot's valley floor
            ps.plot_ours(ax, E, s["y"], label="valley floor", color="C3", marker=None, linewidth=1.2)
        ex, ey = ellipse(s["ceres_cov_E_rho"])
        ps.plot_ours(ax, ex, ey, label="Ceres 95 % ellipse", color="C1", marker=None, linewidth=1.2)
        ps.plot_ours(ax, [TRUE_E], [TRUE_RHO], label="true values", color="C1", marker="*",
                     markersize=9, linestyle="none")
        ps.plot_paper(ax, [PAPER_E], [PAPER_RHO], label="paper: Table 3 optimum")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlim(E[0], E[-1])
        ax.set_ylim(rho[0], rho[-1])
        ax.set_xticks([16, 24, 32, 48, 64])
        ax.set_xticklabels(["16", "24", "32", "48", "64"])
        ax.set_yticks([1250, 1800, 2500, 3500, 5000])
        ax.set_yticklabels(["1250", "1800", "2500", "3500", "5000"])
        ax.minorticks_off()
        ax.set_title(TITLES[k] + (" (grid)" if s.get("grid") == "direct" else ""))
        ps.label_axes(ax, ("E", "GPa"), ("rho", "kg/m3"))
        ax.grid(False)
        fig.colorbar(cs, ax=ax, label="f_v = ln(sum |d_ex - d| [m]) [-]")
        ax.legend(loc="upper left", frameon=True, fontsize=6)
        ps.finish(ax, legend=False)
    for ax in list(axes.flat)[len(keys):]:
        ax.set_visible(False)
    fig.tight_layout()
    ps.save(fig, out, "bridge_identifiability_landscape")


def valley(series: dict, out: str) -> None:
    cuts = [k for k in TITLES if series.get(f"landscape_{k}", {}).get("cut_rho")]
    fig, axes = plt.subplots(1, 3 if cuts else 2, figsize=(10.5, 3.2) if cuts else ps.DOUBLE_COLUMN)
    a1, a2 = axes[0], axes[1]
    for i, k in enumerate(TITLES):
        s = series.get(f"landscape_{k}")
        if not s:
            continue
        label = TITLES[k].split(") ", 1)[1]
        if s.get("grid") == "columns":  # static readings (the snapshot grid is too coarse)
            ps.plot_ours(a1, s["x"], s["floor_over_noise"], label=label, color=f"C{i}", marker=None)
            ps.plot_ours(a2, s["x"], [math.sqrt(c) for c in s["chi2_profile"]], label=label,
                         color=f"C{i}", marker=None)
    a1.axhline(1.0, color="black", linewidth=0.8, label="_nolegend_")
    a1.set_yscale("log")
    a1.set_xscale("log")
    a1.set_title("static: valley floor, L1 misfit / noise L1 norm")
    ps.label_axes(a1, ("E", "GPa"), ("misfit / noise", "-"))
    a1.set_ylim(1e-2, 3)
    a1.legend(loc="lower center", fontsize=6, frameon=True)
    ps.finish(a1, legend=False)
    for lev in (1.0, 2.0):
        a2.axhline(lev, color="black", linewidth=0.8, linestyle=":" if lev > 1 else "-", label="_nolegend_")
    a2.set_xscale("log")
    a2.set_yscale("log")
    a2.set_title("static: least-squares profile over rho (nu fixed)")
    ps.label_axes(a2, ("E", "GPa"), ("sqrt(Delta chi^2)", "-"))
    a2.set_ylim(0.1, 20)
    a2.legend(loc="lower center", fontsize=6, frameon=True)
    ps.finish(a2, legend=False)
    for a in (a1, a2):
        a.set_xticks([16, 24, 32, 48, 64])
        a.set_xticklabels(["16", "24", "32", "48", "64"])
        a.minorticks_off()
    if cuts:  # snapshot: the misfit over rho at the true E (basins one oscillation period apart)
        a3 = axes[2]
        for k in cuts:
            s = series[f"landscape_{k}"]
            i = list(TITLES).index(k)
            y = [np.nan if v is None else max(v, 1e-3) for v in s["cut_over_noise"]]
            ps.plot_ours(a3, s["cut_rho"], y, label=TITLES[k].split(") ", 1)[1], color=f"C{i}")
        a3.axhline(1.0, color="black", linewidth=0.8, label="_nolegend_")
        a3.set_xscale("log")
        a3.set_yscale("log")
        a3.set_title("snapshot: cut at E = 32 GPa")
        ps.label_axes(a3, ("rho", "kg/m3"), ("misfit / noise", "-"))
        a3.set_xticks([1250, 1800, 2500, 3500, 5000])
        a3.set_xticklabels(["1250", "1800", "2500", "3500", "5000"])
        a3.minorticks_off()
        a3.legend(loc="lower center", fontsize=6, frameon=True)
        ps.finish(a3, legend=False)
    fig.tight_layout()
    ps.save(fig, out, "bridge_identifiability_valley")


def main(argv=None) -> int:
    res, output_dir = ps.results_and_output_dir(__doc__, argv)
    series = res.get("series", {})
    if not any(k.startswith("landscape_") for k in series):
        print("bridge_identifiability plot: no landscape series in the results", file=sys.stderr)
        return 1
    landscape(series, output_dir)
    valley(series, output_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main())

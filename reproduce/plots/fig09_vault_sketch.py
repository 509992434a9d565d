#!/usr/bin/python3
"""Figure 9: the buried ogival vault as built, with the embankment h_e, the backfill height H
and the Eq. 3 loads q_v (down, per horizontal projection) and q_h = (1 - sin phi_f) q_v
(inwards, per vertical projection) drawn at the midpoint of every extrados edge.

Reads <work-dir>/vault_model.json written by reproduce/drivers/vault_model.py (the model file's
blocks and edge loads, h_e = 2 m, SF = 1).

    /usr/bin/python3 reproduce/plots/fig09_vault_sketch.py --work-dir W --output-dir O \
        --stem fig09_vault_sketch
"""
from __future__ import annotations

import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

import plot_style as ps  # noqa: E402
from matplotlib.patches import Polygon as MplPolygon  # noqa: E402


def table_value(load: dict, y: float) -> float:
    """The edge load's value at height y: c0 x piecewise-linear table in y (constant outside)."""
    (y0, q0), (y1, q1) = load["value"]["table_y"]
    t = min(1.0, max(0.0, (y - y0) / (y1 - y0)))
    return load["value"]["c0"] * (q0 + t * (q1 - q0))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--work-dir", required=True)
    ap.add_argument("--output-dir", required=True)
    ap.add_argument("--stem", default="fig09_vault_sketch")
    args = ap.parse_args()
    with open(os.path.join(args.work_dir, "vault_model.json"), encoding="utf-8") as f:
        m = json.load(f)
    fig, ax = ps.new_figure(size=(7.2, 4.6))
    for b in m["blocks"]:
        ax.add_patch(MplPolygon(b["polygon"], closed=True, facecolor="#d9d4c7", edgecolor="black", linewidth=0.8))
    H, he, top = m["H"], m["h_e"], m["height"]
    xs = [p[0] for b in m["blocks"] for p in b["polygon"]]
    x0, x1 = min(xs) - 3.0, max(xs) + 1.5
    ax.fill_between([x0, x1], H, H + he, color="#e8d9a8", alpha=0.6, linewidth=0, label="embankment (gamma_e)")
    ax.axhline(H, color="0.4", linewidth=0.8, linestyle="--", label="_nolegend_")
    ax.annotate("", xy=(x1 - 0.3, H + he), xytext=(x1 - 0.3, H), arrowprops=dict(arrowstyle="<->", lw=0.8))
    ax.text(x1 - 0.45, H + he / 2, f"h_e = {he:g} m", ha="right", va="center")
    ax.annotate("", xy=(x0 + 0.3, H), xytext=(x0 + 0.3, 0.0), arrowprops=dict(arrowstyle="<->", lw=0.8))
    ax.text(x0 + 0.45, H / 2, f"H = {H:g} m\nbackfill\n(gamma_f, phi_f)", ha="left", va="center")
    # Eq. 3 loads at the midpoints of the extrados edges, arrows scaled to the largest q_v.
    qv_loads = [l for l in m["loads"] if l["direction"] == "y"]
    qh_loads = [l for l in m["loads"] if l["direction"] == "x"]
    qmax = max(abs(table_value(l, 0.0)) for l in qv_loads)
    scale = 1.2 / qmax  # metres of arrow per Pa
    for b in m["blocks"]:
        for side in ("extrados_left", "extrados_right"):
            for k in b["edge_tags"].get(side, []):
                p, q = b["polygon"][k], b["polygon"][(k + 1) % len(b["polygon"])]
                mx, my = 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])
                lv = next(l for l in qv_loads if l["edges"]["tag"] == side)
                lh = next(l for l in qh_loads if l["edges"]["tag"] == side)
                qv, qh = table_value(lv, my), table_value(lh, my)
                ax.annotate("", xy=(mx, my), xytext=(mx, my - qv * scale),
                            arrowprops=dict(arrowstyle="->", color="C3", lw=0.8))
                ax.annotate("", xy=(mx, my), xytext=(mx - qh * scale, my),
                            arrowprops=dict(arrowstyle="->", color="C0", lw=0.8))
    ax.plot([], [], color="C3", label="ours (femdem): q_v(y) = h_e g gamma_e + (H - y) g gamma_f")
    ax.plot([], [], color="C0", label="ours (femdem): q_h(y) = (1 - sin phi_f) q_v(y)")
    ax.plot([], [], color="black", linewidth=0.8, label="ours (femdem): 16 blocks as built")
    ax.set_xlim(x0, x1)
    ax.set_ylim(-0.5, H + he + 0.8)
    ax.set_aspect("equal")
    ps.label_axes(ax, ("x", "m"), ("y", "m"))
    ax.set_title(f"Buried ogival vault (Eq. 3 loads at h_e = {he:g} m, SF = 1; top {top:.2f} m)")
    ps.finish(ax, loc="lower center")
    ps.save(fig, args.output_dir, args.stem)
    return 0


if __name__ == "__main__":
    sys.exit(main())

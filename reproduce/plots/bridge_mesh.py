#!/usr/bin/python3
"""Figure 3 of the paper: the bridge's mesh, supports and numbered control nodes.

Reads <work-dir>/mesh.json written by reproduce/drivers/bridge_model.py (the mesh femdem made
and the model JSON) and draws the triangles (grey), the block outlines (black), the supported
nodes (triangle markers: base; squares: sides, as selected by the model's boundary conditions)
and the 78 control points in red with their numbers (1-40 top, 41-78 intrados; a number
is offset where two control points share a position, one on each brick).

    /usr/bin/python3 reproduce/plots/bridge_mesh.py --work-dir {work_dir} \
        --output-dir {output_dir} --stem fig03_bridge_mesh
"""
from __future__ import annotations

import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

from femdem_repro.driver_io import figure_arguments, read_json  # noqa: E402


def selected(where: dict, x: float, y: float, tol: float = 1e-9) -> bool:
    """The model's coordinate selectors {"x": v} / {"y": v} (docs/model_format.md Sec. 7)."""
    return all(abs((x if k == "x" else y) - v) <= tol * 20 for k, v in where.items()
               if k in ("x", "y"))


def main(argv=None) -> int:
    ap = figure_arguments(__doc__, "--work-dir")
    args = ap.parse_args(argv)
    path = os.path.join(args.work_dir, "mesh.json")
    if not os.path.exists(path):
        print(f"bridge_mesh: {path} missing (run the bridge_model driver)", file=sys.stderr)
        return 2
    d = read_json(path)

    import plot_style as ps  # matplotlib only once the inputs are known good
    import matplotlib.tri as mtri

    xs = [p[0] for p in d["points"]]
    ys = [p[1] for p in d["points"]]
    fig, ax = ps.new_figure(size=ps.DOUBLE_COLUMN)
    ax.triplot(mtri.Triangulation(xs, ys, d["triangles"]), color="0.7", linewidth=0.4,
               label=f"{ps.OURS_LABEL}: {len(d['triangles'])} triangles, {len(xs)} nodes")
    model = d["model"]
    for i, b in enumerate(model["blocks"]):
        poly = b["polygon"] + [b["polygon"][0]]
        ax.plot([p[0] for p in poly], [p[1] for p in poly], color="black", linewidth=0.7,
                label=f"{ps.OURS_LABEL}: {len(model['blocks'])} blocks" if i == 0
                else "_nolegend_")
    markers = {"fixed": "^", "pinned": "s", "roller": "o"}
    for bc in model.get("boundary_conditions", []):
        where = bc.get("where", {})
        sel = [(x, y) for x, y in d["points"] if selected(where, x, y)]
        if sel:
            at = ", ".join(f"{k} = {v:g}" for k, v in where.items())
            ax.plot([p[0] for p in sel], [p[1] for p in sel], linestyle="none",
                    marker=markers.get(bc["type"], "x"), markersize=3, color="C0",
                    label=f"{ps.OURS_LABEL}: {bc['type']} {at}")
    cps = model["output"]["control_points"]
    ax.plot([c["point"][0] for c in cps], [c["point"][1] for c in cps], linestyle="none",
            marker="o", markersize=2.5, color="red",
            label=f"{ps.OURS_LABEL}: {len(cps)} control nodes")
    seen: dict[tuple, int] = {}
    for i, c in enumerate(cps, start=1):
        key = (round(c["point"][0], 6), round(c["point"][1], 6))
        k = seen.get(key, 0)
        seen[key] = k + 1
        x, y = c["point"]
        if c["name"].startswith("top"):
            ux, uy = 0.0, 1.0                      # numbers above the deck
        else:                                      # numbers inside the opening
            cx, cy = 0.0, min(y, 1.0)
            n = max(((cx - x) ** 2 + (cy - y) ** 2) ** 0.5, 1e-12)
            ux, uy = (cx - x) / n, (cy - y) / n
        dist = 0.25 + 0.35 * k
        ax.annotate(str(i), (x, y), xytext=(x + dist * ux, y + dist * uy),
                    fontsize=4.5, color="red", ha="center", va="center")
    ax.set_aspect("equal")
    ax.set_ylim(min(ys) - 0.6, max(ys) + 1.0)
    ps.label_axes(ax, ("x", "m"), ("y", "m"))
    ax.set_title("Bridge: blocks, mesh, supports and control nodes (cf. paper Figure 3)")
    ps.finish(ax, outside=True)
    ps.save_listed(fig, args.output_dir, args.stem)
    return 0


if __name__ == "__main__":
    sys.exit(main())

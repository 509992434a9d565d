#!/usr/bin/python3
"""Figure 1 (centre and right) of the paper: the Eindhoven wall at 1.5 mm beam displacement.

Left panel: the dry joints coloured by state (closed and sticking, slipped, opened) from the
run's interfaces.csv; right panel: the Tresca stress of the bricks from elements.csv of the
run that errata A02's reading selects (default: the wall whose joints cannot fail, as the
paper's "similar wall without failure"); each brick is coloured by the largest Tresca stress of
its triangles (the default mesh has two triangles per brick). The paper's experimental crack (Figure 1 left) is a photograph, not
reproduced; the paper's colour-scale maximum 3.43 MPa is quoted in the title.

    /usr/bin/python3 reproduce/plots/fig01_eindhoven_wall.py --results {results} \
        --output-dir {output_dir}

The tables and the model are located through the results' provenance (`fig1_tables`,
written by reproduce/drivers/eindhoven_wall.py).
"""
from __future__ import annotations

import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

import plot_style as ps  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

STEM = "fig01_eindhoven_wall"
GEOM_TOL = 1e-9  # [m] collinearity / overlap tolerance of brick edges (round-off of the builder)


def read_csv(path):
    lines = [ln for ln in open(path, encoding="utf-8") if not ln.startswith("#")]
    return np.genfromtxt(lines, delimiter=",", names=True)


def shared_edges(pa, pb):
    """Overlaps of collinear edges of polygons pa and pb (lists of [x, y])."""
    out = []
    for i in range(len(pa)):
        a0, a1 = np.array(pa[i - 1]), np.array(pa[i])
        da = a1 - a0
        la = np.linalg.norm(da)
        t = da / la
        n = np.array([-t[1], t[0]])
        for j in range(len(pb)):
            b0, b1 = np.array(pb[j - 1]), np.array(pb[j])
            if abs(np.dot(b0 - a0, n)) > GEOM_TOL or abs(np.dot(b1 - a0, n)) > GEOM_TOL:
                continue
            s = sorted([np.dot(b0 - a0, t), np.dot(b1 - a0, t)])
            lo, hi = max(0.0, s[0]), min(la, s[1])
            if hi - lo > GEOM_TOL:
                out.append((a0 + lo * t, a0 + hi * t))
    return out


def main(argv=None) -> int:
    res, output_dir = ps.results_and_output_dir(__doc__, argv)
    tables = res["provenance"]["fig1_tables"]
    with open(tables["model"], encoding="utf-8") as f:
        model = json.load(f)
    polys = [b["polygon"] for b in model["blocks"]]
    elems = read_csv(tables["elements"])
    joints = read_csv(tables["interfaces"])
    thr = tables["threshold"]

    fig, (ax_j, ax_s) = ps.new_figure(size=(7.2, 4.4), ncols=2)
    # joints: state per block pair (worst over its segments)
    state = {}
    for row in joints:
        key = (int(row["block_a"]), int(row["block_b"]))
        s = 2 if row["opening"] > thr else (1 if abs(row["slip"]) > thr else 0)
        state[key] = max(state.get(key, 0), s)
    colours = {0: "0.8", 1: "tab:orange", 2: "tab:red"}
    names = {0: "ours (femdem): closed, sticking", 1: "ours (femdem): slipped > 1 um",
             2: "ours (femdem): opened > 1 um"}
    ax_j.add_collection(PolyCollection(polys, facecolors="white", edgecolors="0.85",
                                       linewidths=0.3))
    for s in (0, 1, 2):
        segs = [seg for (a, b), st in state.items() if st == s
                for seg in shared_edges(polys[a], polys[b])]
        ax_j.add_collection(LineCollection(segs, colors=colours[s],
                                           linewidths=0.8 if s == 0 else 1.8))
        ax_j.plot([], [], color=colours[s], label=f"{names[s]} ({len(segs)})")
    ax_j.set_title("joints at d = %.2f mm" % res["values"]["fig1.prescribed_displacement"])
    # Tresca per block (max over its triangles)
    tmax = np.zeros(len(polys))
    for row in elems:
        b = int(row["block"])
        tmax[b] = max(tmax[b], row["tresca"] * 1e-6)
    pc = PolyCollection(polys, array=tmax, cmap="jet", edgecolors="k", linewidths=0.2)
    pc.set_clim(0.0, tmax.max())
    ax_s.add_collection(pc)
    cb = fig.colorbar(pc, ax=ax_s)
    cb.set_label(ps.axis_label("Tresca stress (brick max)", "MPa"))
    ax_s.set_title("Tresca (%s): ours max %.2f MPa\n(paper: 3.43 MPa)"
                   % (tables.get("stress_reading", ""), tmax.max()))
    for ax in (ax_j, ax_s):
        ax.set_aspect("equal")
        ax.autoscale_view()
        ps.label_axes(ax, ("x", "m"), ("y", "m"))
    ps.finish(ax_j, outside=True)
    fig.tight_layout()
    ps.save(fig, output_dir, STEM)
    plt.close("all")
    return 0


if __name__ == "__main__":
    sys.exit(main())

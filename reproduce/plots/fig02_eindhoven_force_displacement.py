#!/usr/bin/python3
"""Figure 2 of the paper: horizontal reaction F of the top beam vs its displacement d.

Our curves (one per wall reading run) from the results' `series`. The paper's experimental and
numerical curves are not given in numbers (reference_data: fig2.end_deviation, reason
no_curve), so only ours is drawn; the paper's claim (numerical curve about 19 % from the
experiment at the end) is quoted on the figure. When the results hold penalty sensitivity
curves (series with group "penalty", full mode), a right panel draws them beside the Table 1
curve at the same loading duration.

    /usr/bin/python3 reproduce/plots/fig02_eindhoven_force_displacement.py \
        --results {results} --output-dir {output_dir}
"""
from __future__ import annotations

import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

import plot_style as ps  # noqa: E402

STEM = "fig02_eindhoven_force_displacement"


def main(argv=None) -> int:
    res, output_dir = ps.results_and_output_dir(__doc__, argv)
    readings = {k: s for k, s in res["series"].items() if s.get("group") != "penalty"}
    penalty = {k: s for k, s in res["series"].items() if s.get("group") == "penalty"}
    if penalty:
        fig, (ax, ax2) = ps.new_figure(size=(8.5, 3.2), ncols=2)
    else:
        fig, ax = ps.new_figure(size=(4.5, 3.2))
    for key, s in readings.items():
        ps.plot_ours(ax, s["x"], s["y"], label=s.get("label", key))
    ps.label_axes(ax, ("d", "mm"), ("F", "kN"))
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.set_title("wall readings (E13)", fontsize=8)
    ax.text(0.98, 0.04, "paper's curves not published in numbers\n"
            "(paper: numerical ~19 % from experiment at the end)",
            transform=ax.transAxes, ha="right", va="bottom", fontsize=7)
    ps.finish(ax, loc="upper left")
    if penalty:
        for key, s in penalty.items():
            style = {"pn": "--", "pt": ":"}.get(s["key"], "-")
            ps.plot_ours(ax2, s["x"], s["y"], label=s.get("label", key), linestyle=style,
                         marker=None if s["key"] in ("pn", "pt") else "o")
        ps.label_axes(ax2, ("d", "mm"), ("F", "kN"))
        ax2.set_xlim(left=0)
        ax2.set_title("penalty sensitivity (paper reading)", fontsize=8)
        ps.finish(ax2, legend=False)
        ax2.legend(loc="lower right", frameon=False, fontsize=6)
    fig.tight_layout()
    ps.save(fig, output_dir, STEM)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Figures 6 and 8 of the paper from the bridge identification results.

    /usr/bin/python3 reproduce/plots/bridge_identification.py --results {results} \
        --output-dir {output_dir} --stem fig06_bridge_displacements --figure 6
    ... --stem fig08_bridge_ga_convergence --figure 8

Figure 6: vertical displacement at the 78 control nodes (i = 1..40 bridge top, 41..78 arch
intrados, paper Figure 3) for the real values without and with noise, and for the identified
values (series fig6_true, fig6_noisy, fig6_identified of reproduce/drivers/bridge_identification.py),
and the paper's Table 3 optimum run through our model (fig6_paper_optimum, when present).
Figure 8: best and mean fitness f_v = ln(sum |d_ex - d| + 1e-16) per generation (series
fig8_best, fig8_mean), with the paper's "converged around generation 36" as a dashed line read
from reference_data (fig8.convergence_generation). The paper's own curves carry no numbers.
"""
from __future__ import annotations

import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
ROOT = os.path.dirname(os.path.dirname(HERE))

from femdem_repro.driver_io import figure_arguments, read_json  # noqa: E402

NEEDS = {6: ("fig6_true", "fig6_noisy", "fig6_identified"), 8: ("fig8_best", "fig8_mean")}


def main(argv=None) -> int:
    ap = figure_arguments(__doc__, "--results")
    ap.add_argument("--figure", type=int, choices=sorted(NEEDS), required=True)
    args = ap.parse_args(argv)
    series = read_json(args.results).get("series", {})
    missing = [k for k in NEEDS[args.figure] if k not in series]
    if missing:
        print(f"bridge_identification plot: no series {missing} in {args.results}",
              file=sys.stderr)
        return 2

    import plot_style as ps  # matplotlib only once the inputs are known good
    from femdem_repro.reference import load_reference_dir

    if args.figure == 6:
        fig, ax = ps.new_figure(size=ps.DOUBLE_COLUMN)
        t, n, i = (series[k] for k in NEEDS[6])
        ps.plot_ours(ax, t["x"], t["y"], label=t["label"], linewidth=1.0, markersize=2.5)
        ps.plot_ours(ax, n["x"], n["y"], label=n["label"], linestyle="none", marker="x",
                     markersize=3.5)
        ps.plot_ours(ax, i["x"], i["y"], label=i["label"], linestyle="--", linewidth=1.0,
                     marker="none")
        if "fig6_paper_optimum" in series:   # the paper's Table 3 optimum through our model
            po = series["fig6_paper_optimum"]
            ps.plot_ours(ax, po["x"], po["y"], label=po["label"], linestyle=":", linewidth=1.0,
                         marker="none", color="black")
        ax.axvline(40.5, color="grey", linewidth=0.6, label="_nolegend_")
        ax.text(20, 1.01, "top (i = 1..40)", transform=ax.get_xaxis_transform(), ha="center",
                fontsize=7)
        ax.text(59.5, 1.01, "intrados (i = 41..78)", transform=ax.get_xaxis_transform(),
                ha="center", fontsize=7)
        ps.label_axes(ax, ("control node i", "-"), ("u_y", "mm"))
        ps.finish(ax, outside=True)
    else:
        refs = load_reference_dir(os.path.join(ROOT, "reference_data"), [])
        fig, ax = ps.new_figure()
        b, m = series["fig8_best"], series["fig8_mean"]
        ps.plot_ours(ax, b["x"], b["y"], label=b["label"], markersize=2)
        ps.plot_ours(ax, m["x"], m["y"], label=m["label"], markersize=2)
        r = refs.rows["fig8.convergence_generation"]
        ps.paper_line(ax, r.value, "x", label=f"paper: converged around generation {r.printed}")
        ps.label_axes(ax, ("generation", "-"), (b.get("y_label", "f_v"), "-"))
        ps.finish(ax, outside=True)
    ps.save_listed(fig, args.output_dir, args.stem)
    return 0


if __name__ == "__main__":
    sys.exit(main())

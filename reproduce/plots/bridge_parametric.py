#!/usr/bin/python3
"""Figures 4 and 5 of the paper: bridge top vertical displacement vs x, one curve per value.

Reads the results of reproduce/drivers/bridge_parametric.py (series `<parameter>_<i>`, each
with x = the control point's x [m] and y = uy [mm] of top01..top40) and draws one panel per
parameter, labelled as the paper's panels:

    /usr/bin/python3 reproduce/plots/bridge_parametric.py --results {results} \
        --output-dir {output_dir} --stem fig04_bridge_parametric_elastic --parameters E nu
    ... --stem fig05_bridge_parametric_contact --parameters pn pt mu

The paper's figures carry no numbers we could compare with (its text is qualitative), so only
our curves are drawn. Points repeat where two top bricks meet (two control points per position,
one on each brick, as in the paper's Figure 3).
"""
from __future__ import annotations

import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

from femdem_repro.driver_io import figure_arguments, read_json  # noqa: E402

PANEL = {"E": "a) Young modulus E", "nu": "b) Poisson ratio nu",
         "pn": "c) normal penalty p_n", "pt": "d) tangential penalty p_t",
         "mu": "e) friction coefficient mu"}


def main(argv=None) -> int:
    ap = figure_arguments(__doc__, "--results")
    ap.add_argument("--parameters", nargs="+", required=True, choices=sorted(PANEL))
    args = ap.parse_args(argv)
    series = read_json(args.results).get("series", {})
    groups = {p: [series[k] for k in sorted(series, key=lambda k: int(k.rsplit("_", 1)[1]))
                  if k.rsplit("_", 1)[0] == p] for p in args.parameters}
    empty = [p for p, g in groups.items() if not g]
    if empty:
        print(f"bridge_parametric plot: no series for {empty} in {args.results}",
              file=sys.stderr)
        return 2

    import plot_style as ps  # matplotlib only once the inputs are known good

    n = len(args.parameters)
    fig, axes = ps.new_figure(size=(3.6 * n, 3.0), ncols=n)
    axes = list(axes) if n > 1 else [axes]
    for ax, p in zip(axes, args.parameters):
        for s in groups[p]:
            ps.plot_ours(ax, s["x"], s["y"], label=s["label"], markersize=2, linewidth=1.1)
        ps.label_axes(ax, ("x (bridge top)", "m"), ("u_y", "mm"))
        ax.set_title(PANEL[p])
        ps.finish(ax, outside=True)
    fig.tight_layout()
    ps.save_listed(fig, args.output_dir, args.stem)
    return 0


if __name__ == "__main__":
    sys.exit(main())

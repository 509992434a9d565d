#!/usr/bin/python3
"""Generic x-y figure: our curves from a results file, published values from reference_data.

For the curve figures of the paper (2, 4-6, 8, 11-13) until one needs something special:

    /usr/bin/python3 reproduce/plots/plot_curves.py --results {results} \
        --output-dir {output_dir} --stem fig08_bridge_ga_convergence \
        --series best mean --x generation - --y "f_v" - \
        --paper-vline fig8.convergence_generation \
        --title "Bridge GA convergence"

    --paper-point table5.row2.h_e:table5.row2.sf ...   published points (x name:y name)
    --paper-vline NAME / --paper-hline NAME             published single values as dashed lines

Each `--series` key is a curve of the results' "series" (its "label" names the case; an
`--optional-series` key is drawn only when the results have it); every
published value is read from reference_data by its name, so no number is typed here.
"""
from __future__ import annotations

import argparse
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
ROOT = os.path.dirname(os.path.dirname(HERE))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", required=True)
    ap.add_argument("--output-dir", required=True)
    ap.add_argument("--stem", required=True)
    ap.add_argument("--series", nargs="+", required=True, help="keys of the results' series")
    ap.add_argument("--optional-series", nargs="*", default=[],
                    help="keys drawn when the results have them (e.g. a reading only the full mode runs)")
    ap.add_argument("--x", nargs=2, required=True, metavar=("QUANTITY", "UNIT"))
    ap.add_argument("--y", nargs=2, required=True, metavar=("QUANTITY", "UNIT"))
    ap.add_argument("--paper-point", nargs="*", default=[], metavar="XNAME:YNAME")
    ap.add_argument("--paper-vline", nargs="*", default=[], metavar="NAME")
    ap.add_argument("--paper-hline", nargs="*", default=[], metavar="NAME")
    ap.add_argument("--reference-dir", default=os.path.join(ROOT, "reference_data"))
    ap.add_argument("--title", default="")
    args = ap.parse_args(argv)

    from femdem_repro.reference import load_reference_dir

    with open(args.results, encoding="utf-8") as f:
        series = json.load(f).get("series", {})
    problems: list[str] = []
    refs = load_reference_dir(args.reference_dir, problems)
    missing = [k for k in args.series if k not in series]
    names = [n for p in args.paper_point for n in p.split(":")] + args.paper_vline + \
        args.paper_hline
    missing += [n for n in names if n not in refs.rows]
    if problems or missing:
        for m in problems + [f"unknown series or reference value '{m}'" for m in missing]:
            print(f"plot_curves: {m}", file=sys.stderr)
        return 2

    import plot_style as ps  # matplotlib is loaded only once the inputs are known good

    fig, ax = ps.new_figure()
    for k in args.series + [k for k in args.optional_series if k in series]:
        s = series[k]
        ps.plot_ours(ax, s["x"], s["y"], label=s.get("label", k))
    if args.paper_point:
        xs, ys = [], []
        for p in args.paper_point:
            xn, yn = p.split(":")
            xs.append(refs.rows[xn].value)
            ys.append(refs.rows[yn].value)
        ps.plot_paper(ax, xs, ys)
    for n, axis in [(n, "x") for n in args.paper_vline] + [(n, "y") for n in args.paper_hline]:
        r = refs.rows[n]
        unit = "" if r.unit == "-" else f" {r.unit}"
        ps.paper_line(ax, r.value, axis, label=f"paper: {n} = {r.printed or r.value}{unit}")
    ps.label_axes(ax, tuple(args.x), tuple(args.y))
    if args.title:
        ax.set_title(args.title)
    ps.finish(ax, outside=True)
    for p in ps.save(fig, args.output_dir, args.stem):
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())

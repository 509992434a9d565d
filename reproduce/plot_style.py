"""The one matplotlib style of every reproduction figure (import this before pyplot).

    import plot_style as ps
    fig, ax = ps.new_figure()
    ps.plot_ours(ax, x, y)                      # "ours (femdem)": solid blue line
    ps.plot_paper(ax, xp, yp)                   # "paper (Bravo & Pérez-Aparicio 2023)": black squares
    ps.label_axes(ax, ("d", "mm"), ("F", "kN")) # every axis names its quantity and unit
    ps.save(fig, output_dir, "fig02_eindhoven_force_displacement")   # PNG + PDF

The Agg backend is forced, so plotting never needs a display. Legends always tell "paper" from
"ours (femdem)": finish() refuses an axes with an unlabelled data line.
"""
from __future__ import annotations

import argparse
import json
import os

import matplotlib

matplotlib.use("Agg", force=True)
import matplotlib.pyplot as plt  # noqa: E402

PAPER_LABEL = "paper (Bravo & Pérez-Aparicio 2023)"
OURS_LABEL = "ours (femdem)"
# Published values: black, markers only (digitised or printed points, never a fitted line).
PAPER_STYLE = dict(color="black", marker="s", markersize=5, linestyle="none",
                   markerfacecolor="white", markeredgewidth=1.2)
# Our results: coloured lines (C0, C1, ... for several cases), markers at computed points.
OURS_STYLE = dict(linestyle="-", linewidth=1.6, marker="o", markersize=3)
SINGLE_COLUMN = (3.5, 2.6)   # inches, one journal column
DOUBLE_COLUMN = (7.2, 3.2)
DPI = 200

RC = {
    "font.family": "DejaVu Sans",
    "font.size": 9,
    "axes.titlesize": 9,
    "axes.labelsize": 9,
    "legend.fontsize": 8,
    "xtick.labelsize": 8,
    "ytick.labelsize": 8,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.5,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "lines.linewidth": 1.6,
    "savefig.bbox": "tight",
    "savefig.pad_inches": 0.03,
    "pdf.fonttype": 42,   # embed TrueType: text stays text in the PDF
    "figure.dpi": 100,
}


def apply() -> None:
    plt.rcParams.update(RC)


apply()


def new_figure(size=SINGLE_COLUMN, ncols: int = 1, nrows: int = 1):
    fig, ax = plt.subplots(nrows, ncols, figsize=size, squeeze=True)
    return fig, ax


def axis_label(quantity: str, unit: str) -> str:
    """'d', 'mm' -> 'd [mm]'; a dimensionless quantity takes unit '-'. An empty unit is an error."""
    if not unit:
        raise ValueError(f"axis '{quantity}' needs a unit ('-' if dimensionless)")
    return f"{quantity} [{unit}]"


def label_axes(ax, x: tuple[str, str], y: tuple[str, str]) -> None:
    ax.set_xlabel(axis_label(*x))
    ax.set_ylabel(axis_label(*y))


def plot_paper(ax, x, y, label: str = PAPER_LABEL, **kw):
    style = dict(PAPER_STYLE)
    style.update(kw)
    return ax.plot(x, y, label=label, **style)


def plot_ours(ax, x, y, label: str = OURS_LABEL, **kw):
    style = dict(OURS_STYLE)
    style.update(kw)
    if not label.startswith(OURS_LABEL):
        label = f"{OURS_LABEL}: {label}"
    return ax.plot(x, y, label=label, **style)


def paper_line(ax, value: float, axis: str = "x", label: str = PAPER_LABEL, **kw):
    """A published single value (e.g. a zone limit) as a dashed black line."""
    style = dict(color="black", linestyle="--", linewidth=0.9)
    style.update(kw)
    return (ax.axvline if axis == "x" else ax.axhline)(value, label=label, **style)


def finish(ax, legend: bool = True, loc: str = "best", outside: bool = False) -> None:
    """Adds the legend (below the axes if outside); every data line must be labelled as paper
    or ours."""
    for line in ax.get_lines():
        lab = line.get_label()
        if lab == "_nolegend_":
            continue  # an explicitly unlabelled guide line (e.g. y = 0)
        if not (lab.startswith(PAPER_LABEL) or lab.startswith(OURS_LABEL)
                or lab.startswith("paper") or lab.startswith("_")):
            raise ValueError(f"line '{lab}' is neither paper nor ours (femdem)")
        if lab.startswith("_") and len(line.get_xdata()) > 1:
            raise ValueError("a data line has no label: say whether it is paper or ours")
    if legend and outside:
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.22), frameon=False, ncol=1)
    elif legend:
        ax.legend(loc=loc, frameon=False)


def save(fig, output_dir: str, stem: str) -> list[str]:
    """Writes <stem>.png and <stem>.pdf; returns their paths."""
    os.makedirs(output_dir, exist_ok=True)
    paths = []
    for ext in ("png", "pdf"):
        p = os.path.join(output_dir, f"{stem}.{ext}")
        fig.savefig(p, dpi=DPI)
        paths.append(p)
    plt.close(fig)
    return paths


def save_listed(fig, output_dir: str, stem: str) -> list[str]:
    """save(), then every path written on stdout (the runner keeps a script's stdout in its log)."""
    paths = save(fig, output_dir, stem)
    for p in paths:
        print(p)
    return paths


def results_and_output_dir(doc: str, argv=None) -> tuple[dict, str]:
    """The command line of a plot script that draws from one results file,
    `--results {results} --output-dir {output_dir}`: the parsed results and the output dir."""
    ap = argparse.ArgumentParser(description=doc.split("\n\n")[0])
    ap.add_argument("--results", required=True)
    ap.add_argument("--output-dir", required=True)
    args = ap.parse_args(argv)
    with open(args.results, encoding="utf-8") as f:
        return json.load(f), args.output_dir

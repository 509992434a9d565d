#!/usr/bin/python3
"""The sets meeting all six Table 5 conditions around the known one (not a figure of the paper):
for each of Table 6's parameters, the interval over which all six stay met with the other five at
the known set, drawn inside Table 6's range.

Reads the results of reproduce/drivers/vault_satisfying_region.py (values vault.region.<name>.lo,
.hi, .lo_at_bound, .hi_at_bound); the ranges, the known set and which axes are logarithmic come
from that driver's PARAMETERS, so the two cannot disagree. Each row's axis is its parameter's
position in Table 6's range, 0 at the lower and 1 at the upper bound, in log units for the ranges
that span decades (p_n, p_t, c, p_f, G_f) and linear for mu; in the GA's linear units the p_n and
p_f intervals would be 0.02 % and 0.1 % of their rows.

    /usr/bin/python3 reproduce/plots/vault_satisfying_region.py --results R --output-dir O
"""
from __future__ import annotations

import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "drivers"))

import plot_style as ps  # noqa: E402
from vault_satisfying_region import PARAMETERS  # noqa: E402

STEM = "vault_satisfying_region"


def position(x: float, lo: float, hi: float, log: bool) -> float:
    """0 at Table 6's lower bound, 1 at the upper one."""
    return math.log(x / lo) / math.log(hi / lo) if log else (x - lo) / (hi - lo)


def main() -> int:
    results, out = ps.results_and_output_dir(__doc__)
    v = results["values"]
    rows = [p for p in PARAMETERS if f"vault.region.{p[0]}.lo" in v]
    fig, ax = ps.new_figure(size=(ps.DOUBLE_COLUMN[0], 0.45 * len(rows) + 1.6))
    for k, (name, _, _, lo_b, hi_b, known, log) in enumerate(rows):
        y = len(rows) - 1 - k
        a = position(v[f"vault.region.{name}.lo"], lo_b, hi_b, log)
        b = position(v[f"vault.region.{name}.hi"], lo_b, hi_b, log)
        ax.barh(y, 1.0, left=0.0, height=0.5, color="0.9", edgecolor="0.6", linewidth=0.6,
                label="paper: Table 6's range (Min., Max.)" if k == 0 else None)
        # A sliver narrower than a line width is still drawn as one.
        ax.barh(y, max(b - a, 0.004), left=a, height=0.5, color="#4c72b0",
                label=ps.OURS_LABEL + ": all six conditions met" if k == 0 else None)
        ax.plot([position(known, lo_b, hi_b, log)], [y], "k|", markersize=12,
                label=ps.OURS_LABEL + ": the known all-six set" if k == 0 else "_known")
        unit = {"p_n": "GN/m", "p_t": "GN/m", "c": "MPa", "p_f": "GN/m", "G_f": "N/m"}.get(name, "")
        lo_s = f"{v[f'vault.region.{name}.lo']:.4g}" + ("*" if v[f"vault.region.{name}.lo_at_bound"] else "")
        hi_s = f"{v[f'vault.region.{name}.hi']:.4g}" + ("*" if v[f"vault.region.{name}.hi_at_bound"] else "")
        ax.text(1.02, y, f"[{lo_s}, {hi_s}] {unit}", va="center", fontsize=7)
    ax.set_yticks(range(len(rows)))
    ax.set_yticklabels([f"{p[0]}{' (log)' if p[6] else ''}" for p in reversed(rows)])
    ax.set_xlim(0.0, 1.0)
    ax.set_xlabel("position in Table 6's range (0 = Min., 1 = Max.)")
    ax.set_title("Vault: where all six conditions hold around the known set (* = Table 6's bound)", fontsize=8)
    ps.finish(ax, outside=True)
    fig.subplots_adjust(right=0.74, bottom=0.32)
    ps.save_listed(fig, out, STEM)
    return 0


if __name__ == "__main__":
    sys.exit(main())

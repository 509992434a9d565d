#!/usr/bin/python3
"""Figure 13: the failure safety factor SF against a point load F at the crown, h_e = 0.2 m,
with Table 6's optimum (paper Section 4.3).

Experiment `vault_point_load` of reproduce/manifest.json. For each F in [0, 180] kN (per metre
of vault, half on each crown block's top vertex, not scaled by SF: errata A10) runs
`femdem vault sf --heights 0.2 --crown-force F` (bisection on the soil-load multiplier SF,
errata A08, E17) by both criteria; SF is the smaller of the two. The paper gives no numbers for
its curve, so nothing is judged but the inputs (h_e, the largest F).

    /usr/bin/python3 reproduce/drivers/vault_point_load.py --results out.json --mode quick \
        --work-dir /tmp/w --femdem build/solver/cli/femdem --loads 3
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.dirname(HERE))

from femdem_repro.driver_io import VAULT_READING_FLAGS, driver_arguments, parse_readings, reading_flags, write_results  # noqa: E402
from femdem_repro.reference import load_reference_dir  # noqa: E402

EXPERIMENT = "vault_point_load"


def reference_value(name: str) -> float:
    problems: list[str] = []
    refs = load_reference_dir(os.path.join(ROOT, "reference_data"), problems)
    if problems:
        raise SystemExit("reference data: " + "; ".join(problems))
    return float(refs.rows[name].value)


def main() -> int:
    ap = driver_arguments(EXPERIMENT, __doc__)
    ap.add_argument("--femdem", required=True)
    ap.add_argument("--loads", type=int, default=10, help="number of F values from 0 to F_max")
    args = ap.parse_args()
    extra = parse_readings(args.reading)
    flags = reading_flags(extra, {k: v for k, v in VAULT_READING_FLAGS.items() if k[0] in ('E03', 'E06', 'A11')},
                          EXPERIMENT)
    he = reference_value("fig13.h_e")                  # 0.2 m
    f_max = reference_value("fig13.force_max") * 1e3   # 180 kN -> N
    work = args.work_dir or os.path.join(ROOT, "reproduce", "output", "work", EXPERIMENT)
    os.makedirs(work, exist_ok=True)
    t0 = time.time()
    n = max(2, args.loads)
    forces = [f_max * k / (n - 1) for k in range(n)]
    rows = []
    for F in forces:
        path = os.path.join(work, f"sf_F{F / 1e3:g}kN.json")
        cmd = [args.femdem, "vault", "sf", "--heights", f"{he:g}", "--crown-force", f"{F:g}", "--sf-max", "20",
               "--json", path] + flags
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, text=True)
        if proc.returncode != 0:
            raise SystemExit(f"{' '.join(cmd)} failed ({proc.returncode})")
        with open(path, encoding="utf-8") as f:
            h = json.load(f)["heights"][0]
        rows.append({"F_kN": F / 1e3, "stability": h["stability"]["sf"], "crushing": h["crushing"]["sf"],
                     "bracketed": h["stability"]["bracketed"] and h["crushing"]["bracketed"]})
        sys.stderr.write(f"vault_point_load: F = {F / 1e3:g} kN: SF = {min(rows[-1]['stability'], rows[-1]['crushing']):.3f}"
                         f" ({time.time() - t0:.1f} s)\n")
    values = {"fig13.h_e": he, "fig13.force_max": forces[-1] / 1e3}
    for r in rows:
        values[f"vault.point_load.F{r['F_kN']:g}.sf"] = min(r["stability"], r["crushing"])
    series = {
        "sf": {"x": [r["F_kN"] for r in rows], "y": [min(r["stability"], r["crushing"]) for r in rows],
               "x_label": "F", "y_label": "SF", "label": "SF = min(stability, crushing)"},
        "stability": {"x": [r["F_kN"] for r in rows], "y": [r["stability"] for r in rows],
                      "x_label": "F", "y_label": "SF", "label": "stability"},
    }
    write_results(args.results, EXPERIMENT, args.mode, values, series=series,
                  assumptions=["E17", "E19", "A08", "A10"] + [f"{k}: {v}" for k, v in extra.items()],
                  provenance={"h_e": he, "forces_N": forces, "rows": rows,
                              "wall_seconds": round(time.time() - t0, 1)})
    return 0


if __name__ == "__main__":
    sys.exit(main())

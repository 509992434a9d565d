#!/usr/bin/python3
"""GA identification of {p_n, p_t, mu, c, p_f, G_f} from the six Table 5 conditions (paper
Section 4.2, Table 6, Figure 11).

Experiment `vault_identification` of reproduce/manifest.json. Runs `femdem vault identify`
(solver/vault/vault_identification.h; docs/vault_study.md) once per seed: the GA over Table 6's
box (GA units: penalties in GN/m, errata E03; c in MPa, E06), Eq. 4 on the six conditions in
the adopted reading of Table 5 (E01, E02), stopping at f_v = ln(1e-16) (all conditions met) or
at the generation limit. Population and generation limit are not given by the paper (E09).

Reported: `table6.min.*`, `table6.max.*` (the bounds used), `table6.opt.*` (the best point of the
first seed; the paper's optimum is not unique, so the rows are `info`), `fig11.convergence_generation`
(the generation of the first seed's last improvement), without reference rows `vault.id.*`:
each seed's best f_v, conditions met, stop reason, wall time, and the spread (min, max) of each
parameter over the seeds' best points and the final-population members that meet all
conditions. Series `best` and `mean` (first seed) feed Figure 11.

    /usr/bin/python3 reproduce/drivers/vault_identification.py --results out.json --mode quick \
        --work-dir /tmp/w --femdem build/solver/cli/femdem --population 6 --generations 1 --seeds 1
"""
from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.dirname(HERE))

from femdem_repro.driver_io import VAULT_READING_FLAGS, driver_arguments, parse_readings, reading_flags, write_results  # noqa: E402

EXPERIMENT = "vault_identification"
NAMES = ["p_n", "p_t", "mu", "c", "p_f", "G_f"]


def last_improvement(history: list[dict]) -> int:
    best, gen = math.inf, 0
    for h in history:
        if h["best"] < best:
            best, gen = h["best"], h["generation"]
    return gen


def main() -> int:
    ap = driver_arguments(EXPERIMENT, __doc__)
    ap.add_argument("--femdem", required=True)
    ap.add_argument("--population", type=int, default=16)
    ap.add_argument("--generations", type=int, default=40)
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--threads", type=int, default=0)
    args = ap.parse_args()
    readings = parse_readings(args.reading)
    # Table 5 readings (errata E01, E02) -> --table5; the others this driver cannot run exit 2, and
    # E01=as_printed with E02=text is rejected (no --table5 choice combines them).
    flags = reading_flags(readings, {k: v for k, v in VAULT_READING_FLAGS.items() if k[0] in ("E01", "E02")},
                          EXPERIMENT)
    table5 = flags[1] if flags else "adopted"
    work = args.work_dir or os.path.join(ROOT, "reproduce", "output", "work", EXPERIMENT)
    os.makedirs(work, exist_ok=True)
    t0 = time.time()

    runs = []
    for seed in range(1, args.seeds + 1):
        path = os.path.join(work, f"identify_seed{seed}.json")
        cmd = [args.femdem, "vault", "identify", "--population", str(args.population), "--generations",
               str(args.generations), "--seed", str(seed), "--threads", str(args.threads), "--table5", table5,
               "--json", path, "--history", os.path.join(work, f"history_seed{seed}.csv")]
        t = time.time()
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, text=True)  # GA progress on stderr
        if proc.returncode != 0:
            raise SystemExit(f"{' '.join(cmd)} failed ({proc.returncode})")
        with open(path, encoding="utf-8") as f:
            runs.append(json.load(f))
        sys.stderr.write(f"vault_identification: seed {seed}: {time.time() - t:.1f} s\n")

    first = runs[0]
    values: dict[str, float] = {}
    for k, name in enumerate(NAMES):
        values[f"table6.min.{name}"] = first["bounds"]["lower"][k]
        values[f"table6.max.{name}"] = first["bounds"]["upper"][k]
        values[f"table6.opt.{name}"] = first["best_x"][k]
    values["fig11.convergence_generation"] = last_improvement(first["history"])
    # The Figure 10 / Eq. 4 constants the runs used (from the evaluator, not typed here).
    values["sec4.kinetic_energy_threshold"] = first["settings"]["stable_energy"]
    values["sec4.out_scaling"] = first["settings"]["out_scale"]
    values["sec4.epsilon"] = first["objective_epsilon"]
    limit = math.log(1e-16)
    points = []
    for seed, r in enumerate(runs, start=1):
        values[f"vault.id.seed{seed}.best_f_v"] = r["best_fitness"]
        values[f"vault.id.seed{seed}.conditions_met"] = sum(c["met"] for c in r["best_conditions"])
        values[f"vault.id.seed{seed}.all_met"] = int(r["best_fitness"] <= limit)
        values[f"vault.id.seed{seed}.generations"] = r["ga"]["generations"]
        values[f"vault.id.seed{seed}.evaluations"] = r["ga"]["evaluations"]
        values[f"vault.id.seed{seed}.wall_s"] = r["ga"]["wall_seconds"]
        for k, name in enumerate(NAMES):
            values[f"vault.id.seed{seed}.{name}"] = r["best_x"][k]
        points.append(r["best_x"])
        points += [p for p in r["satisfying"] if p != r["best_x"]]
    satisfying = [p for r in runs for p in r["satisfying"]]
    values["vault.id.satisfying_sets"] = len(satisfying)
    intervals = {}
    spread_of = satisfying if satisfying else points  # sets meeting all conditions, else the bests
    for k, name in enumerate(NAMES):
        lo, hi = min(p[k] for p in spread_of), max(p[k] for p in spread_of)
        values[f"vault.id.spread.{name}.min"] = lo
        values[f"vault.id.spread.{name}.max"] = hi
        intervals[f"table6.opt.{name}"] = [lo, hi]
    values["vault.id.spread_is_of_satisfying_sets"] = int(bool(satisfying))

    hist = first["history"]
    series = {
        "best": {"x": [h["generation"] for h in hist], "y": [h["best"] for h in hist],
                 "x_label": "generation", "y_label": "f_v", "label": "best (seed 1)"},
        "mean": {"x": [h["generation"] for h in hist if h["mean"] is not None],
                 "y": [h["mean"] for h in hist if h["mean"] is not None],
                 "x_label": "generation", "y_label": "f_v", "label": "mean (seed 1)"},
    }
    assumptions = ["E03", "E06", "E09", "E11", "E15", "A07", "A11", f"E01: Table 5 reading {table5}", f"E02: Table 5 reading {table5}"]
    write_results(args.results, EXPERIMENT, args.mode, values, intervals=intervals, series=series,
                  assumptions=assumptions,
                  provenance={"population": args.population, "generations": args.generations,
                              "seeds": args.seeds, "settings": first["settings"],
                              "wall_seconds": round(time.time() - t0, 1)})
    sys.stderr.write(f"vault_identification: done in {time.time() - t0:.1f} s\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Figure 10's step description, checked against the code it describes (paper Section 4.1).

Experiment `vault_objective_flowchart` of reproduce/manifest.json. The flowchart is drawn by
reproduce/plots/flowchart.py from solver/vault/vault_condition.flow.json; this driver validates
that description with reproduce/drivers/flow_description.py (format, one start, every step
reachable, every step's `code` found in the file it `describes`, every option a step lists
registered in solver/vault/vault_cli_options.cpp and named in the step's text), so that the
figure cannot silently drift from the evaluator. The steps name the readings the evaluator can
run: the early exits (`--collapse-energy`, `--early-exit-on-crack`), the block-averaged stress
(`--stress-average block`, errata A16) and the growing-energy stability rule (`--stability-rule
growing_energy`, A17). Reports the number of steps, decisions and options named.

    /usr/bin/python3 reproduce/drivers/vault_flowchart.py --results out.json
"""
from __future__ import annotations

import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "plots"))

from femdem_repro.driver_io import driver_arguments, write_results  # noqa: E402
from flow_description import check_description  # noqa: E402

EXPERIMENT = "vault_objective_flowchart"
DESCRIPTION = os.path.join(ROOT, "solver", "vault", "vault_condition.flow.json")


def main() -> int:
    args = driver_arguments(EXPERIMENT, __doc__).parse_args()
    with open(DESCRIPTION, encoding="utf-8") as f:
        desc = json.load(f)
    problems, _ = check_description(desc, ROOT)
    if problems:
        raise SystemExit("vault_condition.flow.json: " + "; ".join(problems))
    steps = desc["steps"]
    values = {"vault.flowchart.steps": len(steps),
              "vault.flowchart.decisions": sum(s["kind"] == "decision" for s in steps),
              "vault.flowchart.options": sum(len(s.get("options", [])) for s in steps)}
    write_results(args.results, EXPERIMENT, args.mode, values, assumptions=["E15", "A07", "A09", "A11", "A16", "A17"],
                  provenance={"description": os.path.relpath(DESCRIPTION, ROOT)})
    return 0


if __name__ == "__main__":
    sys.exit(main())

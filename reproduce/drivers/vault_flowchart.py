#!/usr/bin/python3
"""Figure 10's step description, checked against the code it describes (paper Section 4.1).

Experiment `vault_objective_flowchart` of reproduce/manifest.json. The flowchart is drawn by
reproduce/plots/flowchart.py from solver/vault/vault_condition.flow.json; this driver validates
that description (format, one start, every step reachable) and checks that the file it
`describes` exists and defines every function named in a step's `code`, so that the figure
cannot silently drift from the evaluator. Reports the number of steps and decisions.

    /usr/bin/python3 reproduce/drivers/vault_flowchart.py --results out.json
"""
from __future__ import annotations

import json
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "plots"))

from femdem_repro.driver_io import driver_arguments, write_results  # noqa: E402
from flowchart import validate  # noqa: E402

EXPERIMENT = "vault_objective_flowchart"
DESCRIPTION = os.path.join(ROOT, "solver", "vault", "vault_condition.flow.json")


def main() -> int:
    args = driver_arguments(EXPERIMENT, __doc__).parse_args()
    with open(DESCRIPTION, encoding="utf-8") as f:
        desc = json.load(f)
    problems = validate(desc)
    code_path = os.path.join(ROOT, desc.get("describes", ""))
    if not os.path.isfile(code_path):
        problems.append(f"'describes' names a missing file: {desc.get('describes')}")
    else:
        with open(code_path, encoding="utf-8") as f:
            code = f.read()
        for s in desc["steps"]:
            name = s.get("code")
            if name and not re.search(r"\b" + re.escape(name.split("::")[-1].split(".")[-1]) + r"\b", code):
                problems.append(f"step '{s['id']}': '{name}' does not appear in {desc['describes']}")
    if problems:
        raise SystemExit("vault_condition.flow.json: " + "; ".join(problems))
    values = {"vault.flowchart.steps": len(desc["steps"]),
              "vault.flowchart.decisions": sum(s["kind"] == "decision" for s in desc["steps"])}
    write_results(args.results, EXPERIMENT, args.mode, values, assumptions=["E15", "A09", "A11"],
                  provenance={"description": os.path.relpath(DESCRIPTION, ROOT)})
    return 0


if __name__ == "__main__":
    sys.exit(main())

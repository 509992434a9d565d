#!/usr/bin/python3
"""Checks a flowchart step description kept next to the code (Figures 7 and 10) against that code.

Experiment `bridge_objective_flowchart` of reproduce/manifest.json (the driver of
`vault_objective_flowchart`, drivers/vault_flowchart.py, uses its check_description): the
figure itself is drawn by reproduce/plots/flowchart.py; this driver checks that the
description is valid and that every step's `code` reference (`file: function` with the file
relative to solver/, or a bare name looked up in the `describes` file) names an existing file
containing that name, so that a step whose code is renamed or removed is reported instead of
drawn. A step may also list the command-line `options` that change it (e.g. the vault's
`--stress-average`, `--stability-rule` and the early exits `--collapse-energy`,
`--early-exit-on-crack`): each must be named in the step's text and be registered (as the quoted
name without the dashes) in the description's `options_in` file (relative to the repository), so
the figure names every reading the code can run.

    /usr/bin/python3 reproduce/drivers/flow_description.py --results out.json --mode quick \
        --description solver/identification/bridge_objective.flow.json --key fig7

Values (no reference rows; listed by the report): <key>.steps, <key>.decisions,
<key>.code_references (steps with a valid reference), <key>.code_references_missing (steps
without one), <key>.options (options named by the steps).
Exit code 1 (no results) when the description is invalid or a reference is missing.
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
import flowchart  # noqa: E402

CODE_RE = re.compile(r"^([\w/.]+\.(?:cpp|h)): (\w+)$")   # "file: function", file under solver/
NAME_RE = re.compile(r"^(?:\w+::)*(\w+)$")                  # "function" or "Class::method"


def check_description(desc: dict, root: str = ROOT) -> tuple[list[str], int]:
    """Problems with a parsed description (empty = good) and its number of valid code
    references. A step's `code` is optional; given, it is `file: function` (file relative to
    solver/) or a bare `function` / `Class::method` looked up in the `describes` file, and the
    (last) name must occur in that file as a word."""
    problems = list(flowchart.validate(desc))
    describes = os.path.join(root, desc.get("describes", ""))
    if not os.path.isfile(describes):
        problems.append(f"describes: no file '{desc.get('describes')}'")
    found = 0
    for step in desc.get("steps", []):
        code = step.get("code")
        if code is None:
            continue
        m, n = CODE_RE.match(code), NAME_RE.match(code)
        if m:
            src, name, shown = os.path.join(root, "solver", m.group(1)), m.group(2), \
                f"solver/{m.group(1)}"
        elif n:
            src, name, shown = describes, n.group(1), desc.get("describes", "")
        else:
            problems.append(f"step '{step.get('id')}': code must be 'file: function' or a name")
            continue
        if not os.path.isfile(src):
            problems.append(f"step '{step['id']}': no file {shown}")
            continue
        with open(src, encoding="utf-8") as f:
            if not re.search(r"\b" + name + r"\b", f.read()):
                problems.append(f"step '{step['id']}': '{name}' not in {shown}")
                continue
        found += 1
    problems += check_options(desc, root)
    return problems, found


def check_options(desc: dict, root: str = ROOT) -> list[str]:
    """Problems with the steps' `options` (see the module docstring); [] when none are listed."""
    listed = [(s, o) for s in desc.get("steps", []) for o in s.get("options", [])]
    if not listed:
        return []
    path = os.path.join(root, desc.get("options_in", ""))
    if not desc.get("options_in") or not os.path.isfile(path):
        return [f"options_in: no file '{desc.get('options_in')}' (needed by the steps' options)"]
    with open(path, encoding="utf-8") as f:
        code = f.read()
    problems = []
    for step, o in listed:
        if not o.startswith("--") or f'"{o[2:]}"' not in code:
            problems.append(f"step '{step.get('id')}': option '{o}' is not registered in {desc['options_in']}")
        elif o not in step.get("text", ""):
            problems.append(f"step '{step.get('id')}': option '{o}' is not named in its text")
    return problems


def main() -> int:
    ap = driver_arguments("flow_description", __doc__)
    ap.add_argument("--description", required=True)
    ap.add_argument("--key", required=True, help="prefix of the reported values, e.g. fig7")
    ap.add_argument("--experiment", required=True)
    args = ap.parse_args()
    path = os.path.join(ROOT, args.description)
    with open(path, encoding="utf-8") as f:
        desc = json.load(f)
    problems, found = check_description(desc)
    for p in problems:
        print(f"flow_description: {args.description}: {p}", file=sys.stderr)
    if problems:
        return 1
    steps = desc["steps"]
    values = {f"{args.key}.steps": float(len(steps)),
              f"{args.key}.decisions": float(sum(s["kind"] == "decision" for s in steps)),
              f"{args.key}.code_references": float(found),
              f"{args.key}.code_references_missing": float(len(steps) - found),
              f"{args.key}.options": float(sum(len(s.get("options", [])) for s in steps))}
    write_results(args.results, args.experiment, args.mode, values,
                  provenance={"description": args.description, "describes": desc["describes"]})
    return 0


if __name__ == "__main__":
    sys.exit(main())

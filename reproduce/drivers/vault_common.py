"""What the vault drivers share: Table 5's required flags in its readings and how a
`femdem vault ...` command is run (solver/vault/; docs/vault_study.md).

Imported by the vault drivers (same folder, so plain `import vault_common`); importing it puts
reproduce/ on sys.path for `femdem_repro`.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "reproduce"))

# Required fulfil flags of Table 5 rows 1-6 in its readings (errata E01, E02;
# solver/vault/vault_conditions.cpp, table5_conditions).
TABLE5_REQUIRED = {
    "adopted": [0, 0, 1, 0, 1, 0],
    "text": [0, 0, 1, 0, 1, 1],
    "as_printed": [0, 0, 1, 1, 0, 0],
}


def run_femdem(cmd: list[str], progress: bool = False) -> None:
    """Runs a femdem command (its stdout is not kept); exits with its stderr when it fails.
    progress: pass the command's stderr (e.g. the GA's progress) through to the driver's log
    instead of keeping it for the failure message."""
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=None if progress else subprocess.PIPE, text=True)
    if proc.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed ({proc.returncode})" + (f":\n{proc.stderr}" if proc.stderr else ""))


def run_json(cmd: list[str], path: str, progress: bool = False) -> dict:
    """Runs `cmd` with `--json path` (run_femdem) and returns that JSON."""
    run_femdem(cmd + ["--json", path], progress)
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def conditions_met(conditions: list[dict], required: list[int]) -> int:
    """How many of the CLI's condition results have the observed flag `required` asks for."""
    return sum(c["fulfil_observed"] == q for c, q in zip(conditions, required))


def run_json_or_failed(cmd: list[str], path: str) -> dict | None:
    """Like run_json, but a run that exits 1 because an explicit run diverged (the CLI's failed
    evaluation: `vault conditions` still writes its JSON with f_v null, `vault sf` writes none)
    is returned as that JSON, or None, instead of ending the driver: the caller reports such a
    point as diverged (no verdict) instead of dropping it."""
    if os.path.exists(path):
        os.remove(path)
    proc = subprocess.run(cmd + ["--json", path], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if proc.returncode == 0 or (proc.returncode == 1 and "diverged" in (proc.stderr + proc.stdout)):
        if not os.path.exists(path):
            return None
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    raise SystemExit(f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stderr}")


def table6_rows() -> dict:
    """Table 6's reference rows (reference_data/bravo2023_table6.csv, read by the framework's
    reference reader): name -> Row with .printed and .value (GA units)."""
    from femdem_repro.reference import read_reference_file  # reproduce/ is on sys.path (above)
    problems: list[str] = []
    ref = read_reference_file(os.path.join(ROOT, "reference_data", "bravo2023_table6.csv"), problems)
    if problems:
        raise SystemExit("bravo2023_table6.csv: " + "; ".join(problems))
    return {r.name: r for r in ref.rows}

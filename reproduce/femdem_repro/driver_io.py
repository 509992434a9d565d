"""Helpers for Python drivers: the common command line and writing the results file; and the
command line of the figure scripts (reproduce/plots), matplotlib-free so that a script checks
its inputs before it imports plot_style.

A driver need not be Python (any command writing results/<experiment>.json per
reproduce/README.md will do); Python drivers use these to stay uniform:

    args = driver_arguments("bridge_identification", __doc__, femdem=True).parse_args()
    work = work_directory(args.work_dir, "bridge_identification")
    ...
    write_results(args.results, "bridge_identification", args.mode, values, ...)
"""
from __future__ import annotations

import argparse
import json
import os
import re
import sys

from .results import FORMAT, VERSION, validate_results

READING_RE = re.compile(r"^([EA]\d\d)=([A-Za-z0-9_:.+-]+)$")
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILT_FEMDEM = os.path.join(ROOT, "build", "solver", "cli", "femdem")  # `make build`'s CLI


def driver_arguments(experiment: str, doc: str | None, femdem: bool = False) -> argparse.ArgumentParser:
    """The common command line; femdem: also `--femdem PATH`, the CLI (default: the build tree's)."""
    ap = argparse.ArgumentParser(description=(doc or experiment).strip().split("\n\n")[0])
    ap.add_argument("--results", required=True, help="results file to write (JSON)")
    ap.add_argument("--mode", choices=("quick", "full"), default="quick")
    ap.add_argument("--work-dir", default=None, help="scratch directory")
    ap.add_argument("--reading", action="append", default=[], metavar="ID=NAME",
                    help="run a non-default reading of an errata record (repeatable)")
    if femdem:
        ap.add_argument("--femdem", default=BUILT_FEMDEM)
    return ap


def figure_arguments(doc: str, *inputs: str) -> argparse.ArgumentParser:
    """A figure script's command line: the required inputs (e.g. "--results"), `--output-dir`
    and `--stem` (the figure is written as <output-dir>/<stem>.png and .pdf)."""
    ap = argparse.ArgumentParser(description=doc.split("\n\n")[0])
    for name in inputs + ("--output-dir", "--stem"):
        ap.add_argument(name, required=True)
    return ap


def work_directory(work_dir: str | None, experiment: str) -> str:
    """The scratch directory (default reproduce/output/work/<experiment>), created."""
    work = work_dir or os.path.join(ROOT, "reproduce", "output", "work", experiment)
    os.makedirs(work, exist_ok=True)
    return work


def read_json(path: str):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def write_json(path: str, data, indent: int | None = None) -> None:
    with open(path, "w", encoding="utf-8") as f:
        json.dump(data, f, indent=indent)


def parse_readings(items: list[str]) -> dict[str, str]:
    out = {}
    for item in items:
        m = READING_RE.match(item)
        if not m:
            raise SystemExit(f"--reading '{item}': expected ID=NAME, e.g. E10=paper")
        out[m.group(1)] = m.group(2)
    return out


# Errata readings that `femdem vault ...` can run, as its command-line flags
# (reference_data/errata.md, "Other reading").
VAULT_READING_FLAGS: dict[tuple[str, str], list[str]] = {
    ("E01", "as_printed"): ["--table5", "as_printed"],
    ("E02", "text"): ["--table5", "text"],
    ("E03", "table6_mn"): ["--penalty-units", "MN"],
    ("E06", "c_kpa"): ["--c", "11570"],
    ("E15", "literal"): ["--out-rule", "literal"],
    ("E15", "normalized"): ["--out-scale", "normalized"],
    ("A11", "von_mises"): ["--stress-measure", "von_mises"],
    ("A11", "tresca"): ["--stress-measure", "tresca"],
}


def reading_flags(readings: dict[str, str], supported: dict[tuple[str, str], list[str]],
                  driver: str) -> list[str]:
    """The command-line flags of the requested readings; exits 2 for one this driver cannot run.

    E01=as_printed and E02=text are exclusive: `--table5` has no choice for rows 4-5 as
    printed with row 6 unstable, so the combination is rejected rather than silently merged."""
    if readings.get("E01") == "as_printed" and readings.get("E02") == "text":
        print(f"{driver}: --reading E01=as_printed and E02=text cannot be combined (--table5 has "
              "as_printed or text, not rows 4-5 as printed with row 6 unstable)", file=sys.stderr)
        raise SystemExit(2)
    flags: list[str] = []
    for rid, name in readings.items():
        f = supported.get((rid, name))
        if f is None:
            known = ", ".join(f"{a}={b}" for a, b in supported) or "none"
            print(f"{driver}: --reading {rid}={name} is not supported by this driver (supported: {known})",
                  file=sys.stderr)
            raise SystemExit(2)
        flags += f
    return flags


def write_results(path: str, experiment: str, mode: str, values: dict, *, intervals=None,
                  series=None, figures=(), assumptions=(), deviations=None,
                  provenance=None) -> None:
    """Validates, then writes atomically (a crash never leaves half a file)."""
    data = {"format": FORMAT, "version": VERSION, "experiment": experiment, "mode": mode,
            "values": values, "figures": list(figures), "assumptions": list(assumptions)}
    if intervals:
        data["intervals"] = intervals
    if series:
        data["series"] = series
    if deviations:
        data["deviations"] = deviations
    if provenance:
        data["provenance"] = provenance
    problems = validate_results(data, experiment, mode)
    if problems:
        raise ValueError("invalid results: " + "; ".join(problems))
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(data, f, indent=1)
        f.write("\n")
    os.replace(tmp, path)

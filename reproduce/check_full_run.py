#!/usr/bin/python3
"""Checks the outputs of a full `make reproduce` against the published values (CTest label
paper-full, test reproduce_paper_full).

    /usr/bin/python3 reproduce/check_full_run.py [--output-dir reproduce/output]

Fails (exit 1) if the full run's report lists a FAIL verdict or an entry whose run failed. The
FAILs are listed in two groups: findings (a genuine disagreement with the paper that the
manifest entry explains, `findings`: they stay FAIL, never relabelled) and FAILs not explained
as findings (a defect of the run, or a disagreement nobody has explained yet). Verdicts
`deviation` (a documented configuration difference citing its errata record) and `erratum`
are not failures.
Exits 77 (CTest: skipped) when there is no usable full run to check: no report, a quick or
partial (--only) run, or a report older than the current manifest / reference data / errata
(stale). Set FEMDEM_REQUIRE_REPRODUCE=1 to turn those cases into failures (CI after
`make reproduce`).
"""
import argparse
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)

import run_all  # noqa: E402

SKIP = 77


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--output-dir", default=os.path.join(HERE, "output"))
    ap.add_argument("--manifest", default=os.path.join(HERE, "manifest.json"))
    ap.add_argument("--reference-dir", default=os.path.join(ROOT, "reference_data"))
    args = ap.parse_args(argv)
    require = os.environ.get("FEMDEM_REQUIRE_REPRODUCE") == "1"

    def unusable(msg: str) -> int:
        print(f"check_full_run: {msg}", file=sys.stderr)
        if require:
            print("check_full_run: FEMDEM_REQUIRE_REPRODUCE=1, so this is a failure",
                  file=sys.stderr)
            return 1
        print("check_full_run: skipped (run 'make reproduce' first)", file=sys.stderr)
        return SKIP

    path = os.path.join(args.output_dir, "report.json")
    try:
        with open(path, encoding="utf-8") as f:
            rep = json.load(f)
    except FileNotFoundError:
        return unusable(f"no report at {path}")
    except json.JSONDecodeError as e:
        print(f"check_full_run: {path} is not valid JSON: {e}", file=sys.stderr)
        return 1
    if rep.get("mode") != "full" or not rep.get("complete"):
        return unusable(f"{path} is from a {rep.get('mode')} "
                        f"{'complete' if rep.get('complete') else 'partial'} run, not a full one")
    errata = os.path.join(args.reference_dir, "errata.md")
    digest = run_all.inputs_digest(run_all.input_files(args.manifest, args.reference_dir,
                                                       errata))
    if rep.get("inputs_sha256") != digest:
        return unusable(f"{path} is stale: the manifest, reference data or errata changed since")
    findings, bad = [], []
    for e in rep["entries"]:
        if e["status"] == "run failed":
            bad.append(f"{e['id']}: run failed: {'; '.join(e['errors'])}")
        for v in e["values"]:
            if v["verdict"] == "FAIL":
                text = (f"{e['id']}: {v['name']}: paper {v['paper']} {v['unit']}, ours "
                        f"{v['ours']}, tolerance {v['tolerance']} ({v['detail']})")
                if v.get("finding"):
                    findings.append(f"{text}: {v['finding']}")
                else:
                    bad.append(text)
    t = rep["totals"]
    print(f"check_full_run: {t['paper_entries_reproduced']} of {t['paper_entries']} paper "
          f"entries reproduced; values: " +
          ", ".join(f"{n} {k}" for k, n in t["values"].items()))
    print(f"check_full_run: {len(findings)} FAILs are findings (disagreements with the paper), "
          f"{len(bad)} are not explained as findings")
    for b in findings:
        print("FAIL (finding) " + b)
    for b in bad:
        print("FAIL " + b)
    return 1 if findings or bad else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""The six Table 5 conditions evaluated with the paper's optimum (Table 6), and how each verdict
depends on what the paper leaves open (Section 4.1, Figure 10, Eq. 4).

Experiment `vault_conditions` of reproduce/manifest.json. Runs `femdem vault conditions`
(solver/vault/vault_conditions.h, docs/vault_study.md) once with the study's defaults and then
once per variant of one setting at a time: run length, load ramp, damping, stress measure (and
when sigma_mx is taken, per triangle or block-averaged), mesh, and the unit readings of Table 6 (errata E03 penalties in MN/m,
E06 cohesion in kPa). The six runs of a variant serve every reading of Table 5 (errata E01, E02:
only the required flags differ), so each variant reports its f_v under the three readings.

Reported values: `table5.row<i>.*` (inputs used and the observed fulfil flag of the default
run), `sec4.row<i>.fulfil_text` (the same observed flags, judged against the text's reading),
`sec4.conditions`, and, without reference rows, `vault.default.row<i>.E_c` [J],
`.sigma_mx` [MPa], `vault.<variant>.row<i>.fulfil`, `vault.<variant>.f_v.<reading>`.
The variants' table is also written to <work-dir>/sensitivity.json and, as Markdown, to the
driver's stdout log.

    /usr/bin/python3 reproduce/drivers/vault_conditions.py --results out.json --mode quick \
        --work-dir /tmp/w --femdem build/solver/cli/femdem
"""
from __future__ import annotations

import json
import math
import os
import sys
import time

from vault_common import ROOT, TABLE5_REQUIRED as READINGS, conditions_met, run_json  # puts reproduce/ on sys.path
from femdem_repro.driver_io import VAULT_READING_FLAGS, driver_arguments, parse_readings, reading_flags, write_results  # noqa: E402

EXPERIMENT = "vault_conditions"

# One setting changed at a time from the defaults (docs/vault_study.md, section 1).
# name: (options, what it tests)
VARIANTS_QUICK = {
    "duration_0.4": (["--duration", "0.4"], "run length 0.4 s (hold 0.3 s)"),
    "ramp_0.05": (["--load-ramp-time", "0.05", "--duration", "0.15"], "ramp 0.05 s, hold 0.1 s"),
    "damping_20": (["--mass-damping", "20"], "mass damping 20 1/s"),
    "von_mises": (["--stress-measure", "von_mises"], "sigma_mx = von Mises"),
    "c_kpa": (["--c", "11570"], "E06 other reading: c = 11.57 kPa"),
    "stress_block": (["--stress-average", "block"], "sigma_mx of the block-averaged stress (regularised, A16)"),
}
VARIANTS_FULL = dict(VARIANTS_QUICK, **{
    "duration_1.0": (["--duration", "1.0"], "run length 1 s (hold 0.9 s)"),
    "ramp_1.0": (["--load-ramp-time", "1.0", "--duration", "1.1"], "ramp 1 s, hold 0.1 s"),
    "builder_2s": (["--load-ramp-time", "1.0", "--duration", "2.0"], "the builder's defaults: ramp 1 s, 2 s"),
    "damping_100": (["--mass-damping", "100"], "mass damping 100 1/s"),
    "tresca": (["--stress-measure", "tresca"], "sigma_mx = Tresca"),
    "stress_final": (["--stress-time", "final"], "sigma_mx at the end only"),
    "no_early_exit": (["--collapse-energy", "0", "--early-exit-on-crack", "no"], "no early exit"),
    "mesh_1.0": (["--mesh", "max-size", "--mesh-size", "1.0"], "triangles <= 1 m"),
    "mesh_0.5": (["--mesh", "max-size", "--mesh-size", "0.5"], "triangles <= 0.5 m"),
    "mesh_0.3": (["--mesh", "max-size", "--mesh-size", "0.3"], "triangles <= 0.3 m (builder default)"),
    "mesh_0.3_block": (["--mesh", "max-size", "--mesh-size", "0.3", "--stress-average", "block"],
                       "triangles <= 0.3 m, block-averaged stress"),
    "penalties_mn": (["--penalty-units", "MN"], "E03 other reading: penalties in MN/m"),
    "c_kpa_penalties_mn": (["--c", "11570", "--penalty-units", "MN"], "E03 and E06 other readings"),
    "ft_0": (["--ft-rule", "0"], "joint tensile strength 0 (f_t = c by default)"),
})


def run_conditions(femdem: str, work: str, name: str, options: list[str]) -> dict:
    t0 = time.time()
    result = run_json([femdem, "vault", "conditions"] + options, os.path.join(work, f"conditions_{name}.json"))
    sys.stderr.write(f"vault_conditions: {name}: {time.time() - t0:.1f} s\n")
    return result


def f_v(result: dict, required: list[int]) -> float | None:
    """Eq. 4 for another reading of the required flags (errata E01, E02), from the C++ JSON.

    The runs are those of the CLI's reading; a row whose required flag is the same keeps the
    CLI's out_i; a row whose flag differs gets the adopted rule (errata E15) for the other flag,
    with the run's own settings (stable_energy, sigma_u and the energy / stress factors of its
    out_i scaling, E15: energy_out_scale, stress_out_scale). The literal rule does not
    depend on the flag. None if an evaluation failed (a diverged run has no out_i)."""
    st = result["settings"]
    total = 0.0
    for c, req in zip(result["conditions"], required):
        if c.get("evaluation_failed") or c["out"] is None:
            return None
        if req == c["fulfil_required"] or st["out_rule"] == "literal":
            total += c["out"]
        elif c["fulfil_observed"] == req:
            continue
        elif c["type"] == 0:
            ke = c["kinetic_energy"]
            total += (ke if req == 0 else st["stable_energy"] - ke) * st["energy_out_scale"]
        else:
            total += abs(st["sigma_u"] - c["sigma_mx"]) * st["stress_out_scale"]
    return math.log(total + 1e-16)  # Eq. 4 (errata E11: natural log, 1e-16 as in the CLI)


def f_v_or_exit(result: dict, required: list[int], name: str) -> float:
    v = f_v(result, required)
    if v is None:
        raise SystemExit(f"{EXPERIMENT}: variant {name}: a condition run diverged (evaluation failed)")
    return v


def main() -> int:
    ap = driver_arguments(EXPERIMENT, __doc__)
    ap.add_argument("--femdem", required=True)
    args = ap.parse_args()
    readings = parse_readings(args.reading)
    flags = reading_flags(readings, {k: v for k, v in VAULT_READING_FLAGS.items() if k[0] not in ('E01', 'E02')},
                          EXPERIMENT)
    work = args.work_dir or os.path.join(ROOT, "reproduce", "output", "work", EXPERIMENT)
    os.makedirs(work, exist_ok=True)
    t0 = time.time()

    base = run_conditions(args.femdem, work, "default", flags)
    conds = base["conditions"]
    values: dict[str, float] = {"sec4.conditions": len(conds)}
    for c in conds:
        i = c["i"]
        values[f"table5.row{i}.sf"] = c["sf"]
        values[f"table5.row{i}.h_e"] = c["h_e"]
        values[f"table5.row{i}.type"] = c["type"]
        values[f"table5.row{i}.fulfil"] = c["fulfil_observed"]
        if i >= 4:
            values[f"sec4.row{i}.fulfil_text"] = c["fulfil_observed"]
        values[f"vault.default.row{i}.E_c"] = c["kinetic_energy"] if c["kinetic_energy"] is not None else 1e30
        values[f"vault.default.row{i}.sigma_mx"] = (c["sigma_mx"] or 0.0) / 1e6
        values[f"vault.default.row{i}.wall_s"] = c["wall_seconds"]
    for r, req in READINGS.items():
        values[f"vault.default.f_v.{r}"] = f_v_or_exit(base, req, "default")
        values[f"vault.default.met.{r}"] = conditions_met(conds, req)

    variants = VARIANTS_FULL if args.mode == "full" else VARIANTS_QUICK
    table = {"default": {"what": "defaults (docs/vault_study.md)", "conditions": conds}}
    for name, (opts, what) in variants.items():
        res = run_conditions(args.femdem, work, name, opts + flags)
        table[name] = {"what": what, "options": opts, "conditions": res["conditions"]}
        for c in res["conditions"]:
            values[f"vault.{name}.row{c['i']}.fulfil"] = c["fulfil_observed"]
        for r, req in READINGS.items():
            values[f"vault.{name}.f_v.{r}"] = f_v_or_exit(res, req, name)
    with open(os.path.join(work, "sensitivity.json"), "w", encoding="utf-8") as f:
        json.dump(table, f, indent=1)

    # The verdict table on stdout (kept in the run's log).
    print("| variant | " + " | ".join(f"row {i} obs (E_c J / sigma_mx MPa)" for i in range(1, 7)) + " | met (adopted/text/printed) |")
    print("|---" * 8 + "|")
    for name, entry in table.items():
        cells = []
        for c in entry["conditions"]:
            ke = c["kinetic_energy"]
            cells.append(f"{c['fulfil_observed']} ({ke if ke is None else f'{ke:.3g}'} / {(c['sigma_mx'] or 0) / 1e6:.3g})")
        met = "/".join(str(conditions_met(entry["conditions"], req))
                       for req in READINGS.values())
        print(f"| {name}: {entry['what']} | " + " | ".join(cells) + f" | {met} |")

    assumptions = ["E01", "E02", "E03", "E06", "E15", "E17", "A07", "A09", "A11", "A16"]
    assumptions += [f"{k}: {v}" for k, v in readings.items()]
    write_results(args.results, EXPERIMENT, args.mode, values, assumptions=assumptions,
                  provenance={"command": [args.femdem, "vault", "conditions"], "settings": base["settings"],
                              "parameters": base["parameters"], "variants": list(variants),
                              "wall_seconds": round(time.time() - t0, 1)})
    sys.stderr.write(f"vault_conditions: done in {time.time() - t0:.1f} s\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

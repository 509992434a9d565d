#!/usr/bin/python3
"""The ogival vault as built (paper Section 4, Figure 9, Table 4; no analysis).

Experiment `vault_model` of reproduce/manifest.json. Builds the vault with `femdem build vault`
(the Table 5 row 2-3 embankment h_e = 2 m, SF = 1) and measures on the model file what Section 4
and Table 4 state: base width, height, crown and base thickness, the crown opening angle, the
number of blocks, the backfill height H, and the Eq. 3 data carried by the edge loads (gamma_f,
gamma_e, phi_f), the stone (gamma_s, E, nu) and sigma_u of the condition evaluator. Writes the
geometry and the loads for the Figure 9 plot (reproduce/plots/fig09_vault_sketch.py) as
<work-dir>/vault_model.json.

    /usr/bin/python3 reproduce/drivers/vault_model.py --results out.json --work-dir /tmp/w \
        --femdem build/solver/cli/femdem
"""
from __future__ import annotations

import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.dirname(HERE))

from femdem_repro.driver_io import VAULT_READING_FLAGS, driver_arguments, parse_readings, reading_flags, write_results  # noqa: E402

EXPERIMENT = "vault_model"
HE = 2.0  # embankment of Table 5 rows 2-3 [m]


def edges_with(block: dict, tag: str) -> list[tuple[tuple[float, float], tuple[float, float]]]:
    poly = block["polygon"]
    return [(tuple(poly[k]), tuple(poly[(k + 1) % len(poly)])) for k in block.get("edge_tags", {}).get(tag, [])]


def measure(model: dict) -> dict:
    blocks = model["blocks"]
    pts = [p for b in blocks for p in b["polygon"]]
    by_name = {b["name"]: b for b in blocks}
    n = len(blocks)
    left_crown, right_crown = by_name[f"block{n // 2:02d}"], by_name[f"block{n // 2 + 1:02d}"]
    # Height: the crown block's extrados edge produced to the axis x = 0 (the V cuts the apex off).
    (p, q), = edges_with(left_crown, "extrados_left")
    height = p[1] + (q[1] - p[1]) * (0.0 - p[0]) / (q[0] - p[0])
    # Crown opening: the angle between the two crown faces, each a line from the hinge.
    (a0, a1), = edges_with(left_crown, "crown_face")
    (b0, b1), = edges_with(right_crown, "crown_face")
    hinge = a0 if a0 in (b0, b1) else a1
    top_l = a1 if hinge == a0 else a0
    top_r = b1 if hinge == b0 else b0
    ang = lambda t: math.atan2(t[1] - hinge[1], t[0] - hinge[0])  # noqa: E731
    opening = math.degrees(abs(ang(top_l) - ang(top_r)))
    (s0, s1), = edges_with(by_name["block01"], "support")
    # Eq. 3 data from the edge loads: q_v = c0 x table_y(y), table [[0, q(0)], [H, q(H)]].
    g = -model["gravity"]["vector"][1]
    qv = next(l for l in model["loads"] if l["direction"] == "y")
    qh = next(l for l in model["loads"] if l["direction"] == "x")
    (y0, q0), (yH, qH) = qv["value"]["table_y"]
    gamma_f = (q0 - qH) / ((yH - y0) * g)
    gamma_e = qH / (HE * g)
    stone = model["materials"][0]
    return {
        "sec4.base_width": max(p[0] for p in pts) - min(p[0] for p in pts),
        "sec4.height": height,
        "sec4.thickness.crown": height - hinge[1],
        "sec4.thickness.base": math.dist(s0, s1),
        "sec4.opening_angle": opening,
        "sec4.blocks": n,
        "sec4.backfill_height": yH,
        "sec4.embankment_increase": 100.0 * (gamma_e / gamma_f - 1.0),
        "table4.gamma_s": stone["rho"],
        "table4.gamma_f": gamma_f,
        "table4.gamma_e": gamma_e,
        "table4.phi_f": math.degrees(math.asin(1.0 - abs(qh["value"]["c0"]))),
        "table4.E": stone["E"] / 1e9,
        "table4.nu": stone["nu"],
    }


def main() -> int:
    ap = driver_arguments(EXPERIMENT, __doc__)
    ap.add_argument("--femdem", required=True)
    args = ap.parse_args()
    readings = parse_readings(args.reading)
    flags = reading_flags(readings, {k: v for k, v in VAULT_READING_FLAGS.items() if k[0] in ('E03', 'E06')}, EXPERIMENT)
    work = args.work_dir or os.path.join(ROOT, "reproduce", "output", "work", EXPERIMENT)
    os.makedirs(work, exist_ok=True)
    model_path = os.path.join(work, "vault.json")
    subprocess.run([args.femdem, "build", "vault", "--he", str(HE), "--vtk", "no", "-o", model_path] + flags,
                   check=True, capture_output=True, text=True)
    with open(model_path, encoding="utf-8") as f:
        model = json.load(f)
    values = measure(model)
    # sigma_u is the condition evaluator's (a setting, not in the model file).
    cond_path = os.path.join(work, "settings.json")
    subprocess.run([args.femdem, "vault", "conditions", "--rows", "1", "--json", cond_path] + flags,
                   check=True, capture_output=True, text=True)
    with open(cond_path, encoding="utf-8") as f:
        values["table4.sigma_u"] = json.load(f)["settings"]["sigma_u"] / 1e6
    sketch = {"blocks": [{"name": b["name"], "polygon": b["polygon"], "edge_tags": b.get("edge_tags", {})}
                         for b in model["blocks"]],
              "loads": model["loads"], "h_e": HE, "H": values["sec4.backfill_height"],
              "height": values["sec4.height"], "g": -model["gravity"]["vector"][1]}
    with open(os.path.join(work, "vault_model.json"), "w", encoding="utf-8") as f:
        json.dump(sketch, f, indent=1)
    assumptions = ["A04", "A05", "A06", "A13", "E20"] + [f"{k}: {v}" for k, v in readings.items()]
    write_results(args.results, EXPERIMENT, args.mode, values, assumptions=assumptions,
                  provenance={"command": [args.femdem, "build", "vault", "--he", str(HE)]})
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Checks the identifiability claims on a bridge_identifiability results file.

    /usr/bin/python3 reproduce/checks/bridge_identifiability_claims.py RESULTS.json \
        [--strict] [--expect-findings T1]

Noise level: sigma = the authors' uniform noise, 0.05 rms(d) / sqrt(12) per datum (errata E10);
every standard error below is for that level (they scale linearly with it). "2 par." = E and rho
with nu fixed at 0.15 (the landscape's setting), "3 par." = E, nu, rho (Table 3's problem).

Claims about the paper's setting (supports of the text, gravity only, static):
 G1 E and rho are nearly inseparable: |corr(E, rho)| >= 0.95 in the 3-parameter Ceres fit of
    noise-free data (NOTES item 5). For two parameters a correlation r makes the principal
    standard deviations differ by sqrt((1 + r) / (1 - r)): 0.95 means a factor 6 at least.
 G2 the combination the data determine is the amplitude rho E^k with k = d ln d / d ln E
    measured on the crown (-1 for a stone-only compliance, higher because the joints' share
    does not scale with E): Ceres' best-determined direction (2 par.) is parallel to (k, 1)
    within cos >= 0.999 (2.6 degrees: the 78 data do not share exactly one exponent).
 G3 that amplitude is determined as a pure amplitude fit predicts: sigma_A / A =
    sigma / sqrt(sum d_i^2) = 0.05 / sqrt(12 N), N = 78, i.e. 0.163 % in ln(rho E^k), so the
    std along the unit direction is that divided by |(k, 1)|; within 5 % (the data's exponents
    and shapes vary slightly along the bridge).
 G4 rho / E itself is determined to within 3 % (1 sigma, 3 par.; it is not the determined
    combination, so its error is set by the weak direction: |1 + k| se(E) roughly).
 G5 the paper's Table 3 optimum (31.25 GPa, 0.144, 2437 kg/m3) cannot be told from the truth
    at the authors' noise level: its noise-free L1 misfit is below the L1 norm of the noise.
 T1 NOTES item 5 expects the authors' extra top load (-5000 N per top node) to make E and rho
    "separable directly": the 2-parameter standard error of E with the top load (paper
    supports) is smaller than without. Our finding: it is larger (the top load's displacement
    pattern is that of the self-weight, correlation ~1 over the 78 data, so it acts as an
    extra density; docs/bridge_identifiability.md).
Verification of the experiment itself:
 V1 the static response is linear in the loads to 1e-3 of the largest displacement (the
    landscape's d(E, rho) = rho a(E) + b(E) shortcut; 1e-3 is 14 times below the noise per
    datum, 1.4 % of the RMS): measured on a direct run at the true values.
 V2 the interpolation of a(E), b(E) between the E columns is off by less than 0.05 sigma on a
    direct run halfway between two columns.
 V3 `femdem identify`'s forward model reproduces `femdem run` on the same model (max relative
    difference <= 1e-12: the same code path; the snapshot option against the dynamic model).
 V4 Ceres' linearised standard error of E (2 par.) agrees with the exact least-squares profile
    of the landscape (half width of Delta chi^2 <= 1) within 10 % (the profile includes the
    curvature of d(E) that the linearisation drops).
Snapshot readings (present only in full mode; CTest runs quick mode, so run this script on
reproduce/output/results/bridge_identifiability.json after a full run):
 S1 the snapshot keeps E and rho strongly correlated: |corr(E, rho)| >= 0.95 (3 par.), since
    its amplitude and its phase depend on nearly the same combination (M ~ rho, K ~ E^-k).
 S2 with the authors' top load the snapshot does separate them: se(E) (2 par.) of
    authors_snapshot at most half that of authors_static (the phase fixes rho / E^k, the
    amplitude of the rho-independent top-load response fixes E^k; statically both responses
    have one shape, T1).
 S3 the paper's Table 3 errors (E 2.34 %, nu 4 %, rho 2.52 %, derived from Table 3) lie within
    2 standard errors (95 %, two-sided) of the authors' setting (authors_snapshot, 3 par.): a
    single noisy run's error is of the order of its standard error.

Exit 0 if the file could be read (failing claims are findings), 1 with --strict when a claim
fails or with --expect-findings when the failing claims are not exactly those listed, 2 when
the results lack what a claim needs.
"""
from __future__ import annotations

import argparse
import json
import math
import sys

R_INSEPARABLE = 0.95      # G1, S1
COS_DIRECTION = 0.999     # G2
TOL_AMPLITUDE = 0.05      # G3
TOL_RATIO_PCT = 3.0       # G4
TOL_LINEARITY = 1e-3      # V1
TOL_INTERP_SIGMA = 0.05   # V2
TOL_FORWARD = 1e-12       # V3
TOL_PROFILE = 0.10        # V4
N_DATA = 78
# |Optimal - Real| / Real of Table 3 (reference_data/bravo2023_table3.csv, table3.error.*).
TABLE3_ERROR_PCT = {"E": 2.34375, "nu": 4.0, "rho": 2.52}


def check(v: dict) -> list[tuple[str, bool, str]]:
    res = []
    p = "ident.paper_static"
    r = v[f"{p}.ceres3.corr.E_rho"]
    res.append(("G1 E and rho nearly inseparable under gravity (|r| >= 0.95)", abs(r) >= R_INSEPARABLE,
                f"corr(E, rho) = {r:+.4f} (3 par.), {v[f'{p}.ceres2.corr.E_rho']:+.5f} (2 par.)"))
    k = v[f"{p}.dlnd_dlnE"]
    n = math.hypot(k, 1.0)
    d1 = (v[f"{p}.ceres2.direction1.E"], v[f"{p}.ceres2.direction1.rho"])
    cos = abs(d1[0] * k + d1[1]) / (n * math.hypot(*d1))
    res.append(("G2 determined direction = amplitude rho E^k", cos >= COS_DIRECTION,
                f"k = {k:.4f}; direction1 = ({d1[0]:+.4f}, {d1[1]:+.4f}); cos = {cos:.6f}"))
    pred = 100 * 0.05 / math.sqrt(12 * N_DATA) / n
    got = v[f"{p}.ceres2.direction1.std_pct"]
    res.append(("G3 amplitude precision as a pure amplitude fit", abs(got / pred - 1) <= TOL_AMPLITUDE,
                f"std along direction1 {got:.4f} %, predicted {pred:.4f} % ({got / pred - 1:+.2%})"))
    sd = v[f"{p}.ceres3.sd_pct.ln_rho_over_E"]
    res.append(("G4 rho/E determined to within 3 % (1 sigma)", sd <= TOL_RATIO_PCT,
                f"sd ln(rho/E) = {sd:.3f} % (3 par.), {v[f'{p}.ceres2.sd_pct.ln_rho_over_E']:.3f} % (2 par.); "
                f"se(E) = {v[f'{p}.ceres3.se_rel_pct.E']:.2f} %, se(rho) = {v[f'{p}.ceres3.se_rel_pct.rho']:.2f} %"))
    m = v[f"{p}.paper_optimum_with_nu.misfit_over_noise"]
    res.append(("G5 Table 3 optimum indistinguishable from the truth", m < 1.0,
                f"noise-free L1 misfit = {m:.3f} x the noise's L1 norm "
                f"({v[f'{p}.paper_optimum.misfit_over_noise']:.3f} with nu = 0.15)"))
    t = "ident.paper_topload_static"
    se0, se1 = v[f"{p}.ceres2.se_rel_pct.E"], v[f"{t}.ceres2.se_rel_pct.E"]
    res.append(("T1 the top load separates E and rho (smaller se(E))", se1 < se0,
                f"se(E) 2 par.: {se0:.2f} % gravity only, {se1:.2f} % with the top load; corr "
                f"{v[f'{p}.ceres2.corr.E_rho']:+.5f} -> {v[f'{t}.ceres2.corr.E_rho']:+.5f}; "
                f"top-load pattern vs self-weight: corr {v.get(f'{t}.top_load_vs_gravity_shape_corr', float('nan')):.4f}"))
    statics = [key[len("ident."):-len(".linearity_error")] for key in v if key.endswith(".linearity_error")]
    lin = {s: v[f"ident.{s}.linearity_error"] for s in statics}
    res.append(("V1 static response linear in the loads", all(x <= TOL_LINEARITY for x in lin.values()),
                ", ".join(f"{s}: {x:.2e}" for s, x in lin.items())))
    itp = {s: v[f"ident.{s}.interpolation_error_over_sigma"] for s in statics}
    res.append(("V2 E interpolation far below the noise", all(x <= TOL_INTERP_SIGMA for x in itp.values()),
                ", ".join(f"{s}: {x:.4f} sigma" for s, x in itp.items())))
    fw = {key[len("ident."):-len(".forward_vs_run_max_diff_rel")]: x for key, x in v.items()
          if key.endswith(".forward_vs_run_max_diff_rel")}
    res.append(("V3 identify's forward model = femdem run", all(x <= TOL_FORWARD for x in fw.values()),
                ", ".join(f"{s}: {x:.1e}" for s, x in fw.items())))
    prof = {}
    for s in statics:
        half = 50 * (v[f"ident.{s}.valley.profile_1sigma.E_hi_rel"] - v[f"ident.{s}.valley.profile_1sigma.E_lo_rel"])
        prof[s] = (v[f"ident.{s}.ceres2.se_rel_pct.E"], half)
    res.append(("V4 Ceres se(E) = profile half width", all(abs(c / h - 1) <= TOL_PROFILE for c, h in prof.values()),
                ", ".join(f"{s}: {c:.2f} % vs {h:.2f} %" for s, (c, h) in prof.items())))
    snaps = [s for s in ("paper_snapshot", "authors_snapshot") if f"ident.{s}.ceres3.corr.E_rho" in v]
    if snaps:
        rs = {s: v[f"ident.{s}.ceres3.corr.E_rho"] for s in snaps}
        res.append(("S1 snapshot: E and rho still strongly correlated",
                    all(abs(x) >= R_INSEPARABLE for x in rs.values()),
                    ", ".join(f"{s}: {x:+.4f}" for s, x in rs.items())))
    if "ident.authors_snapshot.ceres2.se_rel_pct.E" in v:
        a, b = v["ident.authors_static.ceres2.se_rel_pct.E"], v["ident.authors_snapshot.ceres2.se_rel_pct.E"]
        res.append(("S2 snapshot + top load separates E and rho", b <= 0.5 * a,
                    f"se(E) 2 par.: {a:.2f} % static, {b:.2f} % snapshot (authors' supports and load); "
                    f"paper supports: {v['ident.paper_static.ceres2.se_rel_pct.E']:.2f} % static, "
                    f"{v.get('ident.paper_snapshot.ceres2.se_rel_pct.E', float('nan')):.2f} % snapshot"))
        se = {k: v[f"ident.authors_snapshot.ceres3.se_rel_pct.{k}"] for k in TABLE3_ERROR_PCT}
        res.append(("S3 Table 3 errors within 2 se of the authors' setting",
                    all(TABLE3_ERROR_PCT[k] <= 2 * se[k] for k in se),
                    ", ".join(f"{k}: {TABLE3_ERROR_PCT[k]:.2f} % vs se {se[k]:.2f} %" for k in se)))
    return res


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("results")
    ap.add_argument("--strict", action="store_true")
    ap.add_argument("--expect-findings", default=None,
                    help="comma-separated claim ids expected to fail (e.g. T1)")
    args = ap.parse_args(argv)
    with open(args.results, encoding="utf-8") as f:
        values = json.load(f)["values"]
    try:
        res = check(values)
    except KeyError as e:
        print(f"bridge_identifiability_claims: the results lack {e}", file=sys.stderr)
        return 2
    failed = set()
    for name, ok, detail in res:
        print(f"{'PASS' if ok else 'FAIL'}  {name}: {detail}")
        if not ok:
            failed.add(name.split()[0])
    if args.expect_findings is not None:
        expected = {x for x in args.expect_findings.split(",") if x}
        if failed != expected:
            print(f"expected findings {sorted(expected)}, got {sorted(failed)}", file=sys.stderr)
            return 1
        return 0
    return 1 if (args.strict and failed) else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Checks the identifiability claims on a bridge_identifiability results file.

    /usr/bin/python3 reproduce/checks/bridge_identifiability_claims.py RESULTS.json \
        [--strict] [--expect-findings T1]

Noise level: sigma = the authors' uniform noise, 0.05 rms(d) / sqrt(12) per datum (errata E10);
every standard error below is for that level (they scale linearly with it). "2 par." = E and rho
with nu fixed at 0.15 (the landscape's setting), "3 par." = E, nu, rho (Table 3's problem).

Claims about the paper's setting (supports of the text, gravity only, static):
 G1 E and rho are nearly inseparable: |corr(E, rho)| >= 0.95 in the 3-parameter Ceres fit of
    noise-free data (errata E12). For two parameters a correlation r makes the principal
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
 T1 errata E12 expects the authors' extra top load (-5000 N per top node) to make E and rho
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
 S3 the paper's Table 3 result is a plausible single noisy run of the authors' setting
    (authors_snapshot, 3 par.): its signed error vector e = (Optimal - Real) / Real of Table 3
    (E -2.34 %, nu -4 %, rho -2.52 %, read from reference_data) lies inside the 95 % region of
    the Ceres covariance C (standard errors and correlations of the results): the Mahalanobis
    distance Delta chi^2 = e^T C^-1 e <= chi^2_3(0.95) = 7.81. A joint test: E and rho are
    correlated at 0.99, so errors that are each within 2 se can still lie far outside the region
    along the combination the data pin down. The detail also gives the smallest Delta chi^2
    over Table 3's print rounding (nu 0.144 +- 0.0005, rho 2437 +- 0.5, E 31.25 +- 0.005).
Claim about the paper's stated setting (any mode):
 S4 the same joint test under the covariance of the paper's setting (paper_static, 3 par.).

Expected findings (docs/bridge_identifiability.md): T1 in every mode; S3 after a full run
(Delta chi^2 ~ 1250: Table 3 is far outside the authors' snapshot region), so a full run is
checked with --expect-findings T1,S3; S4 passes (6.75).

Exit 0 if the file could be read (failing claims are findings), 1 with --strict when a claim
fails or with --expect-findings when the failing claims are not exactly those listed, 2 when
the results lack what a claim needs.
"""
from __future__ import annotations

import argparse
import itertools
import json
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from femdem_repro.reference import load_reference_dir, print_resolution  # noqa: E402

R_INSEPARABLE = 0.95      # G1, S1
COS_DIRECTION = 0.999     # G2
TOL_AMPLITUDE = 0.05      # G3
TOL_RATIO_PCT = 3.0       # G4
TOL_LINEARITY = 1e-3      # V1
TOL_INTERP_SIGMA = 0.05   # V2
TOL_FORWARD = 1e-12       # V3
TOL_PROFILE = 0.10        # V4
N_DATA = 78
# chi-square quantile, 3 degrees of freedom, probability 0.95 (e.g. scipy.stats.chi2.ppf(0.95,
# 3) = 7.814728; Abramowitz & Stegun Table 26.8 gives 7.815)
CHI2_3DOF_95 = 7.814728
PARAMS = ("E", "nu", "rho")


def table3_errors(reference_dir: str) -> tuple[np.ndarray, np.ndarray]:
    """Table 3's signed relative errors (Optimal - Real) / Real in percent, and the half
    resolution of each printed optimum in the same unit (reference_data/bravo2023_table3.csv)."""
    problems: list[str] = []
    refs = load_reference_dir(reference_dir, problems)
    if problems:
        raise ValueError(f"reference data: {problems}")
    e, h = [], []
    for n in PARAMS:
        opt, real = refs.rows[f"table3.optimal.{n}"], refs.rows[f"table3.real.{n}"].value
        e.append(100 * (opt.value - real) / real)
        h.append(100 * print_resolution(opt.printed) / real)
    return np.array(e), np.array(h)


def covariance_pct(v: dict, prefix: str) -> np.ndarray:
    """Ceres' covariance of (E, nu, rho) relative to the real values, in %^2, from the results'
    standard errors and correlations (C_kl = r_kl se_k se_l)."""
    se = np.array([v[f"{prefix}.se_rel_pct.{n}"] for n in PARAMS])
    r = np.eye(len(PARAMS))
    for (k, a), (l, b) in itertools.combinations(enumerate(PARAMS), 2):
        r[k, l] = r[l, k] = v[f"{prefix}.corr.{a}_{b}"]
    return r * np.outer(se, se)


def mahalanobis2(e: np.ndarray, cov: np.ndarray) -> float:
    return float(e @ np.linalg.solve(cov, e))


def min_mahalanobis2_in_box(e: np.ndarray, h: np.ndarray, cov: np.ndarray) -> float:
    """min of (e + t)^T C^-1 (e + t) over |t_k| <= h_k: exact, by enumerating which coordinates
    sit on a bound (3^n cases; in each the free ones solve the stationarity condition)."""
    a = np.linalg.inv(cov)
    n = len(e)
    best = math.inf
    for state in itertools.product((-1, 0, 1), repeat=n):   # -1/+1: on a bound, 0: free
        t = np.array([s * hk for s, hk in zip(state, h)])
        free = [k for k in range(n) if state[k] == 0]
        if free:
            fixed = [k for k in range(n) if state[k] != 0]
            rhs = -(a[np.ix_(free, range(n))] @ e) - a[np.ix_(free, fixed)] @ t[fixed]
            t[free] = np.linalg.solve(a[np.ix_(free, free)], rhs)
            if np.any(np.abs(t[free]) > h[free] * (1 + 1e-12)):
                continue
        best = min(best, float((e + t) @ a @ (e + t)))
    return best


def joint_claim(name: str, v: dict, prefix: str, e: np.ndarray, h: np.ndarray):
    cov = covariance_pct(v, prefix)
    d2, d2min = mahalanobis2(e, cov), min_mahalanobis2_in_box(e, h, cov)
    se = np.sqrt(np.diag(cov))
    return (name, d2 <= CHI2_3DOF_95,
            f"Delta chi^2 = e^T C^-1 e = {d2:.2f} (at least {d2min:.2f} within Table 3's print "
            f"rounding) vs chi^2_3(95 %) = {CHI2_3DOF_95:.2f}; e = " +
            ", ".join(f"{n} {x:+.2f} %" for n, x in zip(PARAMS, e)) + "; se = " +
            ", ".join(f"{n} {x:.2f} %" for n, x in zip(PARAMS, se)) +
            f"; corr(E, rho) = {v[f'{prefix}.corr.E_rho']:+.4f}")


def check(v: dict, reference_dir: str) -> list[tuple[str, bool, str]]:
    res = []
    e, h = table3_errors(reference_dir)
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
        res.append(joint_claim("S3 Table 3 inside the 95 % region of the authors' setting", v,
                               "ident.authors_snapshot.ceres3", e, h))
    res.append(joint_claim("S4 Table 3 inside the 95 % region of the paper's setting", v,
                           "ident.paper_static.ceres3", e, h))
    return res


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("results")
    ap.add_argument("--strict", action="store_true")
    ap.add_argument("--reference-dir", default=os.path.join(os.path.dirname(os.path.dirname(HERE)),
                                                            "reference_data"))
    ap.add_argument("--expect-findings", default=None,
                    help="comma-separated claim ids expected to fail (e.g. T1)")
    args = ap.parse_args(argv)
    with open(args.results, encoding="utf-8") as f:
        values = json.load(f)["values"]
    try:
        res = check(values, args.reference_dir)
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

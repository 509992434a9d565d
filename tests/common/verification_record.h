// Records a verification measurement beside its tolerance and source, so that the measured
// accuracy of every analytic check can be audited, not only its pass/fail:
//
//   record_accuracy("incline.acceleration", rel_error, 0.01, "a = g (sin t - mu cos t)");
//
// writes a GoogleTest property "verify.incline.acceleration" = "measured=...;tolerance=...;
// source=..." into the test's XML report and a line "[verify] ..." on stdout.
// scripts/verification_report.py runs the `verification` label with XML output and
// tabulates these properties (`make verification-report`).
#pragma once
#include <cstdio>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace femdem::test {

// measured: the error as the check computes it (relative unless the source says otherwise);
// tolerance: the bound the test asserts; source: the analytic or published reference.
inline void record_accuracy(const std::string& quantity, double measured, double tolerance,
                            const std::string& source) {
  std::ostringstream v;
  v.precision(4);
  v << "measured=" << measured << ";tolerance=" << tolerance << ";source=" << source;
  ::testing::Test::RecordProperty("verify." + quantity, v.str());
  std::printf("[verify] %s: measured %.4g, tolerance %.4g (%s)\n", quantity.c_str(), measured,
              tolerance, source.c_str());
}

}  // namespace femdem::test

#!/usr/bin/python3
"""The edge search of reproduce/drivers/vault_satisfying_region.py on a stand-in for the
condition runs whose met interval is known: no solver runs."""
import math
import os
import sys
import unittest

import repro_paths  # noqa: F401  (sets sys.path)

sys.path.insert(0, os.path.join(repro_paths.REPRODUCE, "drivers"))
import vault_satisfying_region as region  # noqa: E402


class FakeLine:
    """All six conditions met for lo < value < hi, else 4 (the driver only asks "== 6")."""

    def __init__(self, lo: float, hi: float):
        self.lo, self.hi, self.runs = lo, hi, 0

    def met(self, value: float) -> int:
        self.runs += 1
        return 6 if self.lo < value < self.hi else 4


class EdgeTest(unittest.TestCase):
    def test_log_bisection_brackets_the_edge_within_the_tolerance(self):
        # p_n-like: met from the start 11.93 up to 12.4, box up to 596.3.
        line = FakeLine(0.0, 12.4)
        good, bad = region.edge(line, 11.93, 596.3, True, 596.3 - 11.93, 0.01)
        self.assertLess(good, 12.4)
        self.assertGreaterEqual(bad, 12.4)
        self.assertLessEqual(math.log(bad / good), math.log1p(0.01) + 1e-15)  # the requested bracket
        # log2 of ln(596.3 / 11.93) / ln(1.01) = 8.6 halvings, plus the bound's run.
        self.assertLessEqual(line.runs, 11)

    def test_linear_bisection_for_a_range_from_zero(self):
        line = FakeLine(0.3225, 10.0)  # mu-like: met above 0.3225
        good, bad = region.edge(line, 0.43, 0.0, False, 2.5, 0.01)
        self.assertGreater(good, 0.3225)
        self.assertLessEqual(bad, 0.3225)
        self.assertLessEqual(good - bad, 0.01 * 2.5 + 1e-15)

    def test_a_met_bound_is_reported_as_censored(self):
        line = FakeLine(0.0, 100.0)
        self.assertEqual(region.edge(line, 1.36, 20.0, True, 19.0, 0.01), (20.0, None))
        self.assertEqual(line.runs, 1)
        # A start on the bound needs no run at all.
        self.assertEqual(region.edge(line, 11.93, 11.93, True, 584.4, 0.01), (11.93, None))
        self.assertEqual(line.runs, 1)


if __name__ == "__main__":
    unittest.main()

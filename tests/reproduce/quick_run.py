"""Shared setup of the paper tests that run experiments end to end: `run_all.py --mode quick
--only EXPERIMENTS` once per test class with the femdem binary given as argument 1, on a
temporary output directory; the report, the results of one experiment and the reference data
are read for the tests. Subclass QuickRun (import this module, not the class, so that unittest
does not collect the base class itself)."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import repro_paths as rp
from femdem_repro.reference import load_reference_dir

FEMDEM = sys.argv[1] if len(sys.argv) > 1 else None


class QuickRun(unittest.TestCase):
    EXPERIMENTS: tuple = ()   # passed to --only (the first one's results are read)
    ENTRIES: tuple = ()       # manifest entries the tests look at

    @classmethod
    def setUpClass(cls):
        if FEMDEM is None:
            raise unittest.SkipTest("usage: test_*.py PATH/TO/femdem")
        cls.tmp = tempfile.TemporaryDirectory()
        build_dir = os.path.dirname(os.path.dirname(os.path.dirname(FEMDEM)))
        cls.proc = subprocess.run(
            [rp.PYTHON, os.path.join(rp.REPRODUCE, "run_all.py"), "--mode", "quick",
             "--only", *cls.EXPERIMENTS, "--build-dir", build_dir,
             "--output-dir", cls.tmp.name], capture_output=True, text=True, cwd=rp.ROOT)
        with open(os.path.join(cls.tmp.name, "report.json"), encoding="utf-8") as f:
            cls.report = json.load(f)
        with open(os.path.join(cls.tmp.name, "results", cls.EXPERIMENTS[0] + ".json"),
                  encoding="utf-8") as f:
            cls.results = json.load(f)
        cls.values = cls.results["values"]
        cls.refs = load_reference_dir(rp.REFERENCE, [])
        cls.entries = {e["id"]: e for e in cls.report["entries"] if e["id"] in cls.ENTRIES}

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_run_completes_without_errors(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr[-3000:])
        for eid in self.ENTRIES:
            self.assertEqual(self.entries[eid]["status"], "implemented", eid)
            self.assertEqual(self.entries[eid]["errors"], [], eid)


def main():
    unittest.main(argv=sys.argv[:1], verbosity=2)

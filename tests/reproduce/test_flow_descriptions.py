#!/usr/bin/python3
"""Unit test: the step descriptions the flowcharts (Figures 7 and 10) are drawn from.

Every `solver/**/*.flow.json` must be a valid description for reproduce/plots/flowchart.py, name
an existing `describes` file, and every `code` reference it gives (`file: function` with the file
under solver/, or a bare name looked up in `describes`) must resolve
(reproduce/drivers/flow_description.py): a step whose code is renamed or removed fails here, so
the drawn figure cannot drift from the code unnoticed. The bridge's description (Figure 7) names
the code of every step. The checker itself must catch a missing function, a missing file and a
malformed reference. Figure 10's description names the options of the vault readings (early
exits, block-averaged stress, growing-energy rule) and an unregistered or unnamed option is caught.
"""
import copy
import glob
import json
import os
import sys
import unittest

import repro_paths as rp

sys.path.insert(0, os.path.join(rp.REPRODUCE, "drivers"))
import flow_description  # noqa: E402

SOLVER = os.path.join(rp.ROOT, "solver")
BRIDGE = os.path.join(SOLVER, "identification", "bridge_objective.flow.json")
VAULT = os.path.join(SOLVER, "vault", "vault_condition.flow.json")


class FlowDescriptionsTest(unittest.TestCase):
    def test_the_bridge_description_exists(self):
        self.assertTrue(os.path.isfile(BRIDGE))

    def test_every_description_is_valid_and_points_at_real_code(self):
        files = sorted(glob.glob(os.path.join(SOLVER, "**", "*.flow.json"), recursive=True))
        for path in files:
            with self.subTest(path=os.path.relpath(path, rp.ROOT)):
                with open(path, encoding="utf-8") as f:
                    desc = json.load(f)
                problems, found = flow_description.check_description(desc, rp.ROOT)
                self.assertEqual(problems, [])
                self.assertEqual(found, sum("code" in s for s in desc["steps"]))

    def test_every_bridge_step_names_its_code(self):
        with open(BRIDGE, encoding="utf-8") as f:
            desc = json.load(f)
        problems, found = flow_description.check_description(desc, rp.ROOT)
        self.assertEqual((problems, found), ([], len(desc["steps"])))

    def test_stale_references_are_caught(self):
        with open(BRIDGE, encoding="utf-8") as f:
            desc = json.load(f)
        bad = copy.deepcopy(desc)
        bad["steps"][0]["code"] = "identification/objectives.cpp: no_such_function_here"
        bad["steps"][1]["code"] = "identification/no_such_file.cpp: run"
        bad["steps"][2]["code"] = "no_such_name_in_describes"   # bare: looked up in `describes`
        bad["steps"][3]["code"] = "run_identification"          # bare and present: accepted
        bad["steps"][4]["code"] = "two words"
        problems, found = flow_description.check_description(bad, rp.ROOT)
        self.assertEqual(len(problems), 4, problems)
        self.assertEqual(found, len(desc["steps"]) - 4)


    def test_vault_steps_name_the_options_of_its_readings(self):
        with open(VAULT, encoding="utf-8") as f:
            desc = json.load(f)
        named = {o for step in desc["steps"] for o in step.get("options", [])}
        self.assertEqual(named, {"--collapse-energy", "--early-exit-on-crack", "--stress-average",
                                 "--stability-rule"})
        self.assertEqual(flow_description.check_options(desc, rp.ROOT), [])
        bad = copy.deepcopy(desc)
        step = next(s for s in bad["steps"] if s.get("options"))
        step["options"] = step["options"] + ["--no-such-option"]          # not registered
        other = next(s for s in bad["steps"] if s.get("options") and s is not step)
        other["text"] = "no option named here"                           # registered, not named
        problems = flow_description.check_options(bad, rp.ROOT)
        self.assertEqual(len(problems), 1 + len(other["options"]), problems)
        del bad["options_in"]
        self.assertEqual(len(flow_description.check_options(bad, rp.ROOT)), 1)


if __name__ == "__main__":
    unittest.main()

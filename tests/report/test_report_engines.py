#!/usr/bin/python3
"""claims_text.engine_comparison and report.py --second-engine's arguments (unittest only)."""

import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
SCRIPTS = os.path.join(ROOT, "scripts")
sys.path.insert(0, os.path.join(ROOT, "python"))
from opspace_report import claims_text  # noqa: E402
from opspace_report.criteria import NOT_EVALUATED  # noqa: E402


def results(verdicts):
    """[claim result] with {claim id: {controller: verdict}}, the shape evaluate() returns."""
    return [{"spec": {"id": cid}, "rows": [{"controller": c, "verdict": v} for c, v in rows.items()]}
            for cid, rows in verdicts.items()]


class EngineComparison(unittest.TestCase):
    def test_flags_exactly_the_differing_verdicts(self):
        a = results({"wrist": {"osc": "holds", "dls": "does not hold"},
                     "head": {"osc": "inconclusive"}})
        b = results({"wrist": {"osc": "holds", "dls": "holds"}})  # head missing in the second
        lines, differ = claims_text.engine_comparison(a, "simbody", b, "mujoco")
        self.assertEqual(differ, [("wrist", "dls"), ("head", "osc")])
        text = "\n".join(lines)
        self.assertIn("2 of 3 verdicts differ", text)
        self.assertIn("| wrist | dls | does not hold | holds | **DIFFERS** |", text)
        self.assertIn("| wrist | osc | holds | holds |  |", text)
        self.assertIn("| head | osc | inconclusive | %s | **DIFFERS** |" % NOT_EVALUATED, text)

    def test_bad_arguments_give_usage_or_one_line(self):
        script = os.path.join(SCRIPTS, "report.py")
        with tempfile.TemporaryDirectory() as d:
            for args in ([d, "--second-engine"], [d, "--second", d]):
                p = subprocess.run(["/usr/bin/python3", script] + args, capture_output=True, text=True)
                self.assertEqual(p.returncode, 2)
                self.assertIn("usage:", p.stderr)
            p = subprocess.run(["/usr/bin/python3", script, d, "--second-engine", d + "/none"],
                               capture_output=True, text=True)
            self.assertEqual(p.returncode, 2)
            self.assertEqual(p.stderr.count("\n"), 1)
            self.assertIn("is not a directory", p.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)

#!/usr/bin/python3
"""Report of an `opspace sweep` folder: python3 scripts/sweep_report.py DIR.

The entry point `opspace sweep` runs (in the source tree and installed, share/opspace/scripts/);
the report is python/opspace_report/sweep.py."""

import os
import sys

sys.dont_write_bytecode = True  # write nothing beside the installed package (only into DIR)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                "python"))
from opspace_report.sweep import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main(sys.argv))

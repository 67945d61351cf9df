#!/usr/bin/python3
"""Report of an `opspace bench` folder: python3 scripts/report.py DIR [--second-engine DIR2].

The entry point `opspace bench` runs (in the source tree and installed, share/opspace/scripts/);
the report is the package opspace_report in ../python (python/opspace_report/__main__.py)."""

import os
import sys

sys.dont_write_bytecode = True  # write nothing beside the installed package (only into DIR)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                "python"))
from opspace_report.__main__ import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main(sys.argv))

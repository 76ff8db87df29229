#!/usr/bin/env python3
"""picket: the fleet command line; the commands live in scripts/picket_fleet/ (see commands.py)."""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from picket_fleet.commands import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

"""``taskc.core`` and ``taskc.testing`` stay free of heavy dependencies."""

from __future__ import annotations

import subprocess
import sys

HEAVY = ("pinocchio", "ompl", "toppra", "rerun", "coal", "hppfcl", "fcl")


def test_core_imports_no_heavy_modules() -> None:
    code = (
        "import sys, taskc.core, taskc.testing\n"
        f"heavy = [m for m in {HEAVY!r} if m in sys.modules]\n"
        "print(','.join(heavy))\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=60
    )
    assert out.stdout.strip() == ""

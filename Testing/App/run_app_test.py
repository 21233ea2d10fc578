# SPDX-License-Identifier: BSD-3-Clause
"""Run one pytest case of Testing/App, or exit 125 (CTest's skip) when its tools are missing.

pytest alone would report a case it skips as passed; CTest should show a browser test that
could not run (no Chromium, no Playwright, no notebook kernel) as skipped, with the reason.
Usage: ``python run_app_test.py browser|notebook TEST_FILE[::CASE]``.
"""

import sys
from pathlib import Path

import pytest

#: CTest's SKIP_RETURN_CODE of the App tests.
SKIP = 125


def main(kind, case):
    """Return the exit code of ``case``: pytest's, or :data:`SKIP` with a printed reason."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    import browser

    missing = browser.missing_tools() if kind == "browser" else browser.missing_notebook_tools()
    if missing is not None:
        print(f"skipped: {missing}")
        return SKIP
    return pytest.main(["-q", "-p", "no:cacheprovider", case])


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))

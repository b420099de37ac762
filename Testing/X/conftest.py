"""The fixture the real-X tests share: a folder of their own, and the checks
that the X server, xdotool and the walkthrough are there."""
import os
import shutil

import pytest

from xwindow import WALKTHROUGH


@pytest.fixture
def folder(tmp_path):
    assert shutil.which("xdotool"), "xdotool is missing (scripts/test installs it)"
    assert os.environ.get("DISPLAY"), "no X display (scripts/test runs the tests under Xvfb)"
    assert os.access(WALKTHROUGH, os.X_OK), "PHYSCAM_WALKTHROUGH is not the walkthrough"
    return str(tmp_path)

"""vedo flown with the physical camera, with real X input: vedo's own key
bindings off (as Documentation/USING.md advises), and on, where the style takes its own
keys first (w does not turn the mesh to wireframe, space and F1 do not
quit, a does not replace the style) and vedo keeps the others.
"""
import os
import shutil
import sys

import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from xwindow import Program, xdotool, direction, dot  # noqa: E402

EXAMPLE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Examples",
                       "Python", "vedo_physical_camera.py")


@pytest.mark.parametrize("vedo_keys", [False, True], ids=["vedo-keys-off", "vedo-keys-on"])
def test_vedo_with_the_physical_camera(tmp_path, vedo_keys):
    assert shutil.which("xdotool"), "xdotool is missing (scripts/test installs it)"
    command = [sys.executable, EXAMPLE] + (["--vedo-keys"] if vedo_keys else [])
    program = Program(str(tmp_path), command=command, name="vedo-physcam")
    try:
        at = program.open_window("PhysCam in vedo")
        steps = []
        for key in ("w", "space", "F1", "a", "F1"):
            xdotool("key", "--delay", "0", key)
            if key in ("w", "a"):
                end = program.wait_for_rest_away_from(at)
                steps.append((key, at, end))
                at = end
        closed = program.escape("closed")
    finally:
        program.close()
    # w went forward and a to the left, each along its own axis.
    for key, start, end in steps:
        d, _, right = direction(start)
        step = [b - a for a, b in zip(start[0], end[0])]
        length = sum(v * v for v in step) ** 0.5
        assert length > 0.0, key
        axis = d if key == "w" else [-v for v in right]
        assert dot(step, axis) > 0.999 * length, (key, step)
    # Space and F1 did not quit (the window stayed for a), w left the mesh a
    # surface, and a left the style in place.
    assert "surface" in closed and "vtkInteractorStylePhysicalCamera" in closed, closed

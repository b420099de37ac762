"""physcam.web: the physical camera in a browser, through trame.

A view that any trame app or notebook embeds::

    from trame.app import get_server
    from trame.ui.html import DivLayout
    from physcam.web import PhysicalCameraView, load_scene

    server = get_server(client_type="vue3")
    view = PhysicalCameraView(server)           # an off-screen renderer
    scene = load_scene(view.renderer)           # the built-in building
    view.use_scene(scene)
    with DivLayout(server) as layout:
        view.ui()
    server.start(host="127.0.0.1", port=8080)

and a ready app: ``python3 -m physcam.web [FILE] [--port PORT]`` (or
``scripts/walkthrough --web``). The server renders off screen (under X:
Debian's VTK has no EGL), sends a frame only when the image changes, as
binary, and takes the page's keys, mouse, wheel, touch, a 3D mouse through
WebHID and a gamepad, each event at the browser's time. See view.py for what
the page may send and how pages share the view.
"""
from .clock import PageClock  # noqa: F401
from .messages import RateLimit, Refused, check_event  # noqa: F401
from .scene import Scene, SceneError, load_scene  # noqa: F401
from .view import PhysicalCameraView, keysym_of  # noqa: F401

__all__ = ["PhysicalCameraView", "PageClock", "RateLimit", "Refused", "Scene", "SceneError",
           "check_event", "keysym_of", "load_scene"]

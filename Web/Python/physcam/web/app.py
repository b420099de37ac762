"""The ready app: ``python3 -m physcam.web [FILE] [--port PORT] [--host ADDRESS]``.

Serves the built-in building, or the file given (any the walkthrough opens),
in a page at http://127.0.0.1:PORT/ that flies it with the physical camera.
It listens on 127.0.0.1 only unless --host names another address, which
it warns about: whoever reaches that address can drive the camera and see
the scene. The page cannot name files: the server shows what its command
line gave. Renders off screen, so it needs an X display (xvfb-run on a
machine without one; scripts/walkthrough --web sees to it).
"""
import argparse
import os
import socket
import sys

# Every message of a page is small: a bound on what one may declare, before
# wslink allocates it (its default is 4 GiB).
os.environ.setdefault("WSLINK_MAX_AUTHENTICATED_MSG_SIZE", str(1 << 20))

DEFAULT_PORT = 8080
LOCAL = ("127.0.0.1", "localhost", "::1")


def parse(argv):
    parser = argparse.ArgumentParser(
        prog="physcam-web", description="The physical camera in a browser: a trame page that flies a scene.")
    parser.add_argument("file", nargs="?", help="a surface, scene or volume (default: the built-in building)")
    parser.add_argument("--port", type=int, default=DEFAULT_PORT, help="the port (default %d)" % DEFAULT_PORT)
    parser.add_argument("--host", default="127.0.0.1",
                        help="the address to listen on (default 127.0.0.1: this machine only)")
    parser.add_argument("--size", default="960x600", help="the view's size before the page gives its own")
    parser.add_argument("--no-field", action="store_true", help="no viscosity or collision field")
    parser.add_argument("--preset", help="the metaphor to start with (default: walk in the building, else velocity)")
    parser.add_argument("--frames", choices=("binary", "base64"), default="binary",
                        help="how frames travel: binary messages (default) or base64 in the state")
    parser.add_argument("--quality", type=int, default=80, help="the frames' JPEG quality (10-100)")
    parser.add_argument("--trace", help="write every input as applied and the camera after each step, as JSON lines")
    parser.add_argument("--open-browser", action="store_true", help="open the page in the browser")
    args = parser.parse_args(argv)
    if not 0 < args.port < 65536:
        parser.error("--port %d is not a port (1-65535)" % args.port)
    try:
        width, height = (int(v) for v in args.size.lower().split("x"))
    except ValueError:
        parser.error("--size %r is not WIDTHxHEIGHT" % args.size)
    if not (16 <= width <= 4096 and 16 <= height <= 4096):
        parser.error("--size %s is outside 16x16 to 4096x4096" % args.size)
    if not 10 <= args.quality <= 100:
        parser.error("--quality %d is outside 10-100" % args.quality)
    if args.preset is not None:
        from physcam import vtkPhysicalCameraParameters
        names = [vtkPhysicalCameraParameters.GetPresetName(k)
                 for k in range(vtkPhysicalCameraParameters.GetNumberOfPresets())]
        if args.preset not in names:
            parser.error("--preset %r is not one of %s" % (args.preset, ", ".join(names)))
    args.size = (width, height)
    return args


def port_problem(host, port):
    """Why host:port cannot be listened on ("" when it can)."""
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    probe = socket.socket(family, socket.SOCK_STREAM)
    try:
        probe.bind((host, port))
    except OSError as e:
        if e.errno == 98:
            return "port %d on %s is in use (another server?); choose another with --port" % (port, host)
        return "cannot listen on %s:%d: %s" % (host, port, e.strerror or e)
    finally:
        probe.close()
    return ""


def build(args, tell=print):
    """The server, its view and its page for args; raises SceneError for a file that cannot be shown."""
    from trame.app import get_server
    from trame.ui.html import DivLayout
    from .scene import load_scene
    from .view import PhysicalCameraView

    server = get_server("physcam-web", client_type="vue3")
    server.cli.set_defaults(host=args.host)
    view = PhysicalCameraView(server, size=args.size, frames=args.frames, quality=args.quality,
                              trace=args.trace, tell=tell)
    scene = load_scene(view.renderer, args.file, field=not args.no_field)
    if args.preset:
        scene.preset = args.preset
    view.use_scene(scene)
    server.state.trame__title = "PhysCam: %s" % scene.name
    with DivLayout(server, style="position: fixed; inset: 0;"):
        view.ui()
    return server, view, scene


def main(argv=None):
    args = parse(sys.argv[1:] if argv is None else argv)
    if args.host not in LOCAL:
        print("physcam web: WARNING: listening on %s, not this machine only: anyone who reaches "
              "%s:%d can see the scene and drive the camera, and there is no password beyond "
              "trame's session cookie" % (args.host, args.host, args.port), file=sys.stderr)
    problem = port_problem(args.host, args.port)
    if problem:
        print("physcam web: " + problem, file=sys.stderr)
        return 2
    if not os.environ.get("DISPLAY"):
        print("physcam web: no X display: the server renders off screen through X (run it under "
              "xvfb-run -a, or with scripts/walkthrough --web)", file=sys.stderr)
        return 2
    from .scene import SceneError

    try:
        server, view, scene = build(args)
    except (SceneError, ValueError) as e:
        print("physcam web: %s" % e, file=sys.stderr)
        return 2
    print("physcam web: %s at http://%s:%d/ (Ctrl-C stops)" % (scene.name, args.host, args.port), flush=True)
    try:
        server.start(host=args.host, port=args.port, open_browser=args.open_browser,
                     show_connection_info=False, disable_logging=True)
    except OSError as e:
        print("physcam web: cannot serve on %s:%d: %s" % (args.host, args.port, e.strerror or e), file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        pass
    finally:
        view.close()
    return 0

"""A pvserver for the pvpython tests: on a free port of this machine, until
it says it listens (with a deadline), ended after the with block."""
import contextlib
import socket
import subprocess
import time


def listening(server, what):
    """Until the server says it listens (its "Accepting connection(s)" line),
    with a deadline; an end of its output before that is a server that died."""
    deadline = time.monotonic() + 60.0
    for line in server.stdout:
        if "Accepting connection" in line:
            return
        if time.monotonic() > deadline:
            break
    raise AssertionError("%s did not start listening" % what)


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def pvserver(prefix=(), what="pvserver"):
    """The port of a pvserver (run through prefix, an mpiexec for one of
    several processes) that listens, for the with block."""
    port = free_port()
    server = subprocess.Popen([*prefix, "pvserver", "--server-port=%d" % port],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        listening(server, what)
        yield port
    finally:
        server.terminate()
        server.wait(timeout=30)

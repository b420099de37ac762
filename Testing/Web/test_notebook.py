"""The example notebook: its cells run in a real kernel, its view is shown
in the cell's output, Chromium opens it, and a key held in the page moves
the kernel's camera."""
import os
import re
import time

import nbformat
from nbclient import NotebookClient
from playwright.sync_api import sync_playwright

import webpage

HERE = os.path.dirname(os.path.abspath(__file__))
NOTEBOOK = os.path.join(HERE, "..", "..", "Examples", "Notebooks", "physcam-web.ipynb")


def outputs_text(cell, kind):
    found = []
    for out in cell.get("outputs", []):
        if out.get("output_type") == "stream":
            found.append(out.get("text", ""))
        found.append(out.get("data", {}).get(kind, ""))
    return "".join(found)


def test_the_notebook_shows_and_flies_the_view(tmp_path):
    nb = nbformat.read(NOTEBOOK, as_version=4)
    code = [c for c in nb.cells if c.cell_type == "code"]
    client = NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}})
    with client.setup_kernel(env=dict(os.environ, HOME=str(tmp_path))):
        client.execute_cell(code[0], nb.cells.index(code[0]))
        html = outputs_text(code[0], "text/html")
        # The cell shows the view: an iframe of the kernel's own server.
        src = re.search(r'<iframe[^>]* src="([^"]+)"', html)
        assert src, html[:2000]
        client.execute_cell(code[1], nb.cells.index(code[1]))
        before = outputs_text(code[1], "text/plain")
        assert "camera at (0.0, 1.7, -0.8)" in before, before
        with sync_playwright() as p:
            browser = webpage.launch(p)
            page = webpage.open_page(browser, src.group(1))
            page.focus("#physcam-view")
            page.keyboard.down("w")
            time.sleep(0.6)
            page.keyboard.up("w")
            webpage.wait_at_rest(page)
            browser.close()
        code[1]["outputs"] = []
        client.execute_cell(code[1], nb.cells.index(code[1]))
        after = outputs_text(code[1], "text/plain")
        # W walks forward: the kernel's camera is further along -z than the
        # door (z -0.8), at the same height.
        z = float(re.search(r"camera at \(([-\d.e]+), ([-\d.e]+), ([-\d.e]+)\)", after).group(3))
        assert z < -0.9, after
        client.execute_cell(code[2], nb.cells.index(code[2]))

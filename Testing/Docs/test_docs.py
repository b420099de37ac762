"""The documentation against the tree and the code: the front page is short
and starts with the two commands; every relative link and every citation in
the code resolves, and a broken one fails the check; the figures and limits
the pages quote are the code's."""
import math
import os
import re
import shutil
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CHECK = os.path.join(HERE, "check_links.py")
sys.path.insert(0, HERE)
import check_links  # noqa: E402


def read(page):
    with open(os.path.join(ROOT, page), encoding="utf-8") as f:
        return f.read()


def run_check(root, *pages):
    return subprocess.run([sys.executable, CHECK, root, *pages], capture_output=True, text=True, timeout=120)


def test_the_front_page_is_short_and_its_first_lines_give_the_two_commands():
    lines = read("README.md").split("\n")
    assert len(lines) <= 150, "README.md has %d lines" % len(lines)
    head = "\n".join(lines[:10])
    assert "```sh\nscripts/walkthrough " in head and "\nscripts/test " in head, head


def test_every_relative_link_and_every_citation_resolves():
    result = run_check(ROOT)
    assert result.returncode == 0, result.stdout + result.stderr
    # It looked at every page and at the code.
    pages = check_links.all_pages(ROOT)
    for page in ("README.md", "BENCHMARKS.md", "Documentation/PHYSICS.md", "Documentation/DEVICES.md",
                 "Documentation/WALKTHROUGH.md", "Documentation/PARAVIEW.md", "Documentation/TUNING.md",
                 "Documentation/TESTING.md", "Documentation/ARCHITECTURE.md", "Documentation/USING.md",
                 "Documentation/WEB.md"):
        assert page in pages, pages
    assert len(list(check_links.code_files(ROOT))) > 200


def test_the_front_page_links_every_page_of_the_documentation():
    readme = read("README.md")
    for name in os.listdir(os.path.join(ROOT, "Documentation")):
        if name.endswith(".md"):
            assert "(Documentation/%s)" % name in readme, name


@pytest.fixture
def tree(tmp_path):
    """A copy of the pages and of one cited source, to break."""
    root = tmp_path / "tree"
    for page in ("README.md", "BENCHMARKS.md", "Testing/BAD_INPUTS.md"):
        (root / os.path.dirname(page)).mkdir(parents=True, exist_ok=True)
        shutil.copy(os.path.join(ROOT, page), root / page)
    shutil.copytree(os.path.join(ROOT, "Documentation"), root / "Documentation")
    # The targets the pages link to, as empty files (their contents are not read).
    for page in check_links.all_pages(ROOT):
        for line in read(page).split("\n"):
            for target in check_links.LINK.findall(line):
                part = target.partition("#")[0]
                if not part or re.match(r"^[a-z]+:", part):
                    continue
                path = os.path.normpath(os.path.join(root, os.path.dirname(page), part))
                if not os.path.exists(path):
                    os.makedirs(os.path.dirname(path), exist_ok=True)
                    if os.path.splitext(path)[1]:
                        open(path, "w").close()
                    else:
                        os.makedirs(path, exist_ok=True)
    return root


def test_the_copy_passes_and_a_broken_link_fails_naming_it(tree):
    result = run_check(str(tree))
    assert result.returncode == 0, result.stdout
    readme = (tree / "README.md").read_text()
    (tree / "README.md").write_text(readme.replace("(Documentation/TUNING.md)", "(Documentation/TUNNING.md)", 1))
    result = run_check(str(tree))
    assert result.returncode == 1, result.stdout
    assert "README.md:" in result.stdout and "Documentation/TUNNING.md: no such file" in result.stdout, result.stdout


def test_a_link_to_a_heading_that_is_not_there_fails(tree):
    page = tree / "Documentation" / "TUNING.md"
    text = page.read_text()
    assert "(PHYSICS.md#symbols-the-codes-names-and-the-papers)" in text
    page.write_text(text.replace("(PHYSICS.md#symbols-the-codes-names-and-the-papers)", "(PHYSICS.md#symbols)", 1))
    result = run_check(str(tree))
    assert result.returncode == 1 and "no heading 'symbols' in Documentation/PHYSICS.md" in result.stdout, result.stdout
    # And a renamed heading breaks the links to it.
    page.write_text(text)
    physics = tree / "Documentation" / "PHYSICS.md"
    physics.write_text(physics.read_text().replace("## Symbols: the code's names and the paper's", "## Names"))
    result = run_check(str(tree))
    assert result.returncode == 1 and "TUNING.md" in result.stdout, result.stdout


def test_a_citation_of_a_page_or_a_section_that_is_not_there_fails(tree):
    source = tree / "Interactor" / "Core" / "Cited.h"
    source.parent.mkdir(parents=True)
    source.write_text('// The body (Documentation/PHYSICS.md, "The body").\n'
                      '/* Its step (Documentation/PHYSICS.md, "Time\n * stepping"). */\n')
    result = run_check(str(tree))
    assert result.returncode == 0, result.stdout
    source.write_text('// The devices (Documentation/DEVICE.md).\n'
                      '// A section (Documentation/PHYSICS.md, "The bodies").\n')
    result = run_check(str(tree))
    assert result.returncode == 1, result.stdout
    assert "Cited.h:1: Documentation/DEVICE.md: no such page" in result.stdout, result.stdout
    assert 'Cited.h:2: Documentation/PHYSICS.md, "The bodies": no section' in result.stdout, result.stdout


def test_a_tree_that_is_not_there_is_refused():
    result = run_check("/nonexistent/tree")
    assert result.returncode == 2 and "ROOT" in result.stderr


def test_a_fifo_in_the_tree_is_not_read(tree):
    """A FIFO named like a page, and one named like a source, are passed over
    (opened, either would wait for a writer forever); a FIFO asked for as a
    page is refused."""
    os.mkfifo(tree / "Documentation" / "PIPE.md")
    (tree / "Interactor").mkdir()
    os.mkfifo(tree / "Interactor" / "Pipe.h")
    result = run_check(str(tree))
    assert result.returncode == 0, result.stdout + result.stderr
    result = run_check(str(tree), "Documentation/PIPE.md")
    assert result.returncode == 2 and "Documentation/PIPE.md" in result.stderr, result.stderr


def test_the_anchors_are_githubs():
    assert check_links.slug("Symbols: the code's names and the paper's") == "symbols-the-codes-names-and-the-papers"
    assert check_links.slug("One axis, exactly (`PhysCamAxisStep.h`)") == "one-axis-exactly-physcamaxissteph"
    assert check_links.slug("How keys and the mouse count") == "how-keys-and-the-mouse-count"


# The figures and limits quoted against the code ---------------------------

def constant(header, name):
    """A constexpr's value in a header of the tree."""
    m = re.search(r"constexpr (?:double|int|std::size_t) %s = ([0-9.e+-]+);" % name, read(header))
    assert m, (header, name)
    return float(m.group(1))


def quoted(page, *phrases):
    text = re.sub(r"\s+", " ", read(page))
    for phrase in phrases:
        assert phrase in text, "%s does not say %r" % (page, phrase)


def test_the_figures_of_time_and_keys_are_the_codes():
    import physcam
    assert physcam.vtkPhysicalCameraController.GetMaximumCatchUpSeconds() == 5.0
    quoted("Documentation/USING.md", "it catches up to 5 s", "pushes for at least 0.05 s")
    quoted("Documentation/ARCHITECTURE.md", "at most 5 s caught up at once", "1/240 s by default")
    assert constant("Interactor/Core/PhysCamKeyTimeline.h", "MinimumPress") == 0.05
    assert physcam.vtkPhysicalCameraParameters().GetTimeStep() == 1.0 / 240.0
    quoted("Documentation/TUNING.md", "(`SetTimeStep`, default 1/240 s)")
    header = read("Interactor/Vtk/vtkInteractorStylePhysicalCamera.h")
    assert "at most 5 s a tick" in header, "the style's header quotes another limit of a tick"


def test_the_devices_figures_are_the_codes():
    import physcam
    device = physcam.vtkSpaceballDevice()
    assert device.GetPollInterval() == 8 and device.GetStaleTimeout() == 0.25
    quoted("Documentation/DEVICES.md", "every `PollInterval` ms (8)", "`SetStaleTimeout` (0.25 s)",
           "7.4 N and 0.171 N·m", "dead zone in [0, 0.9], sensitivity in [0, 100], exponent in [0.1, 10], "
           "counts per unit in [0, 1e9]", "nominally ±350 counts", "clamped to ±512")
    pipeline = "Devices/Protocols/PhysCamInputPipeline.h"
    assert constant(pipeline, "FullPushForce") == 7.4 and constant(pipeline, "FullPushTorque") == 0.171
    assert (constant(pipeline, "MaxDeadZone"), constant(pipeline, "MaxSensitivity"),
            constant(pipeline, "MinExponent"), constant(pipeline, "MaxExponent"),
            constant(pipeline, "MaxCountsPerUnit")) == (0.9, 100.0, 0.1, 10.0, 1e9)
    protocols = "Devices/Protocols/PhysCamDeviceProtocols.h"
    assert constant(protocols, "HidFullScale") == 350 and constant(protocols, "HidAxisLimit") == 512
    assert constant(protocols, "TranslationFullScale") == 8000 and constant(protocols, "RotationFullScale") == 1600
    quoted("Documentation/DEVICES.md", "Full scale: 8000 counts of translation, 1600 of rotation")
    reader = "Devices/PhysCamDeviceReader.h"
    assert constant(reader, "ReadTimeoutMs") == 50 and constant(reader, "RetryMs") == 300
    assert constant(reader, "MaxHistory") == 4096
    quoted("Documentation/ARCHITECTURE.md", "with a 50 ms timeout", "every 300 ms", "at most 4096 reports")
    # The dead zone's range, as the device takes it.
    assert device.GetDeadZone() != 0.9
    device.SetDeadZone(0.9)
    assert device.GetDeadZone() == 0.9


def test_the_device_table_of_the_page_is_the_codes():
    code = re.findall(r'\{ 0x([0-9a-f]{4}), 0x([0-9a-f]{4}), "([^"]+)", ReportLayout::(\w+),',
                      read("Devices/Protocols/PhysCamDeviceProtocols.cxx"))
    page = re.findall(r"^\| ([0-9a-f]{4}):([0-9a-f]{4}) \| ([^|]+?) \| (\w+) \|", read("Documentation/DEVICES.md"), re.M)
    assert len(code) == 20
    assert [(v, p, m, l.lower()) for v, p, m, l in code] == page, (code, page)


def test_the_presets_table_is_the_codes():
    """Each row's speed (its maximum force over its friction, in L a second),
    time constant (mass over friction) and turn rate, as the page gives them,
    are the preset's at L = 25 m; the bodies' sizes too."""
    import physcam
    table = {row.split("|")[1].strip(" `"): row for row in read("Documentation/TUNING.md").split("\n")
             if row.startswith("| `")}
    expected = {  # speed in L/s, tau (s), turn rate (rad/s), and how the page writes them
        "velocity": (0.25, 0.125, 1.0, ["L/4 a second", "τ = 0.125 s", "1 rad/s"]),
        "walk": (0.06, 1 / 6, 0.8, ["L × 0.06 a second", "τ = 1/6 s", "0.8 rad/s"]),
        "flying-vehicle": (0.3, 2 / 3, 0.7, ["0.3 L a second", "τ = 2/3 s", "0.7 rad/s"]),
        "tripod": (0.0, 0.125, 0.8, ["0.8 rad/s"]),
        "dolly": (0.1, 0.25, 0.6, ["0.1 L a second", "0.6 rad/s"]),
        "rail": (0.15, 0.25, 0.0, ["0.15 L a second"]),
        "explore": (0.5, 5.0, 0.6, ["0.5 L a second", "τ = 5 s (mass 4)", "0.6 rad/s"]),
        "inspect": (0.05, 0.02, 0.5, ["0.05 L a second", "τ = 0.02 s (mass 0.2)", "0.5 rad/s"]),
        "orbit": (0.25, 0.15, 1.2, ["L/4 a second", "τ = 0.15 s", "1.2 rad/s"]),
    }
    L = 25.0
    for name, (speed, tau, turn, phrases) in expected.items():
        assert name in table, name
        for phrase in phrases:
            assert phrase in table[name], (name, phrase, table[name])
        p = physcam.vtkPhysicalCameraParameters()
        p.SetCharacteristicLength(L)
        assert p.ApplyPreset(name), name
        c = p.GetViscousFriction()[0]
        cr = p.GetAngularViscousFriction()[0]
        assert math.isclose(p.GetMass() / c, tau, rel_tol=1e-12), name
        assert math.isclose(p.GetMaximumForce() / c, speed * L, rel_tol=1e-12, abs_tol=1e-12), name
        assert math.isclose(p.GetMaximumTorque() / cr, turn, rel_tol=1e-12, abs_tol=1e-12), name
    p = physcam.vtkPhysicalCameraParameters()
    p.SetCharacteristicLength(L)
    p.ApplyPreset("acceleration")
    assert p.GetViscousFriction()[0] == 0.0 and p.GetMaximumForce() / p.GetMass() == L / 4
    assert "L/4 per s², 0.5 rad/s²" in table["acceleration"]
    p.ApplyPreset("walk")
    assert (p.GetCollisionRadius(), p.GetEyeHeight(), p.GetStepHeight(), p.GetGravity(), p.GetWallFriction()) \
        == (0.25, 1.7, 0.35, 9.81, 0.1)
    quoted("Documentation/TUNING.md", "a radius of 0.25 m", "the eye 1.7 m above the floor",
           "steps up to 0.35 m", "gravity 9.81 m/s²", "a wall friction of 0.1")


def test_the_symbol_table_names_every_setter_and_key():
    """Every per-axis parameter of the code's table is a row of PHYSICS.md's
    symbol table, with its setter and its parameter-file key."""
    rows = read("Documentation/PHYSICS.md").split("## Symbols: the code's names and the paper's")[1]
    rows = rows.split("\n## ")[0]
    table = re.findall(r'\{ "(\w+)", "(\w+)", &ModelParameters::', read("Interactor/Core/PhysCamParameterTable.h"))
    assert len(table) >= 10
    for name, key in table:
        assert re.search(r"`Set%s` \| `%s` \|" % (name, key), rows), (name, key)
    for code, doc in (("k_vd", "c_i"), ("k_vs", "d_i"), ("k_ss", "k_i")):
        assert re.search(r"\| %s \| %s \|" % (doc, code), rows), (code, doc)
    quoted("Interactor/Core/PhysCamParameters.h", "k_vd (c_i in PHYSICS.md)", "k_vs (d_i)", "k_ss (k_i)")

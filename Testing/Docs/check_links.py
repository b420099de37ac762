#!/usr/bin/env python3
"""The project's documentation holds together: every relative link of its
pages resolves (the file is there and so is the heading an anchor names),
and every page that the code cites, and every section of one, is there.

    check_links.py ROOT               the pages and the code of the tree at ROOT
    check_links.py ROOT FILE...       only these pages (relative to ROOT)

Prints one line per problem (the file, its line, the link and what is wrong)
and exits 1 when there is any, 0 otherwise; 2 when ROOT is not a tree."""
import os
import re
import sys
import unicodedata

# The pages: the front page, the figures, the bad inputs, and Documentation/.
PAGES = ("README.md", "BENCHMARKS.md", "Testing/BAD_INPUTS.md")
# The code that cites pages: sources, scripts, build files.
CODE_FOLDERS = ("Interactor", "Devices", "ParaView", "Examples", "Testing", "Web", "scripts", "CMake")
CODE_SUFFIXES = (".h", ".cxx", ".c", ".py", ".js", ".cmake", ".txt", ".sh", ".ipynb", ".xml")
LINK = re.compile(r"!?\[(?:[^\]\\]|\\.)*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
FENCE = re.compile(r"^\s*(```|~~~)")
# A citation: a page's name (Documentation/X.md, or an upper-case X.md), and
# maybe a section after it in quotes: Documentation/PHYSICS.md, "The body"
# (the quotes escaped too, inside a C string).
CITATION = re.compile(r"\b((?:Documentation/)?([A-Z][A-Z_]+)\.md)\b(,\s*\\?\"([^\"\\]{1,120})\\?\")?")
COMMENT_LEADER = re.compile(r"\s*\n\s*(?:\*|//|#|--)?\s*")


def slug(heading):
    """The anchor GitHub gives a heading: lower case, the markup's backticks
    and punctuation dropped (letters, digits, spaces, hyphens and
    underscores kept), spaces made hyphens."""
    text = heading.strip().lower()
    kept = []
    for ch in text:
        category = unicodedata.category(ch)
        if ch in " -_" or category[0] in "LN" or category == "Mn":
            kept.append(ch)
    return "".join(kept).replace(" ", "-")


def headings(path):
    """The headings of a markdown page (outside code blocks), in order."""
    found = []
    fenced = False
    with open(path, encoding="utf-8") as f:
        for line in f:
            if FENCE.match(line):
                fenced = not fenced
                continue
            if not fenced and re.match(r"^#{1,6} ", line):
                found.append(line.lstrip("#").strip())
    return found


def anchors(path):
    """The anchors of a page's headings; a repeated one gets -1, -2, ...
    as GitHub numbers them."""
    seen = {}
    result = set()
    for h in headings(path):
        s = slug(h)
        n = seen.get(s, 0)
        result.add(s if n == 0 else "%s-%d" % (s, n))
        seen[s] = n + 1
    return result


def page_links(root, page):
    """The problems of one page's relative links: (page, line, link, why)."""
    problems = []
    path = os.path.join(root, page)
    fenced = False
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    for number, line in enumerate(lines, 1):
        if FENCE.match(line):
            fenced = not fenced
            continue
        if fenced:
            continue
        # Inline code is not a link.
        for target in LINK.findall(re.sub(r"`[^`]*`", "", line)):
            if re.match(r"^[a-z][a-z0-9+.-]*:", target):
                continue  # http:, https:, mailto:
            file_part, _, anchor = target.partition("#")
            resolved = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) if file_part else path
            if not os.path.exists(resolved):
                problems.append((page, number, target, "no such file: %s" % os.path.relpath(resolved, root)))
                continue
            if anchor:
                if not resolved.endswith(".md") or os.path.isdir(resolved):
                    problems.append((page, number, target, "an anchor into a file that is not a page"))
                elif anchor not in anchors(resolved):
                    problems.append((page, number, target, "no heading '%s' in %s"
                                     % (anchor, os.path.relpath(resolved, root))))
    return problems


def find_page(root, citing, name):
    """Where a cited page is: beside the citing file, in Documentation/, at
    the top, in Testing/; None when nowhere."""
    for folder in (os.path.dirname(citing), os.path.join(root, "Documentation"), root,
                   os.path.join(root, "Testing")):
        candidate = os.path.join(folder, name + ".md")
        if os.path.isfile(candidate):
            return candidate
    return None


def code_citations(root, files):
    """The problems of the pages and sections the code cites."""
    problems = []
    for path in files:
        try:
            with open(path, encoding="utf-8") as f:
                text = f.read()
        except (UnicodeDecodeError, OSError):
            continue
        for m in CITATION.finditer(text):
            line = text.count("\n", 0, m.start()) + 1
            where = os.path.relpath(path, root)
            explicit, name = m.group(1), m.group(2)
            target = (os.path.join(root, explicit) if explicit.startswith("Documentation/")
                      else find_page(root, path, name))
            if not target or not os.path.isfile(target):
                problems.append((where, line, explicit, "no such page"))
                continue
            section = m.group(4)
            if section:
                section = COMMENT_LEADER.sub(" ", section).strip()
                titles = [COMMENT_LEADER.sub(" ", h) for h in headings(target)]
                if not any(t == section or t.startswith(section + " ") or t.startswith(section + ":")
                           for t in titles):
                    problems.append((where, line, '%s, "%s"' % (explicit, section),
                                     "no section of that title in %s" % os.path.relpath(target, root)))
    return problems


def code_files(root):
    for folder in CODE_FOLDERS:
        for base, dirs, names in os.walk(os.path.join(root, folder)):
            dirs[:] = [d for d in dirs if d not in ("__pycache__", "corpus", "Baselines", "Screenshots")]
            for name in names:
                path = os.path.join(base, name)
                # Regular files only: a FIFO or a device in the tree is not read.
                if (name.endswith(CODE_SUFFIXES) and name != "check_links.py"
                        and not name.startswith("test_docs") and os.path.isfile(path)):
                    yield path
    if os.path.isfile(os.path.join(root, "CMakeLists.txt")):
        yield os.path.join(root, "CMakeLists.txt")


def all_pages(root):
    pages = [p for p in PAGES if os.path.isfile(os.path.join(root, p))]
    folder = os.path.join(root, "Documentation")
    if os.path.isdir(folder):
        pages += sorted(os.path.join("Documentation", n) for n in os.listdir(folder)
                        if n.endswith(".md") and os.path.isfile(os.path.join(folder, n)))
    return pages


def check(root, pages=None):
    """Every problem of the tree at root (or of the pages given only)."""
    problems = []
    for page in pages if pages is not None else all_pages(root):
        problems += page_links(root, page)
    if pages is None:
        problems += code_citations(root, sorted(code_files(root)))
    return problems


def main(argv):
    if len(argv) < 2 or not os.path.isdir(argv[1]):
        print("usage: check_links.py ROOT [PAGE...]: ROOT is the project's tree", file=sys.stderr)
        return 2
    root = os.path.abspath(argv[1])
    pages = argv[2:] or None
    missing = [p for p in pages or [] if not os.path.isfile(os.path.join(root, p))]
    if missing:
        print("no such page (a regular file): " + ", ".join(missing), file=sys.stderr)
        return 2
    problems = check(root, pages)
    for page, line, target, why in problems:
        print("%s:%d: %s: %s" % (page, line, target, why))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

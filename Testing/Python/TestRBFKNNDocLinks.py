# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""Every path the documentation cites exists in the tree this test runs on.

Usage: python3 TestRBFKNNDocLinks.py REPOSITORY_ROOT

Reads README.md and Documentation/*.md and checks, outside fenced code blocks:
- every markdown link or image target that is a relative path (resolved from the
  page's folder; an #anchor is ignored);
- every token of an inline code span that looks like a repository path: it contains
  a '/' or ends in one of PATH_SUFFIXES. A token with a '/' is resolved from the
  repository root (or the page's folder); a bare file name must name a file somewhere
  in the tree (git ls-files, or a walk of the tree when git is not there).
Paths under ALLOWED_PREFIXES (what the build, the demo or an installation creates,
and absolute system paths) are not checked. In Architecture.md's table of rooms, each
room a row names (`Run` in the row of `rbfknnSmooth`) must be a header of Filters/
(rbfknnSmoothRun.h). Prints each missing path with its page and line, and exits 1 if
there is one."""
import os
import re
import subprocess
import sys

PATH_SUFFIXES = (".h", ".cxx", ".py", ".sh", ".md", ".txt", ".vtp", ".png")
# Not in the tree on purpose: what the build (build/, build-fuzz/, the consumer's
# consumer/), the demo (results/) or an installation (PREFIX/, and lib/ below a
# prefix) creates; placeholders (DIR/); the folder a fuzzing finding goes into;
# VTK's installed Python package; absolute system paths.
ALLOWED_PREFIXES = (
    "build/",
    "build-",
    "consumer/",
    "results/",
    "PREFIX/",
    "lib/",
    "DIR/",
    "Testing/Fuzz/regressions/",
    "vtkmodules/",
    "/",
    "~/",
)
# Characters a repository path is made of (brace lists such as `a.{h,cxx}` included).
PATH_TOKEN = re.compile(r"^[A-Za-z0-9_.+\-/*{},]+$")
FENCE = re.compile(r"^\s*(```|~~~)")
LINK = re.compile(r"!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
REFERENCE = re.compile(r"^\s*\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+.*)?$", re.MULTILINE)
CODE_SPAN = re.compile(r"(`+)(.+?)\1", re.DOTALL)


def tree_files(root):
    try:
        out = subprocess.run(
            ["git", "-C", root, "ls-files", "--cached", "--others", "--exclude-standard", "-z"],
            check=True, capture_output=True).stdout.decode()
        files = [f for f in out.split("\0") if f]
    except (OSError, subprocess.CalledProcessError):
        files = []
        for folder, dirs, names in os.walk(root):
            dirs[:] = [d for d in dirs if d != ".git" and not d.startswith("build")]
            rel = os.path.relpath(folder, root)
            files += [os.path.normpath(os.path.join(rel, n)) for n in names]
    return [f for f in files if os.path.isfile(os.path.join(root, f))]


def expand_braces(token):
    match = re.search(r"\{([^{}]*)\}", token)
    if not match:
        return [token]
    return [expanded for choice in match.group(1).split(",")
            for expanded in expand_braces(token[:match.start()] + choice + token[match.end():])]


def prose(text):
    """The page without its fenced code blocks (their lines blanked, so that line
    numbers stay)."""
    lines, fenced = [], False
    for line in text.split("\n"):
        if FENCE.match(line):
            fenced = not fenced
            lines.append("")
        else:
            lines.append("" if fenced else line)
    return "\n".join(lines)


def line_of(text, offset):
    return text.count("\n", 0, offset) + 1


def allowed(path):
    return path.startswith(ALLOWED_PREFIXES)


def missing_rooms(root, files):
    """The rooms Architecture.md's table names that are no header of Filters/."""
    page = os.path.join("Documentation", "Architecture.md")
    path = os.path.join(root, page)
    if not os.path.exists(path):
        return [f"{page}: missing"]
    missing = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            cells = [c.strip() for c in line.split("|")]
            if len(cells) < 4 or not re.fullmatch(r"`rbfknn[A-Z][a-z]+`", cells[1]):
                continue
            prefix = cells[1].strip("`")
            for room in re.findall(r"`([A-Z][A-Za-z]+)`", cells[3]):
                if f"Filters/{prefix}{room}.h" not in files:
                    missing.append(f"{page}:{number}: room {prefix}{room}")
    return missing


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    root = os.path.abspath(sys.argv[1])
    files = tree_files(root)
    names = {os.path.basename(f) for f in files}
    pages = ["README.md"] + sorted(
        os.path.join("Documentation", f) for f in os.listdir(os.path.join(root, "Documentation"))
        if f.endswith(".md"))

    def exists(path, page):
        here = os.path.dirname(page)
        return any(os.path.exists(os.path.normpath(os.path.join(root, base, path)))
                   for base in ("", here))

    missing, checked = [], 0
    for page in pages:
        with open(os.path.join(root, page), encoding="utf-8") as f:
            text = prose(f.read())
        # Link targets, resolved from the page's folder.
        targets = [(m.group(1), m.start()) for m in LINK.finditer(text)]
        targets += [(m.group(1), m.start()) for m in REFERENCE.finditer(text)]
        for target, offset in targets:
            if re.match(r"^[a-z][a-z0-9+.\-]*:", target) or target.startswith("#"):
                continue  # a URL, mailto: or an anchor of the page
            path = target.split("#")[0]
            checked += 1
            resolved = os.path.normpath(os.path.join(root, os.path.dirname(page), path))
            if not os.path.exists(resolved):
                missing.append(f"{page}:{line_of(text, offset)}: link {target}")
        # Tokens of inline code spans that look like repository paths.
        for span in CODE_SPAN.finditer(text):
            for token in span.group(2).split():
                token = token.strip("\"'()[],;:").removeprefix("$PWD/").removeprefix("./")
                if not PATH_TOKEN.match(token) or token.startswith("-"):
                    continue
                for path in expand_braces(token):
                    stem = os.path.basename(path.rstrip("/"))
                    if "/" not in path and not (path.endswith(PATH_SUFFIXES) and
                                                not stem.startswith(".")):
                        continue  # neither a path nor a file name (`.vtp` is a suffix)
                    if "*" in path or allowed(path) or not re.search(r"[A-Za-z]", path):
                        continue
                    checked += 1
                    if "/" in path:
                        ok = exists(path, page)
                    else:
                        ok = path in names
                    if not ok:
                        missing.append(f"{page}:{line_of(text, span.start())}: `{path}`")
    missing += missing_rooms(root, set(files))
    for entry in missing:
        print(f"missing: {entry}")
    print(f"{checked} cited paths in {len(pages)} pages, {len(missing)} missing")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())

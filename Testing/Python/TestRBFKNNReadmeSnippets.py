# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""Every ```sh and ```python block of README.md runs as written.

  python3 TestRBFKNNReadmeSnippets.py --source TOP --build BUILD --temp DIR
      [--pvpython PVPYTHON] [--python PYTHON] [--plugin RBFKNN.so]

Each block runs from a fresh folder laid out like the top of a clone after the
README's set-up command (Scripts/run-demo.sh): Data, Examples and Scripts link to the
source tree, build to the build tree, and results/ exists, empty. The environment is
the README's: the build tree's Python package on PYTHONPATH, as `. Scripts/env.sh`
puts it. ```sh blocks run in bash with -e; ```python blocks in pvpython when they use
paraview.simple, else in Debian's python3. Paths of Debian 12's ParaView
(paraview-5.11) are read as the built plugin's, as the README asks on Debian 13.

A block fails when it exits non-zero, prints a VTK error or a Python traceback, or
writes anything outside results/; a ```python block also fails unless the last line
it prints holds numbers, all of them non-zero (a radius, a point count). The blocks in
SKIPPED are not run, and the test says so: they install packages or build a CMake
project, which the set-up and other tests do. A SKIPPED entry that matches no block
fails the test, so the list cannot go stale.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys

# The first line of a block that is not run, and why.
SKIPPED = {
    "./Scripts/run-demo.sh": "the set-up itself: installs packages and builds (Scripts/setup.sh)",
    "cmake -S Examples/Consumer": "builds a CMake project (RBFKNN::ConsumerBuildTree builds and runs it)",
}
# VTK's errors: "ERR|" in its log format, "ERROR: In" without it; and a reader's
# "Could not open", which is only a warning (the old snippet's missing scan.ply).
ERRORS = re.compile(r"^Traceback|\bERR\||\bERROR: In |Could not open", re.M)


def blocks(readme):
    """[(language, text)] of the ```sh and ```python blocks, in order."""
    text = open(readme, encoding="utf-8").read()
    return [(m.group(1), m.group(2)) for m in
            re.finditer(r"^```(sh|python)\n(.*?)^```", text, re.M | re.S)]


def layout(args, top):
    """A clone's top after the set-up: links to the sources and the build, results/."""
    if os.path.exists(top):
        shutil.rmtree(top)
    os.makedirs(os.path.join(top, "results"))
    for name in ("Data", "Examples", "Scripts"):
        os.symlink(os.path.join(args.source, name), os.path.join(top, name))
    os.symlink(args.build, os.path.join(top, "build"))


def outside_results(top):
    """Files a block left in the top folder other than results/ and the links."""
    return sorted(set(os.listdir(top)) - {"results", "Data", "Examples", "Scripts", "build"})


def run_block(args, number, language, code, env):
    """Run one block; returns a list of failures."""
    top = os.path.join(args.temp, f"block{number}")
    layout(args, top)
    # A Python block runs as a user's script file would (beside the top, not in it).
    script = os.path.join(args.temp, f"block{number}.py")
    with open(script, "w", encoding="utf-8") as handle:
        handle.write(code)
    if language == "sh":
        command = ["bash", "-e", "-c", code]
    elif "paraview.simple" in code:
        command = [args.pvpython, script]
    else:
        command = [args.python, script]
    if not command[0]:
        return [f"block {number}: no interpreter for it"]
    done = subprocess.run(command, cwd=top, env=env, capture_output=True, text=True,
                          timeout=600)
    output = done.stdout + done.stderr
    print(f"--- block {number} ({language}), exit {done.returncode}:\n{code}{output}")
    failures = []
    if done.returncode != 0:
        failures.append(f"block {number}: exit {done.returncode}")
    if ERRORS.search(output):
        failures.append(f"block {number}: printed an error")
    stray = outside_results(top)
    if stray:
        failures.append(f"block {number}: wrote {stray} outside results/")
    if language == "python":
        lines = done.stdout.strip().splitlines()
        numbers = re.findall(r"[-+]?\d+\.?\d*(?:[eE][-+]?\d+)?", lines[-1]) if lines else []
        if not numbers or any(float(n) == 0 for n in numbers):
            failures.append(f"block {number}: its last line {lines[-1:]} lacks non-zero numbers")
    return failures


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", required=True)
    parser.add_argument("--build", required=True)
    parser.add_argument("--temp", required=True)
    parser.add_argument("--pvpython", default=shutil.which("pvpython"))
    parser.add_argument("--python", default="/usr/bin/python3")
    parser.add_argument("--plugin", help="the built plugin, whose paraview-X.Y folder the README's paths take")
    args = parser.parse_args()
    args.source, args.build = os.path.abspath(args.source), os.path.abspath(args.build)
    env = dict(os.environ)
    site = [os.path.join(args.build, "lib", d, "site-packages")
            for d in os.listdir(os.path.join(args.build, "lib")) if d.startswith("python3")]
    env["PYTHONPATH"] = os.pathsep.join(site + [p for p in [env.get("PYTHONPATH")] if p])
    # mpirun refuses root unless told; CI runs as root, a user need not.
    env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    folder = None
    if args.plugin:
        folder = re.search(r"paraview-\d+\.\d+", os.path.abspath(args.plugin))
    failures, ran, skipped, matched = [], 0, 0, set()
    for number, (language, code) in enumerate(blocks(os.path.join(args.source, "README.md")), 1):
        first = code.lstrip().splitlines()[0] if code.strip() else ""
        reason = next((why for start, why in SKIPPED.items() if first.startswith(start)), None)
        if reason:
            matched.update(start for start in SKIPPED if first.startswith(start))
            print(f"--- block {number} ({language}) skipped, {reason}: {first}")
            skipped += 1
            continue
        if folder:
            code = code.replace("paraview-5.11", folder.group(0))
        failures += run_block(args, number, language, code, env)
        ran += 1
    for start in set(SKIPPED) - matched:
        failures.append(f"SKIPPED names {start!r}, which no README block starts with")
    for failure in failures:
        print("FAIL:", failure)
    print(f"README blocks: {ran} run, {skipped} skipped")
    print(f"{ran - len({f.split(':')[0] for f in failures if f.startswith('block')})} passed, "
          f"{len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

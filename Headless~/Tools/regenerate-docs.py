#!/usr/bin/env python3
"""Regenerates every picture in Documentation~/images and every example output quoted in the docs.

Run from anywhere:  python3 Headless~/Tools/regenerate-docs.py

1. Builds the CLI once (dotnet build -c Release) and runs the built Touchdown.Cli.dll directly.
2. For each line of Headless~/Tools/doc-pictures.txt (NAME COMMAND ARGS...), writes
   Documentation~/images/NAME.svg (the source the tests compare) and NAME.png (what the docs show).
3. In README.md, CHANGELOG.md and Documentation~/*.md, replaces the fenced block that follows a line
       <!-- example: predict ARGS... -->
   with what that command prints now.
The tests (Cli.Tests, DocPictureTests and DocExampleTests) fail when a committed picture source or example is stale.
"""
import glob
import json
import os
import re
import shlex
import subprocess
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
DLL = os.path.join(ROOT, "Headless~", "Cli", "bin", "Release", "net10.0", "Touchdown.Cli.dll")
MARKER = re.compile(r"^<!-- example: (.+?) -->\s*$")


def cli(args, out=None):
    """Runs the built CLI from the package root; returns its stdout, exits on failure."""
    command = ["dotnet", DLL] + args + (["--out", out] if out else [])
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit("regenerate-docs: failed: " + " ".join(args) + "\n" + done.stderr)
    return done.stdout


def pictures():
    manifest = os.path.join(ROOT, "Headless~", "Tools", "doc-pictures.txt")
    with open(manifest, encoding="utf-8") as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            name, *args = line.split()
            for ext in ("svg", "png"):
                out = "Documentation~/images/" + name + "." + ext
                cli(args, out)
                print("regenerate-docs: " + out)


def examples():
    files = [os.path.join(ROOT, "README.md"), os.path.join(ROOT, "CHANGELOG.md")]
    files += sorted(glob.glob(os.path.join(ROOT, "Documentation~", "*.md")))
    for path in files:
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
        result, i, changed = [], 0, False
        while i < len(lines):
            result.append(lines[i])
            m = MARKER.match(lines[i])
            if m and i + 1 < len(lines) and lines[i + 1].startswith("```"):
                fence = lines[i + 1]
                end = i + 2
                while end < len(lines) and not lines[end].startswith("```"):
                    end += 1
                output = cli(shlex.split(m.group(1))).rstrip("\n")
                try:
                    output = dump(prune(json.loads(output), json.loads("\n".join(lines[i + 2:end]))))
                except ValueError:
                    pass  # the block was not JSON before: quote the whole output
                block = [fence] + output.split("\n") + ["```"]
                changed |= block != lines[i + 1:end + 1]
                result += block
                i = end + 1
                continue
            i += 1
        if changed:
            with open(path, "w", encoding="utf-8") as f:
                f.write("\n".join(result))
            print("regenerate-docs: " + os.path.relpath(path, ROOT))


def prune(now, quoted):
    """The parts of `now` at the places `quoted` has (objects keep the quoted keys, arrays are taken whole)."""
    if isinstance(now, dict) and isinstance(quoted, dict):
        return {k: prune(now[k], quoted[k]) for k in quoted if k in now}
    if isinstance(now, list) and isinstance(quoted, list) and len(now) == len(quoted):
        return [prune(a, b) for a, b in zip(now, quoted)]
    return now


def dump(value, indent=""):
    """JSON with two-space indents and arrays of plain values on one line, as the docs quote it."""
    inner = indent + "  "
    if isinstance(value, dict):
        if not value:
            return "{}"
        items = [inner + json.dumps(k) + ": " + dump(v, inner) for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + indent + "}"
    if isinstance(value, list):
        if all(not isinstance(v, (dict, list)) for v in value):
            return "[" + ", ".join(json.dumps(v) for v in value) + "]"
        return "[\n" + ",\n".join(inner + dump(v, inner) for v in value) + "\n" + indent + "]"
    return json.dumps(value)


def main():
    build = subprocess.run(["dotnet", "build", os.path.join(ROOT, "Headless~", "Cli"), "-c", "Release", "--nologo", "-v", "q"],
                           cwd=ROOT, capture_output=True, text=True)
    if build.returncode != 0:
        sys.exit("regenerate-docs: the CLI did not build\n" + build.stdout + build.stderr)
    pictures()
    examples()


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Creates the missing Unity .meta files of the package (a developer tool; CI only checks).

Unity ignores files in a git-URL or registry package that have no committed .meta, so every file
and folder it imports needs one with a unique GUID. Run this after adding files, review, commit:

    python3 Headless~/Tools/make-metas.py              # create missing metas, report orphans
    python3 Headless~/Tools/make-metas.py PATH...      # create only the metas of these paths
    python3 Headless~/Tools/make-metas.py --check      # only report; exit 1 if anything is wrong

Unity imports every visible entry of the package root and everything visible below it (visible =
not starting with '.' nor ending with '~'), plus everything inside Samples~/<sample>/, which is
copied into Assets with its metas when the sample is imported. Untracked files that git ignores
(pictures drawn by the headless CLI, build output) are skipped: a clone never holds them.
Headless~/Package.Tests checks the same rule independently in C#.

GUIDs are random (uuid4) once, then stable because the .meta is committed.
"""
import os, subprocess, sys, uuid

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

IMPORTERS = {
    ".cs": "MonoImporter:\n  externalObjects: {}\n  serializedVersion: 2\n  defaultReferences: []\n  executionOrder: 0\n  icon: {instanceID: 0}\n",
    ".asmdef": "AssemblyDefinitionImporter:\n  externalObjects: {}\n",
    ".json": "TextScriptImporter:\n  externalObjects: {}\n",
    ".md": "TextScriptImporter:\n  externalObjects: {}\n",
    ".txt": "TextScriptImporter:\n  externalObjects: {}\n",
    ".unity": "DefaultImporter:\n  externalObjects: {}\n",
    ".prefab": "PrefabImporter:\n  externalObjects: {}\n",
    ".asset": "NativeFormatImporter:\n  externalObjects: {}\n  mainObjectFileID: 11400000\n",
    ".mat": "NativeFormatImporter:\n  externalObjects: {}\n  mainObjectFileID: 2100000\n",
}
TAIL = "  userData: \n  assetBundleName: \n  assetBundleVariant: \n"


def skipped(name):
    return name.startswith(".") or name.endswith("~")


def git_ignored():
    """Untracked paths git ignores (folders end with '/'): a clone never holds them, so Unity never imports them."""
    try:
        out = subprocess.run(["git", "ls-files", "-z", "--others", "--ignored", "--exclude-standard", "--directory"],
                             cwd=ROOT, capture_output=True, check=True,
                             env=dict(os.environ, GIT_CEILING_DIRECTORIES=os.path.dirname(ROOT))).stdout
    except (OSError, subprocess.CalledProcessError):
        return set()
    return {p for p in out.decode("utf-8", "replace").split("\0") if p}


IGNORED = None


def ignored(rel):
    global IGNORED
    if IGNORED is None:
        IGNORED = git_ignored()
    rel = rel.replace(os.sep, "/")
    return rel in IGNORED or rel + "/" in IGNORED or any(p.endswith("/") and rel.startswith(p) for p in IGNORED)


def wanted():
    """Yields every path (relative to ROOT) that Unity imports and therefore needs a .meta."""
    roots = []
    for name in sorted(os.listdir(ROOT)):
        if skipped(name) or name.endswith(".meta") or ignored(name):
            continue
        yield name
        if os.path.isdir(os.path.join(ROOT, name)):
            roots.append(name)
    samples = os.path.join(ROOT, "Samples~")
    if os.path.isdir(samples):
        # Samples~ itself is never imported; what is inside is copied into the user's Assets with its metas.
        for s in sorted(os.listdir(samples)):
            if not skipped(s) and os.path.isdir(os.path.join(samples, s)):
                roots.append(os.path.join("Samples~", s))
    for r in roots:
        for dirpath, dirnames, filenames in os.walk(os.path.join(ROOT, r)):
            rel = os.path.relpath(dirpath, ROOT)
            dirnames[:] = sorted(d for d in dirnames if not skipped(d) and not ignored(os.path.join(rel, d)))
            for d in dirnames:
                yield os.path.join(rel, d)
            for f in sorted(filenames):
                if f.endswith(".meta") or skipped(f) or ignored(os.path.join(rel, f)):
                    continue
                yield os.path.join(rel, f)


def existing_metas():
    """Yields every .meta (relative to ROOT) at the root, below a visible root folder, or in Samples~."""
    for name in sorted(os.listdir(ROOT)):
        full = os.path.join(ROOT, name)
        if name.endswith(".meta") and os.path.isfile(full):
            yield name
        elif os.path.isdir(full) and (not skipped(name) or name == "Samples~"):
            for dirpath, _, filenames in os.walk(full):
                for f in sorted(filenames):
                    if f.endswith(".meta"):
                        yield os.path.relpath(os.path.join(dirpath, f), ROOT)


def meta_text(path):
    guid = uuid.uuid4().hex
    if os.path.isdir(os.path.join(ROOT, path)):
        return f"fileFormatVersion: 2\nguid: {guid}\nfolderAsset: yes\nDefaultImporter:\n  externalObjects: {{}}\n{TAIL}"
    if os.path.basename(path) == "package.json" and os.path.dirname(path) == "":
        return f"fileFormatVersion: 2\nguid: {guid}\nPackageManifestImporter:\n  externalObjects: {{}}\n{TAIL}"
    ext = os.path.splitext(path)[1].lower()
    body = IMPORTERS.get(ext, "DefaultImporter:\n  externalObjects: {}\n")
    return f"fileFormatVersion: 2\nguid: {guid}\n{body}{TAIL}"


def main():
    args = sys.argv[1:]
    check = "--check" in args
    only = {os.path.normpath(a) for a in args if a != "--check"}
    wanted_list = list(wanted())
    unknown = only - set(wanted_list)
    for u in sorted(unknown):
        print(f"not imported by Unity (no meta needed): {u}")
    missing = [p for p in wanted_list if not os.path.exists(os.path.join(ROOT, p + ".meta"))]
    if only:
        missing = [p for p in missing if p in only]
    for p in missing:
        if check:
            print(f"missing meta: {p}.meta")
        else:
            with open(os.path.join(ROOT, p + ".meta"), "w", newline="\n") as fh:
                fh.write(meta_text(p))
            print(f"created {p}.meta")
    wanted_set = set(wanted_list)
    problems = []
    for meta in existing_metas():
        if ignored(meta):
            continue
        asset = meta[: -len(".meta")]
        full = os.path.join(ROOT, asset)
        sample_folder = os.path.dirname(asset) == "Samples~" and os.path.isdir(full)
        if asset in wanted_set or sample_folder:
            continue
        if os.path.exists(full):
            problems.append(f"meta for an asset Unity does not import: {meta}")
        else:
            problems.append(f"orphan meta: {meta}")
    for p in problems:
        print(p)
    sys.exit(1 if check and (missing or problems) else 0)


if __name__ == "__main__":
    main()

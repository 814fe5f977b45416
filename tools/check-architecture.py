#!/usr/bin/python3
"""Checks the module map (docs/ARCHITECTURE.md) against the tree.

1. Each module's declared DEPS in CMakeLists.txt (wmrnav_module(...)) equal the wmrnav modules
   its headers (include/wmrnav/<m>/) and sources (src/<m>/) include: nothing used undeclared
   (a module must not lean on a dependency's dependencies), nothing declared unused.
2. OMPL headers (<ompl/...>) appear only in the OMPL-facing modules and applications.
3. No file under src/ is longer than the line limit (a few files being split are allowed for now).

Usage: check-architecture.py [SOURCE_DIR]   (exit 0: all good, 1: findings, one per line)
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[1])
# Library modules allowed to include OMPL, plus the applications under src/ that are no module.
OMPL_ALLOWED = {"ompl", "pipeline", "bench", "cli", "python"}
MAX_LINES = 700
# Being split on another branch (issue 11); the entry goes when the file is under the limit.
TEMPORARILY_LONG = set()
# Files that sit in one module but belong to another until a branch moves them (path -> module).
TEMPORARILY_MISPLACED = {}
SOURCE_SUFFIXES = {".h", ".hpp", ".cpp", ".cc"}

INCLUDE_RE = re.compile(r'^\s*#\s*include\s*[<"](wmrnav/([A-Za-z0-9_]+)/[^>"]*)[>"]', re.M)
OMPL_RE = re.compile(r'^\s*#\s*include\s*<ompl/', re.M)


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def declared_modules(cmake_text):
    modules = {}
    text = re.sub(r"#[^\n]*", "", cmake_text)
    for m in re.finditer(r"wmrnav_module\(\s*([A-Za-z0-9_]+)([^)]*)\)", text):
        words = m.group(2).split()
        deps, section = set(), None
        for w in words:
            if w in ("DEPS", "PUBLIC_LIBS", "PRIVATE_LIBS"):
                section = w
            elif section == "DEPS":
                deps.add(w)
        modules[m.group(1)] = deps
    return modules


def included_modules(text):
    """The modules a file's wmrnav includes belong to (a misplaced header counts as its owner's)."""
    for path, module in INCLUDE_RE.findall(text):
        yield TEMPORARILY_MISPLACED.get("include/" + path, module)


def module_files(module):
    for base in (ROOT / "include" / "wmrnav" / module, ROOT / "src" / module):
        if base.is_dir():
            for f in sorted(base.rglob("*")):
                if f.suffix in SOURCE_SUFFIXES:
                    yield f


def main():
    findings = []
    modules = declared_modules((ROOT / "CMakeLists.txt").read_text())
    if not modules:
        print("no wmrnav_module(...) found in CMakeLists.txt")
        return 1
    for name, deps in sorted(modules.items()):
        used = {}
        files = list(module_files(name))
        if not files:
            findings.append(f"module '{name}' is declared but has no include/wmrnav/{name} or src/{name}")
        for f in files:
            rel = str(f.relative_to(ROOT))
            if TEMPORARILY_MISPLACED.get(rel, name) != name:
                continue
            text = strip_comments(f.read_text(errors="replace"))
            for inc in included_modules(text):
                if inc != name:
                    used.setdefault(inc, str(f.relative_to(ROOT)))
            if OMPL_RE.search(text) and name not in OMPL_ALLOWED:
                findings.append(f"{f.relative_to(ROOT)}: includes an OMPL header; only "
                                f"{', '.join(sorted(OMPL_ALLOWED))} may")
        for inc, where in sorted(used.items()):
            if inc not in modules:
                findings.append(f"{where}: includes wmrnav/{inc}/, which is no declared module")
            elif inc not in deps:
                findings.append(f"module '{name}': {where} includes wmrnav/{inc}/ but '{inc}' is "
                                f"not in its DEPS ({' '.join(sorted(deps)) or 'none'})")
        for d in sorted(deps - set(used)):
            findings.append(f"module '{name}': declares DEPS '{d}' but includes nothing of it")
    for rel, owner in sorted(TEMPORARILY_MISPLACED.items()):
        if (ROOT / rel).exists():
            print(f"note: {rel} is checked as part of '{owner}' until it moves there")
            owner_deps = modules.get(owner, set())
            for inc in included_modules(strip_comments((ROOT / rel).read_text())):
                if inc != owner and inc not in owner_deps:
                    findings.append(f"module '{owner}': {rel} includes wmrnav/{inc}/ but '{inc}' "
                                    f"is not in its DEPS")
    # Code outside the modules: applications and plugins may use everything.
    for f in sorted((ROOT / "include" / "wmrnav").glob("*")):
        if f.is_dir() and f.name not in modules:
            findings.append(f"include/wmrnav/{f.name}/ belongs to no declared module")
    for f in sorted((ROOT / "src").rglob("*")):
        if f.suffix not in SOURCE_SUFFIXES:
            continue
        rel = str(f.relative_to(ROOT))
        top = f.relative_to(ROOT / "src").parts[0]
        if top not in modules and top not in OMPL_ALLOWED:
            findings.append(f"{rel}: src/{top}/ is neither a declared module nor an application")
        n = len(f.read_text(errors="replace").splitlines())
        if n > MAX_LINES:
            if rel in TEMPORARILY_LONG:
                print(f"note: {rel} has {n} lines (> {MAX_LINES}), temporarily allowed")
            else:
                findings.append(f"{rel}: {n} lines, more than {MAX_LINES}: split it by job")
    for f in findings:
        print(f)
    if not findings:
        print(f"architecture: {len(modules)} modules, declared DEPS match the includes; OMPL only "
              f"in {', '.join(sorted(OMPL_ALLOWED))}; src/ files <= {MAX_LINES} lines")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())

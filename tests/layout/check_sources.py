#!/usr/bin/env python3
"""What every source of the tree must not do, checked by reading it.

- No program hands text to a shell: no system(), popen(), exec of "sh -c" or wordexp() in
  any C or C++ source (programs start others from argv arrays: catsim/client/process.hpp);
  the one script catsim writes for a scheduler quotes every word with catsim::shellQuote.
- Every Catch2 test name reaches ctest whole: catch_discover_tests cuts a name at ';'
  (a CMake list), and the part that is left matches no test, which then "passes" unrun.
"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1])
problems = []
skip = {"build", "node_modules", ".git"}


def sources():
    for p in root.rglob("*"):
        if p.suffix in (".cpp", ".hpp", ".h", ".c", ".cc") and not skip & set(p.relative_to(root).parts):
            yield p


shell = re.compile(r'\b(system|popen|wordexp)\s*\(|"(/bin/)?(ba)?sh"\s*,\s*"-c"|\bexecl[p]?\s*\(\s*"(/bin/)?(ba)?sh"')
# a TEST_CASE's name: the string literals right after "TEST_CASE(", concatenated
test_case = re.compile(r'\bTEST_CASE\s*\(\s*((?:"(?:[^"\\]|\\.)*"\s*)+)')
for f in sources():
    text = f.read_text(errors="replace")
    for m in shell.finditer(text):
        line = text.count("\n", 0, m.start()) + 1
        problems.append(f"{f.relative_to(root)}:{line}: hands text to a shell ({m.group(0).strip()}); use an argv array")
    for m in test_case.finditer(text):
        name = "".join(re.findall(r'"((?:[^"\\]|\\.)*)"', m.group(1)))
        if ";" in name:
            line = text.count("\n", 0, m.start()) + 1
            problems.append(f"{f.relative_to(root)}:{line}: test name has ';', so ctest runs no test under it: {name}")

for p in problems:
    print(p)
print(f"sources: {len(problems)} problems")
sys.exit(1 if problems else 0)

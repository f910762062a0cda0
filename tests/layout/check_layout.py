#!/usr/bin/env python3
"""The tree tells the architecture (CONTRIBUTING.md, "Layout"); this keeps it so.

- core/ names no plugin;
- plugins include only the SDK (<catsim/...> headers of sdk/) and files of their own
  folder: nothing of core/ or tools/; SDK examples (third-party programs) also the
  installed client face (<catsim/client/...>: external controllers, tools of their own)
  and the embedding face (<catsim/host.hpp>: a run inside a program);
- tools include the SDK, the libraries beside it and the client face
  (<catsim/client/...>), and files of their own folder: nothing else of core/;
- SDK headers include no iceoryx, Bullet or Boost header;
- every plugin folder has its manifest, README and CMakeLists.txt.
"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1])
problems = []
include = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)
sdk_headers = {p.relative_to(root / "sdk" / "include").as_posix() for p in (root / "sdk" / "include").rglob("*.h*")}
# the libraries beside the SDK: every sdk/<lib>/include (bag, plot, world, road, scene, ros2, python, ...)
for inc in sorted((root / "sdk").glob("*/include")):
    sdk_headers |= {p.relative_to(inc).as_posix() for p in inc.rglob("*.h*")}
client_headers = {p.relative_to(root / "core" / "client" / "include").as_posix()
                  for p in (root / "core" / "client" / "include").rglob("*.h*")}
embed_headers = {p.relative_to(root / "core" / "embed" / "include").as_posix()
                 for p in (root / "core" / "embed" / "include").rglob("*.h*")}


def sources(folder):
    return [p for p in folder.rglob("*") if p.suffix in (".cpp", ".hpp", ".h", ".c")]


def check_includes(folder, allowed_catsim, what):
    for f in sources(folder):
        for kind, name in include.findall(f.read_text()):
            if kind == '"':
                target = (f.parent / name).resolve()
                if not str(target).startswith(str(folder.resolve()) + "/") or not target.exists():
                    problems.append(f"{f.relative_to(root)}: includes \"{name}\", outside its folder ({what})")
            elif name.startswith("catsim/") and name not in allowed_catsim:
                problems.append(f"{f.relative_to(root)}: includes <{name}>, which is not {what}")


plugins = [p for p in (root / "plugins").iterdir() if (p / "manifest.yaml").exists()]
for p in plugins:
    for need in ("manifest.yaml", "README.md", "CMakeLists.txt"):
        if not (p / need).exists():
            problems.append(f"plugins/{p.name}: has no {need}")
    check_includes(p, sdk_headers, "the SDK")
for ex in (root / "sdk" / "examples").iterdir():
    if ex.is_dir():
        check_includes(ex, sdk_headers | client_headers | embed_headers, "the SDK, the client or the embedding face")
for tool in (root / "tools").iterdir():
    if tool.is_dir():
        check_includes(tool, sdk_headers | client_headers, "the SDK or the client face")

names = [p.name for p in plugins]
for f in sources(root / "core"):
    text = f.read_text()
    for n in names:
        if re.search(r"\b" + re.escape(n) + r"\b", text):
            problems.append(f"{f.relative_to(root)}: names the plugin {n} (core knows no plugin by name)")

# core knows no plugin's protocol either: no topic a manifest declares, no scenario key or
# option a plugin serves, is a string literal of core/ (comments may name them as examples)
import yaml  # Debian's python3-yaml

words = set()
for p in plugins:
    m = yaml.safe_load((p / "manifest.yaml").read_text())
    for side in ("publishes", "subscribes"):
        for t in m.get(side) or []:
            words.add(t["topic"])
    if m.get("scenario_key"):
        words.add(m["scenario_key"])
    if m.get("option"):
        words.add(m["option"]["flag"])
words -= {"/clock"}  # the host's own (a plugin may subscribe to it)
comment = re.compile(r'//[^\n]*|/\*.*?\*/', re.S)
literal = re.compile(r'"((?:[^"\\\n]|\\.)*)"')
for f in sources(root / "core"):
    text = comment.sub("", f.read_text())
    for lit in literal.findall(text):
        if lit in words:
            problems.append(f"{f.relative_to(root)}: the string \"{lit}\" is a plugin's topic, key or option "
                            "(core knows no plugin's protocol: it belongs in the SDK or the plugin)")

for f in sources(root / "sdk" / "include"):
    for kind, name in include.findall(f.read_text()):
        if name.startswith(("iceoryx", "iox", "bullet", "Bullet", "bt", "boost/")):
            problems.append(f"{f.relative_to(root)}: a public SDK header includes <{name}>")

for p in problems:
    print(p)
print(f"layout: {len(problems)} problems in {len(plugins)} plugins, {sum(1 for t in (root / 'tools').iterdir() if t.is_dir())} tools")
sys.exit(1 if problems else 0)

#!/usr/bin/env python3
"""The build tree's programs, libraries, plugins and Python extension find their libraries where
they were built, never in the directory they are run from:

- no RUNPATH of theirs has an empty entry (the loader reads one as the working directory);
- catsim-host, run from a directory that holds a bogus file for every library it and its
  plugins need, still runs the kinematic ring (and `import catsim` works from there).

    /usr/bin/python3 tests/layout/check_runpath.py BUILD_DIR SOURCE_DIR
"""
import os
import pathlib
import re
import subprocess
import sys
import tempfile


def runpath(f):
    r = subprocess.run(["readelf", "-d", str(f)], capture_output=True, text=True)
    if r.returncode != 0:
        return None  # not an ELF file
    m = re.search(r"\((?:RUNPATH|RPATH)\)\s+Library r(?:un)?path: \[(.*)\]", r.stdout)
    return m.group(1) if m else ""


def needed(f):
    r = subprocess.run(["readelf", "-d", str(f)], capture_output=True, text=True)
    return re.findall(r"\(NEEDED\)\s+Shared library: \[(.*)\]", r.stdout)


def main():
    build, source = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()
    files = sorted(build.glob("bin/catsim-*")) + sorted(build.glob("lib/*.so")) + \
        sorted(build.glob("plugins/*/*.so")) + sorted(build.glob("python/catsim/*.so"))
    bad = []
    sonames = set()
    for f in files:
        rp = runpath(f)
        if rp is None:
            continue
        sonames.update(needed(f))
        if rp and "" in rp.split(":"):
            bad.append(f"{f.relative_to(build)}: RUNPATH [{rp}] has an empty entry (the working directory)")
    if len(files) < 10:
        bad.append(f"only {len(files)} files found under {build}: not a build tree?")
    with tempfile.TemporaryDirectory() as tmp:
        d = pathlib.Path(tmp)
        for so in sonames:  # what the loader would take, were it to look here
            (d / so).write_text("not a library\n")
        r = subprocess.run([str(build / "bin" / "catsim-host"), str(source / "configs" / "ring_road.yaml"),
                            "vehicle_model:=kinematic", "step:=0.1", "outputs:=false", "duration:=1", "--quiet",
                            "--no-broker"], cwd=d, capture_output=True, text=True, timeout=120)
        if r.returncode != 0:
            bad.append(f"catsim-host run from a folder of bogus libraries failed: {r.stderr.strip()[-300:]}")
        env = dict(os.environ, PYTHONPATH=str(build / "python"))
        r = subprocess.run(["/usr/bin/python3", "-c", "import catsim"], cwd=d, capture_output=True, text=True,
                           env=env, timeout=120)
        if r.returncode != 0:
            bad.append(f"import catsim from a folder of bogus libraries failed: {r.stderr.strip()[-300:]}")
    for b in bad:
        print(b)
    print(f"check_runpath: {len(files)} files, {len(sonames)} libraries they need: "
          f"{'ok' if not bad else str(len(bad)) + ' problem(s)'}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

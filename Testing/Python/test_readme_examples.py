# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Runs the README's documented examples as a new user would (the shell lines of its
"Examples" section and its Python snippet), with build/ and out/ pointing at this
build and a scratch folder, and checks that each succeeds and writes its files."""

import os
import re
import subprocess
import sys
import tempfile

from hvtest import check, finish

src = os.environ["HYBRIDVOLUME_SOURCE_DIR"]
build = os.environ["HYBRIDVOLUME_BINARY_DIR"]
out = tempfile.mkdtemp(prefix="hv_readme_")
readme = open(os.path.join(src, "README.md")).read()
section = readme[readme.index("### Examples"):]
blocks = re.findall(r"```(\w+)\n(.*?)```", section, re.S)
shell = [b for lang, b in blocks if lang == "sh"][0]
python = [b for lang, b in blocks if lang == "python"][0]


def localize(text):
    return text.replace("build/", build.rstrip("/") + "/").replace("out/", out + "/")


for line in [l for l in shell.splitlines() if l.strip()]:
    cmd = localize(line)
    p = subprocess.run(cmd, shell=True, cwd=src, capture_output=True, text=True)
    outputs = [localize(w) for w in line.split() if w.startswith("out/")]
    missing = [o for o in outputs if not os.path.isfile(o) or os.path.getsize(o) == 0]
    check(p.returncode == 0 and not missing,
          "README example runs and writes %s: %s%s" % (", ".join(os.path.basename(o) for o in outputs), line[:70],
                                                       (" | " + p.stderr.strip()[-300:]) if p.returncode else ""))

env = dict(os.environ, PYTHONPATH=open(os.path.join(build, "python_dir.txt")).read().strip())
code = localize(python) + "\nassert rgba.shape == (256, 256, 4) and rgba[..., 3].max() > 0.1, rgba.shape\n"
p = subprocess.run(["/usr/bin/python3", "-c", code], cwd=src, env=env, capture_output=True, text=True)
check(p.returncode == 0, "README Python snippet runs and renders %s" % p.stderr.strip()[-300:])
finish()

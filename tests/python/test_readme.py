"""The README's importer section as users read it: every Python snippet runs as printed (from the
repository root, against the packaged FMU), and the glibc requirement it states is the binary's."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import helideck_fmu as h

SECTION = "## Running the FMU in importers"


def section() -> str:
    text = (h.REPO / "README.md").read_text()
    assert SECTION in text, f"README has no section {SECTION!r}"
    body = text.split(SECTION, 1)[1]
    return body.split("\n## ", 1)[0]


def snippets() -> list[str]:
    return re.findall(r"```python\n(.*?)```", section(), flags=re.S)


def test_readme_has_one_snippet_per_importer():
    found = snippets()
    joined = "\n".join(found)
    for module in ("fmpy", "libcosimpy", "ecospy"):
        assert f"from {module}" in joined, f"no {module} snippet in the README"
    assert len(found) == 4


@pytest.mark.parametrize("index, importer", [(0, "fmpy"), (1, "fmpy"), (2, "libcosimpy"), (3, "ecospy")])
def test_readme_snippet_runs(fmu_path, index, importer, tmp_path):
    code = snippets()[index]
    assert f"from {importer}" in code
    # the snippets name the FMU by its repository path; HELIDECK_FMU may point elsewhere
    code = code.replace('"target/fmu/helideck.fmu"', repr(fmu_path))
    script = tmp_path / f"snippet_{importer}.py"
    script.write_text(code)
    run = subprocess.run([sys.executable, str(script)], cwd=h.REPO, capture_output=True, text=True,
                         timeout=300, stdin=subprocess.DEVNULL, env=dict(os.environ))
    assert run.returncode == 0, f"README {importer} snippet failed:\n{run.stdout}\n{run.stderr}"
    assert run.stdout.strip(), f"README {importer} snippet printed nothing"
    if importer == "fmpy" and index == 0:
        m = re.search(r"slides from ([\d.]+) deg, a wheel lifts from ([\d.]+) deg", run.stdout)
        assert m and float(m.group(1)) < float(m.group(2)), run.stdout
    if importer == "fmpy" and index == 1:
        # 20 deg is past the wet deck's slide roll (about 11.9 deg): the dynamic mode slides it
        m = re.search(r"slid ([\d.]+) m, still sliding: (True|False)", run.stdout)
        assert m and float(m.group(1)) > 0.1, run.stdout
    if importer == "libcosimpy":
        loads = [float(x) for x in re.search(r"\[([\d., ]+)\]", run.stdout).group(1).split(",")]
        assert loads[0] > loads[1] > 0 and abs(sum(loads) - h.WEIGHT_N) < 0.1 * h.WEIGHT_N, run.stdout
        assert "sliding: True" in run.stdout, "20 deg is past the worn-deck slide roll (about 19.3 deg)"


def test_readme_states_the_binarys_glibc_requirement(unzipdir):
    m = re.search(r"glibc >= (\d+)\.(\d+)", section())
    assert m, "README importer section states no `glibc >= X.Y` requirement"
    stated = (int(m.group(1)), int(m.group(2)))
    objdump = shutil.which("objdump")
    assert objdump, "objdump (binutils) not found"
    so = str(Path(unzipdir, "binaries", "linux64", "helideck.so"))
    text = subprocess.run([objdump, "-T", so], capture_output=True, text=True, check=True).stdout
    needed = max(tuple(int(x) for x in v.split(".")) for v in re.findall(r"GLIBC_(\d+(?:\.\d+)+)", text))
    assert needed[:2] == stated, f"the binary needs GLIBC_{'.'.join(map(str, needed))}; README says {stated}"

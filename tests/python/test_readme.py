"""The importer snippets as users read them: every Python snippet of the README's one-minute examples and
of docs/FMU.md's importer section runs as printed (from the repository root, against the packaged FMU),
and the glibc requirement both state is the binary's."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import helideck_fmu as h

#: Where the snippets live: (file, section heading), each section up to the next `## ` heading.
README = ("README.md", "## One minute per importer")
FMU_MD = ("docs/FMU.md", "## Running the FMU in importers")
FMI3 = ("README.md", "## FMI 3.0: the instant it slides")


def section(where: tuple[str, str]) -> str:
    path, heading = where
    text = (h.REPO / path).read_text()
    assert f"\n{heading}\n" in text, f"{path} has no section {heading!r}"
    body = text.split(f"\n{heading}\n", 1)[1]
    return body.split("\n## ", 1)[0]


def snippets(where: tuple[str, str]) -> list[str]:
    return re.findall(r"```python\n(.*?)```", section(where), flags=re.S)


def test_readme_has_one_snippet_per_importer_and_docs_the_dynamic_mode_call_by_call():
    found = snippets(README)
    assert len(found) == 3
    for code, module in zip(found, ("fmpy", "libcosimpy", "ecospy")):
        assert f"from {module}" in code, "the README's snippets are fmpy, libcosimpy, ecospy in that order"
    (dynamic,) = snippets(FMU_MD)
    assert "from fmpy.fmi2 import FMU2Slave" in dynamic and "model.mode" in dynamic


def test_the_fmi3_snippet_returns_early_at_the_slide_onset(fmu_path, tmp_path):
    """The README's FMI 3.0 example as printed: fmpy with early return on the 1 deg/s ramp prints an onset
    off the 0.1-s grid, where tests/python/test_fmi3_events.py's FMI 2.0 fine run puts it (11.9034 s)."""
    (code,) = snippets(FMI3)
    assert "early_return_allowed=True" in code and "helideck-fmi3.fmu" in code
    script = tmp_path / "snippet_fmi3.py"
    script.write_text(code)
    run = subprocess.run([sys.executable, str(script)], cwd=h.REPO, capture_output=True, text=True,
                         timeout=300, stdin=subprocess.DEVNULL, env=dict(os.environ))
    assert run.returncode == 0, f"README FMI 3.0 snippet failed:\n{run.stdout}\n{run.stderr}"
    m = re.search(r"slides from t = ([\d.]+) s \(([\d.]+) s into its 0.1-s step\)", run.stdout)
    assert m, run.stdout
    onset, into = float(m.group(1)), float(m.group(2))
    assert 11.85 < onset < 11.95 and 1e-6 < into < 0.1 - 1e-6, run.stdout


@pytest.mark.parametrize("where, index, importer", [
    (README, 0, "fmpy"), (FMU_MD, 0, "fmpy"), (README, 1, "libcosimpy"), (README, 2, "ecospy"),
], ids=["readme-fmpy", "fmu_md-fmpy-dynamic", "readme-libcosimpy", "readme-ecospy"])
def test_snippet_runs(fmu_path, where, index, importer, tmp_path):
    code = snippets(where)[index]
    assert f"from {importer}" in code
    # the snippets name the FMU by its repository path; HELIDECK_FMU may point elsewhere
    code = code.replace('"target/fmu/helideck.fmu"', repr(fmu_path))
    script = tmp_path / f"snippet_{importer}.py"
    script.write_text(code)
    run = subprocess.run([sys.executable, str(script)], cwd=h.REPO, capture_output=True, text=True,
                         timeout=300, stdin=subprocess.DEVNULL, env=dict(os.environ))
    assert run.returncode == 0, f"{where[0]} {importer} snippet failed:\n{run.stdout}\n{run.stderr}"
    assert run.stdout.strip(), f"{where[0]} {importer} snippet printed nothing"
    if where == README and importer == "fmpy":
        m = re.search(r"slides from ([\d.]+) deg, a wheel lifts from ([\d.]+) deg", run.stdout)
        assert m and float(m.group(1)) < float(m.group(2)), run.stdout
    if where == FMU_MD and importer == "fmpy":
        # 20 deg is past the wet deck's slide roll (about 11.9 deg): the dynamic mode slides it
        m = re.search(r"slid ([\d.]+) m, still sliding: (True|False)", run.stdout)
        assert m and float(m.group(1)) > 0.1, run.stdout
    if importer == "libcosimpy":
        loads = [float(x) for x in re.search(r"\[([\d., ]+)\]", run.stdout).group(1).split(",")]
        assert loads[0] > loads[1] > 0 and abs(sum(loads) - h.WEIGHT_N) < 0.1 * h.WEIGHT_N, run.stdout
        assert "sliding: True" in run.stdout, "20 deg is past the worn-deck slide roll (about 19.3 deg)"


@pytest.mark.parametrize("where", [README, FMU_MD], ids=["readme", "fmu_md"])
def test_the_stated_glibc_requirement_is_the_binarys(unzipdir, where):
    m = re.search(r"glibc >= (\d+)\.(\d+)", section(where))
    assert m, f"{where[0]} {where[1]!r} states no `glibc >= X.Y` requirement"
    stated = (int(m.group(1)), int(m.group(2)))
    objdump = shutil.which("objdump")
    assert objdump, "objdump (binutils) not found"
    so = str(Path(unzipdir, "binaries", "linux64", "helideck.so"))
    text = subprocess.run([objdump, "-T", so], capture_output=True, text=True, check=True).stdout
    needed = max(tuple(int(x) for x in v.split(".")) for v in re.findall(r"GLIBC_(\d+(?:\.\d+)+)", text))
    assert needed[:2] == stated, f"the binary needs GLIBC_{'.'.join(map(str, needed))}; {where[0]} says {stated}"

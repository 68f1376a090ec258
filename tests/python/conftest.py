"""pytest set-up for the importer tests: locates the packaged FMU and the release binary.

Nothing here skips: a missing artefact fails every test that needs it, with the command that builds it.
"""

from __future__ import annotations

import functools

import pytest

import helideck_fmu as h


@pytest.fixture(scope="session")
def fmu_path() -> str:
    """target/fmu/helideck.fmu (or $HELIDECK_FMU); fails the test when it is missing."""
    h.require_artefacts()
    return str(h.FMU_PATH)


@pytest.fixture(scope="session")
def model_description(fmu_path):
    from fmpy import read_model_description

    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def variables(model_description):
    """name -> fmpy ModelVariable."""
    return {v.name: v for v in model_description.modelVariables}


@pytest.fixture(scope="session")
def unzipdir(fmu_path, tmp_path_factory):
    """The FMU extracted once per session (fmpy's FMU2Slave loads from a folder)."""
    from fmpy import extract

    return extract(fmu_path, unzipdir=str(tmp_path_factory.mktemp("helideck_fmu")))


@pytest.fixture(scope="session")
def oracle(fmu_path):
    """`helideck thresholds --json --side both` for a condition, cached (the command is the reference)."""
    return functools.lru_cache(maxsize=None)(h.thresholds)


@pytest.fixture
def slave(model_description, unzipdir, request):
    """A factory of initialized (or, with init=False, just instantiated) instances, all freed afterwards."""
    from slave import Slave

    made = []

    def make(init=True, **start):
        s = Slave(model_description, unzipdir, instance_name=f"{request.node.name}-{len(made)}", **start)
        made.append(s)
        return s.initialize() if init else s

    yield make
    for s in made:
        s.free()

# The Python package's tests (run by ctest as python_*: tests/CMakeLists.txt, with
# PYTHONPATH=<build>/python and the source tree as the working directory).
import os
import pathlib

import pytest

SOURCE = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture
def source_dir():
    return SOURCE


@pytest.fixture(autouse=True)
def _in_source_dir(monkeypatch):
    monkeypatch.chdir(SOURCE)
    yield

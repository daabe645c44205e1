"""Every test runs in its own temporary directory: run_problem writes Dymos' solution
recording (dymos_solution.db) and plots into the working directory, as Dymos does."""

import pytest


@pytest.fixture(autouse=True)
def _in_tmp_path(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)

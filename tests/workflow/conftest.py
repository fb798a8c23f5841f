"""Shared by the workflow tests: one forced dry run of the default target (several tests read its job list)."""

import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def forced_dry_run() -> str:
    """stdout of ``snakemake -n --forceall`` of the default target in the repository (every job, with its
    rule, wildcards, priority and group)."""
    out = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--forceall", "--nolock"], cwd=REPO,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-3000:]
    return out.stdout

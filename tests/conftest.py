"""Shared fixtures: the CLI runner and a helper to write spec files."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from typer.testing import CliRunner

ROOT = Path(__file__).resolve().parent.parent
MODELS = ROOT / "models"


@pytest.fixture
def run():
    """Run the modelgen CLI in-process; returns the click Result (exit_code, stdout, stderr)."""
    from modelgen.cli import app

    runner = CliRunner()

    def invoke(*args: str):
        return runner.invoke(app, list(args), catch_exceptions=False)

    return invoke


@pytest.fixture
def write_spec(tmp_path):
    """Write text (or bytes) to a spec file in tmp_path and return its path as a string."""

    def write(text: str | bytes, name: str = "spec.yaml") -> str:
        path = tmp_path / name
        if isinstance(text, bytes):
            path.write_bytes(text)
        else:
            path.write_text(text, encoding="utf-8")
        return os.fspath(path)

    return write


def model_path(name: str) -> str:
    return os.fspath(MODELS / f"{name}.yaml")

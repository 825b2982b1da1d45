"""Shared fixtures: the armtraj program (run by an argument vector, never a shell) and the source tree."""
import json
import os
import subprocess
from pathlib import Path

import pytest

CLI = os.environ.get("ARMTRAJ_CLI", "armtraj")
SOURCE = Path(os.environ.get("ARMTRAJ_SOURCE_DIR", Path(__file__).resolve().parents[2]))


def run_cli(args, cwd):
    """Runs `armtraj args...` in cwd; returns (exit code, stdout, stderr)."""
    env = dict(os.environ, HOME=str(cwd))
    p = subprocess.run([CLI, *args], cwd=cwd, capture_output=True, text=True, env=env, timeout=600)
    return p.returncode, p.stdout, p.stderr


def without(j, keys=("runtime_ms", "files")):
    """The JSON value without the wall-clock and file-list fields."""
    if isinstance(j, dict):
        return {k: without(v, keys) for k, v in j.items() if k not in keys}
    if isinstance(j, list):
        return [without(v, keys) for v in j]
    return j


@pytest.fixture
def cli(tmp_path):
    return lambda *args: run_cli(list(args), tmp_path)


@pytest.fixture
def paper_task_text():
    return (SOURCE / "examples" / "paper_task.yaml").read_text(encoding="utf-8")


def load_json(path):
    return json.loads(Path(path).read_text(encoding="utf-8"))

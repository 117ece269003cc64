"""The command line in-process, as the tests call it."""

from __future__ import annotations

from typer.testing import CliRunner

from kmfbench.cli import app

runner = CliRunner()


def cli(*args):
    """``kmfbench ARGS`` -> (exit code, stdout, stderr)."""
    res = runner.invoke(app, [str(a) for a in args])
    return res.exit_code, res.stdout, res.stderr

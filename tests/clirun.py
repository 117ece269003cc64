"""The command line in-process, as the tests call it."""

from __future__ import annotations

from typer.testing import CliRunner

from kmfbench.cli import app

runner = CliRunner()


def cli(*args):
    """``kmfbench ARGS`` -> (exit code, stdout, stderr)."""
    res = runner.invoke(app, [str(a) for a in args])
    return res.exit_code, res.stdout, res.stderr


def loaded_after(code: str, prefixes: tuple[str, ...]) -> list[str]:
    """The modules whose names start with one of ``prefixes`` that running ``code`` in a fresh
    Python leaves imported."""
    import ast
    import subprocess
    import sys

    probe = f"{code}\nimport sys\nprint(sorted(m for m in sys.modules if m.startswith({prefixes!r})))\n"
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    return ast.literal_eval(out.stdout.strip().splitlines()[-1])

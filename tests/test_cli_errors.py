"""Bad command lines (an option's bad value, an unknown option or command, a missing argument)
give what every other bad input gives: one line ``error: <field>: <message>`` on stderr and
exit code 2, never click's boxed usage error or a traceback; in-process as the tests call the
app and through the console script's entry point."""

import os
import subprocess
import sys

import pytest

from .clirun import cli

STUDY = "studies/paper-dof-sweep.yaml"
BOX = set("╭╮╰╯│─┌┐└┘")


def _one_error_line(code, out, err, field):
    assert code == 2, (out, err)
    assert out == "", out
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert not BOX & set(err) and "Traceback" not in err and "Usage:" not in err, err
    assert lines[0].startswith(f"error: {field}: " if field else "error: "), err
    return lines[0]


@pytest.mark.parametrize("args, field, words", [
    (("run", STUDY, "--workers", "0"), "--workers", "greater than or equal to 1"),
    (("run", STUDY, "--workers", "-3", "--resume"), "--workers", "greater than or equal to 1"),
    (("run", STUDY, "--workers", "abc"), "--workers", "integer"),
    (("run", STUDY, "--workers", "1.5"), "--workers", "integer"),
    (("run", STUDY, "--wokers", "2"), "--wokers", "no such option (did you mean '--workers'?)"),
    (("run", STUDY, "--workers"), "--workers", "requires an argument"),
    (("run", STUDY, "--resume=yes"), "--resume", "does not take a value"),
    (("run",), "STUDY", "missing argument"),
    (("run", STUDY, "extra"), None, "unexpected extra argument"),
    (("robots", "fk", "kmf9", "--joints", "0", "--payload", "abc"), "--payload", "number"),
    (("robots", "fk", "kmf9", "--joints", "0", "--bogus"), "--bogus", "no such option"),
    (("robots", "fk", "kmf9"), "--joints", "missing option"),
    (("robots", "show", "panda", "--bogus"), "--bogus", "no such option"),
    (("robots", "show"), "NAME", "missing argument"),
    (("robots", "from-dh", "table.dh.yaml"), "--out", "missing option"),
    (("compare", "a"), "DIR_B", "missing argument"),
    (("check-controller", "kmf", "--params"), "--params", "requires an argument"),
    (("--bogus",), "--bogus", "no such option"),
    (("robots", "--bogus"), "--bogus", "no such option"),
    (("nosuch",), None, "no such command 'nosuch'"),
    (("robots", "shw"), None, "no such command 'shw' (did you mean 'show'?)"),
])
def test_a_bad_command_line_gives_one_line_naming_the_option_and_exit_2(args, field, words):
    line = _one_error_line(*cli(*args), field)
    assert words in line, line


def test_the_console_script_gives_the_same_line():
    """Outside the test runner (click's standalone mode, a real stderr): the same one line."""
    for args, field in ((("run", STUDY, "--workers", "0"), "--workers"), (("run", STUDY, "--bogus"), "--bogus"),
                        (("robots", "fk", "panda", "--joints", "0", "--gravity", "g"), "--gravity")):
        res = subprocess.run([sys.executable, "-m", "kmfbench.cli", *args], capture_output=True, text=True,
                             env={**os.environ, "COLUMNS": "60"}, timeout=120)
        _one_error_line(res.returncode, res.stdout, res.stderr, field)


def test_a_bare_group_still_shows_its_help():
    for args in ((), ("robots",)):
        code, out, err = cli(*args)
        assert code == 2 and "Usage" in out + err and "error:" not in out + err

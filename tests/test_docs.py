"""The README and docs/*.md: every relative link points to a file that exists, and every
``kmfbench ...`` command shown in a ```bash block names a real command (it parses with
``--help`` appended)."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest
import typer
from typer.testing import CliRunner

from kmfbench.cli import app

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
runner = CliRunner()

_FENCE = re.compile(r"^```([^\n`]*)\n(.*?)^```", re.S | re.M)
_LINK = re.compile(r"!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
_HTML = re.compile(r"""<(?:a|img)\b[^>]*?\b(?:href|src)\s*=\s*["']([^"']+)["']""", re.I)
_INLINE_CODE = re.compile(r"`[^`\n]*`")


def _relative_links(page: Path) -> list[str]:
    """The link targets of a page, outside code, that are neither URLs nor anchors alone."""
    text = _INLINE_CODE.sub("", _FENCE.sub("", page.read_text()))
    targets = _LINK.findall(text) + _HTML.findall(text)
    return [t for t in targets if not re.match(r"^[a-z][a-z0-9+.-]*:", t, re.I) and not t.startswith("#")]


def _bash_commands(page: Path) -> list[str]:
    """Each ``kmfbench ...`` command in the page's ```bash blocks (continuation lines joined,
    a line split at ``&&``, ``||``, ``;`` and ``|``, leading ``VAR=value`` assignments dropped)."""
    found = []
    for lang, body in _FENCE.findall(page.read_text()):
        if lang.strip() not in ("bash", "sh", "shell", "console"):
            continue
        for line in body.replace("\\\n", " ").splitlines():
            line = line.split(" #")[0].strip().removeprefix("$ ")
            if not line or line.startswith("#"):
                continue
            for part in re.split(r"&&|\|\||;|\|", line):
                words = part.split()
                while words and re.match(r"^[A-Za-z_][A-Za-z0-9_]*=", words[0]):
                    words = words[1:]
                if words and words[0] == "kmfbench":
                    found.append(" ".join(words))
    return found


def _command_path(command: str) -> list[str]:
    """``kmfbench robots fk panda --joints ...`` -> ``["robots", "fk"]``: the words that name
    (sub)commands; asserts that they end at a command, not at a group."""
    node = typer.main.get_command(app)
    path = []
    for word in shlex.split(command)[1:]:
        commands = getattr(node, "commands", None)
        if not commands or word not in commands:
            break
        node = commands[word]
        path.append(word)
    assert path and not getattr(node, "commands", None), f"'{command}' names no kmfbench command"
    return path


LINKS = [(page, target) for page in PAGES for target in _relative_links(page)]
COMMANDS = sorted({(page.name, c) for page in PAGES for c in _bash_commands(page)})


def test_the_pages_exist_and_link_and_show_commands():
    assert (ROOT / "README.md").is_file() and len(PAGES) > 1
    assert LINKS and COMMANDS  # the parsers below found something to check


def _anchors(page: Path) -> set[str]:
    """The anchors of a markdown page's headings, as GitHub makes them."""
    text = _FENCE.sub("", page.read_text())
    return {re.sub(r"[^\w\- ]", "", h.strip().lower()).replace(" ", "-")
            for h in re.findall(r"^#{1,6} +(.+?) *#*$", text, re.M)}


@pytest.mark.parametrize(("page", "target"), LINKS, ids=[f"{p.name}:{t}" for p, t in LINKS])
def test_a_relative_link_points_to_a_file(page, target):
    file, _, anchor = target.partition("#")
    path = (page.parent / file).resolve()
    assert path.is_file(), f"{page.relative_to(ROOT)}: the link '{target}' points to no file"
    if anchor and path.suffix == ".md":
        assert anchor in _anchors(path), f"{page.relative_to(ROOT)}: '{target}': no such heading"


@pytest.mark.parametrize(("page", "command"), COMMANDS, ids=[f"{p}:{c}" for p, c in COMMANDS])
def test_a_shown_command_parses(page, command):
    path = _command_path(command)
    res = runner.invoke(app, [*path, "--help"])
    assert res.exit_code == 0, f"{page}: `{command}`: kmfbench {' '.join(path)} --help: {res.output}"


@pytest.mark.parametrize("robot_name, points", [("panda", ["link_4", "tool"]), ("tdcr3", ["seg_1", "seg_3"])])
def test_the_models_jacobian_rows_are_as_documented(robot_name, points):
    """docs/controllers.md: ``ctx.model.jacobian()`` is (B, n, 6, m), rows (v, omega) of each
    point's frame origin in the base frame, so that ``J @ dq`` is ``dq.twist(before, after)``
    for a small ``dq``, the row order of ``stacked_error``."""
    import torch

    from kmfbench import dq as dqm
    from kmfbench import episode
    from kmfbench.controllers.dls import stacked_error
    from kmfbench.robots import registry
    from kmfbench.worlds.kinematic import KinematicWorld

    assert "**position first**" in (ROOT / "docs" / "controllers.md").read_text()
    robot = registry.load(robot_name)
    g = torch.Generator().manual_seed(0)
    q0 = robot.clamp(0.4 * torch.rand(2, robot.n_joints, generator=g, dtype=torch.float64) - 0.2)
    ep = episode.Episodes(robot=robot, points=points, q0=q0, targets=robot.fk(q0, points), seeds=[0, 1], budget=5,
                          limits=False)
    world = KinematicWorld(ep)
    model = world.model()
    J = model.jacobian()
    assert tuple(J.shape) == (2, len(points), 6, robot.n_joints)
    step = 1e-6 * (torch.rand(2, robot.n_joints, generator=g, dtype=torch.float64) - 0.5)
    before = model.poses()
    world.actuate(step, torch.ones(2, dtype=torch.bool))
    after = model.poses()
    moved = dqm.twist(before, after)  # (B, n, 6)
    predicted = torch.einsum("bnrm,bm->bnr", J, step)
    assert torch.allclose(predicted, moved, atol=1e-11, rtol=0)
    # and stacked_error's rows are the same, point by point: toward a target a small twist away
    e = stacked_error(before, after, step=10.0)
    assert torch.allclose(e, moved.flatten(1), atol=1e-12, rtol=0)

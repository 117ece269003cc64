"""The package's layout (docs/architecture.md): each part imports only the parts below it, the
controllers never the robots or the worlds (the seal), no import cycle, small modules."""

from __future__ import annotations

import ast
from pathlib import Path

import kmfbench

ROOT = Path(kmfbench.__file__).parent

#: the parts, lowest first: a part may import its own modules and the parts of lower layers
LAYERS = [
    {"errors"},  # the one exception every part raises
    {"inputs", "contract", "seeding"},  # reading files, the files a run writes, the seeded streams
    {"dq"},  # dual-quaternion algebra
    {"lbfgs"},  # batched L-BFGS
    {"dqreg"},  # the paper's regression
    {"robots", "controllers"},  # the robots' kinematics; the controllers (which know no robot)
    {"worlds"},  # the plants, their nuisances and physics
    {"episode"},  # the runner: a world and a controller, through the seal
    {"sealed"},  # a controller in a child process
    {"checks"},  # kmfbench check-controller
    {"studies"},  # plans, runs, tunes
    {"gym"},  # gymnasium environments of a study's episodes
    {"rl"},  # reinforcement-learning baselines: Stable-Baselines3 policies trained on them
    {"report"},  # reports from a run's files
    {"cli", "kmfbench"},  # the command line and the package's facade
]
LAYER = {part: i for i, layer in enumerate(LAYERS) for part in layer}
#: imports across a layer that the seal allows: the worlds hand the references a model that
#: speaks the controllers' interface (kmfbench.controllers.base.Model)
ALLOWED = {("worlds", "kmfbench.controllers.base")}
MAX_LINES = 400


def modules() -> dict[str, Path]:
    out = {}
    for f in sorted(ROOT.rglob("*.py")):
        parts = f.relative_to(ROOT.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        out[name] = f
    return out


def imports(path: Path, known: dict[str, Path]) -> set[str]:
    """Every kmfbench module that ``path`` imports, anywhere in it (a function's or a type
    checker's imports too): ``from a import b`` names ``a.b`` where that is a module."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names if a.name.split(".")[0] == "kmfbench"}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module \
                and node.module.split(".")[0] == "kmfbench":
            for a in node.names:
                sub = f"{node.module}.{a.name}"
                out.add(sub if sub in known else node.module)
    return out


def part(module: str) -> str:
    bits = module.split(".")
    return bits[1] if len(bits) > 1 else "kmfbench"


def test_every_part_imports_only_the_parts_below_it():
    known = modules()
    assert set(LAYER) >= {part(m) for m in known}, "a new part: place it in LAYERS and docs/architecture.md"
    upward = []
    for name, path in known.items():
        for target in imports(path, known):
            a, b = part(name), part(target)
            if a == b or (a, target) in ALLOWED:
                continue
            if LAYER[b] >= LAYER[a]:
                upward.append(f"{name} imports {target}")
    assert not upward, upward


def test_the_controllers_know_no_robot_world_or_runner():
    known = modules()
    bad = [f"{name} imports {t}" for name, path in known.items() if part(name) == "controllers"
           for t in imports(path, known) if part(t) in {"robots", "worlds", "episode", "studies"}]
    assert not bad, bad


def test_no_import_cycle_between_modules():
    known = modules()
    graph = {name: {t for t in imports(path, known) if t in known and t != name} for name, path in known.items()}
    state: dict[str, int] = {}
    cycles = []

    def visit(node, stack):
        state[node] = 1
        for nxt in sorted(graph[node]):
            if state.get(nxt) == 1:
                cycles.append(stack[stack.index(nxt):] + [nxt])
            elif nxt not in state:
                visit(nxt, stack + [nxt])
        state[node] = 2

    for name in sorted(graph):
        if name not in state:
            visit(name, [name])
    assert not cycles, cycles


def test_every_module_is_small():
    big = {name: n for name, path in modules().items() if (n := len(path.read_text().splitlines())) > MAX_LINES}
    assert not big, big


def test_validate_and_the_robot_listing_import_no_torch():
    """`kmfbench validate` of every bundled study, `robots list` and `--help` stay instant: they
    import neither torch nor the kinematics or physics libraries (checked in a fresh interpreter,
    since another test may have imported torch into this one)."""
    import subprocess
    import sys

    code = (
        "import sys\n"
        "from typer.testing import CliRunner\n"
        "from kmfbench.cli import app\n"
        "from kmfbench.inputs import BUNDLED_STUDIES\n"
        "studies = sorted(p.stem for p in BUNDLED_STUDIES.glob('*.yaml'))\n"
        "runs = [['--help'], ['robots', 'list']] + [['validate', s] for s in studies]\n"
        "for args in runs:\n"
        "    r = CliRunner().invoke(app, args)\n"
        "    assert r.exit_code == 0, (args, r.output)\n"
        "heavy = sorted(m for m in ('torch', 'pytorch_kinematics', 'mujoco') if m in sys.modules)\n"
        "print(len(runs), ','.join(heavy))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert int(out[0]) > 10 and out[1:] == [], out

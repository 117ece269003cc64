"""Controllers from users' packages: the README's example, written into a temporary
folder, runs in a study by ``module:Class`` and passes ``check-controller``; a
batch-dependent one fails it; parameters are checked like a preset's."""

import pickle
from importlib import metadata
from pathlib import Path

import pandas as pd
import pytest
import torch
import yaml
from typer.testing import CliRunner

from kmfbench import controllers
from kmfbench.cli import app
from kmfbench.studies.plan import plan

README = Path(__file__).resolve().parents[1] / "README.md"
runner = CliRunner()

BATCHY = '''
from fd_example import FiniteDifference


class Batchy(FiniteDifference):
    """Moves further when it has company: its result depends on the batch."""

    needs_model = True  # so check-controller leaves out the sealed run (its own tests: tests/test_seal.py)

    def act(self, obs, active):
        cmd, phase = super().act(obs, active)
        return cmd * (1.0 if obs.shape[0] == 1 else 1.7), phase
'''


@pytest.fixture
def user_folder(tmp_path, monkeypatch):
    code = README.read_text().split("```python\n# fd_example.py\n")[1].split("```")[0]
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "fd_example.py").write_text(code)
    (folder / "batchy.py").write_text(BATCHY)
    monkeypatch.syspath_prepend(str(folder))
    return folder


def study(tmp_path, name="fd_example:FiniteDifference", params=None):
    path = tmp_path / "study.yaml"
    spec = {"name": name, **({"params": params} if params is not None else {})}
    path.write_text(yaml.safe_dump({
        "name": "mine", "seed": 0, "robots": ["kmf9"], "controllers": [spec, {"name": "broyden"}],
        "tasks": [{"name": "reach", "control_points": ["link_9"], "enabled": {"last": 3},
                   "targets": {"config": [0, 0, 0, 0, 0, 0, 0.3, 0.2, -0.2]}}],
        "seeds": 2, "budget": 40}))
    return path


def test_the_readme_example_runs_in_a_study_by_module_and_class(user_folder, tmp_path):
    path = study(tmp_path, params={"probe": 0.01})
    out = tmp_path / "out"
    res = runner.invoke(app, ["run", str(path), "--out", str(out)])
    assert res.exit_code == 0, res.output
    r = pd.read_csv(out / "results.csv")
    mine = r[r["controller"] == "fd_example:FiniteDifference"]
    assert len(mine) == 2 and mine["success"].all()
    assert (mine["discovery_steps"] == 3).all()  # one probe per actuator
    resolved = yaml.safe_load((out / "study.yaml").read_text())["controllers"][0]["params"]
    assert resolved == {"probe": 0.01, "step": 0.15, "damping": 0.1, "max_action": 0.2}
    assert "fd_example:FiniteDifference" in (out / "report.md").read_text()


def test_the_regenerate_line_names_what_the_run_needed(user_folder, tmp_path, monkeypatch):
    """A robot from KMFBENCH_ROBOTS and a controller's module from PYTHONPATH: provenance
    records both and the report's "Regenerate the run" line sets them."""
    import json
    import shutil

    reg = tmp_path / "reg"
    reg.mkdir()
    shutil.copy(Path(__file__).resolve().parents[1] / "robots" / "planar2.urdf", reg / "myarm.urdf")
    monkeypatch.setenv("KMFBENCH_ROBOTS", str(reg))
    monkeypatch.setenv("PYTHONPATH", str(user_folder))
    # a module of its own (another test's fd_example may be imported from another folder)
    (user_folder / "fd_regen.py").write_text((user_folder / "fd_example.py").read_text())
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump({
        "name": "mine", "seed": 0, "robots": ["myarm"], "controllers": [{"name": "fd_regen:FiniteDifference"}],
        "tasks": [{"name": "reach", "targets": {"config": [0.3, -0.2]}}], "seeds": 1, "budget": 20}))
    out = tmp_path / "out"
    res = runner.invoke(app, ["run", str(path), "--out", str(out)])
    assert res.exit_code == 0, res.output
    env = json.loads((out / "meta.json").read_text())["environment"]
    assert env == {"KMFBENCH_ROBOTS": str(reg.resolve()), "PYTHONPATH": str(user_folder.resolve())}
    line = next(ln for ln in (out / "report.md").read_text().splitlines() if ln.startswith("Regenerate the run"))
    assert f"`KMFBENCH_ROBOTS={reg.resolve()} PYTHONPATH={user_folder.resolve()} kmfbench run " in line, line
    # without them, nothing is added
    monkeypatch.delenv("PYTHONPATH")
    res = runner.invoke(app, ["run", str(study(tmp_path, name="oracle-servo")), "--out", str(tmp_path / "plain")])
    assert res.exit_code == 0, res.output
    assert json.loads((tmp_path / "plain" / "meta.json").read_text())["environment"] == {}
    assert "Regenerate the run: `kmfbench run " in (tmp_path / "plain" / "report.md").read_text()


def test_a_cell_carries_the_validated_parameters_and_pickles(user_folder, tmp_path):
    p = plan(study(tmp_path, params={"probe": 0.01}))
    cell = pickle.loads(pickle.dumps(p.cells[0]))
    assert cell.params.probe == 0.01 and type(cell.params).__name__ == "FDParams"
    assert type(cell.make_controller()).__name__ == "FiniteDifference"
    assert p.params[0].probe == 0.01 and p.params[1] == controllers.params_for("broyden")


@pytest.mark.slow  # every check, the sealed one in a fresh interpreter; check-controller's lines, quicker: below
def test_the_readme_example_passes_check_controller(user_folder):
    res = runner.invoke(app, ["check-controller", "fd_example:FiniteDifference"])
    assert res.exit_code == 0, res.output
    lines = res.output.splitlines()
    for check in ("batch invariance", "joint limits", "determinism", "phases", "sealed"):
        assert any(line.startswith(f"PASS  {check}:") for line in lines), res.output
    assert "5 of 5 checks passed" in res.output


def test_a_batch_dependent_controller_fails_check_controller(user_folder):
    res = runner.invoke(app, ["check-controller", "batchy:Batchy"])
    assert res.exit_code == 1, res.output
    assert any(line.startswith("FAIL  batch invariance: episode") for line in res.output.splitlines()), res.output
    assert "PASS  determinism" in res.output and "PASS  sealed: declares needs_model" in res.output
    assert "4 of 5 checks passed; failed: batch invariance" in res.output


@pytest.mark.parametrize("params, field, message", [
    ({"prob": 0.01}, "controllers[0].params",
     "unknown parameter 'prob' of fd_example:FiniteDifference (did you mean 'probe'?)"),
    ({"probe": -1}, "controllers[0].params.probe", "greater than 0"),
])
def test_a_user_controllers_parameters_are_checked_like_a_presets(user_folder, tmp_path, params, field, message):
    path = study(tmp_path, params=params)
    res = runner.invoke(app, ["validate", str(path)])
    assert res.exit_code == 2
    line = res.output.strip()
    assert len(line.splitlines()) == 1 and "Traceback" not in line
    assert line.startswith(f"error: {path}: {field}: ") and message in line, line


@pytest.mark.parametrize("name, message", [
    ("no_such_module:Thing", "cannot import 'no_such_module' for controller 'no_such_module:Thing' "
                             "(ModuleNotFoundError"),
    ("fd_example:FiniteDiference", "module 'fd_example' has no 'FiniteDiference' (did you mean 'FiniteDifference'?)"),
    ("fd_example:FDParams", "'fd_example:FDParams' is not a kmfbench Controller subclass"),
    ("fdexample", "unknown controller 'fdexample'"),
])
def test_a_wrong_controller_name_is_one_line_naming_the_field(user_folder, tmp_path, name, message):
    path = study(tmp_path, name=name)
    res = runner.invoke(app, ["validate", str(path)])
    assert res.exit_code == 2
    assert res.output.strip().startswith(f"error: {path}: controllers[0].name: ") and message in res.output
    res = runner.invoke(app, ["check-controller", name])
    assert res.exit_code == 2 and message in res.output and len(res.output.strip().splitlines()) == 1


def test_check_controller_parameters_name_the_option(user_folder):
    res = runner.invoke(app, ["check-controller", "fd_example:FiniteDifference", "--params", "{probe: 0}"])
    assert res.exit_code == 2
    assert res.output.startswith("error: fd_example:FiniteDifference: --params.probe: ")


def test_a_controller_by_entry_point(user_folder, tmp_path, monkeypatch):
    ep = metadata.EntryPoint(name="fd", value="fd_example:FiniteDifference", group=controllers.ENTRY_POINTS)
    monkeypatch.setattr(controllers, "entry_points", lambda: {"fd": ep})
    p = plan(study(tmp_path, name="fd", params={"damping": 0.2}))
    assert type(p.cells[0].make_controller()).__name__ == "FiniteDifference" and p.cells[0].params.damping == 0.2
    assert p.cells[0].label == "fd"
    path = study(tmp_path, name="fd", params={"dampng": 0.2})
    res = runner.invoke(app, ["validate", str(path)])
    assert res.exit_code == 2 and "unknown parameter 'dampng' of fd (did you mean 'damping'?)" in res.output


@pytest.mark.parametrize("bad, words", [
    (lambda obs, m: (torch.zeros(obs.shape[0], m + 1, dtype=obs.dtype), torch.full((obs.shape[0],), 2)),
     "actions as a torch.float64 tensor of shape (2, 3), expected a floating-point tensor of shape (B, m) = (2, 2)"),
    (lambda obs, m: (torch.zeros(obs.shape[0], m, dtype=torch.long), torch.full((obs.shape[0],), 2)),
     "actions as a torch.int64 tensor"),
    (lambda obs, m: (torch.zeros(obs.shape[0], m, dtype=obs.dtype), torch.full((obs.shape[0],), 2.0)),
     "phases as a torch.float32 tensor of shape (2,), expected an integer tensor"),
    (lambda obs, m: (torch.full((obs.shape[0], m), float("nan"), dtype=obs.dtype), torch.full((obs.shape[0],), 2)),
     "non-finite actions for 2 active episode(s)"),
    (lambda obs, m: (torch.zeros(obs.shape[0], m, dtype=obs.dtype), torch.full((obs.shape[0],), 7)),
     "phase 7, not one of discovery=0, explore=1, control=2"),
    (lambda obs, m: torch.zeros(obs.shape[0], m, dtype=obs.dtype), "returned Tensor, expected (actions, phases)"),
])
def test_a_controller_that_returns_the_wrong_shape_or_dtype_is_named(bad, words):
    from kmfbench import episode
    from kmfbench.controllers.base import Context, Controller
    from kmfbench.controllers.base import Params as NoParams
    from kmfbench.episode import ControllerError
    from kmfbench.robots import registry

    class Wrong(Controller):
        Params = NoParams

        def reset(self, obs, targets, ctx: Context):
            self.m = ctx.n_actuators

        def act(self, obs, active):
            return bad(obs, self.m)

        def observe(self, obs, applied, active):
            pass

    robot = registry.load("planar2")
    q0 = torch.zeros(2, 2, dtype=torch.float64)
    ep = episode.Episodes(robot=robot, points=[robot.end_link], q0=q0,
                          targets=robot.fk(q0 + 0.5, [robot.end_link]), seeds=[0, 1], budget=5)
    with pytest.raises(ControllerError) as info:
        episode.run(ep, Wrong())
    assert str(info.value).startswith("Wrong.act returned ") and words in str(info.value), str(info.value)

"""The public Python API: ``import kmfbench`` is light, and its functions do what the CLI does."""

import subprocess
import sys

import torch

import kmfbench


def test_import_kmfbench_loads_no_robot_world_or_kinematics_module():
    code = ("import sys, kmfbench; bad = [m for m in sys.modules if m.split('.')[0] in "
            "('torch', 'pytorch_kinematics', 'mujoco') or m.startswith(('kmfbench.robots', 'kmfbench.worlds'))]; "
            "print(bad)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_the_api_runs_episodes_and_validates_studies():
    from kmfbench.robots import registry

    robot = registry.load("planar2")
    q = torch.tensor([[0.9, -0.7], [0.3, 0.4]], dtype=torch.float64)
    ep = kmfbench.Episodes(robot=robot, points=["link_2"], q0=torch.zeros(2, 2, dtype=torch.float64),
                           targets=robot.fk(q, ["link_2"]), seeds=[1, 2], budget=40)
    res = kmfbench.run_episodes(ep, kmfbench.make_controller("kmf", {"fit": {"lbfgs_iters": 3}}))
    assert res.success.all() and (res.steps < 40).all()
    plan = kmfbench.load_study("paper-dof-sweep")
    assert plan.study.name == "paper-dof-sweep" and len(plan.cells) > 0

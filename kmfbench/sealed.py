"""Running a controller sealed: in a child process that cannot import a robot, a world or a
kinematics library, driven over a pipe with only what the seal allows.

:class:`SealedController` stands in for a controller in the episode runner. Its child
process refuses the modules of :data:`SEALED` (a finder at the head of ``sys.meta_path``,
installed before the controller's module is imported) and receives, per episode batch,
what :class:`~kmfbench.controllers.base.Context` holds (its actuators, points, budget and
its own streams; S where the controller asks for it, as the simulator then hands it over)
and at each step the observed poses, the commands as executed and which episodes go on.
A controller that reaches for a model fails with the reason in one line. It is slower
than running in process (each step crosses the pipe twice): for audits, with
``sealed: true`` on a study's controller, and for ``kmfbench check-controller``.
Model-based controllers (``needs_model``) are handed their model by design and cannot run
sealed.
"""

from __future__ import annotations

import importlib.abc
import os
import pickle
import subprocess
import sys
from typing import Any

import torch

from kmfbench.controllers.base import Context, Controller, Params
from kmfbench.errors import KmfbenchError

Tensor = torch.Tensor

#: what a sealed controller cannot import: the robots and their files, the worlds, the
#: runner that holds the plant, and the kinematics and physics libraries
SEALED = ("kmfbench.robots", "kmfbench.worlds", "kmfbench.episode", "kmfbench.studies", "kmfbench.checks",
          "kmfbench.cli", "pytorch_kinematics", "yourdfpy", "mujoco", "urdf_parser_py", "pinocchio")


def sealed_name(name: str) -> bool:
    return any(name == m or name.startswith(m + ".") for m in SEALED)


class _Seal(importlib.abc.MetaPathFinder):
    def find_spec(self, fullname, path, target=None):
        if sealed_name(fullname):
            raise ImportError(f"{fullname} is sealed off from controllers (it holds the robot or its model)")
        return None


def _send(f, msg: Any) -> None:
    pickle.dump(msg, f, protocol=pickle.HIGHEST_PROTOCOL)
    f.flush()


def _child() -> None:
    """The child's loop: ``python -c 'from kmfbench.sealed import _child; _child()' RFD WFD``."""
    sys.meta_path.insert(0, _Seal())
    leaked = sorted(m for m in sys.modules if sealed_name(m))
    rfd, wfd = int(sys.argv[1]), int(sys.argv[2])
    with os.fdopen(rfd, "rb") as r, os.fdopen(wfd, "wb") as w:
        ctrl = None
        while True:
            try:
                msg = pickle.load(r)
            except EOFError:
                return
            try:
                kind = msg[0]
                if kind == "close":
                    return
                if kind == "make":
                    if leaked:
                        raise ImportError(f"{', '.join(leaked)} imported before the seal")
                    from kmfbench import controllers

                    ctrl = controllers.make(msg[1], msg[2])
                    if ctrl.needs_model:
                        raise KmfbenchError(f"controller '{msg[1]}' needs the model: it cannot run sealed")
                    _send(w, ("ok", ctrl.wants_structure))
                elif kind == "reset":
                    ctrl.reset(msg[1], msg[2], Context(**msg[3]))
                    _send(w, ("ok",))
                elif kind == "act":
                    cmd, phase = ctrl.act(msg[1], msg[2])
                    _send(w, ("ok", cmd, phase))
                elif kind == "observe":
                    ctrl.observe(msg[1], msg[2], msg[3])
                    _send(w, ("ok",))
            except Exception as e:  # the controller's own error, to the parent in one line
                _send(w, ("error", f"{type(e).__name__}: {e}".splitlines()[0]))


class SealedController(Controller):
    """The controller ``name`` with parameter ``overrides``, run in a sealed child process."""

    Params = Params

    def __init__(self, name: str, overrides: dict[str, Any] | None = None):
        self.name = name
        parent_r, child_w = os.pipe()
        child_r, parent_w = os.pipe()
        env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in sys.path if p)}
        self._proc = subprocess.Popen([sys.executable, "-c", "from kmfbench.sealed import _child; _child()",
                                       str(child_r), str(child_w)], pass_fds=(child_r, child_w), env=env)
        os.close(child_r)
        os.close(child_w)
        self._w, self._r = os.fdopen(parent_w, "wb"), os.fdopen(parent_r, "rb")
        self._wants = self._call("make", name, overrides or {})[0]

    def _call(self, *msg: Any) -> tuple:
        try:
            _send(self._w, msg)
            reply = pickle.load(self._r)
        except (EOFError, BrokenPipeError):
            raise KmfbenchError(f"the sealed controller '{self.name}' ended (exit code {self._proc.poll()})") from None
        if reply[0] == "error":
            raise KmfbenchError(f"sealed controller '{self.name}': {reply[1]}")
        return reply[1:]

    @property
    def wants_structure(self) -> bool:
        return self._wants

    def reset(self, obs: Tensor, targets: Tensor, ctx: Context) -> None:
        fields = {"n_actuators": ctx.n_actuators, "n_points": ctx.n_points, "budget": ctx.budget,
                  "streams": list(ctx.streams), "structure": ctx.structure}
        self._call("reset", obs.cpu(), targets.cpu(), fields)

    def act(self, obs: Tensor, active: Tensor) -> tuple[Tensor, Tensor]:
        cmd, phase = self._call("act", obs.cpu(), active.cpu())
        return cmd.to(obs.device), phase

    def observe(self, obs: Tensor, applied: Tensor, active: Tensor) -> None:
        self._call("observe", obs.cpu(), applied.cpu(), active.cpu())

    def close(self) -> None:
        if self._proc.poll() is None:
            try:
                _send(self._w, ("close",))
            except BrokenPipeError:
                pass
            self._proc.wait(timeout=10)
        self._w.close()
        self._r.close()

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

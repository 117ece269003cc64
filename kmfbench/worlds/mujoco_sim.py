"""A URDF arm in MuJoCo under gravity, on position servos, commanded quasi-statically.

:class:`ArmSim` simulates B episodes of one arm. Each episode has its own ``MjData``; a
command sets the servos' setpoints of the active episodes and steps each of them until
every joint speed is below ``settle_speed`` (or ``max_settle_time`` has passed), and
returns the joint positions where the arm came to rest: with gravity, a soft servo holds
the arm a little below its setpoint (the sag grows with the payload), as a real arm
under a joint-space position controller does.

**The model.** The MJCF is generated from the URDF (parsed by
:mod:`kmfbench.robots.urdf`): a body per link, placed by its joint's origin, a hinge or
slide joint per movable joint with its limits (a joint without limits is unlimited), a
``<position>`` actuator (``kp``, ``kv``) per independent joint, and a mimic joint as a
MuJoCo ``<equality><joint>`` constraint ``q = offset + multiplier * q_leader`` (soft, as
every MuJoCo constraint; it has no actuator). Gravity is ``-gravity`` along z of the root
link's frame (the world). No geometry, no contacts.

**Masses** are the MJCF's (:mod:`kmfbench.worlds.mjcf`).

**Defaults, and what they give.** ``kp = 2000`` N m/rad, ``kv = kp / 10``, no joint
damping or friction, ``armature = 0.1`` kg m^2, ``dt = 2`` ms with the ``implicitfast``
integrator (servo damping implicit), ``settle_speed = 1e-3`` rad/s checked every 10
substeps, ``max_settle_time = 2`` s. What they give on the Panda (its sag, substeps and
time per command) is measured in docs/worlds.md (the physics world's defaults).

**Determinism.** An episode's result depends on its own history only: its own
``MjData``, and the ``MjModel`` of its payload (one compiled model per distinct payload
value, shared read-only); the number of substeps is decided from its own state (a
settle check every ``check_every`` substeps). So an episode gives bit-identical results
alone and in any batch, in any order, with any number of threads.
"""

from __future__ import annotations

import copy
import math
import threading
import time
from collections import OrderedDict
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from kmfbench import inputs
from kmfbench.errors import KmfbenchError
from kmfbench.robots.model import Robot
from kmfbench.worlds.mjcf import (
    PAYLOAD_BODY,
    PhysicsFile,
    _Spec,
    checked_joint_names,
    checked_link,
    physics_file_for,
    physics_of,
)
from kmfbench.worlds.physics_settings import STRICT, PhysicsSettings, settings_from  # noqa: F401 (re-exported)

_BAD = np.array([int(w) for w in (mujoco.mjtWarning.mjWARN_BADQPOS, mujoco.mjtWarning.mjWARN_BADQVEL,
                                  mujoco.mjtWarning.mjWARN_BADQACC)])
#: what each of those warnings says, for an episode's end reason
_BAD_TEXT = {int(mujoco.mjtWarning.mjWARN_BADQPOS): "NaN, Inf or huge value in the positions (QPOS)",
             int(mujoco.mjtWarning.mjWARN_BADQVEL): "NaN, Inf or huge value in the velocities (QVEL)",
             int(mujoco.mjtWarning.mjWARN_BADQACC): "NaN, Inf or huge value in the accelerations (QACC)"}


def _quiet_warnings() -> None:
    """MuJoCo's warnings go to the episodes' end reasons (each episode's MjData counts them),
    not to the console: a handler that drops the printed text, unless the user set one."""
    if mujoco.get_mju_user_warning() is None:
        mujoco.set_mju_user_warning(lambda text: None)


# ------------------------------------------------------------------ the simulation

class ArmSim:
    """B episodes of one URDF arm in MuJoCo, commanded by joint setpoints, settling at rest.

    ``ArmSim(urdf, joint_names=None, settings=None, *, end_link=None, physics_file=None,
    threads=1, model_cache=256)``: ``urdf`` a URDF file or a loaded :class:`Robot`;
    ``joint_names`` the robot's independent movable joints in the caller's order
    (default: :attr:`Robot.joint_names`, the file's order; every one of them, each once);
    ``settings`` a :class:`PhysicsSettings` or a mapping;
    ``end_link`` where the payload sits (default: the robot's end link); ``physics_file``
    a ``physics.yaml`` (default: ``NAME.physics.yaml`` beside the URDF where it exists;
    ``False``: none); ``threads`` episodes stepped in parallel (MuJoCo releases the GIL);
    ``model_cache`` how many compiled models (one per distinct payload) to keep (about
    15 kB each for the Panda, 140 kB for snake50; a model dropped is compiled again,
    identically, when needed: 2 ms for the Panda, 9 ms for snake50).

    Arrays are numpy float64: joint vectors (B, M) in rad (m for prismatic joints), in the
    order of ``joint_names``. Attributes after :meth:`reset`: ``last_steps`` (B,) the
    substeps of each episode's last command (or of its reset), ``total_steps`` (B,) since
    the reset, ``settled`` (B,) whether the last command came to rest before
    ``max_settle_time``, ``diverged`` (B,), ``payload`` (B,) kg.
    """

    def __init__(self, urdf: str | Path | Robot, joint_names: list[str] | None = None,
                 settings: PhysicsSettings | dict[str, Any] | None = None, *,
                 end_link: str | None = None, physics_file: str | Path | bool | None = None,
                 threads: int = 1, model_cache: int = 256):
        self.settings = settings_from(settings)
        self.robot = urdf if isinstance(urdf, Robot) else Robot(urdf)
        self.joint_names = joint_names = checked_joint_names(self.robot, joint_names)
        self.end_link = checked_link(self.robot, end_link or self.robot.end_link, "end_link")
        self.physics_path, physics = physics_of(self.robot, physics_file)
        self._physics = physics
        self._use_spec(self.robot)
        self._cache_size = max(1, int(model_cache))
        self._lock = threading.Lock()
        self.model = self._model_for(self.settings.payload)
        m = self.model
        self._qadr = np.array([m.jnt_qposadr[m.joint(n).id] for n in joint_names])
        self._mimic = [(m.jnt_qposadr[m.joint(n).id], self.robot.joint_names.index(leader), k, c)
                       for n, (leader, k, c) in self.robot.mimics.items()]
        self._leader_pos = [joint_names.index(self.robot.joint_names[i]) for _, i, _, _ in self._mimic]
        self.n_joints = len(joint_names)
        self.threads = int(threads)
        self._pool = ThreadPoolExecutor(self.threads) if self.threads > 1 else None
        self._data: list[mujoco.MjData] = []
        self.payload = np.zeros(0)
        self.diverged = np.zeros(0, bool)
        self.why: list[str | None] = []  #: per episode, why its simulation diverged (None: it did not)
        self.settled = np.zeros(0, bool)
        self.last_steps = np.zeros(0, np.int64)
        self.total_steps = np.zeros(0, np.int64)
        self._comp: np.ndarray | None = None

    def compensate(self, factors) -> None:
        """Gravity compensation from now on (``None``: none): each episode's servos add, while
        they settle a command, the torques that hold the arm against gravity at its setpoints
        with each moving body's mass times ``factors`` (B, len(:attr:`compensated_bodies`))
        (1: the true masses; the payload is not known to it)."""
        self._comp = None if factors is None else np.asarray(factors, dtype=float)

    @property
    def compensated_bodies(self) -> list[str]:
        """The moving bodies with mass (not the payload), in the model's order."""
        if self._comp_names is None:
            m = self._model_for(0.0)
            self._comp_names = [m.body(i).name for i in range(1, m.nbody)
                                if m.body_mass[i] > 0 and m.body(i).name != PAYLOAD_BODY]
        return self._comp_names

    def gravity_torques(self, setpoint: np.ndarray, factors: np.ndarray) -> np.ndarray:
        """(nv,) the joint torques that hold the arm at ``setpoint`` (M,) against gravity with
        the bodies' masses scaled by ``factors``: ``-sum_b factor_b m_b J_b^T g`` (``J_b`` the
        Jacobian of body b's centre of mass)."""
        m = self._model_for(0.0)
        d = mujoco.MjData(m)
        self._full_qpos(d, setpoint)
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        tau, jacp = np.zeros(m.nv), np.zeros((3, m.nv))
        for k, name in enumerate(self.compensated_bodies):
            bid = m.body(name).id
            mujoco.mj_jacBodyCom(m, d, jacp, None, bid)
            tau -= factors[k] * m.body_mass[bid] * (jacp.T @ m.opt.gravity)
        return tau

    # ------------------------------------------------------------ models

    def _use_spec(self, robot: Robot) -> None:
        """The MJCF of ``robot`` (this arm's joints, settings and physics file) from now on."""
        self._spec = spec = _Spec(robot, self.joint_names, self.end_link, self.settings, self._physics,
                                  None if self.physics_path is None else str(self.physics_path))
        self.mass_source: dict[str, str] = spec.mass_source
        self.rod_default_links: list[str] = [n for n, v in self.mass_source.items() if v == "rod"]
        self.min_mass_links: list[str] = list(spec.min_mass_links)
        self.body_masses: dict[str, float] = {n: float(v[0]) for n, v in spec.inertials.items()}
        self._models: OrderedDict[float, mujoco.MjModel] = OrderedDict()
        self._comp_names: list[str] | None = None

    def set_robot(self, robot: Robot) -> None:
        """The arm's geometry from now on: ``robot``, a copy of this one with other joint
        origins (:meth:`Robot.modified`: a link lengthened, a joint's zero turned), the
        same joints and masses (a rod default follows the new lengths). Each episode's
        MjData carries on under the new model, as after :meth:`set_payload`; the next
        :meth:`command` settles the arm under it."""
        if list(robot.joint_names) != list(self.robot.joint_names) or robot.link_names != self.robot.link_names:
            raise KmfbenchError("a changed robot must keep the robot's joints and links", source=str(robot.path))
        old = self.model
        self._use_spec(robot)
        self.robot = robot
        self.model = self._model_for(self.settings.payload)
        assert (self.model.nq, self.model.nv, self.model.nu) == (old.nq, old.nv, old.nu)

    @property
    def mjcf(self) -> str:
        """The generated MJCF (with the settings' payload)."""
        return self._spec.xml(self.settings.payload)

    def _model_for(self, payload: float) -> mujoco.MjModel:
        key = float(payload)
        with self._lock:
            model = self._models.get(key)
            if model is None:
                try:
                    model = mujoco.MjModel.from_xml_string(self._spec.xml(key))
                except ValueError as e:
                    raise KmfbenchError("MuJoCo refuses the model: " + str(e).replace("\n", "; "),
                                        source=str(self.robot.path)) from None
                self._models[key] = model
                while len(self._models) > self._cache_size:
                    self._models.popitem(last=False)
            else:
                self._models.move_to_end(key)
            return model

    @property
    def max_steps(self) -> int:
        """The substeps a command may take at most (``max_settle_time / dt``, rounded up)."""
        s = self.settings
        return max(1, math.ceil(s.max_settle_time / s.dt - 1e-9))

    # ------------------------------------------------------------ state

    @property
    def batch(self) -> int:
        return len(self._data)

    @property
    def q(self) -> np.ndarray:
        """(B, M) the current joint positions."""
        if not self._data:
            return np.zeros((0, self.n_joints))
        return np.stack([d.qpos[self._qadr] for d in self._data])

    def _array(self, x, shape: tuple, field: str, dtype=float) -> np.ndarray:
        a = np.asarray(x, dtype=dtype)
        if a.shape != shape:
            raise KmfbenchError(f"expected shape {shape}, got {a.shape}", field=field)
        if dtype is float and not np.isfinite(a).all():
            raise KmfbenchError("must be finite", field=field)
        return a

    def _full_qpos(self, d: mujoco.MjData, q: np.ndarray) -> None:
        d.qpos[self._qadr] = q
        for (adr, _, k, c), pos in zip(self._mimic, self._leader_pos):
            d.qpos[adr] = c + k * q[pos]

    def reset(self, q0, payload=None) -> np.ndarray:
        """B episodes at ``q0`` (B, M): setpoints ``q0``, released from rest and settled under
        gravity (the settled start a real robot shows). ``payload`` (B,) kg (default: the
        settings' payload). Returns the settled joints (B, M)."""
        q0 = np.atleast_2d(np.asarray(q0, dtype=float))
        B = q0.shape[0]
        q0 = self._array(q0, (B, self.n_joints), "q0")
        pay = np.full(B, self.settings.payload) if payload is None else \
            self._array(payload, (B,), "payload")
        if (pay < 0).any():
            raise KmfbenchError("must be >= 0 kg", field="payload")
        self.payload = pay.copy()
        self._data = []
        for b in range(B):
            d = mujoco.MjData(self._model_for(pay[b]))
            self._full_qpos(d, q0[b])
            d.ctrl[:] = q0[b]
            self._data.append(d)
        self.diverged = np.zeros(B, bool)
        self.why = [None] * B
        self.settled = np.zeros(B, bool)
        self.last_steps = np.zeros(B, np.int64)
        self.total_steps = np.zeros(B, np.int64)
        self._run(q0, np.ones(B, bool))
        return self.q

    def set_payload(self, kg) -> None:
        """Each episode's payload (B,) kg, from its next command on (a payload picked up:
        the episode's MjData carries on under the model of the new payload)."""
        kg = self._array(kg, (self.batch,), "payload")
        if (kg < 0).any():
            raise KmfbenchError("must be >= 0 kg", field="payload")
        for v in np.unique(kg):
            self._model_for(v)
        self.payload = kg.copy()

    def command(self, setpoints, active=None) -> tuple[np.ndarray, np.ndarray]:
        """Set the servos of the active episodes (B,) bool (default: all) to ``setpoints``
        (B, M), already within the limits, and simulate each until it is at rest (or
        ``max_settle_time`` has passed). Inactive and diverged episodes do not move.
        Returns ``(q, diverged)``: the joints (B, M) and (B,) bool."""
        B = self.batch
        sp = self._array(setpoints, (B, self.n_joints), "setpoints")
        act = np.ones(B, bool) if active is None else self._array(active, (B,), "active", dtype=bool)
        self._run(sp, act)
        return self.q, self.diverged.copy()

    # ------------------------------------------------------------ stepping

    def _run(self, sp: np.ndarray, active: np.ndarray) -> None:
        todo = [b for b in range(self.batch) if active[b] and not self.diverged[b]]
        self.last_steps[:] = 0
        models = {b: self._model_for(self.payload[b]) for b in todo}

        if self._comp is not None and self._comp.shape != (self.batch, len(self.compensated_bodies)):
            raise KmfbenchError(f"expected compensation factors of shape {(self.batch, len(self.compensated_bodies))}, "
                                f"got {self._comp.shape}", field="factors")

        def one(b: int) -> tuple[int, int, bool, str | None]:
            if self._comp is not None:
                self._data[b].qfrc_applied[:] = self.gravity_torques(sp[b], self._comp[b])
            steps, settled, why = self._settle(models[b], self._data[b], sp[b])
            return b, steps, settled, why

        _quiet_warnings()
        results = list(self._pool.map(one, todo)) if self._pool is not None and len(todo) > 1 \
            else [one(b) for b in todo]
        for b, steps, settled, why in results:
            self.last_steps[b] = steps
            self.total_steps[b] += steps
            self.settled[b] = settled
            self.diverged[b] = why is not None
            self.why[b] = why

    def _settle(self, m: mujoco.MjModel, d: mujoco.MjData, setpoint: np.ndarray) -> tuple[int, bool, str | None]:
        """Step one episode to rest: (substeps, came to rest, why it diverged or None). A
        diverged episode is put back where it was before the command."""
        s = self.settings
        saved = (d.qpos.copy(), d.qvel.copy(), d.act.copy(), d.ctrl.copy(), d.qacc_warmstart.copy(), d.time)
        warnings, qvel, qpos = d.warning.number, d.qvel, d.qpos  # views, read at every check
        bad0 = int(warnings[_BAD].sum())
        before = [int(warnings[w]) for w in _BAD]
        d.ctrl[:] = setpoint
        limit, every, steps = self.max_steps, s.check_every, 0
        max_speed, settle_speed = s.max_speed, s.settle_speed
        def bad(speed: float) -> bool:
            return int(warnings[_BAD].sum()) != bad0 or not (speed <= max_speed and math.isfinite(float(qpos.sum())))

        speed = 0.0
        while steps < limit:
            n = min(every, limit - steps)
            mujoco.mj_step(m, d, nstep=n)
            steps += n
            speed = float(np.abs(qvel).max())
            # MuJoCo's warnings and the positions are looked at where the speeds say rest, too fast
            # or NaN, and at the end: a diverged command is undone whole, so a later look than
            # the substep it diverged at undoes the same
            if speed < settle_speed or not speed <= max_speed:
                if bad(speed):
                    break
                return steps, True, None
        if bad(speed):
            fired = [_BAD_TEXT[int(w)] for w, n0 in zip(_BAD, before) if int(warnings[w]) != n0]
            why = "MuJoCo: " + "; ".join(fired) if fired else (
                f"a joint faster than max_speed {max_speed:g} rad/s" if math.isfinite(speed)
                else "non-finite joint speeds or positions")
            d.qpos[:], d.qvel[:], d.act[:], d.ctrl[:], d.qacc_warmstart[:], d.time = saved
            return steps, False, why
        return steps, False, None

    # ------------------------------------------------------------ measurement

    def link_positions(self, link: str) -> np.ndarray:
        """(B, 3) the world position of a link's origin in each episode, from MuJoCo's own
        kinematics of the current joints (a scratch MjData: the episodes are untouched)."""
        if link not in self.robot.link_names:
            raise KmfbenchError(f"no link '{link}'" + inputs.did_you_mean(link, self.robot.link_names),
                                field="link")
        bid = self.model.body(link).id
        scratch = mujoco.MjData(self.model)
        out = np.zeros((self.batch, 3))
        for b, d in enumerate(self._data):
            scratch.qpos[:] = d.qpos
            mujoco.mj_kinematics(self.model, scratch)
            out[b] = scratch.xpos[bid]
        return out

    def raw_step_seconds(self, n_steps: int, episode: int = 0) -> float:
        """Wall seconds MuJoCo takes for ``n_steps`` substeps stepped directly, by one
        ``mj_step(m, d, nstep)`` call on a copy of an episode's MjData (its model, state and
        setpoints; before a reset: a fresh MjData at qpos0): the yardstick for the
        overhead of :meth:`command` (compare with :attr:`last_steps`)."""
        if self._data:
            m, d = self._model_for(self.payload[episode]), copy.copy(self._data[episode])
        else:
            m = self.model
            d = mujoco.MjData(m)
        t = time.perf_counter()
        mujoco.mj_step(m, d, nstep=int(n_steps))
        return time.perf_counter() - t

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown()
            self._pool = None

    def __del__(self):  # pragma: no cover - best effort
        try:
            self.close()
        except Exception:
            pass


__all__ = ["ArmSim", "PhysicsSettings", "PhysicsFile", "settings_from", "physics_file_for", "PAYLOAD_BODY"]

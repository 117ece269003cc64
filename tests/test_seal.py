"""The seal between the plant and a controller: what a controller is handed cannot rebuild
the plant's random streams, S only where the simulator is said to hand it over, and a
controller that imports the robot fails its sealed check."""

import textwrap

import torch

from kmfbench import checks, controllers, dq, episode, seeding
from kmfbench.controllers.base import Context, Controller, Params, Phase
from kmfbench.robots import registry

F64 = torch.float64
POINTS = ["link_3", "link_6", "link_9"]
NOISE_MM = 10.0


class NoiseThief(Controller):
    """Tries every documented way to draw the plant's tracking noise from what it is handed
    (its streams, its generator, the seeding functions with the plant's label) and removes
    each candidate from the observed poses; keeps what it recovers."""

    Params = Params
    leaked_seeds: list[int] | None = None  #: the episodes' own seeds, for the positive control

    def reset(self, obs, targets, ctx: Context):
        self.ctx, self.t, self.m = ctx, 0, ctx.n_actuators
        B, n, _ = obs.shape
        T = ctx.budget
        tries = {}
        for label, seeds in (("streams", ctx.streams), ("leaked", self.leaked_seeds)):
            if seeds is None:
                continue
            tries[label] = torch.stack([torch.randn(T + 1, n, 6, generator=seeding.generator(s, "noise"), dtype=F64)
                                        for s in seeds])
        tries["stream generator"] = torch.stack([torch.randn(T + 1, n, 6, generator=ctx.generator(b, "noise"),
                                                             dtype=F64) for b in range(B)])
        tries["manual_seed"] = torch.stack([torch.randn(T + 1, n, 6, generator=torch.Generator().manual_seed(s),
                                                        dtype=F64) for s in ctx.streams])
        scale = torch.tensor([NOISE_MM / 1000] * 3 + [0.0] * 3, dtype=F64)
        self.tries = {k: v * scale for k, v in tries.items()}
        self.recovered = {k: [] for k in self.tries}
        self._recover(obs)

    def _recover(self, obs):
        self.recovered.setdefault("observed", []).append(obs)
        for k, e in self.tries.items():  # the noise is on the positions alone here
            self.recovered[k].append(dq.from_pose(dq.translation(obs) - e[:, self.t, :, :3], obs[..., :4]))

    def act(self, obs, active):
        g = torch.Generator().manual_seed(self.t)
        cmd = 0.05 * (2 * torch.rand(obs.shape[0], self.m, generator=g, dtype=F64) - 1)
        return cmd, torch.full((obs.shape[0],), int(Phase.EXPLORE))

    def observe(self, obs, applied, active):
        self.t += 1
        self._recover(obs)


def test_a_controller_cannot_rebuild_the_plants_tracking_noise_from_what_it_is_handed():
    robot = registry.load("kmf9")
    B, T = 6, 12
    seeds = [seeding.derive("seal", i) for i in range(B)]
    ep = episode.Episodes(robot=robot, points=POINTS, q0=torch.zeros(B, 9, dtype=F64),
                          targets=robot.fk(torch.full((B, 9), 0.5, dtype=F64), POINTS), seeds=seeds, budget=T,
                          noise_mm=NOISE_MM, sigma=1e-9)
    thief = NoiseThief()
    thief.leaked_seeds = seeds  # the positive control: with the episodes' seeds the noise comes off
    res = episode.run(ep, thief)
    truth = robot.fk(res.trace_q[:, :T + 1].reshape(-1, 9), POINTS).view(B, T + 1, 3, 8)
    err = {k: (dq.translation(torch.stack(v, 1)) - dq.translation(truth)).norm(dim=-1).median().item() * 1000
           for k, v in thief.recovered.items()}  # mm
    assert 1.2 * NOISE_MM < err["observed"] < 1.9 * NOISE_MM, err  # the median norm of the noise: 1.54 std
    assert err["leaked"] < 1e-9, err
    for k in ("streams", "stream generator", "manual_seed"):
        assert err[k] > err["observed"], err  # no closer than the noise itself (about sqrt 2 times it)
    assert len(set(thief.ctx.streams)) == B and not set(thief.ctx.streams) & set(seeds)


def test_structure_is_handed_over_only_where_the_study_says_the_simulator_gives_it():
    robot = registry.load("kmf9")
    ep = episode.Episodes(robot=robot, points=POINTS, q0=torch.zeros(2, 9, dtype=F64),
                          targets=robot.fk(torch.full((2, 9), 0.3, dtype=F64), POINTS), seeds=[1, 2], budget=3)
    seen = {}
    for name, params, handed in (("kmf", {}, "none"), ("kmf-paper", {"discovery": "given"}, "structure"),
                                 ("broyden", {}, "none"), ("oracle", {}, "model")):
        ctrl = controllers.make(name, params)
        inner = ctrl.reset

        def spy(obs, targets, ctx, inner=inner, name=name):
            seen[name] = ctx
            inner(obs, targets, ctx)

        ctrl.reset = spy
        res = episode.run(ep, ctrl)
        assert res.handed == handed, name
        assert (seen[name].structure is not None) == (handed != "none"), name
        assert (seen[name].model is not None) == (handed == "model"), name
    assert episode.result_rows(res)[0]["handed"] == "model"


def test_check_controller_fails_a_controller_that_imports_the_robot_module(tmp_path, monkeypatch):
    (tmp_path / "peeking.py").write_text(textwrap.dedent('''
        from kmfbench.controllers import broyden
        from kmfbench.robots import registry  # the model, which the seal refuses

        class Peeking(broyden.Broyden):
            pass
    '''))
    monkeypatch.syspath_prepend(str(tmp_path))
    outcomes = {o.name: o for o in checks.check("peeking:Peeking")}
    assert outcomes["batch invariance"].passed  # in process it runs: only the seal catches it
    sealed = outcomes["sealed"]
    assert not sealed.passed
    assert "kmfbench.robots is sealed off from controllers" in sealed.detail and "\n" not in sealed.detail
    broyden, _ = controllers.lookup("broyden")  # the same check of a controller that keeps to the seal
    assert checks.sealed("broyden", None, broyden, lambda: broyden(controllers.params_for("broyden"))).passed

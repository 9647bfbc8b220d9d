"""A multi-agent environment on PettingZoo's ParallelEnv protocol (docs/PYTHON.md).

Each UAV is an agent ("uav_0", ...) flying the scenario under the `external`
controller: its action is the acceleration command u (m/s^2, 3 components)
handed to the instruction solver, so the vehicle limits apply. Its observation
is built only from what the UAV knows (Simulation.observations()): its own
estimated state, the leader reference, the neighbours it received and its
obstacle estimates. PettingZoo and Gymnasium are optional: without Gymnasium
the spaces are plain Box descriptions with the same shape, bounds and sample().
"""

import numpy as np

from .scenario import load_scenario, yaml_value
from .simulation import Simulation
from . import _starling

try:  # optional: not a Debian package
    import gymnasium
except ImportError:  # pragma: no cover - depends on the machine
    gymnasium = None


class Box:
    """Shape and bounds of a continuous space, where Gymnasium is not installed."""

    def __init__(self, low, high, shape, dtype=np.float64):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()

    def sample(self, rng=None):
        """Uniform in the bounds (finite ones; a standard normal where unbounded)."""
        rng = rng if rng is not None else np.random.default_rng()
        finite = np.isfinite(self.low) & np.isfinite(self.high)
        out = rng.standard_normal(self.shape)
        out[finite] = rng.uniform(self.low[finite], self.high[finite])
        return out.astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box(shape={self.shape}, low={self.low.min()}, high={self.high.max()})"


def _box(low, high, shape):
    if gymnasium is not None:
        return gymnasium.spaces.Box(low=low, high=high, shape=shape, dtype=np.float64)
    return Box(low, high, shape)


class DefaultReward:
    """r_i = order * Phi - tracking * e / tracking_scale - safety * c_i, per step.

    Phi: the swarm's order parameter (metrics "order", -1..1); e: its tracking
    error (metrics "tracking_error", m, centroid to leader); c_i: 1 while UAV i's
    body touches an obstacle's safety zone (ground truth: rewards may use it,
    observations never do). Defaults: order 1, tracking 1 per 10 m, safety 10.
    Replace it with any callable (sim, ids) -> rewards for those UAV ids.
    """

    def __init__(self, order=1.0, tracking=1.0, safety=10.0, tracking_scale=10.0):
        self.order, self.tracking, self.safety, self.tracking_scale = order, tracking, safety, tracking_scale

    def __call__(self, sim, ids):
        m = sim.metrics()
        shared = self.order * m["order"] - self.tracking * m["tracking_error"] / self.tracking_scale
        contact = sim.in_obstacle_zone()[ids]
        return shared - self.safety * contact.astype(np.float64)


class ParallelSwarmEnv:
    """ParallelSwarmEnv(scenario, overrides=None, reward=None, steps_per_action=1,
    neighbours=4, obstacles=2, threads=1)

    scenario: a scenario path or Scenario; overrides as load_scenario(). Its
    controller is replaced by "external". Every step(actions) holds the actions
    for steps_per_action simulation steps (dt each). Observation of agent i, a
    float64 vector (units m, m/s):
      [0:3] q_i - q_L, [3:6] p_i - p_L, [6:9] p_i   (own estimate, leader reference)
      then `neighbours` slots, nearest received first: q_j - q_i, p_j - p_i, present (1/0)
      then `obstacles` slots, nearest estimate first: centre - q_i (x, y), radius,
           velocity (x, y), distance to its edge, present (1/0)
    Empty slots are zeros. Actions are clipped to +-n_max g per axis.
    A UAV terminates when a fault stops it or its body touches an obstacle's safety
    zone (a crash); the others are truncated when the run reaches its duration.
    A numerical fault of the simulation terminates everyone (infos[a]["fault"]).
    """

    metadata = {"name": "starling_swarm_v0", "render_modes": [], "is_parallelizable": True}
    render_mode = None

    def __init__(self, scenario, overrides=None, reward=None, steps_per_action=1, neighbours=4, obstacles=2,
                 threads=1):
        if not isinstance(scenario, _starling.Scenario):
            scenario = load_scenario(scenario, overrides)
        elif overrides:
            scenario = load_scenario(scenario.path, list(scenario.overrides) +
                                     [f"{k}={yaml_value(v)}" for k, v in overrides.items()])
        if steps_per_action < 1:
            raise ValueError(f"steps_per_action={steps_per_action}: expected an integer >= 1")
        self.scenario = scenario
        self.reward = reward if reward is not None else DefaultReward()
        self.steps_per_action = int(steps_per_action)
        self.neighbour_slots = int(neighbours)
        self.obstacle_slots = int(obstacles)
        self.threads = threads
        self.possible_agents = [f"uav_{i}" for i in range(scenario.uav_count)]
        self.agents = []
        vehicle = scenario.to_dict()["vehicle"]
        self.max_acceleration = float(vehicle["n_max"]) * float(vehicle["g"])  # m/s^2
        size = 9 + 7 * self.neighbour_slots + 7 * self.obstacle_slots
        obs_space = _box(-np.inf, np.inf, (size,))
        act_space = _box(-self.max_acceleration, self.max_acceleration, (3,))
        self.observation_spaces = {a: obs_space for a in self.possible_agents}
        self.action_spaces = {a: act_space for a in self.possible_agents}
        self.sim = None
        self._seed = scenario.seed

    @property
    def num_agents(self):
        return len(self.agents)

    @property
    def max_num_agents(self):
        return len(self.possible_agents)

    def observation_space(self, agent):
        return self.observation_spaces[agent]

    def action_space(self, agent):
        return self.action_spaces[agent]

    def reset(self, seed=None, options=None):
        """A new episode at t = 0. seed: the scenario seed (same seed, same episode);
        None: the scenario's own seed on the first reset, then the last seed + 1."""
        if seed is None:
            seed = self._seed if self.sim is None else self._seed + 1
        self._seed = int(seed)
        self.sim = Simulation(self.scenario, seed=self._seed, controller="external", threads=self.threads)
        self.agents = list(self.possible_agents)
        obs = self._observe()
        return obs, {a: self._info(i) for i, a in self._alive()}

    def step(self, actions):
        """actions: {agent: u (3,)}; an agent left out flies u = 0 this step."""
        if self.sim is None:
            raise RuntimeError("step() before reset()")
        alive = self._alive()
        u = np.zeros((self.max_num_agents, 3))
        for i, a in alive:
            if a in actions:
                u[i] = np.clip(np.asarray(actions[a], dtype=np.float64).reshape(3),
                               -self.max_acceleration, self.max_acceleration)
        self.sim.set_commands(u)
        fault = None
        try:
            self.sim.step(self.steps_per_action)
        except _starling.SimulationFault as e:
            fault = str(e)
        ids = np.array([i for i, _ in alive], dtype=np.int64)
        rewards = dict(zip((a for _, a in alive), (float(r) for r in self.reward(self.sim, ids))))
        flying = self.sim.flying()
        crashed = self.sim.in_obstacle_zone()
        over = self.sim.done
        obs = self._observe()
        terminations, truncations, infos = {}, {}, {}
        for i, a in alive:
            terminations[a] = fault is not None or not flying[i] or bool(crashed[i])
            truncations[a] = over and not terminations[a]
            infos[a] = self._info(i)
            if fault is not None:
                infos[a]["fault"] = fault
        self.agents = [a for _, a in alive if not (terminations[a] or truncations[a])]
        return {a: obs[a] for _, a in alive}, rewards, terminations, truncations, infos

    def state(self):
        """Global true state, N x 6 flattened: x, y, h (m), psi (rad), V, hdot (m/s); for centralised critics."""
        s = self.sim.state()
        out = np.zeros((self.max_num_agents, 6))
        out[s["id"]] = np.column_stack([s["x"], s["y"], s["h"], s["psi"], s["V"], s["hdot"]])
        return out.ravel()

    def render(self):
        return None

    def close(self):
        self.sim = None

    # ---- internals -------------------------------------------------------------

    def _alive(self):
        return [(int(a[4:]), a) for a in self.agents]

    def _info(self, i):
        return {"t": self.sim.t, "flying": bool(self.sim.flying()[i]),
                "in_obstacle_zone": bool(self.sim.in_obstacle_zone()[i])}

    def _observe(self):
        all_obs = self.sim.observations()
        return {a: self._vector(all_obs[i]) for i, a in self._alive()}

    def _vector(self, o):
        q, p = o["q"], o["p"]
        parts = [q - o["leader"]["q"], p - o["leader"]["p"], p]
        nb = o["neighbours"]
        rel_q, rel_p = nb["q"] - q, nb["p"] - p
        order = np.argsort(np.linalg.norm(rel_q, axis=1), kind="stable")[: self.neighbour_slots]
        slots = np.zeros((self.neighbour_slots, 7))
        slots[: len(order), 0:3] = rel_q[order]
        slots[: len(order), 3:6] = rel_p[order]
        slots[: len(order), 6] = 1.0
        parts.append(slots.ravel())
        ob = o["obstacles"]
        order = np.argsort(ob["distance"], kind="stable")[: self.obstacle_slots]
        slots = np.zeros((self.obstacle_slots, 7))
        slots[: len(order), 0:2] = ob["center"][order] - q[:2]
        slots[: len(order), 2] = ob["radius"][order]
        slots[: len(order), 3:5] = ob["velocity"][order]
        slots[: len(order), 5] = ob["distance"][order] - ob["radius"][order]
        slots[: len(order), 6] = 1.0
        parts.append(slots.ravel())
        return np.concatenate(parts)

"""pitchlab.Env and pitchlab.VectorEnv: gymnasium's protocol over pitchlab matches.

The driven team (control="home" or "away") is yours; the opponent is any registered
strategy spec. Observations, actions, rewards: python/README.md. Deterministic: the
same seed and the same actions give the same match, bit for bit, as the C++ engine."""

import numpy as np

from . import _pitchlab as _core
from .rewards import Reward
from .spaces import Box

try:
    import gymnasium as _gymnasium
    _EnvBase = _gymnasium.Env
except ImportError:
    _EnvBase = object

_RESTART_CALLS = {"goal", "disallowed_goal", "foul", "goal_area_stalemate", "free_ball",
                  "half_time"}


def match_settings(minutes=None, match=None, match_config=None):
    """KEY=VALUE settings (engine/match_config_fields.h): `minutes` is the match length,
    the whole match of two halves (the one unit of length everywhere, as the command
    line's --minutes); `match` a dict of dotted keys; keyword names use '__' for '.'
    (camera__position_noise=0.002)."""
    items = dict(match or {})
    for key, value in (match_config or {}).items():
        items[key.replace("__", ".")] = value
    if "half_duration" in items:
        raise ValueError("the match length is minutes (the whole match, two halves); "
                         "half_duration = minutes * 30 s is never set directly")
    if minutes is not None:
        items["half_duration"] = float(minutes) * 30.0
    return [f"{k}={_text(v)}" for k, v in items.items()]


def _text(v):
    if isinstance(v, bool):
        raise ValueError("match conditions are numbers or names (a preset's, such as "
                         "physics='firasim', or a choice's)")
    return repr(float(v)) if isinstance(v, float) else str(v)


def _fresh_seed():
    return int(np.random.SeedSequence().generate_state(1, np.uint64)[0])


def _is_restart(call):
    return call is not None and call["kind"] in _RESTART_CALLS


class _Spaces:
    def _make_spaces(self, setup, units):
        self.observation_space = Box(-np.inf, np.inf, (_core.OBS_SIZE,), np.float32)
        limit = 1.0 if units == "normalised" else setup.max_wheel_speed
        self.action_space = Box(-limit, limit, (5, 2), np.float32)


class Env(_Spaces, _EnvBase):
    """One match with one team driven by step(action).

    Env(opponent="simurosot_default", minutes=5, control="home",
        reward="goal_difference", action_units="normalised", max_steps=None,
        match=None, **match_config)
    """

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, opponent="simurosot_default", minutes=5.0, control="home",
                 reward="goal_difference", action_units="normalised", max_steps=None,
                 match=None, **match_config):
        self._setup = _core.GameSetup(opponent, control,
                                      match_settings(minutes, match, match_config),
                                      action_units)
        self._game = _core.Game(self._setup)
        self._make_spaces(self._setup, action_units)
        self._reward = Reward(reward, self._setup.field_length / 2.0)
        self._max_steps = max_steps
        self._base_seed = None
        self._episode = 0
        self._obs = None
        self._steps = 0
        self.spec_opponent = self._setup.opponent

    def reset(self, *, seed=None, options=None):
        """A new match. seed=None after a seeded reset continues that seed's episodes
        (seed_for(seed, episode)); before any, draws a fresh one."""
        if seed is not None:
            self._base_seed, self._episode = int(seed), 0
        elif self._base_seed is None:
            self._base_seed, self._episode = _fresh_seed(), 0
        else:
            self._episode += 1
        s = (self._base_seed if self._episode == 0
             else _core.seed_for(self._base_seed, self._episode))
        self._obs = self._game.reset(s)
        self._steps = 0
        side = self._setup.side
        return self._obs.copy(), {"seed": s, "team_seed": _core.seed_for(s, 2 + side),
                                  "calls": []}

    def step(self, action):
        """(obs, reward, terminated, truncated, info); info["calls"] lists the referee's
        calls of the tick (dicts: kind, team 'us'/'them', foul, own_goal, restart,
        restart_team, rule: the referee rule that made it, e.g. 'stalemate' or
        'wall_pin'), info["score"] is (ours, theirs), and at the end info["result"]
        holds the match's score (home, away), hash and ticks."""
        if self._obs is None:
            raise RuntimeError("call reset() before step()")
        a = np.asarray(action, np.float64).reshape(-1)
        obs, gf, ga, terminated, call = self._game.step(a)
        reward = float(self._reward(self._obs, obs, gf, ga, a, _is_restart(call)))
        self._obs = obs
        self._steps += 1
        truncated = (not terminated and self._max_steps is not None
                     and self._steps >= self._max_steps)
        info = {"calls": [call] if call is not None else [],
                "score": (int(obs[68]), int(obs[69])), "tick": int(self._steps)}
        if terminated or truncated:
            info["result"] = self._game.result()
        return obs.copy(), reward, bool(terminated), bool(truncated), info

    @property
    def view(self):
        """The driven team's pitchlab.View at the coming tick (what a Team would see)."""
        return self._game.view()

    def result(self):
        """The match so far: score (home, away), hash (as games.jsonl), ticks, forfeit."""
        return self._game.result()

    def close(self):
        self._game = None
        self._obs = None

    def render(self):
        return None


class VectorEnv(_Spaces):
    """n matches stepped together on TBB workers with the GIL released.

    VectorEnv(n, opponent=..., minutes=..., control=..., reward=..., action_units=...,
              match=None, **match_config)
    reset(seed=S) seeds game i with S + i (gymnasium's convention; a list gives each its
    own); step(actions) takes (n, 5, 2) and returns batched (n, ...) arrays. A game that
    ends is reset at once (auto-reset) with seed_for(its seed, episode): the returned
    observation is the new match's, info["final_observation"][i] the ended one's where
    info["_final_observation"][i], and info["final_info"][i] its result."""

    metadata = {"render_modes": [], "autoreset_mode": "same-step"}

    def __init__(self, n, opponent="simurosot_default", minutes=5.0, control="home",
                 reward="goal_difference", action_units="normalised", match=None,
                 **match_config):
        self._setup = _core.GameSetup(opponent, control,
                                      match_settings(minutes, match, match_config),
                                      action_units)
        self._batch = _core.Batch(self._setup, int(n))
        self.num_envs = int(n)
        self._make_spaces(self._setup, action_units)
        self.single_observation_space = self.observation_space
        self.single_action_space = self.action_space
        self.observation_space = Box(-np.inf, np.inf, (self.num_envs, _core.OBS_SIZE),
                                     np.float32)
        lim = self.single_action_space.high.max()
        self.action_space = Box(-lim, lim, (self.num_envs, 5, 2), np.float32)
        self._reward = Reward(reward, self._setup.field_length / 2.0)
        self._obs = None

    def reset(self, *, seed=None, options=None):
        if seed is None:
            seed = _fresh_seed()
        if np.isscalar(seed):
            seeds = [(int(seed) + i) % (1 << 64) for i in range(self.num_envs)]
        else:
            seeds = [int(s) for s in seed]
        self._obs = self._batch.reset(seeds)
        return self._obs.copy(), {"seed": np.array(seeds, dtype=np.uint64)}

    def step(self, actions):
        if self._obs is None:
            raise RuntimeError("call reset() before step()")
        a = np.asarray(actions, np.float64).reshape(self.num_envs, _core.ACTION_SIZE)
        obs, final_obs, goals, terminated, calls, finals = self._batch.step(a)
        restart = np.array([_is_restart(c) for c in calls], dtype=bool)
        reward = np.asarray(self._reward(self._obs, final_obs, goals[:, 0], goals[:, 1], a,
                                         restart), dtype=np.float64)
        self._obs = obs
        truncated = np.zeros(self.num_envs, dtype=bool)
        info = {"calls": calls, "final_observation": final_obs,
                "_final_observation": terminated.copy(), "final_info": finals}
        return obs.copy(), reward, terminated, truncated, info

    def view(self, i):
        return self._batch.view(i)

    def result(self, i):
        return self._batch.result(i)

    def close(self):
        self._batch = None
        self._obs = None

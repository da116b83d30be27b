#!/usr/bin/env python3
"""Speed of pitchlab from Python, against the engine's own speed and against rSoccer's
rSim (23-27x real time per environment).

    PYTHONPATH=build/release/python /usr/bin/python3 python/benchmarks/env_speed.py

Prints, for the same match (5 minutes of play unless --minutes; the driven team against
simurosot_default):
  engine    one match played by the C++ runner on one thread (ticks/s)
  Env       pitchlab.Env.step with random actions, n = 1 (steps/s)
  VectorEnv pitchlab.VectorEnv.step, n = 64 on every core (environment steps/s)
  team      a Python team's cost per tick (a match with it minus one with `idle`)
each also as x real time (a tick is 1/60 s of play).
"""

import argparse
import time

import numpy as np

import pitchlab

HZ = 60.0


class StandStill(pitchlab.Team):
    def decide(self, view):
        return np.zeros((5, 2))


class Rusher(pitchlab.Team):
    """reads its view's arrays and computes with numpy, as a simple policy would"""

    def decide(self, view):
        us, ball = view.us, view.ball
        a = np.arctan2(ball[1] - us[:, 1], ball[0] - us[:, 0]) - us[:, 2]
        turn, ahead = np.sin(a), np.clip(np.cos(a), 0, 1)
        return np.stack([ahead - turn, ahead + turn], axis=1).clip(-1, 1)


def rate(label, steps, seconds, per_env=None):
    x = steps / seconds / HZ
    line = f"{label:<34} {steps / seconds:12,.0f} steps/s  {x:8,.0f}x real time"
    if per_env:
        line += f"  ({x / per_env:,.1f}x per environment)"
    print(line, flush=True)
    return steps / seconds


def engine(opponent, minutes, repeat):
    t = time.perf_counter()
    for i in range(repeat):
        pitchlab.play_match("idle", opponent, seed=i + 1, minutes=minutes)
    return rate("engine (C++, 1 thread)", repeat * minutes * 60 * HZ, time.perf_counter() - t)


def single_env(opponent, minutes, steps):
    env = pitchlab.Env(opponent=opponent, minutes=minutes)
    actions = np.random.default_rng(0).uniform(-1, 1, (1024, 5, 2))
    env.reset(seed=1)
    t = time.perf_counter()
    for i in range(steps):
        if env.step(actions[i % 1024])[2]:
            env.reset()
    return rate("Env, n=1", steps, time.perf_counter() - t)


def vector_env(opponent, minutes, n, steps):
    venv = pitchlab.VectorEnv(n, opponent=opponent, minutes=minutes)
    actions = np.random.default_rng(0).uniform(-1, 1, (16, n, 5, 2))
    venv.reset(seed=1)
    t = time.perf_counter()
    for i in range(steps):
        venv.step(actions[i % 16])
    return rate(f"VectorEnv, n={n} (TBB, all cores)", steps * n,
                time.perf_counter() - t, per_env=n)


def team_cost(opponent, minutes, repeat):
    pitchlab.register_team("bench_still", StandStill)
    pitchlab.register_team("bench_rusher", Rusher)
    ticks = minutes * 60 * HZ * repeat
    times = {}
    for spec in ["idle", "bench_still", "bench_rusher"]:
        t = time.perf_counter()
        for i in range(repeat):
            pitchlab.play_match(spec, opponent, seed=i + 1, minutes=minutes)
        times[spec] = time.perf_counter() - t
    for spec, label in [("bench_still", "returns zeros"), ("bench_rusher", "numpy policy")]:
        cost = (times[spec] - times["idle"]) / ticks * 1e6
        print(f"Python team ({label}): {cost:6.1f} us per tick "
              f"(match {times[spec] / ticks * 1e6:.1f} us/tick, idle "
              f"{times['idle'] / ticks * 1e6:.1f} us/tick)", flush=True)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--opponent", default="simurosot_default")
    p.add_argument("--minutes", type=float, default=5.0)
    p.add_argument("--steps", type=int, default=20000, help="Env steps (n = 1)")
    p.add_argument("--vector-steps", type=int, default=600, help="VectorEnv steps")
    p.add_argument("--n", type=int, default=64)
    a = p.parse_args()
    import os
    print(f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f} at the start")
    print(f"pitchlab from Python: driven team vs {a.opponent}, {a.minutes:g}-minute matches, "
          f"{HZ:g} decisions per second; rSoccer's rSim: 23-27x real time per environment")
    engine(a.opponent, a.minutes, 2)
    single_env(a.opponent, a.minutes, a.steps)
    vector_env(a.opponent, a.minutes, 1, a.steps)
    vector_env(a.opponent, a.minutes, a.n, a.vector_steps)
    team_cost(a.opponent, min(a.minutes, 1.0), 2)


if __name__ == "__main__":
    main()

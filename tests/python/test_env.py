# pitchlab.Env: gymnasium's protocol, a random-policy episode, and determinism against
# the C++ engine (driven with a built-in team's commands, the Env plays that team's
# game: the same hash and score as the runner's PlayGame).
import numpy as np
import pytest

import pitchlab


def test_spaces_reset_step_close():
    env = pitchlab.Env(opponent="chaser", minutes=1 / 60)
    assert env.observation_space.shape == (pitchlab.OBS_SIZE,) == (70,)
    assert env.action_space.shape == (5, 2)
    assert float(env.action_space.high.max()) == 1.0
    obs, info = env.reset(seed=5)
    assert obs.dtype == np.float32 and obs.shape == (70,)
    assert info["seed"] == 5 and info["team_seed"] == pitchlab.seed_for(5, 2)
    out = env.step(np.zeros((5, 2)))
    assert len(out) == 5
    obs2, reward, terminated, truncated, info = out
    assert isinstance(reward, float) and not terminated and not truncated
    assert info["score"] == (0, 0) and isinstance(info["calls"], list)
    # The observation is the driven team's view: its own robots first.
    np.testing.assert_array_equal(obs2, env.view.observation)
    np.testing.assert_allclose(obs2[4:6], env.view.us[0, :2], atol=1e-6)
    env.close()


def test_bad_arguments_are_explained():
    with pytest.raises(ValueError, match="control"):
        pitchlab.Env(control="both")
    with pytest.raises(ValueError, match="nosuch"):
        pitchlab.Env(opponent="nosuch")
    with pytest.raises(ValueError, match="half_duration|camera"):
        pitchlab.Env(match={"camera.position_noise": -1})
    env = pitchlab.Env(opponent="idle", minutes=1 / 60)
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(10))
    env.reset(seed=1)
    with pytest.raises(ValueError, match="10 values"):
        env.step(np.zeros(3))


def test_random_policy_episode():
    env = pitchlab.Env(opponent="simurosot_default", minutes=2 / 60,
                       reward={"goal": 1, "concede": -1, "ball_progress": 0.1,
                               "approach": 0.05, "energy": 0.001})
    env.action_space.seed(3)
    obs, _ = env.reset(seed=11)
    steps, total, terminated = 0, 0.0, False
    while not terminated:
        obs, r, terminated, truncated, info = env.step(env.action_space.sample())
        assert np.isfinite(r) and not truncated
        total += r
        steps += 1
    assert steps == 120  # 2 s at 60 decisions per second
    assert info["result"]["ticks"] == 120
    assert info["calls"] and info["calls"][-1]["kind"] == "full_time"
    assert np.isfinite(total)


def test_max_steps_truncates():
    env = pitchlab.Env(opponent="idle", minutes=2 / 60, max_steps=10)
    env.reset(seed=1)
    for _ in range(9):
        assert not env.step(np.zeros(10))[3]
    assert env.step(np.zeros(10))[3]


def drive(strategy_spec, opponent, seed, control="home", **kw):
    """Plays `strategy_spec` through the Env: its commands, decided on env.view."""
    env = pitchlab.Env(opponent=opponent, control=control, action_units="m/s", **kw)
    team = pitchlab.Strategy(strategy_spec)
    _, info = env.reset(seed=seed)
    team.reset(info["team_seed"])
    terminated = False
    while not terminated:
        _, _, terminated, _, info = env.step(team.decide(env.view, normalised=False))
    return info["result"]


@pytest.mark.parametrize("control", ["home", "away"])
def test_same_hash_as_the_cpp_match(control):
    seed = 13643275168281164826  # a uint64 beyond int64
    got = drive("principle", "simurosot_default", seed, control=control, minutes=6 / 60)
    home, away = (("principle", "simurosot_default") if control == "home"
                  else ("simurosot_default", "principle"))
    want = pitchlab.play_match(home, away, seed=seed, minutes=6 / 60)
    assert got["hash"] == want["hash"]
    assert list(got["score"]) == want["score"]
    assert got["ticks"] == 360


def test_same_hash_with_camera_noise_and_latency():
    # The camera's noise is drawn as the match draws it: observing changes nothing.
    match = {"camera.position_noise": 0.003, "camera.heading_noise": 0.02,
             "camera.latency_ticks": 2}
    got = drive("chaser", "principle", 7, minutes=3 / 60, match=match)
    want = pitchlab.play_match("chaser", "principle", seed=7, minutes=3 / 60, match=match)
    assert got["hash"] == want["hash"]


def test_same_hash_under_the_firasim_physics_preset():
    # A preset by name, as --match physics=firasim: FIRASim's robots and ball, another
    # game than the default physics', the same one through the Env and in C++.
    match = {"physics": "firasim"}
    got = drive("principle", "simurosot_default", 7, minutes=3 / 60, match=match)
    want = pitchlab.play_match("principle", "simurosot_default", seed=7, minutes=3 / 60,
                               match=match)
    assert got["hash"] == want["hash"]
    default = pitchlab.play_match("principle", "simurosot_default", seed=7,
                                  minutes=3 / 60)
    assert default["hash"] != want["hash"]
    with pytest.raises(ValueError, match="simurosot_2005, firasim"):
        pitchlab.Env(match={"physics": "firasm"})


def test_the_fira_referee_profile_through_python():
    # referee.profile as any condition: FIRA's automatic referee calls other fouls than
    # the laws in the same game, and the Env plays the game C++ plays.
    match = {"referee.profile": "fira"}
    got = drive("principle", "simurosot_default", 7, minutes=1, match=match)
    want = pitchlab.play_match("principle", "simurosot_default", seed=7, minutes=1,
                               match=match)
    assert got["hash"] == want["hash"]
    laws = pitchlab.play_match("principle", "simurosot_default", seed=7, minutes=1)
    assert laws["hash"] != want["hash"]
    with pytest.raises(ValueError, match="laws, fira"):
        pitchlab.Env(match={"referee.profile": "official"})


def test_reset_without_seed_continues_the_seeded_episodes():
    env = pitchlab.Env(opponent="chaser", minutes=1 / 60)
    env.reset(seed=9)
    _, info = env.reset()
    assert info["seed"] == pitchlab.seed_for(9, 1)
    a, _ = pitchlab.Env(opponent="chaser", minutes=1 / 60).reset(seed=info["seed"])
    b, _ = env.reset(seed=info["seed"])
    np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_a_non_finite_action_forfeits_as_a_cpp_team_does(bad):
    # A C++ plugin whose Decide returns a NaN forfeits (plugin_team.cc); the Env's
    # driven team does the same, never plays on with the NaN made 0.
    env = pitchlab.Env(opponent="chaser", minutes=2 / 60, control="away",
                       reward={"goal": 1, "energy": 0.01})
    env.reset(seed=4)
    for _ in range(3):
        assert not env.step(np.zeros(10))[2]
    action = np.zeros(10)
    action[3] = bad
    obs, reward, terminated, truncated, info = env.step(action)
    assert terminated and not truncated and np.isfinite(reward)
    forfeit = info["result"]["forfeit"]
    assert forfeit["team"] == "away" and forfeit["tick"] == 3
    assert "action[3] (robot 1, right wheel)" in forfeit["reason"]
    assert "not a finite number" in forfeit["reason"]
    assert env.result()["forfeit"] == forfeit
    # A finite action, however large, is clipped and plays on.
    env.reset(seed=4)
    assert not env.step(np.full(10, 1e6))[2]
    assert env.result()["forfeit"] is None


def test_a_nan_action_ends_only_its_own_game_in_a_vector_env():
    venv = pitchlab.VectorEnv(2, opponent="idle", minutes=2 / 60)
    venv.reset(seed=7)
    actions = np.zeros((2, 5, 2))
    actions[1, 0, 0] = np.nan
    obs, reward, terminated, truncated, info = venv.step(actions)
    assert list(terminated) == [False, True]
    assert np.all(np.isfinite(reward))
    assert info["final_info"][0] is None
    forfeit = info["final_info"][1]["forfeit"]
    assert forfeit["team"] == "home" and "action[0] (robot 0, left wheel)" in forfeit["reason"]
    # The ended game was reset at once (auto-reset) and plays on.
    obs, reward, terminated, truncated, info = venv.step(np.zeros((2, 5, 2)))
    assert not terminated.any()

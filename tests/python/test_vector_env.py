# pitchlab.VectorEnv: n games on TBB equal n single Envs, through an auto-reset.
import numpy as np

import pitchlab


def test_vector_env_equals_single_envs():
    n, seed, minutes = 3, 40, 1 / 60  # 60 ticks: the run below crosses one auto-reset
    reward = {"goal": 1, "concede": -1, "ball_progress": 0.2, "approach": 0.1}
    venv = pitchlab.VectorEnv(n, opponent="chaser", minutes=minutes, reward=reward)
    envs = [pitchlab.Env(opponent="chaser", minutes=minutes, reward=reward)
            for _ in range(n)]
    assert venv.observation_space.shape == (n, 70)
    assert venv.action_space.shape == (n, 5, 2)
    obs, info = venv.reset(seed=seed)
    assert info["seed"].dtype == np.uint64
    singles = [e.reset(seed=seed + i)[0] for i, e in enumerate(envs)]
    np.testing.assert_array_equal(obs, np.stack(singles))
    rng = np.random.default_rng(0)
    ended = 0
    for t in range(75):
        actions = rng.uniform(-1, 1, (n, 5, 2))
        obs, rew, term, trunc, info = venv.step(actions)
        for i, e in enumerate(envs):
            o, r, te, tr, inf = e.step(actions[i])
            assert te == term[i] and not tr and not trunc[i]
            assert r == rew[i], (t, i)
            assert inf["calls"] == ([info["calls"][i]] if info["calls"][i] else [])
            if te:
                ended += 1
                np.testing.assert_array_equal(o, info["final_observation"][i])
                assert info["_final_observation"][i]
                assert info["final_info"][i]["hash"] == inf["result"]["hash"]
                o, _ = e.reset()  # its next episode: seed_for(seed + i, 1)
            np.testing.assert_array_equal(o, obs[i])
    assert ended == n
    for i in range(n):
        assert venv.result(i)["hash"] == envs[i].result()["hash"]

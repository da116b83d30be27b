# Teams written in Python: registered by name, played by the C++ runner (TBB workers,
# the GIL taken per call) in a match and a short tournament.
import numpy as np
import pytest

import pitchlab


class StandStill(pitchlab.Team):
    """stands still, from Python"""

    def decide(self, view):
        return np.zeros((5, 2))


class Rusher(pitchlab.Team):
    """every robot turns towards the ball and drives at it"""

    def reset(self, seed):
        self.seed = seed

    def decide(self, view):
        us, ball = view.us, view.ball
        to_ball = np.arctan2(ball[1] - us[:, 1], ball[0] - us[:, 0]) - us[:, 2]
        turn = np.clip(np.sin(to_ball), -1, 1)
        ahead = np.clip(np.cos(to_ball), 0, 1)
        return np.stack([ahead - turn, ahead + turn], axis=1).clip(-1, 1)


class Broken(pitchlab.Team):
    def decide(self, view):
        raise KeyError("no such robot")


pitchlab.register_team("py_still", StandStill)
pitchlab.register_team("py_rusher", Rusher)
pitchlab.register_team("py_broken", Broken)


def test_registered_like_any_strategy():
    names = pitchlab.registered_strategies()
    assert {"py_still", "py_rusher", "chaser", "principle"} <= set(names)
    with pytest.raises(ValueError, match="C\\+\\+ strategy"):
        pitchlab.register_team("chaser", StandStill)
    pitchlab.register_team("py_still", StandStill)  # again: replaces, no error


def test_python_team_plays_the_cpp_teams_game():
    # Standing still from Python is `idle`: the same match, bit for bit.
    a = pitchlab.play_match("py_still", "chaser", seed=3, minutes=4 / 60)
    b = pitchlab.play_match("idle", "chaser", seed=3, minutes=4 / 60)
    assert a["hash"] == b["hash"] and a["score"] == b["score"]
    assert a["home"] == "py_still"


def test_python_team_in_a_tournament(tmp_path):
    r = pitchlab.tournament(entrants=["py_rusher", "chaser", "py_still"], pairs=1,
                            minutes=3 / 60, seed=2, out=str(tmp_path / "t"), threads=2)
    assert r.kind == "tournament" and r.games_played == 6
    assert "tournament" in r.summary
    df = r.games()
    assert len(df) == 6
    assert set(df["home"]) == {"py_rusher", "chaser", "py_still"}
    # Deterministic: the same run again gives the same games.
    again = pitchlab.tournament(entrants=["py_rusher", "chaser", "py_still"], pairs=1,
                                minutes=3 / 60, seed=2, out=str(tmp_path / "u"), threads=1)
    assert list(again.games()["hash"]) == list(df["hash"])


def test_python_team_as_the_envs_opponent():
    env = pitchlab.Env(opponent="py_rusher", minutes=1 / 60)
    env.reset(seed=1)
    terminated = False
    while not terminated:
        terminated = env.step(np.zeros(10))[2]


def test_an_exception_in_decide_reaches_python():
    with pytest.raises(RuntimeError, match="py_broken.*decide.*no such robot"):
        pitchlab.play_match("py_broken", "idle", seed=1, minutes=1 / 60)


def test_a_simurosot_library_runs_in_its_host_from_python():
    # The loader looks for pitchlab-team-host beside the program (python3 here); the
    # package names the build tree's (PITCHLAB_TEAM_HOST) when it is imported.
    import os
    build = os.path.normpath(os.path.join(os.path.dirname(pitchlab.__file__), "..", ".."))
    lib = os.path.join(build, "sample_team.so")
    if not os.path.exists(lib):
        pytest.skip("no sample_team.so in the build tree")
    assert os.environ["PITCHLAB_TEAM_HOST"].endswith("pitchlab-team-host")
    game = pitchlab.play_match(f'simurosot(lib="{lib}")', "idle", seed=1, minutes=1 / 60)
    assert "forfeit" not in game


class NanWheels(pitchlab.Team):
    def decide(self, view):
        out = np.zeros((5, 2))
        if view.tick == 2:
            out[4, 1] = np.nan
        return out


pitchlab.register_team("py_nan", NanWheels)


def test_a_python_team_returning_nan_forfeits_as_a_cpp_team_does():
    game = pitchlab.play_match("idle", "py_nan", seed=1, minutes=2 / 60)
    assert game["forfeit"]["team"] == "away" and game["forfeit"]["tick"] == 2
    assert "py_nan" in game["forfeit"]["reason"]
    assert "robot 4, right wheel = nan" in game["forfeit"]["reason"]

"""pitchlab from Python: a gymnasium-style environment (Env, VectorEnv), teams written
in Python (Team, register_team), runs (run, tournament, tune), their games as pandas
DataFrames (read_games) and replay files as numpy arrays (read_replay). The layouts and measured speeds are in python/README.md."""

import os as _os


def _find_team_host():
    """SimuroSot libraries run in pitchlab-team-host, which the loader looks for beside
    the running program -- here python3 -- unless PITCHLAB_TEAM_HOST names it: name the
    one beside this package (the build tree's, or the installed one in <prefix>/bin)."""
    if _os.environ.get("PITCHLAB_TEAM_HOST"):
        return
    here = _os.path.dirname(_os.path.abspath(__file__))
    for rel in ("../../pitchlab-team-host", "../../../../bin/pitchlab-team-host"):
        path = _os.path.normpath(_os.path.join(here, rel))
        if _os.access(path, _os.X_OK):
            _os.environ["PITCHLAB_TEAM_HOST"] = path
            return


_find_team_host()

from . import _pitchlab as _core  # noqa: E402
from ._pitchlab import Replay, Strategy, View, seed_for  # noqa: E402
from .env import Env, VectorEnv
from .replays import read_replay
from .runs import RunResult, play_match, read_games, run, tournament, tune
from .spaces import Box
from .team import Team, register_team, registered_strategies

OBS_SIZE = _core.OBS_SIZE
ACTION_SIZE = _core.ACTION_SIZE

__all__ = [
    "Box", "Env", "Replay", "RunResult", "Strategy", "Team", "VectorEnv", "View",
    "OBS_SIZE", "ACTION_SIZE", "play_match", "read_games", "read_replay", "register_team",
    "registered_strategies", "run", "seed_for", "tournament", "tune",
]

# Registered with gymnasium only when it is installed (it is no Debian 12 package):
# gymnasium.make("pitchlab/Soccer-v0", opponent="chaser").
try:
    import gymnasium as _gymnasium
except ImportError:
    _gymnasium = None
if _gymnasium is not None:
    try:
        _gymnasium.register(id="pitchlab/Soccer-v0", entry_point="pitchlab.env:Env")
    except Exception:  # already registered (a reload)
        pass

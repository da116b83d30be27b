"""pitchlab from Python: a gymnasium-style environment (Env, VectorEnv), teams written
in Python (Team, register_team), runs (run, tournament, tune) and their games as pandas
DataFrames (read_games). The layouts and measured speeds are in python/README.md."""

from . import _pitchlab as _core
from ._pitchlab import Strategy, View, seed_for
from .env import Env, VectorEnv
from .runs import RunResult, play_match, read_games, run, tournament, tune
from .spaces import Box
from .team import Team, register_team, registered_strategies

OBS_SIZE = _core.OBS_SIZE
ACTION_SIZE = _core.ACTION_SIZE

__all__ = [
    "Box", "Env", "RunResult", "Strategy", "Team", "VectorEnv", "View", "OBS_SIZE",
    "ACTION_SIZE", "play_match", "read_games", "register_team", "registered_strategies",
    "run", "seed_for", "tournament", "tune",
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

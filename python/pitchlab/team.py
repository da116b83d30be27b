"""Teams written in Python.

    class MyTeam(pitchlab.Team):
        def decide(self, view):          # view: pitchlab.View, the team's own frame
            return np.zeros((5, 2))      # wheel speeds, normalised to [-1, 1]

    pitchlab.register_team("mine", MyTeam)
    pitchlab.tournament(entrants=["mine", "chaser"], pairs=2, minutes=1)

A registered team is a strategy like any other: "mine" is an entrant spec for match,
tournament and tuning runs (as opponent of tuning, not as the tuned strategy: it
declares no parameters). Each game makes its own instance (MyTeam()), calls
reset(seed) before kick-off and decide(view) every tick (60 per second of play).
Games run on TBB workers; each call into Python takes the GIL, so Python decisions
are serialised while the rest of the games runs in parallel.
"""

from . import _pitchlab as _core


class Team:
    """Base class of a team written in Python: override decide (and reset)."""

    def reset(self, seed):
        """Called before each match with the team's seed (for reproducible randomness)."""

    def decide(self, view):
        """Wheel speeds for the 5 robots: an array (5, 2) of (left, right), each in
        [-1, 1] of view.max_wheel_speed (clipped); row 0 is the goalkeeper."""
        raise NotImplementedError("a pitchlab.Team must define decide(self, view)")


def register_team(name, cls, summary=""):
    """Makes `cls` (a class, or any callable returning a team) the strategy `name`."""
    if not summary:
        doc = (getattr(cls, "__doc__", None) or "").strip()
        summary = doc.splitlines()[0] if doc else "a team written in Python"
    _core.register_team(name, cls, summary)


def registered_strategies():
    """The names of every registered strategy (C++ and Python), sorted."""
    return list(_core.registered_strategies())

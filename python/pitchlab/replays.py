"""Replay files (`pitchlab match --replay`, kept replays of a run) as numpy arrays."""

import os

from . import _pitchlab as _core


def read_replay(path, verify=False):
    """The replay file at `path` (a str or path) as a pitchlab.Replay: one row per tick
    of `tick`, `time`, `half`, `game_state`, `score`, `ball` (K, 2), `ball_vel` (K, 2),
    `robots` (K, 2, 5, 3: x, y, heading) and `robot_vel` (K, 2, 5, 3: vx, vy, angular
    velocity), world frame, m, m/s, rad, rad/s. A file of version 1 to 3 has no
    velocities: `has_velocities` is False and `ball_vel` / `robot_vel` are None. The
    CRC-32 is checked; `verify=True` also plays the match again from the header, as
    `pitchlab replay --verify` (required for a version 1 file, which has no checksum).
    Raises RuntimeError naming the file and what is wrong."""
    return _core.read_replay(os.fspath(path), bool(verify))

# Replay files from Python (read_replay): positions and, from version 4 on, velocities as
# numpy arrays, the stored values; a version 3 file reads without velocities.
import json

import numpy as np
import pytest

import pitchlab

V3 = "tests/engine/replay_v3/"  # written by the version 3 writer (tests/engine/replay_test.cc)


@pytest.fixture(scope="module")
def kept(tmp_path_factory):
    """A real game's replay, kept by a run (version 4), and that run's folder."""
    out = tmp_path_factory.mktemp("kept") / "t"
    pitchlab.tournament(entrants=["principle", "chaser"], pairs=1, minutes=0.2,
                        out=str(out), keep_replays="first:1", threads=1)
    return out / "replays" / "job-0.pitchreplay", out


def test_velocities_beside_the_positions(kept):
    path, out = kept
    r = pitchlab.read_replay(path)  # a pathlib.Path is fine
    assert r.version == 4 and r.has_velocities
    k = len(r)
    assert k == 720  # 0.2 minutes at 60 Hz
    assert r.ball.shape == r.ball_vel.shape == (k, 2)
    assert r.robots.shape == r.robot_vel.shape == (k, 2, 5, 3)
    assert r.ball_vel.dtype == r.robot_vel.dtype == np.float64
    assert list(r.tick) == list(range(1, k + 1))
    games = [json.loads(l) for l in (out / "games.jsonl").read_text().splitlines()[1:]]
    assert r.match_hash in {g["hash"] for g in games}
    # The stored units: whole mm/s and 0.01 rad/s, within the stored range.
    assert np.all(np.abs(r.robot_vel) <= np.array([32.767, 32.767, 327.67]))
    np.testing.assert_allclose(r.robot_vel[..., :2] * 1000,
                               np.round(r.robot_vel[..., :2] * 1000), atol=1e-6)
    np.testing.assert_allclose(r.robot_vel[..., 2] * 100,
                               np.round(r.robot_vel[..., 2] * 100), atol=1e-6)
    speed = np.hypot(r.robot_vel[..., 0], r.robot_vel[..., 1])
    assert speed.max() > 0.5 and np.abs(r.robot_vel[..., 2]).max() > 1.0
    assert np.hypot(r.ball_vel[:, 0], r.ball_vel[:, 1]).max() > 0.1
    # Velocities in the world frame, m/s: over a tick of play a robot moves about the
    # mean of its two velocities divided by the decision rate.
    hz = r.header["decision_hz"]
    play = (r.game_state[:-1] == 0) & (r.game_state[1:] == 0)
    moved = (r.robots[1:, :, :, :2] - r.robots[:-1, :, :, :2]) * hz
    mean = (r.robot_vel[1:, :, :, :2] + r.robot_vel[:-1, :, :, :2]) / 2
    err = np.linalg.norm(moved - mean, axis=-1)[play].sum()
    assert err < 0.1 * np.linalg.norm(mean, axis=-1)[play].sum()
    # The turn rate integrates to the heading change the same way, more loosely (turns
    # change fast within a tick: 13% here, against 100% or more for a wrong sign or unit).
    turn = np.angle(np.exp(1j * (r.robots[1:, :, :, 2] - r.robots[:-1, :, :, 2]))) * hz
    mean_turn = (r.robot_vel[1:, :, :, 2] + r.robot_vel[:-1, :, :, 2]) / 2
    assert np.abs(turn - mean_turn)[play].sum() < 0.25 * np.abs(mean_turn)[play].sum()


def test_a_version_3_file_has_positions_and_no_velocities():
    r = pitchlab.read_replay(V3 + "match.pitchreplay")
    assert r.version == 3 and not r.has_velocities
    assert r.ball_vel is None and r.robot_vel is None
    lines = [json.loads(l) for l in open(V3 + "match.jsonl")]
    assert r.header["home"]["name"] == lines[0]["home"]["name"] == "principle"
    assert r.match_hash == lines[0]["match_hash"]
    ticks = lines[1:]
    assert len(r) == len(ticks) == 36
    np.testing.assert_array_equal(r.ball, [t["ball"] for t in ticks])
    want = [[t["robots"]["home"], t["robots"]["away"]] for t in ticks]
    np.testing.assert_allclose(r.robots, want, atol=5e-7)  # headings: 6 decimals
    np.testing.assert_array_equal(r.score, [t["score"] for t in ticks])
    np.testing.assert_array_equal(r.half, [t["half"] for t in ticks])


def test_a_damaged_or_missing_file_is_an_error_naming_it(tmp_path, kept):
    data = bytearray(kept[0].read_bytes())
    data[len(data) // 2] ^= 0x10
    bad = tmp_path / "bad.pitchreplay"
    bad.write_bytes(bytes(data))
    with pytest.raises(RuntimeError, match="bad.pitchreplay.*bad checksum"):
        pitchlab.read_replay(bad)
    with pytest.raises(RuntimeError, match="missing.pitchreplay.*cannot open"):
        pitchlab.read_replay(tmp_path / "missing.pitchreplay")

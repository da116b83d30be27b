"""Runs from Python and their games as data.

    r = pitchlab.run("experiments/quick_look.toml", pairs=1, minutes=0.5, out="/tmp/q")
    r.summary["tournament"]["ratings"]; r.out_dir; r.games()  (a DataFrame)
    pitchlab.tournament(entrants=["mine", "chaser"], pairs=2, minutes=1)
    pitchlab.tune(strategy="principle", params=["k1"], opponents=["chaser"], ...)
    df = pitchlab.read_games("results/paper_replication")   # one row per game, flat columns

Every run is RunExperiment, as `pitchlab run` (the same folder: manifest.json,
games.jsonl, summary.json, summary.md, ...), and resumes the same way.
"""

import json
import os

import numpy as np

from . import _pitchlab as _core
from .env import match_settings


class RunResult:
    """What a run produced: kind, out_dir, summary (summary.json's content, a dict),
    markdown (summary.md), text (the console report), files, games_played,
    games_resumed, wall_seconds; games() reads games.jsonl as a DataFrame."""

    def __init__(self, d):
        self.kind = d["kind"]
        self.out_dir = d["out_dir"]
        self.summary = json.loads(d["summary"])
        self.markdown = d["markdown"]
        self.text = d["text"]
        self.files = list(d["files"])
        self.games_played = d["games_played"]
        self.games_resumed = d["games_resumed"]
        self.wall_seconds = d["wall_seconds"]

    def games(self):
        return read_games(self.out_dir)

    def __repr__(self):
        return (f"RunResult(kind={self.kind!r}, out_dir={self.out_dir!r}, "
                f"games_played={self.games_played}, games_resumed={self.games_resumed})")


def _settings_list(match, match_config):
    return match_settings(None, match, match_config)


def run(config, out=None, threads=0, pairs=0, minutes=0.0, match=None, progress=False,
        **match_config):
    """Runs the experiment config file `config` (TOML) into `out` (default
    results/<stem>); pairs, minutes and match conditions override the file's."""
    return RunResult(_core.run_file(os.fspath(config), out or "", int(threads), int(pairs),
                                    float(minutes), _settings_list(match, match_config),
                                    bool(progress)))


def _toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        f = float(v)
        if not np.isfinite(f):
            raise ValueError(f"not a finite number: {v!r}")
        return repr(f)
    if isinstance(v, str):
        return json.dumps(v)  # a TOML basic string
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise ValueError(f"cannot write {v!r} into an experiment config")


def _toml(top, sections):
    lines = [f"{k} = {_toml_value(v)}" for k, v in top.items() if v is not None]
    for name, table in sections.items():
        if not table:
            continue
        lines.append(f"\n[{name}]")
        lines += [f"{k} = {_toml_value(v)}" for k, v in table.items() if v is not None]
    return "\n".join(lines) + "\n"


def _run_text(kind, top, sections, out, threads, progress, call):
    text = _toml(dict(kind=kind, **top), sections)
    return RunResult(_core.run_text(text, kind, out, int(threads), bool(progress),
                                    "python: " + call))


def _match_table(match, match_config):
    table = dict(match or {})
    for k, v in match_config.items():
        table[k.replace("__", ".")] = v
    return table


def tournament(entrants, pairs=10, seed=1, minutes=10.0, out="results/tournament",
               threads=0, gauntlet=False, candidates=1, anchor="", title="",
               keep_replays="", match=None, progress=False, **match_config):
    """A round robin (or gauntlet) between `entrants` (specs; Python teams by the name
    they were registered under), as `pitchlab tournament`."""
    tour = {"entrants": list(entrants), "gauntlet": bool(gauntlet),
            "candidates": int(candidates), "anchor": anchor or None}
    top = {"title": title or None, "seed": int(seed), "pairs": int(pairs),
           "minutes": float(minutes), "keep_replays": keep_replays or None}
    return _run_text("tournament", top, {"match": _match_table(match, match_config),
                                         "tournament": tour},
                     out, threads, progress, f"tournament(entrants={list(entrants)!r})")


def tune(strategy, params, opponents, seed=1, pairs=4, minutes=2.0, out="results/tune",
         threads=0, title="", match=None, progress=False, **tune_options):
    """Tunes `strategy`'s `params` against `opponents`, as a config of kind "tune"
    (every key of its [tune] section may be given: weights, objective, algorithm,
    budget_games, validation_pairs, ...; experiments/README.md)."""
    section = {"strategy": strategy, "params": list(params),
               "opponents": list(opponents), **tune_options}
    top = {"title": title or None, "seed": int(seed), "pairs": int(pairs),
           "minutes": float(minutes)}
    return _run_text("tune", top, {"match": _match_table(match, {}), "tune": section},
                     out, threads, progress, f"tune(strategy={strategy!r})")


def play_match(home, away, seed=1, minutes=5.0, match=None, **match_config):
    """One game played by the C++ runner, as its games.jsonl line (a dict)."""
    return json.loads(_core.play_match(home, away, int(seed),
                                       match_settings(minutes, match, match_config)))


def _flatten(record, prefix, out):
    for key, value in record.items():
        if prefix == "" and key == "crc":
            continue
        name = key if prefix == "" and key == "stats" else prefix + key
        if prefix == "" and key == "stats" and isinstance(value, dict):
            _flatten(value, "", out)  # stats.home.goals -> home.goals
        elif isinstance(value, dict):
            _flatten(value, name + ".", out)
        elif prefix == "" and key == "score" and isinstance(value, list) and len(value) == 2:
            out["score.home"], out["score.away"] = value
        elif isinstance(value, list):
            out[name] = json.dumps(value)
        else:
            out[name] = value


def _is_seed(name):
    return name == "seed" or name.endswith(".seed") or name.endswith("_seed")


def _column(name, values, pd):
    present = [v for v in values if v is not None]
    if present and all(isinstance(v, int) and not isinstance(v, bool) for v in present):
        # Seeds are uint64 whatever their values, so that two runs' frames concatenate
        # without a seed turning into float64 (int64 + uint64 does).
        unsigned = _is_seed(name) or max(present) > np.iinfo(np.int64).max
        if len(present) == len(values):
            return np.array(values, dtype=np.uint64 if unsigned else np.int64)
        return pd.array(values, dtype="UInt64" if unsigned else "Int64")
    return values


def read_games(path, strict=True):
    """games.jsonl (or games.jsonl.gz, or a run folder holding either: the plain one
    when both are there) as a pandas DataFrame: one row per game,
    the header left out (in df.attrs["header"]), statistics flattened ("home.goals",
    "away.fouls.goalkeeper_charge"), the score as score.home / score.away, seeds always
    as exact uint64 (whatever their values, so that frames of two runs concatenate
    without a seed becoming float64). Every line's checksum is checked by the C++ reader; a bad record raises
    ValueError (strict=False: the good lines before it, and df.attrs["problem"])."""
    try:
        import pandas as pd
    except ImportError:
        raise ImportError("pitchlab.read_games needs pandas (Debian: apt-get install "
                          "python3-pandas)") from None
    path = os.fspath(path)
    if os.path.isdir(path):
        plain = os.path.join(path, "games.jsonl")
        compressed = plain + ".gz"
        path = compressed if not os.path.exists(plain) and os.path.exists(compressed) \
            else plain
    header, lines, problem = _core.read_stream(path)
    if problem and strict:
        raise ValueError(problem + " (read_games(..., strict=False) loads the good lines "
                         "before it)")
    rows = []
    for line in lines:
        flat = {}
        _flatten(json.loads(line), "", flat)
        rows.append(flat)
    columns = {}
    for row in rows:
        for k in row:
            columns.setdefault(k, None)
    data = {k: _column(k, [row.get(k) for row in rows], pd) for k in columns}
    df = pd.DataFrame(data, columns=list(columns))
    df.attrs["header"] = json.loads(header) if header else None
    df.attrs["problem"] = problem
    return df

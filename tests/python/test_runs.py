# Runs from Python (run, tune) and their games as a DataFrame (read_games): one row per
# game, flat columns, exact uint64 seeds, checksums checked by the C++ reader.
import json
import shutil

import numpy as np
import pytest

import pitchlab

pd = pytest.importorskip("pandas")


def test_run_a_config_file_with_overrides(tmp_path):
    r = pitchlab.run("experiments/quick_look.toml", pairs=1, minutes=0.02,
                     out=str(tmp_path / "q"), threads=2)
    assert r.kind == "tournament" and r.out_dir == str(tmp_path / "q")
    assert r.games_played == 12  # 4 entrants: 6 encounters x 2
    assert isinstance(r.summary, dict) and "tournament" in r.summary
    assert "summary.json" in r.files
    on_disk = json.loads((tmp_path / "q" / "summary.json").read_text())
    assert set(on_disk) == set(r.summary)
    again = pitchlab.run("experiments/quick_look.toml", pairs=1, minutes=0.02,
                         out=str(tmp_path / "q"))
    assert again.games_resumed == 12 and again.games_played == 0


def test_read_games_flat_exact_and_checked(tmp_path, source_dir):
    src = source_dir / "results" / "paper_replication" / "games.jsonl"
    df = pitchlab.read_games(src)
    lines = src.read_text().splitlines()
    assert len(df) == len(lines) - 1  # the header is not a row
    assert df.attrs["header"]["type"] == "pitchlab_games"
    first = json.loads(lines[1])
    assert df["seed"].dtype == np.uint64
    assert int(df["seed"][0]) == first["seed"]
    # A seed above 2^63 survives exactly (no float64, no int64 on the way).
    big = next(i for i, l in enumerate(lines[1:]) if json.loads(l)["seed"] >= 2**63)
    assert int(df["seed"][big]) == json.loads(lines[1 + big])["seed"] >= 2**63
    assert [int(s) for s in df["seed"]] == [json.loads(l)["seed"] for l in lines[1:]]
    for col in ["job", "home", "away", "score.home", "score.away", "hash", "home.goals",
                "away.fouls.goalkeeper_charge", "home.mode_share.attack"]:
        assert col in df.columns, col
    assert "crc" not in df.columns and "stats" not in df.columns
    assert df["score.home"][0] == first["score"][0]
    assert df["home.goals"][0] == first["stats"]["home"]["goals"]
    # A damaged line is refused by its checksum.
    bad = tmp_path / "games.jsonl"
    text = src.read_text().splitlines(keepends=True)
    text[3] = text[3].replace('"goals":', '"goals": ', 1)
    bad.write_text("".join(text[:6]))
    with pytest.raises(ValueError, match="games.jsonl:4"):
        pitchlab.read_games(bad)
    partial = pitchlab.read_games(bad, strict=False)
    assert len(partial) == 2 and partial.attrs["problem"]


def test_seeds_are_uint64_whatever_their_values(tmp_path, source_dir):
    # A run whose seeds all fit int64 still reads them as uint64, so concatenating it
    # with a run that has larger ones keeps every seed exact (int64 + uint64 would give
    # float64 and corrupt them).
    small = None
    for seed in range(1, 40):
        r = pitchlab.tournament(entrants=["idle", "wall"], pairs=1, minutes=0.01,
                                seed=seed, out=str(tmp_path / f"t{seed}"), threads=1)
        df = r.games()
        if all(int(s) < 2**63 for s in df["seed"]):
            small = df
            break
    assert small is not None, "no run with seeds below 2^63 in 39 tries"
    assert small["seed"].dtype == np.uint64
    big = pitchlab.read_games(source_dir / "results" / "paper_replication")
    assert big["seed"].dtype == np.uint64 and int(big["seed"].max()) >= 2**63
    both = pd.concat([small, big], ignore_index=True)
    assert both["seed"].dtype == np.uint64
    assert [int(s) for s in both["seed"]] == ([int(s) for s in small["seed"]] +
                                              [int(s) for s in big["seed"]])


def test_read_games_of_a_compressed_stream(tmp_path, source_dir):
    # A committed result too large to commit plain keeps games.jsonl.gz (`pitchlab
    # compress`): read_games reads it, file or folder, as the plain stream.
    import gzip
    src = source_dir / "results" / "paper_replication" / "games.jsonl"
    folder = tmp_path / "run"
    folder.mkdir()
    (folder / "games.jsonl.gz").write_bytes(gzip.compress(src.read_bytes()))
    plain = pitchlab.read_games(src)
    for path in [folder, folder / "games.jsonl.gz"]:
        df = pitchlab.read_games(path)
        assert df.attrs["header"] == plain.attrs["header"]
        assert df.equals(plain)


def test_tune_from_python(tmp_path):
    r = pitchlab.tune(strategy="chaser", params=["keeper_line"], opponents=["idle"],
                      pairs=1, minutes=0.01, out=str(tmp_path / "tune"), threads=2,
                      budget_games=8, validation_pairs=2, algorithm="random",
                      population=2)
    assert r.kind == "tune" and r.games_played > 0
    assert "tune" in r.summary


def test_read_games_without_pandas_says_what_to_install(monkeypatch, source_dir):
    import sys
    monkeypatch.setitem(sys.modules, "pandas", None)  # `import pandas` now fails
    with pytest.raises(ImportError, match="python3-pandas"):
        pitchlab.read_games(source_dir / "results" / "paper_replication")

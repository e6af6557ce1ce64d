"""A corpus of malformed inputs (tests/data/bad/): each one exit 2, a located message, no traceback.

Each corpus file's first line is `# expect: <text the error must contain>`. `problem-*.yaml` files
are problem files, checked through a run config that names them; `run-*.yaml` and `sweep-*.yaml`
are checked as they are. A few inputs that cannot be written as text files are made here.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from click.testing import CliRunner

from tampbench.cli.main import cli
from tests.paths import DATA

BAD = DATA / "bad"
CORPUS = sorted(BAD.glob("*.yaml"))


def expected(path: Path) -> str:
    first = path.read_text(encoding="utf-8").splitlines()[0]
    assert first.startswith("# expect: "), f"{path.name}: the first line must say what to expect"
    return first.removeprefix("# expect: ")


def refused(config: Path) -> str:
    result = CliRunner().invoke(cli, ["check", str(config)])
    assert result.exit_code == 2, result.output
    assert "Traceback" not in result.output
    assert result.exception is None or isinstance(result.exception, SystemExit)  # nothing escaped
    return result.output


def run_config_for(problem: Path, folder: Path) -> Path:
    config = folder / "run.yaml"
    config.write_text(f"problem: {problem}\n", encoding="utf-8")
    return config


def test_the_corpus_is_there() -> None:
    assert len(CORPUS) >= 20


@pytest.mark.parametrize("path", CORPUS, ids=[p.stem for p in CORPUS])
def test_a_bad_input_is_a_located_error(path: Path, tmp_path: Path) -> None:
    config = run_config_for(path, tmp_path) if path.name.startswith("problem-") else path
    output = refused(config)
    assert expected(path) in output
    assert path.name in output  # the file the error is in


def test_a_binary_file_is_refused(tmp_path: Path) -> None:
    problem = tmp_path / "binary.yaml"
    problem.write_bytes(b"domain: \xff\xfe\x00\x81\n")
    assert "binary.yaml: not UTF-8 text" in refused(run_config_for(problem, tmp_path))


def test_deep_nesting_is_refused(tmp_path: Path) -> None:
    problem = tmp_path / "deep.yaml"
    problem.write_text("domain: cluttered-table-v0\ntable: " + "[" * 20000 + "]" * 20000 + "\n")
    assert "deep.yaml: nested too deeply to read" in refused(run_config_for(problem, tmp_path))

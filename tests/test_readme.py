from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _commands(text: str) -> list[str]:
    return [line.strip() for line in text.splitlines()
            if "python3 -m venv" in line and not line.lstrip().startswith("#")]


def test_ci_runs_the_readme_test_command():
    readme = _commands((ROOT / "README.md").read_text())
    ci = _commands((ROOT / ".ci" / "run").read_text())
    assert len(readme) == 2, "the README gives exactly two set-up commands"
    assert ci == [readme[1]]
    assert "pytest" in readme[1] and "terrasketch serve" in readme[0]
    assert "apt-get install" in readme[1] and "chromium" in readme[1]   # the browser tests need it

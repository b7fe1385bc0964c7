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


def test_readme_says_what_python_and_how_to_reach_the_venv_before_bare_commands():
    import tomllib
    text = (ROOT / "README.md").read_text()
    spec = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["requires-python"]
    first_setup = text.index("python3 -m venv")
    setup = text.index("## Set-up")
    usage = text.index("## The app")   # where the bare `terrasketch ...` commands start
    assert spec == ">=3.11,<3.14"
    assert setup < text.index("Python 3.11, 3.12 or 3.13") < first_setup
    assert setup < text.index("source .venv/bin/activate") < usage


def test_the_readme_python_example_runs_on_the_shipped_model(tmp_path, monkeypatch):
    """The README's Python block, run as written on real held-out maps."""
    import re

    import numpy as np
    from PIL import Image

    from terrasketch.app.context import Samples
    from terrasketch.geo import read_dem
    text = (ROOT / "README.md").read_text()
    block = next(b for b in re.findall(r"```python\n(.*?)```", text, re.S) if "to_dem" in b)
    maps = Samples().maps
    for name, m in (("sketch.png", maps[0]), ("a.png", maps[1]), ("b.png", maps[2])):
        Image.fromarray(m).save(tmp_path / name)
    monkeypatch.chdir(tmp_path)
    scope: dict = {}
    exec(compile(block, "README.md", "exec"), scope)
    assert len(scope["variants"]) == 4 and len(scope["frames"]) == 5
    tif = read_dem(tmp_path / "terrain.tif")
    assert tif.elevation.dtype == np.float32
    assert np.nanmin(tif.elevation) == 200 and np.nanmax(tif.elevation) == 2400
    unity = read_dem(tmp_path / "terrain.r16")
    assert unity.shape == (129, 129) and (tmp_path / "terrain.r16.json").is_file()

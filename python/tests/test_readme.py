"""The README's Python example runs as printed and reaches t_f = 1.8016 s."""

import pathlib

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"


def test_readme_python_example():
    text = README.read_text()
    section = text.split("\n## Python\n", 1)[1].split("\n## ", 1)[0]
    code = section.split("```python\n", 1)[1].split("```", 1)[0]
    scope = {}
    exec(compile(code, str(README), "exec"), scope)
    assert scope["failed"] is False
    assert scope["t"].shape == (40, 1)
    assert abs(scope["t"][-1, 0] - 1.8016) < 1e-4

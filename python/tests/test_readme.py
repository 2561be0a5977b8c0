"""The README's example runs as written."""

import pathlib
import re


def test_the_readme_example_runs():
    readme = (pathlib.Path(__file__).parent.parent / "README.md").read_text()
    (example,) = re.findall(r"```python\n(.*?)```", readme, re.S)
    exec(compile(example, "README.md", "exec"), {})

"""docs/python.md's examples run as written: every ```python block, in order,
in one namespace, from the repository's root (as the document says)."""

import re

from conftest import REPOSITORY


def test_the_examples_of_docs_python_md_run(monkeypatch, capsys):
    text = (REPOSITORY / "docs" / "python.md").read_text()
    blocks = re.findall(r"^```python\n(.*?)^```$", text, flags=re.M | re.S)
    assert len(blocks) >= 6
    monkeypatch.chdir(REPOSITORY)
    namespace = {"__name__": "__main__"}
    for number, block in enumerate(blocks, 1):
        exec(compile(block, "docs/python.md, example %d" % number, "exec"), namespace)
    printed = capsys.readouterr().out
    assert "ValueError: a bug" in printed
    assert "m/s" in printed

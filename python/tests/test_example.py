"""examples/census.py (the README's example) runs, and prints the census the CLI
computes for the same arrays."""

import collections
import runpy
import sys
from pathlib import Path

from helpers import ROOT, SPLIT, cli_census, cli_outcome

SCRIPT = Path(__file__).resolve().parents[1] / "examples" / "census.py"


def describe(outcome):
    """The CLI's wording of an outcome in its census table."""
    tag, entry, cls, entries = cli_outcome(outcome)
    return {
        "found": f"entry {entry}",
        "known_class": f"beyond bounds, class {cls} (entries {', '.join(entries)})",
        "new": "beyond bounds, new class",
        "missing": "MISSING",
        "unchecked": "unchecked",
        "uncatalogued": "no catalogue kind yet",
    }[tag]


def test_census_example(tmp_path, capsys, monkeypatch):
    # As the README runs it: no argument, the default catalogue (the complete
    # published one, every kind of the boundary included).
    monkeypatch.delenv("REEBCAT_CATALOG", raising=False)
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "no-data-home"))
    monkeypatch.setattr(sys, "argv", [str(SCRIPT)])
    ran = runpy.run_path(str(SCRIPT), run_name="__main__")
    lines = capsys.readouterr().out.rstrip("\n").splitlines()
    assert lines[-1] == repr(ran["census"])
    assert ran["catalog"].path == str(SPLIT)
    # The script's own arrays, classified by the CLI, tallied here.
    js = cli_census(tmp_path, ran["points"], ran["tetrahedra"], ran["f"], ran["g"], catalog=SPLIT)
    rows = collections.Counter()
    for it in js["items"]:
        kind = f"{it['kind']} {','.join(map(str, it['params']))} {it['jacobi_type']}"
        rows[(kind, it["signature"] or "", describe(it["outcome"]))] += 1
    expected = [f"{n:>5}  {kind:<24} {what:<28} {sig}" for (kind, sig, what), n in sorted(rows.items())]
    assert lines[:-1] == expected
    assert any(" entry " in line for line in expected)
    # Every record is looked up: no kind the catalogue lacks (issue 26, item 2).
    assert not any("no catalogue kind yet" in line for line in lines)
    assert ran["census"].uncatalogued == 0


def test_readme_shows_the_example():
    body = SCRIPT.read_text().split("\n", 1)[1]  # without the docstring line
    assert f"```python\n{body}```" in (ROOT / "README.md").read_text()

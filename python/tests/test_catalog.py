"""Catalog.load and lookup against the CLI's `lookup`, and lookups that must
round-trip through the entries' own data."""

import json

import pytest

import reebcat
from helpers import CATALOG, ROOT, SPLIT, cli


def cli_ids(*query):
    p = cli("lookup", "--catalog", CATALOG, *query, ok=(0, 1))
    if p.returncode == 1:
        assert p.stdout.strip() == "not in the catalogue"
        return []
    return [line.split()[0] for line in p.stdout.splitlines()]


def ids(entries):
    return [e.id for e in entries]


def test_json_and_binary_catalogues_agree(catalog):
    js = reebcat.Catalog.load(ROOT / "catalog" / "v2" / "catalogue.json")
    assert len(js) == len(catalog) > 0
    assert js.entries == catalog.entries
    assert js.bounds == catalog.bounds and js.schema_version == catalog.schema_version == 2


def test_summary_counts_match_cli(catalog):
    # `catalog summary` prints the number of entries; count kinds here.
    out = cli("catalog", "summary", CATALOG).stdout
    assert str(len(catalog)) in out
    for kind in ("edge", "crossing", "vertex"):
        assert any(e.kind == kind for e in catalog.entries)


def test_every_entry_is_found_by_its_signature_and_representative(catalog):
    for e in catalog.entries:
        assert catalog.entry(e.id) == e
        found = catalog.lookup(e.signature)
        assert e in found and all(x.class_id == e.class_id for x in found)
        domain, dtp, pairing = e.representative
        text = ",".join(f"{a}-{b}" for a, b in pairing)
        if e.kind == "vertex":
            assert e in catalog.lookup(vertex=domain, dtp=dtp, pairing=text)
        elif e.kind == "edge":
            assert e in catalog.lookup(edge=e.params[0], pairing=text)


@pytest.mark.parametrize(
    "query",
    [
        ("--edge", "2", "--pairing", "0-1,2-3"),
        ("--edge", "2", "--pairing", "0-2,1-3"),
        ("--edge", "3", "--pairing", "0-3,1-4,2-5"),
        ("--edge", "0", "--pairing", ""),
        ("--edge", "1", "--pairing", "0-1"),
        ("--signature", "R[0-1] J0:2@0 R[0-0,1-0] J2:1"),
        ("--signature", "R[0-0] J2:1 R[0-0,0-0] J2:1"),
    ],
)
def test_lookup_matches_cli(catalog, query):
    flags = dict(zip(query[::2], query[1::2]))
    if "--edge" in flags:
        got = catalog.lookup(edge=int(flags["--edge"]), pairing=flags["--pairing"])
    else:
        got = catalog.lookup(flags["--signature"])
    assert ids(got) == cli_ids(*query)


def test_vertex_lookup_matches_cli(catalog):
    vertices = [e for e in catalog.entries if e.kind == "vertex"]
    for e in vertices[:: max(1, len(vertices) // 4)][:4]:
        domain, dtp, pairing = e.representative
        text = ",".join(f"{a}-{b}" for a, b in pairing)
        got = catalog.lookup(vertex=domain, dtp=dtp, pairing=text)
        assert ids(got) == cli_ids("--vertex", domain, "--dtp", dtp, "--pairing", text)
        assert e.id in ids(got)


def test_an_edge_beyond_the_file_is_answered_by_the_theorem_as_in_the_cli(catalog):

    # Type 12: beyond the published file's edge degree; a pairing, and none.
    pairing = ",".join(f"{2 * i + 1}-{(2 * i + 2) % 24}" for i in range(12))
    got = catalog.lookup(edge=12, pairing=pairing)
    js = json.loads(cli("lookup", "--catalog", CATALOG, "--edge", "12", "--pairing", pairing, "--json").stdout)
    assert got and ids(got) == [e["id"] for e in js]
    every = json.loads(cli("lookup", "--catalog", CATALOG, "--edge", "12", "--json").stdout)
    assert ids(catalog.lookup(edge=12)) == [e["id"] for e in every] and len(every) > 1


def test_the_split_form_answers_as_the_cli_from_its_index(catalog):
    """The complete published catalogue (the split form, read through its index)
    answers entry and lookup queries as the CLI does, degree 9 included, and
    holds every entry of the single file."""
    split = reebcat.Catalog.load(SPLIT)
    assert len(split) > len(catalog)
    assert split.bounds["vertex_degree"] == 9
    for e in catalog.entries[:: max(1, len(catalog) // 200)]:
        assert split.entry(e.id) == e
    nine = json.loads(cli("lookup", "--catalog", SPLIT, "--edge", "4", "--pairing", "0-1,2-3,4-5,6-7", "--json").stdout)
    got = split.lookup(edge=4, pairing="0-1,2-3,4-5,6-7")
    assert [e.id for e in got] == [e["id"] for e in nine]
    assert any(e.id.startswith("V9-") for e in got)
    for e in got:
        shown = json.loads(cli("show", e.id, "--catalog", SPLIT, "--json").stdout)
        assert (shown["name"], shown["signature"]["text"]) == (e.name, e.signature)


def test_the_default_catalogue_is_the_complete_one(monkeypatch, tmp_path):
    monkeypatch.delenv("REEBCAT_CATALOG", raising=False)
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "none"))
    assert reebcat.Catalog.load().path == str(SPLIT)
    monkeypatch.setenv("REEBCAT_CATALOG", str(CATALOG))
    assert reebcat.Catalog.load().path == str(CATALOG)
    monkeypatch.setenv("REEBCAT_CATALOG", str(tmp_path / "missing"))
    with pytest.raises(reebcat.ReebcatError, match="REEBCAT_CATALOG="):
        reebcat.Catalog.load()

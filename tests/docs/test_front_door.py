"""The README is a front door and the docs speak of the software as it is: the README stays within 200 lines and
keeps the two commands and the picture; README and docs carry no dates or history words (how a figure evolved is
the changelog's, by version); the changelog's newest version is the one CMake's project() declares."""
import glob
import os
import re

import pytest

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))


def read(path):
    with open(os.path.join(ROOT, path)) as f:
        return f.read()


def cmake_version():
    return re.search(r"project\(knotspan VERSION (\d+\.\d+\.\d+)", read("CMakeLists.txt")).group(1)


def test_the_readme_is_at_most_200_lines():
    assert len(read("README.md").splitlines()) <= 200


def test_the_readme_keeps_the_two_commands_and_the_picture():
    readme = read("README.md")
    assert re.search(r"^bash scripts/run-main\.sh\b", readme, re.M)
    assert re.search(r"^bash scripts/run-tests\.sh\b", readme, re.M)
    assert "](renders/examples/kitchen_task0.png)" in readme


@pytest.mark.parametrize("document", ["README.md"] + sorted(glob.glob("docs/*.md", root_dir=ROOT)))
def test_readme_and_docs_carry_no_dates_or_history_words(document):
    text = read(document)
    assert not re.search(r"\bsessions?\b", text, re.I), document
    assert not re.search(r"\b20\d\d-\d\d-\d\d\b", text), document


def test_the_changelog_is_by_version_newest_first_and_starts_at_the_cmake_version():
    entries = re.findall(r"^## \[?(\d+)\.(\d+)\.(\d+)\]? — (\d\d\d\d-\d\d-\d\d)$", read("CHANGELOG.md"), re.M)
    assert entries, "CHANGELOG.md: no '## x.y.z — YYYY-MM-DD' headings"
    assert "%s.%s.%s" % entries[0][:3] == cmake_version()
    versions = [tuple(int(x) for x in e[:3]) for e in entries]
    assert versions == sorted(versions, reverse=True) and len(set(versions)) == len(versions)
    dates = [e[3] for e in entries]
    assert dates == sorted(dates, reverse=True)


def test_every_find_package_in_the_docs_and_the_example_asks_for_this_version():
    major_minor = ".".join(cmake_version().split(".")[:2])
    paths = ["README.md", "examples/cpp/CMakeLists.txt"] + sorted(glob.glob("docs/*.md", root_dir=ROOT))
    asked = {path: re.findall(r"find_package\(knotspan (\d+\.\d+)", read(path)) for path in paths}
    assert asked["examples/cpp/CMakeLists.txt"] == [major_minor]
    for path, versions in asked.items():
        assert all(v == major_minor for v in versions), (path, versions)

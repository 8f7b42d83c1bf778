"""The documentation holds together: every relative link in README.md, CHANGELOG.md and the pages under docs/
(and the folder READMEs) points at a file that exists, and a link to a heading at a heading that exists."""
import glob
import os
import re

import pytest

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
LINK = re.compile(r"(?<!!)\[[^\]]*\]\(([^)\s]+)\)|!\[[^\]]*\]\(([^)\s]+)\)")


def documents():
    paths = ["README.md", "CHANGELOG.md"] + sorted(glob.glob("docs/*.md", root_dir=ROOT))
    paths += sorted(glob.glob("*/README.md", root_dir=ROOT)) + sorted(glob.glob("examples/*/README.md", root_dir=ROOT))
    return paths


def without_code(text):
    """The text outside fenced code blocks and inline code spans, where a bracket is no link."""
    text = re.sub(r"^```.*?^```", "", text, flags=re.M | re.S)
    return re.sub(r"`[^`\n]*`", "", text)


def anchors(path):
    """GitHub's heading anchors: lower case, punctuation but '-' and '_' dropped, spaces as '-'."""
    with open(path) as f:
        text = re.sub(r"^```.*?^```", "", f.read(), flags=re.M | re.S)
    found = set()
    for heading in re.findall(r"^#{1,6} (.+)$", text, re.M):
        slug = re.sub(r"[^\w\- ]", "", heading.strip().lower().replace("`", "")).replace(" ", "-")
        found.add(slug)
    return found


def test_the_documents_are_found():
    assert {"README.md", "CHANGELOG.md", "docs/method.md", "docs/benchmarks.md"} <= set(documents())


@pytest.mark.parametrize("document", documents())
def test_every_relative_link_points_at_an_existing_file(document):
    with open(os.path.join(ROOT, document)) as f:
        text = without_code(f.read())
    links = [a or b for a, b in LINK.findall(text)]
    for link in links:
        if re.match(r"[a-z]+:", link):  # https:, mailto:
            continue
        target, _, anchor = link.partition("#")
        path = os.path.normpath(os.path.join(ROOT, os.path.dirname(document), target)) if target else \
            os.path.join(ROOT, document)
        assert os.path.exists(path), "%s: link %s: no such file" % (document, link)
        if anchor and path.endswith(".md"):
            assert anchor in anchors(path), "%s: link %s: no such heading" % (document, link)

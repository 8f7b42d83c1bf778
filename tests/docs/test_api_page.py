"""The C++ API is documented where it is declared: every function the public headers (include/knotspan/) expose
at namespace scope carries a Doxygen comment (/// before it or ///< after it), and docs/api.md is the page
scripts/api_page.py generates from those comments."""
import importlib.util
import os
import re

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
_spec = importlib.util.spec_from_file_location("api_page", os.path.join(ROOT, "scripts", "api_page.py"))
api_page = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(api_page)

FUNCTION = re.compile(r"^(inline |static |\[\[noreturn\]\] )*[A-Za-z_][\w:<>,*&\s]*[\s*&]\**~?\w+\(")


def undocumented_functions():
    missing = []
    for header in api_page.public_headers():
        for internal in api_page.exposed(header):
            lines = api_page.read(internal).split("\n")
            depth = 0
            for i, line in enumerate(lines):
                code = re.sub(r"//.*$", "", line)
                if depth == 0 and FUNCTION.match(line) and not line.startswith("#"):
                    documented = "///<" in line or (i > 0 and lines[i - 1].strip().startswith("///"))
                    if not documented:
                        missing.append(f"{internal}:{i + 1}: {line.strip()}")
                if not re.match(r"^\s*namespace\b", code):
                    depth += code.count("{") - code.count("}")
    return missing


def test_every_exposed_function_is_documented_where_it_is_declared():
    assert undocumented_functions() == []


def test_every_header_a_public_header_includes_is_on_the_page():
    page = api_page.page()
    for header in api_page.public_headers():
        assert f"## `knotspan/{header}`" in page
        for internal in api_page.exposed(header):
            assert os.path.exists(os.path.join(ROOT, internal)), internal


def test_the_entry_points_are_on_the_page_with_their_documentation():
    page = api_page.page()
    for entry in ["Plan plan(const PlanRequest& request)", "Plan replan(", "VerifyReport verify(",
                  "VerifyReport execute_and_verify(", "static RobotModel load(", "static Scene load(",
                  "static World load(", "void rnea(", 'const char* version()']:
        line = next((l for l in page.split("\n") if entry in l), None)
        assert line is not None, entry
        assert re.search(r"`: \S", line), line  # documented


def test_the_page_is_what_the_headers_give():
    with open(os.path.join(ROOT, "docs", "api.md")) as f:
        assert f.read() == api_page.page(), "docs/api.md is stale: run scripts/api_page.py"

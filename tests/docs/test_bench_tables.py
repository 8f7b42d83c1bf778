"""The benchmark tables of README.md and docs/benchmarks.md are what scripts/bench_tables.py computes from the
committed data in docs/bench/, and that computation is the bench's own: each folder's summary.md, written by
`knotspan bench` from the same runs.csv, states the same success rates, quantiles, N_eval and MuJoCo passes."""
import importlib.util
import os
import re
import shutil

import pytest

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
_spec = importlib.util.spec_from_file_location("bench_tables", os.path.join(ROOT, "scripts", "bench_tables.py"))
bench_tables = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bench_tables)


def test_every_table_in_the_docs_is_what_its_data_gives():
    assert bench_tables.differences() == []


def summaries():
    """(folder, runs file, summary file) for every folder whose summary.md the bench wrote from its runs."""
    found = []
    for folder, _, files in os.walk(bench_tables.BENCH):
        for f in sorted(files):
            m = re.fullmatch(r"runs(_\w+)?\.csv", f)
            summary = "summary%s.md" % (m.group(1) or "") if m else None
            if summary and summary in files:
                found.append((os.path.relpath(folder, bench_tables.BENCH), f, summary))
    return sorted(found)


def summary_table(path):
    """{row name: {column label: cell}} of a summary.md's table."""
    with open(path) as f:
        lines = [line.rstrip("\n") for line in f if line.startswith("|")]
    labels = [c.strip() for c in lines[0].strip("|").split("|")][1:]
    table = {}
    for line in lines[2:]:
        cells = [c.strip() for c in line.strip("|").split("|")]
        table[cells[0]] = dict(zip(labels, cells[1:]))
    return table


def test_the_folders_with_a_summary_are_found():
    assert len(summaries()) >= 20


@pytest.mark.parametrize("folder,runs_file,summary_file", summaries())
def test_the_statistics_are_those_of_the_bench_summary(folder, runs_file, summary_file):
    table = summary_table(os.path.join(bench_tables.BENCH, folder, summary_file))
    rows = bench_tables.load_runs(folder, runs_file)
    pairs = bench_tables.columns(rows)
    one_solver = len({solver for solver, _ in pairs}) == 1
    for solver, method in pairs:
        label = method if one_solver else "%s (%s)" % (method, solver)
        s = bench_tables.Stats(bench_tables.select(rows, solver, method))
        g = bench_tables.g
        assert table["success (true limits, 10x re-sampled)"][label] == bench_tables.pct(s.ok, s.n), label
        assert table["compute time median [q1, q3] (s)"][label] == "%s [%s, %s]" % (
            g(s.median()), g(bench_tables.quantile(s.compute, 0.25)), g(bench_tables.quantile(s.compute, 0.75))), label
        assert table["compute time p95 (s)"][label] == g(s.p95()), label
        assert table["median duration T of successful runs (s)"][label] == g(s.median_t(), 4), label
        assert int(table["N_eval (mean)"][label]) == int(s.n_eval_mean + 0.5), label
        mujoco = table.get("successful plans that pass the MuJoCo verifier")
        if mujoco:
            assert mujoco[label] == "%d/%d" % (s.passed, s.executed), label
        else:
            assert s.executed == 0, label


def test_the_quantile_interpolates_between_order_statistics():
    assert bench_tables.quantile([3.0, 1.0, 2.0, 4.0], 0.5) == pytest.approx(2.5)
    assert bench_tables.quantile([1.0, 2.0, 3.0, 4.0, 5.0], 0.95) == pytest.approx(4.8)
    assert bench_tables.quantile([7.0], 0.95) == 7.0


def copy_documents(tmp_path):
    for document in bench_tables.DOCUMENTS:
        os.makedirs(os.path.dirname(os.path.join(tmp_path, document)) or tmp_path, exist_ok=True)
        shutil.copy(os.path.join(ROOT, document), os.path.join(tmp_path, document))


def test_a_figure_edited_in_the_docs_is_named(tmp_path):
    copy_documents(tmp_path)
    readme = os.path.join(tmp_path, "README.md")
    with open(readme) as f:
        text = f.read()
    start = text.index("<!-- bench-table:headline -->")
    edited = text[:start] + text[start:].replace("192/192", "191/192", 1)
    assert edited != text
    with open(readme, "w") as f:
        f.write(edited)
    assert bench_tables.differences(str(tmp_path)) == [
        "README.md: bench-table:headline differs from its data (run scripts/bench_tables.py)"]


def test_a_run_changed_in_the_data_is_named(tmp_path, monkeypatch):
    copy_documents(tmp_path)
    bench = os.path.join(tmp_path, "bench")
    shutil.copytree(bench_tables.BENCH, bench)
    runs = os.path.join(bench, "sqp", "paper_runs18_restoration", "runs.csv")
    with open(runs) as f:
        lines = f.readlines()
    failed = next(i for i, line in enumerate(lines[1:], 1) if line.split(",")[4] == "0")
    cells = lines[failed].split(",")
    cells[4] = "1"
    lines[failed] = ",".join(cells)
    with open(runs, "w") as f:
        f.writelines(lines)
    monkeypatch.setattr(bench_tables, "BENCH", bench)
    problems = bench_tables.differences(str(tmp_path))
    assert "README.md: bench-table:headline differs from its data (run scripts/bench_tables.py)" in problems
    assert ("docs/benchmarks.md: bench-table:kitchen-paper differs from its data (run scripts/bench_tables.py)"
            in problems)


def test_a_table_missing_or_given_twice_is_named(tmp_path):
    copy_documents(tmp_path)
    path = os.path.join(tmp_path, "docs", "benchmarks.md")
    with open(path) as f:
        text = f.read()
    start = text.index("<!-- bench-table:micro -->")
    end = text.index("<!-- /bench-table -->", start) + len("<!-- /bench-table -->")
    with open(path, "w") as f:
        f.write(text[:start] + text[end:] + "\n" + text[start:end] + "\n" + text[start:end] + "\n")
    assert bench_tables.differences(str(tmp_path)) == [
        "docs/benchmarks.md: bench-table:micro appears 2 times (once expected)"]


def test_every_measured_folder_has_a_version_of_the_changelog():
    versions = bench_tables.measured_with()
    with open(os.path.join(ROOT, "CHANGELOG.md")) as f:
        released = set(re.findall(r"^## \[?(\d+\.\d+\.\d+)\]?", f.read(), re.M))
    assert set(versions.values()) <= released
    for folder, _, files in os.walk(bench_tables.BENCH):
        if any(re.fullmatch(r"(runs|replan)\.csv", f) for f in files):
            folder = os.path.relpath(folder, bench_tables.BENCH)
            assert folder in versions, "docs/bench/measured_with.csv: no version for " + folder

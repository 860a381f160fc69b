"""docs/testing.md's promise table is complete and true: every test it names exists (found by
parsing tests/**/*.py, so no Blender feature is needed), every README section and every function
of the README's API table and switch of its shading-model table has a row, no row names a smoke
check, no row but the fresh-machine one is held by CI instead of a test, and no row is MISSING
(all MISSING rows are listed at once)."""

import ast
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
TABLE = ROOT / "docs" / "testing.md"

SECTIONS_WITHOUT_PROMISES = {
    "Benchmarks": "measurements, recorded by bench/run.py in bench/results/ (speed is not a unit test)",
    "Layout": "where the files are",
}
INTRO = "intro"
"""The table's name for the README's text before its first section."""

SMOKE_CHECKS = {
    "tests/test_gui.py::test_gui_screenshots_are_kept":
        "checks only that each screenshot was written; what they show is checked by the other test_gui_ tests",
}
"""Tests a row may not name, and why (issue 16's audit); remove an entry when its test is real."""

CI_ENTRY = "`CI: .ci/run`"
CI_PROMISE = "Both set up everything that is missing on a fresh Debian machine"
"""The one row whose check is not a pytest test: no test in the suite can start from a fresh
machine, so CI (.ci/run, `make test` on a clean clone) holds it."""

TEST_ID = re.compile(r"`(tests/[\w/]+\.py)::([\w:]+)(\[[^\]`]*\])?`")


def rows():
    """(section, promise, tests cell) of each row of the table under "## Promises"."""
    text = TABLE.read_text()
    section = text.split("\n## Promises\n", 1)[1].split("\n## ", 1)[0]
    found = []
    for line in section.splitlines():
        if not line.startswith("| ") or line.startswith(("| section ", "| --- ")):
            continue
        cells = [cell.strip().replace("\\|", "|") for cell in re.split(r"(?<!\\)\|", line.strip())[1:-1]]
        assert len(cells) == 3, f"a row has {len(cells)} cells, not 3: {line}"
        found.append(tuple(cells))
    return found


def defined_tests():
    """{"tests/x.py::name"} for every test function and Class::method in tests/ (at any depth:
    tests/test_gui.py defines some inside an if)."""
    names = set()
    for path in sorted((ROOT / "tests").rglob("test_*.py")):
        relative = path.relative_to(ROOT).as_posix()
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and node.name.startswith("test"):
                names.add(f"{relative}::{node.name}")
            elif isinstance(node, ast.ClassDef) and node.name.startswith("Test"):
                names |= {f"{relative}::{node.name}::{item.name}" for item in node.body
                          if isinstance(item, ast.FunctionDef) and item.name.startswith("test")}
    return names


def readme_sections():
    return re.findall(r"^## (.+)$", README.read_text(), flags=re.MULTILINE)


def test_the_table_has_a_row_for_every_readme_section():
    sections = {section for section, _promise, _tests in rows()}
    expected = {INTRO} | set(readme_sections()) - set(SECTIONS_WITHOUT_PROMISES)
    assert set(SECTIONS_WITHOUT_PROMISES) <= set(readme_sections()), "a section named here left the README"
    assert sections == expected


def test_every_row_names_tests_that_exist():
    existing = defined_tests()
    unknown = []
    for section, promise, tests in rows():
        named = TEST_ID.findall(tests)
        assert named or "MISSING" in tests or tests == CI_ENTRY, f"no test and not MISSING: {promise}"
        unknown += [f"{path}::{name}  ({promise[:60]})" for path, name, _case in named
                    if f"{path}::{name}" not in existing]
    assert unknown == [], "tests the table names that do not exist:\n" + "\n".join(unknown)


def test_parametrized_cases_named_in_the_table_exist():
    """A case id in brackets must be one the test file can make: its text appears in the file
    (pytest builds ids from the parameters, which the file spells out)."""
    for _section, promise, tests in rows():
        for path, _name, case in TEST_ID.findall(tests):
            if case:
                source = (ROOT / path).read_text()
                for part in re.split(r"[-=]", case[1:-1]):
                    assert part in source, f"{path}{case}: {part!r} is not in the file ({promise[:50]})"


def test_only_the_fresh_machine_row_is_held_by_ci_and_ci_runs_make_test():
    held_by_ci = [promise for _section, promise, tests in rows() if CI_ENTRY in tests]
    assert len(held_by_ci) == 1 and held_by_ci[0].startswith(CI_PROMISE), held_by_ci
    assert "\nmake test\n" in (ROOT / ".ci" / "run").read_text()


def test_no_row_names_a_smoke_check():
    smoke = [f"{path}::{name} ({SMOKE_CHECKS[f'{path}::{name}']}): {promise[:60]}"
             for _section, promise, tests in rows() for path, name, _case in TEST_ID.findall(tests)
             if f"{path}::{name}" in SMOKE_CHECKS]
    assert smoke == []


def test_every_api_function_and_switch_of_the_readme_has_a_row():
    readme = README.read_text()
    functions = re.findall(r"^\| `(\w+)\(", readme, flags=re.MULTILINE)
    switches = re.findall(r"^\| `(\w+)` \| ", readme, flags=re.MULTILINE)
    assert len(functions) >= 11 and len(switches) >= 8
    promises = " ".join(promise for _section, promise, _tests in rows())
    missing = [name for name in (*functions, *switches) if not re.search(rf"`{name}[(`]", promises)]
    assert missing == [], "README API functions and switches without a row"


def test_no_promise_is_missing_a_test():
    """Fails while any row says MISSING: the list is what is left to write."""
    missing = [f"[{section}] {promise[:90]} -> {tests[tests.index('MISSING'):]}"
               for section, promise, tests in rows() if "MISSING" in tests]
    assert missing == [], f"{len(missing)} promises without a test:\n" + "\n".join(missing)

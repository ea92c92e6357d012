"""The documents stay true to the code: generated tables current, links whole, README short."""

import ast
import importlib.util
import re
from pathlib import Path
from types import ModuleType

import pytest

from springworm_sim.cli import parameter_table
from tests.repo import ROOT

README = ROOT / "README.md"
DOCUMENTS = [README, *sorted((ROOT / "docs").glob("*.md")), ROOT / "models/springworm/README.md"]
FENCE = re.compile(r"^```.*?^```", re.M | re.S)
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
HEADING = re.compile(r"^#+ (.+)$", re.M)


def _results_script() -> ModuleType:
    """scripts/results_table.py, loaded from its path (scripts/ is not a package)."""
    spec = importlib.util.spec_from_file_location(
        "results_table", ROOT / "scripts/results_table.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _prose(path: Path) -> str:
    """A Markdown file without its fenced code blocks."""
    return FENCE.sub("", path.read_text())


def _anchor(heading: str) -> str:
    """The anchor GitHub gives a heading: lower case, punctuation dropped, spaces as hyphens."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def test_readme_results_table_is_the_committed_suites():
    script = _results_script()
    table = script.results_table(ROOT / "docs/results/bench.json")
    assert script.between_markers(README.read_text()) == table, (
        "README results table stale: python scripts/results_table.py --write"
    )


def test_results_table_rewrites_only_between_its_markers():
    script = _results_script()
    text = f"intro\n{script.START}\nold\n\nrows\n{script.END}\noutro\n"
    new = f"intro\n{script.START}\n| new |\n{script.END}\noutro\n"
    assert script.with_table(text, "| new |") == new
    with pytest.raises(ValueError, match="no"):
        script.between_markers("no markers here")


def test_parameter_document_is_the_commands_table():
    text = (ROOT / "docs/parameters.md").read_text()
    assert "springworm params --markdown" in text.split("| parameter |")[0]
    table = text[text.index("| parameter |") :]
    assert table == parameter_table() + "\n", (
        "docs/parameters.md stale: paste springworm params --markdown over its table"
    )


def _resolves(path: Path, target: str) -> bool:
    """Whether a relative link from ``path`` names a file that exists (and a heading in it)."""
    file, _, anchor = target.partition("#")
    dest = (path.parent / file).resolve() if file else path
    if not dest.exists():
        return False
    if not anchor or dest.suffix != ".md":
        return True
    return anchor in {_anchor(h) for h in HEADING.findall(_prose(dest))}


@pytest.mark.parametrize("path", DOCUMENTS, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_relative_link_points_to_an_existing_file_and_heading(path):
    relative = [t for t in LINK.findall(_prose(path)) if not re.match(r"[a-z]+:", t)]
    broken = [t for t in relative if not _resolves(path, t)]
    assert not broken, f"{path.name}: broken links {broken}"


def test_readme_is_at_most_150_lines():
    assert len(README.read_text().splitlines()) <= 150


@pytest.mark.parametrize("path", DOCUMENTS, ids=lambda p: str(p.relative_to(ROOT)))
def test_documents_carry_no_dates(path):
    """State what is true now, not a diary: no YYYY-MM-DD anywhere."""
    assert not re.findall(r"20\d\d-[01]\d-[0-3]\d", path.read_text())


@pytest.mark.parametrize("path", DOCUMENTS, ids=lambda p: str(p.relative_to(ROOT)))
def test_python_snippets_import_names_that_exist(path):
    """Every import in a document's Python blocks resolves (the snippets themselves are long)."""
    for block in re.findall(r"^```python\n(.*?)^```", path.read_text(), re.M | re.S):
        for node in ast.parse(block).body:
            if isinstance(node, ast.Import | ast.ImportFrom):
                try:
                    exec(compile(ast.Module([node], []), str(path), "exec"), {})
                except ModuleNotFoundError as err:  # a module of an extra not installed here
                    assert err.name in OPTIONAL and isinstance(node, ast.ImportFrom), err
                    defined = _source_names(node.module or "") or set()
                    assert {a.name for a in node.names} <= defined, (node.module, defined)


# The packages of the optional extras (warp): a document may name a module that needs them,
# which is then checked from its source instead of imported.
OPTIONAL = {"mujoco_warp", "warp"}


def _source_names(module: str) -> set[str] | None:
    """The top-level names a module of the package defines or imports, read from its source
    without running it; None if there is no such module."""
    try:
        spec = importlib.util.find_spec(module)
    except ModuleNotFoundError:  # its parent is a module that needs the extra
        return None
    if spec is None or spec.origin is None:
        return None
    names: set[str] = set()
    for node in ast.parse(Path(spec.origin).read_text()).body:
        if isinstance(node, ast.FunctionDef | ast.ClassDef):
            names.add(node.name)
        elif isinstance(node, ast.Assign):
            names |= {t.id for t in node.targets if isinstance(t, ast.Name)}
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
        elif isinstance(node, ast.Import | ast.ImportFrom):
            names |= {(a.asname or a.name).split(".")[0] for a in node.names}
    return names


def _exists(dotted: str) -> bool:
    """Whether ``springworm_sim.a.b.C`` names a module, or an attribute of the longest module."""
    parts = dotted.split(".")
    for k in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:k]))
        except ModuleNotFoundError as err:
            names = _source_names(".".join(parts[:k])) if err.name in OPTIONAL else None
            if names is not None:  # the module is there, but needs an extra
                return k == len(parts) or parts[k] in names
            continue
        for name in parts[k:]:
            if not hasattr(obj, name):
                return False
            obj = getattr(obj, name)
        return True
    return False


@pytest.mark.parametrize("path", DOCUMENTS, ids=lambda p: str(p.relative_to(ROOT)))
def test_code_a_document_names_exists(path):
    """Every ``springworm_sim.x.y`` and every ``springworm_sim/``, ``scripts/`` or ``tests/``
    file a document names is there, so that a move in the code cannot leave a document behind."""
    text = path.read_text()
    names = set(re.findall(r"springworm_sim(?:\.\w+)+", text))
    files = set(re.findall(r"\b(?:springworm_sim|scripts|tests)/[\w/]*\w(?:\.py)?", text))
    missing = sorted(n for n in names if not _exists(n))
    missing += sorted(f for f in files if not (ROOT / f).exists())
    assert not missing, f"{path.name} names what is not there: {missing}"

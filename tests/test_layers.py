"""The package's layers import only downward: data < method < analysis < present < command line."""
import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "paper_lib"
LAYERS = {"errors": 0, "_atomic": 0, "_ties": 0, "_parallel": 0, "_validation": 0, "_geometry": 0, "paper": 0, "data": 1, "method": 2, "analysis": 3,
          "present": 4, "repro": 4, "site": 5, "cli": 5, "bench": 5, "pytest_plugin": 5, "__main__": 5, "__init__": 5}


def _layer(module: str) -> int:
    """Layer of a dotted module name inside paper_lib ("paper_lib.method.pdm" -> 2)."""
    parts = module.split(".")[1:] or ["__init__"]
    return LAYERS[parts[0]]


def _imports(path: Path):
    """Every paper_lib module that the file imports, as dotted names."""
    here = ["paper_lib", *path.relative_to(PACKAGE).with_suffix("").parts]
    package = here if path.name == "__init__.py" else here[:-1]
    if path.name == "__init__.py":
        package = package[:-1]
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            yield from (a.name for a in node.names if a.name.startswith("paper_lib"))
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            elif node.module and node.module.startswith("paper_lib"):
                target = node.module
            else:
                continue
            # "from .. import paper" names a module, not a symbol
            yield from ([f"{target}.{a.name}" for a in node.names] if not node.module else [target])


MODULES = sorted(p for p in PACKAGE.rglob("*.py"))


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_imports_only_downward(path):
    own = _layer(".".join(["paper_lib", *path.relative_to(PACKAGE).with_suffix("").parts]))
    for target in _imports(path):
        name = target.split(".")
        if len(name) > 1 and name[1] not in LAYERS:
            continue  # a symbol re-exported by the package root
        assert _layer(target) <= own, f"{path.relative_to(PACKAGE)} (layer {own}) imports {target}"


def test_method_never_imports_analysis_or_presentation():
    for path in (PACKAGE / "method").glob("*.py"):
        for target in _imports(path):
            assert not target.startswith(("paper_lib.analysis", "paper_lib.present", "paper_lib.cli")), (path, target)


def test_every_module_is_in_a_layer():
    for path in MODULES:
        top = path.relative_to(PACKAGE).parts[0].removesuffix(".py")
        assert top in LAYERS, f"{path}: add it to a layer (see CONTRIBUTING.md)"


def _module_of(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE).with_suffix("").parts)
    return ".".join(["paper_lib", *(parts[:-1] if parts[-1] == "__init__" else parts)])


def _graph() -> dict:
    """paper_lib module -> the paper_lib modules it imports (anywhere in the file, a name
    imported from a package counted as that package unless it is one of its modules)."""
    modules = {_module_of(p): p for p in MODULES}
    graph = {}
    for name, path in modules.items():
        targets = set()
        for t in _imports(path):
            while t not in modules and "." in t:
                t = t.rsplit(".", 1)[0]
            if t in modules and t != name:
                targets.add(t)
        graph[name] = targets
    return graph


def _cycles(graph) -> list:
    """Every circle of imports among modules (a package importing its own modules, or they it,
    is none), as a list of modules."""
    out, state = [], {}

    def visit(node, stack):
        state[node] = "open"
        stack.append(node)
        for nxt in graph[node]:
            if nxt.startswith(node + ".") or node.startswith(nxt + "."):  # a package and its own modules
                continue
            if state.get(nxt) == "open":
                out.append(stack[stack.index(nxt):] + [nxt])
            elif nxt not in state:
                visit(nxt, stack)
        stack.pop()
        state[node] = "done"

    for node in sorted(graph):
        if node not in state:
            visit(node, [])
    return out


def test_no_module_imports_one_that_imports_it_back():
    assert _cycles(_graph()) == []


def test_a_circle_is_found():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c", "a"]]


def _test_file_of(path: Path) -> str:
    parts = [p.removesuffix(".py").lstrip("_") for p in path.relative_to(PACKAGE).parts]
    return "test_" + "_".join(parts) + ".py"


def test_every_module_of_method_and_analysis_has_a_test_file():
    tests = {p.name for p in (PACKAGE.parent / "tests").glob("test_*.py")}
    modules = [p for layer in ("method", "analysis") for p in (PACKAGE / layer).rglob("*.py") if p.name != "__init__.py"]
    assert modules and [_test_file_of(p) for p in modules if _test_file_of(p) not in tests] == []

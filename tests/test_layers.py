"""The package's layers import only downward: data < method < analysis < present < command line."""
import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "paper_lib"
LAYERS = {"errors": 0, "_atomic": 0, "_ties": 0, "_parallel": 0, "_validation": 0, "_geometry": 0, "paper": 0, "data": 1, "method": 2, "analysis": 3,
          "present": 4, "site": 5, "cli": 5, "bench": 5, "runner": 5, "pytest_plugin": 5, "__main__": 5, "__init__": 5}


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

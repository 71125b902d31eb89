"""The import contract of docs/layout.md, checked on the installed package with grimp: every module
of gridnav belongs to a layer, no layer imports one above it (directly, lazily inside a function, or
through a chain of imports, the package's root among them: its __init__ imports the layers up to
the pipelines), and viz draws what it is given without the layers that compute it. The checker
itself is shown to fail on deliberate upward imports, on synthetic graphs and on the real one."""

import grimp
import pytest

PACKAGE = "gridnav"
# Highest first: a layer may import the layers below it, never one above. `_core` is the compiled
# C++ module, below everything.
LAYERS = ("cli", "report", "io", "viz", "pipelines", "sources", "formats", "config", "_core")
# viz draws arrays, the core's grids and the schema's names: it computes nothing, so it imports
# none of the layers that compute (formats, sources, pipelines), only these.
VIZ_IMPORTS = ("viz", "config", "_core")
# The modules outside the layers: the root (the public names, gathered from the layers) and
# `python -m gridnav`. An import of the root is an import of everything the root imports.
OUTSIDE = ("", "__main__")


def with_core(graph: grimp.ImportGraph, package: str) -> grimp.ImportGraph:
    """``graph`` with the compiled core as the module ``package._core``: grimp reads Python source
    only, so ``from package import _core`` reaches it as an import of the root package, and through
    the root's own imports every layer would seem to import the pipelines. Each module whose imports
    of the root are all that line imports the core instead; any other import of the root stays."""
    core = f"{package}._core"
    graph.add_module(core)
    line = f"from {package} import _core"
    for importer in graph.find_modules_that_directly_import(package):
        details = graph.get_import_details(importer=importer, imported=package)
        if details and all(d["line_contents"] == line for d in details):
            graph.remove_import(importer=importer, imported=package)
            for d in details:
                graph.add_import(importer=importer, imported=core, line_number=d["line_number"], line_contents=line)
    return graph


def _layer(module: str, package: str) -> str:
    """The layer (or OUTSIDE name) of ``module``: the first name below the package."""
    return module[len(package) + 1:].split(".")[0] if module != package else ""


def _lines(graph: grimp.ImportGraph, importer: str, imported: str) -> str:
    details = graph.get_import_details(importer=importer, imported=imported)
    return "; ".join(f"line {d['line_number']}: {d['line_contents']}" for d in details)


def violations(graph: grimp.ImportGraph, package: str = PACKAGE) -> list[str]:
    """Every breach of the contract in ``graph`` (with the core as a module, see with_core), one line
    each, sorted; empty when the package keeps its layers."""
    found = []
    for module in sorted(m for m in graph.modules if m.startswith(package + ".")):
        if _layer(module, package) not in LAYERS + OUTSIDE:
            found.append(f"{module}: in no layer of the contract")
    for dependency in graph.find_illegal_dependencies_for_layers(layers=LAYERS, containers={package}):
        for route in dependency.routes:
            for head in sorted(route.heads):
                for tail in sorted(route.tails):
                    chain = " -> ".join((head, *route.middle, tail))
                    found.append(f"{dependency.importer} imports the layer above it, {dependency.imported}: {chain}")
    viz = f"{package}.viz"
    for module in sorted(m for m in graph.modules if m == viz or m.startswith(viz + ".")):
        for imported in sorted(graph.find_modules_directly_imported_by(module)):
            if imported.startswith(package + ".") and _layer(imported, package) not in VIZ_IMPORTS:
                found.append(f"{module} imports {imported}, which viz must not ({_lines(graph, module, imported)})")
    return sorted(found)


def gridnav_graph() -> grimp.ImportGraph:
    return with_core(grimp.build_graph(PACKAGE, cache_dir=None), PACKAGE)


def test_gridnav_keeps_its_layers():
    graph = gridnav_graph()
    assert {_layer(m, PACKAGE) for m in graph.find_children(PACKAGE)} == set(LAYERS) | {"__main__"}
    assert violations(graph) == []


def synthetic(*imports: tuple[str, str, str]) -> grimp.ImportGraph:
    """A package ``pkg`` with one module in each layer and the given (importer, imported, line); its
    root imports the pipelines, as gridnav's does."""
    graph = grimp.ImportGraph()
    graph.add_module("pkg")
    for layer in LAYERS:
        graph.add_module(f"pkg.{layer}")
        if layer != "_core":
            graph.add_module(f"pkg.{layer}.part")
    graph.add_import(importer="pkg", imported="pkg.pipelines.part", line_number=1,
                     line_contents="from pkg.pipelines.part import x")
    for importer, imported, line in imports:
        graph.add_import(importer=importer, imported=imported, line_number=1, line_contents=line)
    return with_core(graph, "pkg")


DOWNWARD = (("pkg.cli.part", "pkg.report.part", "from pkg.report.part import x"),
            ("pkg.io.part", "pkg.viz.part", "from pkg.viz.part import x"),
            ("pkg.io.part", "pkg.pipelines.part", "from pkg.pipelines.part import x"),
            ("pkg.sources.part", "pkg.formats.part", "from pkg.formats.part import x"),
            ("pkg.viz.part", "pkg.config.part", "from pkg.config.part import x"),
            ("pkg.formats.part", "pkg", "from pkg import _core"))


def test_the_checker_accepts_imports_down_the_layers():
    assert violations(synthetic(*DOWNWARD), "pkg") == []


def test_the_checker_reports_an_upward_import_and_the_chain_through_it():
    graph = synthetic(*DOWNWARD, ("pkg.formats.part", "pkg.io.part", "from pkg.io.part import x"))
    # Only the import that goes up: what io imports in turn is io's to import.
    assert violations(graph, "pkg") == ["pkg.formats imports the layer above it, pkg.io: pkg.formats.part -> pkg.io.part"]


@pytest.mark.parametrize("imported, line, message", [
    ("pkg", "from pkg import plan",
     "pkg.sources imports the layer above it, pkg.pipelines: pkg.sources.part -> pkg -> pkg.pipelines.part"),
    ("pkg.pipelines.part", "import pkg.pipelines.part",
     "pkg.sources imports the layer above it, pkg.pipelines: pkg.sources.part -> pkg.pipelines.part"),
])
def test_the_checker_reports_an_import_of_the_root_or_of_the_next_layer_up(imported, line, message):
    assert violations(synthetic(*DOWNWARD, ("pkg.sources.part", imported, line)), "pkg") == [message]


def test_the_checker_reports_viz_drawing_from_a_computing_layer_and_a_module_in_no_layer():
    graph = synthetic(*DOWNWARD, ("pkg.viz.part", "pkg.pipelines.part", "from pkg.pipelines.part import RADIUS"))
    graph.add_module("pkg.helpers")
    assert violations(graph, "pkg") == [
        "pkg.helpers: in no layer of the contract",
        "pkg.viz.part imports pkg.pipelines.part, which viz must not (line 1: from pkg.pipelines.part import RADIUS)",
    ]


def test_the_contract_fails_on_the_cycle_gridnav_had():
    # A format importing the pipelines that plan on it, as LoadedMap.plan once did.
    graph = gridnav_graph()
    graph.add_import(importer="gridnav.formats.loaded_map", imported="gridnav.pipelines.map_planning",
                     line_number=15, line_contents="from gridnav.pipelines.map_planning import run_map_planning")
    found = violations(graph)
    assert found == ["gridnav.formats imports the layer above it, gridnav.pipelines: gridnav.formats.loaded_map -> "
                     "gridnav.pipelines.map_planning"]

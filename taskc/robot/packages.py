"""Where ``package://NAME/`` and ``$(find NAME)`` resolve: package_dirs and the ROS paths.

A ``NAME`` is found in each search root, in order: the root itself or a folder below
it whose ``package.xml`` declares ``NAME``, else a folder called ``NAME`` directly in
the root. The roots are the robot's ``package_dirs``, then the entries of
``ROS_PACKAGE_PATH`` and ``<prefix>/share`` of each ``AMENT_PREFIX_PATH`` entry when
those variables are set, then the folder of installed data packages
(example-robot-data).
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from pathlib import Path

from taskc.robot import resources
from taskc.robot.xmlread import XmlProblem, parse_xml_file

#: How deep below a root ``package.xml`` files are looked for (ROS workspaces nest
#: ``src/<repository>/<package>``).
_DEPTH = 4


def search_roots(package_dirs: Iterable[Path]) -> list[Path]:
    """The folders searched for packages, in order of priority."""
    roots = [Path(p) for p in package_dirs]
    for entry in os.environ.get("ROS_PACKAGE_PATH", "").split(os.pathsep):
        if entry:
            roots.append(Path(entry))
    for entry in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep):
        if entry:
            roots.append(Path(entry) / "share")
    roots.append(resources.share_dir())
    return list(dict.fromkeys(r.expanduser().resolve() for r in roots))


def declared_name(folder: Path) -> str | None:
    """The ``<name>`` a folder's ``package.xml`` declares, or None."""
    manifest = folder / "package.xml"
    if not manifest.is_file():
        return None
    try:
        root = parse_xml_file(manifest)
    except (OSError, XmlProblem):
        return None
    names = root.findall("name")
    return names[0].text.strip() if names else None


def _declared_below(root: Path, depth: int, found: dict[str, Path]) -> None:
    name = declared_name(root)
    if name is not None:
        found.setdefault(name, root)
        return  # packages do not nest
    if depth == 0:
        return
    try:
        children = sorted(p for p in root.iterdir() if p.is_dir() and not p.name.startswith("."))
    except OSError:
        return
    for child in children:
        _declared_below(child, depth - 1, found)


def package_map(roots: Iterable[Path]) -> dict[str, Path]:
    """Every package name the roots provide -> its folder (first root wins)."""
    found: dict[str, Path] = {}
    for root in roots:
        if not root.is_dir():
            continue
        declared: dict[str, Path] = {}
        _declared_below(root, _DEPTH, declared)
        for name, folder in declared.items():
            found.setdefault(name, folder)
        for child in sorted(p for p in root.iterdir() if p.is_dir()):
            found.setdefault(child.name, child)
    return found

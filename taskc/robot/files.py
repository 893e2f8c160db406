"""Finding a robot's files: a MoveIt config package's URDF, SRDF and limits; xacro output."""

from __future__ import annotations

import hashlib
import os
import tempfile
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from taskc.robot import packages, resources
from taskc.robot.config import RobotSources
from taskc.robot.diagnostics import Reporter
from taskc.robot.sources import resolve_file
from taskc.robot.xacro import XacroError, expand_xacro, xacro_arg_defaults
from taskc.robot.xmlread import XmlElement, XmlProblem, parse_xml, parse_xml_file
from taskc.safetext import quote
from taskc.spec.files import inside, read_bytes


@dataclass
class RobotFiles:
    """The files of one robot.

    Attributes:
        urdf: The URDF as given (may be a ``.urdf.xacro``).
        srdf: The SRDF as given (may be a ``.srdf.xacro``), if any.
        joint_limits: MoveIt's ``joint_limits.yaml``, if any.
        packages: Package name -> folder, for ``package://`` and ``$(find)``.
        xacro_args: The ``xacro:arg`` values used (defaults, then the config's, then the CLI's).
        read: Every file read (for caches that check whether the robot changed).
    """

    urdf: Path
    srdf: Path | None
    joint_limits: Path | None
    packages: dict[str, Path]
    xacro_args: dict[str, str]
    read: list[Path] = field(default_factory=list)


def _one(report: Reporter, folder: Path, patterns: tuple[str, ...], kind: str) -> Path | None:
    found = sorted({p for pattern in patterns for p in folder.glob(pattern) if p.is_file()})
    if len(found) > 1:
        names = ", ".join(p.name for p in found)
        report.error(
            ("moveit_config",),
            f"{folder} holds more than one {kind} ({names}); name one with '{kind.lower()}:'",
        )
        return None
    return found[0] if found else None


def find_files(
    report: Reporter,
    sources: RobotSources,
    base_dir: Path,
    cli_args: Mapping[str, str],
    root: Path | None = None,
) -> RobotFiles | None:
    """Resolve the files a robot names; problems are reported (None when fatal).

    With ``root`` (a user's robot), every file found must be inside it: a path that
    leaves it is refused before it is read, at its key.
    """
    urdf = resolve_file(report, sources.urdf, ("urdf",), "URDF", base_dir, root)
    srdf = resolve_file(report, sources.srdf, ("srdf",), "SRDF", base_dir, root)
    limits = resolve_file(
        report, sources.joint_limits, ("joint_limits",), "joint limits", base_dir, root
    )
    roots = [(base_dir / p).resolve() for p in sources.package_dirs]
    for k, folder in enumerate(roots):
        if not folder.is_dir():
            report.error(("package_dirs", k), f"package folder not found: {folder}; fix the path")
    if sources.moveit_config is not None:
        package = (base_dir / sources.moveit_config).resolve()
        config = package / "config"
        if not config.is_dir():
            report.error(
                ("moveit_config",),
                f"not a MoveIt config package: {config} does not exist; give the folder "
                "that holds config/ (e.g. panda_moveit_config)",
            )
            return None
        roots.append(package.parent)
        if sources.urdf is None:
            urdf = _one(report, config, ("*.urdf.xacro", "*.urdf"), "URDF")
            if urdf is None and not report.diagnostics:
                report.error(
                    ("moveit_config",),
                    f"{config} holds no *.urdf or *.urdf.xacro; name the robot's with 'urdf:'",
                )
        if sources.srdf is None:
            srdf = _one(report, config, ("*.srdf.xacro", "*.srdf"), "SRDF")
        if sources.joint_limits is None and (config / "joint_limits.yaml").is_file():
            limits = config / "joint_limits.yaml"
    if root is not None:  # a package's own files (found by name) may be symlinks out of it
        for key, path in (("urdf", urdf), ("srdf", srdf), ("joint_limits", limits)):
            if path is not None and not inside(str(path), str(root)) and not _installed(path):
                report.error((key,), f"{key} file {quote(str(path), 200)} is outside the root")
                return None
    if urdf is None:
        return None
    found = packages.package_map(packages.search_roots(roots))
    args = {}
    for path in (urdf, srdf):
        if path is not None and path.suffix == ".xacro":
            args.update({k: v for k, v in xacro_arg_defaults(path).items() if k not in args})
    args.update(sources.xacro_args)
    args.update(cli_args)
    read = [p for p in (urdf, srdf, limits) if p is not None]
    return RobotFiles(urdf, srdf, limits, found, args, read)


def _installed(path: Path) -> bool:
    """Whether ``path`` is in the installed data packages (example-robot-data)."""
    return inside(str(path), str(resources.share_dir()))


def outside(files: RobotFiles, root: Path) -> list[Path]:
    """The files read for a robot that are neither in ``root`` nor in one of its packages.

    The packages are the folders ``package://NAME`` and ``$(find NAME)`` resolve to
    (``package_dirs``, the ROS paths, installed data), which are not confined.
    """
    allowed = [root, resources.share_dir(), *files.packages.values()]
    return [p for p in files.read if not any(inside(str(p), str(a)) for a in allowed)]


def expanded_urdf(report: Reporter, files: RobotFiles, expand: bool) -> Path:
    """The URDF to load: the file itself, or its xacro expansion written to the cache.

    Args:
        report: Where problems go.
        files: The robot's files.
        expand: Expand a plain URDF too (resolves its ``package://`` URIs).
    """
    path = files.urdf
    if path.suffix != ".xacro" and not expand:
        return path
    try:
        expanded = expand_xacro(path, files.xacro_args, files.packages)
    except XacroError as exc:
        report.fail(exc.file, str(exc), exc.line, exc.column)
    files.read.extend(p for p in expanded.files if p not in files.read)
    return _write_cached(path, expanded.text)


def srdf_root(report: Reporter, files: RobotFiles) -> tuple[XmlElement, dict[int, int] | None]:
    """The parsed SRDF (expanded first when it is xacro) and, then, its line map."""
    path = files.srdf
    assert path is not None
    try:
        if path.suffix != ".xacro":
            return parse_xml_file(path), None
        expanded = expand_xacro(path, files.xacro_args, files.packages)
        files.read.extend(p for p in expanded.files if p not in files.read)
        root = parse_xml(expanded.text)
    except XacroError as exc:
        report.fail(exc.file, str(exc), exc.line, exc.column)
    except XmlProblem as exc:
        report.fail(path, f"invalid SRDF: {exc}", exc.line, exc.column)
    except (OSError, UnicodeDecodeError) as exc:
        report.fail(path, f"cannot read the SRDF: {exc}")
    return root, _line_map(path, root)


def _line_map(path: Path, root: XmlElement) -> dict[int, int]:
    """``id`` of each expanded element -> the source line that writes it (best effort).

    Elements are matched in document order by tag and name (``link1`` for pairs).
    """
    try:
        lines = read_bytes(path).decode("utf-8", errors="replace").splitlines()
    except OSError:
        return {}
    out: dict[int, int] = {}
    cursor = 0

    def find(tag: str, needle: str, start: int) -> int | None:
        for number in range(start, len(lines)):
            if f"<{tag}" in lines[number] and needle in lines[number]:
                return number
        return None

    def walk(element: XmlElement) -> None:
        nonlocal cursor
        name = element.get("name") or element.get("link1")
        if name:
            needle = f'"{name}"'
            found = find(element.tag, needle, cursor)
            found = find(element.tag, needle, 0) if found is None else found
            if found is not None:
                out[id(element)] = found + 1
                cursor = found + 1
        for child in element.children:
            walk(child)

    walk(root)
    return out


def _write_cached(source: Path, text: str) -> Path:
    """Write an expanded URDF under the cache folder (the temp folder if that fails)."""
    digest = hashlib.sha1(f"{source}\n{text}".encode()).hexdigest()[:16]
    name = f"{source.name.removesuffix('.xacro').removesuffix('.urdf')}-{digest}.urdf"
    for folder in (resources.cache_dir() / "urdf", Path(tempfile.gettempdir()) / "taskc-urdf"):
        target = folder / name
        try:
            if not target.is_file():
                folder.mkdir(parents=True, exist_ok=True)
                tmp = target.with_suffix(f".{os.getpid()}.tmp")
                tmp.write_text(text, encoding="utf-8")
                os.replace(tmp, target)
            return target
        except OSError:
            continue
    raise OSError(f"cannot write the expanded URDF of {source}")


def mentions_packages(path: Path) -> bool:
    """Whether a plain URDF uses ``package://`` URIs."""
    try:
        return b"package://" in read_bytes(path)
    except (OSError, UnicodeDecodeError):
        return False

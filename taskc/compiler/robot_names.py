"""The names a task file may use of a robot, cached on disk so validation needs no Pinocchio.

Building a ``RobotModel`` imports Pinocchio and parses the URDF (about half a
second); ``taskc validate`` needs only names and joint limits. The first load of
a robot writes them to ``$TASKC_CACHE_DIR`` (default ``$XDG_CACHE_HOME/taskc``,
else ``~/.cache/taskc``) together with the size and modification time of every
file they came from (config, URDF and xacro includes, SRDF, joint limits); a
later load reads that file when all of them are unchanged, and rebuilds it
otherwise. A cache that cannot be
written is skipped silently.
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import Any

from taskc.errors import Diagnostic, RobotConfigError, unknown_name
from taskc.robot.config import RobotSources
from taskc.safetext import quote
from taskc.spec.files import FileRefused, confine, read_bytes

FORMAT = "taskc.robot-names/1"


@dataclass(frozen=True)
class RobotNames:
    """Everything of a robot a task file can name.

    Attributes:
        name: The robot's name.
        groups: Planning groups → their joints.
        group_links: Planning groups → their links.
        end_effectors: End effector → ``{group, parent_link, parent_group, links}``.
        named_states: Named state → ``{group, values}``.
        links: Every URDF link.
        tool_frames: The config's tool frames.
        joints: Active joint → ``[lower, upper]`` limit.
        mimic: Mimic joint → the joint it follows.
    """

    name: str
    groups: dict[str, list[str]]
    group_links: dict[str, list[str]]
    end_effectors: dict[str, dict[str, Any]]
    named_states: dict[str, dict[str, Any]]
    links: list[str]
    tool_frames: list[str]
    joints: dict[str, list[float]]
    mimic: dict[str, str]

    @property
    def frames(self) -> list[str]:
        """Links and tool frames."""
        return [*self.links, *self.tool_frames]

    def links_of(self, name: str) -> list[str] | None:
        """The links of a group or end effector (None if ``name`` is neither)."""
        if name in self.end_effectors:
            return list(self.end_effectors[name]["links"])
        if name in self.groups:
            return list(self.group_links[name])
        return None


def cache_dir() -> Path:
    """Where robot name files are cached."""
    from taskc.robot import resources

    return resources.cache_dir()


def robot_source(
    robot: str | RobotSources, base_dir: str | os.PathLike[str] = ".", root: str | None = None
) -> Path | RobotSources:
    """What ``load_robot`` takes for a task's ``robot:``: a config file, or the sources mapping.

    A path to a folder means that folder as a MoveIt config package.

    Args:
        robot: A bundled name, a config or package path, or a task's ``robot:`` mapping.
        base_dir: The task file's directory.
        root: When given, the config, the package and the files a mapping names must
            stay inside this directory (``package_dirs`` and data packages need not).

    Raises:
        RobotConfigError: No such bundled robot or file (with the closest bundled name),
            or a path leaving the root.
    """
    if isinstance(robot, RobotSources):
        if root is not None:
            _confine_sources(robot, base_dir, root)
        return robot
    if "/" in robot and (Path(base_dir) / Path(robot).expanduser()).is_dir():
        if root is not None:
            _confine(robot, base_dir, root, "", "robot package")
        return RobotSources(moveit_config=robot)
    return config_path(robot, base_dir, root)


def _confine(path: str, base_dir: str | os.PathLike[str], root: str, at: str, what: str) -> None:
    """Raise when ``path`` (relative to ``base_dir``) leaves ``root``; ``at`` is its key."""
    try:
        confine(path, os.fspath(base_dir), root)
    except FileRefused as refused:
        message = f"{what} {quote(path)}: it {refused}"
        raise RobotConfigError([Diagnostic("", 0, 0, at, message)]) from None


def _confine_sources(sources: RobotSources, base_dir: str | os.PathLike[str], root: str) -> None:
    """The paths of a task's ``robot:`` mapping stay inside ``root``.

    ``package_dirs`` are exempt: they say where ROS packages are installed (often
    ``/opt/ros/DISTRO/share``), as ``ROS_PACKAGE_PATH`` does, and only files the
    robot's own URDF, xacro and SRDF name are looked up in them.
    """
    for key in ("moveit_config", "urdf", "srdf", "joint_limits"):
        value = getattr(sources, key)
        if isinstance(value, str):  # a {package, path} reference is installed data
            _confine(value, base_dir, root, key, key)


def config_path(
    name_or_path: str, base_dir: str | os.PathLike[str] = ".", root: str | None = None
) -> Path:
    """The config file a task's ``robot:`` means: a bundled name, or a path from the task file.

    Args:
        name_or_path: A bundled robot's name or a config path (relative to ``base_dir``).
        base_dir: The task file's directory.
        root: When given, a path must stay inside this directory, as includes do.

    Raises:
        RobotConfigError: No such bundled robot or file (with the closest bundled name), or
            a path leaving the root.
    """
    from taskc.robot import resources

    looks_like_path = "/" in name_or_path or name_or_path.endswith(".yaml")
    if not looks_like_path:
        candidate = resources.bundled_dir() / f"{name_or_path}.yaml"
        if candidate.is_file():
            return candidate.resolve()
        bundled = sorted(p.stem for p in resources.bundled_dir().glob("*.yaml"))
        message = unknown_name("robot", name_or_path, bundled)
        raise RobotConfigError(
            [Diagnostic("", 0, 0, "", f"{message}; give a bundled robot or a path to a config")]
        )
    if root is not None:
        _confine(name_or_path, base_dir, root, "", "robot config")
    path = Path(base_dir) / Path(name_or_path).expanduser()
    if not path.is_file():
        raise RobotConfigError([Diagnostic("", 0, 0, "", f"robot config file not found: '{path}'")])
    return path.resolve()


def _stamp(path: Path) -> list[Any]:
    st = path.stat()
    return [str(path), st.st_mtime_ns, st.st_size]


def _key(source: Path | RobotSources, base_dir: Path, xacro_args: dict[str, str]) -> str:
    if isinstance(source, Path):
        text = str(source)
    else:
        data = source.model_dump(exclude_defaults=True)
        text = json.dumps([str(base_dir), data], sort_keys=True, default=str)
    return text + "\n" + json.dumps(sorted(xacro_args.items()))


def _cache_file(source: Path | RobotSources, key: str) -> Path:
    digest = hashlib.sha1(key.encode()).hexdigest()[:16]
    stem = source.stem if isinstance(source, Path) else "moveit"
    return cache_dir() / f"robot-{stem}-{digest}.json"


def _read(cache: Path) -> RobotNames | None:
    """The cached names, or None when the cache is missing, stale or not what was written."""
    try:
        data = json.loads(read_bytes(cache))
        if not isinstance(data, dict) or data.get("format") != FORMAT:
            return None
        for name, mtime, size in data["sources"]:
            st = os.stat(name)
            if st.st_mtime_ns != mtime or st.st_size != size:
                return None
        names = data["names"]
        return RobotNames(**names) if _well_formed(names) else None
    except (OSError, ValueError, KeyError, TypeError, RecursionError):
        return None


def _well_formed(names: Any) -> bool:
    """Whether cached names have every field of :class:`RobotNames`, each of the right kind."""
    if not isinstance(names, dict):
        return False
    kinds = {"str": str, "dict": dict, "list": list}
    expected = {f.name: kinds[str(f.type).partition("[")[0]] for f in fields(RobotNames)}
    return set(names) == set(expected) and all(
        isinstance(names[k], kind) for k, kind in expected.items()
    )


def _from_model(
    source: Path | RobotSources, base_dir: Path, xacro_args: dict[str, str], root: str | None
) -> tuple[RobotNames, list[Path]]:
    from taskc.robot import load_robot, resources

    robot = load_robot(source, base_dir=base_dir, xacro_args=xacro_args, root=root)
    names = RobotNames(
        name=robot.name,
        groups={g: list(v.joint_names) for g, v in robot.groups.items()},
        group_links={g: list(v.links) for g, v in robot.groups.items()},
        end_effectors={
            e.name: {
                "group": e.group,
                "parent_link": e.parent_link,
                "parent_group": e.parent_group,
                "links": list(e.links),
            }
            for e in robot.end_effectors.values()
        },
        named_states={
            s.name: {"group": s.group, "values": dict(s.values)}
            for s in robot.named_states.values()
        },
        links=list(robot.links),
        tool_frames=list(robot.tool_frames),
        joints={
            j: [float(robot.lower[i]), float(robot.upper[i])]
            for i, j in enumerate(robot.joint_names)
        },
        mimic={m.name: m.primary for m in robot.mimic_joints.values()},
    )
    meshes = [
        resources.resolve_uri(m.filename, robot.urdf_path.parent, list(robot.package_dirs))
        for m in robot.urdf_info.meshes
    ]  # checked when the names are built; a changed mesh file rebuilds them
    return names, [*robot.origin.source_files, *dict.fromkeys(p for p in meshes if p is not None)]


def confined_root(source: Path | RobotSources, root: str | None) -> str | None:
    """The root a robot's own files must stay in: none for a bundled robot (taskc's data)."""
    from taskc.robot import resources

    if root is None:
        return None
    if isinstance(source, Path) and source.resolve().parent == resources.bundled_dir().resolve():
        return None
    return root


_MEMO: dict[str, RobotNames] = {}


def robot_names(
    robot: str | RobotSources,
    base_dir: str | os.PathLike[str] = ".",
    root: str | None = None,
    xacro_args: dict[str, str] | None = None,
) -> RobotNames:
    """The names of a robot, from the disk cache when its files are unchanged.

    Args:
        robot: A bundled robot's name, a config path (relative to ``base_dir``) or a
            task's ``robot:`` mapping (``moveit_config``, ...).
        base_dir: The task file's directory.
        root: When given, paths in the task (a config, a MoveIt package, its files) must
            stay inside this directory; ``package_dirs`` need not.
        xacro_args: ``xacro:arg`` values given on the command line.

    Raises:
        RobotConfigError: The robot does not exist or its config is invalid.
    """
    from taskc.robot.xacro import given_xacro_args

    args = {**given_xacro_args(), **dict(xacro_args or {})}
    base = Path(base_dir).resolve()
    source = robot_source(robot, base, root)
    top = confined_root(source, root)
    key = _key(source, base, args) + ("" if top is None else "\nroot " + os.path.realpath(top))
    found = _MEMO.get(key)
    if found is not None:
        return found
    cache = _cache_file(source, key)
    found = _read(cache)
    if found is None:
        found, sources = _from_model(source, base, args, top)
        try:
            cache.parent.mkdir(parents=True, exist_ok=True)
            data = {
                "format": FORMAT,
                "sources": [_stamp(p) for p in sources],
                "names": asdict(found),
            }
            tmp = cache.with_suffix(f".{os.getpid()}.tmp")
            tmp.write_text(json.dumps(data), encoding="utf-8")
            os.replace(tmp, cache)
        except OSError:
            pass
    _MEMO[key] = found
    return found

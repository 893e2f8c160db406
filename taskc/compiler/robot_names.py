"""The names a task file may use of a robot, cached on disk so validation needs no Pinocchio.

Building a ``RobotModel`` imports Pinocchio and parses the URDF (about half a
second); ``taskc validate`` needs only names and joint limits. The first load of
a robot writes them to ``$TASKC_CACHE_DIR`` (default ``$XDG_CACHE_HOME/taskc``,
else ``~/.cache/taskc``) together with the size and modification time of every
file they came from (config, URDF, SRDF); a later load reads that file when all
of them are unchanged, and rebuilds it otherwise. A cache that cannot be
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
    explicit = os.environ.get("TASKC_CACHE_DIR")
    if explicit:
        return Path(explicit)
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "taskc"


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
        try:
            confine(name_or_path, os.fspath(base_dir), root)
        except FileRefused as refused:
            message = f"robot config {quote(name_or_path)}: it {refused}"
            raise RobotConfigError([Diagnostic("", 0, 0, "", message)]) from None
    path = Path(base_dir) / Path(name_or_path).expanduser()
    if not path.is_file():
        raise RobotConfigError([Diagnostic("", 0, 0, "", f"robot config file not found: '{path}'")])
    return path.resolve()


def _stamp(path: Path) -> list[Any]:
    st = path.stat()
    return [str(path), st.st_mtime_ns, st.st_size]


def _cache_file(config: Path) -> Path:
    digest = hashlib.sha1(str(config).encode()).hexdigest()[:16]
    return cache_dir() / f"robot-{config.stem}-{digest}.json"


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


def _from_model(config: Path) -> tuple[RobotNames, list[Path]]:
    from taskc.robot import load_robot

    robot = load_robot(config)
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
    sources = [p for p in (robot.config_path, robot.urdf_path, robot.srdf_path) if p is not None]
    return names, [Path(p) for p in sources]


_MEMO: dict[Path, RobotNames] = {}


def robot_names(
    name_or_path: str, base_dir: str | os.PathLike[str] = ".", root: str | None = None
) -> RobotNames:
    """The names of a robot, from the disk cache when its files are unchanged.

    Args:
        name_or_path: A bundled robot's name or a config path (relative to ``base_dir``).
        base_dir: The task file's directory.
        root: When given, a config path must stay inside this directory.

    Raises:
        RobotConfigError: The robot does not exist or its config is invalid.
    """
    config = config_path(name_or_path, base_dir, root)
    found = _MEMO.get(config)
    if found is not None:
        return found
    cache = _cache_file(config)
    found = _read(cache)
    if found is None:
        found, sources = _from_model(config)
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
    _MEMO[config] = found
    return found

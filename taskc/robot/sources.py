"""Reading a robot config's sources: the YAML (validated), the URDF, the SRDF, the model."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import pinocchio as pin
from pydantic import BaseModel, ValidationError

from taskc.errors import closest, unknown_name
from taskc.robot import resources
from taskc.robot.config import PackageFile, RobotConfig
from taskc.robot.diagnostics import Reporter
from taskc.robot.urdf import UrdfInfo, read_urdf
from taskc.robot.xmlread import XmlProblem, parse_xml_file
from taskc.safetext import quote
from taskc.spec.diagnostics import simple_message
from taskc.spec.files import FileRefused, confine, inside
from taskc.spec.loader import load_yaml
from taskc.spec.meshes import mesh_problem
from taskc.spec.source import YamlPath


def parse_config(report: Reporter) -> RobotConfig:
    """Parse and validate the config file; sets ``report.doc`` for located errors."""
    path = report.path
    report.doc = load_yaml(path, includes=False)
    if not report.doc.ok:
        report.diagnostics.extend(report.doc.diagnostics)
        report.raise_if_any()
    if not isinstance(report.doc.data, dict):
        report.error((), "a robot config must be a mapping (name, urdf, groups, ...)")
        report.raise_if_any()
    return validate_config(report, report.doc.data)


def validate_config(report: Reporter, data: dict[str, Any]) -> RobotConfig:
    """Validate config data (a file's, or merged with an SRDF's); errors are raised, located."""
    try:
        return RobotConfig.model_validate(data)
    except ValidationError as exc:
        for err in exc.errors():
            loc = tuple(p for p in err["loc"] if not _is_union_tag(p))
            message = simple_message(err) or str(err["msg"]).removeprefix("Value error, ")
            if err["type"] == "extra_forbidden":
                message = "unknown key; " + _valid_keys(loc)
            elif err["type"] == "missing":
                message = f"missing required key '{loc[-1]}'"
                loc = loc[:-1]
            report.error(loc, message)
        report.raise_if_any()
        raise AssertionError("unreachable") from None  # pragma: no cover


def resolve_file(
    report: Reporter,
    ref: str | PackageFile | None,
    at: YamlPath,
    kind: str,
    base_dir: Path,
    root: Path | None = None,
) -> Path | None:
    """The file a config names (relative to ``base_dir``, or in a data package).

    With ``root`` (a user's robot config, see :func:`taskc.robot.loader.load_robot`), a
    path must stay inside it, as a task's includes do; it is refused before it is read.
    """
    if ref is None:
        return None
    if root is not None and isinstance(ref, str):
        try:
            confine(ref, str(base_dir), str(root))
        except FileRefused as refused:
            report.error(at, f"{kind} file {quote(ref)}: it {refused}")
            return None
    if isinstance(ref, PackageFile):
        if ref.package not in resources.KNOWN_PACKAGES:
            report.error(
                (*at, "package"),
                unknown_name("package", ref.package, resources.KNOWN_PACKAGES)
                + "; or give a path relative to the config file",
            )
            return None
        root = resources.package_dir(ref.package)
        candidate = root / ref.path
        where = f"in package '{ref.package}' ({root})"
        at = (*at, "path")
    else:
        candidate = (base_dir / Path(ref).expanduser()).resolve()
        where = f"relative to {base_dir}"
    if not candidate.is_file():
        report.error(at, f"{kind} file not found: {candidate}; fix the path ({where})")
        return None
    return candidate


def load_urdf_info(
    report: Reporter, urdf_path: Path, package_dirs: list[str], allowed: list[Path] | None = None
) -> UrdfInfo:
    """Read the URDF's structure and check that every mesh file exists and looks loadable.

    Args:
        report: Where problems go.
        urdf_path: The URDF (expanded, when it was xacro).
        package_dirs: Where ``package://`` meshes are looked up.
        allowed: For a user's robot: the folders its mesh files must be in (the root
            and the package folders); None for a bundled robot.
    """
    try:
        parse_xml_file(urdf_path)  # refuse DTDs and entities before anything else reads it
        info = read_urdf(urdf_path)
    except (OSError, UnicodeDecodeError) as exc:
        report.fail(urdf_path, f"cannot read the URDF: {exc}")
    except XmlProblem as exc:
        report.fail(urdf_path, f"invalid URDF: {exc}", exc.line, exc.column)
    except ET.ParseError as exc:
        line, col = exc.position
        report.fail(urdf_path, f"invalid URDF XML: {exc}", line, col + 1)
    for mesh in info.meshes:
        problem = resources.uri_problem(mesh.filename, urdf_path.parent, package_dirs)
        if problem is None:
            found = resources.resolve_uri(mesh.filename, urdf_path.parent, package_dirs)
            assert found is not None  # else uri_problem says why
            if allowed is not None and not any(inside(str(found), str(a)) for a in allowed):
                problem = (
                    f"mesh file {quote(mesh.filename, 200)} is outside the root and the "
                    "robot's package folders; a robot config given by the task may only "
                    "name files inside them"
                )
            else:
                problem = mesh_problem(str(found))
        if problem is not None:
            report.file_error(urdf_path, problem, mesh.line, mesh.column, f"link '{mesh.link}'")
    report.raise_if_any()
    return info


def build_model(report: Reporter, urdf_path: Path) -> pin.Model:
    """The Pinocchio model of the URDF, mimic joints following their primary (fixed base)."""
    try:
        model = pin.buildModelFromUrdf(str(urdf_path), mimic=True)
    except (RuntimeError, ValueError) as exc:
        report.fail(urdf_path, f"pinocchio cannot read the URDF: {exc}")
    odd = [
        model.names[j] for j in range(1, model.njoints) if model.joints[j].nq != model.joints[j].nv
    ]
    if odd:
        report.error(
            ("urdf",),
            f"joints with nq != nv are not supported: {', '.join(odd)}; "
            "give continuous joints limits (type revolute)",
        )
        report.raise_if_any()
    return model


def _valid_keys(loc: YamlPath) -> str:
    """Where ``loc`` is an unknown key: the closest allowed key, else all of them."""
    schema: type[BaseModel] = RobotConfig
    for part in loc[:-1]:
        field = schema.model_fields.get(str(part))
        if field is None:
            continue  # a user-chosen name (group, end effector, ...)
        for arg in reversed(_flatten(field.annotation)):
            if isinstance(arg, type) and issubclass(arg, BaseModel):
                schema = arg
                break
    keys = list(schema.model_fields)
    guess = closest(str(loc[-1]), keys) if loc else None
    return f"did you mean '{guess}'?" if guess else "valid keys: " + ", ".join(keys)


def _flatten(annotation: object) -> list[object]:
    args = getattr(annotation, "__args__", None)
    if not args:
        return [annotation]
    return [leaf for arg in args for leaf in _flatten(arg)]


def _is_union_tag(part: object) -> bool:
    """Pydantic's union-member entries in an error location (not YAML keys)."""
    tags = ("str", "PackageFile", "RobotSources")
    return part in tags or (isinstance(part, str) and part.startswith("tuple["))

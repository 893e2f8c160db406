"""Where robot files live: bundled configs, installed data packages, ``package://`` URIs."""

from __future__ import annotations

import os
import sysconfig
from functools import cache
from pathlib import Path

#: Data packages a config may name in ``{package: ..., path: ...}``, and where they live
#: relative to the cmeel ``share`` folder.
KNOWN_PACKAGES = ("example-robot-data",)


@cache
def share_dir() -> Path:
    """The cmeel ``share`` folder that holds ``example-robot-data`` (no import needed)."""
    for key in ("purelib", "platlib"):
        candidate = Path(sysconfig.get_paths()[key]) / "cmeel.prefix" / "share"
        if (candidate / "example-robot-data").is_dir():
            return candidate
    return Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix" / "share"


def cache_dir() -> Path:
    """Where taskc caches derived files: ``$TASKC_CACHE_DIR``, else ``$XDG_CACHE_HOME/taskc``.

    The default without either variable is ``~/.cache/taskc``.
    """
    explicit = os.environ.get("TASKC_CACHE_DIR")
    if explicit:
        return Path(explicit)
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "taskc"


def package_dir(package: str) -> Path:
    """The data folder of an installed package named in a config."""
    return share_dir() / package


def bundled_dir() -> Path:
    """The folder of the bundled robot configs.

    In a source checkout (and an editable install) that is ``robots/`` next to the
    ``taskc`` package; a wheel installs the same files as data under
    ``<prefix>/share/taskc/robots``.
    """
    source = Path(__file__).resolve().parents[2] / "robots"
    if source.is_dir():
        return source
    return Path(sysconfig.get_paths()["data"]) / "share" / "taskc" / "robots"


def resolve_uri(uri: str, base_dir: Path, package_dirs: list[str]) -> Path | None:
    """Resolve a URDF mesh filename (``package://``, ``file://`` or relative) to a file.

    Returns None when the URI is malformed or names no file.
    """
    if uri.startswith("package://"):
        rest = uri[len("package://") :]
        if "/" not in rest or rest.startswith("/"):
            return None
        for folder in package_dirs:
            candidate = Path(folder) / rest
            if candidate.is_file():
                return candidate
        return None
    if "://" in uri and not uri.startswith("file://"):
        return None
    raw = uri[len("file://") :] if uri.startswith("file://") else uri
    if not raw:
        return None
    candidate = Path(raw) if Path(raw).is_absolute() else base_dir / raw
    return candidate if candidate.is_file() else None


def uri_problem(uri: str, base_dir: Path, package_dirs: list[str]) -> str | None:
    """Why a URDF mesh filename cannot be used, or None when it names a file."""
    if resolve_uri(uri, base_dir, package_dirs) is not None:
        return None
    scheme, sep, rest = uri.partition("://")
    malformed = (
        not uri
        or (not sep and ":" in uri.split("/", 1)[0])  # 'package:/x', 'package:x'
        or (sep and scheme not in ("package", "file"))
        or (scheme == "package" and sep and ("/" not in rest or rest.startswith("/")))
    )
    if malformed:
        return (
            f"malformed mesh path '{uri}'; write 'package://PACKAGE/PATH' (e.g. "
            "'package://example-robot-data/robots/...') or a path relative to the URDF"
        )
    where = ", ".join(package_dirs) if scheme == "package" else str(base_dir)
    return f"mesh file not found: '{uri}' (looked in {where}); fix the path"

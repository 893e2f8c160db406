"""read_bytes() and confine(): only regular files of bounded size, only inside the root."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from taskc.spec.files import MAX_FILE_BYTES, FileMissing, FileRefused, confine, read_bytes


def test_reads_a_regular_file(tmp_path: Path) -> None:
    path = tmp_path / "a.yaml"
    path.write_bytes(b"a: 1\n")
    assert read_bytes(path) == b"a: 1\n"


def test_refuses_what_is_not_a_regular_file(tmp_path: Path) -> None:
    fifo = tmp_path / "pipe.yaml"
    os.mkfifo(fifo)
    with pytest.raises(FileRefused, match=r"^is a FIFO \(named pipe\), not a file$"):
        read_bytes(fifo)  # returns at once: nothing waits for a writer
    with pytest.raises(FileRefused, match=r"^is a device, not a file$"):
        read_bytes("/dev/zero")
    with pytest.raises(FileRefused, match=r"^is a directory, not a file$"):
        read_bytes(tmp_path)
    with pytest.raises(FileMissing, match=r"^no such file$"):
        read_bytes(tmp_path / "nope.yaml")


def test_refuses_files_over_the_limit_before_reading(tmp_path: Path) -> None:
    big = tmp_path / "big.yaml"
    with big.open("wb") as stream:
        stream.truncate(MAX_FILE_BYTES + 1)  # sparse: refused from its size alone
    with pytest.raises(FileRefused, match=r"^is too large \(16.8 MB; at most 16 MB are read\)$"):
        read_bytes(big)
    small = tmp_path / "small.yaml"
    small.write_bytes(b"x" * 11)
    with pytest.raises(FileRefused, match="too large"):
        read_bytes(small, limit=10)


def test_confine_keeps_includes_inside_the_root(tmp_path: Path) -> None:
    root = tmp_path / "root"
    (root / "sub").mkdir(parents=True)
    (root / "sub" / "a.yaml").write_text("a: 1\n")
    (tmp_path / "secret.yaml").write_text("s: 1\n")
    (root / "link.yaml").symlink_to(tmp_path / "secret.yaml")
    (root / "inner.yaml").symlink_to(root / "sub" / "a.yaml")
    assert confine("sub/a.yaml", str(root), str(root)) == str(root / "sub" / "a.yaml")
    assert confine("../sub/a.yaml", str(root / "sub"), str(root)) == str(root / "sub" / "a.yaml")
    assert confine("inner.yaml", str(root), str(root)) == str(root / "inner.yaml")
    where = f"'{root}'"
    with pytest.raises(FileRefused) as absolute:
        confine("/etc/passwd", str(root), str(root))
    assert str(absolute.value) == (
        "is an absolute path; an include is relative to the including file and stays inside "
        f"the root {where} (choose another root with --root)"
    )
    with pytest.raises(FileRefused) as escape:
        confine("../secret.yaml", str(root), str(root))
    assert str(escape.value) == f"leaves the root {where} (choose another root with --root)"
    with pytest.raises(FileRefused) as link:
        confine("link.yaml", str(root), str(root))
    assert str(link.value) == f"is a symlink to a file outside the root {where}"
    assert confine("../secret.yaml", str(root), str(tmp_path)) == str(tmp_path / "secret.yaml")

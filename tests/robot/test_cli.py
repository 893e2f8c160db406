"""`taskc robots` lists the bundled robots and describes one."""

from __future__ import annotations

from typer.testing import CliRunner

from taskc.cli.app import app

runner = CliRunner()


def invoke(*args: str):  # type: ignore[no-untyped-def]
    # While `robots` is the app's only command, typer runs it without its name.
    single = (
        len(app.registered_commands) == 1
        and app.registered_callback is None
        and not app.registered_groups
    )
    return runner.invoke(app, list(args) if single else ["robots", *args])


def test_lists_bundled_robots() -> None:
    result = invoke()
    assert result.exit_code == 0, result.output
    names = [line.split()[0] for line in result.output.splitlines()]
    assert names == ["baxter", "panda", "testbot", "ur5"]
    assert "Franka Emika Panda" in result.output


def test_describes_panda() -> None:
    result = invoke("panda")
    assert result.exit_code == 0, result.output
    out = result.output
    assert "panda_arm (7 joints, chain panda_link0 -> panda_link8)" in out
    assert "hand: group hand, parent link panda_link8, parent group panda_arm" in out
    assert "ready (panda_arm): panda_joint1=0, panda_joint2=-0.785" in out
    assert "open (hand): panda_finger_joint1=0.035" in out
    assert "panda_leftfinger" in out.splitlines()[-1]


def test_unknown_robot_is_a_clean_error() -> None:
    result = invoke("pandaa")
    assert result.exit_code == 1
    assert "unknown robot 'pandaa' (did you mean 'panda'?)" in result.output
    assert "Traceback" not in result.output


def test_config_path(tmp_path) -> None:  # type: ignore[no-untyped-def]
    config = tmp_path / "bad.yaml"
    config.write_text("name: bad\nurdf: missing.urdf\ngroups: {}\n")
    result = invoke(str(config))
    assert result.exit_code == 1
    assert f"{config}:2:1: error: urdf: URDF file not found" in result.output

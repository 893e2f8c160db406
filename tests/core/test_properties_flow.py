"""Properties through the tree: from the parent at init, from interface states at compute."""

from __future__ import annotations

from typing import Any

import pytest

from taskc.core import Generator, InterfaceState, PropagatingForward, SerialContainer, Task
from taskc.errors import InitError


class PropsGenerator(Generator):
    """Spawns one state carrying ``props``."""

    def __init__(self, props: dict[str, Any], **kwargs: Any) -> None:
        super().__init__("gen", **kwargs)
        self.props = props
        self.done = False

    def can_compute(self) -> bool:
        return not self.done

    def compute(self) -> None:
        self.done = True
        self.spawn(InterfaceState(None, self.props), 0.0)


class Reader(PropagatingForward):
    """Records its ``target`` and ``group`` properties on every compute."""

    def __init__(self, name: str, **kwargs: Any) -> None:
        super().__init__(name, **kwargs)
        self.properties.declare("group", str, description="planning group")
        self.properties.declare("target", int, description="from the interface")
        self.properties.configure_init_from("parent", ["group"])
        self.properties.configure_init_from("interface", ["target"])
        self.seen: list[tuple[Any, Any]] = []

    def compute_forward(self, start: InterfaceState) -> None:
        self.seen.append((self.properties.get("group", None), self.properties.get("target", None)))
        self.send_forward(start, InterfaceState(start.scene), 1.0)


def test_parent_and_interface_initialization() -> None:
    reader = Reader("reader")
    t = Task(stages=[PropsGenerator({"target": 3}), SerialContainer("inner", [reader])])
    t.set_property("group", "arm")
    t.root.properties.expose_to(t.root["inner"].properties, ["group"])
    t.root["inner"].properties.configure_init_from("parent", ["group"])
    assert t.plan()
    assert reader.seen == [("arm", 3)]


def test_forward_properties_travel_with_the_state() -> None:
    first = Reader("first", forward_properties=["target"])
    second = Reader("second")
    t = Task(stages=[PropsGenerator({"target": 5}), first, second])
    assert t.plan()
    assert second.seen == [(None, 5)]
    first_end = first.solutions[0].end
    assert first_end is not None and first_end.properties == {"target": 5}
    last_end = t.solutions[0].end
    assert last_end is not None and last_end.properties == {}  # second forwards nothing


def test_interface_value_of_wrong_type_is_a_failure() -> None:
    reader = Reader("reader")
    t = Task(stages=[PropsGenerator({"target": "five"}), reader])
    assert not t.plan()
    assert reader.num_failures == 1
    assert "target" in reader.failures[0].comment


def test_parent_value_of_wrong_type_is_an_init_error() -> None:
    t = Task(stages=[PropsGenerator({}), Reader("reader")])
    t.set_property("group", 42)
    with pytest.raises(InitError) as info:
        t.init()
    assert info.value.errors[0][0] == "task/reader"
    assert "group" in info.value.errors[0][1]


def test_require_explains_where_the_value_was_expected_from() -> None:
    reader = Reader("reader")
    t = Task(stages=[PropsGenerator({}), SerialContainer("inner", [reader])])
    t.init()
    with pytest.raises(Exception) as info:
        reader.require("group")
    text = str(info.value)
    assert "task/inner/reader" in text
    assert "'group'" in text
    assert "task/inner" in text  # walks up to the parent

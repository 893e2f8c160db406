"""Properties: MTC's test_properties.cpp cases (§5, §9.7) plus taskc's own."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import pytest

from taskc.core.properties import (
    UNSET,
    Property,
    PropertyError,
    PropertyMap,
    undefined_error,
    undefined_message,
)
from taskc.errors import TaskcError

# --- MTC: PropertyMap.standard / directset / redeclare / reset / anytype ---------------------


def test_standard() -> None:
    props = PropertyMap()
    props.declare("double1", float, 1.0, "first double")
    props.declare("double2", float, 2.0)
    props.declare("double3", float, description="no default")
    assert props.get("double1") == 1.0
    assert props["double2"] == 2.0
    with pytest.raises(PropertyError, match=r"unknown property 'undeclared'"):
        props.get("undeclared")
    with pytest.raises(PropertyError, match=r"property 'double3' is undefined"):
        props.get("double3")
    assert props.get("double3", 3.0) == 3.0
    props.set("double4", 4.0)  # auto-declares
    assert "double4" in props
    assert props.property("double4").type_ is None
    assert props.get("double4") == 4.0


def test_directset() -> None:
    props = PropertyMap()
    props.set("int1", 1)
    assert props.get("int1") == 1
    assert props.to_dict() == {"int1": 1}
    props.set("any2", [2])
    assert props.get("any2") == [2]


def test_redeclare_with_other_type_fails() -> None:
    props = PropertyMap()
    props.declare("double1", float, 1.0)
    props.declare("double1", float)  # same type: fine, keeps the default
    assert props.get("double1") == 1.0
    with pytest.raises(PropertyError) as err:
        props.declare("double1", int)
    assert err.value.message == (
        "property 'double1' is already declared as float; cannot redeclare it as int"
    )
    assert err.value.name == "double1"
    with pytest.raises(PropertyError) as err:
        props.set("double1", "one")
    assert str(err.value) == "property 'double1' expects float, got str ('one')"


def test_reset() -> None:
    props = PropertyMap()
    props.declare("int1", int)
    props.set_current("int1", 1)  # temporary
    assert props.get("int1") == 1
    assert props.property("int1").default is UNSET
    props.reset()
    assert not props.property("int1").is_defined()
    props.set("int1", 1)  # user-set: survives reset
    props.reset()
    assert props.get("int1") == 1
    props.set_current("int1", 2)
    assert props.get("int1") == 2
    props.reset()
    assert props.get("int1") == 1


def test_anytype() -> None:
    props = PropertyMap()
    props.declare("any", None)
    for value in (1, 2.5, "three", {"four": 4}, None):
        props.set("any", value)
        assert props.get("any") == value


def test_roundtrip_python_types() -> None:  # MTC python test_mtc.py
    props = PropertyMap()
    values = {"double": 3.14, "long": 42, "bool": True, "str": "hello", "pose": {"xyz": [0, 0, 1]}}
    props.update(values)
    assert props.to_dict() == values
    assert list(props) == list(values)
    assert len(props) == 5


def test_set_undeclared_to_unset_fails() -> None:
    props = PropertyMap()
    with pytest.raises(PropertyError, match="cannot set undeclared property 'x' to UNSET"):
        props.set("x", UNSET)


# --- MTC: InitFromTest ------------------------------------------------------------------


@pytest.fixture
def master() -> PropertyMap:
    props = PropertyMap()
    props.set("d1", 1.0)
    props.set("d2", 2.0)
    props.set("d4", 4.0)
    return props


@pytest.fixture
def slave() -> PropertyMap:
    props = PropertyMap()
    for name in ("d1", "d2", "d3"):
        props.declare(name, float)
    return props


def test_init_from_standard(master: PropertyMap, slave: PropertyMap) -> None:
    slave.configure_init_from("parent")
    slave.perform_init_from("parent", master)
    assert slave.get("d1") == 1.0
    assert slave.get("d2") == 2.0
    assert not slave.property("d3").is_defined()
    assert "d4" not in slave


def test_init_from_limited(master: PropertyMap, slave: PropertyMap) -> None:
    slave.configure_init_from("parent", ["d1"])
    slave.perform_init_from("parent", master)
    assert slave.get("d1") == 1.0
    assert not slave.property("d2").is_defined()


def test_init_from_other_source_id_has_no_effect(master: PropertyMap, slave: PropertyMap) -> None:
    slave.configure_init_from("parent")
    slave.perform_init_from("interface", master)
    assert slave.to_dict() == {}


def test_init_from_multiple_source_ids(slave: PropertyMap) -> None:
    slave.configure_init_from("parent")
    slave.configure_init_from("parent")  # same source: fine
    with pytest.raises(PropertyError) as err:
        slave.configure_init_from("interface")
    assert err.value.message == (
        "property 'd1' already initializes from parent; "
        "cannot also configure it to initialize from interface"
    )


def test_init_from_other_name(master: PropertyMap, slave: PropertyMap) -> None:
    slave.property("d1").configure_init_from("parent", "d2")
    slave.perform_init_from("parent", master)
    assert slave.get("d1") == 2.0


def test_init_from_function(master: PropertyMap, slave: PropertyMap) -> None:
    def total(values: Mapping[str, Any]) -> float:
        return float(values["d1"] + values["d2"])

    slave.property("d3").configure_init_from("parent", total)
    slave.perform_init_from("parent", master)
    assert slave.get("d3") == 3.0


def test_init_from_function_missing_input_leaves_undefined(slave: PropertyMap) -> None:
    slave.property("d3").configure_init_from("parent", lambda values: values["nope"])
    slave.perform_init_from("parent", PropertyMap())
    assert not slave.property("d3").is_defined()


# --- precedence -------------------------------------------------------------------------


def _stage(**declared: Any) -> PropertyMap:
    props = PropertyMap()
    for name, default in declared.items():
        props.declare(name, str, default)
    return props


def test_user_set_wins_over_parent_and_interface() -> None:
    child = _stage(group=UNSET)
    child.configure_init_from(("parent", "interface"))
    child.set("group", "mine")
    child.perform_init_from("parent", {"group": "parent's"})
    child.perform_init_from("interface", {"group": "state's"})
    assert child.get("group") == "mine"
    assert child.property("group").initialized_from is None


def test_parent_beats_interface_when_both_define_it() -> None:
    # MTC's code (not its header comment): MANUAL > CURRENT > PARENT > INTERFACE.
    child = _stage(ik_frame=UNSET)
    child.configure_init_from(("parent", "interface"), ["ik_frame"])
    assert child.property("ik_frame").init_sources == ("parent", "interface")
    assert child.property("ik_frame").init_source == "parent"
    child.perform_init_from("parent", {"ik_frame": "hand"})
    child.perform_init_from("interface", {"ik_frame": "object"})
    assert child.get("ik_frame") == "hand"
    assert child.property("ik_frame").initialized_from == "parent"


def test_interface_fills_in_when_parent_has_no_value() -> None:
    child = _stage(ik_frame=UNSET)
    child.configure_init_from(["interface", "parent"])
    child.perform_init_from("parent", {})
    child.perform_init_from("interface", {"ik_frame": "object"})
    assert child.get("ik_frame") == "object"
    assert child.property("ik_frame").initialized_from == "interface"


def test_source_value_beats_default() -> None:
    child = _stage(group="default group")
    child.configure_init_from("parent")
    child.perform_init_from("parent", {"group": "arm"})
    assert child.get("group") == "arm"
    child.reset()
    assert child.get("group") == "default group"


def test_declared_default_is_overwritten_by_parent_like_mtc_marker_ns() -> None:
    # §5 quirk: a default (marker_ns = own name) loses to the parent's value; user-set wins.
    child = _stage(marker_ns="approach")
    child.configure_init_from("parent")
    child.perform_init_from("parent", {"marker_ns": "pick"})
    assert child.get("marker_ns") == "pick"
    child.reset()
    child.set("marker_ns", "approach")
    child.perform_init_from("parent", {"marker_ns": "pick"})
    assert child.get("marker_ns") == "approach"


def test_parent_default_is_inherited() -> None:
    parent = PropertyMap()
    parent.declare("pruning", bool, False)
    child = PropertyMap()
    child.declare("pruning", bool, True)
    child.configure_init_from("parent", ["pruning"])
    child.perform_init_from("parent", parent)
    assert child.get("pruning") is False


def test_parent_undefined_value_is_not_taken() -> None:
    parent = PropertyMap()
    parent.declare("group", str)
    child = _stage(group="fallback")
    child.configure_init_from("parent")
    child.perform_init_from("parent", parent)
    assert child.get("group") == "fallback"
    assert child.property("group").initialized_from is None
    child.perform_init_from("parent", {"group": UNSET})
    assert child.get("group") == "fallback"


def test_set_current_beats_sources_until_reset() -> None:
    child = _stage(group=UNSET)
    child.configure_init_from("parent")
    child.set_current("group", "temp")
    child.perform_init_from("parent", {"group": "arm"})
    assert child.get("group") == "temp"
    child.reset()
    child.perform_init_from("parent", {"group": "arm"})
    assert child.get("group") == "arm"


# --- init cycles: parent on init(), interface per state ----------------------------------


def test_reset_between_inits_takes_the_new_parent_value() -> None:
    parent = PropertyMap()
    parent.set("group", "arm")
    child = _stage(group=UNSET, eef=UNSET)
    child.configure_init_from("parent")
    child.set("eef", "hand")
    for group in ("arm", "other_arm"):  # what Stage.init() does: reset, then init from parent
        parent.set("group", group)
        child.reset()
        child.perform_init_from("parent", parent)
        assert child.get("group") == group
        assert child.get("eef") == "hand"
    parent.set("group", UNSET)  # parent no longer defines it
    child.reset()
    child.perform_init_from("parent", parent)
    assert not child.property("group").is_defined()


def test_parent_reinit_without_reset_does_not_keep_a_stale_value() -> None:
    child = _stage(group=UNSET)
    child.configure_init_from("parent")
    child.perform_init_from("parent", {"group": "arm"})
    child.perform_init_from("parent", {})
    assert not child.property("group").is_defined()


def test_interface_value_is_reinitialized_for_each_state() -> None:
    stage = PropertyMap()
    stage.declare("target_pose", dict)
    stage.configure_init_from("interface", ["target_pose"])
    for x in (0.1, 0.2, 0.3):
        state = PropertyMap()
        state.set("target_pose", {"xyz": [x, 0, 0]})
        stage.perform_init_from("interface", state)
        assert stage.get("target_pose") == {"xyz": [x, 0, 0]}


def test_interface_value_does_not_outlive_its_state_quirk_fixed() -> None:
    # MTC skips a state that lacks the property and keeps the previous state's value.
    stage = PropertyMap()
    stage.declare("target_pose", dict)
    stage.configure_init_from("interface", ["target_pose"])
    stage.perform_init_from("interface", {"target_pose": {"xyz": [1, 0, 0]}})
    stage.perform_init_from("interface", PropertyMap())
    assert not stage.property("target_pose").is_defined()


def test_interface_init_does_not_touch_parent_initialized_properties() -> None:
    stage = _stage(group=UNSET, target=UNSET)
    stage.configure_init_from("parent", ["group"])
    stage.configure_init_from("interface", ["target"])
    stage.perform_init_from("parent", {"group": "arm", "target": "ignored"})
    stage.perform_init_from("interface", {"group": "ignored", "target": "object"})
    assert stage.to_dict() == {"group": "arm", "target": "object"}


def test_configure_all_covers_only_properties_declared_so_far() -> None:
    stage = _stage(a=UNSET)
    stage.configure_init_from("parent")
    stage.declare("b", str)
    stage.perform_init_from("parent", {"a": "A", "b": "B"})
    assert stage.to_dict() == {"a": "A"}
    assert stage.property("b").init_source is None


def test_configure_undeclared_name_is_an_error_with_suggestion() -> None:
    stage = _stage(group=UNSET)
    with pytest.raises(PropertyError) as err:
        stage.configure_init_from("parent", ["grup"])
    assert str(err.value) == "unknown property 'grup' (did you mean 'group'?)"


def test_unknown_source_is_an_error() -> None:
    stage = _stage(group=UNSET)
    with pytest.raises(PropertyError, match="unknown property source 'parnet'"):
        stage.configure_init_from("parnet")  # type: ignore[arg-type]


def test_source_value_is_type_checked() -> None:
    stage = PropertyMap()
    stage.declare("max_ik_solutions", int, 1)
    stage.configure_init_from("parent")
    with pytest.raises(PropertyError) as err:
        stage.perform_init_from("parent", {"max_ik_solutions": "eight"})
    assert str(err.value) == "property 'max_ik_solutions' expects int, got str ('eight')"


# --- types ------------------------------------------------------------------------------


def test_type_error_message_names_property_expected_and_got() -> None:
    props = PropertyMap()
    props.declare("timeout", float, 1.0)
    with pytest.raises(PropertyError) as err:
        props.set("timeout", [1, 2])
    assert err.value.message == "property 'timeout' expects float, got list ([1, 2])"
    assert err.value.name == "timeout"
    assert isinstance(err.value, TaskcError)


def test_type_error_for_tuple_types_and_long_values() -> None:
    props = PropertyMap()
    props.declare("goal", (str, dict))
    with pytest.raises(PropertyError) as err:
        props.set("goal", list(range(100)))
    assert (
        str(err.value)
        == "property 'goal' expects str | dict, got list ([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11...)"
    )
    props.set("goal", "ready")
    props.set("goal", {"joint1": 0.5})


def test_bool_is_not_an_int() -> None:
    props = PropertyMap()
    props.declare("max_ik_solutions", int, 1)
    with pytest.raises(PropertyError) as err:
        props.set("max_ik_solutions", True)
    assert str(err.value) == "property 'max_ik_solutions' expects int, got bool (True)"


def test_int_is_accepted_as_float_unlike_mtc() -> None:
    # MTC rejects an int for a double property; YAML writes `timeout: 5`, so taskc converts.
    props = PropertyMap()
    props.declare("timeout", float)
    props.set("timeout", 5)
    assert props.get("timeout") == 5.0
    assert type(props.get("timeout")) is float


def test_mistyped_default_is_an_error() -> None:
    with pytest.raises(PropertyError, match=r"property 'n' expects int, got str \('x'\)"):
        PropertyMap().declare("n", int, "x")


def test_declare_with_a_non_class_is_an_error() -> None:
    with pytest.raises(PropertyError, match="must be declared with a class"):
        PropertyMap().declare("names", list[str])


def test_redeclare_updates_default_and_description() -> None:
    props = PropertyMap()
    props.declare("timeout", float, description="seconds")
    prop = props.declare("timeout", (float,), 2.0, "seconds to plan")
    assert prop is props.property("timeout")
    assert props.describe() == [("timeout", "float", 2.0, "seconds to plan")]


def test_property_set_on_the_fly_may_be_narrowed_by_a_declaration() -> None:
    props = PropertyMap()
    props.set("timeout", 3)
    props.declare("timeout", float, description="seconds")
    assert props.get("timeout") == 3.0
    with pytest.raises(PropertyError, match="already declared as float"):
        props.declare("timeout", int)
    props.set("group", 7)
    with pytest.raises(PropertyError, match="expects str, got int"):
        props.declare("group", str)


def test_explicit_any_declaration_cannot_be_narrowed() -> None:
    props = PropertyMap()
    props.declare("value")
    with pytest.raises(PropertyError, match="already declared as any; cannot redeclare it as int"):
        props.declare("value", int)


# --- names, lookup ----------------------------------------------------------------------


def test_unknown_name_suggests_closest() -> None:
    props = _stage(group=UNSET, eef=UNSET, ik_frame=UNSET)
    with pytest.raises(PropertyError) as err:
        props.get("ik_fram")
    assert str(err.value) == "unknown property 'ik_fram' (did you mean 'ik_frame'?)"
    with pytest.raises(PropertyError) as err:
        props.property("zzz")
    assert str(err.value) == "unknown property 'zzz'; valid: eef, group, ik_frame"


def test_undefined_get_message() -> None:
    props = _stage(group=UNSET)
    props.configure_init_from("parent")
    with pytest.raises(PropertyError) as err:
        props["group"]
    assert str(err.value) == (
        "property 'group' is undefined: not set, no default, and not inherited from a parent"
    )


def test_get_with_default_covers_undeclared_and_undefined() -> None:
    props = _stage(group=UNSET)
    assert props.get("group", "x") == "x"
    assert props.get("nothing", 0) == 0


def test_names_order_to_dict_describe() -> None:
    props = PropertyMap()
    props.declare("timeout", float, 1.0, "seconds")
    props.declare("group", str, description="planning group")
    props.declare("anything")
    assert props.names() == ["timeout", "group", "anything"]
    assert props.to_dict() == {"timeout": 1.0}
    assert props.to_dict(defined_only=False) == {
        "timeout": 1.0,
        "group": UNSET,
        "anything": UNSET,
    }
    assert props.describe() == [
        ("timeout", "float", 1.0, "seconds"),
        ("group", "str", UNSET, "planning group"),
        ("anything", "any", UNSET, ""),
    ]
    assert props.missing(["timeout", "group", "nope"]) == ["group", "nope"]


def test_unset_sentinel() -> None:
    assert repr(UNSET) == "UNSET"
    assert not UNSET
    assert repr(Property("x", int)) == "Property('x', int, value=UNSET)"


# --- expose_to / forward_to ---------------------------------------------------------------


def test_expose_to_declares_same_type_description_default_and_copies_user_values() -> None:
    container = PropertyMap()
    container.declare("eef", str, description="end effector")
    container.declare("timeout", float, 5.0, "seconds")
    container.set("eef", "hand")
    child = PropertyMap()
    container.expose_to(child, ["eef", "timeout"])
    assert child.describe() == [
        ("eef", "str", UNSET, "end effector"),
        ("timeout", "float", 5.0, "seconds"),
    ]
    assert child.get("eef") == "hand"
    assert child.property("eef").is_user_set()
    assert not child.property("timeout").is_user_set()


def test_expose_to_renamed_and_errors() -> None:
    container = PropertyMap()
    container.declare("eef", str)
    child = PropertyMap()
    container.expose_to(child, ["eef"], rename={"eef": "end_effector"})
    assert child.names() == ["end_effector"]
    with pytest.raises(PropertyError, match=r"unknown property 'ef' \(did you mean 'eef'\?\)"):
        container.expose_to(child, ["ef"])
    other = PropertyMap()
    other.declare("eef", int)
    with pytest.raises(PropertyError, match="already declared as int; cannot redeclare it as str"):
        container.expose_to(other, ["eef"])


def test_expose_then_inherit_like_the_pick_template() -> None:
    task = PropertyMap()
    task.set("group", "panda_arm")
    pick = PropertyMap()
    pick.declare("group", str, description="planning group")
    pick.configure_init_from("parent")
    approach = PropertyMap()
    pick.expose_to(approach, ["group"])
    approach.configure_init_from("parent", ["group"])
    pick.perform_init_from("parent", task)
    approach.perform_init_from("parent", pick)
    assert approach.get("group") == "panda_arm"


def test_forward_to_copies_defined_values_through_states() -> None:
    incoming = PropertyMap()
    incoming.declare("grasp", str, description="closed hand pose")
    incoming.set("grasp", "close")
    incoming.set("object", "box")
    incoming.declare("pregrasp", str)  # undefined: skipped
    outgoing = PropertyMap()
    assert incoming.forward_to(outgoing, ["grasp", "object", "pregrasp", "nope"]) == [
        "grasp",
        "object",
    ]
    assert outgoing.to_dict() == {"grasp": "close", "object": "box"}
    assert outgoing.property("grasp").type_ is str
    assert outgoing.property("grasp").description == "closed hand pose"


# --- errors that walk up the tree -----------------------------------------------------------


def _tree(
    *, task_declares: bool, pick_declares: bool, pick_inherits: bool
) -> list[tuple[str, PropertyMap]]:
    task = PropertyMap()
    if task_declares:
        task.declare("group", str)
    pick = PropertyMap()
    if pick_declares:
        pick.declare("group", str)
        if pick_inherits:
            pick.configure_init_from("parent")
    approach = _stage(group=UNSET)
    approach.configure_init_from("parent")
    return [("task/pick/approach", approach), ("task/pick", pick), ("task", task)]


def test_undefined_message_parent_does_not_define_it() -> None:
    chain = _tree(task_declares=False, pick_declares=True, pick_inherits=False)
    assert undefined_message("group", chain) == (
        "property 'group' of stage 'task/pick/approach' is undefined: not set, no default, "
        "and not inherited from parent 'task/pick' (which does not define it either)"
    )


def test_undefined_message_walks_up_to_the_root() -> None:
    chain = _tree(task_declares=True, pick_declares=True, pick_inherits=True)
    assert undefined_message("group", chain) == (
        "property 'group' of stage 'task/pick/approach' is undefined: not set, no default, "
        "and not inherited from parent 'task/pick' (which does not define it either, "
        "and inherits it from 'task', which does not define it either)"
    )
    chain = _tree(task_declares=False, pick_declares=True, pick_inherits=True)
    assert undefined_message("group", chain).endswith(
        "(which does not define it either, and inherits it from 'task', which does not declare it)"
    )


def test_undefined_message_parent_does_not_declare_it() -> None:
    chain = _tree(task_declares=False, pick_declares=False, pick_inherits=False)
    chain[1][1].declare("grup", str)
    assert undefined_message("group", chain).endswith(
        "not inherited from parent 'task/pick' (which does not declare it; did you mean 'grup'?)"
    )


def test_undefined_message_not_configured_to_inherit_and_interface() -> None:
    parent = PropertyMap()
    parent.set("target_pose", "somewhere")
    stage = PropertyMap()
    stage.declare("target_pose", str)
    stage.configure_init_from("interface")
    assert undefined_message("target_pose", [("task/ik", stage), ("task", parent)]) == (
        "property 'target_pose' of stage 'task/ik' is undefined: not set, no default, "
        "not configured to inherit from parent 'task' (which defines it), "
        "and not provided by the interface state"
    )


def test_undefined_message_unknown_and_defined() -> None:
    stage = _stage(group=UNSET)
    assert undefined_message("grop", [("task/a", stage)]) == (
        "unknown property 'grop' of stage 'task/a' (did you mean 'group'?)"
    )
    stage.set("group", "arm")
    assert undefined_message("group", [("task/a", stage)]) == (
        "property 'group' of stage 'task/a' is defined ('arm')"
    )


def test_undefined_error_carries_name_and_path() -> None:
    chain = _tree(task_declares=False, pick_declares=True, pick_inherits=False)
    err = undefined_error("group", chain)
    assert err.name == "group"
    assert err.stage_path == "task/pick/approach"
    assert str(err) == err.message  # the message names the stage already: no prefix


def test_property_error_stage_path_set_later_prefixes_str() -> None:
    props = PropertyMap()
    props.declare("timeout", float)
    with pytest.raises(PropertyError) as err:
        props.set("timeout", "soon")
    err.value.stage_path = "task/pick/approach"
    assert str(err.value) == (
        "task/pick/approach: property 'timeout' expects float, got str ('soon')"
    )


def test_undefined_message_not_configured_and_parent_undefined() -> None:
    parent = PropertyMap()
    parent.declare("group", str)
    stage = _stage(group=UNSET)
    assert undefined_message("group", [("task/a", stage), ("task", parent)]) == (
        "property 'group' of stage 'task/a' is undefined: not set, no default, "
        "and not configured to inherit from parent 'task'"
    )
    assert undefined_message("group", [("", stage)]) == (
        "property 'group' is undefined: not set and no default"
    )

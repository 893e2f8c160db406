"""Merging a robot config with its SRDF and joint_limits.yaml into one config mapping."""

from __future__ import annotations

from typing import Any

from taskc.robot.diagnostics import Reporter
from taskc.robot.joint_limits import JointLimitsContent
from taskc.robot.srdf import Place, SrdfContent
from taskc.spec.source import YamlPath

#: Keys whose entries the SRDF and joint_limits.yaml provide (by name).
_BY_NAME = ("groups", "end_effectors", "velocity_limits", "acceleration_limits")


def merge_sources(
    report: Reporter, raw: dict[str, Any], srdf: SrdfContent, limits: JointLimitsContent
) -> dict[str, Any]:
    """The config's data with the SRDF's and the joint limits' entries added.

    An entry of the config replaces the SRDF's (or joint_limits.yaml's) of the same
    name; a named state replaces one of the same name in any group. SRDF passive
    joints are appended to ``passive_joints``. The place of every entry taken from
    another file goes to ``report.origins``, so that errors point there.
    """
    merged = dict(raw)
    for content, places in ((srdf.data, srdf.places), (limits.data, limits.places)):
        for key in _BY_NAME:
            entries = content.get(key)
            own = raw.get(key, {})
            if not entries or not isinstance(own, dict):
                continue
            taken = {name: value for name, value in entries.items() if name not in own}
            merged[key] = {**taken, **merged.get(key, {}), **own}
            _copy_places(report, places, key, taken)
    _merge_states(report, merged, raw, srdf)
    own_passive = raw.get("passive_joints", [])
    if isinstance(own_passive, list):
        extra = [j for j in srdf.data.get("passive_joints", []) if j not in own_passive]
        merged["passive_joints"] = [*own_passive, *extra]
        for k, joint in enumerate(srdf.data.get("passive_joints", [])):
            if joint in extra:
                index = len(own_passive) + extra.index(joint)
                report.origins[("passive_joints", index)] = srdf.places[("passive_joints", k)]
    return merged


def _copy_places(
    report: Reporter, places: dict[YamlPath, Place], key: str, taken: dict[str, Any]
) -> None:
    for path, place in places.items():
        if len(path) >= 2 and path[0] == key and path[1] in taken:
            report.origins[path] = place


def _merge_states(
    report: Reporter, merged: dict[str, Any], raw: dict[str, Any], srdf: SrdfContent
) -> None:
    states = srdf.data.get("named_states")
    own = raw.get("named_states", {})
    if not states or not isinstance(own, dict):
        return
    own_names = {name for group in own.values() if isinstance(group, dict) for name in group}
    out: dict[str, Any] = {}
    for group, entries in states.items():
        taken = {name: values for name, values in entries.items() if name not in own_names}
        if taken:
            out[group] = taken
            report.origins.setdefault(("named_states", group), srdf.places[("named_states", group)])
            for path, place in srdf.places.items():
                if path[:2] == ("named_states", group) and len(path) > 2 and path[2] in taken:
                    report.origins[path] = place
    for group, entries in own.items():
        if isinstance(entries, dict) and isinstance(out.get(group), dict):
            out[group] = {**out[group], **entries}
        else:
            out[group] = entries
    merged["named_states"] = out

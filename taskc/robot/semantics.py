"""Checking a config's semantics against its URDF: tool frames, groups, states, limits, pairs."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from taskc.errors import unknown_name
from taskc.robot.config import RobotConfig
from taskc.robot.diagnostics import Reporter
from taskc.robot.model import EndEffector, FloatArray, Group, MimicJoint, NamedState, ToolFrame
from taskc.robot.urdf import UrdfInfo
from taskc.spec.source import YamlPath


@dataclass
class Context:
    """What every check needs: the config, the URDF's structure and the model's variables."""

    report: Reporter
    config: RobotConfig
    model: pin.Model
    info: UrdfInfo
    joint_names: list[str]
    mimics: dict[str, MimicJoint]

    @property
    def index(self) -> dict[str, int]:
        """Index in ``q`` of each active joint."""
        return {n: i for i, n in enumerate(self.joint_names)}


def mimic_joints(model: pin.Model, info: UrdfInfo) -> dict[str, MimicJoint]:
    """The model's mimic joints, with their primary, multiplier and offset."""
    out = {}
    for j in range(1, model.njoints):
        joint = model.joints[j]
        if joint.shortname() != "JointModelMimic":
            continue
        name = model.names[j]
        mimic = joint.extract()
        out[name] = MimicJoint(
            name, info.joints[name].mimic or "", float(mimic.scaling), float(mimic.offset)
        )
    return out


def add_tool_frames(ctx: Context) -> dict[str, ToolFrame]:
    """Add the config's tool frames to the model (as operational frames)."""
    frames: dict[str, ToolFrame] = {}
    model, links = ctx.model, ctx.info.links
    for name, spec in ctx.config.tool_frames.items():
        at: YamlPath = ("tool_frames", name)
        if name in links or model.existFrame(name):
            ctx.report.error(at, f"tool frame '{name}' clashes with a frame of the URDF; rename it")
            continue
        if spec.parent not in links and spec.parent not in frames:
            ctx.report.error((*at, "parent"), unknown_name("link", spec.parent, [*links, *frames]))
            continue
        offset = pin.SE3(pin.rpy.rpyToMatrix(*spec.rpy), np.array(spec.xyz, dtype=float))
        parent_id = model.getFrameId(spec.parent)
        parent = model.frames[parent_id]
        model.addFrame(
            pin.Frame(
                name,
                parent.parentJoint,
                parent_id,
                parent.placement * offset,
                pin.FrameType.OP_FRAME,
            )
        )
        frames[name] = ToolFrame(name, spec.parent, offset)
    return frames


def check_passive(ctx: Context, passive: tuple[str, ...]) -> None:
    """Passive joints must be active variables of the model."""
    for j, name in enumerate(passive):
        if name not in ctx.index:
            at: YamlPath = ("passive_joints", j) if name in ctx.config.passive_joints else ("srdf",)
            ctx.report.error(at, unknown_name("joint", name, ctx.joint_names))


def _chain_joints(ctx: Context, name: str, base: str, tip: str) -> list[str] | None:
    at: YamlPath = ("groups", name, "chain")
    links = ctx.info.links
    ok = True
    for key, link in (("base", base), ("tip", tip)):
        if link not in links:
            ctx.report.error((*at, key), unknown_name("link", link, links))
            ok = False
    if not ok:
        return None
    ancestors = ctx.info.ancestors(tip)
    if base not in ancestors:
        ctx.report.error(at, f"link '{base}' is not an ancestor of '{tip}'; swap or fix them")
        return None
    path = [tip, *ancestors[: ancestors.index(base)]]
    index = ctx.index
    return [j for j in (ctx.info.joint_of[link] for link in reversed(path)) if j in index]


def _listed_joints(ctx: Context, name: str, joints: list[str]) -> list[str]:
    out = []
    index = ctx.index
    for k, joint in enumerate(joints):
        at: YamlPath = ("groups", name, "joints", k)
        if joint in ctx.mimics:
            primary = ctx.mimics[joint].primary
            ctx.report.error(at, f"joint '{joint}' mimics '{primary}'; list '{primary}'")
        elif joint not in index:
            ctx.report.error(at, unknown_name("joint", joint, ctx.joint_names))
        else:
            out.append(joint)
    return out


def _subgroup_joints(
    ctx: Context, name: str, joints_of: dict[str, list[str]], stack: tuple[str, ...]
) -> list[str]:
    groups = ctx.config.groups
    subgroups = groups[name].subgroups
    if subgroups is None:
        return joints_of.get(name, [])
    out: list[str] = [] if not stack else list(joints_of.get(name, []))
    for k, sub in enumerate(subgroups):
        at: YamlPath = ("groups", name, "subgroups", k)
        if sub not in groups:
            ctx.report.error(at, unknown_name("group", sub, groups))
        elif sub in stack or sub == name:
            ctx.report.error(at, f"group '{sub}' contains itself; remove the cycle")
        else:
            out += _subgroup_joints(ctx, sub, joints_of, (*stack, name))
    return out


def _moved_links(ctx: Context, joints: list[str]) -> tuple[str, ...]:
    """Links below the joints (and below the joints that mimic them)."""
    followers = {m.name for m in ctx.mimics.values() if m.primary in joints}
    children = {
        uj.child for uj in ctx.info.joints.values() if uj.name in joints or uj.name in followers
    }
    return tuple(
        link
        for link in ctx.info.links
        if link in children or children.intersection(ctx.info.ancestors(link))
    )


def _link_joints(ctx: Context, name: str, links: list[str]) -> list[str]:
    """The active joints whose child links are listed (fixed ones add none; mimic: primary)."""
    out = []
    index = ctx.index
    for k, link in enumerate(links):
        if link not in ctx.info.links:
            at: YamlPath = ("groups", name, "links", k)
            ctx.report.error(at, unknown_name("link", link, ctx.info.links))
            continue
        joint = ctx.info.joint_of.get(link)
        if joint in ctx.mimics:
            joint = ctx.mimics[joint].primary
        if joint in index:
            out.append(joint)
    return out


def build_groups(ctx: Context, passive: tuple[str, ...]) -> dict[str, Group]:
    """The planning groups: a chain, joints, links' joints and subgroups, united."""
    joints_of: dict[str, list[str]] = {}
    chains: dict[str, tuple[str, str]] = {}
    for name, spec in ctx.config.groups.items():
        joints: list[str] = []
        if spec.chain is not None:
            found = _chain_joints(ctx, name, spec.chain.base, spec.chain.tip)
            if found is not None:
                joints += found
                chains[name] = (spec.chain.base, spec.chain.tip)
        if spec.joints is not None:
            joints += _listed_joints(ctx, name, spec.joints)
            if not spec.joints and spec.chain is None and not spec.links and not spec.subgroups:
                ctx.report.error(("groups", name, "joints"), "the group has no joints")
        if spec.links is not None:
            joints += _link_joints(ctx, name, spec.links)
        joints_of[name] = joints
    for name, spec in ctx.config.groups.items():
        if spec.subgroups is not None:
            joints_of[name] = joints_of[name] + _subgroup_joints(ctx, name, joints_of, ())
    index = ctx.index
    groups: dict[str, Group] = {}
    for name, joints in joints_of.items():
        ordered = sorted(set(joints), key=index.__getitem__)
        held = [j for j in ordered if j in passive]
        if held:
            ctx.report.error(("groups", name), f"passive joint '{held[0]}' cannot be in a group")
        ends: tuple[str | None, str | None] = chains.get(name, (None, None))
        groups[name] = Group(
            name=name,
            joint_names=tuple(ordered),
            joint_indices=np.array([index[j] for j in ordered], dtype=np.int64),
            base_link=ends[0],
            tip_link=ends[1],
            subgroups=tuple(ctx.config.groups[name].subgroups or ()),
            links=_moved_links(ctx, ordered),
        )
    return groups


def build_end_effectors(ctx: Context) -> dict[str, EndEffector]:
    """End effectors, each with the links below its parent link."""
    out = {}
    groups, links = ctx.config.groups, ctx.info.links
    for name, spec in ctx.config.end_effectors.items():
        at: YamlPath = ("end_effectors", name)
        ok = True
        if spec.group not in groups:
            ctx.report.error((*at, "group"), unknown_name("group", spec.group, groups))
            ok = False
        if spec.parent_group is not None and spec.parent_group not in groups:
            ctx.report.error(
                (*at, "parent_group"), unknown_name("group", spec.parent_group, groups)
            )
            ok = False
        if spec.parent_link not in links:
            ctx.report.error((*at, "parent_link"), unknown_name("link", spec.parent_link, links))
            ok = False
        if ok:
            below = tuple(ctx.info.descendants(spec.parent_link))
            out[name] = EndEffector(name, spec.group, spec.parent_link, spec.parent_group, below)
    return out


def _state_ok(ctx: Context, at: YamlPath, group: Group, values: dict[str, float]) -> bool:
    good = True
    index = ctx.index
    for joint, value in values.items():
        jat = (*at, joint)
        if joint in ctx.mimics:
            primary = ctx.mimics[joint].primary
            ctx.report.error(jat, f"joint '{joint}' mimics '{primary}'; set '{primary}' instead")
            good = False
        elif joint not in group.joint_names:
            if joint in index:
                ctx.report.error(jat, f"joint '{joint}' is not in group '{group.name}'")
            else:
                ctx.report.error(jat, unknown_name("joint", joint, group.joint_names))
            good = False
        else:
            i = index[joint]
            lo, hi = ctx.model.lowerPositionLimit[i], ctx.model.upperPositionLimit[i]
            from_srdf = ctx.report.origin(jat) is not None  # kept as MoveIt keeps it
            if not from_srdf and not lo - 1e-9 <= value <= hi + 1e-9:
                ctx.report.error(
                    jat, f"{value} is outside the limits [{lo}, {hi}] of joint '{joint}'"
                )
                good = False
    missing = [j for j in group.joint_names if j not in values]
    if missing and good:
        ctx.report.error(
            at,
            f"named state sets no value for {', '.join(missing)}; "
            f"a named state sets every joint of group '{group.name}'",
        )
        good = False
    return good


def build_named_states(ctx: Context, groups: dict[str, Group]) -> dict[str, NamedState]:
    """Named states, checked: known group, its joints only, all of them, within limits."""
    out: dict[str, NamedState] = {}
    for group_name, states in ctx.config.named_states.items():
        if group_name not in ctx.config.groups:
            ctx.report.error(
                ("named_states", group_name),
                unknown_name("group", group_name, ctx.config.groups),
            )
            continue
        group = groups.get(group_name)
        if group is None:
            continue  # the group itself is broken and reported
        for state_name, values in states.items():
            at: YamlPath = ("named_states", group_name, state_name)
            if state_name in out:
                ctx.report.error(
                    at,
                    f"named state '{state_name}' is already defined for group "
                    f"'{out[state_name].group}'; names must be unique",
                )
            elif _state_ok(ctx, at, group, values):
                out[state_name] = NamedState(state_name, group_name, dict(values))
    return out


def build_limits(ctx: Context) -> tuple[FloatArray, FloatArray]:
    """Velocity limits (URDF, overridden) and acceleration limits (config) per variable."""
    index = ctx.index
    velocity = np.array(ctx.model.velocityLimit, dtype=float)
    for joint, value in ctx.config.velocity_limits.items():
        if joint not in index:
            ctx.report.error(
                ("velocity_limits", joint), unknown_name("joint", joint, ctx.joint_names)
            )
        elif value <= 0:
            ctx.report.error(("velocity_limits", joint), "must be positive")
        else:
            velocity[index[joint]] = value
    default = ctx.config.default_acceleration_limit
    acceleration = np.full(len(ctx.joint_names), np.nan if default is None else default)
    for joint, value in ctx.config.acceleration_limits.items():
        if joint not in index:
            ctx.report.error(
                ("acceleration_limits", joint), unknown_name("joint", joint, ctx.joint_names)
            )
        elif value <= 0:
            ctx.report.error(("acceleration_limits", joint), "must be positive")
        else:
            acceleration[index[joint]] = value
    missing = [n for n, a in zip(ctx.joint_names, acceleration, strict=True) if np.isnan(a)]
    if missing:
        ctx.report.error(
            ("acceleration_limits",),
            f"no acceleration limit for {', '.join(missing)}; list them or set "
            "default_acceleration_limit"
            + (
                " (in joint_limits.yaml: has_acceleration_limits: true and max_acceleration)"
                if ctx.report.origin(("acceleration_limits",)) is not None
                else ""
            ),
        )
    return velocity, acceleration


def build_disabled_pairs(
    ctx: Context, srdf_pairs: tuple[tuple[str, str], ...]
) -> frozenset[frozenset[str]]:
    """The SRDF's disabled pairs (those naming links of this URDF) and the config's."""
    links = set(ctx.info.links)
    pairs = {frozenset(p) for p in srdf_pairs if p[0] in links and p[1] in links}
    for k, (a, b) in enumerate(ctx.config.disabled_collisions):
        for m, link in enumerate((a, b)):
            if link not in links:
                ctx.report.error(("disabled_collisions", k, m), unknown_name("link", link, links))
        pairs.add(frozenset((a, b)))
    return frozenset(p for p in pairs if len(p) == 2)

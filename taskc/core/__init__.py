"""The task engine: MTC semantics for stages, containers, interfaces, costs and scheduling."""

from taskc.core.connecting import Connecting, StatePair, scenes_compatible
from taskc.core.container import ContainerBase
from taskc.core.context import InitContext
from taskc.core.cost import Constant, CostTerm, LambdaCostTerm, TrajectoryCostTerm, as_cost_term
from taskc.core.cost_terms import (
    Clearance,
    ClearanceResult,
    DistanceToReference,
    KinematicScene,
    LinkMotion,
    LinkRotation,
    Mode,
    PathLength,
    TrajectoryDuration,
)
from taskc.core.fallbacks import Fallbacks
from taskc.core.flags import (
    CONNECT,
    END_IF_MASK,
    GENERATE,
    PROPAGATE_BACKWARDS,
    PROPAGATE_FORWARDS,
    START_IF_MASK,
    UNKNOWN,
    Direction,
    InterfaceFlags,
    arrow,
    flow_symbols,
    invert,
)
from taskc.core.generator import Generator, MonitoringGenerator
from taskc.core.interface import Interface, Update
from taskc.core.limit import LimitSolutions
from taskc.core.merger import Merger
from taskc.core.parallel import Alternatives, ParallelContainerBase, Wrapper
from taskc.core.propagating import PropagatingBackward, PropagatingEitherWay, PropagatingForward
from taskc.core.properties import UNSET, Property, PropertyError, PropertyMap
from taskc.core.report import StageStatistics
from taskc.core.serial import SerialContainer
from taskc.core.solution import Marker, Solution, SolutionSequence, SubTrajectory, WrappedSolution
from taskc.core.stage import Stage
from taskc.core.state import InterfaceState, Priority, Status
from taskc.core.task import PlanStatus, Task

__all__ = [
    "CONNECT",
    "END_IF_MASK",
    "GENERATE",
    "PROPAGATE_BACKWARDS",
    "PROPAGATE_FORWARDS",
    "START_IF_MASK",
    "UNKNOWN",
    "UNSET",
    "Alternatives",
    "Clearance",
    "ClearanceResult",
    "Connecting",
    "Constant",
    "ContainerBase",
    "CostTerm",
    "Direction",
    "DistanceToReference",
    "Fallbacks",
    "Generator",
    "InitContext",
    "Interface",
    "InterfaceFlags",
    "InterfaceState",
    "KinematicScene",
    "LambdaCostTerm",
    "LimitSolutions",
    "LinkMotion",
    "LinkRotation",
    "Marker",
    "Merger",
    "Mode",
    "MonitoringGenerator",
    "ParallelContainerBase",
    "PathLength",
    "PlanStatus",
    "Priority",
    "PropagatingBackward",
    "PropagatingEitherWay",
    "PropagatingForward",
    "Property",
    "PropertyError",
    "PropertyMap",
    "SerialContainer",
    "Solution",
    "SolutionSequence",
    "Stage",
    "StageStatistics",
    "StatePair",
    "Status",
    "SubTrajectory",
    "Task",
    "TrajectoryCostTerm",
    "TrajectoryDuration",
    "Update",
    "WrappedSolution",
    "Wrapper",
    "arrow",
    "as_cost_term",
    "flow_symbols",
    "invert",
    "scenes_compatible",
]

"""Public mockup stages with scripted costs, for testing task trees without a robot."""

from taskc.testing.costs import INF, PredefinedCosts, as_costs
from taskc.testing.mockups import (
    BackwardMockup,
    ConnectMockup,
    DelayingWrapper,
    ForwardMockup,
    GeneratorMockup,
    MonitoringGeneratorMockup,
    PropagatorMockup,
    TimedForwardMockup,
    reset_mockup_ids,
)

__all__ = [
    "INF",
    "BackwardMockup",
    "ConnectMockup",
    "DelayingWrapper",
    "ForwardMockup",
    "GeneratorMockup",
    "MonitoringGeneratorMockup",
    "PredefinedCosts",
    "PropagatorMockup",
    "TimedForwardMockup",
    "as_costs",
    "reset_mockup_ids",
]

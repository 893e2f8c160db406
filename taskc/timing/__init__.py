"""Time parameterization (TOPPRA) and limit checks of joint trajectories."""

from taskc.timing.limits import LIMIT_MARGIN, check_limits
from taskc.timing.toppra_timing import TimingResult, time_parameterize

__all__ = ["LIMIT_MARGIN", "TimingResult", "check_limits", "time_parameterize"]

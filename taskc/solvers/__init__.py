"""Motion solvers: OMPL sampling-based planning and joint-space path helpers."""

"""Exporters of planning results: the solution file (``taskc.solution/2``) and recordings."""

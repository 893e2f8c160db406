"""Exporters of planning results: the solution file (``taskc.solution/1``) and recordings."""

"""Primitive stages, one module per YAML stage type, built on ``taskc.core``."""

"""Parameter models of every stage type, one module per family."""

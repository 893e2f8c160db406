"""Rows of archetypes collected per entity, then sent as columns (one chunk per entity).

Logging row by row costs a call into rerun per entity and attempt; a plan has
hundreds of attempts, so the recorder collects them and sends each entity's
rows at once with ``send_columns``. Imported only by the recorder.
"""

from __future__ import annotations

from collections import defaultdict
from typing import Any

import pyarrow as pa  # type: ignore[import-untyped]
import rerun as rr


class _Arrow:
    """A plain arrow array as rerun's ``ComponentBatchLike``."""

    def __init__(self, array: pa.Array) -> None:
        self.array = array

    def as_arrow_array(self) -> pa.Array:
        """The array."""
        return self.array


class RowBatcher:
    """Archetype rows keyed by entity and sequence index, sent as partitioned columns."""

    def __init__(self) -> None:
        self.rows: defaultdict[str, list[tuple[int, list[Any]]]] = defaultdict(list)

    def add(self, entity: str, index: int, *archetypes: Any) -> None:
        """Queue ``archetypes`` for ``entity`` at ``index`` (once per entity and index)."""
        batches = [b for a in archetypes for b in a.as_component_batches()]
        self.rows[entity].append((index, batches))

    def send(self, rec: rr.RecordingStream, timeline: str) -> None:
        """Send every queued row on sequence timeline ``timeline``, then forget them.

        A component missing from some rows of an entity is sent empty there.
        """
        for entity, rows in self.rows.items():
            per_component: dict[str, tuple[Any, list[pa.Array | None]]] = {}
            for row, (_, batches) in enumerate(rows):
                for batch in batches:
                    descriptor = batch.component_descriptor()
                    key = str(descriptor)
                    if key not in per_component:
                        per_component[key] = (descriptor, [None] * len(rows))
                    per_component[key][1][row] = batch.as_arrow_array()
            columns = []
            for descriptor, arrays in per_component.values():
                present = [a for a in arrays if a is not None]
                lengths = [len(a) if a is not None else 0 for a in arrays]
                joined = pa.concat_arrays(present)
                columns.append(rr.ComponentColumn(descriptor, _Arrow(joined), lengths=lengths))
            time = rr.TimeColumn(timeline, sequence=[index for index, _ in rows])
            rec.send_columns(entity, [time], columns)
        self.rows.clear()

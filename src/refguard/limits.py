"""Input limits: every bound on what refguard reads from a user, in one place.

A scene, an instruction or a batch line past one of these limits is refused with an error
that names the field and the limit (``error: objects: 25000 objects, more than the limit of
20000 (refguard.limits.MAX_OBJECTS)``), never a long run, a MemoryError or a traceback. The
limits are far above what a tabletop needs, so they only ever stop careless or hostile
input; each says why it has its value.

This module is a leaf (it imports nothing from refguard but the error types), so the scene
reader, the language layer, the grounder and the CLI all read the same numbers.
"""

from __future__ import annotations

import json
from typing import Any

#: Characters of one instruction. The longest instruction of the language corpus is under
#: 300 characters; a paragraph of several steps fits in 2,000.
MAX_INSTRUCTION_CHARS = 2_000

#: Primitives (pick / place steps) of one instruction. The language corpus needs at most 6;
#: each step is grounded against the whole scene.
MAX_PRIMITIVES = 32

#: Characters of a word the spelling corrector looks at. No vocabulary word is longer than
#: 30 characters and a correction is one edit away, so a longer word can never be corrected;
#: the corrector's cost grows with the square of the word's length.
MAX_WORD_CHARS = 64

#: Characters of one string field of a scene (an id, a category, a part, a camera name, an
#: attribute key or value). Detector labels and ids are short.
MAX_STRING_CHARS = 256

#: Objects in one scene. A cluttered table holds tens; the grounder's cost is linear in the
#: objects a query does not name, and 10,000 ground in well under a second.
MAX_OBJECTS = 20_000

#: Cameras in one scene (each camera is a reference frame the table may score).
MAX_CAMERAS = 16

#: Attributes of one object.
MAX_ATTRIBUTES = 32

#: Smallest full extent of an object box (m): 0.1 mm. A smaller box is a detector glitch,
#: and sizes near zero make the geometry divide by nothing.
MIN_SIZE_METRES = 1.0e-4

#: Largest coordinate or size (m). A tabletop scene lies well within it; larger values
#: only overflow the geometry.
MAX_METRES = 1.0e4

#: Largest camera image side (pixels) in ``intrinsics``.
MAX_IMAGE_PIXELS = 100_000

#: Rows of the joint hypothesis table (frames x candidates of every phrase) that the
#: grounder builds. Past it the primitive aborts with reason ``table-too-large``.
MAX_TABLE_ROWS = 3_000_000

#: Objects one plural referent ("put all the apples in the bowl") expands to: one pick and
#: one place each, every one grounded against the whole scene. Past it the primitive aborts
#: with reason ``too-many-referents`` instead of expanding.
MAX_PLURAL_MEMBERS = 32

#: Bytes of a scene, config or calibration file refguard reads whole (a 20,000-object scene
#: is about 6 MB of JSON).
MAX_FILE_BYTES = 64 * 1024 * 1024

#: Bytes of one line of a ``--batch`` file (a 10,000-object scene is about 3 MB of JSON).
MAX_LINE_BYTES = 32 * 1024 * 1024

#: Nesting depth of a JSON document refguard reads (a scene nests 5 levels deep).
MAX_JSON_DEPTH = 64

#: Digits of an integer literal in a JSON document refguard reads (no field needs more
#: than a float's range; Python refuses to convert more than 4,300 digits anyway, slowly).
MAX_INT_DIGITS = 400


class JSONLimitError(ValueError):
    """A JSON text breaks :data:`MAX_JSON_DEPTH`, :data:`MAX_INT_DIGITS` or is otherwise
    unusable; ``str(e)`` is the reason, ready to follow a field name."""


def _parse_int(text: str) -> int:
    digits = len(text.lstrip("-"))
    if digits > MAX_INT_DIGITS:
        raise JSONLimitError(f"an integer of {digits} digits (limit {MAX_INT_DIGITS}, MAX_INT_DIGITS)")
    return int(text)


def json_depth(value: Any, limit: int = MAX_JSON_DEPTH) -> int:
    """Nesting depth of a decoded JSON value (a scalar is 0, ``[]`` is 1), counted without
    recursion and only up to ``limit + 1``. Visits the containers only."""
    deepest = 0
    stack: list[tuple[Any, int]] = [(value, 0)]
    while stack:
        v, d = stack.pop()
        if isinstance(v, dict):
            v = v.values()
        elif not isinstance(v, list):
            continue
        d += 1
        if d > deepest:
            deepest = d
            if d > limit:
                return d
        stack.extend((x, d) for x in v if isinstance(x, (dict, list)))
    return deepest


def loads(text: str) -> Any:
    """``json.loads`` within the limits: at most :data:`MAX_JSON_DEPTH` levels of nesting,
    integers of at most :data:`MAX_INT_DIGITS` digits. ``NaN`` / ``Infinity`` literals decode
    as Python's ``json`` does, so the field that holds one is named by its validator. Raises :class:`JSONLimitError` (a ``ValueError``) with a readable reason on any
    failure, including invalid JSON (``not valid JSON: <msg> at line L column C``)."""
    try:
        value = json.loads(text, parse_int=_parse_int)
        if json_depth(value) > MAX_JSON_DEPTH:
            raise JSONLimitError(f"nested more than {MAX_JSON_DEPTH} levels deep (MAX_JSON_DEPTH)")
        return value
    except JSONLimitError:
        raise
    except json.JSONDecodeError as e:
        raise JSONLimitError(f"not valid JSON: {e.msg} at line {e.lineno} column {e.colno}") from None
    except RecursionError:
        raise JSONLimitError(f"nested more than {MAX_JSON_DEPTH} levels deep (MAX_JSON_DEPTH)") from None
    except ValueError as e:
        raise JSONLimitError(f"not a usable JSON document: {e}") from None


#: Largest seed a command-line ``--seed`` takes (numpy's seed range, 32 bits).
MAX_SEED = 2**32 - 1


def seed_option(text: str) -> int:
    """argparse ``type`` of a ``--seed`` option: a whole number from 0 to :data:`MAX_SEED`;
    anything else is a usage error naming the option (exit 2), never a traceback."""
    import argparse

    try:
        v = int(text, 10)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number from 0 to {MAX_SEED}, got {text!r}") from None
    if not 0 <= v <= MAX_SEED:
        raise argparse.ArgumentTypeError(f"must be from 0 to {MAX_SEED}, got {v}")
    return v

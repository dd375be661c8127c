"""Looking a name up in one of the rig's ordered name lists (joints, blendshapes, lip keypoints)."""

from __future__ import annotations

from collections.abc import Sequence


def index_of(names: Sequence[str], name: str, what: str) -> int:
    """Position of `name` in `names`; a KeyError that lists the names otherwise ("unknown joint 'x'; ...")."""
    try:
        return list(names).index(name)
    except ValueError:
        raise KeyError(f"unknown {what} {name!r}; the {what}s are {', '.join(names)}") from None

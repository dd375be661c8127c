"""Who a person-conditioned bundle can move: its people.json, read without torch (the CLI checks --person with it
before any model loads)."""

from __future__ import annotations

import json
from pathlib import Path

from gesticulate.bundle.layout import PEOPLE_FILE, BundleError


def read_people_file(directory: str | Path) -> tuple[tuple[str, ...], str | None]:
    """A person-conditioned bundle's people in index order and its default person (None: the first);
    ((), None) when it has no people.json."""
    path = Path(directory) / PEOPLE_FILE
    if not path.is_file():
        return (), None
    try:
        record = json.loads(path.read_text())
        people, default = record["people"], record.get("default")
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as err:
        raise BundleError(f"{path}: not a readable people file ({err}); it holds "
                          f"{{\"people\": [names], \"default\": name (optional)}}") from None
    names_ok = isinstance(people, list) and all(isinstance(p, str) and p for p in people)
    if not (names_ok and len(set(people)) == len(people)):
        raise BundleError(f"{path}: \"people\" must be a list of distinct names")
    if default is not None and default not in people:
        raise BundleError(f"{path}: the default person {default!r} is not one of its people")
    return tuple(people), default


def read_people(directory: str | Path) -> tuple[str, ...]:
    """The people of a person-conditioned bundle, in index order; () when it has no people.json."""
    return read_people_file(directory)[0]


def person_index(directory: str | Path, name: str | None) -> int | None:
    """The index of person `name` in the bundle at `directory` (None: its default person; a bundle without
    people: None), or a BundleError naming the choices."""
    directory = Path(directory)
    if not directory.is_dir():
        raise BundleError(f"{directory}: no such bundle directory")
    people, default = read_people_file(directory)
    if not people:
        if name is not None:
            raise BundleError(f"{directory} is not person-conditioned (it has no {PEOPLE_FILE}): it moves "
                              f"the one person it was trained on; leave out person (got {name!r})")
        return None
    if name is None:
        return people.index(default) if default else 0
    if name not in people:
        raise BundleError(f"{directory} has no person {name!r}; choose from {', '.join(people)}")
    return people.index(name)

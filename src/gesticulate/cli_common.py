"""What every `gesticulate` sub-command shares: how a user error is reported."""

from __future__ import annotations

from typing import NoReturn

import typer
from rich.console import Console

errors = Console(stderr=True)


def fail(message: str) -> NoReturn:
    """One line saying what was wrong (and what is accepted), on stderr; exit status 2, no traceback."""
    errors.print(f"[bold red]error:[/] {message}", highlight=False, soft_wrap=True)
    raise typer.Exit(2)

"""What the `gesticulate` sub-commands share: how a user error is reported, options written once."""

from __future__ import annotations

import functools
import inspect
from collections.abc import Callable
from typing import Any, NoReturn

import typer
from rich.console import Console

errors = Console(stderr=True)


def fail(message: str) -> NoReturn:
    """One line saying what was wrong (and what is accepted), on stderr; exit status 2, no traceback."""
    errors.print(f"[bold red]error:[/] {message}", highlight=False, soft_wrap=True)
    raise typer.Exit(2)


def option(name: str, annotation: Any, default: Any, help: str, **limits: Any) -> inspect.Parameter:
    """A keyword-only typer option `--name-with-dashes`, for `with_options`."""
    flag = "--" + name.replace("_", "-")
    return inspect.Parameter(name, inspect.Parameter.KEYWORD_ONLY, annotation=annotation,
                             default=typer.Option(default, flag, help=help, **limits))


def with_options(command: Callable, packed: str, pack: Callable[..., Any], *, before: list[inspect.Parameter] = (),
                 after: list[inspect.Parameter] = ()) -> Callable:
    """`command` as a typer command that takes the options `before` and `after` its own instead of its
    parameter `packed`, whose value `pack(**their values)` gives: options several commands share, written once."""
    own = [p.replace(kind=inspect.Parameter.KEYWORD_ONLY)
           for p in inspect.signature(command, eval_str=True).parameters.values() if p.name != packed]
    names = [p.name for p in (*before, *after)]

    @functools.wraps(command)
    def wrapper(**kwargs: Any) -> Any:
        values = {name: kwargs.pop(name) for name in names}
        return command(**kwargs, **{packed: pack(**values)})

    params = [*before, *own, *after]
    wrapper.__signature__ = inspect.Signature(params)
    wrapper.__annotations__ = {p.name: p.annotation for p in params}
    return wrapper

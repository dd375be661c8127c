"""Atomic file writes (a reader, or a crash, never sees half a file) and safe .npz reads."""

from __future__ import annotations

import os
import shutil
import tempfile
import tokenize
import zipfile
import zlib
from collections.abc import Callable
from pathlib import Path

import numpy as np


def available_memory() -> int | None:
    """Bytes of memory the system can still give (Linux's MemAvailable), or None where it does not say."""
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemAvailable:"):
                return int(line.split()[1]) * 1024
    except OSError:
        pass
    return None


def free_cores() -> int:
    """CPU cores this process may run on (its affinity where the system says, else all of them)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def free_disk(path: str | Path) -> int:
    """Bytes free on the file system that `path` (or its nearest existing parent) is on."""
    path = Path(path).absolute()
    while not path.exists() and path != path.parent:
        path = path.parent
    return shutil.disk_usage(path).free


def atomic_write(path: str | Path, write: Callable[[Path], None]) -> Path:
    """Call `write(tmp)` on a temporary file beside `path`, then rename it into place."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=path.suffix, dir=path.parent)
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        write(tmp_path)
        put_in_place(tmp_path, path)
    finally:
        tmp_path.unlink(missing_ok=True)
    return path


def put_in_place(tmp: Path, path: Path) -> None:
    """Rename a finished temporary file (mkstemp's) to its final name, with the usual permissions."""
    os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600
    os.replace(tmp, path)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def atomic_write_text(path: str | Path, text: str) -> Path:
    return atomic_write(path, lambda p: p.write_text(text))


def atomic_save_npy(path: str | Path, array: np.ndarray) -> Path:
    def write(p: Path) -> None:
        with open(p, "wb") as f:
            np.save(f, array)

    return atomic_write(path, write)


# what np.load raises on a broken .npy / .npz (a damaged header reaches Python's tokenizer and parser)
NPZ_ERRORS = (OSError, ValueError, EOFError, KeyError, SyntaxError, tokenize.TokenError, zipfile.BadZipFile, zlib.error)


def read_npz(path: str | Path) -> dict[str, np.ndarray]:
    """Every array of a .npz, read whole (never a pickle); ValueError when the file is not a readable .npz."""
    try:
        with np.load(path, allow_pickle=False) as raw:
            return {k: raw[k] for k in raw.files}
    except NPZ_ERRORS as err:
        raise ValueError(f"{path}: not a readable .npz file ({type(err).__name__}: {err})") from None

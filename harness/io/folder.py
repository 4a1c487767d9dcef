"""A result folder replaced whole: written into a temporary sibling, swapped in when complete.

:func:`replacing_folder` is how ``harness run`` writes its run folder. Until the run is
complete the folder is untouched (a previous run in it stays as it was); then, with
SIGINT and SIGTERM held back, the previous folder is renamed aside, the new one renamed
into place and the old one removed. An error or an interrupt before that removes the
temporary sibling, so the folder never holds two runs' files side by side.

The sibling is ``.<name>.partial-<pid>`` beside the folder (the old one, during the swap,
``.<name>.old-<pid>``); those of processes that no longer exist (killed with SIGKILL) are
removed by the next run into the same folder, and an ``.old`` whose swap was cut short
is put back.
"""

from __future__ import annotations

import contextlib
import os
import shutil
from pathlib import Path

from harness import interrupts

__all__ = ["replacing_folder", "remove_stale_siblings"]


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # someone else's process
        return True
    return True


def _siblings(out: Path, kind: str):
    for p in out.parent.glob(f".{out.name}.{kind}-*"):
        try:
            yield p, int(p.name.rsplit("-", 1)[1])
        except ValueError:
            continue


def remove_stale_siblings(out: str | os.PathLike) -> None:
    """Remove the partial and old siblings of `out` left by processes that died."""
    out = Path(out)
    for p, pid in _siblings(out, "old"):
        if not _alive(pid):
            if not out.exists():  # killed between the two renames: the old run is the folder
                os.rename(p, out)
            else:
                shutil.rmtree(p, ignore_errors=True)
    for p, pid in _siblings(out, "partial"):
        if not _alive(pid) and pid != os.getpid():
            shutil.rmtree(p, ignore_errors=True)


def _swap(partial: Path, out: Path) -> None:
    if out.exists() or out.is_symlink():
        old = out.parent / f".{out.name}.old-{os.getpid()}"
        os.rename(out, old)
        os.rename(partial, out)
        if old.is_symlink():  # `out` was a link: the link goes, what it pointed to stays
            old.unlink()
        else:
            shutil.rmtree(old, ignore_errors=True)
    else:
        os.rename(partial, out)


@contextlib.contextmanager
def replacing_folder(out: str | os.PathLike):
    """Yield a new, empty temporary folder; on success it becomes `out` (see the module docstring).

    Missing parents of `out` are created, and removed again if the block fails. An
    exception (an interrupt included) raised after the swap carries ``committed = True``.
    """
    out = Path(out)
    parent = out.absolute().parent
    created = []
    p = parent
    while not p.exists():
        created.append(p)
        p = p.parent
    parent.mkdir(parents=True, exist_ok=True)
    remove_stale_siblings(out)
    partial = parent / f".{out.name}.partial-{os.getpid()}"
    shutil.rmtree(partial, ignore_errors=True)
    committed = False
    try:
        partial.mkdir()
        yield partial
        with interrupts.deferred():
            interrupts.check()  # a signal whose exception was lost: this run does not commit
            _swap(partial, out)
            committed = True
    except BaseException as exc:
        if committed:
            exc.committed = True
        else:
            with interrupts.deferred(raise_after=False):
                shutil.rmtree(partial, ignore_errors=True)
                for d in created:  # innermost first
                    with contextlib.suppress(OSError):
                        d.rmdir()
        raise

"""Running ``terrasketch ARGS`` from a test: the command's own ``main`` in the test process
(a new interpreter spends ~3 s importing per call), or a real subprocess for ``data``
commands, which start worker processes of their own."""

import contextlib
import io
import subprocess
import sys

from terrasketch.cli import main


def run(*args, program: bool = False) -> subprocess.CompletedProcess:
    """Exit code, stdout and stderr of ``terrasketch ARGS``, as the command gives them;
    ``program``: run as the installed program (``python -m terrasketch``) in a subprocess."""
    argv = [str(a) for a in args]
    if program or argv[0] == "data":   # data: worker processes, not forked from a process holding torch
        return subprocess.run([sys.executable, "-m", "terrasketch", *argv], capture_output=True, text=True)
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(argv)
        except SystemExit as e:   # argparse's own usage errors
            code = e.code if isinstance(e.code, int) else 1
    return subprocess.CompletedProcess(argv, code, out.getvalue(), err.getvalue())

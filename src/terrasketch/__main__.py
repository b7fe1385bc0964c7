"""``python -m terrasketch`` is the ``terrasketch`` command."""

from terrasketch.cli import main

raise SystemExit(main())

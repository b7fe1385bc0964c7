"""The one exception type for user mistakes (bad files, bad options, bad data).

The CLI prints its message on one line and exits non-zero without a traceback;
anything else escaping is a bug and keeps its traceback.
"""


class TerrasketchError(Exception):
    """A problem the user can fix; the message says what is wrong and what to do."""

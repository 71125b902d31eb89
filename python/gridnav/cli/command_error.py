"""A command's own one-line error: ``gridnav COMMAND: message``, exit code 2 (``gridnav.cli.main``
prints it; the command's output folder is left as it was, as for any error)."""


class CommandError(ValueError):
    """A bad argument or file found by a command's own checks, before any work."""

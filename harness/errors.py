"""The exception types the CLI turns into a one-line message and exit status 2."""


class UserError(Exception):
    """Bad input from the user (file, option, configuration): message is one line, no traceback."""


class ConfigError(UserError, ValueError):
    """A scenario or option is invalid.

    The message is one line, ``<file>: <dotted.key>: <problem>``, meant to be printed as is
    (exit status 2, no traceback) by the command line.
    """

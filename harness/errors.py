"""Exceptions shared by the harness's stages."""


class ConfigError(ValueError):
    """A scenario or option is invalid.

    The message is one line, ``<file>: <dotted.key>: <problem>``, meant to be printed as is
    (exit status 2, no traceback) by the command line.
    """

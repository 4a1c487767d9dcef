"""The one exception type the CLI turns into a one-line message and exit status 2."""


class UserError(Exception):
    """Bad input from the user (file, option, configuration): message is one line, no traceback."""

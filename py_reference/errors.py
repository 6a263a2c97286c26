"""The one error type the harness raises for bad input; the CLI prints it and exits 2."""


class HarnessError(Exception):
    """Bad input or a failed shader build, with a message meant for the user."""

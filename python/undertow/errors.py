"""Statuses of the C ABI as Python exceptions and warnings.

ENV_ERROR and ENV_FATAL raise; ENV_WARNING and ENV_DISCARD warn, with the
plugin's message (and, for DISCARD, the points whose results are NaN)."""


class UndertowError(RuntimeError):
    """A call failed (ENV_ERROR). The model stays usable."""

    def __init__(self, status, message, call=""):
        self.status = status
        self.message = message
        self.call = call
        super().__init__(f"{call}: {message}" if call else message)


class FatalError(UndertowError):
    """The model is unusable (ENV_FATAL); only closing it is allowed."""


class UndertowWarning(UserWarning):
    """The results are valid; the plugin explains a concern (ENV_WARNING)."""


class DiscardWarning(UndertowWarning):
    """Some points' results are NaN (ENV_DISCARD); `points` lists them."""

    def __init__(self, message, points):
        self.points = points
        super().__init__(message)

"""The one error hierarchy of camctl.

Every message says what was wrong and what is allowed; the CLI prints it on one line and exits
with code 2.
"""


class CamctlError(Exception):
    """Base class of every error camctl raises on purpose."""


class ConfigError(CamctlError):
    """A configuration value, key or group option is not allowed.

    Attributes:
        key: Dotted config key the error is about (for example ``push.force_n``).
    """

    def __init__(self, key: str, message: str) -> None:
        super().__init__(f"{key}: {message}")
        self.key = key
        self.message = message

    def __reduce__(self) -> tuple[type, tuple[str, str]]:
        """Pickle with both arguments, so the error crosses process boundaries intact."""
        return (type(self), (self.key, self.message))


class ModelError(CamctlError):
    """The robot model is missing, malformed or lacks a required element."""


class OutputError(CamctlError):
    """An output folder cannot be created or would overwrite existing results."""


class StudyError(CamctlError):
    """A study's settings cannot answer its question: a trial too short to decide, say."""

"""Exceptions raised by landguide. Each carries the core's integer result code."""

from __future__ import annotations


class LandguideError(Exception):
    """An error from the landguide core, with its result code (see ``landguide.Result``)."""

    def __init__(self, message: str, code: int) -> None:
        super().__init__(message)
        self.code = code


class ConfigError(LandguideError, ValueError):
    """An invalid guidance config: ``field`` names the offending field (e.g. ``"multistage.factors.c"``)."""

    def __init__(self, message: str, code: int, field: str) -> None:
        super().__init__(message, code)
        self.field = field

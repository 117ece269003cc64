"""The one root exception of kmfbench.

Every error that bad input can cause (a study file, a DH table, a URDF, a robot or
link name, a joint vector) is a :class:`KmfbenchError`. Its text is one line that
names the file and the field, so that the CLI can print it and exit with code 2.
"""

from __future__ import annotations


class KmfbenchError(Exception):
    """Bad input: ``str(err)`` is ``"<source>: <field>: <message>"`` (parts optional)."""

    def __init__(self, message: str, *, source: str | None = None, field: str | None = None):
        self.message = message
        self.source = source
        self.field = field
        super().__init__(self.__str__())

    def __str__(self) -> str:
        parts = [p for p in (self.source, self.field) if p]
        text = " ".join(str(self.message).split())  # one line, always
        return ": ".join([*parts, text])

    def at(self, *, source: str | None = None, field: str | None = None) -> KmfbenchError:
        """The same error, with the file and field filled in where still unknown."""
        return type(self)(self.message, source=self.source or source, field=self.field or field)

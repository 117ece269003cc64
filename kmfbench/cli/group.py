"""One error style for the whole command line: a :class:`KmfbenchError` anywhere below a command,
and click's usage errors, become one line ``error: ...`` on stderr and exit code 2."""

from __future__ import annotations

import importlib
import re

import typer
from typer.core import TyperGroup

from kmfbench.errors import KmfbenchError

# click's exceptions, as this typer raises them (typer >= 0.2x carries its own copy of click)
_click_errors = importlib.import_module(typer.BadParameter.__module__)
_UsageError = _click_errors.UsageError
_NoArgsIsHelp = getattr(_click_errors, "NoArgsIsHelpError", ())  # help for a bare group: shown as it is


def _param_field(param) -> str | None:
    """An option as the user writes it (``--workers``), an argument as the usage line (``STUDY``)."""
    if param is None:
        return None
    if getattr(param, "param_type_name", None) == "option":
        opts = [*param.opts, *getattr(param, "secondary_opts", [])]
        return next((o for o in opts if o.startswith("--")), opts[0] if opts else param.name)
    return (param.name or "").upper() or None


def _sentence(text: str) -> str:
    """click's message as kmfbench writes one: one line, lower case, no full stop, a
    suggestion in parentheses."""
    text = " ".join(str(text).split())
    text = re.sub(r"\.? ?Did you mean (.+?)\?$", r" (did you mean \1?)", text)
    text = text.rstrip(".")
    if len(text) > 1 and text[0].isupper() and not text[1].isupper():
        text = text[0].lower() + text[1:]
    return text


def _usage_error(e) -> KmfbenchError:
    """A usage error of click's (a bad option value, an unknown option, a missing argument)
    as a :class:`KmfbenchError` naming the option."""
    ctx = getattr(e, "ctx", None)
    see = f" (see '{ctx.command_path} --help')" if ctx is not None else ""
    param = getattr(e, "param", None)
    hint = getattr(e, "param_hint", None)
    field = (hint if isinstance(hint, str) else next(iter(hint), None)) if hint else _param_field(param)
    if isinstance(e, _click_errors.MissingParameter):
        what = getattr(param, "param_type_name", None) or e.param_type or "parameter"
        return KmfbenchError(f"missing {what}" + (f": {_sentence(e.message)}" if e.message else "") + see,
                             field=field)
    if isinstance(e, _click_errors.BadParameter):
        return KmfbenchError(_sentence(e.message), field=field)
    if isinstance(e, _click_errors.NoSuchOption):
        close = f" (did you mean '{e.possibilities[0]}'?)" if e.possibilities else ""
        return KmfbenchError(f"no such option{close}{see}", field=e.option_name)
    if isinstance(e, _click_errors.BadOptionUsage):
        message = e.message.replace(f"Option {e.option_name!r} ", "").replace(f"option {e.option_name!r} ", "")
        return KmfbenchError(_sentence(message) + see, field=e.option_name)
    return KmfbenchError(_sentence(e.message) + see)


class _Group(TyperGroup):
    """Turns a :class:`KmfbenchError` anywhere below, and click's usage errors (a bad option
    value, an unknown option or command, a missing argument), into one line ``error: ...``
    on stderr and exit code 2."""

    @staticmethod
    def _fail(e: KmfbenchError):
        typer.echo(f"error: {e}", err=True)
        raise typer.Exit(2) from None

    def make_context(self, *args, **kwargs):
        try:
            return super().make_context(*args, **kwargs)
        except _NoArgsIsHelp:
            raise
        except _UsageError as e:
            self._fail(_usage_error(e))

    def invoke(self, ctx):
        try:
            return super().invoke(ctx)
        except KmfbenchError as e:
            self._fail(e)
        except _NoArgsIsHelp:
            raise
        except _UsageError as e:
            self._fail(_usage_error(e))

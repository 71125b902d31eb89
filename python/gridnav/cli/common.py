"""What every command shares: one-line messages, the scenario with the command line's changes, and
options derived from the configuration's schema (names, types, choices, help and defaults)."""

from __future__ import annotations

import argparse
import re
import sys
import types
import typing
import warnings
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from pydantic import BaseModel

from gridnav.config import Scenario, load_scenario


def say(message: str) -> None:
    print(f"gridnav: {message}", file=sys.stderr, flush=True)


# A value that starts with a minus and a number. argparse takes '-3.5,-26.9' (a point of a real map,
# whose origin is often negative) for an option, as it knows only lone numbers such as '-3.5'; no
# gridnav option looks like this.
NEGATIVE_VALUE = re.compile(r"-(\d|\.\d|inf|nan)", re.IGNORECASE)

# Options renamed, and the old names each keeps as a deprecated alias that warns: schema field -> old
# option names.
RENAMED_OPTIONS: dict[str, tuple[str, ...]] = {"max_iterations": ("--iterations",)}


class OneLineParser(argparse.ArgumentParser):
    """argparse, with a usage error as one line on stderr and exit code 2, and the value of an option
    that takes one value read as its value even when it starts with a minus: ``--start -3.5,-26.9``."""

    def error(self, message: str) -> typing.NoReturn:
        self.exit(2, f"{self.prog}: error: {message}\n")

    def parse_known_args(self, args=None, namespace=None):
        # Each sub-command's parser gets its own arguments through here too, with its own options.
        return super().parse_known_args(self._values_attached(sys.argv[1:] if args is None else list(args)),
                                        namespace)

    def _values_attached(self, args: list[str]) -> list[str]:
        """['--start', '-3.5,-26.9'] -> ['--start=-3.5,-26.9'] for this parser's options that take one
        value, as argparse reads '--start=-3.5,-26.9' already; everything after '--' as it is."""
        attached: list[str] = []
        i = 0
        while i < len(args):
            arg = args[i]
            if arg == "--":
                attached.extend(args[i:])
                break
            if i + 1 < len(args) and NEGATIVE_VALUE.match(args[i + 1]) and self._takes_one_value(arg):
                attached.append(f"{arg}={args[i + 1]}" if arg.startswith("--") else arg + args[i + 1])
                i += 2
            else:
                attached.append(arg)
                i += 1
        return attached

    def _takes_one_value(self, arg: str) -> bool:
        actions = self._option_string_actions
        action = actions.get(arg)
        if action is None and arg.startswith("--") and self.allow_abbrev:  # --sta for --start, when unique
            matches = {id(a): a for name, a in actions.items() if name.startswith(arg)}
            action = next(iter(matches.values())) if len(matches) == 1 else None
        return action is not None and action.nargs is None


class OldOptionName(argparse.Action):
    """An option's former name: sets what the new name sets, after one warning that names both."""

    def __init__(self, option_strings, dest, new_name: str, **kwargs) -> None:
        super().__init__(option_strings, dest, **kwargs)
        self.new_name = new_name

    def __call__(self, parser, namespace, values, option_string=None) -> None:
        warnings.warn(f"{option_string} is deprecated, the old name of {self.new_name}: use {self.new_name}",
                      FutureWarning, stacklevel=2)
        setattr(namespace, self.dest, values)


def option_name(loc: Sequence[int | str]) -> str:
    """The command-line spelling of a schema field: ('goal_bias',) -> --goal-bias."""
    return "--" + str(loc[0]).replace("_", "-")


def comma_numbers(text: str, form: str) -> list[float]:
    """'X,Y' -> [x, y]: as many numbers as ``form`` has fields; argparse reports a bad one."""
    parts = text.split(",")
    try:
        if len(parts) != form.count(",") + 1:
            raise ValueError
        return [float(p) for p in parts]
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be {form.count(',') + 1} numbers {form}, got {text!r}") from None


def points(form: str):
    """A parser of 'X,Y' (or 'X,Y,HEADING'); 'X,Y[,YAW]' takes either two or three numbers."""
    def parse(text: str) -> list[float]:
        if "[" in form:
            return comma_numbers(text, form.replace("[", "").replace("]", "") if text.count(",") == 2
                                 else form[:form.index("[")])
        return comma_numbers(text, form)

    parse.__name__ = form  # argparse names the type in its messages
    return parse


def add_common(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--scenario", type=Path, default=None,
                        help="scenario TOML file (default: the canonical scenario)")
    parser.add_argument("--out", type=Path, required=True, help="folder for the figures and data")


def add_schema_options(parser: argparse.ArgumentParser, model: type[BaseModel], names: Iterable[str]) -> None:
    """One option per schema field, defaulting to None (= the scenario's value, whose own default
    is the schema's): the CLI, the files and the Python API share one set of defaults."""
    for name in names:
        field = model.model_fields[name]
        kwargs: dict[str, Any] = {"default": None, "dest": name}
        help_text = field.description or name.replace("_", " ")
        if not field.is_required():
            help_text += f" (schema default: {_shown(field.default)})"
        annotation = _without_none(field.annotation)
        if typing.get_origin(annotation) is typing.Literal:
            kwargs["choices"] = list(typing.get_args(annotation))
        elif annotation is bool:
            kwargs["action"] = argparse.BooleanOptionalAction
        elif typing.get_origin(annotation) is tuple and typing.get_args(annotation)[-1] is Ellipsis:
            kwargs["type"] = points("X,Y[,YAW]")  # a point, or a pose with a heading (PointOrPose)
            kwargs["metavar"] = "X,Y[,YAW]"
        elif typing.get_origin(annotation) is tuple:
            form = {2: "X,Y", 3: "X,Y,HEADING"}[len(typing.get_args(annotation))]
            kwargs["type"] = points(form)
            kwargs["metavar"] = form
        else:
            kwargs["type"] = annotation
        kwargs["help"] = help_text.replace("%", "%%")
        parser.add_argument(option_name((name,)), **kwargs)
        add_old_names(parser, name, kwargs)


def add_old_names(parser: argparse.ArgumentParser, name: str, kwargs: dict[str, Any]) -> None:
    """The deprecated aliases of ``name``'s option (``RENAMED_OPTIONS``), left out of the help."""
    old_names = RENAMED_OPTIONS.get(name, ())
    if old_names and "action" in kwargs:
        raise TypeError(f"{option_name((name,))}: an old name of an option with its own action is not supported")
    for old in old_names:
        parser.add_argument(old, **{**kwargs, "help": argparse.SUPPRESS}, action=OldOptionName,
                            new_name=option_name((name,)))


def _without_none(annotation: Any) -> Any:
    """The type inside Optional[...] and Annotated[...]."""
    if typing.get_origin(annotation) is typing.Annotated:
        return _without_none(typing.get_args(annotation)[0])
    if typing.get_origin(annotation) in (typing.Union, types.UnionType):
        rest = [a for a in typing.get_args(annotation) if a is not type(None)]
        return _without_none(rest[0]) if len(rest) == 1 else annotation
    return annotation


def _shown(value: Any) -> str:
    return "none" if value is None else (str(value).lower() if isinstance(value, bool) else f"{value}")


def changes(args: argparse.Namespace, names: Iterable[str]) -> dict[str, Any]:
    """The schema fields the command line sets."""
    return {n: getattr(args, n) for n in names if getattr(args, n, None) is not None}


def scenario_from(args: argparse.Namespace, mapping_options: Iterable[str] = ()) -> Scenario:
    """The scenario of --scenario (or the canonical one) with the [mapping] keys the command line sets."""
    scenario = load_scenario(args.scenario)
    mapping = changes(args, mapping_options)
    if mapping:
        scenario = scenario.replaced_in("mapping", "command line", option_name, **mapping)
    return scenario

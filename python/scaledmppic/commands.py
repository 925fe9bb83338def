# -----------------------------------------------------------------------------
# scaledmppic.commands: what the command-line tools of bin/ and validation/
# share. OpenFOAM's option convention (-help, single-dash options), a help
# line for every option that ends with its default, and bad input reported
# as one usage line that names the option.
# Standard library only. License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import argparse
import os
import sys

from . import ROOT


class UsageError(ValueError):
    """Bad command-line input: the command prints its usage and this."""


class _HelpFormatter(argparse.RawDescriptionHelpFormatter):
    """Every option's help ends with its default, unless it states one."""

    def _get_help_string(self, action):
        text = action.help or ''
        if 'default' in text or action.default is argparse.SUPPRESS:
            return text
        if action.nargs == 0:                   # a switch
            return text + ' (default: off)'
        if action.required:
            return text + ' (required)'
        if action.default is None or action.default == []:
            return text + ' (default: none)'
        if isinstance(action.default, str) and action.default.startswith(
                ROOT + os.sep):         # a folder of the project: relative
            return text + ' (default: %s)' % os.path.relpath(action.default,
                                                             ROOT)
        if isinstance(action.default, (list, tuple)):
            return text + ' (default: %s)' % ' '.join(map(str,
                                                          action.default))
        return text + ' (default: %(default)s)'


def parser(description=None, prog=None):
    """An argument parser with -help, --help and -h, and no abbreviations
    (a mistyped option is an error, not another option)."""
    ap = argparse.ArgumentParser(
        prog=prog or os.path.basename(sys.argv[0]), description=description,
        add_help=False, allow_abbrev=False, formatter_class=_HelpFormatter)
    ap.add_argument('-help', '--help', '-h', action='help',
                    default=argparse.SUPPRESS,
                    help='print the options, what each does and its default, '
                    'and exit')
    return ap


def run(ap, function, argv=None):
    """Parse the command line and call function(options); a UsageError it
    raises becomes the parser's error (usage, the message, exit 2). Returns
    what function returns (an exit code), 0 for None."""
    options = ap.parse_args(argv)
    try:
        return function(options) or 0
    except UsageError as e:
        ap.error(str(e))


def seed(text):
    """An argparse type: a random seed, a whole number >= 0."""
    try:
        value = int(text)
    except ValueError:
        value = -1
    if value < 0:
        raise argparse.ArgumentTypeError(
            '%r: a seed is a whole number >= 0' % text)
    return value

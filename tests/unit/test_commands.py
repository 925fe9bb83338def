# -----------------------------------------------------------------------------
# The commands of bin/ and validation/ answer -help and --help (OpenFOAM's
# convention and the usual one) with a line for every option that says what
# it does and its default; the Python ones are thin: option parsing and one
# call into the scaledmppic package.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import ast
import os
import re
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))))
FOLDERS = ('bin', 'validation')
# shell commands that answer -help without an OpenFOAM environment (the
# tutorials' Allrun need one: tests/test_tutorials.py)
SHELL = ['bin/setupOpenFOAM', 'bin/patchParticleHeaders', 'validation/Allrun']


def commands(language):
    out = []
    for folder in FOLDERS:
        for name in sorted(os.listdir(os.path.join(ROOT, folder))):
            path = os.path.join(folder, name)
            if not os.path.isfile(os.path.join(ROOT, path)):
                continue
            first = open(os.path.join(ROOT, path)).readline()
            if ('python' in first) == (language == 'python'):
                out.append(path)
    return out


PYTHON = commands('python')


def environment():
    env = dict(os.environ)
    env['PYTHONPATH'] = os.path.join(ROOT, 'python')
    return env


def option_help(text):
    """{option: its help text} from an argparse -help or a shell usage
    list: an option at the start of a line (after spaces), its text the
    rest of the line and the more indented lines below it."""
    out, current = {}, None
    for line in text.splitlines():
        m = re.match(r'^( {1,4})(-\w+)((?:, -+\w+)*)(.*)$', line)
        if m:
            current = m.group(2)
            rest = m.group(4)
            # argparse: "-np N [N ...]   text"; shell: "-np N       text"
            rest = re.sub(r'^(\s+(\{[^}]*\}|[A-Z][A-Z0-9_\[\].]*|\[[^\]]*\]|'
                          r'\.\.\.|\])(?=\s|$))+', '', rest)
            out[current] = rest.strip()
        elif current and line.startswith('      ') and line.strip():
            out[current] += ' ' + line.strip()
        elif not line.strip():
            current = None
    return out


def usage_options(text):
    usage = text.split('\n\n')[0]
    return set(re.findall(r'(?:^|[\s\[|])(-\w+)', usage))


@pytest.mark.parametrize('command', PYTHON)
def test_python_command_help_says_what_and_default(command):
    for flag in ('-help', '--help', '-h'):
        p = subprocess.run([sys.executable, os.path.join(ROOT, command),
                            flag], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, universal_newlines=True,
                           timeout=60, env=environment())
        assert p.returncode == 0, p.stdout
    print(p.stdout)
    helps = option_help(p.stdout.partition('options:')[2])
    used = usage_options(p.stdout)
    assert used and used <= set(helps) | {'-help'}, used - set(helps)
    for option, text in helps.items():
        assert len(text.split()) >= 2, (option, text)
        assert 'default' in text or 'required' in text, (option, text)
    assert ROOT not in p.stdout        # defaults relative to the project


@pytest.mark.parametrize('command', SHELL)
def test_shell_command_help(command):
    for flag in ('-help', '--help'):
        p = subprocess.run(['bash', os.path.join(ROOT, command), flag],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           universal_newlines=True, timeout=120,
                           env=environment())
        assert p.returncode == 0, p.stdout
    print(p.stdout)
    helps = option_help(p.stdout.partition('options:')[2] or p.stdout)
    assert '-help' in helps
    for option, text in helps.items():
        assert len(text.split()) >= 2, (option, text)


def test_option_help_parser():
    """The parser the help tests rely on finds options and their texts, and
    misses an option that has no line."""
    text = ('usage: x [-help] [-a A] [-b B [B ...]] [-c]\n\noptions:\n'
            '  -help, --help  print\n  -a A   the a (default: 1)\n'
            '  -b B [B ...]   the b,\n                 continued (default: 2)\n')
    helps = option_help(text.partition('options:')[2])
    assert helps['-a'] == 'the a (default: 1)'
    assert helps['-b'] == 'the b, continued (default: 2)'
    assert usage_options(text) - set(helps) == {'-c'}


@pytest.mark.parametrize('command', PYTHON)
def test_python_command_is_thin(command):
    """No function but main; at most 60 lines besides the header comment,
    the option declarations and blank lines."""
    source = open(os.path.join(ROOT, command)).read()
    tree = ast.parse(source)
    functions = [n.name for n in ast.walk(tree)
                 if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef,
                                   ast.ClassDef, ast.Lambda))
                 and getattr(n, 'name', 'lambda') != 'main']
    assert not functions, functions
    declared = set()
    for node in ast.walk(tree):
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                and node.func.attr in ('add_argument', 'parser')):
            declared.update(range(node.lineno, node.end_lineno + 1))
    lines = source.splitlines()
    counted = [i for i, line in enumerate(lines, 1)
               if line.strip() and not line.lstrip().startswith('#')
               and i not in declared]
    assert len(counted) <= 60, len(counted)


def test_no_path_hacks():
    """The package is found through PYTHONPATH (etc/bashrc) and pytest's
    pythonpath, never by editing sys.path or loading a file as a module."""
    hits = []
    for folder in FOLDERS + ('python', 'tests'):
        for base, _, files in os.walk(os.path.join(ROOT, folder)):
            if os.path.join('validation', 'r') in base:
                continue          # runs and reports
            for name in files:
                path = os.path.join(base, name)
                try:
                    text = open(path).read()
                except (UnicodeDecodeError, IsADirectoryError):
                    continue
                for word in ('sys.path.' + 'insert', 'SourceFile' + 'Loader'):
                    if word in text:
                        hits.append((os.path.relpath(path, ROOT), word))
    assert not hits, hits


@pytest.mark.parametrize('command', ['validation/lateralSeeding',
                                     'validation/coalescenceStudy',
                                     'validation/runSweep'])
@pytest.mark.parametrize('bad', ['-1', 'two', '1.5'])
def test_a_seed_that_is_not_a_whole_number_is_refused(command, bad):
    p = subprocess.run([sys.executable, os.path.join(ROOT, command),
                        '-seeds', '1', bad, '-reportOnly'],
                       capture_output=True, text=True,
                       env=dict(os.environ, PYTHONPATH=os.path.join(ROOT,
                                                                   'python')))
    assert p.returncode == 2
    assert '-seeds' in p.stderr and 'whole number >= 0' in p.stderr

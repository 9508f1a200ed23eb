"""A study's analysis called in the test's process, read as a finished command would be."""
from types import SimpleNamespace


def call(analyse, a, runs):
    """(returncode, stderr) of analyse(a, runs): 0 and "", or 1 and the message of its SystemExit."""
    try:
        analyse(a, runs)
        return SimpleNamespace(returncode=0, stderr="")
    except SystemExit as e:
        return SimpleNamespace(returncode=1, stderr=str(e.code))

"""docs/python.md's example runs as it is written there, and measures what it says (issue 33)."""
import math
import os
import re
import shutil
import subprocess
import sys

import pytest

from conftest import SOURCE


def block(language, first_line):
    """The fenced block of docs/python.md in `language` whose first line is `first_line`."""
    text = (SOURCE / "docs" / "python.md").read_text()
    for code in re.findall(rf"```{language}\n(.*?)```", text, re.S):
        if code.startswith(first_line):
            return code
    raise AssertionError(f"docs/python.md has no {language} block starting with {first_line!r}")


def test_the_exit_speed_example(tmp_path):
    (tmp_path / "scenes").symlink_to(SOURCE / "scenes")  # it runs from the repository's root
    (tmp_path / "exit_speed.py").write_text(block("python", "# exit_speed.py"))
    p = subprocess.run([sys.executable, "exit_speed.py"], cwd=tmp_path, capture_output=True, text=True, env=os.environ)
    assert p.returncode == 0, p.stderr
    assert re.fullmatch(r"\d+ exits by t = 12\.95 s: exit_speed.csv\n", p.stdout), p.stdout
    lines = (tmp_path / "exit_speed.csv").read_text().splitlines()
    assert lines[0] == "t,particles,mean_speed" and len(lines) == 1 + 259
    rows = [[float(v) for v in line.split(",")] for line in lines[1:]]
    closed = [s for t, n, s in rows if t < 3]  # settling on the lid (measured: at most 0.2 m/s)
    flowing = [s for t, n, s in rows if t > 5]  # the discharge (measured: 1.6-1.9 m/s)
    assert all(n > 0 for t, n, s in rows) and not any(math.isnan(s) for t, n, s in rows)
    assert max(closed) < 0.5 and min(flowing) > 1.0
    if shutil.which("gnuplot"):
        (tmp_path / "exit_speed.gp").write_text(block("gnuplot", "# exit_speed.gp"))
        subprocess.run(["gnuplot", "exit_speed.gp"], cwd=tmp_path, check=True)
        assert (tmp_path / "exit_speed.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"

"""Every ```python block of README.md runs (in a temporary folder)."""
import os
import re
import subprocess
import sys

README = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "README.md")


def blocks():
    return re.findall(r"^```python\n(.*?)^```", open(README).read(), flags=re.S | re.M)


def test_readme_has_python_snippets():
    assert len(blocks()) >= 1


def test_readme_python_snippets_run(tmp_path):
    for k, code in enumerate(blocks()):
        script = tmp_path / ("snippet_%d.py" % k)
        script.write_text(code)
        r = subprocess.run([sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, "README python snippet %d failed:\n%s\n%s" % (k, code, r.stderr[-2000:])
